//! Residuals of the free-rolling offset run against the paper's Table 3 row
//! (docs/paper-checks.md section 1), driving the physics directly.
//!
//! `cargo run --release --example offset_fit -- [name=value ...]` prints the
//! 30 cells (model, paper, error against tolerance) for the defaults with
//! the given overrides; `sweep name v1,v2,...` prints the cells' errors for
//! each value of one parameter (the sensitivity table of docs/model.md 9.2);
//! `fit [iterations]` runs Nelder-Mead over the barrier-edge path, the
//! bumper hinge, the lateral tyre friction and the impact point inside
//! their physical ranges (`FIT_RANGES`) and prints the best set and its table.
use vdcs_crash::physics::scenario::{run_offset_free_rolling, TABLE3_OFFSET_FREE_ROLLING};
use vdcs_crash::physics::VehicleParams;

/// Quantity names and their tolerances (docs/paper-checks.md section 1).
const CELLS: [(&str, f64); 6] = [
    ("crush m", 0.03),
    ("decel g", 0.03),
    ("pitch deg", 0.10),
    ("pitch acc deg/s2", 0.10),
    ("yaw deg", 0.10),
    ("yaw acc deg/s2", 0.10),
];

/// Parameters the fit moves, with the physical range each is held in.
const FIT_RANGES: [(&str, f64, f64); 7] = [
    ("edge_k", 50e3, 2e6),
    ("edge_force_max", 10e3, 120e3),
    ("edge_gap", 0.0, 0.4),
    ("edge_depth", -0.2, 0.35),
    ("bumper_hinge_moment", 0.0, 40e3),
    ("mu_lat", 0.6, 1.0),
    ("overlap_ai", 0.22, 0.42),
];

/// Set one parameter by its FMU name (`VehicleParams::set`), or the
/// fit's one compound move, `overlap_ai`.
fn set(p: &mut VehicleParams, name: &str, x: f64) -> Result<(), String> {
    match name {
        // impact point moved along the beam with the rails 1.0 m apart
        "overlap_ai" => {
            p.ai = x;
            p.ao = 1.0 - x;
            p.lo = 1.0 - x;
            Ok(())
        }
        _ => p.set(name, x).map_err(Into::into),
    }
}

/// Model values of the six quantities at each of the five speeds, or the
/// reason a run failed.
fn model_row(p: &VehicleParams) -> Result<Vec<[f64; 6]>, String> {
    TABLE3_OFFSET_FREE_ROLLING
        .iter()
        .map(|row| {
            let m = run_offset_free_rolling(p, row.0, 1, 1e-3).map_err(|e| e.to_string())?;
            Ok([
                m.crush,
                m.decel_g,
                m.pitch.to_degrees(),
                m.pitch_acc.to_degrees(),
                m.yaw.to_degrees(),
                m.yaw_acc.to_degrees(),
            ])
        })
        .collect()
}

fn paper(i: usize) -> [f64; 6] {
    let r = TABLE3_OFFSET_FREE_ROLLING[i];
    [r.1, r.2, r.3, r.4, r.5, r.6]
}

/// Full table of model / paper / relative error, and the count inside.
fn print_table(p: &VehicleParams) -> Result<(), String> {
    let rows = model_row(p)?;
    println!("| quantity | 25 | 40 | 55 | 70 | 85 |");
    println!("| --- | --- | --- | --- | --- | --- |");
    let mut inside = 0;
    for (q, (name, tol)) in CELLS.iter().enumerate() {
        let mut line = format!("| {name} |");
        for (i, row) in rows.iter().enumerate() {
            let (m, t) = (row[q], paper(i)[q]);
            let err = m / t - 1.0;
            let ok = err.abs() <= *tol;
            inside += ok as usize;
            line += &format!(
                " {m:.4} ({t}) {:+.1} %{} |",
                100.0 * err,
                if ok { "" } else { " !" }
            );
        }
        println!("{line}");
    }
    println!("{inside} / 30 cells inside (crush, decel 3 %; the rest 10 %)");
    Ok(())
}

/// Relative error of each cell for each value of one parameter.
fn sweep(base: &VehicleParams, name: &str, values: &str) -> Result<(), String> {
    println!("| {name} | crush 25..85 % | decel % | pitch % | pitch acc % | yaw % | yaw acc % |");
    for v in values.split(',') {
        let x: f64 = v.parse().map_err(|e| format!("{v}: {e}"))?;
        let mut p = base.clone();
        set(&mut p, name, x)?;
        p.validate()?;
        let rows = model_row(&p)?;
        let mut line = format!("| {x} |");
        for q in 0..6 {
            let errs: Vec<String> = rows
                .iter()
                .enumerate()
                .map(|(i, r)| format!("{:+.0}", 100.0 * (r[q] / paper(i)[q] - 1.0)))
                .collect();
            line += &format!(" {} |", errs.join(" "));
        }
        println!("{line}");
    }
    Ok(())
}

/// Fit cost: squared errors in units of the tolerance, cells inside count
/// a tenth (so the fit still centres them), a cell's share capped at 9 (three
/// tolerances) so that a cell the structure cannot reach does not steer the
/// others; a failed run is infinitely bad.
fn cost(p: &VehicleParams) -> f64 {
    let Ok(rows) = model_row(p) else {
        return f64::INFINITY;
    };
    let mut c = 0.0;
    for (i, row) in rows.iter().enumerate() {
        for q in 0..6 {
            let e = (row[q] / paper(i)[q] - 1.0) / CELLS[q].1;
            c += if e.abs() <= 1.0 {
                0.1 * e * e
            } else {
                (e * e).min(9.0)
            };
        }
    }
    c
}

/// Parameters from the unit cube of FIT_RANGES (clamped).
fn from_unit(base: &VehicleParams, u: &[f64]) -> VehicleParams {
    let mut p = base.clone();
    for (x, (n, lo, hi)) in u.iter().zip(FIT_RANGES) {
        set(&mut p, n, lo + x.clamp(0.0, 1.0) * (hi - lo)).unwrap();
    }
    p
}

fn to_unit(p: &VehicleParams) -> Vec<f64> {
    FIT_RANGES
        .iter()
        .map(|(n, lo, hi)| (get(p, n) - lo) / (hi - lo))
        .collect()
}

/// A fitted parameter's value (`overlap_ai` is `ai`).
fn get(p: &VehicleParams, name: &str) -> f64 {
    match name {
        "overlap_ai" => p.ai,
        _ => p.get(name).expect("a parameter of FIT_RANGES"),
    }
}

/// Plain Nelder-Mead in the unit cube.
fn fit(base: &VehicleParams, iterations: usize) -> VehicleParams {
    let f = |u: &[f64]| cost(&from_unit(base, u));
    let x0 = to_unit(base);
    let n = x0.len();
    let mut simplex: Vec<(Vec<f64>, f64)> = vec![(x0.clone(), f(&x0))];
    for j in 0..n {
        let mut x = x0.clone();
        x[j] = if x[j] > 0.5 { x[j] - 0.15 } else { x[j] + 0.15 };
        let c = f(&x);
        simplex.push((x, c));
    }
    for it in 0..iterations {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        if it % 20 == 0 {
            eprintln!("iteration {it}: cost {:.3}", simplex[0].1);
        }
        let centroid: Vec<f64> = (0..n)
            .map(|j| simplex[..n].iter().map(|s| s.0[j]).sum::<f64>() / n as f64)
            .collect();
        let worst = simplex[n].clone();
        let along = |t: f64| -> Vec<f64> {
            (0..n)
                .map(|j| centroid[j] + t * (worst.0[j] - centroid[j]))
                .collect()
        };
        let xr = along(-1.0);
        let cr = f(&xr);
        if cr < simplex[0].1 {
            let xe = along(-2.0);
            let ce = f(&xe);
            simplex[n] = if ce < cr { (xe, ce) } else { (xr, cr) };
        } else if cr < simplex[n - 1].1 {
            simplex[n] = (xr, cr);
        } else {
            let xc = along(0.5);
            let cc = f(&xc);
            if cc < worst.1 {
                simplex[n] = (xc, cc);
            } else {
                let best = simplex[0].0.clone();
                for s in simplex.iter_mut().skip(1) {
                    s.0 = (0..n).map(|j| best[j] + 0.5 * (s.0[j] - best[j])).collect();
                    s.1 = f(&s.0);
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    from_unit(base, &simplex[0].0)
}

fn main() -> Result<(), String> {
    let mut p = VehicleParams::default();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "sweep" {
            let name = it.next().ok_or("sweep needs a parameter name")?;
            let values = it.next().ok_or("sweep needs a list of values")?;
            return sweep(&p, name, values);
        }
        if a == "fit" {
            let iterations = it
                .next()
                .map_or(Ok(150), |s| s.parse())
                .map_err(|e| format!("{e}"))?;
            let best = fit(&p, iterations);
            for (n, ..) in FIT_RANGES {
                println!("{n} = {}", get(&best, n));
            }
            println!("cost {:.3}", cost(&best));
            return print_table(&best);
        }
        let (n, v) = a
            .split_once('=')
            .ok_or(format!("{a}: expected name=value"))?;
        set(&mut p, n, v.parse().map_err(|e| format!("{a}: {e}"))?)?;
    }
    p.validate()?;
    print_table(&p)
}
