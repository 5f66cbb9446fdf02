"""Issue 13: the plant as Model Exchange, and the exact directional derivatives of the plant
and the controller, checked from outside through fmpy."""

import subprocess
import sys
from pathlib import Path

import numpy as np
from bench_helpers import (
    STATE,
    TORQUES,
    MePlant,
    assert_both_interfaces_and_the_states,
    controller_matches_central_differences,
    cosim_reference,
    cvode_reproduces_the_co_simulation_plant,
    dependencies_are_the_exact_sparsity,
    torque_signal,
)

from conftest import DIST

PLANT = DIST / "mobman_plant.fmu"
CONTROLLER = DIST / "mobman_controller.fmu"
#: The plant's 9 continuous states (spec §3.2): its outputs without E's position.
STATES = STATE[2:]


def test_the_model_description_declares_both_interfaces_and_the_states():
    # The state vector is the order of the derivatives (spec §3.2).
    assert_both_interfaces_and_the_states(PLANT, CONTROLLER, STATES)


def test_cvode_on_the_model_exchange_plant_reproduces_the_co_simulation_plant():
    cs = cvode_reproduces_the_co_simulation_plant(PLANT, "diff", STATES, 13, 3.0)
    assert np.abs(cs[-1, 5:]).max() > 1.0  # the plant did move


def test_fmpy_command_line_runs_the_model_exchange_plant(tmp_path):
    signal, levels = torque_signal("diff", 13, 3.0, stop=1.0)
    inp = tmp_path / "torques.csv"
    np.savetxt(inp, signal.view((float, 5)), delimiter=",", header=",".join(signal.dtype.names), comments="")
    out = tmp_path / "me.csv"
    cmd = [
        str(Path(sys.executable).parent / "fmpy"),
        "simulate",
        str(PLANT),
        "--interface-type",
        "ModelExchange",
        "--solver",
        "CVode",
        "--relative-tolerance",
        "1e-10",
        "--stop-time",
        "1",
        "--output-interval",
        "0.01",
        "--input-file",
        str(inp),
        "--output-file",
        str(out),
    ]
    r = subprocess.run(cmd, capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    data = np.genfromtxt(out, delimiter=",", names=True)
    assert data["time"][-1] == 1.0
    end = np.array([data[n][-1] for n in STATES])
    cs = cosim_reference("diff", levels, STATES)[-1]
    assert (np.abs(end - cs) / np.maximum(1.0, np.abs(cs))).max() <= 1e-7


def test_plant_directional_derivatives_are_the_limit_of_central_differences():
    # At random states and torques, each column of the Jacobian of the derivatives and outputs
    # with respect to the states and inputs, from fmi2GetDirectionalDerivative, against central
    # differences of the same FMU over a sweep of steps: the error falls as h^2 to the FMU's
    # value (and then rises with rounding); the best step agrees to 1e-7 relative.
    me = MePlant(PLANT)
    rng = np.random.default_rng(7)
    unknowns = [f"der({s})" for s in STATES] + ["x_E", "y_E", "x_E_dot", "y_E_dot", "kinetic_energy"]
    knowns = list(STATES) + list(TORQUES)
    u_vr = [me.vr[n] for n in unknowns]
    steps = [1e-2, 1e-3, 1e-4, 1e-5, 1e-6]
    try:
        for _ in range(10):
            elbow = rng.choice([-1, 1]) * rng.uniform(0.3, 2.8)
            x = np.concatenate([rng.uniform(-2, 2, 2), rng.uniform(-3, 3, 2), [elbow], rng.uniform(-5, 5, 4)])
            tau = rng.uniform(-5, 5, 4)
            base = np.concatenate([x, tau])
            for j, k in enumerate(knowns):
                me.at(x, tau)
                exact = np.array(me.fmu.getDirectionalDerivative(u_vr, [me.vr[k]], [1.0]))
                errors = []
                for h in steps:
                    hi, lo = base.copy(), base.copy()
                    hi[j] += h
                    lo[j] -= h
                    fd = (me.values(hi[:9], hi[9:], unknowns) - me.values(lo[:9], lo[9:], unknowns)) / (2 * h)
                    errors.append(np.abs(fd - exact).max() / max(1e-3, np.abs(exact).max()))
                assert min(errors) <= 1e-7, (k, errors)
                if errors[0] > 1e-6:
                    assert 30 <= errors[0] / errors[1] <= 300, (k, errors)
    finally:
        me.free()


def test_controller_directional_derivatives_against_central_differences():
    controller_matches_central_differences(CONTROLLER, seed=5, points=5)


def _random_state(rng):
    elbow = rng.choice([-1, 1]) * rng.uniform(0.3, 2.8)
    return np.concatenate([rng.uniform(-2, 2, 2), rng.uniform(-3, 3, 2), [elbow], rng.uniform(-5, 5, 4)])


def test_declared_dependencies_are_the_sparsity_of_the_exact_jacobian():
    # ModelStructure's dependencies (spec §3.3) are exact. constraint_residual = A(q) S(q) v_dot
    # is identically zero: its derivative is rounding (1e-17), like its value.
    dependencies_are_the_exact_sparsity(PLANT, _random_state, seed=11, residual_limit=1e-15)
