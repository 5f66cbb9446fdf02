"""A run held against a reference result: every signal at every time of the reference, the
largest deviation in units of what the tolerance allows, and where."""

from dataclasses import dataclass

import numpy as np

from mobman.evidence.run import sample


@dataclass(frozen=True)
class Comparison:
    """The worst point of a comparison.

    Parameters
    ----------
    passed : bool
        Every value within the tolerance.
    signal : str or None
        The signal of the largest deviation (relative to what is allowed there).
    time : float
        Its time (s).
    deviation : float
        ``|simulated - reference|`` there.
    ratio : float
        The deviation over what the tolerance allows there (``<= 1`` passes).
    missing : tuple of str
        Reference signals the run does not have (failing, or left out when ``lenient``).
    """

    passed: bool
    signal: str | None
    time: float
    deviation: float
    ratio: float
    missing: tuple = ()

    def where(self):
        """``"<signal> at t = <time> s"``, or which signals are missing."""
        if self.signal is None:
            return f"{', '.join(self.missing)} not in the FMU" if self.missing else "no signal compared"
        left_out = f"; not in the FMU, not compared: {', '.join(self.missing)}" if self.missing else ""
        return f"{self.signal} at t = {self.time:.6g} s{left_out}"


def compare(result, reference, tolerance, lenient=False):
    """Holds ``result`` against ``reference``.

    Parameters
    ----------
    result : numpy.ndarray
        The run (``time`` and the signals).
    reference : numpy.ndarray
        The reference result (``time`` and the signals compared).
    tolerance : mobman.evidence.experiment.Tolerance
    lenient : bool
        A reference signal the run lacks is left out (and named) instead of failing, as long as
        one is compared: for a result that comes with no experiment saying what it holds.

    Returns
    -------
    Comparison
    """
    names = [n for n in reference.dtype.names if n != "time"]
    missing = tuple(n for n in names if n not in result.dtype.names)
    if missing and not (lenient and len(missing) < len(names)):
        return Comparison(False, None, 0.0, float("inf"), float("inf"), missing)
    names = [n for n in names if n not in missing]
    times = np.asarray(reference["time"], dtype=float)
    simulated = sample(result, times)
    worst = Comparison(True, None, 0.0, 0.0, 0.0)
    for name in names:
        ref = np.asarray(reference[name], dtype=float)
        diff = np.abs(simulated[name] - ref)
        allowed = tolerance.absolute + tolerance.relative * (np.abs(ref) + np.max(np.abs(ref)))
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(diff == 0, 0.0, diff / allowed)
        ratio = np.where(np.isnan(simulated[name]), np.inf, ratio)
        i = int(np.argmax(ratio))
        if ratio[i] > worst.ratio or worst.signal is None:
            worst = Comparison(True, name, float(times[i]), float(diff[i]), float(ratio[i]))
    return Comparison(worst.ratio <= 1.0, worst.signal, worst.time, worst.deviation, worst.ratio, missing)
