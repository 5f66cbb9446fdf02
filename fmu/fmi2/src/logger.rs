//! Messages to the importer, through its logger callback only, always with `"%s"` as format.

use crate::sys::{fmi2CallbackFunctions, fmi2Status};
use std::cell::Cell;
use std::ffi::CString;

/// Log categories declared in `modelDescription.xml`, with their descriptions.
pub const CATEGORIES: [(&str, &str); 7] = [
    ("logStatusWarning", "Warnings (fmi2Warning)"),
    ("logStatusDiscard", "Discarded steps (fmi2Discard)"),
    ("logStatusError", "Errors (fmi2Error); always logged"),
    ("logStatusFatal", "Fatal errors (fmi2Fatal); always logged"),
    (
        "logStatusPending",
        "Pending asynchronous steps (never used: steps are synchronous)",
    ),
    ("logFmiCall", "Every fmi2 call with its arguments"),
    ("logAll", "Everything"),
];

const FMI_CALL: usize = 5;
const ALL: usize = 6;

/// The importer's callbacks, which categories are on, and the worst status logged during the
/// current call (a warning makes the call return `fmi2Warning`).
#[derive(Clone)]
pub struct Logger {
    callbacks: fmi2CallbackFunctions,
    instance_name: CString,
    enabled: [bool; CATEGORIES.len()],
    worst: Cell<fmi2Status>,
}

fn sanitize(s: &str) -> CString {
    CString::new(s.replace('\0', "\\0")).unwrap_or_default()
}

impl Logger {
    /// Status categories on; the call trace and `logAll` follow `logging_on`.
    pub fn new(callbacks: fmi2CallbackFunctions, instance_name: &str, logging_on: bool) -> Self {
        let mut enabled = [true; CATEGORIES.len()];
        enabled[FMI_CALL] = logging_on;
        enabled[ALL] = logging_on;
        Logger {
            callbacks,
            instance_name: sanitize(instance_name),
            enabled,
            worst: Cell::new(fmi2Status::fmi2OK),
        }
    }

    /// `fmi2SetDebugLogging`: all categories (none named) or the named ones.
    pub fn set_categories(&mut self, on: bool, names: &[&str]) -> Result<(), String> {
        let mut idx = Vec::with_capacity(names.len());
        for n in names {
            match CATEGORIES.iter().position(|(c, _)| c == n) {
                Some(i) => idx.push(i),
                None => return Err(format!("unknown log category \"{n}\"")),
            }
        }
        if names.is_empty() {
            self.enabled = [on; CATEGORIES.len()];
        }
        for i in idx {
            self.enabled[i] = on;
            if i == ALL {
                self.enabled = [on; CATEGORIES.len()];
            }
        }
        Ok(())
    }

    fn category(status: fmi2Status) -> usize {
        match status {
            fmi2Status::fmi2OK | fmi2Status::fmi2Warning => 0,
            fmi2Status::fmi2Discard => 1,
            fmi2Status::fmi2Error => 2,
            fmi2Status::fmi2Fatal => 3,
            fmi2Status::fmi2Pending => 4,
        }
    }

    fn emit(&self, status: fmi2Status, category: usize, message: &str) {
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let cat = sanitize(CATEGORIES[category].0);
        let msg = sanitize(message);
        // SAFETY: the logger comes from the importer's fmi2CallbackFunctions; every string is
        // NUL-terminated and outlives the call, and the format consumes exactly one string.
        unsafe {
            logger(
                self.callbacks.componentEnvironment,
                self.instance_name.as_ptr(),
                status,
                cat.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            );
        }
    }

    /// A message explaining a non-OK status (errors and fatal errors are never silenced).
    pub fn status(&self, status: fmi2Status, message: &str) {
        let c = Self::category(status);
        if self.enabled[c] || matches!(status, fmi2Status::fmi2Error | fmi2Status::fmi2Fatal) {
            self.emit(status, c, message);
        }
    }

    /// A warning (`logStatusWarning`): logged, and the current call returns at least
    /// `fmi2Warning` (worst status wins, as in the Modelica Reference FMUs).
    pub fn warning(&self, message: &str) {
        self.worst
            .set(self.worst.get().max(fmi2Status::fmi2Warning));
        self.status(fmi2Status::fmi2Warning, message);
    }

    /// The worst status raised by [`Logger::warning`] since the last call of this, which
    /// starts the count again (the layer calls it around every `fmi2*` call).
    pub fn take_worst(&self) -> fmi2Status {
        self.worst.replace(fmi2Status::fmi2OK)
    }

    /// Whether the call trace is on (to avoid formatting it for nothing).
    pub fn tracing(&self) -> bool {
        self.enabled[FMI_CALL] && self.callbacks.logger.is_some()
    }

    /// One line of the call trace (`logFmiCall`).
    pub fn call(&self, message: &str) {
        if self.tracing() {
            self.emit(fmi2Status::fmi2OK, FMI_CALL, message);
        }
    }
}

/// Logs without an instance (for `fmi2Instantiate` failures) through the given callbacks.
pub fn log_without_instance(callbacks: &fmi2CallbackFunctions, instance_name: &str, message: &str) {
    Logger::new(*callbacks, instance_name, false).status(fmi2Status::fmi2Error, message);
}
