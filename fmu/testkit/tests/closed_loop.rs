//! Issue 14: the three FMUs, co-simulated through the C ABI by a master written here, give the
//! in-Rust closed loop of the model crate (spec §2), and the plant's default start is the
//! trajectory's plan at t = 0 plus spec §2's offset.

use mobman_model::closed_loop::{paper_initial_offset, ClosedLoop};
use mobman_model::{Params, Plan, Platform, Scenario};
use mobman_testkit::specs::PLANT_START;
use mobman_testkit::Fmu;

const PLANNED: [&str; 5] = ["x_F_d", "y_F_d", "phi_d", "theta_1_d", "theta_2_d"];

fn paper_loop() -> ClosedLoop {
    let p = Params::default();
    ClosedLoop::paper(
        Plan::new(&Scenario::paper(Platform::DifferentialDrive), &p).unwrap(),
        p,
    )
}

#[test]
fn the_plants_default_start_is_the_plan_at_zero_plus_the_offset() {
    let plant = Fmu::load("mobman_plant");
    let traj = Fmu::load("mobman_trajectory");
    let t = traj.instantiate("plan");
    t.initialize(&[]);
    let q_d0 = t.reals(&PLANNED);
    let offset = paper_initial_offset();
    for (k, name) in PLANT_START.iter().enumerate() {
        let start = plant.variables[plant.vr(name) as usize]
            .start
            .expect("a start value");
        let want = q_d0[k] + offset[k];
        assert_eq!(
            start.to_bits(),
            want.to_bits(),
            "{name}: the plant's default {start:?} vs q_d(0) + offset = {want:?}"
        );
    }
}

#[test]
fn the_fmu_closed_loop_is_the_in_rust_closed_loop() {
    let cl = paper_loop();
    let mut rust = Vec::new();
    cl.run(cl.paper_start(), 8.0, |r| rust.push((r.e, r.tau)))
        .unwrap();
    let mut fmus = Vec::new();
    mobman_testkit::master::Loop::<mobman_testkit::Fmu>::default()
        .run(cl.h, rust.len() - 1, |p| fmus.push(p));
    assert_eq!(fmus.len(), rust.len());
    let (mut worst_e, mut worst_tau) = (0.0f64, 0.0f64);
    for (p, (e, tau)) in fmus.iter().zip(&rust) {
        for j in 0..4 {
            worst_e = worst_e.max((p.e[j] - e[j]).abs());
            worst_tau = worst_tau.max((p.tau[j] - tau[j]).abs());
        }
    }
    println!("FMUs vs in-Rust loop over 8 s: max |de| = {worst_e:.3e} m, max |dtau| = {worst_tau:.3e} N m");
    // The same functions from the same start; the trajectory FMU samples its plan at its own
    // time t_k + h, the in-Rust loop at (k + 1) h: rounding apart (measured 3e-15 m, 6e-13 N m).
    assert!(
        worst_e <= 1e-13 && worst_tau <= 1e-10,
        "{worst_e:e} m, {worst_tau:e} N m"
    );
}

#[test]
fn the_fmi3_closed_loop_is_the_fmi2_one_bit_for_bit() {
    use mobman_testkit::fmi3::Fmu3;
    use mobman_testkit::master::Loop;
    let (mut two, mut three) = (Vec::new(), Vec::new());
    Loop::<Fmu>::default().run(1e-3, 2000, |p| two.push((p.e, p.tau)));
    Loop::<Fmu3>::default().run(1e-3, 2000, |p| three.push((p.e, p.tau)));
    assert_eq!(two.len(), 2001);
    for (k, (a, b)) in two.iter().zip(&three).enumerate() {
        let bits = |x: &[f64; 4]| x.map(f64::to_bits);
        assert_eq!(
            (bits(&a.0), bits(&a.1)),
            (bits(&b.0), bits(&b.1)),
            "point {k}"
        );
    }
}
