"""spec §8: the car-like closed loop from the built car FMUs, driven through fmpy by the master.

The designed output is ``[E, P]``, P the look-ahead point on the fork; F's error is internal
dynamics, reported. Every figure here comes from the FMUs' outputs; the design from
python-control.
"""

import numpy as np
import pytest
from bench_helpers import CAR_STATE, Plant

from mobman import ClosedLoop, FmuError
from mobman.analysis.design import design_response
from mobman.analysis.poles import pair_gap, pole_report, stable
from mobman.fmi.description import read_description
from mobman.scenario.facts import look_ahead, paper_relative_errors


def car_nominal(paths):
    """The car plant's parameters (its truth), from its model description."""
    md = read_description(paths["plant"])
    names = set(paper_relative_errors(paths, "car"))
    return {v.name: float(v.start) for v in md.modelVariables if v.name in names}


def car_estimates(paths):
    """spec §8's 3-5 % estimates: spec §2's set without b, J_s +5 %, l -4 %."""
    errors = paper_relative_errors(paths, "car")
    return {n: v * (1 + errors[n]) for n, v in car_nominal(paths).items()}


@pytest.fixture(scope="module")
def exact_loop():
    return ClosedLoop(platform="car")


@pytest.fixture(scope="module")
def exact(exact_loop):
    return exact_loop.run(8.0)


@pytest.fixture(scope="module")
def errors_loop():
    loop = ClosedLoop(platform="car")
    return ClosedLoop(platform="car", parameters={"controller": car_estimates(loop.paths)})


@pytest.fixture(scope="module")
def with_errors(errors_loop):
    return errors_loop.run(8.0)


def p_rates(r, d):
    """``(P_dot_d - P_dot)`` from the signals: ``F_dot + d beta_dot n(beta)``, measured and planned."""
    beta = r["plant.phi"] + r["plant.gamma"]
    rate = r["plant.phi_dot"] + r["plant.gamma_dot"]
    beta_d, rate_d = r["trajectory.beta_d"], r["trajectory.beta_dot_d"]
    x = (
        r["trajectory.x_F_dot_d"]
        - d * rate_d * np.sin(beta_d)
        - (r["plant.x_F_dot"] - d * rate * np.sin(beta))
    )
    y = (
        r["trajectory.y_F_dot_d"]
        + d * rate_d * np.cos(beta_d)
        - (r["plant.y_F_dot"] + d * rate * np.cos(beta))
    )
    return x, y


def test_designed_errors_follow_python_controls_response(exact_loop, exact):
    d = look_ahead(exact_loop.paths)
    e = exact.errors()
    px, py = p_rates(exact, d)
    e_dot0 = [
        exact["trajectory.x_E_dot_d"][0] - exact["plant.x_E_dot"][0],
        exact["trajectory.y_E_dot_d"][0] - exact["plant.y_E_dot"][0],
        px[0],
        py[0],
    ]
    gaps = [np.abs(e[:, a] - design_response(exact.time, e[0, a], e_dot0[a])).max() for a in range(4)]
    # The start offset gives every axis something to correct.
    assert np.abs(e[0]).min() > 1e-3
    assert max(gaps) <= 1e-4, gaps
    assert np.abs(e[-1]).max() <= 1e-8


def test_the_controller_reports_p_from_measured_quantities(exact_loop, exact):
    # e_P = P_d - P with P = F + d u(phi + gamma) of the plant's outputs and P_d from the plan.
    d = look_ahead(exact_loop.paths)
    beta, beta_d = exact["plant.phi"] + exact["plant.gamma"], exact["trajectory.beta_d"]
    e_x = exact["trajectory.x_F_d"] + d * np.cos(beta_d) - exact["plant.x_F"] - d * np.cos(beta)
    e_y = exact["trajectory.y_F_d"] + d * np.sin(beta_d) - exact["plant.y_F"] - d * np.sin(beta)
    assert np.abs(e_x - exact["controller.e_x_P"]).max() <= 1e-15
    assert np.abs(e_y - exact["controller.e_y_P"]).max() <= 1e-15


def test_base_error_decays_as_internal_dynamics(exact):
    t, e_f = exact.time, np.abs(exact.base_errors())
    # It starts at the offset (2 cm on each axis) and is not designed, yet settles as the
    # platform travels (spec §8: below 2e-5 m from 2 s on).
    assert np.allclose(e_f[0], 0.02, atol=1e-12)
    assert e_f[t >= 2.0].max() <= 2e-5
    assert e_f[-1].max() <= 1e-6


def test_the_fork_passes_minus_90_degrees_near_the_cusp_while_det_j_stays_away_from_0(exact_loop, exact):
    t, gamma = exact.time, exact["plant.gamma"]
    # The cusp: the plan's signed steering angle in (-90, 90] jumps by about pi there.
    jump = np.nonzero(np.abs(np.diff(exact["trajectory.gamma_d"])) > 1.0)[0]
    assert len(jump) == 1
    t_cusp = t[jump[0]]
    assert 3.0 < t_cusp < 4.5
    crossings = t[np.nonzero(np.diff(np.sign(gamma + np.pi / 2)))[0]]
    assert len(crossings) == 1 and abs(crossings[0] - t_cusp) <= 0.5, (crossings, t_cusp)
    # The steering angle is continuous (never wrapped): it starts at -180 deg.
    assert gamma[0] == -np.pi and np.abs(np.diff(gamma)).max() < 0.01
    # det J = d r l_1 l_2 sin(theta_2): gamma is not in it, the arm keeps away from its singularity.
    p = car_nominal(exact_loop.paths)
    d = look_ahead(exact_loop.paths)
    det = exact["controller.det_J"]
    want = d * p["r"] * p["l_1"] * p["l_2"] * np.sin(exact["plant.theta_2"])
    assert np.abs(det - want).max() <= 1e-15
    assert np.abs(det).min() >= 0.2 * d * p["r"] * p["l_1"] * p["l_2"]
    assert np.abs(det[np.abs(t - t_cusp) <= 0.5]).min() >= 0.2 * d * p["r"] * p["l_1"] * p["l_2"]


def test_error_poles_are_the_design_on_every_axis(exact_loop, exact):
    report = pole_report(exact_loop, exact)
    target = report["target"]
    assert abs(target + 6.0) < 1e-6  # a double root, computed
    pairs = [pair for lin in report["linearized"] for pair in lin["axes"]] + list(report["identified"])
    gaps = [pair_gap(pair, target) for pair in pairs]
    assert len(gaps) == 24 and max(gaps) <= 0.01, max(gaps)


def test_parameter_errors_converge_with_poles_in_the_left_half_plane(errors_loop, with_errors, exact):
    t = with_errors.time
    e = np.abs(with_errors.errors())
    assert e[-1].max() <= 1e-5
    # Millimetres with 3-5 % errors against hundredths of a millimetre with exact parameters.
    assert 1e-3 <= e[t >= 1.5].max() <= 1e-2
    assert np.abs(exact.errors())[t >= 1.5].max() <= 1e-4
    assert stable(pole_report(errors_loop, with_errors))
    # F's error left at rest: reported, larger than with exact parameters, and bounded.
    left = np.abs(with_errors.base_errors()[-1]).max()
    assert np.abs(exact.base_errors()[-1]).max() < left <= 1e-3


def test_both_constraint_rows_hold_and_the_wheels_never_slip_by_finite_differences(
    exact_loop, exact, with_errors
):
    l_car = car_nominal(exact_loop.paths)["l"]
    for r in (exact, with_errors):
        assert np.abs(r["plant.constraint_residual"]).max() <= 1e-12
        h = r.time[1] - r.time[0]

        def d(x, h=h):
            return (x[2:] - x[:-2]) / (2 * h)

        x_f, y_f, phi, gamma = r["plant.x_F"], r["plant.y_F"], r["plant.phi"], r["plant.gamma"]
        # The rear axle's midpoint, l behind F, and the front wheel at F: from positions and
        # angles only, no sideways speed to the accuracy of the difference.
        rear_x, rear_y = x_f - l_car * np.cos(phi), y_f - l_car * np.sin(phi)
        s, c = np.sin(phi[1:-1]), np.cos(phi[1:-1])
        sb, cb = np.sin(phi + gamma)[1:-1], np.cos(phi + gamma)[1:-1]
        rear_side = -s * d(rear_x) + c * d(rear_y)
        front_side = -sb * d(x_f) + cb * d(y_f)
        forward = cb * d(x_f) + sb * d(y_f)
        fd_error = max(
            np.abs(d(x_f) - r["plant.x_F_dot"][1:-1]).max(), np.abs(d(y_f) - r["plant.y_F_dot"][1:-1]).max()
        )
        assert np.abs(forward).max() > 0.1
        assert fd_error < 1e-3
        assert np.abs(rear_side).max() <= 2 * fd_error, (np.abs(rear_side).max(), fd_error)
        assert np.abs(front_side).max() <= 2 * fd_error, (np.abs(front_side).max(), fd_error)


def _torque(t):
    return np.array([0.8 * np.sin(3 * t), 0.05 * np.cos(2 * t), 0.4, -0.2 * t])


def test_kinetic_energy_balance_of_the_car_plant():
    """Torques held on 1 ms intervals, sampled every 0.5 ms: Simpson's rule gives the work
    ``tau . v``; with zero torque afterwards the energy stays put."""
    plant = Plant("car energy", platform="car")
    try:
        ke, work, coasted = plant.energy_balance(CAR_STATE[6:], _torque)
        assert ke > 0.05
        assert abs(ke - work) <= 1e-8 * ke, (ke, work)
        assert abs(coasted / ke - 1) <= 1e-10
        assert plant.read(["constraint_residual"])[0] <= 1e-12
    finally:
        plant.free()


def test_step_independence_of_the_car_plant():
    """A torque piecewise constant on a 0.1 s grid: the same state at 1e-4 s or 0.1 s steps."""

    def run(h):
        plant = Plant(f"car_{h:g}", platform="car")
        try:
            per = round(0.1 / h)
            for k in range(20):
                for _ in range(per):
                    plant.step(_torque(0.1 * k), h)
            return plant.read(CAR_STATE)
        finally:
            plant.free()

    fine, coarse = run(1e-4), run(0.1)
    assert np.abs(fine - coarse).max() <= 1e-9 * np.abs(fine).max()


@pytest.mark.parametrize("degrees", [-90, -30, 60, 90])
def test_a_fork_not_along_the_first_motion_still_converges(degrees, exact):
    # spec §8: F's error is internal dynamics; turned up to 90 degrees off the first motion the
    # fork swings round, E and P follow the design and F's error peaks at a few centimetres,
    # then settles as the platform travels.
    start = -np.pi + np.radians(degrees)
    r = ClosedLoop(platform="car", parameters={"plant": {"gamma_start": start}}).run(8.0)
    t, e, e_f = r.time, np.abs(r.errors()), np.abs(r.base_errors())
    assert e[-1].max() <= 1e-8
    assert 0.02 <= e_f.max() <= 0.1
    assert e_f[t >= 2.0].max() <= 1e-4
    assert e_f[-1].max() <= 1e-6
    assert e_f.max() >= np.abs(exact.base_errors()).max()


def test_a_fork_pointing_backwards_fails_with_a_message_not_a_nan():
    # Turned 180 degrees the fork puts P 2 d_look from its reference: the demanded jump drives
    # the arm through its singularity and the rates diverge. The controller warns, the plant's
    # step fails naming the torques; no NaN is handed on.
    loop = ClosedLoop(platform="car", parameters={"plant": {"gamma_start": 0.0}})
    with pytest.raises(FmuError) as err:
        loop.run(1.0)
    assert err.value.fmu == "plant" and err.value.call == "fmi2DoStep"
    assert "diverged" in str(err.value) or "overflow" in str(err.value), str(err.value)


def test_bad_car_settings_are_refused_with_a_message():
    for role, name, value, needle in (
        ("controller", "d_look", 0.0, "d_look = 0"),
        ("controller", "d_look", -0.1, "ahead"),
        ("plant", "J_s", 0.0, "J_s = 0"),
        ("plant", "l", -0.5, "l = -0.5"),
        ("controller", "J_s", -1.0, "estimate"),
    ):
        with pytest.raises(FmuError) as err:
            ClosedLoop(platform="car", parameters={role: {name: value}}).run(0.1)
        assert err.value.fmu == role and needle in str(err.value), str(err.value)


def test_platforms_and_plans_must_agree():
    with pytest.raises(ValueError, match="platform='car'"):
        ClosedLoop(parameters={"trajectory": {"platform": 2}})
    with pytest.raises(ValueError, match="platform='diff'"):
        ClosedLoop(platform="car", parameters={"trajectory": {"platform": 1}})
    with pytest.raises(ValueError, match="has 6"):
        ClosedLoop(platform="car", plant_offset=(0.0,) * 5)


def test_the_fmi3_editions_give_the_fmi2_run_bit_for_bit(exact, errors_loop, with_errors):
    three = ClosedLoop(platform="car", fmi_version=3).run(8.0)
    assert three.names == exact.names
    for name in exact.names:
        assert np.array_equal(three[name], exact[name]), name
    three = ClosedLoop(platform="car", fmi_version=3, parameters=errors_loop.parameters).run(8.0)
    for name in with_errors.names:
        assert np.array_equal(three[name], with_errors[name]), name


def test_the_python_loop_and_the_compiled_executor_agree(exact):
    python = ClosedLoop(platform="car", executor="python").run(8.0)
    assert exact.timing["executor"] == "compiled"
    for name in exact.names:
        assert np.array_equal(python[name], exact[name]), name
