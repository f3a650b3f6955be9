//! The study binary under hostile input (issue #23): it never deletes or
//! overwrites a file it did not write, refuses a study bound to fail before
//! it touches the output folder, and a failed or interrupted study leaves
//! the previous one intact. Each case is one small study (one run) or a
//! refusal before any run.

use vdcs_test_fmus as common;

use std::path::Path;
use std::process::{Command, Output};

/// One quick run: full frontal, ABS, 70 km/h, no figures.
const SMALL: &[&str] = &[
    "--scenarios",
    "full",
    "--cases",
    "abs",
    "--speeds",
    "70",
    "--threads",
    "1",
    "--no-figures",
    "--no-ssp",
    "--no-animations",
];

fn study(out: &Path, args: &[&str]) -> Output {
    study_in(None, out.as_os_str().to_str().unwrap(), args)
}

fn study_in(cwd: Option<&Path>, out: &str, args: &[&str]) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_study"));
    c.arg("--fmus")
        .arg(common::project_fmus())
        .arg("--out")
        .arg(out);
    c.args(args);
    if let Some(d) = cwd {
        c.current_dir(d);
    }
    c.output().expect("the study binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Every file below `dir` with a digest of its bytes (FNV-1a), sorted.
fn snapshot(dir: &Path) -> Vec<(String, u64)> {
    fn walk(d: &Path, v: &mut Vec<(String, u64)>) {
        for e in std::fs::read_dir(d).unwrap().flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, v);
            } else {
                v.push((p.display().to_string(), digest(&std::fs::read(&p).unwrap())));
            }
        }
    }
    let mut v = Vec::new();
    walk(dir, &mut v);
    v.sort();
    v
}

fn digest(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf29ce484222325u64, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x100000001b3)
    })
}

#[test]
fn a_user_file_in_our_folders_survives_and_our_names_are_refused() {
    let d = common::scratch("hostile_study_user_files");
    std::fs::create_dir_all(d.join("figures")).unwrap();
    std::fs::write(d.join("figures/mine.png"), b"x").unwrap();
    std::fs::create_dir_all(d.join("histories")).unwrap();
    std::fs::write(d.join("histories/keep.csv"), b"mine").unwrap();
    let o = study(&d, SMALL);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read(d.join("figures/mine.png")).unwrap(), b"x");
    assert_eq!(
        std::fs::read(d.join("histories/keep.csv")).unwrap(),
        b"mine"
    );
    let report = std::fs::read_to_string(d.join("report.md")).unwrap();
    assert!(
        report.contains("figures/mine.png") && report.contains("histories/keep.csv"),
        "the report names the files it did not write"
    );
    // a second study replaces only what the first wrote
    let o = study(&d, SMALL);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(std::fs::read(d.join("figures/mine.png")).unwrap(), b"x");
    assert_eq!(
        std::fs::read(d.join("histories/keep.csv")).unwrap(),
        b"mine"
    );

    // the user's own index.html where no study wrote one
    let u = common::scratch("hostile_study_user_index");
    std::fs::write(u.join("index.html"), b"my page").unwrap();
    let o = study(&u, SMALL);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("index.html exists and was not written by a study"),
        "{e}"
    );
    assert_eq!(e.lines().count(), 1, "{e}");
    assert_eq!(
        snapshot(&u),
        [(
            u.join("index.html").display().to_string(),
            digest(b"my page")
        )]
    );
}

#[test]
fn an_empty_out_is_refused_and_the_current_folder_untouched() {
    let d = common::scratch("hostile_study_empty_out");
    std::fs::create_dir_all(d.join("figures")).unwrap();
    std::fs::write(d.join("figures/mine.png"), b"x").unwrap();
    let o = study_in(Some(&d), "", SMALL);
    assert!(!o.status.success());
    assert!(
        stderr(&o).starts_with("study: --out is empty"),
        "{}",
        stderr(&o)
    );
    assert_eq!(
        snapshot(&d),
        [(
            d.join("figures/mine.png").display().to_string(),
            digest(b"x")
        )]
    );
}

#[test]
fn a_value_out_of_range_is_refused_before_the_folder_is_touched() {
    let d = common::scratch("hostile_study_set_range");
    let k = d.join("k");
    let o = study(&k, SMALL);
    assert!(o.status.success(), "{}", stderr(&o));
    let before = snapshot(&d);
    for (set, says) in [
        ("plant.mu_o=50", "above its max 10"),
        ("plant.mu_o=-1", "below its min"),
        ("abs.enable=nan", "not a finite number"),
        ("abs.enable=2", "not a Boolean"),
        ("plant.scenario_unused=1", "has no variable"),
        ("plant.v0=20", "the study sets v0 itself"),
        ("wheel.mu=1", "components are plant, abs, suspension"),
        ("plant.max_crush=1", "not a parameter or an input"),
    ] {
        let mut args = SMALL.to_vec();
        args.extend(["--set", set]);
        let o = study(&k, &args);
        assert!(!o.status.success(), "{set} accepted");
        let e = stderr(&o);
        assert!(e.contains(says), "{set}: {e}");
        assert_eq!(e.lines().count(), 1, "{e}");
        assert_eq!(snapshot(&d), before, "{set} touched the folder");
    }
}

#[test]
fn an_interrupted_study_leaves_the_previous_one_intact() {
    let d = common::scratch("hostile_study_interrupted");
    let k = d.join("k");
    let o = study(&k, SMALL);
    assert!(o.status.success(), "{}", stderr(&o));
    let before = snapshot(&k);
    // the whole study on one thread: seconds, killed once it has staged;
    // a temp dir of its own to see what it leaves there
    let tmp = d.join("tmp");
    std::fs::create_dir_all(&tmp).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_study"))
        .arg("--fmus")
        .arg(common::project_fmus())
        .arg("--out")
        .arg(&k)
        .args(["--threads", "1"])
        .env("TMPDIR", &tmp)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // the first progress line comes after a finished run, inside the staging folder
    use std::io::BufRead;
    let mut lines = std::io::BufReader::new(child.stdout.take().unwrap()).lines();
    let first_run = lines
        .by_ref()
        .map_while(Result::ok)
        .take(5)
        .find(|l| l.starts_with("[ 1/40]"));
    assert!(first_run.is_some(), "no progress line");
    // SIGINT, as a Ctrl-C
    unsafe { libc::kill(child.id() as i32, libc::SIGINT) };
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(130), "exit status after SIGINT");
    assert_eq!(snapshot(&k), before, "the earlier study changed");
    // nothing left behind: no staging folder beside k, no unpacked FMU
    let mut left: Vec<String> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    left.sort();
    assert_eq!(left, ["k", "tmp"]);
    assert_eq!(snapshot(&tmp), [], "unpacked FMUs left in the temp dir");
}

#[test]
fn a_batch_engine_ended_by_sigterm_removes_its_unpacked_fmus() {
    use std::io::BufRead;
    let tmp = common::scratch("hostile_batch_sigterm");
    let mut child = Command::new(env!("CARGO_BIN_EXE_study"))
        .arg("--batch")
        .arg("--fmus")
        .arg(common::project_fmus())
        .env("TMPDIR", &tmp)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut ready = String::new();
    std::io::BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut ready)
        .unwrap();
    assert!(ready.contains("\"ready\":true"), "{ready}");
    assert_eq!(
        std::fs::read_dir(&tmp).unwrap().count(),
        3,
        "three FMUs unpacked"
    );
    // stdin stays open: the engine is waiting for a request when the signal comes
    let stdin = child.stdin.take();
    unsafe { libc::kill(child.id() as i32, libc::SIGTERM) };
    let status = child.wait().unwrap();
    drop(stdin);
    assert_eq!(status.code(), Some(128 + libc::SIGTERM));
    assert_eq!(snapshot(&tmp), [], "unpacked FMUs left in the temp dir");
}

#[test]
fn unpack_folders_of_a_killed_engine_are_removed_by_the_next() {
    let tmp = common::scratch("hostile_stale_unpack");
    let stale = tmp.join("vdcs_master_999999999_1_0_CrashPlant");
    std::fs::create_dir_all(stale.join("binaries")).unwrap();
    let other = tmp.join("not_ours");
    std::fs::create_dir_all(&other).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_study"))
        .arg("--fmus")
        .arg(common::project_fmus())
        .args(["--out", ""])
        .env("TMPDIR", &tmp)
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(!stale.exists() && other.exists());
}

#[test]
fn a_study_with_failed_runs_leaves_the_previous_one_and_writes_beside_it() {
    let d = common::scratch("hostile_study_failed");
    let k = d.join("k");
    let o = study(&k, SMALL);
    assert!(o.status.success(), "{}", stderr(&o));
    let before = snapshot(&k);
    // no initial speed reaches 400 km/h at the barrier with the ABS braking: the run fails
    let o = study(
        &k,
        &[&SMALL[..4], &["--speeds", "400"], &SMALL[6..]].concat(),
    );
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(!o.status.success(), "{out}");
    assert_eq!(snapshot(&k), before, "the earlier study changed");
    let failed = d.join("k.failed");
    assert!(failed.join("report.md").is_file(), "{out}");
    assert!(out.contains("is left as it was"), "{out}");
}

#[test]
fn steps_and_end_times_no_run_can_finish_with_are_refused_at_once() {
    let d = common::scratch("hostile_study_bounds");
    for (args, says) in [
        (
            ["--step", "1e-12"],
            "--step 1e-12: the communication step must be within",
        ),
        (
            ["--step", "10"],
            "--step 10: the communication step must be within",
        ),
        (["--step", "inf"], "--step inf"),
        (
            ["--t-end", "inf"],
            "--t-end inf: the run must end after the impact",
        ),
        (
            ["--t-end", "1"],
            "--t-end 1: the run must end after the impact at 1.5 s",
        ),
        (["--t-max", "1e9"], "--t-max 1e9"),
    ] {
        let o = study(&d, &[SMALL, &args[..]].concat());
        assert!(!o.status.success(), "{args:?} accepted");
        let e = stderr(&o);
        assert!(e.contains(says), "{args:?}: {e}");
        assert_eq!(e.lines().count(), 1, "{e}");
    }
    assert_eq!(snapshot(&d), [], "nothing written");
}

#[test]
fn the_batch_engine_refuses_endless_points_and_stops_one_at_its_wall_time_limit() {
    use vdcs_tools::study::batch::answer;
    let mut fmus = vdcs_tools::study::FmuSet::load(&common::project_fmus()).unwrap();
    let head = "run scenario=full case=abs speed_kmh=70";
    for (tail, says) in [
        (
            "step=1e-12",
            "step 1e-12: the communication step must be within",
        ),
        ("t_end=inf", "t_end inf: the run must end after the impact"),
        ("t_max=1e300", "t_max 1"),
        ("wall_s=0", "wall_s=0"),
    ] {
        let a = answer(&mut fmus, &format!("{head} {tail}"));
        assert!(
            a.starts_with("{\"ok\":false") && a.contains(says),
            "{tail}: {a}"
        );
    }
    // a limit that has expired at the first communication point: the point
    // stops there, whatever the machine's speed
    let a = answer(&mut fmus, &format!("{head} wall_s=1e-9"));
    assert!(
        a.starts_with("{\"ok\":false") && a.contains("wall-time limit of 1e-9 s reached"),
        "{a}"
    );
    // and the engine goes on with the next request
    let a = answer(&mut fmus, &format!("solve {}", &head[4..]));
    assert!(a.starts_with("{\"ok\":true"), "{a}");
}

/// The study's batch engine on the project's FMUs, stdin and stdout piped.
fn batch_engine() -> std::process::Child {
    Command::new(env!("CARGO_BIN_EXE_study"))
        .arg("--batch")
        .arg("--fmus")
        .arg(common::project_fmus())
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap()
}

#[test]
fn the_batch_protocol_answers_every_line_and_runs_only_whole_requests() {
    use std::io::Write;
    let mut child = batch_engine();
    let head = "solve scenario=full case=free_rolling";
    let mut input = Vec::new();
    input.extend_from_slice(format!("{head} speed_kmh=70 id=first\n").as_bytes());
    input.extend_from_slice(b"solve speed_kmh=7\xff0\n");
    input.extend_from_slice(b"   \n");
    input.extend_from_slice(format!("{head} speed_kmh=70 speed_kmh=80 id=twice\n").as_bytes());
    input.extend_from_slice(format!("{head} plant.mu_o={}\n", "9".repeat(10 << 20)).as_bytes());
    input.extend_from_slice(format!("{head} speed_kmh=7").as_bytes()); // a cut "70"
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || {
        stdin.write_all(&input).unwrap();
    });
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let answers: Vec<&str> = text.lines().collect();
    assert_eq!(answers.len(), 7, "{text:.2000}");
    assert!(answers[0].contains("\"ready\":true"));
    assert!(
        answers[1].starts_with("{\"line\":1,\"id\":\"first\",\"ok\":true"),
        "{}",
        answers[1]
    );
    let says = [
        (2, "is not UTF-8"),
        (3, "is empty"),
        (4, "\\\"speed_kmh\\\" given twice"),
        (5, "longer than 65536: not run"),
        (6, "cut off by the end of the input (no newline): not run"),
    ];
    for (n, what) in says {
        let a = answers[n];
        assert!(
            a.starts_with(&format!("{{\"line\":{n},"))
                && a.contains("\"ok\":false")
                && a.contains(what),
            "line {n}: {a:.300}"
        );
    }
    assert!(answers[4].contains("\"id\":\"twice\""));
    assert!(
        answers.iter().all(|a| a.len() < 2000),
        "an answer is too long"
    );
}

#[test]
fn mappings_that_cannot_do_what_they_say_are_refused_before_any_run() {
    let d = common::scratch("hostile_study_mappings");
    let brake = common::build_third_party_fmu(&d.join("brake"), None);
    let good = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/third_party_brake.map"
    ))
    .unwrap();
    let plant = common::project_fmus().join("CrashPlant.fmu");
    let cases: [(&Path, Option<String>, &str); 6] = [
        (
            &brake,
            Some(format!("{good}\nwheel.x -> abs.v\n")),
            "mapping: wheel.x: unknown component \"wheel\"",
        ),
        (
            &brake,
            Some(format!("{good}\nplant.vehicle_speed -> abs.nothing\n")),
            "has no variable \"nothing\"",
        ),
        (
            &brake,
            Some(format!("{good}\nabs.v -> plant.brake_torque_fL\n")),
            "connects an output to an input",
        ),
        (
            &brake,
            Some(format!("{good}\nset plant.v0 = 5\n")),
            "mapping: set plant.v0: the study sets v0 itself",
        ),
        (
            &brake,
            Some(String::new()),
            "drives none of the plant inputs our abs drives",
        ),
        (
            &plant,
            None,
            "drives none of the plant inputs our abs drives",
        ),
    ];
    let out = d.join("out");
    for (i, (fmu, mapping, says)) in cases.iter().enumerate() {
        let mut args = vec![
            "--controller-fmu".to_string(),
            fmu.display().to_string(),
            "--replaces".into(),
            "abs".into(),
        ];
        if let Some(text) = mapping {
            let m = d.join(format!("m{i}.map"));
            std::fs::write(&m, text).unwrap();
            args.extend(["--mapping".into(), m.display().to_string()]);
        }
        let args: Vec<&str> = SMALL
            .iter()
            .copied()
            .chain(args.iter().map(|s| s.as_str()))
            .collect();
        let o = study(&out, &args);
        assert!(!o.status.success(), "case {i} accepted");
        let e = stderr(&o);
        assert!(e.contains(says), "case {i}: {e}");
        assert_eq!(e.lines().count(), 1, "{e}");
        assert!(!out.exists(), "case {i}: the output folder was made");
    }
}

/// Issue #22, finding 8: the console ends with a summary -- the checks
/// counted as report.md counts them, the runs that ended at the time limit,
/// and the page to open -- instead of a line per file.
#[test]
fn the_console_ends_with_a_summary_that_agrees_with_the_report() {
    let d = common::scratch("hostile_study_summary");
    let o = study(&d, &[SMALL, &["--t-max", "1.6"][..]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    let lines: Vec<&str> = stdout.lines().collect();
    assert!(
        lines.iter().filter(|l| l.starts_with("wrote ")).count() <= 10,
        "{stdout}"
    );
    assert!(lines.contains(&"summary: 1 runs, 0 failed"), "{stdout}");
    assert!(
        lines
            .iter()
            .any(|l| l.contains("1 ended at the time limit (1.6 s)")
                && l.contains("full abs 70 km/h")),
        "{stdout}"
    );
    let report = std::fs::read_to_string(d.join("report.md")).unwrap();
    let controlled = report
        .lines()
        .find(|l| l.starts_with("Table 2, controlled rows (ABS"))
        .and_then(|l| l.rsplit(": ").next())
        .and_then(|l| l.strip_suffix(" cells inside."))
        .expect("the report counts the controlled cells");
    assert!(
        stdout.contains(&format!("Table 2 controlled cells {controlled}")),
        "report: {controlled}; console: {stdout}"
    );
    assert_eq!(
        *lines.last().unwrap(),
        format!(
            "  open {} (the report: {})",
            d.join("index.html").display(),
            d.join("report.md").display()
        )
    );
    assert!(
        stdout.contains(" s wall, ") && stdout.contains(" s CPU"),
        "{stdout}"
    );
}

/// What held before issue #23 and must keep holding: 3,000 pipelined good
/// and bad requests are answered in order, one answer each.
#[test]
fn three_thousand_pipelined_requests_are_answered_in_order() {
    use std::io::Write;
    let mut child = batch_engine();
    let bad = [
        "fly speed_kmh=70",
        "run speed_kmh=70 colour=red",
        "run speed_kmh=-1",
        "run speed_kmh=70 step=0",
        "solve speed_kmh=70 plant.mu_o=50",
        "run speed_kmh=70 t_end=inf",
    ];
    let mut input = String::new();
    for n in 1..=3000 {
        if n % 100 == 0 {
            input.push_str(&format!(
                "solve scenario=full case=free_rolling speed_kmh={} id=good{n}\n",
                20 + n / 100
            ));
        } else {
            input.push_str(&format!("{} id=bad{n}\n", bad[n % bad.len()]));
        }
    }
    let mut stdin = child.stdin.take().unwrap();
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()).unwrap());
    let out = child.wait_with_output().unwrap();
    writer.join().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let answers: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(answers.len(), 3000);
    for (i, a) in answers.iter().enumerate() {
        let n = i + 1;
        let good = n % 100 == 0;
        let id = if good {
            format!("good{n}")
        } else {
            format!("bad{n}")
        };
        let head = format!("{{\"line\":{n},\"id\":\"{id}\",\"ok\":{good}");
        assert!(a.starts_with(&head), "answer {n}: {a}");
    }
}
