//! The layer's C programs under valgrind memcheck: the instantiate / step /
//! state / reset / free cycler (tests/c_master/c_cycles.c) and the FMI 3.0
//! C master's whole sequence must leak nothing (definitely or indirectly
//! lost) and make no invalid access. Without valgrind on the machine:
//! [`valgrind_here`] says SKIP (a failure with FMI2_EXPORT_REQUIRE_VALGRIND set).

use fmi2_export::description::VarType;
use fmi2_export::fmi2::ModelEntry as ModelEntry2;
use fmi2_export::fmi3::ModelEntry as ModelEntry3;
use fmi2_master::abi::Unpacked;
use std::path::Path;
use std::process::Command;

/// The memcheck options: leaks that count and the exit code that says so.
const MEMCHECK: [&str; 5] = [
    "--tool=memcheck",
    "--leak-check=full",
    "--show-leak-kinds=definite,indirect",
    "--errors-for-leak-kinds=definite,indirect",
    "--error-exitcode=99",
];

/// Whether valgrind runs here; when not, the check `what` is skipped.
pub fn valgrind_here(what: &str) -> bool {
    let here = Command::new("valgrind").arg("--version").output().is_ok();
    if !here {
        crate::skip(
            what,
            "valgrind not installed",
            "FMI2_EXPORT_REQUIRE_VALGRIND",
        );
    }
    here
}

/// `cycles` instantiate/step/free cycles of `steps` steps of one unpacked
/// FMU under memcheck; the summary lines of valgrind's report.
pub fn cycles(u: &Unpacked, cycles: usize, steps: usize) -> String {
    let de = &u.entry.description.default_experiment;
    let nreal = u.entry.description.variables_of(VarType::Real).count();
    let out = Command::new("valgrind")
        .args(MEMCHECK)
        .arg(crate::c_cycles_exe())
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
    stderr
        .lines()
        .filter(|l| {
            l.contains("ERROR SUMMARY")
                || l.contains("definitely lost")
                || l.contains("indirectly lost")
                || l.contains("in use at exit")
        })
        .map(|l| l.split("== ").last().unwrap_or(l).trim())
        .collect::<Vec<_>>()
        .join("; ")
}

/// The FMI 3.0 C master's whole sequence (instantiate, refusals, 20 steps
/// of the model's own step size, get/set of every type, FMU states,
/// serialize, reset, free) under memcheck on `e3` unpacked in `dir`.
pub fn c_master3(e3: &ModelEntry3, e2: &ModelEntry2, dir: &Path) -> String {
    let de = &e3.description.default_experiment;
    let stop = de.start_time + 20.0 * de.step_size;
    let master = crate::c_master3::command(e3, e2, dir, stop);
    let mut cmd = Command::new("valgrind");
    cmd.args(MEMCHECK)
        .arg(master.get_program())
        .args(master.get_args())
        // the library's once-built tables stay reachable (see c_master3.c)
        .env("C_MASTER3_KEEP_LOADED", "1");
    let out = cmd.output().expect("valgrind runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success() && stdout.contains("\nPASS\n"),
        "{} under memcheck ({}):\n{stdout}\n{}",
        e3.identifier,
        out.status,
        stderr.lines().rev().take(30).collect::<Vec<_>>().join("\n")
    );
    stderr
        .lines()
        .filter(|l| l.contains("ERROR SUMMARY") || l.contains("definitely lost"))
        .collect::<Vec<_>>()
        .join(" | ")
}
