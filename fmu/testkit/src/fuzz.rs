//! A stateful property-based fuzzer of one FMU through the C ABI (issue 14).
//!
//! proptest generates sequences of FMI calls, legal and illegal, with odd arguments (NaN, inf,
//! huge and tiny values and steps, unknown value references, NULLs, garbage and altered
//! serialized states, calls in the wrong state and after errors) and shrinks a failing one to
//! a short reproducer. Each call runs under the [`crate::watchdog`] and is judged against a
//! reference model of the FMI 2.0 co-simulation state machine written here, independently of
//! the layer's own table. The reference keeps the *set* of states the instance may be in and
//! narrows it from what the FMU answers; every `fmi2Error` leaves the Error state (section
//! 2.1.3: "the simulation cannot be continued"), which only a restored FMU state or a reset
//! leaves. Oracle, for every call:
//! - it returns (no crash, no hang);
//! - a call illegal in every possible state gives `fmi2Error` and a message naming it (and, in
//!   the Error state, the earlier error), and a call legal in every possible state is not
//!   refused as illegal;
//! - every non-OK status comes with a message of that status, always with format `"%s"`;
//! - every value `fmi2GetReal` gives with `fmi2OK` is finite (non-finite inputs are refused);
//! - a serialized state that was altered is never accepted.

use crate::fuzz_states::{self, state_op, Ptr, Slot, StateCall, StateOp, States};
use crate::watchdog::bounded;
use crate::{Fmu, Instance};
use mobman_fmi2::sys::*;
use proptest::prelude::*;
use std::ptr::{null, null_mut};

/// FMI 2.0 co-simulation states a synchronous slave can be in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum St {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

const ALL: [St; 6] = [
    St::Instantiated,
    St::Init,
    St::StepComplete,
    St::StepFailed,
    St::Terminated,
    St::Error,
];

/// The set of states the instance may be in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Possible(u8);

impl Possible {
    fn one(s: St) -> Self {
        Possible(1 << s as u8)
    }
    fn has(self, s: St) -> bool {
        self.0 & (1 << s as u8) != 0
    }
    fn states(self) -> impl Iterator<Item = St> {
        ALL.into_iter().filter(move |s| self.has(*s))
    }
    fn filter(self, f: impl Fn(St) -> bool) -> Self {
        Possible(
            self.states()
                .filter(|s| f(*s))
                .fold(0, |m, s| m | 1 << s as u8),
        )
    }
}

/// FMI 2.0, section 4.2.4: in which states each call is allowed (columns: Instantiated,
/// InitializationMode, StepComplete, StepFailed, Terminated, Error), the calls without their
/// `fmi2` prefix.
const ALLOWED: [(&str, &str); 16] = [
    ("111111", "SetDebugLogging Reset GetFMUstate"),
    ("111111", "SetFMUstate FreeFMUstate"),
    ("111111", "SerializedFMUstateSize SerializeFMUstate"),
    ("111111", "DeSerializeFMUstate"),
    ("100000", "SetupExperiment EnterInitializationMode"),
    ("010000", "ExitInitializationMode"),
    ("001100", "Terminate"),
    ("011111", "GetReal GetInteger GetBoolean GetString"),
    ("011111", "GetDirectionalDerivative"),
    ("111000", "SetReal SetInteger SetBoolean SetString"),
    ("111000", "SetRealInputDerivatives"),
    ("001111", "GetRealOutputDerivatives"),
    ("001000", "DoStep"),
    ("000000", "CancelStep"),
    ("001110", "GetStatus GetRealStatus GetIntegerStatus"),
    ("001110", "GetBooleanStatus GetStringStatus"),
];

fn allowed(call: &str, s: St) -> bool {
    let name = call.strip_prefix("fmi2").unwrap_or(call);
    let (row, _) = ALLOWED
        .iter()
        .find(|(_, names)| names.split_whitespace().any(|n| n == name))
        .unwrap_or_else(|| panic!("no table row for {call}"));
    row.as_bytes()[s as usize] == b'1'
}

/// One FMI call with its arguments. Value references are taken modulo the table length plus
/// three, so some are unknown; slots index a small pool of FMU states.
#[derive(Debug, Clone)]
pub enum Op {
    /// Set-up, initialization mode and its end in one go, after a reset unless the instance is
    /// just instantiated (each call checked): most sequences then go on in step mode.
    Ready,
    /// Every input at `value` (huge values make the plant's integration fail: the Error state).
    AllInputs {
        value: f64,
    },
    Setup {
        start: f64,
        stop: Option<f64>,
    },
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    SetReals {
        vrs: Vec<u32>,
        values: Vec<f64>,
        null_vr: bool,
    },
    GetReals {
        vrs: Vec<u32>,
        null_out: bool,
    },
    SetInteger {
        vr: u32,
        value: i32,
    },
    GetInteger {
        vr: u32,
    },
    OtherTypes {
        vr: u32,
        n: usize,
    },
    /// `fmi2DoStep` at the FMU's time plus `offset` (usually 0).
    DoStep {
        offset: f64,
        h: f64,
    },
    /// An operation on the pool of FMU states.
    State(StateOp),
    Status {
        kind: i32,
        which: u8,
    },
    DebugLogging {
        on: bool,
        categories: Vec<u8>,
    },
    Unsupported {
        which: u8,
        n: usize,
    },
}

pub(crate) fn odd_real() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => -2.0..2.0f64,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(0.0),
        1 => Just(5e-324),
        1 => Just(1e300),
        1 => Just(-1e300),
        1 => Just(f64::MAX),
        2 => any::<f64>(),
    ]
}

pub(crate) fn odd_step() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => Just(1e-3),
        2 => 1e-4..0.1f64,
        1 => Just(0.0),
        1 => Just(-1e-3),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(5e-324),
        1 => Just(1e300),
        1 => Just(1.0),
    ]
}

/// A generated value reference for an FMU of `n_vars` variables: the small ones modulo the
/// table's length plus three (so most are known, some not), the others as they are.
pub(crate) fn map_vr(vr: u32, n_vars: u32) -> u32 {
    if vr < 64 {
        vr % (n_vars + 3)
    } else {
        vr
    }
}

pub(crate) fn vr() -> impl Strategy<Value = u32> {
    prop_oneof![9 => 0u32..64, 1 => any::<u32>()]
}

fn op() -> impl Strategy<Value = Op> {
    prop_oneof![
        6 => Just(Op::Ready),
        2 => odd_real().prop_map(|value| Op::AllInputs { value }),
        3 => (prop_oneof![8 => Just(0.0), 1 => odd_real()], proptest::option::of(odd_real()))
            .prop_map(|(start, stop)| Op::Setup { start, stop }),
        3 => Just(Op::EnterInit),
        3 => Just(Op::ExitInit),
        1 => Just(Op::Terminate),
        1 => Just(Op::Reset),
        8 => (proptest::collection::vec((vr(), odd_real()), 0..6), prop::bool::weighted(0.05))
            .prop_map(|(pairs, null_vr)| {
                let (vrs, values) = pairs.into_iter().unzip();
                Op::SetReals { vrs, values, null_vr }
            }),
        6 => (proptest::collection::vec(vr(), 0..8), prop::bool::weighted(0.05))
            .prop_map(|(vrs, null_out)| Op::GetReals { vrs, null_out }),
        1 => (vr(), any::<i32>()).prop_map(|(vr, value)| Op::SetInteger { vr, value }),
        1 => vr().prop_map(|vr| Op::GetInteger { vr }),
        1 => (vr(), 0usize..3).prop_map(|(vr, n)| Op::OtherTypes { vr, n }),
        12 => (prop_oneof![9 => Just(0.0), 1 => odd_real()], odd_step())
            .prop_map(|(offset, h)| Op::DoStep { offset, h }),
        8 => state_op().prop_map(Op::State),
        1 => (0i32..5, 0u8..5).prop_map(|(kind, which)| Op::Status { kind, which }),
        1 => (any::<bool>(), proptest::collection::vec(0u8..9, 0..3))
            .prop_map(|(on, categories)| Op::DebugLogging { on, categories }),
        1 => (0u8..4, 0usize..2).prop_map(|(which, n)| Op::Unsupported { which, n }),
    ]
}

/// Sequences of 1 to 60 calls.
pub fn sequence() -> impl Strategy<Value = Vec<Op>> {
    proptest::collection::vec(op(), 1..60)
}

/// A struct of counters (`usize` fields) that add up over the sequences of a run.
macro_rules! counters {
    ($(#[$doc:meta])* pub struct $name:ident { $($(#[$fdoc:meta])* $field:ident,)* }) => {
        $(#[$doc])*
        #[derive(Debug, Default, Clone, Copy)]
        pub struct $name {
            $($(#[$fdoc])* pub $field: usize,)*
        }

        impl std::ops::AddAssign for $name {
            fn add_assign(&mut self, other: $name) {
                $(self.$field += other.$field;)*
            }
        }
    };
}

counters! {
    /// What a fuzz run reached, to show it went deep (printed by the tests and `make fuzz`),
    /// summed over its sequences; each fuzzer counts what its interface has.
    pub struct Coverage {
        sequences,
        calls,
        /// Calls refused as illegal in the state.
        illegal,
        /// Other calls answered with an error (bad arguments, refused parameters, failures).
        errors,
        warnings,
        steps_done,
        derivatives,
        /// Sequences that saw the instance (certainly) in the Error state.
        reached_error_state,
        /// Serialized states given back and accepted (unaltered) or refused (altered).
        states_restored,
        states_refused,
    }
}

/// How many random sequences a fuzz test runs: `MOBMAN_FUZZ_CASES`, else `default`.
pub fn cases(default: u32) -> u32 {
    std::env::var("MOBMAN_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Runs `cases` sequences of `strategy` (proptest, seeded by `seed`), each through `run`, and
/// sums what they reached; on a violation, the shrunk sequence and what went wrong.
pub(crate) fn run_cases<S, C>(
    strategy: &S,
    cases: u32,
    seed: [u8; 32],
    run: impl Fn(&S::Value) -> Result<C, String>,
) -> Result<C, String>
where
    S: Strategy,
    C: std::ops::AddAssign + Default + Copy,
{
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &seed);
    let mut runner = TestRunner::new_with_rng(config, rng);
    let total = std::cell::Cell::new(C::default());
    runner
        .run(strategy, |ops| {
            let mut t = total.get();
            t += run(&ops).map_err(TestCaseError::fail)?;
            total.set(t);
            Ok(())
        })
        .map_err(|e| e.to_string())?;
    Ok(total.get())
}

/// A proptest seed from a number (and further bytes, e.g. which interface).
pub(crate) fn seed_bytes(seed: u64, more: &[u8]) -> [u8; 32] {
    let mut bytes = [0u8; 32];
    bytes[..8].copy_from_slice(&seed.to_le_bytes());
    bytes[8..8 + more.len()].copy_from_slice(more);
    bytes
}

/// The system under test and its reference.
struct Run<'a> {
    fmu: &'a Fmu,
    i: Instance<'a>,
    possible: Possible,
    /// The FMU's time, as the reference predicts it (exact: the FMU computes `t + h`).
    time: f64,
    /// The FMU states taken, with the possible states and the time when each was.
    slots: Vec<Option<Slot<(Possible, f64)>>>,
    n_vars: u32,
    /// Whether `logStatusWarning` and `logStatusDiscard` are on (the importer may turn them
    /// off; errors are always logged).
    warnings_on: bool,
    discards_on: bool,
    seen: Coverage,
    in_error: bool,
}

const CATEGORIES: [&std::ffi::CStr; 9] = [
    c"logStatusWarning",
    c"logStatusDiscard",
    c"logStatusError",
    c"logStatusFatal",
    c"logStatusPending",
    c"logFmiCall",
    c"logAll",
    c"noSuchCategory",
    c"",
];

impl Run<'_> {
    fn map_vr(&self, vr: u32) -> u32 {
        map_vr(vr, self.n_vars)
    }

    /// Makes one call and checks it; `Err` describes a violation.
    fn step(&mut self, op: &Op) -> Result<(), String> {
        let a = &self.fmu.api;
        let c = self.i.c;
        let mut reals = [0.0f64; 16];
        let mut ints = [0i32; 4];
        let (name, status): (&str, fmi2Status) = match op {
            Op::Ready => {
                let mut parts = vec![
                    Op::Setup {
                        start: 0.0,
                        stop: None,
                    },
                    Op::EnterInit,
                    Op::ExitInit,
                ];
                // From wherever the instance is (every error leaves Error): a reset first, so
                // that sequences reach step mode, where most of the work is.
                if self.possible != Possible::one(St::Instantiated) {
                    parts.insert(0, Op::Reset);
                }
                return parts.iter().try_for_each(|p| self.step(p));
            }
            Op::AllInputs { value } => {
                let vrs: Vec<u32> = self
                    .fmu
                    .variables
                    .iter()
                    .filter(|v| v.causality == "input")
                    .map(|v| v.vr)
                    .collect();
                let values = vec![*value; vrs.len()];
                return self.step(&Op::SetReals {
                    vrs,
                    values,
                    null_vr: false,
                });
            }
            Op::Setup { start, stop } => ("fmi2SetupExperiment", unsafe {
                (a.setup_experiment)(
                    c,
                    0,
                    0.0,
                    *start,
                    stop.is_some() as i32,
                    stop.unwrap_or(0.0),
                )
            }),
            Op::EnterInit => ("fmi2EnterInitializationMode", unsafe {
                (a.enter_initialization_mode)(c)
            }),
            Op::ExitInit => ("fmi2ExitInitializationMode", unsafe {
                (a.exit_initialization_mode)(c)
            }),
            Op::Terminate => ("fmi2Terminate", unsafe { (a.terminate)(c) }),
            Op::Reset => ("fmi2Reset", unsafe { (a.reset)(c) }),
            Op::SetReals {
                vrs,
                values,
                null_vr,
            } => {
                let vrs: Vec<u32> = vrs.iter().map(|v| self.map_vr(*v)).collect();
                let p = if *null_vr { null() } else { vrs.as_ptr() };
                ("fmi2SetReal", unsafe {
                    (a.set_real)(c, p, vrs.len(), values.as_ptr())
                })
            }
            Op::GetReals { vrs, null_out } => {
                let vrs: Vec<u32> = vrs.iter().map(|v| self.map_vr(*v)).collect();
                let out = if *null_out {
                    null_mut()
                } else {
                    reals.as_mut_ptr()
                };
                let st = unsafe { (a.get_real)(c, vrs.as_ptr(), vrs.len(), out) };
                if st == fmi2Status::fmi2OK {
                    if let Some(x) = reals[..vrs.len()].iter().find(|x| !x.is_finite()) {
                        return Err(format!("fmi2GetReal({vrs:?}) gave OK and {x}"));
                    }
                }
                ("fmi2GetReal", st)
            }
            Op::SetInteger { vr, value } => {
                let vr = self.map_vr(*vr);
                ("fmi2SetInteger", unsafe {
                    (a.set_integer)(c, &vr, 1, value)
                })
            }
            Op::GetInteger { vr } => {
                let vr = self.map_vr(*vr);
                ("fmi2GetInteger", unsafe {
                    (a.get_integer)(c, &vr, 1, ints.as_mut_ptr())
                })
            }
            Op::OtherTypes { vr, n } => {
                let vrs = [self.map_vr(*vr); 2];
                let mut b = [0i32; 2];
                ("fmi2GetBoolean", unsafe {
                    (a.get_boolean)(c, vrs.as_ptr(), *n, b.as_mut_ptr())
                })
            }
            Op::DoStep { offset, h } => {
                let t = self.time + offset;
                ("fmi2DoStep", unsafe { (a.do_step)(c, t, *h, 1) })
            }
            Op::State(op) => return fuzz_states::apply(self, op),
            Op::Status { kind, which } => {
                let mut st_out = fmi2Status::fmi2OK;
                let mut b = 0i32;
                let mut r = 0.0;
                let (name, st) = match which {
                    0 => ("fmi2GetStatus", unsafe {
                        (a.get_status)(c, *kind, &mut st_out)
                    }),
                    1 => ("fmi2GetRealStatus", unsafe {
                        (a.get_real_status)(c, *kind, &mut r)
                    }),
                    2 => ("fmi2GetBooleanStatus", unsafe {
                        (a.get_boolean_status)(c, *kind, &mut b)
                    }),
                    3 => ("fmi2GetIntegerStatus", unsafe {
                        (a.get_integer_status)(c, *kind, &mut b)
                    }),
                    _ => ("fmi2GetRealStatus", unsafe {
                        (a.get_real_status)(c, *kind, null_mut())
                    }),
                };
                (name, st)
            }
            Op::DebugLogging { on, categories } => {
                let cats: Vec<fmi2String> = categories
                    .iter()
                    .map(|k| CATEGORIES[*k as usize].as_ptr())
                    .collect();
                ("fmi2SetDebugLogging", unsafe {
                    (a.set_debug_logging)(c, *on as i32, cats.len(), cats.as_ptr())
                })
            }
            Op::Unsupported { which, n } => {
                let vr = [0u32; 2];
                let order = [1i32; 2];
                let mut v = [0.0f64; 2];
                match which {
                    0 => ("fmi2CancelStep", unsafe { (a.cancel_step)(c) }),
                    1 => ("fmi2GetDirectionalDerivative", unsafe {
                        (a.get_directional_derivative)(
                            c,
                            vr.as_ptr(),
                            *n,
                            vr.as_ptr(),
                            *n,
                            v.as_ptr(),
                            v.as_mut_ptr(),
                        )
                    }),
                    2 => ("fmi2SetRealInputDerivatives", unsafe {
                        (a.set_real_input_derivatives)(
                            c,
                            vr.as_ptr(),
                            *n,
                            order.as_ptr(),
                            v.as_ptr(),
                        )
                    }),
                    _ => ("fmi2GetRealOutputDerivatives", unsafe {
                        (a.get_real_output_derivatives)(
                            c,
                            vr.as_ptr(),
                            *n,
                            order.as_ptr(),
                            v.as_mut_ptr(),
                        )
                    }),
                }
            }
        };
        if !self.check_outcome(name, status)? {
            self.transition(op, status);
        }
        Ok(())
    }

    /// Checks one call's status and messages against the reference and narrows the possible
    /// states; `Ok(true)` when the FMU refused the call as illegal in its state.
    fn check_outcome(&mut self, name: &str, status: fmi2Status) -> Result<bool, String> {
        let msgs = self.i.take_messages();
        let illegal = msgs
            .iter()
            .any(|m| m.text.contains("is not allowed in state"));
        let legal_somewhere = self.possible.states().any(|s| allowed(name, s));
        let legal_everywhere = self.possible.states().all(|s| allowed(name, s));
        let refused_as_illegal = illegal && status == fmi2Status::fmi2Error;
        if !legal_somewhere && !refused_as_illegal {
            return Err(format!(
                "{name} is illegal in {:?} but gave {status:?} without refusing it: {msgs:?}",
                self.possible.states().collect::<Vec<_>>()
            ));
        }
        if legal_everywhere && illegal {
            return Err(format!(
                "{name} is legal in {:?} but was refused as illegal: {msgs:?}",
                self.possible.states().collect::<Vec<_>>()
            ));
        }
        let silenced = match status {
            fmi2Status::fmi2Warning => !self.warnings_on,
            fmi2Status::fmi2Discard => !self.discards_on,
            _ => false,
        };
        if status != fmi2Status::fmi2OK && !silenced && !msgs.iter().any(|m| m.status == status) {
            return Err(format!(
                "{name} gave {status:?} with no message of that status: {msgs:?}"
            ));
        }
        if let Some(m) = msgs.iter().find(|m| m.format != "%s") {
            return Err(format!("{name} logged with format {:?}", m.format));
        }
        if status == fmi2Status::fmi2Fatal {
            return Err(format!("{name} gave fmi2Fatal: {msgs:?}"));
        }
        self.seen.calls += 1;
        match status {
            fmi2Status::fmi2Error if illegal => self.seen.illegal += 1,
            fmi2Status::fmi2Error => self.seen.errors += 1,
            fmi2Status::fmi2Warning => self.seen.warnings += 1,
            fmi2Status::fmi2OK if name == "fmi2DoStep" => self.seen.steps_done += 1,
            _ => {}
        }
        // In the Error state a refusal names the error that put the instance there.
        let names_earlier = msgs
            .iter()
            .any(|m| m.text.contains("an earlier call failed"));
        if illegal && self.possible == Possible::one(St::Error) && !names_earlier {
            return Err(format!(
                "{name} refused in Error without naming the earlier error: {msgs:?}"
            ));
        }
        // Narrow the possible states by what the FMU said; any fmi2Error leaves Error ("the
        // simulation cannot be continued", section 2.1.3).
        self.possible = if status == fmi2Status::fmi2Error {
            Possible::one(St::Error)
        } else if illegal {
            self.possible.filter(|s| !allowed(name, s))
        } else {
            self.possible.filter(|s| allowed(name, s))
        };
        self.in_error |= self.possible == Possible::one(St::Error);
        Ok(illegal)
    }

    fn transition(&mut self, op: &Op, status: fmi2Status) {
        let ok = status == fmi2Status::fmi2OK || status == fmi2Status::fmi2Warning;
        match op {
            Op::Setup { start, .. } if ok => self.time = *start,
            Op::EnterInit if ok => self.possible = Possible::one(St::Init),
            Op::ExitInit if ok => self.possible = Possible::one(St::StepComplete),
            Op::Terminate if ok => self.possible = Possible::one(St::Terminated),
            Op::Reset if ok => {
                self.possible = Possible::one(St::Instantiated);
                self.time = 0.0;
            }
            Op::DebugLogging { on, categories } if ok => {
                // FMI 2.0 section 2.1.5: no categories means all of them; logAll too.
                let names: Vec<&std::ffi::CStr> =
                    categories.iter().map(|k| CATEGORIES[*k as usize]).collect();
                let all = names.is_empty() || names.contains(&c"logAll");
                if all || names.contains(&c"logStatusWarning") {
                    self.warnings_on = *on;
                }
                if all || names.contains(&c"logStatusDiscard") {
                    self.discards_on = *on;
                }
            }
            Op::DoStep { offset, h } => match status {
                fmi2Status::fmi2OK | fmi2Status::fmi2Warning => {
                    self.time += offset;
                    self.time += h;
                    self.possible = Possible::one(St::StepComplete);
                }
                fmi2Status::fmi2Discard => self.possible = Possible::one(St::StepFailed),
                _ => {}
            },
            _ => {}
        }
    }
}

impl States for Run<'_> {
    type Snapshot = (Possible, f64);

    fn slots(&mut self) -> &mut Vec<Option<Slot<(Possible, f64)>>> {
        &mut self.slots
    }

    fn snapshot(&mut self) -> (Possible, f64) {
        (self.possible, self.time)
    }

    fn restore(&mut self, (possible, time): (Possible, f64)) {
        (self.possible, self.time) = (possible, time);
    }

    fn deserialized(&mut self, accepted: bool) {
        if accepted {
            self.seen.states_restored += 1;
        } else {
            self.seen.states_refused += 1;
        }
    }

    fn call(&mut self, call: StateCall<'_>) -> Result<bool, String> {
        let (name, status) = call.fmi2(&self.i);
        let illegal = self.check_outcome(name, status)?;
        Ok(status == fmi2Status::fmi2OK && !illegal)
    }

    fn release(&mut self, state: &mut Ptr) {
        unsafe { (self.fmu.api.free_fmu_state)(self.i.c, state) };
    }
}

/// Runs one sequence on a fresh instance; `Err` describes the first violation.
pub fn run_sequence(fmu: &Fmu, ops: &[Op]) -> Result<Coverage, String> {
    let i = fmu.instantiate("fuzz");
    let mut run = Run {
        fmu,
        i,
        possible: Possible::one(St::Instantiated),
        time: 0.0,
        slots: fuzz_states::pool(),
        n_vars: fmu.variables.len() as u32,
        warnings_on: true,
        discards_on: true,
        seen: Coverage {
            sequences: 1,
            ..Coverage::default()
        },
        in_error: false,
    };
    let mut outcome = Ok(());
    for (k, op) in ops.iter().enumerate() {
        outcome = bounded(
            || format!("{}: call {k} of a fuzz sequence: {op:?}", fmu.id),
            || run.step(op),
        );
        if outcome.is_err() {
            outcome = outcome.map_err(|e| format!("call {k} ({op:?}): {e}"));
            break;
        }
    }
    fuzz_states::release_all(&mut run);
    run.seen.reached_error_state = run.in_error as usize;
    outcome.map(|_| run.seen)
}

/// Runs `cases` random sequences on FMU `id` (proptest, seeded by `seed`); on a violation,
/// the shrunk sequence and what went wrong. Returns what the run reached.
pub fn fuzz(id: &str, cases: u32, seed: u64) -> Result<Coverage, String> {
    let fmu = Fmu::load(id);
    run_cases(&sequence(), cases, seed_bytes(seed, &[]), |ops| {
        run_sequence(&fmu, ops)
    })
    .map_err(|e| format!("{id}: {e}"))
}
