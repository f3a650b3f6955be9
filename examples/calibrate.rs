//! Fit the rail curves and e1/e2 to the free-rolling row of Table 2
//! (Nelder-Mead on log stiffnesses, log stage lengths and the arms).
//! `cargo run --release --example calibrate [iterations]` prints the best set;
//! the result is copied by hand into the defaults of physics/params.rs.
use vdcs_crash::physics::rail::RailCurve;
use vdcs_crash::physics::scenario::{run_free_rolling, TABLE2_FREE_ROLLING};
use vdcs_crash::physics::VehicleParams;

fn to_x(p: &VehicleParams) -> Vec<f64> {
    let mut x = Vec::new();
    for c in [&p.rail_upper, &p.rail_lower] {
        x.extend(c.k.iter().map(|k| k.ln()));
        let mut prev = 0.0;
        for d in &c.d {
            x.push((d - prev).ln());
            prev = *d;
        }
    }
    x.push(p.e1);
    x.push(p.e2);
    x
}

fn from_x(base: &VehicleParams, x: &[f64]) -> VehicleParams {
    let mut p = base.clone();
    let mut i = 0;
    for c in [&mut p.rail_upper, &mut p.rail_lower] {
        let nk = c.k.len();
        let k: Vec<f64> = x[i..i + nk].iter().map(|v| v.exp()).collect();
        i += nk;
        let mut d = Vec::new();
        let mut acc = 0.0;
        for v in &x[i..i + nk - 1] {
            acc += v.exp();
            d.push(acc);
        }
        i += nk - 1;
        *c = RailCurve::new(k, d);
    }
    p.e1 = x[i];
    p.e2 = x[i + 1];
    p
}

/// Relative tolerance the crush error is scaled by (the 3 %, or
/// tighter: `CALIBRATE_CRUSH_TOL=0.012` centres the free-rolling crush, which
/// the braked cases inherit with their own offsets).
fn crush_tolerance() -> f64 {
    std::env::var("CALIBRATE_CRUSH_TOL").map_or(0.03, |v| v.parse().unwrap())
}

/// Same for the deceleration (`CALIBRATE_DECEL_TOL`, default 3 %).
fn decel_tolerance() -> f64 {
    std::env::var("CALIBRATE_DECEL_TOL").map_or(0.03, |v| v.parse().unwrap())
}

fn errors(p: &VehicleParams) -> Option<Vec<f64>> {
    let mut e = Vec::new();
    for (v, c, d, th, tha) in TABLE2_FREE_ROLLING {
        let m = run_free_rolling(p, v, 1e-3).ok()?;
        e.push((m.crush / c - 1.0) / crush_tolerance());
        e.push((m.decel_g / d - 1.0) / decel_tolerance());
        e.push((m.pitch.to_degrees() / th - 1.0) / 0.10);
        e.push((m.pitch_acc.to_degrees() / tha - 1.0) / 0.10);
    }
    Some(e)
}

/// A curve whose stiffness rises from one stage to the next has a bump: a
/// peak deceleration that jumps with the crush (a braked car that stops just
/// short of the bump decelerates 4 % less). Rejected unless
/// CALIBRATE_ALLOW_BUMPS is set.
fn softening(p: &VehicleParams) -> bool {
    std::env::var("CALIBRATE_ALLOW_BUMPS").is_ok()
        || [&p.rail_upper, &p.rail_lower]
            .iter()
            .all(|c| c.k.windows(2).all(|w| w[1] <= w[0]))
}

fn cost(p: &VehicleParams) -> f64 {
    if p.e1 < 0.0 || p.e2 < 0.0 || p.validate().is_err() || !softening(p) {
        return 1e9;
    }
    match errors(p) {
        Some(e) => e
            .iter()
            .map(|v| v * v + 50.0 * (v.abs() - 0.6).max(0.0).powi(2))
            .sum(),
        None => 1e9,
    }
}

fn main() {
    let iters: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(300);
    let mut base = VehicleParams::default();
    // CALIBRATE_SPLIT=j splits stage j of both curves in two at its middle
    // (same curve, one more stage for the fit to use).
    if let Ok(j) = std::env::var("CALIBRATE_SPLIT") {
        let j: usize = j.parse().unwrap();
        for c in [&mut base.rail_upper, &mut base.rail_lower] {
            let lo = if j == 0 { 0.0 } else { c.d[j - 1] };
            c.d.insert(j, 0.5 * (lo + c.d[j]));
            c.k.insert(j, c.k[j]);
        }
    }
    let x0 = to_x(&base);
    let n = x0.len();
    let mut simplex: Vec<Vec<f64>> = vec![x0.clone()];
    for i in 0..n {
        let mut x = x0.clone();
        x[i] += if i >= n - 2 { 0.01 } else { 0.05 };
        simplex.push(x);
    }
    let mut f: Vec<f64> = simplex.iter().map(|x| cost(&from_x(&base, x))).collect();
    println!("start cost {:.3}", f[0]);
    for it in 0..iters {
        let mut idx: Vec<usize> = (0..=n).collect();
        idx.sort_by(|a, b| f[*a].partial_cmp(&f[*b]).unwrap());
        simplex = idx.iter().map(|&i| simplex[i].clone()).collect();
        f = idx.iter().map(|&i| f[i]).collect();
        if it % 20 == 0 {
            println!("it {it} best {:.4} worst {:.4}", f[0], f[n]);
        }
        let c: Vec<f64> = (0..n)
            .map(|j| simplex[..n].iter().map(|x| x[j]).sum::<f64>() / n as f64)
            .collect();
        let pt =
            |a: f64| -> Vec<f64> { (0..n).map(|j| c[j] + a * (simplex[n][j] - c[j])).collect() };
        let xr = pt(-1.0);
        let fr = cost(&from_x(&base, &xr));
        if fr < f[0] {
            let xe = pt(-2.0);
            let fe = cost(&from_x(&base, &xe));
            if fe < fr {
                simplex[n] = xe;
                f[n] = fe;
            } else {
                simplex[n] = xr;
                f[n] = fr;
            }
        } else if fr < f[n - 1] {
            simplex[n] = xr;
            f[n] = fr;
        } else {
            let xc = if fr < f[n] { pt(-0.5) } else { pt(0.5) };
            let fc = cost(&from_x(&base, &xc));
            if fc < f[n].min(fr) {
                simplex[n] = xc;
                f[n] = fc;
            } else {
                for i in 1..=n {
                    simplex[i] = (0..n)
                        .map(|j| simplex[0][j] + 0.5 * (simplex[i][j] - simplex[0][j]))
                        .collect();
                    f[i] = cost(&from_x(&base, &simplex[i]));
                }
            }
        }
    }
    let mut best = 0;
    for i in 0..=n {
        if f[i] < f[best] {
            best = i;
        }
    }
    let p = from_x(&base, &simplex[best]);
    println!("best cost {:.4}", f[best]);
    println!(
        "upper k {:?} d {:?}",
        p.rail_upper.k.iter().map(|v| v.round()).collect::<Vec<_>>(),
        p.rail_upper
            .d
            .iter()
            .map(|v| (v * 1e4).round() / 1e4)
            .collect::<Vec<_>>()
    );
    println!(
        "lower k {:?} d {:?}",
        p.rail_lower.k.iter().map(|v| v.round()).collect::<Vec<_>>(),
        p.rail_lower
            .d
            .iter()
            .map(|v| (v * 1e4).round() / 1e4)
            .collect::<Vec<_>>()
    );
    println!("e1 {:.4} e2 {:.4}", p.e1, p.e2);
    println!(
        "errors/tol {:?}",
        errors(&p)
            .unwrap()
            .iter()
            .map(|v| (v * 100.0).round() / 100.0)
            .collect::<Vec<_>>()
    );
}
