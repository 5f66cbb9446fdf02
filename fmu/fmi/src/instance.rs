//! One FMU instance: the state machine, the values, the model and the importer's logger.

use crate::edition::Edition;
use crate::logger::Logger;
use crate::model::{Model, Values};
use crate::state::{FsmState, Interface};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Everything an FMU state (`fmi2GetFMUstate`, `fmi3GetFMUState`, serialization) captures.
#[derive(Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct Core<M: Model> {
    pub interface: Interface,
    pub state: FsmState,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub values: Values,
    pub model: M,
    /// Inputs changed since the outputs were last computed (direct feedthrough).
    pub stale: bool,
}

impl<M: Model> Core<M> {
    /// The state right after instantiation: every start value.
    pub fn new(interface: Interface) -> Self {
        Core {
            interface,
            state: FsmState::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            values: Values::start(M::variables()),
            model: M::default(),
            stale: true,
        }
    }
}

impl<M: Model> Default for Core<M> {
    fn default() -> Self {
        Self::new(Interface::CoSimulation)
    }
}

/// A tag at the start of every instance and FMU-state allocation, so that a pointer of another
/// FMU, of another kind or of the other edition (FMI 2.0 and 3.0 live in one library) is
/// refused rather than misread. A constant of the model and the edition: no call hashes.
pub fn tag<M: Model, E: Edition>() -> u64 {
    const { fnv(M::INFO.model_identifier, E::EDITION) }
}

/// FNV-1a of `id` and the edition.
const fn fnv(id: &str, edition: u8) -> u64 {
    let bytes = id.as_bytes();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut i = 0;
    while i <= bytes.len() {
        let b = if i < bytes.len() { bytes[i] } else { edition };
        h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        i += 1;
    }
    h
}

/// An instance as handed to the importer (`fmi2Component`, `fmi3Instance`).
#[repr(C)]
pub struct Instance<M: Model> {
    /// [`tag`], first so that it can be read before trusting the rest.
    pub tag: u64,
    pub name: String,
    pub log: Logger,
    /// Decoded `fmuResourceLocation`, when one was given.
    pub resource_dir: Option<PathBuf>,
    pub core: Core<M>,
    /// The message of the call that put the instance in the Error state (while it is there),
    /// which every refusal there names.
    pub error: Option<String>,
}

/// An FMU state handed to the importer (`fmi2FMUstate`, `fmi3FMUState`).
#[repr(C)]
pub struct StateBox<M: Model> {
    pub tag: u64,
    pub core: Core<M>,
}
