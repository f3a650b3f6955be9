//! Every parameter of the crash plant, with its default and where it comes from.
//!
//! Published values are the paper's Table 1 (Elkady & Elmarakbi 2012). The
//! unpublished ones start from docs/paper-checks.md section 4
//! and were then calibrated against the free-rolling row of the paper's
//! Table 2 (see docs/model.md, "Calibration"); the offset-only ones (the
//! barrier-edge load path, the bumper hinge) against the free-rolling
//! offset row of its Table 3 (docs/model.md 9.2, examples/offset_fit.rs).
//! The calibrated values are the defaults here.

use super::rail::RailCurve;
use crate::spec::{self, ParamError, ParamSpec};
use crate::{integer, real};
use serde::{Deserialize, Serialize};

/// Full frontal (whole front against a rigid wall) or offset frontal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Scenario {
    Full,
    Offset,
}

/// Which equations of motion the plant integrates (docs/model.md,
/// section 13): the paper's equations [1]-[38] as printed (with
/// only their misprints fixed), or the energy-consistent rigid body.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Formulation {
    /// Eqs. [1]-[38]: six degrees of freedom, yaw about the point of
    /// impact with Table 1's Izz taken there, brake moment (sum Fb)(z + h),
    /// rail forces with their lateral components, the bumper part [6].
    Paper,
    /// Newton-Euler about the CG with lateral translation and a unilateral
    /// constraint at the barrier edge; closes its energy balance.
    RigidBody,
}

impl Formulation {
    /// The FMU's Integer code: 1 paper, 2 rigid body.
    pub fn code(self) -> i32 {
        match self {
            Formulation::Paper => 1,
            Formulation::RigidBody => 2,
        }
    }

    pub fn from_code(c: i32) -> Result<Self, ParamError> {
        match c {
            1 => Ok(Formulation::Paper),
            2 => Ok(Formulation::RigidBody),
            c => Err(ParamError::Rule(format!(
                "formulation = {c}: must be 1 (the paper's equations) or 2 (rigid body)"
            ))),
        }
    }
}

/// Standard gravity [m/s^2].
pub const G: f64 = 9.80665;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    // --- Table 1 ---
    /// Vehicle mass [kg].
    pub m: f64,
    /// Pitch inertia about the CG [kg m^2].
    pub iyy: f64,
    /// Roll inertia about the CG [kg m^2].
    pub ixx: f64,
    /// Yaw inertia about the CG [kg m^2] (Table 1 lists it about the impact
    /// point, but 1750 kg m^2 is only plausible about the CG; the pivot's
    /// parallel-axis part m d^2 is added by the equations).
    pub izz: f64,
    /// Yaw inertia of the rotating bumper part about the impact point [kg m^2].
    pub izzb: f64,
    /// Suspension stiffness per front / rear corner [N/m].
    pub ks_f: f64,
    pub ks_r: f64,
    /// Suspension damping per front / rear corner [N s/m].
    pub c_f: f64,
    pub c_r: f64,
    /// CG to front / rear axle [m].
    pub lf: f64,
    pub lr: f64,
    /// CG height above the ground [m].
    pub h: f64,
    /// Rail length [m] (compartment intrusion once the crush exceeds it).
    pub la: f64,
    /// Bumper face to front wheel centre [m].
    pub lb: f64,
    /// CG to left (bi) / right (bo) wheels [m].
    pub bi: f64,
    pub bo: f64,
    // --- rails (calibration) ---
    /// Force-deformation curve of ONE upper rail (uR = uL) [N/m, m].
    pub rail_upper: RailCurve,
    /// Force-deformation curve of ONE lower rail (lR = lL).
    pub rail_lower: RailCurve,
    /// Height of the upper rails' force line above the CG [m].
    pub e1: f64,
    /// Depth of the lower rails' force line below the CG [m].
    pub e2: f64,
    /// Longitudinal position of the rails' body attachment (centre of
    /// rotation of the force line) ahead of the CG [m].
    pub rail_x: f64,
    /// Extra deformation beyond the previous maximum before an unloaded
    /// rail takes load again [m].
    pub rail_reload_gap: f64,
    // --- tyre / wheel ---
    pub mu_o: f64,
    pub lambda_o: f64,
    /// Lateral (yaw-resisting) friction coefficient; the lateral force is
    /// limited to what the friction circle leaves after the longitudinal force.
    pub mu_lat: f64,
    /// Lateral sliding speed below which the lateral friction is smoothed [m/s].
    pub v_lat_eps: f64,
    /// Wheel radius [m] and spin inertia [kg m^2].
    pub rw: f64,
    pub iw: f64,
    /// Slip denominator floor [m/s].
    pub slip_v_eps: f64,
    /// Wheel speed scale of the brake torque's direction smoothing [rad/s].
    pub brake_omega_eps: f64,
    // --- suspension stop ---
    /// Compression at which the hard bump stop engages [m].
    pub susp_stop: f64,
    /// Bump stop stiffness [N/m].
    pub k_stop: f64,
    // --- equations ---
    /// The equations of motion (default: the paper's).
    pub formulation: Formulation,
    // --- offset geometry ---
    pub scenario: Scenario,
    /// +1: left side hits the barrier, -1: right side.
    pub offset_side: i32,
    /// Impact point to the impacted / outer rail line [m].
    pub ai: f64,
    pub ao: f64,
    /// Arm of the outer rails' load on the rotating bumper part about the impact point [m].
    pub lo: f64,
    /// Rotation (relative to the body) at which the bumper part tears off
    /// at the barrier edge: the outer rails lose their only load path [rad].
    pub bumper_max_rot: f64,
    /// Plastic bending moment of the bumper beam at the barrier edge [N m].
    pub bumper_hinge_moment: f64,
    /// Offset: stiffness of the load path on the barrier edge's line (bumper
    /// beam and cross member bearing on the edge), both levels together [N/m];
    /// 0 removes the path.
    pub edge_k: f64,
    /// Offset: crush force at which that path collapses (it then carries this
    /// force at any further crush; no recoil) [N].
    pub edge_force_max: f64,
    /// Offset: depth of that path's force line below the CG [m].
    pub edge_depth: f64,
    /// Offset: crush of the impacted side's face at the edge's line before
    /// that path meets the barrier edge (the bumper beam's depth in front
    /// of the cross member) [m].
    pub edge_gap: f64,
    // --- run ---
    /// Initial speed [m/s] and initial gap between bumper and barrier [m].
    pub v0: f64,
    pub d0: f64,
    /// Relative tolerance of the adaptive integrator.
    pub rtol: f64,
    /// Most internal steps the integrator may take in one communication
    /// step before the step is given up (fmi2Discard with the reason).
    pub internal_step_budget: i32,
}

impl Default for VehicleParams {
    fn default() -> Self {
        VehicleParams {
            m: 1200.0,
            iyy: 1490.0,
            ixx: 350.0,
            izz: 1750.0,
            izzb: 40.0,
            ks_f: 18_250.0,
            ks_r: 13_750.0,
            c_f: 500.0,
            c_r: 425.0,
            lf: 1.185,
            lr: 1.58,
            h: 0.452,
            la: 1.2,
            lb: 0.85,
            bi: 0.8,
            bo: 0.8,
            // Calibrated for the paper formulation over all 80 cells of
            // Table 2 through the FMUs (scripts/calibrate_table2.py,
            // docs/model.md 13.6), from the rigid body's set
            // (examples/calibrate.rs: upper 283.8/147.9/99.6/63.2,
            // lower 499.8/178.6/62.9/25.7 kN/m, e1 0.136, e2 0.3139), which
            // came from the spec section 9 pair curves halved per rail.
            rail_upper: RailCurve::new(
                vec![283.8e3, 135.5e3, 99.6e3, 63.2e3],
                vec![0.0611, 0.2013, 0.7812],
            ),
            rail_lower: RailCurve::new(
                vec![499.8e3, 178.6e3, 55.3e3, 19.7e3],
                vec![0.0463, 0.4619, 0.6995],
            ),
            e1: 0.1485,
            e2: 0.3266,
            rail_x: 1.185,
            rail_reload_gap: 1.0e-3,
            mu_o: 1.0,
            lambda_o: 0.22,
            // offset: calibrated with the paper formulation against the
            // free-rolling offset row of Table 3 (examples/paper_fit.rs,
            // docs/model.md 13.6; the rigid body's were 1.0 and 0.05)
            mu_lat: 0.93,
            v_lat_eps: 0.34,
            rw: 0.3,
            iw: 1.0,
            slip_v_eps: 1.0,
            brake_omega_eps: 1.0,
            susp_stop: 1.0,
            k_stop: 1.0e6,
            formulation: Formulation::Paper,
            scenario: Scenario::Full,
            offset_side: 1,
            // offset geometry, calibrated as above (was 0.33 / 0.67 / 0.67):
            // the rails 1.0 m apart, the barrier edge 0.11 m from the
            // centreline, the outer struts meeting the beam 0.51 m from it
            ai: 0.39,
            ao: 0.61,
            lo: 0.51,
            bumper_max_rot: 1.2,
            // offset-only, calibrated against the free-rolling offset row of
            // Table 3 with the paper formulation (examples/paper_fit.rs;
            // reasoning in docs/model.md 13.6; the rigid body's was 7 kN m)
            bumper_hinge_moment: 11.4e3,
            edge_k: 400.0e3,
            edge_force_max: 27.0e3,
            edge_depth: 0.17,
            edge_gap: 0.075,
            v0: 70.0 / 3.6,
            d0: 1.5 * 70.0 / 3.6,
            rtol: 1.0e-6,
            internal_step_budget: 2_000_000,
        }
    }
}

/// Every plain parameter of `VehicleParams`, one line each: its FMU name,
/// unit, description, range and field (src/spec.rs). The FMU's rows
/// (src/models/plant.rs), `validate()`'s per-parameter checks and
/// `VehicleParams::set`/`get` come from here. The order is the FMU's value
/// reference order within each type (append only: a new parameter is a line
/// at the end; see docs/fmi-layer.md, "Adding a parameter"). The rail curves,
/// `scenario` and `formulation` are not single fields: their rows stay in
/// plant.rs and their checks in `validate()`.
///
/// `.after_contact()` (spec::Acts) marks a parameter the approach does not
/// read: each such line says where the code reads it, behind what. Only the
/// bumper part and an already crushed rail qualify; the geometry (lf, lb;
/// e1, e2, rail_x place the rails' fronts, pitch included), the tyres and
/// the barrier-edge load path do not (its first load can start the
/// contact, and edge_k = 0 or edge_force_max = 0 removes its switching
/// function). The rail curves (plant.rs rows) are after contact too: a
/// rail's force is its curve at a deformation that is <= 0 until contact.
/// tests/after_contact.rs moves each one and checks the approach bit for bit.
pub static SPECS: &[ParamSpec<VehicleParams>] = &[
    // --- Real, before the rails' rows: Table 1, calibration, tyres, run ---
    real!(VehicleParams.v0, "v0", "m/s", "Initial speed at t = 0 (the VDCS trigger)").range(-100.0, 100.0),
    real!(VehicleParams.d0, "d0", "m", "Initial gap between bumper face and barrier at t = 0").range(0.0, 1e5),
    real!(VehicleParams.m, "m", "kg", "Vehicle mass (Table 1)").range(1.0, 1e5),
    real!(VehicleParams.iyy, "Iyy", "kg.m2", "Pitch inertia about the CG (Table 1)").range(1e-3, 1e7),
    real!(VehicleParams.ixx, "Ixx", "kg.m2", "Roll inertia about the CG (Table 1)").range(1e-3, 1e7),
    real!(VehicleParams.izz, "Izz", "kg.m2", "Yaw inertia (Table 1): about the point of impact in the paper formulation (as the paper defines it), about the CG in the rigid body (whose edge constraint adds m d^2)").range(1e-3, 1e7),
    // after contact: the bumper part turns only once contact has started (`bumper_acceleration`)
    real!(VehicleParams.izzb, "Izzb", "kg.m2", "Yaw inertia of the rotating bumper part about the impact point (Table 1)").range(1e-6, 1e5).after_contact(),
    real!(VehicleParams.ks_f, "ks_f", "N/m", "Suspension stiffness per front corner (Table 1)").range(1.0, 1e9),
    real!(VehicleParams.ks_r, "ks_r", "N/m", "Suspension stiffness per rear corner (Table 1)").range(1.0, 1e9),
    real!(VehicleParams.c_f, "c_f", "N.s/m", "Suspension damping per front corner (Table 1)").range(0.0, 1e8),
    real!(VehicleParams.c_r, "c_r", "N.s/m", "Suspension damping per rear corner (Table 1)").range(0.0, 1e8),
    real!(VehicleParams.lf, "lf", "m", "CG to front axle (Table 1)").range(1e-3, 20.0),
    real!(VehicleParams.lr, "lr", "m", "CG to rear axle (Table 1)").range(1e-3, 20.0),
    real!(VehicleParams.h, "h", "m", "CG height above the ground (Table 1)").range(1e-3, 20.0),
    real!(VehicleParams.la, "la", "m", "Rail length (Table 1; crush beyond it intrudes the compartment)").range(1e-3, 20.0),
    real!(VehicleParams.lb, "lb", "m", "Bumper face to front wheel centre (Table 1); braking of a front wheel ends at this crush").range(1e-3, 20.0),
    real!(VehicleParams.bi, "bi", "m", "CG to the left wheels (Table 1)").range(1e-3, 20.0),
    real!(VehicleParams.bo, "bo", "m", "CG to the right wheels (Table 1)").range(1e-3, 20.0),
    real!(VehicleParams.e1, "e1", "m", "Height of the upper rails' force line above the CG (calibrated)").range(0.0, 20.0),
    real!(VehicleParams.e2, "e2", "m", "Depth of the lower rails' force line below the CG (calibrated)").range(0.0, 20.0),
    real!(VehicleParams.rail_x, "rail_x", "m", "Rail attachment (centre of rotation of the force line) ahead of the CG").range(0.0, 20.0),
    // after contact: the reload threshold is dmax + gap only for a rail already crushed (dmax > 0)
    real!(VehicleParams.rail_reload_gap, "rail_reload_gap", "m", "Extra deformation beyond the previous maximum before an unloaded rail reloads").range(0.0, 1.0).after_contact(),
    real!(VehicleParams.mu_o, "mu_o", "1", "Peak tyre friction coefficient of the mu-slip curve").range(1e-6, 10.0),
    real!(VehicleParams.lambda_o, "lambda_o", "1", "Slip at the peak of the mu-slip curve").range(1e-6, 0.99),
    real!(VehicleParams.mu_lat, "mu_lat", "1", "Lateral tyre friction coefficient (offset); the lateral force gets what the friction circle leaves after the longitudinal force").range(0.0, 10.0),
    real!(VehicleParams.v_lat_eps, "v_lat_eps", "m/s", "Lateral sliding speed of the friction smoothing").range(1e-9, 100.0),
    real!(VehicleParams.rw, "rw", "m", "Wheel radius").range(1e-3, 20.0),
    real!(VehicleParams.iw, "Iw", "kg.m2", "Wheel spin inertia").range(1e-6, 1e5),
    real!(VehicleParams.slip_v_eps, "slip_v_eps", "m/s", "Floor of the slip denominator (v -> 0 guard)").range(1e-9, 100.0),
    real!(VehicleParams.brake_omega_eps, "brake_omega_eps", "rad/s", "Wheel speed scale of the brake torque reversal smoothing").range(1e-9, 1e3),
    real!(VehicleParams.susp_stop, "susp_stop", "m", "Suspension compression at which the hard bump stop engages").range(1e-4, 10.0),
    real!(VehicleParams.k_stop, "k_stop", "N/m", "Bump stop stiffness").range(0.0, 1e10),
    real!(VehicleParams.ai, "ai", "m", "Offset: impact point to the impacted rails' line").range(1e-3, 20.0),
    real!(VehicleParams.ao, "ao", "m", "Offset: impact point to the outer rails' line").range(1e-3, 20.0),
    // after contact: multiplies the bumper part's rotation (0 until contact) and the outer rails' force
    real!(VehicleParams.lo, "lo", "m", "Offset: arm of the outer rails' load on the rotating bumper part").range(1e-3, 20.0).after_contact(),
    // after contact: its tear-off switching function is -1 until contact has started
    real!(VehicleParams.bumper_max_rot, "bumper_max_rot", "rad", "Offset: rotation of the bumper part relative to the body at which it tears off (the outer rails lose their load path)").display_unit("deg").range(1e-6, 1.57).after_contact(),
    // after contact: the hinge acts in `bumper_acceleration`, only once contact has started
    real!(VehicleParams.bumper_hinge_moment, "bumper_hinge_moment", "N.m", "Offset: plastic bending moment of the bumper beam at the barrier edge").range(0.0, 1e8).after_contact(),
    real!(VehicleParams.rtol, "rtol", "1", "Relative tolerance of the internal adaptive integrator").range(1e-14, 1e-2),
    // --- Real, after the outputs: the offset barrier-edge load path ---
    real!(VehicleParams.edge_k, "edge_k", "N/m", "Offset: stiffness of the load path on the barrier edge's line (bumper beam and cross member bearing on the edge, both levels); 0 removes it").range(0.0, 5.0e6),
    real!(VehicleParams.edge_force_max, "edge_force_max", "N", "Offset: force at which the barrier-edge load path collapses (flat beyond; no recoil)").range(0.0, 3.0e5),
    real!(VehicleParams.edge_depth, "edge_depth", "m", "Offset: depth of the barrier-edge load path's force line below the CG").range(-0.4, 0.4),
    real!(VehicleParams.edge_gap, "edge_gap", "m", "Offset: crush at the barrier edge's line before the edge load path meets the edge").range(0.0, 0.6),
    // --- Integer ---
    integer!(VehicleParams.offset_side, "offset_side", "Offset: impacted side, +1 left, -1 right").range(-1.0, 1.0),
    integer!(VehicleParams.internal_step_budget, "internal_step_budget", "Most internal integrator steps in one communication step; beyond it the step is discarded with the time reached (raise it for stiff parameter sets, see the initialization warning)").range(1.0, 2.0e9),
];

impl VehicleParams {
    /// Wheelbase [m].
    pub fn l(&self) -> f64 {
        self.lf + self.lr
    }

    /// CG to bumper face [m].
    pub fn l_front(&self) -> f64 {
        self.lf + self.lb
    }

    /// Lateral half spacing of the rails [m] (the rails lie ai + ao apart).
    pub fn rail_half(&self) -> f64 {
        0.5 * (self.ai + self.ao)
    }

    /// Force law of the barrier-edge load path (offset): nothing over the
    /// gap, then linear up to its collapse force, then flat; `None` when the
    /// path is absent.
    pub fn edge_curve(&self) -> Option<RailCurve> {
        let reach = self.edge_force_max / self.edge_k;
        if self.edge_k > 0.0 && self.edge_force_max > 0.0 && self.edge_gap > 0.0 {
            Some(RailCurve::new(
                vec![0.0, self.edge_k, 0.0],
                vec![self.edge_gap, self.edge_gap + reach],
            ))
        } else if self.edge_k > 0.0 && self.edge_force_max > 0.0 {
            Some(RailCurve::new(vec![self.edge_k, 0.0], vec![reach]))
        } else {
            None
        }
    }

    /// The fastest rate of the linearised plant [1/s] and what it is: the
    /// explicit integrator needs about rate / 3 steps per simulated second
    /// to stay stable, whatever its tolerance. From the stiffest spring on
    /// the lightest inertia: heave, pitch and roll on the suspension, the
    /// rails' first stages on the body, and a wheel's slip on its spin.
    pub fn stiffest_rate(&self) -> (f64, &'static str) {
        let l = self.l();
        let (ku, kl) = (self.rail_upper.k[0], self.rail_lower.k[0]);
        let fz_front = self.m * G * self.lr / (2.0 * l);
        let slope = 2.0 * self.mu_o / self.lambda_o;
        let rates = [
            (
                (2.0 * (self.ks_f + self.ks_r) / self.m).sqrt(),
                "heave on the suspension",
            ),
            (
                (2.0 * (self.ks_f * self.lf.powi(2) + self.ks_r * self.lr.powi(2)) / self.iyy)
                    .sqrt(),
                "pitch on the suspension (Iyy)",
            ),
            (
                (2.0 * (self.ks_f + self.ks_r) * self.bi.max(self.bo).powi(2) / self.ixx).sqrt(),
                "roll on the suspension (Ixx)",
            ),
            (
                (2.0 * (ku + kl) / self.m).sqrt(),
                "the rails' first stage on the mass",
            ),
            (
                (2.0 * (ku * self.e1.powi(2) + kl * self.e2.powi(2)) / self.iyy).sqrt(),
                "the rails' first stage on the pitch (Iyy)",
            ),
            (
                self.rw.powi(2) * slope * fz_front / (self.iw * self.slip_v_eps),
                "a front wheel's slip on its spin (Iw, slip_v_eps)",
            ),
        ];
        rates
            .into_iter()
            .fold((0.0, ""), |a, b| if b.0 > a.0 { b } else { a })
    }

    /// Check every parameter; the reason names the first bad one.
    ///
    /// The groups run in a fixed order (each parameter against its spec's
    /// range, in `SPECS` order; then the bounds that involve another
    /// parameter, geometry, rails, the approach) so that with several bad
    /// parameters the same one is always reported first.
    pub fn validate(&self) -> Result<(), ParamError> {
        spec::check_all(SPECS, self)?;
        self.check_bounds()
            .and_then(|()| self.check_geometry())
            .map_err(ParamError::Rule)?;
        self.check_rails()?;
        self.check_reaches_barrier().map_err(ParamError::Rule)
    }

    /// Set the parameter with FMU name `name` (a line of `SPECS`).
    pub fn set(&mut self, name: &str, x: f64) -> Result<(), ParamError> {
        spec::set(SPECS, self, name, x)
    }

    /// The value of the parameter with FMU name `name` (a line of `SPECS`).
    pub fn get(&self, name: &str) -> Result<f64, ParamError> {
        spec::get(SPECS, self, name)
    }

    /// Bounds beyond a parameter's own range: against another parameter, or
    /// a set of values rather than an interval.
    fn check_bounds(&self) -> Result<(), String> {
        if !(self.edge_depth.is_finite() && self.edge_depth.abs() < self.h) {
            return Err(format!(
                "edge_depth = {} m must be finite and within the CG height h = {} m",
                self.edge_depth, self.h
            ));
        }
        if self.rw >= self.h + 0.2 {
            return Err(format!(
                "rw = {} m is implausible for a CG height h = {} m",
                self.rw, self.h
            ));
        }
        if self.offset_side != 1 && self.offset_side != -1 {
            return Err(format!(
                "offset_side = {} must be +1 (left) or -1 (right)",
                self.offset_side
            ));
        }
        Ok(())
    }

    /// Where the barrier meets the front end (how far the bumper may turn,
    /// below pi/2, is its spec's range).
    fn check_geometry(&self) -> Result<(), String> {
        if self.scenario == Scenario::Offset && self.ai >= self.rail_half() {
            // the impact point must lie between the rails (ai < ao)
            return Err(format!(
                "offset: ai = {} must be smaller than ao = {}",
                self.ai, self.ao
            ));
        }
        Ok(())
    }

    /// Each rail curve on its own, then together: a crash needs some force.
    fn check_rails(&self) -> Result<(), ParamError> {
        self.rail_upper.validate("upper rail curve")?;
        self.rail_lower.validate("lower rail curve")?;
        if self.rail_upper.force(1.0) + self.rail_lower.force(1.0) <= 0.0 {
            return Err(ParamError::Rule(
                "the rails carry no force at all (all stiffnesses zero)".into(),
            ));
        }
        Ok(())
    }

    /// A run-up with no speed would wait forever for the impact.
    fn check_reaches_barrier(&self) -> Result<(), String> {
        if self.d0 > 0.0 && self.v0 <= 0.0 {
            return Err(format!(
                "v0 = {} m/s with d0 = {} m: the car never reaches the barrier (no braking or drive can change that)",
                self.v0, self.d0
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refusals_say_what_kind_they_are() {
        use crate::spec::Limit;
        let mut p = VehicleParams::default();
        assert_eq!(
            p.set("no_such", 1.0),
            Err(ParamError::Unknown("no_such".into()))
        );
        assert_eq!(
            p.set("offset_side", 0.5),
            Err(ParamError::NotWhole {
                name: "offset_side",
                value: 0.5
            })
        );
        p.m = -1.0;
        assert!(matches!(
            p.validate(),
            Err(ParamError::OutOfRange {
                name: "m",
                limit: Limit::AtLeast(_),
                real: true,
                ..
            })
        ));
        p.m = VehicleParams::default().m;
        p.offset_side = 0;
        assert!(matches!(p.validate(), Err(ParamError::Rule(_))));
    }

    #[test]
    fn defaults_are_valid() {
        VehicleParams::default().validate().unwrap();
        let p = VehicleParams {
            scenario: Scenario::Offset,
            ..Default::default()
        };
        p.validate().unwrap();
    }

    #[test]
    fn bad_parameters_fail_with_reason() {
        let e = VehicleParams {
            m: -1.0,
            ..Default::default()
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert!(e.contains("m = -1"), "{e}");
        let mut p = VehicleParams::default();
        p.rail_upper.d = vec![0.2, 0.1, 0.3];
        assert!(p.validate().unwrap_err().to_string().contains("breakpoint"));
        let e = VehicleParams {
            v0: 0.0,
            d0: 5.0,
            ..Default::default()
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert!(e.contains("never reaches"), "{e}");
        assert!(VehicleParams {
            offset_side: 0,
            ..Default::default()
        }
        .validate()
        .is_err());
        assert!(VehicleParams {
            h: f64::NAN,
            ..Default::default()
        }
        .validate()
        .is_err());
        let e = VehicleParams {
            edge_k: -1.0,
            ..Default::default()
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert!(e.contains("edge_k"), "{e}");
        let e = VehicleParams {
            edge_depth: 0.5,
            ..Default::default()
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert!(e.contains("edge_depth"), "{e}");
    }

    /// With several bad parameters the one checked first is named, and
    /// fixing it names the next: users fix them one message at a time.
    #[test]
    fn several_bad_parameters_are_reported_in_check_order() {
        let mut p = VehicleParams {
            c_f: -1.0,
            offset_side: 0,
            bumper_max_rot: 2.0,
            v0: 0.0,
            d0: 5.0,
            ..Default::default()
        };
        assert_eq!(
            p.validate().unwrap_err().to_string(),
            "c_f = -1 must be finite and >= 0"
        );
        p.c_f = 0.0;
        // bumper_max_rot's bound is its spec's range (the FMU's max 1.57),
        // checked with the other single-parameter ranges, before offset_side
        // (a set of values, code); it was "must be below pi/2" after it.
        assert_eq!(
            p.validate().unwrap_err().to_string(),
            "bumper_max_rot = 2 must be finite and <= 1.57"
        );
        p.bumper_max_rot = 0.5;
        assert_eq!(
            p.validate().unwrap_err().to_string(),
            "offset_side = 0 must be +1 (left) or -1 (right)"
        );
        p.offset_side = 1;
        assert_eq!(
            p.validate().unwrap_err().to_string(),
            "v0 = 0 m/s with d0 = 5 m: the car never reaches the barrier (no braking or drive can change that)"
        );
        p.v0 = 10.0;
        p.validate().unwrap();
    }

    /// The specs name each parameter once, their defaults lie in their
    /// ranges, and set/get by name reach the field.
    #[test]
    fn specs_are_unique_and_reach_their_fields() {
        let d = VehicleParams::default();
        let mut seen = std::collections::HashSet::new();
        for s in SPECS {
            assert!(seen.insert(s.name), "{} declared twice", s.name);
            s.check(&d).unwrap();
        }
        let mut p = VehicleParams::default();
        p.set("edge_k", 123.0).unwrap();
        assert_eq!(p.edge_k, 123.0);
        assert_eq!(p.get("edge_k").unwrap(), 123.0);
        p.set("internal_step_budget", 7.0).unwrap();
        assert_eq!(p.internal_step_budget, 7);
        assert!(p.set("internal_step_budget", 7.5).is_err());
        assert_eq!(
            p.set("no_such", 1.0).unwrap_err().to_string(),
            "unknown parameter no_such"
        );
    }

    /// A bound is the spec's range: what the FMU refuses, validate() refuses.
    #[test]
    fn validate_refuses_what_the_fmu_range_refuses() {
        let e = VehicleParams {
            m: 0.5,
            ..Default::default()
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert_eq!(e, "m = 0.5 must be finite and >= 1");
        let e = VehicleParams {
            rtol: 0.1,
            ..Default::default()
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert_eq!(e, "rtol = 0.1 must be finite and <= 0.01");
        let e = VehicleParams {
            internal_step_budget: 0,
            ..Default::default()
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert_eq!(e, "internal_step_budget = 0 must be >= 1");
        let e = VehicleParams {
            v0: f64::INFINITY,
            ..Default::default()
        }
        .validate()
        .unwrap_err()
        .to_string();
        assert_eq!(e, "v0 = inf must be finite and >= -100");
    }
}
