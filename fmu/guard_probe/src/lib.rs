//! `mobman_guard_probe`: a test-only FMU (never shipped) whose model panics where its
//! parameter `panic_in` says, so that tests on Linux and under Wine can show that a panic in a
//! model never crosses the C boundary: the call returns `fmi2Fatal` with a message, and the
//! instance refuses everything but `fmi2FreeInstance` afterwards.

use mobman_fmi::Result;
use mobman_fmi::{variables, Deps, Logger, Model, ModelInfo, Values, Variable};
use serde::{Deserialize, Serialize};

variables! {
    pub enum Vr = 0, pub const ROWS {
        panic_in = integer_parameter(0, 0, 3, "Where the model panics: 0 nowhere, 1 initialization, 2 fmi2DoStep, 3 output update"),
        u = input(0.0, "", "An input"),
        y = output("", "The input, through", Deps::On(&[Vr::u as u32]), Deps::On(&[Vr::u as u32])),
    }
}

static INFO: ModelInfo = ModelInfo {
    model_identifier: "mobman_guard_probe",
    model_name: "mobman guard probe (tests only)",
    description: "Panics on request, to test the unwind guard of the FMI layer",
    default_experiment: (0.0, 1.0, 0.001),
};

/// Where to panic.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Probe {
    panic_in: i32,
}

fn maybe_panic(armed: bool, what: &str) {
    if armed {
        panic!("the probe panics in {what}, as asked");
    }
}

impl Model for Probe {
    const INFO: &'static ModelInfo = &INFO;

    fn variables() -> &'static [Variable] {
        ROWS
    }

    fn initialize(&mut self, v: &mut Values, _: f64, _: &mut Logger) -> Result {
        self.panic_in = v.integer(Vr::panic_in);
        maybe_panic(self.panic_in == 1, "initialization");
        v.set_real(Vr::y, v.real(Vr::u));
        Ok(())
    }

    fn update_outputs(&mut self, v: &mut Values, _: f64, _: &mut Logger) -> Result {
        maybe_panic(self.panic_in == 3, "the output update");
        v.set_real(Vr::y, v.real(Vr::u));
        Ok(())
    }

    fn do_step(&mut self, _: &mut Values, _: f64, _: f64, _: &mut Logger) -> Result {
        maybe_panic(self.panic_in == 2, "fmi2DoStep");
        Ok(())
    }

    // y follows u when read: the step has nothing to write.
    const STEP_WRITES_OUTPUTS: bool = false;
}

mobman_fmi2::export_fmu!(Probe);
mobman_fmi3::export_fmu!(Probe);

/// The model description the tests load the probe with (checked in beside this crate).
pub const MODEL_DESCRIPTION: &str = include_str!("../modelDescription.xml");
