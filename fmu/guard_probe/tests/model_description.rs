//! The probe's checked-in model description is what its variable table generates (an
//! integration test: the library's own test harness compiled the whole crate again for it).

use mobman_guard_probe::{Probe, MODEL_DESCRIPTION};

#[test]
fn model_description_is_generated_from_the_table() {
    assert!(
        MODEL_DESCRIPTION == mobman_fmi2::model_description::<Probe>(),
        "fmu/guard_probe/modelDescription.xml is stale"
    );
}

/// `cargo test -p mobman-guard-probe -- --ignored write_model_description` rewrites it
/// (`make model-descriptions`).
#[test]
#[ignore]
fn write_model_description() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription.xml");
    std::fs::write(path, mobman_fmi2::model_description::<Probe>()).unwrap();
}
