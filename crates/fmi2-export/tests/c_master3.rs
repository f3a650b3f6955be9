//! The FMI 3.0 C master (tests/c_master3/c_master3.c, against the
//! standard's own headers in tests/c_master3/include) on the example models
//! packed as FMI 3.0 FMUs: its final values are bit-identical to the same
//! run done in-process through the FMI 2.0 side of the same library; and
//! its whole sequence under valgrind memcheck leaks nothing.

use fmi2_export_testing::{c_master3, memcheck};

#[test]
fn c_master3_on_the_example_fmus_matches_the_fmi2_run() {
    let packed = fmi2_export_testing::pack_examples3("c-master3");
    assert_eq!(packed.len(), 2, "the conformance model and Dahlquist");
    let dir = fmi2_export_testing::scratch("c-master3-unpacked");
    for (e3, e2, fmu) in packed {
        c_master3::check(e3, e2, &fmu, &dir.join(e3.identifier));
    }
}

/// valgrind memcheck on the FMI 3.0 C master's whole sequence on every
/// example FMU: no invalid access, nothing definitely or indirectly lost.
/// Without valgrind: SKIP (a failure with FMI2_EXPORT_REQUIRE_VALGRIND).
#[test]
fn c_master3_under_memcheck_leaks_nothing() {
    if !memcheck::valgrind_here("crates/fmi2-export/tests/c_master3.rs (memcheck)") {
        return;
    }
    let dir = fmi2_export_testing::scratch("c-master3-memcheck-unpacked");
    for (e3, e2, fmu) in fmi2_export_testing::pack_examples3("c-master3-memcheck") {
        let into = fmi2_export_testing::unpack(&fmu, &dir.join(e3.identifier));
        println!("{}: {}", e3.identifier, memcheck::c_master3(e3, e2, &into));
    }
}
