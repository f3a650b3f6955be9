//! Robustness sweep (diagnostic): random parameters and inputs must never
//! panic or produce non-finite outputs; failures must come back as errors.
use vdcs_crash::physics::plant::Plant;
use vdcs_crash::physics::vehicle::Inputs;
use vdcs_crash::physics::{Scenario, VehicleParams};

fn main() {
    let mut seed: u64 = 0x2545F4914F6CDD1D;
    let mut rnd = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut ok, mut failed, mut rejected) = (0, 0, 0);
    for _ in 0..300 {
        let mut p = VehicleParams::default();
        let f = |r: f64| 0.2 + 4.0 * r;
        p.m *= f(rnd());
        p.iyy *= f(rnd());
        p.ks_f *= f(rnd());
        p.c_r *= f(rnd());
        p.e1 *= f(rnd());
        p.e2 *= f(rnd());
        p.rail_lower.k[0] *= f(rnd()) * 10.0;
        p.mu_o = 0.2 + rnd();
        p.v0 = 60.0 * rnd() - 5.0;
        p.d0 = if p.v0 > 0.0 { 3.0 * rnd() } else { 0.0 };
        p.scenario = if rnd() < 0.5 {
            Scenario::Full
        } else {
            Scenario::Offset
        };
        p.offset_side = if rnd() < 0.5 { 1 } else { -1 };
        let tb = 5000.0 * rnd();
        let fa = 20000.0 * (rnd() - 0.5);
        let mut pl = match Plant::new(p, 0.0) {
            Ok(pl) => pl,
            Err(_) => {
                rejected += 1;
                continue;
            }
        };
        let mut good = true;
        for i in 0..2500 {
            let u = Inputs {
                brake_torque: [tb * ((i / 7) % 2) as f64; 4],
                as_force: [fa, fa, -fa, -fa],
            };
            if pl.step(u, 1e-3).is_err() {
                good = false;
                break;
            }
            let o = pl.outputs();
            assert!(
                o.vehicle_speed.is_finite()
                    && o.pitch.is_finite()
                    && o.max.pitch_acc.is_finite()
                    && o.yaw.is_finite()
            );
        }
        if good {
            ok += 1
        } else {
            failed += 1
        }
    }
    println!("ok {ok}, step errors {failed}, rejected at init {rejected}");
}
