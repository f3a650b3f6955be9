//! Crash plant physics: pure Rust, no FMI types.
//!
//! The 6-DOF lumped-parameter crash model of Elkady & Elmarakbi (2012) with
//! the printed equations re-derived from rigid-body kinematics (see
//! docs/model.md), an adaptive integrator with event location, and small
//! drivers for whole runs.

pub mod geometry;
pub mod integrator;
pub mod paper;
pub mod params;
pub mod plant;
pub mod rail;
pub mod scenario;
pub mod tyre;
pub mod vehicle;

pub use params::{Formulation, Scenario, VehicleParams, G};
pub use plant::{Maxima, Outputs, Plant, StepError};
pub use vehicle::Inputs;
#[cfg(test)]
mod tests;
