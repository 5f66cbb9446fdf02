//! The one guard around every instance call of either front-end: null and tag checks, the
//! state-machine check, `catch_unwind` (no panic crosses the C boundary; a caught one becomes
//! Fatal), and the one conversion from [`crate::Error`] to a status with its log message.
//! Every call that answers Error leaves the instance in the Error state, as both standards say
//! ("the simulation cannot be continued"): there only what the edition's table allows (FMI
//! 3.0: restoring an FMU state, freeing one, reset; FMI 2.0 also reading values for
//! diagnosis) is answered, every other call refused with the earlier error's message. Also the
//! checked views of C arguments.

use crate::edition::Edition;
use crate::error::{Error, Kind, Result};
use crate::instance::{tag, Instance};
use crate::model::Model;
use crate::state::FsmState;
use crate::Status;
use std::ffi::{c_char, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The text of a caught panic.
pub fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into())
}

/// The instance behind a C pointer of edition `C`, if it is one.
///
/// # Safety
/// A non-null `c` must be a pointer this FMU returned from instantiation and has not freed
/// (the standard's promise); the tag check catches a pointer of another FMU or edition.
pub unsafe fn instance<'a, M: Model, C: Edition>(c: *mut c_void) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: as documented.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    (inst.tag == tag::<M, C>()).then_some(inst)
}

/// The guard, answering in the edition's status type: what every exported instance call
/// goes through.
///
/// # Safety
/// As for [`instance`].
pub unsafe fn call<M: Model, C: Edition>(
    c: *mut c_void,
    call: C,
    f: impl FnOnce(&mut Instance<M>) -> Result,
) -> C::Status {
    C::status(unsafe { entry::<M, C>(c, call, f) })
}

/// The guard. The call's status is OK, raised to Warning by any warning logged during it, or
/// the error's status.
///
/// # Safety
/// As for [`instance`].
pub unsafe fn entry<M: Model, C: Edition>(
    c: *mut c_void,
    call: C,
    f: impl FnOnce(&mut Instance<M>) -> Result,
) -> Status {
    let Some(inst) = (unsafe { instance::<M, C>(c) }) else {
        return Status::Error;
    };
    let (state, interface) = (inst.core.state, inst.core.interface);
    if !call.allowed_in(state, interface) {
        let mut text = format!(
            "{} is not allowed in state {} ({})",
            call.name(),
            C::state_name(state),
            C::rule(interface)
        );
        if state == FsmState::Error {
            let earlier = inst
                .error
                .as_deref()
                .unwrap_or("an FMU state taken in the Error state was restored");
            text += &format!(
                ": an earlier call failed ({earlier}); only {} may follow",
                C::after_error(interface)
            );
        }
        return fail(inst, text);
    }
    inst.log.take_worst();
    let status = match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(Ok(())) => inst.log.take_worst(),
        Ok(Err(e)) if e.status() == Status::Error => {
            inst.log.take_worst();
            fail(inst, format!("{}: {}", call.name(), e.message))
        }
        Ok(Err(e)) => {
            inst.log.take_worst();
            inst.log
                .status(e.status(), &format!("{}: {}", call.name(), e.message));
            e.status()
        }
        Err(p) => {
            inst.core.state = FsmState::Fatal;
            inst.log.status(
                Status::Fatal,
                &format!(
                    "{}: internal error (panic: {})",
                    call.name(),
                    panic_text(&*p)
                ),
            );
            Status::Fatal
        }
    };
    // Reset and a restored FMU state leave the Error state, and its message with it.
    if inst.core.state != FsmState::Error {
        inst.error = None;
    }
    status
}

/// Logs `text` as an error and leaves the instance in the Error state (Fatal stays Fatal),
/// remembering the first error's message.
fn fail<M: Model>(inst: &mut Instance<M>, text: String) -> Status {
    inst.log.status(Status::Error, &text);
    if inst.core.state != FsmState::Fatal {
        inst.core.state = FsmState::Error;
        inst.error.get_or_insert(text);
    }
    Status::Error
}

fn null(what: &str, n: usize) -> Error {
    Error::new(
        Kind::NullArgument,
        format!("{what} is NULL with {n} entries"),
    )
}

/// A slice from a C array; `n = 0` gives an empty slice whatever the pointer.
///
/// # Safety
/// A non-null `p` must point to `n` valid entries (the importer's promise).
pub unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T]> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(null(what, n));
    }
    // SAFETY: as documented.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// As [`slice()`], for writing.
///
/// # Safety
/// As for [`slice()`].
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T]> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(null(what, n));
    }
    // SAFETY: as in `slice`, for writing.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// One value written through a C pointer (an out-argument).
///
/// # Safety
/// A non-null `p` must be valid for writing.
pub unsafe fn put<T>(p: *mut T, what: &str, x: T) -> Result {
    let out = unsafe { slice_mut(p, 1, what)? };
    out[0] = x;
    Ok(())
}

/// A C string, if it is not NULL and is UTF-8.
///
/// # Safety
/// A non-null `p` must be NUL-terminated (the standard's promise).
pub unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        return None;
    }
    // SAFETY: as documented.
    unsafe { CStr::from_ptr(p) }.to_str().ok()
}

/// The C strings of an array (`fmi*SetDebugLogging`'s categories), each checked.
///
/// # Safety
/// As for [`slice()`] and [`c_str`].
pub unsafe fn c_strs<'a>(p: *const *const c_char, n: usize, what: &str) -> Result<Vec<&'a str>> {
    let ptrs = unsafe { slice(p, n, what)? };
    ptrs.iter()
        .map(|&s| {
            unsafe { c_str(s) }.ok_or_else(|| {
                Error::new(
                    Kind::NullArgument,
                    format!("an entry of {what} is NULL or not UTF-8"),
                )
            })
        })
        .collect()
}
