"""How studies scale (``mobman bench --studies N``): runs per minute in this process, on local
dask workers and on an existing cluster, and where one run's time goes in each.

A study here is ``N`` Monte Carlo tasks of the paper's scenario (seed 5), the runs of
``mobman sensitivity --method monte-carlo``. Each record carries the seconds of its parts, timed
where it ran: ``setup`` (reset, parameters, initialization), ``loop`` (the stepping loop),
``summary`` (its figures); what is left of the workers' time is dask's (scheduling, transfer,
the records' way back) and the client's.

"""

import subprocess
import sys
import tempfile
import time

import numpy as np

from mobman.scenario.facts import nominal_parameters
from mobman.studies.cluster import local_cluster, run_tasks, threaded
from mobman.studies.pool import exact_run
from mobman.studies.sensitivity.study import tasks_monte_carlo

#: The seed of the bench's tasks.
SEED = 5


def _scenario(setup):
    """What every study's tasks share: the true parameters and the options (with the exact
    run's torques, computed once)."""
    nominal = nominal_parameters(setup.fmus, setup.platform)
    _, torques = exact_run(setup.fmus, setup.step, setup.platform)
    options = {"step": setup.step, "stop_time": 8.0, "platform": setup.platform, "reference_torques": torques}
    return nominal, options


def _study(setup, scenario, runs, jobs=1, scheduler=None):
    """One timed study: ``(seconds, records)``."""
    tasks = tasks_monte_carlo(runs, SEED, setup.fmus, setup.platform)
    start = time.perf_counter()
    records = run_tasks(tasks, *scenario, jobs=jobs, scheduler=scheduler, fmus=setup.fmus)
    return time.perf_counter() - start, records


def _profile(seconds, records, workers):
    """Runs per minute and the median seconds of a run's parts."""
    ok = [r for r in records.values() if r["status"] == "ok"]
    stages = {k: float(np.median([r["stages"][k] for r in ok])) for k in ("setup", "loop", "summary")}
    busy = sum(r["seconds"] for r in records.values())
    return {
        "workers": workers,
        "runs": len(records),
        "seconds": seconds,
        "runs_per_minute": 60.0 * len(records) / seconds,
        "stages": stages,
        "run": float(np.median([r["seconds"] for r in ok])),
        # The workers' time not spent in runs, per run: dask's share and the client's.
        "outside_runs": max(0.0, (seconds * workers - busy) / len(records)),
    }


def command_seconds(setup, runs, jobs):
    """Wall-clock seconds of the whole command a user runs for the same study,
    ``mobman sensitivity --method monte-carlo --samples RUNS --jobs JOBS``, in a process of its
    own: its start, the exact run, the runs, the summaries and the files it writes.

    Parameters
    ----------
    setup : mobman.scenario.runs.Setup
        The FMUs and platform.
    runs : int
        The samples.
    jobs : int
        The workers.

    Returns
    -------
    float
    """
    with tempfile.TemporaryDirectory(prefix="mobman-bench-") as out:
        command = [sys.executable, "-m", "mobman.cli", "sensitivity", "--method", "monte-carlo"]
        command += ["--samples", str(runs), "--jobs", str(jobs), "--platform", setup.platform, "--out", out]
        command += ["--fmus", str(setup.fmus)] if setup.fmus else []
        start = time.perf_counter()
        subprocess.run(command, check=True, capture_output=True)
        return time.perf_counter() - start


def throughput(setup, runs=400, jobs=(1, 2), scheduler=None):
    """Runs per minute of a study of ``runs`` tasks for each number of local workers in
    ``jobs`` (1: this process, no dask), and on the cluster at ``scheduler`` if given.

    Parameters
    ----------
    setup : mobman.scenario.runs.Setup
        The FMUs, platform and step.
    runs : int
        The tasks of each study.
    jobs : sequence of int
        The numbers of local workers.
    scheduler : str, optional
        The address of a running dask scheduler.

    Returns
    -------
    list of dict
        One per study: ``workers``, ``runs``, ``seconds``, ``runs_per_minute``, the median
        ``stages`` and ``run`` seconds, ``outside_runs`` (seconds per run), and for local
        clusters ``start`` (the cluster's start-up and each worker's first run, paid once by
        a command, not in ``seconds``; 0 on threads) and ``command``, the seconds of the whole
        command for the same study (:func:`command_seconds`).
    """
    out, scenario = [], _scenario(setup)
    for n in jobs:
        start = 0.0
        if n > 1 and not threaded():
            # The cluster started, and each worker's FMUs unpacked and instantiated by a first
            # run: what a command's first study pays once, and its later studies reuse.
            began = time.perf_counter()
            local_cluster(n)
            _study(setup, scenario, n, jobs=n)
            start = time.perf_counter() - began
        seconds, records = _study(setup, scenario, runs, jobs=n)
        whole = command_seconds(setup, runs, n)
        out.append({**_profile(seconds, records, n), "start": start, "where": f"{n} local", "command": whole})
    if scheduler:
        from distributed import Client

        with Client(scheduler, set_as_default=False) as client:
            workers = sum(client.nthreads().values())
        seconds, records = _study(setup, scenario, runs, scheduler=scheduler)
        out.append({**_profile(seconds, records, workers), "start": 0.0, "where": scheduler})
    return out


def format_throughput(studies):
    """The lines ``mobman bench --studies N`` prints.

    Parameters
    ----------
    studies : list of dict
        :func:`throughput`'s result.

    Returns
    -------
    str
    """
    one = next((s for s in studies if s["workers"] == 1 and s["where"] == "1 local"), None)
    lines = [f"studies of {studies[0]['runs']} runs (Monte Carlo, seed {SEED}):"]
    for s in studies:
        ratio = (
            f", {s['runs_per_minute'] / one['runs_per_minute']:.2f}x one worker"
            if one and s is not one
            else ""
        )
        st = s["stages"]
        lines.append(
            f"  {s['where']:>9} ({s['workers']} worker{'s' if s['workers'] > 1 else ''}): {s['seconds']:6.1f} s, "
            f"{s['runs_per_minute']:6.0f} runs/min{ratio}"
            + (f" (cluster start and first runs {s['start']:.1f} s, once)" if s["start"] else "")
        )
        if s.get("command"):
            lines.append(
                f"      the whole command (mobman sensitivity --method monte-carlo --samples {s['runs']} "
                f"--jobs {s['workers']}): {s['command']:6.1f} s, {60.0 * s['runs'] / s['command']:6.0f} runs/min"
            )
        lines.append(
            f"      a run: {s['run'] * 1e3:5.1f} ms = setup {st['setup'] * 1e3:.1f} + loop {st['loop'] * 1e3:.1f}"
            f" + summary {st['summary'] * 1e3:.1f} ms; outside runs {s['outside_runs'] * 1e3:.1f} ms per run"
        )
    return "\n".join(lines)
