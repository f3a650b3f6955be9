//! The `AbsController` FMU: the ABS of `control::abs` behind FMI variables.
//!
//! Inputs are only what an ABS ECU measures (wheel speeds, a vehicle speed
//! reference, an enable line); outputs are the four brake torques plus the
//! slip estimates and phases for diagnosis. Signal names follow
//! docs/interfaces.md, the parameters docs/controllers.md.

use super::SpecRows;
use crate::control::abs::{Abs, AbsInputs, AbsParams, Phase, SPECS};
use fmi2_export::description::{units, DefaultExperiment, ModelDescription};
use fmi2_export::fmi2::{Log, LogLevel, Model, ModelError, StepOutcome, Table, Values, XmlOrder};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// The FMU's state: the controller (parameters included).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct AbsController {
    abs: Abs,
}

type Row = fmi2_export::fmi2::Row<AbsParams, AbsInputs, Abs>;

/// Every variable of the FMU, in value-reference order within each type
/// (append only: see docs/fmi-layer.md). The XML lists parameters, inputs,
/// then outputs.
fn rows() -> Vec<Row> {
    let mut specs = SpecRows::new(SPECS);
    let mut v = specs.through("standstill_torque");
    v.push(Row::input(
        "vehicle_speed",
        "m/s",
        "Vehicle speed reference, forward positive (negative when the car rebounds)",
        |u| &mut u.vehicle_speed,
    ));
    v.extend(super::per_corner(|k, c| {
        Row::input(
            format!("wheel_speed_{c}"),
            "rad/s",
            format!("Wheel spin of corner {c}, positive when rolling forward"),
            move |u| &mut u.wheel_speed[k],
        )
    }));
    v.extend(super::per_corner(|k, c| {
        Row::output(
            format!("brake_torque_{c}"),
            "N.m",
            format!(
                "Brake torque magnitude at corner {c} (>= 0, applied against the wheel's spin)"
            ),
            move |a| a.wheels[k].output,
        )
    }));
    v.extend(super::per_corner(|k, c| {
        Row::output(
            format!("slip_{c}"),
            "1",
            format!("Estimated longitudinal slip (v - omega rw) / v of corner {c} (0 when not estimated)"),
            move |a| a.wheels[k].slip,
        )
    }));
    // Real parameters appended later, listed with the others in the XML.
    v.extend(specs.through("computation_delay"));
    v.extend(super::per_corner(|k, c| {
        Row::integer_output(
            format!("abs_phase_{c}"),
            format!(
                "ABS phase of corner {c}: 0 off, 1 apply, 2 hold, 3 release, 4 standstill hold"
            ),
            move |a| a.wheels[k].phase.code(),
        )
    }));
    v.extend([
        Row::boolean_input(
            "enable",
            true,
            "ABS enabled (and activation_time reached): brakes are controlled; false releases them",
            |u| &mut u.enable,
        ),
        Row::boolean_output(
            "abs_active",
            "The ABS is enabled and past activation_time",
            |a| a.wheels[0].phase != Phase::Off,
        ),
    ]);
    // Parameters declared after these (new lines at the end of `SPECS`).
    v.extend(specs.rest());
    v
}

const UNITS: [&str; 6] = ["1", "m", "s", "m/s", "rad/s", "N.m"];
const DISPLAY_UNITS: [&str; 2] = ["km/h", "rpm"];

fn table() -> &'static Table<AbsParams, AbsInputs, Abs> {
    static T: OnceLock<Table<AbsParams, AbsInputs, Abs>> = OnceLock::new();
    T.get_or_init(|| Table::new(XmlOrder::ByCausality, rows()))
}

fn build_description() -> ModelDescription {
    ModelDescription {
        model_name: "AbsController".into(),
        model_identifier: "AbsController".into(),
        description: "Anti-lock braking controller: bang-bang wheel slip control in a slip band with a lagged brake actuator"
            .into(),
        author: "vdcs_crash contributors".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        generation_tool: concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")).into(),
        variables: table().variables(),
        units: units::pick(&UNITS, &DISPLAY_UNITS),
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

impl Model for AbsController {
    fn description() -> &'static ModelDescription {
        static MD: OnceLock<ModelDescription> = OnceLock::new();
        MD.get_or_init(build_description)
    }

    fn initialize(
        values: &Values,
        _start_time: f64,
        _log: &mut dyn Log,
    ) -> Result<Self, ModelError> {
        Ok(AbsController {
            abs: Abs::new(table().params(values, AbsParams::default())?)?,
        })
    }

    fn write_outputs(&self, values: &mut Values) {
        table().write_outputs(&self.abs, values);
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
        self.abs
            .step(time, h, &table().inputs(values, AbsInputs::default()));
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
    use crate::control::CORNERS;
    use fmi2_export::description::{Causality, Variable};
    use fmi2_export::fmi2::NoLog;

    fn vr(name: &str) -> u32 {
        table().vr(name).unwrap_or_else(|| panic!("{name}"))
    }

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
            fmi2_export::description::validate::validate(AbsController::description()),
            Vec::<String>::new()
        );
        assert_eq!(table().problems(), Vec::<String>::new());
        assert_eq!(units::unknown(&UNITS, &DISPLAY_UNITS), Vec::<String>::new());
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
        values.set_real(vr("vehicle_speed"), 20.0);
        for c in CORNERS {
            values.set_real(vr(&format!("wheel_speed_{c}")), 20.0 / 0.3);
        }
        assert_eq!(m.do_step(&values, 0.0, 1e-3, &mut NoLog), StepOutcome::Ok);
        m.write_outputs(&mut values);
        assert!(values.boolean(vr("abs_active")));
        assert_eq!(values.integer(vr("abs_phase_fR")), Phase::Apply.code());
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
        values.set_real(vr("slip_low"), 0.4);
        assert!(AbsController::initialize(&values, 0.0, &mut NoLog).is_err());
    }
}
