//! 6-DOF vehicle crash model of Elkady & Elmarakbi (2012) with its vehicle
//! dynamics control systems, exported as FMI 2.0 Co-Simulation FMUs.
//!
//! This crate is what the FMUs' shared library holds:
//! - [`physics`]: the crash plant, pure Rust;
//! - [`control`]: ABS and fuzzy active suspension, pure Rust;
//! - [`models`]: one file per FMU, mapping FMI variables to the above.
//!
//! The generic FMI 2.0 export layer is the crate `fmi2_export`
//! (crates/fmi2-export); the models, the tests and the tools name it by that
//! crate (`fmi2_export::fmi2`, `fmi2_export::description`), so that one thing
//! has one name. The packager, master and study are the crate `vdcs_tools`
//! (crates/vdcs-tools).
pub mod control;
pub mod models;
pub mod physics;
pub mod spec;

use fmi2_export::fmi2::ModelEntry;

/// The file name cargo gives this crate's cdylib; the packager copies it
/// into each FMU as binaries/linux64/<modelIdentifier>.so.
pub const LIBRARY_FILE: &str = "libvdcs_crash.so";

/// The project's FMUs: every model this library exports (the export
/// layer's conformance model is not one of them).
pub fn project_models() -> Vec<&'static ModelEntry> {
    models::registry().iter().collect()
}

/// The project's FMUs as FMI 3.0 (the same models as `project_models`).
pub fn project_models3() -> Vec<&'static fmi2_export::fmi3::ModelEntry> {
    models::registry3().iter().collect()
}

/// Every model with a golden modelDescription/fmi3/<id>.xml: the project's
/// and the export layer's conformance model, as FMI 3.0.
pub fn described_models3() -> Vec<&'static fmi2_export::fmi3::ModelEntry> {
    let mut v = project_models3();
    v.push(fmi2_export::fmi2::test_model::entry3());
    v
}

/// Every model with a golden modelDescription/<id>.xml: the project's and
/// the export layer's conformance model.
pub fn described_models() -> Vec<&'static ModelEntry> {
    let mut v = project_models();
    v.push(fmi2_export::fmi2::test_model::entry());
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conformance_model_is_not_a_project_fmu() {
        assert!(project_models()
            .iter()
            .all(|e| e.identifier != fmi2_export::fmi2::test_model::IDENTIFIER));
    }
}
