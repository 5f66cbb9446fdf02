"""Progress of a long command: what it is doing, stage by stage, and a study's runs as they end.

On a terminal a tqdm bar; elsewhere (a CI log, a pipe) a line every few seconds, so that nobody
waits on a silent command.
"""

import os
import sys
import time

#: Seconds between two progress lines when the output is not a terminal (``$MOBMAN_PROGRESS_SECONDS``).
EVERY = 5.0

# The estimate of the whole is said once the first runs took this long, if the rest is longer
# than LONG.
_FIRST, _LONG = 2.0, 10.0


class Stages:
    """What a long command is doing: a tqdm bar of its stages on a terminal, else one line per
    stage on stderr, so that a minute of work is never silent.

    Parameters
    ----------
    command : str
        The command, for the lines (``"report"``).
    total : int
        How many stages it has.
    """

    def __init__(self, command, total):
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


def duration(seconds):
    """``seconds`` as people read them.

    Parameters
    ----------
    seconds : float

    Returns
    -------
    str
        ``"42 s"``, ``"3 min 20 s"``, ``"2 h 05 min"``.
    """
    seconds = max(0, round(seconds))
    if seconds < 60:
        return f"{seconds} s"
    if seconds < 3600:
        return f"{seconds // 60} min {seconds % 60:02d} s"
    return f"{seconds // 3600} h {seconds % 3600 // 60:02d} min"


class Runs:
    """A study's runs as they end: a bar on a terminal, else a line every :data:`EVERY` seconds;
    either way, once the first runs have taken a couple of seconds, how long all of them will
    take when that is long.

    Parameters
    ----------
    total : int
        The runs to make.
    stream : file-like, optional
        Where the lines go (the command's standard error); None: a bar on a terminal only.
    clock : callable
        Seconds, for the estimate (``time.monotonic``).
    """

    def __init__(self, total, stream=None, clock=time.monotonic):
        from tqdm import tqdm

        out = stream if stream is not None else sys.stderr
        self.tty = bool(getattr(out, "isatty", lambda: False)())
        self.stream = out if (stream is not None or self.tty) else None
        self.total, self.done, self.clock = total, 0, clock
        self.start = self.last = clock()
        self.first = None  # when the first run ended: the rate is counted from there
        self.said = False
        self.every = float(os.environ.get("MOBMAN_PROGRESS_SECONDS", EVERY))
        self.bar = tqdm(total=total, unit="run", file=out, disable=not self.tty)

    def _say(self, line):
        if self.tty:
            self.bar.write(line, file=self.stream)
        else:
            print(line, file=self.stream, flush=True)

    def left(self):
        """Seconds the remaining runs should take, at the rate since the first ended (None
        before two runs)."""
        if self.first is None or self.done < 2:
            return None
        rate = (self.clock() - self.first) / (self.done - 1)
        return rate * (self.total - self.done)

    def update(self, n=1):
        """``n`` more runs ended.

        Parameters
        ----------
        n : int
        """
        self.bar.update(n)
        self.done += n
        now = self.clock()
        if self.first is None:
            self.first = now
        if self.stream is None:
            return
        left = self.left()
        if not self.said and left is not None and now - self.start >= _FIRST:
            self.said = True
            if left >= _LONG:
                per = (now - self.first) / (self.done - 1)
                self._say(
                    f"mobman: {self.total} runs, about {duration(now - self.start + left)} in all "
                    f"({per * 1e3:.3g} ms a run over the first {self.done})"
                )
        if not self.tty and now - self.last >= self.every and self.done < self.total:
            self.last = now
            more = f", about {duration(left)} left" if left is not None else ""
            self._say(f"mobman: {self.done} of {self.total} runs in {duration(now - self.start)}{more}")

    def close(self):
        """The runs are over."""
        self.bar.close()
