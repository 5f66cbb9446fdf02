"""The designed error dynamics (Eq. 25) from python-control: the gains the FMUs declare, the
design's poles and response, the same under sample and hold, and the designed axes.
"""

import control
import numpy as np

from mobman.fmi.description import find_fmus, read_description

AXES = ("x_E", "y_E", "x_F", "y_F")


#: The designed axes, per platform (spec §3, §8).
PLATFORM_AXES = {"diff": AXES, "car": ("x_E", "y_E", "x_P", "y_P")}


REFERENCE = tuple(f"{a}_d" for a in AXES)


REFERENCE_RATE = tuple(f"{a[0]}_{a[2]}_dot_d" for a in AXES)


MEASURED = AXES


MEASURED_RATE = tuple(f"{a[0]}_{a[2]}_dot" for a in AXES)


def default_gains(fmus=None):
    """``(k_p, k_v)``: the controller FMU's defaults, read from its model description.

    Parameters
    ----------
    fmus : str, path-like or dict, optional
        The FMUs (see :func:`mobman.fmi.description.fmu_dir`).

    Returns
    -------
    tuple of float
    """
    paths = fmus if isinstance(fmus, dict) else find_fmus(fmus)
    md = read_description(paths["controller"])
    start = {v.name: float(v.start) for v in md.modelVariables if v.name in ("k_p", "k_v")}
    return start["k_p"], start["k_v"]


def _gains(k_p, k_v):
    if k_p is None or k_v is None:
        d_p, d_v = default_gains()
        return (d_p if k_p is None else k_p), (d_v if k_v is None else k_v)
    return k_p, k_v


def design(k_p=None, k_v=None):
    """The designed error system of one axis, as a python-control state-space model.

    ``k_p``, ``k_v`` default to the controller FMU's own defaults (36 and 12: a double pole
    at -6).

    Parameters
    ----------
    k_p, k_v : float, optional
        The position and velocity gains (default: :func:`default_gains`).

    Returns
    -------
    sys : control.StateSpace
        ``z = [e, e_dot]``, ``z_dot = [[0, 1], [-k_p, -k_v]] z``, output ``e``.
    summary : dict
        ``poles``, ``damping`` and natural frequency ``wn`` (from ``control.damp``), and the 2 %
        ``settling_time`` of the response from ``e(0) = 1``.
    """
    k_p, k_v = _gains(k_p, k_v)
    sys = control.ss([[0.0, 1.0], [-k_p, -k_v]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    wn, zeta, poles = control.damp(sys, doprint=False)
    t = np.linspace(0.0, 5.0, 5001)
    resp = control.initial_response(sys, T=t, X0=[1.0, 0.0])
    y = np.abs(np.squeeze(resp.outputs))
    outside = np.nonzero(y > 0.02)[0]
    settling = float(t[outside[-1] + 1]) if len(outside) else 0.0
    return sys, {"poles": np.sort_complex(poles), "damping": zeta, "wn": wn, "settling_time": settling}


def design_response(t, e0, e_dot0, k_p=None, k_v=None):
    """python-control's free response of the designed error system from ``e0``, ``e_dot0``.

    Parameters
    ----------
    t : array_like
        The times (s).
    e0, e_dot0 : float
        The initial error (m) and its rate (m/s).
    k_p, k_v : float, optional
        The position and velocity gains (default: :func:`default_gains`).

    Returns
    -------
    numpy.ndarray
        ``e(t)``.
    """
    sys, _ = design(k_p, k_v)
    resp = control.initial_response(sys, T=np.asarray(t), X0=[e0, e_dot0])
    return np.squeeze(resp.outputs)


def sampled_design(k_p=None, k_v=None, h=1e-3):
    """Poles the design gets under sample and hold: python-control's ZOH discretization of one
    feedback-linearized axis (a double integrator) with the same gains, mapped back by
    ``log(z) / h``. Sample and hold splits the double pole: about -5.70 and -6.36 at 1 ms.

    Parameters
    ----------
    k_p, k_v : float, optional
        The position and velocity gains (default: :func:`default_gains`).
    h : float
        The communication step (s) over which the torques are held.

    Returns
    -------
    numpy.ndarray
        The two poles (1/s).
    """
    k_p, k_v = _gains(k_p, k_v)
    axis = control.ss([[0.0, 1.0], [0.0, 0.0]], [[0.0], [1.0]], [[1.0, 0.0]], [[0.0]])
    d = control.c2d(axis, h, "zoh")
    closed = control.ss(d.A - d.B @ np.array([[k_p, k_v]]), d.B, d.C, d.D, h)
    return np.sort_complex(np.log(control.poles(closed).astype(complex)) / h)
