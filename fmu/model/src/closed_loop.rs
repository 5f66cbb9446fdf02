//! The paper's closed loop inside Rust: plan, controller and plant (section 6b).
//!
//! This is the reference the FMUs and the test-bench are checked against, and what the
//! benchmarks time. Communication points are `t_k = k h`; the controller reads the plant at
//! `t_k` and its torques are held over `[t_k, t_k+1)` (spec §2), or, with `continuous`, the
//! control law is evaluated inside the integrator's right-hand side.

use crate::dynamics::DynamicsError;
use crate::integrator::{self, DEFAULT_MAX_STEP};
use crate::planner::Side;
use crate::{Controller, Params, Plan, PlantOutputs, PlantState, Reference, Q, V4};

/// spec §2 initial error of the plant on `q_d(0)`: `(0.02 m, -0.02 m, 0, +2°, -2°)`.
pub fn paper_initial_offset() -> Q {
    let deg = std::f64::consts::PI / 180.0;
    Q::new(0.02, -0.02, 0.0, 2.0 * deg, -2.0 * deg)
}

/// A closed-loop run: who plans, who controls, what the plant is.
#[derive(Debug, Clone)]
pub struct ClosedLoop {
    pub plan: Plan,
    pub controller: Controller,
    /// The plant's true parameters.
    pub plant: Params,
    /// Communication step `h` (s).
    pub h: f64,
    /// Largest integration substep (s).
    pub max_step: f64,
    /// Evaluate the control law inside the integrator instead of sample-and-hold.
    pub continuous: bool,
}

/// One recorded communication point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Record {
    pub t: f64,
    pub state: PlantState,
    pub reference: Reference,
    /// Torques applied from this point on (N m).
    pub tau: V4,
    /// `e = x_d - x` (m).
    pub e: V4,
    pub e_dot: V4,
    pub outputs: PlantOutputs,
}

fn reference_at(plan: &Plan, t: f64, side: Side) -> Reference {
    let (x, x_dot, x_ddot) = plan.reference(t, side);
    Reference { x, x_dot, x_ddot }
}

impl ClosedLoop {
    /// The spec §2 run on `plan` with exact parameters, 1 ms sample and hold.
    pub fn paper(plan: Plan, plant: Params) -> Self {
        ClosedLoop {
            plan,
            controller: Controller::new(plant),
            plant,
            h: 1e-3,
            max_step: DEFAULT_MAX_STEP,
            continuous: false,
        }
    }

    /// The torques the controller gives in plant state `x` at time `t` (with the reference's
    /// one-sided limit `side` where its acceleration jumps).
    pub fn torque(&self, t: f64, x: &PlantState, side: Side) -> (V4, Reference, PlantOutputs) {
        let out = PlantOutputs::new(x, &self.plant);
        let r = reference_at(&self.plan, t, side);
        (self.controller.control(&out.measurement(), &r).tau, r, out)
    }

    /// Runs from `start` over `[0, t_end]`, calling `record` at every communication point
    /// (including both ends).
    pub fn run<F: FnMut(&Record)>(
        &self,
        start: PlantState,
        t_end: f64,
        mut record: F,
    ) -> Result<PlantState, DynamicsError> {
        let n = (t_end / self.h).round() as usize;
        let mut x = start;
        for k in 0..=n {
            let t = k as f64 * self.h;
            let (tau, r, out) = self.torque(t, &x, Side::Right);
            record(&Record {
                t,
                state: x,
                reference: r,
                tau,
                e: r.x - out.x,
                e_dot: r.x_dot - out.x_dot,
                outputs: out,
            });
            if k == n {
                break;
            }
            x = if self.continuous {
                // Inside a step the reference is seen from the step's start: left limits.
                let side = |ti: f64| if ti > t { Side::Left } else { Side::Right };
                integrator::advance(&x, t, self.h, self.max_step, &self.plant, |ti, xi| {
                    self.torque(ti, xi, side(ti)).0
                })?
            } else {
                integrator::advance_held(&x, self.h, self.max_step, &tau, &self.plant)?
            };
        }
        Ok(x)
    }

    /// The spec §2 start: at rest at `q_d(0)` plus [`paper_initial_offset`].
    pub fn paper_start(&self) -> PlantState {
        PlantState::at_rest(self.plan.configuration(0.0) + paper_initial_offset())
    }
}
