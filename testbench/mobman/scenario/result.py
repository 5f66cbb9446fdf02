"""One run of the closed loop as its master returns it (:class:`Result`: every signal by name,
the errors and torques of the platform) and the figures that sum it up (:func:`summarize`).
"""

import csv
from pathlib import Path

import numpy as np

#: The controller's designed errors ``e = x_d - x`` on the four axes of its output, and the
#: torques it gives the plant, per platform (spec §3, §8). The car's output is ``[E, P]``, P the
#: look-ahead point; its ``e_x_F e_y_F`` are monitors (:meth:`Result.base_errors`).
ERRORS = {"diff": ("e_x_E", "e_y_E", "e_x_F", "e_y_F"), "car": ("e_x_E", "e_y_E", "e_x_P", "e_y_P")}


TORQUES = {"diff": ("tau_l", "tau_r", "tau_1", "tau_2"), "car": ("tau_w", "tau_g", "tau_1", "tau_2")}


def _collect(fmus, t, log):
    """Moves every FMU's pending messages into ``log`` as ``(t, fmu, message)``."""
    for fmu in fmus:
        if fmu.messages:
            log.extend((t, fmu.name, m) for m in fmu.take_messages())


class Result:
    """Signals of a run: ``data`` is a structured array with ``time`` and ``<fmu>.<name>`` fields.

    Parameters
    ----------
    data : numpy.ndarray
        One row per communication point.
    timing : dict, optional
        ``loop``: wall-clock seconds of the stepping loop; ``steps``: communication steps.
    messages : list of (float, str, mobman.fmi.status.Message), optional
        Every message an FMU logged during the run (spec §4): the communication point it came
        at, the FMU and the message.
    platform : {"diff", "car"}
        The platform that ran.
    """

    def __init__(self, data, timing=None, messages=None, platform="diff"):
        self.data = data
        self.timing = timing or {}
        self.messages = list(messages or [])
        self.platform = platform

    def warnings(self):
        """The messages of warning status or worse, as ``(time, fmu, message)``."""
        return [(t, f, m) for t, f, m in self.messages if m.status >= 1]

    @property
    def time(self):
        """The communication points (s)."""
        return self.data["time"]

    def __getitem__(self, name):
        return self.data[name]

    @property
    def names(self):
        """Every signal's name: ``time``, then ``<fmu>.<name>``."""
        return self.data.dtype.names

    def stack(self, fmu, names):
        """Columns ``fmu.name`` side by side, shape ``(n, len(names))``.

        Parameters
        ----------
        fmu : str
            The role (``"plant"``, ``"controller"``, ``"trajectory"``).
        names : sequence of str

        Returns
        -------
        numpy.ndarray
        """
        return np.column_stack([self.data[f"{fmu}.{n}"] for n in names])

    def errors(self):
        """The designed errors ``e = x_d - x`` on the four axes (m), as the controller reports
        them: ``[E, F]`` for the differential drive, ``[E, P]`` for the car (spec §8)."""
        return self.stack("controller", ERRORS[self.platform])

    def base_errors(self):
        """F's error ``(e_x_F, e_y_F)`` (m): designed on the differential drive, a monitor of
        the internal dynamics on the car."""
        return self.stack("controller", ("e_x_F", "e_y_F"))

    def torques(self):
        """``tau_l, tau_r, tau_1, tau_2`` (differential drive) or ``tau_w, tau_g, tau_1, tau_2``
        (car) (N m): two platform torques, then the joints'."""
        return self.stack("controller", TORQUES[self.platform])

    def to_csv(self, path):
        """Writes every signal, one column each, full precision (the folder made if missing).

        Parameters
        ----------
        path : str or path-like
        """
        Path(path).parent.mkdir(parents=True, exist_ok=True)
        with open(path, "w", newline="") as f:
            csv.writer(f).writerow(self.names)
            # What csv.writer writes for rows of floats (each repr, CRLF), a third faster.
            f.writelines(",".join(map(repr, row)) + "\r\n" for row in self.data.tolist())


#: The figures' names, in the order the tables print them.
FIGURES = ("max_error_after_1_5_s", "error_at_end", "max_torque_change")


def settled_key(settled_after=1.5):
    """The name of the largest error from ``settled_after`` on: ``max_error_after_1_5_s``.

    Parameters
    ----------
    settled_after : float
        The time (s) from which the error counts.

    Returns
    -------
    str
    """
    return f"max_error_after_{settled_after:g}_s".replace(".", "_")


def summarize(result, reference_torques=None, settled_after=1.5):
    """The figures of one run.

    Parameters
    ----------
    result : mobman.scenario.result.Result
        The run.
    reference_torques : ndarray, optional
        The torques of the run to compare with (the exact-parameter run).
    settled_after : float
        Where the settled error starts (s).

    Returns
    -------
    dict
        The largest error from ``settled_after`` on (m; named by :func:`settled_key`; None for a
        run that ends before), ``error_at_end`` (m), and with ``reference_torques``
        ``max_torque_change`` (N m).
    """
    import numpy as np

    e = np.abs(result.errors())
    after = result.time >= settled_after
    # A run's points increase, so "after" is a suffix: its slice is a view where a mask would
    # copy (a third of the summary's time in a study).
    first = int(after.argmax())
    settled = None
    if after[first]:
        settled = float((e[first:] if after[first:].all() else e[after]).max())
    out = {settled_key(settled_after): settled, "error_at_end": float(e[-1].max())}
    if reference_torques is not None:
        out["max_torque_change"] = float(np.abs(result.torques() - reference_torques).max())
    return out
