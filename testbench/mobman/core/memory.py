"""Whether what a request would hold fits in this machine's free memory, asked before any work:
a run's rows, a study's design and records. A request that does not fit is refused with the
size it would need and the largest that fits, rather than failing after minutes (or at once,
with numpy's ``Unable to allocate 391. PiB``).
"""

import math

# Rows below this size are not worth asking the system about.
_SMALL = 64 << 20

_UNITS = ("B", "KiB", "MiB", "GiB", "TiB", "PiB", "EiB", "ZiB", "YiB")


class TooLarge(ValueError):
    """A request that would not fit in the free memory (a ``ValueError``: bad input)."""


def free_memory():
    """The bytes this machine can give without swapping (psutil's ``available``)."""
    import psutil

    return psutil.virtual_memory().available


def size(n):
    """``n`` bytes as people read them: ``"391 PiB"``, ``"20.1 GiB"``, ``"512 B"``.

    Parameters
    ----------
    n : int or float

    Returns
    -------
    str
    """
    n, unit = float(n), 0
    while n >= 1024 and unit < len(_UNITS) - 1:
        n, unit = n / 1024, unit + 1
    return f"{n:.3g} {_UNITS[unit]}"


def refuse_unless_fits(count, each, what, largest, free=None, where=None):
    """``count`` items of ``each`` bytes must fit in the free memory (or on a disk).

    Parameters
    ----------
    count : int
        How many (steps, runs).
    each : int
        Bytes each.
    what : str
        The request, for the message (``"a run to 1e+12 s (1e+15 points of 55 signals)"``).
    largest : callable
        ``largest(n)``: the largest request that fits, as the user would write it, given the
        largest ``count`` that fits.
    free : int, optional
        The free bytes (default: :func:`free_memory`).
    where : str, optional
        The disk's folder, when the bytes are to be written there (default: memory).

    Raises
    ------
    TooLarge
        ``"<what> would need 391 PiB of memory; 20.1 GiB is free here: <largest>"``.
    """
    need = count * each
    free = free_memory() if free is None else free
    if need > free:
        room = f"on the disk of {where}" if where else "of memory"
        here = f"{size(free)} is free there" if where else f"{size(free)} is free here"
        raise TooLarge(f"{what} would need {size(need)} {room}; {here}: {largest(free // each)}")


#: Bytes of one value in a result's CSV (shortest round-trip digits and a comma: 14.7 measured
#: on the paper's scenario, 2026-12-24).
CSV_BYTES = 16


def refuse_unless_room(stop_time, step, columns, runs=1, start_time=0.0, option=None, out=None):
    """That ``runs`` results of a run to ``stop_time`` fit in the free memory, and with ``out``
    their CSV files on its disk: before any work, a :class:`TooLarge` with what they would need
    and the longest run that fits.

    Parameters
    ----------
    stop_time, step : float
        The run's end and communication step (s).
    columns : int
        The result's signals (with time).
    runs : int
        How many such results are held at once (and written).
    start_time : float
    option : str, optional
        The option that sets the stop time (``"--stop"``), to name the largest that fits by it.
    out : path-like, optional
        The folder the CSV files go to (an existing one).
    """
    points = round((stop_time - start_time) / step) + 1
    if points * columns * CSV_BYTES * runs <= _SMALL:
        return
    held = f", {runs} runs" if runs > 1 else ""
    what = (
        f"a run to {stop_time:g} s at a step of {step:g} s ({points:.3g} points of {columns} signals{held})"
    )

    def longest(n):
        end = start_time + max(n // runs - 1, 0) * step
        nice = 10.0 ** (math.floor(math.log10(end)) - 2) if end > 0 else step
        end = math.floor(math.floor(end / nice) * nice / step) * step  # 3 digits, whole steps
        return f"{option} {end:.12g} is the largest that fits" if option else f"runs to {end:.12g} s fit"

    refuse_unless_fits(points * runs, columns * 8, what, longest)
    if out is not None:
        import shutil

        free = shutil.disk_usage(out).free
        refuse_unless_fits(points * runs, columns * CSV_BYTES, what, longest, free=free, where=out)
