//! Which impact speeds lift the rear wheels (full frontal, free rolling).
use vdcs_crash::physics::plant::Plant;
use vdcs_crash::physics::vehicle::Inputs;
use vdcs_crash::physics::VehicleParams;
fn main() {
    for v in [25.0, 30.0, 35.0, 40.0, 45.0, 50.0, 55.0, 70.0, 85.0] {
        let p = VehicleParams {
            v0: v / 3.6,
            d0: 0.1,
            ..Default::default()
        };
        let mut pl = Plant::new(p, 0.0).unwrap();
        let mut min_rear = f64::INFINITY;
        for _ in 0..800 {
            pl.step(Inputs::default(), 1e-3).unwrap();
            min_rear = min_rear.min(pl.outputs().tyre_load[2]);
        }
        println!(
            "{v} km/h: rear lift-offs {} (min rear load {:.0} N)",
            pl.core.n_liftoff, min_rear
        );
    }
}
