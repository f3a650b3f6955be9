//! Diagnostic: is the speed after 1.5 s of constant braking a smooth
//! function of the initial speed? (second differences over tiny steps)
use vdcs_crash::physics::scenario::run;
use vdcs_crash::physics::vehicle::Inputs;
use vdcs_crash::physics::VehicleParams;
fn main() {
    let f = |v0: f64| {
        let p = VehicleParams {
            v0,
            d0: 1e4,
            ..Default::default()
        };
        run(p, 1e-3, 1.5, |_, _| Inputs {
            brake_torque: [1500.0, 1500.0, 600.0, 600.0],
            as_force: [0.0; 4],
        })
        .unwrap()
        .outputs()
        .vehicle_speed
    };
    let h = 1e-3;
    let mut worst: f64 = 0.0;
    for k in 0..20 {
        let v = 25.0 + 0.05 * k as f64;
        let d2 = f(v + h) - 2.0 * f(v) + f(v - h);
        worst = worst.max(d2.abs());
    }
    println!("largest second difference over 1 mm/s steps: {worst:e} m/s (slope ~1)");
}
