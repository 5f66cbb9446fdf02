//! The FMI 2.0 functions that FMI 3.0 does not share, called by [`crate::export_fmu!`]
//! (the shared ones the export macro calls in the core's [`mobman_fmi::api`]): instantiation's
//! arguments, `fmi2SetupExperiment`, the step and its status queries, the input and output
//! derivatives, and Model Exchange's `fmi2NewDiscreteStates`.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use crate::state::Call;
use crate::sys::*;
use mobman_fmi::api::Request;
use mobman_fmi::guard::{self, c_str, put};
use mobman_fmi::logger::{self, Sink};
use mobman_fmi::state::Interface;
use mobman_fmi::{ops, Edition, Error, Kind, Model};

use fmi2Status::*;

/// The core's guard, answering in `fmi2Status`. Only called from the exported functions, with
/// the importer's pointer (whose validity the standard promises; the guard checks its tag).
pub(crate) fn entry<M: Model>(
    c: fmi2Component,
    call: Call,
    f: impl FnOnce(&mut mobman_fmi::instance::Instance<M>) -> mobman_fmi::Result,
) -> fmi2Status {
    // SAFETY: see above.
    unsafe { guard::call::<M, Call>(c, call, f) }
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
                Call::status(s),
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
    let interface = match fmu_type {
        x if x == fmi2CoSimulation => Ok(Interface::CoSimulation),
        x if x == fmi2ModelExchange && M::N_STATES > 0 => Ok(Interface::ModelExchange),
        _ => Err(format!("fmuType = {fmu_type}")),
    };
    // SAFETY: the strings are NUL-terminated or NULL (the standard's promise).
    let name = unsafe { c_str(instance_name) }.unwrap_or("");
    let resources = || match unsafe { c_str(resource_location) } {
        None => Ok(None),
        Some(uri) => mobman_fmi::uri::resource_path(uri).map(Some),
    };
    unsafe {
        mobman_fmi::api::instantiate::<M, Call>(Request {
            call: "fmi2Instantiate",
            instance_name,
            token: guid,
            interface,
            checks: Ok(()),
            logging_on: logging_on != fmi2False,
            sink: &|| sink(callbacks, name),
            resources: &resources,
        })
    }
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

/// The status queries (`name(value type) = Call, the kind it answers, how it reads it`).
macro_rules! status_queries {
    ($($name:ident($t:ty) = $call:ident, $answers:expr, $read:expr;)*) => { $(
        pub unsafe fn $name<M: Model>(
            c: fmi2Component,
            kind: fmi2StatusKind,
            value: *mut $t,
        ) -> fmi2Status {
            unsafe { status_query::<M, _>(c, Call::$call, kind, $answers, value, $read) }
        }
    )* };
}

status_queries! {
    get_status(fmi2Status) = GetStatus, None, |_| fmi2OK;
    get_real_status(fmi2Real) = GetRealStatus, Some(fmi2LastSuccessfulTime), |core| core.time;
    get_integer_status(fmi2Integer) = GetIntegerStatus, None, |_| 0;
    get_boolean_status(fmi2Boolean) = GetBooleanStatus, Some(fmi2Terminated), |_| fmi2False;
    get_string_status(fmi2String) = GetStringStatus, None, |_| std::ptr::null();
}

// ---- derivatives -------------------------------------------------------------------------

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

// ---- Model Exchange ----------------------------------------------------------------------

pub unsafe fn new_discrete_states<M: Model>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    entry::<M>(c, Call::NewDiscreteStates, |inst| {
        inst.log.call("fmi2NewDiscreteStates");
        // No discrete states, no time events: the event iteration is over at once.
        unsafe { put(info, "fmi2EventInfo*", fmi2EventInfo::default()) }
    })
}
