//! The FMI 2.0 state machines: Co-Simulation (section 4.2.4) and Model Exchange (section
//! 3.2.3), which call is legal in which state for each interface type (the states are the
//! core's, shared with FMI 3.0).

use mobman_fmi::state::{mask, Call as CoreCall, FsmState, Interface, ANY_BUT_FATAL};

macro_rules! calls {
    ($($c:ident),* $(,)?) => {
        /// Every instance-level call of the FMI 2.0 API (Co-Simulation and Model Exchange).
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

/// The calls of one interface only.
const fn co_simulation_only(c: Call) -> bool {
    use Call::*;
    matches!(
        c,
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

const fn model_exchange_only(c: Call) -> bool {
    use Call::*;
    matches!(
        c,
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

    fn rule(interface: Interface) -> &'static str {
        match interface {
            Interface::CoSimulation => "FMI 2.0 Co-Simulation, section 4.2.4",
            Interface::ModelExchange => "FMI 2.0 Model Exchange, section 3.2.3",
        }
    }

    fn state_name(state: FsmState) -> &'static str {
        match state {
            FsmState::Instantiated => "Instantiated",
            FsmState::InitializationMode => "InitializationMode",
            FsmState::StepComplete => "StepComplete",
            FsmState::StepFailed => "StepFailed",
            FsmState::Terminated => "Terminated",
            FsmState::Error => "Error",
            FsmState::Fatal => "Fatal",
            FsmState::EventMode => "EventMode",
            FsmState::ContinuousTimeMode => "ContinuousTimeMode",
        }
    }
}

impl mobman_fmi::guard::Edition for Call {
    const EDITION: u8 = 2;

    fn token<M: mobman_fmi::Model>() -> String {
        crate::xml::guid::<M>()
    }
}
