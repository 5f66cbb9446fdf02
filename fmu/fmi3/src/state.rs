//! The FMI 3.0 state machines of Co-Simulation (section 4.2) and Model Exchange (section 3.2):
//! which call is legal in which state for each interface type. The states are the core's,
//! shared with FMI 2.0 (Step Mode is `StepComplete`, Step Discarded is `StepFailed`). Event
//! Mode in Co-Simulation, Configuration Mode, Intermediate Update Mode and Clock Activation
//! Mode are never entered: instantiation refuses `eventModeUsed`, the FMUs have no structural
//! parameters, no intermediate updates and no clocks.

use crate::sys::fmi3Status::{self, *};
use mobman_fmi::edition::{Args, Edition};
use mobman_fmi::logger::Category;
use mobman_fmi::state::{mask, FsmState, ANY_BUT_FATAL};
use mobman_fmi::Model;

mobman_fmi::calls! { "fmi3";
    SetDebugLogging,
    EnterInitializationMode,
    ExitInitializationMode,
    EnterEventMode,
    Terminate,
    Reset,
    GetFloat32,
    GetFloat64,
    GetInt8,
    GetUInt8,
    GetInt16,
    GetUInt16,
    GetInt32,
    GetUInt32,
    GetInt64,
    GetUInt64,
    GetBoolean,
    GetString,
    GetBinary,
    GetClock,
    SetFloat32,
    SetFloat64,
    SetInt8,
    SetUInt8,
    SetInt16,
    SetUInt16,
    SetInt32,
    SetUInt32,
    SetInt64,
    SetUInt64,
    SetBoolean,
    SetString,
    SetBinary,
    SetClock,
    GetNumberOfVariableDependencies,
    GetVariableDependencies,
    GetFMUState,
    SetFMUState,
    FreeFMUState,
    SerializedFMUStateSize,
    SerializeFMUState,
    DeserializeFMUState,
    GetDirectionalDerivative,
    GetAdjointDerivative,
    EnterConfigurationMode,
    ExitConfigurationMode,
    GetIntervalDecimal,
    GetIntervalFraction,
    GetShiftDecimal,
    GetShiftFraction,
    SetIntervalDecimal,
    SetIntervalFraction,
    SetShiftDecimal,
    SetShiftFraction,
    EvaluateDiscreteStates,
    UpdateDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    GetContinuousStateDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
    GetNumberOfEventIndicators,
    GetNumberOfContinuousStates,
    EnterStepMode,
    GetOutputDerivatives,
    DoStep,
    ActivateModelPartition,
}

use FsmState::*;

/// `fmi3Get{VariableType}`: every state after instantiation (Error too, for diagnosis).
const READABLE: u16 = mask(&[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
]);
/// `fmi3SetFloat64`: parameters before initialization ends, inputs in Step, Event and
/// Continuous-Time Mode (which variable may be set when is the table's `settable_in`).
const SETTABLE_FLOAT: u16 = mask(&[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
]);
/// The other types: not in Continuous-Time Mode (they are discrete).
const SETTABLE_OTHER: u16 = mask(&[Instantiated, InitializationMode, StepComplete, EventMode]);
/// Model Exchange's continuous-time quantities.
const ME_READABLE: u16 = mask(&[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
]);
const PARTIALS: u16 = mask(&[
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
    Terminated,
]);

impl Edition for Call {
    const EDITION: u8 = 3;
    type Status = fmi3Status;
    const STATUSES: [fmi3Status; 5] = [fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal];
    const CATEGORIES: &'static [Category] = mobman_fmi::log_categories!("fmi3", "Discarded calls");
    const RULES: [&'static str; 2] = [
        "FMI 3.0 Co-Simulation, section 4.2",
        "FMI 3.0 Model Exchange, section 3.2",
    ];
    const STATE_NAMES: &'static str =
        "Instantiated|Initialization Mode|Step Mode|Step Discarded|Terminated|Error|Fatal|Event Mode|Continuous-Time Mode";
    const ARGS: Args = Args::named([
        "instantiationToken",
        "valueReferences",
        "values",
        "continuousStates",
        "nContinuousStates",
        "nEventIndicators",
    ]);
    const TIME_HAS_VR: bool = true;

    fn token<M: Model>() -> String {
        crate::xml::instantiation_token::<M>()
    }

    fn co_simulation_only(self) -> bool {
        use Call::*;
        matches!(
            self,
            EnterStepMode | GetOutputDerivatives | DoStep | EvaluateDiscreteStates
        )
    }

    fn model_exchange_only(self) -> bool {
        use Call::*;
        matches!(
            self,
            EnterContinuousTimeMode
                | CompletedIntegratorStep
                | SetTime
                | SetContinuousStates
                | GetContinuousStateDerivatives
                | GetEventIndicators
                | GetContinuousStates
                | GetNominalsOfContinuousStates
                | GetNumberOfEventIndicators
                | GetNumberOfContinuousStates
        )
    }

    fn mask(self) -> u16 {
        use Call::*;
        match self {
            SetDebugLogging | Reset => ANY_BUT_FATAL,
            GetFMUState | SetFMUState | FreeFMUState => ANY_BUT_FATAL,
            SerializedFMUStateSize | SerializeFMUState | DeserializeFMUState => ANY_BUT_FATAL,
            GetNumberOfVariableDependencies | GetVariableDependencies => ANY_BUT_FATAL,
            EnterInitializationMode => mask(&[Instantiated]),
            ExitInitializationMode => mask(&[InitializationMode]),
            // Co-Simulation enters Event Mode only with eventModeUsed, which is refused.
            EnterEventMode => mask(&[ContinuousTimeMode]),
            Terminate => mask(&[StepComplete, StepFailed, EventMode, ContinuousTimeMode]),
            GetFloat32 | GetFloat64 | GetInt8 | GetUInt8 | GetInt16 | GetUInt16 | GetInt32
            | GetUInt32 | GetInt64 | GetUInt64 | GetBoolean | GetString | GetBinary | GetClock => {
                READABLE
            }
            SetFloat32 | SetFloat64 => SETTABLE_FLOAT,
            SetInt8 | SetUInt8 | SetInt16 | SetUInt16 | SetInt32 | SetUInt32 | SetInt64
            | SetUInt64 | SetBoolean | SetString | SetBinary | SetClock => SETTABLE_OTHER,
            GetDirectionalDerivative | GetAdjointDerivative => PARTIALS,
            // Refused in the body: the FMUs have no structural parameters.
            EnterConfigurationMode => mask(&[Instantiated, StepComplete, EventMode]),
            ExitConfigurationMode => 0,
            // The FMUs have no clocks: only empty requests, in the states of the getters and
            // setters.
            GetIntervalDecimal | GetIntervalFraction | GetShiftDecimal | GetShiftFraction => {
                READABLE
            }
            SetIntervalDecimal | SetIntervalFraction | SetShiftDecimal | SetShiftFraction => {
                SETTABLE_OTHER
            }
            EvaluateDiscreteStates => mask(&[StepComplete]),
            UpdateDiscreteStates => mask(&[EventMode]),
            EnterContinuousTimeMode => mask(&[EventMode]),
            CompletedIntegratorStep | SetContinuousStates => mask(&[ContinuousTimeMode]),
            SetTime => mask(&[EventMode, ContinuousTimeMode]),
            GetContinuousStateDerivatives | GetEventIndicators | GetContinuousStates => ME_READABLE,
            GetNominalsOfContinuousStates => ME_READABLE | Instantiated.bit(),
            GetNumberOfEventIndicators | GetNumberOfContinuousStates => ANY_BUT_FATAL,
            // Only after Event Mode, which Co-Simulation never enters here.
            EnterStepMode => mask(&[EventMode]),
            GetOutputDerivatives => mask(&[StepComplete, StepFailed, Terminated, Error]),
            DoStep => mask(&[StepComplete]),
            // Scheduled Execution is not provided.
            ActivateModelPartition => 0,
        }
    }
}
