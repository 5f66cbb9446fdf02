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

    from mobman.analysis.linearize import Linearizer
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
from fmpy.fmi2 import FMU2Model, FMU2Slave, fmi2Real, fmi2ValueReference

from mobman.fmi.description import find_fmus, read_description

TORQUES = ("tau_l", "tau_r", "tau_1", "tau_2")


def _trajectory_parameters(platform):
    return {"platform": 2} if platform == "car" else {}


def require_fmi2(paths):
    """The plant's model description, if the FMUs are FMI 2.0 editions (the linearization calls
    fmpy's FMI 2.0 Model Exchange API).

    Parameters
    ----------
    paths : dict
        The closed loop's FMUs (:func:`mobman.fmi.description.find_fmus`).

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
        Where the FMUs are (see :func:`mobman.fmi.description.find_fmus`).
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
        # One column per call into arrays made once (fmpy's getDirectionalDerivative makes
        # four per call: 0.6 of a car loop linearization's 1.1 s in it, 89,000 calls); its
        # fmi2GetDirectionalDerivative still checks the status.
        u = (fmi2ValueReference * len(unknowns))(*(vr[n] for n in unknowns))
        known, seed = (fmi2ValueReference * 1)(), (fmi2Real * 1)(1.0)
        column = (fmi2Real * len(unknowns))()
        out = np.empty((len(unknowns), len(knowns)))
        for j, k in enumerate(knowns):
            known[0] = vr[k]
            fmu.fmi2GetDirectionalDerivative(fmu.component, u, len(u), known, 1, seed, column)
            out[:, j] = column
        return out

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
        from mobman.scenario.facts import look_ahead

        return look_ahead(self.paths, self.controller_parameters)

    def free(self):
        """Frees the FMU instances the linearizer made."""
        for fmu in (self._me, self._ctl):
            fmu.terminate()
            fmu.freeInstance()


def _planned_end(lin):
    """The plan's configuration at its end (for the car the steering state is ``beta_d - phi_d``,
    spec §8, in (-180, 180] deg)."""
    from mobman.fmi.instance import FmuInstance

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
