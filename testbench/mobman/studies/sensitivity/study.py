"""Sensitivity of the closed loop to the controller's parameter errors (spec §2, §5, §6): the
regression study's tasks and runs.

The regression study (``mobman sensitivity``), each run an independent task (see
:mod:`mobman.studies` for how tasks run: reused instances, in-process or on dask):

(a) spec §2's 3-5 % error set;
(b) one parameter at a time at -5 %, -3 %, +3 %, +5 %, for each of the 13 parameters;
(c) a seeded Monte Carlo: every parameter off by a random 3-5 % of random sign.

Each run is summed up by three figures: the largest error after the first 1.5 s, the error at
the end, and the largest change of any torque against the exact-parameter run.
"""

import inspect
import sys

import numpy as np

from mobman.core.docstrings import FMUS, PLATFORM, parameters
from mobman.scenario.facts import nominal_parameters, paper_relative_errors, parameter_names
from mobman.studies.cluster import exact_run, figures, run_tasks
from mobman.studies.runner import refuse_unless_runs_fit

LEVELS = (-0.05, -0.03, 0.03, 0.05)


@parameters(FMUS, PLATFORM)
def tasks_one_at_a_time(fmus=None, platform="diff"):
    """Study (b)'s tasks: each estimate alone at each of ``LEVELS`` (-5 %, -3 %, +3 %, +5 %).

    Returns
    -------
    list of (str, dict)
        ``(label, {parameter: relative error})``.
    """
    names = parameter_names(fmus, platform)
    return [(f"{name} {level:+.0%}", {name: level}) for name in names for level in LEVELS]


@parameters(FMUS, PLATFORM)
def tasks_monte_carlo(samples, seed, fmus=None, platform="diff"):
    """Study (c)'s tasks: every estimate off by 3-5 % with a random sign, ``samples`` times.

    Parameters
    ----------
    samples : int
        How many samples.
    seed : int
        The seed of NumPy's generator (the same seed gives the same tasks).

    Returns
    -------
    list of (str, dict)
        ``(label, {parameter: relative error})``.
    """
    refuse_unless_runs_fit(samples, 1, f"--samples {samples}")
    rng = np.random.default_rng(seed)
    names = parameter_names(fmus, platform)
    tasks = []
    for i in range(samples):
        signs = rng.choice([-1.0, 1.0], size=len(names))
        sizes = rng.uniform(0.03, 0.05, size=len(names))
        tasks.append((f"sample {i}", dict(zip(names, signs * sizes, strict=True))))
    return tasks


def distribution(results):
    """Minimum, median and maximum of each figure over Monte Carlo samples.

    Parameters
    ----------
    results : dict
        ``{label: figures}`` of the samples.

    Returns
    -------
    dict
        ``{figure: {"min": ..., "median": ..., "max": ...}}``.
    """
    keys = next(iter(results.values())).keys()
    return {
        k: {
            "min": float(np.min([r[k] for r in results.values()])),
            "median": float(np.median([r[k] for r in results.values()])),
            "max": float(np.max([r[k] for r in results.values()])),
        }
        for k in keys
    }


@parameters(FMUS, PLATFORM)
def study(
    samples=20,
    seed=1,
    jobs=1,
    step=1e-3,
    fmus=None,
    progress=sys.stderr,
    scheduler=None,
    output=None,
    platform="diff",
):
    """The regression study: (a) the paper's set, (b) one at a time, (c) Monte Carlo.

    Parameters
    ----------
    samples : int
        Monte Carlo samples.
    seed : int
        Their seed (the same seed gives the same samples, and figures, bit for bit).
    jobs : int
        1 runs in this process; more, on a local dask cluster of that many workers.
    step : float
        Communication step (s).
    progress : file, optional
        Where a line of what runs and tqdm's bar go (None: silent).
    scheduler : str, optional
        An existing dask cluster's address, instead of a local one.
    output : path-like, optional
        A JSON-lines file that keeps every run; a rerun with it runs only what is missing.

    Returns
    -------
    dict
        Shaped like ``baseline.json``'s ``figures``: ``exact``, ``paper_set``,
        ``one_at_a_time``, ``monte_carlo``.
    """
    return _study(
        ("paper", "oat", "monte-carlo"),
        samples,
        seed,
        jobs,
        step,
        fmus,
        progress,
        scheduler,
        output,
        platform,
    )


def part(method, **options):
    """Only (b) (``method="oat"``) or only (c) (``"monte-carlo"``), with the exact run.

    Parameters
    ----------
    method : {"oat", "monte-carlo"}
        Study (b) or study (c).
    **options
        The other arguments of :func:`study`.

    Returns
    -------
    dict
        ``exact`` and ``one_at_a_time`` or ``monte_carlo``, as in :func:`study`.
    """
    if method not in ("oat", "monte-carlo"):
        raise ValueError(f"method {method!r}: 'oat' or 'monte-carlo'")
    chosen = inspect.signature(study).bind(**options)
    chosen.apply_defaults()
    return _study((method,), **chosen.arguments)


def _study(parts, samples, seed, jobs, step, fmus, progress, scheduler, output, platform):
    exact_figs, torques = exact_run(fmus, step, platform, jobs, scheduler)
    options = {"step": step, "reference_torques": torques, "stop_time": 8.0, "platform": platform}
    nominal = nominal_parameters(fmus, platform)
    makers = {
        "paper": lambda: [("paper", paper_relative_errors(fmus, platform))],
        "oat": lambda: tasks_one_at_a_time(fmus, platform),
        "monte-carlo": lambda: tasks_monte_carlo(samples, seed, fmus, platform),
    }
    groups = {name: makers[name]() for name in parts}
    tasks = [task for name in parts for task in groups[name]]
    if progress and len(parts) == len(makers):
        progress.write(
            f"{len(tasks)} runs: the paper's set, one at a time, Monte Carlo ({samples}, seed {seed})\n"
        )
    done = figures(run_tasks(tasks, nominal, options, jobs, scheduler, output, progress, fmus))

    def of(name):
        return {label: done[label] for label, _ in groups[name]}

    result = {"exact": exact_figs}
    if "paper" in groups:
        result["paper_set"] = done["paper"]
    if "oat" in groups:
        result["one_at_a_time"] = of("oat")
    if "monte-carlo" in groups:
        result["monte_carlo"] = {
            "samples": samples,
            "seed": seed,
            "distribution": distribution(of("monte-carlo")),
        }
    return result


def format_study(figures):
    """The tables ``mobman sensitivity`` prints (of what ``figures`` holds).

    Parameters
    ----------
    figures : dict
        A study's figures (:func:`study` or :func:`part`).

    Returns
    -------
    str
    """
    lines = [f"{'case':<20}{'max |e| t>=1.5 s':>18}{'|e(8 s)|':>12}{'max |d tau|':>14}"]

    def row(label, f):
        return (
            f"{label:<20}{f['max_error_after_1_5_s'] * 1e3:>15.4f} mm{f['error_at_end']:>12.2e}"
            f"{f.get('max_torque_change', 0.0):>10.4f} N m"
        )

    lines.append(row("exact", figures["exact"]))
    if "paper_set" in figures:
        lines.append(row("paper 3-5 % set", figures["paper_set"]))
    lines += [row(label, f) for label, f in figures.get("one_at_a_time", {}).items()]
    mc = figures.get("monte_carlo")
    if mc:
        lines.append(f"Monte Carlo ({mc['samples']} samples, seed {mc['seed']}): min / median / max")
        for k, d in mc["distribution"].items():
            lines.append(f"  {k:<24}{d['min']:>12.4e}{d['median']:>12.4e}{d['max']:>12.4e}")
    return "\n".join(lines)
