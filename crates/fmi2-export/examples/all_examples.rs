//! Both example models (the conformance model and Dahlquist) in one shared
//! library, as a model crate's cdylib holds all of its models: the layer's
//! fuzzer (tests/fmi_fuzz.rs) loads it beside the two single-model
//! libraries, so that instances and FMU states of different models meet in
//! one library (a state of the other model must be refused by its GUID).
//! Packed into no FMU.

fmi2_export::fmi2_export!(
    fmi2_example_models::conformance::Conformance,
    fmi2_example_models::dahlquist::Dahlquist
);

fmi2_export::fmi3_export!(
    fmi2_example_models::conformance::Conformance,
    fmi2_example_models::dahlquist::Dahlquist
);
