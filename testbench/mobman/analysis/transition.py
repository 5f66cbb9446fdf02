"""The closed loop's exact error dynamics along the motion: the variational equations of the
exactly linearized loop (:func:`transition`), the poles at rest and on each axis, and the
frozen-time eigenvalues (:func:`frozen_time`).
"""

import ctypes

import control
import numpy as np

from mobman.analysis.linearize import Linearizer, _trajectory_parameters
from mobman.core.docstrings import FMUS, PLATFORM, parameters


def rest_poles(lin, x=None):
    """Poles of the exactly linearized continuous closed loop at rest (in ``x``, default the
    paper's end configuration), and its characteristic polynomial's coefficients.

    Parameters
    ----------
    lin : Linearizer
    x : numpy.ndarray, optional
        A state at rest.

    Returns
    -------
    poles : numpy.ndarray
    coefficients : numpy.ndarray
    """
    x = lin.rest_state() if x is None else x
    cl = lin.closed_loop(x, lin.rest_reference(x))
    poles = np.sort_complex(control.poles(cl))
    return poles, np.real(np.poly(cl.A))


def designed_rest_polynomial(k_p, k_v, n_axes=4, free=1):
    """``(s^2 + k_v s + k_p)^4 s^free``: four designed error axes and the ``free`` coordinates
    nothing restores at rest (their poles are 0): the heading on the differential drive; the
    heading and the fork's angle about P on the car.

    Parameters
    ----------
    k_p, k_v : float
        The gains.
    n_axes : int
        The designed error axes.
    free : int
        The coordinates nothing restores at rest.

    Returns
    -------
    numpy.ndarray
        The coefficients, highest power first.
    """
    poly = np.array([1.0])
    for _ in range(n_axes):
        poly = np.polymul(poly, [1.0, k_v, k_p])
    for _ in range(free):
        poly = np.polymul(poly, [1.0, 0.0])
    return poly


#: The plant outputs that make the error coordinates z = [e, e_dot] (with the reference's).
OPERATIONAL = ("x_E", "y_E", "x_F", "y_F")


OPERATIONAL_RATES = ("x_E_dot", "y_E_dot", "x_F_dot", "y_F_dot")


class _Reference:
    """The trajectory FMU as a clock of reference values, sampled at increasing times."""

    def __init__(self, paths, names, platform="diff"):
        from mobman.fmi.instance import FmuInstance

        self.fmu = FmuInstance(paths["trajectory"], "reference")
        self.fmu.enter_initialization(0.0, None)
        self.fmu.set_parameters(_trajectory_parameters(platform))
        self.fmu.exit_initialization(0.0)
        self.names, self.t = list(names), 0.0

    def at(self, t):
        if t > self.t:
            self.fmu.step(self.t, t - self.t)
            self.t = t
        return dict(zip(self.names, self.fmu.get_reals(self.names, t), strict=True))

    def free(self):
        self.fmu.free()


def _stage(lin, x, ref):
    """At plant state ``x`` and reference values ``ref``: ``(f, A, B, C, tau, K_m)``."""
    measured = lin.outputs(x, lin.measurement)
    tau, k_m, _ = lin.controller(measured, ref)
    p = lin.plant(x, tau)
    lin._at(x, tau)
    return _derivatives(lin), p.A, p.B, p.C, tau, k_m


def _derivatives(lin):
    dx = (ctypes.c_double * lin.n)()
    lin._me.getDerivatives(dx, lin.n)
    return np.array(dx)


def _error_map(lin, c, x=None):
    """``dz = Z dx``: the error coordinates' change for a change of state (e = x_d - x). For the
    car the axes are ``[E, P]``, P = F + d u(beta): its rows by the chain rule through the exact
    rows of F, phi, gamma and their rates."""
    rows = [lin.p_out.index(n) for n in OPERATIONAL + OPERATIONAL_RATES]
    z = -c[rows, :]
    if lin.platform != "car":
        return z
    d = lin.look_ahead()
    val = lin.outputs(x, ["phi", "gamma", "phi_dot", "gamma_dot"])
    beta, beta_dot = val["phi"] + val["gamma"], val["phi_dot"] + val["gamma_dot"]
    u, n = np.array([np.cos(beta), np.sin(beta)]), np.array([-np.sin(beta), np.cos(beta)])

    def row(name):
        return c[lin.p_out.index(name), :]

    d_beta, d_rate = row("phi") + row("gamma"), row("phi_dot") + row("gamma_dot")
    for k in range(2):
        z[2 + k] -= d * n[k] * d_beta
        z[6 + k] -= d * (n[k] * d_rate - beta_dot * u[k] * d_beta)
    return z


def transition(lin, x0, t0, delta=0.1, h=None, hold=None, fmus=None):
    """The transition matrix of the exactly linearized closed loop over ``[t0, t0 + delta]``,
    along the loop's own motion from plant state ``x0``, in the error coordinates
    ``z = [e, e_dot]``: ``Phi_z`` with ``dz(t0 + delta) = Phi_z dz(t0)``.

    With ``hold=None`` the control is continuous: ``x`` and the variational equation
    ``Phi' = (A + B K_m C_m) Phi`` are integrated together (classical Runge-Kutta, step ``h``,
    5 ms by default). With ``hold = H`` the torques are sampled every ``H`` and held: over each
    hold ``x' = f(x, tau_k)``, ``Phi_p' = A Phi_p``, ``Gamma' = A Gamma + B``, and the step's map
    is ``Phi_p + Gamma K_m C_m``. Every matrix is from the FMUs' directional derivatives.

    Parameters
    ----------
    lin : Linearizer
    x0 : numpy.ndarray
        The plant state at ``t0``.
    t0 : float
        The start (s).
    delta : float
        The interval (s).
    h : float, optional
        The integration step (s).
    hold : float, optional
        The sample-and-hold period (s); None for continuous control.
    fmus : str, path-like or dict, optional
        The FMUs whose trajectory gives the reference.

    Returns
    -------
    numpy.ndarray
        ``Phi_z``.
    """
    paths = fmus if isinstance(fmus, dict) else lin.paths
    clock = _Reference(paths, lin.reference, lin.platform)
    rows_m = [lin.p_out.index(n) for n in lin.measurement]
    n_x = lin.n
    try:
        clock.at(t0)
        x = np.asarray(x0, dtype=float).copy()
        _, _, _, c0, _, _ = _stage(lin, x, clock.at(t0))
        z0 = _error_map(lin, c0, x)
        phi = np.eye(n_x)
        if hold is None:
            h = 5e-3 if h is None else h
            n = round(delta / h)
            for k in range(n):
                t = t0 + k * h

                def rhs(xs, ps, ts):
                    f, a, b, c, _, k_m = _stage(lin, xs, clock.at(ts))
                    return f, (a + b @ k_m @ c[rows_m, :]) @ ps

                # RK4 stages at t, t + h/2 (twice), t + h: the clock only moves forward.
                k1 = rhs(x, phi, t)
                k2 = rhs(x + h / 2 * k1[0], phi + h / 2 * k1[1], t + h / 2)
                k3 = rhs(x + h / 2 * k2[0], phi + h / 2 * k2[1], t + h / 2)
                k4 = rhs(x + h * k3[0], phi + h * k3[1], t + h)
                x = x + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
                phi = phi + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        else:
            n = round(delta / hold)
            for k in range(n):
                t = t0 + k * hold
                _, _, _, c, tau, k_m = _stage(lin, x, clock.at(t))

                def rhs(xs, ps, gs, tau=tau):
                    lin._at(xs, tau)
                    dx = _derivatives(lin)
                    p = lin.plant(xs, tau)
                    return dx, p.A @ ps, p.A @ gs + p.B

                hs = hold
                pp, gg = np.eye(n_x), np.zeros((n_x, len(lin.torques)))
                k1 = rhs(x, pp, gg)
                k2 = rhs(x + hs / 2 * k1[0], pp + hs / 2 * k1[1], gg + hs / 2 * k1[2])
                k3 = rhs(x + hs / 2 * k2[0], pp + hs / 2 * k2[1], gg + hs / 2 * k2[2])
                k4 = rhs(x + hs * k3[0], pp + hs * k3[1], gg + hs * k3[2])
                x = x + hs / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
                pp = pp + hs / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
                gg = gg + hs / 6 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2])
                phi = (pp + gg @ k_m @ c[rows_m, :]) @ phi
            clock.at(t0 + delta)
        _, _, _, c1, _, _ = _stage(lin, x, clock.at(t0 + delta))
        z1 = _error_map(lin, c1, x)
    finally:
        clock.free()
    return z1 @ phi @ np.linalg.pinv(z0)


def axis_poles(phi_z, delta):
    """The pole pair of each error axis from its 2x2 block of ``Phi_z`` (``e_i``, ``e_dot_i``):
    ``log`` of the block's eigenvalues over ``delta``, and the pair's mean
    ``log(det) / (2 delta)`` (well conditioned where the pair is double).

    Parameters
    ----------
    phi_z : numpy.ndarray
        A transition matrix in error coordinates (:func:`transition`).
    delta : float
        Its interval (s).

    Returns
    -------
    list of dict
        Per axis: ``poles`` and ``mean``.
    """
    out = []
    for i in range(4):
        block = phi_z[np.ix_([i, 4 + i], [i, 4 + i])]
        pair = np.sort_complex(np.log(np.linalg.eigvals(block).astype(complex)) / delta)
        mean = np.log(np.linalg.det(block)) / (2 * delta)
        out.append((pair, float(mean)))
    return out


#: The times of :func:`frozen_time` (s): every half second of the paper's 8 s.
FROZEN = tuple(0.5 * k for k in range(17))


@parameters(FMUS, PLATFORM)
def frozen_time(fmus=None, platform="diff", controller_parameters=None, times=FROZEN):
    """Frozen-time eigenvalues of the error dynamics along the loop's own motion. At each time
    ``t``: the exact linearization ``A_cl`` of the closed loop in the motion's state and the
    reference of that time, and the error map ``Z`` (``dz = Z dx``, ``z = [e, e_dot]``); a
    change ``dz`` then moves as ``(Z' + Z A_cl) Z^+ dz`` (``Z^+`` the pseudo-inverse, ``Z'``
    the map's rate along the continuous closed loop's flow ``f``: the exact maps at
    ``x +- eps f`` by a central difference). With exact estimates feedback linearization makes
    this the design's ``L`` at every time (every eigenvalue at -6 for the default gains);
    estimate errors move them.

    Parameters
    ----------
    controller_parameters : dict, optional
        The controller's estimates and gains by name.
    times : sequence of float
        Increasing times of the motion (s), each a whole number of 1 ms steps.

    Returns
    -------
    list of dict
        Per time: ``t``, ``eigenvalues`` (complex, sorted) and ``max_real``, their largest real
        part.
    """
    from mobman.scenario.master import ClosedLoop

    params = dict(controller_parameters or {})
    lin = Linearizer(fmus, controller_parameters=params, platform=platform)
    motion = ClosedLoop(fmus=fmus, parameters={"controller": params}, platform=platform).run(max(times))
    clock = _Reference(lin.paths, lin.reference, platform)
    step, out = motion.time[1] - motion.time[0], []
    rows_m = [lin.p_out.index(n) for n in lin.measurement]
    try:
        for t in times:
            x = np.array([motion[f"plant.{n}"][round(t / step)] for n in lin.states])
            flow, a, b, c, _, k_m = _stage(lin, x, clock.at(t))
            z = _error_map(lin, c, x)
            a_cl = a + b @ k_m @ c[rows_m, :]  # as Linearizer.closed_loop
            a_z = (_error_map_rate(lin, x, flow) + z @ a_cl) @ np.linalg.pinv(z)
            eig = np.sort_complex(np.linalg.eigvals(a_z))
            out.append({"t": float(t), "eigenvalues": eig, "max_real": float(np.max(eig.real))})
    finally:
        clock.free()
        lin.free()
    return out


def _error_map_at(lin, x):
    lin._at(x, np.zeros(len(lin.torques)))
    return _error_map(lin, lin._jacobian(lin._me, lin.p_vr, lin.p_out, lin.states), x)


def _error_map_rate(lin, x, flow, eps=1e-5):
    """``Z'`` in state ``x`` moving along ``flow``: ``(Z(x + eps f) - Z(x - eps f)) / 2 eps``
    (``eps`` in seconds of the flow; the error is of order ``eps**2``)."""
    return (_error_map_at(lin, x + eps * flow) - _error_map_at(lin, x - eps * flow)) / (2 * eps)


def transition_poles(phi_z, delta):
    """The error poles ``log(eig(Phi_z)) / delta`` of a transition matrix, sorted.

    Parameters
    ----------
    phi_z : numpy.ndarray
    delta : float

    Returns
    -------
    numpy.ndarray
    """
    return np.sort_complex(np.log(np.linalg.eigvals(phi_z).astype(complex)) / delta)
