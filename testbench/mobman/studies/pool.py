"""The idle runners of this process: taken by a study's threads (and by the exact run every
study starts with), given back when they end, so that a command loads each closed loop's FMUs
once per thread, and a search's many small studies once in all (as a dask worker keeps its
runners)."""

import atexit
import threading

from mobman.core.docstrings import FMUS, PLATFORM, parameters
from mobman.studies.runner import exact_run as _exact_run
from mobman.studies.runner import local_runner
from mobman.studies.workers import files_key

#: Idle runners by what they run (the FMU files as they are, the step).
_IDLE = {}
_LOCK = threading.Lock()
_REGISTERED = []


def _key(fmus, options):
    """The FMU files as they are now (a rebuilt one is not run from an old runner) and the step."""
    edition, platform = options.get("fmi_version", 2), options.get("platform", "diff")
    return files_key(fmus, edition, platform), options.get("step", 1e-3)


def take_runner(fmus, options):
    """An idle runner for ``options``' loop, or a new one.

    Parameters
    ----------
    fmus : str, path-like or dict, optional
        The FMUs (see :func:`mobman.fmi.description.fmu_dir`).
    options : dict
        The step, edition and platform (as for :func:`mobman.studies.cluster.run_tasks`).

    Returns
    -------
    mobman.studies.runner.Runner
    """
    with _LOCK:
        idle = _IDLE.get(_key(fmus, options))
        if idle:
            return idle.pop()
        if not _REGISTERED:
            _REGISTERED.append(atexit.register(close_idle))
    return local_runner(fmus, options)


def give_back(runner, fmus, options):
    """Makes ``runner`` idle again, for the next study of the same loop.

    Parameters
    ----------
    runner : mobman.studies.runner.Runner
    fmus : str, path-like or dict, optional
        What it was taken for.
    options : dict
        What it was taken for.
    """
    with _LOCK:
        _IDLE.setdefault(_key(fmus, options), []).append(runner)


def close_idle():
    """Frees every idle runner's instances."""
    with _LOCK:
        while _IDLE:
            for runner in _IDLE.popitem()[1]:
                runner.close()


@parameters(FMUS, PLATFORM)
def exact_run(fmus=None, step=1e-3, platform="diff"):
    """:func:`mobman.studies.runner.exact_run` on an idle runner, given back after it: the
    study's first thread runs on the instances the exact run loaded.

    Parameters
    ----------
    step : float
        The communication step (s).

    Returns
    -------
    figures : dict
    torques : numpy.ndarray
    """
    options = {"step": step, "platform": platform}
    runner = take_runner(fmus, options)
    try:
        done = _exact_run(fmus, step, platform, runner=runner)
    except BaseException:
        runner.close()
        raise
    give_back(runner, fmus, options)
    return done
