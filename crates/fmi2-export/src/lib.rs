//! FMI 2.0 and FMI 3.0 Co-Simulation export layer for models written in Rust.
//!
//! A model implements [`fmi2::Model`] (parameters in, one communication step,
//! outputs out) and describes its variables in a [`description`] table; the
//! [`fmi2_export!`] macro, invoked once in a cdylib, defines the standard's
//! 34 `fmi2*` C functions for the listed models, and [`fmi3_export!`] beside
//! it the 75 `fmi3*` functions of FMI 3.0 for the same models ([`fmi3`]);
//! [`packaging`] (feature `packaging`) writes the .fmu archive of either
//! version from that library and the same table.
//! Nothing in here knows which model it exports: see README.md. Two example
//! models prove it, outside this library (examples/models): the conformance
//! model and the Reference-FMUs' Dahlquist test equation.

// The conformance model (examples/models/src/conformance.rs) names this
// crate `fmi2_export`, as any model crate does; the unit tests compile it
// into their test build (`fmi2::test_model`), so the name must resolve here.
#[cfg(test)]
extern crate self as fmi2_export;

pub mod description;
pub mod fmi2;
pub mod fmi3;
#[cfg(feature = "packaging")]
pub mod packaging;

pub use fmi2::ModelError;

/// The README's Rust blocks, compiled and run as doc tests, so that the
/// model it shows newcomers keeps building against this crate.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeDoctests;
