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

/// A check that cannot run here: with the environment variable `require`
/// set (scripts/test-all.sh sets every one in CI, VDCS_CI=1) it fails;
/// otherwise it says SKIP with the reason, and appends the line to the file
/// VDCS_SKIP_LOG names (scripts/test-all.sh prints them all at the end, so
/// that no skip goes unseen behind cargo's captured output).
pub fn skip(what: &str, reason: &str, require: &str) {
    assert!(
        std::env::var_os(require).is_none(),
        "{what}: {reason}, and {require} requires it"
    );
    let line = format!("SKIP {what}: {reason} (set {require}=1 to make this a failure)");
    println!("{line}");
    if let Some(log) = std::env::var_os("VDCS_SKIP_LOG") {
        let mut f = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(&log)
            .unwrap_or_else(|e| panic!("VDCS_SKIP_LOG {}: {e}", Path::new(&log).display()));
        writeln!(f, "cargo test: {line}").expect("skip log written");
    }
}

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

/// The sources of the export layer's example libraries.
const EXAMPLE_SOURCES: &[&str] = &["crates/fmi2-export/src", "crates/fmi2-export/examples"];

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

/// Pack every model of `packed_models` into target/test-fmus/<tag>/.
pub fn pack_all(tag: &str) -> Vec<(&'static ModelEntry, PathBuf)> {
    let dir = root().join("target").join("test-fmus").join(tag);
    packed_models()
        .into_iter()
        .map(|(e, so)| {
            let path = dir.join(format!("{}.fmu", e.identifier));
            packaging::write_fmu(e, &so, &path).expect("packing works");
            (e, path)
        })
        .collect()
}

/// The conformance model's library of this test run's profile.
pub fn conformance_library() -> PathBuf {
    example_library("fmi2_conformance")
}

/// The library of the export layer's example `name`
/// (crates/fmi2-export/examples/<name>.rs) of this test run's profile.
/// `cargo test` builds it with the other examples; a run of selected test
/// targets does not, so it is built here then.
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
            .is_ok_and(|built| newest_source(EXAMPLE_SOURCES).is_none_or(|(t, _)| t <= built))
    };
    static BUILD: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _one_at_a_time = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    if !fresh(&lib) {
        let mut cmd = Command::new(env!("CARGO"));
        cmd.args(["build", "--quiet", "-p", "fmi2-export", "--example", name])
            .current_dir(root());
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

/// The most recently modified file under the given folders of the crate.
fn newest_source(dirs: &[&str]) -> Option<(std::time::SystemTime, PathBuf)> {
    let mut newest: Option<(std::time::SystemTime, PathBuf)> = None;
    for d in dirs {
        visit(&root().join(d), &mut |p| {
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

/// A fresh scratch folder under target/tmp/ (where cargo points an
/// integration test's CARGO_TARGET_TMPDIR) for one test.
pub fn scratch(name: &str) -> PathBuf {
    let d = target_dir().join("tmp").join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The target folder of this test run: the test executable is
/// target/<profile>/deps/<test>.
fn target_dir() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable");
    exe.ancestors()
        .nth(3)
        .expect("test executable under target/<profile>/deps")
        .to_path_buf()
}

/// The C master of the FMI layer's tests
/// (crates/fmi2-export/tests/c_master/c_master.c), compiled once per test
/// binary: the C-ABI tests run it on the project's FMUs too.
pub fn c_master_exe() -> PathBuf {
    static EXE: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    EXE.get_or_init(|| c_program("c_master", false)).clone()
}

/// The instantiate/step/free cycler run under valgrind
/// (crates/fmi2-export/tests/c_master/c_cycles.c), with debug info.
pub fn c_cycles_exe() -> PathBuf {
    static EXE: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    EXE.get_or_init(|| c_program("c_cycles", true)).clone()
}

fn c_program(name: &str, debug: bool) -> PathBuf {
    let dir = root().join("crates/fmi2-export/tests/c_master");
    let exe = std::env::current_exe().expect("test executable");
    let tag = exe.file_name().expect("a file").to_string_lossy();
    let out = target_dir()
        .join("tmp")
        .join(format!("{tag}-{name}"))
        .join(name);
    fmi2_master::abi::compile_c_master(
        &dir.join(format!("{name}.c")),
        &dir.join("include"),
        &out,
        debug,
    )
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

/// Pack every exported model from the freshly built library and unpack it
/// into target/test-fmus/<tag>-unpacked/<id>/.
pub fn unpack_all(tag: &str) -> Vec<Unpacked> {
    pack_all(tag)
        .into_iter()
        .map(|(e, fmu)| {
            let dir = root()
                .join("target")
                .join("test-fmus")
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
