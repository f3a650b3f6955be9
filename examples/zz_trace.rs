use vdcs_crash::physics::scenario::run;
use vdcs_crash::physics::{Inputs, Scenario, VehicleParams};
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let v: f64 = args[0].parse::<f64>().unwrap() / 3.6;
    let hinge: f64 = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(7000.0);
    let p = VehicleParams {
        scenario: Scenario::Offset,
        v0: v,
        d0: 1.5 * v,
        e1: 0.1474,
        e2: 0.3403,
        bumper_hinge_moment: hinge,
        ..Default::default()
    };
    let mut last = 0.0;
    let _ = run(p, 1e-3, 3.5, |t, o| {
        if t >= 1.49 && (t < 1.7 || (t * 1000.0).round() as i64 % 20 == 0) {
            if (t * 1000.0).round() as i64 % 2 == 0 {
                println!("{t:.3} crush {:.3} F {:.0} {:.0} {:.0} {:.0} yaw {:.2} yawacc {:.0} brot {:.1} decel {:.1} fz {:.0} {:.0} {:.0} {:.0}", o.front_crush, o.rail_force[0], o.rail_force[1], o.rail_force[2], o.rail_force[3], o.yaw.to_degrees(), o.yaw_acc.to_degrees(), o.bumper_rot.to_degrees(), o.decel_g, o.tyre_load[0], o.tyre_load[1], o.tyre_load[2], o.tyre_load[3]);
            }
        }
        last = o.max.yaw_acc;
        Inputs::default()
    });
}
