"""spec §8: the car plant as Model Exchange, and the exact directional derivatives of the car
plant and the car controller, checked from outside through fmpy."""

import ctypes

import numpy as np
from bench_helpers import CAR_STATE, CAR_TORQUES, Plant
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model, FMU2Slave

from conftest import DIST

PLANT = DIST / "mobman_car_plant.fmu"
CONTROLLER = DIST / "mobman_car_controller.fmu"


def _vr(md):
    return {v.name: v.valueReference for v in md.modelVariables}


def test_the_car_plant_declares_both_interfaces_and_its_10_states():
    md = read_model_description(str(PLANT))
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.providesDirectionalDerivative and md.coSimulation.providesDirectionalDerivative
    states = [d.variable.derivative.name for d in md.derivatives]
    assert states == list(CAR_STATE)
    assert md.numberOfEventIndicators == 0
    assert read_model_description(str(CONTROLLER)).coSimulation.providesDirectionalDerivative


def _torques(stop=2.0, grid=0.1):
    """Torques piecewise constant on a 0.1 s grid (each switch listed twice: an input event)."""
    rng = np.random.default_rng(21)
    levels = rng.uniform(-1.0, 1.0, size=(round(stop / grid), 4)) * [2.0, 0.2, 1.5, 0.5]
    rows = []
    for k, level in enumerate(levels):
        rows.append((k * grid, *level))
        rows.append(((k + 1) * grid, *level))
    return np.array(rows, dtype=[("time", "f8")] + [(n, "f8") for n in CAR_TORQUES]), levels


def test_cvode_on_the_model_exchange_car_plant_reproduces_the_co_simulation_plant():
    signal, levels = _torques()
    me = simulate_fmu(
        str(PLANT),
        fmi_type="ModelExchange",
        solver="CVode",
        relative_tolerance=1e-10,
        input=signal,
        output_interval=0.01,
        stop_time=2.0,
    )
    plant = Plant("car cs", platform="car")
    try:
        cs = [plant.read(CAR_STATE)]
        for level in levels:
            for _ in range(10):
                plant.step(level, 0.01)
                cs.append(plant.read(CAR_STATE))
    finally:
        plant.free()
    cs = np.array(cs)
    rows = [np.nonzero(np.abs(me["time"] - t) < 1e-9)[0][-1] for t in np.arange(len(cs)) * 0.01]
    got = np.column_stack([me[n][rows] for n in CAR_STATE])
    scale = np.maximum(1.0, np.ptp(cs, axis=0))
    assert (np.abs(got - cs).max(axis=0) / scale).max() <= 1e-7, np.abs(got - cs).max(axis=0)
    assert np.abs(cs[-1, 6:]).max() > 0.5  # the plant did move


class _Me:
    """The car plant as a Model Exchange instance, in Continuous-Time Mode."""

    def __init__(self):
        self.md = read_model_description(str(PLANT))
        self.vr = _vr(self.md)
        self.fmu = FMU2Model(
            guid=self.md.guid,
            unzipDirectory=extract(str(PLANT)),
            modelIdentifier=self.md.modelExchange.modelIdentifier,
            instanceName="car me",
        )
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.fmu.newDiscreteStates()
        self.fmu.enterContinuousTimeMode()

    def at(self, x, tau):
        self.fmu.setContinuousStates((ctypes.c_double * 10)(*x), 10)
        self.fmu.setReal([self.vr[n] for n in CAR_TORQUES], list(tau))

    def values(self, x, tau, unknowns):
        self.at(x, tau)
        dx = (ctypes.c_double * 10)()
        self.fmu.getDerivatives(dx, 10)
        ders = dict(zip([f"der({s})" for s in CAR_STATE], list(dx), strict=True))
        outs = iter(self.fmu.getReal([self.vr[n] for n in unknowns if not n.startswith("der(")]))
        return np.array([ders[n] if n.startswith("der(") else next(outs) for n in unknowns])

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def _random_state(rng):
    elbow = rng.choice([-1, 1]) * rng.uniform(0.3, 2.8)
    return np.concatenate([rng.uniform(-2, 2, 2), rng.uniform(-3, 3, 3), [elbow], rng.uniform(-3, 3, 4)])


def test_car_plant_directional_derivatives_are_the_limit_of_central_differences():
    me = _Me()
    rng = np.random.default_rng(8)
    unknowns = [f"der({s})" for s in CAR_STATE] + ["x_E", "y_E", "x_E_dot", "phi_dot", "kinetic_energy"]
    knowns = list(CAR_STATE) + list(CAR_TORQUES)
    u_vr = [me.vr[n] for n in unknowns]
    try:
        for _ in range(8):
            x, tau = _random_state(rng), rng.uniform(-3, 3, 4)
            base = np.concatenate([x, tau])
            for j, k in enumerate(knowns):
                me.at(x, tau)
                exact = np.array(me.fmu.getDirectionalDerivative(u_vr, [me.vr[k]], [1.0]))
                best = np.inf
                for h in (1e-3, 1e-4, 1e-5, 1e-6):
                    hi, lo = base.copy(), base.copy()
                    hi[j] += h
                    lo[j] -= h
                    fd = (me.values(hi[:10], hi[10:], unknowns) - me.values(lo[:10], lo[10:], unknowns)) / (
                        2 * h
                    )
                    best = min(best, np.abs(fd - exact).max() / max(1e-3, np.abs(exact).max()))
                assert best <= 1e-7, (k, best)
    finally:
        me.free()


def test_car_controller_directional_derivatives_against_central_differences():
    md = read_model_description(str(CONTROLLER))
    vr = _vr(md)
    inputs = [v.name for v in md.modelVariables if v.causality == "input"]
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    fmu = FMU2Slave(
        guid=md.guid,
        unzipDirectory=extract(str(CONTROLLER)),
        modelIdentifier="mobman_car_controller",
        instanceName="c",
    )
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    rng = np.random.default_rng(6)
    i_vr, o_vr = [vr[n] for n in inputs], [vr[n] for n in outputs]
    try:
        for _ in range(4):
            u = rng.uniform(-1, 1, len(inputs))
            u[inputs.index("theta_2")] = -rng.uniform(0.3, 2.8)

            def f(point):
                fmu.setReal(i_vr, list(point))
                return np.array(fmu.getReal(o_vr))

            for j in range(len(inputs)):
                f(u)
                exact = np.array(fmu.getDirectionalDerivative(o_vr, [i_vr[j]], [1.0]))
                best = np.inf
                for h in (1e-3, 1e-4, 1e-5, 1e-6):
                    hi, lo = u.copy(), u.copy()
                    hi[j] += h
                    lo[j] -= h
                    best = min(
                        best, np.abs((f(hi) - f(lo)) / (2 * h) - exact).max() / max(1e-3, np.abs(exact).max())
                    )
                assert best <= 1e-7, (inputs[j], best)
    finally:
        fmu.terminate()
        fmu.freeInstance()


def test_declared_dependencies_are_the_sparsity_of_the_exact_car_jacobian():
    me = _Me()
    md = me.md
    knowns = list(CAR_STATE) + list(CAR_TORQUES)
    unknowns = md.outputs + md.derivatives
    rng = np.random.default_rng(12)
    seen = {u.variable.name: np.zeros(len(knowns)) for u in unknowns}
    try:
        for _ in range(5):
            me.at(_random_state(rng), rng.uniform(-3, 3, 4))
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
                # Both constraint rows vanish identically: their derivatives are rounding.
                limit = 1e-14 if u.variable.name == "constraint_residual" else 0.0
                assert value <= limit, f"{u.variable.name} depends on {k} ({value}) but does not declare it"
