//! The call-sequence fuzzer of the FMI 3.0 editions, Co-Simulation and Model Exchange (issue 24):
//! proptest sequences of legal and illegal calls with odd arguments, each under the
//! [`crate::watchdog`], judged against a reference of the FMI 3.0 state machines written here
//! from the standard (sections 2.3, 3.2, 4.2), independently of the layer's table.
//!
//! Since every `fmi3Error` leaves the Error state (section 2.2.3), the reference knows the one
//! state the instance is in. Oracle, for every call:
//! - it returns (no crash, no hang);
//! - a call the table does not allow in the state gives `fmi3Error` and a message naming it
//!   (and, in the Error state, the earlier error); an allowed call is not refused as illegal;
//! - every non-OK status comes with a message of that status;
//! - every value `fmi3GetFloat64` and `fmi3GetContinuousStateDerivatives` give with `fmi3OK` is
//!   finite;
//! - an altered serialized state is never accepted.

use crate::fmi3::{Fmu3, Instance3};
use crate::fuzz::{map_vr, odd_real, odd_step, run_cases, seed_bytes, vr};
use crate::fuzz_exact::{self, drive, me_op, Coverage, ExactRun, MeOp, Reference};
use crate::fuzz_states::{self, state_op, StateOp};
use mobman_fmi3::sys::fmi3Status::{self, *};
use proptest::prelude::*;

/// The states of either interface a test instance can reach (no Configuration, Clock
/// Activation or Intermediate Update Mode: the FMUs have none).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum St {
    Instantiated,
    Init,
    Step,
    StepDiscarded,
    Event,
    ContinuousTime,
    Terminated,
    Error,
}

/// Every state, Error last.
const ALL: [St; 8] = [
    St::Instantiated,
    St::Init,
    St::Step,
    St::StepDiscarded,
    St::Event,
    St::ContinuousTime,
    St::Terminated,
    St::Error,
];

/// FMI 3.0: whether `call` is allowed in `s` for an instance of Model Exchange (`me`) or
/// Co-Simulation.
fn allowed(call: &str, s: St, me: bool) -> bool {
    use St::*;
    // Every state but Error.
    let live = &ALL[..ALL.len() - 1];
    let states: &[St] = match call {
        // Section 2.2.3: after fmi3Error only restoring a state, reset and freeing.
        "fmi3Reset" | "fmi3SetFMUState" | "fmi3FreeFMUState" => &ALL,
        "fmi3GetFMUState"
        | "fmi3SerializedFMUStateSize"
        | "fmi3SerializeFMUState"
        | "fmi3DeserializeFMUState" => live,
        "fmi3EnterInitializationMode" => &[Instantiated],
        "fmi3ExitInitializationMode" => &[Init],
        "fmi3Terminate" => &[Step, StepDiscarded, Event, ContinuousTime],
        "fmi3GetFloat64" => &[Init, Step, StepDiscarded, Event, ContinuousTime, Terminated],
        "fmi3SetFloat64" => &[Instantiated, Init, Step, Event, ContinuousTime],
        "fmi3DoStep" if !me => &[Step],
        "fmi3EnterEventMode" if me => &[ContinuousTime],
        "fmi3EnterContinuousTimeMode" | "fmi3UpdateDiscreteStates" if me => &[Event],
        "fmi3SetTime" if me => &[Event, ContinuousTime],
        "fmi3SetContinuousStates" if me => &[ContinuousTime],
        "fmi3GetContinuousStateDerivatives"
        | "fmi3GetContinuousStates"
        | "fmi3GetNominalsOfContinuousStates"
            if me =>
        {
            &[Init, Event, ContinuousTime, Terminated]
        }
        // The other interface's calls.
        _ => &[],
    };
    states.contains(&s)
}

/// One FMI 3.0 call with its arguments (value references as in the FMI 2.0 fuzzer: some
/// unknown; slots index a small pool of FMU states).
#[derive(Debug, Clone)]
pub enum Op3 {
    /// From wherever the instance is (a reset first unless Instantiated) into Initialization
    /// Mode and out of it, and in Model Exchange on into Continuous-Time Mode when `continuous`
    /// (each call checked): so that sequences reach the deep states despite the errors.
    Ready {
        continuous: bool,
    },
    EnterInit {
        stop: Option<f64>,
    },
    ExitInit,
    Terminate,
    Reset,
    SetFloat64 {
        vrs: Vec<u32>,
        values: Vec<f64>,
    },
    GetFloat64 {
        vrs: Vec<u32>,
    },
    DoStep {
        offset: f64,
        h: f64,
    },
    /// An operation on the pool of FMU states.
    State(StateOp),
    EnterEventMode,
    EnterContinuousTimeMode,
    UpdateDiscreteStates,
    /// A continuous-time call of Model Exchange.
    Me(MeOp),
}

/// The calls of both interfaces, weighted for interface `me` so that sequences go deep: the
/// other interface's calls are rare (each is an error), resets frequent (the only way out of
/// Error besides a saved state), and a Model Exchange sequence often enters Continuous-Time
/// Mode at once.
fn op3(me: bool) -> impl Strategy<Value = Op3> {
    let (own, other) = (8, 1);
    let (cs, mex) = if me { (other, own) } else { (own, other) };
    prop_oneof![
        8 => any::<bool>().prop_map(|continuous| Op3::Ready { continuous }),
        1 => proptest::option::of(prop_oneof![Just(8.0), odd_real()])
            .prop_map(|stop| Op3::EnterInit { stop }),
        1 => Just(Op3::ExitInit),
        1 => Just(Op3::Terminate),
        4 => Just(Op3::Reset),
        6 => proptest::collection::vec((vr(), odd_real()), 0..5).prop_map(|pairs| {
            let (vrs, values) = pairs.into_iter().unzip();
            Op3::SetFloat64 { vrs, values }
        }),
        5 => proptest::collection::vec(vr(), 0..6).prop_map(|vrs| Op3::GetFloat64 { vrs }),
        2 * cs => (prop_oneof![9 => Just(0.0), 1 => odd_real()], odd_step())
            .prop_map(|(offset, h)| Op3::DoStep { offset, h }),
        8 => state_op().prop_map(Op3::State),
        mex => Just(Op3::EnterEventMode),
        mex => Just(Op3::EnterContinuousTimeMode),
        mex => Just(Op3::UpdateDiscreteStates),
        3 * mex + 2 => me_op().prop_map(Op3::Me),
    ]
}

struct Run<'a> {
    i: Instance3<'a>,
    me: bool,
    n_states: usize,
    n_vars: u32,
    /// The state, the time (Co-Simulation: from the steps; Model Exchange: the last time
    /// set), the FMU states taken, what the run reached.
    r: Reference<St>,
}

impl Run<'_> {
    fn map_vr(&self, vr: u32) -> u32 {
        map_vr(vr, self.n_vars)
    }

    fn step(&mut self, op: &Op3) -> Result<(), String> {
        let a = &self.i.fmu.api;
        let c = self.i.c;
        let n = self.n_states;
        let mut out = vec![0.0f64; 16.max(n + 1)];
        let (name, status): (&str, fmi3Status) = match op {
            Op3::Ready { continuous } => {
                let mut parts = vec![Op3::EnterInit { stop: None }, Op3::ExitInit];
                if self.r.st != St::Instantiated {
                    parts.insert(0, Op3::Reset);
                }
                if self.me && *continuous {
                    parts.push(Op3::EnterContinuousTimeMode);
                }
                return parts.iter().try_for_each(|p| self.step(p));
            }
            Op3::EnterInit { stop } => ("fmi3EnterInitializationMode", unsafe {
                (a.enter_initialization_mode)(
                    c,
                    false,
                    0.0,
                    0.0,
                    stop.is_some(),
                    stop.unwrap_or(0.0),
                )
            }),
            Op3::ExitInit => ("fmi3ExitInitializationMode", unsafe {
                (a.exit_initialization_mode)(c)
            }),
            Op3::Terminate => ("fmi3Terminate", unsafe { (a.terminate)(c) }),
            Op3::Reset => ("fmi3Reset", unsafe { (a.reset)(c) }),
            Op3::SetFloat64 { vrs, values } => {
                let vrs: Vec<u32> = vrs.iter().map(|v| self.map_vr(*v)).collect();
                ("fmi3SetFloat64", unsafe {
                    (a.set_float64)(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len())
                })
            }
            Op3::GetFloat64 { vrs } => {
                let vrs: Vec<u32> = vrs.iter().map(|v| self.map_vr(*v)).collect();
                let s = unsafe {
                    (a.get_float64)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), vrs.len())
                };
                if s == fmi3OK {
                    if let Some(x) = out[..vrs.len()].iter().find(|x| !x.is_finite()) {
                        return Err(format!("fmi3GetFloat64({vrs:?}) gave OK and {x}"));
                    }
                }
                ("fmi3GetFloat64", s)
            }
            Op3::DoStep { offset, h } => {
                let (mut e, mut t, mut r, mut last) = (false, false, false, 0.0);
                let at = self.r.time + offset;
                ("fmi3DoStep", unsafe {
                    (a.do_step)(c, at, *h, true, &mut e, &mut t, &mut r, &mut last)
                })
            }
            Op3::State(op) => return fuzz_states::apply(self, op),
            Op3::EnterEventMode => ("fmi3EnterEventMode", unsafe { (a.enter_event_mode)(c) }),
            Op3::EnterContinuousTimeMode => ("fmi3EnterContinuousTimeMode", unsafe {
                (a.enter_continuous_time_mode)(c)
            }),
            Op3::UpdateDiscreteStates => {
                let mut b = [false; 5];
                let mut t = 0.0;
                let [p, q, r, u, v] = &mut b;
                ("fmi3UpdateDiscreteStates", unsafe {
                    (a.update_discrete_states)(c, p, q, r, u, v, &mut t)
                })
            }
            Op3::Me(op) => return fuzz_exact::apply_me(self, op, n),
        };
        fuzz_exact::check(self, name, status)?;
        let ok = matches!(status, fmi3OK | fmi3Warning);
        match op {
            Op3::EnterInit { .. } if ok => self.r.st = St::Init,
            Op3::ExitInit if ok => self.r.st = if self.me { St::Event } else { St::Step },
            Op3::Terminate if ok => self.r.st = St::Terminated,
            Op3::Reset if ok => (self.r.st, self.r.time) = (St::Instantiated, 0.0),
            Op3::DoStep { offset, h } if ok => {
                self.r.time += offset;
                self.r.time += h;
                self.r.seen.steps_done += 1;
            }
            Op3::DoStep { .. } if status == fmi3Discard => self.r.st = St::StepDiscarded,
            Op3::EnterEventMode if ok => self.r.st = St::Event,
            Op3::EnterContinuousTimeMode if ok => self.r.st = St::ContinuousTime,
            _ => {}
        }
        Ok(())
    }
}

fuzz_exact::exact_run!(Instance3, |run, call, st| allowed(call, st, run.me));

/// Runs one sequence on a fresh instance of the interface (`me`); the first violation.
pub fn run_sequence(fmu: &Fmu3, me: bool, ops: &[Op3]) -> Result<Coverage, String> {
    let i = if me {
        let (i, msgs) = fmu.try_instantiate_me("fuzz3");
        i.ok_or_else(|| format!("fmi3InstantiateModelExchange: {msgs:?}"))?
    } else {
        fmu.instantiate("fuzz3")
    };
    let n_states = fmu
        .variables
        .iter()
        .filter(|v| v.name.starts_with("der("))
        .count();
    let mut run = Run {
        i,
        me,
        n_states,
        n_vars: fmu.variables.len() as u32,
        r: Reference::new(St::Instantiated, St::Error),
    };
    drive(&fmu.id, "an FMI 3.0 sequence", &mut run, ops, Run::step)
}

/// Runs `cases` random sequences on FMU `id`'s FMI 3.0 edition, Co-Simulation or Model
/// Exchange (`me`), seeded by `seed`; the shrunk failing sequence, or what the run reached.
pub fn fuzz3(id: &str, me: bool, cases: u32, seed: u64) -> Result<Coverage, String> {
    let fmu = Fmu3::load(id);
    let sequences = proptest::collection::vec(op3(me), 1..60);
    run_cases(&sequences, cases, seed_bytes(seed, &[me as u8]), |ops| {
        run_sequence(&fmu, me, ops)
    })
    .map_err(|e| {
        let interface = if me {
            "Model Exchange"
        } else {
            "Co-Simulation"
        };
        format!("{id} (FMI 3.0, {interface}): {e}")
    })
}
