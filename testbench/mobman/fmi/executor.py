"""The compiled executor of the master's call schedule (``fmu/executor``, issue 11).

The Python master binds its C calls once (function, instance, value references, row offset);
:class:`Schedule` hands the same list to ``mobman_executor_run``, which makes the same calls in
the same order with the same arguments, point after point, and stops at the first status that
is not OK. The master then reads the FMUs' messages at that point, finishes it in Python and
lets the executor go on: the results are the Python loop's bit for bit, without the
interpreter's time between the calls.

The library is ``libmobman_executor.so`` (``mobman_executor.dll`` on Windows): from
``$MOBMAN_EXECUTOR``, beside this package (a wheel carries it), or the checkout's
``target/release`` (``make build``, ``make demo``). Without it the Python loop runs.

"""

import ctypes
import functools

from mobman.core import native

_P = ctypes.c_void_p


class _Call(ctypes.Structure):
    _fields_ = [
        ("edition", ctypes.c_uint32),
        ("held", ctypes.c_uint32),
        ("func", _P),
        ("instance", _P),
        ("vrs", _P),
        ("n", ctypes.c_size_t),
        ("offset", ctypes.c_size_t),
    ]


class _Step(ctypes.Structure):
    _fields_ = [("edition", ctypes.c_uint32), ("func", _P), ("instance", _P), ("out", _P * 4)]


class _Stopped(ctypes.Structure):
    _fields_ = [("k", ctypes.c_size_t), ("index", ctypes.c_size_t), ("status", ctypes.c_int32)]


def library_path():
    """Where the executor library is, or None (:func:`mobman.core.native.library_path`)."""
    return native.library_path("executor")


@functools.cache
def load():
    """The loaded library's run function, or None when there is no library."""
    path = library_path()
    if path is None:
        return None
    lib = ctypes.CDLL(str(path))
    lib.mobman_executor_run.restype = ctypes.c_int32
    lib.mobman_executor_run.argtypes = [
        ctypes.POINTER(_Call),
        ctypes.c_size_t,
        ctypes.POINTER(_Step),
        ctypes.c_size_t,
        _P,
        ctypes.c_size_t,
        ctypes.c_size_t,
        ctypes.c_size_t,
        ctypes.c_double,
        ctypes.c_double,
        ctypes.c_size_t,
        ctypes.POINTER(_Stopped),
    ]
    return lib.mobman_executor_run


def _address(fn):
    return ctypes.cast(fn, ctypes.c_void_p).value


class Schedule:
    """One point's calls and steps, as the master bound them.

    Parameters
    ----------
    calls : list of (edition, held, function, instance, vr address, n, byte offset)
        The value calls of a communication point, in order.
    steps : list of (edition, function, instance, extra)
        The steps between points, in order; ``extra`` holds FMI 3.0's four out-argument
        addresses.
    """

    def __init__(self, calls, steps):
        self.n_calls = len(calls)
        self.calls = (_Call * len(calls))(
            *[_Call(ed, held, _address(f), c, vr, n, off // 8) for ed, held, f, c, vr, n, off in calls]
        )
        self.steps = (_Step * len(steps))(
            *[
                _Step(ed, _address(f), c, (_P * 4)(*(list(x) + [None] * (4 - len(x)))))
                for ed, f, c, x in steps
            ]
        )

    def run(self, run, rows, n, k0, t0, h, lag):
        """Points ``k0 ..= n``; None when all went OK, else ``(k, index, status)`` of the first
        call that did not (``index`` counts the value calls, then the steps).

        Parameters
        ----------
        run : ctypes function
            The executor's ``run`` entry point.
        rows : numpy.ndarray
            The result rows (float64, C order), written in place.
        n : int
            The last communication point.
        k0 : int
            The first.
        t0, h : float
            The start time and the step (s).
        lag : int
            The Jacobi delay in values: how far back the held row lies (0: Gauss-Seidel).

        Returns
        -------
        None or tuple
        """
        stopped = _Stopped()
        code = run(
            self.calls,
            self.n_calls,
            self.steps,
            len(self.steps),
            rows.ctypes.data,
            rows.shape[1],
            n,
            k0,
            t0,
            h,
            lag,
            ctypes.byref(stopped),
        )
        return None if code == 0 else (stopped.k, stopped.index, stopped.status)
