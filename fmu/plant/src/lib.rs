//! `mobman_plant`: the reduced nonholonomic dynamics of the differential-drive mobile
//! manipulator (Eq. 21) as a Co-Simulation and Model Exchange FMU (FMI 2.0 and 3.0): its
//! variable table and its model for the plant role of `mobman_fmu_common::plant`.

use mobman_fmi::{variables, Deps, Variable};
use mobman_fmu_common::plant::on_state;
use mobman_fmu_common::{table, vr as pvr, N_PARAMS};
use mobman_model::integrator::{DEFAULT_MAX_STEP, MIN_MAX_STEP};

// Exact dependencies on the states (Model Exchange) and inputs, by value reference.
const V: u32 = Vr::theta_l_dot as u32;
const PHI: u32 = Vr::phi as u32;
const TH: [u32; 2] = [Vr::theta_1 as u32, Vr::theta_2 as u32];
const WHEELS: &[u32] = &[V, V + 1];
const HEADING_AND_WHEELS: &[u32] = &[PHI, V, V + 1];
const ARM_AND_RATES: &[u32] = &[TH[0], TH[1], V, V + 1, V + 2, V + 3];
const POSE_AND_RATES: &[u32] = &[PHI, TH[0], TH[1], V, V + 1, V + 2, V + 3];
const TAU: u32 = Vr::tau_l as u32;
const ACCELERATION: &[u32] = &[
    TH[0],
    TH[1],
    V,
    V + 1,
    V + 2,
    V + 3,
    TAU,
    TAU + 1,
    TAU + 2,
    TAU + 3,
];
/// The continuous states, in the order of the `der(...)` rows: `q`, then `v_dot`.
const STATES: &[u32] = &[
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
const fn own(vr: Vr) -> Deps {
    on_state(STATES, vr as u32)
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

const TABLE: [Variable; N_PARAMS as usize + ROWS.len()] = table(ROWS);

mobman_fmu_common::fmu_info! { "mobman_plant", "mobman plant: differential-drive mobile manipulator",
"Reduced nonholonomic dynamics M* v_ddot + V* = tau (Papadopoulos & Poulakakis, Eq. 21)",
include_str!("../README.md") }

mobman_fmu_common::plant_fmu! {
    Plant over mobman_model::plant::DiffDrive, info INFO, table TABLE, states STATES,
    start x_F_start, max_step max_step, inputs tau_l..=tau_2,
    derivatives der_x_F..=der_theta_2_dot, outputs x_E..=constraint_residual
}
