//! The Dahlquist example model (examples/models/src/dahlquist.rs) as an FMU's shared
//! library: the whole of what a model crate writes to export its models.
//! `cargo build --release --example dahlquist` makes
//! target/release/examples/libdahlquist.so.

fmi2_export::fmi2_export!(fmi2_example_models::dahlquist::Dahlquist);

// The same model as FMI 3.0, from the same library.
fmi2_export::fmi3_export!(fmi2_example_models::dahlquist::Dahlquist);
