//! Call-sequence fuzzing of every project FMU through its C ABI (dlopen of the
//! packed .so, the 34 functions resolved by name), with a deterministic PRNG:
//! random sequences of FMI calls in random states with random arguments --
//! NULL pointers, fake and foreign instance handles, NaN and infinities,
//! unknown value references, zero and huge array lengths, negative, reversed
//! and huge step sizes, FMU states of other models, bytes that are not a
//! serialized state.
//!
//! The oracle is independent of the layer's code: the calling-sequence table
//! of the FMI 2.0 standard (section 4.2.4, Co-Simulation), written out in
//! the fuzzer. Checked on every call:
//! - the status is one the standard allows for that function (no
//!   fmi2Pending, fmi2Discard only from fmi2DoStep, never fmi2Fatal);
//! - a call the table forbids in the current state, and a call with an
//!   argument that is wrong by the standard alone, returns fmi2Error;
//! - every fmi2Error of an instance comes with a logged reason;
//! - values read are finite, strings are readable C strings, the time stays
//!   finite;
//! - nothing crashes or hangs (AddressSanitizer checks out-of-bounds access
//!   in the long run: scripts/fuzz-asan.sh).
//!
//! The engine and its oracle are the FMI layer's
//! (fmi2_export_testing::fuzz2); this test runs them on the project's FMUs
//! (the layer's example FMUs: crates/fmi2-export/tests/fmi_fuzz.rs, which
//! also replays the sequence of the finding 7 of docs/robustness.md).
//! FMI_FUZZ_SEQUENCES, FMI_FUZZ_SEED, FMI_FUZZ_ONLY, FMI_FUZZ_TRACE as
//! there.

use vdcs_test_fmus as common;

use common::unpack_project;
use fmi2_export_testing::fuzz2::{self, Lib, Model};
use fmi2_master::abi::{load, Unpacked};

/// One library per packed FMU, plus the cdylib itself (not named after a
/// model): every project model in one library, so instances and states of
/// different models meet.
fn load_libraries(fmus: &[Unpacked]) -> Vec<Lib> {
    let mut libs = fuzz2::libraries(fmus);
    let all = common::release_library();
    libs.push(Lib {
        api: unsafe { load(&all) },
        models: (0..fmus.len()).collect(),
    });
    libs
}

/// The packed project models and their libraries, unpacked under
/// target/test-fmus/<tag>-unpacked.
fn load_all(tag: &str) -> (Vec<Unpacked>, Vec<Model>, Vec<Lib>) {
    let fmus = unpack_project(tag);
    let models: Vec<Model> = fmus.iter().map(Model::new).collect();
    let libs = load_libraries(&fmus);
    (fmus, models, libs)
}

#[test]
fn fuzzed_call_sequences_never_crash_and_follow_the_standard() {
    let tag = std::env::var("FMI_FUZZ_TAG").unwrap_or_else(|_| "fuzz".to_string());
    let (fmus, models, libs) = load_all(&tag);
    // the golden digest of the CI run (seed 1, 240 sequences), with the
    // GUIDs of the models it was made with
    let golden = common::root().join("tests/fixtures/fmi_fuzz_digest.txt");
    fuzz2::fuzz(
        &fmus,
        &models,
        &libs,
        &golden,
        "cargo test --release --test fmi_fuzz",
    );
}
