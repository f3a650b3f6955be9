//! The maximum pitch of one VDCS case against the impact speed at 1 km/h
//! steps, through the packed FMUs, at two communication steps: whether it
//! is smooth in speed, and whether it depends on the master's step
//! (docs/controllers.md, section 6).
//!
//! `cargo run --release --example speed_sweep -- [CASE] [SCENARIO] [PNG]`,
//! defaults `under_pitch full docs/img/underpitch_speed_sweep.png`; the FMUs
//! are those in fmus/ (`cargo run --release --bin package`). Prints the
//! table as CSV.

use std::path::Path;
use vdcs_tools::study::figures::{line_plot, Series};
use vdcs_tools::study::{run_jobs, Case, FmuSet, Job, Scenario, Settings};

const STEPS: [f64; 2] = [1e-3, 5e-4];

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let arg = |i: usize, default: &str| args.get(i).cloned().unwrap_or(default.to_string());
    let case = Case::ALL
        .into_iter()
        .find(|c| c.name() == arg(0, "under_pitch"))
        .ok_or("CASE: free_rolling, abs, anti_pitch or under_pitch")?;
    let scenario = Scenario::ALL
        .into_iter()
        .find(|s| s.name() == arg(1, "full"))
        .ok_or("SCENARIO: full or offset")?;
    let png = arg(2, "docs/img/underpitch_speed_sweep.png");
    let fmus = FmuSet::load(Path::new("fmus")).map_err(|e| e.to_string())?;
    let speeds: Vec<f64> = (25..=85).map(f64::from).collect();
    let jobs: Vec<Job> = speeds
        .iter()
        .map(|&speed_kmh| Job {
            scenario,
            case,
            speed_kmh,
        })
        .collect();
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut series = Vec::new();
    for step in STEPS {
        let settings = Settings {
            step,
            ..Settings::default()
        };
        let mut points = Vec::new();
        for (job, r) in jobs
            .iter()
            .zip(run_jobs(&fmus, &jobs, &settings, threads, &|_| {}))
        {
            let r = r.map_err(|e| format!("{job:?}: {e}"))?;
            points.push((job.speed_kmh, r.maxima.pitch.to_degrees()));
        }
        series.push(Series {
            label: format!("step {} ms", step * 1e3),
            points,
        });
    }
    println!(
        "speed_kmh,{}",
        STEPS
            .map(|s| format!("max_pitch_deg_{}ms", s * 1e3))
            .join(",")
    );
    for (k, v) in speeds.iter().enumerate() {
        let cells: Vec<String> = series
            .iter()
            .map(|s| format!("{:.4}", s.points[k].1))
            .collect();
        println!("{v},{}", cells.join(","));
    }
    let title = format!(
        "{} {}: maximum pitch against the impact speed",
        scenario.name(),
        case.name()
    );
    line_plot(
        Path::new(&png),
        &title,
        "impact speed, km/h",
        "maximum pitch, deg",
        &series,
        (25.0, 85.0),
    )?;
    eprintln!("wrote {png}");
    Ok(())
}
