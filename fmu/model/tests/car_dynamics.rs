//! The car-like platform's reduced dynamics (spec §8, issue 12) against independent
//! derivations: the constraints and `S`, `S^T E = I`, the kinetic energy from the bodies'
//! velocities written here from scratch, the reduced form against a Lagrange-multiplier
//! solution of the 6-dof system whose `V` comes from finite differences of the Lagrangian, and
//! energy conservation and the work of the torques over 8 s.

use crate::common;

use common::{assert_constraints_and_projection, rate};
use mobman_model::car_control as cc;
use mobman_model::car_dynamics::{self as car, CarParams, Q6};
use mobman_model::V4;
use nalgebra::{DMatrix, DVector, Matrix6};

/// Configurations and velocities spread over the angles (a fixed pseudo-random sequence).
fn samples() -> Vec<(Q6, V4)> {
    let mut out = Vec::new();
    let mut x = 0.1234_f64;
    let mut next = || {
        x = (x * 9301.0 + 0.49297).fract();
        2.0 * x - 1.0
    };
    for _ in 0..40 {
        let q = Q6::from_fn(|i, _| match i {
            0 | 1 => 2.0 * next(),
            2 => 3.1 * next(),
            3 => 1.5 * next(),
            4 => 2.5 * next(),
            _ => 0.3 + 1.2 * next().abs(),
        });
        let v = V4::from_fn(|_, _| 3.0 * next());
        out.push((q, v));
    }
    out
}

#[test]
fn the_constraints_annihilate_s_and_s_transpose_e_is_the_identity() {
    let p = CarParams::default();
    for (q, _) in samples() {
        let (a, s) = (car::a_matrix(&q, &p), car::s_matrix(&q, &p));
        assert_constraints_and_projection(&a, &s, &car::e_matrix(&q, &p), 1e-15);
    }
}

/// Positions of the centres of mass and absolute angles, written from the geometry of spec §8
/// (not from the crate): platform G, upper arm, forearm; fork angle.
fn bodies(q: &Q6, p: &CarParams) -> ([[f64; 2]; 3], [f64; 4]) {
    let b = &p.base;
    let (x, y, phi, gamma, t1, t2) = (q[0], q[1], q[2], q[3], q[4], q[5]);
    let g = [x - b.l_g * phi.cos(), y - b.l_g * phi.sin()];
    let a1 = [x + b.l_c1 * (phi + t1).cos(), y + b.l_c1 * (phi + t1).sin()];
    let elbow = [x + b.l_1 * (phi + t1).cos(), y + b.l_1 * (phi + t1).sin()];
    let a2 = [
        elbow[0] + b.l_c2 * (phi + t1 + t2).cos(),
        elbow[1] + b.l_c2 * (phi + t1 + t2).sin(),
    ];
    ([g, a1, a2], [phi, phi + t1, phi + t1 + t2, phi + gamma])
}

#[test]
fn kinetic_energy_is_that_of_the_bodies_velocities() {
    let p = CarParams::default();
    let b = &p.base;
    let (m, j) = ([b.m_0, b.m_1, b.m_2], [b.J_0, b.J_1, b.J_2, p.J_s]);
    for (q, v) in samples() {
        let q_dot = car::s_matrix(&q, &p) * v;
        let h = 1e-6;
        let (plus, ang_p) = bodies(&(q + h * q_dot), &p);
        let (minus, ang_m) = bodies(&(q - h * q_dot), &p);
        let mut t = 0.0;
        for i in 0..3 {
            let vx = (plus[i][0] - minus[i][0]) / (2.0 * h);
            let vy = (plus[i][1] - minus[i][1]) / (2.0 * h);
            t += 0.5 * m[i] * (vx * vx + vy * vy);
        }
        for k in 0..4 {
            let w = (ang_p[k] - ang_m[k]) / (2.0 * h);
            t += 0.5 * j[k] * w * w;
        }
        let reduced = car::kinetic_energy(&q, &v, &p);
        assert!((t - reduced).abs() <= 1e-8 * t.max(1.0), "{t} vs {reduced}");
        let ms = car::m_star(&q, &p);
        assert!((ms - ms.transpose()).amax() < 1e-12);
        assert!(ms.cholesky().is_some(), "M* positive definite at {q}");
    }
}

/// `V(q, q_dot)` from finite differences of the Lagrangian's `M`:
/// `V_i = sum_k dM_ij/dq_k q_dot_k q_dot_j - 1/2 q_dot^T dM/dq_i q_dot`.
fn v_from_lagrangian(q: &Q6, q_dot: &Q6, p: &CarParams) -> Q6 {
    let h = 1e-6;
    let dm: Vec<Matrix6<f64>> = (0..6)
        .map(|k| {
            let mut e = Q6::zeros();
            e[k] = h;
            (car::mass_matrix(&(q + e), p) - car::mass_matrix(&(q - e), p)) / (2.0 * h)
        })
        .collect();
    let m_dot: Matrix6<f64> = (0..6).map(|k| dm[k] * q_dot[k]).sum();
    Q6::from_fn(|i, _| (m_dot * q_dot)[i] - 0.5 * q_dot.dot(&(dm[i] * q_dot)))
}

#[test]
fn the_reduced_form_is_the_lagrange_multiplier_solution_of_the_six_dof_system() {
    // M q_ddot + V = E tau + A^T lambda with A q_ddot + A_dot q_dot = 0, solved together, gives
    // the accelerations the reduced form gives through q_ddot = S v_dot + S_dot v.
    let p = CarParams::default();
    let tau = V4::new(0.7, -0.3, 0.2, -0.1);
    for (q, v) in samples() {
        let s = car::s_matrix(&q, &p);
        let q_dot = s * v;
        let a = car::a_matrix(&q, &p);
        let a_dot = rate(&q, &q_dot, 1e-6, |q| car::a_matrix(q, &p));
        let mut k = DMatrix::zeros(8, 8);
        let m = car::mass_matrix(&q, &p);
        for i in 0..6 {
            for j in 0..6 {
                k[(i, j)] = m[(i, j)];
            }
            for r in 0..2 {
                k[(i, 6 + r)] = -a[(r, i)];
                k[(6 + r, i)] = a[(r, i)];
            }
        }
        let rhs_top = car::e_matrix(&q, &p) * tau - v_from_lagrangian(&q, &q_dot, &p);
        let rhs_bottom = -(a_dot * q_dot);
        let rhs = DVector::from_iterator(8, rhs_top.iter().chain(rhs_bottom.iter()).copied());
        let sol = k.lu().solve(&rhs).expect("the KKT matrix is regular");
        let v_dot = car::forward_dynamics(&q, &v, &tau, &p).unwrap();
        let q_ddot = s * v_dot + car::s_dot(&q, &v, &p) * v;
        for i in 0..6 {
            let scale = q_ddot.amax().max(1.0);
            assert!(
                (sol[i] - q_ddot[i]).abs() <= 1e-6 * scale,
                "q_ddot[{i}]: {} vs {}",
                sol[i],
                q_ddot[i]
            );
        }
    }
}

/// One classical Runge-Kutta step of `(q, v)` under `tau`.
fn rk4(q: &Q6, v: &V4, tau: &V4, h: f64, p: &CarParams) -> (Q6, V4) {
    let f = |q: &Q6, v: &V4| {
        (
            car::s_matrix(q, p) * v,
            car::forward_dynamics(q, v, tau, p).unwrap(),
        )
    };
    let (k1q, k1v) = f(q, v);
    let (k2q, k2v) = f(&(q + 0.5 * h * k1q), &(v + 0.5 * h * k1v));
    let (k3q, k3v) = f(&(q + 0.5 * h * k2q), &(v + 0.5 * h * k2v));
    let (k4q, k4v) = f(&(q + h * k3q), &(v + h * k3v));
    (
        q + h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q),
        v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v),
    )
}

#[test]
fn with_zero_torque_the_kinetic_energy_stays_and_otherwise_changes_by_the_work() {
    let p = CarParams::default();
    let q0 = Q6::from_column_slice(&[0.0, 0.0, 0.3, 0.4, 0.5, -0.7]);
    let v0 = V4::new(2.0, 0.5, -0.8, 1.1);
    let h = 1e-3;
    // Zero torque, 8 s: T constant.
    let (mut q, mut v) = (q0, v0);
    let t0 = car::kinetic_energy(&q, &v, &p);
    for _ in 0..8000 {
        (q, v) = rk4(&q, &v, &V4::zeros(), h, &p);
    }
    let drift = (car::kinetic_energy(&q, &v, &p) - t0).abs() / t0;
    assert!(drift <= 1e-10, "relative energy drift {drift:e}");
    assert!((car::constraint_residual(&q, &(car::s_matrix(&q, &p) * v), &p)).amax() < 1e-12);
    // Constant torques, 2 s: the change of T is the work, the integral of tau . v (Simpson).
    let tau = V4::new(0.4, -0.2, 0.3, 0.1);
    let (mut q, mut v) = (q0, v0);
    let mut work = 0.0;
    for _ in 0..2000 {
        let (qm, vm) = rk4(&q, &v, &tau, h / 2.0, &p);
        let (qn, vn) = rk4(&qm, &vm, &tau, h / 2.0, &p);
        work += h / 6.0 * (tau.dot(&v) + 4.0 * tau.dot(&vm) + tau.dot(&vn));
        let _ = qn;
        (q, v) = (qn, vn);
    }
    let change = car::kinetic_energy(&q, &v, &p) - t0;
    assert!(
        (change - work).abs() <= 1e-9 * work.abs().max(1.0),
        "{change} vs work {work}"
    );
}

#[test]
fn a_fork_without_inertia_or_a_rear_axle_at_f_is_refused() {
    let mut p = CarParams::default();
    assert!(p.validate().is_ok());
    p.J_s = 0.0;
    let e = p.validate().unwrap_err().to_string();
    assert!(e.contains("J_s") && e.contains("singular"), "{e}");
    // And the reason is real: with J_s = 0, M* is singular where the steering angle is 0.
    let q = Q6::from_column_slice(&[0.0, 0.0, 0.2, 0.0, 0.4, -0.6]);
    let det = car::m_star(&q, &p).determinant();
    assert!(det.abs() < 1e-12, "det M* = {det}");
    p.J_s = 0.05;
    p.l = -0.5;
    assert!(p.validate().unwrap_err().to_string().contains("l = -0.5"));
}

#[test]
fn the_look_ahead_jacobian_is_the_derivative_of_the_output_and_its_determinant_is_specs() {
    let p = CarParams::default();
    let d = 0.1;
    for (q, v) in samples() {
        let q_dot = car::s_matrix(&q, &p) * v;
        // x_dot = J v: central differences of the output along q_dot = S v.
        let fd = rate(&q, &q_dot, 1e-6, |q| cc::output(q, &p, d));
        let j = cc::j_matrix(&q, &p, d);
        assert!(
            (fd - j * v).amax() <= 1e-8 * v.amax().max(1.0),
            "J v: {fd} vs {}",
            j * v
        );
        // J_dot v: central differences of J(q(t)) v along the motion.
        let jd = rate(&q, &q_dot, 1e-6, |q| cc::j_matrix(q, &p, d)) * v;
        let an = cc::j_dot_v(&q, &v, &p, d);
        assert!(
            (jd - an).amax() <= 1e-6 * jd.amax().max(1.0),
            "J_dot v: {jd} vs {an}"
        );
        // spec §8: det J = d r l_1 l_2 sin(theta_2), at rest and at the cusp alike.
        let want = d * p.base.r * p.base.l_1 * p.base.l_2 * q[5].sin();
        assert!(
            (j.determinant() - want).abs() <= 1e-14,
            "{} vs {want}",
            j.determinant()
        );
    }
}

/// A smooth reference: F along a wave, E ahead of it within the arm's reach.
fn reference(t: f64) -> cc::CarReference {
    let (s, c) = (0.5 * t).sin_cos();
    let f = [0.3 * t, 0.2 * s];
    let f_dot = [0.3, 0.1 * c];
    let f_ddot = [0.0, -0.05 * s];
    let f_dddot = [0.0, -0.025 * c];
    let (nn, dd) = (
        f_dot[0] * f_ddot[1] - f_dot[1] * f_ddot[0],
        f_dot[0].powi(2) + f_dot[1].powi(2),
    );
    let n_dot = f_dot[0] * f_dddot[1] - f_dot[1] * f_dddot[0];
    let d_dot = 2.0 * (f_dot[0] * f_ddot[0] + f_dot[1] * f_ddot[1]);
    let (st, ct) = t.sin_cos();
    cc::CarReference {
        e: [f[0] + 0.4 + 0.05 * st, f[1] + 0.3 + 0.05 * ct],
        e_dot: [f_dot[0] + 0.05 * ct, f_dot[1] - 0.05 * st],
        e_ddot: [f_ddot[0] - 0.05 * st, f_ddot[1] - 0.05 * ct],
        f,
        f_dot,
        f_ddot,
        beta: f_dot[1].atan2(f_dot[0]),
        beta_dot: nn / dd,
        beta_ddot: (n_dot * dd - nn * d_dot) / (dd * dd),
    }
}

fn measure(q: &Q6, v: &V4, p: &CarParams, d: f64) -> cc::CarMeasurement {
    let x = cc::output(q, p, d);
    let x_dot = cc::j_matrix(q, p, d) * v;
    let q_dot = car::s_matrix(q, p) * v;
    cc::CarMeasurement {
        e: [x[0], x[1]],
        e_dot: [x_dot[0], x_dot[1]],
        f: [q[0], q[1]],
        f_dot: [q_dot[0], q_dot[1]],
        q: *q,
        v: *v,
        phi_dot: q_dot[2],
    }
}

#[test]
fn with_exact_parameters_the_errors_of_e_and_p_are_the_designed_ones() {
    // spec §8: Eqs. 22-24 on the output [E, P] make e_ddot + k_v e_dot + k_p e = 0 on every
    // axis, whatever the start; F's error is not designed. Continuous-time control (evaluated
    // at every Runge-Kutta stage), so only the integrator's error separates the two.
    let p = CarParams::default();
    let (k_p, k_v, d) = (36.0, 12.0, 0.1);
    let r0 = reference(0.0);
    let mut q = Q6::from_column_slice(&[
        r0.f[0] + 0.02,
        r0.f[1] - 0.01,
        r0.beta + 0.05,
        0.0,
        0.6,
        -1.0,
    ]);
    let mut v = V4::zeros();
    let tau_of = |q: &Q6, v: &V4, t: f64| {
        cc::control(&measure(q, v, &p, d), &reference(t), &p, k_p, k_v, d).unwrap()
    };
    let first = tau_of(&q, &v, 0.0);
    let e0 = first.e;
    let x_dot0 = cc::j_matrix(&q, &p, d) * v;
    let r = reference(0.0);
    let (ub, nb) = ((r.beta.cos(), r.beta.sin()), (-r.beta.sin(), r.beta.cos()));
    let pd_dot = [
        r.f_dot[0] + d * r.beta_dot * nb.0,
        r.f_dot[1] + d * r.beta_dot * nb.1,
    ];
    let _ = ub;
    let e_dot0 = V4::new(r.e_dot[0], r.e_dot[1], pd_dot[0], pd_dot[1]) - x_dot0;
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    let mut min_det = f64::INFINITY;
    for k in 0..3000 {
        let t = k as f64 * h;
        let f = |q: &Q6, v: &V4, t: f64| {
            let tau = tau_of(q, v, t).tau;
            (
                car::s_matrix(q, &p) * v,
                car::forward_dynamics(q, v, &tau, &p).unwrap(),
            )
        };
        let (k1q, k1v) = f(&q, &v, t);
        let (k2q, k2v) = f(&(q + 0.5 * h * k1q), &(v + 0.5 * h * k1v), t + 0.5 * h);
        let (k3q, k3v) = f(&(q + 0.5 * h * k2q), &(v + 0.5 * h * k2v), t + 0.5 * h);
        let (k4q, k4v) = f(&(q + h * k3q), &(v + h * k3v), t + h);
        q += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
        v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        let now = tau_of(&q, &v, t + h);
        let tt = t + h;
        for i in 0..4 {
            let design = (e0[i] + (e_dot0[i] + 6.0 * e0[i]) * tt) * (-6.0 * tt).exp();
            worst = worst.max((now.e[i] - design).abs());
        }
        min_det = min_det.min(now.det_j.abs());
    }
    assert!(e0.amax() > 0.01, "a real initial error: {e0}");
    assert!(
        worst <= 1e-9,
        "largest gap to the designed response {worst:e}"
    );
    assert!(min_det > 1e-4, "det J stayed away from 0 ({min_det:e})");
}

#[test]
fn car_parameter_table_round_trips_and_names_every_field_once() {
    let p = CarParams::default();
    assert_eq!(CarParams::from_array(p.to_array()), p);
    assert_eq!(
        CarParams::NAMES,
        [
            "m_0", "m_1", "m_2", "J_0", "J_1", "J_2", "J_s", "r", "l", "l_G", "l_1", "l_2", "l_c1",
            "l_c2"
        ]
    );
    for (i, name) in CarParams::NAMES.iter().enumerate() {
        let want = match *name {
            "J_s" => p.J_s,
            "l" => p.l,
            n => p.base.get(n).unwrap(),
        };
        assert_eq!(p.to_array()[i], want, "{name}");
        assert_eq!(CarParams::DEFAULTS[i], want, "{name}");
    }
    // spec §8: the differential drive's errors without b, J_s +5 %, l -4 %.
    let e = p.paper_estimate();
    assert_eq!(e.J_s, 0.05 * 1.05);
    assert_eq!(e.l, 0.50 * 0.96);
    assert_eq!(e.base.m_0, 50.0 * 1.05);
    assert_eq!(e.base.l_c2, 0.175 * 1.03);
    assert_eq!(e.base.b, p.base.b);
    let mut bad = p;
    bad.l = 1e3;
    assert!(bad.validate().unwrap_err().to_string().contains("l = 1000"));
}

#[test]
fn the_bodies_reduced_form_equals_s_transpose_m_s_and_the_definition_of_v_star() {
    // Kane's form (`m_star_v_star`, what the plant integrates, for any scalar) against the
    // definitions through the 6x6 M and V (S^T M S, S^T (M S_dot v + V)).
    let p = CarParams::default();
    for (q, v) in samples() {
        let (ms, vs) = car::m_star_v_star(&q, &v, &p);
        let (ms_def, vs_def) = (car::m_star(&q, &p), car::v_star(&q, &v, &p));
        assert!(
            (ms - ms_def).amax() <= 1e-13 * ms_def.amax(),
            "M*: {ms} vs {ms_def}"
        );
        assert!(
            (vs - vs_def).amax() <= 1e-12 * vs_def.amax().max(1.0),
            "V*: {vs} vs {vs_def}"
        );
        assert!((ms - ms.transpose()).amax() == 0.0 || (ms - ms.transpose()).amax() < 1e-15);
        assert!(
            ms.symmetric_eigenvalues().min() > 0.0,
            "M* positive definite"
        );
    }
}
