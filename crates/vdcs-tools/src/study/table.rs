//! The study's result rows and the CSV files written from them.

use super::cases::Scenario;
use super::paper::Metric;
use super::run::RunResult;
use super::signals::DEG;

/// The columns of results/study.csv, exactly as the issue fixes them.
pub const STUDY_COLUMNS: [&str; 10] = [
    "scenario",
    "case",
    "speed_kmh",
    "max_deformation_m",
    "max_deceleration_g",
    "max_pitch_deg",
    "max_pitch_acc_deg_s2",
    "max_yaw_deg",
    "max_yaw_rate_deg_s",
    "max_yaw_acc_deg_s2",
];

/// The column after the metrics: the largest magnitude of the plant's
/// energy residual over the run, as a fraction of the initial kinetic
/// energy (empty for a plant without the `max_energy_residual` output).
pub const ENERGY_COLUMN: &str = "max_energy_residual_rel";

/// The columns of results/runs.csv.
pub const RUNS_COLUMNS: [&str; 11] = [
    "scenario",
    "case",
    "speed_kmh",
    "v0_m_s",
    "d0_m",
    "solver_evaluations",
    "impact_time_s",
    "impact_speed_m_s",
    "impact_speed_error_m_s",
    "end_time_s",
    "came_to_rest",
];

/// One row of study.csv, in the CSV's units.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub scenario: &'static str,
    pub case: &'static str,
    pub speed_kmh: f64,
    pub values: [f64; 7],
    /// `ENERGY_COLUMN` (NaN when the plant does not report it).
    pub energy_residual: f64,
}

impl Row {
    /// The yaw columns are 0 in the full scenario: there the model has no
    /// yaw degree of freedom (spec section 2), whatever the plant reports.
    pub fn from_run(r: &RunResult) -> Row {
        let m = &r.maxima;
        let yaw = r.scenario == Scenario::Offset;
        let y = |x: f64| if yaw { x.abs() * DEG } else { 0.0 };
        Row {
            scenario: r.scenario.name(),
            case: r.case.name(),
            speed_kmh: r.speed_kmh,
            values: [
                m.crush.abs(),
                m.decel_g.abs(),
                m.pitch.abs() * DEG,
                m.pitch_acc.abs() * DEG,
                y(m.yaw),
                y(m.yaw_rate),
                y(m.yaw_acc),
            ],
            energy_residual: m.energy_residual,
        }
    }

    pub fn value(&self, metric: Metric) -> f64 {
        self.values[metric.index()]
    }

    pub fn csv_line(&self) -> String {
        let mut cells = vec![
            self.scenario.to_string(),
            self.case.to_string(),
            format!("{}", self.speed_kmh),
        ];
        // Shortest representation that round-trips: no digit is lost
        // between the CSV and the comparisons made from it.
        cells.extend(self.values.iter().map(|v| format!("{v:?}")));
        cells.push(if self.energy_residual.is_nan() {
            String::new()
        } else {
            format!("{:?}", self.energy_residual)
        });
        cells.join(",")
    }
}

pub fn study_csv(rows: &[Row]) -> String {
    let mut s = STUDY_COLUMNS.join(",");
    s.push(',');
    s.push_str(ENERGY_COLUMN);
    s.push('\n');
    for r in rows {
        s.push_str(&r.csv_line());
        s.push('\n');
    }
    s
}

/// Per-run details that the fixed study.csv has no room for: the solved
/// initial conditions and the check that the impact happened as planned.
pub fn runs_csv(runs: &[RunResult]) -> String {
    let mut s = RUNS_COLUMNS.join(",");
    s.push('\n');
    for r in runs {
        s.push_str(&format!(
            "{},{},{},{:?},{:?},{},{:?},{:?},{:e},{:?},{}\n",
            r.scenario.name(),
            r.case.name(),
            r.speed_kmh,
            r.solution.v0,
            r.solution.d0,
            r.solution.evaluations,
            r.impact_time,
            r.impact_speed,
            r.impact_speed_off(),
            r.end_time,
            r.came_to_rest
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::cases::Case;
    use crate::study::run::{History, Maxima};
    use crate::study::solve::Solution;

    fn run(scenario: Scenario) -> RunResult {
        RunResult {
            scenario,
            case: Case::UnderPitch,
            speed_kmh: 70.0,
            solution: Solution {
                v0: 30.0,
                d0: 40.0,
                speed: 19.44,
                evaluations: 3,
            },
            maxima: Maxima {
                crush: 0.8,
                decel_g: -36.0,
                pitch: -0.05,
                pitch_acc: 17.0,
                yaw: 0.2,
                yaw_rate: 1.0,
                yaw_acc: 30.0,
                energy_residual: 0.012,
            },
            impact_time: 1.5,
            impact_speed: 19.444,
            end_time: 4.2,
            came_to_rest: true,
            history: History::default(),
        }
    }

    #[test]
    fn study_csv_has_exactly_the_required_columns() {
        let csv = study_csv(&[
            Row::from_run(&run(Scenario::Full)),
            Row::from_run(&run(Scenario::Offset)),
        ]);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(
            lines[0],
            "scenario,case,speed_kmh,max_deformation_m,max_deceleration_g,max_pitch_deg,max_pitch_acc_deg_s2,max_yaw_deg,max_yaw_rate_deg_s,max_yaw_acc_deg_s2,max_energy_residual_rel"
        );
        assert_eq!(lines.len(), 3);
        for l in &lines[1..] {
            assert_eq!(l.split(',').count(), 11, "{l}");
        }
        let full: Vec<&str> = lines[1].split(',').collect();
        assert_eq!(&full[..3], &["full", "under_pitch", "70"]);
        // Magnitudes, converted to degrees; yaw 0 in the full case.
        assert_eq!(full[4], "36.0");
        let pitch: f64 = full[5].parse().unwrap();
        assert!((pitch - 0.05 * 180.0 / std::f64::consts::PI).abs() < 1e-12);
        assert_eq!(&full[7..], &["0.0", "0.0", "0.0", "0.012"]);
        let offset: Vec<&str> = lines[2].split(',').collect();
        let yaw: f64 = offset[7].parse().unwrap();
        assert!((yaw - 0.2 * 180.0 / std::f64::consts::PI).abs() < 1e-12);
    }

    #[test]
    fn values_round_trip_through_the_csv() {
        let mut r = run(Scenario::Offset);
        r.maxima.crush = 0.1 + 0.2;
        let row = Row::from_run(&r);
        let line = row.csv_line();
        let back: f64 = line.split(',').nth(3).unwrap().parse().unwrap();
        assert_eq!(back, 0.1 + 0.2);
    }

    #[test]
    fn runs_csv_reports_the_impact_speed_error() {
        let csv = runs_csv(&[run(Scenario::Full)]);
        let l: Vec<&str> = csv.lines().nth(1).unwrap().split(',').collect();
        let err: f64 = l[8].parse().unwrap();
        assert!((err - (19.444 - 70.0 / 3.6)).abs() < 1e-12);
    }
}
