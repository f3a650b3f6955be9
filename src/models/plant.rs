//! FMU mapping of the crash plant (model identifier `CrashPlant`).
//!
//! One table lists every variable with its unit, description and where it
//! lives: a field of `VehicleParams` for a parameter, of `Inputs` for an
//! input, of the plant's `Outputs` for an output. The modelDescription,
//! `params_from_values`, the inputs of a step and the outputs written after
//! it are all generated from it, so a parameter cannot be exposed without
//! being used or used without being exposed. Defaults are the calibrated
//! defaults of `VehicleParams`. A plain parameter's row comes from its spec
//! line (`physics::params::SPECS`: name, unit, range, description, field);
//! this file only places the specs among the other rows, and a spec line
//! added at the end of `SPECS` is placed at the end of the table by
//! `SpecRows::rest`.

use super::SpecRows;
use crate::physics::params::{Formulation, Scenario, VehicleParams, SPECS};
use crate::physics::plant::Outputs;
use crate::physics::rail::RailCurve;
use crate::physics::vehicle::{CORNER_NAMES, RAIL_NAMES};
use crate::physics::{Inputs, Plant};
use crate::spec::Acts;
use fmi2_export::description::{units, DefaultExperiment, ModelDescription, VarType, Variability};
use fmi2_export::fmi2::{
    Log, LogLevel, Model, ModelError, OutputWriter, StepOutcome, Table, Values, XmlOrder,
};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

pub const IDENTIFIER: &str = "CrashPlant";
/// Stages of a rail curve that the FMU exposes (the physics takes any number).
pub const MAX_STAGES: usize = 6;

/// What the outputs are computed from: the plant's outputs of the current
/// state, computed once per step, and the one state it reports directly.
pub struct Snapshot {
    o: Outputs,
    energy_rails: f64,
}

type Row = fmi2_export::fmi2::Row<VehicleParams, Inputs, Snapshot>;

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

/// The curve of the upper or the lower rails.
fn curve(p: &mut VehicleParams, upper: bool) -> &mut RailCurve {
    if upper {
        &mut p.rail_upper
    } else {
        &mut p.rail_lower
    }
}

fn level(upper: bool) -> &'static str {
    if upper {
        "upper"
    } else {
        "lower"
    }
}

/// The stiffnesses and breakpoints of one level's rail curve, padded to
/// MAX_STAGES; the stage count (an Integer row) truncates them again.
fn rail_rows(upper: bool) -> Vec<Row> {
    let lvl = level(upper);
    let k = (0..MAX_STAGES).map(move |j| {
        Row::param_via(
            format!("rail_{lvl}_k{}", j + 1),
            "N/m",
            format!(
                "Stiffness of stage {} of ONE {lvl} rail (uR/uL or lR/lL) force-deformation curve (used if rail_{lvl}_stages >= {})",
                j + 1,
                j + 1
            ),
            move |p| padded(if upper { &p.rail_upper } else { &p.rail_lower }).0[j],
            move |p, x| {
                let c = curve(p, upper);
                let (mut k, d) = padded(c);
                k[j] = x;
                *c = RailCurve::new(k, d);
            },
        )
        .range(0.0, 1e10)
    });
    let d = (0..MAX_STAGES - 1).map(move |j| {
        Row::param_via(
            format!("rail_{lvl}_d{}", j + 1),
            "m",
            format!(
                "Deformation at the end of stage {} of one {lvl} rail (strictly increasing)",
                j + 1
            ),
            move |p| padded(if upper { &p.rail_upper } else { &p.rail_lower }).1[j],
            move |p, x| {
                let c = curve(p, upper);
                let (k, mut d) = padded(c);
                d[j] = x;
                *c = RailCurve::new(k, d);
            },
        )
        .range(1e-6, 100.0)
    });
    k.chain(d).collect()
}

/// When the CrashPlant's parameter `name` acts (spec::Acts): as its spec
/// declares, and after contact for the rows of the rail curves
/// (`rail_upper_*`, `rail_lower_*`: the stiffnesses, breakpoints and stage
/// counts). A rail's force is read from its curve only while the rail is
/// loading, and the switching function of its first load is its
/// deformation alone (`Vehicle::rail_switching`, threshold 0 before any
/// crush), whatever the curve. `scenario` and `formulation` act always.
pub fn acts(name: &str) -> Acts {
    let rail_curve = name.starts_with("rail_upper_") || name.starts_with("rail_lower_");
    match crate::spec::acts(SPECS, name) {
        Some(a) => a,
        None if rail_curve => Acts::AfterContact,
        None => Acts::Always,
    }
}

/// The brake torques and the active suspension forces.
fn input_rows() -> Vec<Row> {
    let mut v = super::per_corner(|k, c| {
        let desc = if k == 0 {
            format!("Brake torque magnitude {c} (>= 0, applied against the spin)")
        } else {
            format!("Brake torque magnitude {c}")
        };
        Row::input(format!("brake_torque_{c}"), "N.m", desc, move |u| {
            &mut u.brake_torque[k]
        })
        .min(0.0)
    });
    v.extend(super::per_corner(|k, c| {
        let desc = if k == 0 {
            format!("Active suspension force {c}, positive pushes the body up")
        } else {
            format!("Active suspension force {c}")
        };
        Row::input(format!("as_force_{c}"), "N", desc, move |u| {
            &mut u.as_force[k]
        })
    }));
    v
}

/// The Real parameters, the first in value-reference order: Table 1 of the
/// paper, the calibration, the tyres (their specs, `SPECS` from v0 through
/// rtol) and the rail curves.
fn param_rows(specs: &mut SpecRows<VehicleParams>) -> Vec<Row> {
    let mut v = specs.through("rtol");
    v.extend(rail_rows(true));
    v.extend(rail_rows(false));
    v
}

/// A family's first row says the whole; the others only name their corner
/// (the descriptions the XML has always had).
fn first_full(k: usize, full: String, short: String) -> String {
    if k == 0 {
        full
    } else {
        short
    }
}

/// Corner and rail families of the outputs.
fn wheel_output_rows() -> Vec<Row> {
    let mut v = super::per_corner(|k, c| {
        Row::output(
            format!("wheel_speed_{c}"),
            "rad/s",
            format!("Wheel spin {c}, positive rolling forward"),
            move |s| s.o.wheel_speed[k],
        )
        .display_unit("deg/s")
    });
    v.extend(super::per_corner(|k, c| {
        let full = format!("Longitudinal slip {c}, (v - omega rw)/max(|v|,|omega rw|,slip_v_eps)");
        let desc = first_full(k, full, format!("Longitudinal slip {c}"));
        Row::output(format!("slip_{c}"), "1", desc, move |s| s.o.slip[k])
    }));
    v.extend(super::per_corner(|k, c| {
        let full = format!("Tyre vertical load {c} (0 when the wheel is in the air)");
        let desc = first_full(k, full, format!("Tyre vertical load {c}"));
        Row::output(format!("tyre_load_{c}"), "N", desc, move |s| {
            s.o.tyre_load[k]
        })
    }));
    v.extend(super::per_corner(|k, c| {
        let full = format!("Tyre longitudinal force {c}, positive braking (backwards on the car)");
        let desc = first_full(k, full, format!("Tyre longitudinal force {c}"));
        Row::output(format!("tyre_force_{c}"), "N", desc, move |s| {
            s.o.tyre_force[k]
        })
    }));
    v
}

/// The rails uR, uL, lR, lL in words.
const RAIL_WORDS: [&str; 4] = ["upper right", "upper left", "lower right", "lower left"];

fn rail_output_rows() -> Vec<Row> {
    let mut v = fmi2_export::fmi2::family(&RAIL_NAMES, |i, r| {
        let desc = format!("Deformation of the {} rail", RAIL_WORDS[i]);
        Row::output(format!("rail_crush_{r}"), "m", desc, move |s| {
            s.o.rail_crush[i]
        })
    });
    v.extend(fmi2_export::fmi2::family(&RAIL_NAMES, |i, r| {
        let desc = format!("Force of the {} rail", RAIL_WORDS[i]);
        Row::output(format!("rail_force_{r}"), "N", desc, move |s| {
            s.o.rail_force[i]
        })
    }));
    v
}

/// The body: crush, accelerations, angles.
fn body_output_rows() -> Vec<Row> {
    vec![
        Row::output(
            "front_crush",
            "m",
            "Crush of the front end: travel into the barrier since the first contact (full: CG line; offset: impacted rails' line)",
            |s| s.o.front_crush,
        ),
        Row::output("intrusion", "m", "Crush beyond the rail length la (compartment intrusion)", |s| s.o.intrusion),
        Row::output("accel_x", "m/s2", "Body longitudinal acceleration", |s| s.o.accel_x),
        Row::output("decel_g", "1", "Body longitudinal deceleration in g (positive decelerating)", |s| s.o.decel_g),
        Row::output("pitch", "rad", "Body pitch, positive nose down", |s| s.o.pitch).display_unit("deg"),
        Row::output("pitch_rate", "rad/s", "d(pitch)/dt", |s| s.o.pitch_rate).display_unit("deg/s"),
        Row::output("pitch_acc", "rad/s2", "Pitch acceleration", |s| s.o.pitch_acc).display_unit("deg/s2"),
        Row::output("yaw", "rad", "Yaw about the impact point, positive nose left (offset only)", |s| s.o.yaw).display_unit("deg"),
        Row::output("yaw_rate", "rad/s", "d(yaw)/dt", |s| s.o.yaw_rate).display_unit("deg/s"),
        Row::output("yaw_acc", "rad/s2", "Yaw acceleration", |s| s.o.yaw_acc).display_unit("deg/s2"),
        Row::output("roll", "rad", "Roll, positive right side down (offset only)", |s| s.o.roll).display_unit("deg"),
        Row::output("roll_rate", "rad/s", "d(roll)/dt", |s| s.o.roll_rate).display_unit("deg/s"),
        Row::output(
            "bumper_rotation",
            "rad",
            "Rotation of the bumper part beyond the barrier edge (offset only)",
            |s| s.o.bumper_rot,
        )
        .display_unit("deg"),
        Row::output(
            "vertical_displacement",
            "m",
            "CG vertical displacement from static equilibrium, up positive",
            |s| s.o.z,
        ),
    ]
}

fn suspension_output_rows() -> Vec<Row> {
    let mut v = super::per_corner(|k, c| {
        let full =
            format!("Suspension deflection {c} from static equilibrium, positive compressed");
        let desc = first_full(
            k,
            full,
            format!("Suspension deflection {c}, positive compressed"),
        );
        Row::output(format!("susp_defl_{c}"), "m", desc, move |s| {
            s.o.susp_defl[k]
        })
    });
    v.extend(super::per_corner(|k, c| {
        Row::output(
            format!("susp_defl_rate_{c}"),
            "m/s",
            format!("Rate of susp_defl_{c}"),
            move |s| s.o.susp_defl_rate[k],
        )
    }));
    v
}

/// The barrier gap, the running maxima, the impact, energy and position.
fn summary_output_rows() -> Vec<Row> {
    vec![
        Row::output(
            "distance_to_barrier",
            "m",
            "Gap between the barrier and the nearest rail front, pitch included (contact when it reaches 0); after contact minus the largest rail deformation",
            |s| s.o.distance,
        ),
        Row::output(
            "max_crush",
            "m",
            "Front-end deformation: running maximum of front_crush while a rail is being crushed (internal steps and events); the rails do not recoil, so it never decreases",
            |s| s.o.max.crush,
        ),
        Row::output("max_decel_g", "1", "Running maximum of decel_g", |s| s.o.max.decel_g),
        Row::output("max_pitch", "rad", "Running maximum of pitch (nose-down, the paper's maximum pitch)", |s| s.o.max.pitch)
            .display_unit("deg"),
        Row::output("max_pitch_up", "rad", "Running maximum of -pitch (nose-up)", |s| s.o.max.pitch_up).display_unit("deg"),
        Row::output(
            "max_pitch_acc",
            "rad/s2",
            "Running maximum of pitch_acc (nose-down, the paper's maximum pitch acceleration)",
            |s| s.o.max.pitch_acc,
        )
        .display_unit("deg/s2"),
        Row::output(
            "max_pitch_acc_up",
            "rad/s2",
            "Running maximum of -pitch_acc (nose-up, at the release of the rails)",
            |s| s.o.max.pitch_acc_up,
        )
        .display_unit("deg/s2"),
        Row::output("max_yaw", "rad", "Running maximum of |yaw|", |s| s.o.max.yaw).display_unit("deg"),
        Row::output("max_yaw_rate", "rad/s", "Running maximum of |yaw_rate|", |s| s.o.max.yaw_rate).display_unit("deg/s"),
        Row::output("max_yaw_acc", "rad/s2", "Running maximum of |yaw_acc|", |s| s.o.max.yaw_acc).display_unit("deg/s2"),
        Row::output("impact_time", "s", "Time of first contact; -1 before contact", |s| s.o.max.impact_time),
        Row::output("impact_speed", "m/s", "Vehicle speed at first contact; -1 before contact", |s| s.o.max.impact_speed)
            .display_unit("km/h"),
        Row::output("energy_rails", "J", "Work absorbed by the rails so far", |s| s.energy_rails),
        Row::output(
            "cg_x",
            "m",
            "World longitudinal position of the CG, barrier face at 0 (negative before it); for drawing the run",
            |s| s.o.cg_x,
        ),
        Row::output(
            "cg_lateral_speed",
            "m/s",
            "World lateral (y, left positive) speed of the CG (offset; 0 in the full case); integrated, it places the body in a top view",
            |s| s.o.lateral_speed,
        )
        .display_unit("km/h"),
    ]
}

/// The number of stages of one level's rail curves: truncates the curves
/// the Real rows (before it in the table) have built to MAX_STAGES.
fn stages_row(upper: bool) -> Row {
    let lvl = level(upper);
    Row::integer_param_via(
        format!("rail_{lvl}_stages"),
        format!("Number of stages of the {lvl} rail curves"),
        move |p| if upper { &p.rail_upper } else { &p.rail_lower }.k.len() as i32,
        move |p, n| {
            if !(1..=MAX_STAGES as i32).contains(&n) {
                return Err(format!("rail_{lvl}_stages = {n}: must be 1..{MAX_STAGES}"));
            }
            let c = curve(p, upper);
            c.k.truncate(n as usize);
            c.d.truncate(n as usize - 1);
            Ok(())
        },
    )
    .range(1.0, MAX_STAGES as f64)
}

fn discrete_rows(specs: &mut SpecRows<VehicleParams>) -> Vec<Row> {
    vec![
        Row::integer_param_via(
            "scenario",
            "0 = full frontal, 1 = offset frontal",
            |p| match p.scenario {
                Scenario::Full => 0,
                Scenario::Offset => 1,
            },
            |p, s| {
                p.scenario = match s {
                    0 => Scenario::Full,
                    1 => Scenario::Offset,
                    s => return Err(format!("scenario = {s}: must be 0 (full) or 1 (offset)")),
                };
                Ok(())
            },
        )
        .range(0.0, 1.0),
        specs.one("offset_side"),
        stages_row(true),
        stages_row(false),
        Row::boolean_output("contact", "A rail carries force", |s| s.o.contact),
    ]
}

/// Every variable of the FMU, in value-reference order within each type
/// (append only: see docs/fmi-layer.md); the XML lists them in the same
/// order: inputs, parameters, outputs, then the parameters appended after
/// the outputs.
fn rows() -> Vec<Row> {
    let mut specs = SpecRows::new(SPECS);
    let mut v = input_rows();
    v.extend(param_rows(&mut specs));
    v.push(
        Row::output(
            "vehicle_speed",
            "m/s",
            "Longitudinal speed of the body, forward positive",
            |s| s.o.vehicle_speed,
        )
        .display_unit("km/h"),
    );
    v.extend(wheel_output_rows());
    v.extend(rail_output_rows());
    v.extend(body_output_rows());
    v.extend(suspension_output_rows());
    v.extend(summary_output_rows());
    // Real parameters added after the outputs: the offset scenario's
    // barrier-edge load path (SPECS edge_k through edge_gap).
    v.extend(specs.through("edge_gap"));
    v.extend(discrete_rows(&mut specs));
    v.extend(formulation_rows(&mut specs));
    // Parameters declared after these (new lines at the end of `SPECS`):
    // each the next value reference of its type.
    v.extend(specs.rest());
    v.into_iter().map(tunable_if_after_contact).collect()
}

/// A parameter that acts only after contact is tunable: a sweep may
/// restore the FMU states saved before the contact and set it there
/// (`CrashPlant::retune_if_set` takes it up at the next step).
fn tunable_if_after_contact(r: Row) -> Row {
    if acts(r.name()) == Acts::AfterContact {
        r.tunable()
    } else {
        r
    }
}

/// The tunable parameters (type, value reference), in table order.
fn tunables() -> &'static [(VarType, u32)] {
    static TUNABLE: OnceLock<Vec<(VarType, u32)>> = OnceLock::new();
    TUNABLE.get_or_init(|| {
        CrashPlant::description()
            .variables
            .iter()
            .filter(|v| v.variability == Variability::Tunable)
            .map(|v| (v.var_type(), v.value_reference))
            .collect()
    })
}

/// The tunable parameters' values, as bits (in table order): what
/// `CrashPlant::retune_if_set` compares between steps.
fn tunable_bits(values: &Values) -> impl Iterator<Item = u64> + '_ {
    tunables().iter().map(|&(t, vr)| match t {
        VarType::Integer => values.integer(vr) as u64,
        _ => values.real(vr).to_bits(),
    })
}

/// Appended in #21: the choice of equations and the energy audit.
fn formulation_rows(specs: &mut SpecRows<VehicleParams>) -> Vec<Row> {
    vec![
        Row::integer_param_via(
            "formulation",
            "Equations of motion: 1 = the paper's eqs. [1]-[38] as printed (6 DOF, yaw about the point of impact with Izz there, brake moment (sum Fb)(z + h); the default), 2 = rigid body (Newton-Euler about the CG, lateral translation, unilateral constraint at the barrier edge; closes its energy balance)",
            |p| p.formulation.code(),
            |p, c| Formulation::from_code(c).map(|f| p.formulation = f),
        )
        .range(1.0, 2.0),
        Row::output(
            "energy_residual",
            "J",
            "Energy audit: initial kinetic and potential energy plus the active suspension's work, minus the kinetic, potential and dissipated energy now (near 0 for the rigid body; the paper's equations do not conserve it)",
            |s| s.o.energy_residual,
        ),
        specs.one("internal_step_budget"),
        Row::output(
            "max_energy_residual",
            "1",
            "Running maximum of |energy_residual| as a fraction of the initial kinetic energy",
            |s| s.o.max.energy_residual,
        ),
    ]
}

const UNITS: [&str; 15] = [
    "1", "m", "m/s", "m/s2", "rad", "rad/s", "rad/s2", "N", "N.m", "N/m", "N.s/m", "kg", "kg.m2",
    "s", "J",
];
const DISPLAY_UNITS: [&str; 4] = ["km/h", "deg", "deg/s", "deg/s2"];

fn table() -> &'static Table<VehicleParams, Inputs, Snapshot> {
    static T: OnceLock<Table<VehicleParams, Inputs, Snapshot>> = OnceLock::new();
    T.get_or_init(|| Table::new(XmlOrder::ByReference, rows()).with_writer(write_snapshot))
}

/// The 65 outputs in table order, one plain function: the rows above
/// declare each output and the value it is bound to, and this writes the
/// same values without one boxed closure per row after every step (0.16 us
/// of the plant's 3 us step through the C ABI, `bench layer`). A new
/// output row needs its value here too, at the same place; the test
/// `the_writer_is_the_rows` compares the two over a full and an offset
/// crash (`Table::check_writer`).
fn write_snapshot(s: &Snapshot, w: &mut OutputWriter) {
    let (o, m) = (&s.o, &s.o.max);
    w.real(o.vehicle_speed);
    for family in [
        &o.wheel_speed,
        &o.slip,
        &o.tyre_load,
        &o.tyre_force,
        &o.rail_crush,
        &o.rail_force,
    ] {
        w.reals(family);
    }
    w.reals(&[
        o.front_crush,
        o.intrusion,
        o.accel_x,
        o.decel_g,
        o.pitch,
        o.pitch_rate,
        o.pitch_acc,
        o.yaw,
        o.yaw_rate,
        o.yaw_acc,
        o.roll,
        o.roll_rate,
        o.bumper_rot,
        o.z,
    ]);
    w.reals(&o.susp_defl);
    w.reals(&o.susp_defl_rate);
    w.reals(&[
        o.distance,
        m.crush,
        m.decel_g,
        m.pitch,
        m.pitch_up,
        m.pitch_acc,
        m.pitch_acc_up,
        m.yaw,
        m.yaw_rate,
        m.yaw_acc,
        m.impact_time,
        m.impact_speed,
        s.energy_rails,
        o.cg_x,
        o.lateral_speed,
    ]);
    w.boolean(o.contact);
    w.reals(&[o.energy_residual, m.energy_residual]);
}

fn build() -> ModelDescription {
    ModelDescription {
        model_name: IDENTIFIER.to_string(),
        model_identifier: IDENTIFIER.to_string(),
        description: "6-DOF vehicle crash plant (Elkady & Elmarakbi 2012): rails, suspension, tyres, full and offset frontal impact"
            .to_string(),
        author: "vdcs_crash developers".to_string(),
        version: "1.0".to_string(),
        generation_tool: concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")).into(),
        variables: table().variables(),
        units: units::pick(&UNITS, &DISPLAY_UNITS),
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 3.5, tolerance: 1e-6, step_size: 1e-3 },
        log_categories: vec![
            ("logEvents".to_string(), "Located switching events (contact, rail release, lift-off ...)".to_string()),
            ("logWarnings".to_string(), "Inputs outside their documented range".to_string()),
        ],
        documentation_html: "<p>Crash plant of the vdcs_crash project. Two formulations (parameter formulation): \
            1, the paper's equations as printed (the default), 2, an energy-consistent rigid body. Equations, sign \
            conventions and every parameter with its source: docs/model.md. Signals: docs/interfaces.md. Time 0 is the VDCS trigger; the default run \
            hits the barrier at t = 1.5 s at 70 km/h.</p>"
            .to_string(),
    }
}

/// Internal steps per simulated second above which initialization warns:
/// 20 times what the default car's stiffest mode needs (about 900).
const STIFF_STEPS_PER_SECOND: f64 = 2e4;

/// Warn when the parameters make the plant so stiff that the explicit
/// integrator needs more than `STIFF_STEPS_PER_SECOND` steps per simulated
/// second (legal values such as m = 1e5 kg with Iyy = 1e-3 kg m^2 take
/// minutes for seconds), naming the mode and the step budget.
fn stiffness_warning(p: &VehicleParams, log: &mut dyn Log) {
    let (rate, what) = p.stiffest_rate();
    let per_second = rate / 3.0;
    if per_second > STIFF_STEPS_PER_SECOND {
        log.log(
            LogLevel::Warning,
            "logWarnings",
            &format!(
                "stiff parameters: {what} has a rate of {rate:.3e} 1/s, so the integrator needs about                  {per_second:.1e} internal steps per simulated second (a run will be slow);                  internal_step_budget = {} per communication step",
                p.internal_step_budget
            ),
        );
    }
}

/// Parameters of an FMU instance as physics parameters.
pub fn params_from_values(values: &Values) -> Result<VehicleParams, ModelError> {
    table().params(values, VehicleParams::default())
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CrashPlant {
    plant: Plant,
    negative_brake_warnings: u64,
    events_logged: usize,
    /// The impact speed has been compared with the calibrated range.
    impact_checked: bool,
    /// `tunable_bits` when the plant last took its parameters (empty in a
    /// state saved before they were tunable: compared, then filled).
    #[serde(default)]
    tuned: Vec<u64>,
}

impl CrashPlant {
    /// Take the tunable parameters the master set since the last step
    /// (refused after the first contact: `Plant::retune`); nothing when
    /// their bits are those the plant took last (the layer asks after any
    /// set of one, and after a restored FMU state).
    fn retune_if_set(&mut self, values: &Values) -> Result<(), String> {
        if tunable_bits(values).eq(self.tuned.iter().copied()) {
            return Ok(());
        }
        let p = params_from_values(values).map_err(|e| e.to_string())?;
        self.plant.retune(p).map_err(|e| e.to_string())?;
        self.tuned = tunable_bits(values).collect();
        Ok(())
    }
}

/// Highest impact speed of the calibration (the paper's Table 2), km/h.
/// Above it the rail curves run past the crush they were fitted to
/// (1.09 m at 85 km/h, full frontal) on their last, extrapolated stage.
pub const CALIBRATED_IMPACT_KMH: f64 = 85.0;

impl CrashPlant {
    fn snapshot(&self) -> Snapshot {
        Snapshot {
            o: self.plant.outputs(),
            energy_rails: self.plant.y[crate::physics::vehicle::ix::E_RAIL],
        }
    }
}

impl Model for CrashPlant {
    fn description() -> &'static ModelDescription {
        static MD: OnceLock<ModelDescription> = OnceLock::new();
        MD.get_or_init(build)
    }

    fn initialize(values: &Values, start_time: f64, log: &mut dyn Log) -> Result<Self, ModelError> {
        let p = params_from_values(values)?;
        let plant = Plant::new(p, start_time)?;
        log.log(
            LogLevel::Info,
            "logEvents",
            &format!(
                "initialized: {:?}, {:?} formulation, v0 = {} m/s, d0 = {} m",
                plant.params().scenario,
                plant.params().formulation,
                plant.params().v0,
                plant.params().d0
            ),
        );
        stiffness_warning(plant.params(), log);
        Ok(CrashPlant {
            plant,
            negative_brake_warnings: 0,
            events_logged: 0,
            impact_checked: false,
            tuned: tunable_bits(values).collect(),
        })
    }

    fn write_outputs(&self, values: &mut Values) {
        // Written as computed: a non-finite value (a plant bug) is caught by
        // the layer's check after every computation, which fails the call
        // with the variable's name instead of handing it over.
        table().write_outputs(&self.snapshot(), values);
    }

    fn parameters_changed(&mut self, values: &Values) -> Result<(), String> {
        self.retune_if_set(values)
    }

    fn do_step(&mut self, values: &Values, time: f64, h: f64, log: &mut dyn Log) -> StepOutcome {
        let mut u = table().inputs(values, Inputs::default());
        for (k, corner) in CORNER_NAMES.iter().enumerate() {
            let tb = u.brake_torque[k];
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
        }
        if (self.plant.t - time).abs() > 1e-9 * time.abs().max(1.0) {
            return StepOutcome::Error(format!(
                "do_step at t = {time} but the plant is at t = {} (the plant cannot jump in time)",
                self.plant.t
            ));
        }
        self.plant.core.keep_log = true;
        let r = self.plant.step(u, h);
        let wanted = log.wants(LogLevel::Info, "logEvents");
        for (t, e) in self.plant.core.event_log.drain(..) {
            self.events_logged += 1;
            if wanted && self.events_logged <= 200 {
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
    use crate::spec::ParamError;
    use fmi2_export::fmi2::NoLog;

    fn vr(name: &str) -> u32 {
        table().vr(name).unwrap_or_else(|| panic!("{name}"))
    }

    #[test]
    fn table_and_units_are_consistent() {
        assert_eq!(table().problems(), Vec::<String>::new());
        assert_eq!(units::unknown(&UNITS, &DISPLAY_UNITS), Vec::<String>::new());
        assert_eq!(
            fmi2_export::description::validate::validate(CrashPlant::description()),
            Vec::<String>::new()
        );
    }

    /// The rail curves reach the physics through the padded stage rows and
    /// the stage counts: two stages of the upper rails set by hand.
    #[test]
    fn rail_stages_and_counts_reach_the_curves() {
        let mut values = Values::from_start(CrashPlant::description());
        values.set_integer(vr("rail_upper_stages"), 2);
        values.set_real(vr("rail_upper_k1"), 1.0e6);
        values.set_real(vr("rail_upper_k2"), 2.0e6);
        values.set_real(vr("rail_upper_d1"), 0.25);
        let p = params_from_values(&values).unwrap();
        assert_eq!(p.rail_upper.k, vec![1.0e6, 2.0e6]);
        assert_eq!(p.rail_upper.d, vec![0.25]);
        assert_eq!(p.rail_lower, VehicleParams::default().rail_lower);
        values.set_integer(vr("rail_lower_stages"), 0);
        let e = params_from_values(&values).unwrap_err();
        assert_eq!(
            e.to_string(),
            format!("rail_lower_stages = 0: must be 1..{MAX_STAGES}")
        );
        assert_eq!(e.parameter_name(), Some("rail_lower_stages"));
        values.set_integer(vr("rail_lower_stages"), 1);
        values.set_integer(vr("scenario"), 2);
        let e = params_from_values(&values).unwrap_err();
        assert_eq!(
            e.to_string(),
            "scenario = 2: must be 0 (full) or 1 (offset)"
        );
        assert_eq!(e.parameter_name(), Some("scenario"));
    }

    #[test]
    fn value_references_dense_and_names_unique() {
        let md = CrashPlant::description();
        let mut names = std::collections::HashSet::new();
        for t in [
            fmi2_export::description::VarType::Real,
            fmi2_export::description::VarType::Integer,
            fmi2_export::description::VarType::Boolean,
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

    /// Exactly the after-contact parameters are tunable; one set before
    /// the contact is taken when the layer passes it on (before the next
    /// step), one set after it is refused with the reason (and the plant
    /// keeps its rails); unchanged values are no change, even after it.
    #[test]
    fn after_contact_parameters_are_tunable_until_the_contact() {
        let md = CrashPlant::description();
        for v in &md.variables {
            let tunable = v.variability == Variability::Tunable;
            assert_eq!(tunable, acts(&v.name) == Acts::AfterContact, "{}", v.name);
        }
        let mut values = Values::from_start(md);
        values.set_real(vr("d0"), 0.05);
        let mut m = CrashPlant::initialize(&values, 0.0, &mut NoLog).unwrap();
        let k1 = m.plant.params().rail_upper.k[0];
        values.set_real(vr("rail_upper_k1"), 0.5 * k1);
        assert_eq!(m.parameters_changed(&values), Ok(()));
        assert_eq!(m.do_step(&values, 0.0, 1e-3, &mut NoLog), StepOutcome::Ok);
        assert_eq!(m.plant.params().rail_upper.k[0], 0.5 * k1);
        let mut t = 1e-3;
        while m.plant.maxima().impact_time < 0.0 {
            assert_eq!(m.do_step(&values, t, 1e-3, &mut NoLog), StepOutcome::Ok);
            t += 1e-3;
        }
        assert_eq!(m.parameters_changed(&values), Ok(()));
        values.set_real(vr("rail_upper_k1"), k1);
        let e = m.parameters_changed(&values).unwrap_err();
        assert!(e.contains("after the first contact"), "{e}");
        assert_eq!(m.plant.params().rail_upper.k[0], 0.5 * k1);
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
        assert!(e.to_string().contains("m = -5"), "{e}");
        // One parameter refused, named, with the physics' own error inside.
        assert_eq!(e.parameter_name(), Some("m"));
        let inner = std::error::Error::source(&e).and_then(|s| s.downcast_ref::<ParamError>());
        assert!(
            matches!(inner, Some(ParamError::OutOfRange { name: "m", .. })),
            "{inner:?}"
        );
        let mut values = Values::from_start(md);
        let vr_d = md.variable("rail_upper_d2").unwrap().value_reference;
        values.set_real(vr_d, 0.01);
        let e = CrashPlant::initialize(&values, 0.0, &mut NoLog).unwrap_err();
        assert!(e.to_string().contains("breakpoint"), "{e}");
        // A rule of the curve: no one parameter to name.
        assert!(matches!(e, ModelError::Parameters(_)), "{e:?}");
    }

    /// Every value -1 or 0 that the physics refuses for a parameter alone is
    /// below that parameter's XML min, so fmi2SetReal refuses it first. v0
    /// is the exception: v0 <= 0 is refused only together with d0 > 0.
    #[test]
    fn the_xml_range_covers_what_the_physics_refuses() {
        let md = CrashPlant::description();
        let params = md
            .variables_of(fmi2_export::description::VarType::Real)
            .filter(|v| {
                v.causality == fmi2_export::description::Causality::Parameter && v.name != "v0"
            });
        for v in params {
            for x in [-1.0, 0.0] {
                let mut values = Values::from_start(md);
                values.set_real(v.value_reference, x);
                let refused = params_from_values(&values)
                    .and_then(|q| q.validate().map_err(ModelError::from))
                    .is_err();
                if refused {
                    assert!(
                        v.min.is_some_and(|min| min > x),
                        "{} = {x} fails initialization but its min is {:?}",
                        v.name,
                        v.min
                    );
                }
            }
            if let (Some(min), Some(max)) = (v.min, v.max) {
                let start = values_start(md, &v.name);
                assert!(
                    min <= start && start <= max,
                    "{}: start {start} outside [{min}, {max}]",
                    v.name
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

    /// Legal but absurd inertias warn at initialization, naming the mode
    /// and the step budget; the default car does not.
    #[test]
    fn stiff_parameters_are_warned_at_initialization() {
        let md = CrashPlant::description();
        for (stiff, warned) in [(false, 0), (true, 1)] {
            let mut values = Values::from_start(md);
            if stiff {
                let vr = |name: &str| md.variable(name).unwrap().value_reference;
                values.set_real(vr("m"), 1e5);
                values.set_real(vr("Iyy"), 1e-3);
            }
            let mut log = Keep::default();
            CrashPlant::initialize(&values, 0.0, &mut log).unwrap();
            let w: Vec<_> = log
                .0
                .iter()
                .filter(|(l, s)| *l == LogLevel::Warning && s.contains("internal_step_budget"))
                .collect();
            assert_eq!(w.len(), warned, "stiff {stiff}: {w:?}");
        }
    }

    /// A step budget too small for one communication step is a Discard
    /// at the time reached, naming the budget.
    #[test]
    fn the_step_budget_is_a_parameter() {
        let md = CrashPlant::description();
        let mut values = Values::from_start(md);
        values.set_integer(
            md.variable("internal_step_budget").unwrap().value_reference,
            3,
        );
        let mut m = CrashPlant::initialize(&values, 0.0, &mut NoLog).unwrap();
        match m.do_step(&values, 0.0, 0.1, &mut NoLog) {
            StepOutcome::Discard {
                reached_time,
                reason,
            } => {
                assert!(reached_time > 0.0 && reached_time < 0.1);
                assert!(reason.contains("more than 3 internal steps"), "{reason}");
            }
            other => panic!("{other:?}"),
        }
    }

    /// The outputs every 10 ms of a full frontal crash at 70 km/h and an
    /// offset one at 110 km/h (the offset's yaw, roll and bumper
    /// rotation; an intrusion), each as the Snapshot the writer is given.
    fn crash_snapshots() -> Vec<Snapshot> {
        let md = CrashPlant::description();
        let mut out = Vec::new();
        for (scenario, kmh) in [(0, 70.0), (1, 110.0)] {
            let mut values = Values::from_start(md);
            let v = kmh / 3.6;
            values.set_integer(vr("scenario"), scenario);
            values.set_real(vr("v0"), v);
            values.set_real(vr("d0"), 0.02 * v);
            values.set_real(vr("brake_torque_fR"), 300.0);
            values.set_real(vr("as_force_rL"), 500.0);
            let mut m = CrashPlant::initialize(&values, 0.0, &mut NoLog).unwrap();
            for k in 0..1000 {
                if k % 10 == 0 {
                    out.push(m.snapshot());
                }
                let t = k as f64 * 1e-3;
                assert_eq!(m.do_step(&values, t, 1e-3, &mut NoLog), StepOutcome::Ok);
            }
        }
        out
    }

    /// `write_snapshot` writes what the rows are bound to, in their slots:
    /// over crash states in which every two Real outputs differ at least
    /// once (so a swapped pair would be seen).
    #[test]
    fn the_writer_is_the_rows() {
        let md = CrashPlant::description();
        let outputs: Vec<_> = md
            .variables_of(fmi2_export::description::VarType::Real)
            .filter(|v| v.causality == fmi2_export::description::Causality::Output)
            .collect();
        let mut seen: Vec<Vec<u64>> = vec![Vec::new(); outputs.len()];
        for s in crash_snapshots() {
            assert_eq!(table().check_writer(&s), Vec::<String>::new());
            let mut values = Values::from_start(md);
            table().write_outputs(&s, &mut values);
            for (i, v) in outputs.iter().enumerate() {
                seen[i].push(values.real(v.value_reference).to_bits());
            }
        }
        for i in 0..outputs.len() {
            for j in 0..i {
                assert_ne!(
                    seen[i], seen[j],
                    "{} and {} are equal in every sample",
                    outputs[i].name, outputs[j].name
                );
            }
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
        let it = values.real(vr("impact_time"));
        assert!((it - 1.5).abs() < 1e-6, "impact at {it}");
        assert!((values.real(vr("impact_speed")) - 70.0 / 3.6).abs() < 1e-9);
        assert!(values.real(vr("max_crush")) > 0.5);
        assert!(values.reals.iter().all(|x| x.is_finite()));
        // serde round trip of the whole state (the layer uses bincode)
        let bytes = bincode::serialize(&m).unwrap();
        let m2: CrashPlant = bincode::deserialize(&bytes).unwrap();
        assert_eq!(m2.plant.y, m.plant.y);
        assert_eq!(m2.plant.core.veh, m.plant.core.veh);
        assert_eq!(m2.plant.core.max, m.plant.core.max);
    }
}
