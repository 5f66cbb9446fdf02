//! `mobman_car_plant` through the C ABI: FMI conformance in both editions and agreement with the
//! model crate.

use mobman_fmi2::sys::fmi2Status::{fmi2Error, fmi2OK};
use mobman_model::car_dynamics::{CarParams, Q6};
use mobman_model::car_plant::{self, CarOutputs, CarState};
use mobman_model::integrator::DEFAULT_MAX_STEP;
use mobman_model::{Params, Plan, Platform, Scenario, V4};
use mobman_testkit::Fmu;

use mobman_testkit::specs::{car_plant_inputs, CAR_PLANT as SPEC, CAR_PLANT_START};

mobman_testkit::fmu_tests!(SPEC, mobman_car_plant::CarPlant, states 10);

#[test]
fn outputs_equal_the_model_crate_bit_for_bit() {
    let fmu = Fmu::load("mobman_car_plant");
    let i = fmu.initialized("car");
    let p = CarParams::default();
    let mut x = CarState::at_rest(Q6::from_column_slice(&i.reals(&CAR_PLANT_START)));
    // Every output, in the model description's order (the table's): `CarOutputs::to_array`'s.
    let outputs = fmu.names("output");
    let outputs: Vec<&str> = outputs.iter().map(String::as_str).collect();
    for k in 0..1500 {
        let u = car_plant_inputs(k, 0);
        let names: Vec<&str> = u.iter().map(|(n, _)| *n).collect();
        let vals: Vec<f64> = u.iter().map(|(_, v)| *v).collect();
        assert_eq!(i.set_reals(&names, &vals), fmi2OK);
        assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), fmi2OK);
        let tau = V4::from_column_slice(&vals);
        x = car_plant::advance_held(&x, 1e-3, DEFAULT_MAX_STEP, &tau, &p).unwrap();
        let want = CarOutputs::new(&x, &p).to_array();
        assert_eq!(i.reals(&outputs), want.to_vec(), "at step {k}");
    }
    // The motion is real: the platform moved and the fork turned.
    let o = CarOutputs::new(&x, &p);
    let moved = (o.v[0].abs(), (o.angles[1] + std::f64::consts::PI).abs());
    assert!(
        moved.0 > 1e-2 && moved.1 > 0.1,
        "omega, gamma change: {moved:?}"
    );
    assert!(o.constraint_residual <= 1e-12);
}

#[test]
fn the_start_is_the_car_plan_plus_the_offset_with_the_fork_along_the_first_motion() {
    let fmu = Fmu::load("mobman_car_plant");
    let i = fmu.initialized("start");
    let plan = Plan::new(&Scenario::paper(Platform::CarLike), &Params::default()).unwrap();
    let s = plan.sample(0.0);
    let (beta_0, _, _) = plan.beta(0.0);
    // spec §2's offset on (x_F, y_F, phi, theta_1, theta_2); spec §8's gamma = beta_d - phi_d.
    let deg = std::f64::consts::PI / 180.0;
    let want = [
        s.x[2] + 0.02,
        s.x[3] - 0.02,
        s.q[2],
        beta_0 - s.q[2],
        s.q[3] + 2.0 * deg,
        s.q[4] - 2.0 * deg,
    ];
    let got = i.reals(&CAR_PLANT_START);
    for ((n, g), w) in CAR_PLANT_START.iter().zip(&got).zip(want) {
        assert!((g - w).abs() <= 1e-12, "{n}: {g} vs {w}");
    }
    assert_eq!(
        got[3],
        -std::f64::consts::PI,
        "gamma_start = -180 deg (spec §8)"
    );
}

#[test]
fn fork_inertia_and_wheelbase_must_be_positive() {
    let fmu = Fmu::load("mobman_car_plant");
    for (name, value, needle) in [
        ("J_s", 0.0, "J_s = 0"),
        ("J_s", -0.1, "J_s = -0.1"),
        ("l", 0.0, "l = 0"),
        ("l", -0.5, "l = -0.5"),
    ] {
        let i = fmu.instantiate("bad");
        assert_eq!(i.setup(0.0, None), fmi2OK);
        assert_eq!(i.enter_init(), fmi2OK);
        assert_eq!(i.set_reals(&[name], &[value]), fmi2OK);
        assert_eq!(i.exit_init(), fmi2Error, "{name} = {value}");
        let msgs = i.take_messages();
        assert!(
            msgs.iter().any(|m| m.text.contains(needle)),
            "{name} = {value}: {msgs:?}"
        );
    }
}
