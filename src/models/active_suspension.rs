//! The `ActiveSuspension` FMU: the fuzzy active suspension of
//! `control::active_suspension` behind FMI variables.
//!
//! One FMU for both VDCS cases, selected by the Integer parameter `mode`
//! (0 passive, 1 anti-pitch, 2 under-pitch): the two cases are the same fuzzy
//! engine with the same inputs, outputs, limits and actuator; they differ only
//! in the pitch target. A study sweeps the mode like any other design
//! parameter, and a second FMU would duplicate the interface and the
//! engine's 25 rule parameters for no gain.

use crate::control::active_suspension::{self as asc, AsInputs, AsParams, Mode, SET_NAMES};
use crate::control::CORNERS;
use crate::description::{DefaultExperiment, ModelDescription, Unit, Variable};
use crate::fmi2::{Log, LogLevel, Model, StepOutcome, Values};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// Value references (dense per type).
mod vr {
    // Real parameters.
    pub const FORCE_MAX: u32 = 0;
    pub const TRAVEL_LIMIT: u32 = 1;
    pub const TRAVEL_MARGIN: u32 = 2;
    pub const RESPONSE_TIME: u32 = 3;
    pub const ACTIVATION_TIME: u32 = 4;
    pub const PITCH_ERROR_RANGE: u32 = 5;
    pub const PITCH_RATE_RANGE: u32 = 6;
    pub const TARGET_PITCH: u32 = 7;
    pub const TARGET_PITCH_GAIN: u32 = 8;
    pub const TARGET_PITCH_OFFSET_SPEED: u32 = 9;
    pub const TARGET_PITCH_MIN: u32 = 10;
    pub const IMPACT_SPEED: u32 = 11;
    // Real inputs.
    pub const PITCH: u32 = 12;
    pub const PITCH_RATE: u32 = 13;
    pub const SUSP_DEFL: u32 = 14; // .. 17
    pub const VEHICLE_SPEED: u32 = 18;
    // Real outputs.
    pub const AS_FORCE: u32 = 19; // .. 22
    pub const PITCH_TARGET: u32 = 23;
    pub const DEMAND: u32 = 24;
    // Real parameters added later (appended: the references above stay).
    pub const ERROR_RANGE_SLOPE: u32 = 25;
    pub const ERROR_RANGE_SPEED: u32 = 26;
    pub const IMPACT_TIME: u32 = 27;
    pub const CRASH_LEAD: u32 = 28;
    pub const CRASH_HOLD: u32 = 29;
    pub const TARGET_PITCH_KNEE_SPEED: u32 = 30;
    pub const TARGET_PITCH_GAIN_HIGH: u32 = 31;
    pub const SAMPLE_PERIOD: u32 = 32;
    pub const COMPUTATION_DELAY: u32 = 33;
    pub const APPROACH_SPEED: u32 = 34;
    pub const APPROACH_TIME_GAIN: u32 = 35;
    pub const APPROACH_TARGET: u32 = 36;
    pub const APPROACH_RATE: u32 = 37;
    pub const APPROACH_TIME_MAX: u32 = 38;
    // Integer parameters added later.
    pub const CRASH_MODES: u32 = 26;
    // Integer parameters.
    pub const MODE: u32 = 0;
    pub const RULE: u32 = 1; // .. 25, row-major (error set, rate set)
                             // Booleans.
    pub const ENABLE: u32 = 0;
}

/// The FMU's state.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ActiveSuspension {
    ctrl: asc::ActiveSuspension,
    /// `impact_speed` = 0: schedule the under-pitch target on the measured
    /// speed instead (ratcheted, see `do_step`).
    measured_schedule: bool,
}

fn build_description() -> ModelDescription {
    let d = AsParams::default();
    let deg = |x: f64| x.to_degrees();
    let mut v = vec![
        Variable::parameter("force_max", vr::FORCE_MAX, d.force_max, "N", "Force limit of each corner's actuator").min(0.0),
        Variable::parameter(
            "travel_limit",
            vr::TRAVEL_LIMIT,
            d.travel_limit,
            "m",
            "Suspension travel limit from static equilibrium (both directions): no force pushes a corner beyond it",
        )
        .min(0.0),
        Variable::parameter(
            "travel_margin",
            vr::TRAVEL_MARGIN,
            d.travel_margin,
            "m",
            "Band before the travel limit over which a force pushing further is faded out (avoids chatter at the limit)",
        )
        .min(0.0),
        Variable::parameter(
            "response_time",
            vr::RESPONSE_TIME,
            d.response_time,
            "s",
            "Time constant of the actuators' first-order lag (0 = ideal actuator)",
        )
        .min(0.0),
        Variable::parameter(
            "activation_time",
            vr::ACTIVATION_TIME,
            d.activation_time,
            "s",
            "Time from which the active suspension acts (t = 0 is the VDCS trigger, 1.5 s before the nominal impact)",
        ),
        Variable::parameter(
            "pitch_error_range",
            vr::PITCH_ERROR_RANGE,
            d.pitch_error_range,
            "rad",
            &format!("Pitch error (pitch - target) at the peak of the outer fuzzy sets NB / PB (default {:.2} deg)", deg(d.pitch_error_range)),
        )
        .display_unit("deg")
        .min(0.0),
        Variable::parameter(
            "pitch_rate_range",
            vr::PITCH_RATE_RANGE,
            d.pitch_rate_range,
            "rad/s",
            &format!("Pitch rate at the peak of the outer fuzzy sets NB / PB (default {:.1} deg/s)", deg(d.pitch_rate_range)),
        )
        .display_unit("deg/s")
        .min(0.0),
        Variable::parameter(
            "target_pitch",
            vr::TARGET_PITCH,
            d.target_pitch,
            "rad",
            "Under-pitch: target pitch at or below target_pitch_offset_speed (negative = nose up); with target_pitch_gain = 0 a fixed target",
        )
        .display_unit("deg"),
        Variable::parameter(
            "target_pitch_gain",
            vr::TARGET_PITCH_GAIN,
            d.target_pitch_gain,
            "rad.s/m",
            &format!(
                "Under-pitch: extra nose-up target per m/s of impact speed above target_pitch_offset_speed (default {:.3} deg per m/s)",
                deg(d.target_pitch_gain)
            ),
        )
        .min(0.0),
        Variable::parameter(
            "target_pitch_offset_speed",
            vr::TARGET_PITCH_OFFSET_SPEED,
            d.target_pitch_offset_speed,
            "m/s",
            &format!(
                "Under-pitch: impact speed below which only target_pitch applies (default {:.0} km/h)",
                d.target_pitch_offset_speed * 3.6
            ),
        ),
        Variable::parameter(
            "target_pitch_knee_speed",
            vr::TARGET_PITCH_KNEE_SPEED,
            d.target_pitch_knee_speed,
            "m/s",
            &format!(
                "Under-pitch: knee of the target schedule (default {:.0} km/h): above it the target gets more nose-up by target_pitch_gain_high per m/s, beyond what the actuators can hold, so they work at full authority with the fuzzy rate action still damping; 0 = no knee",
                d.target_pitch_knee_speed * 3.6
            ),
        )
        .min(0.0),
        Variable::parameter(
            "target_pitch_gain_high",
            vr::TARGET_PITCH_GAIN_HIGH,
            d.target_pitch_gain_high,
            "rad.s/m",
            &format!(
                "Under-pitch: extra nose-up target per m/s of impact speed above target_pitch_knee_speed (default {:.2} deg per m/s)",
                deg(d.target_pitch_gain_high)
            ),
        )
        .min(0.0),
        Variable::parameter(
            "target_pitch_min",
            vr::TARGET_PITCH_MIN,
            d.target_pitch_min,
            "rad",
            "Under-pitch: most nose-up target allowed",
        )
        .display_unit("deg")
        .max(0.0),
        // Start 0, not the controller's tuned 55 km/h: an FMU user who leaves
        // it alone gets a target from the measured speed, not silently the
        // target of another impact speed (the study sets it on every run).
        Variable::parameter(
            "impact_speed",
            vr::IMPACT_SPEED,
            0.0,
            "m/s",
            "Expected impact speed (known to the driver-assistance system that triggers the VDCS): under-pitch target and anti-pitch error range schedules; 0 (default) = under-pitch schedules on the measured vehicle_speed instead (ratcheted nose-up), anti-pitch uses pitch_error_range",
        )
        .min(0.0),
        Variable::parameter(
            "error_range_slope",
            vr::ERROR_RANGE_SLOPE,
            d.error_range_slope,
            "rad.s/m",
            &format!(
                "Anti-pitch with impact_speed > 0: extra pitch_error_range per m/s of impact speed below error_range_speed (default {:.2} deg per m/s)",
                deg(d.error_range_slope)
            ),
        )
        .min(0.0),
        Variable::parameter(
            "error_range_speed",
            vr::ERROR_RANGE_SPEED,
            d.error_range_speed,
            "m/s",
            "Anti-pitch: impact speed from which pitch_error_range applies unchanged",
        ),
        Variable::parameter(
            "impact_time",
            vr::IMPACT_TIME,
            d.impact_time,
            "s",
            "Expected time of the impact after the VDCS trigger (known to the driver-assistance system; the paper: 1.5 s); 0 = unknown, no crash window",
        )
        .min(0.0),
        Variable::parameter(
            "crash_lead",
            vr::CRASH_LEAD,
            d.crash_lead,
            "s",
            "Crash window: full nose-up demand from this long before impact_time (the actuator lag is then at full force when the rails load)",
        )
        .min(0.0),
        Variable::parameter(
            "crash_hold",
            vr::CRASH_HOLD,
            d.crash_hold,
            "s",
            "Crash window: full nose-up demand until this long after impact_time, then the fuzzy engine again",
        )
        .min(0.0),
        Variable::parameter(
            "approach_speed",
            vr::APPROACH_SPEED,
            d.approach_speed,
            "m/s",
            &format!(
                "Under-pitch with impact_speed and impact_time > 0: impact speed above which the approach phase is used (default {:.0} km/h)",
                d.approach_speed * 3.6
            ),
        )
        .min(0.0),
        Variable::parameter(
            "approach_time_gain",
            vr::APPROACH_TIME_GAIN,
            d.approach_time_gain,
            "s2/m",
            "Under-pitch: length of the approach phase before impact_time per m/s of impact speed above approach_speed; in the approach phase the target is approach_target",
        )
        .min(0.0),
        Variable::parameter(
            "approach_time_max",
            vr::APPROACH_TIME_MAX,
            d.approach_time_max,
            "s",
            "Under-pitch: longest approach phase",
        )
        .min(0.0),
        Variable::parameter(
            "approach_target",
            vr::APPROACH_TARGET,
            d.approach_target,
            "rad",
            "Under-pitch: target in the approach phase, beyond what the actuators hold against braking (full nose-up demand, the fuzzy rate action still damping)",
        )
        .display_unit("deg")
        .max(0.0),
        Variable::parameter(
            "approach_rate",
            vr::APPROACH_RATE,
            d.approach_rate,
            "rad/s",
            "Under-pitch: rate at which the target moves from the schedule's to approach_target in the approach phase (0: at once)",
        )
        .display_unit("deg/s")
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
            "From a sample to its command reaching the actuators (0 .. sample_period)",
        )
        .min(0.0),
        Variable::input("pitch", vr::PITCH, 0.0, "rad", "Body pitch, positive nose down").display_unit("deg"),
        Variable::input("pitch_rate", vr::PITCH_RATE, 0.0, "rad/s", "Body pitch rate").display_unit("deg/s"),
    ];
    for (k, c) in CORNERS.iter().enumerate() {
        v.push(Variable::input(
            &format!("susp_defl_{c}"),
            vr::SUSP_DEFL + k as u32,
            0.0,
            "m",
            &format!("Suspension deflection of corner {c} from static equilibrium, positive = compressed"),
        ));
    }
    v.push(Variable::input(
        "vehicle_speed",
        vr::VEHICLE_SPEED,
        0.0,
        "m/s",
        "Vehicle speed, forward positive; used only when impact_speed = 0",
    ));
    for (k, c) in CORNERS.iter().enumerate() {
        v.push(Variable::output(
            &format!("as_force_{c}"),
            vr::AS_FORCE + k as u32,
            "N",
            &format!("Active suspension force at corner {c}, positive pushes the body up (and the wheel down)"),
        ));
    }
    v.push(
        Variable::output(
            "pitch_target",
            vr::PITCH_TARGET,
            "rad",
            "Pitch target in use (0 in anti-pitch and passive modes)",
        )
        .display_unit("deg"),
    );
    v.push(Variable::output(
        "pitch_moment_demand",
        vr::DEMAND,
        "1",
        "Fuzzy output: nose-up pitch moment demand as a fraction of full authority (-1 .. 1)",
    ));
    v.push(
        Variable::integer_parameter(
            "mode",
            vr::MODE,
            d.mode.code(),
            "0 passive (no force), 1 anti-pitch (keep level), 2 under-pitch (nose-up target)",
        )
        .range(0.0, 2.0),
    );
    for (i, e) in SET_NAMES.iter().enumerate() {
        for (j, r) in SET_NAMES.iter().enumerate() {
            v.push(
                Variable::integer_parameter(
                    &format!("rule_e{e}_r{r}"),
                    vr::RULE + (5 * i + j) as u32,
                    d.rules[i][j],
                    &format!(
                        "Output set (-2 NB .. 2 PB, nose-up moment positive) of the rule: pitch error is {e} and pitch rate is {r}"
                    ),
                )
                .range(-2.0, 2.0),
            );
        }
    }
    v.push(
        Variable::integer_parameter(
            "crash_modes",
            vr::CRASH_MODES,
            d.crash_modes,
            "Modes that hold full nose-up moment in the crash window (bit set): 0 none, 1 anti-pitch, 2 under-pitch, 3 both",
        )
        .range(0.0, 3.0),
    );
    v.push(Variable::boolean_input(
        "enable",
        vr::ENABLE,
        true,
        "Active suspension enabled (and activation_time reached); false gives zero force",
    ));
    let rad_deg = 180.0 / std::f64::consts::PI;
    ModelDescription {
        model_name: "ActiveSuspension".into(),
        model_identifier: "ActiveSuspension".into(),
        description: "Fuzzy (Mamdani) active suspension: anti-pitch (mode 1) or under-pitch (mode 2) pitch control with force, travel and response-time limits".into(),
        author: "vdcs_crash contributors".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        generation_tool: concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")).into(),
        variables: v,
        units: vec![
            Unit::new("1", 0, 0, 0, 0),
            Unit::new("m", 0, 1, 0, 0),
            Unit::new("s", 0, 0, 1, 0),
            Unit::new("N", 1, 1, -2, 0),
            Unit::new("m/s", 0, 1, -1, 0).with_display("km/h", 3.6),
            Unit::new("rad", 0, 0, 0, 1).with_display("deg", rad_deg),
            Unit::new("rad/s", 0, 0, -1, 1).with_display("deg/s", rad_deg),
            Unit::new("rad.s/m", 0, -1, 1, 1),
            Unit::new("s2/m", 0, -1, 2, 0),
        ],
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

fn params(values: &Values) -> Result<AsParams, String> {
    let mut rules = [[0; 5]; 5];
    for (i, row) in rules.iter_mut().enumerate() {
        for (j, r) in row.iter_mut().enumerate() {
            *r = values.integer(vr::RULE + (5 * i + j) as u32);
        }
    }
    Ok(AsParams {
        mode: Mode::from_code(values.integer(vr::MODE))?,
        force_max: values.real(vr::FORCE_MAX),
        travel_limit: values.real(vr::TRAVEL_LIMIT),
        travel_margin: values.real(vr::TRAVEL_MARGIN),
        response_time: values.real(vr::RESPONSE_TIME),
        activation_time: values.real(vr::ACTIVATION_TIME),
        pitch_error_range: values.real(vr::PITCH_ERROR_RANGE),
        pitch_rate_range: values.real(vr::PITCH_RATE_RANGE),
        error_range_slope: values.real(vr::ERROR_RANGE_SLOPE),
        error_range_speed: values.real(vr::ERROR_RANGE_SPEED),
        impact_time: values.real(vr::IMPACT_TIME),
        crash_lead: values.real(vr::CRASH_LEAD),
        crash_hold: values.real(vr::CRASH_HOLD),
        crash_modes: values.integer(vr::CRASH_MODES),
        target_pitch: values.real(vr::TARGET_PITCH),
        target_pitch_gain: values.real(vr::TARGET_PITCH_GAIN),
        target_pitch_offset_speed: values.real(vr::TARGET_PITCH_OFFSET_SPEED),
        target_pitch_min: values.real(vr::TARGET_PITCH_MIN),
        target_pitch_knee_speed: values.real(vr::TARGET_PITCH_KNEE_SPEED),
        target_pitch_gain_high: values.real(vr::TARGET_PITCH_GAIN_HIGH),
        approach_speed: values.real(vr::APPROACH_SPEED),
        approach_time_gain: values.real(vr::APPROACH_TIME_GAIN),
        approach_target: values.real(vr::APPROACH_TARGET),
        approach_time_max: values.real(vr::APPROACH_TIME_MAX),
        approach_rate: values.real(vr::APPROACH_RATE),
        impact_speed: values.real(vr::IMPACT_SPEED),
        rules,
        sample_period: values.real(vr::SAMPLE_PERIOD),
        computation_delay: values.real(vr::COMPUTATION_DELAY),
    })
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

fn inputs(values: &Values) -> AsInputs {
    AsInputs {
        pitch: values.real(vr::PITCH),
        pitch_rate: values.real(vr::PITCH_RATE),
        susp_defl: std::array::from_fn(|k| values.real(vr::SUSP_DEFL + k as u32)),
        enable: values.boolean(vr::ENABLE),
    }
}

impl Model for ActiveSuspension {
    fn description() -> &'static ModelDescription {
        static MD: OnceLock<ModelDescription> = OnceLock::new();
        MD.get_or_init(build_description)
    }

    fn initialize(values: &Values, _start_time: f64, log: &mut dyn Log) -> Result<Self, String> {
        let p = params(values)?;
        let measured_schedule = p.impact_speed == 0.0;
        let m = ActiveSuspension {
            ctrl: asc::ActiveSuspension::new(p)?,
            measured_schedule,
        };
        log.log(LogLevel::Info, "logEvents", &m.setup_message());
        Ok(m)
    }

    fn write_outputs(&self, values: &mut Values) {
        for (k, f) in self.ctrl.forces().iter().enumerate() {
            values.set_real(vr::AS_FORCE + k as u32, *f);
        }
        values.set_real(vr::PITCH_TARGET, self.ctrl.target_in_use);
        values.set_real(vr::DEMAND, self.ctrl.demand);
    }

    fn do_step(&mut self, values: &Values, time: f64, h: f64, log: &mut dyn Log) -> StepOutcome {
        if !(h.is_finite() && h >= 0.0) {
            return StepOutcome::Error(format!("invalid communication step {h}"));
        }
        if let Err(e) = self.ctrl.schedule.check_step(h) {
            return StepOutcome::Error(e);
        }
        if self.measured_schedule && self.ctrl.params.mode == Mode::UnderPitch {
            // Without a known impact speed the measured speed stands in for
            // it. The target only ever becomes more nose-up: the speed
            // collapses in the crash, and the target must be held through it.
            let v = values.real(vr::VEHICLE_SPEED);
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
        self.ctrl.step(time, h, &inputs(values));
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
    use crate::description::Causality;
    use crate::fmi2::NoLog;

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
            crate::description::validate::validate(ActiveSuspension::description()),
            Vec::<String>::new()
        );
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
            crate::description::Value::Integer(0)
        );
        assert_eq!(
            find("rule_ePB_rPB").start,
            crate::description::Value::Integer(2)
        );
    }

    fn run(values: &Values, pitch: f64, steps: usize) -> (ActiveSuspension, Values) {
        let mut values = values.clone();
        let mut m = ActiveSuspension::initialize(&values, 0.0, &mut NoLog).unwrap();
        values.set_real(vr::PITCH, pitch);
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
        values.set_integer(vr::MODE, 1);
        values.set_real(vr::IMPACT_SPEED, 25.0 / 3.6);
        values.set_real(vr::ERROR_RANGE_SLOPE, 0.0);
        let m = ActiveSuspension::initialize(&values, 0.0, &mut NoLog).unwrap();
        assert_eq!(m.ctrl.params.error_range(), m.ctrl.params.pitch_error_range);
        // Level and still at the expected impact: full nose-up by default,
        // nothing with the window switched off.
        let at_impact = |modes: i32| {
            let mut v = values.clone();
            v.set_integer(vr::CRASH_MODES, modes);
            let mut m = ActiveSuspension::initialize(&v, 0.0, &mut NoLog).unwrap();
            let t = v.real(vr::IMPACT_TIME);
            assert_eq!(m.do_step(&v, t, 1e-3, &mut NoLog), StepOutcome::Ok);
            m.write_outputs(&mut v);
            v.real(vr::DEMAND)
        };
        assert_eq!(at_impact(1), 1.0);
        assert!(at_impact(0).abs() < 1e-9);
        values.set_integer(vr::CRASH_MODES, 5);
        assert!(ActiveSuspension::initialize(&values, 0.0, &mut NoLog).is_err());
    }

    #[test]
    fn mode_selects_the_case() {
        let md = ActiveSuspension::description();
        let mut values = Values::from_start(md);
        // Anti-pitch, level: nothing to do.
        values.set_integer(vr::MODE, 1);
        let (_, out) = run(&values, 0.0, 200);
        assert!(out.real(vr::AS_FORCE).abs() < 1.0);
        assert_eq!(out.real(vr::PITCH_TARGET), 0.0);
        // Under-pitch at a known 55 km/h, level: nose-up couple (front up,
        // rear down).
        values.set_integer(vr::MODE, 2);
        values.set_real(vr::IMPACT_SPEED, 55.0 / 3.6);
        let (_, out) = run(&values, 0.0, 200);
        assert!(out.real(vr::PITCH_TARGET) < 0.0);
        assert!(out.real(vr::AS_FORCE) > 0.0 && out.real(vr::AS_FORCE + 3) < 0.0);
        // Passive.
        values.set_integer(vr::MODE, 0);
        let (_, out) = run(&values, 0.05, 200);
        assert_eq!(out.real(vr::AS_FORCE), 0.0);
        // Bad mode and bad rule are rejected at initialization.
        values.set_integer(vr::MODE, 3);
        assert!(ActiveSuspension::initialize(&values, 0.0, &mut NoLog).is_err());
        values.set_integer(vr::MODE, 1);
        values.set_integer(vr::RULE + 7, 3);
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
        assert_eq!(values.real(vr::IMPACT_SPEED), 0.0);
        values.set_integer(vr::MODE, 2);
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
        values.set_real(vr::IMPACT_SPEED, 70.0 / 3.6);
        let mut log = Keep::default();
        let m = ActiveSuspension::initialize(&values, 0.0, &mut log).unwrap();
        assert!(log.0[0].contains("70.0 km/h"), "{}", log.0[0]);
        assert!(log.0[0].contains(&format!("target {:.3} deg", m.ctrl.target.to_degrees())));
    }

    #[test]
    fn measured_speed_schedule_is_held_through_the_crash() {
        let md = ActiveSuspension::description();
        let mut values = Values::from_start(md);
        values.set_integer(vr::MODE, 2);
        values.set_real(vr::IMPACT_SPEED, 0.0);
        let mut m = ActiveSuspension::initialize(&values, 0.0, &mut NoLog).unwrap();
        values.set_real(vr::VEHICLE_SPEED, 20.0);
        m.do_step(&values, 0.0, 1e-3, &mut NoLog);
        let t20 = m.ctrl.target;
        let expected = AsParams {
            mode: Mode::UnderPitch,
            impact_speed: 20.0,
            ..AsParams::default()
        }
        .target();
        assert!((t20 - expected).abs() < 1e-12);
        values.set_real(vr::VEHICLE_SPEED, 0.0);
        m.do_step(&values, 1e-3, 1e-3, &mut NoLog);
        assert_eq!(m.ctrl.target, t20);
        let bytes = bincode::serialize(&m).unwrap();
        let back: ActiveSuspension = bincode::deserialize(&bytes).unwrap();
        assert_eq!(back.ctrl, m.ctrl);
    }
}
