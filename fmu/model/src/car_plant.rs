//! The car-like plant's state, its integration over a communication step and what it shows
//! (spec §8, `mobman_car_plant` outputs). The integration is the differential drive's
//! ([`integrator`]: Butcher's order-6 Runge-Kutta on equal substeps), on the car's 10 states.

use crate::car_control;
use crate::car_dynamics::{self as car, CarParams, Q6};
use crate::dynamics::{DynamicsError, Factored};
use crate::integrator::{self, OdeState, Reduced};
use crate::math::Real;
use crate::V4;
use nalgebra::{SVector, Vector4};
use serde::{Deserialize, Serialize};

/// The 10 car plant states: `q = [x_F, y_F, phi, gamma, theta_1, theta_2]` and
/// `v = [omega, gamma_dot, theta_1_dot, theta_2_dot]`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CarState {
    pub q: Q6,
    pub v: V4,
}

impl CarState {
    /// At rest in configuration `q`.
    pub fn at_rest(q: Q6) -> Self {
        CarState { q, v: V4::zeros() }
    }
}

impl OdeState for CarState {
    fn axpy(&self, h: f64, d: &Self) -> Self {
        CarState {
            q: self.q + d.q * h,
            v: self.v + d.v * h,
        }
    }
}

/// Time derivative `(q_dot, v_dot) = (S v, M*^-1 (tau - V*))` under torques `tau`; a non-finite
/// state or torque is refused.
pub fn rhs(x: &CarState, tau: &V4, p: &CarParams) -> Result<CarState, DynamicsError> {
    let car = Car(p);
    let at = car.at(&x.q)?;
    Ok(CarState {
        q: car.q_dot(&at, &x.v),
        v: car.v_dot(&at, &x.v, tau)?,
    })
}

/// Advances `x` over `h` with torques `tau(t, x)` in [`integrator::substeps`] equal substeps
/// from `t`; a non-finite result is refused. Each substep is Butcher's method on [`rhs`], its
/// stages overlapped as the differential drive's are ([`integrator::plant_step`]): the same bits.
pub fn advance<F>(
    x: &CarState,
    t: f64,
    h: f64,
    max_step: f64,
    p: &CarParams,
    mut tau: F,
) -> Result<CarState, DynamicsError>
where
    F: FnMut(f64, &CarState) -> V4,
{
    let (q, v) =
        integrator::advance_reduced(&Car(p), &x.q, &x.v, t, h, max_step, &mut |ti, q, v| {
            tau(ti, &CarState { q: *q, v: *v })
        })?;
    Ok(CarState { q, v })
}

/// The car's right-hand side, in the stages [`rhs`] and the overlapped step take: a non-finite
/// configuration is refused before the factor (`M*` is positive definite at every finite one,
/// `J_s > 0`, so a failed factor means a state that diverged), a non-finite velocity or torque
/// before the solve.
struct Car<'a>(&'a CarParams);

/// What [`rhs`] needs of a configuration: `S` and `M*` factored.
struct CarConfiguration {
    s: nalgebra::Matrix6x4<f64>,
    dynamics: Factored<car::CarInertia<f64>, f64>,
}

impl integrator::Reduced<6> for Car<'_> {
    type At = CarConfiguration;

    #[inline(always)]
    fn at(&self, q: &Q6) -> Result<CarConfiguration, DynamicsError> {
        if !q.iter().all(|x| x.is_finite()) {
            return Err(DynamicsError::NonFinite);
        }
        Ok(CarConfiguration {
            s: car::s_matrix(q, self.0),
            dynamics: car::factored(q, self.0).map_err(|_| DynamicsError::NotPositiveDefinite)?,
        })
    }

    #[inline(always)]
    fn q_dot(&self, at: &CarConfiguration, v: &V4) -> Q6 {
        at.s * v
    }

    #[inline(always)]
    fn v_dot(&self, at: &CarConfiguration, v: &V4, tau: &V4) -> Result<V4, DynamicsError> {
        if !(v.iter().all(|x| x.is_finite()) && tau.iter().all(|x| x.is_finite())) {
            return Err(DynamicsError::NonFinite);
        }
        Ok(at.dynamics.accelerations(v, tau, self.0))
    }
}

/// [`advance`] with the torques held over the step (a co-simulation step).
pub fn advance_held(
    x: &CarState,
    h: f64,
    max_step: f64,
    tau: &V4,
    p: &CarParams,
) -> Result<CarState, DynamicsError> {
    let (q, v) = integrator::advance_reduced_held(&Car(p), &x.q, &x.v, h, max_step, tau)?;
    Ok(CarState { q, v })
}

/// Every output of the car plant, from its state and true parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CarOutputs {
    /// `[x_E, y_E, x_F, y_F]` (m).
    pub x: V4,
    /// `[x_E_dot, y_E_dot, x_F_dot, y_F_dot]` (m/s).
    pub x_dot: V4,
    /// `[phi, gamma, theta_1, theta_2]` (rad).
    pub angles: V4,
    pub phi_dot: f64,
    /// `[omega, gamma_dot, theta_1_dot, theta_2_dot]` (rad/s).
    pub v: V4,
    /// `1/2 v^T M* v` (J).
    pub kinetic_energy: f64,
    /// The larger magnitude of the two rows of `A(q) q_dot` (m/s).
    pub constraint_residual: f64,
}

impl CarOutputs {
    pub fn new(x: &CarState, p: &CarParams) -> Self {
        let a = outputs(&x.q, &x.v, p);
        let four = |i: usize| V4::new(a[i], a[i + 1], a[i + 2], a[i + 3]);
        CarOutputs {
            x: four(0),
            x_dot: four(4),
            angles: four(8),
            phi_dot: a[12],
            v: four(13),
            kinetic_energy: a[17],
            constraint_residual: a[18],
        }
    }

    /// Every output in the car plant FMU's order (`x_E ... constraint_residual`).
    pub fn to_array(&self) -> [f64; 19] {
        let mut a = [0.0; 19];
        a[..4].copy_from_slice(self.x.as_slice());
        a[4..8].copy_from_slice(self.x_dot.as_slice());
        a[8..12].copy_from_slice(self.angles.as_slice());
        a[12] = self.phi_dot;
        a[13..17].copy_from_slice(self.v.as_slice());
        a[17] = self.kinetic_energy;
        a[18] = self.constraint_residual;
        a
    }

    /// Whether every output is a finite number.
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|v| v.is_finite())
    }
}

/// spec §8's start offset of the car plant from the plan, in the order of `q`: spec §2's
/// `(0.02 m, -0.02 m, 0, +2°, -2°)` on `x_F, y_F, phi, theta_1, theta_2`, none on `gamma` (the
/// fork starts along the first motion).
pub fn paper_initial_offset() -> Q6 {
    let d = crate::closed_loop::paper_initial_offset();
    Q6::from_column_slice(&[d[0], d[1], d[2], 0.0, d[3], d[4]])
}

/// Every output in the car plant FMU's order (`x_E ... constraint_residual`) in state `(q, v)`,
/// for any scalar (dual numbers give their derivatives).
pub fn outputs<T: Real>(q: &SVector<T, 6>, v: &Vector4<T>, p: &CarParams) -> [T; 19] {
    let q_dot = car::s_matrix(q, p) * v;
    // E's rows of the look-ahead output do not depend on the look-ahead distance.
    let e = car_control::output(q, p, 1.0);
    let e_dot = car_control::j_matrix(q, p, 1.0) * v;
    // Both constraint rows, A(q) q_dot: rounding only, since q_dot = S v.
    let rows = car::constraint_residual(q, &q_dot, p);
    let (rear, front) = (rows[0], rows[1]);
    let residual = if rear.abs().value() >= front.abs().value() {
        rear.abs()
    } else {
        front.abs()
    };
    [
        e[0],
        e[1],
        q[0],
        q[1],
        e_dot[0],
        e_dot[1],
        q_dot[0],
        q_dot[1],
        q[2],
        q[3],
        q[4],
        q[5],
        q_dot[2],
        v[0],
        v[1],
        v[2],
        v[3],
        car::kinetic_energy(q, v, p),
        residual,
    ]
}

/// The car plant as one map of its 10 states `[q, v]` and 4 torques: the 10 state derivatives
/// `[q_dot, v_dot]` (Model Exchange) and the 19 outputs. Generic, so that dual numbers give its
/// exact directional derivatives.
pub fn evaluate<T: Real>(
    state: &[T; 10],
    tau: &[T; 4],
    p: &CarParams,
) -> Result<([T; 10], [T; 19]), DynamicsError> {
    let q = SVector::<T, 6>::from_column_slice(&state[..6]);
    let v = Vector4::from_column_slice(&state[6..]);
    let v_dot = car::forward_dynamics(&q, &v, &Vector4::from(*tau), p)
        .map_err(|_| DynamicsError::NotPositiveDefinite)?;
    let q_dot = car::s_matrix(&q, p) * v;
    let der = std::array::from_fn(|i| if i < 6 { q_dot[i] } else { v_dot[i - 6] });
    Ok((der, outputs(&q, &v, p)))
}

/// The car-like platform's plant.
#[derive(Debug, Clone, Copy, Default)]
pub struct CarLike;

impl crate::plant::PlantDynamics for CarLike {
    type Params = CarParams;
    type State = CarState;
    const WHAT: &'static str = "car plant";
    const N_STATES: usize = 10;
    const N_Q: usize = 6;
    const N_OUTPUTS: usize = 19;

    fn at_rest(q: &[f64]) -> CarState {
        CarState::at_rest(Q6::from_column_slice(q))
    }

    fn to_states(s: &CarState, x: &mut [f64]) {
        x[..6].copy_from_slice(s.q.as_slice());
        x[6..].copy_from_slice(s.v.as_slice());
    }

    fn from_states(x: &[f64]) -> CarState {
        CarState {
            q: Q6::from_column_slice(&x[..6]),
            v: V4::from_column_slice(&x[6..]),
        }
    }

    fn advance_held(
        s: &CarState,
        h: f64,
        max_step: f64,
        tau: &[f64],
        p: &CarParams,
    ) -> Result<CarState, DynamicsError> {
        advance_held(s, h, max_step, &V4::from_column_slice(tau), p)
    }

    fn outputs(s: &CarState, p: &CarParams, out: &mut [f64]) {
        out.copy_from_slice(&CarOutputs::new(s, p).to_array());
    }

    fn evaluate<T: Real>(
        x: &[T],
        tau: &[T],
        p: &CarParams,
        der: &mut [T],
        out: &mut [T],
    ) -> Result<(), DynamicsError> {
        let (d, o) = evaluate(
            x.try_into().expect("10 states"),
            tau.try_into().expect("4 torques"),
            p,
        )?;
        der.copy_from_slice(&d);
        out.copy_from_slice(&o);
        Ok(())
    }
}
