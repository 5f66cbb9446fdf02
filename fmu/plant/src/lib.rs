//! `mobman_plant`: the reduced nonholonomic dynamics of the differential-drive mobile
//! manipulator (Eq. 21) as a Co-Simulation and Model Exchange FMU (FMI 2.0 and 3.0): its
//! variable table and its model for the plant role of `mobman_fmu_common::plant`.

use mobman_fmi::Deps;
use mobman_fmu_common::plant::on_state;
use mobman_fmu_common::{cat, rows, table, vr as pvr, N_PARAMS};

// Exact dependencies on the states (Model Exchange) and inputs, by value reference.
const V: u32 = Vr::theta_l_dot as u32;
const PHI: u32 = Vr::phi as u32;
const TH: [u32; 2] = [Vr::theta_1 as u32, Vr::theta_2 as u32];
const PHI_RATE: &[u32] = &[V, V + 1];
const F_RATE: &[u32] = &[PHI, V, V + 1];
const ENERGY: &[u32] = &[TH[0], TH[1], V, V + 1, V + 2, V + 3];
const E_X: &[u32] = &[Vr::x_F as u32, PHI, TH[0], TH[1]];
const E_Y: &[u32] = &[Vr::y_F as u32, PHI, TH[0], TH[1]];
const E_RATE: &[u32] = &[PHI, TH[0], TH[1], V, V + 1, V + 2, V + 3];
const TAU: u32 = Vr::tau_l as u32;
const ACCELERATION: &[u32] = &cat::<10>(&[&TH, &rows::<4>(V), &rows::<4>(TAU)]);
/// The continuous states, in the order of the `der(...)` rows: `q`, then `v_dot`.
const STATES: &[u32] = &cat::<9>(&[&[Vr::x_F as u32, Vr::y_F as u32, PHI], &TH, &rows::<4>(V)]);
const fn own(vr: Vr) -> Deps {
    on_state(STATES, vr as u32)
}

// spec §2's plant start: at rest at q_d(0) + (0.02 m, -0.02 m, 0, +2°, -2°), with q_d(0) the
// trajectory's plan (its inverse kinematics); a test checks them bit for bit.
mobman_fmu_common::arm_plant! {
    Plant over mobman_model::plant::DiffDrive, lengths [pvr::l_1, pvr::l_2], table N_PARAMS => table,
    info "mobman_plant", "mobman plant: differential-drive mobile manipulator",
    "Reduced nonholonomic dynamics M* v_ddot + V* = tau (Papadopoulos & Poulakakis, Eq. 21)",
    readme include_str!("../README.md");
    start {}
    inputs {
        tau_l = input(0.0, "N.m", "Left wheel torque, held over the step"),
        tau_r = input(0.0, "N.m", "Right wheel torque, held over the step"),
    }
    base { "Arm base F x (a continuous state)", "Arm base F y (a continuous state)" }
    pose {}
    rates {
        phi_dot = output("rad/s", "Platform rotation rate", Deps::On(PHI_RATE), Deps::None),
        theta_l_dot = output("rad/s", "Left wheel rate (a continuous state)", own(Vr::theta_l_dot), Deps::None),
        theta_r_dot = output("rad/s", "Right wheel rate (a continuous state)", own(Vr::theta_r_dot), Deps::None),
    }
    monitors { "Kinetic energy 1/2 v_dot^T M* v_dot", "Nonholonomic constraint residual A(q) q_dot" }
    derivatives {}
    accelerations {
        der_theta_l_dot = derivative("der(theta_l_dot)", V, "rad/s2", "Left wheel acceleration", Deps::On(ACCELERATION)),
        der_theta_r_dot = derivative("der(theta_r_dot)", V + 1, "rad/s2", "Right wheel acceleration", Deps::On(ACCELERATION)),
    }
}
