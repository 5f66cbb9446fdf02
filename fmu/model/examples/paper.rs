//! The paper's closed-loop scenario (spec §2) run inside Rust, with exact parameters and with
//! the 3-5 % parameter-error set; prints a summary table.
//!
//! `cargo run --release -p mobman-model --example paper [-- --csv DIR]` writes `DIR/exact.csv`
//! and `DIR/param_error.csv` (t, e, tau per communication point) when asked.

use mobman_model::closed_loop::{ClosedLoop, Record};
use mobman_model::{Controller, Params, Plan, Platform, Scenario};
use std::io::Write;

struct Summary {
    max_e_after: f64,
    e_end: f64,
    max_tau_wheel: f64,
    max_tau_joint: f64,
    max_residual: f64,
}

fn run(cl: &ClosedLoop, csv: Option<std::path::PathBuf>) -> std::io::Result<Summary> {
    let mut rows: Vec<Record> = Vec::new();
    cl.run(cl.paper_start(), 8.0, |r| rows.push(*r))
        .map_err(std::io::Error::other)?;
    if let Some(path) = csv {
        let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
        writeln!(f, "t,e_x_E,e_y_E,e_x_F,e_y_F,tau_l,tau_r,tau_1,tau_2")?;
        for r in &rows {
            let (e, u) = (r.e, r.tau);
            writeln!(
                f,
                "{},{},{},{},{},{},{},{},{}",
                r.t, e[0], e[1], e[2], e[3], u[0], u[1], u[2], u[3]
            )?;
        }
    }
    let fold = |f: &dyn Fn(&Record) -> f64| rows.iter().map(f).fold(0.0f64, f64::max);
    Ok(Summary {
        max_e_after: fold(&|r| if r.t >= 1.5 { r.e.amax() } else { 0.0 }),
        e_end: rows.last().map_or(f64::NAN, |r| r.e.amax()),
        max_tau_wheel: fold(&|r| r.tau[0].abs().max(r.tau[1].abs())),
        max_tau_joint: fold(&|r| r.tau[2].abs().max(r.tau[3].abs())),
        max_residual: fold(&|r| r.outputs.constraint_residual.abs()),
    })
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let csv_dir = args
        .iter()
        .position(|a| a == "--csv")
        .and_then(|i| args.get(i + 1))
        .map(std::path::PathBuf::from);
    if let Some(d) = &csv_dir {
        std::fs::create_dir_all(d)?;
    }
    let truth = Params::default();
    let plan = Plan::new(&Scenario::paper(Platform::DifferentialDrive), &truth)?;
    println!(
        "plan: F0 = ({:.6}, {:.6}) m, min |sin theta_2| = {:.4}",
        plan.f_start().x,
        plan.f_start().y,
        plan.min_sin_theta_2()
    );
    println!(
        "{:<12} {:>16} {:>12} {:>14} {:>14} {:>12}",
        "case", "max|e| t>=1.5 s", "|e(8 s)|", "max|tau_l,r|", "max|tau_1,2|", "max|A q_dot|"
    );
    for (name, estimate) in [("exact", truth), ("param_error", truth.paper_estimate())] {
        let mut cl = ClosedLoop::paper(plan.clone(), truth);
        cl.controller = Controller::new(estimate);
        let start = std::time::Instant::now();
        let s = run(&cl, csv_dir.as_ref().map(|d| d.join(format!("{name}.csv"))))?;
        println!(
            "{:<12} {:>14.3e} m {:>10.3e} m {:>10.3} N m {:>10.3} N m {:>8.1e} m/s   ({:.1} ms)",
            name,
            s.max_e_after,
            s.e_end,
            s.max_tau_wheel,
            s.max_tau_joint,
            s.max_residual,
            start.elapsed().as_secs_f64() * 1e3
        );
    }
    Ok(())
}
