//! The tests' helper, shared by the integration tests of the FMU library
//! (tests/) and of crates/vdcs-tools: pack the freshly built project FMUs,
//! unpack them, build the third-party fixture FMU. Driving an unpacked FMU
//! through its C functions is `fmi2_master::abi`.

pub mod fmi3;

use fmi2_export::fmi2::ModelEntry;
use fmi2_export::packaging;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A check that cannot run here: SKIP with its reason, or a failure when
/// the environment variable `require` is set (the layer's harness).
pub use fmi2_export_testing::skip;

/// Unzip an FMU into a fresh folder (no `unzip` needed on the machine).
pub use fmi2_export_testing::unpack;

/// The layer's C test programs, compiled once per test binary: the C-ABI
/// tests run them on the project's FMUs too.
pub use fmi2_export_testing::{c_cycles_exe, c_master_exe, scratch};

/// The library of the export layer's example `name` of this test run's
/// profile, built when stale (one helper, the layer's, for both crates).
pub use fmi2_export_testing::example_library;

/// The workspace's root folder (this crate is crates/test-fmus in it).
pub fn root() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest
        .ancestors()
        .find(|d| d.join("crates").is_dir() && d.join("modelDescription").is_dir())
        .unwrap_or(manifest)
        .to_path_buf()
}

/// The sources compiled into the FMU library: its own and the export layer's.
const LIBRARY_SOURCES: &[&str] = &["src", "crates/fmi2-export/src"];

/// The library to pack, refused when missing or older than the sources.
///
/// `cargo test` does build the cdylib for the integration tests, but leaves
/// it in the deps/ folder beside the test executable (only `cargo build`
/// copies it to target/<profile>/): take that one, built by this very test
/// run with the same profile, else target/release/libvdcs_crash.so.
pub fn release_library() -> PathBuf {
    let beside = std::env::current_exe()
        .ok()
        .and_then(|e| e.parent().map(|d| d.join(vdcs_crash::LIBRARY_FILE)));
    let lib = match beside.filter(|p| p.is_file()) {
        Some(p) => p,
        None => packaging::find_release_library(&root(), vdcs_crash::LIBRARY_FILE)
            .unwrap_or_else(|e| panic!("{e} (scripts/test-all.sh does)")),
    };
    let built = std::fs::metadata(&lib)
        .and_then(|m| m.modified())
        .expect("library mtime");
    if let Some((t, p)) = newest_source(LIBRARY_SOURCES) {
        assert!(
            t <= built,
            "{} is older than {}: run `cargo build --release` first (scripts/test-all.sh does)",
            lib.display(),
            p.display()
        );
    }
    lib
}

/// Every model the integration tests pack: the project's models and the
/// export layer's example models (the conformance model and Dahlquist),
/// each with the library that exports it.
pub fn packed_models() -> Vec<(&'static ModelEntry, PathBuf)> {
    let lib = release_library();
    let mut v: Vec<(&'static ModelEntry, PathBuf)> = vdcs_crash::project_models()
        .into_iter()
        .map(|e| (e, lib.clone()))
        .collect();
    for (e, example) in fmi2_example_models::example_models() {
        v.push((e, example_library(example)));
    }
    v
}

/// The project's own models (CrashPlant, AbsController, ActiveSuspension),
/// each with the freshly built library: the FMUs the workspace's C-ABI
/// tests are about (the layer's example models have tests of their own, in
/// crates/fmi2-export/tests).
pub fn project_models() -> Vec<(&'static ModelEntry, PathBuf)> {
    let lib = release_library();
    vdcs_crash::project_models()
        .into_iter()
        .map(|e| (e, lib.clone()))
        .collect()
}

/// The folder target/test-fmus/<tag>.
fn test_fmus(tag: &str) -> PathBuf {
    root().join("target").join("test-fmus").join(tag)
}

/// Pack every model of `packed_models` into target/test-fmus/<tag>/.
pub fn pack_all(tag: &str) -> Vec<(&'static ModelEntry, PathBuf)> {
    fmi2_export_testing::pack(packed_models(), &test_fmus(tag))
}

/// Pack the project's models into target/test-fmus/<tag>/.
pub fn pack_project(tag: &str) -> Vec<(&'static ModelEntry, PathBuf)> {
    fmi2_export_testing::pack(project_models(), &test_fmus(tag))
}

/// Pack and unpack the project's models into
/// target/test-fmus/<tag>-unpacked/<id>/.
pub fn unpack_project(tag: &str) -> Vec<Unpacked> {
    fmi2_export_testing::unpack_into(pack_project(tag), &test_fmus(&format!("{tag}-unpacked")))
}

/// The conformance model's library of this test run's profile.
pub fn conformance_library() -> PathBuf {
    example_library("fmi2_conformance")
}

/// The most recently modified file under the given folders of the crate.
fn newest_source(dirs: &[&str]) -> Option<(std::time::SystemTime, PathBuf)> {
    let mut newest: Option<(std::time::SystemTime, PathBuf)> = None;
    for d in dirs {
        fmi2_export_testing::visit(&root().join(d), &mut |p| {
            let t = std::fs::metadata(p)
                .and_then(|m| m.modified())
                .expect("source mtime");
            if newest.as_ref().is_none_or(|(n, _)| t > *n) {
                newest = Some((t, p.to_path_buf()));
            }
        });
    }
    newest
}

/// Compile the C fixture FMU tests/fixtures/ThirdPartyBrake.c with the
/// system C compiler and zip it as `<dir>/ThirdPartyBrake.fmu`, with the
/// description's GUID replaced by `guid` when given.
pub fn build_third_party_fmu(dir: &Path, guid: Option<&str>) -> PathBuf {
    let root = root().join("tests/fixtures");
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

/// The project's FMUs (CrashPlant, AbsController, ActiveSuspension, and the
/// conformance model) packed once per test binary by `pack_all`, or the
/// folder named by $VDCS_FMUS.
pub fn project_fmus() -> PathBuf {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| match std::env::var_os("VDCS_FMUS") {
        Some(d) => PathBuf::from(d),
        None => {
            let packed = pack_all("study");
            packed[0]
                .1
                .parent()
                .expect("packed into a folder")
                .to_path_buf()
        }
    })
    .clone()
}

/// An unpacked FMU of `pack_all`, with the library's model entry.
pub use fmi2_master::abi::Unpacked;

/// Pack every model of `packed_models` and unpack it into
/// target/test-fmus/<tag>-unpacked/<id>/.
pub fn unpack_all(tag: &str) -> Vec<Unpacked> {
    fmi2_export_testing::unpack_into(pack_all(tag), &test_fmus(&format!("{tag}-unpacked")))
}
