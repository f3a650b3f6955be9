//! Call-sequence fuzzing of the example models packed as FMI 3.0 FMUs,
//! with the layer's FMI 3.0 fuzzer (fmi2_export_testing::fuzz3): random
//! sequences of fmi3 calls checked against the Co-Simulation state machine
//! of the standard, written out independently of the layer.
//! FMI3_FUZZ_SEQUENCES (default 120) and FMI3_FUZZ_SEED (default 1).

use fmi2_export_testing::fmi3::unpack3;
use fmi2_export_testing::fuzz3::{self, Model};

#[test]
fn fuzzed_fmi3_call_sequences_follow_the_standard() {
    let packed = fmi2_export_testing::pack_examples3("fmi3-fuzz");
    let unpacked = unpack3(packed, &fmi2_export_testing::scratch("fmi3-fuzz-unpacked"));
    let models: Vec<Model> = unpacked.iter().map(Model::new).collect();
    assert_eq!(models.len(), 2, "the conformance model and Dahlquist");
    fuzz3::fuzz(&models);
}
