"""Studies of many closed-loop runs (spec §6): how runs are made (:mod:`~mobman.studies.runner`,
:mod:`~mobman.studies.workers`, :mod:`~mobman.studies.cluster`, :mod:`~mobman.studies.output`:
reused instances, in this process or on dask workers, every finished run appended to the output
as it arrives), and the studies made of them: sensitivity, global sensitivity, robustness, and
how they scale. The machinery's public functions are re-exported here (``mobman.studies.run_tasks``).

What a task is and why every way of running it gives the same figures bit for bit:
:mod:`mobman.studies.runner`."""

from mobman.scenario.result import FIGURES, settled_key, summarize
from mobman.studies.cluster import close_clusters, figures, hold, local_cluster, release, run_tasks
from mobman.studies.output import read_output
from mobman.studies.runner import Runner, exact_run, local_runner, run_task
from mobman.studies.workers import MAX_BATCH, batches, bundle, cleanup_runners, remote_batch, remote_task

__all__ = [
    "FIGURES",
    "MAX_BATCH",
    "Runner",
    "batches",
    "bundle",
    "cleanup_runners",
    "close_clusters",
    "exact_run",
    "figures",
    "hold",
    "local_cluster",
    "local_runner",
    "read_output",
    "release",
    "remote_batch",
    "remote_task",
    "run_task",
    "run_tasks",
    "settled_key",
    "summarize",
]
