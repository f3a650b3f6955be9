//! A crash run that continues from a saved approach (the barrier
//! placement's co-simulation up to first contact, its FMU states restored
//! with fmi2SetFMUstate) is the crash run from t = 0 to the last bit: every
//! case and scenario, the rail curves moved (parameters that act only after
//! contact), the first inputs zeroed, and a controller that cannot save its
//! state (then there is nothing to restore and the run starts at t = 0).

use vdcs_test_fmus as common;

use vdcs_tools::master::{FirstInputs, Fmu, Mapping};
use vdcs_tools::study::run::{self, Keep, RunResult, T_IMPACT};
use vdcs_tools::study::{Case, End, FmuSet, Job, Replacement, Role, RunSpec, Scenario, Settings};

/// Every number of a run's result as bits (history included), so that two
/// runs compare equal only when they are the same to the last bit.
fn bits(r: &RunResult) -> Vec<u64> {
    let m = &r.maxima;
    let mut v: Vec<u64> = [
        r.solution.v0,
        r.solution.d0,
        m.crush,
        m.decel_g,
        m.pitch,
        m.pitch_acc,
        m.yaw,
        m.yaw_rate,
        m.yaw_acc,
        m.energy_residual,
        r.impact_time,
        r.impact_speed,
        r.end_time,
    ]
    .iter()
    .map(|x| x.to_bits())
    .collect();
    v.push(r.came_to_rest as u64);
    v.push(r.history.rows.len() as u64);
    v.extend(r.history.rows.iter().flatten().map(|x| x.to_bits()));
    v
}

/// The crash run of `job` three ways: from t = 0, continued from the
/// approach, and restored from the approach's states twice (the states stay
/// usable); all must be the same bits. Returns the run from t = 0.
fn check_job(fmus: &FmuSet, job: Job, settings: &Settings) -> RunResult {
    let spec = RunSpec::new(fmus, job, settings);
    let (s, mut a) = run::solve_case_keeping(&spec, None, Keep::States).unwrap();
    assert!(a.has_states(), "{job}: the approach kept no states");
    let from_zero = run::crash_run(&spec, s).unwrap();
    assert!(
        (from_zero.impact_time - T_IMPACT).abs() < 1e-6,
        "{job}: contact at {}",
        from_zero.impact_time
    );
    let expected = bits(&from_zero);
    for round in 0..2 {
        let again = a.crash_again(&spec, s, &[]).unwrap().unwrap();
        assert!(
            bits(&again) == expected,
            "{job}: restored run {round} differs from the run from t = 0"
        );
    }
    let continued = a.finish(&spec, s).unwrap();
    assert!(bits(&continued) == expected, "{job}: continued run differs");
    // The study's own path (solve, then continue) gives it too.
    let studied = run::run(&spec).unwrap();
    assert!(bits(&studied) == expected, "{job}: run::run differs");
    from_zero
}

#[test]
fn every_case_and_scenario_continues_from_its_approach_bit_for_bit() {
    let fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let settings = Settings::default();
    for scenario in Scenario::ALL {
        for case in Case::ALL {
            for speed in [25.0, 70.0] {
                let r = check_job(&fmus, Job::new(scenario, case, speed), &settings);
                assert!(r.came_to_rest, "{scenario:?} {case:?} {speed}");
            }
        }
    }
}

#[test]
fn zero_first_inputs_and_a_fixed_end_continue_bit_for_bit() {
    let fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let settings = Settings {
        first_inputs: FirstInputs::Zero,
        end: End::At(2.2),
        ..Settings::default()
    };
    let r = check_job(
        &fmus,
        Job::new(Scenario::Offset, Case::UnderPitch, 55.0),
        &settings,
    );
    assert_eq!(r.end_time, 2.2);
}

/// Parameters that act only after contact (the rail curves, as
/// `study --describe-json` flags them): the solve is the same for every
/// value, and each variant's crash continues from its approach bit for bit.
#[test]
fn a_sweep_of_crash_only_parameters_continues_bit_for_bit() {
    let mut fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let settings = Settings::default();
    let stiffnesses = rail_stiffnesses(&fmus);
    assert!(!stiffnesses.is_empty());
    let job = Job::new(Scenario::Full, Case::Abs, 55.0);
    let mut solutions = Vec::new();
    let mut crushes = Vec::new();
    for scale in [0.8, 1.0, 1.3] {
        let overrides = stiffnesses
            .iter()
            .map(|(n, k)| (n.clone(), k * scale))
            .chain([("plant.rail_reload_gap".to_string(), 2e-3 * scale)])
            .collect();
        fmus.set_overrides(overrides).unwrap();
        let r = check_job(&fmus, job, &settings);
        solutions.push((r.solution.v0.to_bits(), r.solution.d0.to_bits()));
        crushes.push(r.maxima.crush);
    }
    assert!(
        solutions.iter().all(|s| *s == solutions[0]),
        "{solutions:?}"
    );
    // The rails did change the crash: stiffer rails, less crush.
    assert!(
        crushes[0] > crushes[1] && crushes[1] > crushes[2],
        "{crushes:?}"
    );
}

/// One approach for every variant of the rails: the plant's after-contact
/// parameters are tunable, so a variant restores the states saved before
/// the contact of another variant's approach, sets its own rails there and
/// crashes exactly as when run with them from t = 0, whichever variant ran
/// before it (and back to the start values when it overrides nothing).
#[test]
fn one_approach_serves_every_rail_variant_bit_for_bit() {
    let mut fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let settings = Settings::default();
    let stiffnesses = rail_stiffnesses(&fmus);
    let stages = start_of(&fmus, "rail_upper_stages");
    let job = Job::new(Scenario::Offset, Case::UnderPitch, 40.0);
    let variant = |scale: f64| -> Vec<(String, f64)> {
        if scale == 1.0 {
            return Vec::new();
        }
        stiffnesses
            .iter()
            .map(|(n, k)| (n.clone(), k * scale))
            .chain([("plant.rail_upper_stages".to_string(), stages - 1.0)])
            .collect()
    };
    fmus.set_overrides(variant(1.0)).unwrap();
    let spec = RunSpec::new(&fmus, job, &settings);
    let (s, mut a) = run::solve_case_keeping(&spec, None, Keep::States).unwrap();
    let mut crushes = Vec::new();
    let mut held = variant(1.0);
    for scale in [0.7, 1.2, 1.0, 0.7] {
        let wanted = variant(scale);
        let mut reference = FmuSet::load(&common::project_fmus()).unwrap();
        reference.set_overrides(wanted.clone()).unwrap();
        let from_zero = run::crash_run(&RunSpec::new(&reference, job, &settings), s).unwrap();
        let changes = retune(&stiffnesses, stages, &held, &wanted);
        let again = a.crash_again(&spec, s, &changes).unwrap().unwrap();
        assert!(
            bits(&again) == bits(&from_zero),
            "scale {scale}: the retuned run differs from the run from t = 0"
        );
        held = wanted;
        crushes.push(again.maxima.crush);
    }
    assert!(
        crushes[0] > crushes[2] && crushes[2] > crushes[1],
        "{crushes:?}"
    );
}

/// The rail stiffnesses of the plant with their start values.
fn rail_stiffnesses(fmus: &FmuSet) -> Vec<(String, f64)> {
    fmus.plant
        .info
        .variables
        .iter()
        .filter(|v| v.name.starts_with("rail_upper_k") || v.name.starts_with("rail_lower_k"))
        .map(|v| (format!("plant.{}", v.name), start_of(fmus, &v.name)))
        .collect()
}

fn start_of(fmus: &FmuSet, name: &str) -> f64 {
    fmus.plant
        .info
        .variable(name)
        .unwrap()
        .start_number()
        .unwrap()
}

/// What to set to go from the overrides `held` to `wanted` (the start
/// values where `wanted` has none).
fn retune(
    stiffnesses: &[(String, f64)],
    stages: f64,
    held: &[(String, f64)],
    wanted: &[(String, f64)],
) -> Vec<(String, f64)> {
    if !wanted.is_empty() {
        return wanted.to_vec();
    }
    if held.is_empty() {
        return Vec::new();
    }
    let mut back = stiffnesses.to_vec();
    back.push(("plant.rail_upper_stages".to_string(), stages));
    back
}

/// A controller FMU that cannot save its state (canGetAndSetFMUstate not
/// "true"): the approach keeps nothing to restore, the crash run goes on
/// from the approach or from t = 0, the same either way.
#[test]
fn a_controller_without_states_runs_from_the_start() {
    let scratch = common::scratch("approach_no_states");
    let mut fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let brake = Fmu::load(&common::build_third_party_fmu(&scratch, None)).unwrap();
    assert!(!brake.info.can_get_and_set_fmu_state);
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/third_party_brake.map"
    ))
    .unwrap();
    fmus.replacement = Some(Replacement {
        role: Role::Abs,
        fmu: brake,
        mapping: Mapping::parse(&text).unwrap(),
    });
    let settings = Settings {
        end: End::At(T_IMPACT + 0.3),
        ..Settings::default()
    };
    let spec = RunSpec::new(&fmus, Job::new(Scenario::Full, Case::Abs, 55.0), &settings);
    let (s, mut a) = run::solve_case_keeping(&spec, None, Keep::States).unwrap();
    assert!(!a.has_states());
    assert!(a.crash_again(&spec, s, &[]).is_none());
    let from_zero = run::crash_run(&spec, s).unwrap();
    let continued = a.finish(&spec, s).unwrap();
    assert!(bits(&continued) == bits(&from_zero));
}
