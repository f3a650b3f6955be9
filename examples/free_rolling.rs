//! Free-rolling full-frontal runs at the paper's five speeds against Table 2.
//! `cargo run --release --example free_rolling [comm_step]`
use std::time::Instant;
use vdcs_crash::physics::scenario::{run_free_rolling, run_offset_free_rolling, TABLE2_FREE_ROLLING};
use vdcs_crash::physics::VehicleParams;

fn main() {
    let dt: f64 = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(1e-3);
    let p = VehicleParams::default();
    println!("| v km/h | crush m (paper) | decel g (paper) | pitch deg (paper) | pitch acc deg/s2 (paper) | t_pitch-t_imp | ms/run |");
    for (v, c, d, th, tha) in TABLE2_FREE_ROLLING {
        let t0 = Instant::now();
        let m = run_free_rolling(&p, v, dt).unwrap();
        let ms = t0.elapsed().as_secs_f64() * 1e3;
        let pd = m.pitch.to_degrees();
        let pa = m.pitch_acc.to_degrees();
        println!(
            "| {v} | {:.4} ({c}) {:+.1}% | {:.2} ({d}) {:+.1}% | {:.3} ({th}) {:+.1}% | {:.0} ({tha}) {:+.1}% | {:.3} | {ms:.1} |",
            m.crush,
            100.0 * (m.crush / c - 1.0),
            m.decel_g,
            100.0 * (m.decel_g / d - 1.0),
            pd,
            100.0 * (pd / th - 1.0),
            pa,
            100.0 * (pa / tha - 1.0),
            m.t_pitch - m.impact_time
        );
    }
    if std::env::args().any(|a| a == "offset") {
        for (v, ..) in TABLE2_FREE_ROLLING {
            let m = run_offset_free_rolling(&p, v, 1, dt).unwrap();
            let r = run_offset_free_rolling(&p, v, -1, dt).unwrap();
            println!(
                "offset {v}: crush {:.4} decel {:.2} pitch {:.2} yaw {:.2} deg yawrate {:.2} rad/s | mirrored yaw {:.2}",
                m.crush,
                m.decel_g,
                m.pitch.to_degrees(),
                m.yaw.to_degrees(),
                m.yaw_rate,
                r.yaw.to_degrees()
            );
        }
    }
}
