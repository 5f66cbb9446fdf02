//! Helpers shared by the model crate's tests.
#![allow(dead_code)]

use mobman_model::{Params, Q, V4};

/// A small seeded generator (xorshift64*), so every test draws the same states every run.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let u = (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }

    /// A configuration with every angle anywhere and the elbow away from the singularity.
    pub fn q(&mut self) -> Q {
        let pi = std::f64::consts::PI;
        let sign = if self.uniform(0.0, 1.0) < 0.5 {
            -1.0
        } else {
            1.0
        };
        Q::new(
            self.uniform(-3.0, 3.0),
            self.uniform(-3.0, 3.0),
            self.uniform(-pi, pi),
            self.uniform(-pi, pi),
            sign * self.uniform(0.2, pi - 0.2),
        )
    }

    /// Independent velocities of the size met in the paper's run.
    pub fn v_dot(&mut self) -> V4 {
        V4::new(
            self.uniform(-15.0, 15.0),
            self.uniform(-15.0, 15.0),
            self.uniform(-3.0, 3.0),
            self.uniform(-3.0, 3.0),
        )
    }

    pub fn v4(&mut self, scale: f64) -> V4 {
        V4::new(
            self.uniform(-scale, scale),
            self.uniform(-scale, scale),
            self.uniform(-scale, scale),
            self.uniform(-scale, scale),
        )
    }
}

pub fn params() -> Params {
    Params::default()
}

/// Largest absolute entry of a difference, relative to the largest entry of `reference`.
pub fn rel_err<const R: usize, const C: usize>(
    a: &nalgebra::SMatrix<f64, R, C>,
    reference: &nalgebra::SMatrix<f64, R, C>,
) -> f64 {
    (a - reference).amax() / reference.amax().max(1e-300)
}

/// Central difference of `f` at `x` along unit direction `j` with step `h`.
pub fn central<const N: usize, const M: usize>(
    f: impl Fn(&[f64; N]) -> [f64; M],
    x: &[f64; N],
    j: usize,
    h: f64,
) -> [f64; M] {
    let (mut a, mut b) = (*x, *x);
    a[j] += h;
    b[j] -= h;
    let (fa, fb) = (f(&a), f(&b));
    std::array::from_fn(|i| (fa[i] - fb[i]) / (2.0 * h))
}

pub fn rel(a: &[f64], b: &[f64]) -> f64 {
    let scale = b.iter().fold(1e-3f64, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        / scale
}

/// The rate of `f` along the motion `q_dot` at `q`: a central difference with step `h`.
pub fn rate<const D: usize, T>(
    q: &nalgebra::SVector<f64, D>,
    q_dot: &nalgebra::SVector<f64, D>,
    h: f64,
    f: impl Fn(&nalgebra::SVector<f64, D>) -> T,
) -> T
where
    T: std::ops::Sub<Output = T> + std::ops::Div<f64, Output = T>,
{
    (f(&(q + q_dot * h)) - f(&(q - q_dot * h))) / (2.0 * h)
}

/// `n` random motions of the differential drive with the default parameters (drawn from
/// `Rng::new(seed)`): a configuration, its independent velocities and `q_dot = S(q) v`.
pub fn motions(seed: u64, n: usize) -> impl Iterator<Item = (Q, V4, Q)> {
    let p = params();
    let mut rng = Rng::new(seed);
    (0..n).map(move |_| {
        let (q, v) = (rng.q(), rng.v_dot());
        (q, v, mobman_model::dynamics::s_matrix(&q, &p) * v)
    })
}

/// `n` random configurations (drawn from `Rng::new(seed)`).
pub fn configurations(seed: u64, n: usize) -> impl Iterator<Item = Q> {
    let mut rng = Rng::new(seed);
    (0..n).map(move |_| rng.q())
}

/// The constraints annihilate the admissible motions (`A S = 0`) and `S^T E = I`, to `tol`.
pub fn assert_constraints_and_projection<const C: usize, const D: usize>(
    a: &nalgebra::SMatrix<f64, C, D>,
    s: &nalgebra::SMatrix<f64, D, 4>,
    e: &nalgebra::SMatrix<f64, D, 4>,
    tol: f64,
) {
    let a_s = a * s;
    assert!(a_s.amax() < 1e-15, "A S = {a_s}");
    let s_t_e = s.transpose() * e;
    let off = (s_t_e - nalgebra::Matrix4::identity()).amax();
    assert!(off < tol, "S^T E = {s_t_e}");
}

/// The unit vector along `j`.
pub fn unit<const N: usize>(j: usize) -> [f64; N] {
    std::array::from_fn(|i| if i == j { 1.0 } else { 0.0 })
}

/// The derivatives of `f_dual` along each unit direction at `x` (dual numbers), each after
/// checking that its value part is `f(x)` to `tol` (num-dual divides through a reciprocal: equal
/// to rounding, not bit for bit; the FMUs take values from f64).
pub fn unit_derivatives<const N: usize, const M: usize>(
    x: &[f64; N],
    f: impl Fn(&[f64; N]) -> [f64; M],
    f_dual: impl Fn(&[mobman_model::math::Dual; N]) -> Result<[mobman_model::math::Dual; M], ()>,
    tol: f64,
) -> Vec<[f64; M]> {
    let at_x = f(x);
    (0..N)
        .map(|j| {
            let (value, exact) = mobman_model::math::directional(x, &unit(j), &f_dual).unwrap();
            assert!(rel(&value, &at_x) <= tol, "value part along {j}");
            exact
        })
        .collect()
}

/// The blocks of a plant map `[q (D), v (4), tau (4)] -> [q_dot (D), v_dot (4), outputs]` that
/// the reduced form states (`jac(j)`: the map's derivative along input `j`): `d q_dot / d v = S`
/// (Eq. 19), `d v_dot / d tau = M*^-1` (Eq. 21, to `tol` of its largest entry), and the first
/// outputs (the operational point) do not depend on the torques (no direct feedthrough).
pub fn assert_reduced_blocks<const D: usize, const M: usize>(
    jac: impl Fn(usize) -> [f64; M],
    s: &nalgebra::SMatrix<f64, D, 4>,
    m_inv: &nalgebra::Matrix4<f64>,
    tol: f64,
) {
    for k in 0..4 {
        let (col_v, col_tau) = (jac(D + k), jac(D + 4 + k));
        for i in 0..D {
            assert!((col_v[i] - s[(i, k)]).abs() <= 1e-14, "dq_dot/dv = S");
        }
        for i in 0..4 {
            let err = (col_tau[D + i] - m_inv[(i, k)]).abs();
            assert!(err <= tol * m_inv.amax(), "dv_dot/dtau = M*^-1");
            assert_eq!(col_tau[D + 4 + i], 0.0, "no direct feedthrough");
        }
    }
}
