"""Issue 13: exact linearizations from the FMUs' directional derivatives (mobman.analysis.linearize),
against the paper's design and the physics of the constraint."""

import control
import numpy as np
import pytest

from mobman import parameter_error_set
from mobman.analysis.design import default_gains
from mobman.analysis.linearize import Linearizer
from mobman.analysis.transition import designed_rest_polynomial, rest_poles
from mobman.scenario.facts import nominal_parameters


@pytest.fixture(scope="module")
def lin():
    out = Linearizer()
    yield out
    out.free()


def _start_configuration(lin):
    # spec §2's start posture (F0 and the angles), another rest configuration.
    return lin.rest_state(
        [0.380292949836, -0.128892417275, np.radians(120), np.radians(-30), np.radians(-20)]
    )


@pytest.mark.parametrize("where", ["end", "start"])
def test_at_rest_the_exact_closed_loop_has_the_designed_characteristic_polynomial(lin, where):
    # With exact parameters the error dynamics are e_ddot + k_v e_dot + k_p e = 0 on four axes,
    # and the heading is not restored while F is held: (s^2 + k_v s + k_p)^4 s, to 1e-9 in every
    # coefficient, and python-control's poles of the assembled StateSpace agree.
    x = lin.rest_state() if where == "end" else _start_configuration(lin)
    poles, poly = rest_poles(lin, x)
    k_p, k_v = default_gains()
    want = designed_rest_polynomial(k_p, k_v)
    assert np.all(np.abs(poly - want) <= 1e-9 * np.maximum(1.0, np.abs(want))), poly - want
    near = poles[np.abs(poles) > 1e-6]
    assert len(near) == 8 and np.abs(near + np.sqrt(k_p)).max() <= 1e-5, poles
    assert np.abs(poles[np.abs(poles) <= 1e-6]).max() <= 1e-9


def test_the_linearized_plant_cannot_move_against_its_constraint(lin):
    # The nonholonomic constraint in the linearization at rest: A(q) q_dot = 0 makes
    # A(q) dq = sin(phi) dx_F - cos(phi) dy_F + l_G dphi constant, so of the 9 states only 8 are
    # controllable, and the missing direction is exactly the constraint row A(q) (Eq. 14).
    x = lin.rest_state()
    p = lin.plant(x, np.zeros(4))
    ctrb = control.ctrb(p.A, p.B)
    assert np.linalg.matrix_rank(ctrb) == 8
    constraint = np.zeros(9)
    constraint[:3] = [np.sin(x[2]), -np.cos(x[2]), nominal_parameters()["l_G"]]
    assert np.abs(constraint @ ctrb).max() <= 1e-12 * np.abs(ctrb).max()


def test_with_parameter_errors_the_rest_poles_move_and_stay_stable():
    estimates = parameter_error_set(nominal_parameters())
    lin = Linearizer(controller_parameters=estimates)
    try:
        poles, _ = rest_poles(lin)
    finally:
        lin.free()
    moving = poles[np.abs(poles) > 1e-6]
    assert len(moving) == 8 and moving.real.max() < 0
    assert np.abs(moving + 6).max() > 1e-3  # the estimates do shift them


def test_an_lqr_on_the_arm_of_the_linearized_plant(lin):
    # The README's example: the joint subsystem (theta_1, theta_2 and their rates, driven by
    # tau_1, tau_2) of the plant linearized at rest, an LQR on it: stable.
    p = lin.plant(lin.rest_state(), np.zeros(4))
    arm, joints = [3, 4, 7, 8], [2, 3]
    sub = control.ss(p.A[np.ix_(arm, arm)], p.B[np.ix_(arm, joints)], np.eye(4), np.zeros((4, 2)))
    k, _, closed = control.lqr(sub, np.diag([100.0, 100.0, 1.0, 1.0]), np.eye(2))
    assert k.shape == (2, 4) and np.real(closed).max() < 0


@pytest.fixture(scope="module")
def motion():
    from mobman import ClosedLoop

    return ClosedLoop().run(5.6)


def _state(lin, result, t0):
    k = round(t0 / (result.time[1] - result.time[0]))
    return np.array([result[f"plant.{n}"][k] for n in lin.states])


@pytest.mark.parametrize("t0", [1.0, 2.5, 4.0, 5.5])
def test_along_the_motion_the_transition_matrix_is_the_designed_one(lin, motion, t0):
    # Continuous control: the variational equations of the exactly linearized loop over 0.1 s,
    # mapped into z = [e, e_dot], give exp(A_design 0.1): the error dynamics are exactly the
    # designed ones while the robot moves. Each axis' pair has its mean at -6 to 1e-6 (the
    # double pole itself splits by ~1e-4, as a double root does under 1e-7 perturbations).
    import scipy.linalg

    from mobman.analysis.transition import axis_poles, transition

    k_p, k_v = default_gains()
    delta = 0.1
    phi_z = transition(lin, _state(lin, motion, t0), t0, delta=delta)
    a = np.block([[np.zeros((4, 4)), np.eye(4)], [-k_p * np.eye(4), -k_v * np.eye(4)]])
    assert np.abs(phi_z - scipy.linalg.expm(a * delta)).max() <= 1e-6
    for _, mean in axis_poles(phi_z, delta):
        assert abs(mean + np.sqrt(k_p)) <= 1e-6


@pytest.mark.parametrize("t0", [1.0, 4.0])
def test_under_the_1_ms_hold_the_pairs_are_python_controls_c2d_prediction(lin, motion, t0):
    # The same with the torques held over 1 ms: each axis' pair against the ZOH discretization
    # of the designed loop (python-control c2d: -6.358, -5.696): the pair's mean to 0.1 %,
    # each pole to 3 % (measured: means within 2e-3 of -6.027, poles -6.30 ... -6.51 and
    # -5.57 ... -5.74).
    from mobman.analysis.design import sampled_design
    from mobman.analysis.transition import axis_poles, transition

    k_p, k_v = default_gains()
    want = np.sort(sampled_design(k_p, k_v, 1e-3).real)
    phi_z = transition(lin, _state(lin, motion, t0), t0, delta=0.1, hold=1e-3)
    for pair, mean in axis_poles(phi_z, 0.1):
        assert abs(mean - want.mean()) <= 1e-3 * abs(want.mean())
        assert np.abs(np.sort(pair.real) - want).max() <= 0.03 * abs(want.mean())


# ---- spec §8: the car-like loop, exactly linearized -------------------------------------------


@pytest.fixture(scope="module")
def car_lin():
    out = Linearizer(platform="car")
    yield out
    out.free()


@pytest.fixture(scope="module")
def car_motion():
    from mobman import ClosedLoop

    return ClosedLoop(platform="car").run(5.6)


def test_at_rest_the_exact_car_loop_has_the_designed_polynomial_and_two_free_coordinates(car_lin):
    # Four designed axes [E, P] and two coordinates nothing restores at rest (the heading, and
    # the fork turning about P while F rolls): (s^2 + k_v s + k_p)^4 s^2.
    assert len(car_lin.states) == 10 and car_lin.torques == ["tau_w", "tau_g", "tau_1", "tau_2"]
    poles, poly = rest_poles(car_lin)
    k_p, k_v = default_gains()
    want = designed_rest_polynomial(k_p, k_v, free=2)
    assert np.all(np.abs(poly - want) <= 1e-8 * np.maximum(1.0, np.abs(want))), poly - want
    near = poles[np.abs(poles) > 1e-6]
    assert len(near) == 8 and np.abs(near + np.sqrt(k_p)).max() <= 1e-5, poles
    # The same s^2 with the arm elsewhere (spec §2's start posture, the fork at -180 deg).
    x = car_lin.rest_state(
        [0.38029295, -0.12889242, np.radians(120), -np.pi, np.radians(-30), np.radians(-20)]
    )
    _, poly = rest_poles(car_lin, x)
    assert np.all(np.abs(poly - want) <= 1e-8 * np.maximum(1.0, np.abs(want)))


def test_the_linearized_car_plant_keeps_both_rolling_constraints(car_lin):
    # Of the 10 states 8 are controllable at rest: the two constraint rows A(q) are the
    # uncontrollable directions (no side slip at the rear axle, nor at the front wheel).
    x = car_lin.rest_state()
    p = car_lin.plant(x, np.zeros(4))
    ctrb = control.ctrb(p.A, p.B)
    assert np.linalg.matrix_rank(ctrb, tol=1e-9 * np.abs(ctrb).max()) == 8
    phi, beta = x[2], x[2] + x[3]
    rows = np.zeros((2, 10))
    rows[0, :3] = [np.sin(phi), -np.cos(phi), 0.5]
    rows[1, :2] = [np.sin(beta), -np.cos(beta)]
    assert np.abs(rows @ ctrb).max() <= 1e-12 * np.abs(ctrb).max()


@pytest.mark.parametrize("t0", [1.0, 2.5, 4.0, 5.5])
def test_along_the_car_motion_the_transition_matrix_is_the_designed_one(car_lin, car_motion, t0):
    # Through the cusp too (3.7 s): in z = [e_E, e_P, e_dot], continuous control gives exactly
    # exp(A_design 0.1), each axis' pair with its mean at -6.
    import scipy.linalg

    from mobman.analysis.transition import axis_poles, transition

    k_p, k_v = default_gains()
    phi_z = transition(car_lin, _state(car_lin, car_motion, t0), t0, delta=0.1)
    a = np.block([[np.zeros((4, 4)), np.eye(4)], [-k_p * np.eye(4), -k_v * np.eye(4)]])
    assert np.abs(phi_z - scipy.linalg.expm(a * 0.1)).max() <= 1e-6
    for _, mean in axis_poles(phi_z, 0.1):
        assert abs(mean + np.sqrt(k_p)) <= 1e-6
