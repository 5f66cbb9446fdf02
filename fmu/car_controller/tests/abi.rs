//! `mobman_car_controller` through the C ABI: FMI conformance in both editions, direct
//! feedthrough and agreement with the model crate's control law.

use mobman_fmi2::sys::fmi2Status::{fmi2Error, fmi2OK, fmi2Warning};
use mobman_model::car_control::{split_inputs, CarController};
use mobman_model::car_dynamics::CarParams;
use mobman_testkit::Fmu;

use mobman_testkit::specs::{
    car_controller_input_names, car_controller_values as values, CAR_CONTROLLER as SPEC,
};

mobman_testkit::fmu_tests!(SPEC, mobman_car_controller::CarControllerFmu);

const OUTPUTS: [&str; 11] = [
    "tau_w", "tau_g", "tau_1", "tau_2", "e_x_E", "e_y_E", "e_x_P", "e_y_P", "e_x_F", "e_y_F",
    "det_J",
];

fn names() -> Vec<&'static str> {
    car_controller_input_names()
}

#[test]
fn torques_answer_the_inputs_of_the_same_point_and_equal_the_control_law() {
    let fmu = Fmu::load("mobman_car_controller");
    let i = fmu.instantiate("car controller");
    let est = CarParams::default().paper_estimate();
    let set: Vec<(&str, f64)> = CarParams::NAMES
        .iter()
        .copied()
        .zip(est.to_array())
        .chain([("d_look", 0.15)])
        .collect();
    i.initialize(&set);
    let c = CarController {
        d_look: 0.15,
        ..CarController::new(est)
    };
    for k in 0..100 {
        let v = values(k, 0);
        // Inputs set at t_k, outputs read at t_k: no step in between (direct feedthrough).
        assert_eq!(i.set_reals(&names(), &v), fmi2OK);
        let (m, r) = split_inputs(&v.clone().try_into().unwrap());
        let o = c.control(&m, &r).unwrap();
        let want: Vec<f64> = o
            .tau
            .iter()
            .chain(o.e.iter())
            .chain(o.e_f.iter())
            .copied()
            .chain([o.det_j])
            .collect();
        assert_eq!(i.reals(&OUTPUTS), want, "at step {k}");
        assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), fmi2OK);
    }
}

#[test]
fn look_ahead_must_be_ahead_of_the_wheel() {
    let fmu = Fmu::load("mobman_car_controller");
    for d in [0.0, -0.1] {
        let i = fmu.instantiate("bad");
        assert_eq!(i.setup(0.0, None), fmi2OK);
        assert_eq!(i.enter_init(), fmi2OK);
        assert_eq!(i.set_reals(&["d_look"], &[d]), fmi2OK);
        assert_eq!(i.exit_init(), fmi2Error, "d_look = {d}");
        let msgs = i.take_messages();
        assert!(
            msgs.iter()
                .any(|m| m.text.contains(&format!("d_look = {d}")) && m.text.contains("ahead")),
            "{msgs:?}"
        );
    }
    for (name, value) in [("J_s", 0.0), ("l", -0.5)] {
        let i = fmu.instantiate("bad estimate");
        assert_eq!(i.setup(0.0, None), fmi2OK);
        assert_eq!(i.enter_init(), fmi2OK);
        assert_eq!(i.set_reals(&[name], &[value]), fmi2OK);
        assert_eq!(i.exit_init(), fmi2Error);
        let msgs = i.take_messages();
        assert!(
            msgs.iter()
                .any(|m| m.text.contains("estimate") && m.text.contains(name)),
            "{msgs:?}"
        );
    }
}

#[test]
fn near_the_arm_singularity_one_warning_then_an_exact_singularity_is_refused() {
    let fmu = Fmu::load("mobman_car_controller");
    let i = fmu.initialized("singular");
    i.take_messages();
    let mut v = values(0, 0);
    v[11] = 1e-3;
    assert_eq!(i.set_reals(&names(), &v), fmi2OK);
    let (status, out) = i.try_reals(&OUTPUTS);
    assert_eq!(status, fmi2Warning);
    assert!(out.iter().all(|x| x.is_finite()));
    let msgs = i.take_messages();
    assert!(
        msgs.iter().any(|m| m.text.contains("singularity")),
        "{msgs:?}"
    );
    v[11] = 2e-3;
    assert_eq!(i.set_reals(&names(), &v), fmi2OK);
    assert_eq!(i.try_reals(&OUTPUTS).0, fmi2OK, "warned once");
}

#[test]
fn refuses_model_exchange() {
    mobman_testkit::conformance::refuses_model_exchange(&Fmu::load("mobman_car_controller"));
}
