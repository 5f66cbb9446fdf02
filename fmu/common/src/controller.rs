//! The controller role: what a controller is for FMI, written once for every platform. A
//! platform gives its control law ([`ControlLaw`]: the law from the table's estimates and gains,
//! its outputs for any scalar, its warning near a singularity) and its table;
//! [`ControllerFmu`] is then a Co-Simulation FMU with direct feedthrough and exact directional
//! derivatives.

use mobman_fmi::{Error, Kind, Logger, Model, ModelInfo, Result, Values, Variable};
use mobman_model::math::{Dual, Real};
use serde::de::DeserializeOwned;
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

/// A platform's control law as the controller role needs it.
pub trait ControlLaw: Debug + Clone + Default + 'static {
    /// The law with its estimates and gains (the FMU's state).
    type Law: Debug + Clone + Copy + Serialize + DeserializeOwned;
    /// What messages call it (`"controller"`, `"car controller"`).
    const WHAT: &'static str;

    fn info() -> &'static ModelInfo;
    fn variables() -> &'static [Variable];
    fn layout() -> &'static Layout;

    /// The law of the table's estimates and gains, validated.
    fn law(v: &Values) -> Result<Self::Law>;
    /// The outputs at the inputs `u`, in the table's order, into `out`, for any scalar (dual
    /// numbers give the exact derivatives); `true` when the arm is near its singularity.
    fn outputs<T: Real>(law: &Self::Law, u: &[T], out: &mut [T]) -> Result<bool>;
    /// What the warning near the singularity says, at `t`, inputs `u` and outputs `out`.
    fn warning(law: &Self::Law, u: &[f64], out: &[f64], t: f64) -> String;
}

/// A controller FMU of law `C`: the law once initialized, and whether it has warned.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct ControllerFmu<C: ControlLaw> {
    law: Option<C::Law>,
    warned: bool,
}

impl<C: ControlLaw> Default for ControllerFmu<C> {
    fn default() -> Self {
        ControllerFmu {
            law: None,
            warned: false,
        }
    }
}

impl<C: ControlLaw> ControllerFmu<C> {
    fn law(&self) -> Result<C::Law> {
        self.law
            .ok_or_else(|| Error::failed(format!("the {} is not initialized", C::WHAT)))
    }

    fn inputs(v: &Values) -> ([f64; MAX_INPUTS], usize) {
        let inputs = &C::layout().inputs;
        let mut u = [0.0; MAX_INPUTS];
        for (i, vr) in inputs.clone().enumerate() {
            u[i] = v.real(vr);
        }
        (u, inputs.len())
    }

    fn compute(&mut self, v: &mut Values, t: f64, log: &mut Logger) -> Result {
        let law = self.law()?;
        let (u, n) = Self::inputs(v);
        let outputs = &C::layout().outputs;
        let mut out = [0.0; MAX_OUTPUTS];
        let out = &mut out[..outputs.len()];
        let near_singular =
            C::outputs(&law, &u[..n], out).map_err(|e| e.context(format!("t = {t}")))?;
        if near_singular && !self.warned {
            self.warned = true;
            log.warning(&C::warning(&law, &u[..n], out, t));
        }
        let tau = &out[..C::layout().torques];
        if !tau.iter().all(|x| x.is_finite()) {
            return Err(Error::refused(format!(
                "the torques are not finite at t = {t}: {tau:?}"
            )));
        }
        v.set_reals(outputs.start, out);
        Ok(())
    }
}

impl<C: ControlLaw> Model for ControllerFmu<C> {
    fn info() -> &'static ModelInfo {
        C::info()
    }

    fn variables() -> &'static [Variable] {
        C::variables()
    }

    fn initialize(&mut self, v: &mut Values, t: f64, log: &mut Logger) -> Result {
        *self = ControllerFmu {
            law: Some(C::law(v)?),
            warned: false,
        };
        self.compute(v, t, log)
    }

    fn update_outputs(&mut self, v: &mut Values, t: f64, log: &mut Logger) -> Result {
        self.compute(v, t, log)
    }

    fn do_step(&mut self, _v: &mut Values, _t: f64, _h: f64, _log: &mut Logger) -> Result {
        // Memoryless: the outputs already answer the inputs held since t.
        Ok(())
    }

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
        let layout = C::layout();
        let (u, n) = Self::inputs(v);
        let mut seeded: Vec<Dual> = u[..n].iter().map(|&x| Dual::new(x, 0.0)).collect();
        for (&vr, &d) in knowns.iter().zip(dv_known) {
            let i = index(&layout.inputs, vr, "an input")?;
            seeded[i].eps += d;
        }
        let mut out = vec![Dual::from(0.0); layout.outputs.len()];
        C::outputs(&law, &seeded, &mut out).map_err(|e| e.context("no derivatives"))?;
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
