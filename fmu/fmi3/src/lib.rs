//! The FMI 3.0 front-end over the shared core (`mobman-fmi`): the C signatures of every
//! function of FMI 3.0 (Co-Simulation and Model Exchange provided; Scheduled Execution refused
//! at instantiation), FMI 3.0's state-machine table, its XML dialect and its `logMessage`
//! callback. An FMU crate implements [`mobman_fmi::Model`] and calls [`export_fmu!`] beside
//! `mobman_fmi2::export_fmu!`: one library serves both editions (the function names differ).

pub mod api;
pub mod state;
pub mod sys;
pub mod token;
pub mod xml;

pub use token::{instantiation_token, time_vr};
pub use xml::model_description;

#[doc(hidden)]
pub use mobman_fmi as core;

/// Exports the FMI 3.0 API for the [`mobman_fmi::Model`] type `$m` from this cdylib: every
/// function of the standard; those of Model Exchange refuse (as its instantiation does) unless
/// the model opts in with `N_STATES > 0`.
#[macro_export]
macro_rules! export_fmu {
    ($m:ty) => {
        mod fmi3_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            use super::*;
            use $crate::api;
            use $crate::core::api as shared;
            use $crate::state::Call;
            use $crate::sys::*;

            $crate::core::export_shared! { $m, fmi3Status, fmi3Boolean;
                instance: fmi3FreeInstance, fmi3SetDebugLogging = SetDebugLogging;
                transitions: fmi3ExitInitializationMode = ExitInitializationMode
                    => exit_initialization_mode, fmi3EnterEventMode = EnterEventMode
                    => enter_event_mode, fmi3Terminate = Terminate => terminate, fmi3Reset = Reset
                    => reset, fmi3EnterContinuousTimeMode = EnterContinuousTimeMode
                    => enter_continuous_time_mode, fmi3EnterStepMode = EnterStepMode
                    => enter_step_mode;
                fmu_state: fmi3GetFMUState = GetFMUState, fmi3SetFMUState = SetFMUState,
                    fmi3FreeFMUState = FreeFMUState, fmi3SerializedFMUStateSize
                    = SerializedFMUStateSize, fmi3SerializeFMUState = SerializeFMUState,
                    fmi3DeserializeFMUState = DeserializeFMUState;
                model_exchange: fmi3SetTime = SetTime, fmi3SetContinuousStates
                    = SetContinuousStates, fmi3GetEventIndicators = GetEventIndicators,
                    fmi3CompletedIntegratorStep = CompletedIntegratorStep;
                vectors: fmi3GetContinuousStateDerivatives = GetContinuousStateDerivatives
                    => get_derivatives, fmi3GetContinuousStates = GetContinuousStates
                    => get_continuous_states, fmi3GetNominalsOfContinuousStates
                    = GetNominalsOfContinuousStates => get_nominals;
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi3GetVersion() -> fmi3String {
                api::get_version()
            }
            $crate::core::forward! { $m;
                fmi3InstantiateModelExchange(name: fmi3String, token: fmi3String,
                    resources: fmi3String, visible: fmi3Boolean, logging_on: fmi3Boolean,
                    env: fmi3InstanceEnvironment, log: Option<fmi3LogMessageCallback>,
                ) -> fmi3Instance = api::instantiate_model_exchange;
                fmi3InstantiateCoSimulation(name: fmi3String, token: fmi3String,
                    resources: fmi3String, visible: fmi3Boolean, logging_on: fmi3Boolean,
                    event_mode_used: fmi3Boolean, early_return_allowed: fmi3Boolean,
                    required: *const fmi3ValueReference, n_required: usize,
                    env: fmi3InstanceEnvironment, log: Option<fmi3LogMessageCallback>,
                    intermediate: Option<fmi3IntermediateUpdateCallback>,
                ) -> fmi3Instance = api::instantiate_co_simulation;
                fmi3EnterInitializationMode(c: fmi3Instance, tol_defined: fmi3Boolean,
                    tol: fmi3Float64, start: fmi3Float64, stop_defined: fmi3Boolean,
                    stop: fmi3Float64) -> fmi3Status = api::enter_initialization_mode;
                fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status
                    = api::enter_configuration_mode;
                fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status
                    = api::exit_configuration_mode;
                fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status
                    = api::evaluate_discrete_states;
                fmi3GetNumberOfVariableDependencies(c: fmi3Instance, vr: fmi3ValueReference,
                    n: *mut usize) -> fmi3Status = api::get_number_of_variable_dependencies;
                fmi3GetVariableDependencies(c: fmi3Instance, dependent: fmi3ValueReference,
                    element_of_dependent: *mut usize, independents: *mut fmi3ValueReference,
                    element_of_independents: *mut usize, kinds: *mut fmi3DependencyKind,
                    n: usize) -> fmi3Status = api::get_variable_dependencies;
                fmi3UpdateDiscreteStates(c: fmi3Instance, need_update: *mut fmi3Boolean,
                    terminate: *mut fmi3Boolean, nominals_changed: *mut fmi3Boolean,
                    values_changed: *mut fmi3Boolean, next_defined: *mut fmi3Boolean,
                    next: *mut fmi3Float64) -> fmi3Status = api::update_discrete_states;
                fmi3DoStep(c: fmi3Instance, t: fmi3Float64, h: fmi3Float64,
                    no_prior: fmi3Boolean, event_handling_needed: *mut fmi3Boolean,
                    terminate: *mut fmi3Boolean, early_return: *mut fmi3Boolean,
                    last_successful_time: *mut fmi3Float64) -> fmi3Status = api::do_step;
                fmi3ActivateModelPartition(c: fmi3Instance, clock: fmi3ValueReference,
                    t: fmi3Float64) -> fmi3Status = api::activate_model_partition;
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
                visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log: Option<fmi3LogMessageCallback>,
                _clock_update: Option<fmi3ClockUpdateCallback>,
                _lock: Option<fmi3LockPreemptionCallback>,
                _unlock: Option<fmi3UnlockPreemptionCallback>,
            ) -> fmi3Instance {
                unsafe {
                    api::instantiate_scheduled_execution::<$m>(
                        name, token, resources, visible, logging_on, env, log,
                    )
                }
            }
            $crate::typed_values! { $m;
                fmi3GetFloat64 / fmi3SetFloat64: fmi3Float64 = GetFloat64 / SetFloat64;
                fmi3GetInt32 / fmi3SetInt32: fmi3Int32 = GetInt32 / SetInt32;
                // The types no variable of these FMUs has: every value reference is unknown.
                fmi3GetFloat32 / fmi3SetFloat32: fmi3Float32 = GetFloat32 / SetFloat32, none "Float32";
                fmi3GetInt8 / fmi3SetInt8: fmi3Int8 = GetInt8 / SetInt8, none "Int8";
                fmi3GetUInt8 / fmi3SetUInt8: fmi3UInt8 = GetUInt8 / SetUInt8, none "UInt8";
                fmi3GetInt16 / fmi3SetInt16: fmi3Int16 = GetInt16 / SetInt16, none "Int16";
                fmi3GetUInt16 / fmi3SetUInt16: fmi3UInt16 = GetUInt16 / SetUInt16, none "UInt16";
                fmi3GetUInt32 / fmi3SetUInt32: fmi3UInt32 = GetUInt32 / SetUInt32, none "UInt32";
                fmi3GetInt64 / fmi3SetInt64: fmi3Int64 = GetInt64 / SetInt64, none "Int64";
                fmi3GetUInt64 / fmi3SetUInt64: fmi3UInt64 = GetUInt64 / SetUInt64, none "UInt64";
                fmi3GetBoolean / fmi3SetBoolean: fmi3Boolean = GetBoolean / SetBoolean, none "Boolean";
                fmi3GetString / fmi3SetString: fmi3String = GetString / SetString, none "String";
                fmi3GetBinary / fmi3SetBinary: fmi3Binary [_sizes] = GetBinary / SetBinary, none "Binary";
            }
            // The FMUs have no clocks: only an empty request succeeds.
            $crate::no_clocks! { $m;
                fmi3GetClock = GetClock(_v: *mut fmi3Clock);
                fmi3SetClock = SetClock(_v: *const fmi3Clock);
                fmi3GetIntervalDecimal = GetIntervalDecimal(_v: *mut fmi3Float64, _q: *mut fmi3IntervalQualifier);
                fmi3GetIntervalFraction = GetIntervalFraction(_v: *mut fmi3UInt64, _r: *mut fmi3UInt64, _q: *mut fmi3IntervalQualifier);
                fmi3GetShiftDecimal = GetShiftDecimal(_v: *mut fmi3Float64);
                fmi3GetShiftFraction = GetShiftFraction(_v: *mut fmi3UInt64, _r: *mut fmi3UInt64);
                fmi3SetIntervalDecimal = SetIntervalDecimal(_v: *const fmi3Float64);
                fmi3SetIntervalFraction = SetIntervalFraction(_v: *const fmi3UInt64, _r: *const fmi3UInt64);
                fmi3SetShiftDecimal = SetShiftDecimal(_v: *const fmi3Float64);
                fmi3SetShiftFraction = SetShiftFraction(_v: *const fmi3UInt64, _r: *const fmi3UInt64);
            }
            $crate::counts! { $m;
                fmi3GetNumberOfEventIndicators = GetNumberOfEventIndicators;
                fmi3GetNumberOfContinuousStates = GetNumberOfContinuousStates;
            }
            $crate::partial_derivatives! { $m;
                fmi3GetDirectionalDerivative = GetDirectionalDerivative, false;
                fmi3GetAdjointDerivative = GetAdjointDerivative, true;
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: fmi3Instance,
                _vr: *const fmi3ValueReference,
                n_vr: usize,
                _orders: *const fmi3Int32,
                _v: *mut fmi3Float64,
                n_v: usize,
            ) -> fmi3Status {
                unsafe {
                    shared::no_output_derivatives::<$m, _>(c, Call::GetOutputDerivatives, n_vr, n_v)
                }
            }
        }
    };
}

/// The getters and setters of the variable types (`get / set: type = Call / Call`): those of
/// the types the FMUs have go through the core's value access; with `none "Type"`, a type no FMU
/// of this project has (FMI 3.0 defines them all), each answers `fmi3Error` for any value
/// reference. `[sizes]` names the value sizes argument of `fmi3Binary`.
#[doc(hidden)]
#[macro_export]
macro_rules! typed_values {
    ($m:ty; $($get:ident / $set:ident : $t:ty $([$sizes:ident])? = $cget:ident / $cset:ident
       $(, none $name:literal)?;)*) => { $(
        $crate::typed_value!($m, $get(mut $t $(, $sizes)?) = $cget, get_values $(, $name)?);
        $crate::typed_value!($m, $set(const $t $(, $sizes)?) = $cset, set_values $(, $name)?);
    )* };
}

/// One typed getter (`mut`) or setter (`const`) of [`typed_values!`].
#[doc(hidden)]
#[macro_export]
macro_rules! typed_value {
    ($m:ty, $f:ident($p:tt $t:ty $(, $sizes:ident)?) = $call:ident, $op:ident $(, $name:literal)?) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $f(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            n_vr: usize,
            $($sizes: *$p usize,)?
            v: *$p $t,
            n_v: usize,
        ) -> fmi3Status {
            unsafe { $crate::core::typed_call!([$($name)?] $m, $call, $op, c, vr, n_vr, v, n_v) }
        }
    };
}

/// The clock functions (`name = Call(the other arguments)`): the FMUs have no clocks, so each
/// accepts only an empty request.
#[doc(hidden)]
#[macro_export]
macro_rules! no_clocks {
    ($m:ty; $($name:ident = $call:ident($($arg:ident: $t:ty),*);)*) => { $(
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            n_vr: usize,
            $($arg: $t),*
        ) -> fmi3Status {
            unsafe { api::no_clocks::<$m>(c, Call::$call, vr, n_vr) }
        }
    )* };
}

/// The numbers of event indicators and continuous states (`name = Call`).
#[doc(hidden)]
#[macro_export]
macro_rules! counts {
    ($m:ty; $($name:ident = $call:ident;)*) => { $(
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi3Instance, n: *mut usize) -> fmi3Status {
            unsafe { api::get_number_of::<$m>(c, Call::$call, n) }
        }
    )* };
}

/// `fmi3GetDirectionalDerivative` and `fmi3GetAdjointDerivative` (`name = Call, adjoint`): the
/// same arguments, the core's one function.
#[doc(hidden)]
#[macro_export]
macro_rules! partial_derivatives {
    ($m:ty; $($name:ident = $call:ident, $adjoint:literal;)*) => { $(
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            unknowns: *const fmi3ValueReference,
            n_unknowns: usize,
            knowns: *const fmi3ValueReference,
            n_knowns: usize,
            seed: *const fmi3Float64,
            n_seed: usize,
            sensitivity: *mut fmi3Float64,
            n_sensitivity: usize,
        ) -> fmi3Status {
            let (u, k) = (unknowns, knowns);
            let (s, out) = (seed, sensitivity);
            unsafe {
                shared::partial_derivative::<$m, _>(
                    c, Call::$call, $adjoint, u, n_unknowns, k, n_knowns, s, n_seed, out, n_sensitivity,
                )
            }
        }
    )* };
}
