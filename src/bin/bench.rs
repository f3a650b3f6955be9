//! Benchmarks of the FMUs and the study (docs/performance.md).
//!
//! `cargo run --release --bin bench -- [--quick] [WHAT...]` prints one
//! line per figure. `--quick` runs every benchmark with few repetitions
//! (CI: checks they work; no figure is asserted). WHAT: `plant`, `layer`,
//! `coupled`, `study`, `memory`, `scan` (default: all but `scan`).
use std::path::PathBuf;
use std::time::{Duration, Instant};
use vdcs_crash::master::{Fmu, Slave, System};
use vdcs_crash::study::cases::{Case, Scenario};
use vdcs_crash::study::run::{self, FmuSet, Settings};

fn main() {
    if let Err(e) = real_main() {
        eprintln!("bench: {e}");
        std::process::exit(1);
    }
}

struct Cfg {
    quick: bool,
    fmus: PathBuf,
}

fn real_main() -> Result<(), String> {
    let mut what = Vec::new();
    let mut cfg = Cfg {
        quick: false,
        fmus: PathBuf::from("fmus"),
    };
    let mut args = std::env::args().skip(1);
    let mut scan_args = Vec::new();
    while let Some(a) = args.next() {
        match a.as_str() {
            "--quick" => cfg.quick = true,
            "--fmus" => cfg.fmus = PathBuf::from(args.next().ok_or("--fmus needs a folder")?),
            "--help" | "-h" => {
                println!("usage: bench [--quick] [--fmus DIR] [plant|layer|coupled|study|memory|scan CASE KMH FROM TO N]");
                return Ok(());
            }
            "scan" => {
                what.push(a);
                scan_args.extend(args.by_ref());
            }
            _ => what.push(a),
        }
    }
    if what.is_empty() {
        what = ["plant", "layer", "coupled", "study", "memory"]
            .map(String::from)
            .to_vec();
    }
    let fmus = FmuSet::load(&cfg.fmus)
        .map_err(|e| format!("{e} (pack them first: cargo run --release --bin package)"))?;
    println!("machine: {}", machine());
    for w in &what {
        match w.as_str() {
            "scan" => scan(&fmus, &scan_args)?,
            other => return Err(format!("unknown benchmark {other:?}")),
        }
    }
    Ok(())
}

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    format!("{cpu}, {cores} cores")
}

/// v(1.5 s; v0) over a range of v0: `scan CASE KMH FROM TO N` (v0 in m/s).
fn scan(fmus: &FmuSet, a: &[String]) -> Result<(), String> {
    let case = Case::parse(a.first().map_or("abs", |s| s))?;
    let num = |i: usize, d: f64| {
        a.get(i)
            .map_or(Ok(d), |s| s.parse::<f64>().map_err(|e| e.to_string()))
    };
    let kmh = num(1, 70.0)?;
    let from = num(2, 33.87)?;
    let to = num(3, 33.89)?;
    let n = num(4, 201.0)? as usize;
    let settings = Settings::default();
    println!("# v0_m_s,speed_at_1.5s_m_s");
    for i in 0..n {
        let v0 = from + (to - from) * i as f64 / (n.max(2) - 1) as f64;
        let p = run::pre_impact(fmus, Scenario::Full, case, kmh, v0, &settings)
            .map_err(|e| e.to_string())?;
        println!("{v0:.7},{:.9}", p.speed);
    }
    Ok(())
}
