//! Time history of an offset crash (diagnostic):
//! `cargo run --release --example offset_trace [speed_kmh] [every_ms] [edge_force_max_N]`
use vdcs_crash::physics::plant::Plant;
use vdcs_crash::physics::vehicle::Inputs;
use vdcs_crash::physics::{Scenario, VehicleParams};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let v: f64 = a.get(1).and_then(|s| s.parse().ok()).unwrap_or(55.0);
    let every: usize = a.get(2).and_then(|s| s.parse().ok()).unwrap_or(10);
    let d = VehicleParams::default();
    let edge: f64 = a
        .get(3)
        .and_then(|s| s.parse().ok())
        .unwrap_or(d.edge_force_max);
    let p = VehicleParams {
        edge_force_max: edge,
        v0: v / 3.6,
        d0: 0.01,
        scenario: Scenario::Offset,
        ..Default::default()
    };
    let mut pl = Plant::new(p, 0.0).unwrap();
    pl.core.keep_log = true;
    println!("t_ms yaw_acc crush decel_g pitch_deg yaw_deg yaw_rate vy R_kN N_imp_kN F_out_kN F_edge_kN Fz_f Fz_r Ff_f Ff_r phb engaged");
    for i in 0..2000 {
        pl.step(Inputs::default(), 1e-3).unwrap();
        if i % every == 0 {
            let o = pl.outputs();
            let e = pl.eval();
            let veh = &pl.core.veh;
            let nimp: f64 = (0..4)
                .filter(|&i| !veh.rail_via_bumper[i])
                .map(|i| e.rail_force[i])
                .sum();
            let nout: f64 = (0..4)
                .filter(|&i| veh.rail_via_bumper[i])
                .map(|i| e.rail_force[i])
                .sum();
            println!(
                "{:4} {:6.2} {:.3} {:5.1} {:5.2} {:6.2} {:5.2} {:5.2} {:6.1} {:6.1} {:5.1} {:5.1} {:5.0} {:5.0} {:6.0} {:6.0} {:.2} {}",
                i + 1,
                o.yaw_acc,
                o.front_crush,
                o.decel_g,
                o.pitch.to_degrees(),
                o.yaw.to_degrees(),
                o.yaw_rate,
                e.vy,
                e.r_lat / 1e3,
                nimp / 1e3,
                nout / 1e3,
                e.edge_force / 1e3,
                e.fz[0] + e.fz[1],
                e.fz[2] + e.fz[3],
                e.flat[0] + e.flat[1],
                e.flat[2] + e.flat[3],
                o.bumper_rot,
                veh.mode.pivot_engaged
            );
        }
    }
    for (t, e) in &pl.core.event_log {
        if !matches!(e, vdcs_crash::physics::vehicle::EventKind::Breakpoint(_)) {
            println!("# {:.4} {:?}", t, e);
        }
    }
    let m = pl.maxima();
    println!(
        "# max yaw {:.2} deg, yaw rate {:.3}, crush {:.3}, decel {:.1}",
        m.yaw.to_degrees(),
        m.yaw_rate,
        m.crush,
        m.decel_g
    );
}
