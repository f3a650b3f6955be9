//! The FMI layer's conformance model as a shared library of its own, so
//! that the test model stays out of the project's FMUs (their library
//! exports only CrashPlant, AbsController and ActiveSuspension).
//!
//! It compiles the generic layer (src/fmi2) and the description code
//! (src/description) into this cdylib directly, without the project crate:
//! the crate's library already defines the 34 `fmi2*` symbols for the
//! project models, and a second definition in one library cannot link.
//! Built by `cargo test` (every example is), or alone with
//! `cargo build --release --example fmi2_conformance`; packed by
//! `cargo run --release --bin package -- --conformance DIR`.
#![allow(dead_code, unused_imports)]

#[path = "../src/description/mod.rs"]
pub mod description;
#[path = "../src/fmi2/mod.rs"]
pub mod fmi2;

fmi2_export!(crate::fmi2::test_model::Conformance);
