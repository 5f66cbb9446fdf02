//! The evidence an `.fmu` carries (FMI-LS-REF, `org.fmi-standard.fmi-ls-ref`): a manifest
//! `extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml` listing, with their roles, the
//! parameter sets (SSV), the experiments (our JSON format, `docs/reference/experiments.md`), their
//! reference results (CSV), the specification and `documentation/fmi-ls-ref.txt`.
//!
//! The experiments are the same for every FMU of a role, derived from its variable table: a
//! smoke test (the first half second) and a validation (the default experiment's 8 s), driven by
//! the inputs the closed loop of the paper's scenario gave this FMU, in Co-Simulation and, for an
//! FMU with states, in Model Exchange. Their inputs and results are files of the FMU crate's
//! `references/` folder, written by `make references` from runs of the FMUs.

use crate::escape;
use mobman_fmi::{Causality, Model, Start};
use std::path::Path;

/// The layered standard's folder inside the `.fmu`.
pub const FOLDER: &str = "extra/org.fmi-standard.fmi-ls-ref";
/// The manifest's name in [`FOLDER`].
pub const MANIFEST: &str = "fmi-ls-manifest.xml";
/// The version of FMI-LS-REF the manifest follows.
pub const LS_VERSION: &str = "1.0.0-beta.1";
/// The description the standard's schema fixes for the root element.
pub const LS_DESCRIPTION: &str =
    "Layered Standard providing information on related files included in an FMU.";
/// The MIME type of our experiment files (not MA-HS-Experiments, whose format they are not).
pub const EXPERIMENT_TYPE: &str = "application/x-mobman-experiment+json";
/// The version of the experiment format.
pub const EXPERIMENT_FORMAT: &str = "1.0";
/// The input file of every experiment of an FMU with inputs (in the crate's `references/` and
/// in [`FOLDER`]).
pub const INPUTS: &str = "validation_in.csv";
/// Where the smoke test stops (s).
pub const SMOKE_STOP: f64 = 0.5;
/// Every experiment's result (and the inputs) are sampled this often (s); the run steps at the
/// default experiment's step.
pub const OUTPUT_INTERVAL: f64 = 0.02;
/// Relative tolerance of every experiment: fixed steps (Co-Simulation; explicit Euler in Model
/// Exchange) make a run repeat to the last bits on one platform; the tolerance covers another
/// libm, another importer's arithmetic and the results' 12 significant digits (a relative
/// change of 1e-12 in the inputs moves the outputs by about 1e-10).
pub const TOLERANCE: f64 = 1e-6;
/// Absolute floor of the tolerance, for signals that are rounding noise about zero (the
/// constraint residual).
pub const ABSOLUTE_TOLERANCE: f64 = 1e-12;

/// The FMI interface an experiment runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

/// What an experiment is for: FMI-LS-REF's sub-roles of `experiment`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Purpose {
    SmokeTest,
    Validation,
}

impl Purpose {
    fn role(self) -> &'static str {
        match self {
            Purpose::SmokeTest => "experiment/smoke-test",
            Purpose::Validation => "experiment/validation",
        }
    }
}

/// One experiment of an FMU.
#[derive(Debug, Clone)]
pub struct Experiment {
    /// File stem: `<name>.json`, its result `<name>_ref.csv`.
    pub name: String,
    pub purpose: Purpose,
    pub interface: Interface,
    pub stop_time: f64,
    pub step_size: f64,
    /// The input file, when the FMU has inputs.
    pub inputs: Option<&'static str>,
}

impl Experiment {
    /// The reference result's file name.
    pub fn result(&self) -> String {
        format!("{}_ref.csv", self.name)
    }

    /// The experiment file (our format, `docs/reference/experiments.md`).
    pub fn json(&self, description: &str) -> String {
        let mut doc = serde_json::json!({
            "format": "mobman-experiment",
            "version": EXPERIMENT_FORMAT,
            "description": description,
            "interfaceType": match self.interface {
                Interface::CoSimulation => "CoSimulation",
                Interface::ModelExchange => "ModelExchange",
            },
            "startTime": 0.0,
            "stopTime": self.stop_time,
            "stepSize": self.step_size,
            "outputInterval": OUTPUT_INTERVAL,
            "parameters": ["nominal.ssv"],
            "result": self.result(),
            "tolerance": {"relative": TOLERANCE, "absolute": ABSOLUTE_TOLERANCE},
        });
        if let Some(inputs) = self.inputs {
            doc["inputs"] = inputs.into();
        }
        if self.interface == Interface::ModelExchange {
            doc["solver"] = serde_json::json!({"name": "Euler"});
        }
        serde_json::to_string_pretty(&doc).expect("JSON of plain values") + "\n"
    }
}

/// The experiments of `M`, from its table: whether it has inputs, states (Model Exchange) and
/// its default experiment.
pub fn experiments<M: Model>() -> Vec<Experiment> {
    let (_, stop, step) = M::INFO.default_experiment;
    let inputs = M::variables()
        .iter()
        .any(|v| v.causality == Causality::Input)
        .then_some(INPUTS);
    let mut interfaces = vec![(Interface::CoSimulation, "")];
    if M::N_STATES > 0 {
        interfaces.push((Interface::ModelExchange, "-me"));
    }
    let mut out = Vec::new();
    for (interface, suffix) in interfaces {
        for (purpose, stem, stop_time) in [
            (Purpose::SmokeTest, "smoke-test", SMOKE_STOP),
            (Purpose::Validation, "validation", stop),
        ] {
            out.push(Experiment {
                name: format!("{stem}{suffix}"),
                purpose,
                interface,
                stop_time,
                step_size: step,
                inputs,
            });
        }
    }
    out
}

fn experiment_description(e: &Experiment, has_inputs: bool) -> String {
    let what = match e.purpose {
        Purpose::SmokeTest => "Smoke test: the first half second",
        Purpose::Validation => "Validation: the paper's 8 s scenario",
    };
    let how = match e.interface {
        Interface::CoSimulation => "Co-Simulation",
        Interface::ModelExchange => "Model Exchange (explicit Euler at the step)",
    };
    let driven = if has_inputs {
        ", driven by the inputs the closed loop gave this FMU"
    } else {
        ""
    };
    format!("{what} in {how}{driven}, nominal parameters")
}

/// An SSP 1.0 parameter set (SSV) of `values` by name, for `M`'s parameters.
pub fn ssv<M: Model>(name: &str, description: &str, values: &[(&str, Start)]) -> String {
    let mut rows = String::new();
    for (n, v) in values {
        let value = match v {
            Start::Real(x) => format!("<ssv:Real value=\"{x:?}\"/>"),
            Start::Integer(i) => format!("<ssv:Integer value=\"{i}\"/>"),
        };
        rows.push_str(&format!(
            "    <ssv:Parameter name=\"{}\">{value}</ssv:Parameter>\n",
            escape(n)
        ));
    }
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <ssv:ParameterSet xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         version=\"1.0\" name=\"{}\" description=\"{}\">\n  <ssv:Parameters>\n{rows}  </ssv:Parameters>\n\
         </ssv:ParameterSet>\n",
        escape(name),
        escape(description)
    )
}

/// `M`'s parameters at their start values (spec §1's nominal values).
pub fn nominal<M: Model>() -> Vec<(&'static str, Start)> {
    M::variables()
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .map(|v| (v.name, v.start))
        .collect()
}

/// The nominal set with each parameter named in `errors` off by its relative error: the
/// paper's 3-5 % estimates for a controller.
pub fn with_errors<M: Model>(errors: &[(&str, f64)]) -> Vec<(&'static str, Start)> {
    nominal::<M>()
        .into_iter()
        .map(|(n, v)| match (errors.iter().find(|(e, _)| *e == n), v) {
            (Some((_, e)), Start::Real(x)) => (n, Start::Real(x * (1.0 + e))),
            _ => (n, v),
        })
        .collect()
}

/// One `<Related>` entry of the manifest.
struct Related {
    mime: &'static str,
    source: String,
    role: &'static str,
    description: String,
}

fn manifest(related: &[Related]) -> String {
    let mut rows = String::new();
    for r in related {
        rows.push_str(&format!(
            "  <Related type=\"{}\" source=\"{}\" role=\"{}\" description=\"{}\"/>\n",
            r.mime,
            escape(&r.source),
            r.role,
            escape(&r.description)
        ));
    }
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
         <fmiReferences xmlns:fmi-ls=\"http://fmi-standard.org/fmi-ls-manifest\" \
         fmi-ls:fmi-ls-name=\"org.fmi-standard.fmi-ls-ref\" fmi-ls:fmi-ls-version=\"{LS_VERSION}\" \
         fmi-ls:fmi-ls-description=\"{LS_DESCRIPTION}\">\n{rows}</fmiReferences>\n"
    )
}

/// The reference files an FMU crate keeps (`references/`): the inputs, when `M` has any, and
/// every experiment's result; `None` for what is missing.
fn read_reference(dir: &Path, name: &str) -> std::io::Result<Vec<u8>> {
    std::fs::read(dir.join(name)).map_err(|e| {
        std::io::Error::new(
            e.kind(),
            format!(
                "{}: {e} (write the reference results: make references)",
                dir.join(name).display()
            ),
        )
    })
}

/// Every file of the evidence as `(path in the .fmu, bytes)`: the manifest and what it lists.
/// `references` is the FMU crate's `references/` folder; `estimates`, for a controller, the
/// paper's relative errors of its estimates; `draft` leaves out the inputs and results (the
/// first step of `make references`, which writes them).
pub fn files<M: Model>(
    references: &Path,
    estimates: Option<&[(&str, f64)]>,
    draft: bool,
) -> std::io::Result<Vec<(String, Vec<u8>)>> {
    let id = M::INFO.model_identifier;
    let inside = |name: &str| format!("{FOLDER}/{name}");
    let mut related = Vec::new();
    let mut out = Vec::new();
    related.push(Related {
        mime: "application/x-ssp-parameter-set",
        source: "nominal.ssv".into(),
        role: "parameter",
        description: "The nominal parameters (the FMU's start values)".into(),
    });
    out.push((
        inside("nominal.ssv"),
        ssv::<M>("nominal", "the FMU's start values", &nominal::<M>()).into_bytes(),
    ));
    if let Some(errors) = estimates {
        related.push(Related {
            mime: "application/x-ssp-parameter-set",
            source: "estimates.ssv".into(),
            role: "parameter",
            description: "The paper's estimates: the nominal values off by 3-5 %".into(),
        });
        let values = with_errors::<M>(errors);
        out.push((
            inside("estimates.ssv"),
            ssv::<M>("estimates", "the paper's 3-5 % estimate set", &values).into_bytes(),
        ));
    }
    let experiments = experiments::<M>();
    let has_inputs = experiments.iter().any(|e| e.inputs.is_some());
    if has_inputs && !draft {
        related.push(Related {
            mime: "text/csv",
            source: INPUTS.into(),
            role: "testcase",
            description: "The inputs of the experiments: what the closed loop gave this FMU".into(),
        });
        out.push((inside(INPUTS), read_reference(references, INPUTS)?));
    }
    for e in &experiments {
        let description = experiment_description(e, has_inputs);
        related.push(Related {
            mime: EXPERIMENT_TYPE,
            source: format!("{}.json", e.name),
            role: e.purpose.role(),
            description: description.clone(),
        });
        out.push((
            inside(&format!("{}.json", e.name)),
            e.json(&description).into_bytes(),
        ));
        if !draft {
            related.push(Related {
                mime: "text/csv",
                source: e.result(),
                role: "result",
                description: format!("The reference result of {}.json", e.name),
            });
            out.push((
                inside(&e.result()),
                read_reference(references, &e.result())?,
            ));
        }
    }
    related.push(Related {
        mime: "text/html",
        source: "../../documentation/index.html".into(),
        role: "specification",
        description: "The interface: every variable with its unit, causality and start".into(),
    });
    related.push(Related {
        mime: "text/plain",
        source: "../../documentation/fmi-ls-ref.txt".into(),
        role: "document",
        description: "What the experiments check and what deviation to expect".into(),
    });
    related.push(Related {
        mime: "text/csv",
        source: format!("../../documentation/{id}_ref.csv"),
        role: "result",
        description: "The default experiment's output (no inputs, start values)".into(),
    });
    out.push((
        "documentation/fmi-ls-ref.txt".into(),
        guide::<M>(&experiments, estimates.is_some()).into_bytes(),
    ));
    out.insert(0, (inside(MANIFEST), manifest(&related).into_bytes()));
    Ok(out)
}

/// `documentation/fmi-ls-ref.txt`: what the experiments check, how to run them and what
/// deviation to expect (the standard's recommendation).
fn guide<M: Model>(experiments: &[Experiment], estimates: bool) -> String {
    let id = M::INFO.model_identifier;
    let mut list = String::new();
    for e in experiments {
        list.push_str(&format!(
            "  {:<21} {}\n  {:<21} compared with {}\n",
            format!("{}.json", e.name),
            experiment_description(e, e.inputs.is_some()),
            "",
            e.result(),
        ));
    }
    let inputs = if experiments.iter().any(|e| e.inputs.is_some()) {
        format!(
            "\nThe inputs ({INPUTS}) are the signals this FMU received in the paper's closed loop\n\
             (the plant, controller and trajectory FMUs at 1 ms steps, exact parameters), every\n\
             {OUTPUT_INTERVAL} s; between rows they are interpolated linearly. In Co-Simulation the\n\
             inputs of t are set before the step from t and the outputs read after it (at t + h,\n\
             computed with the inputs held over the step), as fmpy does; in Model Exchange the\n\
             inputs of t are set at the start of each Euler step.\n"
        )
    } else {
        String::new()
    };
    let estimates = if estimates {
        "  estimates.ssv    the paper's estimate set: the nominal values off by 3-5 %\n"
    } else {
        ""
    };
    format!(
        "{id}: reference files (FMI-LS-REF {LS_VERSION})\n\
         \n\
         extra/org.fmi-standard.fmi-ls-ref/fmi-ls-manifest.xml lists the files below with their\n\
         roles. Parameter sets (SSP 1.0 parameter values, applied by name):\n\
         \n  nominal.ssv      the FMU's start values (the specification's nominal parameters)\n\
         {estimates}\n\
         Experiments ({EXPERIMENT_TYPE}: start, stop, step, parameter sets, inputs, the\n\
         result and the tolerance; the format is described in the mobman documentation,\n\
         docs/reference/experiments.md):\n\
         \n{list}{inputs}\n\
         A result passes when every signal at every time of the reference result satisfies\n\
         |simulated - reference| <= {ABSOLUTE_TOLERANCE:e} + {TOLERANCE:e} * (|reference| + max |reference|),\n\
         the maximum taken over that signal.\n\
         \n\
         Expected deviation: every experiment steps at fixed steps (Co-Simulation at the\n\
         communication step; Model Exchange by explicit Euler at the same step, the inputs set\n\
         at the start of each step), so a run repeats to the last bits on the same platform.\n\
         Across platforms, libm's sin and cos and the order of floating-point operations may\n\
         differ in the last bits; the results keep 12 significant digits; both stay far below\n\
         the tolerance (a relative change of 1e-12 in the inputs moves the outputs by about\n\
         1e-10). An error-controlled solver in Model Exchange integrates more accurately than\n\
         Euler and differs from the Euler result by up to a few hundredths (radians, metres)\n\
         over the 8 s: that is the Euler result's own error, not the FMU's. A deviation\n\
         beyond the tolerance in a fixed-step run means the FMU does not compute what was\n\
         measured: a changed parameter, a changed binary, or an importer that applies inputs\n\
         or parameters differently.\n\
         \n\
         documentation/{id}_ref.csv is the default experiment's output (start values, no\n\
         inputs), every {OUTPUT_INTERVAL} s, computed independently of the FMU's code.\n\
         \n\
         To run every experiment: mobman verify {id}.fmu (the mobman test-bench).\n"
    )
}
