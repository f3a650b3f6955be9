//! Call-sequence fuzzing of the project's FMI 3.0 FMUs through their C ABI,
//! with the FMI layer's FMI 3.0 fuzzer (fmi2_export_testing::fuzz3, whose
//! oracle is the Co-Simulation state machine of the standard written out
//! independently of the layer): random sequences of fmi3 calls in random
//! states with random arguments. FMI3_FUZZ_SEQUENCES (default 120) and
//! FMI3_FUZZ_SEED (default 1) for longer runs; the layer's example FMUs:
//! crates/fmi2-export/tests/fmi3_fuzz.rs.

use vdcs_test_fmus as common;

use fmi2_export_testing::fuzz3::{self, Model};

#[test]
fn fuzzed_fmi3_call_sequences_follow_the_standard() {
    let unpacked = common::fmi3::unpack_project3("fmi3-fuzz");
    let models: Vec<Model> = unpacked.iter().map(Model::new).collect();
    assert!(models.len() >= 3, "the three project models");
    fuzz3::fuzz(&models);
}
