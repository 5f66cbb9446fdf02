//! The controller role: what a controller is for FMI, written once for every platform. A
//! platform gives its control law (`mobman_model::controller::ControlMap`: its outputs for any
//! scalar, its warning near a singularity) and its table ([`ControllerTable`], with how the law
//! is made from the table's estimates and gains); [`ControllerFmu`] is then a Co-Simulation FMU
//! with direct feedthrough and exact directional derivatives.

use mobman_fmi::{Error, Kind, Logger, Model, ModelInfo, Result, Values, Variable};
use mobman_model::controller::ControlMap;
use mobman_model::math::Dual;
use serde::{Deserialize, Serialize};
use std::fmt::Debug;
use std::ops::Range;

/// The most inputs a controller may have (stack buffers of the adapter).
pub const MAX_INPUTS: usize = 64;
/// The most outputs a controller may have.
pub const MAX_OUTPUTS: usize = 16;

/// Where the controller role's variables sit: the inputs, contiguous, in the law's order; the
/// outputs, contiguous, the torques first.
#[derive(Debug, Clone)]
pub struct Layout {
    pub inputs: Range<u32>,
    pub outputs: Range<u32>,
    /// How many of the outputs are torques (checked finite before they leave the FMU).
    pub torques: usize,
}

/// A controller FMU's own part: its table, where the role's variables sit in it, and how its
/// law is made from the table's estimates and gains (`mobman_model::controller::ControlMap`).
pub trait ControllerTable: Debug + Clone + Default + 'static {
    type Law: ControlMap;
    const INFO: &'static ModelInfo;
    const VARIABLES: &'static [Variable];
    const LAYOUT: &'static Layout;
    /// The law of the table's estimates and gains (the adapter checks it: `ControlMap::check`).
    fn law(v: &Values) -> Result<Self::Law>;
}

/// A controller FMU of law `C`: the law once initialized, and whether it has warned.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct ControllerFmu<C: ControllerTable> {
    law: Option<C::Law>,
    warned: bool,
}

impl<C: ControllerTable> Default for ControllerFmu<C> {
    fn default() -> Self {
        ControllerFmu {
            law: None,
            warned: false,
        }
    }
}

impl<C: ControllerTable> ControllerFmu<C> {
    fn law(&self) -> Result<C::Law> {
        self.law
            .ok_or_else(|| Error::failed(format!("the {} is not initialized", C::Law::WHAT)))
    }

    fn inputs(v: &Values) -> ([f64; MAX_INPUTS], usize) {
        let inputs = &C::LAYOUT.inputs;
        let mut u = [0.0; MAX_INPUTS];
        for (i, vr) in inputs.clone().enumerate() {
            u[i] = v.real(vr);
        }
        (u, inputs.len())
    }

    fn compute(&mut self, v: &mut Values, t: f64, log: &mut Logger) -> Result {
        let law = self.law()?;
        let (u, n) = Self::inputs(v);
        let outputs = &C::LAYOUT.outputs;
        let mut out = [0.0; MAX_OUTPUTS];
        let out = &mut out[..outputs.len()];
        let near_singular = law
            .outputs(&u[..n], out)
            .map_err(|e| Error::refused(format!("t = {t}: {e}")))?;
        if near_singular && !self.warned {
            self.warned = true;
            log.warning(&law.warning(&u[..n], out, t));
        }
        let tau = &out[..C::LAYOUT.torques];
        if !tau.iter().all(|x| x.is_finite()) {
            return Err(Error::refused(format!(
                "the torques are not finite at t = {t}: {tau:?}"
            )));
        }
        v.set_reals(outputs.start, out);
        Ok(())
    }
}

impl<C: ControllerTable> Model for ControllerFmu<C> {
    const INFO: &'static ModelInfo = C::INFO;

    fn variables() -> &'static [Variable] {
        C::VARIABLES
    }

    fn initialize(&mut self, v: &mut Values, t: f64, log: &mut Logger) -> Result {
        let law = C::law(v)?;
        law.check().map_err(Error::refused)?;
        *self = ControllerFmu {
            law: Some(law),
            warned: false,
        };
        self.compute(v, t, log)
    }

    fn update_outputs(&mut self, v: &mut Values, t: f64, log: &mut Logger) -> Result {
        self.compute(v, t, log)
    }

    fn do_step(&mut self, _v: &mut Values, _t: f64, _h: f64, _log: &mut Logger) -> Result {
        // Memoryless: nothing to advance; the outputs answer the inputs when read.
        Ok(())
    }

    const STEP_WRITES_OUTPUTS: bool = false;

    const PROVIDES_DIRECTIONAL_DERIVATIVE: bool = true;

    /// Exact, by one evaluation of the control law with dual numbers (a static map of the
    /// inputs; the layer admits inputs as knowns and outputs as unknowns only).
    fn directional_derivative(
        &self,
        v: &Values,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result {
        let law = self.law()?;
        let layout = C::LAYOUT;
        let (u, n) = Self::inputs(v);
        let mut seeded: Vec<Dual> = u[..n].iter().map(|&x| Dual::new(x, 0.0)).collect();
        for (&vr, &d) in knowns.iter().zip(dv_known) {
            let i = index(&layout.inputs, vr, "an input")?;
            seeded[i].eps += d;
        }
        let mut out = vec![Dual::from(0.0); layout.outputs.len()];
        law.outputs(&seeded, &mut out)
            .map_err(|e| Error::refused(format!("no derivatives: {e}")))?;
        for (o, &vr) in dv_unknown.iter_mut().zip(unknowns) {
            *o = out[index(&layout.outputs, vr, "an output")?].eps;
        }
        Ok(())
    }
}

fn index(range: &Range<u32>, vr: u32, what: &str) -> Result<usize> {
    range
        .contains(&vr)
        .then(|| (vr - range.start) as usize)
        .ok_or_else(|| Error::new(Kind::UnknownVariable, format!("vr {vr} is not {what}")))
}

/// A controller FMU from its table: `controller_fmu! { Name over Law, info INFO, table TABLE,
/// torques [first, ...], law make }` (with `make(&Values) -> Result<Law>`, the law of the
/// table's estimates and gains) gives the layout (the inputs are the rows from `x_E` to the first
/// torque, the outputs the rows from it to the table's end), the [`ControllerTable`], the FMU
/// type and both editions' exports.
#[macro_export]
macro_rules! controller_fmu {
    ($fmu:ident over $law:ty, info $info:ident, table $table:ident,
     torques [$t0:ident $(, $t:ident)*], law $make:path $(,)?) => {
        /// Where the controller role's variables sit in the table.
        const LAYOUT: $crate::controller::Layout = $crate::controller::Layout {
            inputs: Vr::x_E as u32..Vr::$t0 as u32,
            outputs: Vr::$t0 as u32..$table.len() as u32,
            torques: [Vr::$t0 $(, Vr::$t)*].len(),
        };

        /// The FMU's table over the platform's control law.
        #[derive(Debug, Clone, Copy, Default)]
        pub struct Table;

        impl $crate::controller::ControllerTable for Table {
            type Law = $law;
            const INFO: &'static mobman_fmi::ModelInfo = &$info;
            const VARIABLES: &'static [mobman_fmi::Variable] = &$table;
            const LAYOUT: &'static $crate::controller::Layout = &LAYOUT;

            fn law(v: &mobman_fmi::Values) -> mobman_fmi::Result<$law> {
                $make(v)
            }
        }

        /// The FMU.
        pub type $fmu = $crate::controller::ControllerFmu<Table>;

        mobman_fmi2::export_fmu!($fmu);
        mobman_fmi3::export_fmu!($fmu);
    };
}

/// An FMU's [`ModelInfo`] `INFO` (default experiment: 0 to 8 s at 1 ms, the paper's scenario)
/// and its readme `README`: `fmu_info! { "id", "name", "description", include_str!(...) }`.
#[macro_export]
macro_rules! fmu_info {
    ($id:literal, $name:literal, $description:literal, $readme:expr $(,)?) => {
        const INFO: mobman_fmi::ModelInfo = mobman_fmi::ModelInfo {
            model_identifier: $id,
            model_name: $name,
            description: $description,
            default_experiment: (0.0, 8.0, 0.001),
        };

        /// The FMU's readme (equations and use), shipped as its documentation.
        pub const README: &str = $readme;
    };
}
