//! The sweep engine (`study --batch`, src/study/batch.rs) answers with the
//! study's own numbers: a `solve` then a `run` from its initial conditions
//! give bit for bit the run of `run::run`, with and without a parameter
//! override; a bad request or a refused value is an answer, not the end.

// The helpers shared with the FMU library's tests (crates/test-fmus).
use vdcs_test_fmus as common;

use vdcs_tools::study::batch::{answer, serve};
use vdcs_tools::study::run;
use vdcs_tools::study::table::Row;
use vdcs_tools::study::{Case, FmuSet, Job, RunSpec, Scenario, Settings};

/// The value of `"key":` in a flat JSON answer.
fn field(json: &str, key: &str) -> String {
    let at = json
        .find(&format!("\"{key}\":"))
        .unwrap_or_else(|| panic!("{key} not in {json}"));
    let rest = &json[at + key.len() + 3..];
    let end = rest.find([',', '}']).unwrap_or(rest.len());
    rest[..end].to_string()
}

fn num(json: &str, key: &str) -> f64 {
    field(json, key).parse().unwrap()
}

fn solve_then_run(fmus: &mut FmuSet, head: &str, extra: &str) -> String {
    let solved = answer(fmus, &format!("solve {head} {extra}"));
    assert_eq!(field(&solved, "ok"), "true", "{solved}");
    let (v0, d0) = (field(&solved, "v0"), field(&solved, "d0"));
    let n = field(&solved, "solver_evaluations");
    answer(
        fmus,
        &format!("run {head} v0={v0} d0={d0} evaluations={n} {extra}"),
    )
}

#[test]
fn solve_and_run_answers_are_the_study_runs_bit_for_bit() {
    let mut fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let reference = run::run(&RunSpec::new(
        &fmus,
        Job::new(Scenario::Offset, Case::UnderPitch, 55.0),
        &Settings::default(),
    ))
    .unwrap();
    let got = solve_then_run(
        &mut fmus,
        "scenario=offset case=under_pitch speed_kmh=55 step=0.001 t_max=6.5",
        "",
    );
    let row = Row::from_run(&reference);
    // the answer names its maxima as study.csv does
    let names = &vdcs_tools::study::table::STUDY_COLUMNS[3..];
    for (name, value) in names.iter().zip(row.values) {
        assert_eq!(num(&got, name).to_bits(), value.to_bits(), "{name}: {got}");
    }
    assert_eq!(num(&got, "v0").to_bits(), reference.solution.v0.to_bits());
    assert_eq!(num(&got, "end_time"), reference.end_time);
    assert_eq!(field(&got, "came_to_rest"), "true");

    // An override set on every run of the point, the solve's included: the
    // study with it set by --set.
    let mut with = FmuSet::load(&common::project_fmus()).unwrap();
    with.set_overrides(vec![("plant.mu_o".into(), 0.6)])
        .unwrap();
    let reference = run::run(&RunSpec::new(
        &with,
        Job::new(Scenario::Full, Case::Abs, 40.0),
        &Settings::default(),
    ))
    .unwrap();
    let got = solve_then_run(
        &mut fmus,
        "scenario=full case=abs speed_kmh=40",
        "plant.mu_o=0.6",
    );
    assert_eq!(
        num(&got, "max_pitch_deg").to_bits(),
        Row::from_run(&reference).values[2].to_bits()
    );
    assert_eq!(num(&got, "v0").to_bits(), reference.solution.v0.to_bits());
}

#[test]
fn the_engine_goes_on_after_bad_requests_and_refused_values() {
    let mut fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let input = "run speed_kmh=70 colour=red\n\
                 \n\
                 solve case=under_pitch speed_kmh=55 suspension.target_pitch_gain=-1\n\
                 solve case=free_rolling speed_kmh=40\n";
    let mut out = Vec::new();
    serve(&mut fmus, input.as_bytes(), &mut out).unwrap();
    let lines: Vec<&str> = std::str::from_utf8(&out).unwrap().lines().collect();
    // every line is answered, the empty one too (issue #23)
    assert_eq!(lines.len(), 5, "{lines:?}");
    assert_eq!(field(lines[0], "ready"), "true");
    assert!(lines[1].contains("unknown key"), "{}", lines[1]);
    assert!(lines[2].contains("is empty"), "{}", lines[2]);
    assert!(
        lines[3].contains("\"ok\":false") && lines[3].contains("target_pitch_gain"),
        "{}",
        lines[3]
    );
    assert_eq!(field(lines[4], "ok"), "true", "{}", lines[4]);
    assert!((num(lines[4], "v0") - 40.0 / 3.6).abs() < 1e-2);
}

/// The engine's memory (`serve`, `answer_with`): a `solve` of a point that
/// differs from an earlier one only in after-contact parameters (the rail
/// curves) is the earlier solve, and a `run` of the solved point, whatever
/// its rails, continues from the solve's saved approach (the rails set
/// there, they are tunable); every answer is the one a fresh engine gives,
/// to the bit.
#[test]
fn remembered_solves_and_approaches_answer_as_a_fresh_engine() {
    use vdcs_tools::study::batch::{answer_with, Memory};
    let mut fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let head = "scenario=full case=anti_pitch speed_kmh=40";
    let soft = "plant.rail_upper_k1=1.5e5 plant.rail_lower_k1=2.5e5";
    let mut memory = Memory::default();
    let fresh = |fmus: &mut FmuSet, line: &str| answer(fmus, line);
    let solved = answer_with(&mut fmus, &mut memory, &format!("solve {head}"));
    assert_eq!(solved, fresh(&mut fmus, &format!("solve {head}")));
    let (v0, d0) = (field(&solved, "v0"), field(&solved, "d0"));
    let given = format!("v0={v0} d0={d0} evaluations=3");
    // the solved point, continued from the remembered approach, twice
    for _ in 0..2 {
        let line = format!("run {head} {given}");
        let got = answer_with(&mut fmus, &mut memory, &line);
        assert_eq!(got, fresh(&mut fmus, &line));
        assert!(num(&got, "max_deformation_m") > 0.1, "{got}");
    }
    // softer rails: the same solve, a different crash
    let line = format!("solve {head} {soft}");
    let shared = answer_with(&mut fmus, &mut memory, &line);
    assert_eq!(shared, fresh(&mut fmus, &line));
    assert_eq!(field(&shared, "v0"), v0);
    let line = format!("run {head} {given} {soft}");
    let got = answer_with(&mut fmus, &mut memory, &line);
    assert_eq!(got, fresh(&mut fmus, &line));
    // and back to the start values of the rails
    let line = format!("run {head} {given}");
    let stiff = answer_with(&mut fmus, &mut memory, &line);
    assert_eq!(stiff, fresh(&mut fmus, &line));
    assert!(num(&got, "max_deformation_m") > num(&stiff, "max_deformation_m"));
    // a parameter that acts before contact is a solve of its own
    let line = format!("solve {head} plant.mu_o=0.6");
    let other = answer_with(&mut fmus, &mut memory, &line);
    assert_eq!(other, fresh(&mut fmus, &line));
    assert_ne!(field(&other, "v0"), v0);
}
