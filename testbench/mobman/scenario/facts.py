"""spec §2 facts the master needs that are in no FMU's interface.

They come from ``mobman_scenario.json``, which the Rust build writes beside the FMUs
(``make fmus``) from the model crate, so nothing here is retyped: the 13 parameter names, the
3-5 % error set of the controller's estimates, the order of ``q`` and the plant's start offset
from the plan. Everything else (defaults, units, value references, gains) is read from the
FMUs' model descriptions. Each function takes ``platform``: ``"diff"`` (the paper's differential
drive, spec §2) or ``"car"`` (the car-like platform, spec §8: the file's ``car`` section).

"""

import functools

from mobman.core.docstrings import FMUS, PLATFORM, parameters
from mobman.core.files import expect, read_json
from mobman.fmi.description import find_fmus, fmu_dir, read_description

SCENARIO_FILE = "mobman_scenario.json"


@functools.cache
def _read(path):
    holds = "the scenario the FMUs beside it were built for (`make fmus` writes it)"
    doc = read_json(path, holds)
    expect(doc, {"format": int}, path, holds)
    if doc.get("format") != 1:
        raise ValueError(f"{path}: format {doc.get('format')!r}, this test-bench reads format 1")
    expect(doc, {**_SECTION, "car?": _SECTION}, path, holds)
    return doc


# What each platform's section of the scenario file holds (see mobman.core.files.expect).
_SECTION = {"configuration": list, "initial_offset": list, "parameter_error": dict, "parameters": list}


def scenario(fmus=None):
    """The contents of ``mobman_scenario.json`` beside the FMUs.

    Parameters
    ----------
    fmus : None, path-like or dict
        The FMU directory (default: :func:`mobman.fmi.description.fmu_dir`) or ``{role: path}``.
    """
    return _read(str(fmu_dir(fmus) / SCENARIO_FILE))


PLATFORMS = ("diff", "car")


def _section(fmus, platform):
    if platform not in PLATFORMS:
        raise ValueError(f"platform must be one of {PLATFORMS}, not {platform!r}")
    doc = scenario(fmus)
    if platform == "diff":
        return doc
    if "car" not in doc:
        raise ValueError(f"{fmu_dir(fmus) / SCENARIO_FILE} has no car section: rebuild with `make fmus`")
    return doc["car"]


@parameters(FMUS, PLATFORM)
def parameter_names(fmus=None, platform="diff"):
    """The model parameters, as the plant and controller FMUs name them (spec §1: 13; the car
    FMUs', spec §8: 14).

    Returns
    -------
    tuple of str
    """
    return tuple(_section(fmus, platform)["parameters"])


@parameters(FMUS, PLATFORM)
def paper_relative_errors(fmus=None, platform="diff"):
    """The 3-5 % errors of the controller's estimates, by parameter (spec §2; spec §8's set
    for the car: without ``b``, with ``J_s +5 %`` and ``l -4 %``).

    Returns
    -------
    dict
        ``{parameter: relative error}`` (``0.05`` is +5 %).
    """
    return dict(_section(fmus, platform)["parameter_error"])


@parameters(FMUS, PLATFORM)
def initial_offset(fmus=None, platform="diff"):
    """The plant's initial error on q_d(0): (0.02 m, -0.02 m, 0, +2 deg, -2 deg) on
    ``x_F, y_F, phi, theta_1, theta_2`` (spec §2), 0 on the car's ``gamma`` (spec §8).

    Returns
    -------
    tuple of float
        In the order of :func:`configuration_names` (m, m, rad, ...).
    """
    return tuple(_section(fmus, platform)["initial_offset"])


@parameters(FMUS, PLATFORM)
def configuration_names(fmus=None, platform="diff"):
    """The order of ``q``: ``x_F, y_F, phi, theta_1, theta_2`` (with ``gamma`` after ``phi`` for
    the car).

    Returns
    -------
    tuple of str
    """
    return tuple(_section(fmus, platform)["configuration"])


@parameters(FMUS, PLATFORM)
def plant_start_names(fmus=None, platform="diff"):
    """The plant's start parameters, in the order of ``q`` (spec §3: ``<coordinate>_start``).

    Returns
    -------
    tuple of str
    """
    return tuple(f"{n}_start" for n in configuration_names(fmus, platform))


def parameter_error_set(nominal, relative_errors=None):
    """The controller's estimates: each nominal parameter times ``1 + error``.

    Parameters
    ----------
    nominal : dict
        Parameter values by name (the plant's truth).
    relative_errors : dict, optional
        Relative error by name; spec §2's set when omitted.

    Returns
    -------
    dict
        The estimates, by name.
    """
    errors = paper_relative_errors() if relative_errors is None else relative_errors
    return {name: value * (1.0 + errors.get(name, 0.0)) for name, value in nominal.items()}


@parameters(FMUS, PLATFORM)
def nominal_parameters(fmus=None, platform="diff"):
    """The plant's true parameters: the start values its model description declares (the car
    plant's with ``platform="car"``).

    Returns
    -------
    dict
        ``{parameter: value}`` in the order of :func:`mobman.scenario.facts.parameter_names`.
    """
    paths = find_fmus(fmus, platform=platform) if not isinstance(fmus, dict) else fmus
    md = read_description(paths["plant"])
    names = parameter_names(paths, platform)
    start = {v.name: float(v.start) for v in md.modelVariables if v.name in names}
    return {n: start[n] for n in names}


def look_ahead(paths, parameters=None):
    """The car controller's ``d_look`` (m): as set, else its model description's default.

    Parameters
    ----------
    paths : dict
        The FMUs by role (:func:`mobman.fmi.description.find_fmus`).
    parameters : dict, optional
        ``{role: {name: value}}`` the run sets.

    Returns
    -------
    float
    """
    if "d_look" in (parameters or {}):
        return float(parameters["d_look"])
    md = read_description(paths["controller"])
    return next(float(v.start) for v in md.modelVariables if v.name == "d_look")
