//! `mobman_car_plant`: the reduced nonholonomic dynamics of the car-like (tricycle) mobile
//! manipulator (spec §8) as a Co-Simulation and Model Exchange FMU (FMI 2.0 and 3.0): its
//! variable table and its model (`mobman_model::car_dynamics`, `car_plant`) for the plant role
//! of `mobman_fmu_common::plant`.

use mobman_fmi::{variables, Deps, Variable};
use mobman_fmu_common::plant::on_state;
use mobman_fmu_common::{car_table, N_CAR_PARAMS};
use mobman_model::integrator::{DEFAULT_MAX_STEP, MIN_MAX_STEP};

// Exact dependencies on the states (Model Exchange) and inputs, by value reference.
const PHI: u32 = Vr::phi as u32;
const GAMMA: u32 = Vr::gamma as u32;
const TH: [u32; 2] = [Vr::theta_1 as u32, Vr::theta_2 as u32];
const V: u32 = Vr::omega as u32;
const TURN: &[u32] = &[GAMMA, V];
const ROLLING: &[u32] = &[PHI, GAMMA, V];
const E_X: &[u32] = &[Vr::x_F as u32, PHI, TH[0], TH[1]];
const E_Y: &[u32] = &[Vr::y_F as u32, PHI, TH[0], TH[1]];
// E's velocity: F's rolling, the heading's turning, the joints (not gamma_dot).
const E_RATE: &[u32] = &[PHI, GAMMA, TH[0], TH[1], V, V + 2, V + 3];
const ENERGY: &[u32] = &[GAMMA, TH[0], TH[1], V, V + 1, V + 2, V + 3];
const TAU: u32 = Vr::tau_w as u32;
const ACCELERATION: &[u32] = &[
    GAMMA,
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
/// The continuous states, in the order of the `der(...)` rows: `q`, then `v`.
const STATES: &[u32] = &[
    Vr::x_F as u32,
    Vr::y_F as u32,
    PHI,
    GAMMA,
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

/// What E's initial position depends on: the arm's lengths and the start pose.
const E_START: &[u32] = &[
    10, // l_1
    11, // l_2
    Vr::x_F_start as u32,
    Vr::y_F_start as u32,
    Vr::phi_start as u32,
    Vr::theta_1_start as u32,
    Vr::theta_2_start as u32,
];
const _: () = assert!(
    Vr::x_F_start as u32 == N_CAR_PARAMS,
    "the car parameters are rows 0..14 (l_1 = 10, l_2 = 11)"
);

variables! {
    pub enum Vr = N_CAR_PARAMS, pub const ROWS {
        // spec §8's plant start: at rest at the car-like plan's q_d(0) plus spec §2's offset
        // (0.02 m, -0.02 m, 0, +2°, -2° on x_F, y_F, phi, theta_1, theta_2), the fork along the
        // first motion: gamma = beta_d(0) - phi_d(0) = -180°. A test checks them against the plan.
        x_F_start = parameter(0.40029294983601593, "m", "Start of x_F (at rest)"),
        y_F_start = parameter(-0.14889241727506783, "m", "Start of y_F (at rest)"),
        phi_start = parameter(2.0943951023931953, "rad", "Start heading (at rest)"),
        gamma_start = parameter(-std::f64::consts::PI, "rad", "Start steering angle (at rest; continuous, never wrapped)"),
        theta_1_start = parameter(-0.4886921905584099, "rad", "Start shoulder angle (at rest)"),
        theta_2_start = parameter(-0.3839724354387566, "rad", "Start elbow angle (at rest)"),
        max_step = bounded_parameter(DEFAULT_MAX_STEP, MIN_MAX_STEP, f64::INFINITY, "s", "Largest internal integration substep (order-6 Runge-Kutta); a step may take at most 100000 substeps"),
        tau_w = input(0.0, "N.m", "Front-wheel drive torque, held over the step"),
        tau_g = input(0.0, "N.m", "Steering torque (platform on fork), held over the step"),
        tau_1 = input(0.0, "N.m", "Shoulder torque, held over the step"),
        tau_2 = input(0.0, "N.m", "Elbow torque, held over the step"),
        x_E = output("m", "End effector x", Deps::On(E_X), Deps::On(E_START)),
        y_E = output("m", "End effector y", Deps::On(E_Y), Deps::On(E_START)),
        x_F = output("m", "Arm base F (front wheel) x (a continuous state)", own(Vr::x_F), Deps::On(&[Vr::x_F_start as u32])),
        y_F = output("m", "Arm base F (front wheel) y (a continuous state)", own(Vr::y_F), Deps::On(&[Vr::y_F_start as u32])),
        x_E_dot = output("m/s", "End effector x velocity", Deps::On(E_RATE), Deps::None),
        y_E_dot = output("m/s", "End effector y velocity", Deps::On(E_RATE), Deps::None),
        x_F_dot = output("m/s", "Arm base x velocity", Deps::On(ROLLING), Deps::None),
        y_F_dot = output("m/s", "Arm base y velocity", Deps::On(ROLLING), Deps::None),
        phi = output("rad", "Platform heading (a continuous state)", own(Vr::phi), Deps::On(&[Vr::phi_start as u32])),
        gamma = output("rad", "Steering angle, continuous, never wrapped (a continuous state)", own(Vr::gamma), Deps::On(&[Vr::gamma_start as u32])),
        theta_1 = output("rad", "Shoulder angle, from the heading (a continuous state)", own(Vr::theta_1), Deps::On(&[Vr::theta_1_start as u32])),
        theta_2 = output("rad", "Elbow angle (a continuous state)", own(Vr::theta_2), Deps::On(&[Vr::theta_2_start as u32])),
        phi_dot = output("rad/s", "Platform rotation rate r omega sin(gamma) / l", Deps::On(TURN), Deps::None),
        omega = output("rad/s", "Front-wheel rate (a continuous state)", own(Vr::omega), Deps::None),
        gamma_dot = output("rad/s", "Steering rate (a continuous state)", own(Vr::gamma_dot), Deps::None),
        theta_1_dot = output("rad/s", "Shoulder rate (a continuous state)", own(Vr::theta_1_dot), Deps::None),
        theta_2_dot = output("rad/s", "Elbow rate (a continuous state)", own(Vr::theta_2_dot), Deps::None),
        kinetic_energy = output("J", "Kinetic energy 1/2 v^T M* v", Deps::On(ENERGY), Deps::None),
        // Both rows of A(q) S(q) v vanish identically: what it shows is rounding.
        constraint_residual = output("m/s", "Nonholonomic constraint residual: the larger of the two rows of A(q) q_dot", Deps::None, Deps::None),
        // Model Exchange: the derivatives of the 10 states, in the state vector's order.
        der_x_F = derivative("der(x_F)", Vr::x_F as u32, "m/s", "Time derivative of x_F", Deps::On(ROLLING)),
        der_y_F = derivative("der(y_F)", Vr::y_F as u32, "m/s", "Time derivative of y_F", Deps::On(ROLLING)),
        der_phi = derivative("der(phi)", PHI, "rad/s", "Time derivative of phi", Deps::On(TURN)),
        der_gamma = derivative("der(gamma)", GAMMA, "rad/s", "Time derivative of gamma", Deps::On(&[V + 1])),
        der_theta_1 = derivative("der(theta_1)", TH[0], "rad/s", "Time derivative of theta_1", Deps::On(&[V + 2])),
        der_theta_2 = derivative("der(theta_2)", TH[1], "rad/s", "Time derivative of theta_2", Deps::On(&[V + 3])),
        der_omega = derivative("der(omega)", V, "rad/s2", "Front-wheel acceleration", Deps::On(ACCELERATION)),
        der_gamma_dot = derivative("der(gamma_dot)", V + 1, "rad/s2", "Steering acceleration", Deps::On(ACCELERATION)),
        der_theta_1_dot = derivative("der(theta_1_dot)", V + 2, "rad/s2", "Shoulder acceleration", Deps::On(ACCELERATION)),
        der_theta_2_dot = derivative("der(theta_2_dot)", V + 3, "rad/s2", "Elbow acceleration", Deps::On(ACCELERATION)),
    }
}

const TABLE: [Variable; N_CAR_PARAMS as usize + ROWS.len()] = car_table(ROWS);

mobman_fmu_common::fmu_info! { "mobman_car_plant", "mobman car plant: car-like (tricycle) mobile manipulator",
"Reduced nonholonomic dynamics M*(gamma, theta) v_dot + V* = tau of the car-like platform (beyond Papadopoulos & Poulakakis, who plan it but give no dynamics)",
include_str!("../README.md") }

mobman_fmu_common::plant_fmu! {
    CarPlant over mobman_model::car_plant::CarLike, info INFO, table TABLE, states STATES,
    start x_F_start, max_step max_step, inputs tau_w..=tau_2,
    derivatives der_x_F..=der_theta_2_dot, outputs x_E..=constraint_residual
}
