"""The robustness study's baseline and its check: the settings a result depends on, the bands
of ``--check`` and why they are this wide.
"""

import inspect
import json
from pathlib import Path

from mobman.core.docstrings import STUDY_RESULT, parameters
from mobman.core.files import expect, read_json
from mobman.studies.robustness.search import CRITERIA
from mobman.studies.robustness.study import study
from mobman.studies.sensitivity.baseline import BASELINE, band

#: What a baseline file holds, for the messages that refuse one.
HOLDS = (
    "a baseline with a robustness section (what `mobman robustness --update-baseline --baseline FILE` writes)"
)

# The parts of a stored study the check reads (see mobman.core.files.expect).
_STORED = {"settings": dict, "figures": dict, "bands": {"relative": float, "absolute": float}}

#: What a study's result depends on besides the FMUs: a check compares only like with like.
SETTINGS = ("box", "varying", "samples", "seed", "max_error", "end_error", "tolerance", "with_margin")


#: The defaults of :func:`study`'s settings (``varying`` None: every estimate; ``samples`` None:
#: as many as the vertices).
DEFAULTS = {key: inspect.signature(study).parameters[key].default for key in SETTINGS}


#: The bands of ``--check``, with why they are this wide.
BANDS = {
    "relative": 1e-3,
    "absolute": 1e-9,
    "why": (
        "The search is deterministic: the same FMUs give every run bit for bit, so the same vertices "
        "rank the same, the local searches take the same steps and the bisection the same halvings; "
        "a worst value or the margin moves only when a run moves. The plant integrator is accurate to "
        "1e-10 relative (about 1e-9 m on metres): a change within that accuracy moves the nanometre "
        "end errors by up to 1e-9 m (the absolute band) and the millimetre errors, the torque changes "
        "and the margin by far less than 1e-3 relative. A change of the model, the controller, the "
        "planner or the wiring moves the worst errors by percents, and the margin with them."
    ),
}


def settings(given, stored=None):
    """The study's settings: what was given, else the baseline's (with ``stored``), else the
    defaults.

    Parameters
    ----------
    given : dict
        Settings by name, None for one not given.
    stored : dict, optional
        A baseline's settings (a check's: a given setting must equal it).

    Returns
    -------
    dict

    Raises
    ------
    ValueError
        A given setting that differs from the baseline's.
    """
    out = {}
    for key in SETTINGS:
        value = given.get(key)
        if stored is not None and value is not None and _normal(key, value) != stored.get(key):
            raise ValueError(
                f"--check compares with the baseline's study ({key} {stored.get(key)!r}); leave it out or use that"
            )
        if value is None:
            value = stored.get(key) if stored is not None else DEFAULTS[key]
        out[key] = value
    return out


def _normal(key, value):
    return list(value) if key == "varying" and value is not None else value


def _stored_settings(result):
    return {
        "box": result["box"],
        "varying": result["varying"],
        "samples": result["samples"],
        "seed": result["seed"],
        "max_error": result["max_error"],
        "end_error": result["end_error"],
        "tolerance": result["tolerance"],
        "with_margin": result["margin"] is not None,
    }


def load_baseline(path=None, platform="diff"):
    """A baseline file's robustness section of ``platform``: ``settings``, ``figures``,
    ``rho``, ``bands``.

    Parameters
    ----------
    path : str or path-like, optional
        The baseline file (default: the one the package ships).
    platform : {"diff", "car"}

    Returns
    -------
    dict
    """
    path = path or BASELINE
    doc = read_json(path, HOLDS)
    expect(doc, {"robustness?": {f"{platform}?": _STORED}}, path, HOLDS)
    stored = doc.get("robustness", {}).get(platform)
    if stored is None:
        raise ValueError(f"{path} holds no {platform} robustness study (store one with --update-baseline)")
    return stored


@parameters(STUDY_RESULT)
def write_baseline(result, path):
    """Stores ``result`` as its platform's robustness baseline in ``path`` (the rest of the file
    stays).

    Parameters
    ----------
    path : str or path-like
        The baseline file (its other platform's section and its bands stay).
    """
    path = Path(path)
    doc = read_json(path, HOLDS) if path.exists() else {}
    expect(doc, dict, path, HOLDS)
    section = dict(doc.get("robustness", {}))
    section[result["platform"]] = {
        "settings": _stored_settings(result),
        "figures": {
            name: {
                "worst": f["worst"]["value"],
                "errors": f["worst"]["errors"],
                "monte_carlo_max": f["monte_carlo_max"],
            }
            for name, f in result["figures"].items()
        },
        "rho": result["margin"]["rho"] if result["margin"] else None,
        "broken_by": result["margin"]["broken_by"] if result["margin"] else None,
        "bands": BANDS,
    }
    doc["robustness"] = section
    path.write_text(json.dumps(doc, indent=2) + "\n")


@parameters(STUDY_RESULT)
def checks(result, stored=None):
    """The robustness check as JUnit cases: the specification over the box (each criterion's
    worst value within its bound, the margin at least the box) and, with ``stored``, every
    stored figure within its band.

    Parameters
    ----------
    stored : dict, optional
        Its baseline (:func:`load_baseline`).

    Returns
    -------
    list of mobman.present.junit.Case
    """
    from mobman.present.junit import Case

    group, cases = f"mobman.robustness.{result['platform']}", []
    box = result["box"]
    for name, bound_key in CRITERIA.items():
        value, bound = result["figures"][name]["worst"]["value"], result[bound_key]
        fails = value is None or value > bound
        why = f"the worst {name} over +-{box:g} is {value!r} m, above {bound:g} m" if fails else None
        cases.append(Case(f"specification/{name} <= {bound:g} m", group, why))
    if result["margin"] is not None:
        rho = result["margin"]["rho"]
        why = f"the margin {rho:.4g} is below the box {box:g}" if rho < box else None
        cases.append(Case(f"specification/margin >= {box:g}", group, why))
    if stored is None:
        return cases
    bands = stored["bands"]
    values = {f"worst/{n}": f["worst"]["value"] for n, f in result["figures"].items()}
    values |= {f"monte_carlo_max/{n}": f["monte_carlo_max"] for n, f in result["figures"].items()}
    refs = {f"worst/{n}": f["worst"] for n, f in stored["figures"].items()}
    refs |= {f"monte_carlo_max/{n}": f["monte_carlo_max"] for n, f in stored["figures"].items()}
    if stored.get("rho") is not None:
        values["margin/rho"] = result["margin"]["rho"] if result["margin"] else None
        refs["margin/rho"] = stored["rho"]
    for key, ref in refs.items():
        value = values.get(key)
        if value is None or ref is None:
            why = None if value == ref else f"{value!r} where the baseline has {ref!r}"
        else:
            width = band(ref, bands)
            why = (
                None
                if abs(value - ref) <= width
                else f"{value!r} is outside {ref!r} +- {width:.3g} (the baseline's band)"
            )
        cases.append(Case(key, group, why))
    return cases
