//! The study's runs through the master on the project's packed FMUs, and
//! the same run with a third-party controller FMU in place of our ABS.

// The helpers shared with the FMU library's tests (tests/common).
#[path = "../../../tests/common/mod.rs"]
mod common;

use vdcs_tools::master::{Fmu, Mapping};
use vdcs_tools::study::paper::Metric;
use vdcs_tools::study::run::{self, SPEED_REQUIRED, T_IMPACT};
use vdcs_tools::study::{
    checks, Case, End, FmuSet, Job, OverrideError, Replacement, Role, RunSpec, Scenario, Settings,
};

fn settings(end: End) -> Settings {
    Settings {
        end,
        ..Settings::default()
    }
}

#[test]
fn free_rolling_full_frontal_meets_the_barrier_at_the_nominal_speed_and_comes_to_rest() {
    let fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let r = run::run(&RunSpec::new(
        &fmus,
        Job::new(Scenario::Full, Case::FreeRolling, 40.0),
        &Settings::default(),
    ))
    .unwrap();
    assert!(
        (r.impact_time - T_IMPACT).abs() < 1e-6,
        "impact at {}",
        r.impact_time
    );
    assert!(
        (r.impact_speed - 40.0 / 3.6).abs() < SPEED_REQUIRED,
        "impact at {} m/s",
        r.impact_speed
    );
    assert!(
        r.came_to_rest,
        "ended at {} s without coming to rest",
        r.end_time
    );
    assert!(r.end_time > T_IMPACT + 0.3);
    // A 40 km/h crash crushes the front by decimetres; there is no yaw.
    assert!(
        r.maxima.crush > 0.2 && r.maxima.crush < 1.0,
        "{:?}",
        r.maxima
    );
    assert!(r.maxima.decel_g > 5.0, "{:?}", r.maxima);
    assert_eq!(r.maxima.yaw, 0.0);
    // The history covers the run at every communication point.
    assert_eq!(
        r.history.rows.len() as u64,
        run::steps_to(r.end_time, 1e-3) + 1
    );
    let crush = r.history.column("crush_m").unwrap();
    let peak = crush.iter().map(|p| p.1).fold(0.0, f64::max);
    assert!(peak <= r.maxima.crush + 1e-12 && peak > 0.95 * r.maxima.crush);
}

#[test]
fn abs_braking_needs_a_higher_initial_speed_for_the_same_impact_speed() {
    let fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let s = settings(End::At(T_IMPACT + 0.2));
    let free = run::solve_case(&RunSpec::new(
        &fmus,
        Job::new(Scenario::Full, Case::FreeRolling, 55.0),
        &s,
    ))
    .unwrap();
    let abs = run::solve_case(&RunSpec::new(
        &fmus,
        Job::new(Scenario::Full, Case::Abs, 55.0),
        &s,
    ))
    .unwrap();
    assert!(
        (free.v0 - 55.0 / 3.6).abs() < 1e-3,
        "no rolling resistance: v0 = v"
    );
    // About 0.8-1 g for 1.5 s.
    let dv = abs.v0 - 55.0 / 3.6;
    assert!(
        dv > 0.6 * 9.81 * 1.5 && dv < 1.1 * 9.81 * 1.5,
        "ABS speed loss {dv} m/s"
    );
    assert!(abs.d0 < abs.v0 * T_IMPACT && abs.d0 > 55.0 / 3.6 * T_IMPACT);
}

#[test]
fn a_third_party_controller_replaces_our_abs_through_a_mapping() {
    let scratch = common::scratch("study_third_party");
    let mut fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let brake = Fmu::load(&common::build_third_party_fmu(&scratch, None)).unwrap();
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
    let s = settings(End::At(T_IMPACT + 0.2));
    let sys = fmus
        .build(Scenario::Full, Case::Abs, 55.0, 20.0, 1000.0)
        .unwrap();
    let mut conns: Vec<String> = sys
        .connections()
        .iter()
        .map(|(a, b)| format!("{a} -> {b}"))
        .collect();
    conns.sort();
    assert_eq!(
        conns,
        vec![
            "abs.torque_front -> plant.brake_torque_fL",
            "abs.torque_front -> plant.brake_torque_fR",
            "abs.torque_rear -> plant.brake_torque_rL",
            "abs.torque_rear -> plant.brake_torque_rR",
            "plant.vehicle_speed -> abs.v",
        ]
    );
    drop(sys);
    let r = run::run(&RunSpec::new(
        &fmus,
        Job::new(Scenario::Full, Case::Abs, 55.0),
        &s,
    ))
    .unwrap();
    assert!((r.impact_speed - 55.0 / 3.6).abs() < SPEED_REQUIRED);
    // Its fixed torques (1500 / 600 N m per wheel) brake the car before the
    // impact: the solver needed a higher initial speed than free rolling.
    assert!(r.solution.v0 > 55.0 / 3.6 + 2.0, "v0 = {}", r.solution.v0);
}

/// Offset orderings of crash-model.md section 10 that the calibrated plant
/// does not meet (docs/model.md 9.2): (speed km/h, rule).
const OFFSET_ORDERINGS_KNOWN_TO_FAIL: &[(f64, &str)] = &[(25.0, checks::YAW_RULE)];

/// Cells of the offset free-rolling row (Table 3) outside their tolerance
/// with the calibrated offset parameters (docs/model.md 9.2, the fit's
/// residuals): (metric, speed km/h). Every other cell must stay inside.
const TABLE3_CELLS_KNOWN_OUTSIDE: &[(Metric, f64)] = &[
    (Metric::Crush, 85.0),
    (Metric::Deceleration, 25.0),
    (Metric::Deceleration, 40.0),
    (Metric::Deceleration, 55.0),
    (Metric::Deceleration, 70.0),
    (Metric::PitchAcc, 40.0),
    (Metric::PitchAcc, 85.0),
    (Metric::Yaw, 70.0),
    (Metric::Yaw, 85.0),
    (Metric::YawAcc, 25.0),
    (Metric::YawAcc, 40.0),
    (Metric::YawAcc, 55.0),
    (Metric::YawAcc, 70.0),
    (Metric::YawAcc, 85.0),
];

/// Controlled full-frontal cells of Table 2 outside the tolerances
/// before the offset calibration (which does not touch the full frontal
/// scenario): (case, metric, speed km/h). No other cell may leave.
const TABLE2_CONTROLLED_KNOWN_OUTSIDE: &[(Case, Metric, f64)] = &[
    (Case::Abs, Metric::Crush, 25.0),
    (Case::AntiPitch, Metric::Crush, 40.0),
    (Case::AntiPitch, Metric::Crush, 70.0),
    (Case::UnderPitch, Metric::Crush, 40.0),
];

/// Controlled full-frontal pitch-acceleration cells of Table 2 outside 10 %
/// (docs/controllers.md section 7: the lowest reachable values). The five
/// others (ABS at 25, 40, 70, 85 km/h, anti-pitch at 25) are inside and may
/// not leave.
const TABLE2_PITCH_ACC_KNOWN_OUTSIDE: &[(Case, f64)] = &[
    (Case::Abs, 55.0),
    (Case::AntiPitch, 40.0),
    (Case::AntiPitch, 55.0),
    (Case::AntiPitch, 70.0),
    (Case::AntiPitch, 85.0),
    (Case::UnderPitch, 25.0),
    (Case::UnderPitch, 40.0),
    (Case::UnderPitch, 55.0),
    (Case::UnderPitch, 70.0),
    (Case::UnderPitch, 85.0),
];

/// The whole study (2 scenarios x 4 cases x 5 speeds) through the packed
/// FMUs and the master, as `scripts/study.sh` runs it: the orderings of
/// crash-model.md sections 7 and 10 hold at every speed in both scenarios
/// (but the offset ones listed as known to fail), the free-rolling row of
/// Table 2 is met through the C ABI (the physics test checks the same
/// cells without the FMI layer), no controlled Table 2 cell inside today
/// leaves its tolerance, and of the offset free-rolling row (Table 3) every
/// cell outside the known list is inside.
#[test]
#[cfg_attr(debug_assertions, ignore)]
fn the_study_through_the_fmus_meets_the_orderings_and_the_free_rolling_rows() {
    use vdcs_tools::study::{table::Row, SPEEDS_KMH};
    let fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let mut jobs = Vec::new();
    for scenario in Scenario::ALL {
        for case in Case::ALL {
            for speed_kmh in SPEEDS_KMH {
                jobs.push(Job {
                    scenario,
                    case,
                    speed_kmh,
                });
            }
        }
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let rows: Vec<Row> =
        vdcs_tools::study::run_jobs(&fmus, &jobs, &Settings::default(), threads, &|_| {})
            .into_iter()
            .map(|r| Row::from_run(&r.expect("every run completes")))
            .collect();
    let orderings = checks::orderings(&rows);
    // pitch and pitch acceleration in both scenarios; offset: yaw at every
    // speed, yaw rate and yaw acceleration from 40 km/h, three growth rules
    // between consecutive speeds
    let n = SPEEDS_KMH.len();
    assert_eq!(orderings.len(), 2 * 2 * n + n + 2 * (n - 1) + 3 * (n - 1));
    let failed: Vec<_> = orderings
        .iter()
        .filter(|o| {
            let known = o.scenario == "offset"
                && OFFSET_ORDERINGS_KNOWN_TO_FAIL.contains(&(o.speed_kmh, o.rule));
            !(o.holds || known)
        })
        .collect();
    assert!(failed.is_empty(), "orderings that fail: {failed:#?}");
    // free rolling: crush and deceleration within 3 %, pitch and pitch
    // acceleration within 10 % (all 20 cells)
    let (free, checked) = checks::table2_misses(&rows, &[Case::FreeRolling]);
    assert_eq!(checked, 20);
    assert!(free.is_empty(), "free-rolling cells outside: {free:#?}");
    let (misses, checked) =
        checks::table2_misses(&rows, &[Case::Abs, Case::AntiPitch, Case::UnderPitch]);
    assert_eq!(checked, 45);
    let left: Vec<_> = misses
        .iter()
        .filter(|m| !TABLE2_CONTROLLED_KNOWN_OUTSIDE.contains(&(m.case, m.metric, m.speed_kmh)))
        .collect();
    assert!(
        left.is_empty(),
        "controlled cells that left their tolerance: {left:#?}"
    );
    let (acc, checked) = checks::table2_pitch_acc_misses(&rows);
    assert_eq!(checked, 15);
    let left: Vec<_> = acc
        .iter()
        .filter(|m| !TABLE2_PITCH_ACC_KNOWN_OUTSIDE.contains(&(m.case, m.speed_kmh)))
        .collect();
    assert!(
        left.is_empty(),
        "controlled pitch-acceleration cells that left 10 %: {left:#?}"
    );
    let (offset, checked) = checks::table3_misses(&rows);
    assert_eq!(checked, 30);
    let left: Vec<_> = offset
        .iter()
        .filter(|m| !TABLE3_CELLS_KNOWN_OUTSIDE.contains(&(m.metric, m.speed_kmh)))
        .collect();
    assert!(
        left.is_empty(),
        "offset free-rolling cells outside: {left:#?}"
    );
    println!(
        "offset free rolling: {} of 30 cells inside; controlled full frontal: {} of 45",
        30 - offset.len(),
        45 - misses.len()
    );
}

/// `FmuSet::overrides` (the study's `--set`) reach the FMUs: with half the
/// tyre friction the ABS loses about half the speed before the impact.
#[test]
fn parameter_overrides_reach_every_run() {
    let mut fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let s = settings(End::At(T_IMPACT + 0.2));
    let dv = |fmus: &FmuSet| {
        run::solve_case(&RunSpec::new(
            fmus,
            Job::new(Scenario::Full, Case::Abs, 55.0),
            &s,
        ))
        .unwrap()
        .v0 - 55.0 / 3.6
    };
    let full = dv(&fmus);
    fmus.set_overrides(vec![("plant.mu_o".to_string(), 0.5)])
        .unwrap();
    let half = dv(&fmus);
    assert!(
        half > 0.35 * full && half < 0.65 * full,
        "speed lost with mu_o = 0.5: {half} m/s, with the default {full} m/s"
    );
    // written where the case has the component, not elsewhere
    let p = fmus.parameters(Scenario::Full, Case::FreeRolling, 55.0, 15.0, 22.0);
    assert!(p.iter().any(|(n, v)| n == "plant.mu_o" && *v == 0.5));
    fmus.set_overrides(vec![("abs.slip_high".to_string(), 0.25)])
        .unwrap();
    assert!(matches!(
        fmus.set_overrides(vec![("abs.nope".to_string(), 1.0)]),
        Err(OverrideError::UnknownVariable { variable, .. }) if variable == "nope"
    ));
    assert!(matches!(
        fmus.set_overrides(vec![("wheel.mu".to_string(), 1.0)]),
        Err(OverrideError::UnknownComponent { .. })
    ));
    // what the study sets itself is refused before any run, with the option named
    for (name, option) in [
        ("plant.v0", "--speeds"),
        ("plant.d0", "--speeds"),
        ("plant.scenario", "--scenarios"),
        ("suspension.mode", "--cases"),
        ("suspension.impact_speed", "--speeds"),
    ] {
        let err = fmus
            .set_overrides(vec![(name.to_string(), 30.0)])
            .unwrap_err();
        assert!(
            matches!(&err, OverrideError::SetByTheStudy { name: n, .. } if n == name),
            "{err}"
        );
        let err = err.to_string();
        assert!(err.contains(name) && err.contains(option), "{err}");
    }
    let p = fmus.parameters(Scenario::Full, Case::FreeRolling, 55.0, 15.0, 22.0);
    assert!(!p.iter().any(|(n, _)| n == "abs.slip_high"));
}

/// The under-pitch maximum pitch is smooth in the impact speed through the
/// old transition band (50-60 km/h), where it followed the phase of the
/// ABS-driven pitch swing at the impact while the loop worked near its
/// authority limit: before the approach phase, full frontal 3.28, 3.56,
/// 2.73, 3.47, 3.97, 3.22 deg at 50, 52, ..., 60 km/h (second differences
/// up to 1.6 deg; docs/controllers.md, section 6).
#[test]
#[cfg_attr(debug_assertions, ignore)]
fn under_pitch_max_pitch_is_smooth_through_the_transition_band() {
    let fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let speeds = [50.0, 52.0, 54.0, 56.0, 58.0, 60.0];
    for scenario in Scenario::ALL {
        let jobs: Vec<Job> = speeds
            .iter()
            .map(|&speed_kmh| Job {
                scenario,
                case: Case::UnderPitch,
                speed_kmh,
            })
            .collect();
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        let pitch: Vec<f64> =
            vdcs_tools::study::run_jobs(&fmus, &jobs, &Settings::default(), threads, &|_| {})
                .into_iter()
                .map(|r| r.expect("run").maxima.pitch.to_degrees())
                .collect();
        let worst = pitch
            .windows(3)
            .map(|w| (w[2] - 2.0 * w[1] + w[0]).abs())
            .fold(0.0, f64::max);
        assert!(
            worst < 0.3,
            "{scenario:?}: max pitch at {speeds:?} km/h: {pitch:?} (second difference {worst:.3} deg)"
        );
    }
}

/// A study's outputs say how they were made (command line, overrides, a
/// user's controller, every FMU with GUID and sha256, commit, date), and
/// nothing of an earlier study in the same folder survives to look fresh.
#[test]
fn the_outputs_carry_their_provenance_and_no_stale_file_of_an_earlier_run() {
    use vdcs_tools::study::{provenance, StudyConfig};
    let out = common::scratch("study_provenance");
    // an earlier study's figure (in its manifest), the user's own notes
    std::fs::create_dir_all(out.join("figures")).unwrap();
    std::fs::write(out.join("figures/full_pitch_25kmh.png"), b"old").unwrap();
    std::fs::write(out.join("report.md"), b"an old report").unwrap();
    std::fs::write(
        out.join("provenance.csv"),
        b"key,value\ndate_utc,2026-01-01T00:00:00Z\n",
    )
    .unwrap();
    std::fs::write(out.join("notes.txt"), b"the user's").unwrap();
    let mut fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let brake_fmu = common::build_third_party_fmu(&out.join("brake"), None);
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/third_party_brake.map"
    ))
    .unwrap();
    fmus.replacement = Some(Replacement {
        role: Role::Abs,
        fmu: Fmu::load(&brake_fmu).unwrap(),
        mapping: Mapping::parse(&text).unwrap(),
    });
    fmus.set_overrides(vec![("plant.mu_o".to_string(), 0.9)])
        .unwrap();
    let cfg = StudyConfig {
        scenarios: vec![Scenario::Full],
        cases: vec![Case::Abs],
        speeds_kmh: vec![55.0],
        settings: settings(End::At(T_IMPACT + 0.05)),
        threads: 1,
        out: out.clone(),
        figures: false,
        ssp: false,
        animations: false,
    };
    vdcs_tools::study::run_study(&fmus, &cfg, &|_| {}).unwrap();
    assert!(!out.join("figures").exists(), "stale figures left");
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    let csv = std::fs::read_to_string(out.join("provenance.csv")).unwrap();
    assert!(report.contains("## Provenance"), "{report}");
    assert!(report.contains("`plant.mu_o=0.9`"));
    assert!(csv.contains("override,plant.mu_o=0.9\n"));
    assert!(report.contains("in place of our abs"));
    assert!(report.contains("`abs.torque_front -> plant.brake_torque_fL`"));
    assert!(
        report.contains("not written by this run: brake, notes.txt"),
        "{report}"
    );
    let brake = Fmu::load(&brake_fmu).unwrap();
    for (fmu, path) in [
        (&fmus.plant, fmus.plant.source.clone()),
        (&fmus.abs, fmus.abs.source.clone()),
        (&fmus.suspension, fmus.suspension.source.clone()),
        (&brake, brake_fmu.clone()),
    ] {
        let sha = provenance::sha256_file(&path);
        assert_eq!(sha.len(), 64);
        for text in [&report, &csv] {
            assert!(text.contains(&fmu.info.guid), "{}", fmu.info.model_name);
            assert!(text.contains(&sha), "{}", fmu.info.model_name);
        }
    }
    let commit = provenance::source_commit(std::path::Path::new(env!("CARGO_MANIFEST_DIR")));
    assert!(csv.contains(&format!("commit,{commit}\n")), "{csv}");
    let date = csv
        .lines()
        .find_map(|l| l.strip_prefix("date_utc,"))
        .unwrap();
    assert!(
        date.len() == 20 && date.ends_with('Z') && date.starts_with("20"),
        "{date}"
    );
}

/// The controllers sample on their own 1 ms clock, so a master's step that
/// divides it does not change what the plant sees: every maximum of these
/// runs at 0.5 ms lies within 1 % of its 1 ms value. The cells are those
/// that moved most before the controllers had their own clock (full-frontal
/// under-pitch at 70 and 85 km/h: 3.18 -> 3.03 and 3.79 -> 3.63 deg of
/// maximum pitch, offset under-pitch at 85 km/h: 3.27 -> 3.13 deg), and one
/// of each other controlled case (docs/controllers.md, section 6).
#[test]
#[cfg_attr(debug_assertions, ignore)]
fn maxima_do_not_depend_on_a_communication_step_dividing_the_sample_period() {
    let fmus = FmuSet::load(&common::project_fmus()).unwrap();
    let jobs = [
        (Scenario::Full, Case::UnderPitch, 70.0),
        (Scenario::Full, Case::UnderPitch, 85.0),
        (Scenario::Offset, Case::UnderPitch, 85.0),
        (Scenario::Full, Case::AntiPitch, 70.0),
        (Scenario::Full, Case::Abs, 55.0),
    ]
    .map(|(scenario, case, speed_kmh)| Job {
        scenario,
        case,
        speed_kmh,
    });
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let maxima = |step: f64| -> Vec<[f64; 7]> {
        let s = Settings {
            step,
            ..Settings::default()
        };
        vdcs_tools::study::run_jobs(&fmus, &jobs, &s, threads, &|_| {})
            .into_iter()
            .map(|r| {
                let m = r.expect("every run completes").maxima;
                [
                    m.crush,
                    m.decel_g,
                    m.pitch,
                    m.pitch_acc,
                    m.yaw,
                    m.yaw_rate,
                    m.yaw_acc,
                ]
            })
            .collect()
    };
    let (fine, coarse) = (maxima(5e-4), maxima(1e-3));
    let names = [
        "crush",
        "decel",
        "pitch",
        "pitch acc",
        "yaw",
        "yaw rate",
        "yaw acc",
    ];
    let mut off = Vec::new();
    for ((job, f), c) in jobs.iter().zip(&fine).zip(&coarse) {
        for ((name, a), b) in names.iter().zip(f).zip(c) {
            let dev = if *a == 0.0 && *b == 0.0 {
                0.0
            } else {
                (b - a).abs() / a.abs()
            };
            if dev > 0.01 {
                off.push(format!("{job:?} {name}: {a} at 0.5 ms, {b} at 1 ms"));
            }
        }
    }
    assert!(off.is_empty(), "maxima more than 1 % apart: {off:#?}");
}
