//! The four VDCS cases (free rolling, ABS, ABS + anti-pitch, ABS +
//! under-pitch) in the offset scenario, driven by the project's own
//! controllers (src/control) at a 1 ms communication step. The barrier is
//! placed, per case and speed, where the car is after 1.5 s (a first run
//! with the barrier out of reach, then the initial speed is solved by the
//! secant method so that the car meets the barrier at the nominal speed).
//! `cargo run --release --example offset_vdcs [full]`
use vdcs_crash::control::abs::{Abs, AbsInputs, AbsParams};
use vdcs_crash::control::active_suspension::{AsInputs, AsParams, Mode, PitchController};
use vdcs_crash::physics::plant::{Maxima, Plant};
use vdcs_crash::physics::vehicle::Inputs;
use vdcs_crash::physics::{Scenario, VehicleParams};

#[derive(Clone, Copy, PartialEq)]
enum Case {
    Free,
    Abs,
    AntiPitch,
    UnderPitch,
}

const DT: f64 = 1e-3;

/// Run the case; with `far` the barrier is out of reach and the returned
/// value is (distance travelled to the rail that touches first, speed) at 1.5 s.
fn run(
    p: &VehicleParams,
    case: Case,
    v0: f64,
    d0: f64,
    v_imp: f64,
    t_end: f64,
) -> (Plant, f64, f64) {
    let p = VehicleParams {
        v0,
        d0,
        ..p.clone()
    };
    let mut pl = Plant::new(p, 0.0).unwrap();
    pl.core.keep_log = std::env::var("TRACE").is_ok();
    let mut abs = Abs::new(AbsParams::default()).unwrap();
    let mode = match case {
        Case::AntiPitch => Mode::AntiPitch,
        Case::UnderPitch => Mode::UnderPitch,
        _ => Mode::Passive,
    };
    let mut susp = PitchController::new(AsParams {
        mode,
        impact_speed: v_imp,
        ..AsParams::default()
    })
    .unwrap();
    let n = (t_end / DT).round() as usize;
    let (mut dist, mut v15) = (0.0, 0.0);
    for i in 0..n {
        let t = i as f64 * DT;
        let o = pl.outputs();
        if i == 1500 {
            dist = o.distance;
            v15 = o.vehicle_speed;
        }
        let braking = case != Case::Free;
        abs.step(
            t,
            DT,
            &AbsInputs {
                vehicle_speed: o.vehicle_speed,
                wheel_speed: o.wheel_speed,
                enable: braking,
            },
        );
        susp.step(
            t,
            DT,
            &AsInputs {
                pitch: o.pitch,
                pitch_rate: o.pitch_rate,
                susp_defl: o.susp_defl,
                enable: true,
            },
        );
        let u = Inputs {
            brake_torque: if braking { abs.torques() } else { [0.0; 4] },
            as_force: susp.forces(),
        };
        pl.step(u, DT).unwrap();
        if std::env::var("TRACE").is_ok() && d0 < 1e3 && i % 10 == 0 && i >= 1490 {
            let e = pl.eval();
            println!(
                "t {:.3} x' {:.2} pitch {:.2} yaw {:.2} roll {:.2} yr {:.2} z {:.3} fz {:?} u {:?} pivot {} R {:.0} crush {:.3} rails {:?} bumper_off {}",
                pl.t,
                o.vehicle_speed,
                o.pitch.to_degrees(),
                o.yaw.to_degrees(),
                o.roll.to_degrees(),
                o.yaw_rate,
                o.z,
                e.fz.map(|f| f.round()),
                u.as_force.map(|f| f.round()),
                pl.core.veh.mode.pivot_engaged,
                e.r_lat,
                o.front_crush,
                e.rail_force.map(|f| (f / 1e3).round()),
                pl.core.veh.mode.bumper_off
            );
        }
    }
    if std::env::var("TRACE").is_ok() && d0 < 1e3 {
        for (t, e) in &pl.core.event_log {
            println!("# {t:.4} {e:?}");
        }
    }
    (pl, dist, v15)
}

fn case_maxima(p: &VehicleParams, case: Case, v_kmh: f64) -> (Maxima, f64) {
    let vi = v_kmh / 3.6;
    if case == Case::Free {
        let (pl, _, _) = run(p, case, vi, 1.5 * vi, vi, 3.5);
        return (*pl.maxima(), vi);
    }
    let far = 1e4;
    // speed at 1.5 s as a function of the initial speed (barrier out of reach)
    let f = |v0: f64| {
        let (_, _, v) = run(p, case, v0, far, vi, 1.501);
        v - vi
    };
    let (mut a, mut b) = (vi + 12.0, vi + 15.0);
    let (mut fa, mut fb) = (f(a), f(b));
    for _ in 0..20 {
        if fb.abs() < 1e-5 || fb == fa {
            break;
        }
        let c = b - fb * (b - a) / (fb - fa);
        a = b;
        fa = fb;
        b = c;
        fb = f(b);
    }
    let (_, dist, _) = run(p, case, b, far, vi, 1.501);
    let d0 = far - dist;
    let (pl, _, _) = run(p, case, b, d0, vi, 3.5);
    (*pl.maxima(), b)
}

fn main() {
    let full = std::env::args().any(|a| a == "full");
    let p = VehicleParams {
        scenario: if full {
            Scenario::Full
        } else {
            Scenario::Offset
        },
        ..VehicleParams::default()
    };
    println!(
        "## {} frontal: max crush m / decel g / pitch deg / pitch acc deg/s^2 / yaw deg / yaw rate rad/s (impact speed km/h)",
        if full { "full" } else { "offset" }
    );
    if let Ok(v) = std::env::var("TRACE") {
        let case = match std::env::var("CASE").as_deref() {
            Ok("abs") => Case::Abs,
            Ok("ap") => Case::AntiPitch,
            Ok("free") => Case::Free,
            _ => Case::UnderPitch,
        };
        case_maxima(&p, case, v.parse().unwrap());
        return;
    }
    for v in [25.0, 40.0, 55.0, 70.0, 85.0] {
        for (case, name) in [
            (Case::Free, "free"),
            (Case::Abs, "ABS"),
            (Case::AntiPitch, "ABS+AP"),
            (Case::UnderPitch, "ABS+UP"),
        ] {
            let (m, v0) = case_maxima(&p, case, v);
            println!(
                "| {v} | {name} | v0 {:.1} | {:.3} | {:.1} | {:.2} | {:.0} | {:.1} | {:.2} | impact {:.2} km/h at {:.3} s |",
                v0 * 3.6,
                m.crush,
                m.decel_g,
                m.pitch.to_degrees(),
                m.pitch_acc.to_degrees(),
                m.yaw.to_degrees(),
                m.yaw_rate,
                m.impact_speed * 3.6,
                m.impact_time
            );
        }
    }
}
