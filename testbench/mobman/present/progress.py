"""Progress of a long command: what it is doing, stage by stage."""

import sys


class Stages:
    """What a long command is doing: a tqdm bar of its stages on a terminal, else one line per
    stage on stderr, so that a minute of work is never silent."""

    def __init__(self, command, total):
        """``total`` stages of ``command``, shown on stderr."""
        from tqdm import tqdm

        self.command, self.total, self.done = command, total, 0
        self.tty = sys.stderr.isatty()
        self.bar = tqdm(total=total, unit="stage", file=sys.stderr, disable=not self.tty, leave=False)

    def __call__(self, what):
        """Starts the next stage, ``what``."""
        if self.done:
            self.bar.update(1)
        self.done += 1
        if self.tty:
            self.bar.set_description(what)
        else:
            print(f"mobman {self.command} [{self.done}/{self.total}]: {what}", file=sys.stderr, flush=True)

    def close(self):
        """Ends the last stage."""
        self.bar.update(1)
        self.bar.close()
