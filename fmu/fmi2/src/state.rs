//! The FMI 2.0 co-simulation state machine (section 4.2.4): which call is legal in which state.

use serde::{Deserialize, Serialize};

/// States of a co-simulation slave. `StepInProgress` and `StepCanceled` never occur: steps are
/// synchronous (`canRunAsynchronuously="false"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FsmState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl FsmState {
    fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

macro_rules! calls {
    ($($c:ident),* $(,)?) => {
        /// Every instance-level call of the co-simulation API.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Call { $($c),* }

        impl Call {
            /// The `fmi2` function name, for messages.
            pub fn name(self) -> &'static str {
                match self { $(Call::$c => concat!("fmi2", stringify!($c))),* }
            }
        }
    };
}

calls! {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

use FsmState::*;

const fn mask(states: &[FsmState]) -> u8 {
    let mut m = 0;
    let mut i = 0;
    while i < states.len() {
        m |= 1 << (states[i] as u8);
        i += 1;
    }
    m
}

const ANY_BUT_FATAL: u8 = mask(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
]);
const READABLE: u8 = mask(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
]);
const SETTABLE: u8 = mask(&[Instantiated, InitializationMode, StepComplete]);
const STATUS: u8 = mask(&[StepComplete, StepFailed, Terminated]);

impl Call {
    fn mask(self) -> u8 {
        use Call::*;
        match self {
            SetDebugLogging | FreeInstance | Reset => ANY_BUT_FATAL,
            GetFMUstate | SetFMUstate | FreeFMUstate => ANY_BUT_FATAL,
            SerializedFMUstateSize | SerializeFMUstate | DeSerializeFMUstate => ANY_BUT_FATAL,
            SetupExperiment | EnterInitializationMode => mask(&[Instantiated]),
            ExitInitializationMode => mask(&[InitializationMode]),
            Terminate => mask(&[StepComplete, StepFailed]),
            GetReal | GetInteger | GetBoolean | GetString | GetDirectionalDerivative => READABLE,
            SetReal | SetInteger | SetBoolean | SetString => SETTABLE,
            SetRealInputDerivatives => SETTABLE,
            GetRealOutputDerivatives => mask(&[StepComplete, StepFailed, Terminated, Error]),
            DoStep => mask(&[StepComplete]),
            // Only legal in StepInProgress, which a synchronous slave never enters.
            CancelStep => 0,
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
                STATUS
            }
        }
    }

    /// Whether the standard allows this call in `state`.
    pub fn allowed_in(self, state: FsmState) -> bool {
        self.mask() & state.bit() != 0
    }
}
