//! Rough check of the ABS row of Table 2 with a plain bang-bang ABS written
//! here (not the project's controller): slip band 0.18-0.30, 10 ms lag,
//! 2.5 / 1.1 kN m per front / rear wheel; the initial speed is solved by the
//! secant method for the nominal impact speed.
//! `cargo run --release --example abs_check`
use vdcs_crash::physics::plant::{Maxima, Plant};
use vdcs_crash::physics::vehicle::Inputs;
use vdcs_crash::physics::VehicleParams;

const ABS: [(f64, f64, f64, f64, f64); 5] = [
    (25.0, 0.2306, 17.2676, 5.7222, 1127.298),
    (40.0, 0.4258, 25.4312, 10.2092, 2026.855),
    (55.0, 0.6187, 31.5362, 15.426, 2376.793),
    (70.0, 0.8397, 35.7414, 20.5462, 3275.938),
    (85.0, 1.0798, 39.6217, 26.2699, 3950.203),
];

fn run(p: &VehicleParams, v0: f64, d0: f64) -> Maxima {
    let p = VehicleParams {
        v0,
        d0,
        ..p.clone()
    };
    let mut pl = Plant::new(p, 0.0).unwrap();
    let tmax = [2500.0, 2500.0, 1100.0, 1100.0];
    let mut tb = [0.0f64; 4];
    let mut on = [true; 4];
    let dt = 1e-3;
    for _ in 0..3500 {
        let o = pl.outputs();
        for k in 0..4 {
            if o.vehicle_speed > 1.0 {
                if o.slip[k] > 0.30 {
                    on[k] = false;
                } else if o.slip[k] < 0.18 {
                    on[k] = true;
                }
            } else {
                on[k] = true;
            }
            let target = if on[k] { tmax[k] } else { 0.0 };
            tb[k] += (target - tb[k]) * (dt / 0.010);
        }
        pl.step(
            Inputs {
                brake_torque: tb,
                as_force: [0.0; 4],
            },
            dt,
        )
        .unwrap();
    }
    *pl.maxima()
}

fn main() {
    let p = VehicleParams::default();
    for (v, c, d, th, tha) in ABS {
        let vi = v / 3.6;
        // secant on v0 for the impact speed, with d0 = distance covered in 1.5 s
        // at ~0.95 g of braking (the run starts 1.5 s before the impact)
        let d0 = vi * 1.5 + 0.5 * 0.95 * 9.81 * 1.5 * 1.5;
        let (mut a, mut b) = (vi + 12.0, vi + 15.0);
        let f = |v0: f64| run(&p, v0, d0).impact_speed - vi;
        let (mut fa, mut fb) = (f(a), f(b));
        for _ in 0..12 {
            let c2 = b - fb * (b - a) / (fb - fa);
            a = b;
            fa = fb;
            b = c2;
            fb = f(b);
            if fb.abs() < 1e-4 {
                break;
            }
        }
        let m = run(&p, b, d0);
        println!(
            "| {v} | v0 {:.1} km/h, impact {:.3} s at {:.2} km/h | crush {:.4} ({c}) {:+.1}% | decel {:.2} ({d}) {:+.1}% | pitch {:.2} ({th}) {:+.1}% | pacc {:.0} ({tha}) {:+.1}% |",
            b * 3.6,
            m.impact_time,
            m.impact_speed * 3.6,
            m.crush,
            100.0 * (m.crush / c - 1.0),
            m.decel_g,
            100.0 * (m.decel_g / d - 1.0),
            m.pitch.to_degrees(),
            100.0 * (m.pitch.to_degrees() / th - 1.0),
            m.pitch_acc.to_degrees(),
            100.0 * (m.pitch_acc.to_degrees() / tha - 1.0)
        );
    }
}
