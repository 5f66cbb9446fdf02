//! `mobman_trajectory` through the C ABI: FMI conformance (issue 3) and agreement with the
//! model crate's planner on both platforms.

use mobman_fmi2::sys::fmi2Status::fmi2OK;
use mobman_model::{Params, Plan, Platform, Scenario};
use mobman_testkit::Fmu;

use mobman_testkit::specs::TRAJECTORY as SPEC;

mobman_testkit::fmu_tests!(SPEC, mobman_trajectory::Trajectory);

#[test]
fn outputs_are_the_plan_at_t_plus_h_on_both_platforms() {
    let fmu = Fmu::load("mobman_trajectory");
    for platform in [Platform::DifferentialDrive, Platform::CarLike] {
        let i = fmu.instantiate("plan");
        assert_eq!(i.setup(0.0, None), fmi2OK);
        assert_eq!(i.enter_init(), fmi2OK);
        assert_eq!(i.set_integer("platform", platform.code()), fmi2OK);
        assert_eq!(i.exit_init(), fmi2OK, "{:?}", i.take_messages());
        let plan = Plan::new(&Scenario::paper(platform), &Params::default()).unwrap();
        let names = [
            "x_E_d",
            "y_E_d",
            "x_F_d",
            "y_F_d",
            "x_E_dot_d",
            "y_F_ddot_d",
            "phi_d",
            "theta_1_d",
            "theta_2_d",
            "theta_l_dot_d",
            "theta_r_dot_d",
            "omega_d",
            "gamma_d",
            "x_F_start",
            "y_F_start",
            "det_J_d",
            "beta_d",
            "beta_dot_d",
            "beta_ddot_d",
        ];
        let h = 0.01;
        for k in 0..700 {
            let s = plan.sample((k + 1) as f64 * h);
            // spec §8: the direction of travel on the car-like plan, 0 on the differential drive.
            let beta = match platform {
                Platform::CarLike => plan.beta((k + 1) as f64 * h),
                Platform::DifferentialDrive => (0.0, 0.0, 0.0),
            };
            assert_eq!(i.do_step(k as f64 * h, h), fmi2OK);
            let want = [
                s.x[0],
                s.x[1],
                s.x[2],
                s.x[3],
                s.x_dot[0],
                s.x_ddot[3],
                s.q[2],
                s.q[3],
                s.q[4],
                s.theta_l_dot,
                s.theta_r_dot,
                s.omega,
                s.gamma,
                plan.f_start().x,
                plan.f_start().y,
                s.det_j,
                beta.0,
                beta.1,
                beta.2,
            ];
            let got = i.reals(&names);
            for ((n, g), w) in names.iter().zip(&got).zip(want) {
                assert!(
                    (g - w).abs() <= 1e-12 * w.abs().max(1.0),
                    "{platform:?} {n} at {}: {g} vs {w}",
                    (k + 1) as f64 * h
                );
            }
        }
    }
}

#[test]
fn an_unknown_platform_code_is_refused() {
    let fmu = Fmu::load("mobman_trajectory");
    let i = fmu.instantiate("platform");
    assert_eq!(i.setup(0.0, None), fmi2OK);
    assert_eq!(i.enter_init(), fmi2OK);
    assert_eq!(
        i.set_integer("platform", 3),
        mobman_fmi2::sys::fmi2Status::fmi2Error
    );
    assert!(i
        .take_messages()
        .iter()
        .any(|m| m.text.contains("platform") && m.text.contains("[1, 2]")));
}

#[test]
fn refuses_model_exchange() {
    mobman_testkit::conformance::refuses_model_exchange(&Fmu::load("mobman_trajectory"));
}

/// Every real output over `steps` steps of 10 ms after initializing with `reals`.
fn outputs(i: &mobman_testkit::Instance<'_>, reals: &[(&str, f64)], steps: usize) -> Vec<f64> {
    i.initialize(reals);
    let mut all = i.all_reals();
    for k in 0..steps {
        assert_eq!(i.do_step(k as f64 * 0.01, 0.01), fmi2OK);
        all.extend(i.all_reals());
    }
    all
}

/// An instance keeps what it computed across resets (a study's runs sample the same plan again
/// and again): a run after a reset gives exactly what a fresh instance gives, with the same
/// parameters or with others, and the memo never answers for parameters it was not made for.
#[test]
fn a_reset_instance_answers_as_a_fresh_one_whatever_the_parameters() {
    let fmu = Fmu::load("mobman_trajectory");
    let reset = |i: &mobman_testkit::Instance<'_>| {
        assert_eq!(unsafe { (fmu.api.reset)(i.c) }, fmi2OK);
    };
    let moved = [("crack_amplitude", -0.03), ("motion_time", 5.0)];
    let fresh = |reals: &[(&str, f64)]| outputs(&fmu.instantiate("fresh"), reals, 300);
    let (paper, other) = (fresh(&[]), fresh(&moved));
    assert_ne!(paper, other);
    let i = fmu.instantiate("reused");
    assert_eq!(outputs(&i, &[], 300), paper);
    reset(&i);
    assert_eq!(outputs(&i, &[], 300), paper, "the same parameters again");
    reset(&i);
    assert_eq!(
        outputs(&i, &moved, 300),
        other,
        "other parameters after a reset"
    );
    reset(&i);
    assert_eq!(outputs(&i, &[], 300), paper, "and back");
}
