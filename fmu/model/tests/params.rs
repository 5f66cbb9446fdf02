//! Parameters: spec defaults, JSON round trip, and refusal of every non-physical field.

use mobman_model::{ParamError, Params};

#[test]
fn defaults_are_spec_section_1() {
    let p = Params::default();
    let want = [
        50.0, 4.0, 3.5, 1.417, 0.030, 0.036, 0.10, 0.30, 0.25, 0.30, 0.35, 0.15, 0.175,
    ];
    assert_eq!(p.to_array(), want);
    assert!(p.validate().is_ok());
    // Table I inertias (rounded to 1e-3) are those of uniform bodies (spec §1): rods of the
    // link lengths, and a 0.5 m x 0.3 m plate for the platform.
    assert!((p.m_1 * p.l_1 * p.l_1 / 12.0 - p.J_1).abs() <= 5e-4);
    assert!((p.m_2 * p.l_2 * p.l_2 / 12.0 - p.J_2).abs() <= 5e-4);
    assert!((p.m_0 * (0.5f64.powi(2) + 0.3f64.powi(2)) / 12.0 - p.J_0).abs() <= 5e-4);
}

#[test]
fn json_round_trip_with_spec_names() {
    let p = Params::default().paper_estimate();
    let json = serde_json::to_string(&p).unwrap();
    for name in Params::NAMES {
        assert!(
            json.contains(&format!("\"{name}\":")),
            "{name} missing in {json}"
        );
    }
    let back: Params = serde_json::from_str(&json).unwrap();
    assert_eq!(back, p);
    assert!(serde_json::from_str::<Params>(&json.replace("\"l_G\"", "\"l_g\"")).is_err());
}

#[test]
fn every_invalid_field_is_refused_with_its_name() {
    for (i, name) in Params::NAMES.iter().enumerate() {
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let mut a = Params::default().to_array();
            a[i] = bad;
            let err = Params::from_array(a).validate().unwrap_err();
            let field = match &err {
                ParamError::NotFinite { field, .. }
                | ParamError::NotPositive { field, .. }
                | ParamError::Singular { field } => *field,
                other => panic!("unexpected {other:?}"),
            };
            assert_eq!(field, *name);
            assert!(err.to_string().contains(name), "{err}");
        }
    }
    let p = Params {
        l_g: 0.0,
        ..Params::default()
    };
    assert_eq!(p.validate(), Err(ParamError::Singular { field: "l_G" }));
}

#[test]
fn access_by_name_and_the_paper_error_set() {
    let mut p = Params::default();
    assert_eq!(p.get("J_0"), Some(1.417));
    assert!(p.set("l_G", 0.3));
    assert_eq!(p.l_g, 0.3);
    assert!(!p.set("nope", 1.0));
    assert_eq!(p.get("nope"), None);
    let e = Params::default().paper_estimate();
    assert!((e.m_0 / 50.0 - 1.05).abs() < 1e-12 && (e.b / 0.30 - 0.97).abs() < 1e-12);
    assert!((e.l_c2 / 0.175 - 1.03).abs() < 1e-12 && (e.J_0 / 1.417 - 0.95).abs() < 1e-12);
}

/// Issue 14: each field's declared range is exactly what `validate` enforces.
#[test]
fn the_declared_ranges_are_the_enforced_ones() {
    for (i, (name, (min, max))) in Params::NAMES.iter().zip(Params::RANGES).enumerate() {
        let with = |x: f64| {
            let mut a = Params::default().to_array();
            a[i] = x;
            Params::from_array(a).validate()
        };
        assert!(min > 0.0 && min < Params::DEFAULTS[i] && Params::DEFAULTS[i] < max);
        assert!(
            with(min).is_ok() && with(max).is_ok(),
            "{name}: the bounds themselves"
        );
        for x in [min * (1.0 - 1e-12), max * (1.0 + 1e-12)] {
            assert!(
                matches!(with(x), Err(mobman_model::ParamError::OutOfRange { field, .. }) if field == *name),
                "{name} = {x}"
            );
        }
    }
}
