//! The reference that the FMI 3.0 and the FMI 2.0 Model Exchange fuzzers share: since every
//! error leaves the Error state, it knows the one state the instance is in, its time and the FMU
//! states taken, and judges each call's status and messages against the edition's table.

use crate::fmi3::Instance3;
use crate::fuzz::odd_real;
pub use crate::fuzz::Coverage;
use crate::fuzz_states::{self, Ptr, Slot, StateCall, States};
use crate::watchdog::bounded;
use crate::{Instance, Message, Message3};
use mobman_fmi2::sys::fmi2Status;
use mobman_fmi3::sys::fmi3Status;
use proptest::prelude::*;
use std::fmt::Debug;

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

/// The [`Logged`] of an edition's captured message `$msg` (fields `status` and `text`), its
/// status type and the names of OK, Error and Fatal; then any further methods.
macro_rules! logged {
    ($msg:ident, $status:ident: $ok:ident, $error:ident, $fatal:ident; $($more:tt)*) => {
        impl Logged for $msg {
            type Status = $status;
            const OK: $status = $status::$ok;
            const ERROR: $status = $status::$error;
            const FATAL: $status = $status::$fatal;
            fn status(&self) -> $status {
                self.status
            }
            fn text(&self) -> &str {
                &self.text
            }
            $($more)*
        }
    };
}

logged!(Message, fmi2Status: fmi2OK, fmi2Error, fmi2Fatal;
    fn malformed(&self) -> Option<String> {
        (self.format != "%s").then(|| format!("logged with format {:?}", self.format))
    }
);
logged!(Message3, fmi3Status: fmi3OK, fmi3Error, fmi3Fatal;);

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

/// The continuous-time calls both editions' Model Exchange have alike.
#[derive(Debug, Clone)]
pub enum MeOp {
    /// `SetTime` at the reference's time plus `offset`.
    SetTime {
        offset: f64,
    },
    /// The continuous states `delta`, `2 delta`, ..., one too many with `extra`.
    SetStates {
        delta: f64,
        extra: bool,
    },
    /// The derivatives, one too many with `extra`.
    Derivatives {
        extra: bool,
    },
    States,
    Nominals,
}

/// The calls of [`MeOp`], the state vectors' own the most often.
pub fn me_op() -> impl Strategy<Value = MeOp> {
    prop_oneof![
        8 => prop_oneof![8 => 0.0..1e-2f64, 1 => odd_real()].prop_map(|offset| MeOp::SetTime { offset }),
        8 => (prop_oneof![8 => -1e-3..1e-3f64, 1 => odd_real()], prop::bool::weighted(0.1))
            .prop_map(|(delta, extra)| MeOp::SetStates { delta, extra }),
        8 => prop::bool::weighted(0.1).prop_map(|extra| MeOp::Derivatives { extra }),
        1 => Just(MeOp::States),
        1 => Just(MeOp::Nominals),
    ]
}

/// One call of [`MeOp`] with its arguments, for the edition's C API.
pub enum MeCall<'a> {
    SetTime(f64),
    SetStates(&'a [f64]),
    Derivatives(&'a mut [f64]),
    States(&'a mut [f64]),
    Nominals(&'a mut [f64]),
}

/// An instance of one edition as the exact-state fuzzers call it: its log and its C calls.
pub trait Api {
    type Log: Logged;
    /// The messages logged since the last call.
    fn take_log(&self) -> Vec<Self::Log>;
    /// One FMU-state call: the function's name and its status.
    fn state_api(&self, call: StateCall<'_>) -> (&'static str, <Self::Log as Logged>::Status);
    /// One Model Exchange call: the function's name and its status.
    fn me_api(&self, call: MeCall<'_>) -> (&'static str, <Self::Log as Logged>::Status);
    /// Frees a state outside the sequence, unjudged.
    fn release_state(&self, state: &mut Ptr);
}

/// The [`Api`] of an edition's test instance `$inst` (its messages `$log`, its status type, its
/// [`StateCall`] method, its derivatives function), with the edition's names of the Model
/// Exchange calls in [`MeCall`]'s order.
macro_rules! exact_api {
    ($inst:ident, $log:ident, $status:ty, $state:ident, $der:ident; $($name:literal)*) => {
        impl Api for $inst<'_> {
            type Log = $log;
            fn take_log(&self) -> Vec<$log> {
                self.take_messages()
            }
            fn state_api(&self, call: StateCall<'_>) -> (&'static str, $status) {
                call.$state(self)
            }
            fn me_api(&self, call: MeCall<'_>) -> (&'static str, $status) {
                let (a, c, n) = (&self.fmu.api, self.c, [$($name),*]);
                match call {
                    MeCall::SetTime(t) => (n[0], unsafe { (a.set_time)(c, t) }),
                    MeCall::SetStates(x) => (n[1], unsafe {
                        (a.set_continuous_states)(c, x.as_ptr(), x.len())
                    }),
                    MeCall::Derivatives(d) => (n[2], unsafe { (a.$der)(c, d.as_mut_ptr(), d.len()) }),
                    MeCall::States(x) => (n[3], unsafe {
                        (a.get_continuous_states)(c, x.as_mut_ptr(), x.len())
                    }),
                    MeCall::Nominals(x) => (n[4], unsafe {
                        (a.get_nominals_of_continuous_states)(c, x.as_mut_ptr(), x.len())
                    }),
                }
            }
            fn release_state(&self, state: &mut Ptr) {
                unsafe { (self.fmu.api.free_fmu_state)(self.c, state) };
            }
        }
    };
}

exact_api!(Instance, Message, fmi2Status, fmi2, get_derivatives; "fmi2SetTime"
    "fmi2SetContinuousStates" "fmi2GetDerivatives" "fmi2GetContinuousStates"
    "fmi2GetNominalsOfContinuousStates");
exact_api!(Instance3, Message3, fmi3Status, fmi3, get_continuous_state_derivatives; "fmi3SetTime"
    "fmi3SetContinuousStates" "fmi3GetContinuousStateDerivatives" "fmi3GetContinuousStates"
    "fmi3GetNominalsOfContinuousStates");

/// A run of an exact-state fuzzer: its reference, its instance and the edition's table.
pub trait ExactRun {
    type St: Copy + PartialEq + Debug;
    type Instance: Api;
    fn reference(&mut self) -> &mut Reference<Self::St>;
    fn instance(&self) -> &Self::Instance;
    /// Whether the edition's table allows `call` in `st` (for this interface).
    fn allowed(&self, call: &str, st: Self::St) -> bool;
}

/// The [`ExactRun`] of a fuzzer's `Run` struct, whose field `r` is its reference and `i` its
/// instance (of type `$inst`), with the edition's state enum `St`; `|run, call, st| allowed`
/// says whether the table allows `call` in `st`.
macro_rules! exact_run {
    ($inst:ident, |$run:pat_param, $call:ident, $st:ident| $allowed:expr) => {
        impl<'a> ExactRun for Run<'a> {
            type St = St;
            type Instance = $inst<'a>;
            fn reference(&mut self) -> &mut Reference<St> {
                &mut self.r
            }
            fn instance(&self) -> &$inst<'a> {
                &self.i
            }
            fn allowed(&self, $call: &str, $st: St) -> bool {
                let $run = self;
                $allowed
            }
        }
    };
}
pub(crate) use exact_run;

/// The status type of a run's edition.
pub type Status<R> = <<<R as ExactRun>::Instance as Api>::Log as Logged>::Status;

/// Judges one call of `run` against its reference ([`Reference::judge`]).
pub fn check<R: ExactRun>(run: &mut R, name: &str, status: Status<R>) -> Result<(), String> {
    let log = run.instance().take_log();
    let st = run.reference().st;
    let legal = run.allowed(name, st);
    run.reference().judge(name, status, &log, legal)
}

/// Makes the Model Exchange call `op` on an instance of `n` continuous states and judges it:
/// a time set with OK is the reference's, a derivative read with OK must be finite.
pub fn apply_me<R: ExactRun>(run: &mut R, op: &MeOp, n: usize) -> Result<(), String> {
    let ok = <<R::Instance as Api>::Log as Logged>::OK;
    let mut out = vec![0.0f64; n + 1];
    let (name, status) = match op {
        MeOp::SetTime { offset } => {
            let t = run.reference().time + offset;
            let (name, status) = run.instance().me_api(MeCall::SetTime(t));
            if status == ok {
                run.reference().time = t;
            }
            (name, status)
        }
        MeOp::SetStates { delta, extra } => {
            let x: Vec<f64> = (0..n + 1).map(|k| delta * (k as f64 + 1.0)).collect();
            run.instance()
                .me_api(MeCall::SetStates(&x[..n + *extra as usize]))
        }
        MeOp::Derivatives { extra } => {
            let m = n + *extra as usize;
            let (name, status) = run.instance().me_api(MeCall::Derivatives(&mut out[..m]));
            if status == ok {
                run.reference().seen.derivatives += 1;
                if let Some(x) = out[..m].iter().find(|x| !x.is_finite()) {
                    return Err(format!("the derivatives gave OK and {x}"));
                }
            }
            (name, status)
        }
        MeOp::States => run.instance().me_api(MeCall::States(&mut out[..n])),
        MeOp::Nominals => run.instance().me_api(MeCall::Nominals(&mut out[..n])),
    };
    check(run, name, status)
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
        let seen = &mut self.reference().seen;
        seen.states_restored += accepted as usize;
        seen.states_refused += !accepted as usize;
    }

    fn call(&mut self, call: StateCall<'_>) -> Result<bool, String> {
        let (name, status) = self.instance().state_api(call);
        check(self, name, status)?;
        Ok(status == <<R::Instance as Api>::Log as Logged>::OK)
    }

    fn release(&mut self, state: &mut Ptr) {
        self.instance().release_state(state)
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
