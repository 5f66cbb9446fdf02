//! The FMI 3.0 front-end of every function, called by [`crate::export_fmu!`]: the C arguments
//! become slices (and `nValues` is checked against them), the core's guard checks the state
//! (the table of [`crate::state`]) and catches panics, the core's operations do the work, and
//! the core's status becomes `fmi3Status` once, here.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use crate::state::Call;
use crate::sys::*;
use mobman_fmi::guard::{self, c_str, c_strs, put, slice, slice_mut};
use mobman_fmi::instance::Instance;
use mobman_fmi::logger::{self, Category, Logger, Sink};
use mobman_fmi::state::{FsmState, Interface};
use mobman_fmi::variables::{Causality, Deps};
use mobman_fmi::{ops, Error, Kind, Model, Result, Status};
use std::path::PathBuf;

use fmi3Status::*;

/// The log categories of the FMI 3.0 edition (`<LogCategories>`; the standard's
/// `logStatus*` names).
pub const CATEGORIES: &[Category] = &[
    (logger::STATUS_WARNING, "Warnings (fmi3Warning)"),
    (logger::STATUS_DISCARD, "Discarded calls (fmi3Discard)"),
    (logger::STATUS_ERROR, "Errors (fmi3Error); always logged"),
    (
        logger::STATUS_FATAL,
        "Fatal errors (fmi3Fatal); always logged",
    ),
    (logger::FMI_CALL, "Every fmi3 call with its arguments"),
    (logger::ALL, "Everything"),
];

pub fn status(s: Status) -> fmi3Status {
    match s {
        Status::Ok => fmi3OK,
        Status::Warning => fmi3Warning,
        Status::Discard => fmi3Discard,
        Status::Error => fmi3Error,
        Status::Fatal => fmi3Fatal,
    }
}

/// The value reference of the independent variable `time`: the row after the table.
pub fn time_vr<M: Model>() -> u32 {
    M::variables().len() as u32
}

/// The core's guard, answering in `fmi3Status`. Only called from the exported functions, with
/// the importer's pointer (whose validity the standard promises; the guard checks its tag).
pub(crate) fn entry<M: Model>(
    c: fmi3Instance,
    call: Call,
    f: impl FnOnce(&mut Instance<M>) -> Result,
) -> fmi3Status {
    // SAFETY: see above.
    status(unsafe { guard::entry::<M, Call>(c, call, f) })
}

fn state_name(s: FsmState) -> &'static str {
    <Call as mobman_fmi::state::Call>::state_name(s)
}

/// The importer's `logMessage`.
fn sink(env: fmi3InstanceEnvironment, log_message: Option<fmi3LogMessageCallback>) -> Option<Sink> {
    let log_message = log_message?;
    Some(Box::new(move |s, category, message| {
        // SAFETY: the callback and environment are the importer's; both strings are
        // NUL-terminated and outlive the call.
        unsafe { log_message(env, status(s), category.as_ptr(), message.as_ptr()) }
    }))
}

/// `nValues` must be the number of scalar values the value references name (one each: the
/// FMUs have no arrays).
fn check_n_values(n_vr: usize, n_values: usize) -> Result {
    if n_values == n_vr {
        return Ok(());
    }
    Err(Error::new(
        Kind::BadValue,
        format!("nValues = {n_values}, but the {n_vr} value references name {n_vr} scalar values"),
    ))
}

// ---- functions without an instance -------------------------------------------------------

pub fn get_version() -> fmi3String {
    VERSION.as_ptr()
}

/// What every `fmi3Instantiate*` checks: the name, the token, the resource path; then the
/// interface's own checks (`extra`).
unsafe fn instantiate<M: Model>(
    call: &str,
    instance_name: fmi3String,
    instantiation_token: fmi3String,
    resource_path: fmi3String,
    logging_on: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: Option<fmi3LogMessageCallback>,
    interface: Option<Interface>,
    extra: impl FnOnce() -> std::result::Result<(), String>,
) -> fmi3Instance {
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let fail = |why: String| {
            Logger::new(sink(env, log_message), CATEGORIES, false)
                .status(Status::Error, &format!("{call}: {why}"));
            std::ptr::null_mut()
        };
        let Some(interface) = interface else {
            let what = if M::N_STATES > 0 {
                "Co-Simulation and Model Exchange"
            } else {
                "Co-Simulation only"
            };
            return fail(format!("{} supports {what}", M::info().model_identifier));
        };
        // SAFETY: the strings are NUL-terminated or NULL (checked in c_str).
        let Some(name) = unsafe { c_str(instance_name) }.filter(|n| !n.trim().is_empty()) else {
            return fail("instanceName is NULL, blank or not UTF-8".into());
        };
        let expected = crate::xml::instantiation_token::<M>();
        match unsafe { c_str(instantiation_token) } {
            Some(t) if t == expected => {}
            Some(t) => {
                return fail(format!(
                    "instantiationToken \"{t}\" does not match this FMU's \"{expected}\""
                ))
            }
            None => return fail("instantiationToken is NULL".into()),
        }
        if let Err(why) = extra() {
            return fail(why);
        }
        let log = Logger::new(sink(env, log_message), CATEGORIES, logging_on);
        // FMI 3.0 passes a path (not a URI), with a trailing separator; the models need no
        // resources, so a missing one does not stop instantiation.
        let resource_dir = unsafe { c_str(resource_path) }.map(PathBuf::from);
        ops::new_instance::<M, Call>(name, log, resource_dir, interface)
    }));
    result.unwrap_or_else(|p| {
        Logger::new(sink(env, log_message), CATEGORIES, false).status(
            Status::Error,
            &format!("{call}: internal error (panic: {})", guard::panic_text(&*p)),
        );
        std::ptr::null_mut()
    })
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
    let interface = (M::N_STATES > 0).then_some(Interface::ModelExchange);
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
            || Ok(()),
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
    let checks = || {
        if event_mode_used {
            return Err(
                "eventModeUsed = true, but this FMU has no Event Mode in Co-Simulation \
                 (hasEventMode=\"false\")"
                    .to_string(),
            );
        }
        // earlyReturnAllowed may be either: the FMU never returns early.
        if n_required_intermediate > 0 {
            return Err(format!(
                "{n_required_intermediate} requiredIntermediateVariables, but this FMU \
                 provides no intermediate updates (providesIntermediateUpdate=\"false\")"
            ));
        }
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
            Some(Interface::CoSimulation),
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
            None,
            || Ok(()),
        )
    }
}

pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    unsafe { ops::free_instance::<M, Call>(c, "fmi3FreeInstance") }
}

// ---- set-up and life cycle ---------------------------------------------------------------

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    entry::<M>(c, Call::SetDebugLogging, |inst| {
        let names = unsafe { c_strs(categories, n, "categories")? };
        inst.log
            .set_categories(logging_on, &names)
            .map_err(|e| Error::new(Kind::BadValue, e))
    })
}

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

pub unsafe fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    entry::<M>(c, Call::ExitInitializationMode, |inst| {
        inst.log.call("fmi3ExitInitializationMode");
        ops::exit_initialization_mode(inst)
    })
}

pub unsafe fn enter_event_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    entry::<M>(c, Call::EnterEventMode, |inst| {
        inst.log.call("fmi3EnterEventMode");
        inst.core.state = FsmState::EventMode;
        Ok(())
    })
}

pub unsafe fn terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    entry::<M>(c, Call::Terminate, |inst| {
        inst.log.call("fmi3Terminate");
        ops::terminate(inst)
    })
}

pub unsafe fn reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    entry::<M>(c, Call::Reset, |inst| {
        inst.log.call("fmi3Reset");
        ops::reset(inst)
    })
}

// ---- values ------------------------------------------------------------------------------

/// `fmi3GetFloat64` and `fmi3GetInt32`: the types of the tables.
pub unsafe fn get_values<M: Model, T: ops::Scalar>(
    c: fmi3Instance,
    call: Call,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *mut T,
    n_values: usize,
) -> fmi3Status {
    entry::<M>(c, call, |inst| {
        check_n_values(n_vr, n_values)?;
        let vrs = unsafe { slice(vr, n_vr, "valueReferences")? };
        let out = unsafe { slice_mut(values, n_values, "values")? };
        ops::get_values(inst, call.name(), vrs, out, Some(time_vr::<M>()))
    })
}

/// `fmi3SetFloat64` and `fmi3SetInt32`.
pub unsafe fn set_values<M: Model, T: ops::Scalar>(
    c: fmi3Instance,
    call: Call,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const T,
    n_values: usize,
) -> fmi3Status {
    entry::<M>(c, call, |inst| {
        check_n_values(n_vr, n_values)?;
        let vrs = unsafe { slice(vr, n_vr, "valueReferences")? };
        let vals = unsafe { slice(values, n_values, "values")? };
        let state = state_name(inst.core.state);
        ops::set_values(inst, call.name(), vrs, vals, Some(time_vr::<M>()), state)
    })
}

/// The types the FMUs have no variables of (Float32, the other integers, Boolean, String,
/// Binary): any value reference is unknown. `what` is the type's name.
pub unsafe fn none_of_type<M: Model, T>(
    c: fmi3Instance,
    call: Call,
    vr: *const fmi3ValueReference,
    n_vr: usize,
    values: *const T,
    n_values: usize,
    what: &str,
) -> fmi3Status {
    entry::<M>(c, call, |_| {
        check_n_values(n_vr, n_values)?;
        let vrs = unsafe { slice(vr, n_vr, "valueReferences")? };
        unsafe { slice(values, n_values, "values")? };
        ops::no_variables_of_type(vrs, what)
    })
}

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

// ---- FMU state (the core's group) -------------------------------------------------------

pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
    let call = Call::GetFMUState;
    entry::<M>(c, call, |inst| unsafe {
        ops::get_fmu_state::<M, Call>(inst, call, s)
    })
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, s: fmi3FMUState) -> fmi3Status {
    let call = Call::SetFMUState;
    entry::<M>(c, call, |inst| unsafe {
        ops::set_fmu_state::<M, Call>(inst, call, s)
    })
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
    let call = Call::FreeFMUState;
    entry::<M>(c, call, |inst| unsafe {
        ops::free_fmu_state::<M, Call>(inst, call, s)
    })
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi3Instance,
    s: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    entry::<M>(c, Call::SerializedFMUStateSize, |_| unsafe {
        ops::serialized_fmu_state_size::<M, Call>(s, size)
    })
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    s: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    entry::<M>(c, Call::SerializeFMUState, |_| unsafe {
        ops::serialize_fmu_state::<M, Call>(s, bytes, size)
    })
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    s: *mut fmi3FMUState,
) -> fmi3Status {
    entry::<M>(c, Call::DeserializeFMUState, |_| unsafe {
        ops::deserialize_fmu_state::<M, Call>(bytes, size, s)
    })
}

// ---- partial derivatives -----------------------------------------------------------------

/// `fmi3GetDirectionalDerivative` (`sensitivity = J seed`) and `fmi3GetAdjointDerivative`
/// (`sensitivity = seed^T J`), with their lengths checked.
pub unsafe fn partial_derivative<M: Model>(
    c: fmi3Instance,
    call: Call,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    let adjoint = call == Call::GetAdjointDerivative;
    entry::<M>(c, call, |inst| {
        let (seed_len, out_len) = if adjoint {
            (n_unknowns, n_knowns)
        } else {
            (n_knowns, n_unknowns)
        };
        if n_seed != seed_len || n_sensitivity != out_len {
            return Err(Error::new(
                Kind::BadValue,
                format!(
                    "nSeed = {n_seed} and nSensitivity = {n_sensitivity}, but {n_unknowns} unknowns \
                     and {n_knowns} knowns need {seed_len} and {out_len}"
                ),
            ));
        }
        let unknowns = unsafe { slice(unknowns, n_unknowns, "unknowns")? };
        let knowns = unsafe { slice(knowns, n_knowns, "knowns")? };
        let seed = unsafe { slice(seed, n_seed, "seed")? };
        let out = unsafe { slice_mut(sensitivity, n_sensitivity, "sensitivity")? };
        let name = call.name();
        if adjoint {
            ops::adjoint_derivative(inst, name, unknowns, knowns, seed, out)
        } else {
            ops::directional_derivative(inst, name, unknowns, knowns, seed, out)
        }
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

pub unsafe fn enter_continuous_time_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    entry::<M>(c, Call::EnterContinuousTimeMode, |inst| {
        inst.log.call("fmi3EnterContinuousTimeMode");
        inst.core.state = FsmState::ContinuousTimeMode;
        Ok(())
    })
}

pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi3Instance,
    _no_set_prior: fmi3Boolean,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    entry::<M>(c, Call::CompletedIntegratorStep, |_| unsafe {
        put(enter_event_mode, "enterEventMode", false)?;
        put(terminate_simulation, "terminateSimulation", false)
    })
}

pub unsafe fn set_time<M: Model>(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    entry::<M>(c, Call::SetTime, |inst| ops::set_time(inst, time))
}

pub unsafe fn set_continuous_states<M: Model>(
    c: fmi3Instance,
    x: *const fmi3Float64,
    nx: usize,
) -> fmi3Status {
    entry::<M>(c, Call::SetContinuousStates, |inst| {
        ops::check_n::<M>(nx, "nContinuousStates")?;
        let x = unsafe { slice(x, nx, "continuousStates")? };
        ops::set_continuous_states(inst, x)
    })
}

/// The ME getters of one vector of `N_STATES` reals.
pub unsafe fn state_vector<M: Model>(
    c: fmi3Instance,
    call: Call,
    x: *mut fmi3Float64,
    nx: usize,
    what: &str,
    get: fn(&mut Instance<M>, &mut [f64]) -> Result,
) -> fmi3Status {
    entry::<M>(c, call, |inst| {
        ops::check_n::<M>(nx, "nContinuousStates")?;
        let out = unsafe { slice_mut(x, nx, what)? };
        get(inst, out)
    })
}

pub unsafe fn get_event_indicators<M: Model>(
    c: fmi3Instance,
    _z: *mut fmi3Float64,
    n: usize,
) -> fmi3Status {
    entry::<M>(c, Call::GetEventIndicators, |_| ops::no_event_indicators(n))
}

pub unsafe fn get_number_of_event_indicators<M: Model>(
    c: fmi3Instance,
    n: *mut usize,
) -> fmi3Status {
    entry::<M>(c, Call::GetNumberOfEventIndicators, |_| unsafe {
        put(n, "nEventIndicators", 0)
    })
}

pub unsafe fn get_number_of_continuous_states<M: Model>(
    c: fmi3Instance,
    n: *mut usize,
) -> fmi3Status {
    entry::<M>(c, Call::GetNumberOfContinuousStates, |_| unsafe {
        put(n, "nContinuousStates", M::N_STATES)
    })
}

// ---- Co-Simulation -------------------------------------------------------------------------

pub unsafe fn enter_step_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    entry::<M>(c, Call::EnterStepMode, |inst| {
        inst.core.state = FsmState::StepComplete;
        Ok(())
    })
}

pub unsafe fn get_output_derivatives<M: Model>(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    n_vr: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    entry::<M>(c, Call::GetOutputDerivatives, |_| {
        check_n_values(n_vr, n_values)?;
        if n_vr == 0 {
            return Ok(());
        }
        Err(Error::new(
            Kind::Unsupported,
            "not supported (maxOutputDerivativeOrder=\"0\")",
        ))
    })
}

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
