//! Checks every FMU's FMI 3.0 edition must pass, through the C ABI: the FMI 3.0 Co-Simulation
//! state machine against a table written here from the standard (independently of the
//! layer's), bad input, FMU states continuing bit for bit, interleaved instances, and the same
//! numbers as the FMI 2.0 edition (one library, one model underneath).

use crate::conformance::Spec;
use crate::fmi3::{Fmu3, Instance3};
use crate::Fmu;
use mobman_fmi3::sys::fmi3Status::{self, *};
use std::ptr::{null, null_mut};

/// The FMI 3.0 checks as `#[test]` functions: `conformance3_tests!(SPEC, mobman_plant::Plant);`
#[macro_export]
macro_rules! conformance3_tests {
    ($spec:expr, $model:ty) => {
        mod fmi3 {
            use super::*;

            #[test]
            fn model_description_is_generated_from_the_table() {
                $crate::conformance3::model_description_is_checked_in::<$model>();
            }

            $crate::spec_tests!(conformance3, $spec; state_machine, instantiation_and_bad_input,
                states_continue_bit_for_bit, interleaved_instances_equal_the_fmi2_edition,
                variable_dependencies_are_the_xml_ones, random_call_sequences_follow_the_standard);
        }
    };
}

const STEP: f64 = 1e-3;

/// The states a test can reach.
#[derive(Debug, Clone, Copy, PartialEq)]
enum S {
    Instantiated,
    Initialization,
    Step,
    Terminated,
    Error,
}

const STATES: [S; 5] = [
    S::Instantiated,
    S::Initialization,
    S::Step,
    S::Terminated,
    S::Error,
];

fn bring<'a>(fmu: &'a Fmu3, s: S, spec: &Spec) -> Instance3<'a> {
    let i = fmu.instantiate("conformance3");
    if s == S::Instantiated {
        return i;
    }
    assert_eq!(i.enter_init(None), fmi3OK, "{}", i.log_text());
    if s == S::Initialization {
        return i;
    }
    assert_eq!(i.exit_init(), fmi3OK, "{}", i.log_text());
    match s {
        S::Terminated => assert_eq!(i.terminate(), fmi3OK),
        // A failing step where the FMU can fail, else a refused call: both leave Error.
        S::Error if spec.failing_inputs.is_empty() => {
            let s =
                unsafe { (i.fmu.api.get_float64)(i.c, [9999].as_ptr(), 1, [0.0].as_mut_ptr(), 1) };
            assert_eq!(s, fmi3Error);
        }
        S::Error => {
            let (names, values): (Vec<&str>, Vec<f64>) =
                spec.failing_inputs.iter().copied().unzip();
            assert_eq!(i.set(&names, &values), fmi3OK);
            assert_eq!(i.do_step(0.0, STEP).0, fmi3Error, "{}", i.log_text());
        }
        _ => {}
    }
    i.take_messages();
    i
}

/// After a call answered fmi3Error (`why` in its message) "the simulation cannot be
/// continued" (FMI 3.0 section 2.2.3): the instance is in the Error state, where a further call
/// (an empty read) is refused with the earlier error named; `recover` (fmi3SetFMUState or
/// fmi3Reset) must bring it back.
pub fn in_error_until(i: &Instance3, why: &str, recover: impl FnOnce(&Instance3) -> fmi3Status) {
    let s = unsafe { (i.fmu.api.get_float64)(i.c, null(), 0, null_mut(), 0) };
    let log = i.log_text();
    assert_eq!(s, fmi3Error, "a read after an error ({why}): {log}");
    assert!(
        log.contains("in state Error")
            && log.contains("an earlier call failed")
            && log.contains(why),
        "not in the Error state after {why:?}, or the refusal does not name it: {log}"
    );
    assert_eq!(
        recover(i),
        fmi3OK,
        "recovering from {why:?}: {}",
        i.log_text()
    );
}

fn reset(i: &Instance3) -> fmi3Status {
    unsafe { (i.fmu.api.reset)(i.c) }
}

/// One call with valid arguments (empty lists where a list is asked for), so that only the
/// state decides.
type Probe = fn(&Instance3) -> fmi3Status;

/// The FMI 3.0 Co-Simulation table for an FMU without Event Mode, clocks, structural
/// parameters or intermediate updates (sections 4.2, 2.3): per call, the states where it is
/// allowed, written from the standard's state diagram (Instantiated, Initialization Mode,
/// Step Mode, Terminated, and the Error state any fmi3Error leaves, where only fmi3Reset,
/// fmi3SetFMUState, fmi3FreeFMUState and fmi3FreeInstance are allowed).
fn table(dd: bool) -> Vec<(&'static str, Probe, Vec<S>)> {
    use S::*;
    let all = vec![Instantiated, Initialization, Step, Terminated];
    let readable = vec![Initialization, Step, Terminated];
    let settable = vec![Instantiated, Initialization, Step];
    let partials = if dd {
        vec![Initialization, Step, Terminated]
    } else {
        vec![]
    };
    vec![
        (
            "fmi3SetDebugLogging",
            |i| unsafe { (i.fmu.api.set_debug_logging)(i.c, true, 0, null()) },
            all.clone(),
        ),
        (
            "fmi3EnterInitializationMode",
            |i| i.enter_init(None),
            vec![Instantiated],
        ),
        (
            "fmi3ExitInitializationMode",
            |i| i.exit_init(),
            vec![Initialization],
        ),
        // Co-Simulation without eventModeUsed never enters Event Mode.
        (
            "fmi3EnterEventMode",
            |i| unsafe { (i.fmu.api.enter_event_mode)(i.c) },
            vec![],
        ),
        ("fmi3Terminate", |i| i.terminate(), vec![Step]),
        (
            "fmi3Reset",
            |i| unsafe { (i.fmu.api.reset)(i.c) },
            vec![Instantiated, Initialization, Step, Terminated, Error],
        ),
        (
            "fmi3GetFloat64",
            |i| unsafe { (i.fmu.api.get_float64)(i.c, null(), 0, null_mut(), 0) },
            readable.clone(),
        ),
        (
            "fmi3GetInt32",
            |i| unsafe { (i.fmu.api.get_int32)(i.c, null(), 0, null_mut(), 0) },
            readable.clone(),
        ),
        (
            "fmi3GetBoolean",
            |i| unsafe { (i.fmu.api.get_boolean)(i.c, null(), 0, null_mut(), 0) },
            readable.clone(),
        ),
        (
            "fmi3SetFloat64",
            |i| unsafe { (i.fmu.api.set_float64)(i.c, null(), 0, null(), 0) },
            settable.clone(),
        ),
        (
            "fmi3SetInt32",
            |i| unsafe { (i.fmu.api.set_int32)(i.c, null(), 0, null(), 0) },
            settable.clone(),
        ),
        (
            "fmi3GetFMUState",
            |i| {
                let mut s = null_mut();
                let r = unsafe { (i.fmu.api.get_fmu_state)(i.c, &mut s) };
                if !s.is_null() {
                    unsafe { (i.fmu.api.free_fmu_state)(i.c, &mut s) };
                }
                r
            },
            all.clone(),
        ),
        (
            "fmi3GetDirectionalDerivative",
            |i| unsafe {
                (i.fmu.api.get_directional_derivative)(
                    i.c,
                    null(),
                    0,
                    null(),
                    0,
                    null(),
                    0,
                    null_mut(),
                    0,
                )
            },
            partials.clone(),
        ),
        (
            "fmi3GetAdjointDerivative",
            |i| unsafe {
                (i.fmu.api.get_adjoint_derivative)(
                    i.c,
                    null(),
                    0,
                    null(),
                    0,
                    null(),
                    0,
                    null_mut(),
                    0,
                )
            },
            partials,
        ),
        // No structural parameters: never.
        (
            "fmi3EnterConfigurationMode",
            |i| unsafe { (i.fmu.api.enter_configuration_mode)(i.c) },
            vec![],
        ),
        (
            "fmi3EvaluateDiscreteStates",
            |i| unsafe { (i.fmu.api.evaluate_discrete_states)(i.c) },
            vec![Step],
        ),
        (
            "fmi3UpdateDiscreteStates",
            |i| {
                let mut b = [false; 5];
                let mut t = 0.0;
                let [a, c, d, e, f] = &mut b;
                unsafe { (i.fmu.api.update_discrete_states)(i.c, a, c, d, e, f, &mut t) }
            },
            vec![],
        ),
        (
            "fmi3EnterStepMode",
            |i| unsafe { (i.fmu.api.enter_step_mode)(i.c) },
            vec![],
        ),
        (
            "fmi3GetOutputDerivatives",
            |i| unsafe {
                (i.fmu.api.get_output_derivatives)(i.c, null(), 0, null(), null_mut(), 0)
            },
            vec![Step, Terminated],
        ),
        ("fmi3DoStep", |i| i.do_step(0.0, STEP).0, vec![Step]),
        // Model Exchange only: never in a Co-Simulation instance.
        (
            "fmi3EnterContinuousTimeMode",
            |i| unsafe { (i.fmu.api.enter_continuous_time_mode)(i.c) },
            vec![],
        ),
        (
            "fmi3GetNumberOfContinuousStates",
            |i| {
                let mut n = 0;
                unsafe { (i.fmu.api.get_number_of_continuous_states)(i.c, &mut n) }
            },
            vec![],
        ),
    ]
}

/// Every call of the table in every reachable state: OK where allowed; elsewhere fmi3Error
/// with a message naming the call, and the instance in the Error state until reset.
pub fn state_machine(spec: &Spec) {
    let fmu = Fmu3::load(spec.id);
    // As the model description declares it (the importer decides by it too).
    let dd = fmu.xml.contains("providesDirectionalDerivatives=\"true\"");
    let mut cells = 0;
    for (name, probe, allowed) in table(dd) {
        for s in STATES {
            let i = bring(&fmu, s, spec);
            let got = probe(&i);
            let want = if allowed.contains(&s) {
                fmi3OK
            } else {
                fmi3Error
            };
            let log = i.log_text();
            assert_eq!(got, want, "{}: {name} in {s:?}: {log}", spec.id);
            if want == fmi3Error {
                assert!(
                    log.contains(name),
                    "{name} in {s:?}: the message {log:?} names the call"
                );
                // In Error, the earlier error is the one named.
                let why = if s == S::Error { "failed" } else { name };
                in_error_until(&i, why, reset);
            }
            cells += 1;
        }
    }
    assert!(cells >= 80, "{cells} cells checked");
}

/// Issue 24: `MOBMAN_FUZZ_CASES` random FMI 3.0 call sequences (default 1000) in
/// Co-Simulation and, where the FMU offers it, Model Exchange ([`crate::fuzz3`]).
pub fn random_call_sequences_follow_the_standard(spec: &Spec) {
    let cases = crate::fuzz::cases(1000);
    let has_me = Fmu3::load(spec.id).xml.contains("<ModelExchange");
    for me in [false, true].into_iter().filter(|me| !me || has_me) {
        match crate::fuzz3::fuzz3(spec.id, me, cases, spec.id.len() as u64) {
            Ok(c) => println!("{} (FMI 3.0, me = {me}): no violation in {c:?}", spec.id),
            Err(e) => panic!("{e}"),
        }
    }
}

/// Instantiation's arguments and the bad inputs of spec §4 in their FMI 3.0 form.
pub fn instantiation_and_bad_input(spec: &Spec) {
    let fmu = Fmu3::load(spec.id);
    let version = unsafe { std::ffi::CStr::from_ptr((fmu.api.get_version)()) };
    assert_eq!(version.to_str().unwrap(), "3.0");

    let refused = |inst: Option<Instance3>, msgs: Vec<crate::Message3>, why: &str| {
        assert!(inst.is_none(), "{why}: instantiated");
        assert!(
            msgs.iter()
                .any(|m| m.status == fmi3Error && m.text.contains(why)),
            "{why}: {msgs:?}"
        );
    };
    let (i, m) = fmu.try_instantiate("x", "{not-the-token}", false, &[]);
    refused(i, m, "instantiationToken");
    let guid2 = crate::Fmu::load(spec.id).guid;
    let (i, m) = fmu.try_instantiate("x", &guid2, false, &[]);
    refused(i, m, "does not match");
    let (i, m) = fmu.try_instantiate(" ", &fmu.token, false, &[]);
    refused(i, m, "instanceName");
    let (i, m) = fmu.try_instantiate("x", &fmu.token, true, &[]);
    refused(i, m, "eventModeUsed");
    let (i, m) = fmu.try_instantiate("x", &fmu.token, false, &[0]);
    refused(i, m, "requiredIntermediateVariables");
    let has_me = !fmu.names("local").is_empty();
    let (i, m) = fmu.try_instantiate_me("x");
    if has_me {
        assert!(i.is_some(), "Model Exchange instance: {m:?}");
    } else {
        refused(i, m, "Co-Simulation only");
    }

    let i = fmu.instantiate("bad");
    let time = fmu.vr("time");
    assert_eq!(i.enter_init(Some(0.01)), fmi3OK);
    assert_eq!(i.exit_init(), fmi3OK, "{}", i.log_text());
    let saved = i.get_state();
    let restore = |i: &Instance3| unsafe { (fmu.api.set_fmu_state)(i.c, saved) };
    // Each bad call: fmi3Error with a message saying why, then the Error state until the FMU
    // state taken before is restored.
    let refused = |s: fmi3Status, why: &str| {
        assert_eq!(s, fmi3Error, "{why}");
        let log = i.log_text();
        assert!(log.contains(why), "{why:?} not in {log}");
        in_error_until(&i, why, restore);
    };
    let mut t = [f64::NAN];
    let get_time =
        |t: &mut [f64; 1]| unsafe { (fmu.api.get_float64)(i.c, &time, 1, t.as_mut_ptr(), 1) };
    assert_eq!(get_time(&mut t), fmi3OK);
    assert_eq!(t[0], 0.0);
    // The independent variable cannot be set.
    refused(
        unsafe { (fmu.api.set_float64)(i.c, &time, 1, [1.0].as_ptr(), 1) },
        "independent",
    );
    // nValues must match, value references must exist, pointers must be there.
    let out = fmu.names("output");
    let o = fmu.vr(&out[0]);
    let mut v = [0.0; 2];
    refused(
        unsafe { (fmu.api.get_float64)(i.c, &o, 1, v.as_mut_ptr(), 2) },
        "nValues = 2",
    );
    refused(
        unsafe { (fmu.api.get_float64)(i.c, [100_000].as_ptr(), 1, v.as_mut_ptr(), 1) },
        "unknown value reference 100000",
    );
    refused(
        unsafe { (fmu.api.get_float64)(i.c, null(), 1, v.as_mut_ptr(), 1) },
        "NULL",
    );
    refused(
        unsafe { (fmu.api.get_boolean)(i.c, [0].as_ptr(), 1, [false].as_mut_ptr(), 1) },
        "no Boolean variables",
    );
    // A NaN input, then an output (not settable).
    if let Some((name, _)) = (spec.inputs)(0, 0).first() {
        assert_eq!(i.set(&[name], &[f64::NAN]), fmi3Error);
        let log = i.log_text();
        assert!(log.contains(name) && log.contains("NaN"), "{log}");
        in_error_until(&i, "NaN", restore);
    }
    refused(i.set(&[&out[0]], &[1.0]), "cannot be set");
    // Steps: non-positive, from the wrong time, past the stop time, NULL out-arguments.
    for (t0, h, why) in [
        (0.0, 0.0, "step > 0"),
        (0.0, -1e-3, "step > 0"),
        (0.5, 1e-3, "differs"),
        (0.0, 0.02, "stopTime"),
    ] {
        refused(i.do_step(t0, h).0, why);
    }
    let (mut b, mut c, mut last) = (false, false, 0.0);
    refused(
        unsafe { (fmu.api.do_step)(i.c, 0.0, STEP, true, null_mut(), &mut b, &mut c, &mut last) },
        "eventHandlingNeeded",
    );
    // Restored each time: a step from 0 works, and reports its end.
    let (s, r) = i.do_step(0.0, STEP);
    assert_eq!(s, fmi3OK, "{}", i.log_text());
    assert_eq!(
        (
            r.event_handling_needed,
            r.terminate_simulation,
            r.early_return
        ),
        (false, false, false)
    );
    assert_eq!(r.last_successful_time, STEP);
    assert_eq!(get_time(&mut t), fmi3OK);
    assert_eq!(t[0], STEP);
    i.free_state(saved);
    // A parameter out of range is refused when initialization ends, in Initialization Mode.
    let j = fmu.instantiate("bad parameter");
    let (p, x, why) = spec.bad_parameter;
    assert_eq!(j.enter_init(None), fmi3OK);
    let s = j.set(&[p], &[x]);
    if s == fmi3OK {
        assert_eq!(j.exit_init(), fmi3Error);
    }
    let log = j.log_text();
    assert!(log.contains(why), "{p} = {x}: {log}");
}

/// Step `n` times from `t0`, setting the spec's inputs; the outputs after each step.
fn run(i: &Instance3, spec: &Spec, which: usize, k0: usize, n: usize) -> Vec<Vec<f64>> {
    let outs = i.fmu.names("output");
    let outs: Vec<&str> = outs.iter().map(String::as_str).collect();
    (k0..k0 + n)
        .map(|k| {
            let u = (spec.inputs)(k, which);
            let (names, values): (Vec<&str>, Vec<f64>) = u.into_iter().unzip();
            assert_eq!(i.set(&names, &values), fmi3OK);
            i.step(k as f64 * STEP, STEP);
            i.get(&outs)
        })
        .collect()
}

fn bits(rows: &[Vec<f64>]) -> Vec<Vec<u64>> {
    rows.iter()
        .map(|r| r.iter().map(|x| x.to_bits()).collect())
        .collect()
}

/// `fmi3GetFMUState` / `fmi3SetFMUState` and serialization round trips continue bit for bit;
/// a state of the FMI 2.0 edition (another token) and altered bytes are refused.
pub fn states_continue_bit_for_bit(spec: &Spec) {
    let fmu = Fmu3::load(spec.id);
    let i = fmu.initialized("state");
    run(&i, spec, 0, 0, 50);
    let saved = i.get_state();
    let bytes = i.serialize(saved);
    let first = run(&i, spec, 0, 50, 50);
    assert_eq!(unsafe { (fmu.api.set_fmu_state)(i.c, saved) }, fmi3OK);
    assert_eq!(
        bits(&run(&i, spec, 0, 50, 50)),
        bits(&first),
        "after fmi3SetFMUState"
    );
    let restored = i.deserialize(&bytes).expect("its own bytes");
    let j = fmu.instantiate("other");
    assert_eq!(unsafe { (fmu.api.set_fmu_state)(j.c, restored) }, fmi3OK);
    assert_eq!(
        bits(&run(&j, spec, 0, 50, 50)),
        bits(&first),
        "in another instance"
    );
    i.free_state(saved);
    i.free_state(restored);

    let mut altered = bytes.clone();
    let mid = altered.len() / 2;
    altered[mid] ^= 1;
    let (s, log) = i.deserialize(&altered).expect_err("an altered state");
    assert_eq!(s, fmi3Error);
    assert!(log.contains("checksum"), "{log}");
    in_error_until(&i, "checksum", reset);

    let fmu2 = Fmu::load(spec.id);
    let k = fmu2.instantiate("fmi2");
    k.initialize(&[]);
    let other = k.serialized();
    let (s, log) = i
        .deserialize(&other)
        .expect_err("a state of the FMI 2.0 edition");
    assert_eq!(s, fmi3Error);
    assert!(log.contains("edition"), "{log}");
}

/// Two instances with different inputs, stepped in turn, give the numbers each gives alone,
/// and those are the FMI 2.0 edition's bit for bit.
pub fn interleaved_instances_equal_the_fmi2_edition(spec: &Spec) {
    let fmu = Fmu3::load(spec.id);
    let n = 200;
    let alone: Vec<_> = (0..2)
        .map(|w| {
            let i = fmu.initialized("alone");
            bits(&run(&i, spec, w, 0, n))
        })
        .collect();
    let (a, b) = (fmu.instantiate("a"), fmu.instantiate("b"));
    a.initialize(&[]);
    b.initialize(&[]);
    let (mut ra, mut rb) = (Vec::new(), Vec::new());
    for k in 0..n {
        ra.extend(run(&a, spec, 0, k, 1));
        rb.extend(run(&b, spec, 1, k, 1));
    }
    assert_eq!(bits(&ra), alone[0]);
    assert_eq!(bits(&rb), alone[1]);

    let fmu2 = Fmu::load(spec.id);
    let i2 = fmu2.instantiate("fmi2");
    i2.initialize(&[]);
    let outs = fmu.names("output");
    let outs: Vec<&str> = outs.iter().map(String::as_str).collect();
    let mut r2 = Vec::new();
    for k in 0..n {
        let (names, values): (Vec<&str>, Vec<f64>) = (spec.inputs)(k, 0).into_iter().unzip();
        assert_eq!(
            i2.set_reals(&names, &values),
            mobman_fmi2::sys::fmi2Status::fmi2OK
        );
        assert_eq!(
            i2.do_step(k as f64 * STEP, STEP),
            mobman_fmi2::sys::fmi2Status::fmi2OK
        );
        r2.push(i2.reals(&outs));
    }
    assert_eq!(
        bits(&r2),
        alone[0],
        "the FMI 2.0 edition gives the same bits"
    );
}

/// `fmi3GetVariableDependencies` answers what `<ModelStructure>` declares (outputs).
pub fn variable_dependencies_are_the_xml_ones(spec: &Spec) {
    let fmu = Fmu3::load(spec.id);
    let declared = declared_output_dependencies(&fmu.xml);
    assert!(!declared.is_empty());
    let i = fmu.initialized("deps");
    for (vr, deps) in declared {
        let mut n = usize::MAX;
        let s = unsafe { (fmu.api.get_number_of_variable_dependencies)(i.c, vr, &mut n) };
        assert_eq!(s, fmi3OK, "{}", i.log_text());
        let Some(deps) = deps else {
            continue; // "all": spelled out by the FMU, not by the XML.
        };
        assert_eq!(n, deps.len(), "vr {vr}");
        let (mut e1, mut ind, mut e2, mut kinds) =
            (vec![9; n], vec![0u32; n], vec![9; n], vec![0; n]);
        let s = unsafe {
            (fmu.api.get_variable_dependencies)(
                i.c,
                vr,
                e1.as_mut_ptr(),
                ind.as_mut_ptr(),
                e2.as_mut_ptr(),
                kinds.as_mut_ptr(),
                n,
            )
        };
        assert_eq!(s, fmi3OK, "{}", i.log_text());
        assert_eq!(ind, deps, "vr {vr}");
        assert!(e1.iter().chain(&e2).all(|&e| e == 0));
        assert!(kinds.iter().all(|&k| k == mobman_fmi3::sys::fmi3Dependent));
    }
}

/// `Output` elements of the XML: value reference and declared dependencies (`None`: all).
fn declared_output_dependencies(xml: &str) -> Vec<(u32, Option<Vec<u32>>)> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut out = Vec::new();
    loop {
        match reader.read_event().expect("well-formed XML") {
            Event::Empty(e) if e.name().as_ref() == b"Output" => {
                let vr = crate::attr(&e, "valueReference").unwrap().parse().unwrap();
                let deps = crate::attr(&e, "dependencies")
                    .map(|d| d.split_whitespace().map(|x| x.parse().unwrap()).collect());
                out.push((vr, deps));
            }
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

/// The checked-in `modelDescription/fmi3/<id>.xml` is what the table generates.
pub fn model_description_is_checked_in<M: mobman_fmi::Model>() {
    let id = M::INFO.model_identifier;
    let path = crate::repo_root()
        .join("modelDescription/fmi3")
        .join(format!("{id}.xml"));
    let checked_in =
        std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        checked_in == mobman_fmi3::model_description::<M>(),
        "{} differs from the variable table; regenerate it with `make model-descriptions` and commit it",
        path.display()
    );
}

/// The FMI 3.0 Model Exchange door of an FMU with continuous states: Instantiated ->
/// Initialization -> Event Mode -> Continuous-Time Mode, the states and their derivatives the
/// FMI 2.0 edition gives at the same states and inputs (bit for bit), and Co-Simulation's calls
/// refused in a Model Exchange instance.
pub fn model_exchange_equals_the_fmi2_edition(spec: &Spec, n_states: usize) {
    use mobman_fmi2::sys::fmi2Status::fmi2OK;
    let fmu = Fmu3::load(spec.id);
    let (i, msgs) = fmu.try_instantiate_me("me3");
    let i = i.unwrap_or_else(|| panic!("fmi3InstantiateModelExchange: {msgs:?}"));
    let mut n = 0;
    let count = unsafe { (fmu.api.get_number_of_continuous_states)(i.c, &mut n) };
    assert_eq!((count, n), (fmi3OK, n_states));
    // Issue 24: FMI 3.0 allows the nominals from Initialization Mode on, not in Instantiated.
    let mut nominals = vec![f64::NAN; n];
    let nominals_now = |nominals: &mut Vec<f64>| unsafe {
        (fmu.api.get_nominals_of_continuous_states)(i.c, nominals.as_mut_ptr(), n)
    };
    assert_eq!(nominals_now(&mut nominals), fmi3Error);
    assert!(
        i.log_text().contains("is not allowed in state"),
        "{}",
        i.log_text()
    );
    in_error_until(&i, "fmi3GetNominalsOfContinuousStates", reset);
    const STOP: f64 = 1.0;
    assert_eq!(i.enter_init(Some(STOP)), fmi3OK);
    assert_eq!(nominals_now(&mut nominals), fmi3OK);
    assert!(nominals.iter().all(|&x| x > 0.0), "{nominals:?}");
    assert_eq!(i.exit_init(), fmi3OK, "{}", i.log_text());
    // Event Mode: the event iteration ends at once (no discrete states, no time events).
    let (mut b, mut t) = ([true; 5], 1.0);
    let [a, c, d, e, f] = &mut b;
    let s = unsafe { (fmu.api.update_discrete_states)(i.c, a, c, d, e, f, &mut t) };
    assert_eq!(s, fmi3OK);
    assert_eq!(b, [false; 5]);
    let event_mode = i.get_state();
    assert_eq!(
        i.do_step(0.0, STEP).0,
        fmi3Error,
        "fmi3DoStep in a Model Exchange instance"
    );
    assert!(i.log_text().contains("fmi3DoStep"));
    in_error_until(&i, "fmi3DoStep", |i| unsafe {
        (i.fmu.api.set_fmu_state)(i.c, event_mode)
    });
    i.free_state(event_mode);
    assert_eq!(unsafe { (fmu.api.enter_continuous_time_mode)(i.c) }, fmi3OK);
    // With a stop time, time may pass it: integrators evaluate past the end (see ops::set_time).
    assert_eq!(unsafe { (fmu.api.set_time)(i.c, STOP + 1e-3) }, fmi3OK);
    assert_eq!(unsafe { (fmu.api.set_time)(i.c, 0.0) }, fmi3OK);

    let mut x = vec![0.0; n];
    let s = unsafe { (fmu.api.get_continuous_states)(i.c, x.as_mut_ptr(), n) };
    assert_eq!(s, fmi3OK);
    x.iter_mut()
        .enumerate()
        .for_each(|(k, v)| *v += 0.01 * (k as f64 + 1.0));
    let (names, values): (Vec<&str>, Vec<f64>) = (spec.inputs)(3, 0).into_iter().unzip();
    assert_eq!(i.set(&names, &values), fmi3OK);
    let s = unsafe { (fmu.api.set_continuous_states)(i.c, x.as_ptr(), n) };
    assert_eq!(s, fmi3OK, "{}", i.log_text());
    let mut dx3 = vec![f64::NAN; n];
    let s = unsafe { (fmu.api.get_continuous_state_derivatives)(i.c, dx3.as_mut_ptr(), n) };
    assert_eq!(s, fmi3OK, "{}", i.log_text());
    let s = unsafe { (fmu.api.get_continuous_state_derivatives)(i.c, dx3.as_mut_ptr(), n + 1) };
    assert_eq!(s, fmi3Error, "nContinuousStates = n + 1");

    let fmu2 = Fmu::load(spec.id);
    let j = fmu2.instantiate_me("me2");
    assert_eq!(j.setup(0.0, None), fmi2OK);
    assert_eq!(j.enter_init(), fmi2OK);
    assert_eq!(j.exit_init(), fmi2OK);
    assert_eq!(
        unsafe { (fmu2.api.enter_continuous_time_mode)(j.c) },
        fmi2OK
    );
    assert_eq!(j.set_reals(&names, &values), fmi2OK);
    assert_eq!(
        unsafe { (fmu2.api.set_continuous_states)(j.c, x.as_ptr(), n) },
        fmi2OK
    );
    let mut dx2 = vec![f64::NAN; n];
    assert_eq!(
        unsafe { (fmu2.api.get_derivatives)(j.c, dx2.as_mut_ptr(), n) },
        fmi2OK
    );
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&dx3), bits(&dx2));
    assert!(dx3.iter().any(|&d| d != 0.0), "{dx3:?}");
}
