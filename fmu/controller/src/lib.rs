//! `mobman_controller`: the model-based controller of Eqs. (23)-(24) as a Co-Simulation FMU
//! (FMI 2.0 and 3.0), with its own parameter estimates: its variable table and its law for the
//! controller role of `mobman_fmu_common::controller`. Direct feedthrough: the torques answer
//! the inputs set at the same communication point.

use mobman_fmi::{variables, Deps, Result, Values, Variable};
use mobman_fmu_common::rows;
use mobman_fmu_common::{params, table, vr as pvr, N_PARAMS};
use mobman_model::controller::GAIN_RANGE;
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

variables! {
    pub enum Vr = N_PARAMS, pub const ROWS {
        k_p = bounded_parameter(36.0, GAIN_RANGE.0, GAIN_RANGE.1, "1/s2", "Position gain, K_p = k_p I"),
        k_v = bounded_parameter(12.0, GAIN_RANGE.0, GAIN_RANGE.1, "1/s", "Velocity gain, K_v = k_v I"),
        x_E = input(0.0, "m", "Measured end effector x"),
        y_E = input(0.0, "m", "Measured end effector y"),
        x_F = input(0.0, "m", "Measured arm base x"),
        y_F = input(0.0, "m", "Measured arm base y"),
        x_E_dot = input(0.0, "m/s", "Measured end effector x velocity"),
        y_E_dot = input(0.0, "m/s", "Measured end effector y velocity"),
        x_F_dot = input(0.0, "m/s", "Measured arm base x velocity"),
        y_F_dot = input(0.0, "m/s", "Measured arm base y velocity"),
        phi = input(0.0, "rad", "Measured platform heading"),
        theta_1 = input(0.0, "rad", "Measured shoulder angle"),
        theta_2 = input(-0.5, "rad", "Measured elbow angle"),
        theta_l_dot = input(0.0, "rad/s", "Measured left wheel rate"),
        theta_r_dot = input(0.0, "rad/s", "Measured right wheel rate"),
        theta_1_dot = input(0.0, "rad/s", "Measured shoulder rate"),
        theta_2_dot = input(0.0, "rad/s", "Measured elbow rate"),
        x_E_d = input(0.0, "m", "Desired end effector x"),
        y_E_d = input(0.0, "m", "Desired end effector y"),
        x_F_d = input(0.0, "m", "Desired arm base x"),
        y_F_d = input(0.0, "m", "Desired arm base y"),
        x_E_dot_d = input(0.0, "m/s", "Desired end effector x velocity"),
        y_E_dot_d = input(0.0, "m/s", "Desired end effector y velocity"),
        x_F_dot_d = input(0.0, "m/s", "Desired arm base x velocity"),
        y_F_dot_d = input(0.0, "m/s", "Desired arm base y velocity"),
        x_E_ddot_d = input(0.0, "m/s2", "Desired end effector x acceleration"),
        y_E_ddot_d = input(0.0, "m/s2", "Desired end effector y acceleration"),
        x_F_ddot_d = input(0.0, "m/s2", "Desired arm base x acceleration"),
        y_F_ddot_d = input(0.0, "m/s2", "Desired arm base y acceleration"),
        tau_l = output("N.m", "Left wheel torque", Deps::On(ALL_INPUTS), Deps::On(ALL_KNOWNS)),
        tau_r = output("N.m", "Right wheel torque", Deps::On(ALL_INPUTS), Deps::On(ALL_KNOWNS)),
        tau_1 = output("N.m", "Shoulder torque", Deps::On(ALL_INPUTS), Deps::On(ALL_KNOWNS)),
        tau_2 = output("N.m", "Elbow torque", Deps::On(ALL_INPUTS), Deps::On(ALL_KNOWNS)),
        e_x_E = output("m", "Error x_E_d - x_E", Deps::On(&[Vr::x_E as u32, Vr::x_E_d as u32]), Deps::On(&[Vr::x_E as u32, Vr::x_E_d as u32])),
        e_y_E = output("m", "Error y_E_d - y_E", Deps::On(&[Vr::y_E as u32, Vr::y_E_d as u32]), Deps::On(&[Vr::y_E as u32, Vr::y_E_d as u32])),
        e_x_F = output("m", "Error x_F_d - x_F", Deps::On(&[Vr::x_F as u32, Vr::x_F_d as u32]), Deps::On(&[Vr::x_F as u32, Vr::x_F_d as u32])),
        e_y_F = output("m", "Error y_F_d - y_F", Deps::On(&[Vr::y_F as u32, Vr::y_F_d as u32]), Deps::On(&[Vr::y_F as u32, Vr::y_F_d as u32])),
        det_J_a = output("m4", "det J_a of the estimated model (Eq. 12), singularity monitor", Deps::On(&[Vr::theta_2 as u32]), Deps::On(DET_DEPS)),
    }
}

const TABLE: [Variable; N_PARAMS as usize + ROWS.len()] = table(ROWS);

mobman_fmu_common::fmu_info! { "mobman_controller", "mobman controller: model-based operational-space control (parameters m_0 ... l_c2 are its estimates)",
"tau = J1^T (M_bar x_ddot* + V_bar), x_ddot* = x_ddot_d + K_v e_dot + K_p e (Papadopoulos & Poulakakis, Eqs. 23-24)",
include_str!("../README.md") }

/// The law of the table's estimates and gains.
fn law(v: &Values) -> Result<Controller> {
    let p = params(v).map_err(|e| e.context("estimate"))?;
    Ok(Controller {
        k_p: v.real(Vr::k_p),
        k_v: v.real(Vr::k_v),
        ..Controller::new(p)
    })
}

mobman_fmu_common::controller_fmu! {
    ControllerFmu over Controller, info INFO, table TABLE, inputs x_E..=y_F_ddot_d,
    outputs tau_l..=det_J_a, torques 4, law law
}
