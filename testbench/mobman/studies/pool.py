"""The idle runners of this process: taken by a study's threads (and by the exact run every
study starts with), given back when they end, so that a command loads each closed loop's FMUs
once per thread, and a search's many small studies once in all (as a dask worker keeps its
runners)."""

import atexit
import collections
import threading

from mobman.core.docstrings import FMUS, PLATFORM, parameters
from mobman.studies.runner import exact_run as _exact_run
from mobman.studies.runner import local_runner
from mobman.studies.workers import files_key

#: Idle runners by what they run (the FMU files as they are, the step), and how many more are
#: being loaded (:func:`load_ahead`).
_IDLE = {}
_LOADING = collections.Counter()
_LOCK = threading.Condition()
_REGISTERED = []


def _key(fmus, options):
    """The FMU files as they are now (a rebuilt one is not run from an old runner) and the step."""
    edition, platform = options.get("fmi_version", 2), options.get("platform", "diff")
    return files_key(fmus, edition, platform), options.get("step", 1e-3)


#: The loop a runner runs, as this module's functions take it.
LOOP = """\
options : dict
    The step, edition and platform (as for :func:`mobman.studies.cluster.run_tasks`).
"""


@parameters(FMUS, LOOP)
def take_runner(fmus, options):
    """An idle runner for ``options``' loop, or a new one (one being loaded, if any, rather
    than a new one).

    Returns
    -------
    mobman.studies.runner.Runner
    """
    key = _key(fmus, options)
    with _LOCK:
        _LOCK.wait_for(lambda: _IDLE.get(key) or not _LOADING[key])
        idle = _IDLE.get(key)
        if idle:
            return idle.pop()
        _register()
    return local_runner(fmus, options)


def _register():
    if not _REGISTERED:
        _REGISTERED.append(atexit.register(close_idle))


@parameters(FMUS, LOOP)
def load_ahead(fmus, options, count):
    """Loads runners for ``options``' loop on threads of their own until ``count`` are idle or
    on their way, each given back idle when its instances are ready: a study's threads then
    start on loaded instances (the exact run a study starts with goes on meanwhile).

    A runner that fails to load is dropped: the thread that would have taken it loads its own
    and meets the error itself.

    Parameters
    ----------
    count : int
        How many runners the study's threads take.
    """
    key = _key(fmus, options)
    with _LOCK:
        more = count - len(_IDLE.get(key, ())) - _LOADING[key]
        _LOADING[key] += max(more, 0)
        _register()

    def load():
        runner = None
        try:
            runner = local_runner(fmus, options)
            runner.load()
        except Exception:
            if runner is not None:
                runner.close()
            runner = None
        with _LOCK:
            _LOADING[key] -= 1
            if runner is not None:
                _IDLE.setdefault(key, []).append(runner)
            _LOCK.notify_all()

    for _ in range(more):
        threading.Thread(target=load, name="mobman-load", daemon=True).start()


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
        _LOCK.notify_all()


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
