//! The reference that the FMI 3.0 and the FMI 2.0 Model Exchange fuzzers share: since every
//! error leaves the Error state, it knows the one state the instance is in, its time and the FMU
//! states taken, and judges each call's status and messages against the edition's table.

use crate::fuzz::counters;
use crate::fuzz_states::{self, Ptr, Slot, StateCall, States};
use crate::watchdog::bounded;
use crate::{Message, Message3};
use std::fmt::Debug;

counters! {
    /// What a run of an exact-state fuzzer reached (summed over sequences).
    pub struct Coverage {
        sequences,
        calls,
        /// Calls refused as illegal in the state.
        illegal,
        /// Other calls answered with an error (bad arguments, failures).
        errors,
        steps_done,
        derivatives,
        reached_error_state,
        states_restored,
    }
}

/// A logged message of either edition, as the judge reads it.
pub trait Logged: Debug {
    type Status: Copy + PartialEq + Debug;
    const OK: Self::Status;
    const ERROR: Self::Status;
    const FATAL: Self::Status;
    fn status(&self) -> Self::Status;
    fn text(&self) -> &str;
    /// Why the message's form is wrong, if it is (FMI 2.0: the format must be `"%s"`).
    fn malformed(&self) -> Option<String> {
        None
    }
}

impl Logged for Message {
    type Status = mobman_fmi2::sys::fmi2Status;
    const OK: Self::Status = Self::Status::fmi2OK;
    const ERROR: Self::Status = Self::Status::fmi2Error;
    const FATAL: Self::Status = Self::Status::fmi2Fatal;
    fn status(&self) -> Self::Status {
        self.status
    }
    fn text(&self) -> &str {
        &self.text
    }
    fn malformed(&self) -> Option<String> {
        (self.format != "%s").then(|| format!("logged with format {:?}", self.format))
    }
}

impl Logged for Message3 {
    type Status = mobman_fmi3::sys::fmi3Status;
    const OK: Self::Status = Self::Status::fmi3OK;
    const ERROR: Self::Status = Self::Status::fmi3Error;
    const FATAL: Self::Status = Self::Status::fmi3Fatal;
    fn status(&self) -> Self::Status {
        self.status
    }
    fn text(&self) -> &str {
        &self.text
    }
}

/// What the reference knows: the state (`S`, with `error` its Error state), the time, the FMU
/// states taken (each with the state and time of then), and what the run reached.
pub struct Reference<S> {
    pub st: S,
    pub error: S,
    pub time: f64,
    pub slots: Vec<Option<Slot<(S, f64)>>>,
    pub seen: Coverage,
}

impl<S: Copy + PartialEq + Debug> Reference<S> {
    /// A fresh instance's reference in state `start`.
    pub fn new(start: S, error: S) -> Self {
        Reference {
            st: start,
            error,
            time: 0.0,
            slots: fuzz_states::pool(),
            seen: Coverage {
                sequences: 1,
                ..Coverage::default()
            },
        }
    }

    /// Judges call `name`, `legal` in the state or not, by its status and messages; every
    /// error moves the reference to Error.
    pub fn judge<M: Logged>(
        &mut self,
        name: &str,
        status: M::Status,
        log: &[M],
        legal: bool,
    ) -> Result<(), String> {
        let illegal = log
            .iter()
            .any(|m| m.text().contains("is not allowed in state"));
        let refused = illegal && status == M::ERROR;
        if !legal && !refused {
            return Err(format!(
                "{name} is illegal in {:?} but gave {status:?}: {log:?}",
                self.st
            ));
        }
        if legal && illegal {
            return Err(format!(
                "{name} is legal in {:?} but was refused: {log:?}",
                self.st
            ));
        }
        let names_earlier = log
            .iter()
            .any(|m| m.text().contains("an earlier call failed"));
        if illegal && self.st == self.error && !names_earlier {
            return Err(format!(
                "{name} refused in Error without naming the earlier error: {log:?}"
            ));
        }
        if status != M::OK && !log.iter().any(|m| m.status() == status) {
            return Err(format!(
                "{name} gave {status:?} with no message of that status: {log:?}"
            ));
        }
        if let Some(why) = log.iter().find_map(|m| m.malformed()) {
            return Err(format!("{name} {why}"));
        }
        if status == M::FATAL {
            return Err(format!("{name} gave {status:?}: {log:?}"));
        }
        self.seen.calls += 1;
        if status == M::ERROR {
            if illegal {
                self.seen.illegal += 1;
            } else {
                self.seen.errors += 1;
            }
            self.st = self.error;
            self.seen.reached_error_state = 1;
        }
        Ok(())
    }
}

/// A run of an exact-state fuzzer: its reference and its edition's FMU-state calls.
pub trait ExactRun {
    type St: Copy + PartialEq + Debug;
    fn reference(&mut self) -> &mut Reference<Self::St>;
    /// Makes one FMU-state call and judges it: whether the FMU answered OK.
    fn state_call(&mut self, call: StateCall<'_>) -> Result<bool, String>;
    /// Frees a state outside the sequence, unjudged.
    fn release_state(&mut self, state: &mut Ptr);
}

impl<R: ExactRun> States for R {
    type Snapshot = (R::St, f64);

    fn slots(&mut self) -> &mut Vec<Option<Slot<(R::St, f64)>>> {
        &mut self.reference().slots
    }

    fn snapshot(&mut self) -> (R::St, f64) {
        let r = self.reference();
        (r.st, r.time)
    }

    fn restore(&mut self, (st, time): (R::St, f64)) {
        let r = self.reference();
        (r.st, r.time) = (st, time);
    }

    fn deserialized(&mut self, accepted: bool) {
        self.reference().seen.states_restored += accepted as usize;
    }

    fn call(&mut self, call: StateCall<'_>) -> Result<bool, String> {
        self.state_call(call)
    }

    fn release(&mut self, state: &mut Ptr) {
        self.release_state(state)
    }
}

/// Drives `ops` through `step` one by one, each under the watchdog, and frees the states left;
/// the first violation, or what the run reached.
pub fn drive<R: ExactRun, O: Debug>(
    id: &str,
    what: &str,
    run: &mut R,
    ops: &[O],
    mut step: impl FnMut(&mut R, &O) -> Result<(), String>,
) -> Result<Coverage, String> {
    let mut outcome = Ok(());
    for (k, op) in ops.iter().enumerate() {
        outcome = bounded(
            || format!("{id}: call {k} of {what}: {op:?}"),
            || step(run, op),
        );
        if let Err(e) = &outcome {
            outcome = Err(format!("call {k} ({op:?}): {e}"));
            break;
        }
    }
    fuzz_states::release_all(run);
    outcome.map(|_| run.reference().seen)
}
