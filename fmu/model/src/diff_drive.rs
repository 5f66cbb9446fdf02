//! Differential kinematics of the differential-drive mobile manipulator (section 2a).
//!
//! Actuator rates `v_dot = [theta_l_dot, theta_r_dot, theta_1_dot, theta_2_dot]`, operational
//! coordinates `x = [x_E, y_E, x_F, y_F]`. The left wheel is at `+b/2` along the axle, so
//! `phi_dot = r (theta_r_dot - theta_l_dot) / b` (third row of Eq. 2).

use crate::arm::{self, LinkAngles};
use crate::math::{c, cos, sin, sin_cos, Real};
use crate::{Params, Q};
use nalgebra::{Matrix2, Matrix3x2, Matrix4, SVector, Vector2, Vector4};

/// Planar rotation by `phi`.
pub fn rot<T: Real>(phi: T) -> Matrix2<T> {
    rot_at(sin_cos(phi))
}

/// [`rot`] from `(sin phi, cos phi)`.
pub(crate) fn rot_at<T: Real>((s, c): (T, T)) -> Matrix2<T> {
    Matrix2::new(c, -s, s, c)
}

/// Eq. (2): `[x_F_dot, y_F_dot, phi_dot] = W(phi) [theta_l_dot, theta_r_dot]`.
pub fn platform_jacobian(phi: f64, p: &Params) -> Matrix3x2<f64> {
    let (s, c) = sin_cos(phi);
    let (h, g) = (p.r / 2.0, p.l_g * p.r / p.b);
    Matrix3x2::new(
        h * c + g * s,
        h * c - g * s,
        h * s - g * c,
        h * s + g * c,
        -p.r / p.b,
        p.r / p.b,
    )
}

/// Platform rotation rate from the wheel rates (third row of Eq. 2).
pub fn phi_dot<T: Real>(v_dot: &Vector4<T>, p: &Params) -> T {
    c::<T>(p.r / p.b) * (v_dot[1] - v_dot[0])
}

/// `J_a` of Eq. (6b): body-frame operational velocities from the actuator rates.
pub fn j_a<T: Real>(theta_1: T, theta_2: T, p: &Params) -> Matrix4<T> {
    j_a_at(&LinkAngles::new(theta_1, theta_2), p)
}

/// [`j_a`] from the links' angles.
pub(crate) fn j_a_at<T: Real>(a: &LinkAngles<T>, p: &Params) -> Matrix4<T> {
    let j = arm::jacobian_at(a, p.l_1, p.l_2);
    let k = c::<T>(p.r / p.b);
    let h = c::<T>(p.r / 2.0);
    let l_g = c::<T>(p.l_g);
    let z = T::zero();
    Matrix4::new(
        h - j[(0, 0)] * k,
        h + j[(0, 0)] * k,
        j[(0, 0)],
        j[(0, 1)],
        -(l_g + j[(1, 0)]) * k,
        (l_g + j[(1, 0)]) * k,
        j[(1, 0)],
        j[(1, 1)],
        h,
        h,
        z,
        z,
        -l_g * k,
        l_g * k,
        z,
        z,
    )
}

/// Time derivative of [`j_a`] at joint rates `theta_1_dot`, `theta_2_dot`.
pub fn j_a_dot<T: Real>(
    theta_1: T,
    theta_2: T,
    theta_1_dot: T,
    theta_2_dot: T,
    p: &Params,
) -> Matrix4<T> {
    let a = LinkAngles::new(theta_1, theta_2);
    j_a_dot_at(&a, theta_1_dot, theta_2_dot, p)
}

/// [`j_a_dot`] from the links' angles.
pub(crate) fn j_a_dot_at<T: Real>(
    a: &LinkAngles<T>,
    theta_1_dot: T,
    theta_2_dot: T,
    p: &Params,
) -> Matrix4<T> {
    let jd = arm::jacobian_dot_at(a, theta_1_dot, theta_2_dot, p.l_1, p.l_2);
    let k = c::<T>(p.r / p.b);
    let mut m = Matrix4::zeros();
    m[(0, 0)] = -jd[(0, 0)] * k;
    m[(0, 1)] = jd[(0, 0)] * k;
    m[(0, 2)] = jd[(0, 0)];
    m[(0, 3)] = jd[(0, 1)];
    m[(1, 0)] = -jd[(1, 0)] * k;
    m[(1, 1)] = jd[(1, 0)] * k;
    m[(1, 2)] = jd[(1, 0)];
    m[(1, 3)] = jd[(1, 1)];
    m
}

/// `R` of Eq. (6a): `diag(rot(phi), rot(phi))`.
pub fn r_matrix<T: Real>(phi: T) -> Matrix4<T> {
    r_matrix_at(&rot(phi))
}

/// [`r_matrix`] from [`rot`].
pub(crate) fn r_matrix_at<T: Real>(r: &Matrix2<T>) -> Matrix4<T> {
    let mut m = Matrix4::zeros();
    m.fixed_view_mut::<2, 2>(0, 0).copy_from(r);
    m.fixed_view_mut::<2, 2>(2, 2).copy_from(r);
    m
}

/// `J1 = R J_a` (Eq. 6b): `x_dot = J1(q) v_dot`.
pub fn j1<T: Real>(q: &SVector<T, 5>, p: &Params) -> Matrix4<T> {
    r_matrix(q[2]) * j_a(q[3], q[4], p)
}

/// `J1_dot = R_dot J_a + R J_a_dot`, so that `x_ddot = J1 v_ddot + J1_dot v_dot`.
pub fn j1_dot<T: Real>(q: &SVector<T, 5>, v_dot: &Vector4<T>, p: &Params) -> Matrix4<T> {
    let a = LinkAngles::new(q[3], q[4]);
    j1_dot_at(&r_matrix(q[2]), &j_a_at(&a, p), &a, v_dot, p)
}

/// [`j1_dot`] from `R`, `J_a` and the links' angles of the configuration.
pub(crate) fn j1_dot_at<T: Real>(
    r: &Matrix4<T>,
    j_a: &Matrix4<T>,
    a: &LinkAngles<T>,
    v_dot: &Vector4<T>,
    p: &Params,
) -> Matrix4<T> {
    let w = phi_dot(v_dot, p);
    // d/dt rot(phi) = phi_dot rot(phi) [[0, -1], [1, 0]], block by block.
    let quarter = Matrix4::new(
        0.0, -1.0, 0.0, 0.0, //
        1.0, 0.0, 0.0, 0.0, //
        0.0, 0.0, 0.0, -1.0, //
        0.0, 0.0, 1.0, 0.0,
    )
    .map(c::<T>);
    let r_dot = r * quarter * w;
    r_dot * j_a + r * j_a_dot_at(a, v_dot[2], v_dot[3], p)
}

/// Eq. (12): `det J_a = l_G l_1 l_2 r^2 sin(theta_2) / b` (m^4).
pub fn det_j_a<T: Real>(theta_2: T, p: &Params) -> T {
    c::<T>(p.l_g * p.l_1 * p.l_2 * p.r * p.r / p.b) * sin(theta_2)
}

/// Operational coordinates `x = [x_E, y_E, x_F, y_F]` of configuration `q`.
pub fn forward_kinematics<T: Real>(q: &SVector<T, 5>, p: &Params) -> Vector4<T> {
    forward_kinematics_at(q, &rot(q[2]), &LinkAngles::new(q[3], q[4]), p)
}

/// [`forward_kinematics`] from [`rot`] and the links' angles of `q`.
pub(crate) fn forward_kinematics_at<T: Real>(
    q: &SVector<T, 5>,
    rot: &Matrix2<T>,
    links: &LinkAngles<T>,
    p: &Params,
) -> Vector4<T> {
    let e = Vector2::new(q[0], q[1]) + rot * arm::tip_at(links, p.l_1, p.l_2);
    Vector4::new(e.x, e.y, q[0], q[1])
}

/// Planar positions of the body points of configuration `q` (all in the world frame).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyPoints {
    /// Axle midpoint G, the platform's centre of mass.
    pub g: Vector2<f64>,
    /// Arm base F.
    pub f: Vector2<f64>,
    /// Upper-arm centre of mass.
    pub com_1: Vector2<f64>,
    /// Elbow.
    pub elbow: Vector2<f64>,
    /// Forearm centre of mass.
    pub com_2: Vector2<f64>,
    /// End effector E.
    pub e: Vector2<f64>,
    /// Left and right wheel contact points.
    pub wheels: [Vector2<f64>; 2],
}

/// Positions of G, F, both centres of mass, elbow, E and the wheels (spec §1 geometry).
pub fn body_points(q: &Q, p: &Params) -> BodyPoints {
    let f = Vector2::new(q[0], q[1]);
    let (s, c) = sin_cos(q[2]);
    let heading = Vector2::new(c, s);
    let left = Vector2::new(-s, c);
    let a1 = q[2] + q[3];
    let a2 = a1 + q[4];
    let u1 = Vector2::new(cos(a1), sin(a1));
    let u2 = Vector2::new(cos(a2), sin(a2));
    let g = f - p.l_g * heading;
    let elbow = f + p.l_1 * u1;
    BodyPoints {
        g,
        f,
        com_1: f + p.l_c1 * u1,
        elbow,
        com_2: elbow + p.l_c2 * u2,
        e: elbow + p.l_2 * u2,
        wheels: [g + p.b / 2.0 * left, g - p.b / 2.0 * left],
    }
}
