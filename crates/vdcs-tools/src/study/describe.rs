//! The study's rules as data, for `study --describe-json`: the Python
//! package (python/vdcs_crash/rules.py) reads the step, the impact and rest
//! rules, the solver's settings, the names of the components, parameters
//! and signals, the cases, the columns of study.csv, every FMU parameter
//! with when it acts, and the sweeps' parameter families from here, so the
//! two masters cannot drift apart by a restated constant.
//!
//! Every value is taken from the constant the Rust study itself uses; the
//! two literals that live inside function bodies (the impact-time check of
//! `run::check_impact`, the slope range of the solver) are restated here
//! once and tied to that code by tests of its behaviour.

use super::cases::{Case, Scenario};
use super::run::{self, RestRule, Settings};
use super::signals as sig;
use super::solve;
use super::table::{RUNS_COLUMNS, STUDY_COLUMNS};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use vdcs_crash::models;
use vdcs_crash::spec::Acts;

/// Bumped when a field changes meaning or goes away, so a script can refuse
/// a description it does not understand.
pub const FORMAT: u32 = 1;

/// |impact_time - T_IMPACT| bound [s] of `run::check_impact`: the barrier is
/// placed to CONTACT_TIME_TOLERANCE, plus room for the plant's event location.
pub const IMPACT_TIME_CHECK: f64 = 1e-6;

/// Secant slopes the solver accepts (`solve::solve_initial_speed`); outside,
/// it falls back to slope 1.
pub const SLOPE_RANGE: [f64; 2] = [0.2, 5.0];

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Description {
    pub format: u32,
    /// Component names in a coupled system (and in mapping files, SSPs).
    pub components: Roles,
    /// File names of our FMUs in the fmus/ folder.
    pub fmus: Roles,
    pub parameters: Parameters,
    pub signals: Signals,
    /// The plant's running maxima, in the order of study.csv's columns.
    pub maxima: Vec<String>,
    pub study_columns: Vec<String>,
    /// The columns of study.csv after scenario, case and speed: the metrics.
    pub metric_columns: Vec<String>,
    pub runs_columns: Vec<String>,
    /// Time-history columns: (CSV header, plant output, factor).
    pub history: Vec<(String, String, f64)>,
    pub scenarios: Vec<ScenarioRule>,
    pub cases: Vec<CaseRule>,
    /// The study's default impact speeds [km/h].
    pub speeds_kmh: Vec<f64>,
    /// Default communication step [s].
    pub step: f64,
    pub impact: ImpactRule,
    pub solver: SolverRule,
    pub rest: RestRuleData,
    /// Degrees per radian, as the study converts.
    pub deg: f64,
    /// The impact speeds of the paper's tables [km/h].
    pub paper_speeds_kmh: Vec<f64>,
    /// The paper's Table 2 (docs/paper-checks.md section 1): (study.csv
    /// column, case name, one value per `paper_speeds_kmh`).
    pub paper_table2: Vec<(String, String, Vec<f64>)>,
    /// The bounds on the run settings (`run::check_settings`) and the
    /// batch engine's default wall-time limit per point.
    #[serde(default)]
    pub limits: Limits,
    /// Every parameter of our three FMUs, with when it acts and the
    /// convenience families it belongs to (`families`).
    #[serde(default)]
    pub fmu_parameters: Vec<FmuParameter>,
    /// The sweeps' convenience knobs, by name: what each one sets.
    #[serde(default)]
    pub families: BTreeMap<String, Family>,
}

/// A parameter of one of our FMUs (vdcs_crash::models::parameters).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FmuParameter {
    /// The FMU's model identifier.
    pub fmu: String,
    pub name: String,
    pub unit: String,
    /// It acts only once the car touches the barrier (spec::Acts): runs
    /// that differ only in such parameters share the approach, bit for bit.
    pub after_contact: bool,
    /// The families (`Description::families`) that set it.
    pub families: Vec<String>,
}

/// A convenience knob of the sweeps: one number that sets several FMU
/// parameters. `members` are "Fmu.name"; `roles` says which member plays
/// which part of the rule in `description`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Family {
    pub description: String,
    pub members: Vec<String>,
    pub roles: BTreeMap<String, Vec<String>>,
}

/// The knob that scales the rails' force-deformation curves.
pub const RAIL_SCALE: &str = "rail_scale";
/// The knob of a fixed under-pitch target.
pub const UNDER_PITCH_TARGET: &str = "under_pitch_target_deg";

/// `run::check_settings`: the communication step within
/// `step_range_factors` times the plant's DefaultExperiment stepSize, the
/// end of a run after the impact and by `end_factor` times its stopTime;
/// `wall_s` the batch engine's default limit per request.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Limits {
    pub step_range_factors: [f64; 2],
    pub end_factor: f64,
    pub wall_s: f64,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            step_range_factors: [run::STEP_RANGE_FACTORS.0, run::STEP_RANGE_FACTORS.1],
            end_factor: run::END_FACTOR,
            wall_s: super::batch::WALL_S,
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Roles {
    pub plant: String,
    pub abs: String,
    pub suspension: String,
}

/// The parameters the study sets itself.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    pub scenario: String,
    pub v0: String,
    pub d0: String,
    pub suspension_mode: String,
    pub suspension_impact_speed: String,
}

/// Plant outputs read by the study's logic.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Signals {
    pub speed: String,
    pub distance: String,
    pub contact: String,
    pub pitch_rate: String,
    pub yaw_rate: String,
    pub decel_g: String,
    pub impact_time: String,
    pub impact_speed: String,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScenarioRule {
    pub name: String,
    /// Value of the plant's `scenario` parameter.
    pub plant_code: i32,
    /// Whether study.csv reports the yaw maxima (else 0: the full frontal
    /// model has no yaw degree of freedom), as `table::Row::from_run`.
    pub yaw_reported: bool,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CaseRule {
    pub name: String,
    pub label: String,
    pub uses_abs: bool,
    /// The ActiveSuspension `mode`, if the case has active suspension.
    pub suspension_mode: Option<i32>,
}

/// How the impact is placed (src/study/run.rs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ImpactRule {
    pub t_impact: f64,
    pub speed_tolerance: f64,
    pub speed_required: f64,
    pub speed_usable: f64,
    pub contact_time_tolerance: f64,
    pub contact_iterations: usize,
    pub far_away: f64,
    pub impact_time_check: f64,
}

/// The initial-speed solver's settings (src/study/solve.rs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolverRule {
    pub max_evaluations: usize,
    pub bracket_collapsed: f64,
    pub scan_step: f64,
    pub scan_points: usize,
    pub slope_range: [f64; 2],
}

/// `run::RestRule::default()`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RestRuleData {
    pub rate_limit: f64,
    pub decel_limit: f64,
    pub hold: f64,
    pub t_max: f64,
}

fn strings(names: &[&str]) -> Vec<String> {
    names.iter().map(|s| s.to_string()).collect()
}

fn roles(plant: &str, abs: &str, suspension: &str) -> Roles {
    Roles {
        plant: plant.into(),
        abs: abs.into(),
        suspension: suspension.into(),
    }
}

fn signals() -> Signals {
    Signals {
        speed: sig::SPEED.into(),
        distance: sig::DISTANCE.into(),
        contact: sig::CONTACT.into(),
        pitch_rate: sig::PITCH_RATE.into(),
        yaw_rate: sig::YAW_RATE.into(),
        decel_g: sig::DECEL_G.into(),
        impact_time: sig::IMPACT_TIME.into(),
        impact_speed: sig::IMPACT_SPEED.into(),
    }
}

fn parameters() -> Parameters {
    Parameters {
        scenario: sig::P_SCENARIO.into(),
        v0: sig::P_V0.into(),
        d0: sig::P_D0.into(),
        suspension_mode: sig::AS_MODE.into(),
        suspension_impact_speed: sig::AS_IMPACT_SPEED.into(),
    }
}

fn impact() -> ImpactRule {
    ImpactRule {
        t_impact: run::T_IMPACT,
        speed_tolerance: run::SPEED_TOLERANCE,
        speed_required: run::SPEED_REQUIRED,
        speed_usable: run::SPEED_USABLE,
        contact_time_tolerance: run::CONTACT_TIME_TOLERANCE,
        contact_iterations: run::CONTACT_ITERATIONS,
        far_away: run::FAR_AWAY,
        impact_time_check: IMPACT_TIME_CHECK,
    }
}

fn solver() -> SolverRule {
    SolverRule {
        max_evaluations: solve::MAX_EVALUATIONS,
        bracket_collapsed: solve::BRACKET_COLLAPSED,
        scan_step: solve::SCAN_STEP,
        scan_points: solve::SCAN_POINTS,
        slope_range: SLOPE_RANGE,
    }
}

fn rest() -> RestRuleData {
    let r = RestRule::default();
    RestRuleData {
        rate_limit: r.rate_limit,
        decel_limit: r.decel_limit,
        hold: r.hold,
        t_max: r.t_max,
    }
}

fn scenarios() -> Vec<ScenarioRule> {
    Scenario::ALL
        .iter()
        .map(|s| ScenarioRule {
            name: s.name().into(),
            plant_code: s.plant_code(),
            yaw_reported: *s == Scenario::Offset,
        })
        .collect()
}

fn cases() -> Vec<CaseRule> {
    Case::ALL
        .iter()
        .map(|c| CaseRule {
            name: c.name().into(),
            label: c.label().into(),
            uses_abs: c.uses_abs(),
            suspension_mode: c.suspension_mode(),
        })
        .collect()
}

fn qualified(fmu: &str, names: &[&str]) -> Vec<String> {
    names.iter().map(|n| format!("{fmu}.{n}")).collect()
}

/// The families: `rail_scale` multiplies every rail stiffness (the stages'
/// breakpoints stay); `under_pitch_target_deg` fixes the under-pitch
/// target (its speed schedule, knee and approach phase switched off).
fn families(params: &[models::ParamInfo]) -> BTreeMap<String, Family> {
    let plant = models::plant::IDENTIFIER;
    let stiffness: Vec<String> = params
        .iter()
        .filter(|p| p.fmu == plant)
        .filter(|p| p.name.starts_with("rail_upper_k") || p.name.starts_with("rail_lower_k"))
        .map(|p| format!("{plant}.{}", p.name))
        .collect();
    let rails = Family {
        description: "multiplies the stiffness of every stage of the upper and lower rail curves \
                      (`scaled`, times their start values); the stage breakpoints stay"
            .into(),
        members: stiffness.clone(),
        roles: BTreeMap::from([("scaled".to_string(), stiffness)]),
    };
    let suspension = "ActiveSuspension";
    let target = qualified(suspension, &["target_pitch"]);
    let zeroed = qualified(
        suspension,
        &[
            "target_pitch_gain",
            "target_pitch_gain_high",
            "approach_time_gain",
        ],
    );
    let floor = qualified(suspension, &["target_pitch_min"]);
    let pitch = Family {
        description:
            "a fixed under-pitch target x degrees nose up: `target` = -x deg, `zeroed` = 0 \
                      (no speed schedule, no knee, no approach phase), `floor` lowered to -x deg \
                      if -x is below it"
                .into(),
        members: [target.clone(), zeroed.clone(), floor.clone()].concat(),
        roles: BTreeMap::from([
            ("target".to_string(), target),
            ("zeroed".to_string(), zeroed),
            ("floor".to_string(), floor),
        ]),
    };
    BTreeMap::from([
        (RAIL_SCALE.to_string(), rails),
        (UNDER_PITCH_TARGET.to_string(), pitch),
    ])
}

/// Every FMU parameter with when it acts and its families.
fn fmu_parameters(
    params: &[models::ParamInfo],
    families: &BTreeMap<String, Family>,
) -> Vec<FmuParameter> {
    params
        .iter()
        .map(|p| {
            let full = format!("{}.{}", p.fmu, p.name);
            FmuParameter {
                fmu: p.fmu.clone(),
                name: p.name.clone(),
                unit: p.unit.clone(),
                after_contact: p.acts == Acts::AfterContact,
                families: families
                    .iter()
                    .filter(|(_, f)| f.members.contains(&full))
                    .map(|(n, _)| n.clone())
                    .collect(),
            }
        })
        .collect()
}

/// The study's rules as the Rust study applies them.
pub fn describe() -> Description {
    let params = models::parameters();
    let families = families(&params);
    Description {
        fmu_parameters: fmu_parameters(&params, &families),
        families,
        format: FORMAT,
        components: roles(sig::PLANT, sig::ABS, sig::SUSPENSION),
        fmus: roles(sig::PLANT_FMU, sig::ABS_FMU, sig::SUSPENSION_FMU),
        parameters: parameters(),
        signals: signals(),
        maxima: strings(&[
            sig::MAX_CRUSH,
            sig::MAX_DECEL_G,
            sig::MAX_PITCH,
            sig::MAX_PITCH_ACC,
            sig::MAX_YAW,
            sig::MAX_YAW_RATE,
            sig::MAX_YAW_ACC,
        ]),
        study_columns: strings(&STUDY_COLUMNS),
        metric_columns: strings(&STUDY_COLUMNS[3..]),
        runs_columns: strings(&RUNS_COLUMNS),
        history: sig::HISTORY
            .iter()
            .map(|&(c, v, f)| (c.to_string(), v.to_string(), f))
            .collect(),
        scenarios: scenarios(),
        cases: cases(),
        speeds_kmh: super::SPEEDS_KMH.to_vec(),
        step: Settings::default().step,
        impact: impact(),
        solver: solver(),
        rest: rest(),
        deg: sig::DEG,
        limits: Limits::default(),
        paper_speeds_kmh: super::paper::TABLE2_SPEEDS.to_vec(),
        paper_table2: super::paper::TABLE2
            .iter()
            .flat_map(|(metric, rows)| {
                Case::ALL.iter().zip(rows).map(move |(c, v)| {
                    (
                        STUDY_COLUMNS[3 + metric.index()].to_string(),
                        c.name().to_string(),
                        v.to_vec(),
                    )
                })
            })
            .collect(),
    }
}

/// `describe()` as pretty JSON; floats in their shortest round-tripping form.
pub fn describe_json() -> String {
    serde_json::to_string_pretty(&describe())
        .expect("the description has no map with non-string keys")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::run::{check_impact, History, Maxima, RunResult};
    use crate::study::solve::{solve_initial_speed, PreImpact, Solution};

    #[test]
    fn the_json_round_trips_every_constant_to_the_bit() {
        let d = describe();
        let back: Description = serde_json::from_str(&describe_json()).unwrap();
        assert_eq!(back, d);
        let bits = |x: f64| x.to_bits();
        assert_eq!(bits(back.impact.t_impact), bits(run::T_IMPACT));
        assert_eq!(bits(back.impact.speed_usable), bits(run::SPEED_USABLE));
        assert_eq!(
            bits(back.rest.rate_limit),
            bits(RestRule::default().rate_limit)
        );
        assert_eq!(bits(back.step), bits(Settings::default().step));
        assert_eq!(bits(back.deg), bits(sig::DEG));
        assert_eq!(back.solver.scan_points, solve::SCAN_POINTS);
        assert_eq!(back.speeds_kmh, super::super::SPEEDS_KMH);
        assert_eq!(back.study_columns, STUDY_COLUMNS);
        assert_eq!(back.cases.len(), Case::ALL.len());
        assert_eq!(
            back.cases[3].suspension_mode,
            Some(sig::AS_MODE_UNDER_PITCH)
        );
    }

    #[test]
    fn every_family_member_is_a_parameter_of_its_fmu() {
        let d = describe();
        let names: Vec<String> = d
            .fmu_parameters
            .iter()
            .map(|p| format!("{}.{}", p.fmu, p.name))
            .collect();
        for (name, f) in &d.families {
            assert!(!f.members.is_empty(), "{name}");
            for m in f.members.iter().chain(f.roles.values().flatten()) {
                assert!(names.contains(m), "{name}: {m} is no FMU parameter");
            }
        }
        assert_eq!(d.families[RAIL_SCALE].members.len(), 12);
        let in_family = |n: &str| {
            let p = d.fmu_parameters.iter().find(|p| p.name == n).unwrap();
            p.families.clone()
        };
        assert_eq!(in_family("rail_lower_k3"), [RAIL_SCALE]);
        assert_eq!(in_family("target_pitch_min"), [UNDER_PITCH_TARGET]);
        assert!(in_family("mu_o").is_empty());
    }

    #[test]
    fn the_rails_act_after_contact_and_the_approach_parameters_do_not() {
        let d = describe();
        let after = |n: &str| {
            d.fmu_parameters
                .iter()
                .find(|p| p.name == n)
                .unwrap()
                .after_contact
        };
        for n in [
            "rail_upper_k1",
            "rail_lower_d2",
            "rail_upper_stages",
            "rail_reload_gap",
        ] {
            assert!(after(n), "{n}");
        }
        for n in [
            "v0",
            "d0",
            "mu_o",
            "lb",
            "e1",
            "edge_gap",
            "scenario",
            "force_max",
        ] {
            assert!(!after(n), "{n}");
        }
    }

    #[test]
    fn yaw_is_reported_in_the_scenarios_whose_rows_carry_it() {
        let yaw = STUDY_COLUMNS[3..]
            .iter()
            .position(|c| *c == "max_yaw_deg")
            .unwrap();
        for s in describe().scenarios {
            let mut r = run_with(run::T_IMPACT, 10.0);
            r.scenario = Scenario::parse(&s.name).unwrap();
            r.maxima.yaw = 0.1;
            let row = crate::study::table::Row::from_run(&r);
            assert_eq!(row.values[yaw] != 0.0, s.yaw_reported, "{s:?}");
        }
    }

    fn run_with(impact_time: f64, impact_speed: f64) -> RunResult {
        RunResult {
            scenario: Scenario::Full,
            case: Case::Abs,
            speed_kmh: 36.0,
            solution: Solution {
                v0: 11.0,
                d0: 15.0,
                speed: 10.0,
                evaluations: 1,
            },
            maxima: Maxima::default(),
            impact_time,
            impact_speed,
            end_time: 3.0,
            came_to_rest: true,
            history: History::default(),
        }
    }

    #[test]
    fn the_impact_checks_are_the_ones_check_impact_applies() {
        let (t, v) = (run::T_IMPACT, 10.0);
        let dt = IMPACT_TIME_CHECK;
        assert!(check_impact(&run_with(t + 0.99 * dt, v)).is_ok());
        assert!(check_impact(&run_with(t - 1.01 * dt, v)).is_err());
        let dv = run::SPEED_USABLE;
        assert!(check_impact(&run_with(t, v - 0.99 * dv)).is_ok());
        assert!(check_impact(&run_with(t, v + 1.01 * dv)).is_err());
    }

    /// Evaluations the solver needs on a linear response of slope `k`.
    fn evaluations_at_slope(k: f64) -> usize {
        solve_initial_speed::<()>(10.0, 1e-9, 1e-6, |v0| {
            Ok(PreImpact {
                speed: 10.0 + k * (v0 - 12.0),
                travelled: v0,
            })
        })
        .map(|s| s.evaluations)
        .unwrap_or(usize::MAX)
    }

    #[test]
    fn the_slope_range_is_the_one_the_solver_accepts() {
        // Inside the range the secant lands on the root at the third
        // evaluation; outside, slope 1 overshoots and bisection takes longer.
        let [lo, hi] = SLOPE_RANGE;
        assert_eq!(evaluations_at_slope(hi * 0.999), 3);
        assert!(evaluations_at_slope(hi * 1.001) > 3);
        assert_eq!(evaluations_at_slope(lo * 1.001), 3);
        assert!(evaluations_at_slope(lo * 0.999) > 3);
    }
}
