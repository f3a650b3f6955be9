//! The crash plant: the vehicle equations, the integrator and the running
//! maxima, advanced one communication step at a time.

use super::integrator::{self, Hybrid, Options, Stats};
use super::params::{VehicleParams, G};
use super::vehicle::{ix, EventKind, Inputs, State, Vehicle, N, N_SWITCH};
use crate::spec::ParamError;
use serde::{Deserialize, Serialize};

/// Running maxima, updated at every internal step and at located events
/// (so they do not depend on the communication step).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Maxima {
    /// Largest crush of the front end (full) / impacted side (offset) [m]:
    /// the body's travel since the first contact, counted only while a rail
    /// is being crushed (see `Core::track`).
    pub crush: f64,
    /// Largest body deceleration [g].
    pub decel_g: f64,
    /// Largest nose-down (positive) pitch [rad]: the paper's "maximum pitch".
    pub pitch: f64,
    /// Largest nose-up pitch, as a positive number [rad] (the under-pitch
    /// case's pre-impact attitude and every case's rebound).
    pub pitch_up: f64,
    /// Largest nose-down pitch acceleration [rad/s^2]: the crash's pitching
    /// moment, peaking just before the rails release (the paper's "maximum
    /// pitch acceleration ... at the end of the collision").
    pub pitch_acc: f64,
    /// Largest nose-up pitch acceleration, as a positive number [rad/s^2]:
    /// at the release, when the rails' moment vanishes and the suspension
    /// (and, in the controlled cases, the actuators) pull the nose back up.
    pub pitch_acc_up: f64,
    pub yaw: f64,
    pub yaw_rate: f64,
    pub yaw_acc: f64,
    /// Time [s] and speed [m/s] at first contact; -1 before contact.
    pub impact_time: f64,
    pub impact_speed: f64,
    /// `Vehicle::front_crush` at first contact [m]: the origin of `crush`.
    /// Zero for a level body; a pitched body touches with its upper or lower
    /// rails before its CG line reaches the barrier plane.
    pub crush_origin: f64,
    /// Time of the largest pitch and of the largest pitch acceleration [s].
    pub t_pitch: f64,
    pub t_pitch_acc: f64,
    /// Largest magnitude of the energy residual so far, as a fraction of
    /// the initial kinetic energy (see `Core::energy_residual`).
    pub energy_residual: f64,
}

impl Default for Maxima {
    fn default() -> Self {
        Maxima {
            crush: 0.0,
            decel_g: 0.0,
            pitch: 0.0,
            pitch_up: 0.0,
            pitch_acc: 0.0,
            pitch_acc_up: 0.0,
            yaw: 0.0,
            yaw_rate: 0.0,
            yaw_acc: 0.0,
            impact_time: -1.0,
            impact_speed: -1.0,
            crush_origin: 0.0,
            t_pitch: -1.0,
            t_pitch_acc: -1.0,
            energy_residual: 0.0,
        }
    }
}

/// Extremum of a cubic Hermite interpolant over one step, if its derivative
/// changes sign inside: the value there.
fn hermite_peak(q0: f64, q1: f64, d0: f64, d1: f64, h: f64) -> Option<(f64, f64)> {
    if d0 * d1 >= 0.0 {
        return None;
    }
    let a = 6.0 * q0 + 3.0 * h * d0 - 6.0 * q1 + 3.0 * h * d1;
    let b = -6.0 * q0 - 4.0 * h * d0 + 6.0 * q1 - 2.0 * h * d1;
    let c = h * d0;
    let s = if a.abs() < 1e-14 * (b.abs() + c.abs()) {
        -c / b
    } else {
        let disc = (b * b - 4.0 * a * c).max(0.0).sqrt();
        let r1 = (-b + disc) / (2.0 * a);
        let r2 = (-b - disc) / (2.0 * a);
        if (0.0..=1.0).contains(&r1) {
            r1
        } else {
            r2
        }
    };
    if !(0.0..=1.0).contains(&s) {
        return None;
    }
    let (s2, s3) = (s * s, s * s * s);
    let q = (2.0 * s3 - 3.0 * s2 + 1.0) * q0
        + (s3 - 2.0 * s2 + s) * h * d0
        + (-2.0 * s3 + 3.0 * s2) * q1
        + (s3 - s2) * h * d1;
    Some((q, s))
}

/// Vehicle + maxima: what the integrator advances.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Core {
    pub veh: Vehicle,
    pub max: Maxima,
    /// Number of events of each kind located so far (contact, unload, breakpoints, ...).
    pub n_events: usize,
    pub n_liftoff: usize,
    pub n_touchdown: usize,
    /// Mechanical energy (kinetic + potential) at t0, and the initial
    /// kinetic energy the residual is measured against [J].
    pub e0: f64,
    pub ke0: f64,
    /// The start time: the integrator runs on the time since then, so that
    /// a run started at 1e9 s resolves its events as one started at 0;
    /// every time the core records is absolute.
    #[serde(default)]
    pub t_start: f64,
    #[serde(skip)]
    pub event_log: Vec<(f64, EventKind)>,
    #[serde(skip)]
    pub keep_log: bool,
}

impl Core {
    /// Energy audit: initial mechanical energy plus the actuators' work,
    /// minus the mechanical energy now and everything dissipated (rails,
    /// tyres, dampers, brakes, bump stops, bumper part, lateral impulses)
    /// [J]. Near zero for the rigid body; for the paper's equations the
    /// work their simplifications create or lose.
    pub fn energy_residual(&self, y: &State) -> f64 {
        self.e0 + y[ix::E_INPUT] - self.veh.mechanical_energy(y) - dissipated(y)
    }

    /// Crush of the front end: how far the body has travelled into the
    /// barrier since the first contact.
    fn crush(&self, y: &State) -> f64 {
        if self.veh.mode.contact_started {
            self.veh.front_crush(y) - self.max.crush_origin
        } else {
            0.0
        }
    }

    /// First contact at state `y`: it fixes the origin of the crush.
    fn start_contact(&mut self, t: f64, y: &State) {
        self.max.impact_time = self.t_start + t;
        self.max.impact_speed = y[ix::VX];
        self.max.crush_origin = self.veh.front_crush(y);
    }

    /// Running maxima. The crush only counts while a rail is being crushed
    /// (loading on its plastic curve): once every rail has unloaded (no
    /// recoil) the structure no longer deforms, and what the body's CG line
    /// still travels is rigid-body motion. A body pitching over its crushed
    /// nose moves its CG forward while the rail roots move back (at 85 km/h
    /// with the ABS: 59 mm of CG travel at 27 deg of pitch, every rail
    /// unloaded or touching the wall again only elastically, with < 1 kN).
    /// A rail pushed back onto its plastic curve crushes again, and the
    /// crush counts again.
    fn track(&mut self, t: f64, y: &State, f: &State) {
        if self.veh.mode.rails.iter().any(|r| r.loading && !r.elastic) {
            let c = self.crush(y);
            if c > self.max.crush {
                self.max.crush = c;
            }
        }
        let m = &mut self.max;
        let dec = -f[ix::VX] / G;
        if dec > m.decel_g {
            m.decel_g = dec;
        }
        if y[ix::PITCH] > m.pitch {
            m.pitch = y[ix::PITCH];
            m.t_pitch = self.t_start + t;
        }
        m.pitch_up = m.pitch_up.max(-y[ix::PITCH]);
        m.pitch_acc_up = m.pitch_acc_up.max(-f[ix::PITCH_RATE]);
        if f[ix::PITCH_RATE] > m.pitch_acc {
            m.pitch_acc = f[ix::PITCH_RATE];
            m.t_pitch_acc = self.t_start + t;
        }
        m.yaw = m.yaw.max(y[ix::YAW].abs());
        m.yaw_rate = m.yaw_rate.max(y[ix::YAW_RATE].abs());
        m.yaw_acc = m.yaw_acc.max(f[ix::YAW_RATE].abs());
        let r = self.energy_residual(y).abs() / self.ke0;
        let m = &mut self.max;
        m.energy_residual = m.energy_residual.max(r);
    }
}

impl Hybrid<N, N_SWITCH> for Core {
    fn deriv(&self, _t: f64, y: &State, dy: &mut State) {
        self.veh.deriv(y, dy);
    }
    fn switching(&self, _t: f64, y: &State, g: &mut [f64; N_SWITCH]) {
        self.veh.switching(y, g);
    }
    fn apply_events(&mut self, t: f64, y: &mut State, fired: &[bool; N_SWITCH]) {
        let mut log = Vec::new();
        self.veh.apply_events(y, fired, &mut log);
        for e in &log {
            self.n_events += 1;
            match e {
                EventKind::ContactStart => self.start_contact(t, y),
                EventKind::LiftOff(_) => self.n_liftoff += 1,
                EventKind::TouchDown(_) => self.n_touchdown += 1,
                _ => {}
            }
            if self.keep_log {
                self.event_log.push((self.t_start + t, *e));
            }
        }
    }
    fn atol(&self, i: usize) -> f64 {
        match i {
            ix::X | ix::Z => 1e-7,
            ix::VX | ix::VZ => 1e-6,
            ix::PITCH | ix::YAW | ix::ROLL | ix::BUMPER_YAW => 1e-8,
            ix::PITCH_RATE | ix::YAW_RATE | ix::ROLL_RATE | ix::BUMPER_YAW_RATE | ix::VY => 1e-6,
            i if (ix::OMEGA..ix::OMEGA + 4).contains(&i) => 1e-4,
            _ => 0.0,
        }
    }
    fn observe_step(&mut self, t0: f64, y0: &State, f0: &State, t1: f64, y1: &State, f1: &State) {
        let h = t1 - t0;
        if let Some((q, s)) = hermite_peak(
            y0[ix::PITCH],
            y1[ix::PITCH],
            y0[ix::PITCH_RATE],
            y1[ix::PITCH_RATE],
            h,
        ) {
            if q > self.max.pitch {
                self.max.pitch = q;
                self.max.t_pitch = self.t_start + t0 + s * h;
            }
            self.max.pitch_up = self.max.pitch_up.max(-q);
        }
        if let Some((q, _)) = hermite_peak(
            y0[ix::YAW],
            y1[ix::YAW],
            y0[ix::YAW_RATE],
            y1[ix::YAW_RATE],
            h,
        ) {
            self.max.yaw = self.max.yaw.max(q.abs());
        }
        if let Some((q, _)) = hermite_peak(
            y0[ix::YAW_RATE],
            y1[ix::YAW_RATE],
            f0[ix::YAW_RATE],
            f1[ix::YAW_RATE],
            h,
        ) {
            self.max.yaw_rate = self.max.yaw_rate.max(q.abs());
        }
        self.track(t1, y1, f1);
    }
    fn observe_point(&mut self, t: f64, y: &State, f: &State) {
        self.track(t, y, f);
    }
}

/// Energy dissipated so far [J]: the rails' work and the tyres', dampers',
/// brakes', bump stops', bumper part's and lateral impulses' losses (the
/// accumulators of the state).
pub fn dissipated(y: &State) -> f64 {
    y[ix::E_RAIL]
        + y[ix::E_TYRE]
        + y[ix::E_DAMP]
        + y[ix::E_BRAKE]
        + y[ix::E_STOP]
        + y[ix::E_BUMPER]
        + y[ix::E_LAT]
}

/// Kinetic energy of the body and the four wheels rolling at v0 [J].
fn initial_kinetic_energy(p: &VehicleParams) -> f64 {
    0.5 * p.m * p.v0 * p.v0 + 2.0 * p.iw * (p.v0 / p.rw).powi(2)
}

/// Error from a communication step: the time reached and why it stopped.
#[derive(Debug, Clone, PartialEq)]
pub struct StepError {
    pub reached_time: f64,
    pub reason: String,
}

/// The plant, advanced by communication steps.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plant {
    pub core: Core,
    pub y: State,
    /// Time now (absolute) and since the start: the integrator runs on
    /// `tau`, accumulated step by step as for a start at 0, so a late start
    /// resolves its events as an early one; `t` = t_start + tau.
    pub t: f64,
    #[serde(default)]
    pub tau: f64,
    /// Step-size guess carried between communication steps.
    pub h: f64,
    pub opts: OptionsSer,
    #[serde(skip)]
    pub stats: Stats,
}

/// Serializable copy of the integrator options.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OptionsSer {
    pub rtol: f64,
    pub h_max: f64,
}

impl Plant {
    /// Validate the parameters and build the initial state at `t0`.
    pub fn new(p: VehicleParams, t0: f64) -> Result<Self, ParamError> {
        p.validate()?;
        let rtol = p.rtol;
        let veh = Vehicle::new(p);
        let y = veh.initial_state();
        let e0 = veh.mechanical_energy(&y);
        let ke0 = initial_kinetic_energy(&veh.p).max(1e-300);
        let mut plant = Plant {
            core: Core {
                veh,
                max: Maxima::default(),
                n_events: 0,
                n_liftoff: 0,
                n_touchdown: 0,
                e0,
                ke0,
                t_start: t0,
                event_log: Vec::new(),
                keep_log: false,
            },
            y,
            t: t0,
            tau: 0.0,
            h: 1e-4,
            opts: OptionsSer { rtol, h_max: 5e-3 },
            stats: Stats::default(),
        };
        // a car that starts touching the barrier (d0 = 0) and moving into it
        // begins loaded: there is no sign change left to detect
        let e = plant.core.veh.eval(&plant.y);
        for i in 0..4 {
            if e.rail_defl[i] >= 0.0 && e.rail_rate[i] > 0.0 {
                let curve = if i < 2 {
                    &plant.core.veh.p.rail_upper
                } else {
                    &plant.core.veh.p.rail_lower
                };
                let r = &mut plant.core.veh.mode.rails[i];
                r.loading = true;
                r.stage = curve.stage_of(e.rail_defl[i]);
                if !plant.core.veh.mode.contact_started {
                    plant.core.veh.mode.contact_started = true;
                    let y = plant.y;
                    plant.core.start_contact(0.0, &y);
                }
                // nothing moves sideways yet: the edge holds without an impulse
                let veh = &plant.core.veh;
                if veh.offset() && !veh.paper() && !veh.rail_via_bumper[i] {
                    plant.core.veh.mode.pivot_engaged = true;
                }
            }
        }
        let mut f = [0.0; N];
        plant.core.veh.deriv(&plant.y, &mut f);
        plant.core.track(0.0, &plant.y, &f);
        Ok(plant)
    }

    pub fn params(&self) -> &VehicleParams {
        &self.core.veh.p
    }

    /// Take new parameter values before the first contact (the master set
    /// a tunable parameter between steps). Only parameters that act after
    /// contact are tunable, so the state reached so far is the one a run
    /// started with `p` would have reached: the vehicle is rebuilt from `p`
    /// (its curves and layout) and keeps its state, mode and inputs. After
    /// the contact a change would rewrite the crash half-way: refused.
    pub fn retune(&mut self, p: VehicleParams) -> Result<(), ParamError> {
        if p == self.core.veh.p {
            return Ok(());
        }
        p.validate()?;
        if self.core.veh.mode.contact_started {
            return Err(ParamError::Rule(format!(
                "the rail and crash parameters cannot change after the first contact (t = {})",
                self.core.max.impact_time
            )));
        }
        let mut veh = Vehicle::new(p);
        veh.mode = self.core.veh.mode.clone();
        veh.inputs = self.core.veh.inputs;
        self.core.veh = veh;
        Ok(())
    }

    pub fn maxima(&self) -> &Maxima {
        &self.core.max
    }

    /// Advance by `h` with the inputs held constant.
    pub fn step(&mut self, inputs: Inputs, h: f64) -> Result<(), StepError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(StepError {
                reached_time: self.t,
                reason: format!("step size {h} must be > 0"),
            });
        }
        for k in 0..4 {
            if !inputs.brake_torque[k].is_finite() || !inputs.as_force[k].is_finite() {
                return Err(StepError {
                    reached_time: self.t,
                    reason: format!("non-finite input at corner {k}"),
                });
            }
        }
        self.core.veh.inputs = inputs;
        let opts = Options {
            rtol: self.opts.rtol,
            h_max: self.opts.h_max,
            max_steps: self.core.veh.p.internal_step_budget as usize,
            ..Options::default()
        };
        let t_start = self.core.t_start;
        let tau = self.tau;
        let tau1 = tau + h;
        let mut y = self.y;
        let mut hh = self.h;
        match integrator::integrate(
            &mut self.core,
            tau,
            &mut y,
            tau1,
            &mut hh,
            &opts,
            &mut self.stats,
        ) {
            Ok(()) => {
                self.y = y;
                self.tau = tau1;
                self.t = t_start + tau1;
                self.h = hh;
                Ok(())
            }
            Err((t, reason)) => {
                if y.iter().all(|v| v.is_finite()) {
                    self.y = y;
                    self.tau = t;
                    self.t = t_start + t;
                }
                let reason = if reason.starts_with("more than") {
                    format!("{reason} (the parameter internal_step_budget)")
                } else {
                    reason
                };
                Err(StepError {
                    reached_time: self.t,
                    reason,
                })
            }
        }
    }

    /// Forces and accelerations at the current state (for the outputs).
    pub fn eval(&self) -> super::vehicle::Eval {
        self.core.veh.eval(&self.y)
    }

    /// Outputs of the current state.
    pub fn outputs(&self) -> Outputs {
        let e = self.eval();
        let y = &self.y;
        let v = &self.core.veh;
        let ax = e.ax;
        let crush = self.core.crush(y);
        Outputs {
            vehicle_speed: y[ix::VX],
            wheel_speed: std::array::from_fn(|k| y[ix::OMEGA + k]),
            slip: e.slip,
            tyre_load: e.fz,
            tyre_force: e.fb,
            rail_crush: std::array::from_fn(|i| e.rail_defl[i].max(0.0)),
            rail_force: e.rail_force,
            front_crush: crush.max(0.0),
            intrusion: (crush - v.p.la).max(0.0),
            accel_x: ax,
            decel_g: -ax / G,
            pitch: y[ix::PITCH],
            pitch_rate: y[ix::PITCH_RATE],
            pitch_acc: e.pitch_acc,
            yaw: y[ix::YAW],
            yaw_rate: y[ix::YAW_RATE],
            yaw_acc: e.yaw_acc,
            roll: y[ix::ROLL],
            roll_rate: y[ix::ROLL_RATE],
            bumper_rot: y[ix::BUMPER_YAW],
            z: y[ix::Z],
            susp_defl: e.susp_defl,
            susp_defl_rate: e.susp_rate,
            contact: e.rail_force.iter().any(|&f| f > 0.0),
            // the rail front that touches first (pitch included): contact
            // happens exactly when this reaches 0
            distance: -e
                .rail_defl
                .iter()
                .copied()
                .fold(f64::NEG_INFINITY, f64::max),
            max: self.core.max,
            cg_x: v.drawn_cg(y).0,
            lateral_speed: v.drawn_cg(y).1,
            energy_residual: self.core.energy_residual(y),
        }
    }
}

/// Everything the plant reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outputs {
    pub vehicle_speed: f64,
    pub wheel_speed: [f64; 4],
    pub slip: [f64; 4],
    pub tyre_load: [f64; 4],
    pub tyre_force: [f64; 4],
    pub rail_crush: [f64; 4],
    pub rail_force: [f64; 4],
    pub front_crush: f64,
    /// Crush beyond the rail length la: intrusion into the compartment [m].
    pub intrusion: f64,
    pub accel_x: f64,
    pub decel_g: f64,
    pub pitch: f64,
    pub pitch_rate: f64,
    pub pitch_acc: f64,
    pub yaw: f64,
    pub yaw_rate: f64,
    pub yaw_acc: f64,
    pub roll: f64,
    pub roll_rate: f64,
    pub bumper_rot: f64,
    pub z: f64,
    pub susp_defl: [f64; 4],
    pub susp_defl_rate: [f64; 4],
    pub contact: bool,
    /// Gap between the barrier and the nearest rail front [m] (negative
    /// once crushed: minus the largest rail deformation).
    pub distance: f64,
    pub max: Maxima,
    /// World position of the CG along x (barrier face at 0) [m].
    pub cg_x: f64,
    /// World lateral speed of the CG [m/s]: with `cg_x` and the angles it
    /// places the body in a drawing (the lateral position is not a state).
    pub lateral_speed: f64,
    /// Energy residual now [J] (`Core::energy_residual`).
    pub energy_residual: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hermite_peak_of_parabola() {
        // q = -(t - 0.3)^2 on [0, 1]
        let (q, s) = hermite_peak(-0.09, -0.49, 0.6, -1.4, 1.0).unwrap();
        assert!((s - 0.3).abs() < 1e-12 && q.abs() < 1e-12);
        assert!(hermite_peak(0.0, 1.0, 1.0, 1.0, 1.0).is_none());
    }
}
