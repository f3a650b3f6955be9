//! The study's acceptance checks, evaluated on its rows: the qualitative
//! orderings of crash-model.md section 7 (both scenarios, every speed) and
//! the Table 2 tolerances of the controllers' issue (crush and deceleration
//! within 3 %, maximum pitch within 10 %). The report prints them and the
//! FMU-level test asserts the orderings, so both read the same rules.

use super::cases::Case;
use super::report::{TABLE2, TABLE2_SPEEDS};
use super::table::Row;

/// Indices into `Row::values`.
const PITCH: usize = 2;
const PITCH_ACC: usize = 3;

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

fn four(rows: &[Row], scenario: &str, speed: f64, metric: usize) -> Option<[f64; 4]> {
    let mut v = [0.0; 4];
    for (k, case) in Case::ALL.iter().enumerate() {
        v[k] = rows
            .iter()
            .find(|r| r.scenario == scenario && r.case == case.name() && r.speed_kmh == speed)?
            .values[metric];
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
        for speed_kmh in speeds {
            if let Some(v @ [fr, abs, ap, up]) = four(rows, scenario, speed_kmh, PITCH) {
                out.push(Ordering {
                    scenario,
                    speed_kmh,
                    rule: PITCH_RULE,
                    holds: abs > fr && fr > ap && ap > up,
                    values: v,
                });
            }
            if let Some(v @ [fr, abs, ap, up]) = four(rows, scenario, speed_kmh, PITCH_ACC) {
                out.push(Ordering {
                    scenario,
                    speed_kmh,
                    rule: PITCH_ACC_RULE,
                    holds: abs > fr.max(ap).max(up) && up < fr.min(ap).min(abs),
                    values: v,
                });
            }
        }
    }
    out
}

/// Relative tolerance of a Table 2 cell: crush and deceleration 3 %,
/// maximum pitch 10 %, and for free rolling (the plant's calibration) the
/// pitch acceleration 10 % too; the controlled rows' pitch acceleration has
/// none (the issues' evidence).
pub fn tolerance(case: Case, metric: usize) -> Option<f64> {
    match metric {
        0 | 1 => Some(0.03),
        PITCH => Some(0.10),
        PITCH_ACC if case == Case::FreeRolling => Some(0.10),
        _ => None,
    }
}

/// A full-frontal Table 2 cell outside its tolerance.
#[derive(Debug, Clone, PartialEq)]
pub struct Miss {
    pub case: Case,
    pub metric: &'static str,
    pub speed_kmh: f64,
    pub model: f64,
    pub paper: f64,
}

impl Miss {
    pub fn error(&self) -> f64 {
        self.model / self.paper - 1.0
    }
}

/// Cells of the full-frontal Table 2 rows of `cases` that ran and miss
/// their tolerance, and how many cells were checked.
pub fn table2_misses(rows: &[Row], cases: &[Case]) -> (Vec<Miss>, usize) {
    let (mut misses, mut checked) = (Vec::new(), 0);
    for (title, metric, paper) in TABLE2 {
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
                let (model, paper) = (r.values[metric], paper[ci][si]);
                if (model / paper - 1.0).abs() > tol {
                    misses.push(Miss {
                        case,
                        metric: title,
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

/// One Table 2 check of the report: how many cells are inside, then the
/// ones outside.
fn cells(s: &mut String, title: &str, misses: &[Miss], checked: usize) {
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
            m.case.label(),
            m.metric,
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

/// The checks as a markdown section of the report.
pub fn markdown(rows: &[Row]) -> String {
    let ord = orderings(rows);
    let controlled = [Case::Abs, Case::AntiPitch, Case::UnderPitch];
    let (free_misses, free_checked) = table2_misses(rows, &[Case::FreeRolling]);
    let (misses, checked) = table2_misses(rows, &controlled);
    if ord.is_empty() && checked == 0 && free_checked == 0 {
        return String::new();
    }
    let mut s = String::from("## Checks\n\n");
    if !ord.is_empty() {
        let failed: Vec<&Ordering> = ord.iter().filter(|o| !o.holds).collect();
        s.push_str(&format!(
            "Orderings of crash-model.md section 7 (values: free rolling, ABS, anti-pitch, under-pitch): {} of {} hold.\n\n",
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
    cells(
        &mut s,
        "Table 2, free rolling (crush and deceleration within 3 %, maximum pitch and pitch acceleration within 10 %)",
        &free_misses,
        free_checked,
    );
    cells(
        &mut s,
        "Table 2, controlled rows (ABS, anti-pitch, under-pitch), crush and deceleration within 3 %, maximum pitch within 10 %",
        &misses,
        checked,
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(scenario: &'static str, case: Case, speed_kmh: f64, pitch: f64, acc: f64) -> Row {
        Row {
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
        assert_eq!(o.len(), 4);
        assert!(o[0].holds && o[1].holds);
        assert_eq!(o[2].rule, PITCH_RULE);
        assert!(!o[2].holds && !o[3].holds);
        assert_eq!(o[3].values, [500.0, 700.0, 600.0, 550.0]);
        let md = markdown(&rows);
        assert!(md.contains("2 of 4 hold"), "{md}");
    }

    #[test]
    fn table2_misses_use_the_issue_tolerances() {
        // ABS at 25 km/h: crush +2.9 % (inside), deceleration -3.1 %
        // (outside), pitch +9.9 % (inside)
        let r = Row {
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
        assert_eq!(m[0].metric, "max deceleration (g)");
        assert!((m[0].error() + 0.031).abs() < 1e-12);
        // free rolling: the pitch acceleration is held to 10 % as well
        let fr = Row {
            case: Case::FreeRolling.name(),
            values: [0.2422, 16.5988, 3.562, 842.193 * 1.11, 0.0, 0.0, 0.0],
            ..r
        };
        let (m, checked) = table2_misses(&[fr], &[Case::FreeRolling]);
        assert_eq!(checked, 4);
        assert_eq!(m.len(), 1);
        assert_eq!(m[0].metric, "max pitch acceleration (deg/s^2)");
    }
}
