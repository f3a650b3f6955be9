//! Energy bookkeeping of an offset crash (diagnostic): kinetic + potential +
//! rail work + tyre/damper/brake dissipation, with the bumper hinge off.
use vdcs_crash::physics::plant::Plant;
use vdcs_crash::physics::vehicle::Inputs;
use vdcs_crash::physics::{Scenario, VehicleParams};

fn main() {
    for (v, hinge, tb) in [
        (40.0, 0.0, 0.0),
        (55.0, 0.0, 0.0),
        (55.0, 10e3, 0.0),
        (85.0, 10e3, 0.0),
        (55.0, 10e3, 1500.0),
    ] {
        let p = VehicleParams {
            v0: v / 3.6,
            d0: 0.1,
            scenario: Scenario::Offset,
            bumper_hinge_moment: hinge,
            ..Default::default()
        };
        let mut pl = Plant::new(p, 0.0).unwrap();
        let e0 = pl.core.veh.mechanical_energy(&pl.y);
        let mut worst: f64 = 0.0;
        for i in 0..1500 {
            pl.step(
                Inputs {
                    brake_torque: [tb, tb, 0.4 * tb, 0.4 * tb],
                    as_force: [0.0; 4],
                },
                1e-3,
            )
            .unwrap();
            let y = &pl.y;
            let diss = vdcs_crash::physics::plant::dissipated(y);
            let bal = pl.core.veh.mechanical_energy(y) + diss - e0;
            worst = worst.max(bal.abs());
            if i % 50 == 0 && i > 380 && v == 85.0 && std::env::var("TRACE").is_ok() {
                let o = pl.outputs();
                println!("t {:.3} bal {:+.0} yaw {:.1} yr {:.2} roll {:.2} vx {:.2} rails {:?} phb {:.2}", pl.t, bal, o.yaw.to_degrees(), o.yaw_rate, o.roll.to_degrees(), o.vehicle_speed, o.rail_force.map(|f| (f / 1e3).round()), o.bumper_rot);
            }
        }
        println!(
            "{v} km/h hinge {hinge} brake {tb}: worst balance error {:.1} J of {:.0} J ({:.2} %)",
            worst,
            e0,
            100.0 * worst / e0
        );
    }
}
