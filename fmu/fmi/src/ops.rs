//! What the calls of both standards do to an instance, once the front-end has checked the
//! state (in [`crate::guard::entry`]) and turned its C arguments into slices: the life cycle,
//! values and their checks, stepping, partial derivatives, FMU states and the Model Exchange
//! quantities. Each function refuses before it changes anything.

use crate::edition::Edition;
use crate::error::{Error, Kind, Result};
use crate::guard;
use crate::instance::{tag, Core, Instance, StateBox};
use crate::logger::Logger;
use crate::model::{Model, Values};
use crate::serialize;
use crate::state::{FsmState, Interface};
use crate::variables::{Causality, Variable};
use std::ffi::c_void;
use std::path::PathBuf;

// ---- instances -------------------------------------------------------------------------

/// A new instance of edition `C` as the importer's pointer.
pub fn new_instance<M: Model, C: Edition>(
    name: &str,
    log: Logger,
    resource_dir: Option<PathBuf>,
    interface: Interface,
) -> *mut c_void {
    log.call(&format!(
        "instantiated \"{name}\" ({interface:?}, resources {resource_dir:?})"
    ));
    Box::into_raw(Box::new(Instance::<M> {
        tag: tag::<M, C>(),
        name: name.to_string(),
        log,
        resource_dir,
        core: Core::new(interface),
        error: None,
    })) as *mut c_void
}

/// Frees an instance made by [`new_instance`]; anything else (NULL, another FMU's pointer) is
/// left alone.
///
/// # Safety
/// As for [`crate::guard::instance`].
pub unsafe fn free_instance<M: Model, C: Edition>(c: *mut c_void, call: &str) {
    let Some(inst) = (unsafe { crate::guard::instance::<M, C>(c) }) else {
        return;
    };
    inst.log.call(call);
    inst.tag = 0;
    // SAFETY: the pointer came from Box::into_raw in `new_instance`.
    drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
}

// ---- set-up and life cycle ---------------------------------------------------------------

/// Start and stop time (`fmi2SetupExperiment`, `fmi3EnterInitializationMode`).
pub fn setup_experiment<M: Model>(
    inst: &mut Instance<M>,
    start_time: f64,
    stop_time: Option<f64>,
) -> Result {
    if !start_time.is_finite() {
        return Err(Error::new(
            Kind::BadTime,
            format!("startTime = {} is not finite", g(start_time)),
        ));
    }
    if let Some(stop) = stop_time {
        if !stop.is_finite() || stop < start_time {
            return Err(Error::new(
                Kind::BadTime,
                format!(
                    "stopTime = {} is not a finite time >= startTime = {}",
                    g(stop),
                    g(start_time)
                ),
            ));
        }
    }
    let core = &mut inst.core;
    core.start_time = start_time;
    core.time = start_time;
    core.stop_time = stop_time;
    Ok(())
}

/// The calls that only move the instance to another state (their checks are the state table's).
macro_rules! entering {
    ($($(#[$doc:meta])* $name:ident => $state:ident;)*) => { $(
        $(#[$doc])*
        pub fn $name<M: Model>(inst: &mut Instance<M>) -> Result {
            inst.core.state = FsmState::$state;
            Ok(())
        }
    )* };
}

entering! {
    enter_initialization_mode => InitializationMode;
    /// Model Exchange: Event Mode (from Continuous-Time Mode).
    enter_event_mode => EventMode;
    /// Model Exchange: Continuous-Time Mode (from Event Mode).
    enter_continuous_time_mode => ContinuousTimeMode;
    /// FMI 3.0 Co-Simulation: Step Mode (after Event Mode).
    enter_step_mode => StepComplete;
    terminate => Terminated;
}

/// Initializes the model (on a copy: a refused initialization leaves the instance in
/// initialization mode, where the parameters can still be corrected), then Step Mode (CS) or
/// Event Mode (ME).
pub fn exit_initialization_mode<M: Model>(inst: &mut Instance<M>) -> Result {
    let core = &mut inst.core;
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
}

/// Back to the state right after instantiation, every start value again.
pub fn reset<M: Model>(inst: &mut Instance<M>) -> Result {
    let model = inst.core.model.after_reset();
    inst.core = Core::new(inst.core.interface);
    inst.core.model = model;
    Ok(())
}

// ---- values ------------------------------------------------------------------------------

/// The row of value reference `vr`, if it is of the call's type (`real` or integer).
#[inline]
pub fn variable<M: Model>(vr: u32, real: bool, call: &str) -> Result<&'static Variable> {
    match M::variables().get(vr as usize) {
        Some(v) if v.is_real() == real => Ok(v),
        row => Err(unknown(vr, row, call)),
    }
}

#[cold]
fn unknown(vr: u32, row: Option<&Variable>, call: &str) -> Error {
    let why = match row {
        Some(v) => format!("{} (vr {vr}) is not of the type {call} handles", v.name),
        None => format!("unknown value reference {vr}"),
    };
    Error::new(Kind::UnknownVariable, why)
}

/// Brings the outputs up to date before they are read; in initialization mode, the initial
/// values from a trial initialization on copies.
fn fresh_values<M: Model>(inst: &mut Instance<M>, wants_output: bool) -> Result<Option<Values>> {
    if !wants_output {
        return Ok(None);
    }
    let core = &mut inst.core;
    match core.state {
        FsmState::InitializationMode => {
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

/// The two value types of the tables (FMI 2.0 Real / Integer, FMI 3.0 Float64 / Int32: the
/// same C types), and what each must satisfy to be set.
pub trait Scalar: Copy + std::fmt::Debug {
    const REAL: bool;
    fn read(v: &Values, vr: u32) -> Self;
    fn write(v: &mut Values, vr: u32, x: Self);
    /// Whether `x` may be given to `var` (the success path: no message formed).
    fn accepts(var: &Variable, x: Self) -> bool;
    /// Why `x` cannot be given to `var` (when it does not accept it).
    fn refuse(var: &Variable, x: Self) -> String;
    /// The independent variable's value in this type (only a real can hold time).
    fn time(t: f64) -> Option<Self>;
}

impl Scalar for f64 {
    const REAL: bool = true;
    #[inline]
    fn read(v: &Values, vr: u32) -> Self {
        v.real(vr)
    }
    #[inline]
    fn write(v: &mut Values, vr: u32, x: Self) {
        v.set_real(vr, x)
    }
    #[inline]
    fn accepts(_: &Variable, x: Self) -> bool {
        x.is_finite()
    }
    fn refuse(var: &Variable, x: Self) -> String {
        format!("{} (vr {}) is {x}", var.name, var.vr)
    }
    fn time(t: f64) -> Option<Self> {
        Some(t)
    }
}

impl Scalar for i32 {
    const REAL: bool = false;
    #[inline]
    fn read(v: &Values, vr: u32) -> Self {
        v.integer(vr)
    }
    #[inline]
    fn write(v: &mut Values, vr: u32, x: Self) {
        v.set_integer(vr, x)
    }
    fn accepts(var: &Variable, x: Self) -> bool {
        var.range()
            .is_none_or(|(lo, hi)| (lo..=hi).contains(&(x as f64)))
    }
    fn refuse(var: &Variable, x: Self) -> String {
        let (lo, hi) = var.range().unwrap_or((f64::NEG_INFINITY, f64::INFINITY));
        format!("{} (vr {}) = {x} is outside [{lo}, {hi}]", var.name, var.vr)
    }
    fn time(_: f64) -> Option<Self> {
        None
    }
}

/// The value reference of the independent variable, where the standard declares one (FMI 3.0:
/// the row after the table).
pub type TimeVr = Option<u32>;

/// Reads `vrs` into `out` (checked to be as long) after bringing the outputs up to date, and the
/// `der(...)` rows, when asked for, to the derivatives at the current states and inputs (FMI 2.0
/// section 3.2.2 and FMI 3.0 section 3.2.1 let an importer read them with `Get*` as well).
pub fn get_values<M: Model, T: Scalar>(
    inst: &mut Instance<M>,
    call: &str,
    vrs: &[u32],
    out: &mut [T],
    time_vr: TimeVr,
) -> Result {
    // One pass over the references: each known and of this type, and whether any is an
    // output (to bring up to date) or a derivative (to compute).
    let (mut wants_output, mut wants_der) = (false, false);
    for &r in vrs {
        if Some(r) == time_vr && T::REAL {
            continue;
        }
        let var = variable::<M>(r, T::REAL, call)?;
        wants_output |= var.is_computed();
        wants_der |= var.derivative_of.is_some();
    }
    let mut trial = fresh_values(inst, wants_output)?;
    let table = M::variables();
    if T::REAL && wants_der {
        let mut dx = vec![0.0; M::N_STATES];
        get_derivatives(inst, &mut dx)?;
        let values = trial.get_or_insert_with(|| inst.core.values.clone());
        // The states' order is the order of the `der(...)` rows in the table (the model
        // description's Derivatives list).
        let rows = table.iter().filter(|v| v.derivative_of.is_some());
        for (v, d) in rows.zip(&dx) {
            f64::write(values, v.vr, *d);
        }
    }
    let values = trial.as_ref().unwrap_or(&inst.core.values);
    for (o, &r) in out.iter_mut().zip(vrs) {
        *o = match T::time(inst.core.time) {
            Some(t) if Some(r) == time_vr => t,
            _ => T::read(values, r),
        };
    }
    Ok(())
}

#[cold]
fn not_settable(var: &Variable, state: FsmState, state_name: StateName) -> Error {
    let article = if var.causality == Causality::Input {
        "an"
    } else {
        "a"
    };
    Error::new(
        Kind::NotSettable,
        format!(
            "{} (vr {}) is {article} {:?} and cannot be set in state {}",
            var.name,
            var.vr,
            var.causality,
            state_name(state)
        ),
    )
}

/// The edition's name of a state (only formatted when a call is refused).
pub type StateName = fn(FsmState) -> &'static str;

/// Writes `vals` at `vrs`; every value is checked before any is written.
pub fn set_values<M: Model, T: Scalar>(
    inst: &mut Instance<M>,
    call: &str,
    vrs: &[u32],
    vals: &[T],
    time_vr: TimeVr,
    state_name: StateName,
) -> Result {
    for (&r, &x) in vrs.iter().zip(vals) {
        if Some(r) == time_vr {
            return Err(Error::new(
                Kind::NotSettable,
                format!("time (vr {r}) is the independent variable and cannot be set"),
            ));
        }
        let var = variable::<M>(r, T::REAL, call)?;
        if !var.settable_in(inst.core.state) {
            return Err(not_settable(var, inst.core.state, state_name));
        }
        if !T::accepts(var, x) {
            return Err(Error::new(Kind::BadValue, T::refuse(var, x)));
        }
    }
    if inst.log.tracing() {
        inst.log.call(&format!("{call}({vrs:?} = {vals:?})"));
    }
    for (&r, &x) in vrs.iter().zip(vals) {
        T::write(&mut inst.core.values, r, x);
    }
    inst.core.stale |= !vrs.is_empty();
    Ok(())
}

/// A getter or setter of a type the FMUs have no variables of: any value reference is unknown.
pub fn no_variables_of_type(vrs: &[u32], what: &str) -> Result {
    match vrs.first() {
        Some(vr) => Err(Error::new(
            Kind::UnknownVariable,
            format!("unknown {what} value reference {vr} (this FMU has no {what} variables)"),
        )),
        None => Ok(()),
    }
}

// ---- stepping ----------------------------------------------------------------------------

/// Relative tolerance on communication points and the stop time (rounding of `t + h` sums).
pub const TIME_TOLERANCE: f64 = 1e-9;

fn tolerance(t: f64) -> f64 {
    TIME_TOLERANCE * t.abs().max(1.0)
}

/// One communication step from `t` over `h`. A refusal changes no value (the guard then puts
/// the instance in Error); a step the model began and could not finish moves it to Error
/// (failed) or StepFailed (discarded).
pub fn do_step<M: Model>(inst: &mut Instance<M>, call: &str, t: f64, h: f64) -> Result {
    if inst.log.tracing() {
        inst.log.call(&format!("{call}(t = {t}, h = {h})"));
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
                format!("t + h = {} is beyond stopTime = {}", g(t + h), g(stop)),
            ));
        }
    }
    // No output is brought up to date first: the step does not read them, and a model whose
    // step writes them has them fresh at t + h; the others' are computed when read.
    match core.model.do_step(&mut core.values, t, h, &mut inst.log) {
        Ok(()) => {
            core.time = t + h;
            core.stale &= !M::STEP_WRITES_OUTPUTS;
            Ok(())
        }
        Err(e) => {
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
}

// ---- partial derivatives -----------------------------------------------------------------

/// Whether `vr` is a continuous state: a `der(...)` row names it.
fn is_state<M: Model>(vr: u32) -> bool {
    M::variables().iter().any(|d| d.derivative_of == Some(vr))
}

/// The unknowns must be computed (outputs, `der(...)`), the knowns inputs (or, in Model
/// Exchange, states), the seeds finite.
fn check_partials<M: Model>(
    inst: &Instance<M>,
    call: &str,
    unknowns: &[u32],
    knowns: &[u32],
    seeds: Option<&[f64]>,
) -> Result {
    if !M::PROVIDES_DIRECTIONAL_DERIVATIVE {
        return Err(Error::new(
            Kind::Unsupported,
            "not supported (this FMU provides no partial derivatives)",
        ));
    }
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
    let me = inst.core.interface == Interface::ModelExchange;
    for &r in knowns {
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
    }
    if let Some((i, x)) = seeds
        .into_iter()
        .flatten()
        .enumerate()
        .find(|(_, x)| !x.is_finite())
    {
        return Err(Error::new(Kind::BadValue, format!("seed {i} is {x}")));
    }
    Ok(())
}

/// Runs `f` on the model and values the derivatives are taken at: the instance's, or in
/// initialization mode those of a trial initialization (as the getters answer there).
fn at_current_point<M: Model>(
    inst: &mut Instance<M>,
    f: impl FnOnce(&M, &Values) -> Result,
) -> Result {
    if inst.core.state == FsmState::InitializationMode {
        let (mut model, mut values) = (inst.core.model.clone(), inst.core.values.clone());
        model
            .initialize(&mut values, inst.core.time, &mut inst.log)
            .map_err(|e| e.context("the initial values cannot be computed"))?;
        return f(&model, &values);
    }
    f(&inst.core.model, &inst.core.values)
}

/// `dv_unknown = J dv_known` (`fmi2GetDirectionalDerivative`, `fmi3GetDirectionalDerivative`).
pub fn directional_derivative<M: Model>(
    inst: &mut Instance<M>,
    call: &str,
    unknowns: &[u32],
    knowns: &[u32],
    seed: &[f64],
    sensitivity: &mut [f64],
) -> Result {
    check_partials(inst, call, unknowns, knowns, Some(seed))?;
    at_current_point(inst, |model, values| {
        model.directional_derivative(values, unknowns, knowns, seed, sensitivity)
    })
}

/// `sensitivity = seed^T J` (`fmi3GetAdjointDerivative`): `J`'s columns one known at a time
/// from the model's exact directional derivatives, each dotted with the seed.
pub fn adjoint_derivative<M: Model>(
    inst: &mut Instance<M>,
    call: &str,
    unknowns: &[u32],
    knowns: &[u32],
    seed: &[f64],
    sensitivity: &mut [f64],
) -> Result {
    check_partials(inst, call, unknowns, knowns, Some(seed))?;
    at_current_point(inst, |model, values| {
        let mut unit = vec![0.0; knowns.len()];
        let mut column = vec![0.0; unknowns.len()];
        for (j, s) in sensitivity.iter_mut().enumerate() {
            unit.fill(0.0);
            unit[j] = 1.0;
            model.directional_derivative(values, unknowns, knowns, &unit, &mut column)?;
            *s = seed.iter().zip(&column).map(|(a, b)| a * b).sum();
        }
        Ok(())
    })
}

// ---- FMU state ---------------------------------------------------------------------------

/// The state behind an FMU-state pointer of this FMU and edition, or why not.
///
/// # Safety
/// A non-null `s` must be a state this FMU returned and has not freed; the tag catches others.
pub unsafe fn state_box<'a, M: Model, C: Edition>(s: *mut c_void) -> Result<&'a mut StateBox<M>> {
    if s.is_null() {
        return Err(Error::new(Kind::NullArgument, "FMUstate is NULL"));
    }
    // SAFETY: as documented.
    let b = unsafe { &mut *(s as *mut StateBox<M>) };
    if b.tag != tag::<M, C>() {
        return Err(Error::new(
            Kind::BadFmuState,
            "FMUstate was not made by this FMU (or by its other edition)",
        ));
    }
    Ok(b)
}

/// Stores `core` into `*target`: into the state already there, or a new one.
///
/// # Safety
/// `target` must be NULL or valid; `*target` NULL or a state of this FMU.
pub unsafe fn store_state<M: Model, C: Edition>(target: *mut *mut c_void, core: Core<M>) -> Result {
    if target.is_null() {
        return Err(Error::new(Kind::NullArgument, "FMUstate* is NULL"));
    }
    // SAFETY: checked non-null; the importer passes a valid slot.
    let slot = unsafe { &mut *target };
    if slot.is_null() {
        *slot = Box::into_raw(Box::new(StateBox {
            tag: tag::<M, C>(),
            core,
        })) as *mut c_void;
    } else {
        unsafe { state_box::<M, C>(*slot)? }.core = core;
    }
    Ok(())
}

/// Takes a saved state (of an instance of the same interface).
///
/// # Safety
/// As for [`state_box`].
pub unsafe fn restore_state<M: Model, C: Edition>(
    inst: &mut Instance<M>,
    s: *mut c_void,
) -> Result {
    let saved = &unsafe { state_box::<M, C>(s)? }.core;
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
}

/// Frees `*s` (NULL: nothing to do) and sets it to NULL.
///
/// # Safety
/// As for [`store_state`].
pub unsafe fn free_state<M: Model, C: Edition>(s: *mut *mut c_void) -> Result {
    if s.is_null() {
        return Err(Error::new(Kind::NullArgument, "FMUstate* is NULL"));
    }
    // SAFETY: checked non-null.
    let slot = unsafe { &mut *s };
    if slot.is_null() {
        return Ok(());
    }
    let b = unsafe { state_box::<M, C>(*slot)? };
    b.tag = 0;
    // SAFETY: made by Box::into_raw in `store_state`.
    drop(unsafe { Box::from_raw(*slot as *mut StateBox<M>) });
    *slot = std::ptr::null_mut();
    Ok(())
}

/// Copies the serialized state into `out`, which must be long enough.
pub fn serialize_into<M: Model>(core: &Core<M>, token: &str, out: &mut [u8]) -> Result {
    let data = serialize::to_bytes(core, token)?;
    if out.len() < data.len() {
        return Err(Error::new(
            Kind::BadValue,
            format!(
                "buffer of {} bytes is smaller than the state ({} bytes)",
                out.len(),
                data.len()
            ),
        ));
    }
    out[..data.len()].copy_from_slice(&data);
    Ok(())
}

// ---- Model Exchange ------------------------------------------------------------------------

/// `n` must be the number of continuous states.
pub fn check_n<M: Model>(n: usize, what: &str) -> Result {
    if n == M::N_STATES {
        return Ok(());
    }
    Err(Error::new(
        Kind::BadValue,
        format!(
            "{what} = {n}, but this FMU has {} continuous states",
            M::N_STATES
        ),
    ))
}

/// The model to read the continuous-time quantities of: the instance's, or in initialization
/// mode a trial initialization of a copy (its start values).
fn initialized<M: Model>(inst: &mut Instance<M>) -> Result<Option<(M, Values)>> {
    if inst.core.state != FsmState::InitializationMode {
        return Ok(None);
    }
    let (mut model, mut values) = (inst.core.model.clone(), inst.core.values.clone());
    model
        .initialize(&mut values, inst.core.time, &mut inst.log)
        .map_err(|e| e.context("the initial state cannot be computed"))?;
    Ok(Some((model, values)))
}

pub fn set_time<M: Model>(inst: &mut Instance<M>, time: f64) -> Result {
    if !time.is_finite() {
        return Err(Error::new(
            Kind::BadTime,
            format!("time = {} is not finite", g(time)),
        ));
    }
    // Not refused past a defined stop time (as the standards' words on stopTime would ask):
    // integrators such as fmpy's CVode step past the end internally and call this there, and
    // refusing it makes their Model Exchange runs fail just before the end.
    inst.core.time = time;
    inst.core.stale = true;
    Ok(())
}

pub fn set_continuous_states<M: Model>(inst: &mut Instance<M>, x: &[f64]) -> Result {
    check_n::<M>(x.len(), "nx")?;
    if let Some((i, v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(Error::new(Kind::BadValue, format!("state {i} is {v}")));
    }
    inst.core.model.set_states(x)?;
    inst.core.stale = true;
    Ok(())
}

/// The state derivatives; non-finite ones (inputs far beyond the physical) are refused with
/// Discard, the status both standards give Model Exchange for "outside of its domain", so that
/// an integrator can retry (the FMI 3.0 fuzzer found OK with NaN for a torque of 1.8e308).
pub fn get_derivatives<M: Model>(inst: &mut Instance<M>, dx: &mut [f64]) -> Result {
    check_n::<M>(dx.len(), "nx")?;
    match initialized(inst)? {
        Some((model, values)) => model.derivatives(&values, dx),
        None => inst.core.model.derivatives(&inst.core.values, dx),
    }?;
    match dx.iter().position(|d| !d.is_finite()) {
        None => Ok(()),
        Some(k) => Err(Error::new(
            Kind::Discard,
            format!(
                "derivative {k} is {} at t = {} (inputs beyond the physical?)",
                dx[k], inst.core.time
            ),
        )),
    }
}

pub fn get_continuous_states<M: Model>(inst: &mut Instance<M>, x: &mut [f64]) -> Result {
    check_n::<M>(x.len(), "nx")?;
    match initialized(inst)? {
        Some((model, _)) => model.states(x),
        None => inst.core.model.states(x),
    }
    Ok(())
}

pub fn get_nominals<M: Model>(inst: &mut Instance<M>, x: &mut [f64]) -> Result {
    check_n::<M>(x.len(), "nx")?;
    inst.core.model.nominals(x);
    Ok(())
}

/// The models have no event indicators: only an empty request is answered.
pub fn no_event_indicators(n: usize, what: &str) -> Result {
    if n == 0 {
        return Ok(());
    }
    Err(Error::new(
        Kind::BadValue,
        format!("{what} = {n}, but this FMU has no event indicators"),
    ))
}

// ---- the FMU-state group, as both standards define it ---------------------------------------
// Each front-end's exported function checks its instance through the guard and calls one of
// these with its edition (`C`, whose `token` names the model in a serialized state).

/// `fmi2GetFMUstate` / `fmi3GetFMUState`: a copy of the instance's core into `*s` (a new state,
/// or the one `*s` holds, overwritten).
///
/// # Safety
/// `s` is the importer's pointer: checked for NULL, and `*s` for a state of this FMU.
pub unsafe fn get_fmu_state<M: Model, C: Edition>(
    inst: &mut Instance<M>,
    call: C,
    s: *mut *mut c_void,
) -> Result {
    inst.log.call(call.name());
    unsafe { store_state::<M, C>(s, inst.core.clone()) }
}

/// `fmi2SetFMUstate` / `fmi3SetFMUState`: the instance continues from `s`.
///
/// # Safety
/// As for [`get_fmu_state`].
pub unsafe fn set_fmu_state<M: Model, C: Edition>(
    inst: &mut Instance<M>,
    call: C,
    s: *mut c_void,
) -> Result {
    inst.log.call(call.name());
    unsafe { restore_state::<M, C>(inst, s) }
}

/// `fmi2FreeFMUstate` / `fmi3FreeFMUState`.
///
/// # Safety
/// As for [`get_fmu_state`].
pub unsafe fn free_fmu_state<M: Model, C: Edition>(
    inst: &mut Instance<M>,
    call: C,
    s: *mut *mut c_void,
) -> Result {
    inst.log.call(call.name());
    unsafe { free_state::<M, C>(s) }
}

/// `fmi2SerializedFMUstateSize` / `fmi3SerializedFMUStateSize`, into `*size`.
///
/// # Safety
/// As for [`get_fmu_state`]; `size` is checked for NULL.
pub unsafe fn serialized_fmu_state_size<M: Model, C: Edition>(
    s: *mut c_void,
    size: *mut usize,
) -> Result {
    let b = unsafe { state_box::<M, C>(s)? };
    let n = serialize::to_bytes(&b.core, &C::token::<M>())?.len();
    unsafe { guard::put(size, "size", n) }
}

/// `fmi2SerializeFMUstate` / `fmi3SerializeFMUState`: the checked bytes of `s` into `bytes`.
///
/// # Safety
/// As for [`get_fmu_state`]; `bytes` is checked for NULL and must hold `size` bytes.
pub unsafe fn serialize_fmu_state<M: Model, C: Edition>(
    s: *mut c_void,
    bytes: *mut u8,
    size: usize,
) -> Result {
    let b = unsafe { state_box::<M, C>(s)? };
    let out = unsafe { guard::slice_mut(bytes, size, "serializedState")? };
    serialize_into(&b.core, &C::token::<M>(), out)
}

/// `fmi2DeSerializeFMUstate` / `fmi3DeserializeFMUState`: a state from `size` bytes, refused
/// unless they are exactly what this FMU (model and edition) wrote.
///
/// # Safety
/// `bytes` is checked for NULL and must hold `size` bytes; `s` as for [`get_fmu_state`].
pub unsafe fn deserialize_fmu_state<M: Model, C: Edition>(
    bytes: *const u8,
    size: usize,
    s: *mut *mut c_void,
) -> Result {
    let data = unsafe { guard::slice(bytes, size, "serializedState")? };
    let core = serialize::from_bytes::<M>(data, &C::token::<M>())?;
    unsafe { store_state::<M, C>(s, core) }
}

/// `x` as messages print it: shortest round-trip digits, in exponent form when large or small
/// (`1e308`, not 309 digits).
fn g(x: f64) -> String {
    ryu::Buffer::new().format(x).to_owned()
}
