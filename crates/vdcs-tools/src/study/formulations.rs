//! "The paper's equations against rigid-body mechanics": the free-rolling
//! rows of both scenarios in both of the plant's formulations, each against
//! the paper, with the energy residual of every run.
//!
//! The study's own runs use one formulation (the plant's default, the
//! paper's, unless `--set plant.formulation=2`); this module runs the
//! free-rolling jobs once more with the other, through the same FMUs and
//! master, so the report can set the two side by side. A plant without a
//! `formulation` parameter (a user's own) gets no such section.

use super::cases::{Case, Scenario};
use super::checks::{table3_tolerance, tolerance};
use super::paper::{table2, Metric, TABLE2_SPEEDS, TABLE3_FREE_ROLLING};
use super::report::{relative_error, sig4};
use super::run::{FmuSet, Settings};
use super::table::Row;
use super::{run_jobs, Job};
use crate::master::Error;

/// The plant parameter that selects the equations, and its two values.
pub const PARAMETER: &str = "formulation";
pub const PAPER: i32 = 1;
pub const RIGID_BODY: i32 = 2;

pub fn name(code: i32) -> &'static str {
    match code {
        PAPER => "paper",
        RIGID_BODY => "rigid body",
        _ => "unknown",
    }
}

/// The free-rolling rows of both formulations.
pub struct Comparison {
    /// (formulation code, row), for every scenario and speed that ran.
    pub rows: Vec<(i32, Row)>,
}

/// The formulation the study's runs use: the `--set` value, else the
/// plant's start value; None for a plant without the parameter.
pub fn used(fmus: &FmuSet) -> Option<i32> {
    let var = fmus.plant.info.variable(PARAMETER)?;
    let key = format!("{}.{PARAMETER}", super::signals::PLANT);
    let set = fmus.overrides.iter().find(|(n, _)| *n == key);
    match set {
        Some((_, v)) => Some(*v as i32),
        None => var.start_number().map(|x| x as i32),
    }
}

/// Runs the free-rolling jobs of `jobs` with the other formulation and
/// collects them with the study's own free-rolling rows.
pub fn compare(
    fmus: &FmuSet,
    jobs: &[Job],
    rows: &[Row],
    settings: &Settings,
    threads: usize,
    progress: &(dyn Fn(&str) + Sync),
) -> Option<Result<Comparison, Error>> {
    let main = used(fmus)?;
    let other = if main == PAPER { RIGID_BODY } else { PAPER };
    let free: Vec<Job> = jobs
        .iter()
        .filter(|j| j.case == Case::FreeRolling)
        .copied()
        .collect();
    if free.is_empty() {
        return None;
    }
    let mut overrides = fmus.overrides.clone();
    overrides.retain(|(n, _)| !n.ends_with(&format!(".{PARAMETER}")));
    overrides.push((
        format!("{}.{PARAMETER}", super::signals::PLANT),
        other as f64,
    ));
    let set = FmuSet {
        plant: fmus.plant.clone(),
        abs: fmus.abs.clone(),
        suspension: fmus.suspension.clone(),
        replacement: None,
        overrides,
    };
    progress(&format!(
        "the free-rolling runs again with the {} formulation, for the comparison ...",
        name(other)
    ));
    let mut out: Vec<(i32, Row)> = rows
        .iter()
        .filter(|r| r.case == Case::FreeRolling.name())
        .map(|r| (main, r.clone()))
        .collect();
    for (job, r) in free
        .iter()
        .zip(run_jobs(&set, &free, settings, threads, progress))
    {
        match r {
            Ok(r) => out.push((other, Row::from_run(&r))),
            Err(e) => return Some(Err(Error::new(format!("{job} ({}): {e}", name(other))))),
        }
    }
    Some(Ok(Comparison { rows: out }))
}

/// The paper's free-rolling value of `metric` in `scenario` at speed index `si`.
fn paper_value(scenario: Scenario, metric: Metric, si: usize) -> Option<f64> {
    match scenario {
        Scenario::Full => table2(metric, Case::FreeRolling, si),
        Scenario::Offset => TABLE3_FREE_ROLLING
            .iter()
            .find(|(m, _)| *m == metric)
            .map(|(_, v)| v[si]),
    }
}

fn cell_tolerance(scenario: Scenario, metric: Metric) -> f64 {
    match scenario {
        Scenario::Full => tolerance(Case::FreeRolling, metric).unwrap_or(0.10),
        Scenario::Offset => table3_tolerance(metric),
    }
}

/// One cell of the comparison: the model's value, its error and whether
/// it is inside the tolerance.
pub struct Cell {
    pub model: f64,
    pub paper: f64,
    pub inside: bool,
}

impl Comparison {
    fn row(&self, code: i32, scenario: Scenario, speed: f64) -> Option<&Row> {
        self.rows
            .iter()
            .find(|(c, r)| *c == code && r.scenario == scenario.name() && r.speed_kmh == speed)
            .map(|(_, r)| r)
    }

    /// The metrics the paper gives for `scenario`.
    pub fn metrics(scenario: Scenario) -> Vec<Metric> {
        Metric::ALL
            .into_iter()
            .filter(|&m| paper_value(scenario, m, 0).is_some())
            .collect()
    }

    pub fn cell(&self, code: i32, scenario: Scenario, metric: Metric, si: usize) -> Option<Cell> {
        let r = self.row(code, scenario, TABLE2_SPEEDS[si])?;
        let paper = paper_value(scenario, metric, si)?;
        let model = r.value(metric);
        let inside = (model / paper - 1.0).abs() <= cell_tolerance(scenario, metric);
        Some(Cell {
            model,
            paper,
            inside,
        })
    }

    /// Cells inside their tolerance, and cells compared, for one
    /// formulation in one scenario.
    pub fn count(&self, code: i32, scenario: Scenario) -> (usize, usize) {
        let mut n = (0, 0);
        for m in Self::metrics(scenario) {
            for si in 0..TABLE2_SPEEDS.len() {
                if let Some(c) = self.cell(code, scenario, m, si) {
                    n.0 += c.inside as usize;
                    n.1 += 1;
                }
            }
        }
        n
    }

    /// Largest energy residual (fraction of the initial kinetic energy)
    /// of one formulation's run.
    pub fn residual(&self, code: i32, scenario: Scenario, speed: f64) -> Option<f64> {
        self.row(code, scenario, speed).map(|r| r.energy_residual)
    }

    /// formulations.csv: one line per formulation, scenario and speed.
    pub fn csv(&self) -> String {
        let mut s = String::from("formulation,");
        s.push_str(&super::table::STUDY_COLUMNS.join(","));
        s.push(',');
        s.push_str(super::table::ENERGY_COLUMN);
        s.push('\n');
        for (code, r) in &self.rows {
            s.push_str(&format!(
                "{},{}\n",
                name(*code).replace(' ', "_"),
                r.csv_line()
            ));
        }
        s
    }

    /// The report.md section.
    pub fn markdown(&self) -> String {
        let mut s = String::from("\n## The paper's equations against rigid-body mechanics\n\n");
        s.push_str(INTRO);
        for scenario in [Scenario::Full, Scenario::Offset] {
            if self.count(PAPER, scenario).1 == 0 && self.count(RIGID_BODY, scenario).1 == 0 {
                continue;
            }
            s.push_str(&self.markdown_scenario(scenario));
        }
        s
    }

    fn markdown_scenario(&self, scenario: Scenario) -> String {
        let (p_in, p_n) = self.count(PAPER, scenario);
        let (r_in, r_n) = self.count(RIGID_BODY, scenario);
        let table = match scenario {
            Scenario::Full => "Table 2",
            Scenario::Offset => "Table 3",
        };
        let mut s = format!(
            "\n### {} free rolling ({table}): paper formulation {p_in} of {p_n} cells inside, rigid body {r_in} of {r_n}\n\n",
            match scenario {
                Scenario::Full => "Full frontal",
                Scenario::Offset => "Offset",
            }
        );
        s.push_str("| metric | km/h | the paper | paper formulation | rigid body |\n");
        s.push_str("| --- | --- | --- | --- | --- |\n");
        for m in Self::metrics(scenario) {
            for (si, v) in TABLE2_SPEEDS.into_iter().enumerate() {
                let Some(paper) = paper_value(scenario, m, si) else {
                    continue;
                };
                let text = |code| match self.cell(code, scenario, m, si) {
                    Some(c) => format!(
                        "{} ({}){}",
                        sig4(c.model),
                        relative_error(c.model, c.paper),
                        if c.inside { "" } else { " out" }
                    ),
                    None => "-".to_string(),
                };
                s.push_str(&format!(
                    "| {} | {v} | {} | {} | {} |\n",
                    m.title(),
                    sig4(paper),
                    text(PAPER),
                    text(RIGID_BODY)
                ));
            }
        }
        s.push_str(
            "\nLargest energy residual over the run, in % of the initial kinetic energy:\n\n",
        );
        s.push_str("| km/h | paper formulation | rigid body |\n| --- | --- | --- |\n");
        for v in TABLE2_SPEEDS {
            let pct = |code| match self.residual(code, scenario, v) {
                Some(x) if x.is_finite() => format!("{:.2} %", 100.0 * x),
                _ => "-".to_string(),
            };
            s.push_str(&format!("| {v} | {} | {} |\n", pct(PAPER), pct(RIGID_BODY)));
        }
        s
    }
}

/// What the section compares and why, for report.md and index.html.
pub const INTRO: &str = "The plant has two formulations (docs/model.md, section 13): \
the paper's equations [1]-[38] as printed, with only their misprints fixed (6 degrees of freedom, \
the yaw about the point of impact with Table 1's Izz taken there, the brakes' pitch moment \
(sum Fb)(z + h), the rail forces with their lateral components), which the study's tables use; \
and a rigid body (Newton-Euler about the centre of gravity, lateral translation, a unilateral \
constraint at the barrier edge), which conserves energy. Both share every parameter. The energy \
residual is the initial energy plus the actuators' work minus the kinetic, potential and \
dissipated energy; the tables give its largest magnitude over the run: near zero for the rigid body, and for the paper's equations the \
energy their simplifications create or lose.\n";
