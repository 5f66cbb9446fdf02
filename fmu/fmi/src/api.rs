//! The calls both standards define alike, at the C level: an edition's exported function
//! passes its pointers and its [`Edition`] call here, the guard checks the state and catches
//! panics, [`crate::ops`] does the work, and the answer is the edition's status. What differs
//! between the standards (their other arguments, their other functions) stays in the
//! front-ends.

#![allow(clippy::missing_safety_doc, clippy::too_many_arguments)]

use crate::edition::Edition;
use crate::guard::{self, c_str, c_strs, put, slice, slice_mut};
use crate::instance::Instance;
use crate::logger::{Logger, Sink};
use crate::model::Model;
use crate::state::Interface;
use crate::{ops, Error, Kind, Result, Status};
use std::ffi::{c_char, c_void};
use std::path::PathBuf;

type C<T> = *mut T;

/// A C Boolean of either standard (FMI 2.0's `int`, FMI 3.0's `bool`).
pub trait CBool: Copy + Default {
    fn is_true(self) -> bool;
}

impl CBool for i32 {
    fn is_true(self) -> bool {
        self != 0
    }
}

impl CBool for bool {
    fn is_true(self) -> bool {
        self
    }
}

// ---- instances -------------------------------------------------------------------------

/// What an instantiation asks for, as the edition's function received it.
pub struct Request<'a> {
    /// The C function, for messages.
    pub call: &'static str,
    pub instance_name: *const c_char,
    /// GUID (FMI 2.0) or instantiation token (FMI 3.0).
    pub token: *const c_char,
    /// The interface asked for, or why it cannot be had.
    pub interface: std::result::Result<Interface, String>,
    /// The edition's other checks (FMI 3.0 Co-Simulation's flags).
    pub checks: std::result::Result<(), String>,
    pub logging_on: bool,
    /// The importer's callback, as the core's sink (made anew for each logger).
    pub sink: &'a dyn Fn() -> Option<Sink>,
    /// The resource folder from the edition's argument (a URI or a path), or why not.
    pub resources: &'a dyn Fn() -> std::result::Result<Option<PathBuf>, String>,
}

/// Checks an instantiation and makes the instance, or logs why not and returns NULL. The
/// checks: the interface, the instance name (not blank), the token, the edition's own.
///
/// # Safety
/// The strings are NULL or NUL-terminated (the standard's promise).
pub unsafe fn instantiate<M: Model, E: Edition>(r: Request) -> *mut c_void {
    let fail = |why: String| {
        Logger::new((r.sink)(), E::CATEGORIES, false)
            .status(Status::Error, &format!("{}: {why}", r.call));
        std::ptr::null_mut()
    };
    let made = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let interface = match &r.interface {
            Ok(i) => *i,
            Err(asked) => {
                let what = if M::N_STATES > 0 {
                    "Co-Simulation and Model Exchange"
                } else {
                    "Co-Simulation only"
                };
                let id = M::INFO.model_identifier;
                return fail(format!("{id} supports {what} ({asked})"));
            }
        };
        // SAFETY: as documented.
        let Some(name) = unsafe { c_str(r.instance_name) }.filter(|n| !n.trim().is_empty()) else {
            return fail("instanceName is NULL, blank or not UTF-8".into());
        };
        let expected = E::token::<M>();
        match unsafe { c_str(r.token) } {
            Some(t) if t == expected => {}
            Some(t) => {
                let what = E::ARGS.token;
                return fail(format!(
                    "{what} \"{t}\" does not match this FMU's \"{expected}\""
                ));
            }
            None => return fail(format!("{} is NULL", E::ARGS.token)),
        }
        if let Err(why) = &r.checks {
            return fail(why.clone());
        }
        let log = Logger::new((r.sink)(), E::CATEGORIES, r.logging_on);
        // The models need no resources, so a bad location does not stop instantiation.
        let resource_dir = (r.resources)().unwrap_or_else(|why| {
            log.warning(&format!("{}: {why}; going on without resources", r.call));
            None
        });
        ops::new_instance::<M, E>(name, log, resource_dir, interface)
    }));
    made.unwrap_or_else(|p| {
        let why = format!("internal error (panic: {})", guard::panic_text(&*p));
        fail(why)
    })
}

pub unsafe fn free_instance<M: Model, E: Edition>(c: *mut c_void, call: &str) {
    unsafe { ops::free_instance::<M, E>(c, call) }
}

pub unsafe fn set_debug_logging<M: Model, E: Edition>(
    c: *mut c_void,
    call: E,
    on: bool,
    n: usize,
    categories: *const *const c_char,
) -> E::Status {
    unsafe {
        guard::call::<M, E>(c, call, |inst| {
            let names = c_strs(categories, n, "categories")?;
            inst.log
                .set_categories(on, &names)
                .map_err(|e| Error::new(Kind::BadValue, e))
        })
    }
}

/// A call that is one operation of the life cycle (`fmi*Terminate`, `fmi*Reset`, entering and
/// leaving a mode), traced by its name.
pub unsafe fn transition<M: Model, E: Edition>(
    c: *mut c_void,
    call: E,
    op: fn(&mut Instance<M>) -> Result,
) -> E::Status {
    unsafe {
        guard::call::<M, E>(c, call, |inst| {
            inst.log.call(call.name());
            op(inst)
        })
    }
}

// ---- values ------------------------------------------------------------------------------

/// `nValues` (FMI 3.0; FMI 2.0 passes `n` twice) must be the number of scalar values the value
/// references name (one each: the FMUs have no arrays).
fn check_n_values(n_vr: usize, n_values: usize) -> Result {
    if n_values == n_vr {
        return Ok(());
    }
    Err(Error::new(
        Kind::BadValue,
        format!("nValues = {n_values}, but the {n_vr} value references name {n_vr} scalar values"),
    ))
}

/// The getters of the tables' two types (Real / Float64, Integer / Int32).
pub unsafe fn get_values<M: Model, E: Edition, T: ops::Scalar>(
    c: *mut c_void,
    call: E,
    vr: *const u32,
    n_vr: usize,
    values: C<T>,
    n_values: usize,
) -> E::Status {
    unsafe {
        guard::call::<M, E>(c, call, |inst| {
            check_n_values(n_vr, n_values)?;
            let vrs = slice(vr, n_vr, E::ARGS.value_references)?;
            let out = slice_mut(values, n_values, E::ARGS.values)?;
            ops::get_values(inst, call.name(), vrs, out, E::time_vr::<M>())
        })
    }
}

/// The setters of the tables' two types.
pub unsafe fn set_values<M: Model, E: Edition, T: ops::Scalar>(
    c: *mut c_void,
    call: E,
    vr: *const u32,
    n_vr: usize,
    values: *const T,
    n_values: usize,
) -> E::Status {
    unsafe {
        guard::call::<M, E>(c, call, |inst| {
            check_n_values(n_vr, n_values)?;
            let vrs = slice(vr, n_vr, E::ARGS.value_references)?;
            let vals = slice(values, n_values, E::ARGS.values)?;
            ops::set_values(
                inst,
                call.name(),
                vrs,
                vals,
                E::time_vr::<M>(),
                E::state_name,
            )
        })
    }
}

/// A getter or setter of a type the FMUs have no variables of: any value reference is
/// unknown. `what` is the type's name.
pub unsafe fn none_of_type<M: Model, E: Edition, T>(
    c: *mut c_void,
    call: E,
    vr: *const u32,
    n_vr: usize,
    values: *const T,
    n_values: usize,
    what: &str,
) -> E::Status {
    unsafe {
        guard::call::<M, E>(c, call, |_| {
            check_n_values(n_vr, n_values)?;
            let vrs = slice(vr, n_vr, E::ARGS.value_references)?;
            slice(values, n_values, E::ARGS.values)?;
            ops::no_variables_of_type(vrs, what)
        })
    }
}

// ---- derivatives -------------------------------------------------------------------------

/// `fmi*GetDirectionalDerivative` (`sensitivity = J seed`) and `fmi3GetAdjointDerivative`
/// (`sensitivity = seed^T J`), with their lengths checked (FMI 2.0 passes no lengths of its
/// own for seed and sensitivity: they are those of the knowns and the unknowns).
pub unsafe fn partial_derivative<M: Model, E: Edition>(
    c: *mut c_void,
    call: E,
    adjoint: bool,
    unknowns: *const u32,
    n_unknowns: usize,
    knowns: *const u32,
    n_knowns: usize,
    seed: *const f64,
    n_seed: usize,
    sensitivity: C<f64>,
    n_sensitivity: usize,
) -> E::Status {
    unsafe {
        guard::call::<M, E>(c, call, |inst| {
            let (seed_len, out_len) = if adjoint {
                (n_unknowns, n_knowns)
            } else {
                (n_knowns, n_unknowns)
            };
            if n_seed != seed_len || n_sensitivity != out_len {
                return Err(Error::new(
                    Kind::BadValue,
                    format!(
                        "nSeed = {n_seed} and nSensitivity = {n_sensitivity}, but {n_unknowns} \
                         unknowns and {n_knowns} knowns need {seed_len} and {out_len}"
                    ),
                ));
            }
            let unknowns = slice(unknowns, n_unknowns, "unknowns")?;
            let knowns = slice(knowns, n_knowns, "knowns")?;
            let seed = slice(seed, n_seed, "seed")?;
            let out = slice_mut(sensitivity, n_sensitivity, "sensitivity")?;
            let name = call.name();
            if adjoint {
                ops::adjoint_derivative(inst, name, unknowns, knowns, seed, out)
            } else {
                ops::directional_derivative(inst, name, unknowns, knowns, seed, out)
            }
        })
    }
}

/// `fmi2GetRealOutputDerivatives` / `fmi3GetOutputDerivatives`: not provided.
pub unsafe fn no_output_derivatives<M: Model, E: Edition>(
    c: *mut c_void,
    call: E,
    n_vr: usize,
    n_values: usize,
) -> E::Status {
    unsafe {
        guard::call::<M, E>(c, call, |_| {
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
}

// ---- Model Exchange ------------------------------------------------------------------------

pub unsafe fn set_continuous_states<M: Model, E: Edition>(
    c: *mut c_void,
    call: E,
    x: *const f64,
    nx: usize,
) -> E::Status {
    unsafe {
        guard::call::<M, E>(c, call, |inst| {
            ops::check_n::<M>(nx, E::ARGS.n_states)?;
            let x = slice(x, nx, E::ARGS.states)?;
            ops::set_continuous_states(inst, x)
        })
    }
}

/// The getters of one vector of `N_STATES` reals (states, derivatives, nominals): `get`
/// fills it.
pub unsafe fn state_vector<M: Model, E: Edition>(
    c: *mut c_void,
    call: E,
    x: C<f64>,
    nx: usize,
    get: fn(&mut Instance<M>, &mut [f64]) -> Result,
) -> E::Status {
    unsafe {
        guard::call::<M, E>(c, call, |inst| {
            ops::check_n::<M>(nx, E::ARGS.n_states)?;
            let out = slice_mut(x, nx, E::ARGS.states)?;
            get(inst, out)
        })
    }
}

pub unsafe fn get_event_indicators<M: Model, E: Edition>(
    c: *mut c_void,
    call: E,
    n: usize,
) -> E::Status {
    unsafe {
        guard::call::<M, E>(c, call, |_| {
            ops::no_event_indicators(n, E::ARGS.n_event_indicators)
        })
    }
}

/// `fmi*CompletedIntegratorStep`: no events, never a request to stop (`B` is the edition's
/// Boolean, false by default).
pub unsafe fn completed_integrator_step<M: Model, E: Edition, B: Default>(
    c: *mut c_void,
    call: E,
    enter_event_mode: C<B>,
    terminate_simulation: C<B>,
) -> E::Status {
    unsafe {
        guard::call::<M, E>(c, call, |_| {
            put(enter_event_mode, "enterEventMode", B::default())?;
            put(terminate_simulation, "terminateSimulation", B::default())
        })
    }
}
