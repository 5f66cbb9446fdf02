//! The planner of section 3 on both platforms, against spec §2's numbers and the kinematics.

use crate::common;

use common::params;
use mobman_model::car_like;
use mobman_model::integrator::rk6_step;
use mobman_model::planner::{Side, SINGULARITY_MARGIN};
use mobman_model::{diff_drive, dynamics, Plan, PlanError, Platform, Scenario, Q};
use std::convert::Infallible;

fn paper(platform: Platform) -> Plan {
    Plan::new(&Scenario::paper(platform), &params()).expect("the spec plan is feasible")
}

#[test]
fn start_of_f_and_path_coefficients_are_spec_s() {
    let plan = paper(Platform::DifferentialDrive);
    let f0 = plan.f_start();
    assert!(
        (f0.x - 0.380292949836).abs() < 1e-12 && (f0.y + 0.128892417275).abs() < 1e-12,
        "{f0}"
    );
    let c = plan.f_path_coefficients();
    for (got, want) in c
        .iter()
        .zip([0.583716978872, -2.01563579274, 0.372850700094])
    {
        assert!((got - want).abs() < 1e-11, "{c:?}");
    }
    let q0 = plan.configuration(0.0);
    let deg = std::f64::consts::PI / 180.0;
    assert!((q0[2] - 120.0 * deg).abs() < 1e-15);
    assert!(
        (q0[3] + 30.0 * deg).abs() < 1e-12 && (q0[4] + 20.0 * deg).abs() < 1e-12,
        "{q0}"
    );
}

/// Integrates the configuration open loop from the plan's start with the planned rates and
/// `q_dot(t, q)`, and returns the largest `|x(q(t)) - x_d(t)|` over 0..7 s (RK6, 1 ms).
fn replay(plan: &Plan, q_dot: impl Fn(f64, &Q) -> Q) -> f64 {
    let p = params();
    let h = 1e-3;
    let mut q = plan.configuration(0.0);
    let mut worst = 0.0f64;
    for k in 0..7000 {
        let t = k as f64 * h;
        let r: Result<Q, Infallible> = rk6_step(&q, t, h, &mut |ti, qi: &Q| Ok(q_dot(ti, qi)));
        q = r.unwrap();
        let x = diff_drive::forward_kinematics(&q, &p);
        worst = worst.max((x - plan.sample(t + h).x).amax());
    }
    worst
}

#[test]
fn differential_drive_rates_reproduce_the_reference() {
    let plan = paper(Platform::DifferentialDrive);
    let p = params();
    let worst = replay(&plan, |t, q| {
        dynamics::s_matrix(q, &p) * plan.sample_side(t, Side::Left).rates
    });
    println!("differential drive: max |x(q) - x_d| = {worst:.3e} m");
    assert!(worst < 1e-9, "{worst:e}");
}

#[test]
fn car_like_rates_reproduce_the_reference() {
    let plan = paper(Platform::CarLike);
    let g = plan.car_geometry();
    let worst = replay(&plan, |t, q| {
        let s = plan.sample_side(t, Side::Left);
        // Eq. (8) with the planned wheel rate and steering angle, joints from Omega.
        let w = car_like::platform_jacobian(q[2], s.gamma, g.l)
            * nalgebra::Vector2::new(g.r * s.omega, 0.0);
        Q::new(w[0], w[1], w[2], s.theta_1_dot, s.theta_2_dot)
    });
    println!("car-like: max |x(q) - x_d| = {worst:.3e} m");
    assert!(worst < 1e-9, "{worst:e}");
}

#[test]
fn paper_plans_keep_the_elbow_away_from_the_singularity() {
    for platform in [Platform::DifferentialDrive, Platform::CarLike] {
        let plan = paper(platform);
        let mut min = f64::INFINITY;
        for k in 0..=6500 {
            let s = plan.sample(k as f64 * 1e-3);
            min = min.min(s.q[4].sin().abs());
            assert!(s.q[4] < 0.0, "the elbow left its branch at t = {}", s.t);
        }
        println!("{platform:?}: min |sin theta_2| = {min:.4}");
        assert!(min >= 0.26, "{min}");
        assert!((plan.min_sin_theta_2() - min).abs() < 1e-3);
    }
}

#[test]
fn a_larger_crack_is_refused_with_the_time() {
    let sc = Scenario {
        crack_amplitude: 0.08,
        ..Scenario::default()
    };
    match Plan::new(&sc, &params()) {
        Err(PlanError::NearSingularity {
            t,
            sin_theta_2,
            margin,
            ..
        }) => {
            assert_eq!(margin, SINGULARITY_MARGIN);
            assert!(
                (sin_theta_2 - margin).abs() < 1e-6 && t > 0.0 && t < 0.33,
                "{t} {sin_theta_2}"
            );
        }
        other => panic!("expected a singularity refusal, got {other:?}"),
    }
    // Checking the reach only: spec §2 says the arm leaves it at t = 0.33 s.
    match Plan::with_margin(&sc, &params(), 0.0) {
        Err(
            e @ PlanError::OutOfReach {
                t,
                distance,
                reach_max,
                ..
            },
        ) => {
            println!("{e}");
            assert!((t - 0.33).abs() < 0.005, "t = {t}");
            assert!((distance - reach_max).abs() < 1e-9);
            assert!(e.to_string().contains("t = 0.33"));
        }
        other => panic!("expected an out-of-reach refusal, got {other:?}"),
    }
}

/// First time after 0.1 s in [0, 6] where `f` changes sign (to 1 ms).
fn sign_change(plan: &Plan, f: impl Fn(&mobman_model::PlanSample) -> f64) -> Vec<f64> {
    let mut out = Vec::new();
    let mut prev = f(&plan.sample(0.1));
    for k in 101..6000 {
        let v = f(&plan.sample(k as f64 * 1e-3));
        if v.signum() != prev.signum() {
            out.push(k as f64 * 1e-3);
        }
        prev = v;
    }
    out
}

#[test]
fn the_cusps_are_where_spec_says() {
    // Differential drive: the forward speed r/2 (theta_l_dot + theta_r_dot) changes sign.
    let dd = paper(Platform::DifferentialDrive);
    let cusp = sign_change(&dd, |s| s.theta_l_dot + s.theta_r_dot);
    println!("differential drive reverses at {cusp:?} s");
    assert_eq!(cusp.len(), 1);
    assert!((cusp[0] - 2.6).abs() < 0.1);
    // Car-like: omega changes sign and gamma jumps from +90° to -90° (same wheel direction).
    let car = paper(Platform::CarLike);
    let cusp = sign_change(&car, |s| s.omega);
    println!("car-like reverses at {cusp:?} s");
    assert_eq!(cusp.len(), 1);
    assert!((cusp[0] - 3.7).abs() < 0.1);
    let (a, b) = (car.sample(cusp[0] - 1e-3), car.sample(cusp[0]));
    let half = std::f64::consts::FRAC_PI_2;
    assert!((a.gamma.abs() - half).abs() < 0.05 && (b.gamma.abs() - half).abs() < 0.05);
    for s in [a, b] {
        assert!(s.gamma > -half && s.gamma <= half);
    }
}

#[test]
fn samples_are_consistent_in_time() {
    // x_dot, x_ddot, phi_dot and the joint rates are the derivatives of x, phi, theta.
    for platform in [Platform::DifferentialDrive, Platform::CarLike] {
        let plan = paper(platform);
        for k in 1..60 {
            let t = k as f64 * 0.1 + 0.0123;
            let h = 1e-5;
            let (a, m, b) = (plan.sample(t - h), plan.sample(t), plan.sample(t + h));
            let fd_x = (b.x - a.x) / (2.0 * h);
            let fd_xd = (b.x_dot - a.x_dot) / (2.0 * h);
            assert!((fd_x - m.x_dot).amax() < 1e-7, "x_dot at {t}");
            assert!((fd_xd - m.x_ddot).amax() < 1e-6, "x_ddot at {t}");
            let fd_q = (b.q - a.q) / (2.0 * h);
            assert!((fd_q[2] - m.phi_dot).abs() < 1e-6, "phi_dot at {t}");
            assert!((fd_q[3] - m.theta_1_dot).abs() < 1e-6, "theta_1_dot at {t}");
            assert!((fd_q[4] - m.theta_2_dot).abs() < 1e-6, "theta_2_dot at {t}");
        }
    }
}

#[test]
fn the_reference_is_at_rest_outside_the_motion() {
    let plan = paper(Platform::DifferentialDrive);
    let t_end = plan.scenario().motion_time;
    for t in [t_end - 1e-10, t_end, 7.0, 100.0] {
        let s = plan.sample(t);
        assert_eq!(s.x_dot.amax(), 0.0);
        assert_eq!(s.x_ddot.amax(), 0.0);
        assert_eq!(s.x, plan.sample(t_end).x);
        assert_eq!(
            s.x,
            nalgebra::Vector4::new(
                2.0,
                -2.0 + (-0.06) * (std::f64::consts::TAU * 2.0).sin(),
                1.9,
                -1.9
            )
        );
    }
    // At t = 0 the acceleration is its right limit; at the end the left limit is on request.
    let s0 = plan.sample(0.0);
    assert!(s0.x_dot.amax() == 0.0 && s0.x_ddot.amax() > 0.1);
    assert!(plan.sample_side(t_end, Side::Left).x_ddot.amax() > 0.1);
    // The car's steering angle at rest is the limit of the adjacent motion.
    let car = paper(Platform::CarLike);
    let (g0, g1) = (car.sample(0.0).gamma, car.sample(1e-6).gamma);
    assert!((g0 - g1).abs() < 1e-4, "{g0} {g1}");
}

#[test]
fn angles_are_not_wrapped() {
    let plan = paper(Platform::DifferentialDrive);
    let mut prev = plan.sample(0.0).q;
    for k in 1..=6000 {
        let q = plan.sample(k as f64 * 1e-3).q;
        assert!((q - prev).amax() < 0.05, "jump at {} ms: {prev} -> {q}", k);
        prev = q;
    }
}

#[test]
fn bad_scenarios_are_refused_with_the_field() {
    let p = params();
    type Change = fn(&mut Scenario);
    let cases: [(Change, &str); 4] = [
        (|s| s.motion_time = 0.0, "motion_time"),
        (|s| s.x_e_end = f64::NAN, "x_E_end"),
        (|s| s.l = -1.0, "l"),
        (|s| s.crack_waves = f64::INFINITY, "crack_waves"),
    ];
    for (change, field) in cases {
        let mut sc = Scenario::default();
        change(&mut sc);
        match Plan::new(&sc, &p) {
            Err(e @ PlanError::Scenario { field: f, .. }) => {
                assert_eq!(f, field);
                assert!(e.to_string().contains(field));
            }
            other => panic!("{field}: {other:?}"),
        }
    }
    let vertical = Scenario {
        phi_start: std::f64::consts::FRAC_PI_2,
        ..Scenario::default()
    };
    assert!(matches!(
        Plan::new(&vertical, &p),
        Err(PlanError::DegeneratePath(_))
    ));
    let bad = mobman_model::Params { l_1: 0.0, ..p };
    assert!(matches!(
        Plan::new(&Scenario::default(), &bad),
        Err(PlanError::Params(_))
    ));
}

#[test]
fn scenario_json_round_trip_uses_spec_names() {
    let sc = Scenario::paper(Platform::CarLike);
    let json = serde_json::to_string(&sc).unwrap();
    assert!(
        json.contains("\"x_E_start\"") && json.contains("\"car_like\""),
        "{json}"
    );
    let back: Scenario = serde_json::from_str(&json).unwrap();
    assert_eq!(back, sc);
}

/// Issue 8: a fully stretched start posture is refused as singular at t = 0, not as a point
/// rounded out of reach.
#[test]
fn a_stretched_start_is_refused_as_singular() {
    let p = mobman_model::Params::default();
    for theta_2 in [0.0, 1e-3, std::f64::consts::PI] {
        let sc = mobman_model::Scenario {
            theta_2_start: theta_2,
            ..mobman_model::Scenario::paper(mobman_model::Platform::DifferentialDrive)
        };
        let err = mobman_model::Plan::new(&sc, &p).unwrap_err();
        assert!(
            matches!(err, mobman_model::PlanError::NearSingularity { t, .. } if t == 0.0),
            "{err}"
        );
        assert!(
            err.to_string().contains("fully stretched or folded"),
            "{err}"
        );
    }
}

/// Issue 12 (spec §8): the direction of travel of the planned F path and its derivatives, in
/// closed form, against the plan's own velocities, finite differences, and the car-like plan's
/// steering angle (solved from J2 by the planner, independently of this closed form).
#[test]
fn beta_d_is_the_direction_of_the_planned_f_path() {
    let plan = paper(Platform::CarLike);
    let motion = plan.scenario().motion_time;
    let mut worst_gamma: f64 = 0.0;
    for k in 1..600 {
        let t = motion * k as f64 / 600.0;
        let (beta, beta_dot, beta_ddot) = plan.beta(t);
        let (_, vel, _) = plan.reference(t, Side::Right);
        // The direction of the planned velocity of F (moving for 0 < t < T).
        let along = vel[3].atan2(vel[2]);
        assert!(
            (along - beta).sin().abs() < 1e-12 && (along - beta).cos() > 0.0,
            "t = {t}"
        );
        // Derivatives against central differences of beta(t) (no wrap inside the motion).
        let h = 1e-5;
        let (bp, bm) = (plan.beta(t + h), plan.beta(t - h));
        assert!(
            (beta_dot - (bp.0 - bm.0) / (2.0 * h)).abs() < 1e-7,
            "beta_dot at {t}"
        );
        assert!(
            (beta_ddot - (bp.1 - bm.1) / (2.0 * h)).abs() < 1e-6,
            "beta_ddot at {t}"
        );
        // The planner's steering angle: beta - phi = gamma up to a half turn (gamma_d is kept in
        // (-90 deg, 90 deg]; the wheel may roll backwards).
        let sample = plan.sample(t);
        worst_gamma = worst_gamma.max((beta - sample.q[2] - sample.gamma).sin().abs());
    }
    assert!(
        worst_gamma < 1e-9,
        "beta_d - phi_d - gamma_d is not a multiple of pi: {worst_gamma:e}"
    );
    // At rest (t = 0) beta is the limit of the first motion.
    let (b0, d0, _) = plan.beta(0.0);
    let (b1, _, _) = plan.beta(1e-6);
    assert!((b0 - b1).abs() < 1e-9 && d0 == 0.0);
}
