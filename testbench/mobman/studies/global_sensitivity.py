"""Global sensitivity of the closed loop to the controller's 13 parameter estimates (spec §6):
which estimate drives the spread, over the whole ±5 % box rather than one parameter at a time.

- Sobol first-order and total indices with their confidence intervals (SALib: Saltelli's
  scheme, ``N (D + 2)`` runs for ``D = 13`` parameters), for the largest error after 1.5 s and
  the largest torque change against the exact run; with ``second_order``, also the indices of
  every pair of parameters (what two estimates do together beyond what each does alone), from
  Saltelli's larger design of ``N (2 D + 2)`` runs.
- Morris screening (``N (D + 1)`` runs), the cheap first look: ``mu*`` (mean absolute
  elementary effect) and ``sigma`` (its spread: nonlinearity or interaction).

The runs are tasks of :mod:`mobman.studies`, so they run in-process, on a local dask cluster or
on an existing one, with results kept as they arrive.

"""

import numpy as np

from mobman.core.docstrings import STUDY_RESULT, parameters
from mobman.scenario.facts import nominal_parameters, parameter_names
from mobman.studies.cluster import exact_run, figures, run_tasks
from mobman.studies.runner import refuse_unless_runs_fit

#: The half-width of the box of relative errors.
BOX = 0.05


#: The figures the indices are computed for.
OUTPUTS = ("max_error_after_1_5_s", "max_torque_change")


#: How the figures read on a chart.
TITLES = {"max_error_after_1_5_s": "largest error after 1.5 s", "max_torque_change": "largest torque change"}


#: Morris grid levels.
LEVELS = 4


#: How many pairs a second-order table prints (the JSON holds every pair).
PAIRS_SHOWN = 5


def problem(names):
    """SALib's problem: every relative error in ``[-BOX, BOX]``.

    Parameters
    ----------
    names : sequence of str
        The parameters.

    Returns
    -------
    dict
    """
    return {"num_vars": len(names), "names": list(names), "bounds": [[-BOX, BOX]] * len(names)}


def sample(method, samples, seed, names, second_order=False):
    """The design's points (rows of relative errors).

    Parameters
    ----------
    method : {"sobol", "morris"}
    samples : int
        SALib's ``N`` (Sobol: ``N (k + 2)`` rows, ``N (2 k + 2)`` with ``second_order``;
        Morris: ``N (k + 1)``).
    seed : int
    names : sequence of str
    second_order : bool
        Sobol: the design that also gives the pairs' indices.

    Returns
    -------
    numpy.ndarray
        Shape ``(rows, len(names))``.
    """
    from SALib.sample import morris as morris_sample
    from SALib.sample import sobol as sobol_sample

    k = len(names)
    per_sample = {"sobol": 2 * k + 2 if second_order else k + 2, "morris": k + 1}.get(method, 1)
    refuse_unless_runs_fit(samples, per_sample, f"--method {method} --samples {samples}")
    if method == "sobol":
        return sobol_sample.sample(problem(names), samples, calc_second_order=second_order, seed=seed)
    if method == "morris":
        return morris_sample.sample(problem(names), samples, num_levels=LEVELS, seed=seed)
    raise ValueError(f"unknown global method {method!r} (sobol or morris)")


def analyze(method, x, y, seed, names, second_order=False):
    """The indices of one output ``y`` (one value per row of ``x``), by parameter, and with
    ``second_order`` by pair of parameters.

    Parameters
    ----------
    method : {"sobol", "morris"}
    x : numpy.ndarray
        The design (:func:`sample`).
    y : numpy.ndarray
        One output per row of ``x``.
    seed : int
    names : sequence of str
    second_order : bool
        Sobol, on a design made with it: also the pairs' indices.

    Returns
    -------
    tuple of dict
        ``{parameter: {index: value}}`` and ``{"a b": {"S2": value, "S2_conf": value}}`` (every
        pair ``a`` before ``b`` in ``names``; empty without ``second_order``).
    """
    from SALib.analyze import morris, sobol

    pairs = {}
    if method == "sobol":
        s = sobol.analyze(problem(names), y, calc_second_order=second_order, seed=seed)
        keys = ("S1", "S1_conf", "ST", "ST_conf")
        if second_order:
            pairs = {
                f"{a} {b}": {"S2": float(s["S2"][i, j]), "S2_conf": float(s["S2_conf"][i, j])}
                for i, a in enumerate(names)
                for j, b in enumerate(names)
                if i < j
            }
    else:
        s = morris.analyze(problem(names), x, y, num_levels=LEVELS, seed=seed)
        keys = ("mu_star", "mu_star_conf", "sigma")
    return {name: {k: float(s[k][i]) for k in keys} for i, name in enumerate(names)}, pairs


#: The global methods.
METHODS = ("sobol", "morris")


def check_second_order(method, second_order):
    """Refuses ``second_order`` for a study that has no such design (all but Sobol's).

    Parameters
    ----------
    method : str
        Any study of ``mobman sensitivity``.
    second_order : bool

    Raises
    ------
    ValueError
        ``second_order`` with another method than ``"sobol"``.
    """
    if second_order and method != "sobol":
        raise ValueError(f"--second-order is a Sobol design's (--method sobol), not {method}'s")


def study(
    method="sobol",
    samples=16,
    seed=1,
    jobs=1,
    step=1e-3,
    fmus=None,
    progress=None,
    scheduler=None,
    output=None,
    platform="diff",
    second_order=False,
):
    """Runs a Sobol or Morris design over the ±5 % box of the controller's estimates.

    Parameters
    ----------
    method : {"sobol", "morris"}
        Sobol first-order and total indices, or Morris screening.
    samples : int
        SALib's ``N``: a power of 2 for Sobol (Saltelli's scheme balances then; ``N (k + 2)``
        runs), Morris trajectories (``N (k + 1)`` runs).
    seed : int
        The sampling and bootstrap seed.
    jobs, step, fmus, progress, scheduler, output
        As for :func:`mobman.studies.sensitivity.study.study`.
    platform : {"diff", "car"}
        The differential drive's 13 estimates, or the car-like loop's 14.
    second_order : bool
        Sobol: also the second-order indices of every pair (``N (2 k + 2)`` runs).

    Returns
    -------
    dict
        ``{method, samples, seed, runs, indices: {output: {name: ...}}}``, with
        ``second_order`` also ``pairs: {output: {"a b": {S2, S2_conf}}}``.
    """
    check_second_order(method, second_order)
    names = parameter_names(fmus, platform)
    x = sample(method, samples, seed, names, second_order)
    _, torques = exact_run(fmus, step, platform, jobs, scheduler)
    options = {"step": step, "reference_torques": torques, "stop_time": 8.0, "platform": platform}
    tasks = [(f"{method} {i}", dict(zip(names, map(float, row), strict=True))) for i, row in enumerate(x)]
    if progress:
        progress.write(f"{method}: {len(tasks)} runs (N = {samples}, {len(names)} parameters, seed {seed})\n")
    done = figures(
        run_tasks(tasks, nominal_parameters(fmus, platform), options, jobs, scheduler, output, progress, fmus)
    )
    indices, pairs = {}, {}
    for out in OUTPUTS:
        y = np.array([done[label][out] for label, _ in tasks])
        indices[out], pairs[out] = analyze(method, x, y, seed, names, second_order)
    result = {"method": method, "samples": samples, "seed": seed, "runs": len(tasks), "indices": indices}
    if second_order:
        result["pairs"] = pairs
    return result


#: The indices a baseline check compares, each with the key of its confidence half-width.
CHECKED = {"sobol": (("S1", "S1_conf"), ("ST", "ST_conf")), "morris": (("mu_star", "mu_star_conf"),)}


#: Why the bands are what they are (stored with the baseline).
WHY = (
    "The indices are estimates from a finite sample; their 95 % bootstrap intervals say how far "
    "another sample of the same size could put them. The same seed gives the same sample and the "
    "same indices, so a check passes exactly; a change of the model, the controller or the "
    "planner that moves an index by less than the two intervals together cannot be told from "
    "sampling noise and passes, one that moves it by more fails. The figures the indices come "
    "from are checked much more tightly by the regression study."
)


@parameters(STUDY_RESULT)
def checks(result, reference):
    """Every index the baseline holds against its band (``|value - baseline| <= conf +
    baseline conf``).

    Parameters
    ----------
    reference : dict
        The baseline's result of the same study.

    Returns
    -------
    list of tuple
        ``(output, parameter, index, value, baseline value, band, within)``.
    """
    out = []
    for output, table in reference["indices"].items():
        for name, ref in table.items():
            cur = result["indices"][output][name]
            for key, conf in CHECKED[reference["method"]]:
                band = cur[conf] + ref[conf] + 1e-12
                out.append((output, name, key, cur[key], ref[key], band, abs(cur[key] - ref[key]) <= band))
    return out


def compare(result, reference):
    """The indices :func:`checks` finds outside their band: ``(output, parameter, index, value,
    baseline value)``.

    Parameters
    ----------
    result, reference
        As for :func:`checks`.

    Returns
    -------
    list of tuple
    """
    return [c[:5] for c in checks(result, reference) if not c[6]]


@parameters(STUDY_RESULT)
def ranking(result, output, key=None):
    """Parameter names by decreasing index (total ``ST`` for Sobol, ``mu_star`` for Morris).

    Parameters
    ----------
    output : str
        The figure.
    key : str, optional
        The index (default: ``ST`` or ``mu_star``).

    Returns
    -------
    list of str
    """
    key = key or ("ST" if result["method"] == "sobol" else "mu_star")
    table = result["indices"][output]
    return sorted(table, key=lambda n: -table[n][key])


@parameters(STUDY_RESULT)
def format_study(result):
    """The table ``mobman sensitivity --method sobol|morris`` prints.


    Returns
    -------
    str
    """
    sobol = result["method"] == "sobol"
    head = "S1 (+-95%)     ST (+-95%)" if sobol else "mu* (+-95%)        sigma"
    lines = [f"{result['method']}: {result['runs']} runs, N = {result['samples']}, seed {result['seed']}"]
    for out in OUTPUTS:
        lines.append(f"{out}:   {head}")
        table = result["indices"][out]
        for name in ranking(result, out):
            r = table[name]
            if sobol:
                lines.append(
                    f"  {name:<8}{r['S1']:>8.3f} ({r['S1_conf']:.3f}){r['ST']:>8.3f} ({r['ST_conf']:.3f})"
                )
            else:
                lines.append(f"  {name:<8}{r['mu_star']:>10.3e} ({r['mu_star_conf']:.1e}){r['sigma']:>11.3e}")
    for out, table in result.get("pairs", {}).items():
        lines.append(f"{out}: the {PAIRS_SHOWN} largest second-order indices   S2 (+-95%)")
        for pair in sorted(table, key=lambda k: -table[k]["S2"])[:PAIRS_SHOWN]:
            lines.append(f"  {pair:<17}{table[pair]['S2']:>8.3f} ({table[pair]['S2_conf']:.3f})")
    return "\n".join(lines)


@parameters(STUDY_RESULT)
def bar_chart(result, path):
    """The indices as bars with their confidence intervals, one panel per output.

    Parameters
    ----------
    path : str or path-like
        The PNG to write.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    sobol = result["method"] == "sobol"
    fig, axes = plt.subplots(1, len(OUTPUTS), figsize=(12, 4.5), constrained_layout=True)
    for ax, out in zip(axes, OUTPUTS, strict=True):
        table = result["indices"][out]
        names = list(table)
        x = np.arange(len(names))
        if sobol:
            for shift, key, label in ((-0.2, "S1", "first order S1"), (0.2, "ST", "total ST")):
                ax.bar(
                    x + shift,
                    [table[n][key] for n in names],
                    0.4,
                    yerr=[table[n][f"{key}_conf"] for n in names],
                    capsize=2,
                    label=label,
                )
            ax.set_ylabel("Sobol index")
        else:
            ax.bar(
                x,
                [table[n]["mu_star"] for n in names],
                yerr=[table[n]["mu_star_conf"] for n in names],
                capsize=2,
            )
            ax.set_ylabel("Morris mu* (m or N m per unit relative error)")
        ax.set_xticks(x, names, rotation=60)
        ax.set_title(TITLES[out])
        if sobol:
            ax.legend(loc="upper right")
    fig.suptitle(f"{result['method']} indices, ±{BOX:.0%} box, {result['runs']} runs (95 % intervals)")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
