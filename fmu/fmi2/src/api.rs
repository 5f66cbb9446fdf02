//! The FMI 2.0 front-end of every common and Co-Simulation function, called by
//! [`crate::export_fmu!`]: the C arguments become slices, the core's guard checks the state
//! (the table of [`crate::state`]) and catches panics, the core's operations do the work, and
//! the core's status becomes `fmi2Status` once, here.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use crate::state::Call;
use crate::sys::*;
use mobman_fmi::guard::{self, c_str, c_strs, put, slice, slice_mut};
use mobman_fmi::logger::{self, Category, Logger, Sink};
use mobman_fmi::{ops, Error, Kind, Model, Status};

use fmi2Status::*;

/// The log categories of the FMI 2.0 edition (`<LogCategories>`).
pub const CATEGORIES: &[Category] = &[
    (logger::STATUS_WARNING, "Warnings (fmi2Warning)"),
    (logger::STATUS_DISCARD, "Discarded steps (fmi2Discard)"),
    (logger::STATUS_ERROR, "Errors (fmi2Error); always logged"),
    (
        logger::STATUS_FATAL,
        "Fatal errors (fmi2Fatal); always logged",
    ),
    (
        "logStatusPending",
        "Pending asynchronous steps (never used: steps are synchronous)",
    ),
    (logger::FMI_CALL, "Every fmi2 call with its arguments"),
    (logger::ALL, "Everything"),
];

pub fn status(s: Status) -> fmi2Status {
    match s {
        Status::Ok => fmi2OK,
        Status::Warning => fmi2Warning,
        Status::Discard => fmi2Discard,
        Status::Error => fmi2Error,
        Status::Fatal => fmi2Fatal,
    }
}

/// The core's guard, answering in `fmi2Status`. Only called from the exported functions, with
/// the importer's pointer (whose validity the standard promises; the guard checks its tag).
pub(crate) fn entry<M: Model>(
    c: fmi2Component,
    call: Call,
    f: impl FnOnce(&mut mobman_fmi::instance::Instance<M>) -> mobman_fmi::Result,
) -> fmi2Status {
    // SAFETY: see above.
    status(unsafe { guard::entry::<M, Call>(c, call, f) })
}

/// The importer's `logger`, always called with `"%s"` as format and one string.
fn sink(callbacks: fmi2CallbackFunctions, instance_name: &str) -> Option<Sink> {
    let logger = callbacks.logger?;
    let name = logger::sanitize(instance_name);
    Some(Box::new(move |s, category, message| {
        // SAFETY: the logger comes from the importer's fmi2CallbackFunctions; every string is
        // NUL-terminated and outlives the call, and the format consumes exactly one string.
        unsafe {
            logger(
                callbacks.componentEnvironment,
                name.as_ptr(),
                status(s),
                category.as_ptr(),
                c"%s".as_ptr(),
                message.as_ptr(),
            )
        }
    }))
}

// ---- functions without an instance -------------------------------------------------------

pub fn get_types_platform() -> fmi2String {
    TYPES_PLATFORM.as_ptr()
}

pub fn get_version() -> fmi2String {
    VERSION.as_ptr()
}

pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: checked non-null; the importer passes a valid fmi2CallbackFunctions.
    let callbacks = unsafe { *functions };
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        // SAFETY: the strings are NUL-terminated or NULL (checked in c_str).
        let name = unsafe { c_str(instance_name) };
        let fail = |why: String| {
            Logger::new(sink(callbacks, name.unwrap_or("")), CATEGORIES, false)
                .status(Status::Error, &format!("fmi2Instantiate: {why}"));
            std::ptr::null_mut()
        };
        let Some(name) = name.filter(|n| !n.is_empty()) else {
            return fail("instanceName is NULL, empty or not UTF-8".into());
        };
        let interface = match fmu_type {
            x if x == fmi2CoSimulation => mobman_fmi::state::Interface::CoSimulation,
            x if x == fmi2ModelExchange && M::N_STATES > 0 => {
                mobman_fmi::state::Interface::ModelExchange
            }
            _ => {
                let what = if M::N_STATES > 0 {
                    "Co-Simulation and Model Exchange"
                } else {
                    "Co-Simulation only"
                };
                return fail(format!(
                    "{} supports {what} (fmuType = {fmu_type})",
                    M::info().model_identifier
                ));
            }
        };
        let expected = crate::xml::guid::<M>();
        match unsafe { c_str(guid) } {
            Some(g) if g == expected => {}
            Some(g) => {
                return fail(format!(
                    "GUID \"{g}\" does not match this FMU's \"{expected}\""
                ))
            }
            None => return fail("fmuGUID is NULL".into()),
        }
        let log = Logger::new(sink(callbacks, name), CATEGORIES, logging_on != fmi2False);
        let resource_dir = match unsafe { c_str(resource_location) } {
            None => None,
            Some(uri) => match guard::resource_path(uri) {
                Ok(p) => Some(p),
                Err(why) => {
                    // The models need no resources, so this does not stop instantiation.
                    log.warning(&format!(
                        "fmi2Instantiate: {why}; going on without resources"
                    ));
                    None
                }
            },
        };
        ops::new_instance::<M, Call>(name, log, resource_dir, interface)
    }));
    result.unwrap_or_else(|p| {
        Logger::new(sink(callbacks, ""), CATEGORIES, false).status(
            Status::Error,
            &format!(
                "fmi2Instantiate: internal error (panic: {})",
                guard::panic_text(&*p)
            ),
        );
        std::ptr::null_mut()
    })
}

pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    unsafe { ops::free_instance::<M, Call>(c, "fmi2FreeInstance") }
}

// ---- set-up and life cycle ---------------------------------------------------------------

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    entry::<M>(c, Call::SetDebugLogging, |inst| {
        let names = unsafe { c_strs(categories, n, "categories")? };
        inst.log
            .set_categories(logging_on != fmi2False, &names)
            .map_err(|e| Error::new(Kind::BadValue, e))
    })
}

pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    entry::<M>(c, Call::SetupExperiment, |inst| {
        let tol = (tolerance_defined != fmi2False).then_some(tolerance);
        let stop = (stop_time_defined != fmi2False).then_some(stop_time);
        inst.log.call(&format!(
            "fmi2SetupExperiment(tolerance {tol:?}, start {start_time}, stop {stop:?})"
        ));
        ops::setup_experiment(inst, start_time, stop)
    })
}

pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    entry::<M>(c, Call::EnterInitializationMode, |inst| {
        inst.log.call("fmi2EnterInitializationMode");
        ops::enter_initialization_mode(inst)
    })
}

pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    entry::<M>(c, Call::ExitInitializationMode, |inst| {
        inst.log.call("fmi2ExitInitializationMode");
        ops::exit_initialization_mode(inst)
    })
}

pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    entry::<M>(c, Call::Terminate, |inst| {
        inst.log.call("fmi2Terminate");
        ops::terminate(inst)
    })
}

pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    entry::<M>(c, Call::Reset, |inst| {
        inst.log.call("fmi2Reset");
        ops::reset(inst)
    })
}

// ---- values ------------------------------------------------------------------------------

unsafe fn get_values<M: Model, T: ops::Scalar>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut T,
) -> fmi2Status {
    entry::<M>(c, call, |inst| {
        let vrs = unsafe { slice(vr, n, "vr")? };
        let out = unsafe { slice_mut(value, n, "value")? };
        ops::get_values(inst, call.name(), vrs, out, None)
    })
}

unsafe fn set_values<M: Model, T: ops::Scalar>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
) -> fmi2Status {
    entry::<M>(c, call, |inst| {
        let vrs = unsafe { slice(vr, n, "vr")? };
        let vals = unsafe { slice(value, n, "value")? };
        let state = <Call as mobman_fmi::state::Call>::state_name(inst.core.state);
        ops::set_values(inst, call.name(), vrs, vals, None, state)
    })
}

/// Boolean and String: the FMUs have none, so any value reference is unknown.
unsafe fn none_of_type<M: Model, T>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
    what: &str,
) -> fmi2Status {
    entry::<M>(c, call, |_| {
        let vrs = unsafe { slice(vr, n, "vr")? };
        unsafe { slice(value, n, "value")? };
        ops::no_variables_of_type(vrs, what)
    })
}

pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe { get_values::<M, _>(c, Call::GetReal, vr, n, value) }
}

pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe { get_values::<M, _>(c, Call::GetInteger, vr, n, value) }
}

pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe { none_of_type::<M, _>(c, Call::GetBoolean, vr, n, value, "Boolean") }
}

pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe { none_of_type::<M, _>(c, Call::GetString, vr, n, value, "String") }
}

pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe { set_values::<M, _>(c, Call::SetReal, vr, n, value) }
}

pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe { set_values::<M, _>(c, Call::SetInteger, vr, n, value) }
}

pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe { none_of_type::<M, _>(c, Call::SetBoolean, vr, n, value, "Boolean") }
}

pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe { none_of_type::<M, _>(c, Call::SetString, vr, n, value, "String") }
}

// ---- stepping ----------------------------------------------------------------------------

pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    entry::<M>(c, Call::DoStep, |inst| {
        ops::do_step(inst, "fmi2DoStep", t, h)
    })
}

pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    entry::<M>(c, Call::CancelStep, |_| {
        Err(Error::new(
            Kind::Unsupported,
            "no asynchronous step to cancel",
        ))
    })
}

/// One status query: only `answers` (if any) is known; its value is `read` of the instance.
unsafe fn status_query<M: Model, T>(
    c: fmi2Component,
    call: Call,
    kind: fmi2StatusKind,
    answers: Option<fmi2StatusKind>,
    value: *mut T,
    read: fn(&mobman_fmi::instance::Core<M>) -> T,
) -> fmi2Status {
    entry::<M>(c, call, |inst| match answers {
        Some(k) if k == kind => unsafe { put(value, "value", read(&inst.core)) },
        _ => Err(Error::discard(format!(
            "status kind {kind} is not available here (steps are synchronous)"
        ))),
    })
}

pub unsafe fn get_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    unsafe { status_query::<M, _>(c, Call::GetStatus, kind, None, value, |_| fmi2OK) }
}

pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        status_query::<M, _>(
            c,
            Call::GetRealStatus,
            kind,
            Some(fmi2LastSuccessfulTime),
            value,
            |core| core.time,
        )
    }
}

pub unsafe fn get_integer_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe { status_query::<M, _>(c, Call::GetIntegerStatus, kind, None, value, |_| 0) }
}

pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        status_query::<M, _>(
            c,
            Call::GetBooleanStatus,
            kind,
            Some(fmi2Terminated),
            value,
            |_| fmi2False,
        )
    }
}

pub unsafe fn get_string_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        status_query::<M, _>(c, Call::GetStringStatus, kind, None, value, |_| {
            std::ptr::null()
        })
    }
}

// ---- derivatives -------------------------------------------------------------------------

pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    unknown: *const fmi2ValueReference,
    n_unknown: usize,
    known: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    let call = Call::GetDirectionalDerivative;
    entry::<M>(c, call, |inst| {
        let unknowns = unsafe { slice(unknown, n_unknown, "vUnknown_ref")? };
        let knowns = unsafe { slice(known, n_known, "vKnown_ref")? };
        let dv = unsafe { slice(dv_known, n_known, "dvKnown")? };
        let out = unsafe { slice_mut(dv_unknown, n_unknown, "dvUnknown")? };
        ops::directional_derivative(inst, call.name(), unknowns, knowns, dv, out)
    })
}

pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    n: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    entry::<M>(c, Call::SetRealInputDerivatives, |_| {
        if n == 0 {
            return Ok(());
        }
        Err(Error::new(
            Kind::Unsupported,
            "not supported (canInterpolateInputs=\"false\")",
        ))
    })
}

pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    n: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    entry::<M>(c, Call::GetRealOutputDerivatives, |_| {
        if n == 0 {
            return Ok(());
        }
        Err(Error::new(
            Kind::Unsupported,
            "not supported (maxOutputDerivativeOrder=\"0\")",
        ))
    })
}

// ---- FMU state (the core's group) -------------------------------------------------------

pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    let call = Call::GetFMUstate;
    entry::<M>(c, call, |inst| unsafe {
        ops::get_fmu_state::<M, Call>(inst, call, s)
    })
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    let call = Call::SetFMUstate;
    entry::<M>(c, call, |inst| unsafe {
        ops::set_fmu_state::<M, Call>(inst, call, s)
    })
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    let call = Call::FreeFMUstate;
    entry::<M>(c, call, |inst| unsafe {
        ops::free_fmu_state::<M, Call>(inst, call, s)
    })
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    s: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    entry::<M>(c, Call::SerializedFMUstateSize, |_| unsafe {
        ops::serialized_fmu_state_size::<M, Call>(s, size)
    })
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    s: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    entry::<M>(c, Call::SerializeFMUstate, |_| unsafe {
        ops::serialize_fmu_state::<M, Call>(s, bytes as *mut u8, size)
    })
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    s: *mut fmi2FMUstate,
) -> fmi2Status {
    entry::<M>(c, Call::DeSerializeFMUstate, |_| unsafe {
        ops::deserialize_fmu_state::<M, Call>(bytes as *const u8, size, s)
    })
}
