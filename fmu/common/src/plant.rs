//! The plant role: what a plant is for FMI, written once for every platform. A platform gives
//! its physics (`mobman_model::plant::PlantDynamics`: parameters, state, the held-torque step,
//! the outputs, the map of states and torques for any scalar) and its table ([`PlantTable`]);
//! [`PlantFmu`] is then a Co-Simulation and Model Exchange FMU with exact directional
//! derivatives.

use crate::plant_map::PlantMap;
use crate::step;
use crate::TableParams;
use mobman_fmi::{Error, Logger, Model, ModelInfo, Result, Values, Variable};
use mobman_model::dynamics::DynamicsError;
use mobman_model::math::Dual;
use mobman_model::plant::PlantDynamics;
use serde::{Deserialize, Serialize};
use std::fmt::Debug;

/// The dependency of a state's own output on the state (the row whose value reference is `vr`
/// in the layout's `states`; a value reference that is not a state is a compile-time error).
pub const fn on_state(states: &'static [u32], vr: u32) -> mobman_fmi::Deps {
    let mut i = 0;
    while i < states.len() {
        if states[i] == vr {
            return mobman_fmi::Deps::On(std::slice::from_ref(&states[i]));
        }
        i += 1;
    }
    panic!("the row is not a state of the layout")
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
    /// `max_step`, the largest internal substep.
    pub max_step: u32,
    /// The states, the torques, the `der(...)` rows and the outputs.
    pub map: PlantMap,
}

/// A plant FMU's own part: its table and where the role's variables sit in it, over the
/// platform's physics (`mobman_model::plant::PlantDynamics`).
pub trait PlantTable: Debug + Clone + Default + 'static {
    type Dynamics: PlantDynamics<Params: TableParams>;
    const INFO: &'static ModelInfo;
    const VARIABLES: &'static [Variable];
    const LAYOUT: &'static Layout;
}

type Dynamics<P> = <P as PlantTable>::Dynamics;

/// A plant FMU of table `P`: its true parameters, its state and its substep.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct PlantFmu<P: PlantTable> {
    params: <Dynamics<P> as PlantDynamics>::Params,
    state: <Dynamics<P> as PlantDynamics>::State,
    max_step: f64,
}

impl<P: PlantTable> PlantFmu<P> {
    /// The inputs (torques), held over the step.
    fn torques(v: &Values) -> ([f64; MAX_INPUTS], usize) {
        let inputs = &P::LAYOUT.map.inputs;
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
        let outputs = &P::LAYOUT.map.outputs;
        let mut out = [0.0; MAX_OUTPUTS];
        let out = &mut out[..outputs.len()];
        Dynamics::<P>::outputs(&self.state, &self.params, out);
        if !out.iter().all(|x| x.is_finite()) {
            return Err(Error::failed(format!(
                "the {}'s outputs overflow (the torques drove the rates beyond f64's range)",
                Dynamics::<P>::WHAT
            )));
        }
        v.set_reals(outputs.start, out);
        Ok(())
    }

    fn state_vector(&self) -> ([f64; MAX_STATES], usize) {
        let mut x = [0.0; MAX_STATES];
        Dynamics::<P>::to_states(&self.state, &mut x[..Dynamics::<P>::N_STATES]);
        (x, Dynamics::<P>::N_STATES)
    }
}

impl<P: PlantTable> Model for PlantFmu<P> {
    const INFO: &'static ModelInfo = P::INFO;

    fn variables() -> &'static [Variable] {
        P::VARIABLES
    }

    fn initialize(&mut self, v: &mut Values, _t: f64, _log: &mut Logger) -> Result {
        let layout = P::LAYOUT;
        let params = TableParams::read(v)?;
        let max_step = step::max_step(v, layout.max_step)?;
        let q: Vec<f64> = (0..Dynamics::<P>::N_Q)
            .map(|i| v.real(layout.start + i as u32))
            .collect();
        *self = PlantFmu {
            params,
            state: Dynamics::<P>::at_rest(&q),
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
        self.state =
            Dynamics::<P>::advance_held(&self.state, h, self.max_step, &tau[..m], &self.params)
                .map_err(|e| step::step_error(e, Dynamics::<P>::WHAT, h, &tau[..m]))?;
        self.write_outputs(v)
    }

    const N_STATES: usize = Dynamics::<P>::N_STATES;

    fn states(&self, x: &mut [f64]) {
        Dynamics::<P>::to_states(&self.state, x);
    }

    fn set_states(&mut self, x: &[f64]) -> Result {
        self.state = Dynamics::<P>::from_states(x);
        Ok(())
    }

    fn derivatives(&self, v: &Values, dx: &mut [f64]) -> Result {
        let (x, n) = self.state_vector();
        let mut out = [0.0; MAX_OUTPUTS];
        let out = &mut out[..P::LAYOUT.map.outputs.len()];
        let (tau, m) = Self::torques(v);
        Dynamics::<P>::evaluate(&x[..n], &tau[..m], &self.params, dx, out)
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
        let map = &P::LAYOUT.map;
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
                Dynamics::<P>::evaluate(x, u, &self.params, der, out)?;
                Ok::<_, DynamicsError>(jv)
            },
        )
    }
}

/// A plant FMU from its table: the layout (`Vr` names of the table's rows), the [`PlantTable`]
/// over the platform's physics, the FMU type and both editions' exports.
///
/// ```ignore
/// mobman_fmu_common::plant_fmu! {
///     Plant over mobman_model::plant::DiffDrive, info INFO, table TABLE, states STATES,
///     start x_F_start, max_step max_step, inputs tau_l..=tau_2,
///     derivatives der_x_F..=der_theta_2_dot, outputs x_E..=constraint_residual
/// }
/// ```
#[macro_export]
macro_rules! plant_fmu {
    ($fmu:ident over $dynamics:ty, info $info:ident, table $table:ident, states $states:ident,
     start $start:ident, max_step $max_step:ident, inputs $i0:ident..=$i1:ident,
     derivatives $d0:ident..=$d1:ident, outputs $o0:ident..=$o1:ident $(,)?) => {
        /// The FMU's layout: its states (in the order of the `der(...)` rows), torques,
        /// derivatives and outputs.
        const LAYOUT: $crate::plant::Layout = $crate::plant::Layout {
            start: Vr::$start as u32,
            max_step: Vr::$max_step as u32,
            map: $crate::plant_map::PlantMap {
                states: $states,
                inputs: Vr::$i0 as u32..Vr::$i1 as u32 + 1,
                derivatives: Vr::$d0 as u32..Vr::$d1 as u32 + 1,
                outputs: Vr::$o0 as u32..Vr::$o1 as u32 + 1,
            },
        };

        /// The FMU's table over the platform's physics.
        #[derive(Debug, Clone, Copy, Default)]
        pub struct Table;

        impl $crate::plant::PlantTable for Table {
            type Dynamics = $dynamics;
            const INFO: &'static mobman_fmi::ModelInfo = &$info;
            const VARIABLES: &'static [mobman_fmi::Variable] = &$table;
            const LAYOUT: &'static $crate::plant::Layout = &LAYOUT;
        }

        /// The FMU.
        pub type $fmu = $crate::plant::PlantFmu<Table>;

        mobman_fmi2::export_fmu!($fmu);
        mobman_fmi3::export_fmu!($fmu);
    };
}
