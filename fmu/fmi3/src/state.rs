//! The FMI 3.0 state machines of Co-Simulation (section 4.2) and Model Exchange (section 3.2):
//! which call is legal in which state for each interface type. The states are the core's,
//! shared with FMI 2.0 (Step Mode is `StepComplete`, Step Discarded is `StepFailed`). Event
//! Mode in Co-Simulation, Configuration Mode, Intermediate Update Mode and Clock Activation
//! Mode are never entered: instantiation refuses `eventModeUsed`, the FMUs have no structural
//! parameters, no intermediate updates and no clocks.

use crate::sys::fmi3Status::{self, *};
use mobman_fmi::state::{mask, FsmState, ANY_BUT_FATAL, ME_READABLE, READABLE, SETTABLE};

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

/// The other types: not in Continuous-Time Mode (they are discrete).
const SETTABLE_OTHER: u16 = mask(&[Instantiated, InitializationMode, StepComplete, EventMode]);
const PARTIALS: u16 = mask(&[
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
    Terminated,
]);

mobman_fmi::edition! {
    Call: edition 3, status fmi3Status [fmi3OK, fmi3Warning, fmi3Discard, fmi3Error, fmi3Fatal],
    categories ("fmi3", "Discarded calls"),
    rules ["FMI 3.0 Co-Simulation, section 4.2", "FMI 3.0 Model Exchange, section 3.2"],
    states "Instantiated|Initialization Mode|Step Mode|Step Discarded|Terminated|Error|Fatal|Event Mode|Continuous-Time Mode",
    args ["instantiationToken", "valueReferences", "values", "continuousStates", "nContinuousStates", "nEventIndicators"],
    time_has_vr true, token crate::token::instantiation_token,
    co_simulation_only [
        EnterStepMode, GetOutputDerivatives, DoStep, EvaluateDiscreteStates
    ],
    model_exchange_only [
        EnterContinuousTimeMode, CompletedIntegratorStep, SetTime, SetContinuousStates,
        GetContinuousStateDerivatives, GetEventIndicators, GetContinuousStates,
        GetNominalsOfContinuousStates, GetNumberOfEventIndicators, GetNumberOfContinuousStates
    ],
    mask allowed_states,
}

/// Which call the standard allows in which state (of both interfaces together). After an
/// fmi3Error "the simulation cannot be continued" (section 2.2.3): only restoring an FMU state,
/// reset and freeing the instance may follow, and freeing the FMU states the importer holds.
const fn allowed_states(call: Call) -> u16 {
    use Call::*;
    match call {
        SetFMUState | FreeFMUState | Reset => ANY_BUT_FATAL,
        _ => before_an_error(call) & !FsmState::Error.bit(),
    }
}

/// The table of the states before an error.
const fn before_an_error(call: Call) -> u16 {
    use Call::*;
    match call {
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
        SetFloat32 | SetFloat64 => SETTABLE,
        SetInt8 | SetUInt8 | SetInt16 | SetUInt16 | SetInt32 | SetUInt32 | SetInt64 | SetUInt64
        | SetBoolean | SetString | SetBinary | SetClock => SETTABLE_OTHER,
        GetDirectionalDerivative | GetAdjointDerivative => PARTIALS,
        // Refused in the body: the FMUs have no structural parameters.
        EnterConfigurationMode => mask(&[Instantiated, StepComplete, EventMode]),
        ExitConfigurationMode => 0,
        // The FMUs have no clocks: only empty requests, in the states of the getters and
        // setters.
        GetIntervalDecimal | GetIntervalFraction | GetShiftDecimal | GetShiftFraction => READABLE,
        SetIntervalDecimal | SetIntervalFraction | SetShiftDecimal | SetShiftFraction => {
            SETTABLE_OTHER
        }
        EvaluateDiscreteStates => mask(&[StepComplete]),
        UpdateDiscreteStates => mask(&[EventMode]),
        EnterContinuousTimeMode => mask(&[EventMode]),
        CompletedIntegratorStep | SetContinuousStates => mask(&[ContinuousTimeMode]),
        SetTime => mask(&[EventMode, ContinuousTimeMode]),
        GetContinuousStateDerivatives | GetEventIndicators | GetContinuousStates => ME_READABLE,
        // FMI 3.0 allows it from Initialization Mode on (FMI 2.0 also in Instantiated).
        GetNominalsOfContinuousStates => ME_READABLE,
        GetNumberOfEventIndicators | GetNumberOfContinuousStates => ANY_BUT_FATAL,
        // Only after Event Mode, which Co-Simulation never enters here.
        EnterStepMode => mask(&[EventMode]),
        GetOutputDerivatives => mask(&[StepComplete, StepFailed, Terminated, Error]),
        DoStep => mask(&[StepComplete]),
        // Scheduled Execution is not provided.
        ActivateModelPartition => 0,
    }
}
