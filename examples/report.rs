//! Numbers for docs/model.md: offset results, yaw stages, step-halving
//! sensitivity and timings. `cargo run --release --example report`
use std::time::Instant;
use vdcs_crash::physics::plant::{Maxima, Plant};
use vdcs_crash::physics::scenario::{
    run_free_rolling, run_offset_free_rolling, TABLE2_FREE_ROLLING,
};
use vdcs_crash::physics::vehicle::{EventKind, Inputs};
use vdcs_crash::physics::{Scenario, VehicleParams};

fn rel(a: &Maxima, b: &Maxima) -> f64 {
    let pairs = [
        (a.crush, b.crush),
        (a.decel_g, b.decel_g),
        (a.pitch, b.pitch),
        (a.pitch_acc, b.pitch_acc),
        (a.yaw, b.yaw),
        (a.yaw_rate, b.yaw_rate),
        (a.yaw_acc, b.yaw_acc),
    ];
    pairs
        .iter()
        .filter(|(x, y)| x.abs() + y.abs() > 0.0)
        .map(|(x, y)| (x / y - 1.0).abs())
        .fold(0.0, f64::max)
}

fn main() {
    let p = VehicleParams::default();
    println!("## offset (left side), free rolling");
    println!("| v km/h | crush m (full) | decel g (full) | max pitch deg | max yaw deg | max yaw rate rad/s | max yaw acc rad/s2 | rear lift-off .. touch-down s after impact | mean yaw decel crush-end..touch-down / after, rad/s2 |");
    for (v, ..) in TABLE2_FREE_ROLLING {
        let f = run_free_rolling(&p, v, 1e-3).unwrap();
        let pp = VehicleParams {
            v0: v / 3.6,
            d0: 1.5 * v / 3.6,
            scenario: Scenario::Offset,
            ..p.clone()
        };
        let mut pl = Plant::new(pp, 0.0).unwrap();
        pl.core.keep_log = true;
        let mut hist = Vec::new();
        let mut yaw_hist = Vec::new();
        for _ in 0..3500 {
            pl.step(Inputs::default(), 1e-3).unwrap();
            hist.push((pl.t, pl.outputs().yaw_rate));
            yaw_hist.push(pl.outputs().yaw);
        }
        let m = *pl.maxima();
        let ti = m.impact_time;
        let log = &pl.core.event_log;
        let lift = log
            .iter()
            .find(|(_, e)| *e == EventKind::LiftOff(2) || *e == EventKind::LiftOff(3))
            .map(|x| x.0);
        let down = lift.and_then(|tl| {
            log.iter()
                .find(|(t, e)| {
                    *t > tl && (*e == EventKind::TouchDown(2) || *e == EventKind::TouchDown(3))
                })
                .map(|x| x.0)
        });
        // end of crush: the last rail unload of the first crush
        let t_end = log
            .iter()
            .filter(|(t, e)| matches!(e, EventKind::RailUnload(_)) && *t < ti + 0.3)
            .map(|x| x.0)
            .fold(ti, f64::max);
        let wr = |t: f64| {
            hist.iter()
                .min_by(|a, b| (a.0 - t).abs().partial_cmp(&(b.0 - t).abs()).unwrap())
                .unwrap()
                .1
        };
        let stages = match (lift, down) {
            (Some(_), Some(td)) => {
                let s1 = (wr(t_end) - wr(td)) / (td - t_end);
                let s2 = (wr(td) - wr(td + 0.1)) / 0.1;
                format!("{:.3} / {:.3}", s1, s2)
            }
            _ => {
                let s2 = (wr(t_end) - wr(t_end + 0.1)) / 0.1;
                format!("- / {:.3}", s2)
            }
        };
        let release = log
            .iter()
            .find(|(_, e)| *e == EventKind::PivotRelease)
            .map(|x| x.0)
            .unwrap_or(f64::NAN);
        let yaw_at = |t: f64| yaw_hist[((t / 1e-3).round() as usize).saturating_sub(1)];
        println!(
            "yaw at the edge's release ({:.3} s after impact): {:.2} deg, 0.15 s after impact: {:.2} deg, 0.2 s: {:.2} deg",
            release - ti,
            yaw_at(release).to_degrees(),
            yaw_at(ti + 0.15).to_degrees(),
            yaw_at(ti + 0.2).to_degrees()
        );
        println!(
            "| {v} | {:.3} ({:.3}) | {:.1} ({:.1}) | {:.2} | {:.2} | {:.3} | {:.1} | {} | {} |",
            m.crush,
            f.crush,
            m.decel_g,
            f.decel_g,
            m.pitch.to_degrees(),
            m.yaw.to_degrees(),
            m.yaw_rate,
            m.yaw_acc,
            match (lift, down) {
                (Some(a), Some(b)) => format!("{:.3} .. {:.3}", a - ti, b - ti),
                (Some(a), None) => format!("{:.3} .. -", a - ti),
                _ => "stays down".into(),
            },
            stages
        );
    }
    println!("## step halving (1 ms vs 0.5 ms), largest relative change over the 7 maxima");
    for (v, ..) in TABLE2_FREE_ROLLING {
        let a = run_free_rolling(&p, v, 1e-3).unwrap();
        let b = run_free_rolling(&p, v, 5e-4).unwrap();
        let c = run_offset_free_rolling(&p, v, 1, 1e-3).unwrap();
        let d = run_offset_free_rolling(&p, v, 1, 5e-4).unwrap();
        let e = run_free_rolling(&p, v, 2e-3).unwrap();
        println!(
            "| {v} | full {:.2e} | offset {:.2e} | full 2 ms vs 1 ms {:.2e} |",
            rel(&a, &b),
            rel(&c, &d),
            rel(&e, &a)
        );
    }
    println!("## timing (3.5 s simulated, 1 ms communication step)");
    let t0 = Instant::now();
    let mut n = 0;
    for _ in 0..4 {
        for (v, ..) in TABLE2_FREE_ROLLING {
            run_free_rolling(&p, v, 1e-3).unwrap();
            n += 1;
        }
    }
    println!(
        "full: {:.2} ms/run",
        t0.elapsed().as_secs_f64() * 1e3 / n as f64
    );
    let t0 = Instant::now();
    for (v, ..) in TABLE2_FREE_ROLLING {
        run_offset_free_rolling(&p, v, 1, 1e-3).unwrap();
    }
    println!(
        "offset: {:.2} ms/run",
        t0.elapsed().as_secs_f64() * 1e3 / 5.0
    );
}
