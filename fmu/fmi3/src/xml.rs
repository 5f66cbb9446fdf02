//! The FMI 3.0 dialect of `modelDescription.xml` and the instantiation token, generated from
//! the same variable table as the 2.0 one (with the core's shared pieces): `Float64` and
//! `Int32` elements, the independent variable `time`, `<ModelStructure>` naming value
//! references.

use crate::token::{instantiation_token, time_vr};
use mobman_fmi::variables::{Causality, Variable};
use mobman_fmi::xml::{self as x, empty, end, start, W};
use mobman_fmi::Edition;
use mobman_fmi::Model;

/// A `Float64` or `Int32` variable: the same attributes as FMI 2.0's two elements, on one; a
/// derivative names its state by value reference.
fn variable(w: &mut W, v: &Variable) -> std::io::Result<()> {
    let mut a = x::variable_attributes(v);
    a.extend(x::value_attributes(v, |vr| vr));
    empty(
        w,
        if v.is_real() { "Float64" } else { "Int32" },
        &x::refs(&a),
    )
}

fn write<M: Model>() -> std::io::Result<String> {
    let identity = instantiation_token::<M>();
    let mut w = x::open_model_description::<M>(3, ("instantiationToken", &identity), &[])?;
    let id = M::INFO.model_identifier;
    let vars = x::rows::<M>();
    let dd = x::flag(M::PROVIDES_DIRECTIONAL_DERIVATIVE);
    let common = [
        ("modelIdentifier", id),
        ("needsExecutionTool", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canGetAndSetFMUState", "true"),
        ("canSerializeFMUState", "true"),
        ("providesDirectionalDerivatives", dd),
        ("providesAdjointDerivatives", dd),
    ];
    if M::N_STATES > 0 {
        let mut a = common.to_vec();
        a.push(("needsCompletedIntegratorStep", "false"));
        empty(&mut w, "ModelExchange", &a)?;
    }
    let mut a = common.to_vec();
    a.extend([
        ("canHandleVariableCommunicationStepSize", "true"),
        ("maxOutputDerivativeOrder", "0"),
        ("providesIntermediateUpdate", "false"),
        ("mightReturnEarlyFromDoStep", "false"),
        ("canReturnEarlyAfterIntermediateUpdate", "false"),
        ("hasEventMode", "false"),
    ]);
    empty(&mut w, "CoSimulation", &a)?;
    x::unit_definitions(&mut w, vars, &["s"])?;
    x::type_definitions(&mut w, vars, &["s"], |w, name, attrs| {
        let mut a = vec![("name", name)];
        a.extend_from_slice(attrs);
        empty(w, "Float64Type", &a)
    })?;
    x::log_categories(&mut w, crate::state::Call::CATEGORIES)?;
    x::default_experiment::<M>(&mut w)?;

    start(&mut w, "ModelVariables", &[])?;
    let tvr = time_vr::<M>().to_string();
    empty(
        &mut w,
        "Float64",
        &[
            ("name", "time"),
            ("valueReference", &tvr),
            ("description", "Simulation time"),
            ("causality", "independent"),
            ("variability", "continuous"),
            ("declaredType", x::type_name("s")),
        ],
    )?;
    for v in vars {
        variable(&mut w, v)?;
    }
    end(&mut w, "ModelVariables")?;

    start(&mut w, "ModelStructure", &[])?;
    let outputs = vars.iter().filter(|v| v.causality == Causality::Output);
    let derivatives = vars.iter().filter(|v| v.derivative_of.is_some());
    let computed = vars.iter().filter(|v| v.is_computed());
    let sections: [(&str, Vec<&Variable>, bool); 3] = [
        ("Output", outputs.collect(), false),
        ("ContinuousStateDerivative", derivatives.collect(), false),
        ("InitialUnknown", computed.collect(), true),
    ];
    for (element, list, initial) in sections {
        for v in list {
            let r = v.vr.to_string();
            let deps = x::deps_text(if initial { &v.initial_deps } else { &v.deps }, |vr| vr);
            let mut attrs = vec![("valueReference", r.as_str())];
            if let Some(d) = &deps {
                attrs.push(("dependencies", d));
            }
            empty(&mut w, element, &attrs)?;
        }
    }
    end(&mut w, "ModelStructure")?;
    end(&mut w, "fmiModelDescription")?;
    Ok(x::finish(w))
}

/// The complete FMI 3.0 `modelDescription.xml` of model `M`.
pub fn model_description<M: Model>() -> String {
    write::<M>().expect("writing to memory cannot fail")
}
