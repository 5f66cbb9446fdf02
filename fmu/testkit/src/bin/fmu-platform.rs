//! `fmu-platform <FMI 2.0 FMUs> <FMI 3.0 FMUs> <out dir>`: the checks of the FMUs' binaries in a
//! process of another platform: built for `x86_64-pc-windows-gnu` and run under Wine by
//! `tests/test_windows.py` (issue 10), built for `aarch64-unknown-linux-gnu` and run under
//! qemu by `tests/test_arm.py` (issue 24). Each directory holds every `.fmu` unpacked as
//! `<dir>/<id>/`, as an importer finds it (on ARM the 2.0 directory is the 3.0 edition's
//! library under the 2.0 model description: FMI 2.0 names no ARM platform); the 2.0 one also
//! holds the guard probe's library (`mobman_guard_probe.dll` or `.so`).
//!
//! For each FMU: the conformance checks of the Linux tests in both editions (the
//! state-machine tables, every bad input, interleaved and threaded instances, FMU state and
//! serialization continuing bit for bit, the checked state format, bounded calls, declared
//! ranges, variable dependencies; Model Exchange for the plants) and a few hundred fuzzed call
//! sequences; the smoke test each `.fmu` carries (FMI-LS-REF, both editions, issue 36); then a panic in a model becoming `fmi2Fatal`; then the paper's closed loop, 8 s at
//! 1 ms, through each edition, with e(t) and tau(t) written (full precision) to
//! `<out dir>/closed_loop_fmi2.csv` and `closed_loop_fmi3.csv` for comparison with the x86-64
//! Linux run. Any failure panics: a non-zero exit code.

use mobman_testkit::conformance::Flips;
use mobman_testkit::fmi3::Fmu3;
use mobman_testkit::master::{Importer, Loop};
use mobman_testkit::{conformance, conformance3, experiment, fuzz, specs, Fmu, PLATFORM};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    assert!(
        args.len() == 4,
        "usage: fmu-platform <unpacked FMI 2.0 FMUs> <unpacked FMI 3.0 FMUs> <out dir>"
    );
    let (dir, out) = (PathBuf::from(&args[1]), PathBuf::from(&args[3]));
    // Every `Fmu::load` and `Fmu3::load` below reads the unpacked FMUs, as an importer would.
    std::env::set_var("MOBMAN_FMU_DIR", &dir);
    std::env::set_var("MOBMAN_FMU3_DIR", &args[2]);
    for spec in specs::ALL {
        let start = Instant::now();
        // Each check's seconds, so that the line says where an emulator's time goes.
        let mut times: Vec<(&str, f64)> = Vec::new();
        macro_rules! timed {
            ($check:expr) => {{
                let t = Instant::now();
                let out = $check;
                times.push((stringify!($check), t.elapsed().as_secs_f64()));
                out
            }};
        }
        timed!(conformance::state_machine(&spec));
        timed!(conformance::bad_input(&spec));
        timed!(conformance::independent_instances(&spec));
        timed!(conformance::instances_on_threads_and_a_thousand_at_once(
            &spec
        ));
        timed!(conformance::state_and_reset(&spec));
        timed!(conformance::serialized_states_checked(
            &spec,
            Flips::OnePerByte
        ));
        timed!(conformance::every_call_returns_in_bounded_time(&spec));
        timed!(conformance::declared_ranges_are_enforced(&spec));
        let c = timed!(fuzz::fuzz(spec.id, 300, 10).unwrap_or_else(|e| panic!("{e}")));
        timed!(conformance3::state_machine(&spec));
        timed!(conformance3::instantiation_and_bad_input(&spec));
        timed!(conformance3::states_continue_bit_for_bit(&spec));
        timed!(conformance3::interleaved_instances_equal_the_fmi2_edition(
            &spec
        ));
        timed!(conformance3::variable_dependencies_are_the_xml_ones(&spec));
        let fmu = Fmu::load(spec.id);
        let states = fmu
            .variables
            .iter()
            .filter(|v| v.name.starts_with("der("))
            .count();
        let me = if states > 0 {
            timed!(conformance::model_exchange_state_machine(&fmu, states));
            timed!(conformance3::model_exchange_equals_the_fmi2_edition(
                &spec, states
            ));
            format!(", Model Exchange ({states} states)")
        } else {
            timed!(conformance::refuses_model_exchange(&fmu));
            String::new()
        };
        let smoke = [
            experiment::smoke_test(&fmu, &dir.join(spec.id)),
            experiment::smoke_test(&Fmu3::load(spec.id), &Path::new(&args[2]).join(spec.id)),
        ];
        for (edition, verdict) in ["2.0", "3.0"].iter().zip(smoke) {
            let v =
                verdict.unwrap_or_else(|e| panic!("{}: smoke test (FMI {edition}): {e}", spec.id));
            assert!(
                v.ratio <= 1.0,
                "{}: smoke test (FMI {edition}) failed: {v:?}",
                spec.id
            );
            println!(
                "{}: smoke test passed (FMI {edition}): largest deviation {:.3} of the tolerance at {} at t = {} s",
                spec.id, v.ratio, v.signal, v.time
            );
        }
        times.sort_by(|a, b| b.1.total_cmp(&a.1));
        let slowest: Vec<String> = times
            .iter()
            .take(3)
            .map(|(check, secs)| {
                format!("{} {secs:.1} s", check.split('(').next().unwrap_or(check))
            })
            .collect();
        println!(
            "{}: conformance ok (FMI 2.0 and 3.0{me}), {} fuzzed calls ok ({:.1} s; slowest: {})",
            spec.id,
            c.calls,
            start.elapsed().as_secs_f64(),
            slowest.join(", ")
        );
    }
    let probe = Fmu::from_files(
        "mobman_guard_probe",
        &dir.join(format!("mobman_guard_probe.{}", PLATFORM.1)),
        include_str!("../../../guard_probe/modelDescription.xml"),
        &dir,
    );
    conformance::panics_become_fatal(&probe);
    println!("mobman_guard_probe: a panic in the model became fmi2Fatal with a message: ok");
    closed_loop(&Loop::<Fmu>::default(), &out.join("closed_loop_fmi2.csv"));
    closed_loop(&Loop::<Fmu3>::default(), &out.join("closed_loop_fmi3.csv"));
}

/// The paper's run through `fmus`, its points written to `csv`.
fn closed_loop<F: Importer>(fmus: &Loop<F>, csv: &Path) {
    let mut out = std::io::BufWriter::new(std::fs::File::create(csv).expect("the CSV"));
    writeln!(out, "k,e_x_E,e_y_E,e_x_F,e_y_F,tau_l,tau_r,tau_1,tau_2").expect("write");
    let mut k = 0;
    let start = Instant::now();
    fmus.run(1e-3, 8000, |p| {
        let row: Vec<String> = p.e.iter().chain(&p.tau).map(|x| format!("{x:?}")).collect();
        writeln!(out, "{k},{}", row.join(",")).expect("write");
        k += 1;
    });
    out.flush().expect("write");
    println!(
        "closed loop: {k} points in {:.1} ms, written to {}",
        start.elapsed().as_secs_f64() * 1e3,
        csv.display()
    );
}
