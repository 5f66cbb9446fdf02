"""Exact linearizations of the FMUs and of the closed loop, as python-control ``StateSpace``.

Every matrix comes from the FMUs' ``fmi2GetDirectionalDerivative`` (exact: forward-mode
automatic differentiation inside the FMUs, spec §3.3), one column per known, never from finite
differences:

- the plant (Model Exchange): ``x_dot = f(x, tau)``, ``y = g(x)`` with the 9 states
  ``x = [q, v_dot]`` (spec §3.2) and the 4 torques: ``A = df/dx``, ``B = df/dtau``,
  ``C = dg/dx``, ``D = 0``;
- the controller (a static map of its 27 inputs): the gains ``K_m = dtau/d(measurement)``
  (4 x 15) and ``K_r = dtau/d(reference)`` (4 x 12);
- the continuous closed loop: ``A_cl = A + B K_m C_m``, ``C_m`` the rows of ``C`` the controller
  reads (its measurement inputs are the plant's outputs of the same names).

``Linearizer(platform="car")`` does the same for the car-like FMUs (spec §8: 10 states, the
controller's 32 inputs, the error coordinates of ``[E, P]``).

Example (the plant at rest in the paper's end configuration, an LQR on it)::

    from mobman.linearize import Linearizer
    lin = Linearizer()
    x = lin.rest_state()
    plant = lin.plant(x, tau=[0, 0, 0, 0])         # control.StateSpace, 9 states
    k, s, e = control.lqr(plant.A, plant.B, np.eye(9), np.eye(4))
"""

import ctypes
from pathlib import Path

import control
import numpy as np
from fmpy import extract
from fmpy.fmi2 import FMU2Model, FMU2Slave

from mobman._docstrings import FMUS, PLATFORM, parameters
from mobman.fmu import find_fmus, read_description

#: The report the formatting functions take.
EXACT_REPORT = """\
report : dict
    An :func:`exact_report`.
"""

TORQUES = ("tau_l", "tau_r", "tau_1", "tau_2")


def _trajectory_parameters(platform):
    return {"platform": 2} if platform == "car" else {}


def require_fmi2(paths):
    """The plant's model description, if the FMUs are FMI 2.0 editions (the linearization calls
    fmpy's FMI 2.0 Model Exchange API).

    Parameters
    ----------
    paths : dict
        The closed loop's FMUs (:func:`mobman.fmu.find_fmus`).

    Returns
    -------
    fmpy.model_description.ModelDescription

    Raises
    ------
    ValueError
        For the FMI 3.0 editions, naming the way out (their physics is the 2.0 editions' bit for
        bit).
    """
    md = read_description(paths["plant"])
    if not md.fmiVersion.startswith("2."):
        raise ValueError(
            f"the exact linearization reads the FMI 2.0 editions, and {Path(paths['plant']).name} is FMI "
            f"{md.fmiVersion}: run it without --fmi 3 (the 2.0 editions compute the same bit for bit)"
        )
    return md


def _initializing(cls, md, interface, path, name):
    """An instance of fmpy's FMI 2.0 class ``cls`` for the FMU at ``path`` (``interface``: the
    model description's ``modelExchange`` or ``coSimulation``), in Initialization Mode."""
    fmu = cls(
        guid=md.guid,
        unzipDirectory=extract(str(path)),
        modelIdentifier=getattr(md, interface).modelIdentifier,
        instanceName=name,
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    return fmu


class Linearizer:
    """The plant (Model Exchange) and the controller (Co-Simulation), instantiated once.

    Parameters
    ----------
    fmus : directory or dict, optional
        Where the FMUs are (see :func:`mobman.fmu.find_fmus`).
    controller_parameters : dict, optional
        Parameters of the controller (its estimates, gains) by name.
    platform : {"diff", "car"}
        The differential drive's FMUs or the car-like platform's.
    """

    def __init__(self, fmus=None, controller_parameters=None, platform="diff"):
        paths = fmus if isinstance(fmus, dict) else find_fmus(fmus, platform=platform)
        self.platform, self.paths = platform, paths
        self.controller_parameters = dict(controller_parameters or {})
        self.plant_md = require_fmi2(paths)
        self.ctl_md = read_description(paths["controller"])
        self.states = [d.variable.derivative.name for d in self.plant_md.derivatives]
        self.derivatives = [d.variable.name for d in self.plant_md.derivatives]
        self.p_vr = {v.name: v.valueReference for v in self.plant_md.modelVariables}
        self.c_vr = {v.name: v.valueReference for v in self.ctl_md.modelVariables}
        self.p_out = [v.name for v in self.plant_md.modelVariables if v.causality == "output"]
        c_in = [v.name for v in self.ctl_md.modelVariables if v.causality == "input"]
        self.measurement = [n for n in c_in if n in self.p_out]
        self.reference = [n for n in c_in if n not in self.p_out]
        # The torques: the plant's inputs, which the controller's outputs of those names drive.
        self.torques = [v.name for v in self.plant_md.modelVariables if v.causality == "input"]
        self.n = len(self.states)
        self._me = _initializing(
            FMU2Model, self.plant_md, "modelExchange", paths["plant"], "linearized plant"
        )
        self._me.exitInitializationMode()
        self._me.newDiscreteStates()
        self._me.enterContinuousTimeMode()
        self._ctl = _initializing(
            FMU2Slave, self.ctl_md, "coSimulation", paths["controller"], "linearized controller"
        )
        for name, value in (controller_parameters or {}).items():
            self._ctl.setReal([self.c_vr[name]], [float(value)])
        self._ctl.exitInitializationMode()

    def _jacobian(self, fmu, vr, unknowns, knowns):
        u = [vr[n] for n in unknowns]
        cols = [fmu.getDirectionalDerivative(u, [vr[k]], [1.0]) for k in knowns]
        return np.array(cols, dtype=float).T.reshape(len(unknowns), len(knowns))

    def _at(self, x, tau):
        self._me.setContinuousStates((ctypes.c_double * len(x))(*x), len(x))
        self._me.setReal([self.p_vr[n] for n in self.torques], [float(t) for t in tau])

    def outputs(self, x, names=None):
        """The plant's outputs ``names`` (all by default) in state ``x``.

        Parameters
        ----------
        x : numpy.ndarray
            The plant's continuous states.
        names : sequence of str, optional

        Returns
        -------
        numpy.ndarray
        """
        self._at(x, np.zeros(len(self.torques)))
        names = self.p_out if names is None else names
        return dict(zip(names, self._me.getReal([self.p_vr[n] for n in names]), strict=True))

    def plant(self, x, tau):
        """The plant linearized at state ``x`` and torques ``tau``: a ``StateSpace``.

        Parameters
        ----------
        x : numpy.ndarray
            The plant's continuous states.
        tau : numpy.ndarray
            The four torques.

        Returns
        -------
        control.StateSpace
        """
        self._at(x, tau)
        vr, ders = self.p_vr, self.derivatives
        a = self._jacobian(self._me, vr, ders, self.states)
        b = self._jacobian(self._me, vr, ders, self.torques)
        c = self._jacobian(self._me, vr, self.p_out, self.states)
        d = self._jacobian(self._me, vr, self.p_out, self.torques)
        return control.ss(a, b, c, d, states=self.states, inputs=list(self.torques), outputs=self.p_out)

    def controller(self, measurement, reference):
        """The controller's gains at the given inputs (dicts by name): ``(tau, K_m, K_r)``.

        Parameters
        ----------
        measurement : dict
            The plant's outputs the controller reads, by name.
        reference : dict
            The trajectory's outputs it reads, by name.

        Returns
        -------
        tau : numpy.ndarray
            The torques.
        K_m, K_r : numpy.ndarray
            Their exact Jacobians with respect to the measurement and the reference.
        """
        vr = self.c_vr
        values = {**measurement, **reference}
        self._ctl.setReal([vr[n] for n in values], [float(v) for v in values.values()])
        tau = np.array(self._ctl.getReal([vr[n] for n in self.torques]))
        k_m = self._jacobian(self._ctl, vr, self.torques, self.measurement)
        k_r = self._jacobian(self._ctl, vr, self.torques, self.reference)
        return tau, k_m, k_r

    def closed_loop(self, x, reference):
        """The continuous closed loop linearized at plant state ``x`` and reference values
        ``reference`` (dict by name): ``A_cl = A + B K_m C_m``, a ``StateSpace`` with the
        plant's states and outputs.

        Parameters
        ----------
        x : numpy.ndarray
            The plant's continuous states.
        reference : dict
            The trajectory's outputs, by name.

        Returns
        -------
        control.StateSpace
        """
        measured = self.outputs(x, self.measurement)
        tau, k_m, _ = self.controller(measured, reference)
        p = self.plant(x, tau)
        rows = [self.p_out.index(n) for n in self.measurement]
        a_cl = p.A + p.B @ k_m @ p.C[rows, :]
        return control.ss(
            a_cl, np.zeros((self.n, 1)), p.C, np.zeros((len(self.p_out), 1)), states=self.states
        )

    def rest_state(self, q=None):
        """A state at rest: ``q`` (default: the paper's end configuration, the trajectory's
        plan at its end) with zero rates.

        Parameters
        ----------
        q : sequence of float, optional
            The configuration.

        Returns
        -------
        numpy.ndarray
        """
        if q is None:
            q = _planned_end(self)
        return np.concatenate([np.asarray(q, dtype=float), np.zeros(self.n - len(q))])

    def rest_reference(self, x):
        """The reference that holds the plant at rest in state ``x``: ``x_d`` its operational
        position (for the car also ``beta_d = phi + gamma``: P's), zero rates and accelerations.

        Parameters
        ----------
        x : numpy.ndarray
            A state at rest.

        Returns
        -------
        dict
        """
        out = self.outputs(x, ["x_E", "y_E", "x_F", "y_F"])
        ref = {f"{n}_d": v for n, v in out.items()}
        if self.platform == "car":
            angles = self.outputs(x, ["phi", "gamma"])
            ref["beta_d"] = angles["phi"] + angles["gamma"]
        for n in self.reference:
            ref.setdefault(n, 0.0)
        return ref

    def look_ahead(self):
        """The car controller's ``d_look`` (m)."""
        from mobman.poles import look_ahead

        return look_ahead(self.paths, self.controller_parameters)

    def free(self):
        for fmu in (self._me, self._ctl):
            fmu.terminate()
            fmu.freeInstance()


def _planned_end(lin):
    """The plan's configuration at its end (for the car the steering state is ``beta_d - phi_d``,
    spec §8, in (-180, 180] deg)."""
    from mobman.fmu import FmuInstance

    traj = FmuInstance(lin.paths["trajectory"], "plan")
    try:
        traj.enter_initialization(0.0, None)
        traj.set_parameters(_trajectory_parameters(lin.platform))
        traj.exit_initialization(0.0)
        for k in range(8):
            traj.step(float(k), 1.0)
        q = traj.get_reals(["x_F_d", "y_F_d", "phi_d", "theta_1_d", "theta_2_d"], 8.0)
        if lin.platform == "car":
            beta, phi = traj.get_reals(["beta_d", "phi_d"], 8.0)
            q.insert(3, float(np.angle(np.exp(1j * (beta - phi)))))
        return q
    finally:
        traj.free()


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
        from mobman.fmu import FmuInstance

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


#: The points of the motion where :func:`exact_report` takes the transition matrix (s).
ALONG = (1.0, 2.5, 4.0, 5.5)


@parameters(FMUS, PLATFORM)
def exact_report(fmus=None, platform="diff", controller_parameters=None, times=ALONG, delta=0.1):
    """The exact linearization of the closed loop at rest and along the motion.

    Parameters
    ----------
    controller_parameters : dict, optional
        The controller's estimates and gains by name (the 3-5 % set, other gains).
    times : sequence of float
        Points of the motion (s) where the transition matrix over ``delta`` is taken.
    delta : float
        Length of each transition (s).

    Returns
    -------
    dict
        ``poles`` and ``polynomial`` at rest, ``gap`` (largest relative gap of a coefficient to
        the designed polynomial), ``free`` (coordinates nothing restores at rest), the gains
        ``k_p``, ``k_v``, ``n_states``, and ``along``: ``(t, Phi_z continuous, Phi_z under the
        1 ms hold)`` at each time.
    """
    from mobman.master import ClosedLoop
    from mobman.poles import default_gains

    params = dict(controller_parameters or {})
    lin = Linearizer(fmus, controller_parameters=params, platform=platform)
    motion = ClosedLoop(fmus=fmus, parameters={"controller": params}, platform=platform).run(
        max(times) + delta
    )
    along = []
    try:
        poles, poly = rest_poles(lin)
        for t0 in times:
            k = round(t0 / (motion.time[1] - motion.time[0]))
            x0 = np.array([motion[f"plant.{n}"][k] for n in lin.states])
            along.append(
                (t0, transition(lin, x0, t0, delta=delta), transition(lin, x0, t0, delta=delta, hold=1e-3))
            )
    finally:
        lin.free()
    k_p, k_v = default_gains(lin.paths)
    k_p, k_v = params.get("k_p", k_p), params.get("k_v", k_v)
    free = 2 if platform == "car" else 1
    want = designed_rest_polynomial(k_p, k_v, free=free)
    gap = float(np.max(np.abs(poly - want) / np.maximum(1.0, np.abs(want))))
    return {
        "platform": platform,
        "poles": poles,
        "polynomial": poly,
        "gap": gap,
        "free": free,
        "k_p": k_p,
        "k_v": k_v,
        "n_states": lin.n,
        "delta": delta,
        "along": along,
    }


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
    from mobman.master import ClosedLoop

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


def _pairs(values):
    return [[float(np.real(p)), float(np.imag(p))] for p in np.ravel(values)]


@parameters(EXACT_REPORT)
def exact_report_json(report):
    """:func:`exact_report` as JSON-ready data (poles as ``[re, im]`` pairs).

    Returns
    -------
    dict
    """
    from mobman.poles import sampled_design

    d = report["delta"]
    return {
        "rest": {"poles": _pairs(report["poles"]), "polynomial_gap": report["gap"]},
        "along_the_motion": [
            {
                "t": t0,
                "continuous": _pairs(transition_poles(c, d)),
                "hold_1ms": _pairs(transition_poles(h, d)),
            }
            for t0, c, h in report["along"]
        ],
        "c2d_design_1ms": _pairs(sampled_design(report["k_p"], report["k_v"], 1e-3).real),
    }


@parameters(EXACT_REPORT)
def format_exact_report(report):
    """:func:`exact_report` as text.

    Returns
    -------
    str
    """
    from mobman.poles import sampled_design

    poles, d = report["poles"], report["delta"]
    errors = poles[np.abs(poles) > 1e-6]
    zero = ", ".join(f"{p.real:.1e}" for p in poles[np.abs(poles) <= 1e-6])
    if report["platform"] == "car":
        unrestored = f"  2 poles at {zero}: the heading phi and the fork's turn about P, which nothing restores at rest"
    else:
        unrestored = f"  1 pole at {zero}: the heading phi, which nothing restores while F is held"
    k_p, k_v = report["k_p"], report["k_v"]
    lines = [
        "exact linearization (fmi2GetDirectionalDerivative) of the continuous closed loop, at rest",
        f"in the plan's end configuration, in the plant's {report['n_states']} states:",
        "  8 error poles: " + ", ".join(f"{p.real:.6f}{p.imag:+.1e}j" for p in errors),
        unrestored,
        f"  characteristic polynomial vs (s^2 + {k_v:g} s + {k_p:g})^4 s^{report['free']}: "
        f"largest relative gap {report['gap']:.1e}",
        f"along the motion: the 8 error poles log(eig(Phi_z)) / {d:g} s of the transition matrix over",
        f"{d:g} s in z = [e, e_dot] (real parts; a double pole shows as a close pair):",
    ]
    for t0, cont, held in report["along"]:
        for what, phi_z in (("continuous control: ", cont), ("1 ms sample and hold:", held)):
            lines.append(
                f"  t = {t0:g} s, {what} " + " ".join(f"{x.real:7.3f}" for x in transition_poles(phi_z, d))
            )
    sampled = sampled_design(k_p, k_v, 1e-3).real
    lines.append(f"  python-control c2d of the design under the 1 ms hold: {sampled[0]:.3f}/{sampled[1]:.3f}")
    return "\n".join(lines)
