//! The FMI layer's conformance model as a shared library of its own, so
//! that the test model stays out of any project's FMUs.
//!
//! Built by `cargo test` (every example is), or alone with
//! `cargo build --release -p fmi2-export --example fmi2_conformance`; packed by
//! `cargo run --release --bin package -- --conformance DIR`.

fmi2_export::fmi2_export!(fmi2_example_models::conformance::Conformance);

// The same model as FMI 3.0, from the same library.
fmi2_export::fmi3_export!(fmi2_example_models::conformance::Conformance);
