"""SPEC §2 facts the master needs that are in no FMU's interface.

They come from ``mobman_scenario.json``, which the Rust build writes beside the FMUs
(``make fmus``) from the model crate, so nothing here is retyped: the 13 parameter names, the
3-5 % error set of the controller's estimates, the order of ``q`` and the plant's start offset
from the plan. Everything else (defaults, units, value references, gains) is read from the
FMUs' model descriptions.
"""

import functools
import json
from pathlib import Path

from mobman.fmu import fmu_dir

SCENARIO_FILE = "mobman_scenario.json"


@functools.cache
def _read(path):
    try:
        doc = json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise FileNotFoundError(f"{path} is missing: build the FMUs with `make fmus`") from None
    if doc.get("format") != 1:
        raise ValueError(f"{path}: format {doc.get('format')!r}, this test-bench reads format 1")
    return doc


def scenario(fmus=None):
    """The contents of ``mobman_scenario.json`` beside the FMUs.

    Parameters
    ----------
    fmus : None, path-like or dict
        The FMU directory (default: :func:`mobman.fmu.fmu_dir`) or ``{role: path}``.
    """
    return _read(str(fmu_dir(fmus) / SCENARIO_FILE))


def parameter_names(fmus=None):
    """The 13 model parameters, as the plant and controller FMUs name them (SPEC §1)."""
    return tuple(scenario(fmus)["parameters"])


def paper_relative_errors(fmus=None):
    """SPEC §2's 3-5 % errors of the controller's estimates, by parameter."""
    return dict(scenario(fmus)["parameter_error"])


def initial_offset(fmus=None):
    """SPEC §2's initial error of the plant on q_d(0): (0.02 m, -0.02 m, 0, +2 deg, -2 deg)."""
    return tuple(scenario(fmus)["initial_offset"])


def plant_start_names(fmus=None):
    """The plant's start parameters, in the order of ``q`` (SPEC §3: ``<coordinate>_start``)."""
    return tuple(f"{n}_start" for n in scenario(fmus)["configuration"])


def planned_configuration_names(fmus=None):
    """The trajectory outputs that give ``q_d``, in the order of ``q`` (``x_F_d ... theta_2_d``)."""
    return tuple(f"{n}_d" for n in scenario(fmus)["configuration"])


def parameter_error_set(nominal, relative_errors=None):
    """The controller's estimates: each nominal parameter times ``1 + error``.

    Parameters
    ----------
    nominal : dict
        Parameter values by name (the plant's truth).
    relative_errors : dict, optional
        Relative error by name; SPEC §2's set when omitted.

    Returns
    -------
    dict
        The estimates, by name.
    """
    errors = paper_relative_errors() if relative_errors is None else relative_errors
    return {name: value * (1.0 + errors.get(name, 0.0)) for name, value in nominal.items()}
