//! What the FMUs' shared library holds: the 34 FMI 2.0 and the 75 FMI 3.0
//! functions as its only exported symbols and no debug info (the release
//! profile strips it from this package, Cargo.toml), which is what keeps a
//! packed .fmu under 1 MB (docs/performance.md). The check is the FMI
//! layer's (`fmi2_master::abi::assert_fmu_library`, crates/fmi2-export/
//! tests/fmu_binary.rs runs it on the layer's example libraries); the FMI
//! 3.0 names are read from the standard's header vendored there.

use vdcs_test_fmus as common;

#[test]
fn the_project_library_exports_only_fmi2_and_fmi3_and_has_no_debug_info() {
    let header = common::root().join("crates/fmi2-export/tests/c_master3/include/fmi3Functions.h");
    let fmi3 = fmi2_master::abi::fmi3_functions(&header);
    assert_eq!(fmi3.len(), 75, "{}", header.display());
    fmi2_master::abi::assert_fmu_library(&common::release_library(), &fmi3);
}
