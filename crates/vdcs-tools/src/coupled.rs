//! The pure-Rust coupling of the plant with the controllers (no FMI), the
//! way a co-simulation master couples the FMUs: Jacobi, 1 ms communication
//! step, the controllers' outputs held over each step: the reference the
//! FMU study is compared with. Used by the test tests/vdcs_coupled.rs and
//! the example examples/coupled_table.rs (the print-only exploration entry
//! points: the Table 2 rows reached, a time history of one run; the
//! `VDCS_*` environment variables read here are that exploration's knobs).

use crate::study::paper::{table2, Metric};
use vdcs_crash::control::abs::{Abs, AbsInputs, AbsParams};
use vdcs_crash::control::active_suspension::{ActiveSuspension, AsInputs, AsParams, Mode};
use vdcs_crash::physics::plant::Outputs;
use vdcs_crash::physics::{Inputs, Plant, Scenario, VehicleParams};

pub const H: f64 = 1e-3;
pub const PRE_IMPACT: f64 = 1.5;
pub const POST_IMPACT: f64 = 1.0;
pub const SPEEDS: [f64; 5] = [25.0, 40.0, 55.0, 70.0, 85.0];

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Case {
    FreeRolling,
    Abs,
    AntiPitch,
    UnderPitch,
}

pub const CASES: [Case; 4] = [
    Case::FreeRolling,
    Case::Abs,
    Case::AntiPitch,
    Case::UnderPitch,
];

/// The paper's Table 2 (full frontal), as `study::paper` holds it: per
/// case, per speed, (crush m, decel g, pitch deg, pitch acc deg/s^2).
pub fn paper(case: Case) -> [(f64, f64, f64, f64); 5] {
    let case = match case {
        Case::FreeRolling => crate::study::Case::FreeRolling,
        Case::Abs => crate::study::Case::Abs,
        Case::AntiPitch => crate::study::Case::AntiPitch,
        Case::UnderPitch => crate::study::Case::UnderPitch,
    };
    let cell = |metric: Metric, speed: usize| table2(metric, case, speed).unwrap();
    std::array::from_fn(|k| {
        (
            cell(Metric::Crush, k),
            cell(Metric::Deceleration, k),
            cell(Metric::Pitch, k),
            cell(Metric::PitchAcc, k),
        )
    })
}

/// Exploration only (retuning the defaults): VDCS_AS="name=value,..."
/// overrides active suspension parameters by their FMU names
/// (`AsParams::set`, SI units: rad, rad/s, m/s), e.g.
/// `VDCS_AS=pitch_error_range=0.05,crash_lead=0.02`; `rEJ=v` sets the rule
/// of error set E and rate set J (0..4).
pub fn explore_overrides(p: &mut AsParams) {
    let Ok(spec) = std::env::var("VDCS_AS") else {
        return;
    };
    for kv in spec.split(',') {
        let (k, v) = kv.split_once('=').unwrap();
        let v: f64 = v.parse().unwrap();
        let b = k.as_bytes();
        if k.len() == 3 && b[0] == b'r' && b[1].is_ascii_digit() && b[2].is_ascii_digit() {
            p.rules[(b[1] - b'0') as usize][(b[2] - b'0') as usize] = v as i32;
        } else {
            p.set(k, v).unwrap_or_else(|e| panic!("VDCS_AS: {e}"));
        }
    }
}

/// Exploration only: VDCS_ABS="name=value,..." overrides ABS parameters by
/// their FMU names (`AbsParams::set`), e.g. `VDCS_ABS=max_torque_front=2000`.
pub fn explore_abs_overrides(p: &mut AbsParams) {
    let Ok(spec) = std::env::var("VDCS_ABS") else {
        return;
    };
    for kv in spec.split(',') {
        let (k, v) = kv.split_once('=').unwrap();
        let v: f64 = v.parse().unwrap();
        p.set(k, v).unwrap_or_else(|e| panic!("VDCS_ABS: {e}"));
    }
}

pub struct Controllers {
    pub abs: Option<Abs>,
    pub susp: Option<ActiveSuspension>,
    /// Time of the last controller step (for the exploration switch below).
    pub t: f64,
}

/// Exploration only: VDCS_AS_OFF_AFTER=t zeroes the active suspension's
/// forces after t (to separate what it does during the crash).
pub fn as_off_after() -> f64 {
    std::env::var("VDCS_AS_OFF_AFTER").map_or(f64::INFINITY, |v| v.parse().unwrap())
}

impl Controllers {
    fn new(case: Case, impact_speed: f64) -> Self {
        let abs = (case != Case::FreeRolling).then(|| {
            let mut p = AbsParams::default();
            explore_abs_overrides(&mut p);
            Abs::new(p).unwrap()
        });
        let mode = match case {
            Case::AntiPitch => Some(Mode::AntiPitch),
            Case::UnderPitch => Some(Mode::UnderPitch),
            _ => None,
        };
        let susp = mode.map(|mode| {
            let mut p = AsParams {
                mode,
                impact_speed,
                ..AsParams::default()
            };
            explore_overrides(&mut p);
            ActiveSuspension::new(p).unwrap()
        });
        Controllers { abs, susp, t: 0.0 }
    }

    fn outputs(&self) -> Inputs {
        Inputs {
            brake_torque: self.abs.as_ref().map_or([0.0; 4], |a| a.torques()),
            as_force: match &self.susp {
                Some(s) if self.t < as_off_after() => s.forces(),
                _ => [0.0; 4],
            },
        }
    }

    fn step(&mut self, t: f64, y: &Outputs) {
        self.t = t + H;
        if let Some(a) = &mut self.abs {
            let u = AbsInputs {
                vehicle_speed: y.vehicle_speed,
                wheel_speed: y.wheel_speed,
                enable: true,
            };
            a.step(t, H, &u);
        }
        if let Some(s) = &mut self.susp {
            let u = AsInputs {
                pitch: y.pitch,
                pitch_rate: y.pitch_rate,
                susp_defl: y.susp_defl,
                enable: true,
            };
            s.step(t, H, &u);
        }
    }
}

/// What one run reports.
#[derive(Debug, Clone, Copy)]
pub struct Row {
    pub crush: f64,
    pub decel_g: f64,
    /// Largest nose-down pitch, deg.
    pub pitch: f64,
    /// Largest |pitch acceleration|, deg/s^2.
    pub pitch_acc: f64,
    /// Pitch (deg), pitch rate (deg/s) and front active force (N) at the
    /// impact.
    pub pitch_at_impact: f64,
    pub rate_at_impact: f64,
    pub force_at_impact: f64,
    pub v0_kmh: f64,
    /// Times of the largest pitch and pitch acceleration after the impact, ms.
    pub t_pitch_ms: f64,
    pub t_acc_ms: f64,
}

/// Run `case` from t = 0 with initial speed `v0` and gap `d0` to `t_end`.
/// Returns the plant, the largest nose-down pitch and (pitch, pitch rate,
/// front active force) at 1.5 s.
///
/// Also checks that the plant never keeps a wheel in the air while its
/// suspension pushes it onto the road with more than 500 N: the plant
/// locates lift-off and touch-down as sign changes inside a step, and an
/// active force that changes at a step boundary can move the tyre support
/// across zero there (seen: a rear wheel left airborne with the suspension
/// compressed by a metre, the car then flips over).
/// The scenario of the exploration entry points (`table`, `trace_one`):
/// VDCS_OFFSET set for the offset impact.
pub fn env_scenario() -> Scenario {
    if std::env::var("VDCS_OFFSET").is_ok() {
        Scenario::Offset
    } else {
        Scenario::Full
    }
}

pub fn run(
    scenario: Scenario,
    case: Case,
    v0: f64,
    d0: f64,
    impact_speed: f64,
    t_end: f64,
) -> (Plant, f64, [f64; 3]) {
    let p = VehicleParams {
        v0,
        d0,
        scenario,
        ..VehicleParams::default()
    };
    let mut plant = Plant::new(p, 0.0).unwrap();
    let mut c = Controllers::new(case, impact_speed);
    let n = (t_end / H).round() as usize;
    let (mut pitch_max, mut at_impact) = (f64::NEG_INFINITY, [0.0; 3]);
    for i in 0..n {
        let t = i as f64 * H;
        let y = plant.outputs();
        if i == (PRE_IMPACT / H).round() as usize {
            at_impact = [y.pitch, y.pitch_rate, c.outputs().as_force[0]];
        }
        pitch_max = pitch_max.max(y.pitch);
        let e = plant.eval();
        for k in 0..4 {
            assert!(
                !(plant.core.veh.mode.airborne[k] && e.support_raw[k] > 500.0),
                "{case:?} v0 {v0}: plant bug at t = {t:.3} s: wheel {k} airborne with a support \
                 of {:.0} N (lift-off / touch-down is not re-checked when the inputs change at a \
                 step boundary)",
                e.support_raw[k]
            );
        }
        let u = c.outputs();
        if trace() && t > trace_from() && d0 < 1e3 && i % 2 == 0 {
            let ph: Vec<i32> = c.abs.as_ref().map_or(vec![], |a| {
                a.wheels.iter().map(|w| w.phase.code()).collect()
            });
            println!(
                "{t:.3} v {:7.3} ax {:6.2}g crush {:.3} pitch {:6.2} acc {:7.1} as {:?} defl {:?} tb {:?} fb {:?} fz {:?} slip {:?} ph {:?} rails {:?}",
                y.vehicle_speed,
                y.decel_g,
                y.front_crush,
                y.pitch.to_degrees(),
                y.pitch_acc.to_degrees(),
                u.as_force.map(|x| x.round()),
                y.susp_defl.map(|x| (x * 1000.0).round()),
                u.brake_torque.map(|x| x.round()),
                y.tyre_force.map(|x| x.round()),
                y.tyre_load.map(|x| x.round()),
                y.slip.map(|x| (x * 100.0).round() / 100.0),
                ph,
                y.rail_force.map(|x| (x / 1000.0).round()),
            );
        }
        plant
            .step(u, H)
            .unwrap_or_else(|e| panic!("{case:?} t = {}: {}", e.reached_time, e.reason));
        c.step(t, &y);
    }
    pitch_max = pitch_max.max(plant.outputs().pitch);
    (plant, pitch_max, at_impact)
}

/// Speed at PRE_IMPACT and the gap that makes the first rail touch the
/// barrier then (the rail ends move with the pitch, so this is not just the
/// body's travel), barrier out of reach.
pub fn approach(case: Case, v0: f64, impact_speed: f64) -> (f64, f64) {
    let far = 1e4;
    // before the contact the scenario plays no part
    let (plant, _, _) = run(Scenario::Full, case, v0, far, impact_speed, PRE_IMPACT);
    let defl = plant.eval().rail_defl;
    let closest = defl.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    (plant.outputs().vehicle_speed, far + closest)
}

/// One case at one nominal impact speed (km/h): the initial speed is solved
/// (secant) so that the car meets the barrier at PRE_IMPACT with the nominal
/// speed; the gap is the distance it travels by then.
pub fn crash(scenario: Scenario, case: Case, kmh: f64) -> Row {
    let v_imp = kmh / 3.6;
    let (v0, d0) = if case == Case::FreeRolling {
        (v_imp, PRE_IMPACT * v_imp)
    } else {
        // Bracketed secant (Illinois): the ABS switching makes the final
        // speed a slightly discontinuous function of v0, which can throw a
        // plain secant off.
        let f = |v0: f64| approach(case, v0, v_imp).0 - v_imp;
        let (mut a, mut b) = (
            v_imp + 0.7 * 9.81 * PRE_IMPACT,
            v_imp + 1.1 * 9.81 * PRE_IMPACT,
        );
        let (mut fa, mut fb) = (f(a), f(b));
        assert!(
            fa < 0.0 && fb > 0.0,
            "{case:?} {kmh}: no bracket ({fa}, {fb})"
        );
        let mut side = 0;
        for _ in 0..60 {
            if fb.abs() < 1e-3 || (b - a).abs() < 1e-9 {
                break;
            }
            let c = b - fb * (b - a) / (fb - fa);
            let fc = f(c);
            if fc > 0.0 {
                b = c;
                fb = fc;
                if side == 1 {
                    fa *= 0.5;
                }
                side = 1;
            } else {
                a = c;
                fa = fc;
                if side == -1 {
                    fb *= 0.5;
                }
                side = -1;
            }
            if fa.abs() < fb.abs() && fa.abs() < 1e-3 {
                std::mem::swap(&mut a, &mut b);
                std::mem::swap(&mut fa, &mut fb);
                break;
            }
        }
        assert!(
            fb.abs() < 2e-2,
            "{case:?} {kmh}: impact speed not reached ({fb} m/s off)"
        );
        (b, approach(case, b, v_imp).1)
    };
    let (plant, pitch_max, at_impact) =
        run(scenario, case, v0, d0, v_imp, PRE_IMPACT + POST_IMPACT);
    let m = plant.maxima();
    assert!(
        (m.impact_speed - v_imp).abs() < 5e-2 && (m.impact_time - PRE_IMPACT).abs() < 1e-3,
        "{case:?} {kmh}: impact at {} s, {} m/s",
        m.impact_time,
        m.impact_speed
    );
    Row {
        crush: m.crush,
        decel_g: m.decel_g,
        pitch: pitch_max.to_degrees(),
        pitch_acc: m.pitch_acc.to_degrees(),
        pitch_at_impact: at_impact[0].to_degrees(),
        rate_at_impact: at_impact[1].to_degrees(),
        force_at_impact: at_impact[2],
        v0_kmh: v0 * 3.6,
        t_pitch_ms: 1e3 * (m.t_pitch - m.impact_time),
        t_acc_ms: 1e3 * (m.t_pitch_acc - m.impact_time),
    }
}

pub fn trace_from() -> f64 {
    std::env::var("VDCS_TRACE_FROM").map_or(PRE_IMPACT - 0.05, |v| v.parse().unwrap())
}

pub fn trace() -> bool {
    std::env::var("VDCS_TRACE").is_ok()
}
