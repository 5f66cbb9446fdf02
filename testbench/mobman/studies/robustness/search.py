"""The worst case of the closed loop over a box of estimate errors (``mobman robustness``).

Sampling cannot say how bad an error set within ±5 % can be: the largest of N random samples
lies below the worst case by an amount nobody knows. Here the box ``|delta_i| <= box`` (relative
errors of the 13 estimates of the differential drive, 14 of the car) is searched: every vertex
(``2**13`` or ``2**14`` runs), then a bounded local search (SciPy's L-BFGS-B, gradients from
one batch of forward differences pointing into the box) from the worst vertices and from the
best of as many uniform random points (the Monte Carlo comparison), so that a maximum on a face
or inside the box is found too.

Every run is one task of :mod:`mobman.studies` (in this process, on a local dask cluster or on
an existing one; with a resumable JSON-lines output), labelled by its content, so a point is run
once whatever part of the search asks for it, and a rerun with the same output runs nothing
again.
"""

import hashlib
import itertools
import time

import numpy as np

from mobman.core.docstrings import parameters
from mobman.scenario.result import FIGURES
from mobman.studies.cluster import hold, release, run_tasks
from mobman.studies.output import read_output
from mobman.studies.runner import local_runner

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
        The runs' options (:func:`mobman.studies.cluster.run_tasks`).
    jobs, scheduler, output, progress, fmus
        As for :func:`mobman.studies.cluster.run_tasks`.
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
        # Runs made here, and the distinct points asked for (some may come from ``output``).
        self.runs, self._asked = 0, set()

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
        self._asked.update(tasks)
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

    @property
    def evaluated(self):
        """The distinct points evaluated so far: the runs made plus those read from the output."""
        return len(self._asked)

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
