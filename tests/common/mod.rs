//! Shared by the integration tests: pack freshly built FMUs and unpack them.

#![allow(dead_code)]

pub mod fmi;

use std::path::{Path, PathBuf};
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
