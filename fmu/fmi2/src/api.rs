//! The generic implementation of every `fmi2*` function, called by [`crate::export_fmu!`].
//!
//! Every instance call goes through `entry`: null and tag checks, the state-machine check,
//! `catch_unwind` (no panic crosses the C boundary; a caught one becomes `fmi2Fatal`), the call
//! trace, and the one conversion from [`crate::Error`] to `fmi2Status` with its log message.
//! A refused call changes nothing in the instance.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use crate::error::{Error, Kind, Result};
use crate::instance::{tag, Core, Instance, StateBox};
use crate::logger::{log_without_instance, Logger};
use crate::model::Model;
use crate::serialize;
use crate::state::{Call, FsmState, Interface};
use crate::sys::*;
use crate::variables::{Causality, Variable};
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use fmi2Status::*;

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The guard around every instance call. The call's status is `fmi2OK`, raised to
/// `fmi2Warning` by any warning logged during it, or the error's status.
pub(crate) fn entry<M: Model>(
    c: fmi2Component,
    call: Call,
    f: impl FnOnce(&mut Instance<M>) -> Result,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Error;
    }
    // SAFETY: a non-null fmi2Component is, by the standard, a pointer this FMU returned from
    // fmi2Instantiate and has not freed; the tag check catches a pointer of another FMU.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    if inst.tag != tag::<M>() {
        return fmi2Error;
    }
    if !call.allowed_in(inst.core.state, inst.core.interface) {
        let section = match inst.core.interface {
            Interface::CoSimulation => "Co-Simulation, section 4.2.4",
            Interface::ModelExchange => "Model Exchange, section 3.2.3",
        };
        inst.log.status(
            fmi2Error,
            &format!(
                "{} is not allowed in state {:?} (FMI 2.0 {section})",
                call.name(),
                inst.core.state
            ),
        );
        return fmi2Error;
    }
    inst.log.take_worst();
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(Ok(())) => inst.log.take_worst(),
        Ok(Err(e)) => {
            inst.log.take_worst();
            inst.log
                .status(e.status(), &format!("{}: {}", call.name(), e.message));
            e.status()
        }
        Err(p) => {
            inst.core.state = FsmState::Fatal;
            inst.log.status(
                fmi2Fatal,
                &format!(
                    "{}: internal error (panic: {})",
                    call.name(),
                    panic_text(&*p)
                ),
            );
            fmi2Fatal
        }
    }
}

/// A slice from a C array; `n = 0` gives an empty slice whatever the pointer.
fn null(what: &str, n: usize) -> Error {
    Error::new(
        Kind::NullArgument,
        format!("{what} is NULL with {n} entries"),
    )
}

pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(null(what, n));
    }
    // SAFETY: the importer promises n valid entries behind a non-null pointer.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

pub(crate) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(null(what, n));
    }
    // SAFETY: as in `slice`, for writing.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

unsafe fn c_str<'a>(p: fmi2String) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: a non-null fmi2String is NUL-terminated by the standard.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

pub(crate) fn variable<M: Model>(
    vr: fmi2ValueReference,
    real: bool,
    call: Call,
) -> Result<&'static Variable> {
    let var = M::variables().get(vr as usize);
    match var {
        Some(v) if v.is_real() == real => Ok(v),
        Some(v) => Err(Error::new(
            Kind::UnknownVariable,
            format!(
                "{} (vr {vr}) is not of the type {} handles",
                v.name,
                call.name()
            ),
        )),
        None => Err(Error::new(
            Kind::UnknownVariable,
            format!("unknown value reference {vr}"),
        )),
    }
}

// ---- functions without an instance -------------------------------------------------------

pub fn get_types_platform() -> fmi2String {
    TYPES_PLATFORM.as_ptr()
}

pub fn get_version() -> fmi2String {
    VERSION.as_ptr()
}

/// Decodes `file:///path`, `file:/path` and `file://localhost/path` (percent-escapes included).
pub fn resource_path(uri: &str) -> std::result::Result<PathBuf, String> {
    let url = url::Url::parse(uri)
        .map_err(|e| format!("fmuResourceLocation \"{uri}\" is not a URI ({e})"))?;
    if url.scheme() != "file" {
        return Err(format!("fmuResourceLocation \"{uri}\" is not a file URI"));
    }
    url.to_file_path()
        .map_err(|_| format!("fmuResourceLocation \"{uri}\" names no local path"))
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
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: the strings are NUL-terminated or NULL (checked in c_str).
        let name = unsafe { c_str(instance_name) };
        let fail = |why: String| {
            log_without_instance(
                &callbacks,
                name.unwrap_or(""),
                &format!("fmi2Instantiate: {why}"),
            );
            std::ptr::null_mut()
        };
        let Some(name) = name.filter(|n| !n.is_empty()) else {
            return fail("instanceName is NULL, empty or not UTF-8".into());
        };
        let interface = match fmu_type {
            x if x == fmi2CoSimulation => Interface::CoSimulation,
            x if x == fmi2ModelExchange && M::N_STATES > 0 => Interface::ModelExchange,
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
        let log = Logger::new(callbacks, name, logging_on != fmi2False);
        let resource_dir = match unsafe { c_str(resource_location) } {
            None => None,
            Some(uri) => match resource_path(uri) {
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
        log.call(&format!(
            "fmi2Instantiate(\"{name}\", resources {resource_dir:?})"
        ));
        let inst = Box::new(Instance::<M> {
            tag: tag::<M>(),
            name: name.to_string(),
            log,
            resource_dir,
            core: Core::new(interface),
        });
        Box::into_raw(inst) as fmi2Component
    }));
    result.unwrap_or_else(|p| {
        log_without_instance(
            &callbacks,
            "",
            &format!(
                "fmi2Instantiate: internal error (panic: {})",
                panic_text(&*p)
            ),
        );
        std::ptr::null_mut()
    })
}

pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    // SAFETY: as in `entry`; the tag is checked before taking ownership back.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    if inst.tag != tag::<M>() {
        return;
    }
    inst.log.call("fmi2FreeInstance");
    inst.tag = 0;
    // SAFETY: the pointer came from Box::into_raw in `instantiate`.
    drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
}

// ---- set-up and life cycle ---------------------------------------------------------------

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    entry::<M>(c, Call::SetDebugLogging, |inst| {
        let cats = unsafe { slice(categories, n, "categories")? };
        let mut names = Vec::with_capacity(n);
        for &p in cats {
            names.push(unsafe { c_str(p) }.ok_or_else(|| {
                Error::new(Kind::NullArgument, "a category is NULL or not UTF-8")
            })?);
        }
        inst.log
            .set_categories(logging_on != fmi2False, &names)
            .map_err(|e| Error::new(Kind::BadValue, e))?;
        Ok(())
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
        inst.log.call(&format!(
            "fmi2SetupExperiment(tolerance {}, start {start_time}, stop {})",
            if tolerance_defined != 0 {
                tolerance.to_string()
            } else {
                "-".into()
            },
            if stop_time_defined != 0 {
                stop_time.to_string()
            } else {
                "-".into()
            }
        ));
        if !start_time.is_finite() {
            return Err(Error::new(
                Kind::BadTime,
                format!("startTime = {start_time} is not finite"),
            ));
        }
        let stop = if stop_time_defined != 0 {
            if !stop_time.is_finite() || stop_time < start_time {
                return Err(Error::new(
                    Kind::BadTime,
                    format!(
                        "stopTime = {stop_time} is not a finite time >= startTime = {start_time}"
                    ),
                ));
            }
            Some(stop_time)
        } else {
            None
        };
        inst.core.start_time = start_time;
        inst.core.time = start_time;
        inst.core.stop_time = stop;
        Ok(())
    })
}

pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    entry::<M>(c, Call::EnterInitializationMode, |inst| {
        inst.log.call("fmi2EnterInitializationMode");
        inst.core.state = FsmState::InitializationMode;
        Ok(())
    })
}

pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    entry::<M>(c, Call::ExitInitializationMode, |inst| {
        inst.log.call("fmi2ExitInitializationMode");
        let core = &mut inst.core;
        // On a copy: a refused initialization leaves the instance in initialization mode,
        // where the parameters can still be corrected.
        let (mut model, mut values) = (core.model.clone(), core.values.clone());
        model.initialize(&mut values, core.time, &mut inst.log)?;
        core.model = model;
        core.values = values;
        core.stale = false;
        core.state = match core.interface {
            Interface::CoSimulation => FsmState::StepComplete,
            Interface::ModelExchange => FsmState::EventMode,
        };
        Ok(())
    })
}

pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    entry::<M>(c, Call::Terminate, |inst| {
        inst.log.call("fmi2Terminate");
        inst.core.state = FsmState::Terminated;
        Ok(())
    })
}

pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    entry::<M>(c, Call::Reset, |inst| {
        inst.log.call("fmi2Reset");
        inst.core = Core::new(inst.core.interface);
        Ok(())
    })
}

// ---- values ------------------------------------------------------------------------------

/// Brings the outputs up to date before they are read.
pub(crate) fn fresh_values<M: Model>(
    inst: &mut Instance<M>,
    vrs: &[fmi2ValueReference],
) -> Result<Option<crate::Values>> {
    let wants_output = vrs
        .iter()
        .any(|&vr| M::variables()[vr as usize].is_computed());
    if !wants_output {
        return Ok(None);
    }
    let core = &mut inst.core;
    match core.state {
        FsmState::InitializationMode => {
            // Initial values of the outputs, from a trial initialization on copies.
            let (mut model, mut values) = (core.model.clone(), core.values.clone());
            model
                .initialize(&mut values, core.time, &mut inst.log)
                .map_err(|e| e.context("the initial outputs cannot be computed"))?;
            Ok(Some(values))
        }
        FsmState::StepComplete | FsmState::EventMode | FsmState::ContinuousTimeMode
            if core.stale =>
        {
            core.model
                .update_outputs(&mut core.values, core.time, &mut inst.log)?;
            core.stale = false;
            Ok(None)
        }
        _ => Ok(None),
    }
}

/// The two value types of the tables, and what each must satisfy to be set.
trait Scalar: Copy + std::fmt::Debug {
    const REAL: bool;
    fn read(v: &crate::Values, vr: u32) -> Self;
    fn write(v: &mut crate::Values, vr: u32, x: Self);
    /// Why `x` cannot be given to `var`, if it cannot.
    fn refuse(var: &Variable, x: Self) -> Option<String>;
}

impl Scalar for fmi2Real {
    const REAL: bool = true;
    fn read(v: &crate::Values, vr: u32) -> Self {
        v.real(vr)
    }
    fn write(v: &mut crate::Values, vr: u32, x: Self) {
        v.set_real(vr, x)
    }
    fn refuse(var: &Variable, x: Self) -> Option<String> {
        (!x.is_finite()).then(|| format!("{} (vr {}) is {x}", var.name, var.vr))
    }
}

impl Scalar for fmi2Integer {
    const REAL: bool = false;
    fn read(v: &crate::Values, vr: u32) -> Self {
        v.integer(vr)
    }
    fn write(v: &mut crate::Values, vr: u32, x: Self) {
        v.set_integer(vr, x)
    }
    fn refuse(var: &Variable, x: Self) -> Option<String> {
        let (lo, hi) = var.range()?;
        (!(lo..=hi).contains(&(x as f64)))
            .then(|| format!("{} (vr {}) = {x} is outside [{lo}, {hi}]", var.name, var.vr))
    }
}

unsafe fn get_values<M: Model, T: Scalar>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut T,
) -> fmi2Status {
    entry::<M>(c, call, |inst| {
        let vrs = unsafe { slice(vr, n, "vr")? };
        let out = unsafe { slice_mut(value, n, "value")? };
        for &r in vrs {
            variable::<M>(r, T::REAL, call)?;
        }
        let trial = fresh_values(inst, vrs)?;
        let values = trial.as_ref().unwrap_or(&inst.core.values);
        for (o, &r) in out.iter_mut().zip(vrs) {
            *o = T::read(values, r);
        }
        Ok(())
    })
}

unsafe fn set_values<M: Model, T: Scalar>(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
) -> fmi2Status {
    entry::<M>(c, call, |inst| {
        let vrs = unsafe { slice(vr, n, "vr")? };
        let vals = unsafe { slice(value, n, "value")? };
        // Every value is checked before any is written.
        for (&r, &x) in vrs.iter().zip(vals) {
            let var = variable::<M>(r, T::REAL, call)?;
            check_settable(var, inst.core.state)?;
            if let Some(why) = T::refuse(var, x) {
                return Err(Error::new(Kind::BadValue, why));
            }
        }
        if inst.log.tracing() {
            inst.log
                .call(&format!("{}({vrs:?} = {vals:?})", call.name()));
        }
        for (&r, &x) in vrs.iter().zip(vals) {
            T::write(&mut inst.core.values, r, x);
        }
        inst.core.stale |= n > 0;
        Ok(())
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

/// Boolean and string variables: the FMUs have none, so any value reference is unknown.
fn no_variables_of_this_type(vrs: &[fmi2ValueReference], what: &str) -> Result {
    match vrs.first() {
        Some(vr) => Err(Error::new(
            Kind::UnknownVariable,
            format!("unknown {what} value reference {vr} (this FMU has no {what} variables)"),
        )),
        None => Ok(()),
    }
}

pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    entry::<M>(c, Call::GetBoolean, |_| {
        let vrs = unsafe { slice(vr, n, "vr")? };
        unsafe { slice_mut(value, n, "value")? };
        no_variables_of_this_type(vrs, "Boolean")
    })
}

pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    entry::<M>(c, Call::GetString, |_| {
        let vrs = unsafe { slice(vr, n, "vr")? };
        unsafe { slice_mut(value, n, "value")? };
        no_variables_of_this_type(vrs, "String")
    })
}

fn check_settable(var: &Variable, state: FsmState) -> Result {
    if var.settable_in(state) {
        Ok(())
    } else {
        Err(Error::new(
            Kind::NotSettable,
            format!(
                "{} (vr {}) is a{} {:?} and cannot be set in state {state:?}",
                var.name,
                var.vr,
                if var.causality == Causality::Input {
                    "n"
                } else {
                    ""
                },
                var.causality
            ),
        ))
    }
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
    entry::<M>(c, Call::SetBoolean, |_| {
        let vrs = unsafe { slice(vr, n, "vr")? };
        unsafe { slice(value, n, "value")? };
        no_variables_of_this_type(vrs, "Boolean")
    })
}

pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    entry::<M>(c, Call::SetString, |_| {
        let vrs = unsafe { slice(vr, n, "vr")? };
        unsafe { slice(value, n, "value")? };
        no_variables_of_this_type(vrs, "String")
    })
}

// ---- stepping ----------------------------------------------------------------------------

/// Relative tolerance on communication points and the stop time (rounding of `t + h` sums).
pub const TIME_TOLERANCE: f64 = 1e-9;

fn tolerance(t: f64) -> f64 {
    TIME_TOLERANCE * t.abs().max(1.0)
}

pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    entry::<M>(c, Call::DoStep, |inst| {
        if inst.log.tracing() {
            inst.log.call(&format!("fmi2DoStep(t = {t}, h = {h})"));
        }
        let core = &mut inst.core;
        if !t.is_finite() || !h.is_finite() || h <= 0.0 {
            return Err(Error::new(Kind::BadTime, format!(
                "communicationStepSize = {h} at currentCommunicationPoint = {t}: need a finite point and a step > 0"
            )));
        }
        if (t - core.time).abs() > tolerance(core.time) {
            return Err(Error::new(
                Kind::BadTime,
                format!(
                    "currentCommunicationPoint = {t} differs from the FMU's time {}",
                    core.time
                ),
            ));
        }
        if let Some(stop) = core.stop_time {
            if t + h > stop + tolerance(stop) {
                return Err(Error::new(
                    Kind::BadTime,
                    format!("t + h = {} is beyond stopTime = {stop}", t + h),
                ));
            }
        }
        if core.stale {
            core.model
                .update_outputs(&mut core.values, core.time, &mut inst.log)?;
        }
        match core.model.do_step(&mut core.values, t, h, &mut inst.log) {
            Ok(()) => {
                core.time = t + h;
                core.stale = false;
                Ok(())
            }
            Err(e) => {
                // A refusal leaves the instance as it was; a step begun and not finished
                // does not.
                if e.kind.ends_step() {
                    core.state = if e.kind == Kind::Discard {
                        FsmState::StepFailed
                    } else {
                        FsmState::Error
                    };
                }
                Err(e.context(format_args!("at t = {t}")))
            }
        }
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
    read: fn(&Core<M>) -> T,
) -> fmi2Status {
    entry::<M>(c, call, |inst| match answers {
        Some(k) if k == kind => {
            let out = unsafe { slice_mut(value, 1, "value")? };
            out[0] = read(&inst.core);
            Ok(())
        }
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

// ---- unsupported capabilities ------------------------------------------------------------

/// Whether `vr` is a continuous state: a `der(...)` row names it.
fn is_state<M: Model>(vr: u32) -> bool {
    M::variables().iter().any(|d| d.derivative_of == Some(vr))
}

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
        if !M::PROVIDES_DIRECTIONAL_DERIVATIVE {
            return Err(Error::new(
                Kind::Unsupported,
                "not supported (providesDirectionalDerivative=\"false\")",
            ));
        }
        let unknowns = unsafe { slice(unknown, n_unknown, "vUnknown_ref")? };
        let knowns = unsafe { slice(known, n_known, "vKnown_ref")? };
        let dv = unsafe { slice(dv_known, n_known, "dvKnown")? };
        let out = unsafe { slice_mut(dv_unknown, n_unknown, "dvUnknown")? };
        let me = inst.core.interface == Interface::ModelExchange;
        for &r in unknowns {
            let var = variable::<M>(r, true, call)?;
            if !var.is_computed() {
                return Err(Error::new(
                    Kind::UnknownVariable,
                    format!(
                        "{} (vr {r}) is not an unknown (an output or a derivative)",
                        var.name
                    ),
                ));
            }
        }
        for (&r, &x) in knowns.iter().zip(dv) {
            let var = variable::<M>(r, true, call)?;
            if !(var.causality == Causality::Input || me && is_state::<M>(r)) {
                return Err(Error::new(
                    Kind::UnknownVariable,
                    format!(
                        "{} (vr {r}) is not a known (an input{})",
                        var.name,
                        if me { " or a continuous state" } else { "" }
                    ),
                ));
            }
            if !x.is_finite() {
                return Err(Error::new(
                    Kind::BadValue,
                    format!("dvKnown of {} (vr {r}) is {x}", var.name),
                ));
            }
        }
        if inst.core.state == FsmState::InitializationMode {
            // At the start values, from a trial initialization (as fmi2GetReal answers there).
            let (mut model, mut values) = (inst.core.model.clone(), inst.core.values.clone());
            model
                .initialize(&mut values, inst.core.time, &mut inst.log)
                .map_err(|e| e.context("the initial values cannot be computed"))?;
            return model.directional_derivative(&values, unknowns, knowns, dv, out);
        }
        inst.core
            .model
            .directional_derivative(&inst.core.values, unknowns, knowns, dv, out)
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

// ---- FMU state ---------------------------------------------------------------------------

/// The state behind an `fmi2FMUstate` of this FMU, or why not.
unsafe fn state_box<'a, M: Model>(s: fmi2FMUstate) -> Result<&'a mut StateBox<M>> {
    if s.is_null() {
        return Err(Error::new(Kind::NullArgument, "FMUstate is NULL"));
    }
    // SAFETY: the importer passes a state this FMU returned; the tag check catches others.
    let b = unsafe { &mut *(s as *mut StateBox<M>) };
    if b.tag != tag::<M>() {
        return Err(Error::new(
            Kind::BadFmuState,
            "FMUstate was not made by this FMU",
        ));
    }
    Ok(b)
}

/// Stores `core` into `*target`: into the state already there, or a new one.
unsafe fn store_state<M: Model>(target: *mut fmi2FMUstate, core: Core<M>) -> Result {
    if target.is_null() {
        return Err(Error::new(Kind::NullArgument, "FMUstate* is NULL"));
    }
    // SAFETY: checked non-null; the importer passes a valid fmi2FMUstate slot.
    let slot = unsafe { &mut *target };
    if slot.is_null() {
        *slot = Box::into_raw(Box::new(StateBox {
            tag: tag::<M>(),
            core,
        })) as fmi2FMUstate;
    } else {
        unsafe { state_box::<M>(*slot)? }.core = core;
    }
    Ok(())
}

pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    entry::<M>(c, Call::GetFMUstate, |inst| {
        inst.log.call("fmi2GetFMUstate");
        unsafe { store_state(s, inst.core.clone())? };
        Ok(())
    })
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    entry::<M>(c, Call::SetFMUstate, |inst| {
        inst.log.call("fmi2SetFMUstate");
        let saved = &unsafe { state_box::<M>(s)? }.core;
        if saved.interface != inst.core.interface {
            return Err(Error::new(
                Kind::BadFmuState,
                format!(
                    "the FMUstate was saved by a {:?} instance, this one is {:?}",
                    saved.interface, inst.core.interface
                ),
            ));
        }
        inst.core = saved.clone();
        Ok(())
    })
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    entry::<M>(c, Call::FreeFMUstate, |inst| {
        inst.log.call("fmi2FreeFMUstate");
        if s.is_null() {
            return Err(Error::new(Kind::NullArgument, "FMUstate* is NULL"));
        }
        // SAFETY: checked non-null.
        let slot = unsafe { &mut *s };
        if slot.is_null() {
            return Ok(());
        }
        let b = unsafe { state_box::<M>(*slot)? };
        b.tag = 0;
        // SAFETY: made by Box::into_raw in `store_state`.
        drop(unsafe { Box::from_raw(*slot as *mut StateBox<M>) });
        *slot = std::ptr::null_mut();
        Ok(())
    })
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    s: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    entry::<M>(c, Call::SerializedFMUstateSize, |_| {
        let b = unsafe { state_box::<M>(s)? };
        let out = unsafe { slice_mut(size, 1, "size")? };
        out[0] = serialize::to_bytes(&b.core)?.len();
        Ok(())
    })
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    s: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    entry::<M>(c, Call::SerializeFMUstate, |_| {
        let b = unsafe { state_box::<M>(s)? };
        let data = serialize::to_bytes(&b.core)?;
        if size < data.len() {
            return Err(Error::new(
                Kind::BadValue,
                format!(
                    "buffer of {size} bytes is smaller than the state ({} bytes)",
                    data.len()
                ),
            ));
        }
        let out = unsafe { slice_mut(bytes as *mut u8, data.len(), "serializedState")? };
        out.copy_from_slice(&data);
        Ok(())
    })
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    s: *mut fmi2FMUstate,
) -> fmi2Status {
    entry::<M>(c, Call::DeSerializeFMUstate, |_| {
        let data = unsafe { slice(bytes as *const u8, size, "serializedState")? };
        let core = serialize::from_bytes::<M>(data)?;
        unsafe { store_state(s, core)? };
        Ok(())
    })
}
