//! The plant role: what a plant is for FMI, written once for every platform. A platform gives
//! its model ([`PlantModel`]: parameters, state, the held-torque step, the outputs, the map of
//! states and torques for any scalar) and its table; [`PlantFmu`] is then a Co-Simulation and
//! Model Exchange FMU with exact directional derivatives.

use crate::plant_map::PlantMap;
use crate::step;
use mobman_fmi::{Error, Logger, Model, ModelInfo, Result, Values, Variable};
use mobman_model::dynamics::DynamicsError;
use mobman_model::math::{Dual, Real};
use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};
use std::fmt::Debug;

/// What a plant model's step and map return.
pub type StepResult<T> = std::result::Result<T, DynamicsError>;

/// A slice as the array the model's fixed-size functions take (the adapter passes exactly
/// `N_STATES` states and 4 torques).
pub fn slice_array<T, const N: usize>(x: &[T]) -> &[T; N] {
    x.try_into().expect("the plant map's argument length")
}

/// The most states a plant may have (stack buffers of the adapter).
pub const MAX_STATES: usize = 16;
/// The most outputs a plant may have.
pub const MAX_OUTPUTS: usize = 32;
/// The most inputs a plant may have.
pub const MAX_INPUTS: usize = 8;

/// Where the plant role's variables sit in a plant's table. The state layout is stated once,
/// here: the Model Exchange state vector, the `der(...)` rows and the derivative map all follow
/// `map.states`.
#[derive(Debug, Clone)]
pub struct Layout {
    /// The first of the start parameters, one per configuration coordinate, in the state's order.
    pub start: u32,
    /// The number of configuration coordinates (the rest of the states are rates, at rest 0).
    pub n_q: usize,
    /// `max_step`, the largest internal substep.
    pub max_step: u32,
    /// The states, the torques, the `der(...)` rows and the outputs.
    pub map: PlantMap,
}

/// A platform's plant as the plant role needs it.
pub trait PlantModel: Debug + Clone + Default + 'static {
    /// The true parameters.
    type Params: Debug + Clone + Copy + Default + Serialize + DeserializeOwned;
    /// The continuous state.
    type State: Debug + Clone + Copy + Default + Serialize + DeserializeOwned;
    /// What messages call it (`"plant"`, `"car plant"`).
    const WHAT: &'static str;
    /// The number of continuous states.
    const N_STATES: usize;

    fn info() -> &'static ModelInfo;
    fn variables() -> &'static [Variable];
    fn layout() -> &'static Layout;

    /// The parameters of the table, validated.
    fn params(v: &Values) -> Result<Self::Params>;
    /// The state at rest in configuration `q`.
    fn at_rest(q: &[f64]) -> Self::State;
    /// The state as the Model Exchange state vector, and back.
    fn to_states(s: &Self::State, x: &mut [f64]);
    fn from_states(x: &[f64]) -> Self::State;
    /// One communication step of `h` under the inputs `tau` held, in substeps of at most
    /// `max_step`.
    fn advance(
        s: &Self::State,
        h: f64,
        max_step: f64,
        tau: &[f64],
        p: &Self::Params,
    ) -> StepResult<Self::State>;
    /// Every output, in the table's order, into `out`.
    fn outputs(s: &Self::State, p: &Self::Params, out: &mut [f64]);
    /// The map of the states `x` and torques `tau` to the state derivatives `der` and the
    /// outputs `out`, for any scalar (dual numbers give its exact derivatives).
    fn evaluate<T: Real>(
        x: &[T],
        tau: &[T],
        p: &Self::Params,
        der: &mut [T],
        out: &mut [T],
    ) -> StepResult<()>;
}

/// A plant FMU of platform `P`: its true parameters, its state and its substep.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct PlantFmu<P: PlantModel> {
    params: P::Params,
    state: P::State,
    max_step: f64,
}

impl<P: PlantModel> PlantFmu<P> {
    /// The inputs (torques), held over the step.
    fn torques(v: &Values) -> ([f64; MAX_INPUTS], usize) {
        let inputs = &P::layout().map.inputs;
        let mut tau = [0.0; MAX_INPUTS];
        for (i, vr) in inputs.clone().enumerate() {
            tau[i] = v.real(vr);
        }
        (tau, inputs.len())
    }

    /// Writes the outputs of the current state; outputs that overflow (torques far beyond the
    /// physical, integrated without error control) are a failed step, never a NaN handed to
    /// the importer.
    fn write_outputs(&self, v: &mut Values) -> Result {
        let outputs = &P::layout().map.outputs;
        let mut out = [0.0; MAX_OUTPUTS];
        let out = &mut out[..outputs.len()];
        P::outputs(&self.state, &self.params, out);
        if !out.iter().all(|x| x.is_finite()) {
            return Err(Error::failed(format!(
                "the {}'s outputs overflow (the torques drove the rates beyond f64's range)",
                P::WHAT
            )));
        }
        v.set_reals(outputs.start, out);
        Ok(())
    }

    fn state_vector(&self) -> ([f64; MAX_STATES], usize) {
        let mut x = [0.0; MAX_STATES];
        P::to_states(&self.state, &mut x[..P::N_STATES]);
        (x, P::N_STATES)
    }
}

impl<P: PlantModel> Model for PlantFmu<P> {
    fn info() -> &'static ModelInfo {
        P::info()
    }

    fn variables() -> &'static [Variable] {
        P::variables()
    }

    fn initialize(&mut self, v: &mut Values, _t: f64, _log: &mut Logger) -> Result {
        let layout = P::layout();
        let params = P::params(v)?;
        let max_step = step::max_step(v, layout.max_step)?;
        let q: Vec<f64> = (0..layout.n_q)
            .map(|i| v.real(layout.start + i as u32))
            .collect();
        *self = PlantFmu {
            params,
            state: P::at_rest(&q),
            max_step,
        };
        self.write_outputs(v)
    }

    fn update_outputs(&mut self, v: &mut Values, _t: f64, _log: &mut Logger) -> Result {
        // No output depends on the torques; the states may have been set (Model Exchange).
        self.write_outputs(v)
    }

    fn do_step(&mut self, v: &mut Values, _t: f64, h: f64, _log: &mut Logger) -> Result {
        let (tau, m) = Self::torques(v);
        self.state = P::advance(&self.state, h, self.max_step, &tau[..m], &self.params)
            .map_err(|e| step::step_error(e, P::WHAT, h, &tau[..m]))?;
        self.write_outputs(v)
    }

    const N_STATES: usize = P::N_STATES;

    fn states(&self, x: &mut [f64]) {
        P::to_states(&self.state, x);
    }

    fn set_states(&mut self, x: &[f64]) -> Result {
        self.state = P::from_states(x);
        Ok(())
    }

    fn derivatives(&self, v: &Values, dx: &mut [f64]) -> Result {
        let (x, n) = self.state_vector();
        let mut out = [0.0; MAX_OUTPUTS];
        let out = &mut out[..P::layout().map.outputs.len()];
        let (tau, m) = Self::torques(v);
        P::evaluate(&x[..n], &tau[..m], &self.params, dx, out)
            .map_err(|e| Error::refused(format!("the derivatives cannot be computed: {e}")))
    }

    const PROVIDES_DIRECTIONAL_DERIVATIVE: bool = true;

    /// Exact, by one evaluation of the plant map with dual numbers (forward mode).
    fn directional_derivative(
        &self,
        v: &Values,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
    ) -> Result {
        let (x, n) = self.state_vector();
        let (tau, m) = Self::torques(v);
        let map = &P::layout().map;
        map.directional_derivative(
            &x[..n],
            &tau[..m],
            unknowns,
            knowns,
            dv_known,
            dv_unknown,
            |x, u| {
                let mut jv = vec![Dual::from(0.0); n + map.outputs.len()];
                let (der, out) = jv.split_at_mut(n);
                P::evaluate(x, u, &self.params, der, out)?;
                Ok::<_, DynamicsError>(jv)
            },
        )
    }
}
