//! The FMI 2.0 state machines: Co-Simulation (section 4.2.4) and Model Exchange (section
//! 3.2.3), which call is legal in which state for each interface type (the states are the
//! core's, shared with FMI 3.0).

use crate::sys::fmi2Status::{self, *};
use mobman_fmi::edition::{Args, Edition};
use mobman_fmi::logger::Category;
use mobman_fmi::state::{mask, FsmState, ANY_BUT_FATAL};
use mobman_fmi::Model;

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

const READABLE: u16 = mask(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
]);
const SETTABLE: u16 = mask(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
]);
const STATUS: u16 = mask(&[StepComplete, StepFailed, Terminated]);
/// Model Exchange's reads of the continuous-time quantities (FMI 2.0 section 3.2.3).
const ME_READABLE: u16 = mask(&[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
]);

impl Edition for Call {
    const EDITION: u8 = 2;
    type Status = fmi2Status;
    const STATUSES: [fmi2Status; 5] = [fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal];
    const CATEGORIES: &'static [Category] = mobman_fmi::log_categories!(
        "fmi2",
        "Discarded steps",
        (
            "logStatusPending",
            "Pending asynchronous steps (never used: steps are synchronous)"
        ),
    );
    const RULES: [&'static str; 2] = [
        "FMI 2.0 Co-Simulation, section 4.2.4",
        "FMI 2.0 Model Exchange, section 3.2.3",
    ];
    const STATE_NAMES: &'static str =
        "Instantiated|InitializationMode|StepComplete|StepFailed|Terminated|Error|Fatal|EventMode|ContinuousTimeMode";
    const ARGS: Args = Args::named(["fmuGUID", "vr", "value", "x", "nx", "ni"]);
    const TIME_HAS_VR: bool = false;

    fn token<M: Model>() -> String {
        crate::xml::guid::<M>()
    }

    fn co_simulation_only(self) -> bool {
        use Call::*;
        matches!(
            self,
            SetRealInputDerivatives
                | GetRealOutputDerivatives
                | DoStep
                | CancelStep
                | GetStatus
                | GetRealStatus
                | GetIntegerStatus
                | GetBooleanStatus
                | GetStringStatus
        )
    }

    fn model_exchange_only(self) -> bool {
        use Call::*;
        matches!(
            self,
            EnterEventMode
                | NewDiscreteStates
                | EnterContinuousTimeMode
                | CompletedIntegratorStep
                | SetTime
                | SetContinuousStates
                | GetDerivatives
                | GetEventIndicators
                | GetContinuousStates
                | GetNominalsOfContinuousStates
        )
    }

    fn mask(self) -> u16 {
        use Call::*;
        match self {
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
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
                STATUS
            }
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
}
