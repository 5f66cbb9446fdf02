//! Criterion benchmarks at the C ABI: what one FMI call of the closed loop costs, through the
//! built libraries, as an importer calls them. They print figures and assert nothing.
//! `cargo bench -p mobman-testkit --bench abi --features bench` (the README's "Speed" paragraph lists them).
//!
//! The layer's share of a call is read by difference: `fmi2GetReal` of no value is the guard,
//! the instance lookup and the state check alone; of `n` values it adds the lookups and copies;
//! `fmi2DoStep` adds the model's step to the step's checks.

use criterion::{criterion_group, criterion_main, Criterion};
use mobman_testkit::{Fmu, Instance};
use std::hint::black_box;

const TORQUES: [&str; 4] = ["tau_l", "tau_r", "tau_1", "tau_2"];

/// The controller's inputs that a plant or trajectory output of the same name drives.
fn wired(controller: &Fmu, source: &Fmu) -> Vec<String> {
    let out = source.names("output");
    controller
        .names("input")
        .into_iter()
        .filter(|n| out.contains(n))
        .collect()
}

fn names(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

fn get_reals(c: &mut Criterion, what: &str, inst: &Instance<'_>, vrs: &[u32]) {
    let mut values = vec![0.0; vrs.len()];
    c.bench_function(what, |b| {
        b.iter(|| unsafe {
            (inst.fmu.api.get_real)(inst.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        })
    });
    black_box(values);
}

fn set_reals(c: &mut Criterion, what: &str, inst: &Instance<'_>, vrs: &[u32], values: &[f64]) {
    c.bench_function(what, |b| {
        b.iter(|| unsafe {
            (inst.fmu.api.set_real)(inst.c, vrs.as_ptr(), vrs.len(), black_box(values).as_ptr())
        })
    });
}

/// Steps of 1 ms from t = 0 on; at 7.9 s the instance is reset and initialized again (every
/// step must start where the last one ended, and the plant under held torques must not run
/// away), a cost shared by 7900 steps.
fn step(c: &mut Criterion, what: &str, inst: &Instance<'_>) {
    let mut time = 0.0;
    c.bench_function(what, |b| {
        b.iter(|| {
            if time >= 7.9 {
                unsafe { (inst.fmu.api.reset)(inst.c) };
                inst.initialize(&[]);
                time = 0.0;
            }
            let status = inst.do_step(time, 1e-3);
            time += 1e-3;
            status
        })
    });
}

fn bench(c: &mut Criterion) {
    let (plant, controller, trajectory) = (
        Fmu::load("mobman_plant"),
        Fmu::load("mobman_controller"),
        Fmu::load("mobman_trajectory"),
    );
    let (p, k, t) = (
        plant.instantiate("plant"),
        controller.instantiate("controller"),
        trajectory.instantiate("trajectory"),
    );
    for i in [&p, &k, &t] {
        i.initialize(&[]);
    }
    let (from_plant, from_traj) = (wired(&controller, &plant), wired(&controller, &trajectory));
    let (p_out, t_out) = (
        plant.vrs(&names(&from_plant)),
        trajectory.vrs(&names(&from_traj)),
    );
    let (k_meas, k_ref) = (
        controller.vrs(&names(&from_plant)),
        controller.vrs(&names(&from_traj)),
    );
    let k_tau = controller.vrs(&TORQUES);
    let p_tau = plant.vrs(&TORQUES);

    get_reals(c, "fmi2GetReal, no value (the call alone)", &p, &[]);
    get_reals(c, "fmi2GetReal, one plant output", &p, &p_out[..1]);
    get_reals(
        c,
        "fmi2GetReal, the 15 plant outputs the controller reads",
        &p,
        &p_out,
    );
    get_reals(
        c,
        "fmi2GetReal, the trajectory's 12 reference values",
        &t,
        &t_out,
    );
    let measured = vec![0.1; k_meas.len()];
    set_reals(
        c,
        "fmi2SetReal, the controller's 15 measurements",
        &k,
        &k_meas,
        &measured,
    );
    let reference = vec![0.2; k_ref.len()];
    set_reals(
        c,
        "fmi2SetReal, the controller's 12 reference values",
        &k,
        &k_ref,
        &reference,
    );
    // The controller's torques are computed when read after a change of its inputs (a
    // memoryless law): unchanged inputs give the last torques, a new measurement the law's cost.
    get_reals(
        c,
        "fmi2GetReal, the controller's 4 torques, inputs unchanged",
        &k,
        &k_tau,
    );
    let mut tau = [0.0; 4];
    let mut moved = measured.clone();
    c.bench_function(
        "fmi2SetReal of the 15 measurements, fmi2GetReal of the 4 torques (the law)",
        |b| {
            b.iter(|| unsafe {
                moved[0] += 1e-9;
                (k.fmu.api.set_real)(k.c, k_meas.as_ptr(), k_meas.len(), moved.as_ptr());
                (k.fmu.api.get_real)(k.c, k_tau.as_ptr(), 4, tau.as_mut_ptr())
            })
        },
    );
    black_box(tau);
    set_reals(
        c,
        "fmi2SetReal, the plant's 4 torques",
        &p,
        &p_tau,
        &[0.5, -0.5, 0.2, 0.1],
    );

    step(c, "fmi2DoStep, the controller (1 ms)", &k);
    step(c, "fmi2DoStep, the trajectory (1 ms)", &t);
    step(c, "fmi2DoStep, the plant (1 ms)", &p);
}

criterion_group!(benches, bench);
criterion_main!(benches);
