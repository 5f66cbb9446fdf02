"""One process's runs of a study: :class:`Runner` (the three FMUs loaded once, task after task
on the same instances, reset between them), one task's record, and the exact run the torque
changes are measured against.

A *task* is ``(label, relative errors by parameter name)``: one run of the paper's scenario with
the controller's estimates off by those errors. Every way of running tasks gives the same
figures bit for bit, because a run depends only on its task: the instances are reset
(``fmi2Reset``/``fmi3Reset``) and initialized anew for each one.
"""

import os
import socket
import time

from mobman.core.docstrings import FMUS, PLATFORM, parameters
from mobman.core.memory import refuse_unless_fits
from mobman.fmi.status import FmuError
from mobman.scenario.facts import parameter_error_set
from mobman.scenario.master import ROLES, ClosedLoop
from mobman.scenario.result import summarize


class Runner:
    """The closed loop's three instances, loaded once and reset for every run.

    Parameters
    ----------
    fmus : path-like or dict, optional
        Where the FMUs are (as for :class:`mobman.scenario.master.ClosedLoop`).
    step : float
        Communication step (s).
    fmi_version : {2, 3}
        The edition, when ``fmus`` is a directory or left out.
    platform : {"diff", "car"}
        The differential drive or the car-like closed loop (spec §8).
    """

    def __init__(self, fmus=None, step=1e-3, fmi_version=2, platform="diff"):
        self.loop = ClosedLoop(fmus=fmus, step=step, fmi_version=fmi_version, platform=platform)
        self.instances = None
        self.used = False
        self.overhead = []  # seconds outside the stepping loop, per run (reset + initialize)

    def load(self):
        """Instantiates the FMUs now, if not yet (else the first run does)."""
        if self.instances is None:
            self.instances = self.loop.instantiate()
            self.used = False

    def run(self, parameters, stop_time=8.0):
        """One run from 0 to ``stop_time`` with ``parameters`` (``{role: {name: value}}``).

        Parameters
        ----------
        parameters : dict
            ``{role: {name: value}}`` set on top of the scenario.
        stop_time : float
            The end of the run (s).

        Returns
        -------
        mobman.scenario.result.Result
        """
        self.load()
        start = time.perf_counter()
        if self.used:
            for fmu in self.instances.values():
                fmu.reset()
        self.used = True
        planned = self.loop.parameters["trajectory"]["platform"]
        self.loop.parameters = {role: dict(parameters.get(role, {})) for role in ROLES}
        self.loop.parameters["trajectory"].setdefault("platform", planned)
        self.loop.initialize(self.instances, stop_time)
        self.overhead.append(time.perf_counter() - start)
        try:
            return self.loop.run(stop_time, fmus=self.instances)
        except FmuError:
            # An instance may be past Reset (Fatal): the next run starts from new ones.
            self.close()
            raise

    def close(self):
        """Frees the instances (a later run loads them again)."""
        if self.instances is not None:
            for fmu in self.instances.values():
                fmu.free()
            self.instances = None


#: What one run holds in a study (measured, 2026-12-24): its task, about 1 KiB (13 relative
#: errors by name), and its record, about 2.5 KiB (the errors again, the figures, the stage
#: times), doubled for their copies on the way to and from a worker.
RUN_BYTES = 8 << 10


def refuse_unless_runs_fit(samples, per_sample, what, extra=0):
    """That a study of ``samples * per_sample + extra`` runs fits in the free memory, before its
    design is drawn (a :class:`mobman.core.memory.TooLarge` naming the largest ``--samples``).

    Parameters
    ----------
    samples : int
        The ``--samples`` asked for.
    per_sample : int
        Runs per sample (Sobol: ``k + 2``, Morris: ``k + 1``, Monte Carlo: 1).
    what : str
        The request, for the message (``"--method sobol --samples 1e+09"``).
    extra : int
        Runs besides the samples' (the vertices of a robustness search).
    """
    runs = samples * per_sample + extra

    def largest(n):
        return f"--samples {max((n - extra) // per_sample, 0)} is the largest that fits"

    refuse_unless_fits(runs, RUN_BYTES + 8 * per_sample, f"{what} ({runs:.3g} runs)", largest)


def run_task(runner, task, nominal, options):
    """One task on ``runner``: a record ``{label, errors, status, figures | error, seconds,
    stages, worker}``; ``stages`` are the seconds of its parts: ``setup`` (reset, parameters,
    initialization), ``loop`` (the stepping loop) and ``summary`` (the figures).

    Parameters
    ----------
    runner : Runner
        The reused instances that run it.
    task : (str, dict)
        ``(label, {parameter: relative error})``.
    nominal : dict
        The true parameters the estimates are off from.
    options : dict
        ``stop_time``, ``reference_torques``, ``step``, ...

    Returns
    -------
    dict
    """
    label, errors = task
    start = time.perf_counter()
    record = {"label": label, "errors": dict(errors)}
    try:
        parameters = {"controller": parameter_error_set(nominal, errors)}
        result = runner.run(parameters, options.get("stop_time", 8.0))
        summary = time.perf_counter()
        record["status"] = "ok"
        record["figures"] = summarize(result, options.get("reference_torques"))
        record["stages"] = {
            "setup": runner.overhead[-1],
            "loop": result.timing["loop"],
            "summary": time.perf_counter() - summary,
        }
    except (FmuError, ValueError) as exc:
        record["status"] = "failed"
        record["error"] = str(exc)
    record["seconds"] = time.perf_counter() - start
    record["worker"] = f"{socket.gethostname()}:{os.getpid()}"
    return record


def local_runner(fmus, options):
    """A :class:`Runner` in this process for ``options``' step, edition and platform.

    Parameters
    ----------
    fmus : str, path-like or dict, optional
        The FMUs (see :func:`mobman.fmi.description.fmu_dir`).
    options : dict
        As for :func:`run_tasks`.

    Returns
    -------
    Runner
    """
    return Runner(
        fmus=fmus,
        step=options.get("step", 1e-3),
        fmi_version=options.get("fmi_version", 2),
        platform=options.get("platform", "diff"),
    )


@parameters(FMUS, PLATFORM)
def exact_run(fmus=None, step=1e-3, platform="diff", runner=None):
    """The exact-parameter run's figures and torques (what the torque changes are against).

    Parameters
    ----------
    step : float
        The communication step (s).
    runner : Runner, optional
        Instances to run on (reset first; the same bits as new ones), instead of new ones.

    Returns
    -------
    figures : dict
        As :func:`mobman.scenario.result.summarize` gives them.
    torques : numpy.ndarray
        The exact run's torques, shape ``(n, 4)``.
    """
    exact = (
        runner.run({}, 8.0)
        if runner is not None
        else ClosedLoop(fmus=fmus, step=step, platform=platform).run(8.0)
    )
    torques = exact.torques()
    return summarize(exact, torques), torques
