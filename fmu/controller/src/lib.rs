//! `mobman_controller`: the model-based controller of Eqs. (23)-(24) as a Co-Simulation FMU
//! (FMI 2.0 and 3.0), with its own parameter estimates: its variable table and its law for the
//! controller role of `mobman_fmu_common::controller`. Direct feedthrough: the torques answer
//! the inputs set at the same communication point.

use mobman_fmi::Deps;
use mobman_fmu_common::rows;
use mobman_fmu_common::{table, vr as pvr, N_PARAMS};
use mobman_model::Controller;

/// Every input: the torques depend on all of them; initially on every parameter (rows 0..15)
/// and input (15..42).
const ALL_INPUTS: &[u32] = &rows::<27>(Vr::x_E as u32);
const ALL_KNOWNS: &[u32] = &rows::<42>(0);
const _: () = assert!(
    Vr::x_E as u32 == 15 && Vr::y_F_ddot_d as u32 == 41,
    "inputs are rows 15..42"
);
const DET_DEPS: &[u32] = &[
    pvr::r,
    pvr::b,
    pvr::l_G,
    pvr::l_1,
    pvr::l_2,
    Vr::theta_2 as u32,
];

mobman_fmu_common::arm_controller! {
    ControllerFmu over Controller {}, table N_PARAMS => table,
    info "mobman_controller", "mobman controller: model-based operational-space control (parameters m_0 ... l_c2 are its estimates)",
    "tau = J1^T (M_bar x_ddot* + V_bar), x_ddot* = x_ddot_d + K_v e_dot + K_p e (Papadopoulos & Poulakakis, Eqs. 23-24)",
    readme include_str!("../README.md");
    parameters {}
    base { "Measured arm base x", "Measured arm base y" }
    pose {}
    rates {
        theta_l_dot = input(0.0, "rad/s", "Measured left wheel rate"),
        theta_r_dot = input(0.0, "rad/s", "Measured right wheel rate"),
    }
    reference {}
    torques {
        tau_l = output("N.m", "Left wheel torque", Deps::On(ALL_INPUTS), Deps::On(ALL_KNOWNS)),
        tau_r = output("N.m", "Right wheel torque", Deps::On(ALL_INPUTS), Deps::On(ALL_KNOWNS)),
    }
    outputs {
        e_x_E = output("m", "Error x_E_d - x_E", Deps::On(&[Vr::x_E as u32, Vr::x_E_d as u32]), Deps::On(&[Vr::x_E as u32, Vr::x_E_d as u32])),
        e_y_E = output("m", "Error y_E_d - y_E", Deps::On(&[Vr::y_E as u32, Vr::y_E_d as u32]), Deps::On(&[Vr::y_E as u32, Vr::y_E_d as u32])),
        e_x_F = output("m", "Error x_F_d - x_F", Deps::On(&[Vr::x_F as u32, Vr::x_F_d as u32]), Deps::On(&[Vr::x_F as u32, Vr::x_F_d as u32])),
        e_y_F = output("m", "Error y_F_d - y_F", Deps::On(&[Vr::y_F as u32, Vr::y_F_d as u32]), Deps::On(&[Vr::y_F as u32, Vr::y_F_d as u32])),
        det_J_a = output("m4", "det J_a of the estimated model (Eq. 12), singularity monitor", Deps::On(&[Vr::theta_2 as u32]), Deps::On(DET_DEPS)),
    }
}
