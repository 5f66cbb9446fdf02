//! Checks every FMU must pass, driven through the C ABI: the FMI 2.0 state machine, bad input
//! (spec §4), independent instances, FMU state and reset.

use crate::{Fmu, Instance};
use mobman_fmi2::sys::*;
use std::ptr::{null, null_mut};

/// `#[test] fn check() { $crate::module::check(&spec) }` for each check named: one test
/// function per check of a module that takes the FMU's [`Spec`].
#[macro_export]
macro_rules! spec_tests {
    ($module:ident, $spec:expr; $($check:ident),* $(,)?) => {
        $(
            #[test]
            fn $check() {
                $crate::$module::$check(&$spec);
            }
        )*
    };
}

/// The generic checks as `#[test]` functions of the calling test crate:
/// `conformance_tests!(SPEC, mobman_plant::Plant);`
#[macro_export]
macro_rules! conformance_tests {
    ($spec:expr, $model:ty) => {
        #[test]
        fn model_description_is_generated_from_the_table() {
            $crate::conformance::model_description_is_checked_in::<$model>();
        }

        $crate::spec_tests!(conformance, $spec; state_machine, bad_input, independent_instances,
            state_and_reset, every_call_returns_in_bounded_time,
            instances_on_threads_and_a_thousand_at_once, declared_ranges_are_enforced,
            serialized_states_are_checked);

        /// Issue 14: `MOBMAN_FUZZ_CASES` random call sequences (default 3000).
        #[test]
        fn random_call_sequences_follow_the_standard() {
            let cases = $crate::fuzz::cases(3000);
            // A seed of each FMU's own, so the three see different sequences.
            let seed = $spec.id.len() as u64;
            match $crate::fuzz::fuzz($spec.id, cases, seed) {
                Ok(c) => println!("{}: no violation in {c:?}", $spec.id),
                Err(e) => panic!("{e}"),
            }
        }
    };
}

/// Every generic check of an FMU of both editions as `#[test]` functions:
/// `fmu_tests!(SPEC, mobman_controller::ControllerFmu);`, and for a plant with `n` continuous
/// states its Model Exchange checks too: `fmu_tests!(SPEC, mobman_plant::Plant, states 9);`.
#[macro_export]
macro_rules! fmu_tests {
    ($spec:expr, $model:ty) => {
        $crate::conformance_tests!($spec, $model);
        $crate::conformance3_tests!($spec, $model);
    };
    ($spec:expr, $model:ty, states $n:expr) => {
        $crate::fmu_tests!($spec, $model);
        $crate::model_exchange_tests!($spec, $n);
    };
}

/// A plant's Model Exchange checks, with `n` continuous states, as `#[test]` functions: the
/// FMI 2.0 state machine and the FMI 3.0 door's derivatives equal to the 2.0 door's:
/// `model_exchange_tests!(SPEC, 9);`
#[macro_export]
macro_rules! model_exchange_tests {
    ($spec:expr, $n:expr) => {
        #[test]
        fn model_exchange_follows_its_state_machine() {
            let fmu = $crate::Fmu::load($spec.id);
            $crate::conformance::model_exchange_state_machine(&fmu, $n);
        }

        #[test]
        fn fmi3_model_exchange_equals_fmi2() {
            $crate::conformance3::model_exchange_equals_the_fmi2_edition(&$spec, $n);
        }

        /// Issue 24: `MOBMAN_FUZZ_CASES` random FMI 2.0 Model Exchange call sequences
        /// (default 1000, [`crate::fuzz2me`]).
        #[test]
        fn random_model_exchange_sequences_follow_the_standard() {
            let cases = $crate::fuzz::cases(1000);
            let c = $crate::fuzz2me::fuzz2me($spec.id, cases, $spec.id.len() as u64)
                .unwrap_or_else(|e| panic!("{e}"));
            println!("{} (FMI 2.0 ME): no violation in {c:?}", $spec.id);
            // The sequences went deep: derivatives computed, the Error state reached and left
            // through a restored state.
            assert!(c.derivatives > 0 && c.reached_error_state > 0 && c.states_restored > 0);
        }
    };
}

/// What the generic checks need to know of one FMU.
pub struct Spec {
    pub id: &'static str,
    /// Inputs to set before step `k` of instance `which` (0 or 1); empty for an FMU without inputs.
    pub inputs: fn(k: usize, which: usize) -> Vec<(&'static str, f64)>,
    /// A parameter value that must be refused when initialization ends, and a text the
    /// message must contain.
    pub bad_parameter: (&'static str, f64, &'static str),
    /// Inputs that make the next step fail (into the Error state); empty for an FMU whose
    /// steps cannot fail.
    pub failing_inputs: &'static [(&'static str, f64)],
}

const STEP: f64 = 1e-3;

/// The states a test can reach, in the order of the reference table.
#[derive(Debug, Clone, Copy)]
enum S {
    Instantiated,
    Initialization,
    StepComplete,
    Terminated,
    Error,
}

const STATES: [S; 5] = [
    S::Instantiated,
    S::Initialization,
    S::StepComplete,
    S::Terminated,
    S::Error,
];

fn bring<'a>(fmu: &'a Fmu, s: S, spec: &Spec) -> Instance<'a> {
    let i = fmu.instantiate("conformance");
    if matches!(s, S::Instantiated) {
        return i;
    }
    assert_eq!(i.setup(0.0, None), fmi2Status::fmi2OK);
    assert_eq!(i.enter_init(), fmi2Status::fmi2OK);
    if matches!(s, S::Initialization) {
        return i;
    }
    assert_eq!(i.exit_init(), fmi2Status::fmi2OK, "{:?}", i.take_messages());
    if matches!(s, S::Terminated) {
        assert_eq!(unsafe { (fmu.api.terminate)(i.c) }, fmi2Status::fmi2OK);
    }
    if matches!(s, S::Error) {
        // A failing step where the FMU can fail, else a refused call: both leave Error.
        if spec.failing_inputs.is_empty() {
            let unknown = 9999u32;
            let st = unsafe { (fmu.api.get_real)(i.c, &unknown, 1, [0.0].as_mut_ptr()) };
            assert_eq!(st, fmi2Status::fmi2Error);
        } else {
            let (names, values): (Vec<&str>, Vec<f64>) =
                spec.failing_inputs.iter().copied().unzip();
            assert_eq!(i.set_reals(&names, &values), fmi2Status::fmi2OK);
            assert_eq!(
                i.do_step(0.0, STEP),
                fmi2Status::fmi2Error,
                "{:?}",
                i.take_messages()
            );
        }
        i.take_messages();
    }
    i
}

/// The FMI 2.0 co-simulation table (section 4.2.4), calls with the same row together (names
/// separated by spaces): is the call allowed (`x`) in [Instantiated, InitializationMode,
/// StepComplete, Terminated, Error]?
const TABLE: [(&str, &str); 14] = [
    (
        "xxxxx",
        "fmi2SetDebugLogging fmi2Reset fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate",
    ),
    (
        "xxxxx",
        "fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate",
    ),
    ("xxxxx", "fmi2GetTypesPlatform"),
    ("x....", "fmi2SetupExperiment fmi2EnterInitializationMode"),
    (".x...", "fmi2ExitInitializationMode"),
    ("..x..", "fmi2Terminate fmi2DoStep"),
    (
        ".xxxx",
        "fmi2GetReal fmi2GetInteger fmi2GetBoolean fmi2GetString",
    ),
    (".xxxx", "fmi2GetDirectionalDerivative"),
    (
        "xxx..",
        "fmi2SetReal fmi2SetInteger fmi2SetBoolean fmi2SetString",
    ),
    ("xxx..", "fmi2SetRealInputDerivatives"),
    ("..xxx", "fmi2GetRealOutputDerivatives"),
    (".....", "fmi2CancelStep"),
    (
        "..xx.",
        "fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus",
    ),
    ("..xx.", "fmi2GetStringStatus"),
];

/// Each call of a table with where it is allowed (`allowed[k]`: in the table's `k`-th state).
pub(crate) fn calls(
    table: &'static [(&str, &str)],
) -> impl Iterator<Item = (&'static str, Vec<bool>)> {
    table.iter().flat_map(|(row, names)| {
        let allowed: Vec<bool> = row.chars().map(|c| c == 'x').collect();
        names.split_whitespace().map(move |n| (n, allowed.clone()))
    })
}

/// Calls `name` with harmless arguments; the statuses a legal call may answer with.
unsafe fn call(
    i: &Instance,
    name: &str,
    first_input: Option<u32>,
) -> (fmi2Status, &'static [fmi2Status]) {
    use fmi2Status::*;
    let (a, c) = (&i.fmu.api, i.c);
    let mut real = [0.0f64; 1];
    let vr0 = [0u32];
    let mut s: fmi2FMUstate = null_mut();
    let ok: &[fmi2Status] = &[fmi2OK];
    unsafe {
        match name {
            "fmi2SetDebugLogging" => ((a.set_debug_logging)(c, 1, 0, null()), ok),
            "fmi2SetupExperiment" => ((a.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0), ok),
            "fmi2EnterInitializationMode" => ((a.enter_initialization_mode)(c), ok),
            "fmi2ExitInitializationMode" => ((a.exit_initialization_mode)(c), ok),
            "fmi2Terminate" => ((a.terminate)(c), ok),
            "fmi2Reset" => ((a.reset)(c), ok),
            "fmi2GetReal" => {
                let vr = [i.fmu.variables.iter().find(|v| v.real).map_or(0, |v| v.vr)];
                ((a.get_real)(c, vr.as_ptr(), 1, real.as_mut_ptr()), ok)
            }
            "fmi2GetInteger" => ((a.get_integer)(c, null(), 0, null_mut()), ok),
            "fmi2GetBoolean" => ((a.get_boolean)(c, null(), 0, null_mut()), ok),
            "fmi2GetString" => ((a.get_string)(c, null(), 0, null_mut()), ok),
            "fmi2SetReal" => match first_input {
                Some(vr) => ((a.set_real)(c, &vr, 1, &0.0), ok),
                None => ((a.set_real)(c, vr0.as_ptr(), 0, null()), ok),
            },
            "fmi2SetInteger" => ((a.set_integer)(c, null(), 0, null()), ok),
            "fmi2SetBoolean" => ((a.set_boolean)(c, null(), 0, null()), ok),
            "fmi2SetString" => ((a.set_string)(c, null(), 0, null()), ok),
            "fmi2GetFMUstate" => {
                let st = (a.get_fmu_state)(c, &mut s);
                (a.free_fmu_state)(c, &mut s);
                (st, ok)
            }
            "fmi2SetFMUstate" => {
                (a.get_fmu_state)(c, &mut s);
                let st = (a.set_fmu_state)(c, s);
                (a.free_fmu_state)(c, &mut s);
                (st, ok)
            }
            "fmi2FreeFMUstate" => ((a.free_fmu_state)(c, &mut s), ok),
            "fmi2SerializedFMUstateSize" => {
                (a.get_fmu_state)(c, &mut s);
                let mut n = 0usize;
                let st = (a.serialized_fmu_state_size)(c, s, &mut n);
                (a.free_fmu_state)(c, &mut s);
                (st, ok)
            }
            "fmi2SerializeFMUstate" => {
                (a.get_fmu_state)(c, &mut s);
                let mut buf = vec![0 as fmi2Byte; 1 << 20];
                let st = (a.serialize_fmu_state)(c, s, buf.as_mut_ptr(), buf.len());
                (a.free_fmu_state)(c, &mut s);
                (st, ok)
            }
            "fmi2DeSerializeFMUstate" => {
                let bytes = i.serialized();
                let st = (a.deserialize_fmu_state)(
                    c,
                    bytes.as_ptr() as *const fmi2Byte,
                    bytes.len(),
                    &mut s,
                );
                (a.free_fmu_state)(c, &mut s);
                (st, ok)
            }
            // OK where the FMU provides them (an empty request), fmi2Error where not.
            "fmi2GetDirectionalDerivative" => (
                (a.get_directional_derivative)(c, null(), 0, null(), 0, null(), null_mut()),
                &[fmi2OK, fmi2Error],
            ),
            "fmi2SetRealInputDerivatives" => (
                (a.set_real_input_derivatives)(c, null(), 0, null(), null()),
                ok,
            ),
            "fmi2GetRealOutputDerivatives" => (
                (a.get_real_output_derivatives)(c, null(), 0, null(), null_mut()),
                ok,
            ),
            "fmi2DoStep" => ((a.do_step)(c, 0.0, STEP, 1), ok),
            "fmi2CancelStep" => ((a.cancel_step)(c), ok),
            "fmi2GetStatus" => {
                let mut v = fmi2OK;
                ((a.get_status)(c, fmi2DoStepStatus, &mut v), &[fmi2Discard])
            }
            "fmi2GetRealStatus" => (
                (a.get_real_status)(c, fmi2LastSuccessfulTime, real.as_mut_ptr()),
                ok,
            ),
            "fmi2GetIntegerStatus" => {
                let mut v = 0;
                (
                    (a.get_integer_status)(c, fmi2PendingStatus, &mut v),
                    &[fmi2Discard],
                )
            }
            "fmi2GetBooleanStatus" => {
                let mut v = 0;
                ((a.get_boolean_status)(c, fmi2Terminated, &mut v), ok)
            }
            "fmi2GetStringStatus" => {
                let mut v: fmi2String = null();
                (
                    (a.get_string_status)(c, fmi2PendingStatus, &mut v),
                    &[fmi2Discard],
                )
            }
            "fmi2GetTypesPlatform" => {
                let p = CStrPtr((a.get_types_platform)());
                let v = CStrPtr((a.get_version)());
                assert_eq!((p.text(), v.text()), ("default".into(), "2.0".into()));
                (fmi2OK, ok)
            }
            other => panic!("no call {other}"),
        }
    }
}

struct CStrPtr(fmi2String);

impl CStrPtr {
    fn text(&self) -> String {
        unsafe { std::ffi::CStr::from_ptr(self.0) }
            .to_string_lossy()
            .into_owned()
    }
}

/// The instance's serialized FMU state, then what `call` returns, the messages it logged, and
/// whether they refuse the call for the instance's state.
fn probed<T>(i: &Instance, call: impl FnOnce() -> T) -> (Vec<u8>, T, Vec<crate::Message>, bool) {
    let before = i.serialized();
    i.take_messages();
    let result = call();
    let msgs = i.take_messages();
    let refused = msgs
        .iter()
        .any(|m| m.text.contains("is not allowed in state"));
    (before, result, msgs, refused)
}

/// Every call in every reachable state: allowed ones work, illegal ones give `fmi2Error`, a
/// message naming the call and the state, and leave the instance in the Error state, from
/// which the FMU state taken before brings it back.
pub fn state_machine(spec: &Spec) {
    let fmu = Fmu::load(spec.id);
    let first_input = fmu.names("input").first().map(|n| fmu.vr(n));
    for (name, allowed) in calls(&TABLE) {
        for (k, state) in STATES.iter().enumerate() {
            let i = bring(&fmu, *state, spec);
            let (before, (status, legal), msgs, refused) =
                probed(&i, || unsafe { call(&i, name, first_input) });
            if allowed[k] {
                assert!(
                    !refused,
                    "{}: {name} in {state:?} was refused: {msgs:?}",
                    spec.id
                );
                assert!(
                    legal.contains(&status),
                    "{}: {name} in {state:?} gave {status:?}: {msgs:?}",
                    spec.id
                );
            } else {
                assert_eq!(
                    status,
                    fmi2Status::fmi2Error,
                    "{}: {name} in {state:?} must be refused",
                    spec.id
                );
                assert!(
                    refused
                        && msgs
                            .iter()
                            .any(|m| m.text.contains(name) && m.status == fmi2Status::fmi2Error),
                    "{}: {name} in {state:?}: no message naming the call: {msgs:?}",
                    spec.id
                );
                let what = format!("{}: refused {name} in {state:?}", spec.id);
                // In Error, the refusal names the error that put it there.
                let earlier = if matches!(state, S::Error) {
                    "failed"
                } else {
                    name
                };
                in_error_until_restored(&i, &what, earlier, &before);
            }
            assert!(
                msgs.iter().all(|m| m.format == "%s"),
                "format is not %s: {msgs:?}"
            );
        }
    }
}

fn run<'a>(
    i: &Instance<'a>,
    spec: &Spec,
    which: usize,
    from: usize,
    steps: usize,
) -> Vec<Vec<f64>> {
    let mut out = Vec::with_capacity(steps);
    for k in from..from + steps {
        for (n, x) in (spec.inputs)(k, which) {
            assert_eq!(i.set_reals(&[n], &[x]), fmi2Status::fmi2OK);
        }
        assert_eq!(
            i.do_step(k as f64 * STEP, STEP),
            fmi2Status::fmi2OK,
            "step {k}: {:?}",
            i.take_messages()
        );
        out.push(i.all_reals());
    }
    out
}

fn ready<'a>(fmu: &'a Fmu, name: &str) -> Instance<'a> {
    let i = fmu.instantiate(name);
    i.initialize(&[]);
    i
}

/// The outputs of `n` steps of each of the two input waves, each on a fresh instance alone.
fn alone(fmu: &Fmu, spec: &Spec, n: usize) -> Vec<Vec<Vec<f64>>> {
    (0..2)
        .map(|w| run(&ready(fmu, "alone"), spec, w, 0, n))
        .collect()
}

/// Two instances stepped interleaved give exactly what each gives alone.
pub fn independent_instances(spec: &Spec) {
    let fmu = Fmu::load(spec.id);
    let n = 200;
    let alone = alone(&fmu, spec, n);
    let (a, b) = (ready(&fmu, "a"), ready(&fmu, "b"));
    for (k, (wa, wb)) in alone[0].iter().zip(&alone[1]).enumerate() {
        assert_eq!(&run(&a, spec, 0, k, 1)[0], wa, "instance a at step {k}");
        assert_eq!(&run(&b, spec, 1, k, 1)[0], wb, "instance b at step {k}");
    }
}

/// `fmi2GetFMUstate`/`fmi2SetFMUstate` and serialization continue bit-identically, also in a
/// fresh instance; `fmi2Reset` then a rerun gives the same result.
pub fn state_and_reset(spec: &Spec) {
    let fmu = Fmu::load(spec.id);
    let i = ready(&fmu, "saved");
    run(&i, spec, 0, 0, 100);
    // In memory.
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(
        unsafe { (fmu.api.get_fmu_state)(i.c, &mut s) },
        fmi2Status::fmi2OK
    );
    let bytes = i.serialized();
    let first = run(&i, spec, 0, 100, 100);
    assert_eq!(
        unsafe { (fmu.api.set_fmu_state)(i.c, s) },
        fmi2Status::fmi2OK
    );
    assert_eq!(run(&i, spec, 0, 100, 100), first, "after fmi2SetFMUstate");
    // Overwriting an existing state slot, then freeing it.
    assert_eq!(
        unsafe { (fmu.api.get_fmu_state)(i.c, &mut s) },
        fmi2Status::fmi2OK
    );
    assert_eq!(
        unsafe { (fmu.api.free_fmu_state)(i.c, &mut s) },
        fmi2Status::fmi2OK
    );
    assert!(s.is_null());
    // Serialized, into the same and into a fresh instance.
    assert_eq!(i.restore(&bytes), fmi2Status::fmi2OK);
    assert_eq!(run(&i, spec, 0, 100, 100), first, "after deserializing");
    let fresh = fmu.instantiate("fresh");
    assert_eq!(
        fresh.restore(&bytes),
        fmi2Status::fmi2OK,
        "{:?}",
        fresh.take_messages()
    );
    assert_eq!(run(&fresh, spec, 0, 100, 100), first, "in a fresh instance");
    // Reset restores every start value: a rerun is identical.
    let whole = run(&ready(&fmu, "whole"), spec, 0, 0, 150);
    assert_eq!(unsafe { (fmu.api.reset)(i.c) }, fmi2Status::fmi2OK);
    i.initialize(&[]);
    assert_eq!(run(&i, spec, 0, 0, 150), whole, "after fmi2Reset");
}

/// The worst arguments we can think of, each call under the watchdog's time limit.
const WORST_REALS: [f64; 12] = [
    0.0,
    1e-6,
    5e-324,
    -5e-324,
    1e-300,
    1e-9,
    1e3,
    1e300,
    -1e300,
    f64::MAX,
    f64::MIN,
    f64::MIN_POSITIVE,
];
const WORST_STEPS: [f64; 9] = [5e-324, 1e-300, 1e-12, 0.1, 1.0, 1e3, 1e300, f64::MAX, 0.5];

fn explained(i: &Instance, status: fmi2Status, what: &str) {
    let msgs = i.take_messages();
    if status != fmi2Status::fmi2OK {
        assert!(
            msgs.iter().any(|m| m.status == status),
            "{what} gave {status:?} with no message of that status: {msgs:?}"
        );
    }
    assert!(msgs.iter().all(|m| m.format == "%s"), "{msgs:?}");
}

/// Issue 14, spec §4: every parameter at every extreme value, then steps of every extreme
/// size with every input at an extreme, each call under [`crate::watchdog::limit`]: every call
/// returns, every non-OK status is explained, and an accepted step leaves finite outputs.
pub fn every_call_returns_in_bounded_time(spec: &Spec) {
    use crate::watchdog::bounded;
    use fmi2Status::*;
    let fmu = Fmu::load(spec.id);
    let params: Vec<String> = fmu
        .variables
        .iter()
        .filter(|v| v.causality == "parameter" && v.real)
        .map(|v| v.name.clone())
        .collect();
    let inputs = fmu.names("input");
    for p in &params {
        for x in WORST_REALS {
            let i = fmu.instantiate("worst");
            assert_eq!(i.setup(0.0, None), fmi2OK);
            assert_eq!(i.enter_init(), fmi2OK);
            assert_eq!(i.set_reals(&[p], &[x]), fmi2OK);
            let st = bounded(
                || format!("{}: exit init with {p} = {x:e}", spec.id),
                || i.exit_init(),
            );
            explained(&i, st, &format!("{p} = {x:e}"));
            if st != fmi2OK {
                assert_eq!(st, fmi2Error, "{p} = {x:e}");
                continue;
            }
            let st = bounded(
                || format!("{}: 0.1 s step with {p} = {x:e}", spec.id),
                || i.do_step(0.0, 0.1),
            );
            explained(&i, st, &format!("step with {p} = {x:e}"));
            if st == fmi2OK {
                assert!(i.all_reals().iter().all(|v| v.is_finite()), "{p} = {x:e}");
            }
        }
    }
    for h in WORST_STEPS {
        for x in WORST_REALS {
            let i = ready(&fmu, "worst-step");
            for n in &inputs {
                assert_eq!(i.set_reals(&[n], &[x]), fmi2OK);
            }
            let st = bounded(
                || format!("{}: step of {h:e} s, inputs {x:e}", spec.id),
                || i.do_step(0.0, h),
            );
            explained(&i, st, &format!("h = {h:e}, inputs {x:e}"));
            let (got, values) = bounded(
                || format!("{}: get after h = {h:e}", spec.id),
                || {
                    i.try_reals(
                        &fmu.names("output")
                            .iter()
                            .map(|s| s.as_str())
                            .collect::<Vec<_>>(),
                    )
                },
            );
            explained(&i, got, &format!("outputs after h = {h:e}, inputs {x:e}"));
            if st == fmi2OK && got == fmi2OK {
                assert!(
                    values.iter().all(|v| v.is_finite()),
                    "h = {h:e}, inputs {x:e}: {values:?}"
                );
            }
        }
    }
}

/// spec §4: instances called from several threads at once (one thread per instance) give
/// exactly their serial results; a thousand live instances are independent. Prints the memory
/// per instance.
pub fn instances_on_threads_and_a_thousand_at_once(spec: &Spec) {
    let fmu = Fmu::load(spec.id);
    let n = 300;
    let alone = alone(&fmu, spec, n);
    std::thread::scope(|scope| {
        let workers: Vec<_> = (0..4)
            .map(|k| {
                let fmu = &fmu;
                scope.spawn(move || run(&ready(fmu, &format!("thread {k}")), spec, k % 2, 0, n))
            })
            .collect();
        for (k, w) in workers.into_iter().enumerate() {
            assert_eq!(w.join().expect("no panic"), alone[k % 2], "thread {k}");
        }
    });
    let rss = || -> f64 {
        let statm = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
        let pages: f64 = statm
            .split_whitespace()
            .nth(1)
            .and_then(|x| x.parse().ok())
            .unwrap_or(0.0);
        pages * 4096.0
    };
    let before = rss();
    let many: Vec<Instance> = (0..1000)
        .map(|k| ready(&fmu, &format!("many {k}")))
        .collect();
    let per = (rss() - before) / 1000.0;
    println!(
        "{}: about {:.1} kB per live instance",
        spec.id,
        per / 1024.0
    );
    for (k, pair) in alone[0].iter().zip(&alone[1]).take(5).enumerate() {
        for (j, i) in many.iter().enumerate() {
            let want = if j % 2 == 0 { pair.0 } else { pair.1 };
            assert_eq!(
                &run(i, spec, j % 2, k, 1)[0],
                want,
                "instance {j}, step {k}"
            );
        }
    }
}

/// spec §3: a parameter's declared `min` and `max` are what the FMU enforces: just outside
/// either, initialization ends with `fmi2Error` and a message naming the parameter; every
/// physical parameter (masses, inertias, lengths, `max_step`) declares a minimum.
pub fn declared_ranges_are_enforced(spec: &Spec) {
    let fmu = Fmu::load(spec.id);
    for v in fmu
        .variables
        .iter()
        .filter(|v| v.causality == "parameter" && v.real)
    {
        let physical = !v.name.ends_with("_start")
            && ![
                "x_E_end",
                "y_E_end",
                "x_F_end",
                "y_F_end",
                "crack_amplitude",
                "crack_waves",
            ]
            .contains(&v.name.as_str());
        assert!(
            !physical || v.min.is_some_and(|m| m > 0.0),
            "{}: parameter {} declares no positive minimum",
            spec.id,
            v.name
        );
        let outside = [
            v.min.map(|m| m * (1.0 - 1e-9) - f64::MIN_POSITIVE),
            v.max.map(|m| m * (1.0 + 1e-9)),
        ];
        for x in outside.into_iter().flatten() {
            let i = fmu.instantiate("range");
            assert_eq!(i.setup(0.0, None), fmi2Status::fmi2OK);
            assert_eq!(i.enter_init(), fmi2Status::fmi2OK);
            assert_eq!(i.set_reals(&[&v.name], &[x]), fmi2Status::fmi2OK);
            let before = i.serialized();
            let st = i.exit_init();
            assert_refused(&i, st, &format!("{} = {x:e}", v.name), &v.name, &before);
        }
    }
}

/// A small deterministic generator (xorshift64*) for the test's random bytes.
pub struct Noise(pub u64);

impl Noise {
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    pub fn bytes(&mut self, n: usize) -> Vec<u8> {
        (0..n).map(|_| self.next_u64() as u8).collect()
    }
}

/// `bytes` with a recomputed checksum: an alteration the CRC cannot see, so a later check
/// must.
fn resealed(mut bytes: Vec<u8>) -> Vec<u8> {
    let n = bytes.len() - 4;
    let crc = crc32fast::hash(&bytes[..n]);
    bytes[n..].copy_from_slice(&crc.to_le_bytes());
    bytes
}

/// Issue 14, spec §4: `fmi2DeSerializeFMUstate` takes exactly the bytes this FMU wrote. Random
/// bytes, right-size random bytes, every single flipped bit, every truncation, trailing bytes,
/// another FMU's state, an older format version and another interface's GUID are all refused
/// with `fmi2Error` and a message (the instance then in Error until its own state is restored).
pub fn serialized_states_are_checked(spec: &Spec) {
    serialized_states_checked(spec, Flips::EveryBit);
}

/// Which single-bit corruptions of a serialized state a check tries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flips {
    /// Every bit of the state, one at a time (the host's tests).
    EveryBit,
    /// One bit of every byte, the bit rotating with the byte's index: every byte of the format
    /// is corrupted once, in an eighth of the time. For a platform's run under Wine or qemu
    /// (twenty to fifty times slower than the host), where the question is whether that
    /// platform's binary reads and checks the format as the host's does, not the format's design.
    OnePerByte,
}

/// [`serialized_states_are_checked`] with a choice of the bit flips.
pub fn serialized_states_checked(spec: &Spec, flips: Flips) {
    let fmu = Fmu::load(spec.id);
    let i = ready(&fmu, "format");
    run(&i, spec, 0, 0, 10);
    let good = i.serialized();
    let before = good.clone();
    assert_eq!(i.restore(&good), fmi2Status::fmi2OK);
    let refused = |bytes: &[u8], what: &str, needle: &str| {
        let st = i.restore(bytes);
        assert_refused(&i, st, what, needle, &before);
    };
    let mut noise = Noise(0x9e37_79b9_7f4a_7c15);
    for n in [0, 1, 16, 40, 1000] {
        refused(
            &noise.bytes(n),
            &format!("{n} random bytes"),
            "not a serialized state",
        );
    }
    for k in 0..20 {
        let junk = noise.bytes(good.len());
        refused(&junk, &format!("right-size random bytes #{k}"), "no header");
        // The right header in front of random bytes: only the checksum can tell.
        let mut forged = good[..28].to_vec();
        forged.extend_from_slice(&junk[28..]);
        refused(&forged, "a header over random bytes", "checksum");
        // ... and with a checksum that fits: the payload must still be refused.
        refused(
            &resealed(forged),
            "random payload, resealed",
            "not a serialized state",
        );
    }
    let bits: Vec<usize> = match flips {
        Flips::EveryBit => (0..good.len() * 8).collect(),
        Flips::OnePerByte => (0..good.len()).map(|byte| 8 * byte + byte % 8).collect(),
    };
    for bit in bits {
        let mut b = good.clone();
        b[bit / 8] ^= 1 << (bit % 8);
        refused(&b, &format!("bit {bit} flipped"), "not a serialized state");
    }
    for n in 0..good.len() {
        refused(
            &good[..n],
            &format!("truncated to {n} bytes"),
            "not a serialized state",
        );
    }
    let mut padded = good.clone();
    padded.push(0);
    refused(&padded, "a byte appended", "truncated or padded");
    // Version 1 (the format before issue 14), sealed as a writer of it would have.
    let mut old = good.clone();
    old[16..20].copy_from_slice(&1u32.to_le_bytes());
    refused(&resealed(old), "format version 1", "format version 1");
    // The same FMU identifier with another interface GUID (a last hex digit changed).
    let g = good
        .windows(fmu.guid.len())
        .position(|w| w == fmu.guid.as_bytes())
        .expect("the GUID is in the header");
    let mut other = good.clone();
    let last = g + fmu.guid.len() - 2;
    other[last] = if other[last] == b'0' { b'1' } else { b'0' };
    refused(
        &resealed(other),
        "another interface's GUID",
        "another version",
    );
    // Another FMU's perfectly good state.
    for id in crate::FMU_IDS.iter().filter(|id| **id != spec.id) {
        let other_fmu = Fmu::load(id);
        let o = ready(&other_fmu, "other");
        refused(&o.serialized(), &format!("a state of {id}"), id);
    }
    // The instance still restores its own state and steps.
    assert_eq!(i.restore(&good), fmi2Status::fmi2OK);
    assert_eq!(i.do_step(10.0 * STEP, STEP), fmi2Status::fmi2OK);
}

fn assert_refused(i: &Instance, status: fmi2Status, what: &str, needle: &str, before: &[u8]) {
    let msgs = i.take_messages();
    assert_eq!(status, fmi2Status::fmi2Error, "{what}: {msgs:?}");
    assert!(
        msgs.iter()
            .any(|m| m.status == fmi2Status::fmi2Error && m.text.contains(needle)),
        "{what}: no message containing {needle:?}: {msgs:?}"
    );
    in_error_until_restored(i, what, needle, before);
}

/// After a call answered `fmi2Error` (`needle` in its message): "the simulation cannot be
/// continued with this FMU instance" (FMI 2.0 section 2.1.3), so it is in the Error state,
/// where a call the table does not allow there is refused with the earlier error named; the FMU
/// state serialized `before` the call brings it back exactly.
pub fn in_error_until_restored(i: &Instance, what: &str, needle: &str, before: &[u8]) {
    let st = unsafe { (i.fmu.api.terminate)(i.c) };
    let msgs = i.take_messages();
    assert_eq!(
        st,
        fmi2Status::fmi2Error,
        "{what}: Terminate after it: {msgs:?}"
    );
    assert!(
        msgs.iter().any(|m| m.text.contains("in state Error")
            && m.text.contains("an earlier call failed")
            && m.text.contains(needle)),
        "{what}: the instance is not in the Error state, or the refusal does not name the \
         earlier error ({needle:?}): {msgs:?}"
    );
    assert_eq!(
        i.restore(before),
        fmi2Status::fmi2OK,
        "{what}: {:?}",
        i.take_messages()
    );
    assert_eq!(
        i.serialized(),
        before,
        "{what}: the restored instance differs"
    );
}

/// spec §4: every kind of bad input gets `fmi2Error` (or NULL) and a message, never a crash,
/// and leaves the instance in the Error state, from which the state taken before restores it.
pub fn bad_input(spec: &Spec) {
    let fmu = Fmu::load(spec.id);
    let a = &fmu.api;
    // fmi2Instantiate.
    let (none, msgs) = fmu.try_instantiate("x", "{00000000-0000-0000-0000-000000000000}");
    assert!(
        none.is_none() && msgs.iter().any(|m| m.text.contains("GUID")),
        "{msgs:?}"
    );
    let (none, msgs) = fmu.try_instantiate("", &fmu.guid);
    assert!(
        none.is_none() && msgs.iter().any(|m| m.text.contains("instanceName")),
        "{msgs:?}"
    );
    let guid = std::ffi::CString::new(fmu.guid.clone()).unwrap();
    assert!(unsafe {
        (a.instantiate)(
            c"x".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            null(),
            0,
            0,
        )
    }
    .is_null());
    unsafe { (a.free_instance)(null_mut()) };
    assert_eq!(
        unsafe { (a.do_step)(null_mut(), 0.0, STEP, 1) },
        fmi2Status::fmi2Error
    );
    assert_eq!(
        unsafe { (a.get_real)(null_mut(), null(), 0, null_mut()) },
        fmi2Status::fmi2Error
    );

    // A '%' in the instance name is passed through, never interpreted.
    let odd = fmu.instantiate("odd%s%n%d%%");
    assert_eq!(odd.do_step(0.0, STEP), fmi2Status::fmi2Error);
    let msgs = odd.take_messages();
    assert!(
        msgs.iter()
            .any(|m| m.instance == "odd%s%n%d%%" && m.format == "%s"),
        "{msgs:?}"
    );

    // In step mode.
    let i = ready(&fmu, "bad");
    run(&i, spec, 0, 0, 5);
    let t = 5.0 * STEP;
    let before = i.serialized();
    let target = fmu
        .names("input")
        .first()
        .cloned()
        .unwrap_or_else(|| fmu.names("parameter")[0].clone());
    let vr = fmu.vr(&target);
    for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let st = unsafe { (a.set_real)(i.c, &vr, 1, &x) };
        assert_refused(&i, st, &format!("{target} = {x}"), &target, &before);
    }
    let unknown = 9999u32;
    let mut out = [0.0];
    let st = unsafe { (a.get_real)(i.c, &unknown, 1, out.as_mut_ptr()) };
    assert_refused(
        &i,
        st,
        "get vr 9999",
        "unknown value reference 9999",
        &before,
    );
    let st = unsafe { (a.set_real)(i.c, &unknown, 1, &1.0) };
    assert_refused(
        &i,
        st,
        "set vr 9999",
        "unknown value reference 9999",
        &before,
    );
    let st = unsafe { (a.get_real)(i.c, null(), 1, out.as_mut_ptr()) };
    assert_refused(&i, st, "NULL vr", "NULL", &before);
    let st = unsafe { (a.get_real)(i.c, &vr, 1, null_mut()) };
    assert_refused(&i, st, "NULL value", "NULL", &before);
    let st = unsafe { (a.set_real)(i.c, null(), 1, &1.0) };
    assert_refused(&i, st, "NULL vr in set", "NULL", &before);
    let param = fmu.names("parameter")[0].clone();
    let st = i.set_reals(&[&param], &[1.0]);
    assert_refused(&i, st, "a parameter in step mode", &param, &before);
    for h in [0.0, -STEP, f64::NAN, f64::INFINITY] {
        let st = i.do_step(t, h);
        assert_refused(
            &i,
            st,
            &format!("h = {h}"),
            "communicationStepSize",
            &before,
        );
    }
    let st = i.do_step(t + 1.0, STEP);
    assert_refused(
        &i,
        st,
        "a wrong communication point",
        "differs from the FMU's time",
        &before,
    );
    let st = unsafe { (a.get_fmu_state)(i.c, null_mut()) };
    assert_refused(&i, st, "NULL FMUstate*", "NULL", &before);
    let st = unsafe { (a.set_fmu_state)(i.c, null_mut()) };
    assert_refused(&i, st, "NULL FMUstate", "NULL", &before);
    let junk = [7 as fmi2Byte; 40];
    let mut s: fmi2FMUstate = null_mut();
    let st = unsafe { (a.deserialize_fmu_state)(i.c, junk.as_ptr(), junk.len(), &mut s) };
    assert_refused(
        &i,
        st,
        "junk serialized state",
        "not a serialized state",
        &before,
    );
    let cat = [c"noSuchCategory".as_ptr()];
    let st = unsafe { (a.set_debug_logging)(i.c, 1, 1, cat.as_ptr()) };
    assert_refused(&i, st, "unknown log category", "noSuchCategory", &before);
    // Restored after each refusal, the instance steps on.
    assert_eq!(i.do_step(t, STEP), fmi2Status::fmi2OK);

    // stopTime is honoured, with a tolerance for the rounding of t + h.
    let j = fmu.instantiate("stop");
    assert_eq!(j.setup(0.0, Some(0.01)), fmi2Status::fmi2OK);
    assert_eq!(j.enter_init(), fmi2Status::fmi2OK);
    assert_eq!(j.exit_init(), fmi2Status::fmi2OK);
    let mut tt = 0.0;
    for _ in 0..10 {
        assert_eq!(
            j.do_step(tt, STEP),
            fmi2Status::fmi2OK,
            "{:?}",
            j.take_messages()
        );
        tt += STEP;
    }
    let before = j.serialized();
    let st = j.do_step(tt, STEP);
    assert_refused(&j, st, "beyond stopTime", "stopTime", &before);

    // An out-of-range parameter is refused when initialization ends; restored to Initialization
    // Mode, a NaN for it is refused too.
    let (name, value, needle) = spec.bad_parameter;
    let k = fmu.instantiate("param");
    assert_eq!(k.setup(0.0, None), fmi2Status::fmi2OK);
    assert_eq!(k.enter_init(), fmi2Status::fmi2OK);
    assert_eq!(k.set_reals(&[name], &[value]), fmi2Status::fmi2OK);
    let before = k.serialized();
    let st = k.exit_init();
    assert_refused(&k, st, &format!("{name} = {value}"), needle, &before);
    let st = k.set_reals(&[name], &[f64::NAN]);
    assert_refused(&k, st, &format!("{name} = NaN"), name, &before);
}

/// `modelDescription/<id>.xml` in the repository is exactly what the variable table generates.
pub fn model_description_is_checked_in<M: mobman_fmi::Model>() {
    let id = M::INFO.model_identifier;
    let path = crate::repo_root()
        .join("modelDescription")
        .join(format!("{id}.xml"));
    let checked_in =
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        checked_in == mobman_fmi2::model_description::<M>(),
        "{} differs from the variable table; regenerate it with `make model-descriptions` and commit it",
        path.display()
    );
}

/// Issue 10: a panic inside a model never crosses the C boundary, on every platform: with the
/// guard probe (`fmu/guard_probe`) panicking in initialization, in `fmi2DoStep` or in the
/// output update, the call returns `fmi2Fatal` with a message naming the call and the panic,
/// later calls are refused (the Fatal state), and the instance can still be freed.
pub fn panics_become_fatal(probe: &Fmu) {
    use fmi2Status::*;
    for (place, what) in [
        (1, "initialization"),
        (2, "fmi2DoStep"),
        (3, "output update"),
    ] {
        let i = probe.instantiate("probe");
        assert_eq!(i.setup(0.0, None), fmi2OK);
        assert_eq!(i.enter_init(), fmi2OK);
        assert_eq!(i.set_integer("panic_in", place), fmi2OK);
        let status = match place {
            1 => i.exit_init(),
            2 => {
                assert_eq!(i.exit_init(), fmi2OK, "{:?}", i.take_messages());
                i.do_step(0.0, STEP)
            }
            _ => {
                assert_eq!(i.exit_init(), fmi2OK, "{:?}", i.take_messages());
                assert_eq!(i.set_reals(&["u"], &[1.0]), fmi2OK);
                i.try_reals(&["y"]).0
            }
        };
        let msgs = i.take_messages();
        assert_eq!(status, fmi2Fatal, "a panic in {what}: {msgs:?}");
        assert!(
            msgs.iter().any(|m| m.status == fmi2Fatal
                && m.text.contains("panic")
                && m.text.contains(what.split(' ').next().unwrap_or(what))),
            "a panic in {what}: {msgs:?}"
        );
        assert_eq!(i.do_step(0.0, STEP), fmi2Error, "after fmi2Fatal");
        assert_eq!(
            unsafe { (probe.api.reset)(i.c) },
            fmi2Error,
            "fmi2Reset after fmi2Fatal"
        );
        // Dropping the instance calls fmi2FreeInstance, which is still allowed.
    }
}

/// Model Exchange states a test can reach, in the order of [`ME_TABLE`]'s columns.
#[derive(Debug, Clone, Copy)]
enum MeState {
    Instantiated,
    Initialization,
    Event,
    ContinuousTime,
    Terminated,
}

/// FMI 2.0 section 3.2.3, written here from the standard, calls with the same row together: is
/// the call allowed (`x`) in [Instantiated, InitializationMode, EventMode, ContinuousTimeMode,
/// Terminated, Error]? (In Error only what diagnoses the failure, restores a state or resets.)
/// Co-Simulation's calls are never allowed in a Model Exchange instance.
pub(crate) const ME_TABLE: [(&str, &str); 14] = [
    ("x.....", "fmi2SetupExperiment fmi2EnterInitializationMode"),
    (".x....", "fmi2ExitInitializationMode"),
    ("..xx..", "fmi2Terminate fmi2SetTime"),
    ("xxxxxx", "fmi2SetDebugLogging fmi2Reset"),
    ("xxxxxx", "fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate"),
    (
        "xxxxxx",
        "fmi2SerializedFMUstateSize fmi2SerializeFMUstate fmi2DeSerializeFMUstate",
    ),
    (
        ".xxxxx",
        "fmi2GetReal fmi2GetDirectionalDerivative fmi2GetDerivatives",
    ),
    (".xxxxx", "fmi2GetEventIndicators fmi2GetContinuousStates"),
    ("xxxx..", "fmi2SetReal"),
    ("xxx...", "fmi2SetInteger"),
    (
        "...x..",
        "fmi2EnterEventMode fmi2CompletedIntegratorStep fmi2SetContinuousStates",
    ),
    (
        "..x...",
        "fmi2NewDiscreteStates fmi2EnterContinuousTimeMode",
    ),
    ("x.xxxx", "fmi2GetNominalsOfContinuousStates"),
    ("......", "fmi2DoStep fmi2GetRealStatus"),
];

fn bring_me<'a>(fmu: &'a Fmu, s: MeState) -> Instance<'a> {
    use fmi2Status::fmi2OK;
    let i = fmu.instantiate_me("me");
    if matches!(s, MeState::Instantiated) {
        return i;
    }
    assert_eq!(i.setup(0.0, None), fmi2OK);
    assert_eq!(i.enter_init(), fmi2OK);
    if matches!(s, MeState::Initialization) {
        return i;
    }
    assert_eq!(i.exit_init(), fmi2OK, "{:?}", i.take_messages());
    let mut info = fmi2EventInfo::default();
    assert_eq!(
        unsafe { (fmu.api.new_discrete_states)(i.c, &mut info) },
        fmi2OK
    );
    assert_eq!(info.newDiscreteStatesNeeded, 0);
    match s {
        MeState::Event => {}
        MeState::ContinuousTime => {
            assert_eq!(unsafe { (fmu.api.enter_continuous_time_mode)(i.c) }, fmi2OK)
        }
        _ => assert_eq!(unsafe { (fmu.api.terminate)(i.c) }, fmi2OK),
    }
    i
}

/// One call of [`ME_TABLE`] with harmless arguments: its status.
unsafe fn me_call(i: &Instance, name: &str, n: usize, input: u32) -> fmi2Status {
    let (a, c) = (&i.fmu.api, i.c);
    let (mut x, mut b) = (vec![0.0f64; n.max(1)], [0i32; 2]);
    let mut info = fmi2EventInfo::default();
    unsafe {
        match name {
            "fmi2SetupExperiment" => (a.setup_experiment)(c, 0, 0.0, 0.0, 0, 0.0),
            "fmi2EnterInitializationMode" => (a.enter_initialization_mode)(c),
            "fmi2ExitInitializationMode" => (a.exit_initialization_mode)(c),
            "fmi2Terminate" => (a.terminate)(c),
            "fmi2Reset" => (a.reset)(c),
            "fmi2GetReal" => (a.get_real)(c, &input, 1, x.as_mut_ptr()),
            "fmi2SetReal" => (a.set_real)(c, &input, 1, &0.0),
            "fmi2SetInteger" => (a.set_integer)(c, null(), 0, null()),
            // The same calls in both interfaces: as the Co-Simulation table makes them.
            "fmi2SetDebugLogging"
            | "fmi2GetFMUstate"
            | "fmi2SetFMUstate"
            | "fmi2FreeFMUstate"
            | "fmi2SerializedFMUstateSize"
            | "fmi2SerializeFMUstate"
            | "fmi2DeSerializeFMUstate" => call(i, name, Some(input)).0,
            "fmi2GetDirectionalDerivative" => {
                (a.get_directional_derivative)(c, null(), 0, null(), 0, null(), null_mut())
            }
            "fmi2EnterEventMode" => (a.enter_event_mode)(c),
            "fmi2NewDiscreteStates" => (a.new_discrete_states)(c, &mut info),
            "fmi2EnterContinuousTimeMode" => (a.enter_continuous_time_mode)(c),
            "fmi2CompletedIntegratorStep" => {
                let (p, q) = b.split_at_mut(1);
                (a.completed_integrator_step)(c, 1, p.as_mut_ptr(), q.as_mut_ptr())
            }
            "fmi2SetTime" => (a.set_time)(c, 0.0),
            "fmi2SetContinuousStates" => {
                let mut now = vec![0.0; n];
                (a.get_continuous_states)(c, now.as_mut_ptr(), n);
                (a.set_continuous_states)(c, now.as_ptr(), n)
            }
            "fmi2GetDerivatives" => (a.get_derivatives)(c, x.as_mut_ptr(), n),
            "fmi2GetEventIndicators" => (a.get_event_indicators)(c, null_mut(), 0),
            "fmi2GetContinuousStates" => (a.get_continuous_states)(c, x.as_mut_ptr(), n),
            "fmi2GetNominalsOfContinuousStates" => {
                (a.get_nominals_of_continuous_states)(c, x.as_mut_ptr(), n)
            }
            "fmi2DoStep" => (a.do_step)(c, 0.0, STEP, 1),
            "fmi2GetRealStatus" => (a.get_real_status)(c, fmi2LastSuccessfulTime, x.as_mut_ptr()),
            other => panic!("no call {other}"),
        }
    }
}

/// Issue 13: a Model Exchange instance follows FMI 2.0 section 3.2.3 on every call, as the
/// Co-Simulation one does its table: allowed calls succeed, illegal ones give `fmi2Error`, a
/// message naming the call, and leave the instance in Error until restored; the event functions report no
/// events; a Co-Simulation-only FMU refuses to be instantiated for Model Exchange.
pub fn model_exchange_state_machine(fmu: &Fmu, n_states: usize) {
    use fmi2Status::*;
    let input = fmu.vr(&fmu.names("input")[0]);
    for (name, allowed) in calls(&ME_TABLE) {
        for (k, state) in [
            MeState::Instantiated,
            MeState::Initialization,
            MeState::Event,
            MeState::ContinuousTime,
            MeState::Terminated,
        ]
        .iter()
        .enumerate()
        {
            let i = bring_me(fmu, *state);
            let (before, status, msgs, refused) =
                probed(&i, || unsafe { me_call(&i, name, n_states, input) });
            if allowed[k] {
                assert!(
                    !refused && status == fmi2OK,
                    "{name} in {state:?}: {status:?} {msgs:?}"
                );
            } else {
                assert_eq!(status, fmi2Error, "{name} in {state:?} must be refused");
                assert!(
                    refused && msgs.iter().any(|m| m.text.contains(name)),
                    "{msgs:?}"
                );
                // The probe may be two calls (a read first): the first refusal is named.
                let what = format!("refused {name} in {state:?}");
                in_error_until_restored(&i, &what, "is not allowed in state", &before);
            }
        }
    }
    // Wrong lengths are refused, naming the count.
    let i = bring_me(fmu, MeState::ContinuousTime);
    let before = i.serialized();
    let mut x = vec![0.0; n_states + 1];
    let st = unsafe { (fmu.api.get_derivatives)(i.c, x.as_mut_ptr(), n_states + 1) };
    assert_refused(&i, st, "nx too large", "continuous states", &before);
    let st = unsafe { (fmu.api.get_event_indicators)(i.c, x.as_mut_ptr(), 1) };
    assert_refused(&i, st, "an event indicator", "no event indicators", &before);
    x[0] = f64::NAN;
    let st = unsafe { (fmu.api.set_continuous_states)(i.c, x.as_ptr(), n_states) };
    assert_refused(&i, st, "a NaN state", "NaN", &before);
}

/// A Co-Simulation-only FMU refuses `fmi2Instantiate` for Model Exchange, saying why.
pub fn refuses_model_exchange(fmu: &Fmu) {
    let (none, msgs) = fmu.try_instantiate_as("me", &fmu.guid, fmi2ModelExchange);
    assert!(none.is_none(), "{} gave a Model Exchange instance", fmu.id);
    assert!(
        msgs.iter().any(|m| m.text.contains("Co-Simulation only")),
        "{msgs:?}"
    );
}
