"""Helpers for the test-bench tests: a plant FMU alone (differential drive or car), driven with
given torques."""

import numpy as np

from mobman import FmuInstance, find_fmus

TORQUES = ("tau_l", "tau_r", "tau_1", "tau_2")
#: The plant's outputs that are its state with E's position: q = (x_F, y_F, phi, theta_1,
#: theta_2) and the four independent velocities, after x_E, y_E.
STATE = tuple("x_E y_E x_F y_F phi theta_1 theta_2 theta_l_dot theta_r_dot theta_1_dot theta_2_dot".split())


#: The car plant's torques and its state as outputs (spec §8): q, then v.
CAR_TORQUES = ("tau_w", "tau_g", "tau_1", "tau_2")
CAR_STATE = tuple("x_F y_F phi gamma theta_1 theta_2 omega gamma_dot theta_1_dot theta_2_dot".split())


class Plant:
    """A plant FMU on its own: set torques, step, read outputs."""

    def __init__(self, name="plant", platform="diff"):
        self.torques = CAR_TORQUES if platform == "car" else TORQUES
        self.fmu = FmuInstance(find_fmus(platform=platform)["plant"], name)
        self.fmu.enter_initialization(0.0, None)
        self.fmu.exit_initialization(0.0)
        self.t = 0.0

    def step(self, tau, h):
        self.fmu.set_parameters(dict(zip(self.torques, tau, strict=True)), self.t)
        self.fmu.step(self.t, h)
        self.t += h

    def read(self, names):
        return np.array(self.fmu.get_reals(list(names), self.t))

    def free(self):
        self.fmu.free()

    def energy_balance(self, velocities, torque, h=1e-3):
        """Torques ``torque(t)`` held on ``h`` intervals for 1 s, the velocities read every
        ``h / 2``: the kinetic energy then, the work ``tau . v`` by Simpson's rule, and the
        kinetic energy after 7 s more at zero torque."""
        work = 0.0
        v = self.read(velocities)
        for k in range(1000):
            tau = torque(k * h)
            self.step(tau, h / 2)
            mid = self.read(velocities)
            self.step(tau, h / 2)
            end = self.read(velocities)
            work += tau @ (v + 4 * mid + end) * h / 6
            v = end
        ke = self.read(["kinetic_energy"])[0]
        for _ in range(7000):
            self.step(np.zeros(4), h)
        return ke, work, self.read(["kinetic_energy"])[0]


def assert_both_interfaces_and_the_states(plant, controller, states):
    """The plant's model description declares Model Exchange beside Co-Simulation, both with
    directional derivatives, its continuous states in the order of ``states`` (the order of the
    derivatives), named ``der(...)``, and no event indicators; the controller gives directional
    derivatives too."""
    from fmpy import read_model_description

    md = read_model_description(str(plant))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.providesDirectionalDerivative and md.coSimulation.providesDirectionalDerivative
    assert [d.variable.derivative.name for d in md.derivatives] == list(states)
    assert [d.variable.name for d in md.derivatives] == [f"der({s})" for s in states]
    assert md.numberOfEventIndicators == 0
    assert read_model_description(str(controller)).coSimulation.providesDirectionalDerivative


def torque_signal(platform, seed, scale, stop=2.0, grid=0.1):
    """Random torques of ``platform``'s plant, ``scale`` each, piecewise constant on a 0.1 s grid
    (each switch listed twice: an input event), as fmpy's input and as the levels."""
    rng = np.random.default_rng(seed)
    levels = rng.uniform(-1.0, 1.0, size=(round(stop / grid), 4)) * np.asarray(scale)
    rows = []
    for k, level in enumerate(levels):
        rows.append((k * grid, *level))
        rows.append(((k + 1) * grid, *level))
    names = CAR_TORQUES if platform == "car" else TORQUES
    return np.array(rows, dtype=[("time", "f8")] + [(n, "f8") for n in names]), levels


def cosim_reference(platform, levels, states, grid=0.1, h=0.01):
    """The co-simulation plant under ``levels``: ``states`` at every ``h``."""
    plant = Plant("cs", platform=platform)
    try:
        out = [plant.read(states)]
        for level in levels:
            for _ in range(round(grid / h)):
                plant.step(level, h)
                out.append(plant.read(states))
    finally:
        plant.free()
    return np.array(out)


def cvode_reproduces_the_co_simulation_plant(path, platform, states, seed, scale):
    """fmpy's CVode on the Model Exchange plant at ``path`` against the co-simulation plant
    under the same random torques (2 s); returns the co-simulation run."""
    from fmpy import simulate_fmu

    signal, levels = torque_signal(platform, seed, scale)
    me = simulate_fmu(
        str(path),
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=1e-10,
        input=signal,
        output_interval=0.01,
        stop_time=2.0,
    )
    cs = cosim_reference(platform, levels, states)
    # fmpy records the input events twice (before and after); the states are continuous there.
    rows = [np.nonzero(np.abs(me["time"] - t) < 1e-9)[0][-1] for t in np.arange(len(cs)) * 0.01]
    got = np.column_stack([me[n][rows] for n in states])
    # To 1e-7 of each signal's range (CVode at rtol 1e-10 over 2 s of a plant spun up to
    # 10 rad/s; measured 1.6e-8 relative, 1.7e-7 rad/s absolute on theta_2_dot).
    range_ = np.maximum(1.0, np.ptp(cs, axis=0))
    assert (np.abs(got - cs).max(axis=0) / range_).max() <= 1e-7, np.abs(got - cs).max(axis=0)
    return cs


def fmpy_slave(path, name):
    """The FMU at ``path`` as fmpy's Co-Simulation class of its edition, instantiated as
    ``name``: ``(model description, value references by name, instance)``."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave
    from fmpy.fmi3 import FMU3Slave

    md = read_model_description(str(path))
    three = md.fmiVersion.startswith("3")
    fmu = (FMU3Slave if three else FMU2Slave)(
        guid=md.instantiationToken if three else md.guid,
        unzipDirectory=extract(str(path)),
        modelIdentifier=md.coSimulation.modelIdentifier,
        instanceName=name,
    )
    fmu.instantiate()
    return md, {v.name: v.valueReference for v in md.modelVariables}, fmu


def controller_matches_central_differences(path, seed, points):
    """The controller FMU's ``fmi2GetDirectionalDerivative`` of every output for every input,
    at ``points`` random inputs (``theta_2`` away from the arm's singularity), against central
    differences of its outputs: the best of four steps within 1e-7 relative."""
    md, vr, fmu = fmpy_slave(path, "c")
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    rng = np.random.default_rng(seed)
    i_vr, o_vr = [vr[n] for n in inputs], [vr[n] for n in outputs]

    def f(point):
        fmu.setReal(i_vr, list(point))
        return np.array(fmu.getReal(o_vr))

    try:
        for _ in range(points):
            u = rng.uniform(-1, 1, len(inputs))
            u[inputs.index("theta_2")] = -rng.uniform(0.3, 2.8)
            for j in range(len(inputs)):
                f(u)
                exact = np.array(fmu.getDirectionalDerivative(o_vr, [i_vr[j]], [1.0]))
                best = np.inf
                for h in (1e-3, 1e-4, 1e-5, 1e-6):
                    hi, lo = u.copy(), u.copy()
                    hi[j] += h
                    lo[j] -= h
                    fd = (f(hi) - f(lo)) / (2 * h)
                    best = min(best, np.abs(fd - exact).max() / max(1e-3, np.abs(exact).max()))
                assert best <= 1e-7, (inputs[j], best)
    finally:
        fmu.terminate()
        fmu.freeInstance()


class MePlant:
    """A plant FMU as a Model Exchange instance in Continuous-Time Mode (fmpy's FMI 2.0 API):
    its states in the order of its derivatives, its torques the inputs."""

    def __init__(self, path, name="me"):
        import ctypes

        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Model

        self.c = ctypes
        self.md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.states = [d.variable.derivative.name for d in self.md.derivatives]
        self.torques = [v.name for v in self.md.modelVariables if v.causality == "input"]
        self.n = len(self.states)
        self.fmu = FMU2Model(
            guid=self.md.guid,
            unzipDirectory=extract(str(path)),
            modelIdentifier=self.md.modelExchange.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.fmu.newDiscreteStates()
        self.fmu.enterContinuousTimeMode()

    def at(self, x, tau):
        self.fmu.setContinuousStates((self.c.c_double * self.n)(*x), self.n)
        self.fmu.setReal([self.vr[n] for n in self.torques], list(tau))

    def values(self, x, tau, unknowns):
        """The derivatives (``der(...)``) and outputs named in ``unknowns`` at ``x``, ``tau``."""
        self.at(x, tau)
        dx = (self.c.c_double * self.n)()
        self.fmu.getDerivatives(dx, self.n)
        ders = dict(zip([f"der({s})" for s in self.states], list(dx), strict=True))
        outs = iter(self.fmu.getReal([self.vr[n] for n in unknowns if not n.startswith("der(")]))
        return np.array([ders[n] if n.startswith("der(") else next(outs) for n in unknowns])

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def dependencies_are_the_exact_sparsity(path, random_state, seed, residual_limit):
    """ModelStructure's dependencies are exact: at random states (``random_state(rng)``) and
    torques every Jacobian entry outside them is exactly zero (the constraint residual's, which
    vanishes identically, within ``residual_limit``), and every declared one is nonzero
    somewhere."""
    me = MePlant(path)
    knowns = me.states + me.torques
    unknowns = me.md.outputs + me.md.derivatives
    rng = np.random.default_rng(seed)
    seen = {u.variable.name: np.zeros(len(knowns)) for u in unknowns}
    try:
        for _ in range(5):
            me.at(random_state(rng), rng.uniform(-3, 3, len(me.torques)))
            u_vr = [u.variable.valueReference for u in unknowns]
            for j, k in enumerate(knowns):
                col = me.fmu.getDirectionalDerivative(u_vr, [me.vr[k]], [1.0])
                for u, value in zip(unknowns, col, strict=True):
                    seen[u.variable.name][j] = max(seen[u.variable.name][j], abs(value))
    finally:
        me.free()
    for u in unknowns:
        declared = {d.name for d in u.dependencies}
        for j, k in enumerate(knowns):
            value = seen[u.variable.name][j]
            if k in declared:
                assert value > 0, f"{u.variable.name} is declared to depend on {k}"
            else:
                limit = residual_limit if u.variable.name == "constraint_residual" else 0.0
                assert value <= limit, f"{u.variable.name} depends on {k} ({value}) but does not declare it"
