//! What both dialects of `modelDescription.xml` share: the writer, the unit definitions, the
//! dependency lists and the interface text the GUID / instantiation token is a hash of.

use crate::model::Model;
use crate::variables::{Causality, Deps, Start, Variability, Variable};
use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
pub use quick_xml::Writer;

/// Each unit name the tables may use: its SI base-unit exponents `(kg, m, s, rad)`, and the
/// name and quantity of the type definition that carries it (importers such as fmi-sim read
/// units only there, so variables name their unit through `declaredType`).
fn unit_entry(name: &str) -> Option<([i32; 4], &'static str, Option<&'static str>)> {
    let q = |n: &'static str| (n, Some(n));
    let (exps, (type_name, quantity)) = match name {
        "kg" => ([1, 0, 0, 0], q("Mass")),
        "m" => ([0, 1, 0, 0], q("Length")),
        "s" => ([0, 0, 1, 0], q("Time")),
        "rad" => ([0, 0, 0, 1], q("Angle")),
        "m/s" => ([0, 1, -1, 0], q("Velocity")),
        "m/s2" => ([0, 1, -2, 0], q("Acceleration")),
        "rad/s" => ([0, 0, -1, 1], q("AngularVelocity")),
        "rad/s2" => ([0, 0, -2, 1], q("AngularAcceleration")),
        "N.m" => ([1, 2, -2, 0], q("Torque")),
        "J" => ([1, 2, -2, 0], q("Energy")),
        "N" => ([1, 1, -2, 0], q("Force")),
        "N/m" => ([1, 0, -2, 0], q("TranslationalSpringConstant")),
        "N.s/m" => ([1, 0, -1, 0], q("TranslationalDampingConstant")),
        "kg.m2" => ([1, 2, 0, 0], q("MomentOfInertia")),
        "m4" => ([0, 4, 0, 0], q("SecondMomentOfArea")),
        // The error dynamics' gains: no physical quantity, only a unit.
        "1/s" => ([0, 0, -1, 0], ("PerSecond", None)),
        "1/s2" => ([0, 0, -2, 0], ("PerSecondSquared", None)),
        _ => return None,
    };
    Some((exps, type_name, quantity))
}

fn entry(unit: &str) -> ([i32; 4], &'static str, Option<&'static str>) {
    unit_entry(unit).unwrap_or_else(|| panic!("unit {unit} has no base-unit definition"))
}

/// The name of the type definition of `unit` (what a variable's `declaredType` says).
pub fn type_name(unit: &str) -> &'static str {
    entry(unit).1
}

/// Angle units get a degree display unit.
pub fn display_unit(unit: &str) -> Option<&'static str> {
    match unit {
        "rad" => Some("deg"),
        "rad/s" => Some("deg/s"),
        _ => None,
    }
}

/// Every unit the table uses and `extra`, sorted, once each.
fn units<'a>(vars: &'a [Variable], extra: &[&'a str]) -> Vec<&'a str> {
    let mut units: Vec<&str> = vars
        .iter()
        .map(|v| v.unit)
        .chain(extra.iter().copied())
        .filter(|u| !u.is_empty())
        .collect();
    units.sort_unstable();
    units.dedup();
    units
}

pub fn causality_word(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

pub fn variability_word(v: Variability) -> &'static str {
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
    let mut s = format!("mobman-interface/2\n{}\n", M::INFO.model_identifier);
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

/// A name-based UUID (v5) of `text`, in braces: changes whenever the text does.
pub fn uuid_of(text: &str) -> String {
    let u = uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_OID, text.as_bytes());
    format!("{{{u}}}")
}

/// A dependency list as the attribute's text, `to_ref` naming each known (FMI 2.0: its
/// 1-based index, FMI 3.0: its value reference); `None` for "all" (attribute left out).
pub fn deps_text(d: &Deps, to_ref: impl Fn(u32) -> u32) -> Option<String> {
    Some(match d {
        Deps::All => return None,
        Deps::None => String::new(),
        Deps::On(list) => list
            .iter()
            .map(|&vr| to_ref(vr).to_string())
            .collect::<Vec<_>>()
            .join(" "),
    })
}

pub type W = Writer<Vec<u8>>;

fn element<'a>(name: &'a str, attrs: &[(&str, &str)]) -> BytesStart<'a> {
    let mut e = BytesStart::new(name);
    for a in attrs {
        e.push_attribute(*a);
    }
    e
}

pub fn empty(w: &mut W, name: &str, attrs: &[(&str, &str)]) -> std::io::Result<()> {
    w.write_event(Event::Empty(element(name, attrs)))
}

pub fn start(w: &mut W, name: &str, attrs: &[(&str, &str)]) -> std::io::Result<()> {
    w.write_event(Event::Start(element(name, attrs)))
}

pub fn end(w: &mut W, name: &str) -> std::io::Result<()> {
    w.write_event(Event::End(BytesEnd::new(name)))
}

/// A writer with the XML declaration written.
pub fn writer() -> std::io::Result<W> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    Ok(w)
}

/// The finished document as a string, with a final newline.
pub fn finish(w: W) -> String {
    let mut out = w.into_inner();
    out.push(b'\n');
    String::from_utf8(out).expect("the XML is UTF-8")
}

/// `<UnitDefinitions>` of every unit the table uses and of `extra` (the same element in both
/// dialects).
pub fn unit_definitions(w: &mut W, vars: &[Variable], extra: &[&str]) -> std::io::Result<()> {
    start(w, "UnitDefinitions", &[])?;
    for u in units(vars, extra) {
        let exps = entry(u).0;
        start(w, "Unit", &[("name", u)])?;
        let txt: Vec<String> = exps.iter().map(|e| e.to_string()).collect();
        let mut a: Vec<(&str, &str)> = Vec::new();
        for (k, (name, e)) in ["kg", "m", "s", "rad"].iter().zip(&exps).enumerate() {
            if *e != 0 {
                a.push((name, &txt[k]));
            }
        }
        empty(w, "BaseUnit", &a)?;
        if let Some(d) = display_unit(u) {
            let factor = (180.0 / std::f64::consts::PI).to_string();
            empty(w, "DisplayUnit", &[("name", d), ("factor", &factor)])?;
        }
        end(w, "Unit")?;
    }
    end(w, "UnitDefinitions")
}

/// `<TypeDefinitions>`: one real type per unit of `units_of` (the table's and `extra`), named
/// by [`type_name`], with its quantity, unit and display unit; `one` writes a type in the
/// dialect's element (FMI 2.0's `SimpleType` around `Real`, FMI 3.0's `Float64Type`) from
/// its name and those attributes.
pub fn type_definitions(
    w: &mut W,
    vars: &[Variable],
    extra: &[&str],
    one: impl Fn(&mut W, &str, &[(&str, &str)]) -> std::io::Result<()>,
) -> std::io::Result<()> {
    start(w, "TypeDefinitions", &[])?;
    for u in units(vars, extra) {
        let (_, name, quantity) = entry(u);
        let mut a = Vec::new();
        if let Some(q) = quantity {
            a.push(("quantity", q));
        }
        a.push(("unit", u));
        if let Some(d) = display_unit(u) {
            a.push(("displayUnit", d));
        }
        one(w, name, &a)?;
    }
    end(w, "TypeDefinitions")
}

/// `<LogCategories>` of a front-end's list.
pub fn log_categories(w: &mut W, categories: &[crate::logger::Category]) -> std::io::Result<()> {
    start(w, "LogCategories", &[])?;
    for (name, description) in categories {
        empty(
            w,
            "Category",
            &[("name", name), ("description", description)],
        )?;
    }
    end(w, "LogCategories")
}

/// `<DefaultExperiment>` of the model.
pub fn default_experiment<M: Model>(w: &mut W) -> std::io::Result<()> {
    let (t0, t1, h) = M::INFO.default_experiment;
    let (t0, t1, h) = (t0.to_string(), t1.to_string(), h.to_string());
    empty(
        w,
        "DefaultExperiment",
        &[("startTime", &t0), ("stopTime", &t1), ("stepSize", &h)],
    )
}

/// The table's rows, checked to be in value-reference order (row `i` has value reference `i`).
pub fn rows<M: Model>() -> &'static [Variable] {
    let vars = M::variables();
    for (i, v) in vars.iter().enumerate() {
        assert_eq!(
            v.vr as usize, i,
            "row {i} of the table has value reference {}",
            v.vr
        );
    }
    vars
}

/// The attributes of a variable's value, the same in both dialects (FMI 2.0's `Real` or
/// `Integer` element, FMI 3.0's `Float64` or `Int32` variable): `start` (not of computed ones),
/// `derivative` (the state's reference as the dialect names it: `state_ref`), the
/// `declaredType` that gives its unit (and the `deg` display unit of angles), `min`, `max`.
pub fn value_attributes(
    v: &Variable,
    state_ref: impl Fn(u32) -> u32,
) -> Vec<(&'static str, String)> {
    let mut a = Vec::new();
    match v.start {
        Start::Real(s) => {
            if !v.is_computed() {
                a.push(("start", s.to_string()));
            }
            if let Some(of) = v.derivative_of {
                a.push(("derivative", state_ref(of).to_string()));
            }
            if !v.unit.is_empty() {
                a.push(("declaredType", type_name(v.unit).to_string()));
            }
            if v.min.is_finite() {
                a.push(("min", v.min.to_string()));
            }
            if v.max.is_finite() {
                a.push(("max", v.max.to_string()));
            }
        }
        Start::Integer(i) => {
            a.push(("start", i.to_string()));
            if v.range().is_some() {
                a.push(("min", (v.min as i32).to_string()));
                a.push(("max", (v.max as i32).to_string()));
            }
        }
    }
    a
}

/// The fixed attributes of a variable in both dialects: name, value reference, description,
/// causality, variability, and `initial` where the causality has one.
pub fn variable_attributes(v: &Variable) -> Vec<(&'static str, String)> {
    let mut a = vec![
        ("name", v.name.to_string()),
        ("valueReference", v.vr.to_string()),
        ("description", v.description.to_string()),
        ("causality", causality_word(v.causality).to_string()),
        ("variability", variability_word(v.variability).to_string()),
    ];
    match v.causality {
        Causality::Parameter => a.push(("initial", "exact".to_string())),
        Causality::Output | Causality::Local => a.push(("initial", "calculated".to_string())),
        Causality::Input => {}
    }
    a
}

/// Borrowed views of owned attributes, for the writer.
pub fn refs<'a>(attrs: &'a [(&'static str, String)]) -> Vec<(&'static str, &'a str)> {
    attrs.iter().map(|(k, v)| (*k, v.as_str())).collect()
}

/// `"true"` or `"false"`.
pub fn flag(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

/// A writer with `<fmiModelDescription>` opened, with the attributes both dialects write in
/// their order: the version (`edition`.0), the name, the identity (`guid` or `instantiationToken`
/// and its value), the description, the generating front-end, flat names; then the dialect's
/// `extra`.
pub fn open_model_description<M: Model>(
    edition: u8,
    identity: (&str, &str),
    extra: &[(&str, &str)],
) -> std::io::Result<W> {
    let info = M::INFO;
    let version = format!("{edition}.0");
    // The front-ends are versioned with the core (one workspace version).
    let tool = format!("mobman-fmi{edition} {}", env!("CARGO_PKG_VERSION"));
    let mut attrs = vec![
        ("fmiVersion", version.as_str()),
        ("modelName", info.model_name),
        identity,
        ("description", info.description),
        ("generationTool", tool.as_str()),
        ("variableNamingConvention", "flat"),
    ];
    attrs.extend_from_slice(extra);
    let mut w = writer()?;
    start(&mut w, "fmiModelDescription", &attrs)?;
    Ok(w)
}
