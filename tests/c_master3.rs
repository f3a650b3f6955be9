//! Runs the FMI 3.0 C master (crates/fmi2-export/tests/c_master3/c_master3.c, compiled here
//! against the standard's own headers in crates/fmi2-export/tests/c_master3/include) on every
//! model packed as an FMI 3.0 FMU, and on the shipped fmus/fmi3/*.fmu. Its
//! final values must be bit-identical to the same run done in-process
//! through the FMI 2.0 side of the same library: one table, one model, two
//! versions, the same numbers.

use vdcs_test_fmus as common;

use fmi2_example_models::conformance::{self as test_model, vr};
use fmi2_export::description::xml3::{self, value_reference};
use fmi2_export::description::{Causality, VarType};
use fmi2_export::fmi2::instance::InstanceArgs;
use fmi2_export::fmi2::logging::Logger;
use fmi2_export::fmi2::types::Status;
use fmi2_export::fmi3::ModelEntry as ModelEntry3;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

type ModelEntry2 = fmi2_export::fmi2::ModelEntry;

/// The C master, compiled once per test run with the system C compiler.
fn c_master3() -> &'static Path {
    static EXE: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    EXE.get_or_init(|| {
        let root = common::root();
        let dir = root.join("target").join("test-fmus");
        std::fs::create_dir_all(&dir).unwrap();
        let exe = dir.join(format!("c_master3-{}", std::process::id()));
        let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
        let out = Command::new(&cc)
            .args([
                "-std=c99",
                "-D_POSIX_C_SOURCE=200809L",
                "-Wall",
                "-Wextra",
                "-O1",
            ])
            .arg("-I")
            .arg(root.join("crates/fmi2-export/tests/c_master3/include"))
            .arg(root.join("crates/fmi2-export/tests/c_master3/c_master3.c"))
            .arg("-o")
            .arg(&exe)
            .args(["-ldl", "-lm"])
            .output()
            .unwrap_or_else(|e| panic!("running the C compiler {cc:?}: {e}"));
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.success() && !stderr.contains("warning"),
            "compiling crates/fmi2-export/tests/c_master3/c_master3.c failed or warned:\n{stderr}"
        );
        exe
    })
}

/// What the master sets before initialization, per model, as (type, FMI
/// 2.0 value reference, value).
fn settings(e: &ModelEntry2) -> Vec<(VarType, u32, String)> {
    if e.identifier == test_model::IDENTIFIER {
        vec![
            (VarType::Real, vr::K, "3.5".into()),
            (VarType::Real, vr::U, "1".into()),
            (VarType::Integer, vr::STEP_LIMIT, "0".into()),
            (VarType::Boolean, vr::HOLD, "0".into()),
            (VarType::String, vr::LABEL, "100% lag".into()),
        ]
    } else {
        Vec::new()
    }
}

fn count(e: &ModelEntry2, t: VarType) -> u32 {
    e.description.variables_of(t).count() as u32
}

fn type_key(t: VarType) -> &'static str {
    match t {
        VarType::Real => "float64",
        VarType::Integer => "int32",
        VarType::Boolean => "boolean",
        VarType::String => "string",
    }
}

/// The C master's run, in-process through the FMI 2.0 instance of the same
/// model; keyed by FMI 3.0 value reference.
fn reference_run(e: &ModelEntry2) -> HashMap<String, String> {
    let md = e.description;
    let mut c = e.instantiate(InstanceArgs {
        resource_dir: PathBuf::new(),
        logger: Logger::silent(md),
    });
    let de = &md.default_experiment;
    c.setup_experiment(Some(1e-6), de.start_time, Some(de.stop_time))
        .unwrap();
    for (t, r, v) in settings(e) {
        match t {
            VarType::Real => c.set_real(&[r], &[v.parse().unwrap()]),
            VarType::Integer => c.set_integer(&[r], &[v.parse().unwrap()]),
            VarType::Boolean => c.set_boolean(&[r], &[v.parse().unwrap()]),
            VarType::String => c.set_string(&[r], &[v]),
        }
        .unwrap();
    }
    c.enter_initialization_mode().unwrap();
    c.exit_initialization_mode().unwrap();
    let n = ((de.stop_time - de.start_time) / de.step_size).round() as i64;
    for k in 0..n {
        let t = de.start_time + k as f64 * de.step_size;
        assert!(c.do_step(t, de.step_size).unwrap() <= Status::Warning);
    }
    let mut out = HashMap::new();
    let key = |t: VarType, r: u32| format!("{} {}", type_key(t), value_reference(t, r));
    let all = |t| (0..count(e, t)).collect::<Vec<u32>>();
    let r = all(VarType::Real);
    let mut reals = vec![0.0; r.len()];
    c.get_real(&r, &mut reals).unwrap();
    for (k, x) in r.iter().zip(&reals) {
        out.insert(key(VarType::Real, *k), format!("{:016x}", x.to_bits()));
    }
    let i = all(VarType::Integer);
    let mut ints = vec![0; i.len()];
    c.get_integer(&i, &mut ints).unwrap();
    for (k, x) in i.iter().zip(&ints) {
        out.insert(key(VarType::Integer, *k), x.to_string());
    }
    let b = all(VarType::Boolean);
    let mut bools = vec![0; b.len()];
    c.get_boolean(&b, &mut bools).unwrap();
    for (k, x) in b.iter().zip(&bools) {
        out.insert(key(VarType::Boolean, *k), x.to_string());
    }
    for k in all(VarType::String) {
        let mut p = [std::ptr::null()];
        c.get_string(&[k], &mut p).unwrap();
        let s = unsafe { std::ffi::CStr::from_ptr(p[0]) }.to_string_lossy();
        out.insert(key(VarType::String, k), s.into_owned());
    }
    out
}

fn first_real(e: &ModelEntry2, c: Causality) -> Option<u32> {
    e.description
        .variables_of(VarType::Real)
        .find(|v| v.causality == c)
        .map(|v| v.value_reference)
}

/// Run the C master on an unpacked FMI 3.0 FMU; its "final" lines.
fn run_c_master3(e3: &ModelEntry3, e2: &ModelEntry2, dir: &Path) -> HashMap<String, String> {
    let de = &e3.description.default_experiment;
    let mut cmd = Command::new(c_master3());
    cmd.arg(dir).arg(e3.identifier).arg(&e3.instantiation_token);
    for x in [de.start_time, de.stop_time, de.step_size] {
        cmd.arg(format!("{x:e}"));
    }
    for t in [
        VarType::Real,
        VarType::Integer,
        VarType::Boolean,
        VarType::String,
    ] {
        cmd.arg(count(e2, t).to_string());
    }
    for b in [
        xml3::INT32_BASE,
        xml3::BOOLEAN_BASE,
        xml3::STRING_BASE,
        xml3::TIME_VALUE_REFERENCE,
    ] {
        cmd.arg(b.to_string());
    }
    for (t, r, v) in settings(e2) {
        let letter = &type_key(t)[..1];
        cmd.arg(format!("{letter}:{}={v}", value_reference(t, r)));
    }
    if let Some(u) = first_real(e2, Causality::Input) {
        cmd.arg(format!("nan:{u}"));
    }
    if let Some(y) = first_real(e2, Causality::Output) {
        cmd.arg(format!("out:{y}"));
    }
    let out = cmd.output().expect("the C master runs");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success() && stdout.contains("\nPASS\n"),
        "C master 3 failed on {} ({}):\n{stdout}\n--- log (last lines) ---\n{}",
        e3.identifier,
        out.status,
        stderr.lines().rev().take(15).collect::<Vec<_>>().join("\n")
    );
    assert!(stdout.starts_with("symbols 75\n"), "{stdout}");
    let mut finals = HashMap::new();
    for line in stdout.lines() {
        if let Some(rest) = line.strip_prefix("final ") {
            let mut it = rest.splitn(3, ' ');
            let (t, k, v) = (
                it.next().unwrap(),
                it.next().unwrap(),
                it.next().unwrap_or(""),
            );
            let v = if t == "float64" {
                format!("{:016x}", v.parse::<f64>().unwrap().to_bits())
            } else {
                v.to_string()
            };
            finals.insert(format!("{t} {k}"), v);
        }
    }
    finals
}

fn check(e3: &ModelEntry3, e2: &ModelEntry2, fmu: &Path, tag: &str) {
    let dir = common::root()
        .join("target")
        .join("test-fmus")
        .join(format!("{tag}-unpacked3"))
        .join(e3.identifier);
    common::unpack(fmu, &dir);
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
    assert!(
        xml == e3.xml,
        "{} is stale (its modelDescription.xml is not what the code generates): \
         run `cargo build --release && cargo run --release --bin package`",
        fmu.display()
    );
    let c = run_c_master3(e3, e2, &dir);
    let rust = reference_run(e2);
    let mut keys: Vec<&String> = c.keys().chain(rust.keys()).collect();
    keys.sort();
    keys.dedup();
    let differ: Vec<String> = keys
        .into_iter()
        .filter(|k| c.get(*k) != rust.get(*k))
        .map(|k| {
            format!(
                "{k}: C master (FMI 3.0) {:?}, in-process (FMI 2.0) {:?}",
                c.get(k),
                rust.get(k)
            )
        })
        .collect();
    assert!(
        differ.is_empty(),
        "{}: the FMI 3.0 C master and the FMI 2.0 in-process run differ in {} values:\n{}",
        e3.identifier,
        differ.len(),
        differ.join("\n")
    );
    println!(
        "{}: FMI 3.0 C master passed, {} values identical to the FMI 2.0 run",
        fmu.display(),
        c.len()
    );
}

#[test]
fn c_master3_on_freshly_packed_fmus() {
    let packed = common::fmi3::pack_all3("c-master3");
    assert!(packed.len() >= 5, "three project models and two examples");
    for (e3, e2, fmu) in packed {
        check(e3, e2, &fmu, "c-master3");
    }
}

#[test]
fn c_master3_on_shipped_fmus() {
    for (e3, e2, _) in common::fmi3::packed_models3() {
        if !vdcs_crash::project_models3()
            .iter()
            .any(|p| p.identifier == e3.identifier)
        {
            continue;
        }
        let fmu = common::root()
            .join("fmus")
            .join("fmi3")
            .join(format!("{}.fmu", e3.identifier));
        if !fmu.is_file() {
            common::skip(
                &format!("tests/c_master3.rs on {}", fmu.display()),
                "not built (cargo build --release && cargo run --release --bin package)",
                "VDCS_REQUIRE_PROJECT_FMUS",
            );
            continue;
        }
        check(e3, e2, &fmu, "shipped3");
    }
}

/// valgrind memcheck on the FMI 3.0 C master's whole sequence (instantiate,
/// refusals, steps, get/set of every type, FMU states, serialize, reset,
/// free) on every FMI 3.0 FMU: no invalid access, nothing definitely or
/// indirectly lost. Without valgrind: SKIP (a failure with
/// VDCS_REQUIRE_VALGRIND, as tests/valgrind.rs).
#[test]
fn c_master3_under_memcheck_leaks_nothing() {
    if Command::new("valgrind").arg("--version").output().is_err() {
        common::skip(
            "tests/c_master3.rs (memcheck of every FMI 3.0 FMU)",
            "valgrind not installed",
            "VDCS_REQUIRE_VALGRIND",
        );
        return;
    }
    for (e3, e2, fmu) in common::fmi3::pack_all3("c-master3-memcheck") {
        let dir = common::root()
            .join("target/test-fmus/c-master3-memcheck-unpacked")
            .join(e3.identifier);
        common::unpack(&fmu, &dir);
        let de = &e3.description.default_experiment;
        let mut cmd = Command::new("valgrind");
        cmd.args([
            "--tool=memcheck",
            "--leak-check=full",
            "--show-leak-kinds=definite,indirect",
            "--errors-for-leak-kinds=definite,indirect",
            "--error-exitcode=99",
        ])
        .arg(c_master3())
        .arg(&dir)
        .arg(e3.identifier)
        .arg(&e3.instantiation_token)
        // the library's once-built tables stay reachable (see c_master3.c)
        .env("C_MASTER3_KEEP_LOADED", "1");
        // a short experiment: 20 steps of the model's own step size
        let stop = de.start_time + 20.0 * de.step_size;
        for x in [de.start_time, stop, de.step_size] {
            cmd.arg(format!("{x:e}"));
        }
        for t in [
            VarType::Real,
            VarType::Integer,
            VarType::Boolean,
            VarType::String,
        ] {
            cmd.arg(count(e2, t).to_string());
        }
        for b in [
            xml3::INT32_BASE,
            xml3::BOOLEAN_BASE,
            xml3::STRING_BASE,
            xml3::TIME_VALUE_REFERENCE,
        ] {
            cmd.arg(b.to_string());
        }
        let out = cmd.output().expect("valgrind runs");
        let stdout = String::from_utf8_lossy(&out.stdout);
        let stderr = String::from_utf8_lossy(&out.stderr);
        let summary: Vec<&str> = stderr
            .lines()
            .filter(|l| l.contains("ERROR SUMMARY") || l.contains("definitely lost"))
            .collect();
        assert!(
            out.status.success() && stdout.contains("\nPASS\n"),
            "{} under memcheck ({}):\n{stdout}\n{}",
            e3.identifier,
            out.status,
            stderr.lines().rev().take(30).collect::<Vec<_>>().join("\n")
        );
        println!("{}: {}", e3.identifier, summary.join(" | "));
    }
}
