//! The rigid-body formulation is the plant as it was before the paper's
//! equations became the default (#21): at that round's parameters its whole
//! study, through the packed FMUs and the master, is byte-identical to the
//! study.csv and runs.csv that round produced (tests/fixtures, written by
//! `study` on the commit before the formulation parameter existed).

use vdcs_test_fmus as common;

use vdcs_tools::study::table::{runs_csv, study_csv, Row};
use vdcs_tools::study::{run_jobs, Case, FmuSet, Job, Scenario, Settings, SPEEDS_KMH};

/// The plant parameters of that round that the paper formulation's
/// calibration may have moved since (every other default is unchanged).
const BEFORE: &[(&str, f64)] = &[
    ("formulation", 2.0),
    ("e1", 0.136),
    ("e2", 0.3139),
    ("rail_upper_k1", 283.8e3),
    ("rail_upper_k2", 147.9e3),
    ("rail_upper_k3", 99.6e3),
    ("rail_upper_k4", 63.2e3),
    ("rail_upper_d1", 0.0611),
    ("rail_upper_d2", 0.2013),
    ("rail_upper_d3", 0.7812),
    ("rail_lower_k1", 499.8e3),
    ("rail_lower_k2", 178.6e3),
    ("rail_lower_k3", 62.9e3),
    ("rail_lower_k4", 25.7e3),
    ("rail_lower_d1", 0.0463),
    ("rail_lower_d2", 0.4619),
    ("rail_lower_d3", 0.6995),
    ("bumper_hinge_moment", 7.0e3),
    ("lo", 0.67),
    ("ai", 0.33),
    ("ao", 0.67),
    ("mu_lat", 1.0),
    ("v_lat_eps", 0.05),
    ("edge_k", 400.0e3),
    ("edge_force_max", 27.0e3),
    ("edge_depth", 0.17),
    ("edge_gap", 0.075),
];

#[test]
#[cfg_attr(debug_assertions, ignore)]
fn the_rigid_body_at_the_earlier_parameters_reproduces_the_earlier_study_to_the_byte() {
    let mut fmus = FmuSet::load(&common::project_fmus()).unwrap();
    fmus.set_overrides(
        BEFORE
            .iter()
            .map(|(n, v)| (format!("plant.{n}"), *v))
            .collect(),
    )
    .unwrap();
    let mut jobs = Vec::new();
    for scenario in Scenario::ALL {
        for case in Case::ALL {
            for speed_kmh in SPEEDS_KMH {
                jobs.push(Job::new(scenario, case, speed_kmh));
            }
        }
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let runs: Vec<_> = run_jobs(&fmus, &jobs, &Settings::default(), threads, &|_| {})
        .into_iter()
        .map(|r| r.expect("every run completes"))
        .collect();
    let rows: Vec<Row> = runs.iter().map(Row::from_run).collect();
    // study.csv without the energy column the formulation round added
    let study: String = study_csv(&rows)
        .lines()
        .map(|l| format!("{}\n", &l[..l.rfind(',').unwrap()]))
        .collect();
    let want = include_str!("fixtures/rigid_body_study.csv");
    assert!(study == want, "study.csv differs:\n{study}");
    assert_eq!(
        runs_csv(&runs),
        include_str!("fixtures/rigid_body_runs.csv")
    );
    // and the rigid body closes its energy balance in every run
    let worst = rows.iter().map(|r| r.energy_residual).fold(0.0, f64::max);
    assert!(
        worst < 2e-3,
        "largest energy residual {worst} of the initial kinetic energy"
    );
}
