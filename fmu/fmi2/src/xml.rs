//! `modelDescription.xml` and the GUID, generated from the variable table.

use crate::logger::CATEGORIES;
use crate::model::Model;
use crate::variables::{Causality, Deps, Start, Variability, Variable};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

/// SI base-unit exponents `(kg, m, s, rad)` of the unit names the tables may use.
fn base_unit(name: &str) -> Option<[i32; 4]> {
    Some(match name {
        "kg" => [1, 0, 0, 0],
        "m" => [0, 1, 0, 0],
        "s" => [0, 0, 1, 0],
        "rad" => [0, 0, 0, 1],
        "m/s" => [0, 1, -1, 0],
        "m/s2" => [0, 1, -2, 0],
        "rad/s" => [0, 0, -1, 1],
        "rad/s2" => [0, 0, -2, 1],
        "N.m" | "J" => [1, 2, -2, 0],
        "kg.m2" => [1, 2, 0, 0],
        "m4" => [0, 4, 0, 0],
        "1/s" => [0, 0, -1, 0],
        "1/s2" => [0, 0, -2, 0],
        _ => return None,
    })
}

/// Angle units get a degree display unit.
fn display_unit(unit: &str) -> Option<&'static str> {
    match unit {
        "rad" => Some("deg"),
        "rad/s" => Some("deg/s"),
        _ => None,
    }
}

fn causality_word(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

fn variability_word(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The interface as one canonical text, what the GUID is a hash of: per variable, one line of
/// fields in a fixed order, in the XML's words, with numbers as the hexadecimal bits of their
/// `f64` (exact, and independent of any formatting code).
pub fn interface_text<M: Model>() -> String {
    let bits = |x: f64| format!("{:016x}", x.to_bits());
    let mut s = format!("mobman-interface/2\n{}\n", M::info().model_identifier);
    for v in M::variables() {
        let (kind, start) = match v.start {
            Start::Real(x) => ("Real", bits(x)),
            Start::Integer(i) => ("Integer", i.to_string()),
        };
        let fields = [
            v.name.to_string(),
            v.vr.to_string(),
            causality_word(v.causality).into(),
            variability_word(v.variability).into(),
            kind.into(),
            start,
            bits(v.min),
            bits(v.max),
            v.unit.into(),
            v.derivative_of.map_or(String::new(), |d| d.to_string()),
        ];
        s += &fields.join(";");
        s.push('\n');
    }
    s
}

/// The GUID: a name-based UUID (v5) of the interface, so it changes whenever the interface does.
pub fn guid<M: Model>() -> String {
    let u = uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_OID, interface_text::<M>().as_bytes());
    format!("{{{u}}}")
}

fn deps_text(d: &Deps) -> Option<String> {
    Some(match d {
        Deps::All => return None,
        Deps::None => String::new(),
        Deps::On(list) => list
            .iter()
            .map(|vr| (vr + 1).to_string())
            .collect::<Vec<_>>()
            .join(" "),
    })
}

type W = Writer<Vec<u8>>;

fn empty(w: &mut W, name: &str, attrs: &[(&str, &str)]) -> std::io::Result<()> {
    let mut e = BytesStart::new(name);
    for a in attrs {
        e.push_attribute(*a);
    }
    w.write_event(Event::Empty(e))
}

fn start(w: &mut W, name: &str, attrs: &[(&str, &str)]) -> std::io::Result<()> {
    let mut e = BytesStart::new(name);
    for a in attrs {
        e.push_attribute(*a);
    }
    w.write_event(Event::Start(e))
}

fn end(w: &mut W, name: &str) -> std::io::Result<()> {
    w.write_event(Event::End(BytesEnd::new(name)))
}

fn variable(w: &mut W, v: &Variable) -> std::io::Result<()> {
    let vr = v.vr.to_string();
    let (causality, variability) = (causality_word(v.causality), variability_word(v.variability));
    let mut attrs = vec![
        ("name", v.name),
        ("valueReference", vr.as_str()),
        ("description", v.description),
        ("causality", causality),
        ("variability", variability),
    ];
    match v.causality {
        Causality::Parameter => attrs.push(("initial", "exact")),
        Causality::Output | Causality::Local => attrs.push(("initial", "calculated")),
        Causality::Input => {}
    }
    start(w, "ScalarVariable", &attrs)?;
    match v.start {
        Start::Real(x) => {
            let s = x.to_string();
            let (lo, hi) = (v.min.to_string(), v.max.to_string());
            let of = v.derivative_of.map(|vr| (vr + 1).to_string());
            let mut a: Vec<(&str, &str)> = Vec::new();
            if !v.is_computed() {
                a.push(("start", &s));
            }
            if let Some(of) = &of {
                a.push(("derivative", of));
            }
            if !v.unit.is_empty() {
                a.push(("unit", v.unit));
            }
            if let Some(d) = display_unit(v.unit) {
                a.push(("displayUnit", d));
            }
            if v.min.is_finite() {
                a.push(("min", &lo));
            }
            if v.max.is_finite() {
                a.push(("max", &hi));
            }
            empty(w, "Real", &a)?;
        }
        Start::Integer(i) => {
            let s = i.to_string();
            let (lo, hi) = (v.min as i32, v.max as i32);
            let (lo, hi) = (lo.to_string(), hi.to_string());
            let mut a: Vec<(&str, &str)> = vec![("start", &s)];
            if v.range().is_some() {
                a.push(("min", &lo));
                a.push(("max", &hi));
            }
            empty(w, "Integer", &a)?;
        }
    }
    end(w, "ScalarVariable")
}

fn write<M: Model>() -> std::io::Result<Vec<u8>> {
    let info = M::info();
    let vars = M::variables();
    let guid = guid::<M>();
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    start(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0"),
            ("modelName", info.model_name),
            ("guid", &guid),
            ("description", info.description),
            (
                "generationTool",
                concat!("mobman-fmi2 ", env!("CARGO_PKG_VERSION")),
            ),
            ("variableNamingConvention", "flat"),
            ("numberOfEventIndicators", "0"),
        ],
    )?;
    let dd = if M::PROVIDES_DIRECTIONAL_DERIVATIVE {
        "true"
    } else {
        "false"
    };
    if M::N_STATES > 0 {
        empty(
            &mut w,
            "ModelExchange",
            &[
                ("modelIdentifier", info.model_identifier),
                ("needsExecutionTool", "false"),
                ("completedIntegratorStepNotNeeded", "true"),
                ("canBeInstantiatedOnlyOncePerProcess", "false"),
                ("canNotUseMemoryManagementFunctions", "true"),
                ("canGetAndSetFMUstate", "true"),
                ("canSerializeFMUstate", "true"),
                ("providesDirectionalDerivative", dd),
            ],
        )?;
    }
    empty(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", info.model_identifier),
            ("needsExecutionTool", "false"),
            ("canHandleVariableCommunicationStepSize", "true"),
            ("canInterpolateInputs", "false"),
            ("maxOutputDerivativeOrder", "0"),
            ("canRunAsynchronuously", "false"),
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", dd),
        ],
    )?;

    let mut units: Vec<&str> = vars
        .iter()
        .map(|v| v.unit)
        .filter(|u| !u.is_empty())
        .collect();
    units.sort_unstable();
    units.dedup();
    start(&mut w, "UnitDefinitions", &[])?;
    for u in units {
        let exps = base_unit(u).unwrap_or_else(|| panic!("unit {u} has no base-unit definition"));
        start(&mut w, "Unit", &[("name", u)])?;
        let txt: Vec<String> = exps.iter().map(|e| e.to_string()).collect();
        let mut a: Vec<(&str, &str)> = Vec::new();
        for (k, (name, e)) in ["kg", "m", "s", "rad"].iter().zip(&exps).enumerate() {
            if *e != 0 {
                a.push((name, &txt[k]));
            }
        }
        empty(&mut w, "BaseUnit", &a)?;
        if let Some(d) = display_unit(u) {
            let factor = (180.0 / std::f64::consts::PI).to_string();
            empty(&mut w, "DisplayUnit", &[("name", d), ("factor", &factor)])?;
        }
        end(&mut w, "Unit")?;
    }
    end(&mut w, "UnitDefinitions")?;

    start(&mut w, "LogCategories", &[])?;
    for (name, description) in CATEGORIES {
        empty(
            &mut w,
            "Category",
            &[("name", name), ("description", description)],
        )?;
    }
    end(&mut w, "LogCategories")?;

    let (t0, t1, h) = info.default_experiment;
    let (t0, t1, h) = (t0.to_string(), t1.to_string(), h.to_string());
    empty(
        &mut w,
        "DefaultExperiment",
        &[("startTime", &t0), ("stopTime", &t1), ("stepSize", &h)],
    )?;

    start(&mut w, "ModelVariables", &[])?;
    for (i, v) in vars.iter().enumerate() {
        assert_eq!(
            v.vr as usize, i,
            "row {i} of the table has value reference {}",
            v.vr
        );
        variable(&mut w, v)?;
    }
    end(&mut w, "ModelVariables")?;

    start(&mut w, "ModelStructure", &[])?;
    let outputs: Vec<&Variable> = vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let derivatives: Vec<&Variable> = vars.iter().filter(|v| v.derivative_of.is_some()).collect();
    let computed: Vec<&Variable> = vars.iter().filter(|v| v.is_computed()).collect();
    for (section, list, initial) in [
        ("Outputs", &outputs, false),
        ("Derivatives", &derivatives, false),
        ("InitialUnknowns", &computed, true),
    ] {
        if list.is_empty() {
            continue;
        }
        start(&mut w, section, &[])?;
        for v in list.iter() {
            let index = (v.vr + 1).to_string();
            let deps = deps_text(if initial { &v.initial_deps } else { &v.deps });
            let mut attrs = vec![("index", index.as_str())];
            if let Some(d) = &deps {
                attrs.push(("dependencies", d));
            }
            empty(&mut w, "Unknown", &attrs)?;
        }
        end(&mut w, section)?;
    }
    end(&mut w, "ModelStructure")?;
    end(&mut w, "fmiModelDescription")?;
    let mut out = w.into_inner();
    out.push(b'\n');
    Ok(out)
}

/// The complete `modelDescription.xml` of model `M`.
pub fn model_description<M: Model>() -> String {
    let bytes = write::<M>().expect("writing to memory cannot fail");
    String::from_utf8(bytes).expect("the XML is UTF-8")
}
