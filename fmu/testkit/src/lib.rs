//! An importer for tests: loads `lib<id>.so` from the cargo target directory, reads the
//! checked-in `modelDescription/<id>.xml` for the GUID and the value references (by name, as
//! a real importer does), and calls the `fmi2*` functions through the C ABI. Every message the
//! FMU logs is captured per instance.
#![allow(clippy::missing_safety_doc)]

pub mod conformance;
pub mod conformance3;
pub mod experiment;
pub mod fmi3;
pub mod fuzz;
pub mod fuzz2me;
pub mod fuzz3;
pub mod fuzz_exact;
pub mod fuzz_states;
pub mod master;
pub mod specs;
pub mod watchdog;

use libc::{c_char, c_int, c_void};
use mobman_fmi2::sys::*;
use std::collections::HashMap;
use std::ffi::{CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// The model identifiers of the FMUs of this repository.
pub const FMU_IDS: [&str; 5] = [
    "mobman_plant",
    "mobman_controller",
    "mobman_trajectory",
    "mobman_car_plant",
    "mobman_car_controller",
];

/// The repository root (two levels above this crate).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("repository root")
}

/// The profile directory (`target/<profile>`) of the running test (`.../deps/`) or binary,
/// where cargo puts the cdylibs.
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable");
    let dir = exe.parent().expect("the executable's directory");
    if dir.ends_with("deps") {
        dir.parent().expect("target/<profile>").to_path_buf()
    } else {
        dir.to_path_buf()
    }
}

/// One logged message.
#[derive(Debug, Clone, PartialEq)]
pub struct Message {
    pub status: fmi2Status,
    pub instance: String,
    pub category: String,
    pub text: String,
    /// The format string the FMU passed; always `%s` for a well-behaved FMU.
    pub format: String,
}

/// One message an FMI 3.0 instance logged (`logMessage` has no instance name or format).
#[derive(Debug, Clone, PartialEq)]
pub struct Message3 {
    pub status: mobman_fmi3::sys::fmi3Status,
    pub category: String,
    pub text: String,
}

/// `lib<id>.so` of the current cargo profile, refused if older than its sources.
pub fn library_path(id: &str) -> PathBuf {
    let path = profile_dir().join(format!("lib{id}.so"));
    check_fresh(&path, id);
    path
}

/// A C string the FMU passed to a logger, as text (`""` for NULL).
///
/// # Safety
/// A non-null `p` must be NUL-terminated.
pub(crate) unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// Where an instance's messages go (`componentEnvironment` points here).
#[derive(Default)]
pub struct Sink(pub Mutex<Vec<Message>>);

// The FMU calls the logger as logger(env, name, status, category, "%s", message): on x86_64
// SysV a variadic call with these arguments reaches a function with them as fixed parameters.
unsafe extern "C" fn capture(
    env: fmi2ComponentEnvironment,
    name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: fmi2String,
) {
    let s = |p: *const c_char| unsafe { text(p) };
    let sink = unsafe { &*(env as *const Sink) };
    let format = s(format);
    let text = if format == "%s" {
        s(message)
    } else {
        format.clone()
    };
    sink.0.lock().unwrap().push(Message {
        status,
        instance: s(name),
        category: s(category),
        text,
        format,
    });
}

fn logger() -> fmi2CallbackLogger {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        fmi2String,
    );
    // SAFETY: see `capture`; the FMU passes exactly these six arguments.
    unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(capture) }
}

/// A struct `$api` of the C functions an importer calls (`field: b"symbol" => fn(...)`), loaded
/// from a library by symbol (both editions' importers).
macro_rules! api {
    ($(#[$doc:meta])* $api:ident; $( $field:ident : $sym:literal => fn($($arg:ty),*) $(-> $ret:ty)? ;)*) => {
        $(#[$doc])*
        pub struct $api { $( pub $field: unsafe extern "C" fn($($arg),*) $(-> $ret)?, )* }

        impl $api {
            unsafe fn load(lib: &libloading::Library) -> Result<Self, String> {
                Ok($api { $( $field: *unsafe { lib.get::<unsafe extern "C" fn($($arg),*) $(-> $ret)?>($sym) }
                    .map_err(|e| format!("{}: {e}", String::from_utf8_lossy($sym)))?, )* })
            }
        }
    };
}
pub(crate) use api;

/// The lookups by name both importers give, over their `id`, `variables` and `by_name`.
macro_rules! lookups {
    ($fmu:ident) => {
        impl $fmu {
            /// The variable `name` (panics naming the FMU if it has none).
            pub fn variable(&self, name: &str) -> &$crate::ScalarVariable {
                &self.variables[*self
                    .by_name
                    .get(name)
                    .unwrap_or_else(|| panic!("{} has no variable {name}", self.id))]
            }

            /// The value reference of `name`.
            pub fn vr(&self, name: &str) -> u32 {
                self.variable(name).vr
            }

            pub fn vrs(&self, names: &[&str]) -> Vec<u32> {
                names.iter().map(|n| self.vr(n)).collect()
            }

            /// Names of the variables of a causality.
            pub fn names(&self, causality: &str) -> Vec<String> {
                self.variables
                    .iter()
                    .filter(|v| v.causality == causality)
                    .map(|v| v.name.clone())
                    .collect()
            }
        }
    };
}
pub(crate) use lookups;

/// Each variable's index by name.
pub(crate) fn by_name(variables: &[ScalarVariable]) -> HashMap<String, usize> {
    variables
        .iter()
        .enumerate()
        .map(|(i, v)| (v.name.clone(), i))
        .collect()
}

/// Where an FMU's library and model description are: in `$env/<id>/` when that variable is set
/// (an unpacked `.fmu`: `binaries/<platform>/<id>.<ext>` and `modelDescription.xml`, as an
/// importer finds them), else `lib<id>.so` of the current cargo profile (checked fresh) with
/// `modelDescription/<dialect>/<id>.xml`. Returns the library, the XML and the unpacked root.
pub(crate) fn locate(
    id: &str,
    env: &str,
    (platform, ext): (&str, &str),
    dialect: &str,
) -> (PathBuf, String, Option<PathBuf>) {
    let read =
        |p: &Path| std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    if let Some(dir) = std::env::var_os(env) {
        let root = PathBuf::from(dir).join(id);
        let lib = root
            .join("binaries")
            .join(platform)
            .join(format!("{id}.{ext}"));
        let xml = read(&root.join("modelDescription.xml"));
        return (lib, xml, Some(root));
    }
    let xml_path = repo_root()
        .join("modelDescription")
        .join(dialect)
        .join(format!("{id}.xml"));
    (library_path(id), read(&xml_path), None)
}

api! {
    /// The C API of one loaded FMU.
    #[allow(non_snake_case)]
    Api;
    get_types_platform: b"fmi2GetTypesPlatform" => fn() -> fmi2String;
    get_version: b"fmi2GetVersion" => fn() -> fmi2String;
    set_debug_logging: b"fmi2SetDebugLogging" => fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status;
    instantiate: b"fmi2Instantiate" => fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> fmi2Component;
    free_instance: b"fmi2FreeInstance" => fn(fmi2Component);
    setup_experiment: b"fmi2SetupExperiment" => fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status;
    enter_initialization_mode: b"fmi2EnterInitializationMode" => fn(fmi2Component) -> fmi2Status;
    exit_initialization_mode: b"fmi2ExitInitializationMode" => fn(fmi2Component) -> fmi2Status;
    terminate: b"fmi2Terminate" => fn(fmi2Component) -> fmi2Status;
    reset: b"fmi2Reset" => fn(fmi2Component) -> fmi2Status;
    get_real: b"fmi2GetReal" => fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> fmi2Status;
    get_integer: b"fmi2GetInteger" => fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Integer) -> fmi2Status;
    get_boolean: b"fmi2GetBoolean" => fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Boolean) -> fmi2Status;
    get_string: b"fmi2GetString" => fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2String) -> fmi2Status;
    set_real: b"fmi2SetReal" => fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Real) -> fmi2Status;
    set_integer: b"fmi2SetInteger" => fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer) -> fmi2Status;
    set_boolean: b"fmi2SetBoolean" => fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Boolean) -> fmi2Status;
    set_string: b"fmi2SetString" => fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2String) -> fmi2Status;
    get_fmu_state: b"fmi2GetFMUstate" => fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
    set_fmu_state: b"fmi2SetFMUstate" => fn(fmi2Component, fmi2FMUstate) -> fmi2Status;
    free_fmu_state: b"fmi2FreeFMUstate" => fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
    serialized_fmu_state_size: b"fmi2SerializedFMUstateSize" => fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status;
    serialize_fmu_state: b"fmi2SerializeFMUstate" => fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status;
    deserialize_fmu_state: b"fmi2DeSerializeFMUstate" => fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status;
    get_directional_derivative: b"fmi2GetDirectionalDerivative" => fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2ValueReference, usize, *const fmi2Real, *mut fmi2Real) -> fmi2Status;
    set_real_input_derivatives: b"fmi2SetRealInputDerivatives" => fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer, *const fmi2Real) -> fmi2Status;
    get_real_output_derivatives: b"fmi2GetRealOutputDerivatives" => fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer, *mut fmi2Real) -> fmi2Status;
    do_step: b"fmi2DoStep" => fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
    cancel_step: b"fmi2CancelStep" => fn(fmi2Component) -> fmi2Status;
    get_status: b"fmi2GetStatus" => fn(fmi2Component, fmi2StatusKind, *mut fmi2Status) -> fmi2Status;
    get_real_status: b"fmi2GetRealStatus" => fn(fmi2Component, fmi2StatusKind, *mut fmi2Real) -> fmi2Status;
    get_integer_status: b"fmi2GetIntegerStatus" => fn(fmi2Component, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status;
    get_boolean_status: b"fmi2GetBooleanStatus" => fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status;
    get_string_status: b"fmi2GetStringStatus" => fn(fmi2Component, fmi2StatusKind, *mut fmi2String) -> fmi2Status;
    enter_event_mode: b"fmi2EnterEventMode" => fn(fmi2Component) -> fmi2Status;
    new_discrete_states: b"fmi2NewDiscreteStates" => fn(fmi2Component, *mut fmi2EventInfo) -> fmi2Status;
    enter_continuous_time_mode: b"fmi2EnterContinuousTimeMode" => fn(fmi2Component) -> fmi2Status;
    completed_integrator_step: b"fmi2CompletedIntegratorStep" => fn(fmi2Component, fmi2Boolean, *mut fmi2Boolean, *mut fmi2Boolean) -> fmi2Status;
    set_time: b"fmi2SetTime" => fn(fmi2Component, fmi2Real) -> fmi2Status;
    set_continuous_states: b"fmi2SetContinuousStates" => fn(fmi2Component, *const fmi2Real, usize) -> fmi2Status;
    get_derivatives: b"fmi2GetDerivatives" => fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
    get_event_indicators: b"fmi2GetEventIndicators" => fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
    get_continuous_states: b"fmi2GetContinuousStates" => fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
    get_nominals_of_continuous_states: b"fmi2GetNominalsOfContinuousStates" => fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;
}

/// A scalar variable as the model description declares it.
#[derive(Debug, Clone)]
pub struct ScalarVariable {
    pub name: String,
    pub vr: u32,
    pub causality: String,
    pub real: bool,
    /// `start`, `min` and `max` of the type element, where declared.
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

lookups!(Fmu);

/// A loaded FMU: the library, its API and what its model description says.
pub struct Fmu {
    pub id: String,
    pub api: Api,
    pub guid: String,
    pub variables: Vec<ScalarVariable>,
    by_name: HashMap<String, usize>,
    /// `fmuResourceLocation` given to `fmi2Instantiate`.
    pub resource_uri: String,
    _lib: libloading::Library,
}

/// An XML attribute's unescaped value (both model-description readers).
pub(crate) fn attr(e: &quick_xml::events::BytesStart, name: &str) -> Option<String> {
    e.try_get_attribute(name)
        .ok()
        .flatten()
        .map(|a| a.unescape_value().unwrap_or_default().into_owned())
}

/// Where the FMU binaries of this platform live in an unpacked `.fmu`, and their suffix.
#[cfg(windows)]
pub const PLATFORM: (&str, &str) = ("win64", "dll");
#[cfg(all(not(windows), not(target_arch = "aarch64")))]
pub const PLATFORM: (&str, &str) = ("linux64", "so");
/// FMI 2.0 names no ARM platform, so no 2.0 `.fmu` ships one; the ARM tests give the 2.0
/// functions of the 3.0 edition's library (one library serves both) this folder's name.
#[cfg(all(not(windows), target_arch = "aarch64"))]
pub const PLATFORM: (&str, &str) = ("aarch64-linux", "so");

impl Fmu {
    /// Loads FMU `id`: from `$MOBMAN_FMU_DIR/<id>/` when set (an unpacked `.fmu`: its
    /// `binaries/<platform>/<id>.<ext>` and `modelDescription.xml`, as an importer finds them),
    /// else `lib<id>.so` of the current cargo profile with `modelDescription/<id>.xml`.
    ///
    /// `cargo test` builds only the rlib of the package under test, so the cdylib must come
    /// from `cargo build` (the Makefile does both); a library older than the sources is refused.
    pub fn load(id: &str) -> Self {
        let (lib, xml, root) = locate(id, "MOBMAN_FMU_DIR", PLATFORM, "");
        let resources = root.unwrap_or_else(repo_root).join("resources");
        Self::from_files(id, &lib, &xml, &resources)
    }

    /// Loads the library `lib` with the model description `xml`; instances get `resources` as
    /// a `file:` URI (absolute, percent-encoded, a drive letter on Windows).
    pub fn from_files(id: &str, lib: &Path, xml: &str, resources: &Path) -> Self {
        let (guid, variables) = parse(xml);
        // SAFETY: loading our own FMU library; its initializers are Rust statics only.
        let library = unsafe { libloading::Library::new(lib) }
            .unwrap_or_else(|e| panic!("{}: {e}", lib.display()));
        let api = unsafe { Api::load(&library) }.unwrap_or_else(|e| panic!("missing symbol {e}"));
        let by_name = by_name(&variables);
        let absolute = std::path::absolute(resources).unwrap_or_else(|_| resources.to_path_buf());
        let resource_uri = mobman_fmi::uri::directory_uri(&absolute);
        Fmu {
            id: id.to_string(),
            api,
            guid,
            variables,
            by_name,
            resource_uri,
            _lib: library,
        }
    }

    /// A new instance named `name` with the right GUID, or `None` with the messages.
    pub fn try_instantiate(&self, name: &str, guid: &str) -> (Option<Instance<'_>>, Vec<Message>) {
        self.try_instantiate_as(name, guid, fmi2CoSimulation)
    }

    /// A Model Exchange instance (panics unless the FMU gives one).
    pub fn instantiate_me(&self, name: &str) -> Instance<'_> {
        let (inst, msgs) = self.try_instantiate_as(name, &self.guid, fmi2ModelExchange);
        inst.unwrap_or_else(|| panic!("fmi2Instantiate(ModelExchange) failed: {msgs:?}"))
    }

    /// An instance of the interface `kind` (`fmi2CoSimulation` or `fmi2ModelExchange`).
    pub fn try_instantiate_as(
        &self,
        name: &str,
        guid: &str,
        kind: fmi2Type,
    ) -> (Option<Instance<'_>>, Vec<Message>) {
        let sink = Box::new(Sink::default());
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(logger()),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*sink as *const Sink as *mut c_void,
        });
        let (n, g) = (CString::new(name).unwrap(), CString::new(guid).unwrap());
        let res = CString::new(self.resource_uri.clone()).unwrap();
        let c = unsafe {
            (self.api.instantiate)(
                n.as_ptr(),
                kind,
                g.as_ptr(),
                res.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        let messages = sink.0.lock().unwrap().clone();
        if c.is_null() {
            return (None, messages);
        }
        (
            Some(Instance {
                fmu: self,
                c,
                sink,
                _callbacks: callbacks,
            }),
            messages,
        )
    }

    pub fn instantiate(&self, name: &str) -> Instance<'_> {
        let (inst, msgs) = self.try_instantiate(name, &self.guid);
        inst.unwrap_or_else(|| panic!("fmi2Instantiate failed: {msgs:?}"))
    }

    /// A new Co-Simulation instance in step mode, every parameter at its default.
    pub fn initialized(&self, name: &str) -> Instance<'_> {
        let i = self.instantiate(name);
        i.initialize(&[]);
        i
    }
}

fn newest(dir: &Path) -> std::time::SystemTime {
    let mut t = std::time::UNIX_EPOCH;
    for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let p = e.path();
        let m = if p.is_dir() {
            newest(&p)
        } else {
            e.metadata().and_then(|m| m.modified()).unwrap_or(t)
        };
        t = t.max(m);
    }
    t
}

/// The crates (folders under `fmu/`) a library is built from: its own and the path
/// dependencies its `Cargo.toml` lists under `[dependencies]` (the packager only builds its
/// `package-<id>` binary, not the library).
fn library_sources(own: &str) -> Vec<String> {
    let manifest = std::fs::read_to_string(repo_root().join("fmu").join(own).join("Cargo.toml"))
        .unwrap_or_default();
    let mut out = vec![own.to_string()];
    let mut in_deps = false;
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            in_deps = line == "[dependencies]";
        } else if let (true, Some((_, rest))) = (in_deps, line.split_once("path = \"../")) {
            let dep = rest.split('"').next().unwrap_or_default();
            if dep != "packager" {
                out.push(dep.to_string());
            }
        }
    }
    for dep in &out {
        assert!(
            repo_root().join("fmu").join(dep).join("src").is_dir(),
            "fmu/{own}/Cargo.toml: no crate fmu/{dep}"
        );
    }
    out
}

/// Refuses a library older than the sources it is built from (its own crate and the crates it
/// depends on; another FMU's changes, or a shared crate it does not use, do not make it stale,
/// and cargo does not rebuild it for them).
fn check_fresh(lib: &Path, id: &str) {
    let built = std::fs::metadata(lib)
        .and_then(|m| m.modified())
        .unwrap_or_else(|e| {
            panic!(
                "{}: {e}; build it first: cargo build --release --workspace",
                lib.display()
            )
        });
    let own = id.trim_start_matches("mobman_");
    let src = library_sources(own)
        .iter()
        .map(|c| newest(&repo_root().join("fmu").join(c).join("src")))
        .max()
        .unwrap_or(std::time::UNIX_EPOCH);
    assert!(
        built >= src,
        "{} is older than the sources; rebuild it: cargo build --release --workspace (make test does)",
        lib.display()
    );
}

fn parse(xml: &str) -> (String, Vec<ScalarVariable>) {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    let (mut guid, mut vars) = (String::new(), Vec::new());
    let mut current: Option<ScalarVariable> = None;
    loop {
        match reader.read_event().expect("well-formed XML") {
            Event::Start(e) | Event::Empty(e) => match e.name().as_ref() {
                b"fmiModelDescription" => guid = attr(&e, "guid").unwrap_or_default(),
                b"ScalarVariable" => {
                    current = Some(ScalarVariable {
                        name: attr(&e, "name").unwrap_or_default(),
                        vr: attr(&e, "valueReference")
                            .and_then(|v| v.parse().ok())
                            .unwrap_or(u32::MAX),
                        causality: attr(&e, "causality").unwrap_or_else(|| "local".into()),
                        real: false,
                        start: None,
                        min: None,
                        max: None,
                    })
                }
                b"Real" | b"Integer" => {
                    if let Some(mut v) = current.take() {
                        v.real = e.name().as_ref() == b"Real";
                        let num = |a| attr(&e, a).and_then(|x| x.parse().ok());
                        (v.start, v.min, v.max) = (num("start"), num("min"), num("max"));
                        vars.push(v);
                    }
                }
                _ => {}
            },
            Event::Eof => break,
            _ => {}
        }
    }
    (guid, vars)
}

/// A live instance; freed on drop.
pub struct Instance<'a> {
    pub fmu: &'a Fmu,
    pub c: fmi2Component,
    sink: Box<Sink>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        unsafe { (self.fmu.api.free_instance)(self.c) };
    }
}

impl Instance<'_> {
    /// Messages logged since the last call of `take_messages`.
    pub fn take_messages(&self) -> Vec<Message> {
        std::mem::take(&mut *self.sink.0.lock().unwrap())
    }

    pub fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            (self.fmu.api.setup_experiment)(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        }
    }

    pub fn enter_init(&self) -> fmi2Status {
        unsafe { (self.fmu.api.enter_initialization_mode)(self.c) }
    }

    pub fn exit_init(&self) -> fmi2Status {
        unsafe { (self.fmu.api.exit_initialization_mode)(self.c) }
    }

    /// Set-up, initialization mode, the given reals, exit: ready to step. Panics on failure.
    pub fn initialize(&self, reals: &[(&str, f64)]) {
        assert_eq!(self.setup(0.0, None), fmi2Status::fmi2OK);
        assert_eq!(self.enter_init(), fmi2Status::fmi2OK);
        for (n, x) in reals {
            assert_eq!(
                self.set_reals(&[n], &[*x]),
                fmi2Status::fmi2OK,
                "{n}: {:?}",
                self.take_messages()
            );
        }
        assert_eq!(
            self.exit_init(),
            fmi2Status::fmi2OK,
            "{:?}",
            self.take_messages()
        );
    }

    pub fn set_reals(&self, names: &[&str], values: &[f64]) -> fmi2Status {
        let vrs = self.fmu.vrs(names);
        unsafe { (self.fmu.api.set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    pub fn set_integer(&self, name: &str, value: i32) -> fmi2Status {
        let vr = self.fmu.vr(name);
        unsafe { (self.fmu.api.set_integer)(self.c, &vr, 1, &value) }
    }

    /// The status of `fmi2GetReal` of `names`, and the values.
    pub fn try_reals(&self, names: &[&str]) -> (fmi2Status, Vec<f64>) {
        let vrs = self.fmu.vrs(names);
        let mut out = vec![f64::NAN; vrs.len()];
        let s =
            unsafe { (self.fmu.api.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }

    /// Reals by name; panics unless the call is OK.
    pub fn reals(&self, names: &[&str]) -> Vec<f64> {
        let (s, out) = self.try_reals(names);
        assert_eq!(
            s,
            fmi2Status::fmi2OK,
            "fmi2GetReal: {:?}",
            self.take_messages()
        );
        out
    }

    /// The names of every real variable, in model-description order.
    pub fn real_names(&self) -> Vec<&str> {
        let real = self.fmu.variables.iter().filter(|v| v.real);
        real.map(|v| v.name.as_str()).collect()
    }

    /// Every real variable, in model-description order (a fingerprint of the instance).
    pub fn all_reals(&self) -> Vec<f64> {
        self.reals(&self.real_names())
    }

    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (self.fmu.api.do_step)(self.c, t, h, 1) }
    }

    /// The serialized FMU state (a fingerprint that covers the model's internals too).
    pub fn serialized(&self) -> Vec<u8> {
        let api = &self.fmu.api;
        unsafe {
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            assert_eq!(
                (api.get_fmu_state)(self.c, &mut s),
                fmi2Status::fmi2OK,
                "{:?}",
                self.take_messages()
            );
            let mut n = 0usize;
            assert_eq!(
                (api.serialized_fmu_state_size)(self.c, s, &mut n),
                fmi2Status::fmi2OK
            );
            let mut buf = vec![0u8; n];
            assert_eq!(
                (api.serialize_fmu_state)(self.c, s, buf.as_mut_ptr() as *mut fmi2Byte, n),
                fmi2Status::fmi2OK
            );
            assert_eq!((api.free_fmu_state)(self.c, &mut s), fmi2Status::fmi2OK);
            assert!(s.is_null());
            buf
        }
    }

    /// Restores a serialized state.
    pub fn restore(&self, bytes: &[u8]) -> fmi2Status {
        let api = &self.fmu.api;
        unsafe {
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            let st = (api.deserialize_fmu_state)(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut s,
            );
            if st != fmi2Status::fmi2OK {
                return st;
            }
            let st = (api.set_fmu_state)(self.c, s);
            (api.free_fmu_state)(self.c, &mut s);
            st
        }
    }
}

#[cfg(test)]
mod freshness {
    #[test]
    fn a_library_is_checked_against_the_crates_it_is_built_from() {
        let car = super::library_sources("car_plant");
        assert_eq!(car, ["car_plant", "model", "fmi", "fmi2", "fmi3", "common"]);
        // The trajectory does not use the controller: a change there does not stale it.
        let traj = super::library_sources("trajectory");
        assert_eq!(
            traj,
            ["trajectory", "model", "fmi", "fmi2", "fmi3", "common"]
        );
        assert!(!traj.contains(&"controller".to_string()));
    }
}
