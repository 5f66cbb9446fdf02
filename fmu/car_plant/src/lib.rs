//! `mobman_car_plant`: the reduced nonholonomic dynamics of the car-like (tricycle) mobile
//! manipulator (spec §8) as a Co-Simulation and Model Exchange FMU (FMI 2.0 and 3.0): its
//! variable table and its model (`mobman_model::car_dynamics`, `car_plant`) for the plant role
//! of `mobman_fmu_common::plant`.

use mobman_fmi::Deps;
use mobman_fmu_common::plant::on_state;
use mobman_fmu_common::{car_table, cat, rows, N_CAR_PARAMS};

// Exact dependencies on the states (Model Exchange) and inputs, by value reference.
const PHI: u32 = Vr::phi as u32;
const GAMMA: u32 = Vr::gamma as u32;
const TH: [u32; 2] = [Vr::theta_1 as u32, Vr::theta_2 as u32];
const V: u32 = Vr::omega as u32;
const PHI_RATE: &[u32] = &[GAMMA, V];
const F_RATE: &[u32] = &[PHI, GAMMA, V];
const E_X: &[u32] = &[Vr::x_F as u32, PHI, TH[0], TH[1]];
const E_Y: &[u32] = &[Vr::y_F as u32, PHI, TH[0], TH[1]];
// E's velocity: F's rolling, the heading's turning, the joints (not gamma_dot).
const E_RATE: &[u32] = &[PHI, GAMMA, TH[0], TH[1], V, V + 2, V + 3];
const ENERGY: &[u32] = &[GAMMA, TH[0], TH[1], V, V + 1, V + 2, V + 3];
const TAU: u32 = Vr::tau_w as u32;
const ACCELERATION: &[u32] = &cat::<11>(&[&[GAMMA], &TH, &rows::<4>(V), &rows::<4>(TAU)]);
/// The continuous states, in the order of the `der(...)` rows: `q`, then `v`.
const STATES: &[u32] = &cat::<10>(&[
    &[Vr::x_F as u32, Vr::y_F as u32, PHI, GAMMA],
    &TH,
    &rows::<4>(V),
]);
const fn own(vr: Vr) -> Deps {
    on_state(STATES, vr as u32)
}

const _: () = assert!(
    Vr::x_F_start as u32 == N_CAR_PARAMS,
    "the car parameters are rows 0..14 (l_1 = 10, l_2 = 11)"
);

// spec §8's plant start: at rest at the car-like plan's q_d(0) plus spec §2's offset (0.02 m,
// -0.02 m, 0, +2°, -2° on x_F, y_F, phi, theta_1, theta_2), the fork along the first motion:
// gamma = beta_d(0) - phi_d(0) = -180°. A test checks them against the plan.
mobman_fmu_common::arm_plant! {
    CarPlant over mobman_model::car_plant::CarLike, lengths [10, 11], table N_CAR_PARAMS => car_table,
    info "mobman_car_plant", "mobman car plant: car-like (tricycle) mobile manipulator",
    "Reduced nonholonomic dynamics M*(gamma, theta) v_dot + V* = tau of the car-like platform (beyond Papadopoulos & Poulakakis, who plan it but give no dynamics)",
    readme include_str!("../README.md");
    start {
        gamma_start = parameter(-std::f64::consts::PI, "rad", "Start steering angle (at rest; continuous, never wrapped)"),
    }
    inputs {
        tau_w = input(0.0, "N.m", "Front-wheel drive torque, held over the step"),
        tau_g = input(0.0, "N.m", "Steering torque (platform on fork), held over the step"),
    }
    base { "Arm base F (front wheel) x (a continuous state)", "Arm base F (front wheel) y (a continuous state)" }
    pose {
        gamma = output("rad", "Steering angle, continuous, never wrapped (a continuous state)", own(Vr::gamma), Deps::On(&[Vr::gamma_start as u32])),
    }
    rates {
        phi_dot = output("rad/s", "Platform rotation rate r omega sin(gamma) / l", Deps::On(PHI_RATE), Deps::None),
        omega = output("rad/s", "Front-wheel rate (a continuous state)", own(Vr::omega), Deps::None),
        gamma_dot = output("rad/s", "Steering rate (a continuous state)", own(Vr::gamma_dot), Deps::None),
    }
    monitors { "Kinetic energy 1/2 v^T M* v", "Nonholonomic constraint residual: the larger of the two rows of A(q) q_dot" }
    derivatives {
        der_gamma = derivative("der(gamma)", GAMMA, "rad/s", "Time derivative of gamma", Deps::On(&[V + 1])),
    }
    accelerations {
        der_omega = derivative("der(omega)", V, "rad/s2", "Front-wheel acceleration", Deps::On(ACCELERATION)),
        der_gamma_dot = derivative("der(gamma_dot)", V + 1, "rad/s2", "Steering acceleration", Deps::On(ACCELERATION)),
    }
}
