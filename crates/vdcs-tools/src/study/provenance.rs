//! How a study's results were made: the command line, the `--set`
//! overrides, a user's controller FMU, every FMU used (name, GUID, sha256 of
//! the .fmu file), the source commit and the date. One struct, rendered into
//! report.md (`markdown`) and into provenance.csv beside runs.csv (`csv`);
//! other reports (HTML) render the same struct.
//!
//! runs.csv and study.csv keep their columns: readers of them, and the
//! byte-for-byte comparisons of two studies (docs/performance.md), are not
//! disturbed by a date or a path.

use super::run::FmuSet;
use crate::master::Fmu;
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

/// One FMU a study used.
#[derive(Debug, Clone, PartialEq)]
pub struct FmuUsed {
    /// Its place in the study: plant, abs, suspension, or the replaced role
    /// for a user's controller.
    pub role: String,
    pub model_name: String,
    pub guid: String,
    /// sha256 of the .fmu file as read, hex; "unreadable: why" otherwise.
    pub sha256: String,
    pub path: PathBuf,
}

/// A user's controller FMU and what it replaces.
#[derive(Debug, Clone, PartialEq)]
pub struct UserController {
    pub replaces: String,
    pub fmu: FmuUsed,
    /// The coupling it was given (`from -> to` and `set` lines), as parsed.
    pub mapping: Vec<String>,
}

/// Everything report.md and provenance.csv say about how the results were
/// made.
#[derive(Debug, Clone, PartialEq)]
pub struct Provenance {
    /// argv of the process, program first.
    pub command_line: Vec<String>,
    /// `--set` values as (component.variable, value), in the order applied.
    pub overrides: Vec<(String, f64)>,
    pub controller: Option<UserController>,
    /// Every FMU the study loaded, the user's included.
    pub fmus: Vec<FmuUsed>,
    /// `git rev-parse HEAD` of the source tree the program was built from,
    /// with " (uncommitted changes)" when `git status` shows any; "unknown"
    /// without git.
    pub commit: String,
    /// When the study started, UTC, ISO 8601.
    pub date_utc: String,
    /// Name and version of the program (crate version).
    pub tool: String,
}

impl Provenance {
    /// The provenance of a study of `fmus` started now by this process.
    pub fn collect(fmus: &FmuSet) -> Provenance {
        let controller = fmus.replacement.as_ref().map(|r| UserController {
            replaces: r.role.component().to_string(),
            fmu: fmu_used(r.role.component(), &r.fmu),
            mapping: r
                .mapping
                .connections
                .iter()
                .map(|(a, b)| format!("{a} -> {b}"))
                .chain(
                    r.mapping
                        .parameters
                        .iter()
                        .map(|(p, v)| format!("set {p} = {v}")),
                )
                .collect(),
        });
        let replaced = |role: &str| {
            if controller.as_ref().is_some_and(|c| c.replaces == role) {
                format!("{role} (loaded, replaced by the user controller)")
            } else {
                role.to_string()
            }
        };
        let mut used = vec![
            fmu_used(&replaced("plant"), &fmus.plant),
            fmu_used(&replaced("abs"), &fmus.abs),
            fmu_used(&replaced("suspension"), &fmus.suspension),
        ];
        used.extend(controller.iter().map(|c| FmuUsed {
            role: format!("user controller ({})", c.replaces),
            ..c.fmu.clone()
        }));
        Provenance {
            command_line: std::env::args().collect(),
            overrides: fmus.overrides.clone(),
            controller,
            fmus: used,
            commit: source_commit(Path::new(env!("CARGO_MANIFEST_DIR"))),
            date_utc: iso8601_utc(SystemTime::now()),
            tool: format!("{} {}", env!("CARGO_PKG_NAME"), env!("CARGO_PKG_VERSION")),
        }
    }

    /// The command line as one shell-quoted string.
    pub fn command(&self) -> String {
        self.command_line
            .iter()
            .map(|a| shell_quote(a))
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// A "## Provenance" section of report.md.
    pub fn markdown(&self) -> String {
        let mut s = String::from("## Provenance\n\n");
        s.push_str(&format!("- date (UTC): {}\n", self.date_utc));
        s.push_str(&format!("- command: `{}`\n", self.command()));
        s.push_str(&format!("- source commit: {}\n", self.commit));
        s.push_str(&format!("- program: {}\n", self.tool));
        if self.overrides.is_empty() {
            s.push_str("- overrides (`--set`): none\n");
        } else {
            let o: Vec<String> = self
                .overrides
                .iter()
                .map(|(n, v)| format!("`{n}={v}`"))
                .collect();
            s.push_str(&format!("- overrides (`--set`): {}\n", o.join(", ")));
        }
        match &self.controller {
            None => s.push_str("- user controller: none (the project's controllers)\n"),
            Some(c) => {
                s.push_str(&format!(
                    "- user controller: {} ({}) in place of our {}\n",
                    c.fmu.path.display(),
                    c.fmu.model_name,
                    c.replaces
                ));
                for line in &c.mapping {
                    s.push_str(&format!("  - mapping: `{line}`\n"));
                }
            }
        }
        s.push_str("\n| role | model | GUID | sha256 of the .fmu | file |\n| --- | --- | --- | --- | --- |\n");
        for f in &self.fmus {
            s.push_str(&format!(
                "| {} | {} | `{}` | `{}` | {} |\n",
                f.role,
                f.model_name,
                f.guid,
                f.sha256,
                f.path.display()
            ));
        }
        s
    }

    /// The record as `(key, value)` rows, one `fmu` row per FMU as
    /// `role;model;GUID;sha256;path`: what provenance.csv and the HTML page show.
    pub fn rows(&self) -> Vec<(String, String)> {
        let mut rows: Vec<(String, String)> = vec![
            ("date_utc".into(), self.date_utc.clone()),
            ("command".into(), self.command()),
            ("commit".into(), self.commit.clone()),
            ("program".into(), self.tool.clone()),
        ];
        for (n, v) in &self.overrides {
            rows.push(("override".into(), format!("{n}={v}")));
        }
        if let Some(c) = &self.controller {
            rows.push((
                "user_controller".into(),
                format!("{} replaces {}", c.fmu.path.display(), c.replaces),
            ));
            for line in &c.mapping {
                rows.push(("mapping".into(), line.clone()));
            }
        }
        for f in &self.fmus {
            rows.push((
                "fmu".into(),
                format!(
                    "{};{};{};{};{}",
                    f.role,
                    f.model_name,
                    f.guid,
                    f.sha256,
                    f.path.display()
                ),
            ));
        }
        rows
    }

    /// provenance.csv: `key,value` rows (values quoted as CSV needs).
    pub fn csv(&self) -> String {
        let mut s = String::from("key,value\n");
        for (k, v) in self.rows() {
            s.push_str(&format!("{k},{}\n", csv_field(&v)));
        }
        s
    }
}

fn fmu_used(role: &str, fmu: &Fmu) -> FmuUsed {
    FmuUsed {
        role: role.to_string(),
        model_name: fmu.info.model_name.clone(),
        guid: fmu.info.guid.clone(),
        sha256: sha256_file(&fmu.source),
        path: fmu.source.clone(),
    }
}

/// Hex sha256 of a file's bytes.
pub fn sha256_file(path: &Path) -> String {
    match std::fs::read(path) {
        Ok(bytes) => Sha256::digest(&bytes)
            .iter()
            .map(|b| format!("{b:02x}"))
            .collect(),
        Err(e) => format!("unreadable: {e}"),
    }
}

fn git(dir: &Path, args: &[&str]) -> Option<String> {
    let out = std::process::Command::new("git")
        .arg("-C")
        .arg(dir)
        .args(args)
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

/// The commit of the source tree at `dir`, marked when it has uncommitted
/// changes (then the commit alone does not say what ran).
pub fn source_commit(dir: &Path) -> String {
    match git(dir, &["rev-parse", "HEAD"]) {
        None => "unknown (no git repository at the build's source folder)".to_string(),
        Some(head) => match git(dir, &["status", "--porcelain", "--untracked-files=no"]) {
            Some(s) if s.is_empty() => head,
            _ => format!("{head} (uncommitted changes)"),
        },
    }
}

/// `t` as YYYY-MM-DDTHH:MM:SSZ (the civil calendar from days since 1970).
pub fn iso8601_utc(t: SystemTime) -> String {
    let secs = t.duration_since(UNIX_EPOCH).map_or(0, |d| d.as_secs()) as i64;
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    // H. Hinnant's days-to-civil algorithm
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

fn shell_quote(a: &str) -> String {
    if !a.is_empty()
        && a.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_./=:,+@%".contains(c))
    {
        a.to_string()
    } else {
        format!("'{}'", a.replace('\'', "'\\''"))
    }
}

fn csv_field(v: &str) -> String {
    if v.contains([',', '"', '\n']) {
        format!("\"{}\"", v.replace('"', "\"\""))
    } else {
        v.to_string()
    }
}

/// The files and folders a study writes into its output folder. A later
/// study replaces or removes, of these, only the files the earlier one
/// listed in its manifest (study/outdir.rs); anything else in the folder is
/// left and named at the end of report.md as not written by this run.
pub const STUDY_OUTPUTS: &[&str] = &[
    "study.csv",
    "runs.csv",
    "provenance.csv",
    "formulations.csv",
    "report.md",
    "index.html",
    "histories",
    "figures",
    "animations",
    "ssp",
];

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    fn sample() -> Provenance {
        Provenance {
            command_line: vec![
                "study".into(),
                "--set".into(),
                "abs.slip_high=0.25".into(),
                "my dir".into(),
            ],
            overrides: vec![("abs.slip_high".into(), 0.25)],
            controller: None,
            fmus: vec![FmuUsed {
                role: "plant".into(),
                model_name: "CrashPlant".into(),
                guid: "{g}".into(),
                sha256: "ab".into(),
                path: PathBuf::from("fmus/CrashPlant.fmu"),
            }],
            commit: "0123abc".into(),
            date_utc: "2026-12-17T13:00:00Z".into(),
            tool: "vdcs_crash 0.1.0".into(),
        }
    }

    #[test]
    fn dates_are_the_civil_calendar() {
        let at = |s: u64| iso8601_utc(UNIX_EPOCH + Duration::from_secs(s));
        assert_eq!(at(0), "1970-01-01T00:00:00Z");
        // 2000-02-29 12:34:56 (a leap day of a century leap year)
        assert_eq!(at(951_827_696), "2000-02-29T12:34:56Z");
        assert_eq!(at(1_798_761_599), "2026-12-31T23:59:59Z");
    }

    #[test]
    fn report_and_csv_say_the_same() {
        let p = sample();
        let md = p.markdown();
        assert!(
            md.contains("`study --set abs.slip_high=0.25 'my dir'`"),
            "{md}"
        );
        assert!(md.contains("`abs.slip_high=0.25`"));
        assert!(md.contains("| plant | CrashPlant | `{g}` | `ab` | fmus/CrashPlant.fmu |"));
        let csv = p.csv();
        assert!(csv.starts_with("key,value\n"));
        assert!(csv.contains("override,abs.slip_high=0.25\n"));
        assert!(csv.contains("fmu,plant;CrashPlant;{g};ab;fmus/CrashPlant.fmu\n"));
        // every row is one key and one field
        for line in csv.lines() {
            assert!(line.split_once(',').is_some(), "{line}");
        }
    }

    #[test]
    fn csv_fields_are_quoted_when_needed() {
        assert_eq!(csv_field("a,b"), "\"a,b\"");
        assert_eq!(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
        assert_eq!(csv_field("plain"), "plain");
    }

    #[test]
    fn sha256_of_a_known_file() {
        let d = std::env::temp_dir().join(format!("vdcs-prov-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        let f = d.join("abc");
        std::fs::write(&f, b"abc").unwrap();
        assert_eq!(
            sha256_file(&f),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
        assert!(sha256_file(&d.join("missing")).starts_with("unreadable"));
        std::fs::remove_dir_all(&d).unwrap();
    }
}
