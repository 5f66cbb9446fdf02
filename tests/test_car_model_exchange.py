"""spec §8: the car plant as Model Exchange, and the exact directional derivatives of the car
plant and the car controller, checked from outside through fmpy."""

import numpy as np
from bench_helpers import (
    CAR_STATE,
    CAR_TORQUES,
    MePlant,
    assert_both_interfaces_and_the_states,
    controller_matches_central_differences,
    cvode_reproduces_the_co_simulation_plant,
    dependencies_are_the_exact_sparsity,
)

from conftest import DIST

PLANT = DIST / "mobman_car_plant.fmu"
CONTROLLER = DIST / "mobman_car_controller.fmu"


def test_the_car_plant_declares_both_interfaces_and_its_10_states():
    assert_both_interfaces_and_the_states(PLANT, CONTROLLER, CAR_STATE)


def test_cvode_on_the_model_exchange_car_plant_reproduces_the_co_simulation_plant():
    cs = cvode_reproduces_the_co_simulation_plant(PLANT, "car", CAR_STATE, 21, [2.0, 0.2, 1.5, 0.5])
    assert np.abs(cs[-1, 6:]).max() > 0.5  # the plant did move


def _random_state(rng):
    elbow = rng.choice([-1, 1]) * rng.uniform(0.3, 2.8)
    return np.concatenate([rng.uniform(-2, 2, 2), rng.uniform(-3, 3, 3), [elbow], rng.uniform(-3, 3, 4)])


def test_car_plant_directional_derivatives_are_the_limit_of_central_differences():
    me = MePlant(PLANT, "car me")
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
    controller_matches_central_differences(CONTROLLER, seed=6, points=4)


def test_declared_dependencies_are_the_sparsity_of_the_exact_car_jacobian():
    # Both constraint rows vanish identically: their derivatives are rounding.
    dependencies_are_the_exact_sparsity(PLANT, _random_state, seed=12, residual_limit=1e-14)
