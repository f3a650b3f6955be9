//! The Dahlquist example model (examples/models/src/dahlquist.rs) as an FMU's shared
//! library: the whole of what a model crate writes to export its models.
//! `cargo build --release --example dahlquist` makes
//! target/release/examples/libdahlquist.so.

fmi2_export::fmi2_export!(fmi2_example_models::dahlquist::Dahlquist);
