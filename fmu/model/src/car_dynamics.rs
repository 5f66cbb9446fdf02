//! Reduced nonholonomic dynamics of the car-like (tricycle) mobile manipulator (SPEC §8), the
//! paper's section 4 carried over to the platform it plans for but gives no dynamics.
//!
//! The front wheel at F (the arm base and the steering axis) is driven and steered; the rear
//! axle, `l` behind F, is passive. `q = [x_F, y_F, phi, gamma, theta_1, theta_2]`,
//! `v = [omega, gamma_dot, theta_1_dot, theta_2_dot]`, `tau = [tau_w, tau_g, tau_1, tau_2]`,
//! `beta = phi + gamma` the direction the front wheel rolls.
//!
//! No body's position depends on `gamma`, so the platform and the two links have the
//! differential drive's kinetic energy in `[x_F, y_F, phi, theta_1, theta_2]`
//! ([`dynamics::mass_matrix`], [`dynamics::v_vector`], with `l_G` from F back to the platform's
//! centre of mass); the steering fork adds `1/2 J_s (phi_dot + gamma_dot)^2`, whose rate row is
//! constant and so adds nothing to `V`. `DYNAMICS.md` has the derivation.

use crate::dynamics;
use crate::math::sin_cos;
use crate::{Params, Q, V4};
use nalgebra::{Matrix2x6, Matrix4, Matrix6, Matrix6x4, SVector, Vector2};

/// `q = [x_F, y_F, phi, gamma, theta_1, theta_2]`.
pub type Q6 = SVector<f64, 6>;

/// SPEC names of the car-like coordinates, in the order of [`Q6`].
pub const Q6_NAMES: [&str; 6] = ["x_F", "y_F", "phi", "gamma", "theta_1", "theta_2"];

/// The car-like platform's parameters: SPEC §1's masses, inertias, `r` and arm (`b` unused,
/// `l_G` from F to the platform's centre of mass), the fork's inertia `J_s` and the wheelbase
/// `l` (F to the rear axle).
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(non_snake_case)]
pub struct CarParams {
    pub base: Params,
    /// Steering fork moment of inertia about the steering axis (kg m2); > 0, else `M*` is
    /// singular.
    pub J_s: f64,
    /// From F back to the rear axle (m).
    pub l: f64,
}

impl Default for CarParams {
    /// SPEC §8 values.
    fn default() -> Self {
        CarParams {
            base: Params::default(),
            J_s: 0.05,
            l: 0.50,
        }
    }
}

/// Why car-like parameters were refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CarParamError {
    #[error(transparent)]
    Base(#[from] crate::ParamError),
    #[error("parameter {field} = {value} must be finite and > 0 ({why})")]
    NotPositive {
        field: &'static str,
        value: f64,
        why: &'static str,
    },
}

/// Index in [`Params::NAMES`] of each car-like field but `J_s` and `l` (`b` is not used).
const BASE_FIELDS: [usize; 12] = [0, 1, 2, 3, 4, 5, 6, 8, 9, 10, 11, 12];

/// Where `J_s` and `l` sit in [`CarParams::NAMES`].
const J_S: usize = 6;
const L: usize = 8;

const fn car_order<T: Copy>(base: [T; 13], j_s: T, l: T) -> [T; 14] {
    let mut out = [j_s; 14];
    let mut i = 0;
    let mut k = 0;
    while i < 14 {
        out[i] = if i == J_S {
            j_s
        } else if i == L {
            l
        } else {
            k += 1;
            base[BASE_FIELDS[k - 1]]
        };
        i += 1;
    }
    out
}

impl CarParams {
    /// SPEC §8 names of the car plant's parameters, in its FMU's order.
    pub const NAMES: [&'static str; 14] = car_order(Params::NAMES, "J_s", "l");

    /// SPEC §8 values, in the order of [`CarParams::NAMES`].
    pub const DEFAULTS: [f64; 14] = car_order(Params::DEFAULTS, 0.05, 0.50);

    /// SI units, in the order of [`CarParams::NAMES`].
    pub const UNITS: [&'static str; 14] = car_order(Params::UNITS, "kg.m2", "m");

    /// One-line meanings, in the order of [`CarParams::NAMES`].
    pub const DESCRIPTIONS: [&'static str; 14] = {
        let mut d = car_order(
            Params::DESCRIPTIONS,
            "Steering fork moment of inertia about the steering axis (> 0)",
            "Wheelbase: from F (front wheel, steering axis) back to the rear axle",
        );
        d[7] = "Front (driven and steered) wheel radius";
        d[9] = "Distance from the platform's centre of mass G forward to F";
        d
    };

    /// Physical ranges, in the order of [`CarParams::NAMES`] (as for the differential drive).
    pub const RANGES: [(f64, f64); 14] = car_order(
        Params::RANGES,
        (crate::params::MIN_INERTIA, crate::params::MAX_INERTIA),
        crate::params::LENGTH_RANGE,
    );

    /// SPEC §8's 3-5 % estimate: SPEC §2's errors without `b`, plus `J_s +5 %`, `l -4 %`.
    pub const PAPER_RELATIVE_ERRORS: [f64; 14] =
        car_order(crate::params::PAPER_RELATIVE_ERRORS, 0.05, -0.04);

    /// The values in the order of [`CarParams::NAMES`].
    pub fn to_array(&self) -> [f64; 14] {
        car_order(self.base.to_array(), self.J_s, self.l)
    }

    /// Inverse of [`CarParams::to_array`] (`b` keeps its default, unused); not validated.
    pub fn from_array(a: [f64; 14]) -> Self {
        let mut base = Params::DEFAULTS;
        for (k, &i) in BASE_FIELDS.iter().enumerate() {
            base[i] = a[if k < J_S {
                k
            } else if k + 1 < L {
                k + 1
            } else {
                k + 2
            }];
        }
        CarParams {
            base: Params::from_array(base),
            J_s: a[J_S],
            l: a[L],
        }
    }

    /// Every field multiplied by `1 + rel[i]` (in the order of [`CarParams::NAMES`]).
    pub fn scaled(&self, rel: &[f64; 14]) -> Self {
        let mut a = self.to_array();
        for (v, e) in a.iter_mut().zip(rel) {
            *v *= 1.0 + e;
        }
        Self::from_array(a)
    }

    /// The controller's estimates of SPEC §8's 3-5 % case.
    pub fn paper_estimate(&self) -> Self {
        self.scaled(&Self::PAPER_RELATIVE_ERRORS)
    }

    /// The shared fields as the differential drive checks them (its track `b` is not used
    /// here, so only its range matters), then `J_s > 0` and `l > 0`.
    pub fn validate(&self) -> Result<(), CarParamError> {
        self.base.validate()?;
        for (field, value, why) in [
            (
                "J_s",
                self.J_s,
                "with J_s = 0 the reduced inertia M* is singular",
            ),
            ("l", self.l, "the rear axle must be behind F"),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(CarParamError::NotPositive { field, value, why });
            }
        }
        for i in [J_S, L] {
            let (field, value, (min, max)) = (Self::NAMES[i], self.to_array()[i], Self::RANGES[i]);
            if !(min..=max).contains(&value) {
                return Err(crate::ParamError::OutOfRange {
                    field,
                    value,
                    min,
                    max,
                }
                .into());
            }
        }
        Ok(())
    }
}

/// The differential drive's coordinates `[x_F, y_F, phi, theta_1, theta_2]` of `q` (or of a
/// velocity): what the platform and the links depend on.
fn without_gamma(q: &Q6) -> Q {
    Q::new(q[0], q[1], q[2], q[4], q[5])
}

/// The 5-vector `x` (differential-drive order) placed in 6 (car-like order), 0 at `gamma`.
fn with_gamma(x: &Q) -> Q6 {
    Q6::from_column_slice(&[x[0], x[1], x[2], 0.0, x[3], x[4]])
}

/// 2x6 constraint matrix: no side slip at the rear axle (Eq. 7) and at the front wheel,
/// `A = [[sin phi, -cos phi, l, 0, 0, 0], [sin beta, -cos beta, 0, 0, 0, 0]]`.
pub fn a_matrix(q: &Q6, p: &CarParams) -> Matrix2x6<f64> {
    let (s, c) = sin_cos(q[2]);
    let (sb, cb) = sin_cos(q[2] + q[3]);
    Matrix2x6::from_rows(&[
        nalgebra::RowVector6::new(s, -c, p.l, 0.0, 0.0, 0.0),
        nalgebra::RowVector6::new(sb, -cb, 0.0, 0.0, 0.0, 0.0),
    ])
}

/// Both rows of `A(q) q_dot` (m/s): the side slip of the rear axle and of the front wheel.
pub fn constraint_residual(q: &Q6, q_dot: &Q6, p: &CarParams) -> Vector2<f64> {
    a_matrix(q, p) * q_dot
}

/// `q_dot = S(q) v`: `x_F_dot = r omega cos beta`, `y_F_dot = r omega sin beta`,
/// `phi_dot = r omega sin(gamma) / l` (Eq. 8); `gamma_dot`, `theta_1_dot`, `theta_2_dot` pass.
pub fn s_matrix(q: &Q6, p: &CarParams) -> Matrix6x4<f64> {
    let (sb, cb) = sin_cos(q[2] + q[3]);
    let r = p.base.r;
    let mut m = Matrix6x4::zeros();
    m[(0, 0)] = r * cb;
    m[(1, 0)] = r * sb;
    m[(2, 0)] = r * crate::math::sin(q[3]) / p.l;
    m[(3, 1)] = 1.0;
    m[(4, 2)] = 1.0;
    m[(5, 3)] = 1.0;
    m
}

/// `S_dot` along `q_dot = S v`: the `omega` column turns with `beta_dot = phi_dot + gamma_dot`
/// and its `phi` entry changes with `gamma_dot`.
pub fn s_dot(q: &Q6, v: &V4, p: &CarParams) -> Matrix6x4<f64> {
    let (sb, cb) = sin_cos(q[2] + q[3]);
    let r = p.base.r;
    let phi_dot = r * v[0] * crate::math::sin(q[3]) / p.l;
    let beta_dot = phi_dot + v[1];
    let mut m = Matrix6x4::zeros();
    m[(0, 0)] = -r * sb * beta_dot;
    m[(1, 0)] = r * cb * beta_dot;
    m[(2, 0)] = r * crate::math::cos(q[3]) * v[1] / p.l;
    m
}

/// Input matrix `E(q)`: the traction force `tau_w / r` at F along `beta`, `tau_g` on the
/// steering angle (between platform and fork), the joint torques on the joints; `S^T E = I`.
pub fn e_matrix(q: &Q6, p: &CarParams) -> Matrix6x4<f64> {
    let (sb, cb) = sin_cos(q[2] + q[3]);
    let mut m = Matrix6x4::zeros();
    m[(0, 0)] = cb / p.base.r;
    m[(1, 0)] = sb / p.base.r;
    m[(3, 1)] = 1.0;
    m[(4, 2)] = 1.0;
    m[(5, 3)] = 1.0;
    m
}

/// Unconstrained 6x6 inertia matrix: the bodies' (as for the differential drive) and the fork's
/// `J_s w w^T`, `w = [0, 0, 1, 1, 0, 0]` (its absolute angle `phi + gamma`).
pub fn mass_matrix(q: &Q6, p: &CarParams) -> Matrix6<f64> {
    let m5 = dynamics::mass_matrix(&without_gamma(q), &p.base);
    let idx = [0, 1, 2, 4, 5];
    let mut m = Matrix6::zeros();
    for (i, &a) in idx.iter().enumerate() {
        for (j, &b) in idx.iter().enumerate() {
            m[(a, b)] = m5[(i, j)];
        }
    }
    for a in [2, 3] {
        for b in [2, 3] {
            m[(a, b)] += p.J_s;
        }
    }
    m
}

/// Velocity-dependent forces `V(q, q_dot) = M_dot q_dot - dT/dq`: the bodies' (the fork's rate
/// row is constant and no position depends on `gamma`).
pub fn v_vector(q: &Q6, q_dot: &Q6, p: &CarParams) -> Q6 {
    with_gamma(&dynamics::v_vector(
        &without_gamma(q),
        &without_gamma(q_dot),
        &p.base,
    ))
}

/// Reduced inertia `M* = S^T M S`: depends on `gamma, theta_1, theta_2` only.
#[allow(non_snake_case)]
pub fn m_star(q: &Q6, p: &CarParams) -> Matrix4<f64> {
    let s = s_matrix(q, p);
    s.transpose() * mass_matrix(q, p) * s
}

/// Reduced velocity forces `V* = S^T (M S_dot v + V(q, S v))`.
pub fn v_star(q: &Q6, v: &V4, p: &CarParams) -> V4 {
    let s = s_matrix(q, p);
    let q_dot = s * v;
    s.transpose() * (mass_matrix(q, p) * s_dot(q, v, p) * v + v_vector(q, &q_dot, p))
}

/// Why the reduced dynamics cannot be solved here.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum CarDynamicsError {
    #[error("M* is not positive definite (J_s = 0, or a non-finite state)")]
    Singular,
}

/// `v_dot = M*^-1 (tau - V*)` (Cholesky: `M*` is symmetric positive definite for `J_s > 0`).
pub fn forward_dynamics(q: &Q6, v: &V4, tau: &V4, p: &CarParams) -> Result<V4, CarDynamicsError> {
    let chol = m_star(q, p).cholesky().ok_or(CarDynamicsError::Singular)?;
    Ok(chol.solve(&(tau - v_star(q, v, p))))
}

/// Kinetic energy `1/2 v^T M* v` (J).
pub fn kinetic_energy(q: &Q6, v: &V4, p: &CarParams) -> f64 {
    0.5 * v.dot(&(m_star(q, p) * v))
}
