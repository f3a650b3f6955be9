//! Sensitivity of the offset maxima to the unpublished offset parameters
//! (diagnostic): `cargo run --release --example offset_sweep`
use vdcs_crash::physics::scenario::{run_free_rolling, run_offset_free_rolling};
use vdcs_crash::physics::VehicleParams;

fn row(label: &str, p: &VehicleParams) {
    let mut s = String::new();
    for v in [25.0, 40.0, 55.0, 70.0, 85.0] {
        let o = run_offset_free_rolling(p, v, 1, 1e-3).unwrap();
        let f = run_free_rolling(p, v, 1e-3).unwrap();
        s += &format!(
            " | {:.1} deg {:.2} r/s {:.2} m {:.1}({:.1}) g",
            o.yaw.to_degrees(),
            o.yaw_rate,
            o.crush,
            o.decel_g,
            f.decel_g
        );
    }
    println!("{label}{s}");
}

fn main() {
    let base = VehicleParams::default();
    let args: Vec<String> = std::env::args().collect();
    row("default", &base);
    if args.len() > 1 {
        for h in [0.0, 20e3, 30e3] {
            row(
                &format!("hinge {h}"),
                &VehicleParams {
                    bumper_hinge_moment: h,
                    ..base.clone()
                },
            );
        }
        for r in [0.785, 1.5] {
            row(
                &format!("tear {r}"),
                &VehicleParams {
                    bumper_max_rot: r,
                    ..base.clone()
                },
            );
        }
        for m in [0.7, 1.2] {
            row(
                &format!("mu_lat {m}"),
                &VehicleParams {
                    mu_lat: m,
                    ..base.clone()
                },
            );
        }
        row(
            "ai 0.25 ao 0.55",
            &VehicleParams {
                ai: 0.25,
                ao: 0.55,
                lo: 0.55,
                ..base.clone()
            },
        );
    }
}
