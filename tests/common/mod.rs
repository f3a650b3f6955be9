//! Shared by the integration tests: pack freshly built FMUs and unpack them.

#![allow(dead_code)]

pub mod fmi;

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use vdcs_crash::fmi2::ModelEntry;
use vdcs_crash::packaging;

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The library to pack, refused when missing or older than the sources.
///
/// `cargo test` does build the cdylib for the integration tests, but leaves
/// it in the deps/ folder beside the test executable (only `cargo build`
/// copies it to target/<profile>/): take that one, built by this very test
/// run with the same profile, else target/release/libvdcs_crash.so.
pub fn release_library() -> PathBuf {
    let beside = std::env::current_exe()
        .ok()
        .and_then(|e| e.parent().map(|d| d.join(packaging::LIBRARY_FILE)));
    let lib = match beside.filter(|p| p.is_file()) {
        Some(p) => p,
        None => packaging::find_release_library(&root())
            .unwrap_or_else(|e| panic!("{e} (scripts/test-all.sh does)")),
    };
    let built = std::fs::metadata(&lib)
        .and_then(|m| m.modified())
        .expect("library mtime");
    let mut newest: Option<(std::time::SystemTime, PathBuf)> = None;
    visit(&root().join("src"), &mut |p| {
        let t = std::fs::metadata(p)
            .and_then(|m| m.modified())
            .expect("source mtime");
        if newest.as_ref().is_none_or(|(n, _)| t > *n) {
            newest = Some((t, p.to_path_buf()));
        }
    });
    if let Some((t, p)) = newest {
        assert!(
            t <= built,
            "{} is older than {}: run `cargo build --release` first (scripts/test-all.sh does)",
            lib.display(),
            p.display()
        );
    }
    lib
}

fn visit(dir: &Path, f: &mut dyn FnMut(&Path)) {
    for e in std::fs::read_dir(dir).expect("readable src/").flatten() {
        let p = e.path();
        if p.is_dir() {
            visit(&p, f);
        } else {
            f(&p);
        }
    }
}

/// Pack every exported model (the conformance model included) into
/// target/test-fmus/<tag>/ from the release library.
pub fn pack_all(tag: &str) -> Vec<(&'static ModelEntry, PathBuf)> {
    let lib = release_library();
    let dir = root().join("target").join("test-fmus").join(tag);
    vdcs_crash::models::registry()
        .iter()
        .map(|e| {
            let path = dir.join(format!("{}.fmu", e.identifier));
            packaging::write_fmu(e, &lib, &path).expect("packing works");
            (e, path)
        })
        .collect()
}

/// Unzip an FMU into a fresh folder (no `unzip` needed on the machine).
pub fn unpack(fmu: &Path, into: &Path) -> PathBuf {
    let _ = std::fs::remove_dir_all(into);
    std::fs::create_dir_all(into).unwrap();
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    zip.extract(into).unwrap();
    into.to_path_buf()
}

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
