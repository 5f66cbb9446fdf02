"""The animation of a run (GIF): the robot along its planned and simulated paths."""

import matplotlib.pyplot as plt
import numpy as np

from mobman.core.docstrings import parameters
from mobman.present.figures.common import IMAGE, RESULT
from mobman.present.figures.paper import _draw_pose, simulated_pose

#: The animations' size: ``ANIMATION_PIXELS`` square at ``ANIMATION_DPI``.
ANIMATION_PIXELS, ANIMATION_DPI = 840, 120


@parameters(RESULT, IMAGE)
def animate(result, plan_p, geometry, path, fps=10, every=0.1):
    """A GIF of the simulated robot (a closed-loop result, either platform) over its plan:
    one frame every ``every`` s of simulated time, played at ``fps`` frames per second.

    Parameters
    ----------
    plan_p : dict
        Its :func:`plan`.
    geometry : dict
    fps : int
    every : float
        Simulated seconds per frame.
    """
    platform = 2 if getattr(result, "platform", "diff") == "car" else 1
    from matplotlib.animation import PillowWriter

    fig, ax = plt.subplots(figsize=(ANIMATION_PIXELS / ANIMATION_DPI,) * 2)
    h = result.time[1] - result.time[0]
    stride = max(1, round(every / h))
    frames = list(range(0, len(result.time), stride))
    pad = 0.6
    xs = np.concatenate([plan_p["x_E_d"], plan_p["x_F_d"]])
    ys = np.concatenate([plan_p["y_E_d"], plan_p["y_F_d"]])
    limits = (xs.min() - pad, xs.max() + pad, ys.min() - pad, ys.max() + pad)

    def draw(k):
        ax.clear()
        ax.plot(plan_p["x_E_d"], plan_p["y_E_d"], color="C0", lw=0.8)
        ax.plot(plan_p["x_F_d"], plan_p["y_F_d"], "--", color="C1", lw=0.8)
        ax.plot(result["plant.x_E"][: k + 1], result["plant.y_E"][: k + 1], color="C3", lw=1.2)
        _draw_pose(ax, simulated_pose(result, k), platform, geometry, alpha=1.0)
        ax.set(xlim=limits[:2], ylim=limits[2:], xlabel="x (m)", ylabel="y (m)")
        ax.set_aspect("equal")
        ax.grid(True, alpha=0.3)
        ax.set_title(f"simulated robot, t = {result.time[k]:.1f} s", fontsize=10)

    # The writer takes each frame as FuncAnimation.save would hand it over, without the
    # animation's own redraw of every frame before the writer renders it again (half the time,
    # the same GIF to the byte).
    writer = PillowWriter(fps=fps)
    with writer.saving(fig, path, ANIMATION_DPI):
        for k in frames:
            draw(k)
            writer.grab_frame()
    plt.close(fig)
    return path
