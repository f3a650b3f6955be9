//! What the FMUs' shared library holds: the 34 FMI 2.0 functions and the
//! 75 FMI 3.0 functions of the standard's fmi3Functions.h (the library is
//! packed into both versions' FMUs) as its only exported symbols, and no
//! debug info (the release profile strips it
//! from this package, Cargo.toml), which is what keeps a packed .fmu under
//! 1 MB (docs/performance.md). Uses binutils' `nm` and `readelf`, which come
//! with the C compiler the tests already need.

mod common;

use std::path::Path;
use std::process::Command;

/// The 34 functions of fmi2Functions.h a Co-Simulation FMU defines.
const FMI2_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

fn tool(name: &str, args: &[&str], lib: &Path) -> String {
    let out = Command::new(name)
        .args(args)
        .arg(lib)
        .output()
        .unwrap_or_else(|e| panic!("running {name} (binutils): {e}"));
    assert!(
        out.status.success(),
        "{name} {args:?} {}: {}",
        lib.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The defined dynamic symbols of `lib`, sorted.
fn exported(lib: &Path) -> Vec<String> {
    let mut v: Vec<String> = tool("nm", &["-D", "--defined-only"], lib)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(str::to_string))
        .collect();
    v.sort();
    v
}

/// Every function fmi3Functions.h declares (`FMI3_Export fmi3XTYPE fmi3X;`),
/// read from the standard's header vendored in tests/c_master3/include.
fn fmi3_functions() -> Vec<String> {
    let header = common::root().join("tests/c_master3/include/fmi3Functions.h");
    let text = std::fs::read_to_string(&header).expect("the vendored fmi3Functions.h");
    let names: Vec<String> = text
        .lines()
        .filter_map(|l| l.trim().strip_prefix("FMI3_Export "))
        .filter_map(|rest| {
            let mut it = rest.split_whitespace();
            let (ty, name) = (it.next()?, it.next()?.trim_end_matches(';'));
            (ty.ends_with("TYPE") && name.starts_with("fmi3")).then(|| name.to_string())
        })
        .collect();
    assert_eq!(names.len(), 75, "{}", header.display());
    names
}

fn assert_fmu_library(lib: &Path) {
    let mut expected: Vec<String> = FMI2_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    expected.extend(fmi3_functions());
    expected.sort();
    assert_eq!(exported(lib), expected, "{}", lib.display());
    let sections = tool("readelf", &["-S", "-W"], lib);
    assert!(
        !sections.contains(".debug_"),
        "{} carries debug info:\n{sections}",
        lib.display()
    );
}

#[test]
fn the_project_library_exports_only_fmi2_and_fmi3_and_has_no_debug_info() {
    assert_fmu_library(&common::release_library());
}

#[test]
fn the_conformance_library_exports_only_fmi2_and_fmi3_and_has_no_debug_info() {
    assert_fmu_library(&common::conformance_library());
}

#[test]
fn the_dahlquist_library_exports_only_fmi2_and_fmi3_and_has_no_debug_info() {
    assert_fmu_library(&common::example_library("dahlquist"));
}
