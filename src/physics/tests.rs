//! Whole-model physics tests (run them with `cargo test --release`).

use super::params::{Formulation, Scenario, VehicleParams, G};
use super::plant::Plant;
use super::scenario::{run, run_free_rolling, run_offset_free_rolling, TABLE2_FREE_ROLLING};
use super::vehicle::{ix, EventKind, Inputs};

/// The defaults with the rigid-body equations: the energy balance and the
/// barrier edge's constraint are properties of that formulation.
fn rigid() -> VehicleParams {
    VehicleParams {
        formulation: Formulation::RigidBody,
        ..Default::default()
    }
}

fn free() -> impl FnMut(f64, &super::plant::Outputs) -> Inputs {
    |_, _| Inputs::default()
}

fn dissipated(p: &Plant) -> f64 {
    super::plant::dissipated(&p.y)
}

#[test]
fn energy_balance_free_rolling() {
    for v in [25.0, 85.0] {
        let p = VehicleParams {
            v0: v / 3.6,
            d0: 0.2,
            ..rigid()
        };
        let mut plant = Plant::new(p, 0.0).unwrap();
        let e0 = plant.core.veh.mechanical_energy(&plant.y);
        // translational plus wheel-spin kinetic energy
        let ke0 =
            0.5 * 1200.0 * (v / 3.6f64).powi(2) + 4.0 * 0.5 * 1.0 * (v / 3.6 / 0.3f64).powi(2);
        let mut worst: f64 = 0.0;
        for _ in 0..1500 {
            plant.step(Inputs::default(), 1e-3).unwrap();
            let bal = plant.core.veh.mechanical_energy(&plant.y) + dissipated(&plant) - e0;
            worst = worst.max(bal.abs());
        }
        // the rails took most of the kinetic energy, the rest went into
        // tyre slip and the dampers; the balance closes to 0.1 %
        let rails = plant.y[ix::E_RAIL];
        assert!(
            rails > 0.8 * ke0 && rails < ke0,
            "rail work {rails} of {ke0}"
        );
        assert!(
            worst < 1e-3 * ke0,
            "{v} km/h: energy balance off by {worst} J of {ke0} J"
        );
        // the rail work equals the area under each rail's curve up to its
        // largest deformation (rigid unloading: nothing returned)
        let veh = &plant.core.veh;
        let area: f64 = (0..4)
            .map(|i| {
                let c = if i < 2 {
                    &veh.p.rail_upper
                } else {
                    &veh.p.rail_lower
                };
                c.energy(veh.mode.rails[i].dmax)
            })
            .sum();
        assert!(
            (area - rails).abs() < 0.02 * rails,
            "area {area} vs work {rails}"
        );
    }
}

#[test]
fn static_equilibrium_stays_at_rest() {
    for formulation in [Formulation::Paper, Formulation::RigidBody] {
        let p = VehicleParams {
            v0: 0.0,
            d0: 0.0,
            formulation,
            ..Default::default()
        };
        let plant = run(p, 1e-3, 2.0, free()).unwrap();
        for i in 0..ix::E_RAIL {
            assert!(
                plant.y[i].abs() < 1e-9 || i == ix::X,
                "{formulation:?}: state {i} = {}",
                plant.y[i]
            );
        }
        assert!((plant.y[ix::X] + VehicleParams::default().l_front()).abs() < 1e-12);
        // resting on the barrier plane: whether the rounding of a zero gap
        // counts as a touch differs, but nothing is crushed or pushed
        assert!(plant.maxima().crush < 1e-9, "{formulation:?}");
        assert!(plant.maxima().decel_g < 1e-6, "{formulation:?}");
    }
}

#[test]
fn full_frontal_is_symmetric() {
    let p = VehicleParams {
        v0: 70.0 / 3.6,
        d0: 1.0,
        ..Default::default()
    };
    // symmetric braking and active forces, to exercise every term
    let plant = run(p, 1e-3, 1.0, |t, _| Inputs {
        brake_torque: [800.0, 800.0, 300.0, 300.0],
        as_force: [500.0 * t, 500.0 * t, -400.0, -400.0],
    })
    .unwrap();
    let o = plant.outputs();
    assert_eq!(o.yaw, 0.0);
    assert_eq!(o.roll, 0.0);
    assert_eq!(o.bumper_rot, 0.0);
    assert_eq!(o.max.yaw, 0.0);
    assert_eq!(o.wheel_speed[0], o.wheel_speed[1]);
    assert_eq!(o.wheel_speed[2], o.wheel_speed[3]);
    assert_eq!(o.rail_crush[0], o.rail_crush[1]);
    assert_eq!(o.susp_defl[2], o.susp_defl[3]);
    assert!(o.max.crush > 0.5);
}

#[test]
fn no_recoil() {
    let p = VehicleParams {
        v0: 55.0 / 3.6,
        d0: 0.1,
        ..Default::default()
    };
    let mut plant = Plant::new(p, 0.0).unwrap();
    let mut last = 0.0;
    let mut min_v = f64::INFINITY;
    for i in 0..1500 {
        plant.step(Inputs::default(), 1e-3).unwrap();
        let e = plant.eval();
        for r in 0..4 {
            // a rail only pushes while it is being compressed
            assert!(e.rail_force[r] >= 0.0);
            assert!(
                e.rail_force[r] == 0.0 || e.rail_rate[r] > -1e-6,
                "rail {r} pushes while extending"
            );
        }
        let w = plant.y[ix::E_RAIL];
        assert!(w >= last - 1e-9, "rail work decreased at step {i}");
        last = w;
        if i > 200 {
            min_v = min_v.min(plant.y[ix::VX]);
        }
    }
    // nothing throws the car back: after the crash it only creeps (pitching
    // body rolls the front wheels), far below any elastic rebound speed
    assert!(min_v > -0.3, "rebound speed {min_v}");
}

/// Frequencies [rad/s] of the undamped heave-pitch system from the parameters.
fn heave_pitch_frequencies(p: &VehicleParams) -> (f64, f64) {
    let k = 2.0 * (p.ks_f + p.ks_r);
    let kx = 2.0 * (p.ks_f * p.lf - p.ks_r * p.lr);
    let kxx = 2.0 * (p.ks_f * p.lf * p.lf + p.ks_r * p.lr * p.lr);
    // det(K - w^2 M) = 0 with M = diag(m, Iyy)
    let a = p.m * p.iyy;
    let b = -(k * p.iyy + kxx * p.m);
    let c = k * kxx - kx * kx;
    let disc = (b * b - 4.0 * a * c).sqrt();
    (
        ((-b - disc) / (2.0 * a)).sqrt(),
        ((-b + disc) / (2.0 * a)).sqrt(),
    )
}

fn measured_frequency(start: usize, p: &VehicleParams) -> f64 {
    let mut plant = Plant::new(p.clone(), 0.0).unwrap();
    plant.y[start] = 0.005;
    let mut crossings = Vec::new();
    let mut prev = plant.y[start];
    let mut t_prev = 0.0;
    for _ in 0..4000 {
        plant.step(Inputs::default(), 1e-3).unwrap();
        let x = plant.y[start];
        if prev > 0.0 && x <= 0.0 {
            crossings.push(t_prev + 1e-3 * prev / (prev - x));
        }
        prev = x;
        t_prev = plant.t;
    }
    let n = crossings.len() - 1;
    2.0 * std::f64::consts::PI * n as f64 / (crossings[n] - crossings[0])
}

#[test]
fn suspension_natural_frequencies() {
    // undamped, far from the barrier, creeping forward
    let p = VehicleParams {
        c_f: 0.0,
        c_r: 0.0,
        v0: 1e-3,
        d0: 50.0,
        ..Default::default()
    };
    let (w1, w2) = heave_pitch_frequencies(&p);
    let heave = measured_frequency(ix::Z, &p);
    let pitch = measured_frequency(ix::PITCH, &p);
    // the pitch-heave coupling of Table 1 is weak: z excites mode 1, pitch mode 2
    assert!(
        (heave / w1 - 1.0).abs() < 0.01,
        "heave {heave} vs {w1} rad/s"
    );
    assert!(
        (pitch / w2 - 1.0).abs() < 0.01,
        "pitch {pitch} vs {w2} rad/s"
    );
    assert!((w1 / (2.0 * std::f64::consts::PI) - 1.16).abs() < 0.02);
}

#[test]
fn wheels_lock_under_large_brake_torque() {
    let p = VehicleParams {
        v0: 20.0,
        d0: 100.0,
        ..Default::default()
    };
    let plant = run(p, 1e-3, 0.5, |_, _| Inputs {
        brake_torque: [3000.0; 4],
        as_force: [0.0; 4],
    })
    .unwrap();
    let o = plant.outputs();
    for k in 0..4 {
        assert!(o.slip[k] > 0.95, "wheel {k} slip {}", o.slip[k]);
        assert!(
            o.wheel_speed[k].abs() < 1.0,
            "wheel {k} spins at {}",
            o.wheel_speed[k]
        );
    }
    // a locked wheel works far past the peak: mu(1) = 2 mu_o lambda_o / (lambda_o^2 + 1)
    let mu1 = 2.0 * 0.22 / (0.22f64.powi(2) + 1.0);
    let dec = -o.accel_x / G;
    assert!(
        (dec / mu1 - 1.0).abs() < 0.05,
        "deceleration {dec} g vs {mu1}"
    );
    assert!(o.pitch > 0.0, "braking pitches the nose down");
}

#[test]
fn rear_wheels_leave_the_ground_at_high_speed() {
    let p = VehicleParams {
        v0: 85.0 / 3.6,
        d0: 0.2,
        ..Default::default()
    };
    let mut plant = Plant::new(p, 0.0).unwrap();
    plant.core.keep_log = true;
    let mut airborne_seen = false;
    for _ in 0..600 {
        plant.step(Inputs::default(), 1e-3).unwrap();
        let o = plant.outputs();
        if o.tyre_load[2] == 0.0 && o.tyre_load[3] == 0.0 {
            airborne_seen = true;
            // a wheel in the air carries no friction
            assert_eq!(o.tyre_force[2], 0.0);
        }
        assert!(o.tyre_load.iter().all(|&f| f >= 0.0));
    }
    assert!(airborne_seen);
    let log = &plant.core.event_log;
    assert!(log.iter().any(|(_, e)| *e == EventKind::LiftOff(2)));
    assert!(log.iter().any(|(_, e)| *e == EventKind::TouchDown(2)));
    assert!(
        log.iter().any(|(_, e)| *e == EventKind::WheelReached(0)),
        "crush > lb at 85 km/h"
    );
}

#[test]
fn mirrored_offset_mirrors_yaw() {
    let base = VehicleParams {
        v0: 55.0 / 3.6,
        d0: 0.2,
        scenario: Scenario::Offset,
        ..Default::default()
    };
    let l = run(
        VehicleParams {
            offset_side: 1,
            ..base.clone()
        },
        1e-3,
        1.5,
        free(),
    )
    .unwrap();
    let r = run(
        VehicleParams {
            offset_side: -1,
            ..base
        },
        1e-3,
        1.5,
        free(),
    )
    .unwrap();
    let (ol, or) = (l.outputs(), r.outputs());
    assert!(ol.max.yaw > 0.05);
    // left impact yaws the nose left (positive)
    assert!(ol.yaw > 0.0);
    for (a, b) in [
        (ol.yaw, -or.yaw),
        (ol.yaw_rate, -or.yaw_rate),
        (ol.roll, -or.roll),
        (ol.pitch, or.pitch),
    ] {
        assert!((a - b).abs() < 1e-6 * (a.abs() + 1e-3), "{a} vs {b}");
    }
    assert!((ol.wheel_speed[0] - or.wheel_speed[1]).abs() < 1e-6);
    assert!((ol.max.yaw - or.max.yaw).abs() < 1e-6 * ol.max.yaw);
}

/// The calibration check: the five free-rolling cells of Table 2.
#[test]
fn free_rolling_matches_table2() {
    let p = VehicleParams::default();
    for (v, crush, dec, pitch, pacc) in TABLE2_FREE_ROLLING {
        let m = run_free_rolling(&p, v, 1e-3).unwrap();
        let e = [
            (m.crush / crush - 1.0, 0.03, "crush"),
            (m.decel_g / dec - 1.0, 0.03, "deceleration"),
            (m.pitch.to_degrees() / pitch - 1.0, 0.10, "pitch"),
            (
                m.pitch_acc.to_degrees() / pacc - 1.0,
                0.10,
                "pitch acceleration",
            ),
        ];
        for (err, tol, what) in e {
            assert!(
                err.abs() < tol,
                "{v} km/h: {what} off by {:.1} %",
                100.0 * err
            );
        }
        assert!((m.impact_time - 1.5).abs() < 1e-6 && (m.impact_speed - v / 3.6).abs() < 1e-9);
        // maximum pitch after the end of the crash
        assert!(m.t_pitch - m.impact_time > 0.1);
    }
}

#[test]
fn halving_the_communication_step_moves_maxima_below_half_percent() {
    let p = VehicleParams::default();
    for (v, side) in [(25.0, 0), (85.0, 0), (55.0, 1)] {
        let (a, b) = if side == 0 {
            (
                run_free_rolling(&p, v, 1e-3).unwrap(),
                run_free_rolling(&p, v, 5e-4).unwrap(),
            )
        } else {
            (
                run_offset_free_rolling(&p, v, side, 1e-3).unwrap(),
                run_offset_free_rolling(&p, v, side, 5e-4).unwrap(),
            )
        };
        for (x, y, n) in [
            (a.crush, b.crush, "crush"),
            (a.decel_g, b.decel_g, "decel"),
            (a.pitch, b.pitch, "pitch"),
            (a.pitch_acc, b.pitch_acc, "pitch acc"),
            (a.yaw, b.yaw, "yaw"),
            (a.yaw_rate, b.yaw_rate, "yaw rate"),
            (a.yaw_acc, b.yaw_acc, "yaw acc"),
        ] {
            if x.abs() + y.abs() > 0.0 {
                assert!(
                    (x / y - 1.0).abs() < 0.005,
                    "{v} km/h side {side}: {n} {x} vs {y}"
                );
            }
        }
    }
}

#[test]
fn offset_crushes_more_and_decelerates_less_than_full() {
    let p = VehicleParams::default();
    for v in [25.0, 55.0, 85.0] {
        let f = run_free_rolling(&p, v, 1e-3).unwrap();
        let o = run_offset_free_rolling(&p, v, 1, 1e-3).unwrap();
        assert!(
            o.crush > f.crush,
            "{v}: offset crush {} vs full {}",
            o.crush,
            f.crush
        );
        assert!(
            o.decel_g < f.decel_g,
            "{v}: offset decel {} vs full {}",
            o.decel_g,
            f.decel_g
        );
        assert!(o.yaw > 0.0);
    }
    let o85 = run_offset_free_rolling(&p, 85.0, 1, 1e-3).unwrap();
    assert!(
        o85.crush > p.la,
        "85 km/h offset crush {} should intrude past the rail length",
        o85.crush
    );
}

#[test]
fn every_breakpoint_is_located_not_stepped_over() {
    let p = VehicleParams {
        v0: 85.0 / 3.6,
        d0: 0.3,
        ..Default::default()
    };
    let mut plant = Plant::new(p.clone(), 0.0).unwrap();
    plant.core.keep_log = true;
    let mut seen = [0usize; 4];
    for _ in 0..200 {
        plant.step(Inputs::default(), 1e-3).unwrap();
        // the log holds the events of this step; the mode records the stage
        for (_, e) in plant.core.event_log.drain(..) {
            if let EventKind::Breakpoint(i) = e {
                seen[i] += 1;
            }
        }
    }
    // 85 km/h crushes every rail through all its breakpoints, in order
    assert_eq!(seen, [3, 3, 3, 3]);
    // and each breakpoint event happened at the breakpoint: the stage of the
    // final mode matches the largest deformation
    for i in 0..4 {
        let c = if i < 2 { &p.rail_upper } else { &p.rail_lower };
        let r = plant.core.veh.mode.rails[i];
        assert_eq!(r.stage, c.stage_of(r.dmax));
    }
}

#[test]
fn event_location_is_exact_at_a_breakpoint() {
    // stop the integration right after the first breakpoint event and check
    // the deformation there
    let p = VehicleParams {
        v0: 15.0,
        d0: 0.0,
        ..Default::default()
    };
    let mut plant = Plant::new(p.clone(), 0.0).unwrap();
    plant.core.keep_log = true;
    plant.step(Inputs::default(), 1e-4).unwrap(); // contact at t = 0
    let first_bp = p.rail_lower.d[0];
    let mut t_hit = None;
    for _ in 0..100 {
        let before = plant.clone();
        plant.step(Inputs::default(), 1e-4).unwrap();
        if let Some((t, _)) = plant
            .core
            .event_log
            .iter()
            .find(|(_, e)| *e == EventKind::Breakpoint(2))
        {
            // integrate again from `before` to exactly the event time
            let mut b = before;
            b.step(Inputs::default(), *t - b.t).unwrap();
            let d = b.eval().rail_defl[2];
            assert!(
                (d - first_bp).abs() < 1e-7,
                "deformation {d} at the event vs breakpoint {first_bp}"
            );
            t_hit = Some(*t);
            break;
        }
    }
    assert!(t_hit.is_some());
}

#[test]
fn braking_force_reverses_with_the_velocity() {
    // rolling backwards away from the barrier, brakes on: the tyre force
    // pushes the car forward and slows it down
    let p = VehicleParams {
        v0: -5.0,
        d0: 0.0,
        ..Default::default()
    };
    let plant = run(p, 1e-3, 0.3, |_, _| Inputs {
        brake_torque: [600.0; 4],
        as_force: [0.0; 4],
    })
    .unwrap();
    let o = plant.outputs();
    assert!(
        o.vehicle_speed > -5.0 && o.vehicle_speed < 0.0,
        "speed {}",
        o.vehicle_speed
    );
    assert!(o.accel_x > 0.0);
    for k in 0..4 {
        assert!(o.tyre_force[k] < 0.0, "wheel {k} force {}", o.tyre_force[k]);
        assert!(o.wheel_speed[k] < 0.0);
    }
}

#[test]
fn front_braking_ends_when_the_crush_reaches_the_wheel() {
    let p = VehicleParams {
        v0: 85.0 / 3.6,
        d0: 0.1,
        ..Default::default()
    };
    let mut plant = Plant::new(p.clone(), 0.0).unwrap();
    plant.core.keep_log = true;
    let brakes = Inputs {
        brake_torque: [1500.0, 1500.0, 600.0, 600.0],
        as_force: [0.0; 4],
    };
    let mut reached = false;
    for _ in 0..200 {
        plant.step(brakes, 1e-3).unwrap();
        reached |= plant
            .core
            .event_log
            .iter()
            .any(|(_, e)| *e == EventKind::WheelReached(0));
        let o = plant.outputs();
        if reached {
            assert_eq!(o.tyre_force[0], 0.0);
            assert_eq!(o.tyre_force[1], 0.0);
            assert!(o.front_crush >= p.lb - 0.01);
        } else {
            assert!(o.front_crush < p.lb + 1e-6);
        }
    }
    assert!(reached);
}

#[test]
fn bump_stop_limits_the_suspension_travel() {
    let stop = 0.06;
    let p = VehicleParams {
        v0: 55.0 / 3.6,
        d0: 0.1,
        susp_stop: stop,
        ..Default::default()
    };
    let free_run = run(
        VehicleParams {
            susp_stop: 1.0,
            ..p.clone()
        },
        1e-3,
        0.6,
        free(),
    )
    .unwrap();
    let mut plant = Plant::new(p.clone(), 0.0).unwrap();
    plant.core.keep_log = true;
    let mut max_defl: f64 = 0.0;
    for _ in 0..600 {
        plant.step(Inputs::default(), 1e-3).unwrap();
        max_defl = max_defl.max(plant.outputs().susp_defl[0]);
    }
    assert!(plant
        .core
        .event_log
        .iter()
        .any(|(_, e)| *e == EventKind::BumpStop(0)));
    // the stop's compression stays a few centimetres at most (its force
    // carries the pitching body), while without it the front compresses far more
    assert!(
        max_defl > stop && max_defl < stop + 0.03,
        "front deflection {max_defl}"
    );
    assert!(free_run.maxima().pitch > plant.maxima().pitch);
}

#[test]
fn energy_balance_offset() {
    // the rails' forces are the generalized forces of their crush (power
    // exactly -Fs delta'), the edge's lateral reaction acts where the body
    // has no lateral speed (roll included) and does no work, the re-catch
    // impulse and the bumper part's losses are booked: the balance closes to
    // 0.1 % as in the full case
    // (the braked run also checks the brake and friction-circle bookkeeping)
    for (v, tb) in [(40.0, 0.0), (55.0, 0.0), (85.0, 0.0), (55.0, 1500.0)] {
        let p = VehicleParams {
            v0: v / 3.6,
            d0: 0.1,
            scenario: Scenario::Offset,
            ..rigid()
        };
        let mut plant = Plant::new(p, 0.0).unwrap();
        let e0 = plant.core.veh.mechanical_energy(&plant.y);
        let mut worst: f64 = 0.0;
        let brakes = Inputs {
            brake_torque: [tb, tb, 0.4 * tb, 0.4 * tb],
            as_force: [0.0; 4],
        };
        for _ in 0..1500 {
            plant.step(brakes, 1e-3).unwrap();
            let bal = plant.core.veh.mechanical_energy(&plant.y) + dissipated(&plant) - e0;
            worst = worst.max(bal.abs());
        }
        assert!(plant.maxima().yaw > 0.1);
        assert!(
            worst < 1e-3 * e0,
            "{v} km/h: offset energy balance off by {worst} J of {e0} J"
        );
    }
}

#[test]
fn active_suspension_forces_settle_to_the_static_solution() {
    // anti-pitch direction: front pushed up, rear pulled down -> nose up
    let u = [2000.0, 2000.0, -2000.0, -2000.0];
    let p = VehicleParams {
        v0: 1e-3,
        d0: 50.0,
        ..Default::default()
    };
    let plant = run(p.clone(), 1e-3, 6.0, |_, _| Inputs {
        brake_torque: [0.0; 4],
        as_force: u,
    })
    .unwrap();
    // equilibrium: sum_k (ks d_k + u_k) = 0 and sum_k x_k (ks d_k + u_k) = 0
    // with d_k = -z + x_k theta (small angles, 2x2 linear solve)
    let xs = [p.lf, p.lf, -p.lr, -p.lr];
    let ks = [p.ks_f, p.ks_f, p.ks_r, p.ks_r];
    let (mut a11, mut a12, mut a22, mut b1, mut b2) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for k in 0..4 {
        a11 -= ks[k];
        a12 += ks[k] * xs[k];
        a22 += ks[k] * xs[k] * xs[k];
        b1 -= u[k];
        b2 -= xs[k] * u[k];
    }
    // [a11 a12; -a12 a22] [z; theta] = [b1; b2]
    let det = a11 * a22 + a12 * a12;
    let z = (b1 * a22 - a12 * b2) / det;
    let th = (a11 * b2 + a12 * b1) / det;
    let o = plant.outputs();
    assert!(th < 0.0, "front up / rear down must pitch the nose up");
    assert!(
        (o.pitch / th - 1.0).abs() < 0.01,
        "pitch {} vs static {th}",
        o.pitch
    );
    assert!((o.z - z).abs() < 1e-3, "z {} vs static {z}", o.z);
    assert!(o.susp_defl[0] < 0.0 && o.susp_defl[2] > 0.0);
}

/// Mean yaw-rate decay [rad/s^2] while the rear wheels are in the air and in
/// the 0.1 s after they land; None if they never leave the ground.
fn offset_yaw_stages(v: f64) -> Option<(f64, f64)> {
    let p = VehicleParams {
        v0: v / 3.6,
        d0: 0.05,
        scenario: Scenario::Offset,
        ..rigid()
    };
    let mut plant = Plant::new(p, 0.0).unwrap();
    plant.core.keep_log = true;
    let mut hist = Vec::new();
    for _ in 0..1500 {
        plant.step(Inputs::default(), 1e-3).unwrap();
        hist.push((plant.t, plant.y[ix::YAW_RATE]));
    }
    let log = &plant.core.event_log;
    let lift = log
        .iter()
        .find(|(_, e)| matches!(e, EventKind::LiftOff(2) | EventKind::LiftOff(3)))?
        .0;
    let down = log
        .iter()
        .find(|(t, e)| *t > lift && matches!(e, EventKind::TouchDown(2) | EventKind::TouchDown(3)))?
        .0;
    // the third stage starts once both rear wheels carry load again (the
    // second one lands 20-50 ms after the first, the load builds meanwhile)
    let both_down = [2, 3]
        .iter()
        .map(|&k| {
            log.iter()
                .find(|(t, e)| *t > lift && *e == EventKind::TouchDown(k))
                .map_or(down, |x| x.0)
        })
        .fold(down, f64::max);
    let crush_end = log
        .iter()
        .filter(|(t, e)| matches!(e, EventKind::RailUnload(_)) && *t < lift + 0.1)
        .map(|x| x.0)
        .fold(0.0, f64::max);
    let at = |t: f64| {
        hist.iter()
            .min_by(|a, b| (a.0 - t).abs().total_cmp(&(b.0 - t).abs()))
            .unwrap()
            .1
    };
    let t0 = crush_end.max(lift);
    Some((
        (at(t0) - at(down)) / (down - t0),
        (at(both_down) - at(both_down + 0.1)) / 0.1,
    ))
}

#[test]
fn offset_yaw_decays_in_three_stages() {
    // low speed: the rear wheels stay down, no middle stage
    assert!(offset_yaw_stages(25.0).is_none());
    // on the front tyres alone the yaw rate hardly changes (they sit near
    // the instantaneous centre); it decays once both rear tyres have landed. 85 km/h
    // is left out: the car has turned by more than 60 deg when the rears
    // land, beyond what the model describes (docs/model.md 9.2)
    for v in [40.0, 55.0, 70.0] {
        let (air, ground) = offset_yaw_stages(v).expect("rear wheels leave the ground");
        assert!(
            ground > 0.0 && ground > 1.5 * air.abs(),
            "{v} km/h: decay {air} in the air vs {ground} on the ground"
        );
    }
}

#[test]
fn max_yaw_grows_faster_than_linearly_with_speed() {
    // free rolling, left side: max yaw / impact speed rises from speed to speed
    let p = VehicleParams::default();
    let mut prev: Option<(f64, f64)> = None;
    for (v, ..) in TABLE2_FREE_ROLLING {
        let yaw = run_offset_free_rolling(&p, v, 1, 1e-3).unwrap().yaw;
        if let Some((v0, y0)) = prev {
            assert!(
                yaw / v > y0 / v0,
                "max yaw {:.2} deg at {v} km/h vs {:.2} deg at {v0} km/h: not faster than linear",
                yaw.to_degrees(),
                y0.to_degrees()
            );
        }
        prev = Some((v, yaw));
    }
}

#[test]
fn barrier_edge_only_pushes_and_lets_go_after_the_crash() {
    for side in [1, -1] {
        let p = VehicleParams {
            v0: 55.0 / 3.6,
            d0: 0.05,
            scenario: Scenario::Offset,
            offset_side: side,
            ..rigid()
        };
        let mut plant = Plant::new(p, 0.0).unwrap();
        plant.core.keep_log = true;
        let mut released_at = None;
        for _ in 0..600 {
            plant.step(Inputs::default(), 1e-3).unwrap();
            let e = plant.eval();
            if plant.core.veh.mode.pivot_engaged {
                // the side face of the edge pushes the car to the open side
                assert!(side as f64 * e.r_lat <= 1e-6, "edge pulls: R = {}", e.r_lat);
            } else {
                assert_eq!(e.r_lat, 0.0);
            }
            if released_at.is_none() {
                released_at = plant
                    .core
                    .event_log
                    .iter()
                    .find(|(_, k)| *k == EventKind::PivotRelease)
                    .map(|x| x.0);
            }
        }
        let tr = released_at.expect("the edge lets go");
        let m = plant.maxima();
        // after the crush (all rails unloaded), within 0.1 s
        let crush_end = plant
            .core
            .event_log
            .iter()
            .filter(|(t, k)| matches!(k, EventKind::RailUnload(_)) && *t <= tr)
            .map(|x| x.0)
            .fold(0.0, f64::max);
        assert!(
            tr >= crush_end && tr - m.impact_time < 0.2,
            "release at {tr}"
        );
        // the freed body keeps drifting towards the open side
        assert!(side as f64 * plant.y[ix::VY] < 0.0);
    }
}

#[test]
fn tyre_forces_stay_inside_the_friction_circle() {
    let p = VehicleParams {
        v0: 70.0 / 3.6,
        d0: 0.05,
        scenario: Scenario::Offset,
        ..Default::default()
    };
    let mu_max = p.mu_o.max(p.mu_lat);
    let mut plant = Plant::new(p, 0.0).unwrap();
    let brakes = Inputs {
        brake_torque: [2500.0, 2500.0, 1100.0, 1100.0],
        as_force: [0.0; 4],
    };
    let mut worst_lat: f64 = 0.0;
    for _ in 0..800 {
        plant.step(brakes, 1e-3).unwrap();
        let e = plant.eval();
        for k in 0..4 {
            let f = e.fb[k].hypot(e.flat[k]);
            assert!(
                f <= mu_max * e.fz[k] * (1.0 + 1e-9) + 1e-9,
                "wheel {k}: {f} N of {} N",
                e.fz[k]
            );
            worst_lat = worst_lat.max(e.flat[k].abs());
        }
    }
    assert!(worst_lat > 1000.0, "the yawing car slides sideways");
}

#[test]
fn an_input_jump_switches_the_wheel_mode_at_once() {
    // pulling the rear corners down hard lifts the rear wheels at the very
    // start of the step (no crossing inside the step would show it); letting
    // go puts them back on the ground
    let p = VehicleParams {
        v0: 1e-3,
        d0: 10.0,
        ..Default::default()
    };
    let mut plant = Plant::new(p, 0.0).unwrap();
    plant.core.keep_log = true;
    let pull = Inputs {
        brake_torque: [0.0; 4],
        as_force: [0.0, 0.0, -4000.0, -4000.0],
    };
    plant.step(pull, 1e-3).unwrap();
    assert!(plant.core.veh.mode.airborne[2] && plant.core.veh.mode.airborne[3]);
    let e = plant.eval();
    assert!(e.fz.iter().all(|&f| f >= 0.0), "{:?}", e.fz);
    plant.step(Inputs::default(), 1e-3).unwrap();
    assert!(!plant.core.veh.mode.airborne[2] && !plant.core.veh.mode.airborne[3]);
    assert!(plant.eval().fz[2] > 0.0);
}

#[test]
fn distance_to_barrier_predicts_the_contact_with_a_pitched_body() {
    // the study's way to place the barrier: run with it out of reach, read
    // the distance travelled at 1.5 s, then start that far away; braking
    // pitches the body, so the upper rails touch first
    let brakes = |_: f64, _: &super::plant::Outputs| Inputs {
        brake_torque: [1200.0, 1200.0, 500.0, 500.0],
        as_force: [0.0; 4],
    };
    let far = 1e3;
    let p = VehicleParams {
        v0: 25.0,
        d0: far,
        ..Default::default()
    };
    let approach = run(p.clone(), 1e-3, 1.5, brakes).unwrap();
    let o = approach.outputs();
    assert!(
        o.pitch > 0.005,
        "braking pitches the nose down: {}",
        o.pitch
    );
    let d0 = far - o.distance;
    let crash = run(VehicleParams { d0, ..p }, 1e-3, 1.6, brakes).unwrap();
    let m = crash.maxima();
    assert!(
        (m.impact_time - 1.5).abs() < 1e-6,
        "impact at {}",
        m.impact_time
    );
    assert!((m.impact_speed - o.vehicle_speed).abs() < 1e-6);
}

/// The crush is the body's travel since the first contact: a body held
/// nose-up by its suspension touches with its lower rails before its CG line
/// reaches the barrier plane, and the crush starts from 0 there.
#[test]
fn crush_counts_from_the_first_contact() {
    let p = VehicleParams {
        v0: 40.0 / 3.6,
        d0: 0.6,
        ..Default::default()
    };
    let mut plant = Plant::new(p, 0.0).unwrap();
    // nose-up couple: front corners pushed up, rear pulled down
    let up = Inputs {
        brake_torque: [0.0; 4],
        as_force: [2000.0, 2000.0, -2000.0, -2000.0],
    };
    let mut x_contact = None;
    for _ in 0..300 {
        plant.step(up, 1e-3).unwrap();
        let m = *plant.maxima();
        if m.impact_time < 0.0 {
            assert_eq!(plant.outputs().front_crush, 0.0);
            continue;
        }
        // the lower rails touched first: the CG line was short of the plane
        assert!(m.crush_origin < -1e-3, "origin {}", m.crush_origin);
        let x0 = *x_contact.get_or_insert_with(|| plant.y[ix::X] - plant.outputs().front_crush);
        let travel = plant.y[ix::X] - x0;
        if travel > 0.0 {
            assert!((plant.outputs().front_crush - travel).abs() < 1e-9);
        }
    }
    assert!(x_contact.is_some(), "no contact");
}

/// After the crash the CG line may still move towards the barrier while
/// nothing is being crushed (the body pitching over its crushed nose with
/// the front wheels at the barrier and the rears in the air): the maximum
/// crush does not count that travel; it only advances while a rail loads on
/// its plastic curve.
#[test]
fn crush_does_not_grow_after_the_rails_unload() {
    // braked for about 1.5 s before an 85 km/h impact, as with the ABS:
    // torques below the wheels' lock-up, the body dived nose-down
    let p = VehicleParams {
        v0: 137.0 / 3.6,
        d0: 46.0,
        ..Default::default()
    };
    let mut plant = Plant::new(p, 0.0).unwrap();
    let brakes = Inputs {
        brake_torque: [1150.0, 1150.0, 450.0, 450.0],
        as_force: [0.0; 4],
    };
    let (mut coast, mut end_of_crush) = (0.0f64, None);
    for _ in 0..2500 {
        plant.step(brakes, 1e-3).unwrap();
        let crushing = plant
            .core
            .veh
            .mode
            .rails
            .iter()
            .any(|r| r.loading && !r.elastic);
        let m = *plant.maxima();
        if m.impact_time < 0.0 || crushing {
            continue;
        }
        let at_end = *end_of_crush.get_or_insert(m.crush);
        assert_eq!(
            m.crush, at_end,
            "the maximum moved while nothing was crushed"
        );
        coast = coast.max(plant.outputs().front_crush - at_end);
    }
    assert!(end_of_crush.is_some(), "the crash did not end");
    // the scenario does show the coast the rule is for
    assert!(coast > 0.01, "CG line travel after the crush: {coast} m");
}

/// The barrier-edge path's law from its parameters: nothing over the gap,
/// edge_k beyond it, flat at edge_force_max (hand-computed points).
#[test]
fn edge_path_force_law() {
    let p = VehicleParams {
        edge_k: 400e3,
        edge_force_max: 27e3,
        edge_gap: 0.075,
        ..Default::default()
    };
    let c = p.edge_curve().unwrap();
    c.validate("edge").unwrap();
    assert_eq!(c.force(0.05), 0.0);
    // 400 kN/m * 0.025 m = 10 kN
    assert!((c.force(0.1) - 10e3).abs() < 1e-6);
    // collapse at 0.075 + 27 / 400 = 0.1425 m, flat beyond
    assert!((c.force(0.1425) - 27e3).abs() < 1e-6);
    assert!((c.force(0.9) - 27e3).abs() < 1e-6);
    assert!(VehicleParams {
        edge_k: 0.0,
        ..p.clone()
    }
    .edge_curve()
    .is_none());
    let no_gap = VehicleParams { edge_gap: 0.0, ..p }.edge_curve().unwrap();
    assert!((no_gap.force(0.05) - 20e3).abs() < 1e-6);
}

/// In the offset run the edge path carries at most its collapse force, only
/// after its gap, never while extending (no recoil, no re-loading), and the
/// full frontal scenario has none.
#[test]
fn edge_path_loads_once_and_only_in_the_offset() {
    let full = Plant::new(VehicleParams::default(), 0.0).unwrap();
    assert!(full.core.veh.edge_curve.is_none());
    let p = VehicleParams {
        v0: 55.0 / 3.6,
        d0: 0.05,
        scenario: Scenario::Offset,
        ..rigid()
    };
    let (fmax, gap) = (p.edge_force_max, p.edge_gap);
    let mut plant = Plant::new(p, 0.0).unwrap();
    plant.core.keep_log = true;
    let mut peak: f64 = 0.0;
    for _ in 0..1000 {
        plant.step(Inputs::default(), 1e-3).unwrap();
        let e = plant.eval();
        assert!(e.edge_force <= fmax * (1.0 + 1e-12), "{}", e.edge_force);
        if e.edge_defl < gap {
            assert_eq!(e.edge_force, 0.0);
        }
        if e.edge_force > 0.0 {
            assert!(plant.core.veh.mode.edge.loading, "force while unloaded");
        }
        peak = peak.max(e.edge_force);
    }
    assert!((peak - fmax).abs() < 1e-6 * fmax, "peak {peak}");
    let log = &plant.core.event_log;
    let loads = log
        .iter()
        .filter(|(_, k)| *k == EventKind::EdgeLoad)
        .count();
    let unloads = log
        .iter()
        .filter(|(_, k)| *k == EventKind::EdgeUnload)
        .count();
    assert_eq!((loads, unloads), (1, 1), "{log:?}");
}

/// A front wheel reached by the crush (offset, 85 km/h) loses its lateral
/// grip with its braking: the arm (lb - x) of its friction has vanished.
#[test]
fn a_front_wheel_reached_by_the_crush_has_no_lateral_force() {
    let p = VehicleParams {
        v0: 85.0 / 3.6,
        d0: 0.05,
        scenario: Scenario::Offset,
        ..Default::default()
    };
    let mut plant = Plant::new(p, 0.0).unwrap();
    let mut reached = false;
    for _ in 0..400 {
        plant.step(Inputs::default(), 1e-3).unwrap();
        let e = plant.eval();
        for k in 0..2 {
            if plant.core.veh.mode.wheel_blocked[k] {
                reached = true;
                assert_eq!((e.fb[k], e.flat[k]), (0.0, 0.0));
            }
        }
    }
    assert!(
        reached,
        "the crush reaches the impacted front wheel at 85 km/h"
    );
}

/// A run started late (1e9 s) integrates on the time since its start: it
/// gives the maxima of a run started at 0, with the impact time shifted by
/// the start (a start time of 1e9 s once ended in "more than 2000000
/// internal steps" at 1.573 s with no crash at all).
#[test]
fn a_late_start_runs_like_an_early_one() {
    let v = 40.0 / 3.6;
    let p = VehicleParams {
        v0: v,
        d0: 1.5 * v,
        ..Default::default()
    };
    let run_from = |t0: f64| {
        let mut plant = Plant::new(p.clone(), t0).unwrap();
        for k in 0..3000 {
            let t = t0 + k as f64 * 1e-3;
            assert!((plant.t - t).abs() <= 1e-12 * t.abs().max(1.0), "{t}");
            plant.step(Inputs::default(), 1e-3).unwrap();
        }
        *plant.maxima()
    };
    let (early, late) = (run_from(0.0), run_from(1e9));
    assert!((late.impact_time - 1e9 - early.impact_time).abs() < 1e-6);
    for (a, b) in [
        (early.crush, late.crush),
        (early.decel_g, late.decel_g),
        (early.pitch, late.pitch),
        (early.pitch_acc, late.pitch_acc),
    ] {
        assert!((a - b).abs() <= 1e-6 * a.abs(), "{a} vs {b}");
    }
    assert!(early.crush > 0.3);
}

/// The stiffest rate of the default car needs about a thousand internal
/// steps per simulated second; a legal but absurd inertia pushes it far
/// past the warning's threshold.
#[test]
fn the_stiffest_rate_flags_absurd_inertias() {
    let (rate, _) = VehicleParams::default().stiffest_rate();
    assert!(rate / 3.0 < 1e4, "default rate {rate}");
    let p = VehicleParams {
        m: 1e5,
        iyy: 1e-3,
        ..Default::default()
    };
    let (rate, what) = p.stiffest_rate();
    assert!(rate / 3.0 > 2e4, "{rate} {what}");
}
