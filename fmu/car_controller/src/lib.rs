//! `mobman_car_controller`: the look-ahead model-based controller of the car-like platform
//! (spec §8: the paper's Eqs. 22-24 on the output `[E, P]`) as a Co-Simulation FMU (FMI 2.0 and
//! 3.0), with its own parameter estimates: its variable table and its law for the controller
//! role of `mobman_fmu_common::controller`. Direct feedthrough: the torques answer the inputs set
//! at the same communication point.

use mobman_fmi::Deps;
use mobman_fmu_common::rows;
use mobman_fmu_common::{car_table, N_CAR_PARAMS};
use mobman_model::car_control::{CarController, D_LOOK_DEFAULT};
use mobman_model::params::LENGTH_RANGE;

/// Number of inputs: the car plant's 17 measured outputs, 12 reference rows, 3 of `beta_d`.
const N_INPUTS: usize = 32;

/// Every input: the torques depend on all of them; initially on every parameter too.
const ALL_INPUTS: &[u32] = &rows::<N_INPUTS>(Vr::x_E as u32);
const ALL_KNOWNS: &[u32] = &rows::<{ N_INPUTS + 17 }>(0);
const _: () = assert!(
    Vr::x_E as u32 == 17 && Vr::beta_ddot_d as u32 == 17 + N_INPUTS as u32 - 1,
    "parameters are rows 0..17, inputs 17..49"
);
/// `det J = d_look r l_1 l_2 sin(theta_2)`.
const DET_DEPS: &[u32] = &[7, 10, 11, Vr::d_look as u32, Vr::theta_2 as u32];

/// What an error output depends on: the measured and the desired coordinate.
const fn pair(a: Vr, b: Vr) -> Deps {
    Deps::On(match (a, b) {
        (Vr::x_E, _) => &[Vr::x_E as u32, Vr::x_E_d as u32],
        (Vr::y_E, _) => &[Vr::y_E as u32, Vr::y_E_d as u32],
        (Vr::x_F, _) => &[Vr::x_F as u32, Vr::x_F_d as u32],
        _ => &[Vr::y_F as u32, Vr::y_F_d as u32],
    })
}
/// P's error depends on F and beta, measured and desired.
const F: [u32; 4] = [
    Vr::x_F as u32,
    Vr::y_F as u32,
    Vr::x_F_d as u32,
    Vr::y_F_d as u32,
];
const BETA: [u32; 3] = [Vr::phi as u32, Vr::gamma as u32, Vr::beta_d as u32];
const P_DEPS: &[u32] = &[F[0], F[1], BETA[0], BETA[1], F[2], F[3], BETA[2]];
const P_INITIAL: &[u32] = &[
    Vr::d_look as u32,
    F[0],
    F[1],
    BETA[0],
    BETA[1],
    F[2],
    F[3],
    BETA[2],
];

mobman_fmu_common::arm_controller! {
    CarControllerFmu over CarController { d_look }, table N_CAR_PARAMS => car_table,
    info "mobman_car_controller", "mobman car controller: look-ahead model-based control of the car-like platform (parameters m_0 ... l_c2 are its estimates)",
    "tau = M* J^-1 (x_ddot* - J_dot v) + V*, x = [x_E, y_E, x_P, y_P], x_ddot* = x_ddot_d + K_v e_dot + K_p e (Papadopoulos & Poulakakis Eqs. 22-24 on a look-ahead output)",
    readme include_str!("../README.md");
    parameters {
        d_look = bounded_parameter(D_LOOK_DEFAULT, LENGTH_RANGE.0, LENGTH_RANGE.1, "m", "Look-ahead distance: P = F + d_look (cos beta, sin beta), ahead of the front wheel (> 0)"),
    }
    base { "Measured arm base (front wheel) x", "Measured arm base (front wheel) y" }
    pose {
        gamma = input(0.0, "rad", "Measured steering angle"),
    }
    rates {
        phi_dot = input(0.0, "rad/s", "Measured platform rotation rate"),
        omega = input(0.0, "rad/s", "Measured front-wheel rate"),
        gamma_dot = input(0.0, "rad/s", "Measured steering rate"),
    }
    reference {
        beta_d = input(0.0, "rad", "Desired direction of travel of F"),
        beta_dot_d = input(0.0, "rad/s", "Time derivative of beta_d"),
        beta_ddot_d = input(0.0, "rad/s2", "Second time derivative of beta_d"),
    }
    torques {
        tau_w = output("N.m", "Front-wheel drive torque", Deps::On(ALL_INPUTS), Deps::On(ALL_KNOWNS)),
        tau_g = output("N.m", "Steering torque", Deps::On(ALL_INPUTS), Deps::On(ALL_KNOWNS)),
    }
    outputs {
        e_x_E = output("m", "Error x_E_d - x_E (designed)", pair(Vr::x_E, Vr::x_E_d), pair(Vr::x_E, Vr::x_E_d)),
        e_y_E = output("m", "Error y_E_d - y_E (designed)", pair(Vr::y_E, Vr::y_E_d), pair(Vr::y_E, Vr::y_E_d)),
        e_x_P = output("m", "Error x_P_d - x_P of the look-ahead point (designed)", Deps::On(P_DEPS), Deps::On(P_INITIAL)),
        e_y_P = output("m", "Error y_P_d - y_P of the look-ahead point (designed)", Deps::On(P_DEPS), Deps::On(P_INITIAL)),
        e_x_F = output("m", "Error x_F_d - x_F (monitor: internal dynamics, not designed)", pair(Vr::x_F, Vr::x_F_d), pair(Vr::x_F, Vr::x_F_d)),
        e_y_F = output("m", "Error y_F_d - y_F (monitor: internal dynamics, not designed)", pair(Vr::y_F, Vr::y_F_d), pair(Vr::y_F, Vr::y_F_d)),
        det_J = output("m4", "det J = d_look r l_1 l_2 sin(theta_2) of the estimated model, singularity monitor", Deps::On(&[Vr::theta_2 as u32]), Deps::On(DET_DEPS)),
    }
}
