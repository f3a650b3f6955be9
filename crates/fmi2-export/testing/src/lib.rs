//! The FMI layer's test harness, outside the layer's library (dev-only):
//! what the layer's own integration tests (crates/fmi2-export/tests/) use,
//! and what a model crate's tests reuse on its own FMUs.
//!
//! - here: the example models' libraries (built when stale), packed into
//!   FMUs and unpacked; a check that cannot run here ([`skip`]);
//! - [`c_master`], [`c_master3`]: the C masters of the layer's tests
//!   (tests/c_master, tests/c_master3, against the standard's headers) run
//!   on an unpacked FMU and compared with the same run in-process;
//! - [`memcheck`]: those C programs under valgrind;
//! - [`fmi3`]: the fmi3 functions resolved from a library, one instance;
//! - [`fuzz2`], [`fuzz3`]: the call-sequence fuzzers with their oracles
//!   (the standards' calling-sequence tables, written out independently of
//!   the layer), run on any set of unpacked FMUs.
//!
//! Driving one FMI 2.0 instance through its C functions is
//! `fmi2_master::abi`.

pub mod c_master;
pub mod c_master3;
pub mod fmi3;
pub mod fuzz2;
pub mod fuzz3;
pub mod memcheck;

use fmi2_export::fmi2::ModelEntry;
use fmi2_export::fmi3::ModelEntry as ModelEntry3;
use fmi2_export::packaging;
use fmi2_master::abi::Unpacked;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The layer's folder (crates/fmi2-export; this crate is its testing/).
pub fn layer_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("testing/ is inside the layer's folder")
        .to_path_buf()
}

/// The sources compiled into every example library: the layer's and the
/// example models' crate (examples/models); each example adds its own
/// examples/<name>.rs.
const EXAMPLE_SOURCES: &[&str] = &["src", "examples/models"];

/// A check that cannot run here: with the environment variable `require`
/// set (a CI run sets every one) it fails; otherwise it says SKIP with the
/// reason, and appends the line to the file FMI2_EXPORT_SKIP_LOG names when set
/// (a test script can then print every skip, which cargo's captured output
/// would hide).
pub fn skip(what: &str, reason: &str, require: &str) {
    assert!(
        std::env::var_os(require).is_none(),
        "{what}: {reason}, and {require} requires it"
    );
    let line = format!("SKIP {what}: {reason} (set {require}=1 to make this a failure)");
    println!("{line}");
    if let Some(log) = std::env::var_os("FMI2_EXPORT_SKIP_LOG") {
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&log)
            .unwrap_or_else(|e| panic!("FMI2_EXPORT_SKIP_LOG {}: {e}", Path::new(&log).display()));
        writeln!(f, "cargo test: {line}").expect("skip log written");
    }
}

/// target/<profile>/ of the running executable: a test is
/// target/<profile>/deps/<test>, a binary target/<profile>/<bin>.
pub fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("the running executable");
    let dir = exe.parent().expect("an executable in a folder");
    if dir.file_name().is_some_and(|n| n == "deps") {
        dir.parent()
            .expect("deps/ in target/<profile>")
            .to_path_buf()
    } else {
        dir.to_path_buf()
    }
}

/// The target folder of the running executable (target/<profile>/..).
pub fn target_dir() -> PathBuf {
    profile_dir()
        .parent()
        .expect("target/<profile>")
        .to_path_buf()
}

/// A fresh scratch folder target/tmp/<name> of the running executable's
/// target folder.
pub fn scratch(name: &str) -> PathBuf {
    let d = target_dir().join("tmp").join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap_or_else(|e| panic!("{}: {e}", d.display()));
    d
}

/// The library of the layer's example `name`
/// (crates/fmi2-export/examples/<name>.rs) of the running executable's
/// profile. `cargo test` builds it with the other examples; a run of
/// selected test targets (or a binary) does not, so it is built here when
/// missing or older than the layer's sources.
pub fn example_library(name: &str) -> PathBuf {
    let profile = profile_dir();
    let lib = profile.join("examples").join(format!("lib{name}.so"));
    let fresh = |lib: &Path| {
        std::fs::metadata(lib)
            .and_then(|m| m.modified())
            .is_ok_and(|built| newest_source(name).is_none_or(|(t, _)| t <= built))
    };
    static BUILD: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _one_at_a_time = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    if !fresh(&lib) {
        let mut cmd = Command::new(env!("CARGO"));
        cmd.args(["build", "--quiet", "-p", "fmi2-export", "--example", name])
            .current_dir(layer_dir());
        if profile.file_name().is_some_and(|n| n == "release") {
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

/// The most recently modified file of the sources of the example `name`.
fn newest_source(name: &str) -> Option<(std::time::SystemTime, PathBuf)> {
    let mut newest: Option<(std::time::SystemTime, PathBuf)> = None;
    let own = format!("examples/{name}.rs");
    for d in EXAMPLE_SOURCES.iter().copied().chain([own.as_str()]) {
        visit(&layer_dir().join(d), &mut |p| {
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

/// Every file under `dir` (or `dir` itself when it is a file), depth
/// first.
pub fn visit(dir: &Path, f: &mut dyn FnMut(&Path)) {
    if dir.is_file() {
        return f(dir);
    }
    let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            visit(&p, f);
        } else {
            f(&p);
        }
    }
}

/// The layer's example models (the conformance model, Dahlquist), each
/// with the library that exports it.
pub fn example_models() -> Vec<(&'static ModelEntry, PathBuf)> {
    fmi2_example_models::example_models()
        .into_iter()
        .map(|(e, example)| (e, example_library(example)))
        .collect()
}

/// The example models as FMI 3.0, each with its FMI 2.0 entry (the same
/// table) and the library exporting both.
pub fn example_models3() -> Vec<(&'static ModelEntry3, &'static ModelEntry, PathBuf)> {
    let two = fmi2_example_models::example_models();
    fmi2_example_models::example_models3()
        .into_iter()
        .map(|(e3, example)| {
            let (e2, _) = two
                .iter()
                .find(|(e2, _)| e2.identifier == e3.identifier)
                .expect("every FMI 3.0 example is an FMI 2.0 one too");
            (e3, *e2, example_library(example))
        })
        .collect()
}

/// Pack `models` into `dir`/<id>.fmu.
pub fn pack(
    models: Vec<(&'static ModelEntry, PathBuf)>,
    dir: &Path,
) -> Vec<(&'static ModelEntry, PathBuf)> {
    models
        .into_iter()
        .map(|(e, so)| {
            let path = dir.join(format!("{}.fmu", e.identifier));
            packaging::write_fmu(e, &so, &path).expect("packing works");
            (e, path)
        })
        .collect()
}

/// Pack FMI 3.0 `models` into `dir`/<id>.fmu.
pub fn pack3(
    models: Vec<(&'static ModelEntry3, &'static ModelEntry, PathBuf)>,
    dir: &Path,
) -> Vec<(&'static ModelEntry3, &'static ModelEntry, PathBuf)> {
    models
        .into_iter()
        .map(|(e3, e2, so)| {
            let path = dir.join(format!("{}.fmu", e3.identifier));
            packaging::write_fmu3(e3, &so, &path).expect("packing works");
            (e3, e2, path)
        })
        .collect()
}

/// Where the example FMUs of a test run go: target/tmp/fmi2-export-fmus/<tag>.
fn examples_dir(tag: &str) -> PathBuf {
    target_dir().join("tmp").join("fmi2-export-fmus").join(tag)
}

/// Pack every example model into target/tmp/fmi2-export-fmus/<tag>/<id>.fmu.
pub fn pack_examples(tag: &str) -> Vec<(&'static ModelEntry, PathBuf)> {
    pack(example_models(), &examples_dir(tag))
}

/// Pack every example model as FMI 3.0 into
/// target/tmp/fmi2-export-fmus/<tag>/fmi3/<id>.fmu.
pub fn pack_examples3(tag: &str) -> Vec<(&'static ModelEntry3, &'static ModelEntry, PathBuf)> {
    pack3(example_models3(), &examples_dir(tag).join("fmi3"))
}

/// Unzip an FMU into a fresh folder (no `unzip` needed on the machine).
pub fn unpack(fmu: &Path, into: &Path) -> PathBuf {
    let _ = std::fs::remove_dir_all(into);
    std::fs::create_dir_all(into).unwrap_or_else(|e| panic!("{}: {e}", into.display()));
    let file = std::fs::File::open(fmu).unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
    let mut zip = zip::ZipArchive::new(file).unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
    zip.extract(into)
        .unwrap_or_else(|e| panic!("{}: {e}", fmu.display()));
    into.to_path_buf()
}

/// Unpack packed FMI 2.0 FMUs into `dir`/<id>/.
pub fn unpack_into(packed: Vec<(&'static ModelEntry, PathBuf)>, dir: &Path) -> Vec<Unpacked> {
    packed
        .into_iter()
        .map(|(e, fmu)| {
            let into = dir.join(e.identifier);
            unpack(&fmu, &into);
            let so = into
                .join("binaries/linux64")
                .join(format!("{}.so", e.identifier));
            Unpacked {
                identifier: e.identifier,
                guid: e.guid.clone(),
                dir: into,
                so,
                entry: e,
            }
        })
        .collect()
}

/// Pack and unpack every example model into
/// target/tmp/fmi2-export-fmus/<tag>-unpacked/<id>/.
pub fn unpack_examples(tag: &str) -> Vec<Unpacked> {
    unpack_into(
        pack_examples(tag),
        &examples_dir(&format!("{tag}-unpacked")),
    )
}

/// The layer's C test programs (tests/c_master/*.c, tests/c_master3/*.c),
/// compiled against the standard's headers beside them.
fn c_program(folder: &str, name: &str, debug: bool) -> PathBuf {
    let dir = layer_dir().join("tests").join(folder);
    let exe = std::env::current_exe().expect("the running executable");
    let tag = exe.file_name().expect("a file").to_string_lossy();
    let out = scratch(&format!("{tag}-{name}")).join(name);
    fmi2_master::abi::compile_c_master(
        &dir.join(format!("{name}.c")),
        &dir.join("include"),
        &out,
        debug,
    )
}

/// The FMI 2.0 C master (tests/c_master/c_master.c), compiled once per
/// executable.
pub fn c_master_exe() -> PathBuf {
    static EXE: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    EXE.get_or_init(|| c_program("c_master", "c_master", false))
        .clone()
}

/// The instantiate/step/free cycler run under valgrind
/// (tests/c_master/c_cycles.c), with debug info.
pub fn c_cycles_exe() -> PathBuf {
    static EXE: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    EXE.get_or_init(|| c_program("c_master", "c_cycles", true))
        .clone()
}

/// The FMI 3.0 C master (tests/c_master3/c_master3.c), compiled once per
/// executable.
pub fn c_master3_exe() -> PathBuf {
    static EXE: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    EXE.get_or_init(|| c_program("c_master3", "c_master3", true))
        .clone()
}
