//! The plant integrator: accuracy against a much finer reference, order, step independence.

use crate::common;

use common::params;
use mobman_model::integrator::{self, substeps, PlantState, DEFAULT_MAX_STEP};
use mobman_model::{Plan, Platform, Scenario, V4};

/// A state of the paper's run: the plan at 2.5 s (near the cusp, fast turning), moving.
fn busy_state() -> PlantState {
    let plan = Plan::new(&Scenario::paper(Platform::DifferentialDrive), &params()).unwrap();
    let s = plan.sample(2.5);
    PlantState {
        q: s.q,
        v_dot: s.rates,
    }
}

fn tau() -> V4 {
    V4::new(4.0, -3.0, 1.2, -0.7)
}

/// Largest state difference relative to the largest state entry.
fn rel(a: &PlantState, b: &PlantState) -> f64 {
    let d = (a.q - b.q).amax().max((a.v_dot - b.v_dot).amax());
    d / b.q.amax().max(b.v_dot.amax())
}

#[test]
fn one_step_is_accurate_to_1e_10_for_every_communication_step() {
    let p = params();
    let x0 = busy_state();
    for h in [1e-4, 1e-3, 1e-2, 0.1] {
        let got = integrator::advance_held(&x0, h, DEFAULT_MAX_STEP, &tau(), &p).unwrap();
        let fine = integrator::advance_held(&x0, h, 2e-5, &tau(), &p).unwrap();
        let e = rel(&got, &fine);
        println!(
            "h = {h:e}: {} substeps, relative error {e:.3e}",
            substeps(h, DEFAULT_MAX_STEP).unwrap()
        );
        assert!(e <= 1e-10, "h = {h}: {e:e}");
    }
}

#[test]
fn the_method_converges_with_order_six() {
    let p = params();
    let x0 = busy_state();
    let h = 0.2;
    let reference = integrator::advance_held(&x0, h, 1e-4, &tau(), &p).unwrap();
    let err = |m: f64| {
        rel(
            &integrator::advance_held(&x0, h, m, &tau(), &p).unwrap(),
            &reference,
        )
    };
    let (e1, e2) = (err(0.02), err(0.01));
    let order = (e1 / e2).log2();
    println!("errors {e1:.3e} -> {e2:.3e}: observed order {order:.2}");
    assert!((order - 6.0).abs() < 0.5, "observed order {order}");
}

#[test]
fn substep_count_is_rounding_tolerant() {
    let n = |h, m| substeps(h, m).unwrap();
    assert_eq!(n(0.1, 0.01), 10);
    assert_eq!(n(0.1, 0.002), 50);
    assert_eq!(n(0.1, DEFAULT_MAX_STEP), 20);
    assert_eq!(n(1e-3, 0.002), 1);
    assert_eq!(n(0.1000001, 0.01), 11);
}

/// Issue 14: a step that would need unbounded work is refused before any is done.
#[test]
fn work_per_step_is_bounded() {
    use mobman_model::dynamics::DynamicsError;
    use mobman_model::integrator::{MAX_SUBSTEPS, MIN_MAX_STEP};
    // The bound admits every step up to 0.1 s at the smallest max_step.
    assert_eq!(substeps(0.1, MIN_MAX_STEP).unwrap(), MAX_SUBSTEPS);
    for m in [5e-324, 1e-7, 0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(
            matches!(substeps(1e-3, m), Err(DynamicsError::BadMaxStep { .. })),
            "max_step = {m}"
        );
    }
    for h in [1e300, f64::MAX, 1e3, f64::NAN] {
        assert!(
            matches!(
                substeps(h, DEFAULT_MAX_STEP),
                Err(DynamicsError::TooManySubsteps { .. })
            ),
            "h = {h}"
        );
    }
    let x0 = busy_state();
    let refused = integrator::advance_held(&x0, 1e300, DEFAULT_MAX_STEP, &tau(), &params());
    assert!(matches!(
        refused,
        Err(DynamicsError::TooManySubsteps { .. })
    ));
}

#[test]
fn piecewise_constant_torques_give_the_same_state_at_any_communication_step() {
    // The torque changes on a 0.1 s grid; co-simulating it at 1e-4 s or 0.1 s must not matter.
    let p = params();
    let torque = |k: usize| {
        let t = k as f64;
        V4::new(
            3.0 * (0.9 * t).sin(),
            -2.0 * (0.4 * t).cos(),
            0.6 * (1.7 * t).sin(),
            0.3,
        )
    };
    let run = |h: f64| {
        let per = (0.1 / h).round() as usize;
        let mut x = busy_state();
        for k in 0..20 {
            for _ in 0..per {
                x = integrator::advance_held(&x, h, DEFAULT_MAX_STEP, &torque(k), &p).unwrap();
            }
        }
        x
    };
    let (fine, coarse) = (run(1e-4), run(0.1));
    let e = rel(&coarse, &fine);
    println!("2 s of 0.1 s torque steps: 1e-4 s vs 0.1 s communication, relative gap {e:.3e}");
    assert!(e <= 1e-9, "{e:e}");
}

#[test]
fn a_non_finite_torque_or_state_is_an_error_not_a_nan() {
    let p = params();
    let x0 = busy_state();
    assert!(integrator::advance_held(
        &x0,
        1e-3,
        DEFAULT_MAX_STEP,
        &V4::new(f64::NAN, 0.0, 0.0, 0.0),
        &p
    )
    .is_err());
    let bad = PlantState {
        v_dot: V4::new(f64::INFINITY, 0.0, 0.0, 0.0),
        ..x0
    };
    assert!(integrator::advance_held(&bad, 1e-3, DEFAULT_MAX_STEP, &tau(), &p).is_err());
}

/// A state's bits, configuration then velocities.
fn bits(q: &[f64], v: &[f64]) -> Vec<u64> {
    q.iter().chain(v).map(|x| x.to_bits()).collect()
}

#[test]
fn the_overlapped_step_is_the_generic_method_bit_for_bit() {
    // `plant_step` computes each stage's configuration while the stage before solves; the
    // generic `rk6_step` on `rhs` is the method written plainly. Held torques and torques that
    // depend on the state (continuous-time control), random states and steps.
    let p = params();
    let mut rng = common::Rng::new(35);
    for case in 0..200 {
        let x = PlantState {
            q: rng.q(),
            v_dot: rng.v_dot(),
        };
        let (t, h) = (rng.uniform(0.0, 8.0), rng.uniform(1e-4, 5e-3));
        let held = rng.v4(20.0);
        let gain = rng.uniform(-50.0, 50.0);
        let feedback = |_: f64, y: &PlantState| held + y.v_dot * gain;
        for tau in [
            &(|_: f64, _: &PlantState| held) as &dyn Fn(f64, &PlantState) -> V4,
            &feedback,
        ] {
            let pipelined = integrator::plant_step(&x, t, h, &p, &mut |ti, y| tau(ti, y)).unwrap();
            let generic = integrator::rk6_step(&x, t, h, &mut |ti, y: &PlantState| {
                integrator::rhs(y, &tau(ti, y), &p)
            })
            .unwrap();
            let (a, b) = (&pipelined, &generic);
            assert_eq!(
                bits(a.q.as_slice(), a.v_dot.as_slice()),
                bits(b.q.as_slice(), b.v_dot.as_slice()),
                "case {case}"
            );
        }
    }
}

#[test]
fn the_car_plants_overlapped_substeps_are_the_generic_method_bit_for_bit() {
    use mobman_model::car_dynamics::{CarParams, Q6};
    use mobman_model::car_plant::{self, CarState};
    let p = CarParams::default();
    let mut rng = common::Rng::new(36);
    for case in 0..200 {
        let x = CarState {
            q: Q6::from_fn(|i, _| rng.uniform(-3.0, 3.0) * if i == 3 { 0.3 } else { 1.0 }),
            v: rng.v4(2.0),
        };
        let (t, h) = (rng.uniform(0.0, 8.0), rng.uniform(1e-4, 1.2e-2));
        let (held, gain) = (rng.v4(20.0), rng.uniform(-50.0, 50.0));
        let feedback = |_: f64, y: &CarState| held + y.v * gain;
        let constant = |_: f64, _: &CarState| held;
        for tau in [&constant as &dyn Fn(f64, &CarState) -> V4, &feedback] {
            let got = car_plant::advance(&x, t, h, DEFAULT_MAX_STEP, &p, tau).unwrap();
            // The method written plainly: equal substeps of `rk6_step` on `rhs`.
            let n = substeps(h, DEFAULT_MAX_STEP).unwrap();
            let dt = h / n as f64;
            let mut plain = x;
            for i in 0..n {
                plain =
                    integrator::rk6_step(&plain, t + i as f64 * dt, dt, &mut |ti, y: &CarState| {
                        car_plant::rhs(y, &tau(ti, y), &p)
                    })
                    .unwrap();
            }
            assert_eq!(
                bits(got.q.as_slice(), got.v.as_slice()),
                bits(plain.q.as_slice(), plain.v.as_slice()),
                "case {case}"
            );
        }
    }
}
