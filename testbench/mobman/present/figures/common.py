"""What every figure of the package shares: the parameter descriptions of a figure's
arguments, the drawing's dimensions, and saving a figure as PNG.
"""

import math

import matplotlib
import matplotlib.pyplot as plt
import numpy as np

matplotlib.use("Agg")


#: The exact run beside a run with errors.
EXACT = """\
exact : mobman.scenario.result.Result, optional
    The run with exact estimates, drawn dashed beside it.
"""


#: Where a figure goes.
IMAGE = """\
path : str or path-like
    The image written.
"""


#: A run, as the figures of one take it.
RESULT = """\
result : mobman.scenario.result.Result
    A closed-loop run.
"""


#: A plan, as most figures take it.
PLAN = """\
p : dict
    A :func:`plan`.
"""


# Drawing sizes (m): the platform as spec §1's 0.5 m x 0.3 m plate (J_0), wheels of radius r.
PLATE = (0.5, 0.3)


WHEEL = 0.10


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def _rot(phi):
    c, s = math.cos(phi), math.sin(phi)
    return np.array([[c, -s], [s, c]])
