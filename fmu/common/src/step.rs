//! What both plants do around the model's integrator: read and check `max_step`, and turn an
//! integration error into the FMI error it is.

use mobman_fmi::{Error, Kind, Values};
use mobman_model::dynamics::DynamicsError;
use mobman_model::integrator::MIN_MAX_STEP;

/// The `max_step` parameter at value reference `vr`, refused below its minimum (or NaN).
pub fn max_step(v: &Values, vr: impl Into<u32>) -> Result<f64, Error> {
    let max_step = v.real(vr);
    if max_step.is_nan() || max_step < MIN_MAX_STEP {
        return Err(Error::refused(format!(
            "parameter max_step = {max_step} s is below its minimum {MIN_MAX_STEP} s"
        )));
    }
    Ok(max_step)
}

/// The FMI error of a failed step of `what` over `h` under the torques `tau`: too much work
/// (refused before any work, the instance stays as it was) or a failed integration, with the
/// torques and why the rates diverge.
pub fn step_error(e: DynamicsError, what: &str, h: f64, tau: &[f64]) -> Error {
    match e {
        DynamicsError::TooManySubsteps { .. } | DynamicsError::BadMaxStep { .. } => {
            Error::new(Kind::TooMuchWork, e.to_string())
        }
        _ => Error::failed(format!(
            "the {what} integration failed over h = {h} under tau = {tau:?} N m: {e} \
             (the rates diverged: torques far beyond the physical, e.g. a controller driving \
             the arm through its singularity)"
        )),
    }
}
