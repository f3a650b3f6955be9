//! Runs the FMI layer's FMI 3.0 C master
//! (crates/fmi2-export/tests/c_master3/c_master3.c, against the standard's
//! own headers; fmi2_export_testing::c_master3) on the project's models
//! packed as FMI 3.0 FMUs, and on the shipped fmus/fmi3/*.fmu. Its final
//! values must be bit-identical to the same run done in-process through the
//! FMI 2.0 side of the same library: one table, one model, two versions,
//! the same numbers. The layer's own tests run it on its example FMUs.

use vdcs_test_fmus as common;

use fmi2_export_testing::{c_master3, memcheck};

/// target/test-fmus/<tag>-unpacked3/<id>.
fn unpacked(tag: &str, id: &str) -> std::path::PathBuf {
    common::root()
        .join("target/test-fmus")
        .join(format!("{tag}-unpacked3"))
        .join(id)
}

#[test]
fn c_master3_on_freshly_packed_fmus() {
    let packed = common::fmi3::pack_project3("c-master3");
    assert!(packed.len() >= 3, "the three project models");
    for (e3, e2, fmu) in packed {
        c_master3::check(e3, e2, &fmu, &unpacked("c-master3", e3.identifier));
    }
}

#[test]
fn c_master3_on_shipped_fmus() {
    for (e3, e2, _) in common::fmi3::project_models3() {
        let fmu = common::root()
            .join("fmus")
            .join("fmi3")
            .join(format!("{}.fmu", e3.identifier));
        if !fmu.is_file() {
            common::skip(
                &format!("tests/c_master3.rs on {}", fmu.display()),
                "not built (cargo build --release && cargo run --release --bin package)",
                "VDCS_REQUIRE_PROJECT_FMUS",
            );
            continue;
        }
        c_master3::check(e3, e2, &fmu, &unpacked("shipped3", e3.identifier));
    }
}

/// valgrind memcheck on the FMI 3.0 C master's whole sequence (instantiate,
/// refusals, steps, get/set of every type, FMU states, serialize, reset,
/// free) on every project FMI 3.0 FMU: no invalid access, nothing definitely
/// or indirectly lost. Without valgrind: SKIP (a failure with
/// FMI2_EXPORT_REQUIRE_VALGRIND, as tests/valgrind.rs).
#[test]
fn c_master3_under_memcheck_leaks_nothing() {
    if !memcheck::valgrind_here("tests/c_master3.rs (memcheck of every FMI 3.0 FMU)") {
        return;
    }
    for (e3, e2, fmu) in common::fmi3::pack_project3("c-master3-memcheck") {
        let dir = common::unpack(&fmu, &unpacked("c-master3-memcheck", e3.identifier));
        println!("{}: {}", e3.identifier, memcheck::c_master3(e3, e2, &dir));
    }
}
