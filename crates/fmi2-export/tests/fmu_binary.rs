//! What an FMU's shared library built with this layer holds: the 34 FMI
//! 2.0 and the 75 FMI 3.0 functions as its only exported symbols and no debug info (the
//! release profile strips it, the workspace's Cargo.toml), which is what
//! keeps a packed .fmu small. Checked here on the layer's example libraries
//! (the FMU library's own check is the workspace's tests/fmu_binary.rs);
//! the check itself is `fmi2_master::abi::assert_fmu_library`, with
//! binutils' `nm` and `readelf`, which come with the C compiler the tests
//! already need.

use fmi2_export_testing as common;

use fmi2_master::abi::{assert_fmu_library, fmi3_functions};

/// The 75 functions of the FMI 3.0 header vendored beside the layer's tests.
fn fmi3() -> Vec<String> {
    let header = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/c_master3/include/fmi3Functions.h");
    let names = fmi3_functions(&header);
    assert_eq!(names.len(), 75, "{}", header.display());
    names
}

#[test]
fn the_conformance_library_exports_only_fmi2_and_fmi3_and_has_no_debug_info() {
    assert_fmu_library(&common::example_library("fmi2_conformance"), &fmi3());
}

#[test]
fn the_dahlquist_library_exports_only_fmi2_and_fmi3_and_has_no_debug_info() {
    assert_fmu_library(&common::example_library("dahlquist"), &fmi3());
}
