//! `mobman_controller` through the C ABI: FMI conformance (issue 3), direct feedthrough and
//! agreement with the model crate's control law.

use mobman_fmi2::sys::fmi2Status::{fmi2OK, fmi2Warning};
use mobman_model::{Controller, Measurement, Params, Reference, V4};
use mobman_testkit::Fmu;

use mobman_testkit::specs::{
    controller_input_names, controller_values as values, CONTROLLER as SPEC,
};

mobman_testkit::fmu_tests!(SPEC, mobman_controller::ControllerFmu);

fn law(c: &Controller, v: &[f64]) -> mobman_model::ControlOutput {
    let m = Measurement {
        x: V4::from_column_slice(&v[0..4]),
        x_dot: V4::from_column_slice(&v[4..8]),
        phi: v[8],
        theta_1: v[9],
        theta_2: v[10],
        v_dot: V4::from_column_slice(&v[11..15]),
    };
    let r = Reference {
        x: V4::from_column_slice(&v[15..19]),
        x_dot: V4::from_column_slice(&v[19..23]),
        x_ddot: V4::from_column_slice(&v[23..27]),
    };
    c.control(&m, &r)
}

#[test]
fn torques_answer_the_inputs_of_the_same_point_and_equal_the_control_law() {
    let fmu = Fmu::load("mobman_controller");
    let i = fmu.instantiate("controller");
    let est = Params::default().paper_estimate();
    let set: Vec<(&str, f64)> = Params::NAMES.iter().copied().zip(est.to_array()).collect();
    i.initialize(&set);
    let c = Controller::new(est);
    let names = controller_input_names();
    for k in 0..100 {
        let v = values(k, 0);
        // Inputs set at t_k, outputs read at t_k: no step in between (direct feedthrough).
        assert_eq!(i.set_reals(&names, &v), fmi2OK);
        let got = i.reals(&[
            "tau_l", "tau_r", "tau_1", "tau_2", "e_x_E", "e_y_E", "e_x_F", "e_y_F", "det_J_a",
        ]);
        let want = law(&c, &v);
        let want: Vec<f64> = want
            .tau
            .iter()
            .chain(want.e.iter())
            .copied()
            .chain([want.det_j_a])
            .collect();
        assert_eq!(got, want, "at step {k}");
        assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), fmi2OK);
    }
}

#[test]
fn near_the_singularity_the_torques_stay_finite_and_one_warning_is_logged() {
    let fmu = Fmu::load("mobman_controller");
    let i = fmu.initialized("singular");
    i.take_messages();
    let names = controller_input_names();
    for (k, th2) in [0.0, 1e-9, -1e-3].into_iter().enumerate() {
        let mut v = values(k, 0);
        v[10] = th2;
        assert_eq!(i.set_reals(&names, &v), fmi2OK);
        // Issue 14: the call that raises the warning returns fmi2Warning, later ones OK.
        let (status, tau) = i.try_reals(&["tau_l", "tau_r", "tau_1", "tau_2", "det_J_a"]);
        assert_eq!(status, if k == 0 { fmi2Warning } else { fmi2OK });
        assert!(tau.iter().all(|x| x.is_finite()), "{tau:?}");
        let det = 0.25 * 0.30 * 0.35 * 0.10 * 0.10 * th2.sin() / 0.30; // Eq. (12), spec §1 geometry
        assert!((tau[4] - det).abs() < 1e-18, "{} vs {det}", tau[4]);
        assert_eq!(i.do_step(k as f64 * 1e-3, 1e-3), fmi2OK);
    }
    let warnings: Vec<_> = i
        .take_messages()
        .into_iter()
        .filter(|m| m.status == fmi2Warning)
        .collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].text.contains("singularity") && warnings[0].text.contains("det_J_a"));
}

#[test]
fn refuses_model_exchange() {
    mobman_testkit::conformance::refuses_model_exchange(&Fmu::load("mobman_controller"));
}
