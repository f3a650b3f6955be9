//! The study's last lines on the console: what it wrote (counted per
//! folder, not one line per file), the checks counted as report.md counts
//! them (`checks`), the runs that failed or ended at the time limit, and
//! where to look.

use super::checks;
use super::table::Row;
use super::{Case, RunResult};
use std::path::{Path, PathBuf};

/// "wrote" lines: a top-level file by name, a folder by its file count.
pub fn wrote_lines(out: &Path, files: &[PathBuf]) -> Vec<String> {
    let mut top = Vec::new();
    let mut folders: Vec<(PathBuf, usize)> = Vec::new();
    for f in files {
        match f.strip_prefix(out).ok().and_then(|r| r.components().next()) {
            Some(first) if f.parent() != Some(out) => {
                let dir = out.join(first);
                match folders.iter_mut().find(|(d, _)| *d == dir) {
                    Some((_, n)) => *n += 1,
                    None => folders.push((dir, 1)),
                }
            }
            _ => top.push(format!("wrote {}", f.display())),
        }
    }
    top.extend(
        folders
            .into_iter()
            .map(|(d, n)| format!("wrote {n} files under {}", d.display())),
    );
    top
}

/// The summary: runs (failed, ended at the time limit `t_max` of the rest
/// rule; None with a fixed end time, where every run ends there), the
/// checks as report.md counts them, and which page to open.
pub fn lines(
    rows: &[Row],
    runs: &[RunResult],
    failed: usize,
    t_max: Option<f64>,
    out: &Path,
) -> Vec<String> {
    let mut v = Vec::new();
    let limited: Vec<String> = runs
        .iter()
        .filter(|r| !r.came_to_rest)
        .map(|r| r.job().to_string())
        .collect();
    v.push(format!(
        "summary: {} runs, {failed} failed{}",
        runs.len() + failed,
        if failed > 0 {
            " (listed in report.md)"
        } else {
            ""
        }
    ));
    if let (false, Some(t)) = (limited.is_empty(), t_max) {
        let at = format!("{t} s");
        v.push(format!(
            "  {} ended at the time limit ({at}) before the at-rest rule held: {} \
             (their maxima are over: the rule waits for the body's pitch and yaw rates and \
             the deceleration to stay small for 0.2 s; docs/study.md, \"End of a run\")",
            limited.len(),
            limited.join(", ")
        ));
    }
    let ord = checks::orderings(rows);
    let controlled = [Case::Abs, Case::AntiPitch, Case::UnderPitch];
    let counts = [
        ("orderings", {
            let held = ord.iter().filter(|o| o.holds).count();
            (held, ord.len())
        }),
        ("Table 2 free rolling cells", {
            let (m, n) = checks::table2_misses(rows, &[Case::FreeRolling]);
            (n - m.len(), n)
        }),
        ("Table 2 controlled cells", {
            let (m, n) = checks::table2_misses(rows, &controlled);
            (n - m.len(), n)
        }),
        ("controlled pitch acceleration cells", {
            let (m, n) = checks::table2_pitch_acc_misses(rows);
            (n - m.len(), n)
        }),
        ("Table 3 offset free rolling cells", {
            let (m, n) = checks::table3_misses(rows);
            (n - m.len(), n)
        }),
    ];
    let checked: Vec<String> = counts
        .iter()
        .filter(|(_, (_, n))| *n > 0)
        .map(|(what, (ok, n))| format!("{what} {ok} of {n}"))
        .collect();
    if !checked.is_empty() {
        v.push(format!(
            "  checks (as in report.md): {} hold or inside their tolerance",
            checked.join(", ")
        ));
    }
    v.push(format!(
        "  open {} (the report: {})",
        out.join("index.html").display(),
        out.join("report.md").display()
    ));
    v
}

/// CPU seconds (user + system) of this process so far.
pub fn cpu_seconds() -> f64 {
    // SAFETY: getrusage fills the struct it is given.
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    if unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut u) } != 0 {
        return f64::NAN;
    }
    let t = |tv: libc::timeval| tv.tv_sec as f64 + tv.tv_usec as f64 * 1e-6;
    t(u.ru_utime) + t(u.ru_stime)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn files_in_folders_are_counted_and_top_files_named() {
        let out = Path::new("r");
        let files: Vec<PathBuf> = [
            "r/study.csv",
            "r/figures/a.png",
            "r/figures/b.png",
            "r/ssp/x.ssp",
        ]
        .iter()
        .map(PathBuf::from)
        .collect();
        assert_eq!(
            wrote_lines(out, &files),
            [
                "wrote r/study.csv",
                "wrote 2 files under r/figures",
                "wrote 1 files under r/ssp"
            ]
        );
    }

    #[test]
    fn the_summary_says_where_to_look_with_no_runs() {
        let v = lines(&[], &[], 2, Some(6.5), Path::new("r"));
        assert_eq!(v[0], "summary: 2 runs, 2 failed (listed in report.md)");
        assert_eq!(
            v.last().unwrap(),
            "  open r/index.html (the report: r/report.md)"
        );
    }
}
