//! Calibration of the paper formulation against the free-rolling rows of
//! the paper's Table 2 (full frontal, 20 cells) and Table 3 (offset, 30
//! cells), driving the physics directly (docs/model.md 9.4).
//!
//! `cargo run --release --example paper_fit -- [name=value ...]` prints the
//! 50 cells for the defaults with the given overrides;
//! `... -- [name=value ...] fit GROUP [iterations]` runs Nelder-Mead over
//! the parameters of GROUP (`pitch`: e1, e2; `offset`: the bumper part's
//! restraint and arm; `rails`: the two rail curves' stiffness scales)
//! inside their physical ranges and prints the best set and its table.
use vdcs_crash::physics::scenario::{
    run_free_rolling, run_offset_free_rolling, TABLE2_FREE_ROLLING, TABLE3_OFFSET_FREE_ROLLING,
};
use vdcs_crash::physics::{Formulation, VehicleParams};

/// Set a parameter by its FMU name: the compound moves of this calibration
/// here, any plain parameter through `VehicleParams::set`.
fn set(p: &mut VehicleParams, name: &str, x: f64) -> Result<(), String> {
    match name {
        // impact point moved along the beam, the rails 1.0 m apart
        "overlap_ai" => {
            p.ai = x;
            p.ao = 1.0 - x;
        }
        // the same, with the outer struts meeting the beam on their own line
        "overlap_ai_lo" => {
            p.ai = x;
            p.ao = 1.0 - x;
            p.lo = 1.0 - x;
        }
        "formulation" => {
            p.formulation = Formulation::from_code(x as i32)?;
        }
        "upper_scale" => p.rail_upper.k.iter_mut().for_each(|k| *k *= x),
        n if n.starts_with("upper_k") || n.starts_with("lower_k") => {
            let j: usize = n[7..].parse().map_err(|_| format!("{n}: no stage"))?;
            let c = if n.starts_with("upper") {
                &mut p.rail_upper
            } else {
                &mut p.rail_lower
            };
            *c.k.get_mut(j - 1).ok_or(format!("{n}: no such stage"))? *= x;
        }
        "lower_scale" => p.rail_lower.k.iter_mut().for_each(|k| *k *= x),
        // a plain parameter, by its spec (`VehicleParams::set`)
        _ => return p.set(name, x).map_err(Into::into),
    }
    Ok(())
}

fn get(p: &VehicleParams, name: &str) -> f64 {
    match name {
        "overlap_ai" | "overlap_ai_lo" => p.ai,
        // a plain parameter by its spec; the scales and stages start at 1
        _ => p.get(name).unwrap_or(1.0),
    }
}

/// The parameters of each fit group with their physical ranges.
fn group(name: &str) -> Result<Vec<(&'static str, f64, f64)>, String> {
    Ok(match name {
        "pitch" => vec![("e1", 0.05, 0.25), ("e2", 0.2, 0.45)],
        "offset" => vec![
            ("bumper_hinge_moment", 0.0, 80e3),
            ("lo", 0.3, 1.0),
            ("mu_lat", 0.6, 1.0),
        ],
        "rails" => vec![("upper_scale", 0.8, 1.25), ("lower_scale", 0.8, 1.25)],
        "full" => vec![
            ("e1", 0.05, 0.25),
            ("e2", 0.2, 0.45),
            ("upper_scale", 0.8, 1.25),
            ("lower_scale", 0.8, 1.25),
        ],
        "curves" => vec![
            ("e1", 0.05, 0.25),
            ("e2", 0.2, 0.45),
            ("upper_k1", 0.7, 1.4),
            ("upper_k2", 0.7, 1.4),
            ("upper_k3", 0.7, 1.4),
            ("upper_k4", 0.7, 1.4),
            ("lower_k1", 0.7, 1.4),
            ("lower_k2", 0.7, 1.4),
            ("lower_k3", 0.7, 1.4),
            ("lower_k4", 0.7, 1.4),
        ],
        "offset4" => vec![
            ("bumper_hinge_moment", 0.0, 80e3),
            ("lo", 0.3, 1.0),
            ("mu_lat", 0.6, 1.0),
            ("v_lat_eps", 0.01, 1.0),
        ],
        "offset_geo" => vec![
            ("bumper_hinge_moment", 0.0, 40e3),
            ("mu_lat", 0.6, 1.0),
            ("v_lat_eps", 0.01, 1.0),
            ("overlap_ai_lo", 0.22, 0.45),
        ],
        "offset5" => vec![
            ("bumper_hinge_moment", 0.0, 80e3),
            ("lo", 0.3, 1.0),
            ("mu_lat", 0.6, 1.0),
            ("v_lat_eps", 0.01, 1.0),
            ("overlap_ai", 0.22, 0.45),
        ],
        g => return Err(format!("unknown group {g}")),
    })
}

/// (label, model, paper, tolerance) of the 50 cells.
fn cells(p: &VehicleParams, only: &str) -> Result<Vec<(String, f64, f64, f64)>, String> {
    let mut out = Vec::new();
    let full = TABLE2_FREE_ROLLING.iter().filter(|_| only != "offset");
    let offset = TABLE3_OFFSET_FREE_ROLLING.iter().filter(|_| only != "full");
    for r in full {
        let m = run_free_rolling(p, r.0, 1e-3).map_err(|e| e.to_string())?;
        let v = r.0;
        out.push((format!("full {v} crush"), m.crush, r.1, 0.03));
        out.push((format!("full {v} decel"), m.decel_g, r.2, 0.03));
        out.push((format!("full {v} pitch"), m.pitch.to_degrees(), r.3, 0.10));
        out.push((
            format!("full {v} pitch acc"),
            m.pitch_acc.to_degrees(),
            r.4,
            0.10,
        ));
    }
    for r in offset {
        let m = run_offset_free_rolling(p, r.0, 1, 1e-3).map_err(|e| e.to_string())?;
        let v = r.0;
        out.push((format!("offset {v} crush"), m.crush, r.1, 0.03));
        out.push((format!("offset {v} decel"), m.decel_g, r.2, 0.03));
        out.push((format!("offset {v} pitch"), m.pitch.to_degrees(), r.3, 0.10));
        out.push((
            format!("offset {v} pitch acc"),
            m.pitch_acc.to_degrees(),
            r.4,
            0.10,
        ));
        out.push((format!("offset {v} yaw"), m.yaw.to_degrees(), r.5, 0.10));
        out.push((
            format!("offset {v} yaw acc"),
            m.yaw_acc.to_degrees(),
            r.6,
            0.10,
        ));
    }
    Ok(out)
}

fn print_cells(p: &VehicleParams) -> Result<(), String> {
    let c = cells(p, "")?;
    let mut inside = 0;
    for (label, m, t, tol) in &c {
        let e = m / t - 1.0;
        let ok = e.abs() <= *tol;
        inside += ok as usize;
        println!(
            "{label:22} {m:12.4} {t:12.4} {:+7.1} %{}",
            100.0 * e,
            if ok { "" } else { "  !" }
        );
    }
    println!("{inside} / {} cells inside", c.len());
    Ok(())
}

/// Squared errors in units of the tolerance (inside: a tenth), a cell's
/// share capped at 9 so that an unreachable cell does not steer the rest.
fn cost(p: &VehicleParams, only: &str) -> f64 {
    let Ok(c) = cells(p, only) else {
        return f64::INFINITY;
    };
    c.iter()
        .filter(|(l, ..)| l.starts_with(only))
        .map(|(_, m, t, tol)| {
            let e = (m / t - 1.0) / tol;
            if e.abs() <= 1.0 {
                0.1 * e * e
            } else {
                (e * e).min(9.0)
            }
        })
        .sum()
}

fn from_unit(base: &VehicleParams, g: &[(&str, f64, f64)], u: &[f64]) -> VehicleParams {
    let mut p = base.clone();
    for (x, (n, lo, hi)) in u.iter().zip(g) {
        set(&mut p, n, lo + x.clamp(0.0, 1.0) * (hi - lo)).unwrap();
    }
    p
}

/// Plain Nelder-Mead in the unit cube of the group's ranges.
fn fit(base: &VehicleParams, g: &[(&str, f64, f64)], only: &str, iterations: usize) -> Vec<f64> {
    let f = |u: &[f64]| cost(&from_unit(base, g, u), only);
    let x0: Vec<f64> = g
        .iter()
        .map(|(n, lo, hi)| ((get(base, n) - lo) / (hi - lo)).clamp(0.0, 1.0))
        .collect();
    let n = x0.len();
    let mut s: Vec<(Vec<f64>, f64)> = vec![(x0.clone(), f(&x0))];
    for j in 0..n {
        let mut x = x0.clone();
        x[j] = if x[j] > 0.5 { x[j] - 0.2 } else { x[j] + 0.2 };
        let c = f(&x);
        s.push((x, c));
    }
    for it in 0..iterations {
        s.sort_by(|a, b| a.1.total_cmp(&b.1));
        eprintln!("iteration {it}: cost {:.3} at {:?}", s[0].1, s[0].0);
        let cen: Vec<f64> = (0..n)
            .map(|j| s[..n].iter().map(|v| v.0[j]).sum::<f64>() / n as f64)
            .collect();
        let worst = s[n].clone();
        let along =
            |t: f64| -> Vec<f64> { (0..n).map(|j| cen[j] + t * (worst.0[j] - cen[j])).collect() };
        let xr = along(-1.0);
        let cr = f(&xr);
        if cr < s[0].1 {
            let xe = along(-2.0);
            let ce = f(&xe);
            s[n] = if ce < cr { (xe, ce) } else { (xr, cr) };
        } else if cr < s[n - 1].1 {
            s[n] = (xr, cr);
        } else {
            let xc = along(0.5);
            let cc = f(&xc);
            if cc < worst.1 {
                s[n] = (xc, cc);
            } else {
                let best = s[0].0.clone();
                for v in s.iter_mut().skip(1) {
                    v.0 = (0..n).map(|j| best[j] + 0.5 * (v.0[j] - best[j])).collect();
                    v.1 = f(&v.0);
                }
            }
        }
    }
    s.sort_by(|a, b| a.1.total_cmp(&b.1));
    s[0].0.clone()
}

fn main() -> Result<(), String> {
    let mut p = VehicleParams::default();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "fit" {
            let gname = it.next().ok_or("fit needs a group")?;
            let iterations = it
                .next()
                .map_or(Ok(60), |s| s.parse())
                .map_err(|e| format!("{e}"))?;
            let g = group(gname)?;
            let only = if gname.starts_with("offset") {
                "offset"
            } else {
                "full"
            };
            let u = fit(&p, &g, only, iterations);
            for (x, (n, lo, hi)) in u.iter().zip(&g) {
                println!("{n}={}", lo + x.clamp(0.0, 1.0) * (hi - lo));
            }
            let best = from_unit(&p, &g, &u);
            println!("cost {:.3}", cost(&best, only));
            return print_cells(&best);
        }
        let (n, v) = a
            .split_once('=')
            .ok_or(format!("{a}: expected name=value"))?;
        set(&mut p, n, v.parse().map_err(|e| format!("{a}: {e}"))?)?;
    }
    p.validate()?;
    print_cells(&p)
}
