//! The car-like platform's operational output and model-based controller (spec §8): the
//! paper's Eqs. 22-24 unchanged, on the output `x = [x_E, y_E, x_P, y_P]`, where
//! `P = F + d_look u(beta)` is a point on the steering fork ahead of the front wheel.
//!
//! Why P and not F: F rolls along `beta` and cannot accelerate sideways from rest, so the
//! Jacobian of `[E, F]` is singular at rest; P's sideways motion is the fork's turning,
//! `d_look beta_dot`, which the steering torque drives directly. `det J = d_look r l_1 l_2
//! sin(theta_2)` is singular only where the arm is.

use crate::car_dynamics::{m_star_v_star, CarDynamicsError, CarParamError, CarParams, Q6};
use crate::controller::{DAMPING_THRESHOLD, GAIN_RANGE};
use crate::math::{c, sin, sin_cos, Real};
use crate::V4;
use nalgebra::{Matrix4, SVector, Vector2, Vector4};

/// The operational output `x = [x_E, y_E, x_P, y_P]`: the end effector E and the point
/// `P = F + d_look u(beta)` on the steering fork, a distance `d_look` ahead of the wheel.
pub fn output<T: Real>(q: &SVector<T, 6>, p: &CarParams, d_look: f64) -> Vector4<T> {
    let b = &p.base;
    let (a1, a2) = (q[2] + q[4], q[2] + q[4] + q[5]);
    let beta = q[2] + q[3];
    let f = Vector2::new(q[0], q[1]);
    let e = f + unit(a1) * c::<T>(b.l_1) + unit(a2) * c::<T>(b.l_2);
    let pp = f + unit(beta) * c::<T>(d_look);
    Vector4::new(e[0], e[1], pp[0], pp[1])
}

fn unit<T: Real>(a: T) -> Vector2<T> {
    let (s, c) = sin_cos(a);
    Vector2::new(c, s)
}

fn normal<T: Real>(a: T) -> Vector2<T> {
    let (s, c) = sin_cos(a);
    Vector2::new(-s, c)
}

/// `x_dot = J(q) v`: columns `omega, gamma_dot, theta_1_dot, theta_2_dot`. F moves at
/// `r omega u(beta)` and the heading at `phi_dot = r omega sin(gamma) / l`; P turns with
/// `beta_dot = phi_dot + gamma_dot`; E with the arm's absolute angles.
/// `det J = d_look r l_1 l_2 sin(theta_2)`: singular only where the arm is.
#[allow(non_snake_case)]
pub fn j_matrix<T: Real>(q: &SVector<T, 6>, p: &CarParams, d_look: f64) -> Matrix4<T> {
    let b = &p.base;
    let d = c::<T>(d_look);
    let (a1, a2, beta) = (q[2] + q[4], q[2] + q[4] + q[5], q[2] + q[3]);
    let (n1, n2, nb) = (
        normal(a1) * c::<T>(b.l_1),
        normal(a2) * c::<T>(b.l_2),
        normal(beta),
    );
    let turn = c::<T>(b.r) * sin(q[3]) / c::<T>(p.l); // phi_dot per omega
    let f = unit(beta) * c::<T>(b.r);
    let e_omega = f + (n1 + n2) * turn;
    let p_omega = f + nb * (d * turn);
    let mut j = Matrix4::zeros();
    for i in 0..2 {
        j[(i, 0)] = e_omega[i];
        j[(i, 2)] = n1[i] + n2[i];
        j[(i, 3)] = n2[i];
        j[(2 + i, 0)] = p_omega[i];
        j[(2 + i, 1)] = d * nb[i];
    }
    j
}

/// `J_dot v`: the output's acceleration at `v_dot = 0` (centripetal and steering terms).
pub fn j_dot_v<T: Real>(
    q: &SVector<T, 6>,
    v: &Vector4<T>,
    p: &CarParams,
    d_look: f64,
) -> Vector4<T> {
    let b = &p.base;
    let (r, l, d) = (c::<T>(b.r), c::<T>(p.l), c::<T>(d_look));
    let (a1, a2, beta) = (q[2] + q[4], q[2] + q[4] + q[5], q[2] + q[3]);
    let (sg, cg) = sin_cos(q[3]);
    let (omega, gamma_dot) = (v[0], v[1]);
    let phi_dot = r * omega * sg / l;
    let phi_ddot = r * omega * cg * gamma_dot / l; // at v_dot = 0
    let beta_dot = phi_dot + gamma_dot;
    let (w1, w2) = (phi_dot + v[2], phi_dot + v[2] + v[3]);
    let (l_1, l_2) = (c::<T>(b.l_1), c::<T>(b.l_2));
    let f_ddot = normal(beta) * (r * omega * beta_dot);
    let e_ddot = f_ddot + (normal(a1) * l_1 + normal(a2) * l_2) * phi_ddot
        - unit(a1) * (w1 * w1 * l_1)
        - unit(a2) * (w2 * w2 * l_2);
    let p_ddot = f_ddot + (normal(beta) * phi_ddot - unit(beta) * (beta_dot * beta_dot)) * d;
    Vector4::new(e_ddot[0], e_ddot[1], p_ddot[0], p_ddot[1])
}

/// What the car-like controller measures (the car plant's outputs of these names).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CarMeasurement<T: Real = f64> {
    /// `x_E y_E` and `x_E_dot y_E_dot`.
    pub e: [T; 2],
    pub e_dot: [T; 2],
    /// `x_F y_F` and `x_F_dot y_F_dot`.
    pub f: [T; 2],
    pub f_dot: [T; 2],
    /// `q` (`x_F, y_F, phi, gamma, theta_1, theta_2`) and `v` (`omega, gamma_dot, theta_1_dot,
    /// theta_2_dot`) as measured, and `phi_dot`.
    pub q: SVector<T, 6>,
    pub v: Vector4<T>,
    pub phi_dot: T,
}

impl Default for CarMeasurement {
    fn default() -> Self {
        CarMeasurement {
            e: [0.0; 2],
            e_dot: [0.0; 2],
            f: [0.0; 2],
            f_dot: [0.0; 2],
            q: Q6::zeros(),
            v: V4::zeros(),
            phi_dot: 0.0,
        }
    }
}

/// The reference: E's and F's planned position, velocity and acceleration, and the direction of
/// travel `beta_d` of the planned F path with its first two derivatives.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CarReference<T: Real = f64> {
    pub e: [T; 2],
    pub e_dot: [T; 2],
    pub e_ddot: [T; 2],
    pub f: [T; 2],
    pub f_dot: [T; 2],
    pub f_ddot: [T; 2],
    pub beta: T,
    pub beta_dot: T,
    pub beta_ddot: T,
}

/// The controller's answer: torques, the designed errors `e = [E, P]_d - [E, P]`, F's error
/// (reported, not designed) and `det J`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CarControl<T: Real = f64> {
    pub tau: Vector4<T>,
    pub e: Vector4<T>,
    pub e_f: [T; 2],
    pub det_j: T,
}

/// Eqs. 22-24 with the output `[E, P]`: `tau = M* J^-1 (x_ddot* - J_dot v) + V*`,
/// `x_ddot* = x_ddot_d + k_v (x_dot_d - x_dot) + k_p (x_d - x)`, from the estimates `est` and the
/// measured angles and `v`. P and P_dot come from measured quantities only (F, F_dot, `beta =
/// phi + gamma`, `beta_dot = phi_dot + gamma_dot`), never from the estimates of `r` or `l`. For
/// any scalar: with dual numbers, the exact derivatives of the law.
pub fn control<T: Real>(
    m: &CarMeasurement<T>,
    r: &CarReference<T>,
    est: &CarParams,
    k_p: f64,
    k_v: f64,
    d_look: f64,
) -> Result<CarControl<T>, CarDynamicsError> {
    let d = c::<T>(d_look);
    let beta = m.q[2] + m.q[3];
    let beta_dot = m.phi_dot + m.v[1];
    let (ub, nb) = (unit(beta), normal(beta));
    let x = Vector4::new(m.e[0], m.e[1], m.f[0] + d * ub[0], m.f[1] + d * ub[1]);
    let x_dot = Vector4::new(
        m.e_dot[0],
        m.e_dot[1],
        m.f_dot[0] + d * beta_dot * nb[0],
        m.f_dot[1] + d * beta_dot * nb[1],
    );
    let (ubd, nbd) = (unit(r.beta), normal(r.beta));
    let pd = |k: usize| r.f[k] + d * ubd[k];
    let pd_dot = |k: usize| r.f_dot[k] + d * r.beta_dot * nbd[k];
    let pd_ddot =
        |k: usize| r.f_ddot[k] + d * (r.beta_ddot * nbd[k] - r.beta_dot * r.beta_dot * ubd[k]);
    let x_d = Vector4::new(r.e[0], r.e[1], pd(0), pd(1));
    let x_dot_d = Vector4::new(r.e_dot[0], r.e_dot[1], pd_dot(0), pd_dot(1));
    let x_ddot_d = Vector4::new(r.e_ddot[0], r.e_ddot[1], pd_ddot(0), pd_ddot(1));
    let e = x_d - x;
    let x_ddot_star = x_ddot_d + (x_dot_d - x_dot) * c::<T>(k_v) + e * c::<T>(k_p);
    let j = j_matrix(&m.q, est, d_look);
    let w = j
        .lu()
        .solve(&(x_ddot_star - j_dot_v(&m.q, &m.v, est, d_look)))
        .ok_or(CarDynamicsError::Singular)?;
    let (ms, vs) = m_star_v_star(&m.q, &m.v, est);
    Ok(CarControl {
        tau: ms * w + vs,
        e,
        e_f: [r.f[0] - m.f[0], r.f[1] - m.f[1]],
        det_j: j.determinant(),
    })
}

/// spec §8's look-ahead distance (m).
pub const D_LOOK_DEFAULT: f64 = 0.1;

/// Why a car-like controller setting was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CarControllerError {
    #[error("estimate: {0}")]
    Params(#[from] CarParamError),
    #[error("parameter {field} = {} is refused: {reason}", ryu::Buffer::new().format(*.value))]
    Setting {
        field: &'static str,
        value: f64,
        reason: &'static str,
    },
}

/// The car-like controller: its estimates, gains and look-ahead distance (serialized as the
/// 14 estimates in the FMU's order, then `k_p`, `k_v`, `d_look`).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CarController {
    pub params: CarParams,
    pub k_p: f64,
    pub k_v: f64,
    pub d_look: f64,
}

impl CarController {
    /// spec §3's gains (a double pole at -6 on every axis) and spec §8's `d_look`.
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
    pub fn control<T: Real>(
        &self,
        m: &CarMeasurement<T>,
        r: &CarReference<T>,
    ) -> Result<CarControl<T>, CarDynamicsError> {
        control(m, r, &self.params, self.k_p, self.k_v, self.d_look)
    }
}

/// The car controller FMU's 32 inputs, in its order, as a measurement and a reference: the car
/// plant's outputs `x_E ... theta_2_dot` (17), then `x_E_d ... y_F_ddot_d` (12) and
/// `beta_d beta_dot_d beta_ddot_d`.
pub fn split_inputs<T: Real>(u: &[T; 32]) -> (CarMeasurement<T>, CarReference<T>) {
    let two = |i: usize| [u[i], u[i + 1]];
    let m = CarMeasurement {
        e: two(0),
        f: two(2),
        e_dot: two(4),
        f_dot: two(6),
        q: SVector::<T, 6>::from_column_slice(&[u[2], u[3], u[8], u[9], u[10], u[11]]),
        phi_dot: u[12],
        v: Vector4::new(u[13], u[14], u[15], u[16]),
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

impl crate::controller::ControlMap for CarController {
    const WHAT: &'static str = "car controller";
    const N_INPUTS: usize = 32;
    const N_OUTPUTS: usize = 11;

    fn check(&self) -> Result<(), String> {
        self.validate().map_err(|e| e.to_string())
    }

    fn outputs<T: Real>(&self, u: &[T], out: &mut [T]) -> Result<bool, String> {
        let (m, r) = split_inputs(u.try_into().expect("32 inputs"));
        let theta_2 = m.q[5].value();
        let near = sin(theta_2).abs() < DAMPING_THRESHOLD;
        let o = self
            .control(&m, &r)
            .map_err(|e| format!("no torques: {e} (theta_2 = {theta_2} rad)"))?;
        out[..4].copy_from_slice(o.tau.as_slice());
        out[4..8].copy_from_slice(o.e.as_slice());
        out[8..10].copy_from_slice(&o.e_f);
        out[10] = o.det_j;
        Ok(near)
    }

    fn warning(&self, u: &[f64], _out: &[f64], t: f64) -> String {
        let theta_2 = u[11];
        format!(
            "t = {t}: |sin theta_2| = {:.3e} is below {DAMPING_THRESHOLD} (theta_2 = {theta_2} rad): \
             the arm is near its singularity, where det J = d_look r l_1 l_2 sin(theta_2) \
             vanishes and the torques grow without bound (warned once)",
            sin(theta_2).abs(),
        )
    }
}
