//! `mobman_plant`: the reduced nonholonomic dynamics of the differential-drive mobile
//! manipulator (Eq. 21) as an FMI 2.0 co-simulation FMU. Thin glue: the physics is
//! `mobman_model`, the FMI semantics `mobman_fmi2`.

use mobman_fmi2::{variables, Deps, Error, Kind, Model, ModelInfo, Values, Variable};
use mobman_fmu_common::{params, table, vr as pvr, N_PARAMS};
use mobman_model::dynamics::DynamicsError;
use mobman_model::integrator::{self, DEFAULT_MAX_STEP, MIN_MAX_STEP};
use mobman_model::{Params, PlantOutputs, PlantState, Q, V4};
use serde::{Deserialize, Serialize};

const E_START: &[u32] = &[
    pvr::l_1,
    pvr::l_2,
    Vr::x_F_start as u32,
    Vr::y_F_start as u32,
    Vr::phi_start as u32,
    Vr::theta_1_start as u32,
    Vr::theta_2_start as u32,
];

variables! {
    pub enum Vr = N_PARAMS, pub const ROWS {
        // SPEC §2's plant start: at rest at q_d(0) + (0.02 m, -0.02 m, 0, +2°, -2°), with q_d(0)
        // the trajectory's plan (its inverse kinematics); a test checks them bit for bit.
        x_F_start = parameter(0.40029294983601593, "m", "Start of x_F (at rest)"),
        y_F_start = parameter(-0.14889241727506783, "m", "Start of y_F (at rest)"),
        phi_start = parameter(2.0943951023931953, "rad", "Start heading (at rest)"),
        theta_1_start = parameter(-0.4886921905584099, "rad", "Start shoulder angle (at rest)"),
        theta_2_start = parameter(-0.3839724354387566, "rad", "Start elbow angle (at rest)"),
        max_step = bounded_parameter(DEFAULT_MAX_STEP, MIN_MAX_STEP, f64::INFINITY, "s", "Largest internal integration substep (order-6 Runge-Kutta); a step may take at most 100000 substeps"),
        tau_l = input(0.0, "N.m", "Left wheel torque, held over the step"),
        tau_r = input(0.0, "N.m", "Right wheel torque, held over the step"),
        tau_1 = input(0.0, "N.m", "Shoulder torque, held over the step"),
        tau_2 = input(0.0, "N.m", "Elbow torque, held over the step"),
        x_E = output("m", "End effector x", Deps::None, Deps::On(E_START)),
        y_E = output("m", "End effector y", Deps::None, Deps::On(E_START)),
        x_F = output("m", "Arm base F x", Deps::None, Deps::On(&[Vr::x_F_start as u32])),
        y_F = output("m", "Arm base F y", Deps::None, Deps::On(&[Vr::y_F_start as u32])),
        x_E_dot = output("m/s", "End effector x velocity", Deps::None, Deps::None),
        y_E_dot = output("m/s", "End effector y velocity", Deps::None, Deps::None),
        x_F_dot = output("m/s", "Arm base x velocity", Deps::None, Deps::None),
        y_F_dot = output("m/s", "Arm base y velocity", Deps::None, Deps::None),
        phi = output("rad", "Platform heading", Deps::None, Deps::On(&[Vr::phi_start as u32])),
        theta_1 = output("rad", "Shoulder angle, from the heading", Deps::None, Deps::On(&[Vr::theta_1_start as u32])),
        theta_2 = output("rad", "Elbow angle", Deps::None, Deps::On(&[Vr::theta_2_start as u32])),
        phi_dot = output("rad/s", "Platform rotation rate", Deps::None, Deps::None),
        theta_l_dot = output("rad/s", "Left wheel rate", Deps::None, Deps::None),
        theta_r_dot = output("rad/s", "Right wheel rate", Deps::None, Deps::None),
        theta_1_dot = output("rad/s", "Shoulder rate", Deps::None, Deps::None),
        theta_2_dot = output("rad/s", "Elbow rate", Deps::None, Deps::None),
        kinetic_energy = output("J", "Kinetic energy 1/2 v_dot^T M* v_dot", Deps::None, Deps::None),
        constraint_residual = output("m/s", "Nonholonomic constraint residual A(q) q_dot", Deps::None, Deps::None),
    }
}

static TABLE: [Variable; N_PARAMS as usize + ROWS.len()] = table(ROWS);

static INFO: ModelInfo = ModelInfo {
    model_identifier: "mobman_plant",
    model_name: "mobman plant: differential-drive mobile manipulator",
    description:
        "Reduced nonholonomic dynamics M* v_ddot + V* = tau (Papadopoulos & Poulakakis, Eq. 21)",
    default_experiment: (0.0, 8.0, 0.001),
};

/// The plant: true parameters, the 9 states and the substep.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Plant {
    params: Params,
    state: PlantState,
    max_step: f64,
}

impl Plant {
    /// Writes the outputs of the current state; a state whose outputs overflow `f64` (torques
    /// far beyond the physical, integrated without error control) is a failed step, never a NaN
    /// handed to the importer (found by the fuzzer: 1e9 N m over 1 ms).
    fn write_outputs(&self, v: &mut Values) -> mobman_fmi2::error::Result {
        let o = PlantOutputs::new(&self.state, &self.params);
        if !o.is_finite() {
            return Err(Error::failed(
                "the plant's outputs overflow (the torques drove the rates beyond f64's range)",
            ));
        }
        v.set_reals(Vr::x_E, o.x.as_slice());
        v.set_reals(Vr::x_E_dot, o.x_dot.as_slice());
        v.set_reals(Vr::phi, &[o.phi, o.theta_1, o.theta_2, o.phi_dot]);
        v.set_reals(Vr::theta_l_dot, o.v_dot.as_slice());
        v.set_real(Vr::kinetic_energy, o.kinetic_energy);
        v.set_real(Vr::constraint_residual, o.constraint_residual);
        Ok(())
    }
}

impl Model for Plant {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable] {
        &TABLE
    }

    fn initialize(
        &mut self,
        v: &mut Values,
        _t: f64,
        _log: &mut mobman_fmi2::Logger,
    ) -> mobman_fmi2::error::Result {
        let p = params(v)?;
        let max_step = v.real(Vr::max_step);
        if max_step.is_nan() || max_step < MIN_MAX_STEP {
            return Err(Error::refused(format!(
                "parameter max_step = {max_step} s is below its minimum {MIN_MAX_STEP} s"
            )));
        }
        let q: [f64; 5] = v.reals(Vr::x_F_start);
        *self = Plant {
            params: p,
            state: PlantState::at_rest(Q::from(q)),
            max_step,
        };
        self.write_outputs(v)
    }

    fn update_outputs(
        &mut self,
        _v: &mut Values,
        _t: f64,
        _log: &mut mobman_fmi2::Logger,
    ) -> mobman_fmi2::error::Result {
        // No output depends directly on the torques.
        Ok(())
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        _t: f64,
        h: f64,
        _log: &mut mobman_fmi2::Logger,
    ) -> mobman_fmi2::error::Result {
        let tau = V4::from(v.reals::<4>(Vr::tau_l));
        let next = integrator::advance_held(&self.state, h, self.max_step, &tau, &self.params)
            .map_err(|e| match e {
                // Refused before any work: the instance stays as it was.
                DynamicsError::TooManySubsteps { .. } | DynamicsError::BadMaxStep(_) => {
                    Error::new(Kind::TooMuchWork, e.to_string())
                }
                _ => Error::failed(format!("the plant integration failed over h = {h}: {e}")),
            })?;
        self.state = next;
        self.write_outputs(v)
    }
}

/// The FMU's readme (equations and use), shipped as its documentation.
pub const README: &str = include_str!("../README.md");

mobman_fmi2::export_fmu!(Plant);
