//! Time integration of the plant state `(q, v_dot)` over one communication step.
//!
//! Method: Butcher's explicit 7-stage Runge-Kutta method of order 6 on fixed substeps of equal
//! length `h / n`, `n = ceil(h / max_step)`. Why this one:
//! - the right-hand side (`q_dot = S v_dot`, `v_ddot = M*^-1 (tau - V*)`) is smooth within a
//!   step (the torques are held), so a high-order one-step method reaches 1e-10 with few
//!   evaluations, and being one-step it restarts for free at every communication point;
//! - fixed substeps make the result a pure function of `(state, t, h, tau)`: no step-size
//!   controller whose history would make a restored or re-run instance drift;
//! - measured on the paper's run (2026-12-13): one RK6 step per 1 ms (7 evaluations) is
//!   accurate to 7e-14 (relative) over 1 s, where classical RK4 at 1 ms (4 evaluations) is
//!   off by 1.9e-9 and would need two substeps (8 evaluations) to reach 1e-10;
//! - [`DEFAULT_MAX_STEP`] = 0.005 s keeps a 0.1 s step within 7e-14 of a 1e-5 s reference; 0.01 s
//!   (4e-12 per step) already lets 2 s of 0.1 s steps drift 2.4e-9 from 1e-4 s stepping, over
//!   spec §5's 1e-9, so 0.005 s is the largest substep that keeps every figure.
//!
//! The constraint `A(q) q_dot = 0` holds by construction: `q_dot = S(q) v_dot` for any state.

use crate::dynamics::{Configuration, DynamicsError};
use crate::math::Real;
use crate::{Params, Q, V4};
use nalgebra::{SVector, Vector4};
use serde::{Deserialize, Serialize};

/// The 9 plant states: configuration `q` and independent velocities `v_dot`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct PlantState {
    pub q: Q,
    pub v_dot: V4,
}

impl PlantState {
    /// At rest in configuration `q`.
    pub fn at_rest(q: Q) -> Self {
        PlantState {
            q,
            v_dot: V4::zeros(),
        }
    }
}

/// Default largest substep (s): the paper's figures hold with it at any communication step
/// from 1e-4 s to 0.1 s (tests `integrator.rs`, `closed_loop.rs`).
pub const DEFAULT_MAX_STEP: f64 = 0.005;

/// Time derivative of the state under torques `tau`.
pub fn rhs(x: &PlantState, tau: &V4, p: &Params) -> Result<PlantState, DynamicsError> {
    let (q_dot, v_ddot) = derivatives(&x.q, &x.v_dot, tau, p)?;
    Ok(PlantState {
        q: q_dot,
        v_dot: v_ddot,
    })
}

/// `(q_dot, v_ddot)`: `q_dot = S(q) v_dot` and `v_ddot = M*^-1 (tau - V*)` (Eqs. 19, 21), for
/// any scalar: with dual numbers, the exact directional derivative of the right-hand side
/// (the plant's Model Exchange derivatives and their Jacobian, spec §3.2-3.3).
pub fn derivatives<T: Real>(
    q: &SVector<T, 5>,
    v_dot: &Vector4<T>,
    tau: &Vector4<T>,
    p: &Params,
) -> Result<(SVector<T, 5>, Vector4<T>), DynamicsError> {
    let at = Configuration::at(q, p)?;
    Ok((at.q_dot(v_dot), at.dynamics.accelerations(v_dot, tau, p)))
}

// Butcher (1964), 7 stages, order 6; the order conditions are checked by `tests/integrator.rs`
// through the observed convergence rate.
const C: [f64; 7] = [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0 / 3.0, 0.5, 0.5, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 3.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [0.0, 2.0 / 3.0, 0.0, 0.0, 0.0, 0.0],
    [1.0 / 12.0, 1.0 / 3.0, -1.0 / 12.0, 0.0, 0.0, 0.0],
    [-1.0 / 16.0, 9.0 / 8.0, -3.0 / 16.0, -3.0 / 8.0, 0.0, 0.0],
    [0.0, 9.0 / 8.0, -3.0 / 8.0, -3.0 / 4.0, 0.5, 0.0],
    [
        9.0 / 44.0,
        -9.0 / 11.0,
        63.0 / 44.0,
        18.0 / 11.0,
        0.0,
        -16.0 / 11.0,
    ],
];
const B: [f64; 7] = [
    11.0 / 120.0,
    0.0,
    27.0 / 40.0,
    27.0 / 40.0,
    -4.0 / 15.0,
    -4.0 / 15.0,
    11.0 / 120.0,
];

/// What [`rk6_step`] can integrate: a vector space over `f64`.
pub trait OdeState: Copy {
    /// `self + h d`.
    fn axpy(&self, h: f64, d: &Self) -> Self;
}

impl OdeState for f64 {
    fn axpy(&self, h: f64, d: &Self) -> Self {
        self + h * d
    }
}

impl<const N: usize> OdeState for nalgebra::SVector<f64, N> {
    fn axpy(&self, h: f64, d: &Self) -> Self {
        self + d * h
    }
}

impl OdeState for PlantState {
    fn axpy(&self, h: f64, d: &Self) -> Self {
        PlantState {
            q: self.q + d.q * h,
            v_dot: self.v_dot + d.v_dot * h,
        }
    }
}

/// One step of Butcher's order-6 method for `y' = f(t, y)` from `(t, y)` over `h`.
pub fn rk6_step<S, E, F>(y: &S, t: f64, h: f64, f: &mut F) -> Result<S, E>
where
    S: OdeState,
    F: FnMut(f64, &S) -> Result<S, E>,
{
    let mut k = [*y; 7];
    for i in 0..7 {
        let mut yi = *y;
        for (j, a) in A[i].iter().enumerate().take(i) {
            if *a != 0.0 {
                yi = yi.axpy(h * a, &k[j]);
            }
        }
        k[i] = f(t + C[i] * h, &yi)?;
    }
    let mut out = *y;
    for (ki, b) in k.iter().zip(B) {
        if b != 0.0 {
            out = out.axpy(h * b, ki);
        }
    }
    Ok(out)
}

/// One step of length `h` of the plant from `(t, x)`; `tau(t, x)` gives the torques.
///
/// [`rk6_step`] on [`rhs`], the same operations in the same order (the same bits), with the
/// stages overlapped: a stage's configuration needs only the earlier stages' `q_dot`, so its
/// `sin`/`cos`, `M*` and Cholesky factor are computed while the stage before solves for its
/// accelerations.
pub fn plant_step<F>(
    x: &PlantState,
    t: f64,
    h: f64,
    p: &Params,
    tau: &mut F,
) -> Result<PlantState, DynamicsError>
where
    F: FnMut(f64, &PlantState) -> V4,
{
    let (q, v_dot) = overlapped_step(&DiffDrive(p), &x.q, &x.v_dot, t, h, &mut |ti, q, v| {
        tau(ti, &PlantState { q: *q, v_dot: *v })
    })?;
    Ok(PlantState { q, v_dot })
}

/// A plant in the reduced form of both platforms, state `(q, v)`: `q_dot` from `q` and `v`,
/// `v_dot` from `q`, `v` and the torques; what depends on `q` alone is computed first (`at`).
pub(crate) trait Reduced<const N: usize> {
    /// What the right-hand side needs of a configuration (sines and cosines, `S`, `M*` factored).
    type At;
    fn at(&self, q: &SVector<f64, N>) -> Result<Self::At, DynamicsError>;
    fn q_dot(&self, at: &Self::At, v: &V4) -> SVector<f64, N>;
    fn v_dot(&self, at: &Self::At, v: &V4, tau: &V4) -> Result<V4, DynamicsError>;
}

/// The differential drive's right-hand side ([`rhs`]).
struct DiffDrive<'a>(&'a Params);

impl Reduced<5> for DiffDrive<'_> {
    type At = Configuration<f64>;

    #[inline(always)]
    fn at(&self, q: &Q) -> Result<Self::At, DynamicsError> {
        Configuration::at(q, self.0)
    }

    #[inline(always)]
    fn q_dot(&self, at: &Self::At, v: &V4) -> Q {
        at.q_dot(v)
    }

    #[inline(always)]
    fn v_dot(&self, at: &Self::At, v: &V4, tau: &V4) -> Result<V4, DynamicsError> {
        Ok(at.dynamics.accelerations(v, tau, self.0))
    }
}

/// [`rk6_step`] of a [`Reduced`] plant from `(t, q, v)` over `h`, the same operations in the
/// same order (the same bits), with the stages overlapped: a stage's configuration needs only
/// the earlier stages' `q_dot`, so its `sin`/`cos`, `M*` and Cholesky factor are computed while
/// the stage before solves for its accelerations, and the processor overlaps the two chains of
/// square roots and divisions (a stage otherwise waits for the one before at every step). A
/// non-finite result is refused.
#[inline(always)]
fn overlapped_step<R: Reduced<N>, const N: usize>(
    plant: &R,
    q: &SVector<f64, N>,
    v: &V4,
    t: f64,
    h: f64,
    tau: &mut impl FnMut(f64, &SVector<f64, N>, &V4) -> V4,
) -> Result<(SVector<f64, N>, V4), DynamicsError> {
    let mut k_q = [SVector::<f64, N>::zeros(); 7];
    let mut k_v = [V4::zeros(); 7];
    let (mut q_i, mut v_i) = (*q, *v);
    let mut at = plant.at(&q_i)?;
    k_q[0] = plant.q_dot(&at, &v_i);
    for i in 0..7 {
        let torques = tau(t + C[i] * h, &q_i, &v_i);
        k_v[i] = plant.v_dot(&at, &v_i, &torques)?;
        if i == 6 {
            break;
        }
        q_i = combine(q, &A[i + 1], &k_q[..=i], h);
        let next = plant.at(&q_i)?;
        v_i = combine(v, &A[i + 1], &k_v[..=i], h);
        k_q[i + 1] = plant.q_dot(&next, &v_i);
        at = next;
    }
    let (q, v) = (combine(q, &B, &k_q, h), combine(v, &B, &k_v, h));
    if q.iter().chain(v.iter()).all(|x| x.is_finite()) {
        Ok((q, v))
    } else {
        Err(DynamicsError::NonFinite)
    }
}

/// `y + sum_j (h a_j) k_j` over the nonzero `a_j`, in order: what [`rk6_step`]'s `axpy` calls
/// form, one component at a time.
fn combine<const N: usize>(
    y: &SVector<f64, N>,
    a: &[f64],
    k: &[SVector<f64, N>],
    h: f64,
) -> SVector<f64, N> {
    let mut out = *y;
    for (kj, &aj) in k.iter().zip(a) {
        if aj != 0.0 {
            out = OdeState::axpy(&out, h * aj, kj);
        }
    }
    out
}

/// Smallest allowed `max_step` (s): 1 µs, a thousand substeps in the paper's 1 ms step.
pub const MIN_MAX_STEP: f64 = 1e-6;

/// Largest number of substeps one step may take: bounds the work of one call (about 0.1 s at
/// 1 µs a substep on the 2-core machine). With `max_step >= MIN_MAX_STEP` every step up to
/// 0.1 s fits.
pub const MAX_SUBSTEPS: usize = 100_000;

/// Number of equal substeps for a step `h` with substeps at most `max_step` (rounding-tolerant:
/// `0.1 / 0.01` gives 10, not 11); refused when `max_step` is out of range or more than
/// [`MAX_SUBSTEPS`] would be needed.
pub fn substeps(h: f64, max_step: f64) -> Result<usize, DynamicsError> {
    if !(max_step.is_finite() && max_step >= MIN_MAX_STEP) {
        return Err(DynamicsError::BadMaxStep {
            max_step,
            min: MIN_MAX_STEP,
        });
    }
    let needed = ((h / max_step) * (1.0 - 1e-12)).ceil();
    // A NaN step fails this test too.
    if needed.is_nan() || needed > MAX_SUBSTEPS as f64 {
        return Err(DynamicsError::TooManySubsteps {
            h,
            max_step,
            needed,
            limit: MAX_SUBSTEPS,
        });
    }
    Ok(needed.max(1.0) as usize)
}

/// Advances `x` from `t` over `h`, in [`substeps`] equal substeps; `tau(t, x)` gives the torques
/// (a constant for a co-simulation step, the control law for continuous-time control).
pub fn advance<F>(
    x: &PlantState,
    t: f64,
    h: f64,
    max_step: f64,
    p: &Params,
    mut tau: F,
) -> Result<PlantState, DynamicsError>
where
    F: FnMut(f64, &PlantState) -> V4,
{
    let (q, v_dot) = advance_reduced(
        &DiffDrive(p),
        &x.q,
        &x.v_dot,
        t,
        h,
        max_step,
        &mut |ti, q, v| tau(ti, &PlantState { q: *q, v_dot: *v }),
    )?;
    Ok(PlantState { q, v_dot })
}

/// A [`Reduced`] plant advanced from `(t, q, v)` over `h` in [`substeps`] equal substeps, each
/// [`overlapped_step`]; a non-finite result of a substep is refused.
#[inline(always)]
pub(crate) fn advance_reduced<R: Reduced<N>, const N: usize>(
    plant: &R,
    q: &SVector<f64, N>,
    v: &V4,
    t: f64,
    h: f64,
    max_step: f64,
    tau: &mut impl FnMut(f64, &SVector<f64, N>, &V4) -> V4,
) -> Result<(SVector<f64, N>, V4), DynamicsError> {
    let n = substeps(h, max_step)?;
    let dt = h / n as f64;
    let (mut q, mut v) = (*q, *v);
    for i in 0..n {
        (q, v) = overlapped_step(plant, &q, &v, t + i as f64 * dt, dt, tau)?;
    }
    Ok((q, v))
}

/// [`advance`] with torques held constant over the step (a co-simulation step).
pub fn advance_held(
    x: &PlantState,
    h: f64,
    max_step: f64,
    tau: &V4,
    p: &Params,
) -> Result<PlantState, DynamicsError> {
    let (q, v_dot) = advance_reduced_held(&DiffDrive(p), &x.q, &x.v_dot, h, max_step, tau)?;
    Ok(PlantState { q, v_dot })
}

/// [`advance_reduced`] from `t = 0` with the torques held over the step; non-finite torques are
/// refused before the first substep.
#[inline(always)]
pub(crate) fn advance_reduced_held<R: Reduced<N>, const N: usize>(
    plant: &R,
    q: &SVector<f64, N>,
    v: &V4,
    h: f64,
    max_step: f64,
    tau: &V4,
) -> Result<(SVector<f64, N>, V4), DynamicsError> {
    if !tau.iter().all(|v| v.is_finite()) {
        return Err(DynamicsError::NonFinite);
    }
    advance_reduced(plant, q, v, 0.0, h, max_step, &mut |_, _, _| *tau)
}
