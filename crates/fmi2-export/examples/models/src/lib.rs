//! The FMI layer's example models, outside its library: the conformance
//! model (a first-order lag with every variable type and the faults a
//! conformance test needs) and the Reference-FMUs' Dahlquist test equation.
//! examples/fmi2_conformance.rs and examples/dahlquist.rs export each from
//! a cdylib of its own; the layer's tests (and the workspace's) pack them
//! with the entries here. Nothing of the layer imports them: the layer's
//! own unit tests compile conformance.rs into their test build only.

pub mod conformance;
pub mod dahlquist;

use fmi2_export::fmi2::ModelEntry;

/// The example models with the example (under crates/fmi2-export/examples/)
/// whose cdylib exports each.
pub fn example_models() -> [(&'static ModelEntry, &'static str); 2] {
    [
        (conformance::entry(), "fmi2_conformance"),
        (dahlquist::entry(), "dahlquist"),
    ]
}

/// The same example models as FMI 3.0 (the same libraries export both).
pub fn example_models3() -> [(&'static fmi2_export::fmi3::ModelEntry, &'static str); 2] {
    [
        (conformance::entry3(), "fmi2_conformance"),
        (dahlquist::entry3(), "dahlquist"),
    ]
}
