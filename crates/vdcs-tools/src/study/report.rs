//! The markdown report: the full-frontal results side by side with the
//! paper's Table 2 and the offset free-rolling row beside the paper's
//! Table 3, with the relative error of every cell.

use super::cases::{Case, Who};
use super::paper::{self, Metric, TABLE2, TABLE2_SPEEDS, TABLE3_FREE_ROLLING};
use super::run::RunResult;
use super::table::Row;

/// Relative error of a model value against the paper's, as a signed
/// percentage with one decimal ("+2.3 %", "-0.4 %").
pub fn relative_error(model: f64, paper: f64) -> String {
    let e = (model - paper) / paper * 100.0;
    // Avoid "-0.0 %" for errors that round to zero.
    let e = if e.abs() < 0.05 { 0.0 } else { e };
    format!("{e:+.1} %")
}

fn find(rows: &[Row], case: Case, speed: f64) -> Option<&Row> {
    rows.iter()
        .find(|r| r.scenario == "full" && r.case == case.name() && r.speed_kmh == speed)
}

/// The report. `rows` are the study's rows (any subset); cells of Table 2
/// without a run say so.
pub fn markdown(
    rows: &[Row],
    runs: &[RunResult],
    failures: &[String],
    step: f64,
    wall_time_s: f64,
    who: &Who,
) -> String {
    let mut s = intro(step, wall_time_s, who);
    s.push_str(&summary(rows, runs.len(), failures.len(), who));
    s.push_str(&table2(rows, who));
    s.push_str(&headline(rows, who));
    s.push_str(&table3(rows));
    s.push_str(&super::checks::markdown(rows, who));
    s.push_str(&offset_table(rows, who));
    s.push_str(&failed_runs(failures));
    s.push_str(&off_speed_runs(runs));
    s.push_str(&impact_conditions(runs));
    s
}

/// The title of report.md and index.html.
pub const TITLE: &str = "Study results: the crash model against the paper's Tables 2 and 3";

/// Title and how the numbers were made.
fn intro(step: f64, wall_time_s: f64, who: &Who) -> String {
    let mut s = String::new();
    s.push_str(&format!("# {TITLE}\n\n"));
    s.push_str(&format!(
        "Co-simulation of the packed FMUs by the project's {} (Jacobi coupling, \
         communication step {} ms); the impact speed is the speed at first contact, the initial \
         speed solved so that it is met at t = 1.5 s after the VDCS trigger. Each cell: \
         model / paper (relative error). Wall time of the study: {:.1} s.\n\n",
        who.master(),
        step * 1e3,
        wall_time_s
    ));
    s
}

/// "## Summary": what was run and how many cells and orderings hold.
fn summary(rows: &[Row], runs: usize, failed: usize, who: &Who) -> String {
    let mut s = String::from("## Summary\n\n");
    for line in super::checks::summary(rows, runs, failed, who) {
        s.push_str(&format!("- {line}\n"));
    }
    s.push('\n');
    s
}

/// A paper value as the tables print it: four significant digits, like
/// the model's values (the paper prints 35.8 beside 1009.241).
pub fn paper_value(p: f64) -> String {
    sig4(p)
}

/// One table per metric of the paper's Table 2: model / paper (error);
/// a user's controller's cells are against the paper's ABS as a reference.
fn table2(rows: &[Row], who: &Who) -> String {
    let mut s = String::new();
    for (metric, paper) in TABLE2 {
        s.push_str(&format!("## {}\n\n", metric.title()));
        s.push_str(&speed_header("case"));
        for (ci, case) in Case::ALL.into_iter().enumerate() {
            s.push_str(&format!("| {} |", who.label(case)));
            let reference = if who.is_users(case) {
                ", the paper's as a reference"
            } else {
                ""
            };
            for (si, v) in TABLE2_SPEEDS.into_iter().enumerate() {
                let p = paper[ci][si];
                match find(rows, case, v) {
                    Some(r) => {
                        let m = r.value(metric);
                        s.push_str(&format!(
                            " {} / {} ({}{reference}) |",
                            sig4(m),
                            paper_value(p),
                            relative_error(m, p)
                        ))
                    }
                    None => s.push_str(&format!(" not run / {} |", paper_value(p))),
                }
            }
            s.push('\n');
        }
        s.push('\n');
    }
    s
}

/// The failed runs' messages; nothing when every run succeeded.
fn failed_runs(failures: &[String]) -> String {
    let mut s = String::new();
    if !failures.is_empty() {
        s.push_str("## Failed runs\n\n");
        for f in failures {
            s.push_str(&format!("- {f}\n"));
        }
        s.push('\n');
    }
    s
}

/// The runs whose impact speed misses the requirement (kept because
/// usable): listed by report.md and index.html alike.
pub fn off_speed(runs: &[RunResult]) -> Vec<&RunResult> {
    runs.iter()
        .filter(|r| r.impact_speed_off().abs() >= super::run::SPEED_REQUIRED)
        .collect()
}

/// One run of `off_speed`, as both reports say it.
pub fn off_speed_text(r: &RunResult) -> String {
    format!(
        "{} {} {} km/h: impact speed {:+.2e} m/s off",
        r.scenario.name(),
        r.case.name(),
        r.speed_kmh,
        r.impact_speed_off()
    )
}

/// The runs whose impact speed misses the requirement but is usable.
fn off_speed_runs(runs: &[RunResult]) -> String {
    let mut s = String::new();
    let off = off_speed(runs);
    if !off.is_empty() {
        s.push_str(&format!(
            "## Runs outside the impact-speed requirement ({} m/s)\n\n\
             The ABS staircase of v(1.5 s; v0) had no initial speed closer to the nominal; \
             these runs are kept (limit {} m/s):\n\n",
            super::run::SPEED_REQUIRED,
            super::run::SPEED_USABLE
        ));
        for r in off {
            s.push_str(&format!("- {}\n", off_speed_text(r)));
        }
        s.push('\n');
    }
    s
}

/// Every run's initial and impact conditions, so a reader can check the
/// impact-speed solve cell by cell.
fn impact_conditions(runs: &[RunResult]) -> String {
    let mut s = String::new();
    s.push_str("## Impact conditions of every run\n\n");
    s.push_str(&format!("| {} |\n", IMPACT_COLUMNS.join(" | ")));
    s.push_str(&format!("|{}\n", " --- |".repeat(IMPACT_COLUMNS.len())));
    for r in runs {
        s.push_str(&format!("| {} |\n", impact_cells(r).join(" | ")));
    }
    s
}

/// The header of a table with one column per speed of the paper's tables.
fn speed_header(first: &str) -> String {
    let mut s = format!("| {first} |");
    for v in TABLE2_SPEEDS {
        s.push_str(&format!(" {v} km/h |"));
    }
    s.push_str("\n| --- |");
    for _ in TABLE2_SPEEDS {
        s.push_str(" --- |");
    }
    s.push('\n');
    s
}

/// Columns of the impact-conditions table (report.md and index.html).
pub const IMPACT_COLUMNS: [&str; 9] = [
    "scenario",
    "case",
    "speed (km/h)",
    "v0 (m/s)",
    "d0 (m)",
    "impact time (s)",
    "impact speed error (m/s)",
    "end (s)",
    "at rest",
];

/// One run's cells of the impact-conditions table, in `IMPACT_COLUMNS` order.
pub fn impact_cells(r: &RunResult) -> [String; 9] {
    [
        r.scenario.name().to_string(),
        r.case.name().to_string(),
        format!("{}", r.speed_kmh),
        format!("{:.4}", r.solution.v0),
        format!("{:.4}", r.solution.d0),
        format!("{:.6}", r.impact_time),
        format!("{:+.1e}", r.impact_speed_off()),
        format!("{:.3}", r.end_time),
        (if r.came_to_rest {
            "yes"
        } else {
            "no (time limit)"
        })
        .to_string(),
    ]
}

/// The paper's headline: how much ABS + under-pitch lowers maximum pitch
/// and pitch acceleration against free rolling, model beside paper.
fn headline(rows: &[Row], who: &Who) -> String {
    let lines = headline_rows(rows);
    if lines.is_empty() {
        return String::new();
    }
    let mut s = format!(
        "## {}\n\n\
         | speed (km/h) | max pitch: model | paper | max pitch acc.: model | paper |\n\
         | --- | --- | --- | --- | --- |\n",
        headline_title(who)
    );
    for l in lines {
        s.push_str(&format!("| {} |\n", l.join(" | ")));
    }
    s.push('\n');
    s
}

/// The title of the headline table (report.md and index.html).
pub fn headline_title(who: &Who) -> String {
    format!(
        "Reduction by {} against free rolling (full frontal)",
        who.label(Case::UnderPitch)
    )
}

/// The headline table's rows: speed, the model's and the paper's cut of
/// the maximum pitch, then of the maximum pitch acceleration.
pub fn headline_rows(rows: &[Row]) -> Vec<[String; 5]> {
    let mut out = Vec::new();
    for (si, v) in TABLE2_SPEEDS.into_iter().enumerate() {
        let (Some(fr), Some(up)) = (
            find(rows, Case::FreeRolling, v),
            find(rows, Case::UnderPitch, v),
        ) else {
            continue;
        };
        let cut = |m: f64, r: f64| format!("{:.0} %", (1.0 - m / r) * 100.0);
        let p = |metric: Metric, case: Case| paper::table2(metric, case, si).unwrap();
        let model = |metric: Metric| cut(up.value(metric), fr.value(metric));
        let published =
            |metric: Metric| cut(p(metric, Case::UnderPitch), p(metric, Case::FreeRolling));
        out.push([
            format!("{v}"),
            model(Metric::Pitch),
            published(Metric::Pitch),
            model(Metric::PitchAcc),
            published(Metric::PitchAcc),
        ]);
    }
    out
}

/// The offset free-rolling row beside the paper's Table 3 (left side hit):
/// one line per metric, model / paper (relative error) per speed.
fn table3(rows: &[Row]) -> String {
    let row_at = |v: f64| {
        rows.iter().find(|r| {
            r.scenario == "offset" && r.case == Case::FreeRolling.name() && r.speed_kmh == v
        })
    };
    if TABLE2_SPEEDS.iter().all(|&v| row_at(v).is_none()) {
        return String::new();
    }
    let mut s =
        String::from("## Offset frontal impact, free rolling, against the paper's Table 3\n\n");
    s.push_str(&speed_header("metric"));
    for (metric, paper) in TABLE3_FREE_ROLLING {
        s.push_str(&format!("| {} |", metric.offset_title()));
        for (si, v) in TABLE2_SPEEDS.into_iter().enumerate() {
            let p = paper[si];
            match row_at(v) {
                Some(r) => s.push_str(&format!(
                    " {} / {} ({}) |",
                    sig4(r.value(metric)),
                    paper_value(p),
                    relative_error(r.value(metric), p)
                )),
                None => s.push_str(&format!(" not run / {} |", paper_value(p))),
            }
        }
        s.push('\n');
    }
    s.push('\n');
    s
}

/// Title of the offset table of every case (report.md and index.html).
pub const OFFSET_TABLE_TITLE: &str = "Offset frontal impact, every case";

/// Columns of the offset table of every case.
pub const OFFSET_COLUMNS: [&str; 9] = [
    "case",
    "speed (km/h)",
    "deformation (m)",
    "deceleration (g)",
    "pitch (deg)",
    "pitch acc. (deg/s^2)",
    "yaw (deg)",
    "yaw rate (deg/s)",
    "yaw acc. (deg/s^2)",
];

/// The offset table's rows, in `OFFSET_COLUMNS` order (the controlled ones
/// have no published values: the paper's controlled offset rows are held
/// out, docs/paper-checks.md section 3).
pub fn offset_rows(rows: &[Row], who: &Who) -> Vec<Vec<String>> {
    rows.iter()
        .filter(|r| r.scenario == "offset")
        .map(|r| {
            let label = Case::parse(r.case)
                .map(|c| who.label(c))
                .unwrap_or_else(|_| r.case.to_string());
            let mut cells = vec![label, format!("{}", r.speed_kmh)];
            cells.extend(r.values.iter().map(|&v| sig4(v)));
            cells
        })
        .collect()
}

/// Every offset row.
fn offset_table(rows: &[Row], who: &Who) -> String {
    let lines = offset_rows(rows, who);
    if lines.is_empty() {
        return String::new();
    }
    let mut s = format!(
        "## {OFFSET_TABLE_TITLE}\n\n| {} |\n|{}\n",
        OFFSET_COLUMNS.join(" | "),
        " --- |".repeat(OFFSET_COLUMNS.len())
    );
    for l in lines {
        s.push_str(&format!("| {} |\n", l.join(" | ")));
    }
    s.push('\n');
    s
}

/// Four significant digits, like the paper's tables (report.md and index.html).
pub fn sig4(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let digits = (3 - x.abs().log10().floor() as i32).max(0) as usize;
    format!("{x:.digits$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_error_is_signed_percent_with_one_decimal() {
        assert_eq!(relative_error(1.023, 1.0), "+2.3 %");
        assert_eq!(relative_error(0.9, 1.0), "-10.0 %");
        assert_eq!(relative_error(1.0, 1.0), "+0.0 %");
        assert_eq!(relative_error(0.99999, 1.0), "+0.0 %");
        assert_eq!(relative_error(3.2913 * 0.5, 3.2913), "-50.0 %");
    }

    #[test]
    fn table3_sets_the_offset_free_rolling_row_beside_the_paper() {
        let rows = vec![Row {
            energy_residual: 0.0,
            scenario: "offset",
            case: "free_rolling",
            speed_kmh: 40.0,
            values: [
                0.5264 * 1.02,
                20.8693,
                6.3885,
                1156.75,
                16.2817 * 0.8,
                60.0,
                949.03,
            ],
        }];
        let md = table3(&rows);
        assert!(md.contains("| max deformation, impacted side (m) | not run / 0.2920 | 0.5369 / 0.5264 (+2.0 %) |"), "{md}");
        assert!(md.contains(" 13.03 / 16.28 (-20.0 %) |"), "{md}");
        assert!(
            md.contains(
                "| max yaw acceleration (deg/s^2) | not run / 320.8 | 949.0 / 949.0 (+0.0 %) |"
            ),
            "{md}"
        );
    }

    #[test]
    fn sig4_matches_the_tables_precision() {
        assert_eq!(sig4(0.84912), "0.8491");
        assert_eq!(sig4(36.00641), "36.01");
        assert_eq!(sig4(2166.181), "2166");
        assert_eq!(sig4(12345.6), "12346");
    }

    #[test]
    fn report_sets_each_cell_beside_the_paper() {
        let rows = vec![Row {
            energy_residual: 0.0,
            scenario: "full",
            case: "abs",
            speed_kmh: 70.0,
            values: [
                0.8397 * 1.01,
                35.7414,
                20.5462 * 0.9,
                3275.938,
                0.0,
                0.0,
                0.0,
            ],
        }];
        let md = markdown(
            &rows,
            &[],
            &["offset abs 85 km/h: boom".to_string()],
            1e-3,
            1.0,
            &Who::ours(),
        );
        assert!(md.contains("| ABS | not run / 0.2306 |"), "{md}");
        // the paper's values at four significant digits, like the model's
        assert!(md.contains("| free rolling | not run / 0.2422 |"), "{md}");
        assert!(md.contains(" 0.8481 / 0.8397 (+1.0 %) |"), "{md}");
        assert!(md.contains(" 18.49 / 20.55 (-10.0 %) |"), "{md}");
        assert!(md.contains(" 3276 / 3276 (+0.0 %) |"), "{md}");
        assert!(md.contains("## Summary\n\n- "), "{md}");
        assert_eq!(md.matches("## max").count(), 4);
        // no offset free-rolling row ran: no Table 3 section
        assert!(!md.contains("Table 3"), "{md}");
        assert!(
            md.contains("## Failed runs\n\n- offset abs 85 km/h: boom\n"),
            "{md}"
        );
    }

    #[test]
    fn a_users_controller_is_labelled_by_its_name_and_not_judged() {
        let row = |case: Case, v: [f64; 4]| Row {
            energy_residual: 0.0,
            scenario: "full",
            case: case.name(),
            speed_kmh: 70.0,
            values: [v[0], v[1], v[2], v[3], 0.0, 0.0, 0.0],
        };
        // far outside the paper's ABS tolerances
        let rows = vec![
            row(Case::FreeRolling, [0.8491, 36.0064, 12.8438, 2166.181]),
            row(Case::Abs, [0.5, 20.0, 40.0, 9000.0]),
        ];
        let who = Who {
            abs: Some("SlipBrake".into()),
            suspension: None,
            fmi3: false,
        };
        let md = markdown(&rows, &[], &[], 1e-3, 1.0, &who);
        assert!(md.contains("| SlipBrake | not run / 0.2306 |"), "{md}");
        assert!(
            md.contains(" 0.5000 / 0.8397 (-40.5 %, the paper's as a reference) |"),
            "{md}"
        );
        assert!(!md.contains("| ABS |"), "{md}");
        assert!(!md.contains("outside: SlipBrake"), "{md}");
        assert!(md.contains("SlipBrake in place of the ABS"), "{md}");
        assert!(md.contains("not judged against the tolerances"), "{md}");
        let page = crate::study::html::page(
            &crate::study::html::Page {
                rows: &rows,
                runs: &[],
                failures: &[],
                figures: &[],
                animations: &[],
                step: 1e-3,
                wall_time_s: 1.0,
                formulations: None,
                who: &who,
            },
            None,
        );
        assert!(page.contains("<tr><td>SlipBrake</td>"), "{page}");
        assert!(
            page.contains("<td class=\"ref\"><span>0.5000 / 0.8397</span>"),
            "{page}"
        );
        assert!(!page.contains("<td>ABS</td>"), "{page}");
        assert!(page.contains("<h2>Summary</h2>"), "{page}");
    }
}
