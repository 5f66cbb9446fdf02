"""What ``mobman robustness`` prints and draws, and the command itself."""

from pathlib import Path

import numpy as np

from mobman.core.docstrings import FMUS, STUDY_RESULT, parameters
from mobman.core.outcome import Outcome
from mobman.scenario.facts import nominal_parameters, parameter_error_set
from mobman.studies.robustness.baseline import checks, load_baseline, settings, write_baseline
from mobman.studies.robustness.search import uniform_points
from mobman.studies.robustness.study import study
from mobman.studies.runner import local_runner


def _show(name, value):
    if value is None:
        return "failed"
    if name == "max_torque_change":
        return f"{value:.4f} N m"
    return f"{value * 1e3:.4f} mm" if name.startswith("max_error") else f"{value:.4e} m"


@parameters(STUDY_RESULT)
def format_study(result):
    """The tables ``mobman robustness`` prints.


    Returns
    -------
    str
    """
    box, first = result["box"], next(iter(result["figures"].values()))
    lines = [
        f"worst case over +-{box:.4g} of {len(result['varying'])} estimates ({result['platform']}): "
        f"{first['vertices']} vertices and local searches, against {first['monte_carlo_samples']} uniform points",
        f"  {'figure':<24}{'worst':>16}{'worst vertex':>16}{'Monte Carlo max':>18}{'MC / worst':>12}",
    ]
    for name, f in result["figures"].items():
        worst, mc = f["worst"]["value"], f["monte_carlo_max"]
        ratio = f"{mc / worst:.3f}" if worst and mc is not None else "-"
        lines.append(
            f"  {name:<24}{_show(name, worst):>16}{_show(name, f['worst_vertex']):>16}"
            f"{_show(name, mc) if mc is not None else '-':>18}{ratio:>12}"
        )
    worst = result["figures"]["max_error_after_1_5_s"]["worst"]["errors"]
    lines.append(
        "  worst estimate of the largest error: " + ", ".join(f"{k} {v:+.2%}" for k, v in worst.items() if v)
    )
    m = result["margin"]
    if m is not None:
        spec = f"|e(8 s)| <= {m['end_error']:g} m and max |e| after 1.5 s <= {m['max_error'] * 1e3:g} mm"
        lines.append(f"margin: every estimate within +-{m['rho']:.2%} keeps {spec} (to {m['tolerance']:.1%})")
        b = m["broken_by"]
        if b is None:
            lines.append("  nothing up to the largest radius tried breaks it")
        else:
            value = (b["figures"] or {}).get(b["criterion"])
            shown = _show(b["criterion"], value) if value is not None else "-"
            lines.append(f"  broken at +-{b['radius']:.2%} by {b['criterion']} = {shown}")
    ft = result["frozen_time"]
    top = max(ft, key=lambda e: e["max_real"])
    lines.append(
        f"frozen-time error dynamics with the worst estimate, t = {ft[0]['t']:g} ... {ft[-1]['t']:g} s: largest real "
        f"part {top['max_real']:.3f} at t = {top['t']:g} s (design {top['design_max_real']:.3f}; exact estimates "
        f"{max(e['exact_max_real'] for e in ft):.3f})"
    )
    secs, runs, points = result["seconds"], result["runs"], result["evaluated"]
    n_vertices, n_mc = first["vertices"], first["monte_carlo_samples"]
    local = points["worst_case"] - n_vertices - n_mc
    line = (
        f"time: {n_vertices} vertices {secs['vertices']:.1f} s, local searches ({local} points) "
        f"{secs['local_search']:.1f} s, {n_mc} uniform points {secs['monte_carlo']:.1f} s"
    )
    if "margin" in secs:
        line += f"; margin ({points['margin']} points) {secs['margin']:.1f} s"
    read = sum(points.values()) - sum(runs.values())
    if read:
        line += f"; {read} of the {sum(points.values())} runs read from the output"
    lines.append(line + f"; frozen time {secs['frozen_time']:.1f} s")
    return "\n".join(lines)


@parameters(FMUS)
def trajectories(result, fmus=None, samples=30, step=1e-3):
    """The largest error over time ``max_i |e_i(t)|`` of the exact run, the paper's set, each
    figure's worst estimate and the envelope of the first ``samples`` uniform points of the
    result's box (its Monte Carlo spread): the worst cases beside what sampling shows.

    Parameters
    ----------
    result : dict
        A :func:`study` result (as JSON gives it back: errors by name).
    samples : int
        Uniform points in the envelope.
    step : float
        Communication step (s).

    Returns
    -------
    dict
        ``time``, ``exact``, ``paper_set``, ``worst`` (by figure), ``monte_carlo`` (``low``,
        ``high``), each an array of the error norm (m).
    """
    from mobman.scenario.facts import paper_relative_errors

    platform = result["platform"]
    nominal = nominal_parameters(fmus, platform)
    runner = local_runner(fmus, {"step": step, "platform": platform})

    def norm(errors):
        run = runner.run({"controller": parameter_error_set(nominal, errors)})
        return run.time, np.abs(run.errors()).max(axis=1)

    try:
        t, exact = norm({})
        out = {"time": t, "exact": exact, "paper_set": norm(paper_relative_errors(fmus, platform))[1]}
        out["worst"] = {name: norm(f["worst"]["errors"])[1] for name, f in result["figures"].items()}
        spread = [
            norm(e)[1] for e in uniform_points(result["varying"], result["box"], samples, result["seed"])
        ]
        out["monte_carlo"] = {
            "low": np.min(spread, axis=0),
            "high": np.max(spread, axis=0),
            "samples": samples,
        }
    finally:
        runner.close()
    return out


@parameters(FMUS, STUDY_RESULT)
def plot(result, out, fmus=None, step=1e-3):
    """:func:`trajectories` of ``result`` drawn with the frozen-time real parts
    (:func:`mobman.present.figures.analysis.fig_robustness`) into ``out/robustness.png`` (``car_robustness.png``
    for the car).

    Parameters
    ----------
    out : path-like
        The folder.
    step : float
        Communication step (s).

    Returns
    -------
    pathlib.Path
    """
    from mobman.present.figures.analysis import fig_robustness

    name = "car_robustness.png" if result["platform"] == "car" else "robustness.png"
    return fig_robustness(result, trajectories(result, fmus, step=step), Path(out) / name)


def command(platform, out, given, check=False, update_baseline=False, baseline=None, step=1e-3, **run):
    """What ``mobman robustness`` does: the study with the ``given`` settings (the others the
    baseline's when checking, else the defaults), its tables and figure, the baseline stored
    with ``update_baseline``, and with ``check`` the specification and the baseline's bands as
    lines and JUnit cases.

    Parameters
    ----------
    platform : {"diff", "car"}
        The differential drive or the car-like platform.
    out : path-like
        The folder of the figure and the JSON.
    given : dict
        Settings by name (:func:`settings`), None for one not given.
    check : bool
        Check the specification over the box and the baseline's bands.
    update_baseline : bool
        Store the result in ``baseline``.
    baseline : str or path-like, optional
        The baseline file.
    step : float
        Communication step (s).
    **run
        The study's runners: ``jobs``, ``scheduler``, ``output``, ``fmus``.

    Returns
    -------
    mobman.core.outcome.Outcome
    """
    stored = load_baseline(baseline, platform) if check else None
    chosen = settings(given, stored and stored["settings"])
    result = study(platform, **chosen, **run, step=step)
    prefix = "car_" if platform == "car" else ""
    done = Outcome(result, format_study(result), [plot(result, out, run.get("fmus"), step)])
    done.json = Path(out) / f"{prefix}robustness.json"
    if update_baseline:
        write_baseline(result, baseline)
        done.updated = baseline
    if check:
        cases = checks(result, stored)
        failed = [c for c in cases if c.failure]
        verdict = "passed" if not failed else f"{len(failed)} of {len(cases)} failed"
        done.check = [f"failed: {c.name}: {c.failure}" for c in failed]
        done.check.append(f"robustness check: {verdict} ({len(cases)} checks)")
        done.failed, done.suite, done.cases = bool(failed), f"mobman robustness {platform}", cases
    return done
