//! The paper's study through the FMUs: 2 scenarios x 4 VDCS cases x 5
//! impact speeds, each a co-simulation by the project's own master of the
//! packed FMUs the case needs, from the VDCS trigger (1.5 s before the
//! impact) until the car is at rest; then the CSV files, the report against
//! the paper's Table 2, the figures and one SSP file per case.

pub mod animation;
pub mod batch;
pub mod cases;
pub mod checks;
pub mod describe;
pub mod error;
pub mod figures;
pub mod formulations;
pub mod html;
pub mod outdir;
pub mod paper;
pub mod profile;
pub mod provenance;
pub mod report;
pub mod rules;
pub mod run;
pub mod signals;
pub mod solve;
pub mod ssp;
pub mod summary;
pub mod table;

pub use cases::{Case, Scenario};
pub use error::{OverrideError, RunError};
pub use run::{End, FmiVersion, FmuSet, Replacement, RestRule, Role, RunResult, RunSpec, Settings};

use crate::master::Error;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

pub const SPEEDS_KMH: [f64; 5] = [25.0, 40.0, 55.0, 70.0, 85.0];

pub struct StudyConfig {
    pub scenarios: Vec<Scenario>,
    pub cases: Vec<Case>,
    pub speeds_kmh: Vec<f64>,
    pub settings: Settings,
    pub threads: usize,
    pub out: PathBuf,
    pub figures: bool,
    pub ssp: bool,
    /// An animated SVG of every run (animations/), shown in index.html.
    pub animations: bool,
}

/// One run of the study, in a fixed order (scenario, case, speed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Job {
    pub scenario: Scenario,
    pub case: Case,
    pub speed_kmh: f64,
}

impl Job {
    pub fn new(scenario: Scenario, case: Case, speed_kmh: f64) -> Job {
        Job {
            scenario,
            case,
            speed_kmh,
        }
    }
}

/// As the progress lines, the report and the errors name a run:
/// `full abs 70 km/h`.
impl std::fmt::Display for Job {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} {} {} km/h",
            self.scenario.name(),
            self.case.name(),
            self.speed_kmh
        )
    }
}

impl StudyConfig {
    pub fn jobs(&self) -> Vec<Job> {
        let mut v = Vec::new();
        for &scenario in &self.scenarios {
            for &case in &self.cases {
                for &speed_kmh in &self.speeds_kmh {
                    v.push(Job {
                        scenario,
                        case,
                        speed_kmh,
                    });
                }
            }
        }
        v
    }
}

pub struct StudyOutput {
    pub runs: Vec<RunResult>,
    /// Runs that failed; the outputs are written for the others.
    pub failures: Vec<(Job, RunError)>,
    pub files: Vec<PathBuf>,
    pub wall_time_s: f64,
    /// The folder the outputs are in: `--out`, or `<out>.failed` when runs
    /// failed and `--out` held an earlier study (then `kept_earlier`).
    pub written_to: PathBuf,
    /// The folder whose earlier study was left as it was.
    pub kept_earlier: Option<PathBuf>,
}

/// Where a job is in `run_jobs`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum JobState {
    Waiting,
    Running,
    Done,
}

/// The jobs the workers take one by one. A worker takes the first waiting
/// job whose twin (same case and speed, other scenario) is not running:
/// the twin's initial speed is then available as a hint, or the twin will
/// take this one's.
struct JobQueue<'a> {
    jobs: &'a [Job],
    state: Mutex<Vec<JobState>>,
}

impl<'a> JobQueue<'a> {
    fn new(jobs: &'a [Job]) -> Self {
        JobQueue {
            jobs,
            state: Mutex::new(vec![JobState::Waiting; jobs.len()]),
        }
    }

    /// The index of the next job to run, marked running; None when all
    /// have been taken.
    fn take(&self) -> Option<usize> {
        let jobs = self.jobs;
        let mut st = self.state.lock().expect("a worker panicked");
        let twin_running = |i: usize| {
            jobs.iter().enumerate().any(|(k, o)| {
                st[k] == JobState::Running
                    && o.case == jobs[i].case
                    && o.speed_kmh == jobs[i].speed_kmh
            })
        };
        let waiting: Vec<usize> = (0..jobs.len())
            .filter(|&i| st[i] == JobState::Waiting)
            .collect();
        let i = waiting
            .iter()
            .copied()
            .find(|&i| !twin_running(i))
            .or_else(|| waiting.first().copied())?;
        st[i] = JobState::Running;
        Some(i)
    }

    fn finish(&self, i: usize) {
        self.state.lock().expect("a worker panicked")[i] = JobState::Done;
    }
}

/// The initial speeds solved so far, as (case, speed, hint): a hint for the
/// same case and speed in the other scenario (see `solve_case_with_hint`).
#[derive(Default)]
struct Hints(Mutex<Vec<(Case, f64, run::Hint)>>);

impl Hints {
    fn get(&self, job: &Job) -> Option<run::Hint> {
        self.0
            .lock()
            .expect("a worker panicked")
            .iter()
            .find(|(c, v, _)| *c == job.case && *v == job.speed_kmh)
            .map(|(_, _, h)| *h)
    }

    fn add(&self, job: &Job, hint: run::Hint) {
        self.0
            .lock()
            .expect("a worker panicked")
            .push((job.case, job.speed_kmh, hint));
    }
}

/// The progress line of the `n`th finished run of `total`, which took
/// `took` seconds, `total_s` since the start.
fn progress_line(
    n: usize,
    total: usize,
    job: &Job,
    r: &Result<RunResult, RunError>,
    took: f64,
    total_s: f64,
) -> String {
    let what = job.to_string();
    match r {
        Ok(r) => format!(
            "[{n:>2}/{total}] {what:<28} v0 = {:7.3} m/s, d0 = {:7.3} m, impact {:.4} s at {:.4} m/s, end {:.3} s{} ({took:.2} s, total {total_s:.1} s)",
            r.solution.v0,
            r.solution.d0,
            r.impact_time,
            r.impact_speed,
            r.end_time,
            if r.came_to_rest { "" } else { " (time limit)" },
        ),
        Err(e) => format!("[{n:>2}/{total}] {what}: FAILED: {e}"),
    }
}

/// Run every job on `threads` threads (runs are independent: each has its
/// own instances), printing progress; results come back in job order.
pub fn run_jobs(
    fmus: &FmuSet,
    jobs: &[Job],
    settings: &Settings,
    threads: usize,
    progress: &(dyn Fn(&str) + Sync),
) -> Vec<Result<RunResult, RunError>> {
    let threads = if fmus.allows_parallel_instances() {
        threads.max(1)
    } else {
        1
    };
    let queue = JobQueue::new(jobs);
    let hints = Hints::default();
    let done = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Result<RunResult, RunError>>>> =
        Mutex::new(jobs.iter().map(|_| None).collect());
    let start = Instant::now();
    std::thread::scope(|scope| {
        for _ in 0..threads.min(jobs.len()) {
            scope.spawn(|| {
                while let Some(i) = queue.take() {
                    let job = &jobs[i];
                    let t0 = Instant::now();
                    let r = run::run_with_hint(&RunSpec::new(fmus, *job, settings), hints.get(job));
                    if let Ok(r) = &r {
                        hints.add(job, run::Hint::of(&r.solution));
                    }
                    let n = done.fetch_add(1, Ordering::SeqCst) + 1;
                    progress(&progress_line(
                        n,
                        jobs.len(),
                        job,
                        &r,
                        t0.elapsed().as_secs_f64(),
                        start.elapsed().as_secs_f64(),
                    ));
                    results.lock().expect("a worker panicked")[i] = Some(r);
                    queue.finish(i);
                }
            });
        }
    });
    results
        .into_inner()
        .expect("a worker panicked")
        .into_iter()
        .map(|r| r.expect("every job ran"))
        .collect()
}

/// The whole study: runs, CSV files, report, figures, SSPs. The outputs
/// are written into a staging folder beside `cfg.out` and moved in when
/// complete (`outdir`): the files of an earlier study there are replaced,
/// nothing else is touched. When runs failed and `cfg.out` holds an earlier
/// study, that one is left as it was and this one goes to `<out>.failed`.
pub fn run_study(
    fmus: &FmuSet,
    cfg: &StudyConfig,
    progress: &(dyn Fn(&str) + Sync),
) -> Result<StudyOutput, Error> {
    let dir = outdir::OutDir::prepare(&cfg.out).map_err(|e| Error::new(e.to_string()))?;
    run_study_in(fmus, cfg, dir, progress)
}

/// `run_study` into an output folder already checked and staged.
pub fn run_study_in(
    fmus: &FmuSet,
    cfg: &StudyConfig,
    dir: outdir::OutDir,
    progress: &(dyn Fn(&str) + Sync),
) -> Result<StudyOutput, Error> {
    let start = Instant::now();
    let provenance = provenance::Provenance::collect(fmus);
    let out = dir.stage().to_path_buf();
    let history_dir = out.join("histories");
    std::fs::create_dir_all(&history_dir).map_err(|e| io_error(&history_dir, e))?;
    let jobs = cfg.jobs();
    let mut runs = Vec::new();
    let mut failures = Vec::new();
    for (job, r) in jobs
        .iter()
        .zip(run_jobs(fmus, &jobs, &cfg.settings, cfg.threads, progress))
    {
        match r {
            Ok(r) => runs.push(r),
            Err(e) => failures.push((*job, e)),
        }
    }
    let mut files = write_histories(&history_dir, &runs)?;
    let rows: Vec<table::Row> = runs.iter().map(table::Row::from_run).collect();
    let comparison =
        formulations::compare(fmus, &jobs, &rows, &cfg.settings, cfg.threads, progress);
    let write = |name: &str, text: &str, files: &mut Vec<PathBuf>| -> Result<(), Error> {
        let p = out.join(name);
        std::fs::write(&p, text).map_err(|e| io_error(&p, e))?;
        files.push(p);
        Ok(())
    };
    write("study.csv", &table::study_csv(&rows), &mut files)?;
    write("runs.csv", &table::runs_csv(&runs), &mut files)?;
    write("provenance.csv", &provenance.csv(), &mut files)?;
    let mut failed: Vec<String> = failures
        .iter()
        .map(|(j, e)| match e.job() {
            Some(_) => e.to_string(), // the message names its run
            None => format!("{j}: {e}"),
        })
        .collect();
    let comparison = match comparison {
        Some(Ok(c)) => {
            write("formulations.csv", &c.csv(), &mut files)?;
            Some(c)
        }
        Some(Err(e)) => {
            failed.push(format!("the formulation comparison: {e}"));
            None
        }
        None => None,
    };
    let figure_files = timed(cfg.figures, "figures", progress, || {
        figures::study_figures(&out.join("figures"), &runs).map_err(Error::new)
    })?;
    files.extend(figure_files.iter().cloned());
    let animations = timed(cfg.animations, "animations", progress, || {
        animation::write_animations(&out.join("animations"), fmus, &runs).map_err(Error::new)
    })?;
    files.extend(animations.iter().cloned());
    if cfg.ssp {
        progress("SSP files ...");
        files.extend(write_ssps(fmus, cfg, &out, &runs)?);
    }
    let wall_time_s = start.elapsed().as_secs_f64();
    let who = who_ran(fmus);
    let mut report = report::markdown(&rows, &runs, &failed, cfg.settings.step, wall_time_s, &who);
    if let Some(c) = &comparison {
        report.push_str(&c.markdown());
    }
    let foreign = dir.foreign();
    report.push_str(&provenance_section(&provenance, &foreign));
    write("report.md", &report, &mut files)?;
    let relative = |v: &[PathBuf]| -> Vec<String> {
        v.iter()
            .filter_map(|p| p.strip_prefix(&out).ok())
            .map(|p| p.to_string_lossy().replace('\\', "/"))
            .collect()
    };
    let (figures, animations) = (relative(&figure_files), relative(&animations));
    let page = html::Page {
        rows: &rows,
        runs: &runs,
        failures: &failed,
        figures: &figures,
        animations: &animations,
        step: cfg.settings.step,
        wall_time_s,
        formulations: comparison.as_ref(),
        who: &who,
    };
    let provenance_table = html::provenance_html(&provenance, &foreign);
    write(
        "index.html",
        &html::page(&page, Some(&provenance_table)),
        &mut files,
    )?;
    let (dir, kept_earlier) = if !failures.is_empty() && dir.has_earlier_study() {
        let failed_out = failed_folder(dir.shown());
        let earlier = dir.shown().to_path_buf();
        let d = dir
            .retarget(&failed_out)
            .map_err(|e| Error::new(e.to_string()))?;
        (d, Some(earlier))
    } else {
        (dir, None)
    };
    let written_to = dir.shown().to_path_buf();
    let files = dir
        .commit(&files, true)
        .map_err(|e| Error::new(e.to_string()))?;
    Ok(StudyOutput {
        runs,
        failures,
        files,
        wall_time_s,
        written_to,
        kept_earlier,
    })
}

/// Where a study with failed runs goes when the output folder holds an
/// earlier study: `<out>.failed` beside it.
pub fn failed_folder(out: &Path) -> PathBuf {
    let mut name = out
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_else(|| "results".into());
    name.push(".failed");
    out.with_file_name(name)
}

/// Which controllers ran: a user's FMU is named by its model name.
pub fn who_ran(fmus: &FmuSet) -> cases::Who {
    let mut who = cases::Who::ours();
    who.fmi3 = fmus.plant.is_fmi3();
    if let Some(r) = &fmus.replacement {
        let name = Some(r.fmu.info.model_name.clone());
        match r.role {
            Role::Abs => who.abs = name,
            Role::Suspension => who.suspension = name,
        }
    }
    who
}

/// The end of report.md: where the FMUs and the outputs came from, and
/// the files in the output folder that this run did not write.
fn provenance_section(provenance: &provenance::Provenance, foreign: &[String]) -> String {
    let mut text = String::from("\n");
    text.push_str(&provenance.markdown());
    if !foreign.is_empty() {
        text.push_str(&format!(
            "\nIn the output folder but not written by this run: {}\n",
            foreign.join(", ")
        ));
    }
    text
}

fn io_error(p: &Path, e: std::io::Error) -> Error {
    Error::new(format!("{}: {e}", p.display()))
}

/// One time-history CSV per run, named after the run.
fn write_histories(dir: &Path, runs: &[RunResult]) -> Result<Vec<PathBuf>, Error> {
    let mut files = Vec::new();
    for r in runs {
        let p = dir.join(format!(
            "{}_{}_{}kmh.csv",
            r.scenario.name(),
            r.case.name(),
            r.speed_kmh
        ));
        r.history.write_csv(&p).map_err(|e| io_error(&p, e))?;
        files.push(p);
    }
    Ok(files)
}

/// `write()` if `wanted` (else no files), with a progress line saying how
/// many files it wrote and how long it took.
fn timed(
    wanted: bool,
    what: &str,
    progress: &(dyn Fn(&str) + Sync),
    write: impl FnOnce() -> Result<Vec<PathBuf>, Error>,
) -> Result<Vec<PathBuf>, Error> {
    if !wanted {
        return Ok(Vec::new());
    }
    let t0 = Instant::now();
    let files = write()?;
    progress(&format!(
        "{what}: {} files in {:.2} s",
        files.len(),
        t0.elapsed().as_secs_f64()
    ));
    Ok(files)
}

/// One SSP file per case that has a run.
fn write_ssps(
    fmus: &FmuSet,
    cfg: &StudyConfig,
    out: &Path,
    runs: &[RunResult],
) -> Result<Vec<PathBuf>, Error> {
    let mut files = Vec::new();
    for &case in &cfg.cases {
        // Default parameters of the file: the full-frontal run at
        // 70 km/h if the study made it, else the case's first run.
        let pick = runs
            .iter()
            .find(|r| r.case == case && r.scenario == Scenario::Full && r.speed_kmh == 70.0)
            .or_else(|| runs.iter().find(|r| r.case == case));
        let Some(r) = pick else { continue };
        let text = ssp::ssd(fmus, r, &cfg.settings)?;
        let used: Vec<_> = fmus.components(case).into_iter().map(|(_, f)| f).collect();
        files.push(ssp::write_ssp(&out.join("ssp"), case, &text, &used)?);
    }
    Ok(files)
}
