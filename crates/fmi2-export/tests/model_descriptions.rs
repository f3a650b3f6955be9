//! The layer's example models (the conformance model and Dahlquist) have
//! golden descriptions of their own, tests/modelDescription/<id>.xml: an
//! interface change of an example (and so a GUID change) is a visible diff.
//! Regenerate with
//!   UPDATE_MODEL_DESCRIPTIONS=1 cargo test --test model_descriptions
//! run from crates/fmi2-export.

use fmi2_export::description::validate::validate;
use fmi2_export::fmi2::ModelEntry;
use fmi2_export::packaging;
use std::path::PathBuf;

fn examples() -> Vec<&'static ModelEntry> {
    fmi2_example_models::example_models()
        .iter()
        .map(|(e, _)| *e)
        .collect()
}

#[test]
fn example_descriptions_match_the_code() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/modelDescription");
    if std::env::var_os("UPDATE_MODEL_DESCRIPTIONS").is_some() {
        packaging::write_descriptions(&dir, &examples()).unwrap();
    }
    let problems = packaging::check_descriptions(&dir, &examples());
    assert!(
        problems.is_empty(),
        "{}\nregenerate with UPDATE_MODEL_DESCRIPTIONS=1 cargo test --test model_descriptions (from crates/fmi2-export)",
        problems.join("\n")
    );
}

#[test]
fn every_example_table_follows_the_standard() {
    for e in examples() {
        let p = validate(e.description);
        assert!(p.is_empty(), "{}:\n{}", e.identifier, p.join("\n"));
    }
}
