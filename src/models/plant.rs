//! FMU mapping of the crash plant (model identifier `CrashPlant`).
//!
//! One table (`real_params`) lists every Real parameter with its unit,
//! description and how it maps onto `VehicleParams`; the variable table of
//! the modelDescription and `initialize` are both generated from it, so a
//! parameter cannot be exposed without being used or used without being
//! exposed. Defaults are the calibrated defaults of `VehicleParams`.

use crate::description::{DefaultExperiment, ModelDescription, Unit, Variable};
use crate::fmi2::{Log, LogLevel, Model, StepOutcome, Values};
use crate::physics::params::{Scenario, VehicleParams};
use crate::physics::rail::RailCurve;
use crate::physics::vehicle::CORNER_NAMES;
use crate::physics::{Inputs, Plant};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

pub const IDENTIFIER: &str = "CrashPlant";
/// Stages of a rail curve that the FMU exposes (the physics takes any number).
pub const MAX_STAGES: usize = 6;

type Get = fn(&VehicleParams) -> f64;
type Set = fn(&mut VehicleParams, f64);
type GetBox = Box<dyn Fn(&VehicleParams) -> f64 + Send + Sync>;
type SetBox = Box<dyn Fn(&mut VehicleParams, f64) + Send + Sync>;

struct RealParam {
    name: String,
    unit: &'static str,
    description: String,
    get: GetBox,
    set: SetBox,
    /// Allowed range [min, max] in the modelDescription, if any.
    range: Option<(f64, f64)>,
}

fn rp(name: &str, unit: &'static str, description: &str, get: Get, set: Set) -> RealParam {
    RealParam {
        name: name.into(),
        unit,
        description: description.into(),
        get: Box::new(get),
        set: Box::new(set),
        range: param_range(name),
    }
}

/// Stage values of a curve padded to MAX_STAGES (unused stages repeat the
/// last stiffness and continue the breakpoints, so the defaults stay valid
/// when someone raises the stage count).
fn padded(c: &RailCurve) -> (Vec<f64>, Vec<f64>) {
    let mut k = c.k.clone();
    let mut d = c.d.clone();
    while k.len() < MAX_STAGES {
        k.push(*k.last().unwrap());
    }
    while d.len() < MAX_STAGES - 1 {
        let last = d.last().copied().unwrap_or(0.0);
        d.push(last + 0.5);
    }
    (k, d)
}

fn rail_params(upper: bool) -> Vec<RealParam> {
    let lvl = if upper { "upper" } else { "lower" };
    let mut v = Vec::new();
    for j in 0..MAX_STAGES {
        let name = format!("rail_{lvl}_k{}", j + 1);
        let desc = format!(
            "Stiffness of stage {} of ONE {lvl} rail (uR/uL or lR/lL) force-deformation curve (used if rail_{lvl}_stages >= {})",
            j + 1,
            j + 1
        );
        let get: GetBox = Box::new(move |p| {
            let c = if upper { &p.rail_upper } else { &p.rail_lower };
            padded(c).0[j]
        });
        let set: SetBox = Box::new(move |p, x| {
            let c = if upper {
                &mut p.rail_upper
            } else {
                &mut p.rail_lower
            };
            let (mut k, d) = padded(c);
            k[j] = x;
            *c = RailCurve::new(k, d);
        });
        v.push(RealParam {
            range: param_range(&name),
            name,
            unit: "N/m",
            description: desc,
            get,
            set,
        });
    }
    for j in 0..MAX_STAGES - 1 {
        let name = format!("rail_{lvl}_d{}", j + 1);
        let desc = format!(
            "Deformation at the end of stage {} of one {lvl} rail (strictly increasing)",
            j + 1
        );
        let get: GetBox = Box::new(move |p| {
            let c = if upper { &p.rail_upper } else { &p.rail_lower };
            padded(c).1[j]
        });
        let set: SetBox = Box::new(move |p, x| {
            let c = if upper {
                &mut p.rail_upper
            } else {
                &mut p.rail_lower
            };
            let (k, mut d) = padded(c);
            d[j] = x;
            *c = RailCurve::new(k, d);
        });
        v.push(RealParam {
            range: param_range(&name),
            name,
            unit: "m",
            description: desc,
            get,
            set,
        });
    }
    v
}

fn real_params() -> &'static Vec<RealParam> {
    static T: OnceLock<Vec<RealParam>> = OnceLock::new();
    T.get_or_init(|| {
        let mut v = vec![
            rp("v0", "m/s", "Initial speed at t = 0 (the VDCS trigger)", |p| p.v0, |p, x| p.v0 = x),
            rp("d0", "m", "Initial gap between bumper face and barrier at t = 0", |p| p.d0, |p, x| p.d0 = x),
            rp("m", "kg", "Vehicle mass (Table 1)", |p| p.m, |p, x| p.m = x),
            rp("Iyy", "kg.m2", "Pitch inertia about the CG (Table 1)", |p| p.iyy, |p, x| p.iyy = x),
            rp("Ixx", "kg.m2", "Roll inertia about the CG (Table 1)", |p| p.ixx, |p, x| p.ixx = x),
            rp("Izz", "kg.m2", "Yaw inertia about the CG (Table 1; the pivot adds m d^2)", |p| p.izz, |p, x| p.izz = x),
            rp("Izzb", "kg.m2", "Yaw inertia of the rotating bumper part about the impact point (Table 1)", |p| p.izzb, |p, x| p.izzb = x),
            rp("ks_f", "N/m", "Suspension stiffness per front corner (Table 1)", |p| p.ks_f, |p, x| p.ks_f = x),
            rp("ks_r", "N/m", "Suspension stiffness per rear corner (Table 1)", |p| p.ks_r, |p, x| p.ks_r = x),
            rp("c_f", "N.s/m", "Suspension damping per front corner (Table 1)", |p| p.c_f, |p, x| p.c_f = x),
            rp("c_r", "N.s/m", "Suspension damping per rear corner (Table 1)", |p| p.c_r, |p, x| p.c_r = x),
            rp("lf", "m", "CG to front axle (Table 1)", |p| p.lf, |p, x| p.lf = x),
            rp("lr", "m", "CG to rear axle (Table 1)", |p| p.lr, |p, x| p.lr = x),
            rp("h", "m", "CG height above the ground (Table 1)", |p| p.h, |p, x| p.h = x),
            rp("la", "m", "Rail length (Table 1; crush beyond it intrudes the compartment)", |p| p.la, |p, x| p.la = x),
            rp("lb", "m", "Bumper face to front wheel centre (Table 1); braking of a front wheel ends at this crush", |p| p.lb, |p, x| p.lb = x),
            rp("bi", "m", "CG to the left wheels (Table 1)", |p| p.bi, |p, x| p.bi = x),
            rp("bo", "m", "CG to the right wheels (Table 1)", |p| p.bo, |p, x| p.bo = x),
            rp("e1", "m", "Height of the upper rails' force line above the CG (calibrated)", |p| p.e1, |p, x| p.e1 = x),
            rp("e2", "m", "Depth of the lower rails' force line below the CG (calibrated)", |p| p.e2, |p, x| p.e2 = x),
            rp("rail_x", "m", "Rail attachment (centre of rotation of the force line) ahead of the CG", |p| p.rail_x, |p, x| p.rail_x = x),
            rp("rail_reload_gap", "m", "Extra deformation beyond the previous maximum before an unloaded rail reloads", |p| p.rail_reload_gap, |p, x| p.rail_reload_gap = x),
            rp("mu_o", "1", "Peak tyre friction coefficient of the mu-slip curve", |p| p.mu_o, |p, x| p.mu_o = x),
            rp("lambda_o", "1", "Slip at the peak of the mu-slip curve", |p| p.lambda_o, |p, x| p.lambda_o = x),
            rp("mu_lat", "1", "Lateral tyre friction coefficient (offset); the lateral force gets what the friction circle leaves after the longitudinal force", |p| p.mu_lat, |p, x| p.mu_lat = x),
            rp("v_lat_eps", "m/s", "Lateral sliding speed of the friction smoothing", |p| p.v_lat_eps, |p, x| p.v_lat_eps = x),
            rp("rw", "m", "Wheel radius", |p| p.rw, |p, x| p.rw = x),
            rp("Iw", "kg.m2", "Wheel spin inertia", |p| p.iw, |p, x| p.iw = x),
            rp("slip_v_eps", "m/s", "Floor of the slip denominator (v -> 0 guard)", |p| p.slip_v_eps, |p, x| p.slip_v_eps = x),
            rp("brake_omega_eps", "rad/s", "Wheel speed scale of the brake torque reversal smoothing", |p| p.brake_omega_eps, |p, x| p.brake_omega_eps = x),
            rp("susp_stop", "m", "Suspension compression at which the hard bump stop engages", |p| p.susp_stop, |p, x| p.susp_stop = x),
            rp("k_stop", "N/m", "Bump stop stiffness", |p| p.k_stop, |p, x| p.k_stop = x),
            rp("ai", "m", "Offset: impact point to the impacted rails' line", |p| p.ai, |p, x| p.ai = x),
            rp("ao", "m", "Offset: impact point to the outer rails' line", |p| p.ao, |p, x| p.ao = x),
            rp("lo", "m", "Offset: arm of the outer rails' load on the rotating bumper part", |p| p.lo, |p, x| p.lo = x),
            rp("bumper_max_rot", "rad", "Offset: rotation of the bumper part relative to the body at which it tears off (the outer rails lose their load path)", |p| p.bumper_max_rot, |p, x| p.bumper_max_rot = x),
            rp("bumper_hinge_moment", "N.m", "Offset: plastic bending moment of the bumper beam at the barrier edge", |p| p.bumper_hinge_moment, |p, x| p.bumper_hinge_moment = x),
            rp("rtol", "1", "Relative tolerance of the internal adaptive integrator", |p| p.rtol, |p, x| p.rtol = x),
        ];
        v.extend(rail_params(true));
        v.extend(rail_params(false));
        v
    })
}

/// Real parameters added after the outputs (value references are
/// append-only): the offset scenario's barrier-edge load path.
fn late_params() -> &'static Vec<RealParam> {
    static T: OnceLock<Vec<RealParam>> = OnceLock::new();
    T.get_or_init(|| {
        vec![
            rp("edge_k", "N/m", "Offset: stiffness of the load path on the barrier edge's line (bumper beam and cross member bearing on the edge, both levels); 0 removes it", |p| p.edge_k, |p, x| p.edge_k = x),
            rp("edge_force_max", "N", "Offset: force at which the barrier-edge load path collapses (flat beyond; no recoil)", |p| p.edge_force_max, |p, x| p.edge_force_max = x),
            rp("edge_depth", "m", "Offset: depth of the barrier-edge load path's force line below the CG", |p| p.edge_depth, |p, x| p.edge_depth = x),
            rp("edge_gap", "m", "Offset: crush at the barrier edge's line before the edge load path meets the edge", |p| p.edge_gap, |p, x| p.edge_gap = x),
        ]
    })
}

fn late0() -> u32 {
    output0() + OUTPUTS.len() as u32
}

/// Every Real parameter with its value reference.
fn all_params() -> impl Iterator<Item = (u32, &'static RealParam)> {
    let early = real_params()
        .iter()
        .enumerate()
        .map(|(i, p)| (vr::PARAM0 + i as u32, p));
    let late = late_params()
        .iter()
        .enumerate()
        .map(|(i, p)| (late0() + i as u32, p));
    early.chain(late)
}

/// Real outputs: (name, unit, description).
const OUTPUTS: &[(&str, &str, &str)] = &[
    (
        "vehicle_speed",
        "m/s",
        "Longitudinal speed of the body, forward positive",
    ),
    (
        "wheel_speed_fR",
        "rad/s",
        "Wheel spin fR, positive rolling forward",
    ),
    (
        "wheel_speed_fL",
        "rad/s",
        "Wheel spin fL, positive rolling forward",
    ),
    (
        "wheel_speed_rR",
        "rad/s",
        "Wheel spin rR, positive rolling forward",
    ),
    (
        "wheel_speed_rL",
        "rad/s",
        "Wheel spin rL, positive rolling forward",
    ),
    (
        "slip_fR",
        "1",
        "Longitudinal slip fR, (v - omega rw)/max(|v|,|omega rw|,slip_v_eps)",
    ),
    ("slip_fL", "1", "Longitudinal slip fL"),
    ("slip_rR", "1", "Longitudinal slip rR"),
    ("slip_rL", "1", "Longitudinal slip rL"),
    (
        "tyre_load_fR",
        "N",
        "Tyre vertical load fR (0 when the wheel is in the air)",
    ),
    ("tyre_load_fL", "N", "Tyre vertical load fL"),
    ("tyre_load_rR", "N", "Tyre vertical load rR"),
    ("tyre_load_rL", "N", "Tyre vertical load rL"),
    (
        "tyre_force_fR",
        "N",
        "Tyre longitudinal force fR, positive braking (backwards on the car)",
    ),
    ("tyre_force_fL", "N", "Tyre longitudinal force fL"),
    ("tyre_force_rR", "N", "Tyre longitudinal force rR"),
    ("tyre_force_rL", "N", "Tyre longitudinal force rL"),
    ("rail_crush_uR", "m", "Deformation of the upper right rail"),
    ("rail_crush_uL", "m", "Deformation of the upper left rail"),
    ("rail_crush_lR", "m", "Deformation of the lower right rail"),
    ("rail_crush_lL", "m", "Deformation of the lower left rail"),
    ("rail_force_uR", "N", "Force of the upper right rail"),
    ("rail_force_uL", "N", "Force of the upper left rail"),
    ("rail_force_lR", "N", "Force of the lower right rail"),
    ("rail_force_lL", "N", "Force of the lower left rail"),
    (
        "front_crush",
        "m",
        "Crush of the front end: travel into the barrier since the first contact (full: CG line; offset: impacted rails' line)",
    ),
    (
        "intrusion",
        "m",
        "Crush beyond the rail length la (compartment intrusion)",
    ),
    ("accel_x", "m/s2", "Body longitudinal acceleration"),
    (
        "decel_g",
        "1",
        "Body longitudinal deceleration in g (positive decelerating)",
    ),
    ("pitch", "rad", "Body pitch, positive nose down"),
    ("pitch_rate", "rad/s", "d(pitch)/dt"),
    ("pitch_acc", "rad/s2", "Pitch acceleration"),
    (
        "yaw",
        "rad",
        "Yaw about the impact point, positive nose left (offset only)",
    ),
    ("yaw_rate", "rad/s", "d(yaw)/dt"),
    ("yaw_acc", "rad/s2", "Yaw acceleration"),
    (
        "roll",
        "rad",
        "Roll, positive right side down (offset only)",
    ),
    ("roll_rate", "rad/s", "d(roll)/dt"),
    (
        "bumper_rotation",
        "rad",
        "Rotation of the bumper part beyond the barrier edge (offset only)",
    ),
    (
        "vertical_displacement",
        "m",
        "CG vertical displacement from static equilibrium, up positive",
    ),
    (
        "susp_defl_fR",
        "m",
        "Suspension deflection fR from static equilibrium, positive compressed",
    ),
    (
        "susp_defl_fL",
        "m",
        "Suspension deflection fL, positive compressed",
    ),
    (
        "susp_defl_rR",
        "m",
        "Suspension deflection rR, positive compressed",
    ),
    (
        "susp_defl_rL",
        "m",
        "Suspension deflection rL, positive compressed",
    ),
    ("susp_defl_rate_fR", "m/s", "Rate of susp_defl_fR"),
    ("susp_defl_rate_fL", "m/s", "Rate of susp_defl_fL"),
    ("susp_defl_rate_rR", "m/s", "Rate of susp_defl_rR"),
    ("susp_defl_rate_rL", "m/s", "Rate of susp_defl_rL"),
    (
        "distance_to_barrier",
        "m",
        "Gap between the barrier and the nearest rail front, pitch included (contact when it reaches 0); after contact minus the largest rail deformation",
    ),
    (
        "max_crush",
        "m",
        "Front-end deformation: running maximum of front_crush while a rail is being crushed (internal steps and events); the rails do not recoil, so it never decreases",
    ),
    ("max_decel_g", "1", "Running maximum of decel_g"),
    ("max_pitch", "rad", "Running maximum of pitch (nose-down, the paper's maximum pitch)"),
    ("max_pitch_up", "rad", "Running maximum of -pitch (nose-up)"),
    ("max_pitch_acc", "rad/s2", "Running maximum of pitch_acc (nose-down, the paper's maximum pitch acceleration)"),
    ("max_pitch_acc_up", "rad/s2", "Running maximum of -pitch_acc (nose-up, at the release of the rails)"),
    ("max_yaw", "rad", "Running maximum of |yaw|"),
    ("max_yaw_rate", "rad/s", "Running maximum of |yaw_rate|"),
    ("max_yaw_acc", "rad/s2", "Running maximum of |yaw_acc|"),
    (
        "impact_time",
        "s",
        "Time of first contact; -1 before contact",
    ),
    (
        "impact_speed",
        "m/s",
        "Vehicle speed at first contact; -1 before contact",
    ),
    ("energy_rails", "J", "Work absorbed by the rails so far"),
    (
        "cg_x",
        "m",
        "World longitudinal position of the CG, barrier face at 0 (negative before it); for drawing the run",
    ),
    (
        "cg_lateral_speed",
        "m/s",
        "World lateral (y, left positive) speed of the CG (offset; 0 in the full case); integrated, it places the body in a top view",
    ),
];

const INPUTS: &[(&str, &str, &str)] = &[
    (
        "brake_torque_fR",
        "N.m",
        "Brake torque magnitude fR (>= 0, applied against the spin)",
    ),
    ("brake_torque_fL", "N.m", "Brake torque magnitude fL"),
    ("brake_torque_rR", "N.m", "Brake torque magnitude rR"),
    ("brake_torque_rL", "N.m", "Brake torque magnitude rL"),
    (
        "as_force_fR",
        "N",
        "Active suspension force fR, positive pushes the body up",
    ),
    ("as_force_fL", "N", "Active suspension force fL"),
    ("as_force_rR", "N", "Active suspension force rR"),
    ("as_force_rL", "N", "Active suspension force rL"),
];

/// The range written to the XML for a Real parameter, so that fmi2SetReal
/// refuses a value the physics cannot take at once (as the controllers do)
/// instead of exitInitializationMode failing later. Lower bounds of the
/// quantities `VehicleParams::validate` needs strictly positive are small
/// positive values; the upper bounds are far beyond any road vehicle but
/// keep the integrator's scales finite. Cross-parameter rules (lambda_o < 1,
/// ai < ao, rail breakpoints increasing, rw against h) stay in `validate`.
fn param_range(name: &str) -> Option<(f64, f64)> {
    if name.starts_with("rail_upper_k") || name.starts_with("rail_lower_k") {
        return Some((0.0, 1e10));
    }
    if name.starts_with("rail_upper_d") || name.starts_with("rail_lower_d") {
        return Some((1e-6, 100.0));
    }
    Some(match name {
        "v0" => (-100.0, 100.0),
        "d0" => (0.0, 1e5),
        "m" => (1.0, 1e5),
        "Iyy" | "Ixx" | "Izz" => (1e-3, 1e7),
        "Izzb" | "Iw" => (1e-6, 1e5),
        "ks_f" | "ks_r" => (1.0, 1e9),
        "c_f" | "c_r" => (0.0, 1e8),
        "lf" | "lr" | "bi" | "bo" | "h" | "la" | "lb" | "rw" => (1e-3, 20.0),
        "e1" | "e2" | "rail_x" => (0.0, 20.0),
        "ai" | "ao" | "lo" => (1e-3, 20.0),
        "rail_reload_gap" => (0.0, 1.0),
        "susp_stop" => (1e-4, 10.0),
        "k_stop" => (0.0, 1e10),
        "mu_o" => (1e-6, 10.0),
        "lambda_o" => (1e-6, 0.99),
        "mu_lat" => (0.0, 10.0),
        "v_lat_eps" | "slip_v_eps" => (1e-9, 100.0),
        "brake_omega_eps" => (1e-9, 1e3),
        "bumper_max_rot" => (1e-6, 1.57),
        "bumper_hinge_moment" => (0.0, 1e8),
        "rtol" => (1e-14, 1e-2),
        "edge_k" => (0.0, 5.0e6),
        "edge_force_max" => (0.0, 3.0e5),
        "edge_depth" => (-0.4, 0.4),
        "edge_gap" => (0.0, 0.6),
        _ => return None,
    })
}

/// Value references: Reals are inputs, then parameters, then outputs.
mod vr {
    pub const INPUT0: u32 = 0;
    pub const PARAM0: u32 = 8;
    // Integer
    pub const SCENARIO: u32 = 0;
    pub const OFFSET_SIDE: u32 = 1;
    pub const UPPER_STAGES: u32 = 2;
    pub const LOWER_STAGES: u32 = 3;
    // Boolean
    pub const CONTACT: u32 = 0;
}

fn output0() -> u32 {
    vr::PARAM0 + real_params().len() as u32
}

fn out_vr(name: &str) -> u32 {
    output0()
        + OUTPUTS
            .iter()
            .position(|o| o.0 == name)
            .expect("output name") as u32
}

fn build() -> ModelDescription {
    let d = VehicleParams::default();
    let mut variables = Vec::new();
    for (i, (n, u, desc)) in INPUTS.iter().enumerate() {
        let mut v = Variable::input(n, vr::INPUT0 + i as u32, 0.0, u, desc);
        if n.starts_with("brake") {
            v = v.min(0.0);
        }
        variables.push(v);
    }
    let param_var = |vr: u32, p: &RealParam| {
        let mut v = Variable::parameter(&p.name, vr, (p.get)(&d), p.unit, &p.description);
        if p.unit == "rad" {
            v = v.display_unit("deg");
        }
        if let Some((lo, hi)) = p.range {
            v = v.range(lo, hi);
        }
        v
    };
    for (vr, p) in all_params().filter(|(vr, _)| *vr < late0()) {
        variables.push(param_var(vr, p));
    }
    for (i, (n, u, desc)) in OUTPUTS.iter().enumerate() {
        let mut v = Variable::output(n, output0() + i as u32, u, desc);
        if *u == "rad" || *u == "rad/s" || *u == "rad/s2" {
            v = v.display_unit(match *u {
                "rad" => "deg",
                "rad/s" => "deg/s",
                _ => "deg/s2",
            });
        }
        if *u == "m/s" && (n.contains("speed")) {
            v = v.display_unit("km/h");
        }
        variables.push(v);
    }
    for (vr, p) in all_params().filter(|(vr, _)| *vr >= late0()) {
        variables.push(param_var(vr, p));
    }
    variables.push(
        Variable::integer_parameter(
            "scenario",
            vr::SCENARIO,
            0,
            "0 = full frontal, 1 = offset frontal",
        )
        .range(0.0, 1.0),
    );
    variables.push(
        Variable::integer_parameter(
            "offset_side",
            vr::OFFSET_SIDE,
            1,
            "Offset: impacted side, +1 left, -1 right",
        )
        .range(-1.0, 1.0),
    );
    variables.push(
        Variable::integer_parameter(
            "rail_upper_stages",
            vr::UPPER_STAGES,
            d.rail_upper.k.len() as i32,
            "Number of stages of the upper rail curves",
        )
        .range(1.0, MAX_STAGES as f64),
    );
    variables.push(
        Variable::integer_parameter(
            "rail_lower_stages",
            vr::LOWER_STAGES,
            d.rail_lower.k.len() as i32,
            "Number of stages of the lower rail curves",
        )
        .range(1.0, MAX_STAGES as f64),
    );
    variables.push(Variable::boolean_output(
        "contact",
        vr::CONTACT,
        "A rail carries force",
    ));
    let deg = 180.0 / std::f64::consts::PI;
    ModelDescription {
        model_name: IDENTIFIER.to_string(),
        model_identifier: IDENTIFIER.to_string(),
        description: "6-DOF vehicle crash plant (Elkady & Elmarakbi 2012): rails, suspension, tyres, full and offset frontal impact"
            .to_string(),
        author: "vdcs_crash developers".to_string(),
        version: "1.0".to_string(),
        generation_tool: concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")).into(),
        variables,
        units: vec![
            Unit::new("1", 0, 0, 0, 0),
            Unit::new("m", 0, 1, 0, 0),
            Unit::new("m/s", 0, 1, -1, 0).with_display("km/h", 3.6),
            Unit::new("m/s2", 0, 1, -2, 0),
            Unit::new("rad", 0, 0, 0, 1).with_display("deg", deg),
            Unit::new("rad/s", 0, 0, -1, 1).with_display("deg/s", deg),
            Unit::new("rad/s2", 0, 0, -2, 1).with_display("deg/s2", deg),
            Unit::new("N", 1, 1, -2, 0),
            Unit::new("N.m", 1, 2, -2, 0),
            Unit::new("N/m", 1, 0, -2, 0),
            Unit::new("N.s/m", 1, 0, -1, 0),
            Unit::new("kg", 1, 0, 0, 0),
            Unit::new("kg.m2", 1, 2, 0, 0),
            Unit::new("s", 0, 0, 1, 0),
            Unit::new("J", 1, 2, -2, 0),
        ],
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 3.5, tolerance: 1e-6, step_size: 1e-3 },
        log_categories: vec![
            ("logEvents".to_string(), "Located switching events (contact, rail release, lift-off ...)".to_string()),
            ("logWarnings".to_string(), "Inputs outside their documented range".to_string()),
        ],
        documentation_html: "<p>Crash plant of the vdcs_crash project. Equations, sign conventions and every parameter \
            with its source: docs/model.md. Signals: docs/interfaces.md. Time 0 is the VDCS trigger; the default run \
            hits the barrier at t = 1.5 s at 70 km/h.</p>"
            .to_string(),
    }
}

/// Parameters of an FMU instance as physics parameters.
pub fn params_from_values(values: &Values) -> Result<VehicleParams, String> {
    let mut p = VehicleParams::default();
    for (vr, rpar) in all_params() {
        (rpar.set)(&mut p, values.real(vr));
    }
    p.scenario = match values.integer(vr::SCENARIO) {
        0 => Scenario::Full,
        1 => Scenario::Offset,
        s => return Err(format!("scenario = {s}: must be 0 (full) or 1 (offset)")),
    };
    p.offset_side = values.integer(vr::OFFSET_SIDE);
    for (upper, vrn) in [(true, vr::UPPER_STAGES), (false, vr::LOWER_STAGES)] {
        let n = values.integer(vrn);
        if !(1..=MAX_STAGES as i32).contains(&n) {
            return Err(format!(
                "rail_{}_stages = {n}: must be 1..{MAX_STAGES}",
                if upper { "upper" } else { "lower" }
            ));
        }
        let c = if upper {
            &mut p.rail_upper
        } else {
            &mut p.rail_lower
        };
        c.k.truncate(n as usize);
        c.d.truncate(n as usize - 1);
    }
    Ok(p)
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CrashPlant {
    plant: Plant,
    negative_brake_warnings: u64,
    events_logged: usize,
    /// The impact speed has been compared with the calibrated range.
    impact_checked: bool,
}

/// Highest impact speed of the calibration (the paper's Table 2), km/h.
/// Above it the rail curves run past the crush they were fitted to
/// (1.09 m at 85 km/h, full frontal) on their last, extrapolated stage.
pub const CALIBRATED_IMPACT_KMH: f64 = 85.0;

/// Name of a Real output: a plain name or a prefix and a corner / rail.
enum Name<'a> {
    Plain(&'static str),
    Of(&'static str, &'a str),
}

impl std::fmt::Display for Name<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Name::Plain(n) => f.write_str(n),
            Name::Of(p, c) => write!(f, "{p}{c}"),
        }
    }
}

impl CrashPlant {
    /// Every Real output with its value, always in the same order.
    fn output_values(&self, o: &crate::physics::plant::Outputs, mut set: impl FnMut(Name, f64)) {
        set(Name::Plain("vehicle_speed"), o.vehicle_speed);
        for (k, c) in CORNER_NAMES.iter().enumerate() {
            set(Name::Of("wheel_speed_", c), o.wheel_speed[k]);
            set(Name::Of("slip_", c), o.slip[k]);
            set(Name::Of("tyre_load_", c), o.tyre_load[k]);
            set(Name::Of("tyre_force_", c), o.tyre_force[k]);
            set(Name::Of("susp_defl_", c), o.susp_defl[k]);
            set(Name::Of("susp_defl_rate_", c), o.susp_defl_rate[k]);
        }
        for (i, r) in crate::physics::vehicle::RAIL_NAMES.iter().enumerate() {
            set(Name::Of("rail_crush_", r), o.rail_crush[i]);
            set(Name::Of("rail_force_", r), o.rail_force[i]);
        }
        set(Name::Plain("front_crush"), o.front_crush);
        set(Name::Plain("intrusion"), o.intrusion);
        set(Name::Plain("accel_x"), o.accel_x);
        set(Name::Plain("decel_g"), o.decel_g);
        set(Name::Plain("pitch"), o.pitch);
        set(Name::Plain("pitch_rate"), o.pitch_rate);
        set(Name::Plain("pitch_acc"), o.pitch_acc);
        set(Name::Plain("yaw"), o.yaw);
        set(Name::Plain("yaw_rate"), o.yaw_rate);
        set(Name::Plain("yaw_acc"), o.yaw_acc);
        set(Name::Plain("roll"), o.roll);
        set(Name::Plain("roll_rate"), o.roll_rate);
        set(Name::Plain("bumper_rotation"), o.bumper_rot);
        set(Name::Plain("vertical_displacement"), o.z);
        set(Name::Plain("distance_to_barrier"), o.distance);
        set(Name::Plain("max_crush"), o.max.crush);
        set(Name::Plain("max_decel_g"), o.max.decel_g);
        set(Name::Plain("max_pitch"), o.max.pitch);
        set(Name::Plain("max_pitch_up"), o.max.pitch_up);
        set(Name::Plain("max_pitch_acc"), o.max.pitch_acc);
        set(Name::Plain("max_pitch_acc_up"), o.max.pitch_acc_up);
        set(Name::Plain("max_yaw"), o.max.yaw);
        set(Name::Plain("max_yaw_rate"), o.max.yaw_rate);
        set(Name::Plain("max_yaw_acc"), o.max.yaw_acc);
        set(Name::Plain("impact_time"), o.max.impact_time);
        set(Name::Plain("impact_speed"), o.max.impact_speed);
        set(
            Name::Plain("energy_rails"),
            self.plant.y[crate::physics::vehicle::ix::E_RAIL],
        );
        set(Name::Plain("cg_x"), o.cg_x);
        set(Name::Plain("cg_lateral_speed"), o.lateral_speed);
    }
}

impl Model for CrashPlant {
    fn description() -> &'static ModelDescription {
        static MD: OnceLock<ModelDescription> = OnceLock::new();
        MD.get_or_init(build)
    }

    fn initialize(values: &Values, start_time: f64, log: &mut dyn Log) -> Result<Self, String> {
        let p = params_from_values(values)?;
        let plant = Plant::new(p, start_time)?;
        log.log(
            LogLevel::Info,
            "logEvents",
            &format!(
                "initialized: {:?}, v0 = {} m/s, d0 = {} m",
                plant.params().scenario,
                plant.params().v0,
                plant.params().d0
            ),
        );
        Ok(CrashPlant {
            plant,
            negative_brake_warnings: 0,
            events_logged: 0,
            impact_checked: false,
        })
    }

    fn write_outputs(&self, values: &mut Values) {
        // This runs after every step: the value references are looked up by
        // name once, in the order `output_values` produces the values.
        static VRS: OnceLock<Vec<u32>> = OnceLock::new();
        let o = self.plant.outputs();
        let vrs = VRS.get_or_init(|| {
            let mut v = Vec::new();
            self.output_values(&o, |n, _| v.push(out_vr(&n.to_string())));
            v
        });
        let mut i = 0;
        self.output_values(&o, |_, x| {
            // Written as computed: a non-finite value (a plant bug) is caught
            // by the layer's check after every computation, which fails the
            // call with the variable's name instead of handing it over.
            values.set_real(vrs[i], x);
            i += 1;
        });
        values.set_boolean(vr::CONTACT, o.contact);
    }

    fn do_step(&mut self, values: &Values, time: f64, h: f64, log: &mut dyn Log) -> StepOutcome {
        let mut u = Inputs::default();
        for (k, corner) in CORNER_NAMES.iter().enumerate() {
            let tb = values.real(vr::INPUT0 + k as u32);
            if tb < 0.0 {
                self.negative_brake_warnings += 1;
                if self.negative_brake_warnings <= 10 {
                    log.log(
                        LogLevel::Warning,
                        "logWarnings",
                        &format!(
                            "t = {time}: brake_torque_{corner} = {tb} < 0 taken as 0 (warning {})",
                            self.negative_brake_warnings
                        ),
                    );
                }
            }
            u.brake_torque[k] = tb.max(0.0);
            u.as_force[k] = values.real(vr::INPUT0 + 4 + k as u32);
        }
        if (self.plant.t - time).abs() > 1e-9 * time.abs().max(1.0) {
            return StepOutcome::Error(format!(
                "do_step at t = {time} but the plant is at t = {} (the plant cannot jump in time)",
                self.plant.t
            ));
        }
        self.plant.core.keep_log = true;
        let r = self.plant.step(u, h);
        for (t, e) in self.plant.core.event_log.drain(..) {
            self.events_logged += 1;
            if self.events_logged <= 200 {
                log.log(LogLevel::Info, "logEvents", &format!("t = {t:.9} s: {e:?}"));
            }
        }
        let m = self.plant.maxima();
        if !self.impact_checked && m.impact_time >= 0.0 {
            self.impact_checked = true;
            let kmh = m.impact_speed * 3.6;
            // 2 % of slack: a study's nominal 85 km/h is met to 1e-3 m/s
            if kmh > 1.02 * CALIBRATED_IMPACT_KMH {
                log.log(
                    LogLevel::Warning,
                    "logWarnings",
                    &format!(
                        "t = {:.6} s: impact at {kmh:.1} km/h, above the {CALIBRATED_IMPACT_KMH} km/h the \
                         rail curves were calibrated to (paper's Table 2): the crush runs on the \
                         last, extrapolated stage of the rails; results are outside the validated range",
                        m.impact_time
                    ),
                );
            }
        }
        match r {
            Ok(()) => StepOutcome::Ok,
            Err(e) if e.reached_time > time => StepOutcome::Discard {
                reached_time: e.reached_time,
                reason: e.reason,
            },
            Err(e) => StepOutcome::Error(e.reason),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::NoLog;

    #[test]
    fn value_references_dense_and_names_unique() {
        let md = CrashPlant::description();
        let mut names = std::collections::HashSet::new();
        for t in [
            crate::description::VarType::Real,
            crate::description::VarType::Integer,
            crate::description::VarType::Boolean,
        ] {
            let vrs: Vec<u32> = md.variables_of(t).map(|v| v.value_reference).collect();
            assert_eq!(vrs, (0..vrs.len() as u32).collect::<Vec<_>>());
        }
        for v in &md.variables {
            assert!(names.insert(v.name.clone()), "duplicate {}", v.name);
            if let Some(u) = &v.unit {
                assert!(
                    md.units.iter().any(|x| &x.name == u),
                    "unit {u} of {} not declared",
                    v.name
                );
            }
            assert!(!v.description.is_empty());
        }
    }

    #[test]
    fn defaults_round_trip_through_values() {
        let values = Values::from_start(CrashPlant::description());
        let p = params_from_values(&values).unwrap();
        assert_eq!(p, VehicleParams::default());
    }

    #[test]
    fn bad_parameter_fails_initialization() {
        let md = CrashPlant::description();
        let mut values = Values::from_start(md);
        let vr_m = md.variable("m").unwrap().value_reference;
        values.set_real(vr_m, -5.0);
        let e = CrashPlant::initialize(&values, 0.0, &mut NoLog).unwrap_err();
        assert!(e.contains("m = -5"), "{e}");
        let mut values = Values::from_start(md);
        let vr_d = md.variable("rail_upper_d2").unwrap().value_reference;
        values.set_real(vr_d, 0.01);
        assert!(CrashPlant::initialize(&values, 0.0, &mut NoLog)
            .unwrap_err()
            .contains("breakpoint"));
    }

    /// Every value -1 or 0 that the physics refuses for a parameter alone is
    /// below that parameter's XML min, so fmi2SetReal refuses it first. v0
    /// is the exception: v0 <= 0 is refused only together with d0 > 0.
    #[test]
    fn the_xml_range_covers_what_the_physics_refuses() {
        let md = CrashPlant::description();
        for p in real_params().iter().filter(|p| p.name != "v0") {
            let v = md.variable(&p.name).unwrap();
            for x in [-1.0, 0.0] {
                let mut values = Values::from_start(md);
                values.set_real(v.value_reference, x);
                let refused = params_from_values(&values)
                    .and_then(|q| q.validate())
                    .is_err();
                if refused {
                    assert!(
                        v.min.is_some_and(|min| min > x),
                        "{} = {x} fails initialization but its min is {:?}",
                        p.name,
                        v.min
                    );
                }
            }
            if let (Some(min), Some(max)) = (v.min, v.max) {
                let start = values_start(md, &p.name);
                assert!(
                    min <= start && start <= max,
                    "{}: start {start} outside [{min}, {max}]",
                    p.name
                );
            }
        }
    }

    fn values_start(md: &ModelDescription, name: &str) -> f64 {
        Values::from_start(md).real(md.variable(name).unwrap().value_reference)
    }

    #[derive(Default)]
    struct Keep(Vec<(LogLevel, String)>);
    impl Log for Keep {
        fn log(&mut self, l: LogLevel, _c: &str, m: &str) {
            self.0.push((l, m.to_string()));
        }
    }

    #[test]
    fn an_impact_above_the_calibrated_range_is_warned_once() {
        let md = CrashPlant::description();
        for (kmh, warned) in [(70.0, 0), (85.0, 0), (120.0, 1)] {
            let mut values = Values::from_start(md);
            let v = kmh / 3.6;
            let vr = |name: &str| md.variable(name).unwrap().value_reference;
            values.set_real(vr("v0"), v);
            values.set_real(vr("d0"), 0.05 * v);
            let mut m = CrashPlant::initialize(&values, 0.0, &mut NoLog).unwrap();
            let mut log = Keep::default();
            for k in 0..200 {
                let t = k as f64 * 1e-3;
                assert_eq!(m.do_step(&values, t, 1e-3, &mut log), StepOutcome::Ok);
            }
            let w: Vec<_> = log
                .0
                .iter()
                .filter(|(l, s)| *l == LogLevel::Warning && s.contains("calibrated"))
                .collect();
            assert_eq!(w.len(), warned, "{kmh} km/h: {w:?}");
        }
    }

    #[test]
    fn default_experiment_crashes_at_70() {
        let md = CrashPlant::description();
        let mut values = Values::from_start(md);
        let mut m = CrashPlant::initialize(&values, 0.0, &mut NoLog).unwrap();
        let mut t = 0.0;
        for _ in 0..2000 {
            assert_eq!(m.do_step(&values, t, 1e-3, &mut NoLog), StepOutcome::Ok);
            t += 1e-3;
        }
        m.write_outputs(&mut values);
        let it = values.real(out_vr("impact_time"));
        assert!((it - 1.5).abs() < 1e-6, "impact at {it}");
        assert!((values.real(out_vr("impact_speed")) - 70.0 / 3.6).abs() < 1e-9);
        assert!(values.real(out_vr("max_crush")) > 0.5);
        assert!(values.reals.iter().all(|x| x.is_finite()));
        // serde round trip of the whole state (the layer uses bincode)
        let bytes = bincode::serialize(&m).unwrap();
        let m2: CrashPlant = bincode::deserialize(&bytes).unwrap();
        assert_eq!(m2.plant.y, m.plant.y);
        assert_eq!(m2.plant.core.veh, m.plant.core.veh);
        assert_eq!(m2.plant.core.max, m.plant.core.max);
    }
}
