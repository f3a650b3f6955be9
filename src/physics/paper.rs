//! The paper's formulation: eqs. [1]-[38] of Elkady & Elmarakbi (2012) as
//! printed, with only their misprints fixed (docs/model.md section 7, the
//! column "paper formulation").
//!
//! It shares the state vector, the discrete mode, the rails' force law,
//! the suspension corners and the wheels with the rigid body
//! (`vehicle.rs`), and differs where the paper's equations do:
//!
//! - six degrees of freedom x, z, theta, phi, psi, phi_b: no lateral
//!   translation (the state `VY` stays 0) and no constraint at the edge;
//! - the yaw [4] is written about the point of impact P, with Table 1's
//!   Izz taken there and no transfer term; the rails act through the arms
//!   ai, ao and (la - x), the tyres' lateral friction through (lb - x) and
//!   (l + lb - x), the braking forces through bi, bo;
//! - the pitch [3] takes the braking forces at (z + h), not through the hub
//!   with the brake's reaction torque;
//! - the rail forces keep their lateral components: the impacted rails
//!   through the yaw phi, the outer springs through gamma ([9]), the
//!   inclination of the strut from their roots to the end of the rotating
//!   bumper part ([35], [38]); both enter [1], [4] and [5];
//! - the bumper part [6] turns about P under the outer struts' push,
//!   restrained by the beam's plastic hinge moment (the print leaves the
//!   restraint open: docs/model.md 4.7).
//!
//! The equations are not those of a rigid body (moments about an
//! accelerating point without the inertial term, forces whose work is not
//! the springs' work), so their energy balance does not close: the plant's
//! `energy_residual` output measures what that costs.

use super::params::G;
use super::vehicle::{ix, sw, BodyLoads, Eval, State, Trig, Vehicle, FACING_COS, N_SWITCH};

/// One rail's (or outer strut's) deformation and how its force acts.
#[derive(Debug, Clone, Copy)]
pub struct RailGeometry {
    /// Deformation [m] and its rate [m/s].
    pub defl: f64,
    pub rate: f64,
    /// Force component along the car per newton of spring force
    /// (cos(phi) for an impacted rail, cos(gamma) for an outer strut).
    pub long: f64,
    /// Lateral component along body y per newton.
    pub lat: f64,
    /// Yaw moment about the point of impact per newton [m].
    pub yaw_arm: f64,
    /// Moment on the bumper part about P per newton [m] (outer struts).
    pub bumper_arm: f64,
}

/// tan(phi) kept finite: beyond |phi| = 84 deg the rails are long off the
/// barrier (they load only while |phi| < 45 deg) and the value is unused.
fn tan_clamped(phi: f64) -> (f64, f64) {
    let c = phi.cos().max(0.1);
    let t = phi.sin() / c;
    (t, 1.0 / (c * c))
}

impl Vehicle {
    /// The paper's crush coordinate x: how far the CG line has moved past
    /// the position where the bumper face touches the barrier plane.
    fn paper_x(&self, y: &State) -> f64 {
        y[ix::X] + self.p.l_front()
    }

    /// Deformation of the front end as the study reports it: x (full), the
    /// impacted rails' deformation without the pitch term, x - ai tan(phi)
    /// (offset; [29]-[31]).
    pub(super) fn paper_front_crush(&self, y: &State) -> f64 {
        let x = self.paper_x(y);
        if !self.offset() {
            return x;
        }
        let phi_s = self.p.offset_side as f64 * y[ix::YAW];
        if phi_s.cos() < FACING_COS {
            return 0.0;
        }
        x - self.p.ai * tan_clamped(phi_s).0
    }

    /// World x and lateral speed of the CG for drawing a run. The paper's
    /// yaw is a rotation about P, the barrier edge, fixed in the world once
    /// the crash has begun: the CG sits at P - R(phi) (D, y_P), D = lf + lb - x
    /// ahead of it along the car, and moves with that rotation and with x'.
    /// The rigid body's are its states X and Y'.
    pub fn drawn_cg(&self, y: &State) -> (f64, f64) {
        if !self.paper() || !self.offset() || !self.mode.contact_started {
            return (y[ix::X], self.lateral_speed(y));
        }
        let d = self.p.l_front() - self.paper_x(y);
        let (s, c) = y[ix::YAW].sin_cos();
        let along = d * c - self.y_pivot * s;
        (-along, -y[ix::YAW_RATE] * along + y[ix::VX] * s)
    }

    /// Rail `i`: deformation [29]-[38] and the directions of its force.
    pub(super) fn paper_rail_geometry(&self, y: &State, i: usize, tr: &Trig) -> RailGeometry {
        let p = &self.p;
        let (xa, zi) = (p.rail_x, self.rail_z[i]);
        // pitch term delta_theta from rigid rotation of the root ([32]-[34]
        // with the lower rail's sign fixed)
        let d_th = xa * (tr.cos_pitch - 1.0) + zi * tr.sin_pitch;
        let dd_th = (-xa * tr.sin_pitch + zi * tr.cos_pitch) * y[ix::PITCH_RATE];
        let x = self.paper_x(y);
        let vx = y[ix::VX];
        if !self.offset() {
            return RailGeometry {
                defl: x + d_th,
                rate: vx + dd_th,
                long: 1.0,
                lat: 0.0,
                yaw_arm: 0.0,
                bumper_arm: 0.0,
            };
        }
        let side = p.offset_side as f64;
        let phi_s = side * y[ix::YAW];
        let w_s = side * y[ix::YAW_RATE];
        let (tan_phi, sec2_phi) = tan_clamped(phi_s);
        let (s_phi, c_phi) = (phi_s.sin(), phi_s.cos());
        if !self.rail_via_bumper[i] {
            // impacted rail: yaw about P moves its root back by ai tan(phi)
            return RailGeometry {
                defl: x + d_th - p.ai * tan_phi,
                rate: vx + dd_th - p.ai * sec2_phi * w_s,
                long: c_phi,
                lat: side * s_phi,
                yaw_arm: side * (p.ai * c_phi - (p.la - x) * s_phi),
                bumper_arm: 0.0,
            };
        }
        // outer spring: a strut from its root to the bumper part's end,
        // length S of [38], deformation la - S + delta_theta [35]
        let (sb, cb) = (tr.sin_bumper, tr.cos_bumper);
        let wb = y[ix::BUMPER_YAW_RATE];
        let l_r = p.la - x - p.ao * tan_phi;
        let dl_r = -vx - p.ao * sec2_phi * w_s;
        let a = p.lo * (1.0 - cb);
        let b = p.lo * sb + l_r * c_phi;
        let da = p.lo * sb * wb;
        let db = p.lo * cb * wb + dl_r * c_phi - l_r * s_phi * w_s;
        let s = (a * a + b * b).sqrt().max(1e-9);
        let ds = (a * da + b * db) / s;
        let (cos_g, sin_g) = (b / s, a / s);
        RailGeometry {
            defl: p.la - s + d_th,
            rate: -ds + dd_th,
            long: cos_g,
            lat: -side * sin_g,
            yaw_arm: side * ((p.la - x) * sin_g - p.ao * cos_g),
            bumper_arm: p.lo * (a * sb + b * cb) / s,
        }
    }

    /// Forces and accelerations of eqs. [1]-[6].
    pub(super) fn paper_eval(&self, y: &State) -> Eval {
        let p = &self.p;
        let mut e = Eval::default();
        let tr = Trig::of(y);
        let mut loads = BodyLoads::default();
        self.paper_rail_loads(y, &tr, &mut e, &mut loads);
        self.suspension_loads(y, &tr, &mut e, &mut loads);
        self.paper_tyre_loads(y, &tr, &mut e, &mut loads);
        e.ax = loads.fx_world / p.m;
        e.az = (loads.fz_sum - p.m * G) / p.m;
        e.pitch_acc = loads.m_pitch / p.iyy;
        if self.offset() {
            e.yaw_acc = loads.m_yaw / p.izz;
            e.roll_acc = loads.m_roll / p.ixx;
            self.bumper_acceleration(y, loads.m_bumper, &mut e);
        }
        let x = self.paper_x(y);
        e.wheel_line_crush = [x, x];
        e
    }

    /// The rails' and outer struts' forces in [1] (along the car), [3]
    /// (arms d1, d2 of [7]-[8]), [4] (about P), [5] and [6].
    fn paper_rail_loads(&self, y: &State, tr: &Trig, e: &mut Eval, loads: &mut BodyLoads) {
        let p = &self.p;
        for i in 0..4 {
            let g = self.paper_rail_geometry(y, i, tr);
            e.rail_defl[i] = g.defl;
            e.rail_rate[i] = g.rate;
            let curve = if i < 2 { &p.rail_upper } else { &p.rail_lower };
            let f = self.mode.rails[i].force(curve, g.defl);
            e.rail_force[i] = f;
            e.p_rail += f * g.rate;
            let f_long = f * g.long;
            loads.fx_world -= f_long;
            loads.m_pitch += f_long * (p.rail_x * tr.sin_pitch - self.rail_z[i] * tr.cos_pitch);
            loads.m_yaw += f * g.yaw_arm;
            // a lateral force at the rail's height: roll moment -z_i F_y
            loads.m_roll -= self.rail_z[i] * f * g.lat;
            loads.m_bumper += f * g.bumper_arm;
        }
    }

    /// Tyres in [1] (sum Fb), [3] ((z + h) sum Fb), [4] (Fb times bi, bo;
    /// lateral friction times (lb - x) and (l + lb - x)) and [5].
    fn paper_tyre_loads(&self, y: &State, tr: &Trig, e: &mut Eval, loads: &mut BodyLoads) {
        let p = &self.p;
        let hz = p.h + y[ix::Z];
        for k in 0..4 {
            let t = self.tyre(y, tr, hz, k, e);
            loads.fx_world -= t.fb;
            loads.m_pitch += hz * t.fb;
            loads.m_yaw += self.wheel_y[k] * t.fb - self.paper_tyre_arm(y, k) * t.flat;
            loads.m_roll += hz * t.flat;
        }
    }

    /// Distance of wheel `k` behind the point of impact along the car: the
    /// paper's (lb - x) for the front wheels (0 once the crush has reached
    /// them) and (l + lb - x) for the rear.
    fn paper_tyre_arm(&self, y: &State, k: usize) -> f64 {
        let p = &self.p;
        let x = self.paper_x(y);
        if k < 2 {
            (p.lb - x).max(0.0)
        } else {
            p.l() + p.lb - x
        }
    }

    /// Lateral sliding speed of tyre `k` (body y) from the yaw about P and
    /// the roll: the tyre moves sideways at phi' times its arm.
    pub(super) fn paper_lateral_slip(&self, y: &State, hz: f64, k: usize) -> f64 {
        -y[ix::YAW_RATE] * self.paper_tyre_arm(y, k) + hz * y[ix::ROLL_RATE]
    }

    /// Switching functions of the paper formulation: the rails' and
    /// corners' as in the rigid body, the front wheels reached at x = lb;
    /// no barrier-edge hold, no edge path, no tear-off (18..23 never fire).
    pub(super) fn paper_switching(&self, y: &State, g: &mut [f64; N_SWITCH]) {
        let tr = Trig::of(y);
        for i in 0..4 {
            let r = self.paper_rail_geometry(y, i, &tr);
            let (unload_reload, stage) = self.rail_switching(i, r.defl, r.rate, &tr);
            g[sw::RAIL + i] = unload_reload;
            g[sw::STAGE + i] = stage;
        }
        self.corner_switching(y, &tr, g);
        let x = self.paper_x(y);
        for k in 0..2 {
            let reachable = !self.mode.wheel_blocked[k] && self.wheel_behind_barrier[k];
            g[sw::WHEEL_REACHED + k] = if reachable { x - self.p.lb } else { -1.0 };
        }
        g[sw::BUMPER_TEAR..N_SWITCH].fill(-1.0);
    }
}

#[cfg(test)]
mod tests {
    use super::super::params::{Formulation, Scenario, VehicleParams};
    use super::super::vehicle::{ix, Inputs, Mode, State, Vehicle};

    /// A state 10 cm into a full-frontal crash: pitched, heaving, wheels
    /// spinning slower than the road (braked) or faster (rolling on).
    fn crash_state(v: &Vehicle) -> State {
        let mut y = v.initial_state();
        y[ix::X] = 0.1 - v.p.l_front();
        y[ix::VX] = 15.0;
        y[ix::Z] = -0.01;
        y[ix::VZ] = -0.2;
        y[ix::PITCH] = 0.03;
        y[ix::PITCH_RATE] = 0.4;
        for (k, w) in [40.0, 42.0, 55.0, 60.0].iter().enumerate() {
            y[ix::OMEGA + k] = *w;
        }
        y
    }

    fn vehicle(formulation: Formulation, scenario: Scenario) -> Vehicle {
        let mut v = Vehicle::new(VehicleParams {
            formulation,
            scenario,
            ..Default::default()
        });
        v.inputs = Inputs {
            brake_torque: [900.0, 950.0, 300.0, 350.0],
            as_force: [500.0, 400.0, -300.0, -200.0],
        };
        // every rail loading on its first stage
        v.mode = Mode::default();
        for r in v.mode.rails.iter_mut() {
            r.loading = true;
        }
        v.mode.contact_started = true;
        v
    }

    /// Full frontal, the two formulations differ only in [3]'s brake
    /// term: the paper's (z + h) sum Fb against the rigid body's
    /// (h + z - rw) Fb + Tb, i.e. by sum (rw Fb - Tb) / Iyy in the pitch
    /// acceleration; forces, heave and wheels agree to rounding (the two
    /// compute the crush by different sums).
    #[test]
    fn full_frontal_differs_from_the_rigid_body_by_the_brake_moment_alone() {
        let paper = vehicle(Formulation::Paper, Scenario::Full);
        let rigid = vehicle(Formulation::RigidBody, Scenario::Full);
        let y = crash_state(&paper);
        let (a, b) = (paper.eval(&y), rigid.eval(&y));
        let close = |x: f64, z: f64| (x - z).abs() <= 1e-12 * z.abs().max(1.0);
        for k in 0..4 {
            assert!(close(a.rail_force[k], b.rail_force[k]), "rail {k}");
            assert!(close(a.fb[k], b.fb[k]), "tyre {k}");
            assert!(close(a.domega[k], b.domega[k]), "wheel {k}");
        }
        assert!(close(a.ax, b.ax) && close(a.az, b.az));
        let p = &paper.p;
        let expected: f64 = (0..4)
            .map(|k| (p.rw * a.fb[k] - a.tb_applied[k]) / p.iyy)
            .sum();
        let got = a.pitch_acc - b.pitch_acc;
        assert!(
            (got - expected).abs() < 1e-9 * expected.abs().max(1.0),
            "{got} vs {expected}"
        );
        assert!(
            expected.abs() > 0.1,
            "the state exercises the term: {expected}"
        );
        assert_eq!((a.yaw_acc, a.roll_acc, a.vy), (0.0, 0.0, 0.0));
    }

    /// Offset at the first contact (phi = phi_b = 0, level body): the
    /// outer struts deform as the impacted rails do, push straight back
    /// (gamma = 0), and the yaw moment about P is ai F_impacted - ao F_outer
    /// (by hand: [4] with the lateral terms zero at phi = gamma = 0).
    #[test]
    fn offset_at_contact_loads_both_sides_and_yaws_by_the_arms_about_p() {
        let v = vehicle(Formulation::Paper, Scenario::Offset);
        let mut y = v.initial_state();
        y[ix::X] = 0.02 - v.p.l_front();
        y[ix::VX] = 10.0;
        for k in 0..4 {
            y[ix::OMEGA + k] = 10.0 / v.p.rw;
        }
        let mut v = v;
        v.inputs = Inputs::default();
        let e = v.eval(&y);
        let side = v.p.offset_side as f64;
        let (mut f_imp, mut f_out) = (0.0, 0.0);
        for i in 0..4 {
            assert!(
                (e.rail_defl[i] - 0.02).abs() < 1e-12,
                "rail {i}: {}",
                e.rail_defl[i]
            );
            if v.rail_via_bumper[i] {
                f_out += e.rail_force[i];
            } else {
                f_imp += e.rail_force[i];
            }
        }
        assert!(f_imp > 0.0 && f_out > 0.0);
        let m_yaw = side * (v.p.ai * f_imp - v.p.ao * f_out);
        assert!(
            (e.yaw_acc * v.p.izz - m_yaw).abs() < 1e-9 * m_yaw.abs(),
            "{} vs {m_yaw}",
            e.yaw_acc * v.p.izz
        );
        // no lateral translation in the paper's equations
        assert_eq!(e.vy, 0.0);
        assert_eq!(e.ay, 0.0);
    }

    /// The outer strut's deformation rate is the time derivative of its
    /// deformation (checked against a central difference along the motion).
    #[test]
    fn outer_strut_rate_is_the_derivative_of_its_deformation() {
        let mut v = vehicle(Formulation::Paper, Scenario::Offset);
        v.inputs = Inputs::default();
        let mut y = v.initial_state();
        y[ix::X] = 0.3 - v.p.l_front();
        y[ix::VX] = 12.0;
        y[ix::PITCH] = 0.05;
        y[ix::PITCH_RATE] = 0.7;
        y[ix::YAW] = 0.1;
        y[ix::YAW_RATE] = 1.2;
        y[ix::BUMPER_YAW] = 0.4;
        y[ix::BUMPER_YAW_RATE] = 6.0;
        let i = (0..4).find(|&i| v.rail_via_bumper[i]).unwrap();
        let h = 1e-6;
        let at = |dt: f64| {
            let mut z = y;
            for (q, dq) in [
                (ix::X, ix::VX),
                (ix::PITCH, ix::PITCH_RATE),
                (ix::YAW, ix::YAW_RATE),
                (ix::BUMPER_YAW, ix::BUMPER_YAW_RATE),
            ] {
                z[q] += dt * y[dq];
            }
            v.eval(&z).rail_defl[i]
        };
        let numeric = (at(h) - at(-h)) / (2.0 * h);
        let analytic = v.eval(&y).rail_rate[i];
        assert!(
            (numeric - analytic).abs() < 1e-6 * analytic.abs().max(1.0),
            "{numeric} vs {analytic}"
        );
    }
}
