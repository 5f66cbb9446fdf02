"""The robustness study: the worst case over the box, the margin and the frozen-time
eigenvalues of the error dynamics along the motion with the worst estimate
(:func:`mobman.analysis.transition.frozen_time`), against the design's.
"""

import sys
import time

import numpy as np

from mobman.core.docstrings import FMUS, PLATFORM, parameters
from mobman.fmi.description import find_fmus
from mobman.scenario.facts import nominal_parameters, parameter_error_set, parameter_names
from mobman.scenario.result import FIGURES
from mobman.studies.cluster import exact_run
from mobman.studies.robustness.margin import margin
from mobman.studies.robustness.search import END_ERROR, MAX_ERROR, Evaluator, worst_case
from mobman.studies.runner import refuse_unless_runs_fit


@parameters(FMUS, PLATFORM)
def study(
    platform="diff",
    box=0.05,
    varying=None,
    samples=None,
    seed=1,
    max_error=MAX_ERROR,
    end_error=END_ERROR,
    tolerance=1e-3,
    with_margin=True,
    jobs=1,
    scheduler=None,
    output=None,
    progress=sys.stderr,
    fmus=None,
    step=1e-3,
):
    """The robustness study: each figure's worst case over the box against Monte Carlo, the
    margin and the frozen-time eigenvalues with the worst estimate.

    Parameters
    ----------
    box : float
        The half-width of the box (relative: 0.05 is ±5 %).
    varying : sequence of str, optional
        The estimates that vary (default: all of the platform's); the others stay exact.
    samples : int, optional
        Uniform random points for the comparison (default: as many as the vertices).
    seed : int
        Their seed.
    max_error, end_error : float
        The specification's bounds (m) the margin is taken against.
    tolerance : float
        The margin's precision (relative error).
    with_margin : bool
        Also find the margin (several more worst-case searches).
    jobs : int
        1 runs in this process; more, on a local dask cluster of that many workers.
    scheduler : str, optional
        An existing dask cluster's address, instead of a local one.
    output : path-like, optional
        A JSON-lines file that keeps every run; a rerun with it runs only what is missing.
    progress : file, optional
        Where the lines of what runs and tqdm's bar go (None: silent).
    step : float
        Communication step (s).

    Returns
    -------
    dict
        ``platform``, ``box``, ``figures`` (:func:`worst_case`), ``margin`` (:func:`margin`;
        None without ``with_margin``), ``frozen_time`` (per time ``t``,
        ``max_real`` with the worst estimate of the largest error, ``exact_max_real`` with the
        exact estimates, ``design_max_real``), ``exact``, ``varying``, and of each part
        ``runs`` (made by this call), ``evaluated`` (the distinct points, those read from
        ``output`` included) and ``seconds``.
    """
    from mobman.analysis.design import default_gains
    from mobman.analysis.linearize import require_fmi2
    from mobman.analysis.transition import frozen_time

    names = parameter_names(fmus, platform)
    varying = tuple(names if varying is None else varying)
    unknown = sorted(set(varying) - set(names))
    if unknown:
        raise ValueError(
            f"no estimate named {', '.join(unknown)} on the {platform} platform (it has {', '.join(names)})"
        )
    samples = 2 ** len(varying) if samples is None else samples
    refuse_unless_runs_fit(samples, 1, f"--samples {samples}", extra=2 ** len(varying))
    paths = fmus if isinstance(fmus, dict) else find_fmus(fmus, platform=platform)
    require_fmi2(paths)  # the frozen-time part linearizes the FMI 2.0 editions
    exact_figs, torques = exact_run(fmus, step, platform, jobs, scheduler)
    nominal = nominal_parameters(fmus, platform)
    options = {"step": step, "reference_torques": torques, "stop_time": 8.0, "platform": platform}
    evaluator = Evaluator(names, nominal, options, jobs, scheduler, output, progress, fmus)
    say = progress.write if progress else lambda _line: None
    seconds = {}
    try:
        clock = time.perf_counter()
        say(
            f"worst case over ±{box:g} of {len(varying)} estimates: {2 ** len(varying)} vertices, local searches, {samples} uniform points\n"
        )
        figures = worst_case(evaluator, varying, box, samples, seed, seconds=seconds)
        seconds["worst_case"] = time.perf_counter() - clock
        runs, evaluated = {"worst_case": evaluator.runs}, {"worst_case": evaluator.evaluated}
        found = None
        if with_margin:
            clock = time.perf_counter()
            say(
                f"margin: the largest radius that keeps |e(8 s)| <= {end_error:g} m and max |e| after 1.5 s <= {max_error:g} m\n"
            )
            found = margin(evaluator, varying, max_error, end_error, tolerance, start=box)
            seconds["margin"] = time.perf_counter() - clock
            runs["margin"] = evaluator.runs - runs["worst_case"]
            evaluated["margin"] = evaluator.evaluated - evaluated["worst_case"]
    finally:
        evaluator.close()
    clock = time.perf_counter()
    worst = figures[FIGURES[0]]["worst"]["errors"]
    along = frozen_time(fmus, platform, parameter_error_set(nominal, worst))
    exact_along = frozen_time(fmus, platform, {})
    k_p, k_v = default_gains(paths)
    design = float(np.max(np.roots([1.0, k_v, k_p]).real))
    seconds["frozen_time"] = time.perf_counter() - clock
    return {
        "platform": platform,
        "box": box,
        "varying": list(varying),
        "figures": figures,
        "margin": found,
        "frozen_time": [
            {
                "t": a["t"],
                "max_real": a["max_real"],
                "exact_max_real": e["max_real"],
                "design_max_real": design,
            }
            for a, e in zip(along, exact_along, strict=True)
        ],
        "exact": exact_figs,
        "samples": samples,
        "seed": seed,
        "max_error": max_error,
        "end_error": end_error,
        "tolerance": tolerance,
        "runs": runs,
        "evaluated": evaluated,
        "seconds": seconds,
    }
