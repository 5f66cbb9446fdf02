"""The sensitivity studies' baseline (``baseline.json`` of :mod:`mobman.studies`) and the
regression checks against it: what is stored, the bands and why they are this wide, the check
lines and their JUnit cases.
"""

import json
from pathlib import Path

from mobman.core.files import expect, read_json

BASELINE = Path(__file__).resolve().parents[1] / "baseline.json"

#: What a baseline file holds, for the messages that refuse one.
HOLDS = "a sensitivity baseline (the figures and tolerances `mobman sensitivity --update-baseline` writes)"

_STUDY = {"samples": int, "seed": int}
_FIGURES = {
    "exact": dict,
    "paper_set": dict,
    "one_at_a_time": dict,
    "monte_carlo": {**_STUDY, "distribution": dict},
}
_GLOBAL = {"sobol?": {**_STUDY, "indices": dict}, "morris?": {**_STUDY, "indices": dict}}

#: The parts of a baseline the checks read (see :func:`mobman.core.files.expect`).
SHAPE = {
    "tolerances": {"relative": float, "absolute": float},
    "figures?": _FIGURES,
    "global?": _GLOBAL,
    "car?": {"figures?": _FIGURES, "global?": _GLOBAL},
    "robustness?": dict,
}


def read_baseline(path):
    """The baseline file at ``path``, checked to hold what a baseline holds (:data:`SHAPE`):
    a one-line error naming the file and where it breaks otherwise.

    Parameters
    ----------
    path : str or path-like

    Returns
    -------
    dict
    """
    doc = read_json(path, HOLDS)
    expect(doc, SHAPE, path, HOLDS)
    return doc


def _existing(path):
    """The baseline a write adds to (none yet: empty)."""
    return read_baseline(path) if Path(path).exists() else {}


def load_baseline(path=BASELINE, platform="diff"):
    """The baseline file; with ``platform="car"`` its ``car`` section (the car-like loop's
    figures) with the file's tolerances.

    Parameters
    ----------
    path : str or path-like
        The baseline file (default: the one the package ships).
    platform : {"diff", "car"}

    Returns
    -------
    dict
        ``{"figures": ..., "tolerances": ..., ...}``.
    """
    doc = read_baseline(path)
    if platform == "diff":
        return doc
    if platform not in doc:
        raise ValueError(f"{path} holds no {platform} figures (store them with --update-baseline)")
    return {"tolerances": doc["tolerances"], **doc[platform]}


def write_baseline(figures, path=BASELINE, platform="diff"):
    """Stores ``figures`` as the new baseline (of ``platform``: the car's under ``car``), keeping
    the tolerances and their reasons (and any global indices, and the other platform's).

    Parameters
    ----------
    figures : dict
        A regression study's figures (:func:`study`).
    path : str or path-like
        The baseline file to write.
    platform : {"diff", "car"}
    """
    old = _existing(path)
    data = {**old, "tolerances": old.get("tolerances", DEFAULT_TOLERANCES)}
    if platform == "diff":
        data["figures"] = figures
    else:
        data[platform] = {**old.get(platform, {}), "figures": figures}
    Path(path).write_text(json.dumps(data, indent=2, sort_keys=False) + "\n")


def write_global_baseline(result, why, path=BASELINE, platform="diff"):
    """Stores a Sobol or Morris result in the baseline's ``global`` section (the car's under
    ``car``), with why its bands are its confidence intervals; the rest of the file stays.

    Parameters
    ----------
    result : dict
        A :func:`mobman.studies.global_sensitivity.study` result.
    why : str
        The reason stored beside the bands.
    path : str or path-like
        The baseline file to write.
    platform : {"diff", "car"}
    """
    old = _existing(path)
    home = old if platform == "diff" else dict(old.get(platform, {}))
    section = dict(home.get("global", {}))
    section[result["method"]] = result
    section["why"] = why
    home = {**home, "global": section}
    data = home if platform == "diff" else {**old, platform: home}
    Path(path).write_text(json.dumps(data, indent=2) + "\n")


#: Bands of the regression checks, with why they are this wide.
DEFAULT_TOLERANCES = {
    "relative": 1e-3,
    "absolute": 1e-9,
    "why": (
        "The runs are deterministic: the same FMUs and inputs give the same numbers to rounding. "
        "The plant integrator is accurate to 1e-10 relative, i.e. to about 1e-9 m on positions of "
        "metres, so a change within that accuracy may move the nanometre errors at 8 s by up to "
        "1e-9 m (the absolute band) and the millimetre figures by far less than 1e-3 relative. A "
        "change of the model, the controller, the planner or the master's wiring moves the "
        "millimetre errors and the torque changes by percents, well outside 1e-3 relative."
    ),
}


def band(ref, tolerances):
    """The half-width of a figure's band around its baseline value ``ref``.

    Parameters
    ----------
    ref : float
        The baseline value.
    tolerances : dict
        ``relative`` and ``absolute`` (as :data:`DEFAULT_TOLERANCES`).

    Returns
    -------
    float
    """
    return tolerances["absolute"] + tolerances["relative"] * abs(ref)


def checks(figures, baseline):
    """Every figure the baseline holds, against its band (:func:`band`).

    Parameters
    ----------
    figures : dict
        A study's figures (:func:`study`, :func:`part`).
    baseline : dict
        A baseline (:func:`load_baseline`): its ``figures`` and ``tolerances``.

    Returns
    -------
    list of tuple
        ``(path, value, baseline value, band, within)``; ``value`` is None for a figure the
        study did not make.
    """
    tol = baseline["tolerances"]
    out = []

    def walk(cur, ref, path):
        if isinstance(ref, dict):
            for k, v in ref.items():
                if k not in cur:
                    out.append((f"{path}/{k}", None, v, None, False))
                else:
                    walk(cur[k], v, f"{path}/{k}")
        elif isinstance(ref, (int, float)) and not isinstance(ref, bool):
            width = band(ref, tol)
            out.append((path, cur, ref, width, abs(cur - ref) <= width))

    walk(figures, baseline["figures"], "")
    return out


def compare(figures, baseline):
    """The figures :func:`checks` finds outside their band: ``(path, value, baseline value)``.

    Parameters
    ----------
    figures, baseline
        As for :func:`checks`.

    Returns
    -------
    list of tuple
    """
    return [(path, value, ref) for path, value, ref, _, within in checks(figures, baseline) if not within]


def check_lines(method, bad):
    """The lines a baseline check prints: each figure out of its band, then the verdict.

    Parameters
    ----------
    method : str
        ``"regression"``, ``"sobol"`` or ``"morris"``.
    bad : list of tuple
        What the comparison found out of band (:func:`compare`,
        :func:`mobman.studies.global_sensitivity.compare`).

    Returns
    -------
    list of str
    """
    if method == "regression":
        lines = [f"outside its band: {path}: {value} (baseline {ref})" for path, value, ref in bad]
        what = "figure(s)"
    else:
        lines = [
            f"outside its band: {output}/{name}/{key}: {value:.4g} (baseline {ref:.4g})"
            for output, name, key, value, ref in bad
        ]
        what = "index(es)"
    return [*lines, "baseline check: " + ("passed" if not bad else f"{len(bad)} {what} out of band")]


def junit_cases(method, figures, stored, platform="diff"):
    """A baseline check as JUnit test cases (:mod:`mobman.present.junit`): one per figure (regression) or
    index (Sobol, Morris), failing with its value and its band.

    Parameters
    ----------
    method : str
        ``"regression"``, ``"sobol"`` or ``"morris"``.
    figures : dict
        The study's result.
    stored : dict
        What :func:`baseline_study` gave for it.
    platform : {"diff", "car"}

    Returns
    -------
    list of mobman.present.junit.Case
    """
    from mobman.present.junit import Case
    from mobman.studies import global_sensitivity as gs

    group = f"mobman.sensitivity.{method}.{platform}"
    if method != "regression":
        return [
            Case(
                f"{output}/{name}/{key}",
                group,
                None if within else f"{value:.6g} is outside {ref:.6g} +- {band:.3g} (the baseline's band)",
            )
            for output, name, key, value, ref, band, within in gs.checks(figures, stored)
        ]
    cases = []
    for path, value, ref, width, within in checks(figures, stored):
        why = (
            "the study made no such figure"
            if value is None
            else f"{value!r} is outside {ref!r} +- {width:.3g}"
        )
        cases.append(Case(path.lstrip("/"), group, None if within else why + " (the baseline's band)"))
    return cases
