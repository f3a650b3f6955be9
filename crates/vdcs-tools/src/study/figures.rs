//! PNG figures like the paper's, drawn with plotters' bitmap backend.
//!
//! Text needs a TrueType font: plotters' own font loading would pull in
//! fontconfig and freetype, so a font file is read and registered instead
//! (DejaVu Sans, Debian package fonts-dejavu-core, or $VDCS_FONT).
//!
//! A figure that cannot be drawn fails with a message (`String`): no font,
//! or plotters' error with the file's path; the study prints it and the
//! user installs the font or passes `--no-figures`.

use super::cases::{Case, Scenario};
use super::run::RunResult;
use plotters::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

const FONT_CANDIDATES: [&str; 3] = [
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];

fn register_font() -> Result<(), String> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        let mut paths: Vec<PathBuf> = std::env::var_os("VDCS_FONT").map(PathBuf::from).into_iter().collect();
        paths.extend(FONT_CANDIDATES.iter().map(PathBuf::from));
        let path = paths.iter().find(|p| p.exists()).ok_or_else(|| {
            "no TrueType font for the figures: install fonts-dejavu-core or set VDCS_FONT to a .ttf file".to_string()
        })?;
        let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        // plotters keeps the font for the process' lifetime.
        let bytes: &'static [u8] = Box::leak(bytes.into_boxed_slice());
        plotters::style::register_font("sans-serif", FontStyle::Normal, bytes)
            .map_err(|_| format!("{}: not a usable TrueType font", path.display()))
    })
    .clone()
}

pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
}

const COLORS: [RGBColor; 5] = [
    RGBColor(0, 0, 0),
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];

/// A line plot with labelled axes and one legend.
pub fn line_plot(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    x_range: (f64, f64),
) -> Result<(), String> {
    register_font()?;
    let err = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let in_range = |p: &&(f64, f64)| p.0 >= x_range.0 && p.0 <= x_range.1 && p.1.is_finite();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for s in series {
        for p in s.points.iter().filter(in_range) {
            lo = lo.min(p.1);
            hi = hi.max(p.1);
        }
    }
    if !lo.is_finite() {
        return Err(format!("{}: no data in the time window", path.display()));
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        1e-3f64.max(hi.abs() * 0.05)
    };
    let root = BitMapBackend::new(path, (900, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(75)
        .build_cartesian_2d(x_range.0..x_range.1, (lo - pad)..(hi + pad))
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .x_desc(x_label)
        .y_desc(y_label)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()
        .map_err(|e| err(&e))?;
    for (i, s) in series.iter().enumerate() {
        let color = COLORS[i % COLORS.len()];
        chart
            .draw_series(LineSeries::new(
                s.points.iter().filter(in_range).copied(),
                color.stroke_width(2),
            ))
            .map_err(|e| err(&e))?
            .label(s.label.clone())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 24, y)], color.stroke_width(2))
            });
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .position(legend_corner(series, x_range, (lo - pad, hi + pad)))
        .draw()
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}

/// The corner of the plot area where the legend hides the fewest data
/// points (its box taken as a third of the width and height).
fn legend_corner(series: &[Series], x: (f64, f64), y: (f64, f64)) -> SeriesLabelPosition {
    let (w, h) = ((x.1 - x.0) / 3.0, (y.1 - y.0) / 3.0);
    let corners = [
        (
            SeriesLabelPosition::UpperRight,
            (x.1 - w, x.1),
            (y.1 - h, y.1),
        ),
        (
            SeriesLabelPosition::LowerRight,
            (x.1 - w, x.1),
            (y.0, y.0 + h),
        ),
        (
            SeriesLabelPosition::UpperLeft,
            (x.0, x.0 + w),
            (y.1 - h, y.1),
        ),
        (
            SeriesLabelPosition::LowerLeft,
            (x.0, x.0 + w),
            (y.0, y.0 + h),
        ),
    ];
    let hidden = |bx: (f64, f64), by: (f64, f64)| {
        series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|p| p.0 >= bx.0 && p.0 <= bx.1 && p.1 >= by.0 && p.1 <= by.1)
            .count()
    };
    corners
        .into_iter()
        .min_by_key(|(_, bx, by)| hidden(*bx, *by))
        .map(|(pos, _, _)| pos)
        .unwrap_or(SeriesLabelPosition::UpperRight)
}

/// (file stem, title, y label, history column, time window: crash only?)
const PER_CASE: [(&str, &str, &str, &str, bool); 7] = [
    (
        "deformation",
        "Front-end deformation",
        "deformation [m]",
        "deformation_m",
        true,
    ),
    (
        "deceleration",
        "Body deceleration",
        "deceleration [g]",
        "decel_g",
        true,
    ),
    (
        "pitch",
        "Pitch angle",
        "pitch angle [deg]",
        "pitch_deg",
        false,
    ),
    (
        "pitch_acc",
        "Pitch acceleration",
        "pitch acceleration [deg/s²]",
        "pitch_acc_deg_s2",
        true,
    ),
    ("yaw", "Yaw angle", "yaw angle [deg]", "yaw_deg", false),
    (
        "yaw_rate",
        "Yaw velocity",
        "yaw velocity [deg/s]",
        "yaw_rate_deg_s",
        false,
    ),
    (
        "yaw_acc",
        "Yaw acceleration",
        "yaw acceleration [deg/s²]",
        "yaw_acc_deg_s2",
        true,
    ),
];

const TIME_LABEL: &str = "time after VDCS trigger [s] (impact at 1.5 s)";

fn window(runs: &[&RunResult], crash_only: bool) -> (f64, f64) {
    let end = runs.iter().map(|r| r.end_time).fold(0.0, f64::max);
    if crash_only {
        (1.45, end.min(1.8))
    } else {
        (0.0, end)
    }
}

/// All the study's figures that its runs allow; returns the files written.
pub fn study_figures(dir: &Path, runs: &[RunResult]) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let mut written = Vec::new();
    // one set per impact speed the study ran (the HTML page shows each)
    let mut speeds: Vec<f64> = runs.iter().map(|r| r.speed_kmh).collect();
    speeds.sort_by(f64::total_cmp);
    speeds.dedup();
    for (focus, scenario) in speeds.iter().flat_map(|&v| Scenario::ALL.map(|s| (v, s))) {
        per_case_figures(dir, runs, scenario, focus, &mut written)?;
    }
    speed_sweep_figures(dir, runs, &mut written)?;
    Ok(written)
}

/// The four cases compared, one figure per signal, at one scenario and speed.
fn per_case_figures(
    dir: &Path,
    runs: &[RunResult],
    scenario: Scenario,
    focus: f64,
    written: &mut Vec<PathBuf>,
) -> Result<(), String> {
    let at: Vec<&RunResult> = Case::ALL
        .iter()
        .filter_map(|c| {
            runs.iter()
                .find(|r| r.scenario == scenario && r.case == *c && r.speed_kmh == focus)
        })
        .collect();
    if at.is_empty() {
        return Ok(());
    }
    for (stem, title, ylabel, col, crash_only) in PER_CASE {
        let yaw = stem.starts_with("yaw");
        if yaw && scenario == Scenario::Full {
            continue;
        }
        let series: Vec<Series> = at
            .iter()
            .filter_map(|r| {
                r.history.column(col).map(|p| Series {
                    label: r.case.label().into(),
                    points: p,
                })
            })
            .collect();
        if series.is_empty() {
            continue;
        }
        let path = dir.join(format!("{}_{stem}_{focus}kmh.png", scenario.name()));
        let t = format!(
            "{title}, {} impact at {focus} km/h",
            scenario_label(scenario)
        );
        line_plot(
            &path,
            &t,
            TIME_LABEL,
            ylabel,
            &series,
            window(&at, crash_only),
        )?;
        written.push(path);
    }
    Ok(())
}

/// ABS + under-pitch over the impact speeds: pitch in the full frontal
/// impact, yaw in the offset one.
fn speed_sweep_figures(
    dir: &Path,
    runs: &[RunResult],
    written: &mut Vec<PathBuf>,
) -> Result<(), String> {
    for (scenario, stem, title, ylabel, col) in [
        (
            Scenario::Full,
            "pitch",
            "Pitch angle",
            "pitch angle [deg]",
            "pitch_deg",
        ),
        (
            Scenario::Offset,
            "yaw",
            "Yaw angle",
            "yaw angle [deg]",
            "yaw_deg",
        ),
    ] {
        let mut sweep: Vec<&RunResult> = runs
            .iter()
            .filter(|r| r.scenario == scenario && r.case == Case::UnderPitch)
            .collect();
        sweep.sort_by(|a, b| a.speed_kmh.total_cmp(&b.speed_kmh));
        let series: Vec<Series> = sweep
            .iter()
            .filter_map(|r| {
                r.history.column(col).map(|p| Series {
                    label: format!("{} km/h", r.speed_kmh),
                    points: p,
                })
            })
            .collect();
        if series.len() < 2 {
            continue;
        }
        let path = dir.join(format!("{}_{stem}_under_pitch_speeds.png", scenario.name()));
        let t = format!(
            "{title}, ABS + under-pitch, {} impact",
            scenario_label(scenario)
        );
        line_plot(
            &path,
            &t,
            TIME_LABEL,
            ylabel,
            &series,
            window(&sweep, false),
        )?;
        written.push(path);
    }
    Ok(())
}

fn scenario_label(s: Scenario) -> &'static str {
    match s {
        Scenario::Full => "full frontal",
        Scenario::Offset => "offset frontal",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_legend_goes_where_the_curves_are_not() {
        let rising = vec![Series {
            label: "x".into(),
            points: (0..=100).map(|i| (i as f64, i as f64)).collect(),
        }];
        // A diagonal from lower left to upper right leaves the other two
        // corners free; the first free one in the order tried wins.
        assert!(matches!(
            legend_corner(&rising, (0.0, 100.0), (0.0, 100.0)),
            SeriesLabelPosition::LowerRight
        ));
        let high_right = vec![Series {
            label: "x".into(),
            points: vec![(90.0, 90.0), (95.0, 95.0), (90.0, 5.0)],
        }];
        assert!(matches!(
            legend_corner(&high_right, (0.0, 100.0), (0.0, 100.0)),
            SeriesLabelPosition::UpperLeft
        ));
    }

    #[test]
    fn writes_a_png_with_the_data_and_refuses_an_empty_window() {
        let dir = std::env::temp_dir().join(format!("vdcs_fig_test_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("a.png");
        let s = vec![
            Series {
                label: "sin".into(),
                points: (0..200)
                    .map(|i| (i as f64 * 0.01, (i as f64 * 0.05).sin()))
                    .collect(),
            },
            Series {
                label: "const".into(),
                points: vec![(0.0, 0.5), (2.0, 0.5)],
            },
        ];
        line_plot(&p, "t", "time [s]", "x [m]", &s, (0.0, 2.0)).unwrap();
        let bytes = std::fs::read(&p).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
        assert!(line_plot(&dir.join("b.png"), "t", "x", "y", &s, (10.0, 11.0)).is_err());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
