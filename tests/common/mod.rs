//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// Compile the C fixture FMU tests/fixtures/ThirdPartyBrake.c with the
/// system C compiler and zip it as `<dir>/ThirdPartyBrake.fmu`, with the
/// description's GUID replaced by `guid` when given.
pub fn build_third_party_fmu(dir: &Path, guid: Option<&str>) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures");
    std::fs::create_dir_all(dir).unwrap();
    let so = dir.join("ThirdPartyBrake.so");
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let out = Command::new(&cc)
        .args(["-shared", "-fPIC", "-O2", "-o"])
        .arg(&so)
        .arg(root.join("ThirdPartyBrake.c"))
        .arg("-lm")
        .output()
        .unwrap_or_else(|e| panic!("running the C compiler {cc:?}: {e}"));
    assert!(
        out.status.success(),
        "compiling the fixture FMU: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut xml = std::fs::read_to_string(root.join("ThirdPartyBrake.xml")).unwrap();
    if let Some(g) = guid {
        xml = xml.replace("{0b7e5c1e-3rd-party-brake-0001}", g);
    }
    let fmu = dir.join("ThirdPartyBrake.fmu");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    zip.start_file("modelDescription.xml", opts).unwrap();
    zip.write_all(xml.as_bytes()).unwrap();
    zip.start_file("binaries/linux64/ThirdPartyBrake.so", opts)
        .unwrap();
    zip.write_all(&std::fs::read(&so).unwrap()).unwrap();
    zip.finish().unwrap();
    fmu
}

/// A fresh scratch folder under target/ for one test.
pub fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The project's FMUs, packed for the tests from a fresh release build of
/// the library (`cargo build --release --lib`, run from the test so the
/// FMUs always match the sources), or the folder named by $VDCS_FMUS.
pub fn project_fmus() -> PathBuf {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(pack_project_fmus).clone()
}

fn pack_project_fmus() -> PathBuf {
    if let Some(d) = std::env::var_os("VDCS_FMUS") {
        return PathBuf::from(d);
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .args(["build", "--release", "--lib", "--quiet"])
        .current_dir(root)
        .status()
        .expect("running cargo build --release --lib");
    assert!(status.success(), "cargo build --release --lib failed");
    let lib = vdcs_crash::packaging::find_release_library(root).unwrap();
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("project-fmus");
    std::fs::create_dir_all(&out).unwrap();
    for entry in vdcs_crash::packaging::project_models() {
        vdcs_crash::packaging::write_fmu(
            entry,
            &lib,
            &out.join(format!("{}.fmu", entry.identifier)),
        )
        .unwrap();
    }
    out
}
