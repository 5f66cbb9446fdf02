//! The model-based controller of section 5 (Eqs. 23-24, and Eq. 26 with estimates).
//!
//! `tau = J1^T (M_bar x_ddot* + V_bar)` with `x_ddot* = x_ddot_d + K_v e_dot + K_p e`. Since
//! `J1^T M_bar = M* J1^-1` and `J1^T V_bar = V* - M* J1^-1 J1_dot v_dot`, the law is evaluated as
//! `tau = M* J1^-1 (x_ddot* - J1_dot v_dot) + V*`: one 4x4 solve, no inverse of `M*`, and the
//! same value (a test checks it against the `M_bar`, `V_bar` form).

use crate::arm::LinkAngles;
use crate::math::{c, sin, Real};
use crate::{diff_drive, dynamics, operational, ParamError, Params, M4, Q, V4};
use nalgebra::{Matrix4, Vector4};
use serde::{Deserialize, Serialize};

/// What the controller measures of the plant (spec §3: the controller's measurement inputs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Measurement<T: Real = f64> {
    /// Operational coordinates `[x_E, y_E, x_F, y_F]` (m).
    pub x: Vector4<T>,
    /// Their rates (m/s).
    pub x_dot: Vector4<T>,
    /// Platform heading (rad).
    pub phi: T,
    /// Shoulder angle (rad).
    pub theta_1: T,
    /// Elbow angle (rad).
    pub theta_2: T,
    /// Actuator rates `[theta_l_dot, theta_r_dot, theta_1_dot, theta_2_dot]` (rad/s).
    pub v_dot: Vector4<T>,
}

/// The reference the planner gives: `x_d`, `x_dot_d`, `x_ddot_d`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Reference<T: Real = f64> {
    pub x: Vector4<T>,
    pub x_dot: Vector4<T>,
    pub x_ddot: Vector4<T>,
}

/// What one evaluation of the control law gives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlOutput<T: Real = f64> {
    /// `[tau_l, tau_r, tau_1, tau_2]` (N m).
    pub tau: Vector4<T>,
    /// Position error `e = x_d - x` (m).
    pub e: Vector4<T>,
    /// `det J_a` of the estimated model at the measured elbow angle (Eq. 12, m^4).
    pub det_j_a: T,
    /// True when `|sin theta_2|` was below the damping threshold (damped inverse used).
    pub damped: bool,
}

/// The controller's 27 inputs in spec §3's order (`x_E ... y_F_dot`, `phi theta_1 theta_2`,
/// `theta_l_dot ... theta_2_dot`, then the reference `x_E_d ... y_F_ddot_d`) as the law's
/// measurement and reference, for any scalar.
pub fn split_inputs<T: Real>(u: &[T; 27]) -> (Measurement<T>, Reference<T>) {
    let v4 = |k: usize| Vector4::new(u[k], u[k + 1], u[k + 2], u[k + 3]);
    let m = Measurement {
        x: v4(0),
        x_dot: v4(4),
        phi: u[8],
        theta_1: u[9],
        theta_2: u[10],
        v_dot: v4(11),
    };
    let r = Reference {
        x: v4(15),
        x_dot: v4(19),
        x_ddot: v4(23),
    };
    (m, r)
}

/// Why a controller configuration was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ControllerError {
    #[error(transparent)]
    Params(#[from] ParamError),
    #[error("controller setting {field} = {} is out of range ({reason})", ryu::Buffer::new().format(*.value))]
    Setting {
        field: &'static str,
        value: f64,
        reason: &'static str,
    },
}

/// The model-based controller with its own estimates of the model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Controller {
    /// The controller's estimates (the plant's truth lives elsewhere).
    pub params: Params,
    /// Position gain `k_p` (1/s^2), `K_p = k_p I`.
    pub k_p: f64,
    /// Velocity gain `k_v` (1/s), `K_v = k_v I`.
    pub k_v: f64,
    /// Below this `|sin theta_2|` the inverse of `J_a` is damped (arm near-singular).
    pub damping_threshold: f64,
    /// Damping `mu` (m) of the inverse at `theta_2 = 0`; it fades as `1 - (s/threshold)^2`.
    pub damping_max: f64,
}

impl Default for Controller {
    /// spec §3 gains with exact parameters: a double pole at -6 on every axis.
    fn default() -> Self {
        Controller {
            params: Params::default(),
            k_p: 36.0,
            k_v: 12.0,
            damping_threshold: DAMPING_THRESHOLD,
            damping_max: DAMPING_MAX,
        }
    }
}

/// Range of the gains `k_p` (1/s^2) and `k_v` (1/s) that [`Controller::validate`] accepts:
/// positive (a stable design), and small enough that the torques stay finite.
pub const GAIN_RANGE: (f64, f64) = (1e-6, 1e6);

/// Default `|sin theta_2|` below which the controller damps its inverse of `J_a`. The paper's
/// scenario keeps `|sin theta_2| >= 0.26`, so it never damps there.
pub const DAMPING_THRESHOLD: f64 = 0.05;
/// Default damping at the singularity (m): about a tenth of the smallest entries of `J_a`.
pub const DAMPING_MAX: f64 = 0.005;

impl Controller {
    /// A controller with estimates `params` and spec default gains and damping.
    pub fn new(params: Params) -> Self {
        Controller {
            params,
            ..Self::default()
        }
    }

    /// Refuses non-physical estimates, non-positive gains and out-of-range damping settings.
    pub fn validate(&self) -> Result<(), ControllerError> {
        self.params.validate()?;
        let check = |field, value: f64, ok: bool, reason| {
            if value.is_finite() && ok {
                Ok(())
            } else {
                Err(ControllerError::Setting {
                    field,
                    value,
                    reason,
                })
            }
        };
        let (lo, hi) = GAIN_RANGE;
        let gain = |k: f64| (lo..=hi).contains(&k);
        check("k_p", self.k_p, gain(self.k_p), "outside [1e-6, 1e6]")?;
        check("k_v", self.k_v, gain(self.k_v), "outside [1e-6, 1e6]")?;
        let t = self.damping_threshold;
        check("damping_threshold", t, (0.0..1.0).contains(&t), "in [0, 1)")?;
        check(
            "damping_max",
            self.damping_max,
            self.damping_max >= 0.0,
            "must be >= 0",
        )
    }

    /// The auxiliary acceleration `x_ddot*` of Eq. (24) and the error `e`.
    pub fn x_ddot_star<T: Real>(
        &self,
        m: &Measurement<T>,
        r: &Reference<T>,
    ) -> (Vector4<T>, Vector4<T>) {
        let e = r.x - m.x;
        let e_dot = r.x_dot - m.x_dot;
        (
            r.x_ddot + e_dot * c::<T>(self.k_v) + e * c::<T>(self.k_p),
            e,
        )
    }

    /// Eqs. (23)-(24) (Eq. 26 when `params` are estimates). Finite for finite inputs, also at
    /// the arm singularity, where `J_a^-1` becomes the damped `J_a^T (J_a J_a^T + mu^2 I)^-1`.
    /// Generic over the scalar: with dual numbers it gives the exact directional derivatives
    /// of the torques, errors and `det J_a` along the inputs' directions (spec §3.3).
    pub fn control<T: Real>(&self, m: &Measurement<T>, r: &Reference<T>) -> ControlOutput<T> {
        let p = &self.params;
        let (x_star, e) = self.x_ddot_star(m, r);
        // `R`, `J_a` and the links' angles once: `J1_dot`, the solve and `M*` share them.
        let angles = LinkAngles::new(m.theta_1, m.theta_2);
        let r = diff_drive::r_matrix(m.phi);
        let ja = diff_drive::j_a_at(&angles, p);
        let j1_dot = diff_drive::j1_dot_at(&r, &ja, &angles, &m.v_dot, p);
        let body = r.transpose() * (x_star - j1_dot * m.v_dot);
        // M* and V* before the solve (they do not wait for it): the processor computes them
        // while the solve's divisions wait on each other.
        let (ms, vs) = dynamics::m_star_v_star_at(&angles, &m.v_dot, p);
        let (u, damped) = self.solve_j_a(&ja, m.theta_2, &body);
        ControlOutput {
            tau: ms * u + vs,
            e,
            det_j_a: diff_drive::det_j_a(m.theta_2, p),
            damped,
        }
    }

    /// `J_a^-1 y`, damped below the threshold; the flag says whether damping was used.
    fn solve_j_a<T: Real>(
        &self,
        ja: &Matrix4<T>,
        theta_2: T,
        y: &Vector4<T>,
    ) -> (Vector4<T>, bool) {
        let s = sin(theta_2).abs();
        if s.value() >= self.damping_threshold {
            if let Some(u) = ja.lu().solve(y) {
                return (u, false);
            }
        }
        let fade = if self.damping_threshold > 0.0 {
            (T::one() - (s / c::<T>(self.damping_threshold)).powi(2)).max(T::zero())
        } else {
            T::one()
        };
        let mu2 = fade * c::<T>(self.damping_max * self.damping_max);
        (damped_solve(ja, y, mu2), true)
    }
}

/// Sweeps the SVD may take: a 4x4 converges in a handful. nalgebra's `svd()` has no bound and
/// never returns on a non-finite matrix (found by issue 14's worst-argument test: inputs of
/// `f64::MAX` hung the controller FMU).
const SVD_MAX_ITERATIONS: usize = 200;

/// `J^T (J J^T + mu2 I)^-1 y`; with `mu2 = 0` at an exact singularity, the minimum-norm
/// least-squares answer (by SVD), so the result is finite for any finite `J`; NaN (which the
/// FMU refuses) when there is no answer.
fn damped_solve<T: Real>(j: &Matrix4<T>, y: &Vector4<T>, mu2: T) -> Vector4<T> {
    let a = j * j.transpose() + Matrix4::identity() * mu2;
    match crate::spd::cholesky_solve(&a, y) {
        Some(x) => j.transpose() * x,
        None => j
            .try_svd(true, true, c::<T>(f64::EPSILON), SVD_MAX_ITERATIONS)
            .and_then(|svd| svd.solve(y, c::<T>(1e-12)).ok())
            .unwrap_or_else(|| Vector4::repeat(c::<T>(f64::NAN))),
    }
}

/// The disturbance `d` of Eq. (27), in the spec's corrected form of Eq. (28):
/// `d = [I - (J1^T M_bar)^-1 J1_hat^T M_bar_hat] x_ddot* - (J1^T M_bar)^-1 (J1_hat^T V_bar_hat -
/// J1^T V_bar)`, so that the closed loop obeys `e_ddot + K_v e_dot + K_p e = d`.
///
/// `q`, `v_dot` are the plant's state, `truth` its parameters, `estimate` the controller's;
/// `None` at a singularity of either `J1`.
pub fn error_disturbance(
    q: &Q,
    v_dot: &V4,
    x_star: &V4,
    truth: &Params,
    estimate: &Params,
) -> Option<V4> {
    let j1 = diff_drive::j1(q, truth);
    let j1_hat = diff_drive::j1(q, estimate);
    let jm = j1.transpose() * operational::m_bar(q, truth)?;
    let jm_hat = j1_hat.transpose() * operational::m_bar(q, estimate)?;
    let jm_inv = jm.try_inverse()?;
    let jv = j1.transpose() * operational::v_bar(q, v_dot, truth)?;
    let jv_hat = j1_hat.transpose() * operational::v_bar(q, v_dot, estimate)?;
    Some((M4::identity() - jm_inv * jm_hat) * x_star - jm_inv * (jv_hat - jv))
}

/// A control law as an FMU sees it: a static map of `N_INPUTS` inputs (in the FMU table's
/// order) to `N_OUTPUTS` outputs (the torques first), for any scalar, which says when the arm
/// is near its singularity, and what the warning then says. [`Controller`] is the differential
/// drive's, [`crate::car_control::CarController`] the car-like platform's.
pub trait ControlMap:
    std::fmt::Debug + Copy + Serialize + serde::de::DeserializeOwned + 'static
{
    /// What messages call it.
    const WHAT: &'static str;
    const N_INPUTS: usize;
    const N_OUTPUTS: usize;
    /// The outputs at the inputs `u`, into `out`; `true` when the arm is near its singularity.
    /// A refusal says why, in words.
    fn outputs<T: Real>(&self, u: &[T], out: &mut [T]) -> Result<bool, String>;
    /// What the warning near the singularity says, at `t`, inputs `u` and outputs `out`.
    fn warning(&self, u: &[f64], out: &[f64], t: f64) -> String;
    /// Why the law cannot be used as it is (its estimates and gains), if it cannot.
    fn check(&self) -> Result<(), String> {
        Ok(())
    }
}

impl ControlMap for Controller {
    const WHAT: &'static str = "controller";
    const N_INPUTS: usize = 27;
    const N_OUTPUTS: usize = 9;

    fn check(&self) -> Result<(), String> {
        self.validate().map_err(|e| e.to_string())
    }

    fn outputs<T: Real>(&self, u: &[T], out: &mut [T]) -> Result<bool, String> {
        let (m, r) = split_inputs(u.try_into().expect("27 inputs"));
        let o = self.control(&m, &r);
        out[..4].copy_from_slice(o.tau.as_slice());
        out[4..8].copy_from_slice(o.e.as_slice());
        out[8] = o.det_j_a;
        Ok(o.damped)
    }

    fn warning(&self, u: &[f64], out: &[f64], t: f64) -> String {
        let theta_2 = u[10];
        format!(
            "t = {t}: |sin theta_2| = {:.3e} is below {} (theta_2 = {theta_2} rad, det_J_a = {:.3e} m^4): \
             the arm is near its singularity (Eq. 12); J_a^-1 is damped from now on (warned once)",
            sin(theta_2).abs(),
            self.damping_threshold,
            out[8]
        )
    }
}
