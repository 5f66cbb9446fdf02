//! `mobman_plant` through the C ABI: FMI conformance (issue 3) and agreement with the model crate.

use mobman_fmi2::sys::fmi2Status::{fmi2Discard, fmi2Error, fmi2OK};
use mobman_model::integrator::{self, DEFAULT_MAX_STEP};
use mobman_model::{Params, PlantOutputs, PlantState, Q, V4};
use mobman_testkit::Fmu;

use mobman_testkit::specs::{plant_torques as torques, PLANT as SPEC, PLANT_START};

mobman_testkit::fmu_tests!(SPEC, mobman_plant::Plant, states 9);

#[test]
fn outputs_equal_the_model_crate() {
    let fmu = Fmu::load("mobman_plant");
    let i = fmu.initialized("plant");
    let start = i.reals(&PLANT_START);
    let mut x = PlantState::at_rest(Q::from_column_slice(&start));
    let p = Params::default();
    // Every output, in the model description's order (the table's): the order `want` is built in.
    let outputs = fmu.names("output");
    let names: Vec<&str> = outputs.iter().map(String::as_str).collect();
    let mut worst = 0.0f64;
    for k in 0..2000 {
        let u = torques(k, 0);
        assert_eq!(
            i.set_reals(&["tau_l", "tau_r", "tau_1", "tau_2"], &u),
            fmi2OK
        );
        assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), fmi2OK);
        x = integrator::advance_held(&x, 1e-3, DEFAULT_MAX_STEP, &V4::from(u), &p).unwrap();
        let o = PlantOutputs::new(&x, &p);
        let want: Vec<f64> =
            o.x.iter()
                .chain(o.x_dot.iter())
                .copied()
                .chain([o.phi, o.theta_1, o.theta_2, o.phi_dot])
                .chain(o.v_dot.iter().copied())
                .chain([o.kinetic_energy, o.constraint_residual])
                .collect();
        for (g, w) in i.reals(&names).iter().zip(&want) {
            worst = worst.max((g - w).abs());
        }
    }
    assert!(worst <= 1e-12, "largest difference {worst:e}");
}

/// Issue 14, found by the fuzzer: torques of 1e9 N m drive the rates beyond f64's range within
/// one 1 ms step, while the state itself stays finite; the kinetic energy then read NaN with
/// fmi2OK. Now the step fails (fmi2Error, the Error state, a message) and every value read
/// afterwards is the last finite one.
#[test]
fn issue_14_outputs_that_overflow_fail_the_step_instead_of_reading_nan() {
    let fmu = Fmu::load("mobman_plant");
    let i = fmu.initialized("overflow");
    let names = ["tau_l", "tau_r", "tau_1", "tau_2"];
    assert_eq!(i.set_reals(&names, &[1013582300.5938833; 4]), fmi2OK);
    assert_eq!(i.do_step(0.0, 1e-3), fmi2Error);
    let msgs = i.take_messages();
    assert!(msgs.iter().any(|m| m.text.contains("overflow")), "{msgs:?}");
    // Every value but the derivatives (which the torques make infinite) reads finite; those
    // are refused with Discard, never read as NaN.
    let (ders, rest): (Vec<&str>, Vec<&str>) = i
        .real_names()
        .into_iter()
        .partition(|n| n.starts_with("der("));
    assert!(i.reals(&rest).iter().all(|v| v.is_finite()));
    assert_eq!(i.try_reals(&ders).0, fmi2Discard);
    assert_eq!(
        i.do_step(1e-3, 1e-3),
        fmi2Error,
        "no step in the Error state"
    );
}
