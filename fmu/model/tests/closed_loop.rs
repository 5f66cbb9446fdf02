//! The paper's closed loop inside Rust (issue 2): plan + controller + plant.

use mobman_model::closed_loop::ClosedLoop;
use mobman_model::{Controller, Params, Plan, Platform, Scenario, V4};

fn paper_loop() -> ClosedLoop {
    let p = Params::default();
    let plan = Plan::new(&Scenario::paper(Platform::DifferentialDrive), &p).unwrap();
    ClosedLoop::paper(plan, p)
}

/// The critically damped design `(e0 + (k_v/2 e0 + e_dot0) t) exp(-k_v t / 2)`, per axis.
fn design(e0: &V4, e_dot0: &V4, k_v: f64, t: f64) -> V4 {
    (e0 + (e0 * (k_v / 2.0) + e_dot0) * t) * (-k_v * t / 2.0).exp()
}

/// Largest deviation of `e(t)` from the design over the run, and `|e(8 s)|`.
fn deviation(cl: &ClosedLoop) -> (f64, f64) {
    let start = cl.paper_start();
    let mut first = None;
    let mut worst = 0.0f64;
    let mut last = V4::zeros();
    cl.run(start, 8.0, |rec| {
        let (e0, ed0) = *first.get_or_insert((rec.e, rec.e_dot));
        let d = design(&e0, &ed0, cl.controller.k_v, rec.t);
        worst = worst.max((rec.e - d).amax());
        last = rec.e;
    })
    .unwrap();
    (worst, last.amax())
}

/// The loop's error stays within `limit` of the design's response and is gone at 8 s.
fn follows_the_design(cl: &ClosedLoop, what: &str, limit: f64) {
    let (worst, end) = deviation(cl);
    println!("{what}: max |e - e_design| = {worst:.3e} m, |e(8 s)| = {end:.3e} m");
    assert!(worst <= limit, "max deviation {worst:e}");
    assert!(end <= 1e-8, "|e(8 s)| = {end:e}");
}

#[test]
fn sample_and_hold_follows_the_critically_damped_design() {
    follows_the_design(&paper_loop(), "sample and hold 1 ms", 1e-4);
}

#[test]
fn continuous_control_matches_the_design_to_integration_accuracy() {
    let mut cl = paper_loop();
    cl.continuous = true;
    follows_the_design(&cl, "continuous control", 1e-8);
}

#[test]
fn converges_with_the_paper_parameter_errors() {
    let mut cl = paper_loop();
    cl.controller = Controller::new(cl.plant.paper_estimate());
    let (worst, end) = deviation(&cl);
    let mut after = 0.0f64;
    cl.run(cl.paper_start(), 8.0, |rec| {
        if rec.t >= 1.5 {
            after = after.max(rec.e.amax());
        }
    })
    .unwrap();
    println!("3-5 % errors: max |e - e_design| = {worst:.3e} m, max |e| after 1.5 s = {after:.3e} m, |e(8 s)| = {end:.3e} m");
    assert!(end <= 1e-5, "|e(8 s)| = {end:e}");
    // The estimates do change the response (else the test would not test the estimates).
    assert!(worst > 1e-4, "parameter errors left no trace: {worst:e}");
}
