"""Running a study's tasks: in this process (``jobs=1``); with ``jobs`` more, on that many
threads of this process when the compiled executor runs the loops (its stepping loop is one C
call, outside the GIL: the runs go on side by side, and nothing starts but the threads), else on
a ``dask.distributed.LocalCluster`` of ``jobs`` worker processes bound to loopback (one per
process, reused by its studies, closed when it ends); or on an existing cluster
(``scheduler="tcp://host:port"``). Every finished run is appended to the output as it arrives
(spec §6).
"""

import atexit
import functools
import logging
import os
import threading

from mobman.core.docstrings import FMUS, PLATFORM, parameters
from mobman.studies import pool
from mobman.studies.output import _bar, _Output, read_output
from mobman.studies.pool import close_idle, give_back, take_runner
from mobman.studies.runner import run_task
from mobman.studies.workers import _bundle_once, batches, remote_batch

#: This process's local clusters and their clients, by the number of workers: started once,
#: reused by every study of the process (a command's several studies, a script's), closed when
#: it ends.
_CLUSTERS = {}


_CLIENTS = {}


def local_cluster(jobs):
    """The ``LocalCluster`` of ``jobs`` single-threaded worker processes, every socket on
    loopback and no dashboard: started at the first call, the same one after (its workers keep
    their unpacked FMUs between studies), closed when the process ends (or by
    :func:`close_clusters`).

    dask's scheduler serves its health and metrics routes over HTTP whatever it is told (the
    server starts in ``Scheduler.__init__``); with no address it takes port 8787 and warns
    "Port 8787 is already in use" when another cluster has it. Port 0 on loopback gives it a
    free port, silently, reachable from this machine only.

    Parameters
    ----------
    jobs : int
        The number of workers.

    Returns
    -------
    dask.distributed.LocalCluster
    """
    cluster = _CLUSTERS.get(jobs)
    if cluster is not None and cluster.status.name == "running":
        return cluster
    import dask
    from distributed import LocalCluster

    _close_at_exit()
    # What a worker would spend beside the runs: glibc trimming its heap at every free (dask's
    # MALLOC_TRIM_THRESHOLD_, which also stops large arrays reusing freed memory: each run's
    # result would come from fresh pages) and the statistical profiler sampling its threads.
    quiet = {
        "distributed.nanny.pre-spawn-environ.MALLOC_TRIM_THRESHOLD_": None,
        "distributed.worker.profile.enabled": False,
    }
    with dask.config.set(quiet):
        cluster = _CLUSTERS[jobs] = LocalCluster(
            n_workers=jobs,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address="127.0.0.1:0",
            scheduler_kwargs={"dashboard": False},
            worker_dashboard_address=None,
            silence_logs=logging.ERROR,
        )
    return cluster


@functools.cache
def _close_at_exit():
    """Registers :func:`close_clusters` to run when the process ends (once)."""
    atexit.register(close_clusters)


def close_clusters():
    """Closes this process's clients (of its local clusters and of existing clusters), its
    local clusters (:func:`local_cluster`) and its threads' idle runners."""
    close_idle()
    while _CLIENTS:
        _CLIENTS.popitem()[1].close(timeout=10)
    while _CLUSTERS:
        _, cluster = _CLUSTERS.popitem()
        cluster.close()


def run_tasks(
    tasks,
    nominal,
    options,
    jobs=1,
    scheduler=None,
    output=None,
    progress=None,
    fmus=None,
    resume=True,
    runner=None,
):
    """Runs ``tasks``; ``{label: record}`` of every task, in task order.

    Parameters
    ----------
    tasks : list of (str, dict)
        Labels (unique) and relative errors by parameter name.
    nominal : dict
        The true parameters the errors apply to.
    options : dict
        ``stop_time``, ``step``, ``reference_torques`` (for the torque-change figure),
        ``fmi_version``, ``platform`` (``"diff"`` by default, or ``"car"``).
    jobs : int
        1: in this process; more: a local dask cluster of that many worker processes.
    scheduler : str, optional
        The address of an existing dask scheduler (then ``jobs`` is ignored).
    output : path-like, optional
        JSON-lines file: runs already recorded there are not run again, new ones are appended
        as they finish.
    progress : file-like, optional
        Where the progress bar goes (tqdm; None: no bar).
    fmus : str, path-like or dict, optional
        The FMUs (see :func:`mobman.fmi.description.fmu_dir`).
    resume : bool
        Read ``output`` for runs already there (False: the caller knows they are not, e.g. a
        search that read it once and asks for new points only).
    runner : Runner, optional
        With ``jobs=1``, the instances to run on, left open for the caller's next call (default:
        an idle runner of this process, :func:`mobman.studies.pool.take_runner`, given back at
        the end).

    Returns
    -------
    dict
    """
    labels = [label for label, _ in tasks]
    if len(set(labels)) != len(labels):
        raise ValueError("task labels must be unique")
    known = read_output(output) if output and resume else []
    done = {r["label"]: r for r in known if r.get("label") in set(labels)}
    todo = [t for t in tasks if t[0] not in done]
    out, bar = _Output(output), _bar(len(todo), progress)
    try:
        if scheduler is None and jobs <= 1:
            own = runner is None
            if own:  # the exact run's instances, as the first of two threads would take them
                runner = take_runner(fmus, options)
            try:
                for task in todo:
                    out.keep(run_task(runner, task, nominal, options), done, bar)
            except BaseException:
                if own:
                    runner.close()
                raise
            if own:
                give_back(runner, fmus, options)
        elif scheduler is None and threaded():
            _run_on_threads(todo, nominal, options, jobs, fmus, done, out, bar)
        else:
            _run_on_dask(todo, nominal, options, jobs, scheduler, fmus, done, out, bar)
    finally:
        bar.close()
        out.close()
    return {label: done[label] for label in labels}


#: ``$MOBMAN_WORKERS``: ``threads`` or ``processes`` for a study's local workers; unset, threads
#: when the compiled executor is here.
WORKERS = "MOBMAN_WORKERS"


def threaded():
    """Whether local workers are threads of this process: when the compiled executor's library
    is here, so that the loops run in it outside the GIL (the Python loop would hold it:
    processes then), unless ``$MOBMAN_WORKERS`` says ``processes``.

    Returns
    -------
    bool
    """
    from mobman.fmi.executor import library_path

    asked = os.environ.get(WORKERS, "")
    if asked not in ("", "threads", "processes"):
        raise ValueError(f"${WORKERS} is {asked!r}: threads or processes")
    return asked != "processes" and library_path() is not None


@parameters(FMUS, PLATFORM)
def exact_run(fmus=None, step=1e-3, platform="diff", jobs=1, scheduler=None):
    """:func:`mobman.studies.pool.exact_run`, the runs of a study on ``jobs`` threads of this
    process loading their instances meanwhile (:func:`mobman.studies.pool.load_ahead`).

    Parameters
    ----------
    step : float
        The communication step (s).
    jobs, scheduler
        The study's, as for :func:`run_tasks`.

    Returns
    -------
    figures : dict
    torques : numpy.ndarray
    """
    if scheduler is None and jobs > 1 and threaded():
        pool.load_ahead(fmus, {"step": step, "platform": platform}, jobs)
    return pool.exact_run(fmus, step, platform)


def _run_on_threads(todo, nominal, options, jobs, fmus, done, out, bar):
    """``todo`` on ``jobs`` threads, each with its own instances, taking the next task as it
    finishes one; the records kept in order of arrival, one at a time."""
    tasks, lock, failures = iter(todo), threading.Lock(), []

    def work():
        runner = None
        try:
            runner = take_runner(fmus, options)
            while not failures:
                with lock:
                    task = next(tasks, None)
                if task is None:
                    break
                record = run_task(runner, task, nominal, options)
                record["worker"] += f"/{threading.current_thread().name}"
                with lock:
                    out.keep(record, done, bar)
        except BaseException as exc:  # a failure outside a run (loading): the study stops
            failures.append(exc)
        if runner is not None:
            give_back(runner, fmus, options)

    threads = [threading.Thread(target=work, name=f"mobman-run-{k}") for k in range(min(jobs, len(todo)))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    if failures:
        raise failures[0]


def _new_client(target):
    from distributed import Client

    client = Client(target, set_as_default=False)
    client.sent = {}
    return client


def _client(jobs, scheduler):
    """``(client, owned)``: for ``scheduler`` (an existing cluster's address) the client
    :func:`hold` keeps, else a new one (``owned``: closed after the study); for a local
    cluster of ``jobs`` workers the one client of this process, kept with the cluster. A kept
    client keeps what it has sent: a later study sends neither the FMUs nor its context again."""
    if scheduler:
        client = _CLIENTS.get(scheduler)
        if client is not None and client.status == "running":
            return client, False
        return _new_client(scheduler), True
    cluster = local_cluster(jobs)
    client = _CLIENTS.get(jobs)
    if client is None or client.status != "running" or client.cluster is not cluster:
        client = _CLIENTS[jobs] = _new_client(cluster)
    return client, False


def hold(scheduler):
    """Keeps one client of the cluster at ``scheduler`` for this process's studies until
    :func:`release` (a search that runs a few runs at a time, hundreds of times, connects once).

    Parameters
    ----------
    scheduler : str
        The cluster's address.
    """
    client = _CLIENTS.get(scheduler)
    if client is None or client.status != "running":
        _CLIENTS[scheduler] = _new_client(scheduler)
        _close_at_exit()


def release(scheduler):
    """Closes the client :func:`hold` kept for ``scheduler``.

    Parameters
    ----------
    scheduler : str
        The cluster's address.
    """
    client = _CLIENTS.pop(scheduler, None)
    if client is not None:
        client.close(timeout=10)


def _send(client, value, key):
    """``value`` on every worker once per client: the future kept under ``key``. Scattering
    the same content again per study would give a future of the same (content) key, and
    dropping the last study's future could release the data the next study's tasks wait for
    ("lost dependencies")."""
    sent = client.sent
    if key not in sent:
        # One future keyed by its content: a dict scattered as it is would become one future
        # per entry, keyed by the entry's name.
        sent[key] = client.scatter([value], broadcast=True)[0]
    return sent[key]


def _run_on_dask(todo, nominal, options, jobs, scheduler, fmus, done, out, bar):
    from dask.base import tokenize
    from distributed import as_completed

    client, owned = _client(jobs, scheduler)
    try:
        # The FMUs and what every task shares travel once to each worker.
        blob = _bundle_once(fmus, options.get("fmi_version", 2), options.get("platform", "diff"))
        blob = _send(client, blob, blob["digest"])
        shared = {"nominal": nominal, "options": options}
        context = _send(client, shared, tokenize(shared))
        # A batch is a pure function of its arguments: dask may retry one whose worker died.
        workers = sum(client.nthreads().values()) or jobs
        futures = [
            client.submit(remote_batch, batch, blob, context, retries=2, pure=False)
            for batch in batches(todo, workers)
        ]
        with client.as_current():  # as_completed finds its client as the current one
            for future in as_completed(futures):
                for record in future.result():
                    out.keep(record, done, bar)
    finally:
        if owned:
            client.close()


def figures(records):
    """``{label: figures}`` of the records that ran; a failed run raises, naming it.

    Parameters
    ----------
    records : dict
        ``{label: record}``.

    Returns
    -------
    dict
    """
    failed = [(label, r.get("error")) for label, r in records.items() if r["status"] != "ok"]
    if failed:
        raise ValueError(f"{len(failed)} run(s) failed, e.g. {failed[0][0]}: {failed[0][1]}")
    return {label: r["figures"] for label, r in records.items()}
