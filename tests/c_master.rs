//! Runs the FMI layer's C master (crates/fmi2-export/tests/c_master/c_master.c,
//! fmi2_export_testing::c_master) on the project's FMUs: freshly packed
//! ones, and the shipped fmus/*.fmu. The C master's final values must be
//! bit-identical to the same run done in-process through the Rust API (the
//! layer's own tests run it on its example FMUs).

use vdcs_test_fmus as common;

use fmi2_export_testing::c_master::check;

/// target/test-fmus/<tag>-unpacked/<id>.
fn unpacked(tag: &str, id: &str) -> std::path::PathBuf {
    common::root()
        .join("target/test-fmus")
        .join(format!("{tag}-unpacked"))
        .join(id)
}

#[test]
fn c_master_on_freshly_packed_fmus() {
    let packed = common::pack_project("c-master");
    assert!(packed.len() >= 3, "the project's models are registered");
    for (e, fmu) in packed {
        check(e, &fmu, &unpacked("c-master", e.identifier));
    }
}

#[test]
fn c_master_on_shipped_fmus() {
    let models = vdcs_crash::project_models();
    assert!(models.len() >= 3, "the project's models are registered");
    for e in models {
        let fmu = common::root()
            .join("fmus")
            .join(format!("{}.fmu", e.identifier));
        if !fmu.is_file() {
            common::skip(
                &format!("tests/c_master.rs on {}", fmu.display()),
                "not built (cargo build --release && cargo run --release --bin package)",
                "VDCS_REQUIRE_PROJECT_FMUS",
            );
            continue;
        }
        check(e, &fmu, &unpacked("shipped", e.identifier));
    }
}
