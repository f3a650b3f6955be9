//! The study's output folder (`--out`): the study never deletes or
//! overwrites a file it did not write, and a study that fails or is
//! interrupted leaves the previous one intact.
//!
//! - Every study writes `study-manifest.txt` into the folder: the relative
//!   path of every file it wrote. A later study replaces or removes those
//!   files and nothing else; a file of ours whose path exists in the folder
//!   but is not in the manifest (the user's `index.html`, a `report.md` of
//!   someone else) is refused with one line before any run.
//! - The new study is written into a staging folder beside the target
//!   (`.<name>.study-<pid>-<n>`, same file system) and moved in, file by
//!   file with `rename`, only when it is complete; the manifest is written
//!   first with the old and the new files, so an interruption during the
//!   swap leaves a manifest that still covers everything a study wrote.
//! - A staging folder left by a killed study (its marker names a process
//!   that no longer runs) is removed by the next study in the same parent.
//! - A folder written before manifests existed (a `provenance.csv` of ours
//!   and no manifest) counts as a study's: its files at the names the study
//!   writes are replaced, anything else is left.

use super::provenance::STUDY_OUTPUTS;
use std::collections::BTreeSet;
use std::path::{Component, Path, PathBuf};

/// The manifest's file name inside the output folder.
pub const MANIFEST: &str = "study-manifest.txt";
const MANIFEST_HEADER: &str = "# vdcs study manifest 1: the files a study wrote in this folder; \
a later study replaces or removes these and nothing else";
/// The marker inside a staging folder: the pid of the study that made it.
const STAGING_MARK: &str = ".vdcs-study-staging";

/// Why an output folder cannot be used, or a swap did not happen.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct OutDirError(pub String);

fn err(s: impl Into<String>) -> OutDirError {
    OutDirError(s.into())
}

fn io(p: &Path, e: std::io::Error) -> OutDirError {
    err(format!("{}: {e}", p.display()))
}

/// The output folder of one study: the target, what an earlier study wrote
/// there, and the staging folder the new outputs go to first.
#[derive(Debug)]
pub struct OutDir {
    target: PathBuf,
    /// As the user gave it (for messages and the returned paths).
    shown: PathBuf,
    staging: PathBuf,
    /// Files of an earlier study, relative, `/`-separated.
    owned: BTreeSet<String>,
    /// Set once the staging folder was moved in or must be kept.
    done: bool,
}

/// Refuse an empty `--out` (an unset `$OUT`): it would mean the current
/// folder.
pub fn check_out_arg(out: &Path) -> Result<(), OutDirError> {
    if out.as_os_str().is_empty() || out.to_string_lossy().trim().is_empty() {
        return Err(err(
            "--out is empty (an unset variable?): name the output folder, e.g. --out results",
        ));
    }
    Ok(())
}

/// A manifest entry we accept: relative, plain components, under one of the
/// study's outputs.
fn valid_entry(rel: &str) -> bool {
    let p = Path::new(rel);
    let plain = p.components().all(|c| matches!(c, Component::Normal(_)));
    let top = rel.split('/').next().unwrap_or("");
    plain && !rel.is_empty() && STUDY_OUTPUTS.contains(&top)
}

/// The files an earlier study wrote in `dir`: its manifest, or for a
/// folder of a study from before manifests, the files at the study's
/// names. Refuses a manifest that is not ours.
pub fn owned_files(dir: &Path) -> Result<BTreeSet<String>, OutDirError> {
    let m = dir.join(MANIFEST);
    match std::fs::symlink_metadata(&m) {
        Ok(md) if md.is_file() => {
            let text = std::fs::read_to_string(&m).map_err(|e| io(&m, e))?;
            let mut lines = text.lines();
            if lines.next() != Some(MANIFEST_HEADER) {
                return Err(err(format!(
                    "{} is not a study manifest: move it away or choose another --out",
                    m.display()
                )));
            }
            Ok(lines
                .map(str::trim)
                .filter(|l| valid_entry(l))
                .map(str::to_string)
                .collect())
        }
        Ok(_) => Err(err(format!(
            "{} exists and is not a regular file: move it away or choose another --out",
            m.display()
        ))),
        Err(_) => Ok(legacy_owned(dir)),
    }
}

/// Whether `name` (in `folder`) is one of the names a study writes.
fn legacy_name(folder: &str, name: &str) -> bool {
    let run = name.starts_with("full_") || name.starts_with("offset_");
    match folder {
        "histories" => run && name.ends_with("kmh.csv"),
        "figures" => run && name.ends_with(".png"),
        "animations" => run && name.ends_with("kmh.svg"),
        "ssp" => super::Case::ALL
            .iter()
            .any(|c| name == format!("{}.ssp", c.name())),
        _ => false,
    }
}

/// A study folder from before manifests: recognised by its provenance.csv.
fn legacy_owned(dir: &Path) -> BTreeSet<String> {
    let mut owned = BTreeSet::new();
    let prov = std::fs::read_to_string(dir.join("provenance.csv")).unwrap_or_default();
    if !prov.starts_with("key,value\ndate_utc,") {
        return owned;
    }
    for name in STUDY_OUTPUTS {
        let p = dir.join(name);
        if p.is_file() {
            owned.insert(name.to_string());
        } else if p.is_dir() {
            for e in std::fs::read_dir(&p).into_iter().flatten().flatten() {
                let n = e.file_name().to_string_lossy().into_owned();
                if e.path().is_file() && legacy_name(name, &n) {
                    owned.insert(format!("{name}/{n}"));
                }
            }
        }
    }
    owned
}

fn pid_alive(pid: i32) -> bool {
    if pid <= 0 {
        return false;
    }
    // SAFETY: kill with signal 0 only checks whether the process exists.
    let r = unsafe { libc::kill(pid, 0) };
    r == 0 || std::io::Error::last_os_error().raw_os_error() == Some(libc::EPERM)
}

/// Remove staging folders of `name` in `parent` whose study no longer runs
/// (killed before its swap). Only folders with our marker are touched.
fn remove_stale_staging(parent: &Path, name: &str) {
    let prefix = format!(".{name}.study-");
    for e in std::fs::read_dir(parent).into_iter().flatten().flatten() {
        let n = e.file_name().to_string_lossy().into_owned();
        if !n.starts_with(&prefix) {
            continue;
        }
        let mark = e.path().join(STAGING_MARK);
        let Ok(text) = std::fs::read_to_string(&mark) else {
            continue;
        };
        let pid = text.trim().parse::<i32>().unwrap_or(0);
        if !pid_alive(pid) {
            let _ = std::fs::remove_dir_all(e.path());
        }
    }
}

/// Files below `dir`, relative and `/`-separated (bounded depth: the study
/// writes two levels).
fn files_below(dir: &Path, rel: &str, depth: usize, out: &mut Vec<String>) {
    for e in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let n = e.file_name().to_string_lossy().into_owned();
        let r = if rel.is_empty() {
            n
        } else {
            format!("{rel}/{n}")
        };
        match e.file_type() {
            Ok(t) if t.is_dir() && depth > 0 => files_below(&e.path(), &r, depth - 1, out),
            _ => out.push(r),
        }
    }
}

impl OutDir {
    /// Check `out` and make the staging folder beside it; refuses, with
    /// one line, a folder the study must not write into. Creates `out`
    /// (empty) when it does not exist.
    pub fn prepare(out: &Path) -> Result<OutDir, OutDirError> {
        check_out_arg(out)?;
        match std::fs::metadata(out) {
            Ok(md) if !md.is_dir() => {
                return Err(err(format!(
                    "--out {}: exists and is not a folder",
                    out.display()
                )))
            }
            Ok(_) => {}
            Err(_) => std::fs::create_dir_all(out).map_err(|e| io(out, e))?,
        }
        let target = std::fs::canonicalize(out).map_err(|e| io(out, e))?;
        let (Some(parent), Some(name)) = (target.parent(), target.file_name()) else {
            return Err(err(format!(
                "--out {}: the study needs a folder with a parent to stage its outputs in",
                out.display()
            )));
        };
        let owned = owned_files(&target)?;
        for name in STUDY_OUTPUTS {
            let p = target.join(name);
            let Ok(md) = std::fs::symlink_metadata(&p) else {
                continue;
            };
            let is_folder = !name.contains('.');
            if is_folder && !md.is_dir() {
                return Err(err(format!(
                    "{} exists and is not a folder: move it away or choose another --out",
                    p.display()
                )));
            }
            if !is_folder && (!md.is_file() || !owned.contains(*name)) {
                return Err(err(format!(
                    "{} exists and was not written by a study (no {MANIFEST} lists it): \
                     move it away or choose another --out",
                    p.display()
                )));
            }
        }
        let name = name.to_string_lossy().into_owned();
        remove_stale_staging(parent, &name);
        let pid = std::process::id();
        let mut n = 0u32;
        let staging = loop {
            let s = parent.join(format!(".{name}.study-{pid}-{n}"));
            match std::fs::create_dir(&s) {
                Ok(()) => break s,
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists && n < 1000 => n += 1,
                Err(e) => return Err(io(&s, e)),
            }
        };
        let mark = staging.join(STAGING_MARK);
        std::fs::write(&mark, pid.to_string()).map_err(|e| io(&mark, e))?;
        Ok(OutDir {
            target,
            shown: out.to_path_buf(),
            staging,
            owned,
            done: false,
        })
    }

    /// Where the study writes its outputs until `commit`.
    pub fn stage(&self) -> &Path {
        &self.staging
    }

    /// The folder as the user named it.
    pub fn shown(&self) -> &Path {
        &self.shown
    }

    /// Whether an earlier study's files are in the target.
    pub fn has_earlier_study(&self) -> bool {
        !self.owned.is_empty()
    }

    /// What is in the target and no study wrote: top-level names, and
    /// `folder/file` inside the study's folders. report.md lists them.
    pub fn foreign(&self) -> Vec<String> {
        let mut all = Vec::new();
        files_below(&self.target, "", 1, &mut all);
        let mut v: Vec<String> = all
            .into_iter()
            .filter(|r| r != MANIFEST && !self.owned.contains(r))
            .map(|r| match r.split_once('/') {
                Some((top, _)) if !STUDY_OUTPUTS.contains(&top) => top.to_string(),
                _ => r,
            })
            .collect();
        v.sort();
        v.dedup();
        v
    }

    /// The relative name of a staged file.
    fn relative(&self, f: &Path) -> Result<String, OutDirError> {
        let r = f
            .strip_prefix(&self.staging)
            .map_err(|_| err(format!("{} is not in the staging folder", f.display())))?;
        let s = r.to_string_lossy().replace('\\', "/");
        if !valid_entry(&s) {
            return Err(err(format!("{s}: not one of the study's outputs")));
        }
        Ok(s)
    }

    fn write_manifest(&self, files: &BTreeSet<String>) -> Result<(), OutDirError> {
        let mut text = String::from(MANIFEST_HEADER);
        text.push('\n');
        for f in files {
            text.push_str(f);
            text.push('\n');
        }
        let tmp = self
            .target
            .join(format!(".{MANIFEST}.{}", std::process::id()));
        std::fs::write(&tmp, text).map_err(|e| io(&tmp, e))?;
        let m = self.target.join(MANIFEST);
        std::fs::rename(&tmp, &m).map_err(|e| io(&m, e))
    }

    /// Move the staged `files` into the target. With `replace`, the files
    /// of the earlier study that this one did not write again are removed
    /// (a whole study); without, they stay (`--animate` adds to a folder).
    /// Refuses, before moving anything, a file that would overwrite one no
    /// study wrote; the staged outputs are then kept and named.
    /// Returns the files at their place in the target, as the user named it.
    pub fn commit(mut self, files: &[PathBuf], replace: bool) -> Result<Vec<PathBuf>, OutDirError> {
        let rel: Vec<String> = files
            .iter()
            .map(|f| self.relative(f))
            .collect::<Result<_, _>>()?;
        for r in &rel {
            let t = self.target.join(r);
            if let Ok(md) = std::fs::symlink_metadata(&t) {
                if !md.is_file() || !self.owned.contains(r) {
                    self.done = true;
                    return Err(err(format!(
                        "{} exists and was not written by a study: nothing was replaced; \
                         this study's outputs are in {}",
                        t.display(),
                        self.staging.display()
                    )));
                }
            }
        }
        let new: BTreeSet<String> = rel.iter().cloned().collect();
        let both: BTreeSet<String> = self.owned.union(&new).cloned().collect();
        self.write_manifest(&both)?;
        for r in &rel {
            let (from, to) = (self.staging.join(r), self.target.join(r));
            if let Some(p) = to.parent() {
                std::fs::create_dir_all(p).map_err(|e| io(p, e))?;
            }
            std::fs::rename(&from, &to).map_err(|e| io(&to, e))?;
        }
        let kept = if replace {
            for old in self.owned.difference(&new) {
                let p = self.target.join(old);
                if std::fs::symlink_metadata(&p).is_ok_and(|m| m.is_file()) {
                    std::fs::remove_file(&p).map_err(|e| io(&p, e))?;
                }
            }
            for name in STUDY_OUTPUTS.iter().filter(|n| !n.contains('.')) {
                // only if empty: a user's file inside keeps the folder
                let _ = std::fs::remove_dir(self.target.join(name));
            }
            new
        } else {
            both
        };
        self.write_manifest(&kept)?;
        self.done = true;
        let _ = std::fs::remove_dir_all(&self.staging);
        Ok(rel.iter().map(|r| self.shown.join(r)).collect())
    }

    /// Point this staging folder at another target (a failed study goes to
    /// `<out>.failed` when `<out>` holds an earlier study), with that
    /// folder's own checks.
    pub fn retarget(mut self, out: &Path) -> Result<OutDir, OutDirError> {
        let other = OutDir::prepare(out)?;
        // keep our staged files; drop the other's empty staging folder
        let mut other = other;
        let _ = std::fs::remove_dir_all(&other.staging);
        other.staging = std::mem::take(&mut self.staging);
        self.done = true;
        Ok(other)
    }
}

impl Drop for OutDir {
    /// A study that did not get to its swap removes its staging folder
    /// (the target is untouched).
    fn drop(&mut self) {
        if !self.done && !self.staging.as_os_str().is_empty() {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("vdcs-outdir-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn stage_file(o: &OutDir, rel: &str, text: &str) -> PathBuf {
        let p = o.stage().join(rel);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(&p, text).unwrap();
        p
    }

    #[test]
    fn an_empty_out_is_refused() {
        assert!(check_out_arg(Path::new(""))
            .unwrap_err()
            .0
            .contains("--out is empty"));
        assert!(OutDir::prepare(Path::new(" ")).is_err());
    }

    #[test]
    fn a_user_file_at_one_of_our_names_is_refused_before_anything() {
        let d = scratch("user-index");
        let out = d.join("k");
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(out.join("index.html"), "mine").unwrap();
        let e = OutDir::prepare(&out).unwrap_err();
        assert!(
            e.0.contains("index.html exists and was not written by a study"),
            "{e}"
        );
        assert_eq!(
            std::fs::read_to_string(out.join("index.html")).unwrap(),
            "mine"
        );
        // no staging folder left behind
        assert_eq!(std::fs::read_dir(&d).unwrap().count(), 1);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn only_what_a_study_wrote_is_replaced_or_removed() {
        let d = scratch("swap");
        let out = d.join("r");
        let o = OutDir::prepare(&out).unwrap();
        let a = stage_file(&o, "figures/full_pitch_70kmh.png", "1");
        let b = stage_file(&o, "study.csv", "1");
        o.commit(&[a, b], true).unwrap();
        std::fs::write(out.join("figures/mine.png"), "user").unwrap();
        std::fs::write(out.join("notes.txt"), "user").unwrap();
        let o = OutDir::prepare(&out).unwrap();
        assert_eq!(o.foreign(), ["figures/mine.png", "notes.txt"]);
        let c = stage_file(&o, "study.csv", "2");
        let done = o.commit(&[c], true).unwrap();
        assert_eq!(done, [out.join("study.csv")]);
        assert_eq!(std::fs::read_to_string(out.join("study.csv")).unwrap(), "2");
        assert!(!out.join("figures/full_pitch_70kmh.png").exists());
        assert_eq!(
            std::fs::read_to_string(out.join("figures/mine.png")).unwrap(),
            "user"
        );
        assert!(out.join("notes.txt").exists());
        let m = std::fs::read_to_string(out.join(MANIFEST)).unwrap();
        assert!(m.ends_with("\nstudy.csv\n"), "{m}");
        // only r and nothing staged is left in the parent
        assert_eq!(std::fs::read_dir(&d).unwrap().count(), 1);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_study_dropped_before_its_swap_leaves_the_earlier_one() {
        let d = scratch("drop");
        let out = d.join("r");
        let o = OutDir::prepare(&out).unwrap();
        let a = stage_file(&o, "study.csv", "old");
        o.commit(&[a], true).unwrap();
        let o = OutDir::prepare(&out).unwrap();
        stage_file(&o, "study.csv", "new, header only");
        drop(o);
        assert_eq!(
            std::fs::read_to_string(out.join("study.csv")).unwrap(),
            "old"
        );
        assert_eq!(std::fs::read_dir(&d).unwrap().count(), 1);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_colliding_user_file_inside_our_folders_is_never_overwritten() {
        let d = scratch("collide");
        let out = d.join("r");
        std::fs::create_dir_all(out.join("figures")).unwrap();
        std::fs::write(out.join("figures/full_pitch_70kmh.png"), "user").unwrap();
        let o = OutDir::prepare(&out).unwrap();
        let staged = o.stage().to_path_buf();
        let a = stage_file(&o, "figures/full_pitch_70kmh.png", "ours");
        let e = o.commit(&[a], true).unwrap_err();
        assert!(e.0.contains("nothing was replaced"), "{e}");
        let f = out.join("figures/full_pitch_70kmh.png");
        assert_eq!(std::fs::read_to_string(f).unwrap(), "user");
        assert!(staged.join("figures/full_pitch_70kmh.png").exists());
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn hostile_manifest_entries_are_ignored_and_a_foreign_manifest_refused() {
        let d = scratch("manifest");
        let out = d.join("r");
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(d.join("precious"), "x").unwrap();
        let text = format!("{MANIFEST_HEADER}\n../precious\n/etc/passwd\nstudy.csv\n");
        std::fs::write(out.join(MANIFEST), text).unwrap();
        assert_eq!(
            owned_files(&out).unwrap().into_iter().collect::<Vec<_>>(),
            ["study.csv"]
        );
        std::fs::write(out.join(MANIFEST), "whatever\n").unwrap();
        assert!(OutDir::prepare(&out)
            .unwrap_err()
            .0
            .contains("is not a study manifest"));
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_folder_of_a_study_before_manifests_is_a_study() {
        let d = scratch("legacy");
        std::fs::create_dir_all(d.join("figures")).unwrap();
        std::fs::write(d.join("provenance.csv"), "key,value\ndate_utc,2026\n").unwrap();
        std::fs::write(d.join("report.md"), "old").unwrap();
        std::fs::write(d.join("figures/full_pitch_70kmh.png"), "old").unwrap();
        std::fs::write(d.join("figures/mine.png"), "user").unwrap();
        let owned = owned_files(&d).unwrap();
        assert!(owned.contains("report.md") && owned.contains("figures/full_pitch_70kmh.png"));
        assert!(!owned.contains("figures/mine.png"));
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_stale_staging_folder_of_a_dead_study_is_removed() {
        let d = scratch("stale");
        let stale = d.join(".r.study-999999999-0");
        std::fs::create_dir_all(&stale).unwrap();
        std::fs::write(stale.join(STAGING_MARK), "999999999").unwrap();
        let not_ours = d.join(".r.study-keep");
        std::fs::create_dir_all(&not_ours).unwrap();
        let o = OutDir::prepare(&d.join("r")).unwrap();
        assert!(!stale.exists());
        assert!(not_ours.exists());
        drop(o);
        std::fs::remove_dir_all(&d).unwrap();
    }
}
