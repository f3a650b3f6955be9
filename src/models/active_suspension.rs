//! The `ActiveSuspension` FMU: the fuzzy active suspension of
//! `control::active_suspension` behind FMI variables.
//!
//! One FMU for both VDCS cases, selected by the Integer parameter `mode`
//! (0 passive, 1 anti-pitch, 2 under-pitch): the two cases are the same fuzzy
//! engine with the same inputs, outputs, limits and actuator; they differ only
//! in the pitch target. A study sweeps the mode like any other design
//! parameter, and a second FMU would duplicate the interface and the
//! engine's 25 rule parameters for no gain.

use super::SpecRows;
use crate::control::active_suspension::{
    AsInputs, AsParams, Mode, PitchController, SET_NAMES, SPECS,
};
use fmi2_export::description::{units, DefaultExperiment, ModelDescription};
use fmi2_export::fmi2::{Log, LogLevel, Model, ModelError, StepOutcome, Table, Values, XmlOrder};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// The FMU's state.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ActiveSuspension {
    ctrl: PitchController,
    /// `impact_speed` = 0: schedule the under-pitch target on the measured
    /// speed instead (ratcheted, see `do_step`).
    measured_schedule: bool,
}

/// What the FMU reads at a step: the controller's measurements, and the
/// speed the under-pitch schedule runs on when no impact speed is set.
#[derive(Debug, Clone, Copy, Default)]
struct FmuInputs {
    ctrl: AsInputs,
    vehicle_speed: f64,
}

type Row = fmi2_export::fmi2::Row<AsParams, FmuInputs, PitchController>;

/// The parameters of the actuators and the fuzzy engine, the first in
/// value-reference order.
fn engine_rows(specs: &mut SpecRows<AsParams>) -> Vec<Row> {
    specs.through("pitch_rate_range")
}

/// The under-pitch target schedule and the expected impact speed.
fn schedule_rows(specs: &mut SpecRows<AsParams>) -> Vec<Row> {
    specs.through("impact_speed")
}

/// Inputs and outputs.
fn signal_rows() -> Vec<Row> {
    let mut v = vec![
        Row::input("pitch", "rad", "Body pitch, positive nose down", |u| {
            &mut u.ctrl.pitch
        })
        .display_unit("deg"),
        Row::input("pitch_rate", "rad/s", "Body pitch rate", |u| {
            &mut u.ctrl.pitch_rate
        })
        .display_unit("deg/s"),
    ];
    v.extend(super::per_corner(|k, c| {
        Row::input(
            format!("susp_defl_{c}"),
            "m",
            format!("Suspension deflection of corner {c} from static equilibrium, positive = compressed"),
            move |u| &mut u.ctrl.susp_defl[k],
        )
    }));
    v.push(Row::input(
        "vehicle_speed",
        "m/s",
        "Vehicle speed, forward positive; used only when impact_speed = 0",
        |u| &mut u.vehicle_speed,
    ));
    v.extend(super::per_corner(|k, c| {
        Row::output(
            format!("as_force_{c}"),
            "N",
            format!("Active suspension force at corner {c}, positive pushes the body up (and the wheel down)"),
            move |a| a.forces()[k],
        )
    }));
    v.extend([
        Row::output(
            "pitch_target",
            "rad",
            "Pitch target in use (0 in anti-pitch and passive modes)",
            |a| a.target_in_use,
        )
        .display_unit("deg"),
        Row::output(
            "pitch_moment_demand",
            "1",
            "Fuzzy output: nose-up pitch moment demand as a fraction of full authority (-1 .. 1)",
            |a| a.demand,
        ),
    ]);
    v
}

/// Real parameters appended after the outputs (value references are
/// append-only); `xml_after` lists them with the parameters they belong
/// with.
fn appended_rows(specs: &mut SpecRows<AsParams>) -> Vec<Row> {
    specs.through("approach_time_max")
}

/// The Integer and Boolean variables: the mode, the fuzzy rule base
/// (row-major: error set, rate set), the crash-window modes, the enable.
fn discrete_rows(specs: &mut SpecRows<AsParams>) -> Vec<Row> {
    let mut v = vec![Row::integer_param_via(
        "mode",
        "0 passive (no force), 1 anti-pitch (keep level), 2 under-pitch (nose-up target)",
        |p| p.mode.code(),
        |p, code| Mode::from_code(code).map(|m| p.mode = m),
    )
    .range(0.0, 2.0)];
    for (i, e) in SET_NAMES.iter().enumerate() {
        for (j, r) in SET_NAMES.iter().enumerate() {
            v.push(
                Row::integer_param(
                    format!("rule_e{e}_r{r}"),
                    format!("Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is {e} and pitch rate is {r}"),
                    move |p| &mut p.rules[i][j],
                )
                .range(-2.0, 2.0),
            );
        }
    }
    v.extend([
        // Appended after the rules.
        specs.one("crash_modes"),
        Row::boolean_input(
            "enable",
            true,
            "Active suspension enabled (and activation_time reached); false gives zero force",
            |u| &mut u.ctrl.enable,
        ),
    ]);
    v
}

/// Every variable of the FMU, in value-reference order within each type
/// (append only: see docs/fmi-layer.md).
fn rows() -> Vec<Row> {
    let mut specs = SpecRows::new(SPECS);
    let mut v = engine_rows(&mut specs);
    v.extend(schedule_rows(&mut specs));
    v.extend(signal_rows());
    v.extend(appended_rows(&mut specs));
    v.extend(discrete_rows(&mut specs));
    // Parameters declared after these (new lines at the end of `SPECS`).
    v.extend(specs.rest());
    v
}

const UNITS: [&str; 9] = ["1", "m", "s", "N", "m/s", "rad", "rad/s", "rad.s/m", "s2/m"];
const DISPLAY_UNITS: [&str; 3] = ["km/h", "deg", "deg/s"];

fn table() -> &'static Table<AsParams, FmuInputs, PitchController> {
    static T: OnceLock<Table<AsParams, FmuInputs, PitchController>> = OnceLock::new();
    T.get_or_init(|| Table::new(XmlOrder::ByCausality, rows()))
}

fn build_description() -> ModelDescription {
    ModelDescription {
        model_name: "ActiveSuspension".into(),
        model_identifier: "ActiveSuspension".into(),
        description: "Fuzzy (Mamdani) active suspension: anti-pitch (mode 1) or under-pitch (mode 2) pitch control with force, travel and response-time limits".into(),
        author: "vdcs_crash contributors".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        generation_tool: concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")).into(),
        variables: table().variables(),
        units: units::pick(&UNITS, &DISPLAY_UNITS),
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 3.0, tolerance: 1e-6, step_size: 1e-3 },
        log_categories: vec![
            ("logEvents".into(), "Activation and target changes".into()),
            ("logStatusError".into(), "Rejected parameters".into()),
        ],
        documentation_html: "<p>Fuzzy active suspension of the vdcs_crash crate. Connect <code>pitch</code>, \
             <code>pitch_rate</code> and <code>susp_defl_*</code> from the plant, <code>as_force_*</code> to it; set \
             <code>mode</code> (1 anti-pitch, 2 under-pitch) and, for under-pitch, <code>impact_speed</code>. See \
             docs/controllers.md and docs/interfaces.md in the source repository.</p>"
            .into(),
    }
}

impl ActiveSuspension {
    /// What the instance will do, logged at initialization as the plant logs
    /// its scenario and v0: the mode, what the schedule runs on, the target.
    fn setup_message(&self) -> String {
        let p = &self.ctrl.params;
        let speed = if self.measured_schedule {
            "impact_speed = 0: scheduled on the measured vehicle_speed".to_string()
        } else {
            format!(
                "impact_speed = {} m/s ({:.1} km/h)",
                p.impact_speed,
                p.impact_speed * 3.6
            )
        };
        match p.mode {
            Mode::Passive => "initialized: mode 0 passive (no force)".to_string(),
            Mode::AntiPitch => format!(
                "initialized: mode 1 anti-pitch, target 0 deg, pitch error range {:.3} deg ({speed})",
                p.error_range().to_degrees()
            ),
            Mode::UnderPitch if self.measured_schedule => format!(
                "initialized: mode 2 under-pitch, target {:.3} deg at rest, made more nose-up as the measured speed requires ({speed}; set impact_speed to the expected impact speed for the paper's schedule)",
                self.ctrl.target.to_degrees()
            ),
            Mode::UnderPitch => format!(
                "initialized: mode 2 under-pitch, target {:.3} deg ({speed})",
                self.ctrl.target.to_degrees()
            ),
        }
    }
}

impl Model for ActiveSuspension {
    fn description() -> &'static ModelDescription {
        static MD: OnceLock<ModelDescription> = OnceLock::new();
        MD.get_or_init(build_description)
    }

    fn initialize(
        values: &Values,
        _start_time: f64,
        log: &mut dyn Log,
    ) -> Result<Self, ModelError> {
        let p = table().params(values, AsParams::default())?;
        let measured_schedule = p.impact_speed == 0.0;
        let m = ActiveSuspension {
            ctrl: PitchController::new(p)?,
            measured_schedule,
        };
        log.log(LogLevel::Info, "logEvents", &m.setup_message());
        Ok(m)
    }

    fn write_outputs(&self, values: &mut Values) {
        table().write_outputs(&self.ctrl, values);
    }

    fn do_step(&mut self, values: &Values, time: f64, h: f64, log: &mut dyn Log) -> StepOutcome {
        if !(h.is_finite() && h >= 0.0) {
            return StepOutcome::Error(format!("invalid communication step {h}"));
        }
        if let Err(e) = self.ctrl.schedule.check_step(h) {
            return StepOutcome::Error(e);
        }
        let u = table().inputs(values, FmuInputs::default());
        if self.measured_schedule && self.ctrl.params.mode == Mode::UnderPitch {
            // Without a known impact speed the measured speed stands in for
            // it. The target only ever becomes more nose-up: the speed
            // collapses in the crash, and the target must be held through it.
            let v = u.vehicle_speed;
            if v.is_finite() {
                let t = AsParams {
                    impact_speed: v.abs(),
                    ..self.ctrl.params
                }
                .target();
                if t < self.ctrl.target {
                    self.ctrl.target = t;
                }
                // The approach phase's length too, from the fastest speed
                // measured (ratcheted the same way).
                let fastest = &mut self.ctrl.params.impact_speed;
                *fastest = fastest.max(v.abs());
            }
        }
        let was = self.ctrl.demand != 0.0;
        self.ctrl.step(time, h, &u.ctrl);
        if !was && self.ctrl.demand != 0.0 {
            let msg = format!(
                "t = {time:.4} s: acting, pitch target {:.3} deg",
                self.ctrl.target.to_degrees()
            );
            log.log(LogLevel::Info, "logEvents", &msg);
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
        ActiveSuspension::description()
            .variable(name)
            .unwrap_or_else(|| panic!("{name}"))
    }

    #[test]
    fn description_follows_the_standard_and_project_rules() {
        // Dense value references, unique names, units declared, every
        // variable described, display units of their unit, ...: the same
        // validator the packager's test runs on every model.
        assert_eq!(
            fmi2_export::description::validate::validate(ActiveSuspension::description()),
            Vec::<String>::new()
        );
        assert_eq!(table().problems(), Vec::<String>::new());
        assert_eq!(units::unknown(&UNITS, &DISPLAY_UNITS), Vec::<String>::new());
    }

    #[test]
    fn interface_names_of_docs_interfaces_md() {
        for n in ["pitch", "pitch_rate", "vehicle_speed"] {
            assert_eq!(find(n).causality, Causality::Input);
        }
        for c in CORNERS {
            assert_eq!(find(&format!("susp_defl_{c}")).causality, Causality::Input);
            assert_eq!(find(&format!("as_force_{c}")).causality, Causality::Output);
        }
        // The rule parameters start from the documented default table.
        assert_eq!(
            find("rule_ePB_rNB").start,
            fmi2_export::description::Value::Integer(0)
        );
        assert_eq!(
            find("rule_ePB_rPB").start,
            fmi2_export::description::Value::Integer(2)
        );
    }

    fn run(values: &Values, pitch: f64, steps: usize) -> (ActiveSuspension, Values) {
        let mut values = values.clone();
        let mut m = ActiveSuspension::initialize(&values, 0.0, &mut NoLog).unwrap();
        values.set_real(vr("pitch"), pitch);
        for i in 0..steps {
            assert_eq!(
                m.do_step(&values, i as f64 * 1e-3, 1e-3, &mut NoLog),
                StepOutcome::Ok
            );
            m.write_outputs(&mut values);
        }
        (m, values)
    }

    #[test]
    fn crash_window_and_error_range_parameters_reach_the_controller() {
        let md = ActiveSuspension::description();
        let mut values = Values::from_start(md);
        values.set_integer(vr("mode"), 1);
        values.set_real(vr("impact_speed"), 25.0 / 3.6);
        values.set_real(vr("error_range_slope"), 0.0);
        let m = ActiveSuspension::initialize(&values, 0.0, &mut NoLog).unwrap();
        assert_eq!(m.ctrl.params.error_range(), m.ctrl.params.pitch_error_range);
        // Level and still at the expected impact: full nose-up by default,
        // nothing with the window switched off.
        let at_impact = |modes: i32| {
            let mut v = values.clone();
            v.set_integer(vr("crash_modes"), modes);
            let mut m = ActiveSuspension::initialize(&v, 0.0, &mut NoLog).unwrap();
            let t = v.real(vr("impact_time"));
            assert_eq!(m.do_step(&v, t, 1e-3, &mut NoLog), StepOutcome::Ok);
            m.write_outputs(&mut v);
            v.real(vr("pitch_moment_demand"))
        };
        assert_eq!(at_impact(1), 1.0);
        assert!(at_impact(0).abs() < 1e-9);
        values.set_integer(vr("crash_modes"), 5);
        assert!(ActiveSuspension::initialize(&values, 0.0, &mut NoLog).is_err());
    }

    #[test]
    fn mode_selects_the_case() {
        let md = ActiveSuspension::description();
        let mut values = Values::from_start(md);
        // Anti-pitch, level: nothing to do.
        values.set_integer(vr("mode"), 1);
        let (_, out) = run(&values, 0.0, 200);
        assert!(out.real(vr("as_force_fR")).abs() < 1.0);
        assert_eq!(out.real(vr("pitch_target")), 0.0);
        // Under-pitch at a known 55 km/h, level: nose-up couple (front up,
        // rear down).
        values.set_integer(vr("mode"), 2);
        values.set_real(vr("impact_speed"), 55.0 / 3.6);
        let (_, out) = run(&values, 0.0, 200);
        assert!(out.real(vr("pitch_target")) < 0.0);
        assert!(out.real(vr("as_force_fR")) > 0.0 && out.real(vr("as_force_rL")) < 0.0);
        // Passive.
        values.set_integer(vr("mode"), 0);
        let (_, out) = run(&values, 0.05, 200);
        assert_eq!(out.real(vr("as_force_fR")), 0.0);
        // Bad mode and bad rule are rejected at initialization.
        values.set_integer(vr("mode"), 3);
        assert!(ActiveSuspension::initialize(&values, 0.0, &mut NoLog).is_err());
        values.set_integer(vr("mode"), 1);
        values.set_integer(vr("rule_eNS_rZE"), 3);
        assert!(ActiveSuspension::initialize(&values, 0.0, &mut NoLog).is_err());
    }

    #[derive(Default)]
    struct Keep(Vec<String>);
    impl Log for Keep {
        fn log(&mut self, _l: LogLevel, _c: &str, m: &str) {
            self.0.push(m.to_string());
        }
    }

    #[test]
    fn initialization_says_mode_schedule_and_target() {
        let md = ActiveSuspension::description();
        let mut values = Values::from_start(md);
        assert_eq!(values.real(vr("impact_speed")), 0.0);
        values.set_integer(vr("mode"), 2);
        let mut log = Keep::default();
        ActiveSuspension::initialize(&values, 0.0, &mut log).unwrap();
        let at_rest = AsParams {
            mode: Mode::UnderPitch,
            impact_speed: 0.0,
            ..AsParams::default()
        }
        .target();
        assert_eq!(log.0.len(), 1);
        assert!(log.0[0].contains("mode 2 under-pitch"), "{}", log.0[0]);
        assert!(log.0[0].contains("measured vehicle_speed"), "{}", log.0[0]);
        assert!(log.0[0].contains(&format!("{:.3} deg", at_rest.to_degrees())));
        values.set_real(vr("impact_speed"), 70.0 / 3.6);
        let mut log = Keep::default();
        let m = ActiveSuspension::initialize(&values, 0.0, &mut log).unwrap();
        assert!(log.0[0].contains("70.0 km/h"), "{}", log.0[0]);
        assert!(log.0[0].contains(&format!("target {:.3} deg", m.ctrl.target.to_degrees())));
    }

    #[test]
    fn measured_speed_schedule_is_held_through_the_crash() {
        let md = ActiveSuspension::description();
        let mut values = Values::from_start(md);
        values.set_integer(vr("mode"), 2);
        values.set_real(vr("impact_speed"), 0.0);
        let mut m = ActiveSuspension::initialize(&values, 0.0, &mut NoLog).unwrap();
        values.set_real(vr("vehicle_speed"), 20.0);
        m.do_step(&values, 0.0, 1e-3, &mut NoLog);
        let t20 = m.ctrl.target;
        let expected = AsParams {
            mode: Mode::UnderPitch,
            impact_speed: 20.0,
            ..AsParams::default()
        }
        .target();
        assert!((t20 - expected).abs() < 1e-12);
        values.set_real(vr("vehicle_speed"), 0.0);
        m.do_step(&values, 1e-3, 1e-3, &mut NoLog);
        assert_eq!(m.ctrl.target, t20);
        let bytes = bincode::serialize(&m).unwrap();
        let back: ActiveSuspension = bincode::deserialize(&bytes).unwrap();
        assert_eq!(back.ctrl, m.ctrl);
    }
}
