//! The FMI 2.0 dialect of `modelDescription.xml` and the GUID, generated from the variable
//! table (with the core's shared pieces: units and their types, categories, dependencies).

use crate::token::guid;
use mobman_fmi::variables::{Causality, Variable};
use mobman_fmi::xml::{self as x, empty, end, start, W};
use mobman_fmi::Edition;
use mobman_fmi::Model;

/// FMI 2.0 names a known by its 1-based index in `ModelVariables` (row `vr` is index `vr + 1`).
fn index(vr: u32) -> u32 {
    vr + 1
}

fn variable(w: &mut W, v: &Variable) -> std::io::Result<()> {
    start(w, "ScalarVariable", &x::refs(&x::variable_attributes(v)))?;
    let element = if v.is_real() { "Real" } else { "Integer" };
    empty(w, element, &x::refs(&x::value_attributes(v, index)))?;
    end(w, "ScalarVariable")
}

fn write<M: Model>() -> std::io::Result<String> {
    let identity = guid::<M>();
    let mut w = x::open_model_description::<M>(
        2,
        ("guid", &identity),
        &[("numberOfEventIndicators", "0")],
    )?;
    let id = M::INFO.model_identifier;
    let vars = x::rows::<M>();
    let dd = x::flag(M::PROVIDES_DIRECTIONAL_DERIVATIVE);
    // Each interface's own capabilities between what both state alike.
    let interface = |w: &mut W, name: &str, own: &[(&str, &str)]| {
        let head = [("modelIdentifier", id), ("needsExecutionTool", "false")];
        let tail = [
            ("canBeInstantiatedOnlyOncePerProcess", "false"),
            ("canNotUseMemoryManagementFunctions", "true"),
            ("canGetAndSetFMUstate", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", dd),
        ];
        let attrs: Vec<_> = head.iter().chain(own).chain(&tail).copied().collect();
        empty(w, name, &attrs)
    };
    if M::N_STATES > 0 {
        let own = [("completedIntegratorStepNotNeeded", "true")];
        interface(&mut w, "ModelExchange", &own)?;
    }
    let own = [
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canInterpolateInputs", "false"),
        ("maxOutputDerivativeOrder", "0"),
        ("canRunAsynchronuously", "false"),
    ];
    interface(&mut w, "CoSimulation", &own)?;
    x::unit_definitions(&mut w, vars, &[])?;
    x::type_definitions(&mut w, vars, &[], |w, name, attrs| {
        start(w, "SimpleType", &[("name", name)])?;
        empty(w, "Real", attrs)?;
        end(w, "SimpleType")
    })?;
    x::log_categories(&mut w, crate::state::Call::CATEGORIES)?;
    x::default_experiment::<M>(&mut w)?;

    start(&mut w, "ModelVariables", &[])?;
    for v in vars {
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
            let i = index(v.vr).to_string();
            let deps = x::deps_text(if initial { &v.initial_deps } else { &v.deps }, index);
            let mut attrs = vec![("index", i.as_str())];
            if let Some(d) = &deps {
                attrs.push(("dependencies", d));
            }
            empty(&mut w, "Unknown", &attrs)?;
        }
        end(&mut w, section)?;
    }
    end(&mut w, "ModelStructure")?;
    end(&mut w, "fmiModelDescription")?;
    Ok(x::finish(w))
}

/// The complete FMI 2.0 `modelDescription.xml` of model `M`.
pub fn model_description<M: Model>() -> String {
    write::<M>().expect("writing to memory cannot fail")
}
