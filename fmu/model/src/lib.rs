//! Physics of a differential-drive mobile manipulator (a wheeled platform carrying a two-link
//! planar arm) and of its car-like twin, after Papadopoulos & Poulakakis, *Planning and
//! Model-Based Control for Mobile Manipulators*.
//!
//! This crate is pure: no FMI, no C ABI, no logging. Everything is a function of its arguments;
//! the plant and the controller each hold their own [`Params`] (truth and estimate).
//!
//! | paper | here |
//! |---|---|
//! | Eq. (1), (14): `A(q) q_dot = 0` | [`dynamics::a_matrix`], [`dynamics::constraint_residual`] |
//! | Eq. (2): platform rates | [`diff_drive::platform_jacobian`] |
//! | Eq. (3)-(6): `J_a`, `R`, `J1 = R J_a` | [`diff_drive::j_a`], [`diff_drive::r_matrix`], [`diff_drive::j1`], [`diff_drive::j1_dot`] |
//! | Eq. (5): fixed-base arm Jacobian | [`arm::jacobian`] |
//! | Eq. (8)-(11): `J_b`, `J2` | [`car_like::platform_jacobian`], [`car_like::j_b`], [`car_like::j2`] |
//! | Eq. (12), (13) | [`diff_drive::det_j_a`], [`car_like::det_j_b`] |
//! | Section 3: planner | [`planner::Plan`] |
//! | Eq. (15): `M(q)`, `V(q, q_dot)` | [`dynamics::mass_matrix`], [`dynamics::v_vector`] |
//! | Eq. (17): constraint force | [`dynamics::constraint_force`] |
//! | Eq. (18)-(19): `S(q)` | [`dynamics::s_matrix`], [`dynamics::s_dot`] |
//! | Eq. (20)-(21): `M*`, `V*`, `E* = I` | [`dynamics::m_star`], [`dynamics::v_star`], [`dynamics::forward_dynamics`] ([`spd::cholesky_solve`]) |
//! | spec §8: car-like `A`, `S`, `E`, `M`, `V`, `M*`, `V*` | [`car_dynamics`] |
//! | spec §8: look-ahead output `[E, P]`, its `J`, the controller | [`car_control`] |
//! | spec §8: the car plant's state, its step and outputs | [`car_plant`] |
//! | Eq. (22): `M_bar`, `V_bar` | [`operational::m_bar`], [`operational::v_bar`] |
//! | Eq. (23)-(24), (26) | [`controller::Controller::control`] |
//! | Eq. (25), (27)-(28) | [`controller::error_disturbance`] |
//! | linear-in-parameters form of Eq. (21) and Eq. (2), (8) (identification) | [`identification`] |

pub mod arm;
pub mod car_control;
pub mod car_dynamics;
pub mod car_like;
pub mod car_plant;
pub mod closed_loop;
pub mod controller;
pub mod diff_drive;
pub mod dynamics;
pub mod identification;
pub mod integrator;
pub mod math;
pub mod operational;
pub mod params;
pub mod planner;
pub mod plant;
pub mod spd;

pub use controller::{ControlOutput, Controller, Measurement, Reference};
pub use integrator::PlantState;
pub use params::{ParamError, Params};
pub use planner::{Plan, PlanError, PlanSample, Platform, Scenario, Side};
pub use plant::PlantOutputs;

/// spec names of the generalized coordinates, in the order of [`Q`].
pub const Q_NAMES: [&str; 5] = ["x_F", "y_F", "phi", "theta_1", "theta_2"];

/// Generalized coordinates `q = [x_F, y_F, phi, theta_1, theta_2]` (Eq. 14).
pub type Q = nalgebra::SVector<f64, 5>;
/// Independent velocities `v_dot = [theta_l_dot, theta_r_dot, theta_1_dot, theta_2_dot]` (Eq. 18),
/// or any other 4-vector: torques `tau`, operational coordinates `x = [x_E, y_E, x_F, y_F]`.
pub type V4 = nalgebra::Vector4<f64>;
/// 4x4 matrices: `M*`, `J_a`, `J1`, `M_bar`.
pub type M4 = nalgebra::Matrix4<f64>;
