//! valgrind memcheck on the FMI layer's C cycler (crates/fmi2-export/tests/
//! c_master/c_cycles.c, fmi2_export_testing::memcheck): instantiate/step/
//! state/reset/free cycles of every packed project FMU must leak nothing
//! (definitely or indirectly lost) and make no invalid access.
//! VALGRIND_CYCLES sets the number of cycles (default 50; the 1000-cycle
//! figures are in docs/robustness.md, scripts/valgrind.sh). The layer's
//! example FMUs: crates/fmi2-export/tests/valgrind.rs.
//!
//! Without valgrind on the machine the test says SKIP (and logs it, see
//! common::skip), unless FMI2_EXPORT_REQUIRE_VALGRIND is set (the layer's
//! harness names its switches after the layer; scripts/test-all.sh sets it
//! from VDCS_REQUIRE_VALGRIND, which CI sets; .ci/run installs valgrind).

use vdcs_test_fmus as common;

use fmi2_export_testing::memcheck;

#[test]
fn instantiate_step_free_cycles_leak_nothing_under_memcheck() {
    if !memcheck::valgrind_here("tests/valgrind.rs (memcheck of every FMU)") {
        return;
    }
    let cycles = fmi2_export_testing::fuzz2::env_usize("VALGRIND_CYCLES", 50);
    for u in common::unpack_project("valgrind") {
        let t0 = std::time::Instant::now();
        let summary = memcheck::cycles(&u, cycles, 20);
        println!(
            "valgrind: {} x {cycles} cycles (20 steps each) in {:.1} s: {summary}",
            u.identifier,
            t0.elapsed().as_secs_f64()
        );
    }
}
