//! Solving `M x = b` for a small symmetric positive definite `M` (the reduced inertia `M*`).
//!
//! [`cholesky_solve`] does exactly what nalgebra's `m.cholesky()?.solve(b)` does — the same
//! operations on the same operands in the same order, so the same bits for `f64` and for dual
//! numbers (`tests/spd.rs` checks it against nalgebra on random matrices) — but on the
//! fixed-size matrix itself. nalgebra's factor and triangular solves walk dynamically sized
//! views of it, which cost three times the arithmetic on a 4x4: the plant's step factors `M*`
//! at each of its seven stages, and the two were a quarter of the plant's time (issue 22).

use crate::math::Real;
use nalgebra::{SMatrix, SVector};
use std::cmp::Ordering;

/// `x` with `m x = b`, by the Cholesky factor `L L^T = m` (only `m`'s lower triangle is read);
/// `None` when a pivot is not positive (`m` not positive definite, or not finite).
pub fn cholesky_solve<T: Real, const N: usize>(
    m: &SMatrix<T, N, N>,
    b: &SVector<T, N>,
) -> Option<SVector<T, N>> {
    Some(Cholesky::new(m)?.solve(b))
}

/// The factor `L` of `L L^T = m`, kept to solve with it later: the plant's integrator factors
/// the next stage's `M*` (its configuration is known) while this stage's solve waits for its
/// velocities, so the two chains of divisions and square roots overlap.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Cholesky<T: Real, const N: usize> {
    l: SMatrix<T, N, N>,
}

impl<T: Real, const N: usize> Cholesky<T, N> {
    /// `None` when a pivot is not positive (`m` not positive definite, or not finite).
    #[inline(always)]
    pub(crate) fn new(m: &SMatrix<T, N, N>) -> Option<Self> {
        Some(Cholesky { l: factor(*m)? })
    }

    /// `x` with `m x = b`.
    #[inline(always)]
    pub(crate) fn solve(&self, b: &SVector<T, N>) -> SVector<T, N> {
        let l = &self.l;
        let mut x = *b;
        // L y = b, column by column.
        for i in 0..N {
            let coeff = x[i] / l[(i, i)];
            x[i] = coeff;
            for r in i + 1..N {
                x[r] = axpy(-coeff, l[(r, i)], x[r]);
            }
        }
        // L^T x = y, from the last row up, each row's sum accumulated from zero.
        for i in (0..N).rev() {
            let mut dot = T::zero();
            for r in i + 1..N {
                dot += l[(r, i)] * x[r];
            }
            x[i] = (x[i] - dot) / l[(i, i)];
        }
        x
    }
}

/// The lower-triangular factor, left-looking, in place (the upper triangle keeps `m`'s values
/// and is never read).
#[inline(always)]
fn factor<T: Real, const N: usize>(mut l: SMatrix<T, N, N>) -> Option<SMatrix<T, N, N>> {
    for j in 0..N {
        for k in 0..j {
            let f = -l[(j, k)];
            for r in j..N {
                l[(r, j)] = axpy(f, l[(r, k)], l[(r, j)]);
            }
        }
        // nalgebra refuses a zero pivot and one whose square root it cannot take: for `f64`
        // and for dual numbers (compared by value) both mean "not > 0", NaN included.
        let d = l[(j, j)];
        if d.partial_cmp(&T::zero()) != Some(Ordering::Greater) {
            return None;
        }
        let d = d.sqrt();
        l[(j, j)] = d;
        for r in j + 1..N {
            l[(r, j)] /= d;
        }
    }
    Some(l)
}

/// `a x + y` as nalgebra's `axpy` forms it, `(a x) 1 + 1 y`: exact for `f64` (the compiler
/// drops the ones), and the same derivative parts, signed zeros included, for dual numbers.
#[inline(always)]
fn axpy<T: Real>(a: T, x: T, y: T) -> T {
    a * x * T::one() + T::one() * y
}
