//! `fmu-loop [--repeat N]`: times the paper's closed loop (8 s at 1 ms) through the three FMUs'
//! C ABI with a Rust master, best of N runs, and prints `fmu-loop: <ms> ms for <steps> steps`
//! (fresh instances: instantiation, initialization and the loop) and `fmu-loop after a reset:
//! <ms> ms for <steps> steps` (the same instances reset and initialized again, as a study's
//! runs after the first). `mobman bench` runs it to measure the FMUs' share of its Python loop
//! independently.

use mobman_testkit::master::{Importer, Loop};
use mobman_testkit::Fmu;

fn best(repeat: usize, mut run: impl FnMut()) -> f64 {
    (0..repeat)
        .map(|_| {
            let start = std::time::Instant::now();
            run();
            start.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    let repeat: usize = std::env::args()
        .skip_while(|a| a != "--repeat")
        .nth(1)
        .map(|n| n.parse().expect("--repeat N: a number"))
        .unwrap_or(5)
        .max(1);
    let fmus = Loop::<Fmu>::default();
    let steps = 8000;
    let fresh = best(repeat, || fmus.run(1e-3, steps, |_| {}));
    println!("fmu-loop: {:.3} ms for {steps} steps", fresh * 1e3);
    let instances = fmus.start();
    fmus.run_on(&instances, 1e-3, steps, |_| {});
    let again = best(repeat, || {
        instances.iter().for_each(Fmu::restart);
        fmus.run_on(&instances, 1e-3, steps, |_| {});
    });
    println!(
        "fmu-loop after a reset: {:.3} ms for {steps} steps",
        again * 1e3
    );
}
