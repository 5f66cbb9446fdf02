"""spec §5's figures from the built FMUs driven through fmpy by the test-bench master."""

import numpy as np
import pytest
from bench_helpers import STATE, Plant

from mobman import ClosedLoop, FmuError, parameter_error_set
from mobman.analysis.design import design_response
from mobman.scenario.facts import nominal_parameters


@pytest.fixture(scope="module")
def exact():
    return ClosedLoop().run(8.0)


@pytest.fixture(scope="module")
def with_errors():
    return ClosedLoop(parameters={"controller": parameter_error_set(nominal_parameters())}).run(8.0)


def deviation_from_design(result):
    """Largest |e - e_design| over all axes, the design response from python-control."""
    e = result.errors()
    t = result.time
    e_dot0 = np.array(
        [
            result[f"trajectory.{a}_dot_d"][0] - result[f"plant.{a}_dot"][0]
            for a in ("x_E", "y_E", "x_F", "y_F")
        ]
    )
    worst = 0.0
    for axis in range(4):
        ref = design_response(t, e[0, axis], e_dot0[axis])
        worst = max(worst, float(np.abs(e[:, axis] - ref).max()))
    return worst


def test_error_follows_python_controls_design_response(exact):
    # 1e-4 m (spec §5): the sample and hold of 1 ms perturbs the designed response.
    gap = deviation_from_design(exact)
    assert gap <= 1e-4, gap
    assert np.abs(exact.errors()[-1]).max() <= 1e-8


def test_the_gap_to_the_design_shrinks_with_the_step(exact):
    half = ClosedLoop(step=5e-4).run(8.0)
    ratio = deviation_from_design(exact) / deviation_from_design(half)
    # First order in h: halving the step halves the gap (within 20 %).
    assert 1.6 <= ratio <= 2.4, ratio


def test_communication_points_are_k_h(exact):
    assert np.array_equal(exact.time, np.arange(8001) * 1e-3)
    # The controller read the plant at the same point (no step of delay): e is x_d - x of that row.
    e = exact.errors()[:, 0]
    assert np.array_equal(e, exact["trajectory.x_E_d"] - exact["plant.x_E"])


def test_parameter_errors_still_converge(exact, with_errors):
    after = exact.time >= 1.5
    e_exact, e_err = np.abs(exact.errors()), np.abs(with_errors.errors())
    assert np.abs(e_err[-1]).max() <= 1e-5
    # Millimetres with 3-5 % errors against hundredths of a millimetre with exact parameters.
    assert 1e-3 <= e_err[after].max() <= 1e-2
    assert 1e-5 <= e_exact[after].max() <= 1e-4


def test_constraint_holds_throughout(exact, with_errors):
    # spec §5's figure as the plant reports it (A(q) q_dot with q_dot = S v_dot: rounding only);
    # the test below checks the same physics from the outputs alone.
    for r in (exact, with_errors):
        assert np.abs(r["plant.constraint_residual"]).max() <= 1e-12


def test_the_axle_midpoint_never_slips_sideways_by_finite_differences(exact, with_errors):
    # Issue 14: from the output positions and heading only (not from S v_dot), the velocity of G
    # (F - l_G (cos phi, sin phi)) by central differences in time has no sideways component, to
    # the accuracy of the difference, which the same difference of F against the plant's own
    # x_F_dot, y_F_dot measures. A slipping model would show a sideways speed of the order of
    # the platform's (0.5 m/s).
    l_g = nominal_parameters()["l_G"]
    for r in (exact, with_errors):
        h = r.time[1] - r.time[0]
        x_f, y_f, phi = r["plant.x_F"], r["plant.y_F"], r["plant.phi"]
        c, s = np.cos(phi), np.sin(phi)
        g_x, g_y = x_f - l_g * c, y_f - l_g * s

        def d(x, h=h):
            return (x[2:] - x[:-2]) / (2 * h)

        sideways = -s[1:-1] * d(g_x) + c[1:-1] * d(g_y)
        forward = c[1:-1] * d(g_x) + s[1:-1] * d(g_y)
        fd_error = max(
            np.abs(d(x_f) - r["plant.x_F_dot"][1:-1]).max(), np.abs(d(y_f) - r["plant.y_F_dot"][1:-1]).max()
        )
        assert np.abs(forward).max() > 0.1  # the platform does move
        assert fd_error < 1e-3
        assert np.abs(sideways).max() <= fd_error, (np.abs(sideways).max(), fd_error)


def test_fmu_warnings_reach_the_result_with_their_time():
    # Issue 14, spec §4: the plant starts with the elbow almost stretched, so the controller
    # damps its inverse of J_a and warns once, with fmi2Warning; the run goes on, and the
    # result keeps the warning with the time it came at.
    result = ClosedLoop(parameters={"plant": {"theta_2_start": 0.01}}).run(0.05)
    warnings = result.warnings()
    assert len(warnings) == 1, result.messages
    t, fmu, message = warnings[0]
    assert (t, fmu, message.level) == (0.0, "controller", "Warning")
    assert "singularity" in message.text and "det_J_a" in message.text
    from mobman.scenario.runs import report_messages

    class Sink(list):
        def write(self, text):
            self.append(text)

    sink = Sink()
    report_messages(result, stream=sink)
    assert "controller at t = 0 s: Warning:" in "".join(sink)


def test_heading_is_internal_dynamics_and_angles_are_not_wrapped(exact):
    # spec §2: phi departs from the plan by up to about 115 degrees, then settles a few degrees off.
    dphi = np.degrees(exact["plant.phi"] - exact["trajectory.phi_d"])
    assert 90.0 <= np.abs(dphi).max() <= 140.0
    assert np.abs(dphi[-1]) <= 15.0
    assert np.abs(np.diff(exact["plant.theta_1"])).max() < 0.05


def test_kinetic_energy_balance_of_the_plant():
    """Torques held on 1 ms intervals, sampled every 0.5 ms: Simpson's rule gives the work; with
    zero torque afterwards the energy stays put."""
    plant = Plant()
    try:
        ke, work, coasted = plant.energy_balance(
            STATE[7:], lambda t: np.array([2.0 * np.sin(3 * t), -1.5 * np.cos(2 * t), 0.4, -0.2 * t])
        )
        assert ke > 0.1
        assert abs(ke - work) <= 1e-8 * ke
        assert abs(coasted / ke - 1) <= 1e-10
    finally:
        plant.free()


def test_step_independence_of_the_plant():
    """A torque piecewise constant on a 0.1 s grid: the same state at 1e-4 s or 0.1 s steps."""

    def run(h):
        plant = Plant(f"plant_{h:g}")
        try:
            per = round(0.1 / h)
            for k in range(20):
                tau = (1.5 * np.sin(0.9 * k), -np.cos(0.4 * k), 0.3 * np.sin(1.7 * k), 0.2)
                for _ in range(per):
                    plant.step(tau, h)
            return plant.read(STATE)
        finally:
            plant.free()

    fine, coarse = run(1e-4), run(0.1)
    assert np.abs(fine - coarse).max() <= 1e-9 * np.abs(fine).max()


def test_a_failing_fmu_raises_naming_it_and_frees_the_instances(monkeypatch):
    from mobman.fmi import instance as fmu_module

    freed = []
    original = fmu_module.FmuInstance.free

    def counting_free(self):
        if self._live:
            freed.append(self.name)
        original(self)

    monkeypatch.setattr(fmu_module.FmuInstance, "free", counting_free)
    bad_plan = ClosedLoop(parameters={"trajectory": {"crack_amplitude": 0.08}})
    with pytest.raises(FmuError) as err:
        bad_plan.run(1.0)
    assert err.value.fmu == "trajectory" and err.value.call == "fmi2ExitInitializationMode"
    assert "t = 0.3" in str(err.value) and "singularity" in str(err.value)
    assert sorted(freed) == ["controller", "plant", "trajectory"]

    freed.clear()
    # The largest gains the controller accepts (GAIN_RANGE): the 1 ms hold makes the loop diverge.
    unstable = ClosedLoop(parameters={"controller": {"k_p": 1e6, "k_v": 1e6}})
    with pytest.raises(FmuError) as err:
        unstable.run(1.0)
    assert err.value.time > 0.0 and err.value.fmu in ("plant", "controller")
    assert "not finite" in str(err.value) or "failed" in str(err.value)
    assert sorted(freed) == ["controller", "plant", "trajectory"]


def test_any_parameter_of_any_fmu_by_name():
    r = ClosedLoop(parameters={"controller": {"k_p": 25.0, "k_v": 10.0}}).run(0.2)
    assert r.time[-1] == pytest.approx(0.2)
    with pytest.raises(KeyError, match="no variable nope"):
        ClosedLoop(parameters={"plant": {"nope": 1.0}}).run(0.1)


def test_the_car_like_plan_is_refused_in_the_differential_drive_loop():
    # Issue 8: the differential drive's plant and controller on a car-like plan would give the
    # differential drive's answer silently; the message names the loop that plans it (spec §8).
    with pytest.raises(ValueError, match="use platform='car'"):
        ClosedLoop(parameters={"trajectory": {"platform": 2}})
