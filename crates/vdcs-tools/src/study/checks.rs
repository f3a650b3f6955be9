//! The study's acceptance checks, evaluated on its rows: the qualitative
//! orderings of docs/paper-checks.md section 2 (both scenarios, every
//! speed; the yaw rules in the offset), the Table 2 tolerances of the
//! controllers' issue (crush and deceleration within 3 %, maximum pitch
//! within 10 %) and the Table 3 tolerances of the offset free-rolling row
//! (crush and deceleration 3 %, pitch, pitch acceleration, yaw and yaw
//! acceleration 10 %). The report prints them and the FMU-level test
//! asserts them, so both read the same rules.

use super::cases::{Case, Who};
use super::paper::{Metric, TABLE2, TABLE2_SPEEDS, TABLE3_FREE_ROLLING};
use super::table::Row;

/// One ordering at one scenario and speed.
#[derive(Debug, Clone, PartialEq)]
pub struct Ordering {
    pub scenario: &'static str,
    pub speed_kmh: f64,
    /// "max pitch ABS > free rolling > anti-pitch > under-pitch", ...
    pub rule: &'static str,
    pub holds: bool,
    /// The four values in `Case::ALL` order.
    pub values: [f64; 4],
}

pub const PITCH_RULE: &str = "max pitch: ABS > free rolling > anti-pitch > under-pitch";
pub const PITCH_ACC_RULE: &str = "max pitch acceleration: ABS highest, under-pitch lowest";
pub const YAW_RULE: &str = "max yaw: under-pitch lowest";
pub const YAW_RATE_RULE: &str = "max yaw rate: free rolling highest (from 40 km/h)";
pub const YAW_ACC_RULE: &str = "max yaw acceleration: free rolling highest (from 40 km/h)";
pub const YAW_GROWTH_RULE: &str = "max yaw / speed rises from the previous speed (every case)";
pub const YAW_RATE_GROWTH_RULE: &str =
    "max yaw rate / speed rises from the previous speed (every case)";
pub const YAW_ACC_GROWTH_RULE: &str =
    "max yaw acceleration / speed rises from the previous speed (every case)";

/// Speed from which the paper's free-rolling case has the highest yaw rate
/// and yaw acceleration (docs/paper-checks.md section 2) [km/h].
const FREE_ROLLING_YAW_FROM: f64 = 40.0;

fn four(rows: &[Row], scenario: &str, speed: f64, metric: Metric) -> Option<[f64; 4]> {
    let mut v = [0.0; 4];
    for (k, case) in Case::ALL.iter().enumerate() {
        v[k] = rows
            .iter()
            .find(|r| r.scenario == scenario && r.case == case.name() && r.speed_kmh == speed)?
            .value(metric);
    }
    Some(v)
}

/// The section 7 orderings for every scenario and speed where all four
/// cases ran. `Case::ALL` is free rolling, ABS, anti-pitch, under-pitch.
pub fn orderings(rows: &[Row]) -> Vec<Ordering> {
    let mut out = Vec::new();
    for scenario in ["full", "offset"] {
        let mut speeds: Vec<f64> = rows
            .iter()
            .filter(|r| r.scenario == scenario)
            .map(|r| r.speed_kmh)
            .collect();
        speeds.sort_by(f64::total_cmp);
        speeds.dedup();
        for &speed_kmh in &speeds {
            if let Some(v @ [fr, abs, ap, up]) = four(rows, scenario, speed_kmh, Metric::Pitch) {
                out.push(Ordering {
                    scenario,
                    speed_kmh,
                    rule: PITCH_RULE,
                    holds: abs > fr && fr > ap && ap > up,
                    values: v,
                });
            }
            if let Some(v @ [fr, abs, ap, up]) = four(rows, scenario, speed_kmh, Metric::PitchAcc) {
                out.push(Ordering {
                    scenario,
                    speed_kmh,
                    rule: PITCH_ACC_RULE,
                    holds: abs > fr.max(ap).max(up) && up < fr.min(ap).min(abs),
                    values: v,
                });
            }
        }
        if scenario == "offset" {
            out.extend(yaw_orderings(rows, &speeds));
        }
    }
    out
}

/// The offset's yaw rules of docs/paper-checks.md section 2 at every speed where
/// all four cases ran (the growth rules at every speed after the first).
fn yaw_orderings(rows: &[Row], speeds: &[f64]) -> Vec<Ordering> {
    let mut out = Vec::new();
    let mut push = |speed_kmh: f64, rule: &'static str, holds: bool, values: [f64; 4]| {
        out.push(Ordering {
            scenario: "offset",
            speed_kmh,
            rule,
            holds,
            values,
        })
    };
    for &v in speeds {
        if let Some(y @ [fr, abs, ap, up]) = four(rows, "offset", v, Metric::Yaw) {
            push(v, YAW_RULE, up < fr.min(abs).min(ap), y);
        }
        if v < FREE_ROLLING_YAW_FROM {
            continue;
        }
        for (metric, rule) in [
            (Metric::YawRate, YAW_RATE_RULE),
            (Metric::YawAcc, YAW_ACC_RULE),
        ] {
            if let Some(y @ [fr, abs, ap, up]) = four(rows, "offset", v, metric) {
                push(v, rule, fr > abs.max(ap).max(up), y);
            }
        }
    }
    for pair in speeds.windows(2) {
        let (v0, v1) = (pair[0], pair[1]);
        for (metric, rule) in [
            (Metric::Yaw, YAW_GROWTH_RULE),
            (Metric::YawRate, YAW_RATE_GROWTH_RULE),
            (Metric::YawAcc, YAW_ACC_GROWTH_RULE),
        ] {
            let (Some(a), Some(b)) = (
                four(rows, "offset", v0, metric),
                four(rows, "offset", v1, metric),
            ) else {
                continue;
            };
            let ratio: [f64; 4] = std::array::from_fn(|k| b[k] / v1);
            let holds = (0..4).all(|k| ratio[k] > a[k] / v0);
            push(v1, rule, holds, ratio);
        }
    }
    out
}

/// Relative tolerance of a Table 2 cell: crush and deceleration 3 %,
/// maximum pitch 10 %, and for free rolling (the plant's calibration) the
/// pitch acceleration 10 % too; the controlled rows' pitch acceleration has
/// none (the issues' evidence).
pub fn tolerance(case: Case, metric: Metric) -> Option<f64> {
    match metric {
        Metric::Crush | Metric::Deceleration => Some(0.03),
        Metric::Pitch => Some(0.10),
        Metric::PitchAcc if case == Case::FreeRolling => Some(0.10),
        _ => None,
    }
}

/// A cell of the paper's Table 2 ("full") or Table 3 ("offset") outside
/// its tolerance.
#[derive(Debug, Clone, PartialEq)]
pub struct Miss {
    pub scenario: &'static str,
    pub case: Case,
    pub metric: Metric,
    pub speed_kmh: f64,
    pub model: f64,
    pub paper: f64,
}

impl Miss {
    pub fn error(&self) -> f64 {
        self.model / self.paper - 1.0
    }

    /// The metric's title as the cell's table prints it.
    pub fn title(&self) -> &'static str {
        if self.scenario == "offset" {
            self.metric.offset_title()
        } else {
            self.metric.title()
        }
    }
}

/// Cells of the full-frontal Table 2 rows of `cases` that ran and miss
/// their tolerance, and how many cells were checked.
pub fn table2_misses(rows: &[Row], cases: &[Case]) -> (Vec<Miss>, usize) {
    misses_with(rows, cases, tolerance)
}

/// Tolerance of the controlled rows' pitch acceleration (10 %, the issue's
/// target): reported and counted apart from [`tolerance`]'s cells, because
/// the controlled pitch acceleration is not reached (docs/controllers.md
/// section 7 gives the lowest reachable value per cell).
pub fn controlled_pitch_acc_tolerance(case: Case, metric: Metric) -> Option<f64> {
    (metric == Metric::PitchAcc && case != Case::FreeRolling).then_some(0.10)
}

/// The controlled rows' pitch-acceleration cells (ABS, anti-pitch,
/// under-pitch) that ran and miss 10 %, and how many were checked.
pub fn table2_pitch_acc_misses(rows: &[Row]) -> (Vec<Miss>, usize) {
    let controlled = [Case::Abs, Case::AntiPitch, Case::UnderPitch];
    misses_with(rows, &controlled, controlled_pitch_acc_tolerance)
}

fn misses_with(
    rows: &[Row],
    cases: &[Case],
    tolerance: fn(Case, Metric) -> Option<f64>,
) -> (Vec<Miss>, usize) {
    let (mut misses, mut checked) = (Vec::new(), 0);
    for (metric, paper) in TABLE2 {
        for &case in cases {
            let Some(tol) = tolerance(case, metric) else {
                continue;
            };
            let ci = Case::ALL.iter().position(|&c| c == case).unwrap();
            for (si, speed_kmh) in TABLE2_SPEEDS.into_iter().enumerate() {
                let Some(r) = rows.iter().find(|r| {
                    r.scenario == "full" && r.case == case.name() && r.speed_kmh == speed_kmh
                }) else {
                    continue;
                };
                checked += 1;
                let (model, paper) = (r.value(metric), paper[ci][si]);
                if (model / paper - 1.0).abs() > tol {
                    misses.push(Miss {
                        scenario: "full",
                        case,
                        metric,
                        speed_kmh,
                        model,
                        paper,
                    });
                }
            }
        }
    }
    (misses, checked)
}

/// Tolerance of a cell of the offset free-rolling row (Table 3): crush and
/// deceleration 3 %, every angle and angular acceleration 10 %.
pub fn table3_tolerance(metric: Metric) -> f64 {
    match metric {
        Metric::Crush | Metric::Deceleration => 0.03,
        _ => 0.10,
    }
}

/// Cells of the offset free-rolling row that ran and miss their tolerance,
/// and how many cells were checked.
pub fn table3_misses(rows: &[Row]) -> (Vec<Miss>, usize) {
    let (mut misses, mut checked) = (Vec::new(), 0);
    for (metric, paper) in TABLE3_FREE_ROLLING {
        for (si, speed_kmh) in TABLE2_SPEEDS.into_iter().enumerate() {
            let Some(r) = rows.iter().find(|r| {
                r.scenario == "offset"
                    && r.case == Case::FreeRolling.name()
                    && r.speed_kmh == speed_kmh
            }) else {
                continue;
            };
            checked += 1;
            let (model, paper) = (r.value(metric), paper[si]);
            if (model / paper - 1.0).abs() > table3_tolerance(metric) {
                misses.push(Miss {
                    scenario: "offset",
                    case: Case::FreeRolling,
                    metric,
                    speed_kmh,
                    model,
                    paper,
                });
            }
        }
    }
    (misses, checked)
}

/// One Table 2 check of the report: how many cells are inside, then the
/// ones outside.
fn cells(s: &mut String, title: &str, misses: &[Miss], checked: usize, who: &Who) {
    if checked == 0 {
        return;
    }
    s.push_str(&format!(
        "{title}: {} of {checked} cells inside.\n\n",
        checked - misses.len()
    ));
    for m in misses {
        s.push_str(&format!(
            "- outside: {} {}, {} km/h: {:.4} against {} ({:+.1} %)\n",
            who.label(m.case),
            m.title(),
            m.speed_kmh,
            m.model,
            m.paper,
            100.0 * m.error()
        ));
    }
    if !misses.is_empty() {
        s.push('\n');
    }
}

/// The controlled cases our own controllers ran (a user's controller's
/// cases are shown against the paper as a reference, not judged).
pub fn judged_controlled(who: &Who) -> Vec<Case> {
    [Case::Abs, Case::AntiPitch, Case::UnderPitch]
        .into_iter()
        .filter(|&c| !who.is_users(c))
        .collect()
}

/// The controlled rows' pitch-acceleration cells of `cases` that ran and
/// miss 10 %, and how many were checked.
pub fn pitch_acc_misses_of(rows: &[Row], cases: &[Case]) -> (Vec<Miss>, usize) {
    misses_with(rows, cases, controlled_pitch_acc_tolerance)
}

/// Titles of the checks, shared by report.md, index.html and the summary.
pub const FREE_TITLE: &str = "Table 2, free rolling (crush and deceleration within 3 %, maximum pitch and pitch acceleration within 10 %)";
pub const CONTROLLED_TITLE: &str = "Table 2, controlled rows (ABS, anti-pitch, under-pitch), crush and deceleration within 3 %, maximum pitch within 10 %";
pub const PITCH_ACC_TITLE: &str = "Table 2, controlled rows, maximum pitch acceleration within 10 % (not reached; docs/controllers.md section 7)";
pub const TABLE3_TITLE: &str = "Table 3, offset free rolling (crush and deceleration within 3 %, maximum pitch, pitch acceleration, yaw and yaw acceleration within 10 %)";

/// The sentence about a user's controller's rows: shown beside the
/// paper's ABS (or suspension) as a reference, not judged.
pub fn reference_note(who: &Who) -> Option<String> {
    let users: Vec<String> = [Case::Abs, Case::AntiPitch, Case::UnderPitch]
        .into_iter()
        .filter(|&c| who.is_users(c))
        .map(|c| who.label(c))
        .collect();
    if users.is_empty() {
        return None;
    }
    Some(format!(
        "Rows of a user's controller ({}; {}): shown beside the paper's values as a reference, \
         not judged against the tolerances, which are for the paper's controllers.",
        who.users().unwrap_or_default(),
        users.join(", ")
    ))
}

/// The study in a few lines, for the top of report.md and index.html: what
/// was run, and how many cells and orderings hold.
pub fn summary(rows: &[Row], runs: usize, failed: usize, who: &Who) -> Vec<String> {
    let count = |scenario: &str| rows.iter().filter(|r| r.scenario == scenario).count();
    let mut out = vec![format!(
        "{runs} runs ({} full frontal, {} offset{}){}.",
        count("full"),
        count("offset"),
        if failed > 0 {
            format!(", {failed} failed")
        } else {
            String::new()
        },
        who.users()
            .map(|u| format!("; controllers: {u}"))
            .unwrap_or_default()
    )];
    let ord = orderings(rows);
    if !ord.is_empty() {
        out.push(format!(
            "The paper's orderings (docs/paper-checks.md section 2): {} of {} hold.",
            ord.iter().filter(|o| o.holds).count(),
            ord.len()
        ));
    }
    let mut cell_line = |title: &str, (m, n): (Vec<Miss>, usize)| {
        if n > 0 {
            let short = title.split(" (").next().unwrap_or(title);
            let short = short.split(", crush").next().unwrap_or(short);
            out.push(format!("{short}: {} of {n} cells inside.", n - m.len()));
        }
    };
    let controlled = judged_controlled(who);
    cell_line(FREE_TITLE, table2_misses(rows, &[Case::FreeRolling]));
    cell_line(CONTROLLED_TITLE, table2_misses(rows, &controlled));
    cell_line(PITCH_ACC_TITLE, pitch_acc_misses_of(rows, &controlled));
    cell_line(TABLE3_TITLE, table3_misses(rows));
    if let Some(n) = reference_note(who) {
        out.push(n);
    }
    out
}

/// The checks as a markdown section of the report.
pub fn markdown(rows: &[Row], who: &Who) -> String {
    let ord = orderings(rows);
    let controlled = judged_controlled(who);
    let (free_misses, free_checked) = table2_misses(rows, &[Case::FreeRolling]);
    let (misses, checked) = table2_misses(rows, &controlled);
    let (acc_misses, acc_checked) = pitch_acc_misses_of(rows, &controlled);
    let (offset_misses, offset_checked) = table3_misses(rows);
    if ord.is_empty() && checked == 0 && free_checked == 0 && offset_checked == 0 {
        return String::new();
    }
    let mut s = String::from("## Checks\n\n");
    if !ord.is_empty() {
        let failed: Vec<&Ordering> = ord.iter().filter(|o| !o.holds).collect();
        s.push_str(&format!(
            "Orderings of docs/paper-checks.md section 2 (values: {}; for the growth rules the values divided by the speed): {} of {} hold.\n\n",
            Case::ALL.map(|c| who.label(c)).join(", "),
            ord.len() - failed.len(),
            ord.len()
        ));
        let listed = !failed.is_empty();
        for o in failed {
            s.push_str(&format!(
                "- fails: {} {} km/h, {} ({:.4}, {:.4}, {:.4}, {:.4})\n",
                o.scenario, o.speed_kmh, o.rule, o.values[0], o.values[1], o.values[2], o.values[3]
            ));
        }
        if listed {
            s.push('\n');
        }
    }
    cells(&mut s, FREE_TITLE, &free_misses, free_checked, who);
    cells(&mut s, CONTROLLED_TITLE, &misses, checked, who);
    cells(&mut s, PITCH_ACC_TITLE, &acc_misses, acc_checked, who);
    cells(&mut s, TABLE3_TITLE, &offset_misses, offset_checked, who);
    if let Some(n) = reference_note(who) {
        s.push_str(&format!("{n}\n\n"));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(scenario: &'static str, case: Case, speed_kmh: f64, pitch: f64, acc: f64) -> Row {
        Row {
            energy_residual: 0.0,
            scenario,
            case: case.name(),
            speed_kmh,
            values: [0.0, 0.0, pitch, acc, 0.0, 0.0, 0.0],
        }
    }

    #[test]
    fn orderings_are_judged_per_scenario_and_speed() {
        let mut rows = vec![
            // full 25: both hold
            row("full", Case::FreeRolling, 25.0, 3.0, 800.0),
            row("full", Case::Abs, 25.0, 5.0, 1100.0),
            row("full", Case::AntiPitch, 25.0, 2.0, 850.0),
            row("full", Case::UnderPitch, 25.0, 1.0, 400.0),
        ];
        // offset 25: anti-pitch above free rolling, under-pitch not lowest
        rows.extend([
            row("offset", Case::FreeRolling, 25.0, 3.0, 500.0),
            row("offset", Case::Abs, 25.0, 5.0, 700.0),
            row("offset", Case::AntiPitch, 25.0, 3.5, 600.0),
            row("offset", Case::UnderPitch, 25.0, 1.0, 550.0),
        ]);
        // an incomplete speed is not judged
        rows.push(row("full", Case::Abs, 40.0, 9.0, 2000.0));
        let o = orderings(&rows);
        // the offset adds its yaw rule (all yaws 0 here: under-pitch is not lowest)
        assert_eq!(o.len(), 5);
        assert_eq!(o[4].rule, YAW_RULE);
        assert!(!o[4].holds);
        assert!(o[0].holds && o[1].holds);
        assert_eq!(o[2].rule, PITCH_RULE);
        assert!(!o[2].holds && !o[3].holds);
        assert_eq!(o[3].values, [500.0, 700.0, 600.0, 550.0]);
        let md = markdown(&rows, &Who::ours());
        assert!(md.contains("2 of 5 hold"), "{md}");
    }

    fn offset_row(case: Case, speed_kmh: f64, yaw: [f64; 3]) -> Row {
        Row {
            energy_residual: 0.0,
            scenario: "offset",
            case: case.name(),
            speed_kmh,
            values: [0.0, 0.0, 0.0, 0.0, yaw[0], yaw[1], yaw[2]],
        }
    }

    #[test]
    fn offset_yaw_rules() {
        let mut rows = Vec::new();
        for (v, f) in [(25.0, 1.0), (40.0, 2.0)] {
            // free rolling highest yaw rate and acceleration, under-pitch least yaw
            rows.push(offset_row(
                Case::FreeRolling,
                v,
                [3.0 * f, 30.0 * f, 600.0 * f],
            ));
            rows.push(offset_row(Case::Abs, v, [3.5 * f, 29.0 * f, 590.0 * f]));
            rows.push(offset_row(
                Case::AntiPitch,
                v,
                [2.5 * f, 28.0 * f, 580.0 * f],
            ));
            rows.push(offset_row(
                Case::UnderPitch,
                v,
                [2.0 * f, 28.0 * f, 570.0 * f],
            ));
        }
        let o = orderings(&rows);
        let rules: Vec<&str> = o.iter().filter(|o| o.holds).map(|o| o.rule).collect();
        // 25: yaw; 40: yaw, yaw rate, yaw acc; 40 against 25: all three
        // grow with twice the values at 1.6 times the speed
        for r in [
            YAW_RULE,
            YAW_RATE_RULE,
            YAW_ACC_RULE,
            YAW_GROWTH_RULE,
            YAW_ACC_GROWTH_RULE,
        ] {
            assert!(rules.contains(&r), "{r}: {o:?}");
        }
        assert_eq!(
            o.iter().filter(|o| o.rule == YAW_RATE_RULE).count(),
            1,
            "not judged at 25 km/h"
        );
        // ABS turns faster than free rolling at 40: the rule fails
        rows[5].values[Metric::YawRate.index()] = 61.0;
        let o = orderings(&rows);
        assert!(o.iter().any(|o| o.rule == YAW_RATE_RULE && !o.holds));
        // under-pitch's yaw acceleration grows only linearly: the growth rule fails
        rows[7].values[Metric::YawAcc.index()] = 570.0 * 1.6;
        let o = orderings(&rows);
        assert!(o.iter().any(|o| o.rule == YAW_ACC_GROWTH_RULE && !o.holds));
    }

    #[test]
    fn table3_misses_use_the_offset_tolerances() {
        let paper = |m: Metric| TABLE3_FREE_ROLLING.iter().find(|t| t.0 == m).unwrap().1[3];
        // 70 km/h: crush +2.9 % inside, deceleration -3.1 % outside, pitch
        // +9.9 % inside, pitch acc inside, yaw -11 % outside, yaw acc inside
        let r = Row {
            energy_residual: 0.0,
            scenario: "offset",
            case: Case::FreeRolling.name(),
            speed_kmh: 70.0,
            values: [
                paper(Metric::Crush) * 1.029,
                paper(Metric::Deceleration) * 0.969,
                paper(Metric::Pitch) * 1.099,
                paper(Metric::PitchAcc),
                paper(Metric::Yaw) * 0.89,
                1.0,
                paper(Metric::YawAcc) * 0.95,
            ],
        };
        let (m, checked) = table3_misses(&[r]);
        assert_eq!(checked, 6);
        let metrics: Vec<Metric> = m.iter().map(|m| m.metric).collect();
        assert_eq!(metrics, [Metric::Deceleration, Metric::Yaw]);
        assert_eq!(m[1].title(), "max yaw (deg)");
        assert!(markdown(&[], &Who::ours()).is_empty());
    }

    #[test]
    fn table2_misses_use_the_issue_tolerances() {
        // ABS at 25 km/h: crush +2.9 % (inside), deceleration -3.1 %
        // (outside), pitch +9.9 % (inside)
        let r = Row {
            energy_residual: 0.0,
            scenario: "full",
            case: Case::Abs.name(),
            speed_kmh: 25.0,
            values: [
                0.2306 * 1.029,
                17.2676 * 0.969,
                5.7222 * 1.099,
                1e6,
                0.0,
                0.0,
                0.0,
            ],
        };
        let (m, checked) = table2_misses(std::slice::from_ref(&r), &[Case::Abs]);
        assert_eq!(checked, 3);
        assert_eq!(m.len(), 1);
        assert_eq!(m[0].metric, Metric::Deceleration);
        assert!((m[0].error() + 0.031).abs() < 1e-12);
        // free rolling: the pitch acceleration is held to 10 % as well
        let fr = Row {
            case: Case::FreeRolling.name(),
            values: [0.2422, 16.5988, 3.562, 842.193 * 1.11, 0.0, 0.0, 0.0],
            ..r
        };
        let (m, checked) = table2_misses(std::slice::from_ref(&fr), &[Case::FreeRolling]);
        assert_eq!(checked, 4);
        assert_eq!(m.len(), 1);
        assert_eq!(m[0].metric, Metric::PitchAcc);
        assert_eq!(m[0].title(), "max pitch acceleration (deg/s^2)");
        // the controlled rows' pitch acceleration is counted apart: the ABS
        // row above at 1e6 deg/s^2 misses, just inside 10 % does not
        let (m, checked) = table2_pitch_acc_misses(std::slice::from_ref(&r));
        assert_eq!((m.len(), checked), (1, 1));
        assert_eq!(m[0].case, Case::Abs);
        let inside = Row {
            values: [0.0, 0.0, 0.0, 1127.298 * 1.099, 0.0, 0.0, 0.0],
            ..r
        };
        assert!(table2_pitch_acc_misses(&[inside]).0.is_empty());
        assert_eq!(table2_pitch_acc_misses(&[fr]).1, 0);
    }
}

#[cfg(test)]
mod paper_checks_doc {
    use super::*;
    use std::path::{Path, PathBuf};

    fn root() -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
    }

    /// The text with markdown emphasis removed and whitespace collapsed.
    fn plain(s: &str) -> String {
        s.replace("**", "")
            .split_whitespace()
            .collect::<Vec<_>>()
            .join(" ")
    }

    #[test]
    fn paper_checks_doc_states_the_rules_the_study_applies() {
        let doc = std::fs::read_to_string(root().join("docs/paper-checks.md"))
            .expect("docs/paper-checks.md is the project's statement of the checks");
        let doc = plain(&doc);
        for rule in [
            PITCH_RULE,
            PITCH_ACC_RULE,
            YAW_RULE,
            YAW_RATE_RULE,
            YAW_ACC_RULE,
            YAW_GROWTH_RULE,
            YAW_RATE_GROWTH_RULE,
            YAW_ACC_GROWTH_RULE,
        ] {
            assert!(
                doc.contains(rule),
                "docs/paper-checks.md does not state {rule:?}"
            );
        }
        let table2: usize = TABLE2.len() * Case::ALL.len() * TABLE2_SPEEDS.len();
        let table3: usize = TABLE3_FREE_ROLLING.len() * TABLE2_SPEEDS.len();
        assert!(doc.contains(&format!(
            "Table 2, full frontal, all four cases: {table2} cells"
        )));
        assert!(doc.contains(&format!("the free-rolling row only: {table3} cells")));
        // the tolerance table, row by row, from the functions the checks use
        let pct = |t: Option<f64>| t.map_or("-".to_string(), |t| format!("{:.0} %", 100.0 * t));
        let free: Vec<String> = [
            Metric::Crush,
            Metric::Deceleration,
            Metric::Pitch,
            Metric::PitchAcc,
        ]
        .into_iter()
        .map(|m| pct(tolerance(Case::FreeRolling, m)))
        .collect();
        assert!(doc.contains(&format!(
            "| Table 2, free rolling | {} | - | - |",
            free.join(" | ")
        )));
        let controlled = [
            pct(tolerance(Case::Abs, Metric::Crush)),
            pct(tolerance(Case::Abs, Metric::Deceleration)),
            pct(tolerance(Case::Abs, Metric::Pitch)),
            format!(
                "{}, counted apart",
                pct(controlled_pitch_acc_tolerance(Case::Abs, Metric::PitchAcc))
            ),
        ];
        assert!(doc.contains(&format!(
            "| Table 2, ABS, anti-pitch, under-pitch | {} | - | - |",
            controlled.join(" | ")
        )));
        let offset: Vec<String> = TABLE3_FREE_ROLLING
            .iter()
            .map(|(m, _)| pct(Some(table3_tolerance(*m))))
            .collect();
        assert!(doc.contains(&format!(
            "| Table 3, offset free rolling | {} |",
            offset.join(" | ")
        )));
        assert_eq!(FREE_ROLLING_YAW_FROM, 40.0, "the doc says from 40 km/h");
    }

    fn texts(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for e in entries.flatten() {
            let p = e.path();
            let name = e.file_name().to_string_lossy().to_string();
            if p.is_dir() {
                if !name.starts_with('.') && name != "target" && name != "fmus" && name != "results"
                {
                    texts(&p, out);
                }
            } else if [".md", ".rs", ".py", ".sh", ".toml"]
                .iter()
                .any(|x| name.ends_with(x))
            {
                out.push(p);
            }
        }
    }

    #[test]
    fn nothing_cites_a_spec_outside_the_repository() {
        let mut files = Vec::new();
        texts(&root(), &mut files);
        assert!(files.len() > 50, "{}", files.len());
        let outside = ["crash-", "model.md"].concat();
        let shared = ["/sha", "red/"].concat();
        for f in files {
            let t = std::fs::read_to_string(&f).unwrap_or_default();
            assert!(
                !t.contains(&outside) && !t.contains(&shared),
                "{} cites a file that is not in the repository (cite docs/paper-checks.md)",
                f.display()
            );
        }
    }
}
