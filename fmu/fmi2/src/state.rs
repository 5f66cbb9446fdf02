//! The FMI 2.0 state machines: Co-Simulation (section 4.2.4) and Model Exchange (section
//! 3.2.3), which call is legal in which state for each interface type (the states are the
//! core's, shared with FMI 3.0).

use crate::sys::fmi2Status::{self, *};
use mobman_fmi::state::{mask, FsmState, ANY_BUT_FATAL, ME_READABLE, READABLE, SETTABLE};

mobman_fmi::calls! { "fmi2";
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
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
}

use FsmState::*;

const STATUS: u16 = mask(&[StepComplete, StepFailed, Terminated]);

mobman_fmi::edition! {
    Call: edition 2, status fmi2Status [fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal],
    categories ("fmi2", "Discarded steps", ("logStatusPending", "Pending asynchronous steps (never used: steps are synchronous)")),
    rules ["FMI 2.0 Co-Simulation, section 4.2.4", "FMI 2.0 Model Exchange, section 3.2.3"],
    states "Instantiated|InitializationMode|StepComplete|StepFailed|Terminated|Error|Fatal|EventMode|ContinuousTimeMode",
    args ["fmuGUID", "vr", "value", "x", "nx", "ni"],
    time_has_vr false, token crate::token::guid,
    co_simulation_only [
        SetRealInputDerivatives, GetRealOutputDerivatives, DoStep, CancelStep, GetStatus,
        GetRealStatus, GetIntegerStatus, GetBooleanStatus, GetStringStatus
    ],
    model_exchange_only [
        EnterEventMode, NewDiscreteStates, EnterContinuousTimeMode, CompletedIntegratorStep,
        SetTime, SetContinuousStates, GetDerivatives, GetEventIndicators, GetContinuousStates,
        GetNominalsOfContinuousStates
    ],
    mask allowed_states,
}

/// Which call the standard allows in which state (of both interfaces together).
const fn allowed_states(call: Call) -> u16 {
    use Call::*;
    match call {
        SetDebugLogging | FreeInstance | Reset => ANY_BUT_FATAL,
        GetFMUstate | SetFMUstate | FreeFMUstate => ANY_BUT_FATAL,
        SerializedFMUstateSize | SerializeFMUstate | DeSerializeFMUstate => ANY_BUT_FATAL,
        SetupExperiment | EnterInitializationMode => mask(&[Instantiated]),
        ExitInitializationMode => mask(&[InitializationMode]),
        Terminate => mask(&[StepComplete, StepFailed, EventMode, ContinuousTimeMode]),
        GetReal | GetInteger | GetBoolean | GetString | GetDirectionalDerivative => READABLE,
        SetReal | SetRealInputDerivatives => SETTABLE,
        // Model Exchange sets only Reals in Continuous-Time Mode.
        SetInteger | SetBoolean | SetString => SETTABLE & !ContinuousTimeMode.bit(),
        GetRealOutputDerivatives => mask(&[StepComplete, StepFailed, Terminated, Error]),
        DoStep => mask(&[StepComplete]),
        // Only legal in StepInProgress, which a synchronous slave never enters.
        CancelStep => 0,
        GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => STATUS,
        EnterEventMode | CompletedIntegratorStep | SetContinuousStates => {
            mask(&[ContinuousTimeMode])
        }
        NewDiscreteStates | EnterContinuousTimeMode => mask(&[EventMode]),
        SetTime => mask(&[EventMode, ContinuousTimeMode]),
        GetDerivatives | GetEventIndicators | GetContinuousStates => ME_READABLE,
        GetNominalsOfContinuousStates => mask(&[
            Instantiated,
            EventMode,
            ContinuousTimeMode,
            Terminated,
            Error,
        ]),
    }
}
