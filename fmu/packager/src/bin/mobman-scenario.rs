//! Writes `mobman_scenario.json`: the facts of spec §2 that are not in any FMU's interface
//! (the 3-5 % error set of the controller's estimates, the plant's start offset from the
//! plan, the order of `q`; spec §8's for the car-like platform under `car`), taken from the model crate, so that the test-bench never retypes
//! them. `make fmus` writes it beside the FMUs: `mobman-scenario --out dist`.

use mobman_model::car_dynamics::{CarParams, Q6_NAMES};
use mobman_model::car_plant;
use mobman_model::closed_loop::paper_initial_offset;
use mobman_model::params::PAPER_RELATIVE_ERRORS;
use mobman_model::{Params, Q_NAMES};
use std::path::PathBuf;

#[derive(clap::Parser)]
#[command(about = "Writes OUT/mobman_scenario.json (spec §2's error set and start offset)")]
struct Cli {
    /// Directory the file is written to.
    #[arg(long, default_value = "dist")]
    out: PathBuf,
}

fn main() {
    let cli = <Cli as clap::Parser>::parse();
    let errors: serde_json::Map<String, serde_json::Value> = Params::NAMES
        .iter()
        .zip(PAPER_RELATIVE_ERRORS)
        .map(|(n, e)| (n.to_string(), e.into()))
        .collect();
    let car_errors: serde_json::Map<String, serde_json::Value> = CarParams::NAMES
        .iter()
        .zip(CarParams::PAPER_RELATIVE_ERRORS)
        .map(|(n, e)| (n.to_string(), e.into()))
        .collect();
    let doc = serde_json::json!({
        "format": 1,
        "about": "spec §2 facts from the mobman model crate; written by mobman-scenario",
        "parameters": Params::NAMES,
        "parameter_error": errors,
        "configuration": Q_NAMES,
        "initial_offset": paper_initial_offset().as_slice(),
        // spec §8: the car-like platform's plant and controller.
        "car": {
            "parameters": CarParams::NAMES,
            "parameter_error": car_errors,
            "configuration": Q6_NAMES,
            "initial_offset": car_plant::paper_initial_offset().as_slice(),
        },
    });
    let path = cli.out.join("mobman_scenario.json");
    let text = serde_json::to_string_pretty(&doc).expect("JSON of plain values") + "\n";
    if let Err(e) = std::fs::create_dir_all(&cli.out).and_then(|_| std::fs::write(&path, text)) {
        eprintln!("mobman-scenario: {}: {e}", path.display());
        std::process::exit(1);
    }
    println!("{}", path.display());
}
