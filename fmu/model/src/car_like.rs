//! Differential kinematics of the car-like mobile manipulator (section 2b).
//!
//! The arm base F is the steered, driven front wheel, `l` ahead of the rear axle. Rates
//! `Omega = [theta_1_dot, theta_2_dot, omega cos(gamma), omega sin(gamma)]` (Eq. 11), with
//! `omega` the front-wheel rate and `gamma` the steering angle.

use crate::math::{atan, cos, hypot, sin, sin_cos};
use crate::{arm, diff_drive, M4, Q, V4};
use nalgebra::Matrix3x2;

/// The geometry the car-like kinematics need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CarGeometry {
    /// Front (driven, steered) wheel radius (m).
    pub r: f64,
    /// Upper-arm length (m).
    pub l_1: f64,
    /// Forearm length (m).
    pub l_2: f64,
    /// From F back to the rear axle (m).
    pub l: f64,
}

impl CarGeometry {
    /// `r`, `l_1`, `l_2` of a parameter set, with the distance `l` from F to the rear axle.
    pub fn new(p: &crate::Params, l: f64) -> Self {
        CarGeometry {
            r: p.r,
            l_1: p.l_1,
            l_2: p.l_2,
            l,
        }
    }
}

/// Eq. (8): `[x_F_dot, y_F_dot, phi_dot] = W(phi, gamma) [v_F, gamma_dot]`.
pub fn platform_jacobian(phi: f64, gamma: f64, l: f64) -> Matrix3x2<f64> {
    Matrix3x2::new(
        cos(phi + gamma),
        0.0,
        sin(phi + gamma),
        0.0,
        sin(gamma) / l,
        0.0,
    )
}

/// `J_b` of Eq. (11a).
pub fn j_b(theta_1: f64, theta_2: f64, g: &CarGeometry) -> M4 {
    let j = arm::jacobian(theta_1, theta_2, g.l_1, g.l_2);
    let k = g.r / g.l;
    M4::new(
        j[(0, 0)],
        j[(0, 1)],
        g.r,
        k * j[(0, 0)],
        j[(1, 0)],
        j[(1, 1)],
        0.0,
        g.r + k * j[(1, 0)],
        0.0,
        0.0,
        g.r,
        0.0,
        0.0,
        0.0,
        0.0,
        g.r,
    )
}

/// `J2 = R J_b` (Eq. 11b): `x_dot = J2(q) Omega`.
pub fn j2(q: &Q, g: &CarGeometry) -> M4 {
    diff_drive::r_matrix(q[2]) * j_b(q[3], q[4], g)
}

/// Eq. (13): `det J_b = l_1 l_2 r^2 sin(theta_2)` (m^4).
pub fn det_j_b(theta_2: f64, g: &CarGeometry) -> f64 {
    g.l_1 * g.l_2 * g.r * g.r * sin(theta_2)
}

/// Platform rotation rate from `Omega` (third row of Eq. 8: `phi_dot = r omega sin(gamma) / l`).
pub fn phi_dot(omega_rates: &V4, g: &CarGeometry) -> f64 {
    g.r * omega_rates[3] / g.l
}

/// `[omega cos(gamma), omega sin(gamma)]` from the wheel rate and steering angle.
pub fn omega_components(omega: f64, gamma: f64) -> (f64, f64) {
    let (s, c) = sin_cos(gamma);
    (omega * c, omega * s)
}

/// Wheel rate and steering angle from `[omega cos(gamma), omega sin(gamma)]`, with `gamma` in
/// `(-90°, 90°]` and `omega` signed (negative while the platform reverses). `None` when both
/// components vanish (the steering angle is then undefined).
pub fn wheel_from_components(oc: f64, os: f64) -> Option<(f64, f64)> {
    let n = hypot(oc, os);
    if n == 0.0 || !n.is_finite() {
        return None;
    }
    if oc == 0.0 {
        return Some((os, std::f64::consts::FRAC_PI_2));
    }
    let gamma = atan(os / oc);
    Some((oc.signum() * n, gamma))
}
