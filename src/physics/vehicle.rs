//! The 6-DOF crash equations: state vector, discrete mode, forces,
//! derivatives and switching functions.
//!
//! Conventions (also docs/model.md): world axes x forward (towards the
//! barrier), y left, z up; the barrier face is the plane x = 0. Pitch theta
//! positive nose down (rotation about +y), yaw phi positive nose left (about
//! +z), roll psi positive right side down (about +x). Wheels and corners are
//! indexed fR, fL, rR, rL; rails uR, uL, lR, lL.

use super::geometry;
use super::params::{Formulation, Scenario, VehicleParams, G};
use super::rail::{RailCurve, RailState};
use super::tyre;
use nalgebra::{Matrix3, Rotation3, Vector3};
use serde::{Deserialize, Serialize};

/// Number of continuous states.
pub const N: usize = 25;
pub type State = [f64; N];

/// Indices into the state vector.
pub mod ix {
    /// CG longitudinal position (barrier face at 0) and speed.
    pub const X: usize = 0;
    pub const VX: usize = 1;
    /// CG vertical displacement from static equilibrium and its rate.
    pub const Z: usize = 2;
    pub const VZ: usize = 3;
    /// Pitch angle theta (nose down positive) and its rate.
    pub const PITCH: usize = 4;
    pub const PITCH_RATE: usize = 5;
    /// Yaw angle phi (nose left positive) and its rate.
    pub const YAW: usize = 6;
    pub const YAW_RATE: usize = 7;
    /// Roll angle psi (right side down positive) and its rate.
    pub const ROLL: usize = 8;
    pub const ROLL_RATE: usize = 9;
    /// Offset: yaw of the bumper part about its hinge at the barrier edge
    /// (world frame, like the body's yaw) and its rate.
    pub const BUMPER_YAW: usize = 10;
    pub const BUMPER_YAW_RATE: usize = 11;
    /// Wheel spins fR, fL, rR, rL.
    pub const OMEGA: usize = 12;
    /// Energy accumulators (not part of the error control): rail work, tyre
    /// slip dissipation, damper dissipation, brake dissipation, bump-stop work.
    pub const E_RAIL: usize = 16;
    pub const E_TYRE: usize = 17;
    pub const E_DAMP: usize = 18;
    pub const E_BRAKE: usize = 19;
    pub const E_STOP: usize = 20;
    /// Work of the bumper part's plastic hinge plus its kinetic energy lost
    /// when it stops against the structure.
    pub const E_BUMPER: usize = 21;
    /// CG lateral (world y) speed. While the barrier edge holds the car it
    /// follows from the constraint (see `Vehicle::lateral_speed`); once the
    /// contact ends the body moves freely in the ground plane.
    pub const VY: usize = 22;
    /// Kinetic energy lost in the plastic lateral impulse when the barrier
    /// edge catches a car that slides along it (re-contact).
    pub const E_LAT: usize = 23;
    /// Work done on the body by the active suspension forces (the one
    /// external power; the energy residual counts it as input).
    pub const E_INPUT: usize = 24;
}

/// A rail takes load only while the car faces the barrier, |yaw| < 45 deg:
/// beyond that the yawed car's corner and side, which the model does not
/// have, would meet the barrier, and the rails' crush geometry means nothing.
pub(super) const FACING_COS: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// Number of switching functions (see `Vehicle::switching`).
pub const N_SWITCH: usize = 23;

/// Slots of the switching functions: the first of each family (rails and
/// corners take four, front wheels two).
pub mod sw {
    /// Rail i unloads (while loading) or re-loads (while unloaded).
    pub const RAIL: usize = 0;
    /// Rail i reaches its next stage breakpoint (or the plastic curve).
    pub const STAGE: usize = 4;
    /// Corner k lifts off / touches down.
    pub const LIFT: usize = 8;
    /// The crush reaches front wheel k.
    pub const WHEEL_REACHED: usize = 12;
    /// Corner k's bump stop engages / lets go.
    pub const STOP: usize = 14;
    /// Rigid body, offset: the bumper part tears off.
    pub const BUMPER_TEAR: usize = 18;
    /// Rigid body, offset: the barrier edge lets go (it would pull) or catches the car.
    pub const HOLD: usize = 19;
    /// Rigid body, offset: the body backs off the barrier plane at the edge.
    pub const BACK_OFF: usize = 20;
    /// Rigid body, offset: the edge load path first loads / unloads.
    pub const EDGE_LOAD: usize = 21;
    /// Rigid body, offset: the edge load path ends its gap / collapses.
    pub const EDGE_STAGE: usize = 22;
}

/// Inputs held over a communication step.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Brake torque magnitude per wheel [N m] (>= 0).
    pub brake_torque: [f64; 4],
    /// Active suspension force per corner [N], positive pushes the body up.
    pub as_force: [f64; 4],
}

/// Discrete part of the state: everything the switching events change.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Mode {
    pub rails: [RailState; 4],
    /// Offset: the load path on the barrier edge's line (no recoil, like a rail).
    pub edge: RailState,
    pub airborne: [bool; 4],
    /// Front wheel reached by the crush: its tyre no longer brakes.
    pub wheel_blocked: [bool; 2],
    pub in_stop: [bool; 4],
    /// First rail contact happened.
    pub contact_started: bool,
    /// Offset: the barrier edge holds the car laterally (an impacted rail
    /// is pressed against the barrier).
    pub pivot_engaged: bool,
    /// Offset: the bumper part no longer transmits load to the outer rails
    /// (torn off at `bumper_max_rot`, or the car left the barrier).
    pub bumper_off: bool,
}

/// Every intermediate quantity of one evaluation (used for the derivatives,
/// the switching functions and the outputs).
#[derive(Debug, Clone, Copy, Default)]
pub struct Eval {
    pub rail_defl: [f64; 4],
    pub rail_rate: [f64; 4],
    pub rail_force: [f64; 4],
    /// Offset: deformation and force of the barrier-edge load path.
    pub edge_defl: f64,
    pub edge_force: f64,
    pub susp_defl: [f64; 4],
    pub susp_rate: [f64; 4],
    /// Unclamped corner support force (negative means the wheel would pull).
    pub support_raw: [f64; 4],
    /// Tyre vertical load (= corner support force on the body) [N].
    pub fz: [f64; 4],
    pub slip: [f64; 4],
    /// Tyre longitudinal force, positive = braking (backwards on the car) [N].
    pub fb: [f64; 4],
    /// Tyre lateral force on the car along body y [N].
    pub flat: [f64; 4],
    pub tb_applied: [f64; 4],
    pub wheel_v: [f64; 4],
    pub stop_force: [f64; 4],
    /// Crush of the front face at the lateral position of each front wheel.
    pub wheel_line_crush: [f64; 2],
    /// Accelerations.
    pub ax: f64,
    pub az: f64,
    pub pitch_acc: f64,
    pub yaw_acc: f64,
    pub roll_acc: f64,
    pub bumper_yaw_acc: f64,
    pub domega: [f64; 4],
    /// CG lateral (world y) speed [m/s] and acceleration [m/s^2].
    pub vy: f64,
    pub ay: f64,
    /// Lateral reaction of the barrier edge on the car (world y) [N].
    pub r_lat: f64,
    /// Powers feeding the energy accumulators.
    pub p_rail: f64,
    pub p_tyre: f64,
    pub p_damp: f64,
    pub p_brake: f64,
    pub p_stop: f64,
    pub p_bumper: f64,
    pub p_input: f64,
}

/// Parameters plus the derived geometry, the inputs and the discrete mode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Vehicle {
    pub p: VehicleParams,
    pub inputs: Inputs,
    pub mode: Mode,
    /// Static tyre load per wheel [N].
    pub w_static: [f64; 4],
    pub wheel_x: [f64; 4],
    pub wheel_y: [f64; 4],
    pub rail_y: [f64; 4],
    pub rail_z: [f64; 4],
    /// Rail loaded through the rotating bumper part (offset, outer side).
    pub rail_via_bumper: [bool; 4],
    /// Front wheel lies behind the barrier (can be reached by the crush).
    pub wheel_behind_barrier: [bool; 2],
    /// Lateral position of the impact point (pivot) [m].
    pub y_pivot: f64,
    /// Height of the barrier edge's lateral hold relative to the CG [m]
    /// (midway between the upper and lower rails).
    pub z_pivot: f64,
    /// Offset: force law of the barrier-edge load path (None: no such path,
    /// always in the full frontal scenario).
    pub edge_curve: Option<RailCurve>,
}

pub const RAIL_NAMES: [&str; 4] = ["uR", "uL", "lR", "lL"];
pub const CORNER_NAMES: [&str; 4] = ["fR", "fL", "rR", "rL"];

impl Vehicle {
    pub fn new(p: VehicleParams) -> Self {
        let g = geometry::layout(&p);
        let side = p.offset_side as f64;
        let offset = p.scenario == Scenario::Offset;
        // Offset: the rails on the far side of the edge are loaded through
        // the bumper part, and only the near front wheel can be reached.
        let rail_via_bumper = g.rail_y.map(|y| offset && y * side <= 0.0);
        let wheel_behind_barrier = [0, 1].map(|k| !offset || g.wheel_y[k] * side > 0.0);
        Vehicle {
            inputs: Inputs::default(),
            mode: Mode::default(),
            w_static: g.w_static,
            wheel_x: g.wheel_x,
            wheel_y: g.wheel_y,
            rail_y: g.rail_y,
            rail_z: g.rail_z,
            rail_via_bumper,
            wheel_behind_barrier,
            y_pivot: if offset { g.edge_y } else { 0.0 },
            z_pivot: g.z_pivot,
            edge_curve: if offset && p.formulation == Formulation::RigidBody {
                p.edge_curve()
            } else {
                None
            },
            p,
        }
    }

    pub fn offset(&self) -> bool {
        self.p.scenario == Scenario::Offset
    }

    /// The paper's equations (not the rigid body).
    pub fn paper(&self) -> bool {
        self.p.formulation == Formulation::Paper
    }

    /// The barrier edge holds the car laterally (offset, while an impacted
    /// rail presses on the barrier).
    pub fn pivot(&self) -> bool {
        self.offset() && self.mode.pivot_engaged
    }

    /// World lateral speed of the CG: from the edge constraint while it
    /// holds (the body point at the barrier plane, at the hold's height, has
    /// no lateral speed), else the free state.
    pub fn lateral_speed(&self, y: &State) -> f64 {
        if self.pivot() {
            let c = self.z_pivot * y[ix::YAW].cos();
            -y[ix::YAW_RATE] * (-y[ix::X]) + c * y[ix::ROLL_RATE]
        } else {
            y[ix::VY]
        }
    }

    /// Velocity-level constraint residual of the edge hold: lateral speed of
    /// the body point at the barrier plane and the hold's height.
    fn hold_residual(&self, y: &State) -> f64 {
        let c = self.z_pivot * y[ix::YAW].cos();
        y[ix::VY] + y[ix::YAW_RATE] * (-y[ix::X]) - c * y[ix::ROLL_RATE]
    }

    /// The edge catches the car: plastic lateral impulse J at the edge that
    /// brings the constraint residual to zero (lateral speed, yaw and roll
    /// rates jump); the kinetic energy lost is booked in `E_LAT`.
    fn engage_pivot(&mut self, y: &mut State) {
        let p = &self.p;
        let d = -y[ix::X];
        let c = self.z_pivot * y[ix::YAW].cos();
        let g = self.hold_residual(y);
        let e0 = self.mechanical_energy(y);
        let j = -g / (1.0 / p.m + d * d / p.izz + c * c / p.ixx);
        y[ix::VY] += j / p.m;
        y[ix::YAW_RATE] += d * j / p.izz;
        y[ix::ROLL_RATE] -= c * j / p.ixx;
        self.mode.pivot_engaged = true;
        y[ix::E_LAT] += e0 - self.mechanical_energy(y);
    }

    /// Initial state: `d0` before the barrier at `v0`, static equilibrium,
    /// wheels rolling without slip.
    pub fn initial_state(&self) -> State {
        let mut y = [0.0; N];
        y[ix::X] = -(self.p.d0 + self.p.l_front());
        y[ix::VX] = self.p.v0;
        for k in 0..4 {
            y[ix::OMEGA + k] = self.p.v0 / self.p.rw;
        }
        y
    }

    /// Crush of the front face at lateral body position `yl` (positive once
    /// the face is through the barrier plane); pitch ignored (face = bumper).
    pub fn face_crush(&self, y: &State, yl: f64) -> f64 {
        let (s, c) = sin_cos(y[ix::YAW]);
        y[ix::X] + self.p.l_front() * c - yl * s
    }

    /// Crush reported as the deformation of the front end: the CG line in the
    /// full case, the impacted rails' line in the offset case.
    pub fn front_crush(&self, y: &State) -> f64 {
        if self.paper() {
            return self.paper_front_crush(y);
        }
        if self.offset() {
            if y[ix::YAW].cos() < FACING_COS {
                // turned away from the barrier: nothing is being crushed
                return 0.0;
            }
            self.face_crush(y, self.p.offset_side as f64 * self.p.rail_half())
        } else {
            self.face_crush(y, 0.0)
        }
    }

    /// Rail deformation and its rate from rigid-body kinematics: how far the
    /// rail's root (moving with the body) has advanced towards the barrier,
    /// normal to its face.
    fn rail_kinematics(&self, y: &State, i: usize) -> (f64, f64) {
        self.rail_kinematics_with(y, i, &Trig::of(y))
    }

    fn rail_kinematics_with(&self, y: &State, i: usize, tr: &Trig) -> (f64, f64) {
        if self.paper() {
            let g = self.paper_rail_geometry(y, i, tr);
            return (g.defl, g.rate);
        }
        let (d, dd, _, _) = self.rail_geometry(y, i, tr);
        (d, dd)
    }

    /// Deformation, its rate, and the partial derivatives of the
    /// deformation with respect to X and phi (the generalized forces of a
    /// rail are -Fs times these, so its power is exactly -Fs delta').
    fn rail_geometry(&self, y: &State, i: usize, tr: &Trig) -> (f64, f64, f64, f64) {
        let p = &self.p;
        let (mut d, mut dd, d_dphi) = self.root_geometry(y, self.rail_y[i], self.rail_z[i], tr);
        if self.rail_via_bumper[i] {
            d -= p.lo * tr.sin_bumper;
            dd -= p.lo * tr.cos_bumper * y[ix::BUMPER_YAW_RATE];
        }
        (d, dd, 1.0, d_dphi)
    }

    /// Crush, its rate and its yaw derivative for a structure whose root
    /// sits on the body at b = (rail_x, yi, zi) and meets the barrier with
    /// the front face (the rails, and the barrier-edge path at yi = y_pivot).
    ///
    /// The root sits at `r = Rz(yaw) Ry(pitch) b` from the CG; the crush is
    /// how far it has advanced along world x beyond first contact, regular
    /// at any yaw, and `d(r.x)/d(yaw) = -r.y`. The rate is `r.x`'s time
    /// derivative written out term by term (its sums in the order the
    /// study's results were pinned with, which a matrix product would
    /// change in the last bit).
    fn root_geometry(&self, y: &State, yi: f64, zi: f64, tr: &Trig) -> (f64, f64, f64) {
        let xa = self.p.rail_x;
        let pitched = tr.pitch() * Vector3::new(xa, yi, zi);
        let r = tr.yaw() * pitched;
        let (sp, cp) = (tr.sin_yaw, tr.cos_yaw);
        let (wth, wphi) = (y[ix::PITCH_RATE], y[ix::YAW_RATE]);
        // d(pitched.x)/dt = pitched.z * pitch rate
        let v_root = y[ix::VX] + pitched.z * wth * cp - pitched.x * sp * wphi - yi * cp * wphi;
        let d = (self.p.l_front() - xa) + (y[ix::X] + r.x);
        (d, v_root, -r.y)
    }

    /// Height of the barrier-edge path's root relative to the CG [m].
    fn edge_z(&self) -> f64 {
        -self.p.edge_depth
    }

    /// Deformation and rate of the barrier-edge load path (offset).
    fn edge_kinematics(&self, y: &State, tr: &Trig) -> (f64, f64, f64) {
        self.root_geometry(y, self.y_pivot, self.edge_z(), tr)
    }

    /// Evaluate forces and accelerations in the current mode.
    ///
    /// The stages add into one `BodyLoads` in a fixed order (rails, edge
    /// path, suspension, tyres): the sums' bits, and so the study's
    /// results, depend on that order.
    pub fn eval(&self, y: &State) -> Eval {
        if self.paper() {
            return self.paper_eval(y);
        }
        let p = &self.p;
        let mut e = Eval::default();
        let tr = Trig::of(y);
        e.vy = self.lateral_speed(y);
        let mut loads = BodyLoads::default();
        self.rail_loads(y, &tr, &mut e, &mut loads);
        self.edge_loads(y, &tr, &mut e, &mut loads);
        self.suspension_loads(y, &tr, &mut e, &mut loads);
        self.tyre_loads(y, &tr, &mut e, &mut loads);
        e.ax = loads.fx_world / p.m;
        e.az = (loads.fz_sum - p.m * G) / p.m;
        e.pitch_acc = loads.m_pitch / p.iyy;
        if self.offset() {
            self.lateral_accelerations(y, &tr, &loads, &mut e);
            self.bumper_acceleration(y, loads.m_bumper, &mut e);
        }
        for k in 0..2 {
            e.wheel_line_crush[k] =
                y[ix::X] + p.l_front() * tr.cos_yaw - self.wheel_y[k] * tr.sin_yaw;
        }
        e
    }

    /// The rails' crush forces and their generalized forces.
    fn rail_loads(&self, y: &State, tr: &Trig, e: &mut Eval, loads: &mut BodyLoads) {
        let p = &self.p;
        let md = &self.mode;
        for i in 0..4 {
            let (d, dd, d_dx, d_dyaw) = self.rail_geometry(y, i, tr);
            e.rail_defl[i] = d;
            e.rail_rate[i] = dd;
            let curve = if i < 2 { &p.rail_upper } else { &p.rail_lower };
            let f = if self.rail_via_bumper[i] && md.bumper_off {
                0.0
            } else {
                md.rails[i].force(curve, d)
            };
            e.rail_force[i] = f;
            e.p_rail += f * dd;
            // generalized forces of the crush: the barrier pushes normal to
            // its face (world -x) with Fs on the rail's line through its
            // root; no tangential force (the edge's lateral hold is the
            // constraint), so the rail's power is exactly -Fs delta'
            loads.fx_world -= f * d_dx;
            loads.m_pitch += f * (p.rail_x * tr.sin_pitch - self.rail_z[i] * tr.cos_pitch);
            loads.m_yaw -= f * d_dyaw;
            if self.rail_via_bumper[i] {
                loads.m_bumper += p.lo * tr.cos_bumper * f;
            }
        }
    }

    /// The barrier-edge path (offset only): a normal force on the barrier
    /// at the edge's line, generalized forces of its crush as for a rail.
    fn edge_loads(&self, y: &State, tr: &Trig, e: &mut Eval, loads: &mut BodyLoads) {
        let Some(curve) = &self.edge_curve else {
            return;
        };
        let p = &self.p;
        let (d, dd, d_dyaw) = self.edge_kinematics(y, tr);
        let f = self.mode.edge.force(curve, d);
        e.edge_defl = d;
        e.edge_force = f;
        e.p_rail += f * dd;
        loads.fx_world -= f;
        loads.m_pitch += f * (p.rail_x * tr.sin_pitch - self.edge_z() * tr.cos_pitch);
        loads.m_yaw -= f * d_dyaw;
    }

    /// Suspension of corner `k`: what the corner's springs, damper, bump
    /// stop and active force would push on the body. The same numbers
    /// serve the forces and the lift-off / bump-stop switching functions.
    pub(super) fn corner(&self, y: &State, tr: &Trig, k: usize) -> Corner {
        let p = &self.p;
        let (xk, yk) = (self.wheel_x[k], self.wheel_y[k]);
        let defl = -y[ix::Z] + xk * tr.sin_pitch - yk * tr.sin_roll;
        let rate = -y[ix::VZ] + xk * tr.cos_pitch * y[ix::PITCH_RATE]
            - yk * tr.cos_roll * y[ix::ROLL_RATE];
        let (ks, damping) = if k < 2 {
            (p.ks_f, p.c_f)
        } else {
            (p.ks_r, p.c_r)
        };
        let stop = if self.mode.in_stop[k] {
            p.k_stop * (defl - p.susp_stop)
        } else {
            0.0
        };
        let raw = self.w_static[k] + ks * defl + damping * rate + self.inputs.as_force[k] + stop;
        Corner {
            defl,
            rate,
            damping,
            stop,
            raw,
        }
    }

    /// Suspension forces, tyre loads and their moments on the body.
    pub(super) fn suspension_loads(
        &self,
        y: &State,
        tr: &Trig,
        e: &mut Eval,
        loads: &mut BodyLoads,
    ) {
        let md = &self.mode;
        for k in 0..4 {
            let (xk, yk) = (self.wheel_x[k], self.wheel_y[k]);
            let c = self.corner(y, tr, k);
            let (d, dd) = (c.defl, c.rate);
            e.susp_defl[k] = d;
            e.susp_rate[k] = dd;
            e.stop_force[k] = c.stop;
            e.support_raw[k] = c.raw;
            let s = if md.airborne[k] { 0.0 } else { c.raw };
            e.fz[k] = s;
            if !md.airborne[k] {
                e.p_damp += c.damping * dd * dd;
                e.p_stop += c.stop * dd;
                // the actuator pushes the body up while it moves up at -dd
                e.p_input -= self.inputs.as_force[k] * dd;
            }
            loads.fz_sum += s;
            loads.m_pitch -= xk * tr.cos_pitch * s;
            loads.m_roll += yk * tr.cos_roll * s;
        }
    }

    /// Wheels and tyres: spin accelerations, tyre forces and their moments.
    fn tyre_loads(&self, y: &State, tr: &Trig, e: &mut Eval, loads: &mut BodyLoads) {
        let p = &self.p;
        let hz = p.h + y[ix::Z];
        let mut m_yaw_tyre = 0.0;
        let mut fy_tyre_body = 0.0;
        for k in 0..4 {
            let t = self.tyre(y, tr, hz, k, e);
            let (xk, yk) = (self.wheel_x[k], self.wheel_y[k]);
            loads.fx_world += -t.fb * tr.cos_yaw - t.flat * tr.sin_yaw;
            loads.fy_world += -t.fb * tr.sin_yaw + t.flat * tr.cos_yaw;
            fy_tyre_body += t.flat;
            // pitch: tyre force through the hub, brake reaction torque on the body
            loads.m_pitch += (hz - p.rw) * t.fb + t.tb;
            m_yaw_tyre += yk * t.fb + xk * t.flat;
        }
        loads.m_yaw += m_yaw_tyre;
        loads.m_roll += hz * fy_tyre_body;
    }

    /// Wheel `k`: slip, tyre forces, brake torque, spin acceleration and
    /// the powers they dissipate (into `e`); `hz` is the CG height.
    pub(super) fn tyre(&self, y: &State, tr: &Trig, hz: f64, k: usize, e: &mut Eval) -> TyreForces {
        let p = &self.p;
        let (vx, vy) = (y[ix::VX], e.vy);
        let (pitch_rate, yaw_rate) = (y[ix::PITCH_RATE], y[ix::YAW_RATE]);
        let (xk, yk) = (self.wheel_x[k], self.wheel_y[k]);
        let omega = y[ix::OMEGA + k];
        // hub speed along the wheel heading: CG velocity, yaw about the CG,
        // pitch about the CG at the hub height (hz - rw below the CG)
        let v_hub = vx * tr.cos_yaw + vy * tr.sin_yaw - yaw_rate * yk - pitch_rate * (hz - p.rw);
        e.wheel_v[k] = v_hub;
        let lam = tyre::slip(v_hub, omega, p.rw, p.slip_v_eps);
        e.slip[k] = lam;
        let blocked = k < 2 && self.mode.wheel_blocked[k];
        let fb = if blocked {
            0.0
        } else {
            tyre::mu(lam, p.mu_o, p.lambda_o) * e.fz[k]
        };
        e.fb[k] = fb;
        let tb = self.inputs.brake_torque[k].max(0.0) * tanh(omega / p.brake_omega_eps);
        e.tb_applied[k] = tb;
        e.domega[k] = (p.rw * fb - tb) / p.iw;
        e.p_tyre += fb * (v_hub - omega * p.rw);
        e.p_brake += tb * (omega - pitch_rate);
        // lateral sliding of the contact patch (body y)
        let v_lat = if self.paper() {
            self.paper_lateral_slip(y, hz, k)
        } else {
            -vx * tr.sin_yaw + vy * tr.cos_yaw + yaw_rate * xk + hz * y[ix::ROLL_RATE]
        };
        // a front wheel reached by the crush no longer grips sideways
        // either: the paper's arm (lb - x) of its friction in [4] vanishes
        let flat = if self.offset() && !blocked {
            // friction circle: what the longitudinal force leaves
            let cap = ((p.mu_lat * e.fz[k]).powi(2) - fb * fb).max(0.0).sqrt();
            -cap * tanh(v_lat / p.v_lat_eps)
        } else {
            0.0
        };
        e.flat[k] = flat;
        e.p_tyre -= flat * v_lat;
        TyreForces { fb, flat, tb }
    }

    /// Lateral, yaw and roll accelerations (offset): free in the ground
    /// plane, or held by the barrier edge with its reaction in closed form.
    fn lateral_accelerations(&self, y: &State, tr: &Trig, loads: &BodyLoads, e: &mut Eval) {
        let p = &self.p;
        if self.pivot() {
            let dpiv = -y[ix::X]; // CG to barrier plane (world x)
            let (yaw_rate, roll_rate) = (y[ix::YAW_RATE], y[ix::ROLL_RATE]);
            // lateral hold at the barrier edge, at height z_pivot:
            // Y' + D phi' - c psi' = 0 with c = z_pivot cos(phi), D = -X.
            // Its derivative with Newton-Euler for Y, phi, psi and the
            // reaction R (world y, at the edge) gives R in closed form.
            let c = self.z_pivot * tr.cos_yaw;
            let rhs = y[ix::VX] * yaw_rate
                - self.z_pivot * tr.sin_yaw * yaw_rate * roll_rate
                - loads.fy_world / p.m
                - dpiv * loads.m_yaw / p.izz
                + c * loads.m_roll / p.ixx;
            let r = rhs / (1.0 / p.m + dpiv * dpiv / p.izz + c * c / p.ixx);
            e.r_lat = r;
            e.ay = (loads.fy_world + r) / p.m;
            e.yaw_acc = (loads.m_yaw + dpiv * r) / p.izz;
            e.roll_acc = (loads.m_roll - c * r) / p.ixx;
        } else {
            e.ay = loads.fy_world / p.m;
            e.yaw_acc = loads.m_yaw / p.izz;
            e.roll_acc = loads.m_roll / p.ixx;
        }
    }

    /// The bumper part's rotation (offset) while it carries load: driven
    /// by the outer rails, held back by the beam's plastic hinge at the
    /// barrier edge.
    pub(super) fn bumper_acceleration(&self, y: &State, m_bumper: f64, e: &mut Eval) {
        let md = &self.mode;
        if md.contact_started && !md.bumper_off {
            let p = &self.p;
            let hinge = p.bumper_hinge_moment * tanh(y[ix::BUMPER_YAW_RATE] / 0.1);
            e.bumper_yaw_acc = (m_bumper - hinge) / p.izzb;
            e.p_bumper = hinge * y[ix::BUMPER_YAW_RATE];
        }
    }

    /// Time derivative of the state in the current mode.
    pub fn deriv(&self, y: &State, dy: &mut State) -> Eval {
        let e = self.eval(y);
        dy[ix::X] = y[ix::VX];
        dy[ix::VX] = e.ax;
        dy[ix::Z] = y[ix::VZ];
        dy[ix::VZ] = e.az;
        dy[ix::PITCH] = y[ix::PITCH_RATE];
        dy[ix::PITCH_RATE] = e.pitch_acc;
        if self.offset() {
            dy[ix::YAW] = y[ix::YAW_RATE];
            dy[ix::YAW_RATE] = e.yaw_acc;
            dy[ix::ROLL] = y[ix::ROLL_RATE];
            dy[ix::ROLL_RATE] = e.roll_acc;
            // the stopped bumper part turns with the body
            // the part turns about the edge while it carries load; torn off
            // (or left behind) it is frozen: its angle is only an output
            let moving = self.mode.contact_started && !self.mode.bumper_off;
            dy[ix::BUMPER_YAW] = if moving { y[ix::BUMPER_YAW_RATE] } else { 0.0 };
            dy[ix::BUMPER_YAW_RATE] = if moving { e.bumper_yaw_acc } else { 0.0 };
            dy[ix::VY] = e.ay;
        } else {
            dy[ix::YAW..=ix::BUMPER_YAW_RATE].fill(0.0);
            dy[ix::VY] = 0.0;
        }
        dy[ix::E_LAT] = 0.0;
        dy[ix::OMEGA..ix::OMEGA + 4].copy_from_slice(&e.domega);
        dy[ix::E_RAIL] = e.p_rail;
        dy[ix::E_TYRE] = e.p_tyre;
        dy[ix::E_DAMP] = e.p_damp;
        dy[ix::E_BRAKE] = e.p_brake;
        dy[ix::E_STOP] = e.p_stop;
        dy[ix::E_BUMPER] = e.p_bumper;
        dy[ix::E_INPUT] = e.p_input;
        e
    }

    /// Switching functions: an event happens when one crosses from < 0 to >= 0.
    /// 0..4 rail unload (loading) / reload (unloaded); 4..8 stage breakpoints;
    /// 8..12 lift-off / touch-down; 12..14 crush reaches a front wheel;
    /// 14..18 bump stop; 18 bumper part tears off; 19 barrier edge lets go
    /// (the edge would pull) / catches the car; 20 the body backs off the
    /// barrier plane at the edge.
    pub fn switching(&self, y: &State, g: &mut [f64; N_SWITCH]) {
        if self.paper() {
            return self.paper_switching(y, g);
        }
        let tr = Trig::of(y);
        let e_rails: [(f64, f64); 4] =
            std::array::from_fn(|i| self.rail_kinematics_with(y, i, &tr));
        for (i, &(d, dd)) in e_rails.iter().enumerate() {
            let (unload_reload, stage) = self.rail_switching(i, d, dd, &tr);
            g[sw::RAIL + i] = unload_reload;
            g[sw::STAGE + i] = stage;
        }
        self.corner_switching(y, &tr, g);
        self.bumper_switching(y, g);
        self.hold_switching(y, &tr, &e_rails, g);
        self.edge_switching(y, &tr, g);
    }

    /// Switching functions i (unload / reload) and 4 + i (next stage) of
    /// rail `i` at deformation `d` and rate `dd`.
    pub(super) fn rail_switching(&self, i: usize, d: f64, dd: f64, tr: &Trig) -> (f64, f64) {
        let p = &self.p;
        let md = &self.mode;
        let curve = if i < 2 { &p.rail_upper } else { &p.rail_lower };
        let r = &md.rails[i];
        if self.rail_via_bumper[i] && md.bumper_off {
            // nothing left in front of an outer rail
            (-1.0, -1.0)
        } else if r.loading {
            let unload = if self.offset() {
                (-dd).max(FACING_COS - tr.cos_yaw)
            } else {
                -dd
            };
            let stage = if r.elastic {
                // elastic re-loading line meets the plastic curve
                curve.k[0] * (d - r.reload_from) - curve.force(d)
            } else if r.stage < curve.d.len() {
                d - curve.d[r.stage]
            } else {
                -1.0
            };
            (unload, stage)
        } else {
            let mut reload = d - r.reload_threshold(p.rail_reload_gap);
            if self.offset() {
                reload = reload.min(tr.cos_yaw - FACING_COS);
            }
            (reload, -1.0)
        }
    }

    /// Switching functions 8..12 (lift-off / touch-down), 14..18 (bump
    /// stop) and 12..14 (the crush reaches a front wheel).
    pub(super) fn corner_switching(&self, y: &State, tr: &Trig, g: &mut [f64; N_SWITCH]) {
        let p = &self.p;
        let md = &self.mode;
        for k in 0..4 {
            let Corner { defl: d, raw, .. } = self.corner(y, tr, k);
            g[sw::LIFT + k] = if md.airborne[k] { raw } else { -raw };
            g[sw::STOP + k] = if md.in_stop[k] {
                p.susp_stop - d
            } else {
                d - p.susp_stop
            };
        }
        for k in 0..2 {
            g[sw::WHEEL_REACHED + k] = if md.wheel_blocked[k] || !self.wheel_behind_barrier[k] {
                -1.0
            } else {
                self.face_crush(y, self.wheel_y[k]) - p.lb
            };
        }
    }

    /// Switching function 18: the part tears off at bumper_max_rot
    /// relative to the body (the outer side of the face turns forward by
    /// side * yaw).
    fn bumper_switching(&self, y: &State, g: &mut [f64; N_SWITCH]) {
        let p = &self.p;
        let md = &self.mode;
        let side = p.offset_side as f64;
        g[sw::BUMPER_TEAR] = if self.offset() && md.contact_started && !md.bumper_off {
            y[ix::BUMPER_YAW] - side * y[ix::YAW] - p.bumper_max_rot
        } else {
            -1.0
        };
    }

    /// Switching functions 19 and 20 of the barrier edge's lateral hold.
    /// The hold is unilateral: its side face can only push the car towards
    /// the open side (side * R < 0). It lets go when it would have to pull
    /// (19) or once the body has backed off the barrier plane at the edge
    /// (20); it catches the car again when the body point at the edge
    /// starts moving into the side face.
    fn hold_switching(
        &self,
        y: &State,
        tr: &Trig,
        e_rails: &[(f64, f64); 4],
        g: &mut [f64; N_SWITCH],
    ) {
        let md = &self.mode;
        let side = self.p.offset_side as f64;
        // penetration at the edge's line: the impacted rails' crush carried
        // over to the edge's lateral position (pitch included, as for the
        // contact itself)
        let edge_pen = (0..4)
            .filter(|&i| !self.rail_via_bumper[i])
            .map(|i| e_rails[i].0 + (self.rail_y[i] - self.y_pivot) * tr.sin_yaw)
            .fold(f64::NEG_INFINITY, f64::max);
        if self.offset() && md.pivot_engaged {
            g[sw::HOLD] = side * self.eval(y).r_lat;
            g[sw::BACK_OFF] = -edge_pen;
        } else if self.offset() && md.contact_started && edge_pen > 0.0 {
            g[sw::HOLD] = side * self.hold_residual(y);
            g[sw::BACK_OFF] = -1.0;
        } else {
            g[sw::HOLD] = -1.0;
            g[sw::BACK_OFF] = -1.0;
        }
    }

    /// Switching functions 21 (edge path first load / unload) and 22 (its
    /// stage breakpoints): the rails' rules with the facing condition of the
    /// offset, but no re-loading.
    fn edge_switching(&self, y: &State, tr: &Trig, g: &mut [f64; N_SWITCH]) {
        g[sw::EDGE_LOAD] = -1.0;
        g[sw::EDGE_STAGE] = -1.0;
        let Some(curve) = &self.edge_curve else {
            return;
        };
        let (d, dd, _) = self.edge_kinematics(y, tr);
        let r = &self.mode.edge;
        if r.loading {
            g[sw::EDGE_LOAD] = (-dd).max(FACING_COS - tr.cos_yaw);
            g[sw::EDGE_STAGE] = if r.stage < curve.d.len() {
                d - curve.d[r.stage]
            } else {
                -1.0
            };
        } else if r.dmax <= 0.0 {
            // first contact of the face at the edge's line
            g[sw::EDGE_LOAD] = d.min(tr.cos_yaw - FACING_COS);
        }
        // once released the collapsed path carries nothing more: the cross
        // member has been pushed past the edge (g[sw::EDGE_LOAD] stays -1)
    }

    /// Mode change of the barrier-edge path (events 21, 22).
    fn apply_edge_events(&mut self, y: &State, fired: &[bool; N_SWITCH], log: &mut Vec<EventKind>) {
        let Some(curve) = self.edge_curve.clone() else {
            return;
        };
        let (d, _, _) = self.edge_kinematics(y, &Trig::of(y));
        let r = &mut self.mode.edge;
        if fired[sw::EDGE_LOAD] {
            if r.loading {
                r.loading = false;
                r.dmax = r.dmax.max(d);
                log.push(EventKind::EdgeUnload);
            } else {
                r.loading = true;
                r.stage = curve.stage_of(d.max(0.0));
                r.elastic = false;
                if !self.mode.contact_started {
                    self.mode.contact_started = true;
                    log.push(EventKind::ContactStart);
                }
                log.push(EventKind::EdgeLoad);
            }
        } else if fired[sw::EDGE_STAGE] && r.loading {
            r.stage = (r.stage + 1).min(curve.d.len());
            log.push(EventKind::EdgeCollapse);
        }
        let r = &mut self.mode.edge;
        if r.loading {
            r.dmax = r.dmax.max(d);
        }
    }

    /// Apply the mode changes of the switching functions that fired; `y` may be
    /// modified (bumper part torn off, barrier edge letting go or catching
    /// the car). What happened is appended to `log`.
    pub fn apply_events(
        &mut self,
        y: &mut State,
        fired: &[bool; N_SWITCH],
        log: &mut Vec<EventKind>,
    ) {
        for i in 0..4 {
            self.apply_rail_events(y, i, fired, log);
        }
        self.apply_corner_events(fired, log);
        if fired[sw::BUMPER_TEAR] {
            self.bumper_off(y);
            log.push(EventKind::BumperTorn);
        }
        if !self.paper() {
            self.apply_edge_events(y, fired, log);
            self.apply_hold_events(y, fired, log);
        }
    }

    /// Mode change of rail `i` (events i and 4 + i).
    fn apply_rail_events(
        &mut self,
        y: &State,
        i: usize,
        fired: &[bool; N_SWITCH],
        log: &mut Vec<EventKind>,
    ) {
        let (d, _) = self.rail_kinematics(y, i);
        let p = &self.p;
        let curve = if i < 2 { &p.rail_upper } else { &p.rail_lower };
        let r = &mut self.mode.rails[i];
        if fired[sw::RAIL + i] {
            if r.loading {
                r.loading = false;
                r.dmax = r.dmax.max(d);
                log.push(EventKind::RailUnload(i));
            } else {
                r.loading = true;
                r.stage = curve.stage_of(d.max(0.0));
                // first contact loads on the plastic curve; re-contact elastically
                r.elastic = r.dmax > 0.0;
                r.reload_from = d;
                if !self.mode.contact_started {
                    self.mode.contact_started = true;
                    log.push(EventKind::ContactStart);
                }
                log.push(EventKind::RailLoad(i));
            }
        } else if fired[sw::STAGE + i] && r.loading && r.elastic {
            r.elastic = false;
            r.stage = curve.stage_of(d);
            log.push(EventKind::Breakpoint(i));
        } else if fired[sw::STAGE + i] && r.loading {
            r.stage = (r.stage + 1).min(curve.d.len());
            r.dmax = r.dmax.max(d);
            log.push(EventKind::Breakpoint(i));
        }
        let r = &mut self.mode.rails[i];
        if r.loading {
            r.dmax = r.dmax.max(d);
        }
    }

    /// Lift-off / touch-down (8..12), bump stops (14..18) and front wheels
    /// reached by the crush (12..14).
    fn apply_corner_events(&mut self, fired: &[bool; N_SWITCH], log: &mut Vec<EventKind>) {
        for k in 0..4 {
            if fired[sw::LIFT + k] {
                self.mode.airborne[k] = !self.mode.airborne[k];
                log.push(if self.mode.airborne[k] {
                    EventKind::LiftOff(k)
                } else {
                    EventKind::TouchDown(k)
                });
            }
            if fired[sw::STOP + k] {
                self.mode.in_stop[k] = !self.mode.in_stop[k];
                log.push(EventKind::BumpStop(k));
            }
        }
        for k in 0..2 {
            if fired[sw::WHEEL_REACHED + k] {
                self.mode.wheel_blocked[k] = true;
                log.push(EventKind::WheelReached(k));
            }
        }
    }

    /// The barrier edge's lateral hold (offset, after first contact) lets
    /// go (events 19, 20) or catches the car (an impacted load path
    /// pressing on the barrier, or event 19).
    fn apply_hold_events(
        &mut self,
        y: &mut State,
        fired: &[bool; N_SWITCH],
        log: &mut Vec<EventKind>,
    ) {
        if !(self.offset() && self.mode.contact_started) {
            return;
        }
        let imp_loading = self.mode.edge.loading
            || (0..4).any(|i| !self.rail_via_bumper[i] && self.mode.rails[i].loading);
        if self.mode.pivot_engaged && (fired[sw::HOLD] || fired[sw::BACK_OFF]) {
            // the edge lets go: the body keeps its lateral speed. Once
            // the body has backed off the plane at the edge, the bumper
            // part, hinged there, stays behind; while the face is still
            // on the barrier (the edge would only have to pull) it keeps
            // bearing on the edge
            y[ix::VY] = self.lateral_speed(y);
            self.mode.pivot_engaged = false;
            if fired[sw::BACK_OFF] && !self.mode.bumper_off {
                self.bumper_off(y);
            }
            log.push(EventKind::PivotRelease);
        } else if !self.mode.pivot_engaged && (imp_loading || fired[sw::HOLD]) {
            self.engage_pivot(y);
            log.push(EventKind::PivotEngage);
        }
    }

    /// The bumper part stops carrying load: its outer rails unload for good
    /// and its kinetic energy is booked as lost (it is debris now).
    fn bumper_off(&mut self, y: &mut State) {
        self.mode.bumper_off = true;
        y[ix::E_BUMPER] += 0.5 * self.p.izzb * y[ix::BUMPER_YAW_RATE].powi(2);
        y[ix::BUMPER_YAW_RATE] = 0.0;
        for i in 0..4 {
            if self.rail_via_bumper[i] && self.mode.rails[i].loading {
                let (d, _) = self.rail_kinematics(y, i);
                let r = &mut self.mode.rails[i];
                r.loading = false;
                r.dmax = r.dmax.max(d);
            }
        }
    }

    /// Energy of the body, wheels and suspension springs with gravity
    /// (for the balance tests): kinetic + potential.
    pub fn mechanical_energy(&self, y: &State) -> f64 {
        let p = &self.p;
        let vy = self.lateral_speed(y);
        let mut e = 0.5 * p.m * (y[ix::VX].powi(2) + vy * vy + y[ix::VZ].powi(2))
            + 0.5 * p.iyy * y[ix::PITCH_RATE].powi(2)
            + 0.5 * p.izz * y[ix::YAW_RATE].powi(2)
            + 0.5 * p.ixx * y[ix::ROLL_RATE].powi(2)
            + 0.5 * p.izzb * y[ix::BUMPER_YAW_RATE].powi(2)
            + p.m * G * y[ix::Z];
        for k in 0..4 {
            e += 0.5 * p.iw * y[ix::OMEGA + k].powi(2);
            let (xk, yk) = (self.wheel_x[k], self.wheel_y[k]);
            let d = -y[ix::Z] + xk * y[ix::PITCH].sin() - yk * y[ix::ROLL].sin();
            let ks = if k < 2 { p.ks_f } else { p.ks_r };
            let w = self.w_static[k];
            // potential of the clamped support force max(0, W + ks d): the
            // static share carries the weight (its potential cancels m g z
            // at rest); a wheel in the air sits at the minimum -W^2 / (2 ks)
            e += if w + ks * d > 0.0 {
                w * d + 0.5 * ks * d * d
            } else {
                -w * w / (2.0 * ks)
            };
        }
        e
    }
}

/// Sines and cosines of the state's angles, computed once per evaluation.
pub(super) struct Trig {
    pub sin_pitch: f64,
    pub cos_pitch: f64,
    pub sin_yaw: f64,
    pub cos_yaw: f64,
    pub sin_roll: f64,
    pub cos_roll: f64,
    pub sin_bumper: f64,
    pub cos_bumper: f64,
}

/// Forces and moments on the body, summed over the load paths by the
/// stages of `Vehicle::eval`.
#[derive(Default)]
pub(super) struct BodyLoads {
    /// Force along world x and y [N].
    pub fx_world: f64,
    pub fy_world: f64,
    /// Moments about the body's pitch, yaw and roll axes [N m].
    pub m_pitch: f64,
    pub m_yaw: f64,
    pub m_roll: f64,
    /// Moment of the outer rails on the bumper part about its hinge [N m].
    pub m_bumper: f64,
    /// Sum of the corner support forces [N].
    pub fz_sum: f64,
}

/// One corner's suspension (see `Vehicle::corner`).
pub(super) struct Corner {
    /// Deflection, positive compressed from static equilibrium [m].
    defl: f64,
    /// Its rate [m/s].
    rate: f64,
    /// Damping coefficient of the corner's axle [N s/m].
    damping: f64,
    /// Bump-stop force [N].
    stop: f64,
    /// Unclamped support force (negative: the wheel would pull) [N].
    raw: f64,
}

/// What one tyre and brake put on the body (see `Vehicle::tyre`).
pub(super) struct TyreForces {
    /// Longitudinal tyre force, positive braking [N].
    pub fb: f64,
    /// Lateral tyre force along body y [N].
    pub flat: f64,
    /// Applied brake torque [N m].
    pub tb: f64,
}

/// `x.sin_cos()`, skipping the library call at exactly 0, where it returns
/// (x, 1) (the sign of a zero kept): yaw, roll and bumper rotation are
/// exactly 0 throughout a full-frontal run, and these calls were a tenth
/// of the study's time.
fn sin_cos(x: f64) -> (f64, f64) {
    if x == 0.0 {
        (x, 1.0)
    } else {
        x.sin_cos()
    }
}

/// `x.tanh()`, skipping the library call where it is exactly +-1: glibc
/// returns +-1 for |x| >= 22 (1 - 2 exp(-44) rounds to 1), and a braked
/// wheel's spin over `brake_omega_eps` is far beyond that.
pub(super) fn tanh(x: f64) -> f64 {
    if x.abs() >= 22.0 {
        1.0f64.copysign(x)
    } else {
        x.tanh()
    }
}

impl Trig {
    /// The body's pitch, about its y axis and positive nose down, as a
    /// rotation of body vectors: `Ry(pitch)`.
    pub(super) fn pitch(&self) -> Rotation3<f64> {
        let (s, c) = (self.sin_pitch, self.cos_pitch);
        Rotation3::from_matrix_unchecked(Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c))
    }

    /// The yaw, about world z and positive nose left: `Rz(yaw)`. The rails'
    /// roots are placed by pitch, then yaw; roll leaves their crush
    /// unchanged to first order and is left out, as in the force directions.
    pub(super) fn yaw(&self) -> Rotation3<f64> {
        let (s, c) = (self.sin_yaw, self.cos_yaw);
        Rotation3::from_matrix_unchecked(Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0))
    }

    pub(super) fn of(y: &State) -> Self {
        let (sin_pitch, cos_pitch) = sin_cos(y[ix::PITCH]);
        let (sin_yaw, cos_yaw) = sin_cos(y[ix::YAW]);
        let (sin_roll, cos_roll) = sin_cos(y[ix::ROLL]);
        let (sin_bumper, cos_bumper) = sin_cos(y[ix::BUMPER_YAW]);
        Trig {
            sin_pitch,
            cos_pitch,
            sin_yaw,
            cos_yaw,
            sin_roll,
            cos_roll,
            sin_bumper,
            cos_bumper,
        }
    }
}

/// What a located event was (for logs and tests).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EventKind {
    ContactStart,
    RailLoad(usize),
    RailUnload(usize),
    Breakpoint(usize),
    LiftOff(usize),
    TouchDown(usize),
    WheelReached(usize),
    BumpStop(usize),
    BumperTorn,
    PivotEngage,
    PivotRelease,
    /// Offset: the barrier-edge load path starts / stops carrying load, collapses.
    EdgeLoad,
    EdgeUnload,
    EdgeCollapse,
}

#[cfg(test)]
mod tests {
    use super::{sin_cos, tanh};

    /// The fast paths give the library's values to the bit (the study's
    /// outputs must not move because of them).
    #[test]
    fn fast_paths_match_the_library_bit_for_bit() {
        let mut xs = vec![
            0.0,
            -0.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            21.999,
            22.0,
            1e300,
        ];
        let mut x = 1e-9;
        while x < 1e4 {
            xs.push(x);
            xs.push(-x);
            x *= 1.37;
        }
        for x in xs {
            let (s, c) = sin_cos(x);
            let (ls, lc) = x.sin_cos();
            if x.is_finite() {
                assert_eq!(
                    (s.to_bits(), c.to_bits()),
                    (ls.to_bits(), lc.to_bits()),
                    "sin_cos({x})"
                );
            }
            assert_eq!(tanh(x).to_bits(), x.tanh().to_bits(), "tanh({x})");
        }
        assert!(tanh(f64::NAN).is_nan());
    }
}
