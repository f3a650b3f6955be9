//! The paper's study through the FMUs (see README): runs every scenario,
//! case and impact speed as a co-simulation of the packed FMUs and writes
//! results/ (study.csv, runs.csv, report.md, index.html, histories/,
//! figures/, animations/, ssp/).

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;
use vdcs_tools::master::{FirstInputs, Fmu, Mapping};
use vdcs_tools::study::outdir::{self, OutDir};
use vdcs_tools::study::{
    self, Case, End, FmiVersion, FmuSet, Replacement, RestRule, Role, Scenario, Settings,
    StudyConfig,
};

const USAGE: &str = "usage: study [options]
  --fmus DIR              folder with CrashPlant.fmu, AbsController.fmu, ActiveSuspension.fmu
                          (default fmus, with --fmi 3 fmus/fmi3)
  --fmi 2|3               run our FMUs through FMI 2.0 (default) or FMI 3.0; FMUs of the
                          other version in the folder are refused
  --out DIR               output folder (default results)
  --scenarios LIST        comma-separated: full,offset (default both)
  --cases LIST            free_rolling,abs,anti_pitch,under_pitch (default all)
  --speeds LIST           impact speeds in km/h (default 25,40,55,70,85)
  --step H                communication step in s (default 0.001)
  --threads N             parallel runs (default: all cores)
  --t-end T               end every run at T s instead of when the car is at rest
  --t-max T               time limit of the at-rest rule (default 6.5 s)
  --zero-first-inputs     inputs are 0 during the first step, as fmpy's SSP runner does
  --controller-fmu PATH   a user's FMI 2.0 or 3.0 CS FMU in place of one of our controllers
  --replaces abs|suspension   which one it replaces (default abs)
  --mapping FILE          its coupling: lines `from.var -> to.var` and `set comp.var = value`
                          (components: plant, abs, suspension); unmapped inputs couple by equal names
  --set COMP.VAR=VALUE    set a parameter of one of the FMUs on every run that has it, last
                          (components: plant, abs, suspension), e.g. --set abs.standstill_torque=2500
  --no-figures, --no-ssp, --no-animations   skip those outputs (index.html is always written)
  --animate SCENARIO,CASE,SPEED   run only this run and write only its animation,
                          OUT/animations/<scenario>_<case>_<speed>kmh.svg (repeatable),
                          e.g. --animate full,under_pitch,70
  --batch                 serve runs for sweeps instead: one request a line on stdin, one JSON
                          answer a line on stdout (src/study/batch.rs; vdcs-sweep)
  --describe-json         print the study's rules (step, impact and rest rules, solver settings,
                          names, cases, columns) as JSON and exit (src/study/describe.rs)";

// The command line's functions return `Result<_, String>`: the error is
// the line printed after "study: " before the exit status 1, and nothing
// else is done with it. The library's typed errors (study::error,
// run::SettingsError, master::Error) become that line as they display.

/// A comma-separated list; a value given twice is refused (it would run
/// and write the same run twice).
fn parse_list<T: PartialEq, E: std::fmt::Display>(
    s: &str,
    f: impl Fn(&str) -> Result<T, E>,
) -> Result<Vec<T>, String> {
    let mut v: Vec<T> = Vec::new();
    for x in s.split(',') {
        let item = f(x.trim()).map_err(|e| e.to_string())?;
        if v.contains(&item) {
            return Err(format!("{s:?}: {:?} given twice", x.trim()));
        }
        v.push(item);
    }
    Ok(v)
}

/// `scenario,case,speed` of `--animate`.
fn parse_job(s: &str) -> Result<study::Job, String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let [scenario, case, speed] = parts[..] else {
        return Err(format!(
            "--animate {s:?}: expected SCENARIO,CASE,SPEED (e.g. full,under_pitch,70)"
        ));
    };
    let speed_kmh = speed
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite() && *v > 0.0)
        .ok_or_else(|| {
            format!("--animate {s:?}: the speed {speed:?} is not a positive number of km/h")
        })?;
    Ok(study::Job {
        scenario: Scenario::parse(scenario).map_err(|e| e.to_string())?,
        case: Case::parse(case).map_err(|e| e.to_string())?,
        speed_kmh,
    })
}

/// `--animate`: the selected runs and their animations only, added to
/// the output folder (staged, then moved in; the other files stay).
fn animate_only(
    fmus: &FmuSet,
    cfg: &StudyConfig,
    dir: OutDir,
    jobs: &[study::Job],
) -> Result<(), String> {
    let mut runs = Vec::new();
    for r in study::run_jobs(fmus, jobs, &cfg.settings, cfg.threads, &|l| println!("{l}")) {
        runs.push(r.map_err(|e| e.to_string())?);
    }
    let files = study::animation::write_animations(&dir.stage().join("animations"), fmus, &runs)?;
    for f in dir.commit(&files, false).map_err(|e| e.to_string())? {
        println!("wrote {}", f.display());
    }
    Ok(())
}

/// `comp.var=value` of `--set`.
fn parse_override(s: &str) -> Result<(String, f64), String> {
    let (name, value) = s
        .split_once('=')
        .ok_or_else(|| format!("--set {s:?}: expected COMP.VAR=VALUE"))?;
    let name = name.trim();
    if !name.contains('.') {
        return Err(format!("--set {s:?}: the name is component.variable"));
    }
    let value = value
        .trim()
        .parse::<f64>()
        .map_err(|e| format!("--set {s:?}: {e}"))?;
    Ok((name.to_string(), value))
}

/// Folders to remove when a signal ends the process: the staging folder
/// of the study being written (the unpacked FMUs are found by their pid
/// prefix). Owned by main and the signal thread, no global.
type Leftovers = std::sync::Arc<std::sync::Mutex<Vec<PathBuf>>>;

/// SIGINT, SIGTERM and SIGHUP are blocked in every thread and taken by one
/// thread with sigwait: it removes this process's unpacked FMUs and the
/// staging folder, then ends the process with 128 + the signal (130 for a
/// Ctrl-C). Called before any other thread starts, so all inherit the mask.
fn clean_up_on_signals(leftovers: Leftovers) {
    // SAFETY: plain libc signal-set calls on a local set; no handler runs
    // Rust code in signal context (the thread below waits synchronously).
    unsafe {
        let mut set: libc::sigset_t = std::mem::zeroed();
        libc::sigemptyset(&mut set);
        for s in [libc::SIGINT, libc::SIGTERM, libc::SIGHUP] {
            libc::sigaddset(&mut set, s);
        }
        if libc::pthread_sigmask(libc::SIG_BLOCK, &set, std::ptr::null_mut()) != 0 {
            return;
        }
        std::thread::spawn(move || loop {
            let mut sig: libc::c_int = 0;
            if libc::sigwait(&set, &mut sig) != 0 {
                continue;
            }
            vdcs_tools::master::fmu::remove_unpacked();
            if let Ok(dirs) = leftovers.lock() {
                for d in dirs.iter() {
                    let _ = std::fs::remove_dir_all(d);
                }
            }
            eprintln!("study: stopped by signal {sig}; the earlier results are left as they were");
            libc::_exit(128 + sig);
        });
    }
}

fn main() -> ExitCode {
    let leftovers = Leftovers::default();
    clean_up_on_signals(leftovers.clone());
    vdcs_tools::master::fmu::remove_stale_unpacked();
    match real_main(&leftovers) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("study: {e}");
            ExitCode::FAILURE
        }
    }
}

/// What the command line asks for: a one-shot answer, or a study to run.
enum Command {
    Help,
    DescribeJson,
    Run(Box<Options>),
}

/// The study's options once the command line is read and checked.
struct Options {
    /// `--fmus`; when absent, the folder of `fmi`'s FMUs under fmus/.
    fmus_dir: Option<PathBuf>,
    fmi: FmiVersion,
    cfg: StudyConfig,
    controller: Option<PathBuf>,
    mapping: Option<PathBuf>,
    role: Role,
    overrides: Vec<(String, f64)>,
    batch: bool,
    animate: Vec<study::Job>,
}

/// The settings that hold when an option is absent.
fn default_config() -> StudyConfig {
    StudyConfig {
        scenarios: Scenario::ALL.to_vec(),
        cases: Case::ALL.to_vec(),
        speeds_kmh: study::SPEEDS_KMH.to_vec(),
        settings: Settings::default(),
        threads: std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1),
        out: PathBuf::from("results"),
        figures: true,
        ssp: true,
        animations: true,
    }
}

fn parse_role(s: &str) -> Result<Role, String> {
    match s {
        "abs" => Ok(Role::Abs),
        "suspension" => Ok(Role::Suspension),
        other => Err(format!("--replaces {other:?}: abs or suspension")),
    }
}

impl Command {
    /// Reads the options in order; `--help` and `--describe-json` answer at
    /// once, so an error in a later option is not reported.
    fn parse(mut args: impl Iterator<Item = String>) -> Result<Command, String> {
        let mut o = Options {
            fmus_dir: None,
            fmi: FmiVersion::V2,
            cfg: default_config(),
            controller: None,
            mapping: None,
            role: Role::Abs,
            overrides: Vec::new(),
            batch: false,
            animate: Vec::new(),
        };
        let mut rest = RestRule::default();
        let mut t_end: Option<f64> = None;
        while let Some(a) = args.next() {
            let mut val = || {
                args.next()
                    .ok_or_else(|| format!("{a} needs a value\n{USAGE}"))
            };
            let num = |s: String| s.parse::<f64>().map_err(|e| format!("{s:?}: {e}"));
            let cfg = &mut o.cfg;
            match a.as_str() {
                "--fmus" => o.fmus_dir = Some(PathBuf::from(val()?)),
                "--fmi" => o.fmi = FmiVersion::parse(&val()?).map_err(|e| e.to_string())?,
                "--out" => cfg.out = PathBuf::from(val()?),
                "--scenarios" => cfg.scenarios = parse_list(&val()?, Scenario::parse)?,
                "--cases" => cfg.cases = parse_list(&val()?, Case::parse)?,
                "--speeds" => {
                    cfg.speeds_kmh = parse_list(&val()?, |s| {
                        s.parse::<f64>()
                            .ok()
                            .filter(|v| v.is_finite() && *v > 0.0)
                            .ok_or_else(|| format!("--speeds: {s:?} is not a speed > 0 in km/h"))
                    })?
                }
                "--step" => cfg.settings.step = num(val()?)?,
                "--threads" => {
                    cfg.threads = val()?.parse().map_err(|e| format!("--threads: {e}"))?
                }
                "--t-end" => t_end = Some(num(val()?)?),
                "--t-max" => rest.t_max = num(val()?)?,
                "--zero-first-inputs" => cfg.settings.first_inputs = FirstInputs::Zero,
                "--controller-fmu" => o.controller = Some(PathBuf::from(val()?)),
                "--mapping" => o.mapping = Some(PathBuf::from(val()?)),
                "--replaces" => o.role = parse_role(&val()?)?,
                "--set" => o.overrides.push(parse_override(&val()?)?),
                "--no-figures" => cfg.figures = false,
                "--no-ssp" => cfg.ssp = false,
                "--batch" => o.batch = true,
                "--no-animations" => cfg.animations = false,
                "--animate" => o.animate.push(parse_job(&val()?)?),
                "-h" | "--help" => return Ok(Command::Help),
                "--describe-json" => return Ok(Command::DescribeJson),
                other => return Err(format!("unknown option {other:?}\n{USAGE}")),
            }
        }
        o.finish(t_end, rest)?;
        Ok(Command::Run(Box::new(o)))
    }
}

impl Options {
    /// The folder of our three FMUs: `--fmus`, else `--fmi`'s default.
    fn fmus_dir(&self) -> PathBuf {
        self.fmus_dir
            .clone()
            .unwrap_or_else(|| self.fmi.default_dir(std::path::Path::new("fmus")))
    }

    /// The checks that need every option read, and the end rule they make.
    fn finish(&mut self, t_end: Option<f64>, rest: RestRule) -> Result<(), String> {
        let step = self.cfg.settings.step;
        if step.is_nan() || step <= 0.0 {
            return Err("--step must be > 0".into());
        }
        self.cfg.settings.end = match t_end {
            Some(t) => End::At(t),
            None => End::Rest(rest),
        };
        if self.mapping.is_some() && self.controller.is_none() {
            return Err("--mapping goes with --controller-fmu".into());
        }
        if !self.batch {
            outdir::check_out_arg(&self.cfg.out).map_err(|e| e.to_string())?;
        }
        Ok(())
    }
}

fn read_mapping(mapping: Option<PathBuf>) -> Result<Mapping, String> {
    match mapping {
        Some(m) => {
            let text = std::fs::read_to_string(&m).map_err(|e| format!("{}: {e}", m.display()))?;
            Mapping::parse(&text).map_err(|e| format!("{}: {e}", m.display()))
        }
        None => Ok(Mapping::default()),
    }
}

/// The packed FMUs, with the user's controller in place of ours when asked.
fn load_fmus(o: &mut Options) -> Result<FmuSet, String> {
    let mut fmus = FmuSet::load_version(&o.fmus_dir(), o.fmi)
        .map_err(|e| format!("{e} (build them with scripts/study.sh)"))?;
    if let Some(path) = o.controller.take() {
        let fmu = Fmu::load(&path).map_err(|e| e.to_string())?;
        let mapping = read_mapping(o.mapping.take())?;
        let role = o.role;
        let using = format!(
            "using {} ({}) in place of our {}",
            path.display(),
            fmu.info.model_name,
            role.component()
        );
        fmus.replacement = Some(Replacement { role, fmu, mapping });
        fmus.check_replacement()?;
        // stdout is the answers' channel in batch mode
        if o.batch {
            eprintln!("{using}");
        } else {
            println!("{using}");
        }
    }
    Ok(fmus)
}

/// `--batch`: answers requests on stdin until it closes.
fn serve_batch(fmus: &mut FmuSet, overrides: &[(String, f64)]) -> Result<(), String> {
    if !overrides.is_empty() {
        return Err("with --batch the parameters go in the requests, not --set".into());
    }
    let stdin = std::io::stdin();
    study::batch::serve(fmus, stdin.lock(), std::io::stdout().lock())
        .map_err(|e| format!("--batch: {e}"))
}

/// The whole study: every run, then the files and a summary on stdout.
fn run_all(fmus: &FmuSet, cfg: &StudyConfig, dir: OutDir, start: Instant) -> Result<(), String> {
    let n = cfg.jobs().len();
    println!(
        "study: {n} runs, communication step {} ms, {} threads, output in {}",
        cfg.settings.step * 1e3,
        cfg.threads,
        cfg.out.display()
    );
    let out = study::run_study_in(fmus, cfg, dir, &|line| println!("{line}"))
        .map_err(|e| e.to_string())?;
    for line in study::summary::wrote_lines(&out.written_to, &out.files) {
        println!("{line}");
    }
    if let Some(earlier) = &out.kept_earlier {
        println!(
            "runs failed: the earlier study in {} is left as it was; this one is in {}",
            earlier.display(),
            out.written_to.display()
        );
    }
    println!(
        "total time {:.1} s wall, {:.1} s CPU",
        start.elapsed().as_secs_f64(),
        study::summary::cpu_seconds()
    );
    let rows: Vec<study::table::Row> = out.runs.iter().map(study::table::Row::from_run).collect();
    let t_max = match cfg.settings.end {
        End::Rest(r) => Some(r.t_max),
        End::At(_) => None,
    };
    for line in study::summary::lines(&rows, &out.runs, out.failures.len(), t_max, &out.written_to)
    {
        println!("{line}");
    }
    if !out.failures.is_empty() {
        return Err(format!(
            "{} of {n} runs failed (listed in report.md)",
            out.failures.len()
        ));
    }
    Ok(())
}

fn real_main(leftovers: &Leftovers) -> Result<(), String> {
    let start = Instant::now();
    let mut o = match Command::parse(std::env::args().skip(1))? {
        Command::Help => {
            println!("{USAGE}");
            return Ok(());
        }
        Command::DescribeJson => {
            println!("{}", study::describe::describe_json());
            return Ok(());
        }
        Command::Run(o) => o,
    };
    let mut fmus = load_fmus(&mut o)?;
    study::run::check_settings(
        &o.cfg.settings,
        &fmus.plant.info,
        ["--step", "--t-end", "--t-max"],
    )
    .map_err(|e| e.to_string())?;
    if o.batch {
        return serve_batch(&mut fmus, &o.overrides);
    }
    fmus.set_overrides(o.overrides)
        .map_err(|e| format!("--set {e}"))?;
    let cfg = &o.cfg;
    // every option and value is checked: only now the output folder
    let dir = OutDir::prepare(&cfg.out).map_err(|e| e.to_string())?;
    if let Ok(mut l) = leftovers.lock() {
        l.push(dir.stage().to_path_buf());
    }
    if !o.animate.is_empty() {
        return animate_only(&fmus, cfg, dir, &o.animate);
    }
    run_all(&fmus, cfg, dir, start)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(args: &[&str]) -> Result<Command, String> {
        Command::parse(args.iter().map(|s| s.to_string()))
    }

    fn options(args: &[&str]) -> Options {
        match parse(args) {
            Ok(Command::Run(o)) => *o,
            Ok(_) => panic!("{args:?}: not a run"),
            Err(e) => panic!("{args:?}: {e}"),
        }
    }

    #[test]
    fn defaults_are_the_whole_study_ending_at_rest() {
        let o = options(&[]);
        assert_eq!(o.fmus_dir(), PathBuf::from("fmus"));
        assert_eq!(o.fmi, FmiVersion::V2);
        assert_eq!(o.cfg.out, PathBuf::from("results"));
        assert_eq!(o.cfg.jobs().len(), 40);
        assert!(matches!(o.cfg.settings.end, End::Rest(_)));
        assert!(!o.batch && o.animate.is_empty() && o.overrides.is_empty());
    }

    #[test]
    fn fmi_3_reads_fmus_fmi3_unless_a_folder_is_given() {
        let o = options(&["--fmi", "3"]);
        assert_eq!(
            (o.fmi, o.fmus_dir()),
            (FmiVersion::V3, PathBuf::from("fmus/fmi3"))
        );
        let o = options(&["--fmus", "mine", "--fmi", "3"]);
        assert_eq!(o.fmus_dir(), PathBuf::from("mine"));
        let Err(e) = parse(&["--fmi", "4"]) else {
            panic!("--fmi 4 accepted")
        };
        assert!(e.contains("2 or 3"), "{e}");
    }

    #[test]
    fn options_land_in_the_config() {
        let o = options(&[
            "--scenarios",
            "offset",
            "--cases",
            "abs, under_pitch",
            "--speeds",
            "70",
            "--step",
            "0.0005",
            "--t-end",
            "2",
            "--replaces",
            "suspension",
            "--set",
            "abs.standstill_torque=2500",
        ]);
        assert_eq!(o.cfg.scenarios, [Scenario::Offset]);
        assert_eq!(o.cfg.cases, [Case::Abs, Case::UnderPitch]);
        assert_eq!(o.cfg.speeds_kmh, [70.0]);
        assert_eq!(o.cfg.settings.step, 0.0005);
        assert!(matches!(o.cfg.settings.end, End::At(t) if t == 2.0));
        assert_eq!(o.role, Role::Suspension);
        assert_eq!(o.overrides, [("abs.standstill_torque".to_string(), 2500.0)]);
    }

    #[test]
    fn help_and_describe_answer_before_later_options_are_read() {
        assert!(matches!(parse(&["--help", "--bogus"]), Ok(Command::Help)));
        assert!(matches!(
            parse(&["--describe-json", "--step", "0"]),
            Ok(Command::DescribeJson)
        ));
        assert!(parse(&["--bogus", "--help"]).is_err());
    }

    #[test]
    fn bad_input_is_a_clear_error() {
        let err = |args: &[&str]| match parse(args) {
            Err(e) => e,
            Ok(_) => panic!("{args:?} accepted"),
        };
        assert!(err(&["--step"]).starts_with("--step needs a value\n"));
        assert_eq!(err(&["--step", "0"]), "--step must be > 0");
        assert_eq!(err(&["--step", "NaN"]), "--step must be > 0");
        assert_eq!(
            err(&["--mapping", "m.txt"]),
            "--mapping goes with --controller-fmu"
        );
        assert_eq!(
            err(&["--replaces", "brakes"]),
            "--replaces \"brakes\": abs or suspension"
        );
        assert!(err(&["--frobnicate"]).starts_with("unknown option \"--frobnicate\"\n"));
        assert!(err(&["--animate", "full,abs"]).contains("expected SCENARIO,CASE,SPEED"));
        assert!(err(&["--set", "v0=3"]).contains("component.variable"));
        assert!(err(&["--out", ""]).starts_with("--out is empty"));
        assert!(err(&["--speeds", "70,70"]).contains("\"70\" given twice"));
        assert!(err(&["--cases", "abs,abs"]).contains("given twice"));
        assert!(err(&["--speeds", ""]).contains("not a speed"));
        assert!(err(&["--speeds", "nan"]).contains("not a speed"));
    }
}
