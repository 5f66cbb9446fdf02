//! End-effector / platform path planning (section 3) for both platforms.
//!
//! The scenario (spec §2) fixes the paths of E and F and one time law `s(t)` for both. The
//! heading `phi` then follows from the nonholonomic constraint alone (Eq. 1 / Eq. 7):
//! `phi_dot = (-sin(phi) x_F_dot + cos(phi) y_F_dot) / L`, with `L = l_G` or `l` (the third row
//! of Eq. 2 / Eq. 8 written through the wheel rates says the same). Divided by `s_dot` this is an
//! ODE in the path parameter, `dphi/ds = (-sin(phi) x_F'(s) + cos(phi) y_F'(s)) / L`, independent
//! of the time law. It is integrated once on a fine grid of `s` (order-6 Runge-Kutta); a sample
//! at any `t` continues from the grid node below `s(t)` with one exact-length step, so there is
//! no interpolation and no snapping to a grid. `theta_1, theta_2` follow by the arm's inverse
//! kinematics (the elbow branch of the start posture), the actuator rates by inverting `J1`
//! (Eq. 6) or `J2` (Eq. 11).

use crate::car_like::{self, CarGeometry};
use crate::integrator::rk6_step;
use crate::math::{atan2, cos, sin, sin_cos, tan};
use crate::{arm, diff_drive, ParamError, Params, Q, V4};
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};
use std::convert::Infallible;

/// Which platform carries the arm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Platform {
    /// Two driven wheels on a common axle (section 2a); FMU code 1.
    DifferentialDrive,
    /// Tricycle with the steered, driven wheel at F (section 2b); FMU code 2.
    CarLike,
}

impl Platform {
    /// From the trajectory FMU's `platform` integer (1 or 2).
    pub fn from_code(code: i32) -> Option<Self> {
        match code {
            1 => Some(Platform::DifferentialDrive),
            2 => Some(Platform::CarLike),
            _ => None,
        }
    }

    /// The trajectory FMU's `platform` integer.
    pub fn code(self) -> i32 {
        match self {
            Platform::DifferentialDrive => 1,
            Platform::CarLike => 2,
        }
    }
}

/// A planning task: start posture, end points, motion time and the crack (spec §2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub platform: Platform,
    #[serde(rename = "x_E_start")]
    pub x_e_start: f64,
    #[serde(rename = "y_E_start")]
    pub y_e_start: f64,
    pub phi_start: f64,
    pub theta_1_start: f64,
    pub theta_2_start: f64,
    #[serde(rename = "x_E_end")]
    pub x_e_end: f64,
    #[serde(rename = "y_E_end")]
    pub y_e_end: f64,
    #[serde(rename = "x_F_end")]
    pub x_f_end: f64,
    #[serde(rename = "y_F_end")]
    pub y_f_end: f64,
    /// `T` (s).
    pub motion_time: f64,
    /// `A` (m) of the crack `A sin(2 pi k u)`.
    pub crack_amplitude: f64,
    /// `k` of the crack.
    pub crack_waves: f64,
    /// Car-like platform: from F back to the rear axle (m).
    pub l: f64,
}

impl Default for Scenario {
    /// spec §2, differential drive.
    fn default() -> Self {
        let deg = std::f64::consts::PI / 180.0;
        Scenario {
            platform: Platform::DifferentialDrive,
            x_e_start: 0.5,
            y_e_start: 0.5,
            phi_start: 120.0 * deg,
            theta_1_start: -30.0 * deg,
            theta_2_start: -20.0 * deg,
            x_e_end: 2.0,
            y_e_end: -2.0,
            x_f_end: 1.9,
            y_f_end: -1.9,
            motion_time: 6.0,
            crack_amplitude: -0.06,
            crack_waves: 2.0,
            l: 0.5,
        }
    }
}

impl Scenario {
    /// The spec §2 scenario on the given platform.
    pub fn paper(platform: Platform) -> Self {
        Scenario {
            platform,
            ..Self::default()
        }
    }

    fn fields(&self) -> [(&'static str, f64); 13] {
        [
            ("x_E_start", self.x_e_start),
            ("y_E_start", self.y_e_start),
            ("phi_start", self.phi_start),
            ("theta_1_start", self.theta_1_start),
            ("theta_2_start", self.theta_2_start),
            ("x_E_end", self.x_e_end),
            ("y_E_end", self.y_e_end),
            ("x_F_end", self.x_f_end),
            ("y_F_end", self.y_f_end),
            ("motion_time", self.motion_time),
            ("crack_amplitude", self.crack_amplitude),
            ("crack_waves", self.crack_waves),
            ("l", self.l),
        ]
    }

    /// Refuses non-finite values, and `motion_time` or `l` outside [`MOTION_TIME_RANGE`],
    /// [`L_RANGE`].
    pub fn validate(&self) -> Result<(), PlanError> {
        for (field, value) in self.fields() {
            let range = match field {
                "motion_time" => Some(MOTION_TIME_RANGE),
                "l" => Some(L_RANGE),
                _ => None,
            };
            let reason = if !value.is_finite() {
                "is not finite"
            } else if range.is_some_and(|(lo, hi)| !(lo..=hi).contains(&value)) {
                "is outside its physical range"
            } else {
                continue;
            };
            return Err(PlanError::Scenario {
                field,
                value,
                reason,
            });
        }
        Ok(())
    }
}

/// Range of the motion time `T` (s) that [`Scenario::validate`] accepts: from 1 ms (faster
/// makes the reference accelerations absurd) to about 11 days.
pub const MOTION_TIME_RANGE: (f64, f64) = (1e-3, 1e6);
/// Range of the car-like platform's `l` (m), as for every other length.
pub const L_RANGE: (f64, f64) = (crate::params::MIN_LENGTH, crate::params::MAX_LENGTH);

/// Why a plan was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PlanError {
    #[error(transparent)]
    Params(#[from] ParamError),
    #[error("scenario {field} = {} {reason}", ryu::Buffer::new().format(*.value))]
    Scenario {
        field: &'static str,
        value: f64,
        reason: &'static str,
    },
    #[error("the F path is degenerate: {0}")]
    DegeneratePath(&'static str),
    #[error(
        "the plan leaves the arm's reach at t = {t:.4} s: |E - F| = {distance:.6} m outside \
         [{reach_min:.6}, {reach_max:.6}] m"
    )]
    OutOfReach {
        t: f64,
        distance: f64,
        reach_min: f64,
        reach_max: f64,
    },
    #[error(
        "the plan comes too close to the arm singularity (Eq. 12/13) at t = {t:.4} s: \
         |sin theta_2| = {sin_theta_2:.6} < margin {margin} (theta_2 = {theta_2_deg:.3} deg; \
         at 0 or 180 deg the arm is fully stretched or folded: singular)"
    )]
    NearSingularity {
        t: f64,
        sin_theta_2: f64,
        theta_2_deg: f64,
        margin: f64,
    },
}

/// Default margin on `|sin theta_2|` below which a plan is refused: the damped controller is
/// not the paper's law there, and `J_a^-1` grows as `1 / sin(theta_2)`.
pub const SINGULARITY_MARGIN: f64 = 0.1;
/// A time within this of the end of the motion counts as the end (spec §3).
pub const END_TOLERANCE: f64 = 1e-9;
/// Grid of the heading integration in the path parameter `s` (intervals on `[0, 1]`).
const NODES: usize = 2000;

/// The reference and everything planned at one time `t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanSample {
    pub t: f64,
    /// Path parameter `s(t)` in `[0, 1]`.
    pub s: f64,
    /// `x_d = [x_E, y_E, x_F, y_F]` (m), and its first and second time derivatives.
    pub x: V4,
    pub x_dot: V4,
    pub x_ddot: V4,
    /// Planned configuration `[x_F, y_F, phi, theta_1, theta_2]`.
    pub q: Q,
    pub phi_dot: f64,
    /// Planned actuator rates: `[theta_l_dot, theta_r_dot, theta_1_dot, theta_2_dot]` for the
    /// differential drive, `Omega = [theta_1_dot, theta_2_dot, omega c_gamma, omega s_gamma]`
    /// for the car-like platform.
    pub rates: V4,
    pub theta_1_dot: f64,
    pub theta_2_dot: f64,
    /// Wheel rates (differential drive; 0 for the car-like platform).
    pub theta_l_dot: f64,
    pub theta_r_dot: f64,
    /// Front-wheel rate and steering angle in (-90°, 90°] (car-like; 0 for differential drive).
    /// At rest the steering angle is the limit from the adjacent motion.
    pub omega: f64,
    pub gamma: f64,
    /// `det J_a` or `det J_b` along the plan (m^4).
    pub det_j: f64,
}

/// Which one-sided limit to take where the reference acceleration jumps.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    Left,
    Right,
}

/// Heading and unwrapped shoulder angle at one node of the `s` grid.
#[derive(Debug, Clone, Copy)]
struct Node {
    phi: f64,
    theta_1: f64,
}

/// A feasible plan: sample it at any `t` with [`Plan::sample`].
#[derive(Debug, Clone)]
pub struct Plan {
    scenario: Scenario,
    params: Params,
    f0: Vector2<f64>,
    /// `y_F = y_F0 + slope (x_F - x_F0) + curv (x_F - x_F0)^2`.
    slope: f64,
    curv: f64,
    elbow_sign: f64,
    nodes: Vec<Node>,
    min_sin_theta_2: f64,
}

/// Path point, first and second derivatives in `s`.
struct PathPoint {
    x: V4,
    d1: V4,
    d2: V4,
}

/// The reference `(x, x_dot, x_ddot)` at a path point reached with `s_dot`, `s_ddot` (chain
/// rule).
fn along(path: &PathPoint, s_dot: f64, s_ddot: f64) -> (V4, V4, V4) {
    (
        path.x,
        path.d1 * s_dot,
        path.d2 * (s_dot * s_dot) + path.d1 * s_ddot,
    )
}

impl Plan {
    /// Plans `scenario` with the geometry of `params` and the default [`SINGULARITY_MARGIN`].
    pub fn new(scenario: &Scenario, params: &Params) -> Result<Self, PlanError> {
        Self::with_margin(scenario, params, SINGULARITY_MARGIN)
    }

    /// Plans with a given margin on `|sin theta_2|` (0 checks the reach only).
    pub fn with_margin(
        scenario: &Scenario,
        params: &Params,
        margin: f64,
    ) -> Result<Self, PlanError> {
        params.validate()?;
        scenario.validate()?;
        let sc = *scenario;
        // The start posture is given in angles: check its margin from them, before the
        // inverse kinematics of a fully stretched arm rounds it out of reach (issue 8).
        if sin(sc.theta_2_start).abs() < margin {
            return Err(PlanError::NearSingularity {
                t: 0.0,
                sin_theta_2: sin(sc.theta_2_start).abs(),
                theta_2_deg: sc.theta_2_start.to_degrees(),
                margin,
            });
        }
        let tip = arm::tip(sc.theta_1_start, sc.theta_2_start, params.l_1, params.l_2);
        let e0 = Vector2::new(sc.x_e_start, sc.y_e_start);
        let f0 = e0 - diff_drive::rot(sc.phi_start) * tip;
        let dx = sc.x_f_end - f0.x;
        let cos_phi = cos(sc.phi_start);
        if cos_phi.abs() < 1e-9 {
            return Err(PlanError::DegeneratePath(
                "the start heading is vertical, so no parabola y_F(x_F) is tangent to it",
            ));
        }
        if dx.abs() < 1e-9 {
            return Err(PlanError::DegeneratePath("x_F_end equals the start x_F"));
        }
        let slope = tan(sc.phi_start);
        let curv = (sc.y_f_end - f0.y - slope * dx) / (dx * dx);
        let mut plan = Plan {
            scenario: sc,
            params: *params,
            f0,
            slope,
            curv,
            elbow_sign: if sc.theta_2_start < 0.0 { -1.0 } else { 1.0 },
            nodes: Vec::with_capacity(NODES + 1),
            min_sin_theta_2: f64::INFINITY,
        };
        plan.integrate_nodes(margin)?;
        Ok(plan)
    }

    /// The scenario planned.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// Start of F that the posture implies (spec §2).
    pub fn f_start(&self) -> Vector2<f64> {
        self.f0
    }

    /// `[c0, c1, c2]` of `y_F = c0 + c1 x_F + c2 x_F^2` (spec §2).
    pub fn f_path_coefficients(&self) -> [f64; 3] {
        let (x0, y0) = (self.f0.x, self.f0.y);
        [
            y0 - self.slope * x0 + self.curv * x0 * x0,
            self.slope - 2.0 * self.curv * x0,
            self.curv,
        ]
    }

    /// The direction of travel `beta_d` of the planned F path (the car-like reference of spec
    /// §8) with its first two time derivatives: `atan2(dy_F/ds, dx_F/ds)` at `s(t)`, the way the
    /// path is traversed (so at rest it is the limit of the adjacent motion). In closed form from
    /// `y_F = y_F0 + slope u + curv u^2`, `u = x_F - x_F0`: with `k = dy_F/dx_F`,
    /// `beta_dot = k_dot / (1 + k^2)` and `beta_ddot = k_ddot / (1 + k^2) - 2 k k_dot^2 / (1 + k^2)^2`.
    pub fn beta(&self, t: f64) -> (f64, f64, f64) {
        let (s, s_dot, s_ddot) = self.time_law(t);
        let dx = self.scenario.x_f_end - self.f0.x;
        let k = self.slope + 2.0 * self.curv * dx * s;
        let (k_dot, k_ddot) = (2.0 * self.curv * dx * s_dot, 2.0 * self.curv * dx * s_ddot);
        let q = 1.0 + k * k;
        (
            atan2(k * dx, dx),
            k_dot / q,
            k_ddot / q - 2.0 * k * k_dot * k_dot / (q * q),
        )
    }

    /// Smallest `|sin theta_2|` on the grid of the plan.
    pub fn min_sin_theta_2(&self) -> f64 {
        self.min_sin_theta_2
    }

    /// The time law `s(t) = 3 tau^2 - 2 tau^3`, `tau = t / T`, with `s_dot`, `s_ddot`; at rest
    /// before 0 and from `T - END_TOLERANCE` on; at `t = 0` the acceleration is its right limit.
    pub fn time_law(&self, t: f64) -> (f64, f64, f64) {
        self.time_law_side(t, Side::Right)
    }

    /// [`Plan::time_law`] with the one-sided limit `side` at the two instants where the
    /// acceleration jumps (`t = 0` and `t = T`).
    pub fn time_law_side(&self, t: f64, side: Side) -> (f64, f64, f64) {
        let tt = self.scenario.motion_time;
        let at_end = (t - tt).abs() <= END_TOLERANCE;
        match side {
            Side::Left if t <= 0.0 => return (0.0, 0.0, 0.0),
            Side::Left if at_end => return (1.0, 0.0, -6.0 / (tt * tt)),
            _ if t < 0.0 => return (0.0, 0.0, 0.0),
            _ if t >= tt - END_TOLERANCE => return (1.0, 0.0, 0.0),
            _ => {}
        }
        let u = t / tt;
        (
            u * u * (3.0 - 2.0 * u),
            6.0 * u * (1.0 - u) / tt,
            (6.0 - 12.0 * u) / (tt * tt),
        )
    }

    /// Inverse of the time law on `[0, T]` (for error reports).
    fn time_of(&self, s: f64) -> f64 {
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if mid * mid * (3.0 - 2.0 * mid) < s {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi) * self.scenario.motion_time
    }

    fn path(&self, s: f64) -> PathPoint {
        let sc = &self.scenario;
        let (dxe, dye) = (sc.x_e_end - sc.x_e_start, sc.y_e_end - sc.y_e_start);
        let w = std::f64::consts::TAU * sc.crack_waves;
        let (sw, cw) = sin_cos(w * s);
        let a = sc.crack_amplitude;
        let dxf = sc.x_f_end - self.f0.x;
        let u = dxf * s;
        let xe = V4::new(
            sc.x_e_start + dxe * s,
            sc.y_e_start + dye * s + a * sw,
            0.0,
            0.0,
        );
        let xe1 = V4::new(dxe, dye + a * w * cw, 0.0, 0.0);
        let xe2 = V4::new(0.0, -a * w * w * sw, 0.0, 0.0);
        let xf = V4::new(
            0.0,
            0.0,
            self.f0.x + u,
            self.f0.y + self.slope * u + self.curv * u * u,
        );
        let xf1 = V4::new(0.0, 0.0, dxf, (self.slope + 2.0 * self.curv * u) * dxf);
        let xf2 = V4::new(0.0, 0.0, 0.0, 2.0 * self.curv * dxf * dxf);
        PathPoint {
            x: xe + xf,
            d1: xe1 + xf1,
            d2: xe2 + xf2,
        }
    }

    fn lever(&self) -> f64 {
        match self.scenario.platform {
            Platform::DifferentialDrive => self.params.l_g,
            Platform::CarLike => self.scenario.l,
        }
    }

    /// `dphi/ds` from the constraint of Eq. (1) / Eq. (7).
    fn dphi_ds(&self, s: f64, phi: f64) -> f64 {
        // Only F's tangent enters: [dx, (slope + 2 curv u) dx] with u = dx s.
        let dx = self.scenario.x_f_end - self.f0.x;
        let dy = (self.slope + 2.0 * self.curv * dx * s) * dx;
        let (sp, cp) = sin_cos(phi);
        (-sp * dx + cp * dy) / self.lever()
    }

    fn phi_step(&self, phi: f64, s: f64, ds: f64) -> f64 {
        let r: Result<f64, Infallible> =
            rk6_step(&phi, s, ds, &mut |si, ph: &f64| Ok(self.dphi_ds(si, *ph)));
        match r {
            Ok(v) => v,
        }
    }

    /// Arm angles at `s` for heading `phi`; `clamp` projects an out-of-reach tip onto the reach
    /// (only between grid nodes of a plan checked with margin 0 can that happen).
    fn arm_angles(
        &self,
        s: f64,
        phi: f64,
        theta_1_near: f64,
        clamp: bool,
    ) -> Result<(f64, f64), arm::OutOfReach> {
        let x = self.path(s).x;
        let rel = Vector2::new(x[0] - x[2], x[1] - x[3]);
        let p = diff_drive::rot(phi).transpose() * rel;
        let (l_1, l_2) = (self.params.l_1, self.params.l_2);
        arm::inverse(p, l_1, l_2, self.elbow_sign, theta_1_near).or_else(|err| {
            if clamp {
                let d = err.distance.clamp(err.reach.0, err.reach.1).max(1e-12);
                let p = p * (d / err.distance.max(1e-300));
                arm::inverse(p * (1.0 - 1e-15), l_1, l_2, self.elbow_sign, theta_1_near)
            } else {
                Err(err)
            }
        })
    }

    /// Checks one point; `Err` carries the violation (without a time yet).
    fn check(&self, s: f64, phi: f64, th1_near: f64, margin: f64) -> Result<(f64, f64), PlanError> {
        let (th1, th2) =
            self.arm_angles(s, phi, th1_near, false)
                .map_err(|o| PlanError::OutOfReach {
                    t: 0.0,
                    distance: o.distance,
                    reach_min: o.reach.0,
                    reach_max: o.reach.1,
                })?;
        if sin(th2).abs() < margin {
            return Err(PlanError::NearSingularity {
                t: 0.0,
                sin_theta_2: sin(th2).abs(),
                theta_2_deg: th2.to_degrees(),
                margin,
            });
        }
        Ok((th1, th2))
    }

    fn integrate_nodes(&mut self, margin: f64) -> Result<(), PlanError> {
        let ds = 1.0 / NODES as f64;
        let mut phi = self.scenario.phi_start;
        let mut th1 = self.scenario.theta_1_start;
        for i in 0..=NODES {
            let s = i as f64 * ds;
            match self.check(s, phi, th1, margin) {
                Ok((t1, t2)) => {
                    th1 = t1;
                    self.min_sin_theta_2 = self.min_sin_theta_2.min(sin(t2).abs());
                }
                Err(err) => return Err(self.locate(err, i, ds, th1, margin)),
            }
            self.nodes.push(Node { phi, theta_1: th1 });
            if i < NODES {
                phi = self.phi_step(phi, s, ds);
            }
        }
        Ok(())
    }

    /// Refines where the first violation happens between node `i - 1` and node `i` (bisection
    /// in `s`) and stamps the error with its time.
    fn locate(&self, err: PlanError, i: usize, ds: f64, th1: f64, margin: f64) -> PlanError {
        if i == 0 {
            return stamp(err, 0.0);
        }
        let s0 = (i - 1) as f64 * ds;
        let phi0 = self.nodes[i - 1].phi;
        let (mut lo, mut hi, mut worst) = (0.0, ds, err);
        for _ in 0..50 {
            let mid = 0.5 * (lo + hi);
            let phi = self.phi_step(phi0, s0, mid);
            match self.check(s0 + mid, phi, th1, margin) {
                Ok(_) => lo = mid,
                Err(e) => {
                    hi = mid;
                    worst = e;
                }
            }
        }
        stamp(worst, self.time_of(s0 + hi))
    }

    /// Only the reference `(x_d, x_dot_d, x_ddot_d)` at `t`, in closed form (what a controller
    /// needs; [`Plan::sample`] adds the configuration and rates, which cost an integration step).
    pub fn reference(&self, t: f64, side: Side) -> (V4, V4, V4) {
        let (s, s_dot, s_ddot) = self.time_law_side(t, side);
        along(&self.path(s), s_dot, s_ddot)
    }

    /// Everything planned at time `t` (any `t`; at rest before 0 and after the motion).
    pub fn sample(&self, t: f64) -> PlanSample {
        self.sample_side(t, Side::Right)
    }

    /// [`Plan::sample`] with the one-sided acceleration `side` at `t = 0` and `t = T`: an
    /// integrator step that ends at `T` must see the left limit there.
    pub fn sample_side(&self, t: f64, side: Side) -> PlanSample {
        let (s, s_dot, s_ddot) = self.time_law_side(t, side);
        let path = self.path(s);
        let (_, x_dot, x_ddot) = along(&path, s_dot, s_ddot);
        let ds = 1.0 / NODES as f64;
        let i = ((s / ds).floor() as usize).min(NODES);
        let node = self.nodes[i];
        let phi = self.phi_step(node.phi, i as f64 * ds, s - i as f64 * ds);
        let (th1, th2) = self
            .arm_angles(s, phi, node.theta_1, true)
            .unwrap_or_default();
        let q = Q::new(path.x[2], path.x[3], phi, th1, th2);
        let mut out = PlanSample {
            t,
            s,
            x: path.x,
            x_dot,
            x_ddot,
            q,
            phi_dot: self.dphi_ds(s, phi) * s_dot,
            rates: V4::zeros(),
            theta_1_dot: 0.0,
            theta_2_dot: 0.0,
            theta_l_dot: 0.0,
            theta_r_dot: 0.0,
            omega: 0.0,
            gamma: 0.0,
            det_j: 0.0,
        };
        let p = &self.params;
        match self.scenario.platform {
            Platform::DifferentialDrive => {
                // J1 is invertible on a feasible plan (|sin theta_2| >= margin, l_G > 0).
                let rates_per_s = diff_drive::j1(&q, p)
                    .lu()
                    .solve(&path.d1)
                    .unwrap_or_default();
                out.rates = rates_per_s * s_dot;
                out.theta_l_dot = out.rates[0];
                out.theta_r_dot = out.rates[1];
                out.theta_1_dot = out.rates[2];
                out.theta_2_dot = out.rates[3];
                out.det_j = diff_drive::det_j_a(th2, p);
            }
            Platform::CarLike => {
                let g = self.car_geometry();
                let rates_per_s = car_like::j2(&q, &g)
                    .lu()
                    .solve(&path.d1)
                    .unwrap_or_default();
                out.rates = rates_per_s * s_dot;
                out.theta_1_dot = out.rates[0];
                out.theta_2_dot = out.rates[1];
                // The steering angle from the direction of motion (s_dot >= 0), so that at rest
                // it is the limit of the adjacent motion.
                let (omega_per_s, gamma) =
                    car_like::wheel_from_components(rates_per_s[2], rates_per_s[3])
                        .unwrap_or((0.0, 0.0));
                out.omega = omega_per_s * s_dot;
                out.gamma = gamma;
                out.det_j = car_like::det_j_b(th2, &g);
            }
        }
        out
    }

    /// The car-like geometry of this plan (`r`, `l_1`, `l_2` of the params, `l` of the scenario).
    pub fn car_geometry(&self) -> CarGeometry {
        CarGeometry::new(&self.params, self.scenario.l)
    }

    /// The planned configuration at `t` (the plant's start is `configuration(0)` plus an error).
    pub fn configuration(&self, t: f64) -> Q {
        self.sample(t).q
    }
}

fn stamp(err: PlanError, t: f64) -> PlanError {
    match err {
        PlanError::OutOfReach {
            distance,
            reach_min,
            reach_max,
            ..
        } => PlanError::OutOfReach {
            t,
            distance,
            reach_min,
            reach_max,
        },
        PlanError::NearSingularity {
            sin_theta_2,
            theta_2_deg,
            margin,
            ..
        } => PlanError::NearSingularity {
            t,
            sin_theta_2,
            theta_2_deg,
            margin,
        },
        other => other,
    }
}
