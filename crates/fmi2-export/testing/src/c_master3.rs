//! The FMI 3.0 C master of the layer's tests (tests/c_master3/c_master3.c,
//! compiled against the standard's own headers in tests/c_master3/include)
//! run on an unpacked FMI 3.0 FMU: its final values must be bit-identical
//! to the same run done in-process through the FMI 2.0 side of the same
//! library -- one table, one model, two versions, the same numbers.

use crate::c_master::{count, differences, finals, first_real, reference_run, settings};
use fmi2_export::description::xml3::{self, value_reference};
use fmi2_export::description::{Causality, VarType};
use fmi2_export::fmi2::ModelEntry as ModelEntry2;
use fmi2_export::fmi3::ModelEntry as ModelEntry3;
use std::collections::HashMap;
use std::path::Path;
use std::process::Command;

/// The FMI 3.0 name of a type, as the C master prints it.
fn type_key(t: VarType) -> &'static str {
    match t {
        VarType::Real => "float64",
        VarType::Integer => "int32",
        VarType::Boolean => "boolean",
        VarType::String => "string",
    }
}

/// The C master's key of a value: its type and FMI 3.0 value reference.
fn key3(t: VarType, r: u32) -> String {
    format!("{} {}", type_key(t), value_reference(t, r))
}

/// The C master's command line for `e3` unpacked in `dir`, up to the
/// experiment's stop time (the settings and probes follow).
pub fn command(e3: &ModelEntry3, e2: &ModelEntry2, dir: &Path, stop: f64) -> Command {
    let de = &e3.description.default_experiment;
    let mut cmd = Command::new(crate::c_master3_exe());
    cmd.arg(dir).arg(e3.identifier).arg(&e3.instantiation_token);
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
    cmd
}

/// Run the C master on an unpacked FMI 3.0 FMU; its final values.
pub fn run_c_master3(e3: &ModelEntry3, e2: &ModelEntry2, dir: &Path) -> HashMap<String, String> {
    let de = &e3.description.default_experiment;
    let mut cmd = command(e3, e2, dir, de.stop_time);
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
    finals(&stdout, "float64")
}

/// Run the FMI 3.0 C master on one FMU, unpacked into `dir`: its XML must
/// be what the code generates, its values the FMI 2.0 in-process run's.
pub fn check(e3: &ModelEntry3, e2: &ModelEntry2, fmu: &Path, dir: &Path) {
    crate::unpack(fmu, dir);
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
    assert!(
        xml == e3.xml,
        "{} is stale (its modelDescription.xml is not what the code generates): repack it",
        fmu.display()
    );
    let c = run_c_master3(e3, e2, dir);
    let differ = differences(&c, &reference_run(e2, &key3));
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
