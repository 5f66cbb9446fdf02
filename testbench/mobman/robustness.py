"""Robustness of the closed loop to the controller's estimate errors: the worst case over a box,
the margin where the specification breaks, and the frozen-time error dynamics (``mobman
robustness``).

Sampling cannot say how bad an error set within ±5 % can be: the largest of N random samples
lies below the worst case by an amount nobody knows. Here the box ``|delta_i| <= box`` (relative
errors of the 13 estimates of the differential drive, 14 of the car) is searched:

1. every vertex (``2**13`` or ``2**14`` runs), then a bounded local search (SciPy's L-BFGS-B,
   gradients from one batch of forward differences pointing into the box) from the worst
   vertices and from the best of as many uniform random points (the Monte Carlo comparison),
   so that a maximum on a face or inside the box is found too;
2. the margin ``rho``: the largest radius whose worst case keeps the specification (the errors
   converge, ``|e(8 s)| <= end_error``, and the largest error after 1.5 s is within
   ``max_error``), to ``tolerance``; what breaks it just above is reported with the criterion
   it breaks;
3. the frozen-time eigenvalues of the error dynamics along the motion with the worst estimate
   (:func:`mobman.linearize.frozen_time`), against the design's.

Every run is one task of :mod:`mobman.studies` (in this process, on a local dask cluster or on
an existing one; with a resumable JSON-lines output), labelled by its content, so a point is run
once whatever part of the search asks for it, and a rerun with the same output runs nothing
again.
"""

import hashlib
import inspect
import itertools
import json
import sys
import time
from pathlib import Path

import numpy as np

from mobman._docstrings import FMUS, PLATFORM, STUDY_RESULT, parameters
from mobman.fmu import find_fmus
from mobman.outcome import Outcome
from mobman.scenario import parameter_error_set, parameter_names
from mobman.sensitivity import BASELINE, band, exact_run, nominal_parameters
from mobman.studies import FIGURES, hold, local_runner, read_output, release, run_tasks

#: The paper's specification: the largest error after 1.5 s (m) and the error at 8 s (m).
MAX_ERROR = 0.01
END_ERROR = 1e-5
#: The arguments every search takes (appended to each one's Parameters).
SEARCH = """\
evaluator : Evaluator
    The runs.
names : sequence of str
    The estimates that vary.
box : float
    The half-width of the box (relative: 0.05 is ±5 %).
"""
#: The criteria, by the figure each bounds.
CRITERIA = {"max_error_after_1_5_s": "max_error", "error_at_end": "end_error"}


def vertices(names, box):
    """Every corner of the box: each estimate off by ``-box`` or ``+box``.

    Parameters
    ----------
    names : sequence of str
        The estimates that vary.
    box : float
        The half-width (relative: 0.05 is ±5 %).

    Returns
    -------
    list of dict
        ``2**len(names)`` error sets ``{name: error}``.
    """
    return [
        dict(zip(names, signs, strict=True)) for signs in itertools.product((-box, box), repeat=len(names))
    ]


def uniform_points(names, box, samples, seed):
    """``samples`` error sets drawn uniformly from the box (NumPy's generator of ``seed``).

    Parameters
    ----------
    names : sequence of str
    box : float
    samples : int
    seed : int

    Returns
    -------
    list of dict
    """
    rng = np.random.default_rng(seed)
    draws = rng.uniform(-box, box, size=(samples, len(names)))
    return [dict(zip(names, map(float, row), strict=True)) for row in draws]


def label(errors, context=""):
    """A run's label from its content: the same error set (of the same ``context``: platform
    and step) always gets the same label, another one another label.

    Parameters
    ----------
    errors : dict
        ``{name: relative error}``.
    context : str
        What else the run depends on.

    Returns
    -------
    str
    """
    key = ";".join(f"{name}={float(value)!r}" for name, value in sorted(errors.items()) if value != 0.0)
    return "point " + hashlib.sha256(f"{context}|{key}".encode()).hexdigest()[:20]


class Evaluator:
    """The runs of a search: each error set run once, on the studies' runners.

    Parameters
    ----------
    names : sequence of str
        Every estimate of the platform (the keys of every reported error set).
    nominal : dict
        The true parameters.
    options : dict
        The runs' options (:func:`mobman.studies.run_tasks`).
    jobs, scheduler, output, progress, fmus
        As for :func:`mobman.studies.run_tasks`.
    """

    def __init__(
        self, names, nominal, options, jobs=1, scheduler=None, output=None, progress=None, fmus=None
    ):
        self.names, self.nominal, self.options = tuple(names), nominal, options
        self.jobs, self.scheduler, self.output = jobs, scheduler, output
        self.progress, self.fmus = progress, fmus
        self.context = f"{options.get('platform', 'diff')} h={options.get('step', 1e-3)!r}"
        self.records = {r["label"]: r for r in read_output(output) if "label" in r} if output else {}
        self.runner = local_runner(fmus, options) if scheduler is None and jobs <= 1 else None
        if scheduler:
            hold(scheduler)  # one connection for the search's many small batches
        self.runs = 0

    def full(self, errors):
        """``errors`` with every estimate named (0 for those that do not vary).

        Parameters
        ----------
        errors : dict
            Relative errors of some estimates, by name.

        Returns
        -------
        dict
        """
        return {name: float(errors.get(name, 0.0)) for name in self.names}

    def run(self, points, progress=False):
        """The records of ``points`` (error sets), in order; new ones are run as one batch.

        Parameters
        ----------
        points : list of dict
        progress : bool
            Show the study's progress bar for this batch.

        Returns
        -------
        list of dict
        """
        keys = [label(self.full(point), self.context) for point in points]
        tasks = {}
        for key, point in zip(keys, points, strict=True):
            tasks.setdefault(key, self.full(point))
        todo = [(key, errors) for key, errors in tasks.items() if key not in self.records]
        if todo:
            self.runs += len(todo)
            done = run_tasks(
                todo,
                self.nominal,
                self.options,
                self.jobs,
                self.scheduler,
                self.output,
                self.progress if progress else None,
                self.fmus,
                resume=False,
                runner=self.runner,
            )
            self.records.update(done)
        return [self.records[key] for key in keys]

    def close(self):
        """Frees this process's instances, or the connection to the existing cluster."""
        if self.runner is not None:
            self.runner.close()
        if self.scheduler:
            release(self.scheduler)


def figure_value(record, name):
    """A figure of a record, ``inf`` for a run that failed (worse than any value) or a NaN.

    Parameters
    ----------
    record : dict
    name : str

    Returns
    -------
    float
    """
    if record["status"] != "ok":
        return float("inf")
    value = record["figures"].get(name)
    return float("inf") if value is None or not np.isfinite(value) else float(value)


def violation(record, max_error=MAX_ERROR, end_error=END_ERROR):
    """How far a run is from breaking the specification: ``(score, criterion)``, the score the
    larger of each figure over its bound (above 1: broken), the criterion of the larger.

    Parameters
    ----------
    record : dict
    max_error, end_error : float
        The bounds (m).

    Returns
    -------
    tuple
        ``(score, criterion)``; a failed run scores ``inf`` with the criterion ``"run failed"``.
    """
    if record["status"] != "ok":
        return float("inf"), "run failed"
    bounds = {"max_error_after_1_5_s": max_error, "error_at_end": end_error}
    scores = {name: figure_value(record, name) / bound for name, bound in bounds.items()}
    worst = max(scores, key=scores.get)
    return scores[worst], worst


def _ascend(evaluator, objective, start, names, box, maxiter=8):
    """A bounded local search for the largest ``objective(record)`` from the error set
    ``start``: L-BFGS-B on the varying estimates within ``[-box, box]``, its gradient from one
    batch of forward differences, each pointing into the box. Returns the best ``(value,
    errors)`` it ran."""
    from scipy.optimize import minimize

    x0 = np.array([start[n] for n in names], dtype=float)
    best, scale = [-np.inf, dict(start)], []
    h = box * 1e-2

    def fun(x):
        x = np.clip(x, -box, box)
        steps = np.where(x + h <= box, h, -h)
        points = [x, *(x + np.diag(steps))]  # the point, then one step along each axis
        values = [objective(r) for r in evaluator.run([dict(zip(names, p, strict=True)) for p in points])]
        for p, v in zip(points, values, strict=True):
            if v > best[0]:
                best[:] = [v, dict(zip(names, map(float, p), strict=True))]
        if not np.all(np.isfinite(values)):
            raise _Unbounded
        if not scale:  # the figures span 1e-10 m to 1 N m: relative to the start's value
            scale.append(abs(values[0]) or 1.0)
        return -values[0] / scale[0], -(np.array(values[1:]) - values[0]) / steps / scale[0]

    try:
        minimize(
            fun, x0, jac=True, method="L-BFGS-B", bounds=[(-box, box)] * len(x0), options={"maxiter": maxiter}
        )
    except _Unbounded:
        pass
    return best[0], evaluator.full(best[1])


class _Unbounded(Exception):
    """A run failed or gave no finite figure: nothing is worse, the search stops there."""


def _top(points, values, count):
    order = np.argsort(values, kind="stable")[::-1]
    return [points[i] for i in order[:count]]


@parameters(SEARCH)
def search(evaluator, names, box, objective, starts=3, extra=(), progress=False):
    """The largest ``objective`` over the box: every vertex, then :func:`_ascend` from the
    ``starts`` worst vertices and from each error set of ``extra``.

    Parameters
    ----------
    objective : callable
        ``record -> float``, to be made as large as possible.
    starts : int
        How many of the worst vertices start a local search.
    extra : sequence of dict
        More starting points (inside the box).
    progress : bool
        Show the vertices' progress bar.

    Returns
    -------
    dict
        ``value`` and ``errors`` of the worst point, ``vertex_value`` (the worst vertex's),
        ``vertices`` (how many) and ``seconds`` (of the vertices' runs and of the local
        searches).
    """
    clock = time.perf_counter()
    corners = vertices(names, box)
    values = [objective(r) for r in evaluator.run(corners, progress)]
    best_value, best = max(values), evaluator.full(corners[int(np.argmax(values))])
    vertex_value, seconds = best_value, {"vertices": time.perf_counter() - clock}
    clock = time.perf_counter()
    for start in [*_top(corners, values, starts), *extra]:
        if not np.isfinite(best_value):
            break
        value, errors = _ascend(evaluator, objective, evaluator.full(start), names, box)
        if value > best_value:
            best_value, best = value, errors
    seconds["local_search"] = time.perf_counter() - clock
    return {
        "value": best_value,
        "errors": best,
        "vertex_value": vertex_value,
        "vertices": len(corners),
        "seconds": seconds,
    }


def _json_number(value):
    return float(value) if np.isfinite(value) else None


@parameters(SEARCH)
def worst_case(evaluator, names, box, samples, seed, starts=3, seconds=None):
    """Each figure's worst case over the box and the largest of ``samples`` uniform points.

    Parameters
    ----------
    samples : int
        Uniform random points (the Monte Carlo comparison).
    seed : int
    starts : int
        Worst vertices that start a local search.
    seconds : dict, optional
        Where the seconds of each part (``monte_carlo``, ``vertices``, ``local_search``) are
        added.

    Returns
    -------
    dict
        ``{figure: {"worst": {"value", "errors"}, "worst_vertex", "vertices",
        "monte_carlo_max", "monte_carlo_samples", "monte_carlo_errors"}}``.
    """
    seconds = {} if seconds is None else seconds
    clock = time.perf_counter()
    uniform = uniform_points(names, box, samples, seed) if samples else []
    sampled = evaluator.run(uniform, progress=True) if uniform else []
    seconds["monte_carlo"] = seconds.get("monte_carlo", 0.0) + time.perf_counter() - clock
    out = {}
    for name in FIGURES:

        def objective(record, name=name):
            return figure_value(record, name)

        mc = [objective(r) for r in sampled]
        extra = _top(uniform, mc, 1) if mc else []
        found = search(evaluator, names, box, objective, starts, extra, progress=name == FIGURES[0])
        for part, spent in found["seconds"].items():
            seconds[part] = seconds.get(part, 0.0) + spent
        out[name] = {
            "worst": {"value": _json_number(found["value"]), "errors": found["errors"]},
            "worst_vertex": _json_number(found["vertex_value"]),
            "vertices": found["vertices"],
            "monte_carlo_max": _json_number(max(mc)) if mc else None,
            "monte_carlo_samples": len(mc),
            "monte_carlo_errors": evaluator.full(extra[0]) if extra else None,
        }
    return out


def _scaled(errors, radius):
    """``errors`` stretched so that the largest is ``radius``."""
    top = max(abs(v) for v in errors.values())
    return {k: v * radius / top for k, v in errors.items()}


def margin(
    evaluator, names, max_error=MAX_ERROR, end_error=END_ERROR, tolerance=1e-3, start=0.05, cap=0.5, starts=3
):
    """The largest radius ``rho`` whose worst case keeps the specification, to ``tolerance``.

    A radius *holds* when the worst-case search (:func:`search` of :func:`violation`'s score)
    finds no point breaking the specification; it is *broken* by any point that does. From the
    first radius searched (``start``) the breaking point's direction is followed outwards
    (``start`` times 1.25, 1.25**2, ... up to ``cap``) and then bisected to ``tolerance``
    (single runs); the radius ``tolerance`` below the break is searched in full: if it holds
    it is ``rho``, else its breaking point gives a new direction and the same is done again.

    Parameters
    ----------
    evaluator : Evaluator
    names : sequence of str
        The estimates that vary.
    max_error, end_error : float
        The specification's bounds (m).
    tolerance : float
        The width of the final bracket (relative error: 1e-3 is 0.1 %).
    start : float
        The first radius searched.
    cap : float
        The largest radius tried; ``rho`` is reported as ``cap`` when nothing breaks there.
    starts : int
        Worst vertices that start each local search.

    Returns
    -------
    dict
        ``rho``, ``max_error``, ``end_error``, ``tolerance``, ``broken_by`` (``errors``,
        ``criterion``, ``radius``, ``figures``; None when nothing broke up to ``cap``) and
        ``searches`` (each full search: ``radius``, ``holds``, ``score``).
    """

    def score(record):
        return violation(record, max_error, end_error)[0]

    def breaks(errors):
        return score(evaluator.run([errors])[0]) > 1.0

    searches, lo, hi, direction, witness, radius = [], 0.0, None, None, None, start
    while True:
        found = search(evaluator, names, radius, score, starts)
        holds = found["value"] <= 1.0
        searches.append({"radius": radius, "holds": bool(holds), "score": _json_number(found["value"])})
        if holds and hi is not None:
            # The radius a tolerance below a break holds: the bracket is as narrow as asked.
            return _margin_result(radius, witness, evaluator, max_error, end_error, tolerance, searches)
        below = lo
        if not holds:
            hi, direction, witness = radius, found["errors"], found["errors"]
        else:
            lo = below = radius
            # Outwards along the worst point's direction until something breaks.
            t = radius
            while hi is None and t < cap:
                t = min(cap, t * 1.25)
                if breaks(_scaled(found["errors"], t)):
                    hi, direction, witness = t, found["errors"], _scaled(found["errors"], t)
                else:
                    below = t
            if hi is None:
                if radius >= cap:
                    return _margin_result(cap, None, evaluator, max_error, end_error, tolerance, searches)
                radius = cap
                continue
        # The break along the direction, bisected to half the tolerance.
        while hi - below > tolerance / 2:
            mid = (hi + below) / 2
            if breaks(_scaled(direction, mid)):
                hi, witness = mid, _scaled(direction, mid)
            else:
                below = mid
        if hi - lo <= tolerance:
            return _margin_result(lo, witness, evaluator, max_error, end_error, tolerance, searches)
        radius = hi - tolerance


def _margin_result(rho, breaking, evaluator, max_error, end_error, tolerance, searches):
    broken = None
    if breaking is not None:
        record = evaluator.run([breaking])[0]
        broken = {
            "errors": evaluator.full(breaking),
            "criterion": violation(record, max_error, end_error)[1],
            "radius": max(abs(v) for v in breaking.values()),
            "figures": record.get("figures"),
        }
    return {
        "rho": rho,
        "max_error": max_error,
        "end_error": end_error,
        "tolerance": tolerance,
        "broken_by": broken,
        "searches": searches,
    }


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
        exact estimates, ``design_max_real``), ``exact``, ``varying``, ``runs`` and ``seconds``
        of each part.
    """
    from mobman.linearize import frozen_time, require_fmi2
    from mobman.poles import default_gains

    names = parameter_names(fmus, platform)
    varying = tuple(names if varying is None else varying)
    unknown = sorted(set(varying) - set(names))
    if unknown:
        raise ValueError(
            f"no estimate named {', '.join(unknown)} on the {platform} platform (it has {', '.join(names)})"
        )
    samples = 2 ** len(varying) if samples is None else samples
    paths = fmus if isinstance(fmus, dict) else find_fmus(fmus, platform=platform)
    require_fmi2(paths)  # the frozen-time part linearizes the FMI 2.0 editions
    exact_figs, torques = exact_run(fmus, step, platform)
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
        runs = {"worst_case": evaluator.runs}
        found = None
        if with_margin:
            clock = time.perf_counter()
            say(
                f"margin: the largest radius that keeps |e(8 s)| <= {end_error:g} m and max |e| after 1.5 s <= {max_error:g} m\n"
            )
            found = margin(evaluator, varying, max_error, end_error, tolerance, start=box)
            seconds["margin"] = time.perf_counter() - clock
            runs["margin"] = evaluator.runs - runs["worst_case"]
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
        "seconds": seconds,
    }


# ---- the baseline and its check -------------------------------------------------------------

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
    doc = json.loads(Path(path or BASELINE).read_text())
    stored = doc.get("robustness", {}).get(platform)
    if stored is None:
        raise ValueError(
            f"{path or BASELINE} holds no {platform} robustness study (store one with --update-baseline)"
        )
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
    doc = json.loads(path.read_text()) if path.exists() else {}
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
    list of mobman.junit.Case
    """
    from mobman.junit import Case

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
    secs, runs = result["seconds"], result["runs"]
    n_vertices, n_mc = first["vertices"], first["monte_carlo_samples"]
    local = runs["worst_case"] - n_vertices - n_mc
    line = (
        f"time: {n_vertices} vertices {secs['vertices']:.1f} s, local searches ({local} runs) "
        f"{secs['local_search']:.1f} s, {n_mc} uniform points {secs['monte_carlo']:.1f} s"
    )
    if "margin" in secs:
        line += f"; margin ({runs['margin']} runs) {secs['margin']:.1f} s"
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
    from mobman.scenario import paper_relative_errors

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
    (:func:`mobman.figures.fig_robustness`) into ``out/robustness.png`` (``car_robustness.png``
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
    from mobman.figures import fig_robustness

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
    mobman.outcome.Outcome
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
