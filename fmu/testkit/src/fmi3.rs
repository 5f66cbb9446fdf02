//! An FMI 3.0 importer for tests, beside the 2.0 one of the crate root: loads the same
//! `lib<id>.so` (one library serves both editions), reads `modelDescription/fmi3/<id>.xml` for
//! the instantiation token and the value references (by name), and calls the `fmi3*`
//! functions through the C ABI, capturing every message.

use crate::{api, attr, Message3, ScalarVariable};
use mobman_fmi3::sys::*;
use std::collections::HashMap;
use std::ffi::{c_char, CString};
use std::path::Path;
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use fmi3Status::*;

/// Where an instance's messages go (`instanceEnvironment` points here).
#[derive(Default)]
pub struct Sink3(pub Mutex<Vec<Message3>>);

unsafe extern "C" fn capture(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let s = |p: *const c_char| unsafe { crate::text(p) };
    let sink = unsafe { &*(env as *const Sink3) };
    sink.0.lock().unwrap().push(Message3 {
        status,
        category: s(category),
        text: s(message),
    });
}

type Vr = *const fmi3ValueReference;
type Inst = fmi3Instance;

api! {
    /// The FMI 3.0 C API of one loaded FMU (what the tests call).
    Api3;
    get_version: b"fmi3GetVersion" => fn() -> fmi3String;
    set_debug_logging: b"fmi3SetDebugLogging" => fn(Inst, fmi3Boolean, usize, *const fmi3String) -> fmi3Status;
    instantiate_cs: b"fmi3InstantiateCoSimulation" => fn(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3Boolean, fmi3Boolean, Vr, usize, fmi3InstanceEnvironment, Option<fmi3LogMessageCallback>, Option<fmi3IntermediateUpdateCallback>) -> Inst;
    instantiate_me: b"fmi3InstantiateModelExchange" => fn(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3InstanceEnvironment, Option<fmi3LogMessageCallback>) -> Inst;
    instantiate_se: b"fmi3InstantiateScheduledExecution" => fn(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3InstanceEnvironment, Option<fmi3LogMessageCallback>, Option<fmi3ClockUpdateCallback>, Option<fmi3LockPreemptionCallback>, Option<fmi3UnlockPreemptionCallback>) -> Inst;
    free_instance: b"fmi3FreeInstance" => fn(Inst);
    enter_initialization_mode: b"fmi3EnterInitializationMode" => fn(Inst, fmi3Boolean, fmi3Float64, fmi3Float64, fmi3Boolean, fmi3Float64) -> fmi3Status;
    exit_initialization_mode: b"fmi3ExitInitializationMode" => fn(Inst) -> fmi3Status;
    enter_event_mode: b"fmi3EnterEventMode" => fn(Inst) -> fmi3Status;
    terminate: b"fmi3Terminate" => fn(Inst) -> fmi3Status;
    reset: b"fmi3Reset" => fn(Inst) -> fmi3Status;
    get_float64: b"fmi3GetFloat64" => fn(Inst, Vr, usize, *mut f64, usize) -> fmi3Status;
    set_float64: b"fmi3SetFloat64" => fn(Inst, Vr, usize, *const f64, usize) -> fmi3Status;
    get_int32: b"fmi3GetInt32" => fn(Inst, Vr, usize, *mut i32, usize) -> fmi3Status;
    set_int32: b"fmi3SetInt32" => fn(Inst, Vr, usize, *const i32, usize) -> fmi3Status;
    get_boolean: b"fmi3GetBoolean" => fn(Inst, Vr, usize, *mut bool, usize) -> fmi3Status;
    get_number_of_variable_dependencies: b"fmi3GetNumberOfVariableDependencies" => fn(Inst, fmi3ValueReference, *mut usize) -> fmi3Status;
    get_variable_dependencies: b"fmi3GetVariableDependencies" => fn(Inst, fmi3ValueReference, *mut usize, *mut fmi3ValueReference, *mut usize, *mut fmi3DependencyKind, usize) -> fmi3Status;
    get_fmu_state: b"fmi3GetFMUState" => fn(Inst, *mut fmi3FMUState) -> fmi3Status;
    set_fmu_state: b"fmi3SetFMUState" => fn(Inst, fmi3FMUState) -> fmi3Status;
    free_fmu_state: b"fmi3FreeFMUState" => fn(Inst, *mut fmi3FMUState) -> fmi3Status;
    serialized_fmu_state_size: b"fmi3SerializedFMUStateSize" => fn(Inst, fmi3FMUState, *mut usize) -> fmi3Status;
    serialize_fmu_state: b"fmi3SerializeFMUState" => fn(Inst, fmi3FMUState, *mut u8, usize) -> fmi3Status;
    deserialize_fmu_state: b"fmi3DeserializeFMUState" => fn(Inst, *const u8, usize, *mut fmi3FMUState) -> fmi3Status;
    get_directional_derivative: b"fmi3GetDirectionalDerivative" => fn(Inst, Vr, usize, Vr, usize, *const f64, usize, *mut f64, usize) -> fmi3Status;
    get_adjoint_derivative: b"fmi3GetAdjointDerivative" => fn(Inst, Vr, usize, Vr, usize, *const f64, usize, *mut f64, usize) -> fmi3Status;
    enter_configuration_mode: b"fmi3EnterConfigurationMode" => fn(Inst) -> fmi3Status;
    evaluate_discrete_states: b"fmi3EvaluateDiscreteStates" => fn(Inst) -> fmi3Status;
    update_discrete_states: b"fmi3UpdateDiscreteStates" => fn(Inst, *mut bool, *mut bool, *mut bool, *mut bool, *mut bool, *mut f64) -> fmi3Status;
    enter_continuous_time_mode: b"fmi3EnterContinuousTimeMode" => fn(Inst) -> fmi3Status;
    set_continuous_states: b"fmi3SetContinuousStates" => fn(Inst, *const f64, usize) -> fmi3Status;
    get_continuous_states: b"fmi3GetContinuousStates" => fn(Inst, *mut f64, usize) -> fmi3Status;
    get_continuous_state_derivatives: b"fmi3GetContinuousStateDerivatives" => fn(Inst, *mut f64, usize) -> fmi3Status;
    get_number_of_continuous_states: b"fmi3GetNumberOfContinuousStates" => fn(Inst, *mut usize) -> fmi3Status;
    get_nominals_of_continuous_states: b"fmi3GetNominalsOfContinuousStates" => fn(Inst, *mut f64, usize) -> fmi3Status;
    set_time: b"fmi3SetTime" => fn(Inst, f64) -> fmi3Status;
    enter_step_mode: b"fmi3EnterStepMode" => fn(Inst) -> fmi3Status;
    get_output_derivatives: b"fmi3GetOutputDerivatives" => fn(Inst, Vr, usize, *const i32, *mut f64, usize) -> fmi3Status;
    do_step: b"fmi3DoStep" => fn(Inst, f64, f64, bool, *mut bool, *mut bool, *mut bool, *mut f64) -> fmi3Status;
}

crate::lookups!(Fmu3);

/// A loaded FMU, FMI 3.0 edition.
pub struct Fmu3 {
    pub id: String,
    pub api: Api3,
    pub token: String,
    pub variables: Vec<ScalarVariable>,
    by_name: HashMap<String, usize>,
    /// The model description it was loaded with.
    pub xml: String,
    _lib: libloading::Library,
}

fn parse(xml: &str) -> (String, Vec<ScalarVariable>) {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut token, mut vars) = (String::new(), Vec::new());
    let mut in_variables = false;
    loop {
        match reader.read_event().expect("well-formed XML") {
            Event::Start(e) if e.name().as_ref() == b"ModelVariables" => in_variables = true,
            Event::End(e) if e.name().as_ref() == b"ModelVariables" => in_variables = false,
            Event::Start(e) | Event::Empty(e) => match e.name().as_ref() {
                b"fmiModelDescription" => {
                    token = attr(&e, "instantiationToken").unwrap_or_default()
                }
                t @ (b"Float64" | b"Int32") if in_variables => {
                    let num = |a| attr(&e, a).and_then(|x| x.parse().ok());
                    vars.push(ScalarVariable {
                        name: attr(&e, "name").unwrap_or_default(),
                        vr: attr(&e, "valueReference")
                            .and_then(|v| v.parse().ok())
                            .unwrap_or(u32::MAX),
                        causality: attr(&e, "causality").unwrap_or_else(|| "local".into()),
                        real: t == b"Float64",
                        start: num("start"),
                        min: num("min"),
                        max: num("max"),
                    })
                }
                _ => {}
            },
            Event::Eof => break,
            _ => {}
        }
    }
    (token, vars)
}

/// Where the FMU binaries of this platform live in an unpacked FMI 3.0 `.fmu`, and their suffix.
#[cfg(windows)]
pub const PLATFORM3: (&str, &str) = ("x86_64-windows", "dll");
#[cfg(all(not(windows), not(target_arch = "aarch64")))]
pub const PLATFORM3: (&str, &str) = ("x86_64-linux", "so");
#[cfg(all(not(windows), target_arch = "aarch64"))]
pub const PLATFORM3: (&str, &str) = ("aarch64-linux", "so");

impl Fmu3 {
    /// Loads FMU `id`: from `$MOBMAN_FMU3_DIR/<id>/` when set (an unpacked FMI 3.0 `.fmu`, as
    /// an importer finds it), else `lib<id>.so` of the current cargo profile (checked fresh)
    /// with `modelDescription/fmi3/<id>.xml`.
    pub fn load(id: &str) -> Self {
        let (lib, xml, _) = crate::locate(id, "MOBMAN_FMU3_DIR", PLATFORM3, "fmi3");
        Self::from_files(id, &lib, &xml)
    }

    pub fn from_files(id: &str, lib: &Path, xml: &str) -> Self {
        let (token, variables) = parse(xml);
        // SAFETY: loading our own FMU library; its initializers are Rust statics only.
        let library = unsafe { libloading::Library::new(lib) }
            .unwrap_or_else(|e| panic!("{}: {e}", lib.display()));
        let api = unsafe { Api3::load(&library) }.unwrap_or_else(|e| panic!("missing symbol {e}"));
        let by_name = crate::by_name(&variables);
        Fmu3 {
            id: id.to_string(),
            api,
            token,
            variables,
            by_name,
            xml: xml.to_string(),
            _lib: library,
        }
    }

    /// A Co-Simulation instance with these arguments, or `None` with the messages.
    pub fn try_instantiate(
        &self,
        name: &str,
        token: &str,
        event_mode_used: bool,
        required: &[u32],
    ) -> (Option<Instance3<'_>>, Vec<Message3>) {
        let cs = self.api.instantiate_cs;
        self.instantiated(name, token, |n, t, env| unsafe {
            let (req, n_req) = (required.as_ptr(), required.len());
            let cb = Some(capture as fmi3LogMessageCallback);
            cs(
                n,
                t,
                null(),
                false,
                false,
                event_mode_used,
                false,
                req,
                n_req,
                env,
                cb,
                None,
            )
        })
    }

    pub fn instantiate(&self, name: &str) -> Instance3<'_> {
        let (inst, msgs) = self.try_instantiate(name, &self.token, false, &[]);
        inst.unwrap_or_else(|| panic!("fmi3InstantiateCoSimulation failed: {msgs:?}"))
    }

    /// A new Co-Simulation instance in Step Mode, every parameter at its default.
    pub fn initialized(&self, name: &str) -> Instance3<'_> {
        let i = self.instantiate(name);
        i.initialize(&[]);
        i
    }

    /// A Model Exchange instance, or `None` with the messages.
    pub fn try_instantiate_me(&self, name: &str) -> (Option<Instance3<'_>>, Vec<Message3>) {
        let me = self.api.instantiate_me;
        self.instantiated(name, &self.token, |n, t, env| unsafe {
            me(n, t, null(), false, false, env, Some(capture))
        })
    }

    /// What both instantiations share: `make(name, token, environment)` calls the function
    /// with a fresh message sink as the environment; the instance, or `None`, and the messages.
    fn instantiated(
        &self,
        name: &str,
        token: &str,
        make: impl FnOnce(*const c_char, *const c_char, fmi3InstanceEnvironment) -> fmi3Instance,
    ) -> (Option<Instance3<'_>>, Vec<Message3>) {
        let sink = Box::new(Sink3::default());
        let env = &*sink as *const Sink3 as fmi3InstanceEnvironment;
        let (n, t) = (CString::new(name).unwrap(), CString::new(token).unwrap());
        let c = make(n.as_ptr(), t.as_ptr(), env);
        let messages = std::mem::take(&mut *sink.0.lock().unwrap());
        let inst = (!c.is_null()).then_some(Instance3 { fmu: self, c, sink });
        (inst, messages)
    }
}

/// One FMI 3.0 instance; freed on drop.
pub struct Instance3<'a> {
    pub fmu: &'a Fmu3,
    pub c: fmi3Instance,
    sink: Box<Sink3>,
}

impl Drop for Instance3<'_> {
    fn drop(&mut self) {
        unsafe { (self.fmu.api.free_instance)(self.c) }
    }
}

/// `fmi3DoStep`'s out-arguments.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StepResult {
    pub event_handling_needed: bool,
    pub terminate_simulation: bool,
    pub early_return: bool,
    pub last_successful_time: f64,
}

impl Instance3<'_> {
    pub fn take_messages(&self) -> Vec<Message3> {
        std::mem::take(&mut *self.sink.0.lock().unwrap())
    }

    /// The text of every message so far, joined (and taken).
    pub fn log_text(&self) -> String {
        self.take_messages()
            .iter()
            .map(|m| m.text.as_str())
            .collect::<Vec<_>>()
            .join(" | ")
    }

    pub fn enter_init(&self, stop: Option<f64>) -> fmi3Status {
        unsafe {
            (self.fmu.api.enter_initialization_mode)(
                self.c,
                false,
                0.0,
                0.0,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn exit_init(&self) -> fmi3Status {
        unsafe { (self.fmu.api.exit_initialization_mode)(self.c) }
    }

    /// Through initialization with `reals` set in Initialization Mode.
    pub fn initialize(&self, reals: &[(&str, f64)]) {
        assert_eq!(self.enter_init(None), fmi3OK, "{}", self.log_text());
        for (n, x) in reals {
            assert_eq!(self.set(&[n], &[*x]), fmi3OK, "{}", self.log_text());
        }
        assert_eq!(self.exit_init(), fmi3OK, "{}", self.log_text());
    }

    pub fn set(&self, names: &[&str], values: &[f64]) -> fmi3Status {
        let vrs = self.fmu.vrs(names);
        unsafe {
            (self.fmu.api.set_float64)(
                self.c,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }

    pub fn try_get(&self, names: &[&str]) -> (fmi3Status, Vec<f64>) {
        let vrs = self.fmu.vrs(names);
        let mut out = vec![f64::NAN; vrs.len()];
        let s = unsafe {
            (self.fmu.api.get_float64)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
        };
        (s, out)
    }

    pub fn get(&self, names: &[&str]) -> Vec<f64> {
        let (s, out) = self.try_get(names);
        assert_eq!(s, fmi3OK, "fmi3GetFloat64 {names:?}: {}", self.log_text());
        out
    }

    pub fn do_step(&self, t: f64, h: f64) -> (fmi3Status, StepResult) {
        let mut r = StepResult {
            event_handling_needed: true,
            terminate_simulation: true,
            early_return: true,
            last_successful_time: f64::NAN,
        };
        let s = unsafe {
            (self.fmu.api.do_step)(
                self.c,
                t,
                h,
                true,
                &mut r.event_handling_needed,
                &mut r.terminate_simulation,
                &mut r.early_return,
                &mut r.last_successful_time,
            )
        };
        (s, r)
    }

    pub fn step(&self, t: f64, h: f64) {
        let (s, _) = self.do_step(t, h);
        assert_eq!(s, fmi3OK, "fmi3DoStep(t = {t}): {}", self.log_text());
    }

    pub fn terminate(&self) -> fmi3Status {
        unsafe { (self.fmu.api.terminate)(self.c) }
    }

    pub fn get_state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = null_mut();
        assert_eq!(
            unsafe { (self.fmu.api.get_fmu_state)(self.c, &mut s) },
            fmi3OK
        );
        s
    }

    pub fn free_state(&self, mut s: fmi3FMUState) {
        assert_eq!(
            unsafe { (self.fmu.api.free_fmu_state)(self.c, &mut s) },
            fmi3OK
        );
        assert!(s.is_null());
    }

    /// The serialized bytes of state `s` (passed through to the FMU, which checks it).
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&self, s: fmi3FMUState) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(
            unsafe { (self.fmu.api.serialized_fmu_state_size)(self.c, s, &mut n) },
            fmi3OK
        );
        let mut bytes = vec![0u8; n];
        assert_eq!(
            unsafe { (self.fmu.api.serialize_fmu_state)(self.c, s, bytes.as_mut_ptr(), n) },
            fmi3OK
        );
        bytes
    }

    /// The state the bytes decode to, or the status and messages of the refusal.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi3FMUState, (fmi3Status, String)> {
        let mut s: fmi3FMUState = null_mut();
        let status = unsafe {
            (self.fmu.api.deserialize_fmu_state)(self.c, bytes.as_ptr(), bytes.len(), &mut s)
        };
        if status == fmi3OK {
            Ok(s)
        } else {
            Err((status, self.log_text()))
        }
    }
}
