//! The states an instance can be in, both standards' together (each front-end's table in
//! [`crate::edition::Edition`] says which call is legal in which); the concepts are shared: FMI 3.0's Step Mode is FMI 2.0's `StepComplete`,
//! FMI 3.0's Step Discarded is FMI 2.0's `StepFailed`.

use serde::{Deserialize, Serialize};

/// The interface an instance was made for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

/// States of an instance: Co-Simulation's step states (`StepInProgress` never occurs: steps
/// are synchronous), Model Exchange's `EventMode` and `ContinuousTimeMode`, and those both
/// share.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FsmState {
    Instantiated,
    InitializationMode,
    /// FMI 2.0 `StepComplete`, FMI 3.0 Step Mode.
    StepComplete,
    /// FMI 2.0 `StepFailed`, FMI 3.0 Step Discarded.
    StepFailed,
    Terminated,
    Error,
    Fatal,
    EventMode,
    ContinuousTimeMode,
}

impl FsmState {
    /// This state's bit in a front-end's masks.
    pub const fn bit(self) -> u16 {
        1 << (self as u16)
    }
}

/// The states in `states` as a mask of [`FsmState::bit`]s.
pub const fn mask(states: &[FsmState]) -> u16 {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= states[i].bit();
        i += 1;
    }
    m
}

/// Every state but Fatal, where only freeing the instance is left.
pub const ANY_BUT_FATAL: u16 = !FsmState::Fatal.bit();

// What both standards' tables agree on.
use FsmState::*;

/// The getters: every state after instantiation (Error too, for diagnosis).
pub const READABLE: u16 = mask(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
]);
/// The setters of reals: parameters before initialization ends, inputs in Step, Event and
/// Continuous-Time Mode (which variable may be set when is the table's `settable_in`).
pub const SETTABLE: u16 = mask(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
]);
/// Model Exchange's reads of the continuous-time quantities.
pub const ME_READABLE: u16 = mask(&[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
]);
