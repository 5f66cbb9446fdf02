"""A study's output: one JSON line per finished run, flushed as it arrives, so that a rerun
with the same output runs only the tasks not already there; and the progress bar.
"""

import json
import os
from pathlib import Path


def read_output(path):
    """The records already in a study's output (a line cut short by an interruption is
    ignored).

    Parameters
    ----------
    path : str or path-like
        The JSON-lines file.

    Returns
    -------
    list of dict
    """
    records = []
    path = Path(path)
    if not path.exists():
        return records
    for line in path.read_text().splitlines():
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError:
            continue
    return records


class _Output:
    """Appends one JSON line per finished run, flushed at once."""

    def __init__(self, path):
        self.file = open(path, "a") if path else None
        if self.file and os.path.getsize(path) and not Path(path).read_bytes().endswith(b"\n"):
            # A line cut short by an interruption: end it, so the next record starts its own.
            self.file.write("\n")

    def write(self, record):
        if self.file:
            self.file.write(json.dumps(record) + "\n")
            self.file.flush()

    def keep(self, record, done, bar):
        """One finished run: into ``done`` by its label, onto the file, one step of ``bar``."""
        done[record["label"]] = record
        self.write(record)
        bar.update()

    def close(self):
        if self.file:
            self.file.close()


def _bar(total, progress):
    from mobman.present.progress import Runs

    return Runs(total, progress)
