//! The FMI 3.0 state machines of Co-Simulation (section 4.2) and Model Exchange (section 3.2):
//! which call is legal in which state for each interface type. The states are the core's,
//! shared with FMI 2.0 (Step Mode is `StepComplete`, Step Discarded is `StepFailed`). Event
//! Mode in Co-Simulation, Configuration Mode, Intermediate Update Mode and Clock Activation
//! Mode are never entered: instantiation refuses `eventModeUsed`, the FMUs have no structural
//! parameters, no intermediate updates and no clocks.

use mobman_fmi::state::{mask, Call as CoreCall, FsmState, Interface, ANY_BUT_FATAL};

macro_rules! calls {
    ($($c:ident),* $(,)?) => {
        /// Every instance-level call of the FMI 3.0 API.
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Call { $($c),* }

        impl Call {
            /// The `fmi3` function name, for messages.
            pub fn name(self) -> &'static str {
                match self { $(Call::$c => concat!("fmi3", stringify!($c))),* }
            }

            /// Every call, for tests that go through the table.
            pub const ALL: &'static [Call] = &[$(Call::$c),*];
        }
    };
}

calls! {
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

const fn co_simulation_only(c: Call) -> bool {
    use Call::*;
    matches!(
        c,
        EnterStepMode | GetOutputDerivatives | DoStep | EvaluateDiscreteStates
    )
}

const fn model_exchange_only(c: Call) -> bool {
    use Call::*;
    matches!(
        c,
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

impl CoreCall for Call {
    fn name(self) -> &'static str {
        Call::name(self)
    }

    fn co_simulation_only(self) -> bool {
        co_simulation_only(self)
    }

    fn model_exchange_only(self) -> bool {
        model_exchange_only(self)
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

    fn rule(interface: Interface) -> &'static str {
        match interface {
            Interface::CoSimulation => "FMI 3.0 Co-Simulation, section 4.2",
            Interface::ModelExchange => "FMI 3.0 Model Exchange, section 3.2",
        }
    }

    fn state_name(state: FsmState) -> &'static str {
        match state {
            FsmState::Instantiated => "Instantiated",
            FsmState::InitializationMode => "Initialization Mode",
            FsmState::StepComplete => "Step Mode",
            FsmState::StepFailed => "Step Discarded",
            FsmState::Terminated => "Terminated",
            FsmState::Error => "Error",
            FsmState::Fatal => "Fatal",
            FsmState::EventMode => "Event Mode",
            FsmState::ContinuousTimeMode => "Continuous-Time Mode",
        }
    }
}

impl mobman_fmi::guard::Edition for Call {
    const EDITION: u8 = 3;

    fn token<M: mobman_fmi::Model>() -> String {
        crate::xml::instantiation_token::<M>()
    }
}
