//! The models this library exports as FMUs, one file each.
//!
//! Every model listed in `fmi2_export!` can be instantiated through the C ABI
//! (selected by GUID). The conformance model of the FMI layer is not listed:
//! it is exported by a library of its own (crates/fmi2-export/examples/fmi2_conformance.rs), so
//! that the FMUs users get hold only the project's models.
pub mod abs;
pub mod active_suspension;
pub mod plant;

use fmi2_export::fmi2::{family, Row};

/// One row per corner fR, fL, rR, rL (the order of every corner array of
/// the physics and the controllers): `row(k, corner)`.
fn per_corner<P, I, O>(row: impl Fn(usize, &'static str) -> Row<P, I, O>) -> Vec<Row<P, I, O>> {
    family(&crate::control::CORNERS, row)
}

fmi2_export::fmi2_export!(
    plant::CrashPlant,
    abs::AbsController,
    active_suspension::ActiveSuspension,
);
