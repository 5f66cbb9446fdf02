//! A Model Exchange plant's map `[states, inputs] -> [derivatives, outputs]` seen from its value
//! references: which argument a known is, which result an unknown is, and the exact directional
//! derivative from one evaluation of the model's generic map with dual numbers. The derivatives
//! themselves come from the model; this only places seeds and picks results.

use mobman_fmi::{Error, Kind, Result};
use mobman_model::math::Dual;
use std::ops::Range;

/// Where the plant map's arguments and results sit among the value references.
#[derive(Debug, Clone)]
pub struct PlantMap {
    /// The continuous states, in the order of the map's state argument (and of `der(...)`).
    pub states: &'static [u32],
    /// The inputs, contiguous, in the order of the map's input argument.
    pub inputs: Range<u32>,
    /// The `der(...)` rows, contiguous, in the states' order.
    pub derivatives: Range<u32>,
    /// The outputs, contiguous, in the order the map returns them after the derivatives.
    pub outputs: Range<u32>,
}

impl PlantMap {
    /// The argument a known is: a state, then an input.
    fn known_index(&self, vr: u32) -> Option<usize> {
        let n = self.states.len();
        self.states.iter().position(|&s| s == vr).or_else(|| {
            self.inputs
                .contains(&vr)
                .then(|| n + (vr - self.inputs.start) as usize)
        })
    }

    /// The result an unknown is: a derivative, then an output.
    fn unknown_index(&self, vr: u32) -> Option<usize> {
        let n = self.derivatives.len();
        if self.derivatives.contains(&vr) {
            Some((vr - self.derivatives.start) as usize)
        } else {
            self.outputs
                .contains(&vr)
                .then(|| n + (vr - self.outputs.start) as usize)
        }
    }

    /// `dv_unknown = J dv_known` at `(state, input)`, exact: the knowns' seeds on the map's
    /// arguments, one evaluation of `map` (states, inputs -> derivatives then outputs) with dual
    /// numbers, the unknowns' rows of the result.
    #[allow(clippy::too_many_arguments)]
    pub fn directional_derivative<E: std::fmt::Display>(
        &self,
        state: &[f64],
        input: &[f64],
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        dv_unknown: &mut [f64],
        map: impl Fn(&[Dual], &[Dual]) -> std::result::Result<Vec<Dual>, E>,
    ) -> Result {
        let mut seed = vec![0.0; state.len() + input.len()];
        for (&vr, &d) in knowns.iter().zip(dv_known) {
            let i = self.known_index(vr).ok_or_else(|| {
                Error::new(
                    Kind::UnknownVariable,
                    format!("vr {vr} is not a state or input"),
                )
            })?;
            seed[i] += d;
        }
        let x: Vec<Dual> = state
            .iter()
            .chain(input)
            .zip(&seed)
            .map(|(&x, &v)| Dual::new(x, v))
            .collect();
        let (xs, us) = x.split_at(state.len());
        let jv = map(xs, us)
            .map_err(|e| Error::refused(format!("the derivatives cannot be computed: {e}")))?;
        for (o, &vr) in dv_unknown.iter_mut().zip(unknowns) {
            let i = self.unknown_index(vr).ok_or_else(|| {
                Error::new(
                    Kind::UnknownVariable,
                    format!("vr {vr} is not an output or derivative"),
                )
            })?;
            *o = jv[i].eps;
        }
        Ok(())
    }
}
