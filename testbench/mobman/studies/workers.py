"""What a dask worker runs: the FMUs travel as bytes (:func:`bundle`, scattered once), each
worker keeps its :class:`~mobman.studies.runner.Runner` between tasks, and tasks go in
batches sized to share dask's cost per task.
"""

import atexit
import hashlib
import shutil
import tempfile
from pathlib import Path

from mobman.core.docstrings import FMUS, PLATFORM, parameters
from mobman.fmi.description import find_fmus
from mobman.scenario.facts import SCENARIO_FILE
from mobman.scenario.master import ROLES
from mobman.studies.runner import Runner, run_task


@parameters(FMUS, PLATFORM)
def bundle(fmus=None, fmi_version=2, platform="diff"):
    """The closed loop's three ``.fmu`` files and ``mobman_scenario.json`` as bytes, with their
    digest.

    Parameters
    ----------
    fmi_version : {2, 3}

    Returns
    -------
    dict
        ``{"digest": ..., "files": {name: bytes}, "platform": ...}``.
    """
    paths = fmus if isinstance(fmus, dict) else find_fmus(fmus, fmi_version, platform)
    files = {Path(paths[role]).name: Path(paths[role]).read_bytes() for role in ROLES}
    scenario = Path(paths["plant"]).with_name(SCENARIO_FILE)
    files[SCENARIO_FILE] = scenario.read_bytes()
    digest = hashlib.sha256()
    for name in sorted(files):
        digest.update(name.encode() + b"\0" + files[name])
    return {"digest": digest.hexdigest(), "files": files, "platform": platform}


#: Bundles this process has read, by their files' paths, sizes and modification times (a few
#: at most): a search's hundreds of small studies read and hash the FMUs once.
_BUNDLES = {}


def files_key(fmus, fmi_version, platform):
    """What names the closed loop's files as they are now: their paths, modification times and
    sizes (a rebuilt FMU gives another key).

    Parameters
    ----------
    fmus : str, path-like, dict or None
        The FMUs (see :func:`mobman.fmi.description.fmu_dir`).
    fmi_version : {2, 3}
        The edition.
    platform : {"diff", "car"}
        The loop.

    Returns
    -------
    tuple
    """
    paths = fmus if isinstance(fmus, dict) else find_fmus(fmus, fmi_version, platform)
    files = [Path(paths[role]) for role in ROLES] + [Path(paths["plant"]).with_name(SCENARIO_FILE)]
    return (platform, *((str(f.resolve()), f.stat().st_mtime_ns, f.stat().st_size) for f in files))


def _bundle_once(fmus, fmi_version, platform):
    """:func:`bundle`, read again only when one of its files changed."""
    key = files_key(fmus, fmi_version, platform)
    if key not in _BUNDLES:
        if len(_BUNDLES) >= 4:
            _BUNDLES.clear()
        _BUNDLES[key] = bundle(fmus, fmi_version, platform)
    return _BUNDLES[key]


#: This process's runners, by (bundle digest, step): a dask worker keeps them between tasks.
_RUNNERS = {}


def _runner_for(blob, step):
    key = (blob["digest"], step, blob["platform"])
    runner = _RUNNERS.get(key)
    if runner is None:
        where = Path(tempfile.mkdtemp(prefix="mobman_worker_"))
        for name, data in blob["files"].items():
            (where / name).write_bytes(data)
        if not _RUNNERS:
            # A worker's runners unpack FMUs into temporary folders: remove them when it ends.
            atexit.register(cleanup_runners)
        runner = _RUNNERS[key] = Runner(fmus=where, step=step, platform=blob["platform"])
    return runner


def remote_task(task, blob, context):
    """What a dask worker runs: the task on this worker's runner for the bundle; ``context`` is
    ``{"nominal": ..., "options": ...}``, scattered once like the bundle.

    Parameters
    ----------
    task : (str, dict)
        As for :func:`run_task`.
    blob : dict
        A :func:`bundle`.
    context : dict
        ``{"nominal": ..., "options": ...}``.

    Returns
    -------
    dict
        The record (:func:`run_task`).
    """
    options = context["options"]
    return run_task(_runner_for(blob, options.get("step", 1e-3)), task, context["nominal"], options)


def remote_batch(tasks, blob, context):
    """:func:`remote_task` of each of ``tasks`` in turn: one dask task for several runs, so that
    dask's cost per task (scheduling, transfer, a result's serialization) is shared by them.

    Parameters
    ----------
    tasks : list of (str, dict)
    blob, context
        As for :func:`remote_task`.

    Returns
    -------
    list of dict
    """
    return [remote_task(task, blob, context) for task in tasks]


#: The most runs in one dask task: about a second of work, so that records keep arriving.
MAX_BATCH = 25


def batches(todo, workers):
    """``todo`` in consecutive batches, each a quarter of what is left per worker (at most
    :data:`MAX_BATCH`, at least one run): large while there is much to do, so that dask's cost
    per task is shared by many runs, and single runs at the end, so that no worker waits for
    another's last batch (guided self-scheduling).

    Parameters
    ----------
    todo : list
        The tasks.
    workers : int
        The threads the cluster runs tasks on.

    Returns
    -------
    list of list
    """
    out, i = [], 0
    while i < len(todo):
        size = max(1, min(MAX_BATCH, (len(todo) - i) // (2 * max(1, workers))))
        out.append(todo[i : i + size])
        i += size
    return out


def cleanup_runners():
    """Frees this process's runners and their unpacked files (registered to run when the
    process ends)."""
    for runner in _RUNNERS.values():
        where = Path(runner.loop.paths["plant"]).parent
        runner.close()
        shutil.rmtree(where, ignore_errors=True)
    _RUNNERS.clear()
