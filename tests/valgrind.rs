//! valgrind memcheck on the C cycler (crates/fmi2-export/tests/c_master/
//! c_cycles.c, compiled by `common::c_cycles_exe`): instantiate/step/state/reset/free cycles of every packed FMU
//! must leak nothing (definitely or indirectly lost) and make no invalid
//! access. VALGRIND_CYCLES sets the number of cycles (default 50; the
//! 1000-cycle figures are in docs/robustness.md, scripts/valgrind.sh).
//!
//! Without valgrind on the machine the test says SKIP (and logs it, see
//! common::skip), unless VDCS_REQUIRE_VALGRIND is set (scripts/test-all.sh
//! sets it in CI; .ci/run installs valgrind).

use vdcs_test_fmus as common;

use fmi2_export::description::VarType;
use std::process::Command;

#[test]
fn instantiate_step_free_cycles_leak_nothing_under_memcheck() {
    if Command::new("valgrind").arg("--version").output().is_err() {
        common::skip(
            "tests/valgrind.rs (memcheck of every FMU)",
            "valgrind not installed",
            "VDCS_REQUIRE_VALGRIND",
        );
        return;
    }
    let cycles: usize = std::env::var("VALGRIND_CYCLES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(50);
    for u in common::unpack_all("valgrind") {
        let de = &u.entry.description.default_experiment;
        let nreal = u.entry.description.variables_of(VarType::Real).count();
        let steps = 20;
        let t0 = std::time::Instant::now();
        let out = Command::new("valgrind")
            .args([
                "--tool=memcheck",
                "--leak-check=full",
                "--show-leak-kinds=definite,indirect",
                "--errors-for-leak-kinds=definite,indirect",
                "--error-exitcode=99",
            ])
            .arg(common::c_cycles_exe())
            .arg(&u.dir)
            .arg(u.identifier)
            .arg(&u.guid)
            .arg(nreal.to_string())
            .arg(cycles.to_string())
            .arg(steps.to_string())
            .arg(format!("{:e}", de.step_size))
            .output()
            .expect("valgrind runs");
        let stdout = String::from_utf8_lossy(&out.stdout);
        let stderr = String::from_utf8_lossy(&out.stderr);
        let summary: Vec<&str> = stderr
            .lines()
            .filter(|l| {
                l.contains("ERROR SUMMARY")
                    || l.contains("definitely lost")
                    || l.contains("indirectly lost")
                    || l.contains("in use at exit")
            })
            .collect();
        assert!(
            out.status.success() && stdout.contains("PASS"),
            "{}: valgrind found problems ({}):\n{stdout}\n{stderr}",
            u.identifier,
            out.status
        );
        assert!(
            stderr.contains("ERROR SUMMARY: 0 errors"),
            "{}: {stderr}",
            u.identifier
        );
        println!(
            "valgrind: {} x {cycles} cycles ({steps} steps each) in {:.1} s: {}",
            u.identifier,
            t0.elapsed().as_secs_f64(),
            summary
                .iter()
                .map(|l| l.split("== ").last().unwrap_or(l).trim())
                .collect::<Vec<_>>()
                .join("; ")
        );
    }
}
