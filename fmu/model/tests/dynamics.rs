//! Reduced dynamics of section 4 against independent derivations.

use crate::common;

use common::{configurations, motions, params, rate, rel_err, Rng};
use mobman_model::integrator::{self, PlantState};
use mobman_model::{diff_drive, dynamics, Q, V4};
use nalgebra::{SMatrix, SVector, Vector2};

const N: usize = 100;

/// Kinetic energy summed body by body: centre-of-mass velocities by central differences of
/// the body positions (`diff_drive::body_points`, not the Jacobians of `dynamics`), and the
/// absolute angular rates `phi_dot`, `phi_dot + theta_1_dot`, `phi_dot + theta_1_dot + theta_2_dot`.
fn kinetic_energy_from_bodies(q: &Q, q_dot: &Q) -> f64 {
    let p = params();
    let dt = 1e-6;
    let (f, b) = (
        diff_drive::body_points(&(q + q_dot * dt), &p),
        diff_drive::body_points(&(q - q_dot * dt), &p),
    );
    let vel = |a: Vector2<f64>, b: Vector2<f64>| (a - b) / (2.0 * dt);
    let (vg, v1, v2) = (vel(f.g, b.g), vel(f.com_1, b.com_1), vel(f.com_2, b.com_2));
    let (w0, w1) = (q_dot[2], q_dot[2] + q_dot[3]);
    let w2 = w1 + q_dot[4];
    0.5 * (p.m_0 * vg.norm_squared() + p.m_1 * v1.norm_squared() + p.m_2 * v2.norm_squared())
        + 0.5 * (p.J_0 * w0 * w0 + p.J_1 * w1 * w1 + p.J_2 * w2 * w2)
}

fn random_q_dot(rng: &mut Rng) -> Q {
    Q::new(
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
        rng.uniform(-3.0, 3.0),
        rng.uniform(-3.0, 3.0),
        rng.uniform(-3.0, 3.0),
    )
}

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let p = params();
    for q in configurations(11, N) {
        let m = dynamics::mass_matrix(&q, &p);
        assert!((m - m.transpose()).amax() < 1e-14);
        let eig = m.symmetric_eigenvalues();
        assert!(eig.min() > 1e-4, "eigenvalues {eig}");
        let ms = dynamics::m_star(&q, &p);
        assert!((ms - ms.transpose()).amax() < 1e-14);
        assert!(ms.cholesky().is_some());
        assert!(ms.symmetric_eigenvalues().min() > 1e-6);
    }
}

#[test]
fn quadratic_form_of_m_is_the_kinetic_energy_of_the_bodies() {
    // For any q_dot, not only those that satisfy the constraint: M is the unconstrained one.
    let p = params();
    let mut rng = Rng::new(12);
    for _ in 0..N {
        let (q, q_dot) = (rng.q(), random_q_dot(&mut rng));
        let t_m = 0.5 * q_dot.dot(&(dynamics::mass_matrix(&q, &p) * q_dot));
        let t_b = kinetic_energy_from_bodies(&q, &q_dot);
        assert!((t_m - t_b).abs() <= 1e-8 * t_b, "{t_m} vs {t_b}");
    }
}

#[test]
fn v_equals_the_euler_lagrange_terms_by_finite_differences() {
    // V = M_dot q_dot - dT/dq, with M_dot along q_dot and dT/dq by central differences.
    let p = params();
    let mut rng = Rng::new(13);
    let h = 1e-6;
    for _ in 0..N {
        let (q, q_dot) = (rng.q(), random_q_dot(&mut rng));
        let m_dot = (dynamics::mass_matrix(&(q + q_dot * h), &p)
            - dynamics::mass_matrix(&(q - q_dot * h), &p))
            / (2.0 * h);
        let t = |q: &Q| 0.5 * q_dot.dot(&(dynamics::mass_matrix(q, &p) * q_dot));
        let mut dt_dq = Q::zeros();
        for i in 0..5 {
            let mut e = Q::zeros();
            e[i] = h;
            dt_dq[i] = (t(&(q + e)) - t(&(q - e))) / (2.0 * h);
        }
        let fd = m_dot * q_dot - dt_dq;
        let v = dynamics::v_vector(&q, &q_dot, &p);
        assert!(
            (v - fd).amax() <= 1e-7 * fd.amax().max(1.0),
            "V = {v}, fd = {fd}"
        );
    }
}

/// Second formulation: the full 5-dof constrained system with its multiplier,
/// `[M A^T; A 0] [q_ddot; lambda] = [E tau - V; -A_dot q_dot]`.
fn full_constrained(q: &Q, q_dot: &Q, tau: &V4) -> (Q, f64) {
    let p = params();
    let mut k = SMatrix::<f64, 6, 6>::zeros();
    k.fixed_view_mut::<5, 5>(0, 0)
        .copy_from(&dynamics::mass_matrix(q, &p));
    let a = dynamics::a_matrix(q, &p);
    k.fixed_view_mut::<1, 5>(5, 0).copy_from(&a);
    k.fixed_view_mut::<5, 1>(0, 5).copy_from(&a.transpose());
    let mut rhs = SVector::<f64, 6>::zeros();
    let f = dynamics::e_matrix(q, &p) * tau - dynamics::v_vector(q, q_dot, &p);
    rhs.fixed_rows_mut::<5>(0).copy_from(&f);
    let (s, c) = q[2].sin_cos();
    rhs[5] = -q_dot[2] * (c * q_dot[0] + s * q_dot[1]);
    let sol = k.lu().solve(&rhs).unwrap();
    (sol.fixed_rows::<5>(0).into_owned(), sol[5])
}

#[test]
fn reduced_dynamics_agree_with_the_multiplier_formulation() {
    let p = params();
    let mut rng = Rng::new(14);
    for _ in 0..N {
        let (q, v, tau) = (rng.q(), rng.v_dot(), rng.v4(20.0));
        let s = dynamics::s_matrix(&q, &p);
        let q_dot = s * v;
        let v_ddot = dynamics::forward_dynamics(&q, &v, &tau, &p).unwrap();
        let q_ddot = s * v_ddot + dynamics::s_dot(&q, q_dot[2], &p) * v;
        let (q_ddot_full, lambda_full) = full_constrained(&q, &q_dot, &tau);
        assert!(
            rel_err(&q_ddot, &q_ddot_full) < 1e-10,
            "{q_ddot} vs {q_ddot_full}"
        );
        let lambda = dynamics::constraint_force(&q, &v, &v_ddot, &tau, &p);
        assert!((lambda - lambda_full).abs() <= 1e-9 * lambda_full.abs().max(1.0));
        // Eq. (17) holds with that multiplier.
        let res = dynamics::mass_matrix(&q, &p) * q_ddot + dynamics::v_vector(&q, &q_dot, &p)
            - dynamics::e_matrix(&q, &p) * tau
            + dynamics::a_matrix(&q, &p).transpose() * lambda;
        assert!(res.amax() < 1e-9, "Eq. 17 residual {res}");
    }
}

#[test]
fn s_dot_is_the_time_derivative_of_s() {
    let p = params();
    for (q, _, q_dot) in motions(15, N) {
        let fd = rate(&q, &q_dot, 1e-6, |q| dynamics::s_matrix(q, &p));
        assert!(rel_err(&dynamics::s_dot(&q, q_dot[2], &p), &fd) < 1e-8);
    }
}

#[test]
fn reduced_jacobian_form_equals_the_projection_of_m_and_v() {
    // Second formulation: M* = S^T M S and V* = S^T (M S_dot v_dot + V) from the 5x5 model.
    let p = params();
    for (q, v, q_dot) in motions(16, N) {
        let s = dynamics::s_matrix(&q, &p);
        let m = dynamics::mass_matrix(&q, &p);
        let ms_ref = s.transpose() * m * s;
        let vs_ref = s.transpose()
            * (m * (dynamics::s_dot(&q, q_dot[2], &p) * v) + dynamics::v_vector(&q, &q_dot, &p));
        let (ms, vs) = dynamics::m_star_v_star(&q, &v, &p);
        assert!(rel_err(&ms, &ms_ref) < 1e-13, "{ms} vs {ms_ref}");
        assert!(rel_err(&vs, &vs_ref) < 1e-12, "{vs} vs {vs_ref}");
        assert_eq!(ms, dynamics::m_star(&q, &p));
        assert_eq!(vs, dynamics::v_star(&q, &v, &p));
        let t = 0.5 * q_dot.dot(&(m * q_dot));
        assert!((dynamics::kinetic_energy(&q, &v, &p) - t).abs() <= 1e-13 * t);
    }
}

fn moving_start() -> PlantState {
    let mut rng = Rng::new(17);
    PlantState {
        q: rng.q(),
        v_dot: V4::new(8.0, -5.0, 1.5, -2.0),
    }
}

#[test]
fn zero_torque_keeps_the_kinetic_energy_and_the_constraint() {
    let p = params();
    let mut x = moving_start();
    let ke0 = dynamics::kinetic_energy(&x.q, &x.v_dot, &p);
    let mut worst_ke = 0.0f64;
    let mut worst_res = 0.0f64;
    for _ in 0..8000 {
        x = integrator::advance_held(&x, 1e-3, integrator::DEFAULT_MAX_STEP, &V4::zeros(), &p)
            .unwrap();
        let ke = dynamics::kinetic_energy(&x.q, &x.v_dot, &p);
        worst_ke = worst_ke.max((ke / ke0 - 1.0).abs());
        let q_dot = dynamics::s_matrix(&x.q, &p) * x.v_dot;
        worst_res = worst_res.max(dynamics::constraint_residual(&x.q, &q_dot, &p).abs());
    }
    println!(
        "tau = 0 over 8 s: KE drift {worst_ke:.3e} (relative), max |A q_dot| {worst_res:.3e} m/s"
    );
    assert!(worst_ke <= 1e-10, "KE drift {worst_ke:e}");
    assert!(worst_res <= 1e-12, "constraint residual {worst_res:e}");
}

#[test]
fn kinetic_energy_changes_by_the_work_of_the_torques() {
    // Torques held over 1 ms steps; the work of each step is tau . (integral of v_dot), the
    // integral by Simpson's rule from a half step (error ~1e-15 per step here).
    let p = params();
    let mut x = moving_start();
    let ke0 = dynamics::kinetic_energy(&x.q, &x.v_dot, &p);
    let h = 1e-3;
    let mut work = 0.0;
    for k in 0..8000 {
        let t = k as f64 * h;
        let tau = V4::new(
            3.0 * (1.3 * t).sin(),
            -2.0 * (0.7 * t).cos(),
            0.8 * (2.1 * t).sin(),
            -0.5 + 0.1 * t,
        );
        let mid =
            integrator::advance_held(&x, h / 2.0, integrator::DEFAULT_MAX_STEP, &tau, &p).unwrap();
        let end = integrator::advance_held(&mid, h / 2.0, integrator::DEFAULT_MAX_STEP, &tau, &p)
            .unwrap();
        let integral = (x.v_dot + mid.v_dot * 4.0 + end.v_dot) * (h / 6.0);
        work += tau.dot(&integral);
        x = end;
    }
    let ke = dynamics::kinetic_energy(&x.q, &x.v_dot, &p);
    let rel = ((ke - ke0) - work).abs() / work.abs();
    println!(
        "8 s under torques: KE change {:.9} J, work {work:.9} J, relative gap {rel:.3e}",
        ke - ke0
    );
    assert!(
        work.abs() > 0.1 * ke0,
        "the torques must do real work for the test to mean anything"
    );
    assert!(rel <= 1e-8, "relative gap {rel:e}");
}
