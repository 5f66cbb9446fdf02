//! Reduced nonholonomic dynamics of the differential-drive mobile manipulator (section 4).
//!
//! The derivation of `M(q)` and `V(q, q_dot)` is in the repository's
//! `docs/explanation/dynamics.md`. In short: each body's centre of mass `P_i(q)` has the velocity
//! `J_i(q) q_dot` with `J_i = dP_i/dq` (2x5), and its absolute angle has the rate `w_i . q_dot`;
//! then `M = sum m_i J_i^T J_i + J_i w_i w_i^T` and, because `J_i` is a true Jacobian,
//! `V = sum m_i J_i^T (J_i_dot q_dot)` with `J_i_dot q_dot` the centripetal acceleration of P_i.

use crate::arm::LinkAngles;
use crate::math::{c, cos, sin, sin_cos, Real};
use crate::spd::Cholesky;
use crate::{Params, Q, V4};
use nalgebra::{
    Matrix2x4, Matrix2x5, Matrix4, Matrix5, Matrix5x4, RowVector4, RowVector5, SVector, Vector2,
    Vector4, Vector5,
};

/// 1x5 constraint matrix `A(q) = [sin phi, -cos phi, l_G, 0, 0]` of Eq. (14).
pub fn a_matrix<T: Real>(q: &SVector<T, 5>, p: &Params) -> RowVector5<T> {
    a_matrix_at(sin_cos(q[2]), p)
}

/// [`a_matrix`] from `(sin phi, cos phi)`.
pub(crate) fn a_matrix_at<T: Real>((s, co): (T, T), p: &Params) -> RowVector5<T> {
    RowVector5::new(s, -co, c(p.l_g), T::zero(), T::zero())
}

/// Constraint residual `A(q) q_dot` (m/s): the lateral slip velocity of the wheel axle.
pub fn constraint_residual<T: Real>(q: &SVector<T, 5>, q_dot: &SVector<T, 5>, p: &Params) -> T {
    constraint_residual_at(sin_cos(q[2]), q_dot, p)
}

/// [`constraint_residual`] from `(sin phi, cos phi)`.
pub(crate) fn constraint_residual_at<T: Real>(
    heading: (T, T),
    q_dot: &SVector<T, 5>,
    p: &Params,
) -> T {
    (a_matrix_at(heading, p) * q_dot)[0]
}

/// Null-space basis `S(q)` of Eq. (19): `q_dot = S(q) v_dot`.
pub fn s_matrix<T: Real>(q: &SVector<T, 5>, p: &Params) -> Matrix5x4<T> {
    s_matrix_at(sin_cos(q[2]), p)
}

/// [`s_matrix`] from `(sin phi, cos phi)`.
pub(crate) fn s_matrix_at<T: Real>((s, co): (T, T), p: &Params) -> Matrix5x4<T> {
    let (h, g, k) = (
        c::<T>(p.r / 2.0),
        c::<T>(p.l_g * p.r / p.b),
        c::<T>(p.r / p.b),
    );
    let mut m = Matrix5x4::zeros();
    m[(0, 0)] = h * co + g * s;
    m[(0, 1)] = h * co - g * s;
    m[(1, 0)] = h * s - g * co;
    m[(1, 1)] = h * s + g * co;
    m[(2, 0)] = -k;
    m[(2, 1)] = k;
    m[(3, 2)] = T::one();
    m[(4, 3)] = T::one();
    m
}

/// `S_dot = dS/dphi * phi_dot`.
pub fn s_dot(q: &Q, phi_dot: f64, p: &Params) -> Matrix5x4<f64> {
    let (s, c) = sin_cos(q[2]);
    let (h, g) = (p.r / 2.0, p.l_g * p.r / p.b);
    let mut m = Matrix5x4::zeros();
    m[(0, 0)] = (-h * s + g * c) * phi_dot;
    m[(0, 1)] = (-h * s - g * c) * phi_dot;
    m[(1, 0)] = (h * c + g * s) * phi_dot;
    m[(1, 1)] = (h * c - g * s) * phi_dot;
    m
}

/// Input matrix `E(q)` of Eq. (17) (spec §1): wheel torques act as traction forces `tau/r` at
/// the contacts; `S^T E = I`.
pub fn e_matrix(q: &Q, p: &Params) -> Matrix5x4<f64> {
    let (s, c) = sin_cos(q[2]);
    let mut m = Matrix5x4::zeros();
    m[(0, 0)] = c / p.r;
    m[(0, 1)] = c / p.r;
    m[(1, 0)] = s / p.r;
    m[(1, 1)] = s / p.r;
    m[(2, 0)] = -p.b / (2.0 * p.r);
    m[(2, 1)] = p.b / (2.0 * p.r);
    m[(3, 2)] = 1.0;
    m[(4, 3)] = 1.0;
    m
}

/// Jacobians of the three centres of mass and rate rows of the three absolute angles.
struct Bodies {
    /// `dP_i/dq` for the platform (G), upper arm and forearm centres of mass.
    jv: [Matrix2x5<f64>; 3],
    /// Absolute angle rates `w_i . q_dot`: platform `phi`, upper arm `phi + theta_1`, forearm.
    jw: [RowVector5<f64>; 3],
}

fn unit(a: f64) -> Vector2<f64> {
    Vector2::new(cos(a), sin(a))
}

fn normal(a: f64) -> Vector2<f64> {
    Vector2::new(-sin(a), cos(a))
}

fn bodies(q: &Q, p: &Params) -> Bodies {
    let (phi, a1) = (q[2], q[2] + q[3]);
    let a2 = a1 + q[4];
    let (n0, n1, n2) = (normal(phi), normal(a1), normal(a2));
    // Column helpers: every centre of mass moves with F (columns x_F, y_F).
    let base = |c_phi: Vector2<f64>, c_t1: Vector2<f64>, c_t2: Vector2<f64>| {
        Matrix2x5::from_columns(&[Vector2::x(), Vector2::y(), c_phi, c_t1, c_t2])
    };
    let z = Vector2::zeros();
    // G = F - l_G u(phi)
    let jg = base(-p.l_g * n0, z, z);
    // A = F + l_c1 u(phi + theta_1)
    let ja = base(p.l_c1 * n1, p.l_c1 * n1, z);
    // B = F + l_1 u(phi + theta_1) + l_c2 u(phi + theta_1 + theta_2)
    let b12 = p.l_1 * n1 + p.l_c2 * n2;
    let jb = base(b12, b12, p.l_c2 * n2);
    Bodies {
        jv: [jg, ja, jb],
        jw: [
            RowVector5::new(0.0, 0.0, 1.0, 0.0, 0.0),
            RowVector5::new(0.0, 0.0, 1.0, 1.0, 0.0),
            RowVector5::new(0.0, 0.0, 1.0, 1.0, 1.0),
        ],
    }
}

fn masses(p: &Params) -> ([f64; 3], [f64; 3]) {
    ([p.m_0, p.m_1, p.m_2], [p.J_0, p.J_1, p.J_2])
}

/// Unconstrained 5x5 inertia matrix `M(q)` of the Lagrangian Eq. (15).
pub fn mass_matrix(q: &Q, p: &Params) -> Matrix5<f64> {
    let b = bodies(q, p);
    let (m, j) = masses(p);
    let mut mm = Matrix5::zeros();
    for i in 0..3 {
        mm += m[i] * b.jv[i].transpose() * b.jv[i] + j[i] * b.jw[i].transpose() * b.jw[i];
    }
    mm
}

/// Velocity-dependent forces `V(q, q_dot) = M_dot q_dot - dT/dq` of Eq. (17).
pub fn v_vector(q: &Q, q_dot: &Q, p: &Params) -> Q {
    let b = bodies(q, p);
    let (m, _) = masses(p);
    let (phi, a1) = (q[2], q[2] + q[3]);
    let a2 = a1 + q[4];
    let (w0, w1) = (q_dot[2], q_dot[2] + q_dot[3]);
    let w2 = w1 + q_dot[4];
    // Centripetal accelerations J_i_dot q_dot of G, A, B.
    let acc = [
        p.l_g * w0 * w0 * unit(phi),
        -p.l_c1 * w1 * w1 * unit(a1),
        -p.l_1 * w1 * w1 * unit(a1) - p.l_c2 * w2 * w2 * unit(a2),
    ];
    let mut v = Vector5::zeros();
    for i in 0..3 {
        v += m[i] * b.jv[i].transpose() * acc[i];
    }
    v
}

/// Reduced inertia `M* = S^T M S` (Eq. 21), symmetric positive definite.
pub fn m_star(q: &Q, p: &Params) -> Matrix4<f64> {
    m_star_v_star(q, &V4::zeros(), p).0
}

/// Reduced velocity forces `V* = S^T (M S_dot v_dot + V)` (Eq. 21, with the `S` Eq. 20 lacks).
pub fn v_star(q: &Q, v_dot: &V4, p: &Params) -> V4 {
    m_star_v_star(q, v_dot, p).1
}

/// The platform-frame kinematics of the bodies at `(q, v_dot)` that the reduced dynamics are
/// built from: the rate rows `a_i` of the absolute angles (`phi_dot = a0 v_dot`, ...), the
/// velocity maps `X_g`, `X_f` of G and F (`2x4`, in the platform frame) and their accelerations
/// `c_g`, `c_f` at `v_ddot = 0`, and each link's unit vector `u_i`, normal `n_i` and absolute
/// rate `w_i`. [`m_star_v_star`] sums the bodies' terms with their masses;
/// [`crate::identification`] keeps them apart, one per inertial parameter.
pub(crate) struct Frame<T: Real> {
    pub a: [RowVector4<T>; 3],
    pub x_g: Matrix2x4<T>,
    pub x_f: Matrix2x4<T>,
    pub c_g: Vector2<T>,
    pub c_f: Vector2<T>,
    pub u: [Vector2<T>; 2],
    pub n: [Vector2<T>; 2],
    pub w: [T; 2],
}

/// [`Frame`] of the differential drive (`M*` depends on `theta_1`, `theta_2` only).
pub(crate) fn frame<T: Real>(q: &SVector<T, 5>, v_dot: &Vector4<T>, p: &Params) -> Frame<T> {
    frame_at(&LinkAngles::new(q[3], q[4]), v_dot, p)
}

/// [`frame`] from the links' angles.
fn frame_at<T: Real>(angles: &LinkAngles<T>, v_dot: &Vector4<T>, p: &Params) -> Frame<T> {
    let Geometry { a, x_g, x_f, u, n } = geometry_at(angles, p);
    let (c_g, c_f, w) = rates(&a, v_dot, p);
    Frame {
        a,
        x_g,
        x_f,
        c_g,
        c_f,
        u,
        n,
        w,
    }
}

/// The part of [`Frame`] that depends on the configuration only.
#[derive(Debug, Clone, Copy)]
struct Geometry<T: Real> {
    a: [RowVector4<T>; 3],
    x_g: Matrix2x4<T>,
    x_f: Matrix2x4<T>,
    u: [Vector2<T>; 2],
    n: [Vector2<T>; 2],
}

#[inline(always)]
fn geometry_at<T: Real>(angles: &LinkAngles<T>, p: &Params) -> Geometry<T> {
    let k = p.r / p.b;
    let (h, g) = (c::<T>(p.r / 2.0), c::<T>(p.l_g * k));
    let LinkAngles { s1, c1, s12, c12 } = *angles;
    // Rate rows: phi_dot = a0 v, (phi + theta_1)_dot = a1 v, (phi + theta_1 + theta_2)_dot = a2 v.
    let a0 = RowVector4::new(-k, k, 0.0, 0.0).map(c::<T>);
    let a1 = RowVector4::new(-k, k, 1.0, 0.0).map(c::<T>);
    let a2 = RowVector4::new(-k, k, 1.0, 1.0).map(c::<T>);
    // G moves along the heading only; F adds the lateral l_G phi_dot.
    let z = T::zero();
    Geometry {
        a: [a0, a1, a2],
        x_g: Matrix2x4::new(h, h, z, z, z, z, z, z),
        x_f: Matrix2x4::new(h, h, z, z, -g, g, z, z),
        u: [Vector2::new(c1, s1), Vector2::new(c12, s12)],
        n: [Vector2::new(-s1, c1), Vector2::new(-s12, c12)],
    }
}

/// The part of [`Frame`] that depends on the velocities: `c_g`, `c_f` and the links' rates.
#[inline(always)]
fn rates<T: Real>(
    [a0, a1, a2]: &[RowVector4<T>; 3],
    v_dot: &Vector4<T>,
    p: &Params,
) -> (Vector2<T>, Vector2<T>, [T; 2]) {
    let h = c::<T>(p.r / 2.0);
    let l_g = c::<T>(p.l_g);
    let (w0, w1, w2) = ((a0 * v_dot)[0], (a1 * v_dot)[0], (a2 * v_dot)[0]);
    let v_g = h * (v_dot[0] + v_dot[1]);
    (
        Vector2::new(T::zero(), v_g * w0),
        Vector2::new(-l_g * w0 * w0, v_g * w0),
        [w1, w2],
    )
}

/// `M*` and `V*` together, from the reduced Jacobians of the bodies (`docs/explanation/dynamics.md`, section
/// "Reduced form"): the same values as `S^T M S` and `S^T (M S_dot v_dot + V)`, which the tests
/// check, at a third of the cost, since the 5x5 `M` is never formed.
///
/// In the platform frame the velocity of each centre of mass is `X_i v_dot` (2x4) and its
/// acceleration at `v_ddot = 0` is `c_i`; then `M* = sum m_i X_i^T X_i + J_i a_i^T a_i` and
/// `V* = sum m_i X_i^T c_i`, with `a_i` the rate rows of the absolute angles.
pub fn m_star_v_star<T: Real>(
    q: &SVector<T, 5>,
    v_dot: &Vector4<T>,
    p: &Params,
) -> (Matrix4<T>, Vector4<T>) {
    m_star_v_star_at(&LinkAngles::new(q[3], q[4]), v_dot, p)
}

/// [`m_star_v_star`] from the links' angles of the configuration.
#[inline(always)]
pub(crate) fn m_star_v_star_at<T: Real>(
    angles: &LinkAngles<T>,
    v_dot: &Vector4<T>,
    p: &Params,
) -> (Matrix4<T>, Vector4<T>) {
    let inertia = Inertia::at(angles, p);
    (inertia.m_star, inertia.v_star(v_dot, p))
}

/// `M*` of a configuration with what `V*` needs of it: the configuration's half of
/// [`m_star_v_star`], computed before the velocities are known.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Inertia<T: Real> {
    pub m_star: Matrix4<T>,
    geometry: Geometry<T>,
    /// `X_g`, `X_a`, `X_b`: the velocity maps of the platform's and the links' centres of mass.
    x: [Matrix2x4<T>; 3],
}

impl<T: Real> Inertia<T> {
    #[inline(always)]
    pub(crate) fn at(angles: &LinkAngles<T>, p: &Params) -> Self {
        let geometry = geometry_at(angles, p);
        let Geometry {
            a: [a0, a1, a2],
            x_g: xg,
            x_f: xf,
            n: [n1, n2],
            ..
        } = geometry;
        let (l_1, l_c1, l_c2) = (c::<T>(p.l_1), c::<T>(p.l_c1), c::<T>(p.l_c2));
        let xa = xf + n1 * a1 * l_c1;
        let xb = xf + n1 * a1 * l_1 + n2 * a2 * l_c2;
        let (m_0, m_1, m_2) = (c::<T>(p.m_0), c::<T>(p.m_1), c::<T>(p.m_2));
        let m_star = xg.transpose() * xg * m_0
            + xa.transpose() * xa * m_1
            + xb.transpose() * xb * m_2
            + a0.transpose() * a0 * c::<T>(p.J_0)
            + a1.transpose() * a1 * c::<T>(p.J_1)
            + a2.transpose() * a2 * c::<T>(p.J_2);
        Inertia {
            m_star,
            geometry,
            x: [xg, xa, xb],
        }
    }
}

/// A configuration's half of `M*` and `V*`, for either platform: `M*` and what `V*` needs of the
/// configuration, known before the velocities.
pub(crate) trait InertiaAt<T: Real> {
    type Params;
    fn m_star(&self) -> &Matrix4<T>;
    /// `V*` at the velocities `v`.
    fn v_star(&self, v: &Vector4<T>, p: &Self::Params) -> Vector4<T>;
}

impl<T: Real> InertiaAt<T> for Inertia<T> {
    type Params = Params;

    #[inline(always)]
    fn m_star(&self) -> &Matrix4<T> {
        &self.m_star
    }

    #[inline(always)]
    fn v_star(&self, v_dot: &Vector4<T>, p: &Params) -> Vector4<T> {
        let [xg, xa, xb] = &self.x;
        let [u1, u2] = self.geometry.u;
        let (cg, cf, [w1, w2]) = rates(&self.geometry.a, v_dot, p);
        let (l_1, l_c1, l_c2) = (c::<T>(p.l_1), c::<T>(p.l_c1), c::<T>(p.l_c2));
        let ca = cf - u1 * (l_c1 * w1 * w1);
        let cb = cf - u1 * (l_1 * w1 * w1) - u2 * (l_c2 * w2 * w2);
        let (m_0, m_1, m_2) = (c::<T>(p.m_0), c::<T>(p.m_1), c::<T>(p.m_2));
        xg.transpose() * cg * m_0 + xa.transpose() * ca * m_1 + xb.transpose() * cb * m_2
    }
}

/// A configuration's inertia with `M*` factored: the accelerations once the velocities are
/// known.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Factored<I, T: Real> {
    inertia: I,
    factor: Cholesky<T, 4>,
}

impl<T: Real, I: InertiaAt<T>> Factored<I, T> {
    /// `None` when `M*` is not positive definite.
    #[inline(always)]
    pub(crate) fn new(inertia: I) -> Option<Self> {
        let factor = Cholesky::new(inertia.m_star())?;
        Some(Factored { inertia, factor })
    }

    /// The accelerations `M*^-1 (tau - V*)` at the velocities `v` (Eq. 21 with `E* = I`).
    #[inline(always)]
    pub(crate) fn accelerations(
        &self,
        v: &Vector4<T>,
        tau: &Vector4<T>,
        p: &I::Params,
    ) -> Vector4<T> {
        self.factor.solve(&(tau - self.inertia.v_star(v, p)))
    }
}

/// The differential drive's [`Factored`] inertia at the links' angles.
#[inline(always)]
fn factored<T: Real>(
    angles: &LinkAngles<T>,
    p: &Params,
) -> Result<Factored<Inertia<T>, T>, DynamicsError> {
    Factored::new(Inertia::at(angles, p)).ok_or(DynamicsError::NotPositiveDefinite)
}

/// What the right-hand side needs of one configuration `q`, before its velocities: `S(q)`,
/// `M*(q)` and its Cholesky factor. The plant's integrator takes the next stage's while this
/// stage's solve waits for its velocities (see [`crate::integrator`]).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Configuration<T: Real> {
    s: Matrix5x4<T>,
    pub dynamics: Factored<Inertia<T>, T>,
}

impl<T: Real> Configuration<T> {
    #[inline(always)]
    pub(crate) fn at(q: &SVector<T, 5>, p: &Params) -> Result<Self, DynamicsError> {
        Ok(Configuration {
            s: s_matrix(q, p),
            dynamics: factored(&LinkAngles::new(q[3], q[4]), p)?,
        })
    }

    /// `q_dot = S(q) v_dot` (Eq. 19).
    #[inline(always)]
    pub(crate) fn q_dot(&self, v_dot: &Vector4<T>) -> SVector<T, 5> {
        self.s * v_dot
    }
}

/// Why the reduced dynamics have no answer.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum DynamicsError {
    #[error("M* is not positive definite (parameters out of range?)")]
    NotPositiveDefinite,
    #[error("the state or the torque is not finite")]
    NonFinite,
    /// A step that would need more than [`crate::integrator::MAX_SUBSTEPS`] substeps: refused
    /// before any work, so that one call's time stays bounded.
    #[error(
        "a step of {h} s with substeps of at most {max_step} s needs {needed:.3e} substeps, \
         more than the limit of {limit} (make the step shorter or max_step longer)"
    )]
    TooManySubsteps {
        h: f64,
        max_step: f64,
        needed: f64,
        limit: usize,
    },
    /// A substep bound outside `[min, inf)` (the integrator's smallest bound) or not finite.
    #[error("max_step = {} s is not a finite step >= {} s", ryu::Buffer::new().format(*.max_step), ryu::Buffer::new().format(*.min))]
    BadMaxStep { max_step: f64, min: f64 },
}

/// Forward dynamics `v_ddot = M*^-1 (tau - V*)` (Eq. 21 with `E* = I`), by Cholesky.
pub fn forward_dynamics<T: Real>(
    q: &SVector<T, 5>,
    v_dot: &Vector4<T>,
    tau: &Vector4<T>,
    p: &Params,
) -> Result<Vector4<T>, DynamicsError> {
    Ok(factored(&LinkAngles::new(q[3], q[4]), p)?.accelerations(v_dot, tau, p))
}

/// Kinetic energy `1/2 v_dot^T M* v_dot` (J).
pub fn kinetic_energy<T: Real>(q: &SVector<T, 5>, v_dot: &Vector4<T>, p: &Params) -> T {
    kinetic_energy_at(&LinkAngles::new(q[3], q[4]), v_dot, p)
}

/// [`kinetic_energy`] from the links' angles of the configuration.
pub(crate) fn kinetic_energy_at<T: Real>(
    links: &LinkAngles<T>,
    v_dot: &Vector4<T>,
    p: &Params,
) -> T {
    let m_star = Inertia::at(links, p).m_star;
    v_dot.dot(&(m_star * v_dot)) * c::<T>(0.5)
}

/// Lagrange multiplier `lambda` of Eq. (17): the lateral force (N) the wheels exert so as not
/// to slip, given the reduced acceleration `v_ddot` that goes with `tau`.
///
/// From `M q_ddot + V = E tau - A^T lambda` with `q_ddot = S v_ddot + S_dot v_dot`, premultiplied
/// by `A`: `lambda = A (E tau - M q_ddot - V) / (A A^T)`.
pub fn constraint_force(q: &Q, v_dot: &V4, v_ddot: &V4, tau: &V4, p: &Params) -> f64 {
    let s = s_matrix(q, p);
    let q_dot = s * v_dot;
    let q_ddot = s * v_ddot + s_dot(q, q_dot[2], p) * v_dot;
    let a = a_matrix(q, p);
    let rhs = e_matrix(q, p) * tau - mass_matrix(q, p) * q_ddot - v_vector(q, &q_dot, p);
    (a * rhs)[0] / (a * a.transpose())[0]
}
