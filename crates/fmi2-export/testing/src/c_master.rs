//! The FMI 2.0 C master of the layer's tests (tests/c_master/c_master.c,
//! compiled against the standard's headers) run on an unpacked FMU: it
//! calls the 34 functions as any C importer does, and its final values must
//! be bit-identical to the same run done in-process through the Rust API
//! of the model's entry.

use fmi2_example_models::conformance::{self, vr};
use fmi2_export::description::{Causality, VarType};
use fmi2_export::fmi2::instance::InstanceArgs;
use fmi2_export::fmi2::logging::Logger;
use fmi2_export::fmi2::types::Status;
use fmi2_export::fmi2::ModelEntry;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A value set before initialization: (type, value reference, value).
pub type Setting = (VarType, u32, String);

/// What the master sets before initialization: for the conformance model a
/// value of every type (a '%' in the string must reach the model and the
/// logger unharmed), for other models nothing.
pub fn settings(e: &ModelEntry) -> Vec<Setting> {
    if e.identifier == conformance::IDENTIFIER {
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

/// The number of variables of type `t`.
pub fn count(e: &ModelEntry, t: VarType) -> u32 {
    e.description.variables_of(t).count() as u32
}

/// The first Real of causality `c`.
pub fn first_real(e: &ModelEntry, c: Causality) -> Option<u32> {
    e.description
        .variables_of(VarType::Real)
        .find(|v| v.causality == c)
        .map(|v| v.value_reference)
}

/// The C master's run (the default experiment after `settings`) done
/// in-process, every value at the end keyed by `key(type, value
/// reference)`; Reals as their bits in hex.
pub fn reference_run(
    e: &ModelEntry,
    key: &dyn Fn(VarType, u32) -> String,
) -> HashMap<String, String> {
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

/// The FMI 2.0 C master's key of a value: "real 3", "string 0".
fn key2(t: VarType, r: u32) -> String {
    let name = match t {
        VarType::Real => "real",
        VarType::Integer => "integer",
        VarType::Boolean => "boolean",
        VarType::String => "string",
    };
    format!("{name} {r}")
}

/// The "final <type> <key> <value>" lines of a C master's output, Reals
/// (of type `real_type`) as their bits in hex.
pub fn finals(stdout: &str, real_type: &str) -> HashMap<String, String> {
    let mut finals = HashMap::new();
    for line in stdout.lines() {
        if let Some(rest) = line.strip_prefix("final ") {
            let mut it = rest.splitn(3, ' ');
            let (t, k, v) = (
                it.next().unwrap(),
                it.next().unwrap(),
                it.next().unwrap_or(""),
            );
            let v = if t == real_type {
                format!("{:016x}", v.parse::<f64>().unwrap().to_bits())
            } else {
                v.to_string()
            };
            finals.insert(format!("{t} {k}"), v);
        }
    }
    finals
}

/// Run the C master on an unpacked FMU (`dir`); its final values, keyed
/// like `reference_run`'s.
pub fn run_c_master(e: &ModelEntry, dir: &Path) -> HashMap<String, String> {
    let de = &e.description.default_experiment;
    let mut cmd = Command::new(crate::c_master_exe());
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
        cmd.arg(format!("{}:{r}={v}", &key2(t, r)[..1]));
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
    finals(&stdout, "real")
}

/// The keys on which two runs differ, each with both values.
pub fn differences(c: &HashMap<String, String>, rust: &HashMap<String, String>) -> Vec<String> {
    let mut keys: Vec<&String> = c.keys().chain(rust.keys()).collect();
    keys.sort();
    keys.dedup();
    keys.into_iter()
        .filter(|k| c.get(*k) != rust.get(*k))
        .map(|k| format!("{k}: C master {:?}, in-process {:?}", c.get(k), rust.get(k)))
        .collect()
}

/// Run the C master on one FMU, unpacked into `dir`: its XML must be what
/// the code generates and its values, bit for bit, the in-process run's
/// (Rust's floating point does not depend on the optimization level, so an
/// FMU built with another profile of the same code gives the same values;
/// one built from older code does not, and must be repacked).
pub fn check(e: &ModelEntry, fmu: &Path, dir: &Path) {
    crate::unpack(fmu, dir);
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
    assert!(
        xml == e.xml,
        "{} is stale (its modelDescription.xml is not what the code generates): repack it",
        fmu.display()
    );
    let c = run_c_master(e, dir);
    let differ = differences(&c, &reference_run(e, &key2));
    assert!(
        differ.is_empty(),
        "{}: C master and in-process run differ in {} values (a stale {}? repack it):\n{}",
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
