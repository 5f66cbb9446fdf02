//! Issue 10: the FMI layer's unwind guard, through the guard probe's cdylib (Linux here; the
//! same check runs on the win64 DLL under Wine, `fmu-wine`).

use mobman_testkit::Fmu;

#[test]
fn a_panic_in_a_model_becomes_fmi2_fatal_with_a_message() {
    let dir = std::env::current_exe().unwrap();
    let profile = dir.parent().unwrap().parent().unwrap();
    let probe = Fmu::from_files(
        "mobman_guard_probe",
        &profile.join("libmobman_guard_probe.so"),
        include_str!("../../guard_probe/modelDescription.xml"),
        &std::env::temp_dir(),
    );
    mobman_testkit::conformance::panics_become_fatal(&probe);
}
