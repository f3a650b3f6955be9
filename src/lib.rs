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

/// The project's FMUs: every model this library exports, each with a
/// golden modelDescription/<id>.xml. (The export layer's example models
/// are the layer's own: crates/fmi2-export/tests/modelDescription.)
pub fn project_models() -> Vec<&'static ModelEntry> {
    models::registry().iter().collect()
}

/// The project's FMUs as FMI 3.0 (the same models as `project_models`).
pub fn project_models3() -> Vec<&'static fmi2_export::fmi3::ModelEntry> {
    models::registry3().iter().collect()
}
