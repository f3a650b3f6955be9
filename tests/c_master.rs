//! Runs the C master (crates/fmi2-export/tests/c_master/c_master.c, compiled by `common::c_master_exe`) on
//! every FMU: freshly packed ones of every exported model, and the shipped
//! fmus/*.fmu of the project models. The C master's final values must be
//! bit-identical to the same run done in-process through the Rust API.

use vdcs_test_fmus as common;

use fmi2_example_models::conformance::{self as test_model, vr};
use fmi2_export::description::{Causality, Value, VarType};
use fmi2_export::fmi2::instance::InstanceArgs;
use fmi2_export::fmi2::logging::Logger;
use fmi2_export::fmi2::ModelEntry;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// What the master sets before initialization, per model.
fn settings(e: &ModelEntry) -> Vec<(char, u32, String)> {
    if e.identifier == test_model::IDENTIFIER {
        vec![
            ('r', vr::K, "3.5".into()),
            ('r', vr::U, "1".into()),
            ('i', vr::STEP_LIMIT, "0".into()),
            ('b', vr::HOLD, "0".into()),
            // a '%' must reach the model (and the logger) unharmed
            ('s', vr::LABEL, "100% lag".into()),
        ]
    } else {
        Vec::new()
    }
}

fn count(e: &ModelEntry, t: VarType) -> usize {
    e.description.variables_of(t).count()
}

fn first_real(e: &ModelEntry, c: Causality) -> Option<u32> {
    e.description
        .variables_of(VarType::Real)
        .find(|v| v.causality == c)
        .map(|v| v.value_reference)
}

/// The same run as the C master's first pass, in-process.
fn reference_run(e: &ModelEntry) -> HashMap<String, String> {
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
            'r' => c.set_real(&[r], &[v.parse().unwrap()]),
            'i' => c.set_integer(&[r], &[v.parse().unwrap()]),
            'b' => c.set_boolean(&[r], &[v.parse().unwrap()]),
            _ => c.set_string(&[r], &[v]),
        }
        .unwrap();
    }
    c.enter_initialization_mode().unwrap();
    c.exit_initialization_mode().unwrap();
    let n = ((de.stop_time - de.start_time) / de.step_size).round() as i64;
    for k in 0..n {
        let t = de.start_time + k as f64 * de.step_size;
        assert!(c.do_step(t, de.step_size).unwrap() <= fmi2_export::fmi2::types::Status::Warning);
    }
    let mut out = HashMap::new();
    let vrs = |t| (0..count(e, t) as u32).collect::<Vec<u32>>();
    let r = vrs(VarType::Real);
    let mut reals = vec![0.0; r.len()];
    c.get_real(&r, &mut reals).unwrap();
    for (k, x) in reals.iter().enumerate() {
        out.insert(format!("real {k}"), format!("{:016x}", x.to_bits()));
    }
    let i = vrs(VarType::Integer);
    let mut ints = vec![0; i.len()];
    c.get_integer(&i, &mut ints).unwrap();
    for (k, x) in ints.iter().enumerate() {
        out.insert(format!("integer {k}"), x.to_string());
    }
    let b = vrs(VarType::Boolean);
    let mut bools = vec![0; b.len()];
    c.get_boolean(&b, &mut bools).unwrap();
    for (k, x) in bools.iter().enumerate() {
        out.insert(format!("boolean {k}"), x.to_string());
    }
    for v in md.variables_of(VarType::String) {
        let mut p = [std::ptr::null()];
        c.get_string(&[v.value_reference], &mut p).unwrap();
        let s = unsafe { std::ffi::CStr::from_ptr(p[0]) }
            .to_string_lossy()
            .into_owned();
        out.insert(format!("string {}", v.value_reference), s);
    }
    out
}

/// Run the C master on an unpacked FMU; its "final" lines, keyed like
/// `reference_run`'s.
fn run_c_master(e: &ModelEntry, dir: &Path) -> HashMap<String, String> {
    let de = &e.description.default_experiment;
    let mut cmd = Command::new(common::c_master_exe());
    cmd.arg(dir).arg(e.identifier).arg(&e.guid);
    for x in [de.start_time, de.stop_time, de.step_size] {
        cmd.arg(format!("{x:e}"));
    }
    for t in [
        VarType::Real,
        VarType::Integer,
        VarType::Boolean,
        VarType::String,
    ] {
        cmd.arg(count(e, t).to_string());
    }
    for (t, r, v) in settings(e) {
        cmd.arg(format!("{t}:{r}={v}"));
    }
    if let Some(u) = first_real(e, Causality::Input) {
        cmd.arg(format!("nan:{u}"));
    }
    if let Some(y) = first_real(e, Causality::Output) {
        cmd.arg(format!("out:{y}"));
    }
    let out = cmd.output().expect("the C master runs");
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success() && stdout.contains("\nPASS\n"),
        "C master failed on {} ({}):\n{stdout}\n--- log (last lines) ---\n{}",
        e.identifier,
        out.status,
        stderr.lines().rev().take(15).collect::<Vec<_>>().join("\n")
    );
    assert!(stdout.starts_with("symbols 34\n"));
    let mut finals = HashMap::new();
    for line in stdout.lines() {
        if let Some(rest) = line.strip_prefix("final ") {
            let mut it = rest.splitn(3, ' ');
            let (t, k, v) = (
                it.next().unwrap(),
                it.next().unwrap(),
                it.next().unwrap_or(""),
            );
            let v = if t == "real" {
                format!("{:016x}", v.parse::<f64>().unwrap().to_bits())
            } else {
                v.to_string()
            };
            finals.insert(format!("{t} {k}"), v);
        }
    }
    finals
}

/// Run the C master on one FMU: its XML must be what the code generates and
/// its values, bit for bit, the in-process run's (Rust's floating point does
/// not depend on the optimization level, so a shipped FMU built with another
/// profile of the same code gives the same values; one built from older code
/// does not, and must be repacked).
fn check(e: &ModelEntry, fmu: &Path, tag: &str) {
    let dir = common::root()
        .join("target")
        .join("test-fmus")
        .join(format!("{tag}-unpacked"))
        .join(e.identifier);
    common::unpack(fmu, &dir);
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
    assert!(
        xml == e.xml,
        "{} is stale (its modelDescription.xml is not what the code generates): \
         run `cargo build --release && cargo run --release --bin package`",
        fmu.display()
    );
    let c = run_c_master(e, &dir);
    let rust = reference_run(e);
    let mut keys: Vec<&String> = c.keys().chain(rust.keys()).collect();
    keys.sort();
    keys.dedup();
    let differ: Vec<String> = keys
        .into_iter()
        .filter(|k| c.get(*k) != rust.get(*k))
        .map(|k| format!("{k}: C master {:?}, in-process {:?}", c.get(k), rust.get(k)))
        .collect();
    assert!(
        differ.is_empty(),
        "{}: C master and in-process run differ in {} values (a stale {}? \
         cargo build --release && cargo run --release --bin package):\n{}",
        e.identifier,
        differ.len(),
        fmu.display(),
        differ.join("\n")
    );
    println!(
        "{}: C master passed, {} values identical to the in-process run",
        fmu.display(),
        c.len()
    );
}

#[test]
fn c_master_on_freshly_packed_fmus() {
    for (e, fmu) in common::pack_all("c-master") {
        check(e, &fmu, "c-master");
    }
}

#[test]
fn c_master_conformance_values_match_the_closed_form() {
    let e = test_model::entry();
    let fmu = common::pack_all("c-master-closed-form")
        .into_iter()
        .find(|(x, _)| x.identifier == e.identifier)
        .unwrap()
        .1;
    let dir = common::root()
        .join("target")
        .join("test-fmus")
        .join("closed-form-unpacked");
    common::unpack(&fmu, &dir);
    let c = run_c_master(e, &dir);
    let x = f64::from_bits(u64::from_str_radix(&c["real 0"], 16).unwrap());
    let (k, u, t) = (3.5, 1.0, e.description.default_experiment.stop_time);
    let exact = u / k * (1.0 - f64::exp(-k * t));
    assert!(
        (x - exact).abs() < 1e-12,
        "x({t}) = {x}, closed form {exact}"
    );
    assert_eq!(c["integer 1"], "200");
    assert_eq!(c["string 0"], "100% lag");
    let _ = Value::Real(0.0);
}

#[test]
fn c_master_on_shipped_fmus() {
    let models = vdcs_crash::project_models();
    assert!(models.len() >= 3, "the project's models are registered");
    for e in models {
        let fmu = common::root()
            .join("fmus")
            .join(format!("{}.fmu", e.identifier));
        if !fmu.is_file() {
            common::skip(
                &format!("tests/c_master.rs on {}", fmu.display()),
                "not built (cargo build --release && cargo run --release --bin package)",
                "VDCS_REQUIRE_PROJECT_FMUS",
            );
            continue;
        }
        check(e, &fmu, "shipped");
    }
}
