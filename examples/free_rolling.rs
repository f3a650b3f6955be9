//! Free-rolling full-frontal runs at the paper's five speeds against Table 2.
//! `cargo run --release --example free_rolling [comm_step]`
use std::time::Instant;
use vdcs_crash::physics::scenario::{
    run_free_rolling, run_offset_free_rolling, TABLE2_FREE_ROLLING,
};
use vdcs_crash::physics::VehicleParams;

fn main() {
    if std::env::args().any(|a| a == "debug") {
        debug_run(55.0);
        return;
    }
    if std::env::args().any(|a| a == "doff") {
        debug_offset(55.0);
        return;
    }
    let dt: f64 = std::env::args()
        .nth(1)
        .map(|s| s.parse().unwrap())
        .unwrap_or(1e-3);
    let mut p = VehicleParams::default();
    if let Ok(b) = std::env::var("BMAX") {
        p.bumper_max_rot = b.parse().unwrap();
    }
    if let Ok(b) = std::env::var("RTOL") {
        p.rtol = b.parse().unwrap();
    }
    if let Ok(b) = std::env::var("SLIP") {
        p.slip_v_eps = b.parse().unwrap();
    }
    if let Ok(b) = std::env::var("BHM") {
        p.bumper_hinge_moment = b.parse().unwrap();
    }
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

#[allow(dead_code)]
pub fn debug_run(v: f64) {
    use vdcs_crash::physics::plant::Plant;
    use vdcs_crash::physics::vehicle::Inputs;
    let p = VehicleParams {
        v0: v / 3.6,
        d0: 1.5 * v / 3.6,
        ..Default::default()
    };
    let mut pl = Plant::new(p, 0.0).unwrap();
    pl.core.keep_log = true;
    for i in 0..3500 {
        pl.step(Inputs::default(), 1e-3).unwrap();
        let o = pl.outputs();
        if i % 10 == 0 && (1490..1800).contains(&i) {
            println!(
                "t {:.3} v {:.3} crush {:.4} dec {:.2} th {:.3} thacc {:.0} fz {:?} w {:?}",
                pl.t,
                o.vehicle_speed,
                o.front_crush,
                o.decel_g,
                o.pitch.to_degrees(),
                o.pitch_acc.to_degrees(),
                o.tyre_load.map(|x| x.round()),
                o.wheel_speed.map(|x| (x * 10.0).round() / 10.0)
            );
        }
    }
    for (t, e) in pl.core.event_log.iter().take(60) {
        println!("{t:.6} {e:?}");
    }
    println!("{:?} stats {:?}", pl.core.max, pl.stats);
}

#[allow(dead_code)]
pub fn debug_offset(v: f64) {
    use vdcs_crash::physics::plant::Plant;
    use vdcs_crash::physics::vehicle::Inputs;
    let p = VehicleParams {
        v0: v / 3.6,
        d0: 1.5 * v / 3.6,
        scenario: vdcs_crash::physics::Scenario::Offset,
        ..Default::default()
    };
    let mut pl = Plant::new(p, 0.0).unwrap();
    pl.core.keep_log = true;
    for i in 0..3500 {
        if pl.step(Inputs::default(), 1e-3).is_err() {
            println!("fail at {}", pl.t);
            break;
        }
        let o = pl.outputs();
        if i % 20 == 0 && (1490..3500).contains(&i) {
            println!("t {:.3} v {:.3} crush {:.4} dec {:.2} th {:.2} yaw {:.2} yr {:.3} ya {:.1} roll {:.2} phb {:.2} fz {:?} rails {:?}", pl.t, o.vehicle_speed, o.front_crush, o.decel_g, o.pitch.to_degrees(), o.yaw.to_degrees(), o.yaw_rate, o.yaw_acc, o.roll.to_degrees(), o.bumper_rot.to_degrees(), o.tyre_load.map(|x| x.round()), o.rail_force.map(|x| (x/1000.0).round()));
        }
    }
    for (t, e) in pl.core.event_log.iter().take(40) {
        println!("{t:.6} {e:?}");
    }
    println!("{:?} stats {:?}", pl.core.max, pl.stats);
}
