"""What ``mobman sensitivity`` does: the regression, Monte Carlo or global study with its
baseline study, tables, figures and checks.
"""

from pathlib import Path

from mobman.core.outcome import Outcome
from mobman.studies.sensitivity.baseline import (
    BASELINE,
    check_lines,
    compare,
    junit_cases,
    load_baseline,
    write_baseline,
    write_global_baseline,
)
from mobman.studies.sensitivity.study import format_study, part, study

#: The studies a baseline stores: the ones that can be checked against it or stored in it.
BASELINE_METHODS = ("regression", "sobol", "morris")


#: Each method's default sample count (Monte Carlo samples; SALib's N).
DEFAULT_SAMPLES = {"regression": 20, "oat": 20, "monte-carlo": 20, "sobol": 16, "morris": 10}


def baseline_study(method, check=False, update=False, baseline=None, samples=None, seed=1, platform="diff"):
    """What a study against (or into) a baseline runs: ``(baseline path, samples, stored)``,
    ``stored`` the baseline's figures of that study when ``check`` (else None).

    Parameters
    ----------
    method : str
        The study (``"regression"``, ``"sobol"``, ``"morris"``, ...).
    check : bool
        Compare with the baseline.
    update : bool
        Store the result as the baseline.
    baseline : str or path-like, optional
        The baseline file (default: the one the package ships; required with ``update``).
    samples : int, optional
        The samples asked for (default: the method's, or the baseline's with ``check``).
    seed : int
    platform : {"diff", "car"}

    Returns
    -------
    tuple
        ``(path, samples, stored)``.

    Raises
    ------
    ValueError
        ``check`` or ``update`` with a study no baseline stores, ``update`` without a path
        (the packaged baseline changes only on purpose), or ``check`` with other samples or
        seed than the baseline's study.
    """
    if method not in BASELINE_METHODS and (check or update):
        raise ValueError(
            f"--check and --update-baseline work with --method {', '.join(BASELINE_METHODS)} (what a "
            f"baseline stores); --method {method} has no baseline"
        )
    if update and not baseline:
        raise ValueError(
            f"--update-baseline writes where you say: add --baseline FILE (in the checkout the one the package ships is {BASELINE})"
        )
    path = Path(baseline) if baseline else BASELINE
    if not check:
        return path, samples or DEFAULT_SAMPLES[method], None
    doc = load_baseline(path, platform)
    stored = (
        doc.get("figures", {}).get("monte_carlo")
        if method == "regression"
        else doc.get("global", {}).get(method)
    )
    if stored is None:
        what = "figures" if method == "regression" else "indices"
        raise ValueError(f"{path} holds no {method} {what} (store them with --update-baseline)")
    if samples not in (None, stored["samples"]) or seed != stored["seed"]:
        raise ValueError(
            f"--check compares with the baseline's {method} study ({stored['samples']} samples, seed "
            f"{stored['seed']}): leave --samples and --seed out, or use those"
        )
    return path, stored["samples"], (doc if method == "regression" else stored)


def command(
    method,
    out,
    samples=None,
    seed=1,
    check=False,
    update_baseline=False,
    baseline=None,
    second_order=False,
    **run,
):
    """What ``mobman sensitivity`` does: the study of ``method`` (its samples from the baseline
    when checking), its tables and figure, the baseline stored with ``update_baseline``, and with
    ``check`` the comparison with the baseline as lines and JUnit cases.

    Parameters
    ----------
    method : {"regression", "oat", "monte-carlo", "sobol", "morris"}
        The study.
    out : path-like
        The folder of the figure and the JSON.
    samples : int, optional
        Monte Carlo samples or SALib's N (default: the method's, or the baseline's).
    seed : int
        The sampling seed.
    check : bool
        Compare with the baseline.
    update_baseline : bool
        Store the result as the baseline.
    baseline : str or path-like, optional
        The baseline file (default: the one the package ships).
    second_order : bool
        Sobol: also the pairs' second-order indices (a larger design, which no baseline stores).
    **run
        The study's runners and platform: ``jobs``, ``step``, ``fmus``, ``scheduler``,
        ``output``, ``platform``, ``progress``.

    Returns
    -------
    mobman.core.outcome.Outcome
    """
    from mobman.studies import global_sensitivity as gs

    platform = run.get("platform", "diff")
    prefix = "car_" if platform == "car" else ""
    gs.check_second_order(method, second_order)
    if second_order and (check or update_baseline):
        raise ValueError(
            "--second-order makes another design than the baseline's: leave out --check and --update-baseline"
        )
    baseline, samples, stored = baseline_study(
        method, check, update_baseline, baseline, samples, seed, platform
    )
    if method in gs.METHODS:
        figs = gs.study(method, samples=samples, seed=seed, second_order=second_order, **run)
        done = Outcome(
            figs, gs.format_study(figs), [gs.bar_chart(figs, Path(out) / f"{prefix}{method}_indices.png")]
        )
        done.json = Path(out) / f"{prefix}{method}.json"
        bad = gs.compare(figs, stored) if stored is not None else None
    else:
        figs = (
            study(samples=samples, seed=seed, **run)
            if method == "regression"
            else part(method, samples=samples, seed=seed, **run)
        )
        done = Outcome(figs, format_study(figs), json=Path(out) / f"{prefix}sensitivity.json")
        bad = compare(figs, stored) if stored is not None else None
    if update_baseline:
        if method in gs.METHODS:
            write_global_baseline(figs, gs.WHY, baseline, platform)
        else:
            write_baseline(figs, baseline, platform)
        done.updated = baseline
    if bad is not None:
        done.check, done.failed = check_lines(method, bad), bool(bad)
        done.suite = f"mobman sensitivity {method} {platform}"
        done.cases = junit_cases(method, figs, stored, platform)
    return done
