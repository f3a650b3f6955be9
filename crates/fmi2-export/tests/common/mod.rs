//! Shared by the layer's integration tests: build the example model
//! libraries (examples/), pack them into FMUs and unpack them, the way a
//! model crate's own tests would.

#![allow(dead_code)]

use fmi2_export::fmi2::ModelEntry;
use fmi2_export::packaging;
use fmi2_master::abi::Unpacked;
use std::path::{Path, PathBuf};
use std::process::Command;

/// This crate's folder (crates/fmi2-export).
pub fn manifest_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The most recently modified file under `dirs` (of this crate).
fn newest_source(dirs: &[&str]) -> Option<(std::time::SystemTime, PathBuf)> {
    fn visit(dir: &Path, f: &mut dyn FnMut(&Path)) {
        for e in std::fs::read_dir(dir).expect("readable sources").flatten() {
            let p = e.path();
            if p.is_dir() {
                visit(&p, f);
            } else {
                f(&p);
            }
        }
    }
    let mut newest: Option<(std::time::SystemTime, PathBuf)> = None;
    for d in dirs {
        visit(&manifest_dir().join(d), &mut |p| {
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

/// The library of the example `name` (examples/<name>.rs) of this test
/// run's profile. `cargo test` builds it with the other examples; a run of
/// selected test targets does not, so it is built here then.
pub fn example_library(name: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("test executable");
    // target/<profile>/deps/<test> -> target/<profile>/examples/
    let profile_dir = exe
        .parent()
        .and_then(|d| d.parent())
        .expect("test executable under target/<profile>/deps");
    let lib = profile_dir.join("examples").join(format!("lib{name}.so"));
    let fresh = |lib: &Path| {
        std::fs::metadata(lib)
            .and_then(|m| m.modified())
            .is_ok_and(|built| newest_source(&["src", "examples"]).is_none_or(|(t, _)| t <= built))
    };
    static BUILD: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _one_at_a_time = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    if !fresh(&lib) {
        let mut cmd = Command::new(env!("CARGO"));
        cmd.args(["build", "--quiet", "-p", "fmi2-export", "--example", name])
            .current_dir(manifest_dir());
        if profile_dir.file_name().is_some_and(|n| n == "release") {
            cmd.arg("--release");
        }
        let status = cmd.status().expect("running cargo");
        assert!(
            status.success() && fresh(&lib),
            "cargo build -p fmi2-export --example {name} did not make {}",
            lib.display()
        );
    }
    lib
}

/// Pack every example model with its library into
/// $CARGO_TARGET_TMPDIR/fmi2-export-fmus/<tag>/<id>.fmu.
pub fn pack_examples(tag: &str) -> Vec<(&'static ModelEntry, PathBuf)> {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("fmi2-export-fmus")
        .join(tag);
    fmi2_example_models::example_models()
        .into_iter()
        .map(|(e, example)| {
            let path = dir.join(format!("{}.fmu", e.identifier));
            packaging::write_fmu(e, &example_library(example), &path).expect("packing works");
            (e, path)
        })
        .collect()
}

/// Unzip an FMU into a fresh folder.
pub fn unpack(fmu: &Path, into: &Path) -> PathBuf {
    let _ = std::fs::remove_dir_all(into);
    std::fs::create_dir_all(into).unwrap();
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    zip.extract(into).unwrap();
    into.to_path_buf()
}

/// Pack and unpack every example model into
/// $CARGO_TARGET_TMPDIR/fmi2-export-fmus/<tag>-unpacked/<id>/.
pub fn unpack_examples(tag: &str) -> Vec<Unpacked> {
    pack_examples(tag)
        .into_iter()
        .map(|(e, fmu)| {
            let dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
                .join("fmi2-export-fmus")
                .join(format!("{tag}-unpacked"))
                .join(e.identifier);
            unpack(&fmu, &dir);
            let so = dir
                .join("binaries/linux64")
                .join(format!("{}.so", e.identifier));
            Unpacked {
                identifier: e.identifier,
                guid: e.guid.clone(),
                dir,
                so,
                entry: e,
            }
        })
        .collect()
}
