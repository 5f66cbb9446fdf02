//! The planar two-link arm on its base F, in the platform frame (Eq. 5).

use crate::math::{acos, atan2, c, sin_cos, Real};
use nalgebra::{Matrix2, Vector2};

/// Position of E relative to F in the platform frame: `[l_1 c_1 + l_2 c_12, l_1 s_1 + l_2 s_12]`.
pub fn tip<T: Real>(theta_1: T, theta_2: T, l_1: f64, l_2: f64) -> Vector2<T> {
    tip_at(&LinkAngles::new(theta_1, theta_2), l_1, l_2)
}

/// [`tip`] from the links' angles.
pub(crate) fn tip_at<T: Real>(a: &LinkAngles<T>, l_1: f64, l_2: f64) -> Vector2<T> {
    let LinkAngles { s1, c1, s12, c12 } = *a;
    let (l_1, l_2) = (c::<T>(l_1), c::<T>(l_2));
    Vector2::new(l_1 * c1 + l_2 * c12, l_1 * s1 + l_2 * s12)
}

/// The sines and cosines of the links' angles in the platform frame, `theta_1` and `theta_1 +
/// theta_2`: computed once where several functions of one configuration need them (the
/// controller's law needed each three times, the plant's outputs each three times).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LinkAngles<T> {
    pub s1: T,
    pub c1: T,
    pub s12: T,
    pub c12: T,
}

impl<T: Real> LinkAngles<T> {
    pub(crate) fn new(theta_1: T, theta_2: T) -> Self {
        let (s1, c1) = sin_cos(theta_1);
        let (s12, c12) = sin_cos(theta_1 + theta_2);
        LinkAngles { s1, c1, s12, c12 }
    }
}

/// Fixed-base arm Jacobian `[[J11, J12], [J21, J22]]` of Eq. (5); `det = l_1 l_2 sin(theta_2)`.
pub fn jacobian<T: Real>(theta_1: T, theta_2: T, l_1: f64, l_2: f64) -> Matrix2<T> {
    jacobian_at(&LinkAngles::new(theta_1, theta_2), l_1, l_2)
}

/// [`jacobian`] from the links' angles.
pub(crate) fn jacobian_at<T: Real>(a: &LinkAngles<T>, l_1: f64, l_2: f64) -> Matrix2<T> {
    let LinkAngles { s1, c1, s12, c12 } = *a;
    let (l_1, l_2) = (c::<T>(l_1), c::<T>(l_2));
    Matrix2::new(
        -l_1 * s1 - l_2 * s12,
        -l_2 * s12,
        l_1 * c1 + l_2 * c12,
        l_2 * c12,
    )
}

/// Time derivative of [`jacobian`] for joint rates `theta_1_dot`, `theta_2_dot`.
pub fn jacobian_dot<T: Real>(
    theta_1: T,
    theta_2: T,
    theta_1_dot: T,
    theta_2_dot: T,
    l_1: f64,
    l_2: f64,
) -> Matrix2<T> {
    let a = LinkAngles::new(theta_1, theta_2);
    jacobian_dot_at(&a, theta_1_dot, theta_2_dot, l_1, l_2)
}

/// [`jacobian_dot`] from the links' angles.
pub(crate) fn jacobian_dot_at<T: Real>(
    a: &LinkAngles<T>,
    theta_1_dot: T,
    theta_2_dot: T,
    l_1: f64,
    l_2: f64,
) -> Matrix2<T> {
    let LinkAngles { s1, c1, s12, c12 } = *a;
    let (l_1, l_2) = (c::<T>(l_1), c::<T>(l_2));
    let w12 = theta_1_dot + theta_2_dot;
    Matrix2::new(
        -l_1 * c1 * theta_1_dot - l_2 * c12 * w12,
        -l_2 * c12 * w12,
        -l_1 * s1 * theta_1_dot - l_2 * s12 * w12,
        -l_2 * s12 * w12,
    )
}

/// Why [`inverse`] has no answer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutOfReach {
    /// `|E - F|` (m).
    pub distance: f64,
    /// The reachable annulus `[|l_1 - l_2|, l_1 + l_2]` (m).
    pub reach: (f64, f64),
}

/// Inverse kinematics of the arm: joint angles that put the tip at `p` (platform frame).
///
/// `elbow_sign` picks the branch (`theta_2` of that sign; `theta_2 = 0` counts as positive).
/// `theta_1` is returned as the representative closest to `theta_1_near`, so that a sequence of
/// calls along a path gives a continuous, unwrapped angle.
pub fn inverse(
    p: Vector2<f64>,
    l_1: f64,
    l_2: f64,
    elbow_sign: f64,
    theta_1_near: f64,
) -> Result<(f64, f64), OutOfReach> {
    let d2 = p.norm_squared();
    let c2 = (d2 - l_1 * l_1 - l_2 * l_2) / (2.0 * l_1 * l_2);
    if !(-1.0..=1.0).contains(&c2) {
        return Err(OutOfReach {
            distance: d2.sqrt(),
            reach: ((l_1 - l_2).abs(), l_1 + l_2),
        });
    }
    let theta_2 = elbow_sign.signum() * acos(c2);
    let (s2, c2) = sin_cos(theta_2);
    let theta_1 = atan2(p.y, p.x) - atan2(l_2 * s2, l_1 + l_2 * c2);
    Ok((unwrap_near(theta_1, theta_1_near), theta_2))
}

/// The angle `a + 2 pi k` closest to `near`.
pub fn unwrap_near(a: f64, near: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    a + tau * ((near - a) / tau).round()
}
