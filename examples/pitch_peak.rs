//! Where the controlled cases' nose-down pitch-acceleration peak comes from:
//! the pitch-moment balance at that instant (rails, passive suspension,
//! active forces, tyres and brakes) and the four actuator forces, full
//! frontal, for the four VDCS cases. The pure-Rust plant and controllers are
//! coupled as the study couples the FMUs (1 ms, the controllers on their own
//! clock); v0 and d0 come from a study's runs.csv, so the impact is the
//! study's.
//!
//! `cargo run --release --quiet --bin study -- --out /tmp/pp --scenarios full --speeds 25,70 --threads 1 --no-figures --no-ssp`
//! `cargo run --release --example pitch_peak -- /tmp/pp/runs.csv [history.csv] [--set NAME=VALUE ...]`
//!
//! The optional history CSV gets, per case and speed, the time from the
//! impact, the pitch acceleration, the upper and lower rails' forces and the
//! pitch moments, every millisecond from 20 ms before to 150 ms after the
//! impact (docs/img/pitch_acc_70kmh.png is drawn from it by
//! python -m vdcs_crash.figures). `--set` changes an active-suspension
//! parameter by its FMU name (`AsParams::set`, e.g. crash_lead) for both controlled cases.
//! `--no-brakes-after-contact` is a diagnostic, not a controller: the plant
//! gets no brake torque from the first contact on (what the brakes' reaction
//! costs at the peak, docs/controllers.md section 7).
use std::io::Write;
use vdcs_crash::control::abs::{Abs, AbsInputs, AbsParams};
use vdcs_crash::control::active_suspension::{AsInputs, AsParams, Mode, PitchController};
use vdcs_crash::physics::vehicle::Inputs;
use vdcs_crash::physics::{Plant, Scenario, VehicleParams};

const H: f64 = 1e-3;
const G_DEG: f64 = 180.0 / std::f64::consts::PI;

/// One communication point of the crash.
struct Row {
    t: f64,
    pitch: f64,
    pitch_acc: f64,
    rail_upper: f64,
    rail_lower: f64,
    m_rail: f64,
    m_susp: f64,
    m_active: f64,
    m_tyre: f64,
    force: [f64; 4],
    brake: [f64; 4],
}

fn params(mode: Mode, impact_speed: f64, sets: &[(String, f64)]) -> AsParams {
    let mut p = AsParams {
        mode,
        impact_speed,
        ..AsParams::default()
    };
    for (name, value) in sets {
        p.set(name, *value)
            .unwrap_or_else(|e| panic!("--set {name}: {e}"));
    }
    p
}

/// The pitch moments (N m, positive nose-down) of the plant's state now.
fn row(plant: &Plant, t: f64, force: [f64; 4]) -> Row {
    let p = &plant.core.veh.p;
    let e = plant.eval();
    let o = plant.outputs();
    let ct = o.pitch.cos();
    let hz = p.h + o.z;
    let xk = plant.core.veh.wheel_x;
    let m_active: f64 = (0..4).map(|k| -xk[k] * ct * force[k]).sum();
    let m_support: f64 = (0..4).map(|k| -xk[k] * ct * e.fz[k]).sum();
    let m_tyre: f64 = (0..4)
        .map(|k| (hz - p.rw) * e.fb[k] + e.tb_applied[k])
        .sum();
    let m_total = p.iyy * e.pitch_acc;
    Row {
        t,
        pitch: o.pitch * G_DEG,
        pitch_acc: e.pitch_acc * G_DEG,
        rail_upper: e.rail_force[0] + e.rail_force[1],
        rail_lower: e.rail_force[2] + e.rail_force[3],
        m_rail: m_total - m_support - m_tyre,
        m_susp: m_support - m_active,
        m_active,
        m_tyre,
        force,
        brake: e.tb_applied,
    }
}

/// Run one case from the trigger to 0.2 s after the impact; the rows from
/// 20 ms before the impact on, times from the impact.
fn run(
    case: &str,
    v0: f64,
    d0: f64,
    kmh: f64,
    sets: &[(String, f64)],
    release: bool,
) -> (Vec<Row>, f64) {
    let vp = VehicleParams {
        v0,
        d0,
        scenario: Scenario::Full,
        ..VehicleParams::default()
    };
    let mut plant = Plant::new(vp, 0.0).unwrap();
    let braking = case != "free_rolling";
    let mode = match case {
        "anti_pitch" => Mode::AntiPitch,
        "under_pitch" => Mode::UnderPitch,
        _ => Mode::Passive,
    };
    let mut abs = Abs::new(AbsParams::default()).unwrap();
    let mut susp = PitchController::new(params(mode, kmh / 3.6, sets)).unwrap();
    let mut rows = Vec::new();
    let mut impact = None;
    for i in 0..1800 {
        let t = i as f64 * H;
        let o = plant.outputs();
        if impact.is_none() && o.contact {
            impact = Some(t);
        }
        let ai = AbsInputs {
            vehicle_speed: o.vehicle_speed,
            wheel_speed: o.wheel_speed,
            enable: braking,
        };
        let si = AsInputs {
            pitch: o.pitch,
            pitch_rate: o.pitch_rate,
            susp_defl: o.susp_defl,
            enable: true,
        };
        // Jacobi: the plant gets what the controllers output at t
        let brakes_on = braking && !(release && impact.is_some());
        let u = Inputs {
            brake_torque: if brakes_on { abs.torques() } else { [0.0; 4] },
            as_force: susp.forces(),
        };
        abs.step(t, H, &ai);
        susp.step(t, H, &si);
        if t > 1.45 {
            rows.push(row(&plant, t, u.as_force));
        }
        plant.step(u, H).unwrap();
    }
    let t0 = impact.expect("no impact");
    let max_pitch = rows
        .iter()
        .map(|r| r.pitch)
        .fold(f64::NEG_INFINITY, f64::max);
    let rows = rows
        .into_iter()
        .filter(|r| r.t >= t0 - 0.0205 && r.t <= t0 + 0.1505)
        .map(|r| Row { t: r.t - t0, ..r })
        .collect();
    (rows, max_pitch)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let runs = args
        .first()
        .expect("usage: pitch_peak runs.csv [history.csv] [--set N=V]");
    let mut out = None;
    let mut sets = Vec::new();
    let mut release = false;
    let mut it = args[1..].iter();
    while let Some(a) = it.next() {
        if a == "--no-brakes-after-contact" {
            release = true;
        } else if a == "--set" {
            let kv = it.next().expect("--set NAME=VALUE");
            let (k, v) = kv.split_once('=').expect("--set NAME=VALUE");
            sets.push((k.to_string(), v.parse::<f64>().expect("a number")));
        } else {
            out = Some(std::fs::File::create(a).unwrap());
        }
    }
    if let Some(f) = out.as_mut() {
        writeln!(f, "case,speed_kmh,t_ms,pitch_acc_deg_s2,rail_upper_kN,rail_lower_kN,m_rail_kNm,m_susp_kNm,m_active_kNm,m_tyre_kNm").unwrap();
    }
    println!("| case | km/h | peak deg/s^2 | t after impact ms | actuators fR fL rR rL (/2000 N, + pushes up) | active nose-up kN m | rails kN m | passive susp kN m | tyres+brakes kN m | brake torques fR fL rR rL kN m | max pitch deg (to 0.3 s after contact) |");
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    for line in std::fs::read_to_string(runs).unwrap().lines().skip(1) {
        let c: Vec<&str> = line.split(',').collect();
        if c[0] != "full" {
            continue;
        }
        let (case, kmh) = (c[1], c[2].parse::<f64>().unwrap());
        let (v0, d0) = (c[3].parse::<f64>().unwrap(), c[4].parse::<f64>().unwrap());
        let (rows, max_pitch) = run(case, v0, d0, kmh, &sets, release);
        let peak = rows
            .iter()
            .filter(|r| r.t >= 0.0)
            .max_by(|a, b| a.pitch_acc.total_cmp(&b.pitch_acc))
            .unwrap();
        let f = peak.force.map(|x| format!("{:+.2}", x / 2000.0));
        println!(
            "| {case} | {kmh} | {:.0} | {:.0} | {} | {:.1} | {:.1} | {:.1} | {:.1} | {} | {:.2} |",
            peak.pitch_acc,
            peak.t * 1e3,
            f.join(" "),
            -peak.m_active / 1e3,
            peak.m_rail / 1e3,
            peak.m_susp / 1e3,
            peak.m_tyre / 1e3,
            peak.brake.map(|b| format!("{:.2}", b / 1e3)).join(" "),
            max_pitch
        );
        if let Some(f) = out.as_mut() {
            for r in &rows {
                writeln!(
                    f,
                    "{case},{kmh},{:.1},{:.2},{:.3},{:.3},{:.3},{:.3},{:.3},{:.3}",
                    r.t * 1e3,
                    r.pitch_acc,
                    r.rail_upper / 1e3,
                    r.rail_lower / 1e3,
                    r.m_rail / 1e3,
                    r.m_susp / 1e3,
                    r.m_active / 1e3,
                    r.m_tyre / 1e3
                )
                .unwrap();
            }
        }
    }
}
