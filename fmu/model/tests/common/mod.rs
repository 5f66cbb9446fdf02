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
