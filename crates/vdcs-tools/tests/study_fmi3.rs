//! The study through the FMI 3.0 FMUs (`study --fmi 3`): the same models
//! and tables as the FMI 2.0 FMUs, called through fmi3*, must give the
//! same study.csv, runs.csv and histories byte for byte; FMUs of the two
//! versions couple in one system.

// The helpers shared with the FMU library's tests (crates/test-fmus).
use vdcs_test_fmus as common;

use std::path::{Path, PathBuf};
use vdcs_tools::master::{Fmu, Mapping};
use vdcs_tools::study::run::{self, T_IMPACT};
use vdcs_tools::study::{
    Case, End, FmiVersion, FmuSet, Job, Replacement, Role, RunSpec, Scenario, Settings, StudyConfig,
};

/// Every scenario and case at every impact speed, only the tables (no
/// figures, SSP files or animations: they are drawn from the same rows).
fn whole_study(out: PathBuf) -> StudyConfig {
    StudyConfig {
        scenarios: Scenario::ALL.to_vec(),
        cases: Case::ALL.to_vec(),
        speeds_kmh: vdcs_tools::study::SPEEDS_KMH.to_vec(),
        settings: Settings::default(),
        threads: std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1),
        out,
        figures: false,
        ssp: false,
        animations: false,
    }
}

fn run_study(dir: &Path, version: FmiVersion, tag: &str) -> PathBuf {
    let out = common::scratch(tag);
    let fmus = FmuSet::load_version(dir, version).unwrap();
    assert!(fmus.plant.is_fmi3() == (version == FmiVersion::V3));
    let cfg = whole_study(out.clone());
    vdcs_tools::study::run_study(&fmus, &cfg, &|_| {}).unwrap();
    out
}

/// The files below `dir` (relative names, sorted) with their bytes.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut v = Vec::new();
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        v.push((name, std::fs::read(e.path()).unwrap()));
    }
    v.sort();
    v
}

#[test]
fn the_whole_study_through_fmi3_equals_the_fmi2_one_bit_for_bit() {
    let two = run_study(&common::project_fmus(), FmiVersion::V2, "study_fmi3_v2");
    let three = run_study(
        &common::fmi3::project_fmus3(),
        FmiVersion::V3,
        "study_fmi3_v3",
    );
    for table in ["study.csv", "runs.csv"] {
        let a = std::fs::read_to_string(two.join(table)).unwrap();
        let b = std::fs::read_to_string(three.join(table)).unwrap();
        assert!(
            a.lines().count() > 40,
            "{table}: {} lines",
            a.lines().count()
        );
        for (i, (x, y)) in a.lines().zip(b.lines()).enumerate() {
            assert_eq!(x, y, "{table} line {}", i + 1);
        }
        assert_eq!(a, b, "{table}");
    }
    let (h2, h3) = (
        files(&two.join("histories")),
        files(&three.join("histories")),
    );
    assert_eq!(h2.len(), 40, "one history per run");
    assert!(h2 == h3, "the histories differ");
    // The reports differ only where they say which version ran (and in
    // provenance: the FMUs' tokens, digests and paths, the wall time).
    for (dir, master) in [(&two, "FMI 2.0 master"), (&three, "FMI 3.0 master")] {
        let report = std::fs::read_to_string(dir.join("report.md")).unwrap();
        assert!(
            report.contains(&format!("the project's {master}")),
            "{master}"
        );
    }
}

#[test]
fn fmi3_refuses_a_folder_of_fmi2_fmus_and_the_other_way_round() {
    let e = FmuSet::load_version(&common::project_fmus(), FmiVersion::V3)
        .err()
        .expect("FMI 2.0 FMUs refused for --fmi 3");
    assert!(
        e.to_string().contains("is an FMI 2.0 FMU, not FMI 3.0"),
        "{e}"
    );
    let e = FmuSet::load_version(&common::fmi3::project_fmus3(), FmiVersion::V2)
        .err()
        .expect("FMI 3.0 FMUs refused for --fmi 2");
    assert!(
        e.to_string().contains("is an FMI 3.0 FMU, not FMI 2.0"),
        "{e}"
    );
}

/// One ABS run with the controller `controller` in place of `fmus`'s own.
fn abs_run_with(mut fmus: FmuSet, controller: Option<&Path>) -> run::RunResult {
    if let Some(path) = controller {
        fmus.replacement = Some(Replacement {
            role: Role::Abs,
            fmu: Fmu::load(path).unwrap(),
            mapping: Mapping::default(),
        });
        fmus.check_replacement().unwrap();
    }
    let s = Settings {
        end: End::At(T_IMPACT + 0.3),
        ..Settings::default()
    };
    run::run(&RunSpec::new(
        &fmus,
        Job::new(Scenario::Offset, Case::Abs, 55.0),
        &s,
    ))
    .unwrap()
}

#[test]
fn an_fmi3_controller_couples_with_fmi2_fmus_and_the_other_way_round() {
    let (dir2, dir3) = (common::project_fmus(), common::fmi3::project_fmus3());
    let reference = abs_run_with(FmuSet::load(&dir2).unwrap(), None);
    let mixed = [
        (dir2.clone(), dir3.join("AbsController.fmu")),
        (dir3.clone(), dir2.join("AbsController.fmu")),
    ];
    for (ours, controller) in mixed {
        let fmus = FmuSet::load(&ours).unwrap();
        let user = Fmu::load(&controller).unwrap();
        assert_ne!(fmus.plant.is_fmi3(), user.is_fmi3(), "versions mixed");
        let r = abs_run_with(fmus, Some(&controller));
        let what = format!("{} with {}", ours.display(), controller.display());
        assert_eq!(r.maxima, reference.maxima, "{what}");
        assert_eq!(r.history.rows, reference.history.rows, "{what}");
        assert_eq!(r.solution, reference.solution, "{what}");
    }
}

/// The answers of the study binary's batch mode (the sweeps' Rust engine)
/// to `request`, our FMUs in `dir` run through `fmi`; the `ready` line
/// (which holds the pid) left out.
fn batch_answers(dir: &Path, fmi: &str, request: &str) -> String {
    use std::io::Write;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_study"))
        .args(["--batch", "--fmi", fmi, "--fmus"])
        .arg(dir)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("the study binary runs");
    let mut stdin = child.stdin.take().unwrap();
    stdin.write_all(request.as_bytes()).unwrap();
    drop(stdin);
    let out = child.wait_with_output().unwrap();
    assert!(out.status.success(), "study --batch --fmi {fmi}");
    let text = String::from_utf8(out.stdout).unwrap();
    text.lines().skip(1).collect::<Vec<_>>().join("\n")
}

#[test]
fn the_sweeps_rust_engine_answers_the_same_through_fmi3() {
    let request =
        "run scenario=offset case=under_pitch speed_kmh=70 step=0.001 t_max=6.5 plant.mu_o=0.9\n";
    let two = batch_answers(&common::project_fmus(), "2", request);
    let three = batch_answers(&common::fmi3::project_fmus3(), "3", request);
    assert!(two.contains("\"ok\":true"), "{two}");
    assert_eq!(two, three);
}
