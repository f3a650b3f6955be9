//! The study's runs as a long-lived engine for sweeps (`study --batch`):
//! one request per line on stdin, one JSON object per line on stdout.
//!
//! A sweep point costs tens of milliseconds in this master; starting a
//! process and unpacking three FMUs costs about as much again, so the
//! sweep (vdcs_crash.sweep, python/) keeps one engine per worker process and
//! feeds it points. A request is an operation and `key=value` tokens
//! separated by spaces; a key with a dot is a parameter override
//! (`plant.mu_o=0.9`, set last on every run of the point, as `--set`):
//!
//! ```text
//! solve scenario=full case=abs speed_kmh=70 step=0.001 zero_first=0 plant.mu_o=0.9
//! run scenario=full case=abs speed_kmh=70 step=0.001 t_max=6.5 v0=19.9 d0=29.1 evaluations=5
//! ```
//!
//! `solve` answers the initial conditions (`v0`, `d0`, `solver_evaluations`,
//! `speed`), `run` the crash run from given ones (`t_end=T` instead of
//! `t_max` ends it at a fixed time) with the study.csv metrics and the
//! impact check; `run` without `v0`/`d0` solves first. Every answer has
//! `ok`; a failed one has `error` instead of values, and the engine goes on
//! with the next line. Floats are written in the shortest form that
//! round-trips, so the sweep's table holds the very bits computed here.
//!
//! Hostile input (issue #23): every input line gets exactly one answer,
//! which starts with its `line` number (1 = the first after the `ready`
//! line) and the request's `id=` if it has one; an empty, non-UTF-8 or
//! over-long (`MAX_REQUEST`) line is answered with an error, a last line
//! without a newline (a request cut off) is answered and never run, a key
//! given twice is refused, error texts are cut at `MAX_ERROR` bytes. The
//! settings are checked against the plant's description
//! (`run::check_settings`) and a request runs under a wall-time limit
//! (`wall_s=`, default `WALL_S`).
//!
//! `serve` keeps a `Memory` between requests: solves by the point without
//! its after-contact parameters (a `solve` or `run` of a point that differs
//! from a solved one only in those is answered from it), and the approach
//! of the last solve with its FMU states, from which a `run` of the same
//! point with the solved `v0`/`d0` continues. Answers are those of a fresh
//! engine to the bit (tests/batch.rs).

use super::cases::{Case, Scenario};
use super::error::RunError;
use super::run::{self, Approach, Deadline, End, FmuSet, Keep, RestRule, RunSpec, Settings};
use super::solve::Solution;
use super::table::{Row, STUDY_COLUMNS};
use super::Job;
use crate::master::FirstInputs;
use std::io::{BufRead, Write};

/// One parsed request line.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    pub op: Op,
    pub scenario: Scenario,
    pub case: Case,
    pub speed_kmh: f64,
    pub settings: Settings,
    /// Initial conditions of a `run` (both or neither), with the solve's
    /// evaluation count to report with them.
    pub given: Option<Solution>,
    pub overrides: Vec<(String, f64)>,
    /// The request's wall-time limit [s] (`wall_s`, default `WALL_S`):
    /// when it expires the point is stopped and answered with an error.
    pub wall_s: f64,
}

/// The default wall-time limit of one request [s]: a study point takes
/// 0.05-1 s, the slowest legal settings of the robustness tests about 10 s.
pub const WALL_S: f64 = 300.0;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Op {
    Solve,
    Run,
}

fn number(key: &str, value: &str) -> Result<f64, String> {
    value
        .parse::<f64>()
        .map_err(|e| format!("{key}={value:?}: {e}"))
}

impl Request {
    /// One request line, or why not. The reason is a `String`: it is all
    /// the answer's `error` field carries back to the client, and no
    /// caller does anything with a malformed line but say so.
    pub fn parse(line: &str) -> Result<Request, String> {
        let mut tokens = line.split_whitespace();
        let op = match tokens.next() {
            Some("solve") => Op::Solve,
            Some("run") => Op::Run,
            other => {
                let op = other.unwrap_or("");
                return Err(format!("unknown operation {op:?}: solve or run"));
            }
        };
        let mut r = Request {
            op,
            scenario: Scenario::Full,
            case: Case::Abs,
            speed_kmh: f64::NAN,
            settings: Settings::default(),
            given: None,
            overrides: Vec::new(),
            wall_s: WALL_S,
        };
        let mut rest = RestRule::default();
        let (mut t_end, mut v0, mut d0, mut evaluations) = (None, None, None, 0);
        let mut seen = std::collections::HashSet::new();
        for token in tokens {
            let (key, value) = token
                .split_once('=')
                .ok_or_else(|| format!("{token:?}: expected key=value"))?;
            if !seen.insert(key) {
                return Err(format!("{key:?} given twice: each key once"));
            }
            match key {
                "id" => {} // echoed by `serve`
                "scenario" => r.scenario = Scenario::parse(value).map_err(|e| e.to_string())?,
                "case" => r.case = Case::parse(value).map_err(|e| e.to_string())?,
                "speed_kmh" => r.speed_kmh = number(key, value)?,
                "step" => r.settings.step = number(key, value)?,
                "t_max" => rest.t_max = number(key, value)?,
                "t_end" => t_end = Some(number(key, value)?),
                "zero_first" => {
                    r.settings.first_inputs = match value {
                        "0" => FirstInputs::Outputs,
                        "1" => FirstInputs::Zero,
                        _ => return Err(format!("zero_first={value:?}: 0 or 1")),
                    }
                }
                "wall_s" => r.wall_s = number(key, value)?,
                "v0" => v0 = Some(number(key, value)?),
                "d0" => d0 = Some(number(key, value)?),
                "evaluations" => {
                    evaluations = value
                        .parse()
                        .map_err(|e| format!("evaluations={value:?}: {e}"))?
                }
                _ if key.contains('.') => r.overrides.push((key.to_string(), number(key, value)?)),
                _ => return Err(format!("unknown key {key:?}")),
            }
        }
        r.settings.end = t_end.map_or(End::Rest(rest), End::At);
        if r.speed_kmh.is_nan() || r.speed_kmh <= 0.0 {
            return Err("speed_kmh must be given and > 0".into());
        }
        if r.settings.step.is_nan() || r.settings.step <= 0.0 {
            return Err("step must be > 0".into());
        }
        if !(r.wall_s.is_finite() && r.wall_s > 0.0) {
            return Err(format!("wall_s={}: a wall-time limit > 0 s", r.wall_s));
        }
        r.given = match (v0, d0) {
            (Some(v0), Some(d0)) => Some(Solution {
                v0,
                d0,
                speed: f64::NAN,
                evaluations,
            }),
            (None, None) => None,
            _ => return Err("v0 and d0 go together".into()),
        };
        Ok(r)
    }
}

/// A flat JSON object written field by field.
struct Json(String);

impl Json {
    fn new() -> Json {
        Json(String::from("{"))
    }

    fn key(&mut self, k: &str) {
        if self.0.len() > 1 {
            self.0.push(',');
        }
        self.0.push_str(&quote(k));
        self.0.push(':');
    }

    fn num(mut self, k: &str, x: f64) -> Json {
        self.key(k);
        // Python's json reads NaN and Infinity; `{:e}` is the shortest
        // round-tripping form and always reads back as a float.
        let text = match x {
            _ if x.is_nan() => "NaN".to_string(),
            _ if x == f64::INFINITY => "Infinity".to_string(),
            _ if x == f64::NEG_INFINITY => "-Infinity".to_string(),
            _ => format!("{x:e}"),
        };
        self.0.push_str(&text);
        self
    }

    fn int(mut self, k: &str, n: usize) -> Json {
        self.key(k);
        self.0.push_str(&n.to_string());
        self
    }

    fn bool(mut self, k: &str, b: bool) -> Json {
        self.key(k);
        self.0.push_str(if b { "true" } else { "false" });
        self
    }

    fn str(mut self, k: &str, s: &str) -> Json {
        self.key(k);
        self.0.push_str(&quote(s));
        self
    }

    fn end(mut self) -> String {
        self.0.push('}');
        self.0
    }
}

fn quote(s: &str) -> String {
    let mut out = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => out.push_str(&format!("\\u{:04x}", c as u32)),
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn solution_json(s: &Solution) -> Json {
    Json::new()
        .bool("ok", true)
        .num("v0", s.v0)
        .num("d0", s.d0)
        .int("solver_evaluations", s.evaluations)
        .num("speed", s.speed)
}

/// What the engine keeps between requests: the initial-speed solves by
/// what they depend on (the point without its after-contact parameters,
/// as the plant declares them: `study --describe-json`), so that points
/// differing only in those share one solve; and the approach of the last
/// solve with its FMU states, from which a `run` of the same point with the
/// solved `v0`/`d0` continues instead of simulating the approach again.
/// Either way the answer is the one computed from scratch, to the bit.
#[derive(Default)]
pub struct Memory {
    solves: Vec<(String, Solution)>,
    approach: Option<Kept>,
}

/// The approach of a solve with its FMU states: for the point whose
/// approach-only key is `key`, run with the after-contact overrides
/// `tuned` (a run of another value of those continues from it, retuned).
struct Kept {
    key: String,
    tuned: Vec<(String, f64)>,
    approach: Approach,
}

/// Solves kept by a `Memory` (the oldest go first).
const KEPT_SOLVES: usize = 256;

impl Memory {
    fn solved(&self, key: &str) -> Option<Solution> {
        self.solves.iter().find(|(k, _)| k == key).map(|(_, s)| *s)
    }

    fn remember(&mut self, key: String, s: Solution) {
        if self.solves.len() >= KEPT_SOLVES {
            self.solves.remove(0);
        }
        self.solves.push((key, s));
    }
}

/// Whether `component.variable` acts only after contact: a parameter the
/// FMU library flags so (spec::Acts), of an FMU with that library's model
/// identifier.
fn after_contact(fmus: &FmuSet, name: &str) -> bool {
    static FLAGGED: std::sync::OnceLock<Vec<(String, String)>> = std::sync::OnceLock::new();
    let flagged = FLAGGED.get_or_init(|| {
        vdcs_crash::models::parameters()
            .into_iter()
            .filter(|p| p.acts == vdcs_crash::spec::Acts::AfterContact)
            .map(|p| (p.fmu, p.name))
            .collect()
    });
    let Some((component, variable)) = name.split_once('.') else {
        return false;
    };
    let fmu = match component {
        super::signals::PLANT => &fmus.plant,
        super::signals::ABS => &fmus.abs,
        super::signals::SUSPENSION => &fmus.suspension,
        _ => return false,
    };
    let replaced = fmus
        .replacement
        .as_ref()
        .is_some_and(|r| r.role.component() == component);
    !replaced
        && flagged
            .iter()
            .any(|(f, v)| *f == fmu.info.model_identifier && v == variable)
}

/// What the runs of a request depend on up to first contact (`approach`
/// false: everything but the end of the run), as text.
fn point_key(fmus: &FmuSet, r: &Request, approach_only: bool) -> String {
    let overrides: Vec<String> = r
        .overrides
        .iter()
        .filter(|(n, _)| !(approach_only && after_contact(fmus, n)))
        .map(|(n, x)| format!("{n}={:x}", x.to_bits()))
        .collect();
    format!(
        "{:?} {:?} {:x} {:x} {:?} {}",
        r.scenario,
        r.case,
        r.speed_kmh.to_bits(),
        r.settings.step.to_bits(),
        r.settings.first_inputs,
        overrides.join(" ")
    )
}

/// The answer to one request (never a panic: a run that panics is a
/// failed request), remembering nothing.
pub fn answer(fmus: &mut FmuSet, line: &str) -> String {
    answer_with(fmus, &mut Memory::default(), line)
}

/// The answer to one request, with what earlier ones left in `memory`.
pub fn answer_with(fmus: &mut FmuSet, memory: &mut Memory, line: &str) -> String {
    let mut r = match Request::parse(line) {
        Ok(r) => r,
        Err(e) => return error_json(&e),
    };
    if let Err(e) = run::check_settings(&r.settings, &fmus.plant.info, ["step", "t_end", "t_max"]) {
        return error_json(&e.to_string());
    }
    r.settings.deadline = Some(Deadline::after(r.wall_s));
    if let Err(e) = fmus.set_overrides(r.overrides.clone()) {
        return error_json(&e.to_string());
    }
    let fmus = &*fmus;
    let result =
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| execute(fmus, memory, &r)));
    match result {
        Ok(Ok(json)) => json,
        Ok(Err(e)) => error_json(&e.to_string()),
        Err(_) => {
            // whatever the panic left half done is not reused
            *memory = Memory::default();
            error_json("the engine panicked on this request")
        }
    }
}

/// The solve of request `r`: remembered, or computed (and remembered, with
/// its approach).
fn solve(fmus: &FmuSet, memory: &mut Memory, r: &Request) -> Result<Solution, RunError> {
    let shared = point_key(fmus, r, true);
    if let Some(s) = memory.solved(&shared) {
        return Ok(s);
    }
    let spec = RunSpec::new(fmus, Job::new(r.scenario, r.case, r.speed_kmh), &r.settings);
    memory.approach = None;
    let (s, a) = run::solve_case_keeping(&spec, None, Keep::States)?;
    memory.remember(shared.clone(), s);
    if a.has_states() {
        memory.approach = Some(Kept {
            key: shared,
            tuned: after_contact_overrides(fmus, r),
            approach: a,
        });
    }
    Ok(s)
}

/// The overrides of `r` that act only after contact.
fn after_contact_overrides(fmus: &FmuSet, r: &Request) -> Vec<(String, f64)> {
    r.overrides
        .iter()
        .filter(|(n, _)| after_contact(fmus, n))
        .cloned()
        .collect()
}

/// The after-contact parameters to set on an approach run with `kept` for
/// a run with `wanted`: each that differs, to its wanted value or, if
/// `wanted` does not override it, back to its start value. None if a start
/// value is unknown (the run then starts from t = 0).
fn retuning(
    fmus: &FmuSet,
    kept: &[(String, f64)],
    wanted: &[(String, f64)],
) -> Option<Vec<(String, f64)>> {
    let value_in = |list: &[(String, f64)], name: &str| {
        list.iter().rev().find(|(n, _)| n == name).map(|(_, x)| *x)
    };
    let mut names: Vec<&String> = Vec::new();
    for (n, _) in wanted.iter().chain(kept) {
        if !names.contains(&n) {
            names.push(n);
        }
    }
    let mut changes = Vec::new();
    for name in names {
        let start = || start_value(fmus, name);
        let now = value_in(kept, name).or_else(start)?;
        let then = value_in(wanted, name).or_else(start)?;
        if now.to_bits() != then.to_bits() {
            changes.push((name.clone(), then));
        }
    }
    Some(changes)
}

/// The start value of the plant parameter `plant.variable`.
fn start_value(fmus: &FmuSet, name: &str) -> Option<f64> {
    let (_, variable) = name.split_once('.')?;
    fmus.plant.info.variable(variable)?.start_number()
}

/// The crash run of `r` from the initial conditions `s`: continued from the
/// remembered approach when it is this point's with these conditions.
fn crash(
    fmus: &FmuSet,
    memory: &mut Memory,
    r: &Request,
    s: Solution,
) -> Result<run::RunResult, RunError> {
    let spec = RunSpec::new(fmus, Job::new(r.scenario, r.case, r.speed_kmh), &r.settings);
    let key = point_key(fmus, r, true);
    let same = |a: &Approach| {
        let (v0, d0) = a.initial();
        (v0.to_bits(), d0.to_bits()) == (s.v0.to_bits(), s.d0.to_bits())
    };
    let restored = match &mut memory.approach {
        Some(k) if k.key == key && same(&k.approach) => {
            let wanted = after_contact_overrides(fmus, r);
            match retuning(fmus, &k.tuned, &wanted) {
                Some(changes) => {
                    let run = k.approach.crash_again(&spec, s, &changes);
                    // the states saved before the contact still hold the
                    // kept values; the FMUs now hold the wanted ones
                    k.tuned = wanted;
                    run
                }
                None => None,
            }
        }
        _ => None,
    };
    let run = match restored {
        Some(Ok(r)) => r,
        Some(Err(e)) => {
            // what a failed continuation left in the FMUs is not reused
            memory.approach = None;
            return Err(e);
        }
        None => run::crash_run(&spec, s)?,
    };
    run::check_impact(&run)?;
    Ok(run)
}

fn execute(fmus: &FmuSet, memory: &mut Memory, r: &Request) -> Result<String, RunError> {
    if r.op == Op::Solve {
        let s = solve(fmus, memory, r)?;
        return Ok(solution_json(&s).end());
    }
    let s = match r.given {
        Some(s) => s,
        None => solve(fmus, memory, r)?,
    };
    let run = crash(fmus, memory, r, s)?;
    let row = Row::from_run(&run);
    let mut json = solution_json(&run.solution);
    for (name, value) in STUDY_COLUMNS[3..].iter().zip(row.values) {
        json = json.num(name, value);
    }
    Ok(json
        .num("impact_time", run.impact_time)
        .num("impact_speed", run.impact_speed)
        .num("end_time", run.end_time)
        .bool("came_to_rest", run.came_to_rest)
        .end())
}

/// The longest error text an answer carries: a message quoting a huge
/// token is cut, so an answer stays small whatever the request.
pub const MAX_ERROR: usize = 1000;

fn error_json(e: &str) -> String {
    let e = if e.len() > MAX_ERROR {
        let mut cut = MAX_ERROR;
        while !e.is_char_boundary(cut) {
            cut -= 1;
        }
        format!("{}... ({} bytes)", &e[..cut], e.len())
    } else {
        e.to_string()
    };
    Json::new().bool("ok", false).str("error", &e).end()
}

/// The longest request line read [bytes]; a longer one is answered with an
/// error without being kept in memory.
pub const MAX_REQUEST: usize = 64 * 1024;

/// One line of input as `serve` reads it.
#[derive(Debug, PartialEq)]
enum Line {
    /// Ended by a newline (without it).
    Complete(Vec<u8>),
    /// Longer than MAX_REQUEST (its length); read to its end and dropped.
    TooLong(usize),
    /// The input ended inside the line: a request cut off, never run.
    CutOff,
    Eof,
}

fn read_line(input: &mut impl BufRead) -> std::io::Result<Line> {
    let mut buf = Vec::new();
    let mut len = 0usize;
    loop {
        let avail = input.fill_buf()?;
        if avail.is_empty() {
            return Ok(if len == 0 { Line::Eof } else { Line::CutOff });
        }
        let (part, used, done) = match avail.iter().position(|&b| b == b'\n') {
            Some(i) => (&avail[..i], i + 1, true),
            None => (avail, avail.len(), false),
        };
        len += part.len();
        if buf.len() <= MAX_REQUEST {
            let room = MAX_REQUEST + 1 - buf.len();
            buf.extend_from_slice(&part[..part.len().min(room)]);
        }
        input.consume(used);
        if done {
            return Ok(if len > MAX_REQUEST {
                Line::TooLong(len)
            } else {
                Line::Complete(buf)
            });
        }
    }
}

/// The `id=` of a request, if it has one of the characters an id may have
/// (letters, digits, `_.:-`, at most 100): echoed in its answer.
fn request_id(line: &str) -> Option<&str> {
    line.split_whitespace()
        .find_map(|t| t.strip_prefix("id="))
        .filter(|id| {
            !id.is_empty()
                && id.len() <= 100
                && id
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || "_.:-".contains(c))
        })
}

/// The answer to input line `n` (1 = the first line after `ready`): every
/// line gets one, with `line` and the request's `id`; only a complete,
/// newline-terminated UTF-8 request is executed.
fn answer_line(fmus: &mut FmuSet, memory: &mut Memory, n: usize, line: &Line) -> String {
    let (body, id) = match line {
        Line::Complete(bytes) => match std::str::from_utf8(bytes) {
            Err(e) => (
                error_json(&format!(
                    "request line {n} is not UTF-8 (byte {}): not run",
                    e.valid_up_to()
                )),
                None,
            ),
            Ok(text) => {
                let text = text.strip_suffix('\r').unwrap_or(text);
                if text.trim().is_empty() {
                    (error_json(&format!("request line {n} is empty")), None)
                } else {
                    (
                        answer_with(fmus, memory, text),
                        request_id(text).map(str::to_string),
                    )
                }
            }
        },
        Line::TooLong(len) => (
            error_json(&format!(
                "request line {n} is {len} bytes, longer than {MAX_REQUEST}: not run"
            )),
            None,
        ),
        Line::CutOff => (
            error_json(&format!(
                "request line {n} was cut off by the end of the input (no newline): not run"
            )),
            None,
        ),
        Line::Eof => unreachable!("no answer at the end of the input"),
    };
    let mut head = Json::new().int("line", n);
    if let Some(id) = id {
        head = head.str("id", &id);
    }
    // splice `"line":n,"id":..` in front of the answer's own fields
    let head = head.0;
    format!("{head},{}", &body[1..])
}

/// Serve requests until stdin closes. The first line out says the FMUs
/// are loaded (with this process's id, so a client can tell that one
/// engine served all its points); each answer is flushed at once.
pub fn serve(
    fmus: &mut FmuSet,
    input: impl BufRead,
    mut output: impl Write,
) -> std::io::Result<()> {
    let ready = Json::new()
        .bool("ok", true)
        .bool("ready", true)
        .int("pid", std::process::id() as usize)
        .end();
    writeln!(output, "{ready}")?;
    output.flush()?;
    let mut input = input;
    let mut memory = Memory::default();
    for n in 1.. {
        let line = read_line(&mut input)?;
        if line == Line::Eof {
            break;
        }
        writeln!(output, "{}", answer_line(fmus, &mut memory, n, &line))?;
        output.flush()?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_run_request_with_overrides_and_given_conditions() {
        let r = Request::parse(
            "run scenario=offset case=under_pitch speed_kmh=55 step=5e-4 t_max=4 v0=16.5 d0=24.25 \
             evaluations=7 plant.mu_o=0.9 suspension.target_pitch=-0.05",
        )
        .unwrap();
        assert_eq!(r.op, Op::Run);
        assert_eq!(
            (r.scenario, r.case, r.speed_kmh),
            (Scenario::Offset, Case::UnderPitch, 55.0)
        );
        assert_eq!(r.settings.step, 5e-4);
        match r.settings.end {
            End::Rest(rule) => assert_eq!(rule.t_max, 4.0),
            End::At(_) => panic!("the rest rule was asked for"),
        }
        let s = r.given.unwrap();
        assert_eq!((s.v0, s.d0, s.evaluations), (16.5, 24.25, 7));
        assert_eq!(
            r.overrides,
            vec![
                ("plant.mu_o".to_string(), 0.9),
                ("suspension.target_pitch".to_string(), -0.05)
            ]
        );
    }

    #[test]
    fn a_solve_request_with_a_fixed_end_and_zero_first_inputs() {
        let r = Request::parse("solve case=abs speed_kmh=70 t_end=3 zero_first=1").unwrap();
        assert_eq!(r.op, Op::Solve);
        assert_eq!(r.settings.end, End::At(3.0));
        assert_eq!(r.settings.first_inputs, FirstInputs::Zero);
        assert_eq!(r.settings.step, 1e-3);
        assert!(r.given.is_none());
    }

    #[test]
    fn bad_requests_say_what_is_wrong() {
        let err = |line: &str| Request::parse(line).unwrap_err();
        assert!(err("fly speed_kmh=70").contains("unknown operation"));
        assert!(err("").contains("unknown operation"));
        assert!(err("run case=abs").contains("speed_kmh"));
        assert!(err("run speed_kmh=-3").contains("speed_kmh"));
        assert!(err("run speed_kmh=70 step=0").contains("step"));
        assert!(err("run speed_kmh=70 v0=20").contains("together"));
        assert!(err("run speed_kmh=70 colour=red").contains("unknown key"));
        assert!(err("run speed_kmh=70 plant.mu_o=abc").contains("plant.mu_o"));
        assert!(err("run speed_kmh=70 case=flying").contains("flying"));
        assert!(err("run speed_kmh 70").contains("key=value"));
        assert!(err("run speed_kmh=70 zero_first=yes").contains("zero_first"));
        assert!(err("run speed_kmh=70 wall_s=0").contains("wall_s"));
        assert!(err("run speed_kmh=70 speed_kmh=80").contains("\"speed_kmh\" given twice"));
        assert!(err("run speed_kmh=70 plant.mu_o=1 plant.mu_o=2").contains("given twice"));
        assert!(err("run speed_kmh=70 wall_s=inf").contains("wall_s"));
    }

    #[test]
    fn lines_are_read_whole_bounded_and_only_when_newline_terminated() {
        let mut input = std::io::Cursor::new(b"a b\r\n\nxyz".to_vec());
        assert_eq!(
            read_line(&mut input).unwrap(),
            Line::Complete(b"a b\r".to_vec())
        );
        assert_eq!(read_line(&mut input).unwrap(), Line::Complete(Vec::new()));
        assert_eq!(read_line(&mut input).unwrap(), Line::CutOff);
        assert_eq!(read_line(&mut input).unwrap(), Line::Eof);
        let mut long = vec![b'x'; 3 * MAX_REQUEST];
        long.extend_from_slice(b"\nnext\n");
        let mut input = std::io::BufReader::with_capacity(1000, std::io::Cursor::new(long));
        assert_eq!(
            read_line(&mut input).unwrap(),
            Line::TooLong(3 * MAX_REQUEST)
        );
        assert_eq!(
            read_line(&mut input).unwrap(),
            Line::Complete(b"next".to_vec())
        );
    }

    #[test]
    fn ids_are_echoed_only_when_plain() {
        assert_eq!(request_id("run id=p-17 speed_kmh=70"), Some("p-17"));
        assert_eq!(request_id("run id=\"x\" speed_kmh=70"), None);
        assert_eq!(request_id("run speed_kmh=70"), None);
    }

    #[test]
    fn long_errors_are_cut() {
        let e = error_json(&"x".repeat(10 * MAX_ERROR));
        assert!(
            e.len() < MAX_ERROR + 100 && e.contains("(10000 bytes)"),
            "{e}"
        );
    }

    #[test]
    fn json_floats_round_trip_and_strings_are_escaped() {
        let x = 0.1 + 0.2;
        let text = Json::new()
            .num("x", x)
            .num("n", f64::NAN)
            .num("i", f64::NEG_INFINITY)
            .int("k", 3)
            .str("e", "a \"b\"\\\n")
            .end();
        assert_eq!(
            text,
            "{\"x\":3.0000000000000004e-1,\"n\":NaN,\"i\":-Infinity,\"k\":3,\"e\":\"a \\\"b\\\"\\\\\\u000a\"}"
        );
        let back: f64 = "3.0000000000000004e-1".parse().unwrap();
        assert_eq!(back.to_bits(), x.to_bits());
    }
}
