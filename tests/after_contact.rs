//! The parameters declared to act only after contact (`spec::Acts`, listed
//! by `vdcs_crash::models::parameters` and `study --describe-json`) leave
//! the approach untouched: with each one moved, a direct physics run is bit
//! for bit the run with the defaults up to the communication step in which
//! the car first touches the barrier, and the impact time and speed are
//! the same bits. The Python sweeps share one initial-speed solve between
//! points that differ only in such parameters on the strength of this.
//!
//! Both scenarios and both formulations, free rolling and braking (the
//! braked approach pitches the car nose down, which moves where the face
//! meets the barrier).

use fmi2_export::description::{Causality, Value};
use fmi2_export::fmi2::{Model, ModelError, Values};
use vdcs_crash::models::{self, plant};
use vdcs_crash::physics::{Formulation, Inputs, Plant, Scenario, VehicleParams};
use vdcs_crash::spec::Acts;

const H: f64 = 1e-3;

/// The CrashPlant's parameters with `name` set to `x`, through its FMU
/// table (the rail curves' rows are not fields of `VehicleParams`).
fn with_value(name: &str, x: f64) -> Result<VehicleParams, ModelError> {
    let md = plant::CrashPlant::description();
    let var = md
        .variables
        .iter()
        .find(|v| v.name == name && v.causality == Causality::Parameter)
        .unwrap_or_else(|| panic!("no CrashPlant parameter {name}"));
    let mut values = Values::from_start(md);
    match var.start {
        Value::Integer(_) => values.set_integer(var.value_reference, x as i32),
        _ => values.set_real(var.value_reference, x),
    }
    let p = plant::params_from_values(&values)?;
    p.validate()?;
    Ok(p)
}

/// The start value of `name` and a moved value the plant accepts.
fn moved(name: &str) -> VehicleParams {
    let md = plant::CrashPlant::description();
    let var = md.variables.iter().find(|v| v.name == name).unwrap();
    let candidates: Vec<f64> = match var.start {
        Value::Integer(n) => vec![n as f64 + 1.0, n as f64 - 1.0],
        Value::Real(0.0) => vec![1e-3, 1.0],
        Value::Real(x) => vec![1.25 * x, 0.8 * x, 1.05 * x, 0.97 * x],
        ref v => panic!("{name}: unexpected start {v:?}"),
    };
    candidates
        .iter()
        .find_map(|&x| with_value(name, x).ok())
        .unwrap_or_else(|| panic!("{name}: no moved value the plant accepts"))
}

/// Every state up to the step of first contact, and the impact time and
/// speed, as bits.
fn approach(
    mut p: VehicleParams,
    scenario: Scenario,
    formulation: Formulation,
    brake: f64,
) -> Vec<u64> {
    p.scenario = scenario;
    p.formulation = formulation;
    p.v0 = 50.0 / 3.6;
    p.d0 = 2.0;
    let mut plant = Plant::new(p, 0.0).unwrap();
    let inputs = Inputs {
        brake_torque: [brake; 4],
        as_force: [0.0; 4],
    };
    let mut bits = Vec::new();
    for _ in 0..2000 {
        plant.step(inputs, H).unwrap();
        if plant.outputs().contact {
            let m = plant.maxima();
            bits.extend([m.impact_time.to_bits(), m.impact_speed.to_bits()]);
            return bits;
        }
        bits.extend(plant.y.iter().map(|x| x.to_bits()));
    }
    panic!("{scenario:?} {formulation:?}: no contact within 2 s");
}

#[test]
fn after_contact_parameters_leave_the_approach_bit_identical() {
    let names: Vec<String> = models::parameters()
        .into_iter()
        .filter(|p| p.fmu == plant::IDENTIFIER && p.acts == Acts::AfterContact)
        .map(|p| p.name)
        .collect();
    // the rails' curves (2 x 6 stiffnesses, 2 x 5 breakpoints, 2 stage
    // counts) and the spec lines marked after contact
    assert!(names.len() > 24, "{names:?}");
    for scenario in [Scenario::Full, Scenario::Offset] {
        for formulation in [Formulation::Paper, Formulation::RigidBody] {
            for brake in [0.0, 600.0] {
                let base = approach(VehicleParams::default(), scenario, formulation, brake);
                for name in &names {
                    let other = approach(moved(name), scenario, formulation, brake);
                    assert!(
                        other == base,
                        "{name} changes the approach ({scenario:?}, {formulation:?}, brake {brake} N.m)"
                    );
                }
            }
        }
    }
}

/// The check can fail: a parameter of the approach (friction, a geometry
/// length) moves it.
#[test]
fn an_approach_parameter_moves_the_approach() {
    for name in ["mu_o", "lb"] {
        let p = moved(name);
        let base = approach(
            VehicleParams::default(),
            Scenario::Full,
            Formulation::Paper,
            600.0,
        );
        assert!(
            approach(p, Scenario::Full, Formulation::Paper, 600.0) != base,
            "{name}"
        );
    }
}

/// Through the C ABI (the packed CrashPlant.fmu): a rail parameter set
/// between steps before the contact is taken at the next fmi2DoStep (the
/// crush differs from the default run's), the same value set again after
/// the contact changes nothing, and another value set after it fails that
/// fmi2DoStep with the reason in the log; the outputs of before that step
/// stay readable.
#[test]
fn a_tunable_set_reaches_the_plant_at_the_next_step_and_is_refused_after_contact() {
    use fmi2_master::fmu::{Fmu, Slave};
    let fmu = Fmu::load(&vdcs_test_fmus::project_fmus().join("CrashPlant.fmu")).unwrap();
    let run = |k1: Option<f64>| {
        let mut s = Slave::instantiate(&fmu, "plant", true).unwrap();
        s.set_by_name("d0", 0.05).unwrap();
        s.setup_experiment(0.0, None).unwrap();
        s.enter_initialization_mode().unwrap();
        s.exit_initialization_mode().unwrap();
        s.do_step(0.0, H).unwrap();
        if let Some(k1) = k1 {
            s.set_by_name("rail_upper_k1", k1).unwrap();
        }
        let mut t = H;
        while s.get_by_name("impact_time").unwrap() < 0.0 {
            s.do_step(t, H).unwrap();
            t += H;
        }
        for _ in 0..20 {
            s.do_step(t, H).unwrap();
            t += H;
        }
        (s, t)
    };
    let (default, _) = run(None);
    let k1 = default.get_by_name("rail_upper_k1").unwrap();
    let (mut s, t) = run(Some(0.5 * k1));
    assert_ne!(
        s.get_by_name("front_crush").unwrap().to_bits(),
        default.get_by_name("front_crush").unwrap().to_bits(),
        "the set before contact did not reach the plant"
    );
    s.set_by_name("rail_upper_k1", 0.5 * k1).unwrap();
    s.do_step(t, H).unwrap();
    s.set_by_name("rail_upper_k1", k1).unwrap();
    let crush = s.get_by_name("front_crush").unwrap();
    let e = s.do_step(t + H, H).unwrap_err().to_string();
    let logged: Vec<String> = s.messages().into_iter().map(|m| m.message).collect();
    assert!(
        logged.iter().any(|m| m.contains("after the first contact")),
        "{e}: {logged:?}"
    );
    // The refused step published nothing: the last outputs stay readable.
    assert_eq!(
        s.get_by_name("front_crush").unwrap().to_bits(),
        crush.to_bits()
    );
}
