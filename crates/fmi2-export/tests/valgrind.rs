//! valgrind memcheck on the C cycler (tests/c_master/c_cycles.c):
//! instantiate/step/state/reset/free cycles of every example FMU must leak
//! nothing (definitely or indirectly lost) and make no invalid access.
//! VALGRIND_CYCLES sets the number of cycles (default 50).
//!
//! Without valgrind on the machine the test says SKIP (and logs it to
//! FMI2_EXPORT_SKIP_LOG), unless FMI2_EXPORT_REQUIRE_VALGRIND is set.

use fmi2_export_testing::memcheck;

#[test]
fn instantiate_step_free_cycles_leak_nothing_under_memcheck() {
    if !memcheck::valgrind_here("crates/fmi2-export/tests/valgrind.rs (memcheck)") {
        return;
    }
    let cycles = fmi2_export_testing::fuzz2::env_usize("VALGRIND_CYCLES", 50);
    for u in fmi2_export_testing::unpack_examples("valgrind") {
        let t0 = std::time::Instant::now();
        let summary = memcheck::cycles(&u, cycles, 20);
        println!(
            "valgrind: {} x {cycles} cycles (20 steps each) in {:.1} s: {summary}",
            u.identifier,
            t0.elapsed().as_secs_f64()
        );
    }
}
