"""The model crate's linear-in-parameters dynamics and kinematics, through the ``mobman_identify``
library (``fmu/identify``; found as :mod:`mobman.core.native` says): the regressors the
identification fits, computed by the same Rust code the plants integrate.

Arrays go in and come out row by row, one row per sample: ``q`` ``(n, n_q)``, ``v`` ``(n, 4)``;
a regressor ``(n, rows, columns)``.

"""

import ctypes
import functools

import numpy as np

from mobman.core import native

#: The trajectory FMU's platform codes, which the library uses.
CODES = {"diff": 1, "car": 2}

_STATUS = {
    1: "unknown platform",
    2: "the parameters are not the plant's (count or range)",
    3: "a sample is not finite",
    4: "the library panicked (a bug: please report it)",
}

_D = ctypes.POINTER(ctypes.c_double)


@functools.cache
def _library():
    path = native.library_path("identify")
    if path is None:
        raise FileNotFoundError(
            f"the identification library {native.file_name('identify')} is not here: the Linux wheel "
            "carries it (not yet the Windows one), a checkout builds it with `make build` or `make "
            "demo`, and $MOBMAN_IDENTIFY may name one elsewhere"
        )
    lib = ctypes.CDLL(str(path))
    lib.mobman_identify_names.restype = ctypes.c_char_p
    lib.mobman_identify_names.argtypes = [ctypes.c_uint32, ctypes.c_uint32]
    u32, size = ctypes.c_uint32, ctypes.c_size_t
    signatures = {
        "sizes": [u32, ctypes.POINTER(size)],
        "base": [u32, _D, size, _D, _D],
        "regressor": [u32, _D, size, size, _D, _D, _D, _D],
        "momentum": [u32, _D, size, size, _D, _D, _D, _D],
        "kinematics": [u32, size, _D, _D, _D, _D],
    }
    for name, argtypes in signatures.items():
        function = getattr(lib, f"mobman_identify_{name}")
        function.restype, function.argtypes = ctypes.c_int32, argtypes
    return lib


def _check(status, what):
    if status != 0:
        raise ValueError(f"{what}: {_STATUS.get(status, f'status {status}')}")


def _ptr(a):
    return a.ctypes.data_as(_D)


def _rows(a, width):
    a = np.ascontiguousarray(a, dtype=float)
    if a.ndim != 2 or a.shape[1] != width:
        raise ValueError(f"expected samples of {width} values, got an array of shape {a.shape}")
    return a


class Regressors:
    """The regressors of one platform.

    Parameters
    ----------
    platform : {"diff", "car"}
        The differential drive or the car-like platform.
    """

    def __init__(self, platform):
        if platform not in CODES:
            raise ValueError(f"platform must be one of {tuple(CODES)}, not {platform!r}")
        self.platform = platform
        self._code = CODES[platform]
        lib = _library()
        sizes = (ctypes.c_size_t * 4)()
        _check(lib.mobman_identify_sizes(self._code, sizes), "sizes")
        self.n_q, n_base, n_kinematic, self.n_params = list(sizes)
        #: The base parameters' names (``m_1*l_c1`` ...), in the regressors' column order.
        self.base_names = tuple(lib.mobman_identify_names(self._code, 0).decode().split(","))
        #: The kinematic parameters' names (``r/2``, ``r/b`` ...).
        self.kinematic_names = tuple(lib.mobman_identify_names(self._code, 1).decode().split(","))
        #: The plant's parameters' names, in its FMU's order.
        self.names = tuple(lib.mobman_identify_names(self._code, 2).decode().split(","))
        assert (len(self.base_names), len(self.kinematic_names)) == (n_base, n_kinematic)

    def _params(self, params):
        p = np.ascontiguousarray(params, dtype=float)
        if p.shape != (self.n_params,):
            raise ValueError(f"the {self.platform} plant has {self.n_params} parameters, not {p.shape}")
        return p

    def base(self, params):
        """The base and kinematic parameters of the plant's parameters.

        Parameters
        ----------
        params : sequence of float
            The plant's parameters in its FMU's order.

        Returns
        -------
        tuple of numpy.ndarray
            ``(pi, kappa)``.
        """
        p = self._params(params)
        pi, kappa = np.empty(len(self.base_names)), np.empty(len(self.kinematic_names))
        _check(
            _library().mobman_identify_base(self._code, _ptr(p), p.size, _ptr(pi), _ptr(kappa)),
            "base parameters",
        )
        return pi, kappa

    def regressor(self, params, q, v, v_dot):
        """``Y(q, v, v_dot)``, with ``Y pi = M* v_dot + V*``, at every sample.

        Parameters
        ----------
        params : sequence of float
            The plant's parameters (only the geometry shapes ``Y``).
        q : array_like
            ``(n, n_q)`` configurations.
        v, v_dot : array_like
            ``(n, 4)`` independent velocities and their rates.

        Returns
        -------
        numpy.ndarray
            ``(n, 4, n_base)``.
        """
        p = self._params(params)
        q, v, a = _rows(q, self.n_q), _rows(v, 4), _rows(v_dot, 4)
        y = np.empty((len(q), 4, len(self.base_names)))
        status = _library().mobman_identify_regressor(
            self._code, _ptr(p), p.size, len(q), _ptr(q), _ptr(v), _ptr(a), _ptr(y)
        )
        _check(status, "regressor")
        return y

    def momentum(self, params, q, v):
        """The momentum form at every sample: ``(P, W)`` with ``P pi = M* v`` and
        ``W pi = V* - M*_dot v``, so that ``d/dt (P pi) + W pi = tau``.

        Parameters
        ----------
        params : sequence of float
            The plant's parameters (only the geometry shapes them).
        q : array_like
            ``(n, n_q)`` configurations.
        v : array_like
            ``(n, 4)`` independent velocities.

        Returns
        -------
        tuple of numpy.ndarray
            Two ``(n, 4, n_base)`` arrays.
        """
        p = self._params(params)
        q, v = _rows(q, self.n_q), _rows(v, 4)
        shape = (len(q), 4, len(self.base_names))
        momentum, rest = np.empty(shape), np.empty(shape)
        status = _library().mobman_identify_momentum(
            self._code, _ptr(p), p.size, len(q), _ptr(q), _ptr(v), _ptr(momentum), _ptr(rest)
        )
        _check(status, "momentum regressor")
        return momentum, rest

    def kinematics(self, q, v):
        """The kinematic columns at every sample: the platform's rates ``(x_F_dot, y_F_dot,
        phi_dot)`` per kinematic parameter and the arm's reach ``E - F`` per ``l_1``, ``l_2``.

        Parameters
        ----------
        q : array_like
            ``(n, n_q)`` configurations.
        v : array_like
            ``(n, 4)`` independent velocities.

        Returns
        -------
        tuple of numpy.ndarray
            ``(n, 3, n_kinematic)`` and ``(n, 2, 2)``.
        """
        q, v = _rows(q, self.n_q), _rows(v, 4)
        rates = np.empty((len(q), 3, len(self.kinematic_names)))
        arm = np.empty((len(q), 2, 2))
        status = _library().mobman_identify_kinematics(
            self._code, len(q), _ptr(q), _ptr(v), _ptr(rates), _ptr(arm)
        )
        _check(status, "kinematic regressor")
        return rates, arm
