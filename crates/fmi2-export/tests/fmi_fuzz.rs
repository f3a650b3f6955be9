//! Call-sequence fuzzing of the example FMUs (the conformance model,
//! Dahlquist) through their C ABI, with the layer's fuzzer
//! (fmi2_export_testing::fuzz2): random sequences of FMI 2.0 calls in
//! random states with random arguments, checked against the calling-
//! sequence table of the standard written out independently of the layer.
//! Each example has a library of its own, and examples/all_examples.rs
//! exports both: there instances and FMU states of different models meet
//! in one library.
//!
//! FMI_FUZZ_SEQUENCES (default 240), FMI_FUZZ_SEED (default 1),
//! FMI_FUZZ_ONLY (re-run one sequence), FMI_FUZZ_TRACE=1 (print the calls),
//! FMI_FUZZ_TAG (the folder the FMUs are unpacked into, for runs at once).
//! The default run's digest is tests/fixtures/fmi_fuzz_digest.txt.

use fmi2_export_testing::fuzz2::{self, Lib, Model};
use fmi2_master::abi::load;
use std::path::Path;

#[test]
fn fuzzed_call_sequences_never_crash_and_follow_the_standard() {
    let tag = std::env::var("FMI_FUZZ_TAG").unwrap_or_else(|_| "fuzz".to_string());
    let fmus = fmi2_export_testing::unpack_examples(&tag);
    let models: Vec<Model> = fmus.iter().map(Model::new).collect();
    let mut libs = fuzz2::libraries(&fmus);
    let both = fmi2_export_testing::example_library("all_examples");
    libs.push(Lib {
        api: unsafe { load(&both) },
        models: (0..fmus.len()).collect(),
    });
    let golden = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/fmi_fuzz_digest.txt");
    fuzz2::fuzz(
        &fmus,
        &models,
        &libs,
        &golden,
        "cargo test --release --test fmi_fuzz (from crates/fmi2-export)",
    );
}

/// The calls of the sequence that found docs/robustness.md's finding 7
/// (seed 777, FMI_FUZZ_ONLY=777047069 of a run that had the conformance
/// model in the project's library), replayed explicitly: fmi2SetReal in
/// initialization mode accepts x0 and gain (neither has a range) from
/// which the model computes y = gain * x0 = -inf; fmi2ExitInitializationMode
/// refuses with fmi2Error and a reason; fmi2GetReal, allowed in Error,
/// must then not read a non-finite y (an error, or a finite value).
#[test]
fn a_failed_initialization_shows_no_non_finite_output() {
    use fmi2_example_models::conformance::{self, vr};
    use fmi2_master::abi::{load, Inst};
    use fmi2_master::import::{ERROR, OK};
    let u = fmi2_export_testing::unpack_examples("fuzz-finding-7")
        .into_iter()
        .find(|u| u.identifier == conformance::IDENTIFIER)
        .expect("the conformance model is an example");
    let api = unsafe { load(&u.so) };
    let i = Inst::new(api, &u, "finding-7");
    unsafe {
        assert_eq!((api.enter_initialization_mode)(i.c), OK);
        let refs = [vr::X0, vr::GAIN, vr::U];
        let values = [-1e300, 1e300, 0.5];
        assert_eq!((api.set_real)(i.c, refs.as_ptr(), 3, values.as_ptr()), OK);
        assert_eq!((api.exit_initialization_mode)(i.c), ERROR);
        assert!(!i.sink.last_error().is_empty(), "refused without a reason");
        let mut y = f64::NAN;
        let s = (api.get_real)(i.c, &vr::Y, 1, &mut y);
        assert!(
            s == ERROR || (s == OK && y.is_finite()),
            "GetReal(y) in Error: status {s}, y = {y}"
        );
    }
}
