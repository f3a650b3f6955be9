//! One file per FMU: each maps FMI variables to a pure-Rust model.
//!
//! The exported list (the `fmi2_export!` invocation) belongs to the FMI
//! layer's branch; the integrator adds `plant::CrashPlant`,
//! `abs::AbsController` and `active_suspension::ActiveSuspension` to it when
//! merging.
pub mod abs;
pub mod active_suspension;
pub mod plant;
