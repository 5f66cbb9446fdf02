//! The car-like platform's operational output and model-based controller (SPEC §8): the
//! paper's Eqs. 22-24 unchanged, on the output `x = [x_E, y_E, x_P, y_P]`, where
//! `P = F + d_look u(beta)` is a point on the steering fork ahead of the front wheel.
//!
//! Why P and not F: F rolls along `beta` and cannot accelerate sideways from rest, so the
//! Jacobian of `[E, F]` is singular at rest; P's sideways motion is the fork's turning,
//! `d_look beta_dot`, which the steering torque drives directly. `det J = d_look r l_1 l_2
//! sin(theta_2)` is singular only where the arm is.

use crate::car_dynamics::{m_star, v_star, CarDynamicsError, CarParamError, CarParams, Q6};
use crate::controller::GAIN_RANGE;
use crate::math::sin_cos;
use crate::V4;
use nalgebra::{Matrix4, Vector2};

/// The operational output `x = [x_E, y_E, x_P, y_P]`: the end effector E and the point
/// `P = F + d_look u(beta)` on the steering fork, a distance `d_look` ahead of the wheel.
pub fn output(q: &Q6, p: &CarParams, d_look: f64) -> V4 {
    let b = &p.base;
    let (a1, a2) = (q[2] + q[4], q[2] + q[4] + q[5]);
    let beta = q[2] + q[3];
    let e = Vector2::new(q[0], q[1]) + b.l_1 * unit(a1) + b.l_2 * unit(a2);
    let pp = Vector2::new(q[0], q[1]) + d_look * unit(beta);
    V4::new(e[0], e[1], pp[0], pp[1])
}

fn unit(a: f64) -> Vector2<f64> {
    let (s, c) = sin_cos(a);
    Vector2::new(c, s)
}

fn normal(a: f64) -> Vector2<f64> {
    let (s, c) = sin_cos(a);
    Vector2::new(-s, c)
}

/// `x_dot = J(q) v`: columns `omega, gamma_dot, theta_1_dot, theta_2_dot`. F moves at
/// `r omega u(beta)` and the heading at `phi_dot = r omega sin(gamma) / l`; P turns with
/// `beta_dot = phi_dot + gamma_dot`; E with the arm's absolute angles.
/// `det J = d_look r l_1 l_2 sin(theta_2)`: singular only where the arm is.
#[allow(non_snake_case)]
pub fn j_matrix(q: &Q6, p: &CarParams, d_look: f64) -> Matrix4<f64> {
    let b = &p.base;
    let (a1, a2, beta) = (q[2] + q[4], q[2] + q[4] + q[5], q[2] + q[3]);
    let (n1, n2, nb) = (b.l_1 * normal(a1), b.l_2 * normal(a2), normal(beta));
    let turn = b.r * crate::math::sin(q[3]) / p.l; // phi_dot per omega
    let f = b.r * unit(beta);
    let e_omega = f + turn * (n1 + n2);
    let p_omega = f + d_look * turn * nb;
    let mut j = Matrix4::zeros();
    for i in 0..2 {
        j[(i, 0)] = e_omega[i];
        j[(i, 2)] = n1[i] + n2[i];
        j[(i, 3)] = n2[i];
        j[(2 + i, 0)] = p_omega[i];
        j[(2 + i, 1)] = d_look * nb[i];
    }
    j
}

/// `J_dot v`: the output's acceleration at `v_dot = 0` (centripetal and steering terms).
pub fn j_dot_v(q: &Q6, v: &V4, p: &CarParams, d_look: f64) -> V4 {
    let b = &p.base;
    let (a1, a2, beta) = (q[2] + q[4], q[2] + q[4] + q[5], q[2] + q[3]);
    let (sg, cg) = sin_cos(q[3]);
    let (omega, gamma_dot) = (v[0], v[1]);
    let phi_dot = b.r * omega * sg / p.l;
    let phi_ddot = b.r * omega * cg * gamma_dot / p.l; // at v_dot = 0
    let beta_dot = phi_dot + gamma_dot;
    let (w1, w2) = (phi_dot + v[2], phi_dot + v[2] + v[3]);
    let f_ddot = b.r * omega * beta_dot * normal(beta);
    let e_ddot = f_ddot + phi_ddot * (b.l_1 * normal(a1) + b.l_2 * normal(a2))
        - w1 * w1 * b.l_1 * unit(a1)
        - w2 * w2 * b.l_2 * unit(a2);
    let p_ddot = f_ddot + d_look * (phi_ddot * normal(beta) - beta_dot * beta_dot * unit(beta));
    V4::new(e_ddot[0], e_ddot[1], p_ddot[0], p_ddot[1])
}

/// What the car-like controller measures (the car plant's outputs of these names).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CarMeasurement {
    /// `x_E y_E` and `x_E_dot y_E_dot`.
    pub e: [f64; 2],
    pub e_dot: [f64; 2],
    /// `x_F y_F` and `x_F_dot y_F_dot`.
    pub f: [f64; 2],
    pub f_dot: [f64; 2],
    /// `q` (`x_F, y_F, phi, gamma, theta_1, theta_2`) and `v` (`omega, gamma_dot, theta_1_dot,
    /// theta_2_dot`) as measured, and `phi_dot`.
    pub q: Q6,
    pub v: V4,
    pub phi_dot: f64,
}

/// The reference: E's and F's planned position, velocity and acceleration, and the direction of
/// travel `beta_d` of the planned F path with its first two derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CarReference {
    pub e: [f64; 2],
    pub e_dot: [f64; 2],
    pub e_ddot: [f64; 2],
    pub f: [f64; 2],
    pub f_dot: [f64; 2],
    pub f_ddot: [f64; 2],
    pub beta: f64,
    pub beta_dot: f64,
    pub beta_ddot: f64,
}

/// The controller's answer: torques, the designed errors `e = [E, P]_d - [E, P]`, F's error
/// (reported, not designed) and `det J`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CarControl {
    pub tau: V4,
    pub e: V4,
    pub e_f: [f64; 2],
    pub det_j: f64,
}

/// Eqs. 22-24 with the output `[E, P]`: `tau = M* J^-1 (x_ddot* - J_dot v) + V*`,
/// `x_ddot* = x_ddot_d + k_v (x_dot_d - x_dot) + k_p (x_d - x)`, from the estimates `est` and the
/// measured angles and `v`. P and P_dot come from measured quantities only (F, F_dot, `beta =
/// phi + gamma`, `beta_dot = phi_dot + gamma_dot`), never from the estimates of `r` or `l`.
pub fn control(
    m: &CarMeasurement,
    r: &CarReference,
    est: &CarParams,
    k_p: f64,
    k_v: f64,
    d_look: f64,
) -> Result<CarControl, CarDynamicsError> {
    let beta = m.q[2] + m.q[3];
    let beta_dot = m.phi_dot + m.v[1];
    let (ub, nb) = (unit(beta), normal(beta));
    let x = V4::new(
        m.e[0],
        m.e[1],
        m.f[0] + d_look * ub[0],
        m.f[1] + d_look * ub[1],
    );
    let x_dot = V4::new(
        m.e_dot[0],
        m.e_dot[1],
        m.f_dot[0] + d_look * beta_dot * nb[0],
        m.f_dot[1] + d_look * beta_dot * nb[1],
    );
    let (ubd, nbd) = (unit(r.beta), normal(r.beta));
    let pd = |k: usize| r.f[k] + d_look * ubd[k];
    let pd_dot = |k: usize| r.f_dot[k] + d_look * r.beta_dot * nbd[k];
    let pd_ddot =
        |k: usize| r.f_ddot[k] + d_look * (r.beta_ddot * nbd[k] - r.beta_dot * r.beta_dot * ubd[k]);
    let x_d = V4::new(r.e[0], r.e[1], pd(0), pd(1));
    let x_dot_d = V4::new(r.e_dot[0], r.e_dot[1], pd_dot(0), pd_dot(1));
    let x_ddot_d = V4::new(r.e_ddot[0], r.e_ddot[1], pd_ddot(0), pd_ddot(1));
    let e = x_d - x;
    let x_ddot_star = x_ddot_d + k_v * (x_dot_d - x_dot) + k_p * e;
    let j = j_matrix(&m.q, est, d_look);
    let lu = j.lu();
    let w = lu
        .solve(&(x_ddot_star - j_dot_v(&m.q, &m.v, est, d_look)))
        .ok_or(CarDynamicsError::Singular)?;
    let tau = m_star(&m.q, est) * w + v_star(&m.q, &m.v, est);
    Ok(CarControl {
        tau,
        e,
        e_f: [r.f[0] - m.f[0], r.f[1] - m.f[1]],
        det_j: j.determinant(),
    })
}

/// SPEC §8's look-ahead distance (m).
pub const D_LOOK_DEFAULT: f64 = 0.1;

/// Why a car-like controller setting was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CarControllerError {
    #[error("estimate: {0}")]
    Params(#[from] CarParamError),
    #[error("parameter {field} = {value} is refused: {reason}")]
    Setting {
        field: &'static str,
        value: f64,
        reason: &'static str,
    },
}

/// The car-like controller: its estimates, gains and look-ahead distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CarController {
    pub params: CarParams,
    pub k_p: f64,
    pub k_v: f64,
    pub d_look: f64,
}

impl CarController {
    /// SPEC §3's gains (a double pole at -6 on every axis) and SPEC §8's `d_look`.
    pub fn new(params: CarParams) -> Self {
        CarController {
            params,
            k_p: 36.0,
            k_v: 12.0,
            d_look: D_LOOK_DEFAULT,
        }
    }

    /// The estimates as the plant checks its parameters, gains in [`GAIN_RANGE`], and
    /// `d_look` > 0 (P ahead of the wheel) within the lengths' range.
    pub fn validate(&self) -> Result<(), CarControllerError> {
        self.params.validate()?;
        let (lo, hi) = GAIN_RANGE;
        for (field, value) in [("k_p", self.k_p), ("k_v", self.k_v)] {
            if !(lo..=hi).contains(&value) {
                return Err(CarControllerError::Setting {
                    field,
                    value,
                    reason: "a gain must be in [1e-6, 1e6]",
                });
            }
        }
        let (lo, hi) = crate::params::LENGTH_RANGE;
        if !(lo..=hi).contains(&self.d_look) {
            return Err(CarControllerError::Setting {
                field: "d_look",
                value: self.d_look,
                reason: "the look-ahead point P = F + d_look u(beta) must be ahead of the front \
                         wheel in its direction of travel (d_look > 0; at d_look = 0 P is F, which \
                         cannot accelerate sideways from rest, and J is singular); \
                         allowed [1e-4 m, 100 m]",
            });
        }
        Ok(())
    }

    /// [`control`] with this controller's settings.
    pub fn control(
        &self,
        m: &CarMeasurement,
        r: &CarReference,
    ) -> Result<CarControl, CarDynamicsError> {
        control(m, r, &self.params, self.k_p, self.k_v, self.d_look)
    }
}

/// The car controller FMU's 32 inputs, in its order, as a measurement and a reference: the car
/// plant's outputs `x_E ... theta_2_dot` (17), then `x_E_d ... y_F_ddot_d` (12) and
/// `beta_d beta_dot_d beta_ddot_d`.
pub fn split_inputs(u: &[f64; 32]) -> (CarMeasurement, CarReference) {
    let two = |i: usize| [u[i], u[i + 1]];
    let m = CarMeasurement {
        e: two(0),
        f: two(2),
        e_dot: two(4),
        f_dot: two(6),
        q: Q6::from_column_slice(&[u[2], u[3], u[8], u[9], u[10], u[11]]),
        phi_dot: u[12],
        v: V4::new(u[13], u[14], u[15], u[16]),
    };
    let r = CarReference {
        e: two(17),
        f: two(19),
        e_dot: two(21),
        f_dot: two(23),
        e_ddot: two(25),
        f_ddot: two(27),
        beta: u[29],
        beta_dot: u[30],
        beta_ddot: u[31],
    };
    (m, r)
}
