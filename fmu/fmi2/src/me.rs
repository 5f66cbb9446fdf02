//! The Model Exchange functions of FMI 2.0 (section 3.2), for a model that opts in
//! ([`Model::N_STATES`] > 0): the same instance, values and model as Co-Simulation, and the same
//! guard (`entry`: null and tag checks, the Model Exchange state machine, `catch_unwind`, one
//! conversion to `fmi2Status`). The models have no events: no event indicators, no time
//! events, nothing to update in Event Mode but the inputs.

#![allow(clippy::missing_safety_doc)]

use crate::api::{entry, slice, slice_mut};
use crate::error::{Error, Kind, Result};
use crate::instance::Instance;
use crate::model::Model;
use crate::state::{Call, FsmState};
use crate::sys::*;

/// `n` must be the number of continuous states.
fn check_n<M: Model>(n: usize, what: &str) -> Result {
    if n == M::N_STATES {
        Ok(())
    } else {
        Err(Error::new(
            Kind::BadValue,
            format!(
                "{what} = {n}, but this FMU has {} continuous states",
                M::N_STATES
            ),
        ))
    }
}

/// The model to read the continuous-time quantities of: the instance's, or in initialization
/// mode a trial initialization of a copy (its start values).
fn initialized<M: Model>(inst: &mut Instance<M>) -> Result<Option<(M, crate::Values)>> {
    if inst.core.state != FsmState::InitializationMode {
        return Ok(None);
    }
    let (mut model, mut values) = (inst.core.model.clone(), inst.core.values.clone());
    model
        .initialize(&mut values, inst.core.time, &mut inst.log)
        .map_err(|e| e.context("the initial state cannot be computed"))?;
    Ok(Some((model, values)))
}

fn set_flags(flags: &[*mut fmi2Boolean]) -> Result {
    for &f in flags {
        let out = unsafe { slice_mut(f, 1, "fmi2Boolean*")? };
        out[0] = fmi2False;
    }
    Ok(())
}

pub unsafe fn enter_event_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    entry::<M>(c, Call::EnterEventMode, |inst| {
        inst.log.call("fmi2EnterEventMode");
        inst.core.state = FsmState::EventMode;
        Ok(())
    })
}

pub unsafe fn new_discrete_states<M: Model>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    entry::<M>(c, Call::NewDiscreteStates, |inst| {
        inst.log.call("fmi2NewDiscreteStates");
        let out = unsafe { slice_mut(info, 1, "fmi2EventInfo*")? };
        // No discrete states, no time events: the event iteration is over at once.
        out[0] = fmi2EventInfo::default();
        Ok(())
    })
}

pub unsafe fn enter_continuous_time_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    entry::<M>(c, Call::EnterContinuousTimeMode, |inst| {
        inst.log.call("fmi2EnterContinuousTimeMode");
        inst.core.state = FsmState::ContinuousTimeMode;
        Ok(())
    })
}

pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    _no_set_prior: fmi2Boolean,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    entry::<M>(c, Call::CompletedIntegratorStep, |_| {
        set_flags(&[enter_event_mode, terminate_simulation])
    })
}

pub unsafe fn set_time<M: Model>(c: fmi2Component, time: fmi2Real) -> fmi2Status {
    entry::<M>(c, Call::SetTime, |inst| {
        if !time.is_finite() {
            return Err(Error::new(
                Kind::BadTime,
                format!("time = {time} is not finite"),
            ));
        }
        inst.core.time = time;
        inst.core.stale = true;
        Ok(())
    })
}

pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    entry::<M>(c, Call::SetContinuousStates, |inst| {
        check_n::<M>(nx, "nx")?;
        let x = unsafe { slice(x, nx, "x")? };
        if let Some((i, v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(Error::new(Kind::BadValue, format!("state {i} is {v}")));
        }
        inst.core.model.set_states(x)?;
        inst.core.stale = true;
        Ok(())
    })
}

pub unsafe fn get_derivatives<M: Model>(
    c: fmi2Component,
    dx: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    entry::<M>(c, Call::GetDerivatives, |inst| {
        check_n::<M>(nx, "nx")?;
        let out = unsafe { slice_mut(dx, nx, "derivatives")? };
        match initialized(inst)? {
            Some((model, values)) => model.derivatives(&values, out),
            None => inst.core.model.derivatives(&inst.core.values, out),
        }
    })
}

pub unsafe fn get_event_indicators<M: Model>(
    c: fmi2Component,
    _z: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    entry::<M>(c, Call::GetEventIndicators, |_| {
        if ni == 0 {
            Ok(())
        } else {
            Err(Error::new(
                Kind::BadValue,
                format!("ni = {ni}, but this FMU has no event indicators"),
            ))
        }
    })
}

pub unsafe fn get_continuous_states<M: Model>(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    entry::<M>(c, Call::GetContinuousStates, |inst| {
        check_n::<M>(nx, "nx")?;
        let out = unsafe { slice_mut(x, nx, "x")? };
        match initialized(inst)? {
            Some((model, _)) => model.states(out),
            None => inst.core.model.states(out),
        }
        Ok(())
    })
}

pub unsafe fn get_nominals_of_continuous_states<M: Model>(
    c: fmi2Component,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    entry::<M>(c, Call::GetNominalsOfContinuousStates, |inst| {
        check_n::<M>(nx, "nx")?;
        let out = unsafe { slice_mut(x, nx, "x_nominal")? };
        inst.core.model.nominals(out);
        Ok(())
    })
}
