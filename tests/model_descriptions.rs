//! modelDescription/<modelIdentifier>.xml in the repository must be what the
//! code generates: an interface change (and so a GUID change) is always a
//! visible diff. Regenerate with
//!   UPDATE_MODEL_DESCRIPTIONS=1 cargo test --test model_descriptions
//! or `cargo run --release --bin package -- --update-descriptions`.

use fmi2_export::description::validate::validate;
use fmi2_export::packaging;
use std::path::PathBuf;

#[test]
fn repository_descriptions_match_the_code() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    if std::env::var_os("UPDATE_MODEL_DESCRIPTIONS").is_some() {
        packaging::write_descriptions(&dir, &vdcs_crash::project_models()).unwrap();
    }
    let problems = packaging::check_descriptions(&dir, &vdcs_crash::project_models());
    assert!(
        problems.is_empty(),
        "{}\nregenerate with UPDATE_MODEL_DESCRIPTIONS=1 cargo test --test model_descriptions",
        problems.join("\n")
    );
}

#[test]
fn every_model_table_follows_the_standard() {
    for e in vdcs_crash::project_models() {
        let p = validate(e.description);
        assert!(p.is_empty(), "{}:\n{}", e.identifier, p.join("\n"));
    }
}

#[test]
fn guids_differ_between_models_and_are_in_the_xml() {
    let reg = vdcs_crash::project_models();
    for (i, a) in reg.iter().enumerate() {
        assert!(a.xml.contains(&format!("guid=\"{}\"", a.guid)));
        assert!(a
            .xml
            .contains(&format!("modelIdentifier=\"{}\"", a.identifier)));
        for b in &reg[i + 1..] {
            assert_ne!(a.guid, b.guid, "{} and {}", a.identifier, b.identifier);
        }
    }
}
