//! What the plant shows of its state (SPEC §3, `mobman_plant` outputs).

use crate::controller::Measurement;
use crate::{diff_drive, dynamics, Params, PlantState, V4};

/// Every output of the plant, computed from its state and true parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantOutputs {
    /// `[x_E, y_E, x_F, y_F]` (m).
    pub x: V4,
    /// `[x_E_dot, y_E_dot, x_F_dot, y_F_dot]` (m/s), `J1 v_dot`.
    pub x_dot: V4,
    pub phi: f64,
    pub theta_1: f64,
    pub theta_2: f64,
    pub phi_dot: f64,
    /// `[theta_l_dot, theta_r_dot, theta_1_dot, theta_2_dot]` (rad/s).
    pub v_dot: V4,
    /// `1/2 v_dot^T M* v_dot` (J).
    pub kinetic_energy: f64,
    /// `A(q) q_dot` (m/s).
    pub constraint_residual: f64,
}

impl PlantOutputs {
    pub fn new(x: &PlantState, p: &Params) -> Self {
        let q = &x.q;
        let q_dot = dynamics::s_matrix(q, p) * x.v_dot;
        PlantOutputs {
            x: diff_drive::forward_kinematics(q, p),
            x_dot: diff_drive::j1(q, p) * x.v_dot,
            phi: q[2],
            theta_1: q[3],
            theta_2: q[4],
            phi_dot: q_dot[2],
            v_dot: x.v_dot,
            kinetic_energy: dynamics::kinetic_energy(q, &x.v_dot, p),
            constraint_residual: dynamics::constraint_residual(q, &q_dot, p),
        }
    }

    /// Whether every output is a finite number. A state can be finite while an output
    /// overflows (the kinetic energy of rates beyond 1e154 rad/s), so the plant checks both.
    pub fn is_finite(&self) -> bool {
        let scalars = [
            self.phi,
            self.theta_1,
            self.theta_2,
            self.phi_dot,
            self.kinetic_energy,
            self.constraint_residual,
        ];
        self.x
            .iter()
            .chain(self.x_dot.iter())
            .chain(self.v_dot.iter())
            .chain(scalars.iter())
            .all(|v| v.is_finite())
    }

    /// The part of the outputs the controller reads.
    pub fn measurement(&self) -> Measurement {
        Measurement {
            x: self.x,
            x_dot: self.x_dot,
            phi: self.phi,
            theta_1: self.theta_1,
            theta_2: self.theta_2,
            v_dot: self.v_dot,
        }
    }
}
