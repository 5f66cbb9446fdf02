//! Reduced nonholonomic dynamics of the car-like (tricycle) mobile manipulator (spec §8), the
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
//! constant and so adds nothing to `V`. `docs/explanation/dynamics.md` has the derivation.

use crate::dynamics::{self, Factored, InertiaAt};
use crate::math::{c, sin_cos, Real};
use crate::{Params, Q, V4};
use nalgebra::{
    Matrix2x4, Matrix2x6, Matrix4, Matrix6, Matrix6x4, RowVector4, SVector, Vector2, Vector4,
};
use serde::{Deserialize, Serialize};

/// `q = [x_F, y_F, phi, gamma, theta_1, theta_2]`.
pub type Q6 = SVector<f64, 6>;

/// spec names of the car-like coordinates, in the order of [`Q6`].
pub const Q6_NAMES: [&str; 6] = ["x_F", "y_F", "phi", "gamma", "theta_1", "theta_2"];

/// The car-like platform's parameters: spec §1's masses, inertias, `r` and arm (`b` unused,
/// `l_G` from F to the platform's centre of mass), the fork's inertia `J_s` and the wheelbase
/// `l` (F to the rear axle).
///
/// Serialized as the 14 values in the FMU's order ([`CarParams::to_array`]), like the FMU
/// tables list them.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(into = "[f64; 14]", from = "[f64; 14]")]
#[allow(non_snake_case)]
pub struct CarParams {
    pub base: Params,
    /// Steering fork moment of inertia about the steering axis (kg m2); > 0, else `M*` is
    /// singular.
    pub J_s: f64,
    /// From F back to the rear axle (m).
    pub l: f64,
}

impl From<CarParams> for [f64; 14] {
    fn from(p: CarParams) -> Self {
        p.to_array()
    }
}

impl From<[f64; 14]> for CarParams {
    fn from(a: [f64; 14]) -> Self {
        CarParams::from_array(a)
    }
}

impl Default for CarParams {
    /// spec §8 values.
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
    #[error("parameter {field} = {} must be finite and > 0 ({why})", ryu::Buffer::new().format(*.value))]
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
    /// spec §8 names of the car plant's parameters, in its FMU's order.
    pub const NAMES: [&'static str; 14] = car_order(Params::NAMES, "J_s", "l");

    /// spec §8 values, in the order of [`CarParams::NAMES`].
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

    /// spec §8's 3-5 % estimate: spec §2's errors without `b`, plus `J_s +5 %`, `l -4 %`.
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

    /// The controller's estimates of spec §8's 3-5 % case.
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
pub fn a_matrix<T: Real>(q: &SVector<T, 6>, p: &CarParams) -> Matrix2x6<T> {
    let (s, co) = sin_cos(q[2]);
    let (sb, cb) = sin_cos(q[2] + q[3]);
    let z = T::zero();
    Matrix2x6::from_rows(&[
        nalgebra::RowVector6::new(s, -co, c::<T>(p.l), z, z, z),
        nalgebra::RowVector6::new(sb, -cb, z, z, z, z),
    ])
}

/// Both rows of `A(q) q_dot` (m/s): the side slip of the rear axle and of the front wheel.
pub fn constraint_residual<T: Real>(
    q: &SVector<T, 6>,
    q_dot: &SVector<T, 6>,
    p: &CarParams,
) -> Vector2<T> {
    a_matrix(q, p) * q_dot
}

/// `q_dot = S(q) v`: `x_F_dot = r omega cos beta`, `y_F_dot = r omega sin beta`,
/// `phi_dot = r omega sin(gamma) / l` (Eq. 8); `gamma_dot`, `theta_1_dot`, `theta_2_dot` pass.
/// Generic: with dual numbers it gives the derivatives of `q_dot` (Model Exchange).
pub fn s_matrix<T: Real>(q: &SVector<T, 6>, p: &CarParams) -> Matrix6x4<T> {
    let (sb, cb) = sin_cos(q[2] + q[3]);
    let r = c::<T>(p.base.r);
    let mut m = Matrix6x4::zeros();
    m[(0, 0)] = r * cb;
    m[(1, 0)] = r * sb;
    m[(2, 0)] = r * crate::math::sin(q[3]) / c::<T>(p.l);
    m[(3, 1)] = T::one();
    m[(4, 2)] = T::one();
    m[(5, 3)] = T::one();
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

/// Reduced inertia `M* = S^T M S` (the definition, through the 6x6 `M`): depends on `gamma,
/// theta_1, theta_2` only. [`m_star_v_star`] computes it without `M`, for any scalar.
#[allow(non_snake_case)]
pub fn m_star(q: &Q6, p: &CarParams) -> Matrix4<f64> {
    let s = s_matrix(q, p);
    s.transpose() * mass_matrix(q, p) * s
}

/// Reduced velocity forces `V* = S^T (M S_dot v + V(q, S v))` (the definition).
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

/// `M*` and `V*` together from the bodies' reduced Jacobians (Kane's form, `docs/explanation/dynamics.md`): the
/// velocity of each centre of mass is `X_i v` (2x4) and its acceleration at `v_dot = 0` is
/// `c_i`; each body turns at `a_i v` with `a_i_dot v = phi_ddot` at `v_dot = 0` (only the
/// heading's row depends on `q`). Then `M* = sum m_i X_i^T X_i + J_i a_i^T a_i` and
/// `V* = sum m_i X_i^T c_i + J_i a_i^T phi_ddot`. The same values as [`m_star`] and [`v_star`]
/// (a test), for any scalar: with dual numbers, the exact derivatives of the dynamics.
pub fn m_star_v_star<T: Real>(
    q: &SVector<T, 6>,
    v: &Vector4<T>,
    p: &CarParams,
) -> (Matrix4<T>, Vector4<T>) {
    let inertia = CarInertia::at(q, p);
    (inertia.m_star, inertia.v_star(v, p))
}

/// `M*` of a configuration with what `V*` needs of it: the configuration's half of
/// [`m_star_v_star`], computed before the velocities are known.
#[derive(Debug, Clone, Copy)]
pub(crate) struct CarInertia<T: Real> {
    pub m_star: Matrix4<T>,
    geometry: CarGeometry<T>,
    /// `X_g`, `X_a`, `X_b`: the velocity maps of the platform's and the links' centres of mass.
    x: [Matrix2x4<T>; 3],
    /// `sum J_i a_i^T`: the turning forces per unit `phi_ddot`.
    turning: Vector4<T>,
}

impl<T: Real> CarInertia<T> {
    #[inline(always)]
    pub(crate) fn at(q: &SVector<T, 6>, p: &CarParams) -> Self {
        let b = &p.base;
        let geometry = car_geometry(q, p);
        let CarGeometry {
            a: [a0, r1, r2, rf],
            x_f: xf,
            n: [n0, n1, n2],
            ..
        } = geometry;
        let (l_g, l_1, l_c1, l_c2) = (c::<T>(b.l_g), c::<T>(b.l_1), c::<T>(b.l_c1), c::<T>(b.l_c2));
        // G = F - l_G u(phi); the links' centres from F along the arm.
        let xg = xf - n0 * a0 * l_g;
        let xa = xf + n1 * r1 * l_c1;
        let xb = xf + n1 * r1 * l_1 + n2 * r2 * l_c2;
        let (m_0, m_1, m_2) = (c::<T>(b.m_0), c::<T>(b.m_1), c::<T>(b.m_2));
        let (j_0, j_1, j_2, j_s) = (c::<T>(b.J_0), c::<T>(b.J_1), c::<T>(b.J_2), c::<T>(p.J_s));
        let m_star = xg.transpose() * xg * m_0
            + xa.transpose() * xa * m_1
            + xb.transpose() * xb * m_2
            + a0.transpose() * a0 * j_0
            + r1.transpose() * r1 * j_1
            + r2.transpose() * r2 * j_2
            + rf.transpose() * rf * j_s;
        let turning = a0.transpose() * j_0
            + r1.transpose() * j_1
            + r2.transpose() * j_2
            + rf.transpose() * j_s;
        CarInertia {
            m_star,
            geometry,
            x: [xg, xa, xb],
            turning,
        }
    }
}

impl<T: Real> InertiaAt<T> for CarInertia<T> {
    type Params = CarParams;

    #[inline(always)]
    fn m_star(&self) -> &Matrix4<T> {
        &self.m_star
    }

    #[inline(always)]
    fn v_star(&self, v: &Vector4<T>, p: &CarParams) -> Vector4<T> {
        let b = &p.base;
        let [xg, xa, xb] = &self.x;
        let CarGeometry {
            u: [u0, u1, u2],
            n: [n0, n1, n2],
            ..
        } = self.geometry;
        let (cf, [phi_dot, w1, w2], phi_ddot) = car_rates(&self.geometry, v, p);
        let (l_g, l_1, l_c1, l_c2) = (c::<T>(b.l_g), c::<T>(b.l_1), c::<T>(b.l_c1), c::<T>(b.l_c2));
        let cg_ = cf - (n0 * phi_ddot - u0 * (phi_dot * phi_dot)) * l_g;
        let ca = cf + (n1 * phi_ddot - u1 * (w1 * w1)) * l_c1;
        let cb =
            cf + (n1 * phi_ddot - u1 * (w1 * w1)) * l_1 + (n2 * phi_ddot - u2 * (w2 * w2)) * l_c2;
        let (m_0, m_1, m_2) = (c::<T>(b.m_0), c::<T>(b.m_1), c::<T>(b.m_2));
        xg.transpose() * cg_ * m_0
            + xa.transpose() * ca * m_1
            + xb.transpose() * cb * m_2
            + self.turning * phi_ddot
    }
}

/// The car's [`Factored`] inertia in configuration `q`.
#[inline(always)]
pub(crate) fn factored<T: Real>(
    q: &SVector<T, 6>,
    p: &CarParams,
) -> Result<Factored<CarInertia<T>, T>, CarDynamicsError> {
    Factored::new(CarInertia::at(q, p)).ok_or(CarDynamicsError::Singular)
}

/// The world-frame kinematics the car's reduced dynamics are built from, at `(q, v)`: the rate
/// rows of the heading, the links' absolute angles and the fork's (`a`), F's velocity map
/// `X_f` and acceleration `c_f` at `v_dot = 0`, the unit vectors `u`, normals `n` and rates `w`
/// of the heading and the links, and `phi_ddot` at `v_dot = 0` (the only rate row that depends
/// on `q` is the heading's). [`m_star_v_star`] sums the bodies' terms with their masses;
/// [`crate::identification`] keeps them apart.
pub(crate) struct CarFrame<T: Real> {
    pub a: [RowVector4<T>; 4],
    pub x_f: Matrix2x4<T>,
    pub c_f: Vector2<T>,
    pub u: [Vector2<T>; 3],
    pub n: [Vector2<T>; 3],
    pub w: [T; 3],
    pub phi_ddot: T,
}

/// [`CarFrame`] of the car-like platform.
pub(crate) fn car_frame<T: Real>(q: &SVector<T, 6>, v: &Vector4<T>, p: &CarParams) -> CarFrame<T> {
    let g = car_geometry(q, p);
    let (c_f, w, phi_ddot) = car_rates(&g, v, p);
    CarFrame {
        a: g.a,
        x_f: g.x_f,
        c_f,
        u: g.u,
        n: g.n,
        w,
        phi_ddot,
    }
}

/// The part of [`CarFrame`] that depends on the configuration only.
#[derive(Debug, Clone, Copy)]
struct CarGeometry<T: Real> {
    a: [RowVector4<T>; 4],
    x_f: Matrix2x4<T>,
    /// The fork's normal (F's acceleration at `v_dot = 0` is along it).
    n_b: Vector2<T>,
    u: [Vector2<T>; 3],
    n: [Vector2<T>; 3],
    cos_gamma: T,
}

#[inline(always)]
fn car_geometry<T: Real>(q: &SVector<T, 6>, p: &CarParams) -> CarGeometry<T> {
    let z = T::zero();
    let (phi, gamma) = (q[2], q[3]);
    let (a1, a2, beta) = (phi + q[4], phi + q[4] + q[5], phi + gamma);
    let (sg, cg) = sin_cos(gamma);
    let (r, l) = (c::<T>(p.base.r), c::<T>(p.l));
    let turn = r * sg / l; // phi_dot per omega
    let rate = |k: [f64; 3]| RowVector4::new(turn, c::<T>(k[0]), c::<T>(k[1]), c::<T>(k[2]));
    // Each angle's sine and cosine once: its unit vector and its normal share them.
    let [(u_b, n_b), (u0, n0), (u1, n1), (u2, n2)] = [beta, phi, a1, a2].map(unit_and_normal);
    CarGeometry {
        // The heading, the links' absolute angles and the fork's (phi + gamma).
        a: [
            rate([0.0; 3]),
            rate([0.0, 1.0, 0.0]),
            rate([0.0, 1.0, 1.0]),
            rate([1.0, 0.0, 0.0]),
        ],
        // F rolls along beta.
        x_f: Matrix2x4::new(r * u_b[0], z, z, z, r * u_b[1], z, z, z),
        n_b,
        u: [u0, u1, u2],
        n: [n0, n1, n2],
        cos_gamma: cg,
    }
}

/// The part of [`CarFrame`] that depends on the velocities: `c_f`, the rates `w` and `phi_ddot`.
#[inline(always)]
fn car_rates<T: Real>(
    g: &CarGeometry<T>,
    v: &Vector4<T>,
    p: &CarParams,
) -> (Vector2<T>, [T; 3], T) {
    let (r, l) = (c::<T>(p.base.r), c::<T>(p.l));
    let turn = g.a[0][0];
    let (omega, gamma_dot) = (v[0], v[1]);
    let phi_dot = turn * omega;
    let phi_ddot = r * omega * g.cos_gamma * gamma_dot / l;
    let (w1, w2) = (phi_dot + v[2], phi_dot + v[2] + v[3]);
    let beta_dot = phi_dot + gamma_dot;
    (g.n_b * (r * omega * beta_dot), [phi_dot, w1, w2], phi_ddot)
}

/// The unit vector `(cos a, sin a)` and its normal `(-sin a, cos a)`.
fn unit_and_normal<T: Real>(a: T) -> (Vector2<T>, Vector2<T>) {
    let (s, c) = sin_cos(a);
    (Vector2::new(c, s), Vector2::new(-s, c))
}

/// `v_dot = M*^-1 (tau - V*)` (Cholesky: `M*` is symmetric positive definite for `J_s > 0`),
/// for any scalar.
pub fn forward_dynamics<T: Real>(
    q: &SVector<T, 6>,
    v: &Vector4<T>,
    tau: &Vector4<T>,
    p: &CarParams,
) -> Result<Vector4<T>, CarDynamicsError> {
    Ok(factored(q, p)?.accelerations(v, tau, p))
}

/// Kinetic energy `1/2 v^T M* v` (J), for any scalar.
pub fn kinetic_energy<T: Real>(q: &SVector<T, 6>, v: &Vector4<T>, p: &CarParams) -> T {
    let m_star = CarInertia::at(q, p).m_star;
    v.dot(&(m_star * v)) * c::<T>(0.5)
}
