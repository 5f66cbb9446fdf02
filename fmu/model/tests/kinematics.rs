//! Differential kinematics of both platforms (Eqs. 2-13) against independent derivations.

use crate::common;

use common::{
    assert_constraints_and_projection, configurations, motions, params, rate, rel_err, Rng,
};
use mobman_model::car_like::{self, CarGeometry};
use mobman_model::{diff_drive, dynamics, Q, V4};
use nalgebra::Vector2;

const N: usize = 200;

#[test]
fn constraint_annihilates_s_and_s_t_e_is_identity() {
    let p = params();
    for q in configurations(1, N) {
        let (a, s) = (dynamics::a_matrix(&q, &p), dynamics::s_matrix(&q, &p));
        assert_constraints_and_projection(&a, &s, &dynamics::e_matrix(&q, &p), 1e-14);
    }
}

#[test]
fn det_s_t_s_is_the_corrected_eq_19() {
    let p = params();
    let expected = (1.0 + p.l_g * p.l_g) * p.r.powi(4) / (p.b * p.b);
    for q in configurations(2, N) {
        let s = dynamics::s_matrix(&q, &p);
        let d = (s.transpose() * s).determinant();
        assert!((d / expected - 1.0).abs() < 1e-12, "{d} vs {expected}");
    }
}

#[test]
fn det_j_a_and_det_j_b_are_eqs_12_and_13() {
    let p = params();
    let g = CarGeometry::new(&p, 0.5);
    for q in configurations(3, N) {
        let da = diff_drive::j_a(q[3], q[4], &p).determinant();
        let db = car_like::j_b(q[3], q[4], &g).determinant();
        let (ea, eb) = (diff_drive::det_j_a(q[4], &p), car_like::det_j_b(q[4], &g));
        let ea_paper = p.l_g * p.l_1 * p.l_2 * p.r * p.r * q[4].sin() / p.b;
        assert!(
            (da - ea).abs() < 1e-15 && (ea - ea_paper).abs() < 1e-18,
            "{da} {ea}"
        );
        assert!((db - eb).abs() < 1e-15, "{db} {eb}");
        // R is a rotation: J1 and J2 have the same determinants.
        assert!((diff_drive::j1(&q, &p).determinant() - da).abs() < 1e-15);
        assert!((car_like::j2(&q, &g).determinant() - db).abs() < 1e-15);
    }
}

#[test]
fn j1_is_the_derivative_of_the_forward_kinematics_along_s() {
    let p = params();
    for (q, v, q_dot) in motions(4, N) {
        let fd = rate(&q, &q_dot, 1e-6, |q| diff_drive::forward_kinematics(q, &p));
        let x_dot = diff_drive::j1(&q, &p) * v;
        assert!(rel_err(&x_dot, &fd) < 1e-8, "J1 v = {x_dot}, fd = {fd}");
        // Eq. (2) gives the same platform rates as S.
        let w = diff_drive::platform_jacobian(q[2], &p) * nalgebra::Vector2::new(v[0], v[1]);
        assert!((w - q_dot.fixed_rows::<3>(0)).amax() < 1e-14);
        assert!((diff_drive::phi_dot(&v, &p) - q_dot[2]).abs() < 1e-14);
    }
}

#[test]
fn j1_dot_is_the_time_derivative_of_j1() {
    let p = params();
    for (q, v, q_dot) in motions(5, N) {
        let fd = rate(&q, &q_dot, 1e-6, |q| diff_drive::j1(q, &p));
        let an = diff_drive::j1_dot(&q, &v, &p);
        assert!(rel_err(&an, &fd) < 1e-7, "J1_dot = {an}, fd = {fd}");
    }
}

#[test]
fn body_points_agree_with_the_forward_kinematics_and_the_geometry() {
    let p = params();
    for q in configurations(6, N) {
        let b = diff_drive::body_points(&q, &p);
        let x = diff_drive::forward_kinematics(&q, &p);
        assert!((b.e - Vector2::new(x[0], x[1])).amax() < 1e-14);
        assert!(((b.f - b.g).norm() - p.l_g).abs() < 1e-14);
        assert!(((b.elbow - b.f).norm() - p.l_1).abs() < 1e-14);
        assert!(((b.e - b.elbow).norm() - p.l_2).abs() < 1e-14);
        assert!(((b.wheels[0] - b.wheels[1]).norm() - p.b).abs() < 1e-14);
        // The left wheel is at +b/2: it is to the left of the heading.
        let h = b.f - b.g;
        let l = b.wheels[0] - b.g;
        assert!(h.x * l.y - h.y * l.x > 0.0);
    }
}

#[test]
fn wheel_speeds_move_the_wheel_contacts_without_slip() {
    // Independent of S: each wheel contact moves along the heading at r * its rate, and G has
    // no lateral velocity. Check with finite differences of the body points.
    let p = params();
    for (q, v, q_dot) in motions(7, N) {
        let heading = Vector2::new(q[2].cos(), q[2].sin());
        for (i, turning) in [v[0], v[1]].into_iter().enumerate() {
            let vel = rate(&q, &q_dot, 1e-6, |q| {
                diff_drive::body_points(q, &p).wheels[i]
            });
            assert!(
                (vel - heading * (p.r * turning)).amax() < 1e-7,
                "wheel {i}: {vel}"
            );
        }
    }
}

#[test]
fn j2_is_the_derivative_of_the_forward_kinematics_under_eq_8() {
    let p = params();
    let g = CarGeometry::new(&p, 0.5);
    let mut rng = Rng::new(8);
    for _ in 0..N {
        let q = rng.q();
        let (omega, gamma) = (rng.uniform(-10.0, 10.0), rng.uniform(-1.5, 1.5));
        let (t1d, t2d) = (rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
        let w = car_like::platform_jacobian(q[2], gamma, g.l)
            * nalgebra::Vector2::new(g.r * omega, 0.0);
        let q_dot = Q::new(w[0], w[1], w[2], t1d, t2d);
        // The car's constraint Eq. (7) holds for Eq. (8).
        let c7 = w[0] * q[2].sin() - w[1] * q[2].cos() + w[2] * g.l;
        assert!(c7.abs() < 1e-13, "Eq. 7 residual {c7}");
        let fd = rate(&q, &q_dot, 1e-6, |q| diff_drive::forward_kinematics(q, &p));
        let (oc, os) = car_like::omega_components(omega, gamma);
        let x_dot = car_like::j2(&q, &g) * V4::new(t1d, t2d, oc, os);
        assert!(rel_err(&x_dot, &fd) < 1e-8, "J2 Omega = {x_dot}, fd = {fd}");
        assert!((car_like::phi_dot(&V4::new(t1d, t2d, oc, os), &g) - w[2]).abs() < 1e-13);
    }
}

#[test]
fn steering_angle_round_trip_keeps_gamma_in_the_half_open_range() {
    let mut rng = Rng::new(9);
    for _ in 0..N {
        let (oc, os) = (rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
        let (omega, gamma) = car_like::wheel_from_components(oc, os).unwrap();
        assert!(gamma > -std::f64::consts::FRAC_PI_2 && gamma <= std::f64::consts::FRAC_PI_2);
        let (a, b) = car_like::omega_components(omega, gamma);
        assert!((a - oc).abs() < 1e-14 && (b - os).abs() < 1e-14);
    }
    assert_eq!(
        car_like::wheel_from_components(0.0, -2.0),
        Some((-2.0, std::f64::consts::FRAC_PI_2))
    );
    assert_eq!(car_like::wheel_from_components(0.0, 0.0), None);
}

/// Issue 14: inverse kinematics undoes forward kinematics on both elbow branches, with the
/// shoulder angle unwrapped near any representative, and refuses a point out of reach.
#[test]
fn inverse_kinematics_round_trip() {
    use mobman_model::arm;
    let p = params();
    let mut rng = Rng::new(14);
    let mut worst = 0.0f64;
    for _ in 0..1000 {
        let theta_1 = rng.uniform(-10.0, 10.0);
        // Away from the stretched and folded arm, where acos loses digits.
        let theta_2 = rng.uniform(0.05, 3.0)
            * if rng.uniform(0.0, 1.0) < 0.5 {
                -1.0
            } else {
                1.0
            };
        let tip = arm::tip(theta_1, theta_2, p.l_1, p.l_2);
        let (t1, t2) = arm::inverse(tip, p.l_1, p.l_2, theta_2.signum(), theta_1 + 0.5).unwrap();
        worst = worst.max((t1 - theta_1).abs()).max((t2 - theta_2).abs());
        assert!((arm::tip(t1, t2, p.l_1, p.l_2) - tip).norm() <= 1e-14);
    }
    println!("IK round trip: max angle error {worst:.2e} rad");
    assert!(worst <= 1e-12, "{worst:e}");
    let far = Vector2::new(p.l_1 + p.l_2 + 1e-9, 0.0);
    let near = Vector2::new((p.l_1 - p.l_2).abs() * 0.5, 0.0);
    for out in [far, near] {
        let err = arm::inverse(out, p.l_1, p.l_2, 1.0, 0.0).unwrap_err();
        assert_eq!(err.reach, ((p.l_1 - p.l_2).abs(), p.l_1 + p.l_2));
    }
}
