//! What the plant shows of its state (spec §3, `mobman_plant` outputs).

use crate::arm::LinkAngles;
use crate::controller::Measurement;
use crate::dynamics::DynamicsError;
use crate::math::{sin_cos, Real};
use crate::{diff_drive, dynamics, integrator, Params, PlantState};
use nalgebra::{SVector, Vector4};

/// Every output of the plant, computed from its state and true parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantOutputs<T: Real = f64> {
    /// `[x_E, y_E, x_F, y_F]` (m).
    pub x: Vector4<T>,
    /// `[x_E_dot, y_E_dot, x_F_dot, y_F_dot]` (m/s), `J1 v_dot`.
    pub x_dot: Vector4<T>,
    pub phi: T,
    pub theta_1: T,
    pub theta_2: T,
    pub phi_dot: T,
    /// `[theta_l_dot, theta_r_dot, theta_1_dot, theta_2_dot]` (rad/s).
    pub v_dot: Vector4<T>,
    /// `1/2 v_dot^T M* v_dot` (J).
    pub kinetic_energy: T,
    /// `A(q) q_dot` (m/s).
    pub constraint_residual: T,
}

impl PlantOutputs {
    pub fn new(x: &PlantState, p: &Params) -> Self {
        Self::of(&x.q, &x.v_dot, p)
    }
}

impl<T: Real> PlantOutputs<T> {
    /// The outputs in state `(q, v_dot)`, for any scalar (dual numbers give their derivatives).
    pub fn of(q: &SVector<T, 5>, v_dot: &Vector4<T>, p: &Params) -> Self {
        // Each angle's sine and cosine once: the functions below took ten `sincos` for three.
        let heading = sin_cos(q[2]);
        let links = LinkAngles::new(q[3], q[4]);
        let rot = diff_drive::rot_at(heading);
        let q_dot = dynamics::s_matrix_at(heading, p) * v_dot;
        PlantOutputs {
            x: diff_drive::forward_kinematics_at(q, &rot, &links, p),
            x_dot: diff_drive::r_matrix_at(&rot) * diff_drive::j_a_at(&links, p) * v_dot,
            phi: q[2],
            theta_1: q[3],
            theta_2: q[4],
            phi_dot: q_dot[2],
            v_dot: *v_dot,
            kinetic_energy: dynamics::kinetic_energy_at(&links, v_dot, p),
            constraint_residual: dynamics::constraint_residual_at(heading, &q_dot, p),
        }
    }

    /// Every output in the order of the plant FMU's table (`x_E ... constraint_residual`).
    pub fn to_array(&self) -> [T; 18] {
        let (x, xd, v) = (&self.x, &self.x_dot, &self.v_dot);
        [
            x[0],
            x[1],
            x[2],
            x[3],
            xd[0],
            xd[1],
            xd[2],
            xd[3],
            self.phi,
            self.theta_1,
            self.theta_2,
            self.phi_dot,
            v[0],
            v[1],
            v[2],
            v[3],
            self.kinetic_energy,
            self.constraint_residual,
        ]
    }

    /// Whether every output is a finite number. A state can be finite while an output
    /// overflows (the kinetic energy of rates beyond 1e154 rad/s), so the plant checks both.
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|v| v.value().is_finite())
    }

    /// The part of the outputs the controller reads.
    pub fn measurement(&self) -> Measurement<T> {
        Measurement {
            x: self.x,
            x_dot: self.x_dot,
            phi: self.phi,
            theta_1: self.theta_1,
            theta_2: self.theta_2,
            v_dot: self.v_dot,
        }
    }
}

/// The plant as one map of its 9 states `[q, v_dot]` and 4 torques: the 9 state derivatives
/// `[q_dot, v_ddot]` (Model Exchange) and the 18 outputs (in the FMU table's order). Generic, so
/// that dual numbers give its exact directional derivatives (spec §3.3).
pub fn evaluate<T: Real>(
    state: &[T; 9],
    tau: &[T; 4],
    p: &Params,
) -> Result<([T; 9], [T; 18]), DynamicsError> {
    let q = SVector::<T, 5>::from_column_slice(&state[..5]);
    let v_dot = Vector4::from_column_slice(&state[5..]);
    let (q_dot, v_ddot) = integrator::derivatives(&q, &v_dot, &Vector4::from(*tau), p)?;
    let der = std::array::from_fn(|i| if i < 5 { q_dot[i] } else { v_ddot[i - 5] });
    Ok((der, PlantOutputs::of(&q, &v_dot, p).to_array()))
}

/// A platform's plant as an integrator and an FMU see it: its parameters and state, the state
/// as an array of `N_STATES` numbers (`q` then the rates), one step under held torques, every
/// output, and the map of states and torques for any scalar. The differential drive is
/// [`DiffDrive`], the car-like platform [`crate::car_plant::CarLike`].
pub trait PlantDynamics: 'static {
    type Params: std::fmt::Debug + Copy + Default + serde::Serialize + serde::de::DeserializeOwned;
    type State: std::fmt::Debug + Copy + Default + serde::Serialize + serde::de::DeserializeOwned;
    /// What messages call it.
    const WHAT: &'static str;
    /// The number of states, of configuration coordinates (the first states), of outputs.
    const N_STATES: usize;
    const N_Q: usize;
    const N_OUTPUTS: usize;

    /// At rest in configuration `q` (`N_Q` numbers).
    fn at_rest(q: &[f64]) -> Self::State;
    /// The state as `N_STATES` numbers, and back.
    fn to_states(s: &Self::State, x: &mut [f64]);
    fn from_states(x: &[f64]) -> Self::State;
    /// One step of `h` under the inputs `tau` held, in substeps of at most `max_step`.
    fn advance_held(
        s: &Self::State,
        h: f64,
        max_step: f64,
        tau: &[f64],
        p: &Self::Params,
    ) -> Result<Self::State, DynamicsError>;
    /// Every output (`N_OUTPUTS`), into `out`.
    fn outputs(s: &Self::State, p: &Self::Params, out: &mut [f64]);
    /// The state derivatives `der` and the outputs `out` at the states `x` and torques `tau`.
    fn evaluate<T: Real>(
        x: &[T],
        tau: &[T],
        p: &Self::Params,
        der: &mut [T],
        out: &mut [T],
    ) -> Result<(), DynamicsError>;
}

/// The differential-drive platform's plant.
#[derive(Debug, Clone, Copy, Default)]
pub struct DiffDrive;

impl PlantDynamics for DiffDrive {
    type Params = Params;
    type State = PlantState;
    const WHAT: &'static str = "plant";
    const N_STATES: usize = 9;
    const N_Q: usize = 5;
    const N_OUTPUTS: usize = 18;

    fn at_rest(q: &[f64]) -> PlantState {
        PlantState::at_rest(SVector::from_column_slice(q))
    }

    fn to_states(s: &PlantState, x: &mut [f64]) {
        x[..5].copy_from_slice(s.q.as_slice());
        x[5..].copy_from_slice(s.v_dot.as_slice());
    }

    fn from_states(x: &[f64]) -> PlantState {
        PlantState {
            q: SVector::from_column_slice(&x[..5]),
            v_dot: Vector4::from_column_slice(&x[5..]),
        }
    }

    fn advance_held(
        s: &PlantState,
        h: f64,
        max_step: f64,
        tau: &[f64],
        p: &Params,
    ) -> Result<PlantState, DynamicsError> {
        integrator::advance_held(s, h, max_step, &Vector4::from_column_slice(tau), p)
    }

    fn outputs(s: &PlantState, p: &Params, out: &mut [f64]) {
        out.copy_from_slice(&PlantOutputs::new(s, p).to_array());
    }

    fn evaluate<T: Real>(
        x: &[T],
        tau: &[T],
        p: &Params,
        der: &mut [T],
        out: &mut [T],
    ) -> Result<(), DynamicsError> {
        let (d, o) = evaluate(
            x.try_into().expect("9 states"),
            tau.try_into().expect("4 torques"),
            p,
        )?;
        der.copy_from_slice(&d);
        out.copy_from_slice(&o);
        Ok(())
    }
}
