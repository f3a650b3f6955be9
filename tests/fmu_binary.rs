//! What the FMUs' shared library holds: the 34 FMI 2.0 functions as its
//! only exported symbols and no debug info (the release profile strips it
//! from this package, Cargo.toml), which is what keeps a packed .fmu under
//! 1 MB (docs/performance.md). The check is the FMI layer's
//! (`fmi2_master::abi::assert_fmu_library`, crates/fmi2-export/tests/
//! fmu_binary.rs runs it on the layer's example libraries).

use vdcs_test_fmus as common;

#[test]
fn the_project_library_exports_only_fmi2_and_has_no_debug_info() {
    fmi2_master::abi::assert_fmu_library(&common::release_library());
}
