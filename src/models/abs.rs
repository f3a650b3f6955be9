//! The `AbsController` FMU: the ABS of `control::abs` behind FMI variables.
//!
//! Inputs are only what an ABS ECU measures (wheel speeds, a vehicle speed
//! reference, an enable line); outputs are the four brake torques plus the
//! slip estimates and phases for diagnosis. Signal names follow
//! docs/interfaces.md, the parameters docs/controllers.md.

use crate::control::abs::{Abs, AbsInputs, AbsParams, Phase};
use crate::control::CORNERS;
use crate::description::{DefaultExperiment, ModelDescription, Unit, Variable};
use crate::fmi2::{Log, LogLevel, Model, StepOutcome, Values};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// Value references (dense per type).
mod vr {
    // Real parameters.
    pub const SLIP_LOW: u32 = 0;
    pub const SLIP_HIGH: u32 = 1;
    pub const WHEEL_RADIUS: u32 = 2;
    pub const MAX_TORQUE_FRONT: u32 = 3;
    pub const MAX_TORQUE_REAR: u32 = 4;
    pub const TORQUE_TIME_CONSTANT: u32 = 5;
    pub const SLIP_LEAD_TIME: u32 = 6;
    pub const ACTIVATION_TIME: u32 = 7;
    pub const MIN_SPEED: u32 = 8;
    pub const STANDSTILL_TORQUE: u32 = 9;
    // Real inputs.
    pub const VEHICLE_SPEED: u32 = 10;
    pub const WHEEL_SPEED: u32 = 11; // .. 14
                                     // Real outputs.
    pub const BRAKE_TORQUE: u32 = 15; // .. 18
    pub const SLIP: u32 = 19; // .. 22
                              // Real parameters added later (appended).
    pub const SAMPLE_PERIOD: u32 = 23;
    pub const COMPUTATION_DELAY: u32 = 24;
    // Integer outputs.
    pub const PHASE: u32 = 0; // .. 3
                              // Booleans.
    pub const ENABLE: u32 = 0;
    pub const ACTIVE: u32 = 1;
}

/// The FMU's state: the controller (parameters included).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct AbsController {
    abs: Abs,
}

fn build_description() -> ModelDescription {
    let d = AbsParams::default();
    let mut v = vec![
        Variable::parameter("slip_low", vr::SLIP_LOW, d.slip_low, "1", "Lower edge of the desired slip band: below it the brake torque builds up")
            .range(0.0, 1.0),
        Variable::parameter("slip_high", vr::SLIP_HIGH, d.slip_high, "1", "Upper edge of the desired slip band: above it the brake torque is released")
            .range(0.0, 1.0),
        Variable::parameter("wheel_radius", vr::WHEEL_RADIUS, d.wheel_radius, "m", "Rolling radius used to estimate the slip from the wheel spin").min(0.0),
        Variable::parameter("max_torque_front", vr::MAX_TORQUE_FRONT, d.max_torque_front, "N.m", "Maximum brake torque of one front wheel").min(0.0),
        Variable::parameter("max_torque_rear", vr::MAX_TORQUE_REAR, d.max_torque_rear, "N.m", "Maximum brake torque of one rear wheel").min(0.0),
        Variable::parameter(
            "torque_time_constant",
            vr::TORQUE_TIME_CONSTANT,
            d.torque_time_constant,
            "s",
            "Time constant of the brake's first-order lag (0 = ideal brake)",
        )
        .min(0.0),
        Variable::parameter(
            "slip_lead_time",
            vr::SLIP_LEAD_TIME,
            d.slip_lead_time,
            "s",
            "Look-ahead of the slip prediction the switching acts on (0 = switch on the measured slip)",
        )
        .min(0.0),
        Variable::parameter(
            "activation_time",
            vr::ACTIVATION_TIME,
            d.activation_time,
            "s",
            "Time from which the ABS brakes (t = 0 is the VDCS trigger, 1.5 s before the nominal impact)",
        ),
        Variable::parameter(
            "min_speed",
            vr::MIN_SPEED,
            d.min_speed,
            "m/s",
            "Below this |vehicle_speed| the slip is not controlled and standstill_torque is held (left again above 1.5 x min_speed)",
        )
        .min(0.0),
        Variable::parameter(
            "standstill_torque",
            vr::STANDSTILL_TORQUE,
            d.standstill_torque,
            "N.m",
            "Brake torque per wheel held near standstill (clipped to the axle maximum)",
        )
        .min(0.0),
        Variable::parameter(
            "sample_period",
            vr::SAMPLE_PERIOD,
            d.sample_period,
            "s",
            "The ECU's sampling period, independent of the communication step: a step of any length runs the samples that fall inside it (inputs held over the step)",
        )
        .min(0.0),
        Variable::parameter(
            "computation_delay",
            vr::COMPUTATION_DELAY,
            d.computation_delay,
            "s",
            "From a sample to its command reaching the brakes (0 .. sample_period)",
        )
        .min(0.0),
        Variable::input(
            "vehicle_speed",
            vr::VEHICLE_SPEED,
            0.0,
            "m/s",
            "Vehicle speed reference, forward positive (negative when the car rebounds)",
        ),
    ];
    for (k, c) in CORNERS.iter().enumerate() {
        v.push(Variable::input(
            &format!("wheel_speed_{c}"),
            vr::WHEEL_SPEED + k as u32,
            0.0,
            "rad/s",
            &format!("Wheel spin of corner {c}, positive when rolling forward"),
        ));
    }
    for (k, c) in CORNERS.iter().enumerate() {
        v.push(Variable::output(
            &format!("brake_torque_{c}"),
            vr::BRAKE_TORQUE + k as u32,
            "N.m",
            &format!(
                "Brake torque magnitude at corner {c} (>= 0, applied against the wheel's spin)"
            ),
        ));
    }
    for (k, c) in CORNERS.iter().enumerate() {
        v.push(Variable::output(
            &format!("slip_{c}"),
            vr::SLIP + k as u32,
            "1",
            &format!("Estimated longitudinal slip (v - omega rw) / v of corner {c} (0 when not estimated)"),
        ));
    }
    for (k, c) in CORNERS.iter().enumerate() {
        v.push(Variable::integer_output(
            &format!("abs_phase_{c}"),
            vr::PHASE + k as u32,
            &format!(
                "ABS phase of corner {c}: 0 off, 1 apply, 2 hold, 3 release, 4 standstill hold"
            ),
        ));
    }
    v.push(Variable::boolean_input(
        "enable",
        vr::ENABLE,
        true,
        "ABS enabled (and activation_time reached): brakes are controlled; false releases them",
    ));
    v.push(Variable::boolean_output(
        "abs_active",
        vr::ACTIVE,
        "The ABS is enabled and past activation_time",
    ));
    ModelDescription {
        model_name: "AbsController".into(),
        model_identifier: "AbsController".into(),
        description: "Anti-lock braking controller: bang-bang wheel slip control in a slip band with a lagged brake actuator"
            .into(),
        author: "vdcs_crash contributors".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        generation_tool: concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")).into(),
        variables: v,
        units: vec![
            Unit::new("1", 0, 0, 0, 0),
            Unit::new("m", 0, 1, 0, 0),
            Unit::new("s", 0, 0, 1, 0),
            Unit::new("m/s", 0, 1, -1, 0).with_display("km/h", 3.6),
            Unit::new("rad/s", 0, 0, -1, 1).with_display("rpm", 60.0 / (2.0 * std::f64::consts::PI)),
            Unit::new("N.m", 1, 2, -2, 0),
        ],
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 3.0, tolerance: 1e-6, step_size: 1e-3 },
        log_categories: vec![
            ("logEvents".into(), "Activation, deactivation and standstill transitions".into()),
            ("logStatusError".into(), "Rejected parameters".into()),
        ],
        documentation_html: "<p>ABS slip controller of the vdcs_crash crate. Connect <code>vehicle_speed</code> and \
             <code>wheel_speed_*</code> from the plant, <code>brake_torque_*</code> to it. See docs/controllers.md \
             and docs/interfaces.md in the source repository.</p>"
            .into(),
    }
}

fn params(values: &Values) -> AbsParams {
    AbsParams {
        slip_low: values.real(vr::SLIP_LOW),
        slip_high: values.real(vr::SLIP_HIGH),
        wheel_radius: values.real(vr::WHEEL_RADIUS),
        max_torque_front: values.real(vr::MAX_TORQUE_FRONT),
        max_torque_rear: values.real(vr::MAX_TORQUE_REAR),
        torque_time_constant: values.real(vr::TORQUE_TIME_CONSTANT),
        slip_lead_time: values.real(vr::SLIP_LEAD_TIME),
        activation_time: values.real(vr::ACTIVATION_TIME),
        min_speed: values.real(vr::MIN_SPEED),
        standstill_torque: values.real(vr::STANDSTILL_TORQUE),
        sample_period: values.real(vr::SAMPLE_PERIOD),
        computation_delay: values.real(vr::COMPUTATION_DELAY),
    }
}

fn inputs(values: &Values) -> AbsInputs {
    AbsInputs {
        vehicle_speed: values.real(vr::VEHICLE_SPEED),
        wheel_speed: std::array::from_fn(|k| values.real(vr::WHEEL_SPEED + k as u32)),
        enable: values.boolean(vr::ENABLE),
    }
}

impl Model for AbsController {
    fn description() -> &'static ModelDescription {
        static MD: OnceLock<ModelDescription> = OnceLock::new();
        MD.get_or_init(build_description)
    }

    fn initialize(values: &Values, _start_time: f64, _log: &mut dyn Log) -> Result<Self, String> {
        Ok(AbsController {
            abs: Abs::new(params(values))?,
        })
    }

    fn write_outputs(&self, values: &mut Values) {
        for (k, w) in self.abs.wheels.iter().enumerate() {
            values.set_real(vr::BRAKE_TORQUE + k as u32, w.output);
            values.set_real(vr::SLIP + k as u32, w.slip);
            values.set_integer(vr::PHASE + k as u32, w.phase.code());
        }
        values.set_boolean(vr::ACTIVE, self.abs.wheels[0].phase != Phase::Off);
    }

    fn do_step(&mut self, values: &Values, time: f64, h: f64, log: &mut dyn Log) -> StepOutcome {
        if !(h.is_finite() && h >= 0.0) {
            return StepOutcome::Error(format!("invalid communication step {h}"));
        }
        if let Err(e) = self.abs.schedule.check_step(h) {
            return StepOutcome::Error(e);
        }
        let was_active = self.abs.wheels[0].phase != Phase::Off;
        let was_standstill = self.abs.standstill;
        self.abs.step(time, h, &inputs(values));
        let active = self.abs.wheels[0].phase != Phase::Off;
        if active != was_active {
            let what = if active { "ABS active" } else { "ABS off" };
            log.log(
                LogLevel::Info,
                "logEvents",
                &format!("t = {time:.4} s: {what}"),
            );
        }
        if active && self.abs.standstill != was_standstill {
            let what = if self.abs.standstill {
                "standstill hold"
            } else {
                "slip control resumed"
            };
            log.log(
                LogLevel::Info,
                "logEvents",
                &format!("t = {time:.4} s: {what}"),
            );
        }
        StepOutcome::Ok
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::description::Causality;
    use crate::fmi2::NoLog;

    fn find(name: &str) -> &'static Variable {
        AbsController::description()
            .variable(name)
            .unwrap_or_else(|| panic!("{name}"))
    }

    #[test]
    fn description_follows_the_standard_and_project_rules() {
        // Dense value references, unique names, units declared, every
        // variable described, display units of their unit, ...: the same
        // validator the packager's test runs on every model.
        assert_eq!(
            crate::description::validate::validate(AbsController::description()),
            Vec::<String>::new()
        );
    }

    #[test]
    fn interface_names_of_docs_interfaces_md() {
        assert_eq!(find("vehicle_speed").causality, Causality::Input);
        for c in CORNERS {
            assert_eq!(
                find(&format!("wheel_speed_{c}")).causality,
                Causality::Input
            );
            assert_eq!(
                find(&format!("brake_torque_{c}")).causality,
                Causality::Output
            );
        }
    }

    #[test]
    fn steps_through_the_values_table() {
        let md = AbsController::description();
        let mut values = Values::from_start(md);
        let mut m = AbsController::initialize(&values, 0.0, &mut NoLog).unwrap();
        values.set_real(vr::VEHICLE_SPEED, 20.0);
        for k in 0..4 {
            values.set_real(vr::WHEEL_SPEED + k, 20.0 / 0.3);
        }
        assert_eq!(m.do_step(&values, 0.0, 1e-3, &mut NoLog), StepOutcome::Ok);
        m.write_outputs(&mut values);
        assert!(values.boolean(vr::ACTIVE));
        assert_eq!(values.integer(vr::PHASE), Phase::Apply.code());
        let t = values.real(find("brake_torque_fR").value_reference);
        assert!(t > 0.0 && t < AbsParams::default().max_torque_front);
        // The state survives a bincode round trip (the layer's
        // serialization).
        let bytes = bincode::serialize(&m).unwrap();
        let back: AbsController = bincode::deserialize(&bytes).unwrap();
        assert_eq!(back.abs, m.abs);
    }

    #[test]
    fn rejects_bad_parameters_at_initialization() {
        let md = AbsController::description();
        let mut values = Values::from_start(md);
        values.set_real(vr::SLIP_LOW, 0.4);
        assert!(AbsController::initialize(&values, 0.0, &mut NoLog).is_err());
    }
}
