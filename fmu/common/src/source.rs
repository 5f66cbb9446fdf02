//! The source role: an FMU whose outputs are a pure function of its parameters and time (the
//! trajectory). The table reads what the plan is made of at initialization; the plan itself is
//! rebuilt from that when needed, so an FMU state holds only the inputs, and every output is
//! the plan at the FMU's time (after `DoStep(t, h)`, at `t + h`).

use mobman_fmi::{Error, Logger, Model, ModelInfo, Result, Values, Variable};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::fmt::Debug;

/// What a source FMU states: its table, what a plan is made of and how outputs come from it.
pub trait SourceTable: Debug + Clone + Default + 'static {
    /// What the plan is made of, read from the parameters (kept in FMU states).
    type Inputs: Debug + Clone + Serialize + DeserializeOwned;
    /// The plan (rebuilt from the inputs, never serialized).
    type Plan: Debug + Clone;
    const INFO: &'static ModelInfo;
    const VARIABLES: &'static [Variable];

    /// The inputs from the parameters, or why they are refused.
    fn read(v: &Values) -> Result<Self::Inputs>;
    /// The plan, or why it cannot be made.
    fn plan(inputs: &Self::Inputs) -> Result<Self::Plan>;
    /// The outputs at time `t`.
    fn write(plan: &Self::Plan, v: &mut Values, t: f64);
}

/// A source FMU: `T`'s table over its plan.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct SourceFmu<T: SourceTable> {
    inputs: Option<T::Inputs>,
    #[serde(skip)]
    plan: Option<T::Plan>,
}

impl<T: SourceTable> Default for SourceFmu<T> {
    fn default() -> Self {
        SourceFmu {
            inputs: None,
            plan: None,
        }
    }
}

impl<T: SourceTable> SourceFmu<T> {
    fn write_outputs(&mut self, v: &mut Values, t: f64) -> Result {
        if self.plan.is_none() {
            let inputs = self
                .inputs
                .as_ref()
                .ok_or_else(|| Error::failed("the plan is not initialized"))?;
            self.plan = Some(T::plan(inputs)?);
        }
        T::write(self.plan.as_ref().expect("made above"), v, t);
        Ok(())
    }
}

impl<T: SourceTable> Model for SourceFmu<T> {
    const INFO: &'static ModelInfo = T::INFO;

    fn variables() -> &'static [Variable] {
        T::VARIABLES
    }

    fn initialize(&mut self, v: &mut Values, t: f64, _: &mut Logger) -> Result {
        *self = SourceFmu {
            inputs: Some(T::read(v)?),
            plan: None,
        };
        self.write_outputs(v, t)
    }

    fn update_outputs(&mut self, v: &mut Values, t: f64, _: &mut Logger) -> Result {
        self.write_outputs(v, t)
    }

    fn do_step(&mut self, v: &mut Values, t: f64, h: f64, _: &mut Logger) -> Result {
        self.write_outputs(v, t + h)
    }
}
