//! The FMI 3.0 functions that FMI 2.0 does not share, called by [`crate::export_fmu!`]
//! (the shared ones the export macro calls in the core's [`mobman_fmi::api`]): the three
//! instantiations' arguments, `fmi3EnterInitializationMode` with the experiment, clocks,
//! variable dependencies, the discrete-state and configuration calls, `fmi3DoStep`'s flags.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use crate::state::Call;
use crate::sys::*;
use mobman_fmi::api::Request;
use mobman_fmi::guard::{self, c_str, put, slice, slice_mut};
use mobman_fmi::instance::Instance;
use mobman_fmi::logger::Sink;
use mobman_fmi::state::{FsmState, Interface};
use mobman_fmi::variables::{Causality, Deps};
use mobman_fmi::{ops, Edition, Error, Kind, Model, Result};
use std::path::PathBuf;

/// The core's guard, answering in `fmi3Status`. Only called from the exported functions, with
/// the importer's pointer (whose validity the standard promises; the guard checks its tag).
pub(crate) fn entry<M: Model>(
    c: fmi3Instance,
    call: Call,
    f: impl FnOnce(&mut Instance<M>) -> Result,
) -> fmi3Status {
    // SAFETY: see above.
    unsafe { guard::call::<M, Call>(c, call, f) }
}

/// The importer's `logMessage`.
fn sink(env: fmi3InstanceEnvironment, log_message: Option<fmi3LogMessageCallback>) -> Option<Sink> {
    let log_message = log_message?;
    Some(Box::new(move |s, category, message| {
        // SAFETY: the callback and environment are the importer's; both strings are
        // NUL-terminated and outlive the call.
        unsafe { log_message(env, Call::status(s), category.as_ptr(), message.as_ptr()) }
    }))
}

// ---- functions without an instance -------------------------------------------------------

pub fn get_version() -> fmi3String {
    VERSION.as_ptr()
}

/// What every `fmi3Instantiate*` passes to the core's instantiation: the interface (or why
/// not) and the interface's own checks.
unsafe fn instantiate<M: Model>(
    call: &'static str,
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
    interface: std::result::Result<Interface, String>,
    checks: std::result::Result<(), String>,
) -> fmi3Instance {
    // FMI 3.0 passes a path (not a URI), with a trailing separator.
    let resources = || Ok(unsafe { c_str(resource_path) }.map(PathBuf::from));
    unsafe {
        mobman_fmi::api::instantiate::<M, Call>(Request {
            call,
            instance_name,
            token: instantiation_token,
            interface,
            checks,
            logging_on,
            sink: &|| sink(env, log_message),
            resources: &resources,
        })
    }
}

pub unsafe fn instantiate_model_exchange<M: Model>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    let interface = match M::N_STATES {
        0 => Err("Model Exchange asked for".to_string()),
        _ => Ok(Interface::ModelExchange),
    };
    unsafe {
        instantiate::<M>(
            "fmi3InstantiateModelExchange",
            instance_name,
            instantiation_token,
            resource_path,
            logging_on,
            env,
            log_message,
            interface,
            Ok(()),
        )
    }
}

pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    // Only the count matters: any required variable is refused.
    _required_intermediate: *const fmi3ValueReference,
    n_required_intermediate: usize,
    env: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
    _intermediate_update: Option<fmi3IntermediateUpdateCallback>,
) -> fmi3Instance {
    // earlyReturnAllowed may be either: the FMU never returns early.
    let checks = if event_mode_used {
        Err(
            "eventModeUsed = true, but this FMU has no Event Mode in Co-Simulation \
             (hasEventMode=\"false\")"
                .to_string(),
        )
    } else if n_required_intermediate > 0 {
        Err(format!(
            "{n_required_intermediate} requiredIntermediateVariables, but this FMU \
             provides no intermediate updates (providesIntermediateUpdate=\"false\")"
        ))
    } else {
        Ok(())
    };
    unsafe {
        instantiate::<M>(
            "fmi3InstantiateCoSimulation",
            instance_name,
            instantiation_token,
            resource_path,
            logging_on,
            env,
            log_message,
            Ok(Interface::CoSimulation),
            checks,
        )
    }
}

pub unsafe fn instantiate_scheduled_execution<M: Model>(
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    unsafe {
        instantiate::<M>(
            "fmi3InstantiateScheduledExecution",
            instance_name,
            instantiation_token,
            resource_path,
            logging_on,
            env,
            log_message,
            Err("Scheduled Execution asked for".to_string()),
            Ok(()),
        )
    }
}

// ---- set-up and life cycle ---------------------------------------------------------------

pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    entry::<M>(c, Call::EnterInitializationMode, |inst| {
        let tol = tolerance_defined.then_some(tolerance);
        let stop = stop_time_defined.then_some(stop_time);
        inst.log.call(&format!(
            "fmi3EnterInitializationMode(tolerance {tol:?}, start {start_time}, stop {stop:?})"
        ));
        ops::setup_experiment(inst, start_time, stop)?;
        ops::enter_initialization_mode(inst)
    })
}

// ---- values ------------------------------------------------------------------------------

/// The clock functions: the FMUs have no clocks, so only an empty request succeeds.
pub unsafe fn no_clocks<M: Model>(
    c: fmi3Instance,
    call: Call,
    vr: *const fmi3ValueReference,
    n_vr: usize,
) -> fmi3Status {
    entry::<M>(c, call, |_| {
        let vrs = unsafe { slice(vr, n_vr, "valueReferences")? };
        ops::no_variables_of_type(vrs, "Clock")
    })
}

// ---- variable dependencies ---------------------------------------------------------------

/// The knowns a dependent depends on, as value references: its declared list (initially, in
/// Initialization Mode), "all" spelled out as every input and continuous state (and, initially,
/// every parameter).
fn dependencies<M: Model>(inst: &Instance<M>, vr: u32) -> Result<Vec<u32>> {
    let vars = M::variables();
    let var = vars
        .get(vr as usize)
        .filter(|v| v.is_computed())
        .ok_or_else(|| {
            Error::new(
                Kind::UnknownVariable,
                format!("value reference {vr} is not an output or a derivative"),
            )
        })?;
    let initial = inst.core.state == FsmState::InitializationMode;
    Ok(match if initial { var.initial_deps } else { var.deps } {
        Deps::None => Vec::new(),
        Deps::On(list) => list.to_vec(),
        Deps::All => vars
            .iter()
            .filter(|k| {
                k.causality == Causality::Input
                    || initial && k.causality == Causality::Parameter
                    || vars.iter().any(|d| d.derivative_of == Some(k.vr))
            })
            .map(|k| k.vr)
            .collect(),
    })
}

pub unsafe fn get_number_of_variable_dependencies<M: Model>(
    c: fmi3Instance,
    vr: fmi3ValueReference,
    n: *mut usize,
) -> fmi3Status {
    entry::<M>(c, Call::GetNumberOfVariableDependencies, |inst| {
        let deps = dependencies(inst, vr)?;
        unsafe { put(n, "nDependencies", deps.len()) }
    })
}

pub unsafe fn get_variable_dependencies<M: Model>(
    c: fmi3Instance,
    dependent: fmi3ValueReference,
    element_indices_of_dependent: *mut usize,
    independents: *mut fmi3ValueReference,
    element_indices_of_independents: *mut usize,
    dependency_kinds: *mut fmi3DependencyKind,
    n: usize,
) -> fmi3Status {
    entry::<M>(c, Call::GetVariableDependencies, |inst| {
        let deps = dependencies(inst, dependent)?;
        if n != deps.len() {
            return Err(Error::new(
                Kind::BadValue,
                format!(
                    "nDependencies = {n}, but vr {dependent} has {} (fmi3GetNumberOfVariableDependencies)",
                    deps.len()
                ),
            ));
        }
        let a = unsafe { slice_mut(element_indices_of_dependent, n, "elementIndicesOfDependent")? };
        let b = unsafe { slice_mut(independents, n, "independents")? };
        let d = unsafe {
            slice_mut(
                element_indices_of_independents,
                n,
                "elementIndicesOfIndependents",
            )?
        };
        let k = unsafe { slice_mut(dependency_kinds, n, "dependencyKinds")? };
        for (i, &vr) in deps.iter().enumerate() {
            // Scalars: element index 0; the kind is the most general one, as the XML's
            // dependenciesKind (left out) says.
            (a[i], b[i], d[i], k[i]) = (0, vr, 0, fmi3Dependent);
        }
        Ok(())
    })
}

// ---- configuration, discrete states ------------------------------------------------------

pub unsafe fn enter_configuration_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    entry::<M>(c, Call::EnterConfigurationMode, |_| {
        Err(Error::new(
            Kind::Unsupported,
            "this FMU has no structural parameters (no Configuration Mode)",
        ))
    })
}

pub unsafe fn exit_configuration_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    entry::<M>(c, Call::ExitConfigurationMode, |_| Ok(()))
}

pub unsafe fn evaluate_discrete_states<M: Model>(c: fmi3Instance) -> fmi3Status {
    // No discrete states: nothing to evaluate.
    entry::<M>(c, Call::EvaluateDiscreteStates, |_| Ok(()))
}

pub unsafe fn update_discrete_states<M: Model>(
    c: fmi3Instance,
    discrete_states_need_update: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    nominals_changed: *mut fmi3Boolean,
    values_changed: *mut fmi3Boolean,
    next_event_time_defined: *mut fmi3Boolean,
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    entry::<M>(c, Call::UpdateDiscreteStates, |inst| {
        inst.log.call("fmi3UpdateDiscreteStates");
        // No discrete states, no time events: the event iteration is over at once.
        unsafe {
            put(
                discrete_states_need_update,
                "discreteStatesNeedUpdate",
                false,
            )?;
            put(terminate_simulation, "terminateSimulation", false)?;
            put(nominals_changed, "nominalsOfContinuousStatesChanged", false)?;
            put(values_changed, "valuesOfContinuousStatesChanged", false)?;
            put(next_event_time_defined, "nextEventTimeDefined", false)?;
            put(next_event_time, "nextEventTime", 0.0)
        }
    })
}

// ---- Model Exchange ------------------------------------------------------------------------

/// `fmi3GetNumberOfEventIndicators` (none) and `fmi3GetNumberOfContinuousStates` (the model's).
pub unsafe fn get_number_of<M: Model>(c: fmi3Instance, call: Call, n: *mut usize) -> fmi3Status {
    let (what, count) = match call {
        Call::GetNumberOfEventIndicators => ("nEventIndicators", 0),
        _ => ("nContinuousStates", M::N_STATES),
    };
    entry::<M>(c, call, |_| unsafe { put(n, what, count) })
}

// ---- Co-Simulation -------------------------------------------------------------------------

pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    t: fmi3Float64,
    h: fmi3Float64,
    _no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    entry::<M>(c, Call::DoStep, |inst| {
        // The out-arguments are checked before the step, so a NULL changes nothing.
        let flags = unsafe {
            [
                slice_mut(event_handling_needed, 1, "eventHandlingNeeded")?,
                slice_mut(terminate_simulation, 1, "terminateSimulation")?,
                slice_mut(early_return, 1, "earlyReturn")?,
            ]
        };
        let last = unsafe { slice_mut(last_successful_time, 1, "lastSuccessfulTime")? };
        let done = ops::do_step(inst, "fmi3DoStep", t, h);
        for f in flags {
            f[0] = false;
        }
        last[0] = inst.core.time;
        done
    })
}

pub unsafe fn activate_model_partition<M: Model>(
    c: fmi3Instance,
    _clock: fmi3ValueReference,
    _activation_time: fmi3Float64,
) -> fmi3Status {
    entry::<M>(c, Call::ActivateModelPartition, |_| Ok(()))
}
