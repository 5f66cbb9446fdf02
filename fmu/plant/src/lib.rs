//! `mobman_plant`: the reduced nonholonomic dynamics of the differential-drive mobile
//! manipulator (Eq. 21) as an FMI 2.0 co-simulation FMU. Thin glue: the physics is
//! `mobman_model`, the FMI semantics `mobman_fmi2`.

use mobman_fmi::{variables, Deps, Error, Model, ModelInfo, Values, Variable};
use mobman_fmu_common::plant_map::PlantMap;
use mobman_fmu_common::step;
use mobman_fmu_common::{params, table, vr as pvr, N_PARAMS};
use mobman_model::dynamics::DynamicsError;
use mobman_model::integrator::{self, DEFAULT_MAX_STEP, MIN_MAX_STEP};
use mobman_model::{Params, PlantOutputs, PlantState, Q, V4};
use serde::{Deserialize, Serialize};

// Exact dependencies on the states (Model Exchange) and inputs, by value reference.
const V: u32 = Vr::theta_l_dot as u32;
const PHI: u32 = Vr::phi as u32;
const TH: [u32; 2] = [Vr::theta_1 as u32, Vr::theta_2 as u32];
const WHEELS: &[u32] = &[V, V + 1];
const HEADING_AND_WHEELS: &[u32] = &[PHI, V, V + 1];
const ARM_AND_RATES: &[u32] = &[TH[0], TH[1], V, V + 1, V + 2, V + 3];
const POSE_AND_RATES: &[u32] = &[PHI, TH[0], TH[1], V, V + 1, V + 2, V + 3];
const ACCELERATION: &[u32] = &[
    TH[0],
    TH[1],
    V,
    V + 1,
    V + 2,
    V + 3,
    Vr::tau_l as u32,
    Vr::tau_r as u32,
    Vr::tau_1 as u32,
    Vr::tau_2 as u32,
];
const fn own(vr: Vr) -> Deps {
    Deps::On(match vr {
        Vr::x_F => &[Vr::x_F as u32],
        Vr::y_F => &[Vr::y_F as u32],
        Vr::phi => &[Vr::phi as u32],
        Vr::theta_1 => &[Vr::theta_1 as u32],
        Vr::theta_2 => &[Vr::theta_2 as u32],
        Vr::theta_l_dot => &[V],
        Vr::theta_r_dot => &[V + 1],
        Vr::theta_1_dot => &[V + 2],
        _ => &[V + 3],
    })
}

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
        // spec §2's plant start: at rest at q_d(0) + (0.02 m, -0.02 m, 0, +2°, -2°), with q_d(0)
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
        x_E = output("m", "End effector x", Deps::On(&[Vr::x_F as u32, PHI, TH[0], TH[1]]), Deps::On(E_START)),
        y_E = output("m", "End effector y", Deps::On(&[Vr::y_F as u32, PHI, TH[0], TH[1]]), Deps::On(E_START)),
        x_F = output("m", "Arm base F x (a continuous state)", own(Vr::x_F), Deps::On(&[Vr::x_F_start as u32])),
        y_F = output("m", "Arm base F y (a continuous state)", own(Vr::y_F), Deps::On(&[Vr::y_F_start as u32])),
        x_E_dot = output("m/s", "End effector x velocity", Deps::On(POSE_AND_RATES), Deps::None),
        y_E_dot = output("m/s", "End effector y velocity", Deps::On(POSE_AND_RATES), Deps::None),
        x_F_dot = output("m/s", "Arm base x velocity", Deps::On(HEADING_AND_WHEELS), Deps::None),
        y_F_dot = output("m/s", "Arm base y velocity", Deps::On(HEADING_AND_WHEELS), Deps::None),
        phi = output("rad", "Platform heading (a continuous state)", own(Vr::phi), Deps::On(&[Vr::phi_start as u32])),
        theta_1 = output("rad", "Shoulder angle, from the heading (a continuous state)", own(Vr::theta_1), Deps::On(&[Vr::theta_1_start as u32])),
        theta_2 = output("rad", "Elbow angle (a continuous state)", own(Vr::theta_2), Deps::On(&[Vr::theta_2_start as u32])),
        phi_dot = output("rad/s", "Platform rotation rate", Deps::On(WHEELS), Deps::None),
        theta_l_dot = output("rad/s", "Left wheel rate (a continuous state)", own(Vr::theta_l_dot), Deps::None),
        theta_r_dot = output("rad/s", "Right wheel rate (a continuous state)", own(Vr::theta_r_dot), Deps::None),
        theta_1_dot = output("rad/s", "Shoulder rate (a continuous state)", own(Vr::theta_1_dot), Deps::None),
        theta_2_dot = output("rad/s", "Elbow rate (a continuous state)", own(Vr::theta_2_dot), Deps::None),
        kinetic_energy = output("J", "Kinetic energy 1/2 v_dot^T M* v_dot", Deps::On(ARM_AND_RATES), Deps::None),
        // A(q) S(q) v_dot vanishes identically (q_dot = S v_dot): it depends on nothing, what it
        // shows is rounding.
        constraint_residual = output("m/s", "Nonholonomic constraint residual A(q) q_dot", Deps::None, Deps::None),
        // Model Exchange (spec §3.2): the derivatives of the 9 states, in the state vector's order.
        der_x_F = derivative("der(x_F)", Vr::x_F as u32, "m/s", "Time derivative of x_F", Deps::On(HEADING_AND_WHEELS)),
        der_y_F = derivative("der(y_F)", Vr::y_F as u32, "m/s", "Time derivative of y_F", Deps::On(HEADING_AND_WHEELS)),
        der_phi = derivative("der(phi)", PHI, "rad/s", "Time derivative of phi", Deps::On(WHEELS)),
        der_theta_1 = derivative("der(theta_1)", TH[0], "rad/s", "Time derivative of theta_1", Deps::On(&[V + 2])),
        der_theta_2 = derivative("der(theta_2)", TH[1], "rad/s", "Time derivative of theta_2", Deps::On(&[V + 3])),
        der_theta_l_dot = derivative("der(theta_l_dot)", V, "rad/s2", "Left wheel acceleration", Deps::On(ACCELERATION)),
        der_theta_r_dot = derivative("der(theta_r_dot)", V + 1, "rad/s2", "Right wheel acceleration", Deps::On(ACCELERATION)),
        der_theta_1_dot = derivative("der(theta_1_dot)", V + 2, "rad/s2", "Shoulder acceleration", Deps::On(ACCELERATION)),
        der_theta_2_dot = derivative("der(theta_2_dot)", V + 3, "rad/s2", "Elbow acceleration", Deps::On(ACCELERATION)),
    }
}

/// The plant map's layout: the 9 states (spec §3.2, in the order of the `der(...)` rows), the
/// torques; the derivatives, the 18 outputs.
static MAP: PlantMap = PlantMap {
    states: &STATES,
    inputs: Vr::tau_l as u32..Vr::tau_2 as u32 + 1,
    derivatives: Vr::der_x_F as u32..Vr::der_theta_2_dot as u32 + 1,
    outputs: Vr::x_E as u32..Vr::constraint_residual as u32 + 1,
};

/// The continuous states, in the order of the `der(...)` rows (spec §3.2).
const STATES: [u32; 9] = [
    Vr::x_F as u32,
    Vr::y_F as u32,
    PHI,
    TH[0],
    TH[1],
    V,
    V + 1,
    V + 2,
    V + 3,
];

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
    fn write_outputs(&self, v: &mut Values) -> mobman_fmi::Result {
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
        _log: &mut mobman_fmi::Logger,
    ) -> mobman_fmi::Result {
        let p = params(v)?;
        let max_step = step::max_step(v, Vr::max_step)?;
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
        v: &mut Values,
        _t: f64,
        _log: &mut mobman_fmi::Logger,
    ) -> mobman_fmi::Result {
        // No output depends on the torques; the states may have been set (Model Exchange).
        self.write_outputs(v)
    }

    fn do_step(
        &mut self,
        v: &mut Values,
        _t: f64,
        h: f64,
        _log: &mut mobman_fmi::Logger,
    ) -> mobman_fmi::Result {
        let tau = V4::from(v.reals::<4>(Vr::tau_l));
        let next = integrator::advance_held(&self.state, h, self.max_step, &tau, &self.params)
            .map_err(|e| step::step_error(e, "plant", h, tau.as_slice()))?;
        self.state = next;
        self.write_outputs(v)
    }

    const N_STATES: usize = 9;

    fn states(&self, x: &mut [f64]) {
        x.copy_from_slice(&self.state_array());
    }

    fn set_states(&mut self, x: &[f64]) -> mobman_fmi::Result {
        self.state = PlantState {
            q: Q::from_column_slice(&x[..5]),
            v_dot: V4::from_column_slice(&x[5..]),
        };
        Ok(())
    }

    fn derivatives(&self, v: &Values, dx: &mut [f64]) -> mobman_fmi::Result {
        let tau = v.reals::<4>(Vr::tau_l);
        let (der, _) = mobman_model::plant::evaluate(&self.state_array(), &tau, &self.params)
            .map_err(|e| Error::refused(format!("the derivatives cannot be computed: {e}")))?;
        dx.copy_from_slice(&der);
        Ok(())
    }

    const PROVIDES_DIRECTIONAL_DERIVATIVE: bool = true;

    /// Exact, by one evaluation of the plant map with dual numbers (forward mode).
    fn directional_derivative(
        &self,
        v: &Values,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> mobman_fmi::Result {
        let tau = v.reals::<4>(Vr::tau_l);
        let params = &self.params;
        MAP.directional_derivative(
            &self.state_array(),
            &tau,
            unknowns,
            knowns,
            dv_known,
            dv_unknown,
            |x, u| {
                let (der, out) = mobman_model::plant::evaluate(
                    x.try_into().expect("the states"),
                    u.try_into().expect("4 torques"),
                    params,
                )?;
                Ok::<_, DynamicsError>(der.into_iter().chain(out).collect())
            },
        )
    }
}

impl Plant {
    fn state_array(&self) -> [f64; 9] {
        let (q, v) = (&self.state.q, &self.state.v_dot);
        std::array::from_fn(|i| if i < 5 { q[i] } else { v[i - 5] })
    }
}

/// The FMU's readme (equations and use), shipped as its documentation.
pub const README: &str = include_str!("../README.md");

mobman_fmi2::export_fmu!(Plant);
mobman_fmi3::export_fmu!(Plant);
