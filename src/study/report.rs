//! The markdown report: the full-frontal results side by side with the
//! paper's Table 2 and the offset free-rolling row beside the paper's
//! Table 3, with the relative error of every cell.

use super::cases::Case;
use super::run::RunResult;
use super::table::Row;

pub const TABLE2_SPEEDS: [f64; 5] = [25.0, 40.0, 55.0, 70.0, 85.0];

/// (metric title, index into `Row::values`, rows per case in `Case::ALL`
/// order) -- the paper's Table 2, copied from the spec, section 8.
pub const TABLE2: [(&str, usize, [[f64; 5]; 4]); 4] = [
    (
        "max deformation (m)",
        0,
        [
            [0.2422, 0.4388, 0.6309, 0.8491, 1.0895],
            [0.2306, 0.4258, 0.6187, 0.8397, 1.0798],
            [0.2309, 0.4248, 0.6181, 0.8381, 1.0798],
            [0.2309, 0.4247, 0.6177, 0.8368, 1.0777],
        ],
    ),
    (
        "max deceleration (g)",
        1,
        [
            [16.5988, 25.5868, 31.8283, 36.0064, 39.7748],
            [17.2676, 25.4312, 31.5362, 35.7414, 39.6217],
            [17.3548, 25.8653, 31.5831, 35.8, 39.6868],
            [17.3548, 25.9496, 31.6441, 35.8297, 39.7053],
        ],
    ),
    (
        "max pitch (deg)",
        2,
        [
            [3.562, 6.5493, 9.6528, 12.8438, 16.3658],
            [5.7222, 10.2092, 15.426, 20.5462, 26.2699],
            [2.7121, 5.2219, 7.6425, 10.0766, 12.904],
            [1.0553, 2.147, 2.9148, 3.2913, 3.5714],
        ],
    ),
    (
        "max pitch acceleration (deg/s^2)",
        3,
        [
            [842.193, 1645.342, 1907.999, 2166.181, 2505.821],
            [1127.298, 2026.855, 2376.793, 3275.938, 3950.203],
            [851.602, 1439.692, 1599.415, 1755.704, 2111.722],
            [417.494, 940.9045, 992.9309, 1002.639, 1009.241],
        ],
    ),
];

/// (metric title, index into `Row::values`, the paper's free-rolling row) --
/// the paper's Table 3, offset impact, left side hit, the crush being the
/// impacted side's; copied from the spec, section 10. The controlled rows
/// are deliberately not given (they test how plant and controllers generalize).
pub const TABLE3_FREE_ROLLING: [(&str, usize, [f64; 5]); 6] = [
    (
        "max deformation, impacted side (m)",
        0,
        [0.2920, 0.5264, 0.7780, 1.0588, 1.3846],
    ),
    (
        "max deceleration (g)",
        1,
        [14.0494, 20.8693, 24.0283, 25.9726, 26.8992],
    ),
    (
        "max pitch (deg)",
        2,
        [3.4484, 6.3885, 8.9448, 12.2006, 15.7990],
    ),
    (
        "max pitch acceleration (deg/s^2)",
        3,
        [639.98, 1156.75, 1293.90, 1412.79, 1403.89],
    ),
    (
        "max yaw (deg)",
        4,
        [2.5547, 16.2817, 46.2297, 106.3904, 258.4531],
    ),
    (
        "max yaw acceleration (deg/s^2)",
        6,
        [320.77, 949.03, 1590.85, 2514.02, 3909.89],
    ),
];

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
) -> String {
    let mut s = String::new();
    s.push_str("# Study results: full frontal impact against the paper's Table 2\n\n");
    s.push_str(&format!(
        "Co-simulation of the packed FMUs by the project's FMI 2.0 master (Jacobi coupling, \
         communication step {} ms); the impact speed is the speed at first contact, the initial \
         speed solved so that it is met at t = 1.5 s after the VDCS trigger. Each cell: \
         model / paper (relative error). Wall time of the study: {:.1} s.\n\n",
        step * 1e3,
        wall_time_s
    ));
    for (title, idx, paper) in TABLE2 {
        s.push_str(&format!("## {title}\n\n| case |"));
        for v in TABLE2_SPEEDS {
            s.push_str(&format!(" {v} km/h |"));
        }
        s.push_str("\n| --- |");
        for _ in TABLE2_SPEEDS {
            s.push_str(" --- |");
        }
        s.push('\n');
        for (ci, case) in Case::ALL.into_iter().enumerate() {
            s.push_str(&format!("| {} |", case.label()));
            for (si, v) in TABLE2_SPEEDS.into_iter().enumerate() {
                let p = paper[ci][si];
                match find(rows, case, v) {
                    Some(r) => {
                        let m = r.values[idx];
                        s.push_str(&format!(
                            " {} / {} ({}) |",
                            sig4(m),
                            p,
                            relative_error(m, p)
                        ))
                    }
                    None => s.push_str(&format!(" not run / {p} |")),
                }
            }
            s.push('\n');
        }
        s.push('\n');
    }
    s.push_str(&headline(rows));
    s.push_str(&table3(rows));
    s.push_str(&super::checks::markdown(rows));
    s.push_str(&offset_table(rows));
    if !failures.is_empty() {
        s.push_str("## Failed runs\n\n");
        for f in failures {
            s.push_str(&format!("- {f}\n"));
        }
        s.push('\n');
    }
    let off: Vec<&RunResult> = runs
        .iter()
        .filter(|r| (r.impact_speed - r.speed_kmh / 3.6).abs() >= super::run::SPEED_REQUIRED)
        .collect();
    if !off.is_empty() {
        s.push_str(&format!(
            "## Runs outside the impact-speed requirement ({} m/s)\n\n\
             The ABS staircase of v(1.5 s; v0) had no initial speed closer to the nominal; \
             these runs are kept (limit {} m/s):\n\n",
            super::run::SPEED_REQUIRED,
            super::run::SPEED_USABLE
        ));
        for r in off {
            s.push_str(&format!(
                "- {} {} {} km/h: impact speed {:+.2e} m/s off\n",
                r.scenario.name(),
                r.case.name(),
                r.speed_kmh,
                r.impact_speed - r.speed_kmh / 3.6
            ));
        }
        s.push('\n');
    }
    s.push_str("## Impact conditions of every run\n\n");
    s.push_str("| scenario | case | speed (km/h) | v0 (m/s) | d0 (m) | impact time (s) | impact speed error (m/s) | end (s) | at rest |\n");
    s.push_str("| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for r in runs {
        s.push_str(&format!(
            "| {} | {} | {} | {:.4} | {:.4} | {:.6} | {:+.1e} | {:.3} | {} |\n",
            r.scenario.name(),
            r.case.name(),
            r.speed_kmh,
            r.solution.v0,
            r.solution.d0,
            r.impact_time,
            r.impact_speed - r.speed_kmh / 3.6,
            r.end_time,
            if r.came_to_rest {
                "yes"
            } else {
                "no (time limit)"
            }
        ));
    }
    s
}

/// The paper's headline: how much ABS + under-pitch lowers maximum pitch
/// and pitch acceleration against free rolling, model beside paper.
fn headline(rows: &[Row]) -> String {
    let mut s = String::from(
        "## Reduction by ABS + under-pitch against free rolling (full frontal)\n\n\
         | speed (km/h) | max pitch: model | paper | max pitch acc.: model | paper |\n\
         | --- | --- | --- | --- | --- |\n",
    );
    let mut any = false;
    for (si, v) in TABLE2_SPEEDS.into_iter().enumerate() {
        let (Some(fr), Some(up)) = (
            find(rows, Case::FreeRolling, v),
            find(rows, Case::UnderPitch, v),
        ) else {
            continue;
        };
        any = true;
        let cut = |m: f64, r: f64| format!("{:.0} %", (1.0 - m / r) * 100.0);
        let p = |metric: usize, case: usize| TABLE2[metric].2[case][si];
        s.push_str(&format!(
            "| {v} | {} | {} | {} | {} |\n",
            cut(up.values[2], fr.values[2]),
            cut(p(2, 3), p(2, 0)),
            cut(up.values[3], fr.values[3]),
            cut(p(3, 3), p(3, 0)),
        ));
    }
    s.push('\n');
    if any {
        s
    } else {
        String::new()
    }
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
    let mut s = String::from(
        "## Offset frontal impact, free rolling, against the paper's Table 3\n\n| metric |",
    );
    for v in TABLE2_SPEEDS {
        s.push_str(&format!(" {v} km/h |"));
    }
    s.push_str("\n| --- |");
    for _ in TABLE2_SPEEDS {
        s.push_str(" --- |");
    }
    s.push('\n');
    for (title, idx, paper) in TABLE3_FREE_ROLLING {
        s.push_str(&format!("| {title} |"));
        for (si, v) in TABLE2_SPEEDS.into_iter().enumerate() {
            let p = paper[si];
            match row_at(v) {
                Some(r) => s.push_str(&format!(
                    " {} / {} ({}) |",
                    sig4(r.values[idx]),
                    p,
                    relative_error(r.values[idx], p)
                )),
                None => s.push_str(&format!(" not run / {p} |")),
            }
        }
        s.push('\n');
    }
    s.push('\n');
    s
}

/// Every offset row (the controlled ones have no published values here).
fn offset_table(rows: &[Row]) -> String {
    let offset: Vec<&Row> = rows.iter().filter(|r| r.scenario == "offset").collect();
    if offset.is_empty() {
        return String::new();
    }
    let mut s = String::from(
        "## Offset frontal impact, every case\n\n\
         | case | speed (km/h) | deformation (m) | deceleration (g) | pitch (deg) | pitch acc. (deg/s^2) | yaw (deg) | yaw rate (deg/s) | yaw acc. (deg/s^2) |\n\
         | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n",
    );
    for r in offset {
        let label = Case::ALL
            .iter()
            .find(|c| c.name() == r.case)
            .map(|c| c.label())
            .unwrap_or(r.case);
        s.push_str(&format!("| {label} | {} |", r.speed_kmh));
        for v in r.values {
            s.push_str(&format!(" {} |", sig4(v)));
        }
        s.push('\n');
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
        assert!(md.contains("| max deformation, impacted side (m) | not run / 0.292 | 0.5369 / 0.5264 (+2.0 %) |"), "{md}");
        assert!(md.contains(" 13.03 / 16.2817 (-20.0 %) |"), "{md}");
        assert!(
            md.contains(
                "| max yaw acceleration (deg/s^2) | not run / 320.77 | 949.0 / 949.03 (+0.0 %) |"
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
        );
        assert!(md.contains("| ABS | not run / 0.2306 |"), "{md}");
        assert!(md.contains(" 0.8481 / 0.8397 (+1.0 %) |"), "{md}");
        assert!(md.contains(" 18.49 / 20.5462 (-10.0 %) |"), "{md}");
        assert!(md.contains(" 3276 / 3275.938 (+0.0 %) |"), "{md}");
        assert_eq!(md.matches("## max").count(), 4);
        // no offset free-rolling row ran: no Table 3 section
        assert!(!md.contains("Table 3"), "{md}");
        assert!(
            md.contains("## Failed runs\n\n- offset abs 85 km/h: boom\n"),
            "{md}"
        );
    }
}
