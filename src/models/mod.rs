//! The models this library exports as FMUs, one file each.
//!
//! Every model listed in `fmi2_export!` can be instantiated through the C ABI
//! (selected by GUID). The conformance model of the FMI layer is listed too,
//! so that the tests can pack and exercise it, but the packager does not
//! write it to fmus/ (see `packaging::project_models`).
pub mod abs;
pub mod active_suspension;
pub mod plant;

crate::fmi2_export!(
    crate::fmi2::test_model::Conformance,
    plant::CrashPlant,
    abs::AbsController,
    active_suspension::ActiveSuspension,
);
