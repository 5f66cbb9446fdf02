//! The FMI 2.0 front-end over the shared core (`mobman-fmi`): the C signatures of every
//! Co-Simulation and Model Exchange function, FMI 2.0's state-machine table, its XML dialect
//! and its logger callback. An FMU crate implements [`mobman_fmi::Model`] and calls
//! [`export_fmu!`] (beside `mobman_fmi3::export_fmu!` for the 3.0 edition).

pub mod api;
pub mod state;
pub mod sys;
pub mod token;
pub mod xml;

pub use token::guid;
pub use xml::model_description;

#[doc(hidden)]
pub use mobman_fmi as core;

/// Exports the FMI 2.0 API for the [`Model`](mobman_fmi::Model) type `$m` from this cdylib: every Co-Simulation
/// function, and the Model Exchange ones (which refuse, as `fmi2Instantiate` does, unless the
/// model opts in with [`Model::N_STATES`](mobman_fmi::Model::N_STATES) > 0).
#[macro_export]
macro_rules! export_fmu {
    ($m:ty) => {
        mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use super::*;
            use $crate::api;
            use $crate::core::api as shared;
            use $crate::state::Call;
            use $crate::sys::*;

            $crate::core::export_shared! { $m, fmi2Status, fmi2Boolean;
                instance: fmi2FreeInstance, fmi2SetDebugLogging = SetDebugLogging;
                transitions: fmi2EnterInitializationMode = EnterInitializationMode
                    => enter_initialization_mode, fmi2ExitInitializationMode
                    = ExitInitializationMode => exit_initialization_mode, fmi2Terminate = Terminate
                    => terminate, fmi2Reset = Reset => reset, fmi2EnterEventMode = EnterEventMode
                    => enter_event_mode, fmi2EnterContinuousTimeMode = EnterContinuousTimeMode
                    => enter_continuous_time_mode;
                fmu_state: fmi2GetFMUstate = GetFMUstate, fmi2SetFMUstate = SetFMUstate,
                    fmi2FreeFMUstate = FreeFMUstate, fmi2SerializedFMUstateSize
                    = SerializedFMUstateSize, fmi2SerializeFMUstate = SerializeFMUstate,
                    fmi2DeSerializeFMUstate = DeSerializeFMUstate;
                model_exchange: fmi2SetTime = SetTime, fmi2SetContinuousStates
                    = SetContinuousStates, fmi2GetEventIndicators = GetEventIndicators,
                    fmi2CompletedIntegratorStep = CompletedIntegratorStep;
                vectors: fmi2GetDerivatives = GetDerivatives => get_derivatives,
                    fmi2GetContinuousStates = GetContinuousStates => get_continuous_states,
                    fmi2GetNominalsOfContinuousStates = GetNominalsOfContinuousStates
                    => get_nominals;
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetTypesPlatform() -> fmi2String {
                api::get_types_platform()
            }
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi2GetVersion() -> fmi2String {
                api::get_version()
            }
            $crate::core::forward! { $m;
                fmi2Instantiate(name: fmi2String, kind: fmi2Type, guid: fmi2String,
                    resources: fmi2String, functions: *const fmi2CallbackFunctions,
                    visible: fmi2Boolean, logging_on: fmi2Boolean) -> fmi2Component
                    = api::instantiate;
                fmi2SetupExperiment(c: fmi2Component, tol_defined: fmi2Boolean, tol: fmi2Real,
                    start: fmi2Real, stop_defined: fmi2Boolean, stop: fmi2Real) -> fmi2Status
                    = api::setup_experiment;
                fmi2SetRealInputDerivatives(c: fmi2Component, vr: *const fmi2ValueReference,
                    n: usize, order: *const fmi2Integer, v: *const fmi2Real) -> fmi2Status
                    = api::set_real_input_derivatives;
                fmi2DoStep(c: fmi2Component, t: fmi2Real, h: fmi2Real, no_prior: fmi2Boolean)
                    -> fmi2Status = api::do_step;
                fmi2CancelStep(c: fmi2Component) -> fmi2Status = api::cancel_step;
                fmi2GetStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Status)
                    -> fmi2Status = api::get_status;
                fmi2GetRealStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Real)
                    -> fmi2Status = api::get_real_status;
                fmi2GetIntegerStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Integer)
                    -> fmi2Status = api::get_integer_status;
                fmi2GetBooleanStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2Boolean)
                    -> fmi2Status = api::get_boolean_status;
                fmi2GetStringStatus(c: fmi2Component, k: fmi2StatusKind, v: *mut fmi2String)
                    -> fmi2Status = api::get_string_status;
                fmi2NewDiscreteStates(c: fmi2Component, info: *mut fmi2EventInfo) -> fmi2Status
                    = api::new_discrete_states;
            }
            $crate::typed_values! { $m;
                fmi2GetReal / fmi2SetReal: fmi2Real = GetReal / SetReal;
                fmi2GetInteger / fmi2SetInteger: fmi2Integer = GetInteger / SetInteger;
                // The types no variable of these FMUs has: every value reference is unknown.
                fmi2GetBoolean / fmi2SetBoolean: fmi2Boolean = GetBoolean / SetBoolean, none "Boolean";
                fmi2GetString / fmi2SetString: fmi2String = GetString / SetString, none "String";
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                unknown: *const fmi2ValueReference,
                n_unknown: usize,
                known: *const fmi2ValueReference,
                n_known: usize,
                dv_known: *const fmi2Real,
                dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    shared::partial_derivative::<$m, _>(
                        c,
                        Call::GetDirectionalDerivative,
                        false,
                        unknown,
                        n_unknown,
                        known,
                        n_known,
                        dv_known,
                        n_known,
                        dv_unknown,
                        n_unknown,
                    )
                }
            }
            #[unsafe(no_mangle)]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                n: usize,
                _order: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    shared::no_output_derivatives::<$m, _>(c, Call::GetRealOutputDerivatives, n, n)
                }
            }
        }
    };
}

/// The getters and setters of the variable types (`get / set: type = Call / Call`): those of
/// the types the FMUs have go through the core's value access; with `none "Type"`, a type no FMU
/// of this project has answers `fmi2Error` for any value reference.
#[doc(hidden)]
#[macro_export]
macro_rules! typed_values {
    ($m:ty; $($get:ident / $set:ident : $t:ty = $cget:ident / $cset:ident
       $(, none $name:literal)?;)*) => { $(
        $crate::typed_value!($m, $get(mut $t) = $cget, get_values $(, $name)?);
        $crate::typed_value!($m, $set(const $t) = $cset, set_values $(, $name)?);
    )* };
}

/// One typed getter (`mut`) or setter (`const`) of [`typed_values!`].
#[doc(hidden)]
#[macro_export]
macro_rules! typed_value {
    ($m:ty, $f:ident($p:tt $t:ty) = $call:ident, $op:ident $(, $name:literal)?) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $f(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            v: *$p $t,
        ) -> fmi2Status {
            unsafe { $crate::core::typed_call!([$($name)?] $m, $call, $op, c, vr, n, v, n) }
        }
    };
}
