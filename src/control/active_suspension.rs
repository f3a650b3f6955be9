//! Fuzzy active suspension: anti-pitch and under-pitch control.
//!
//! Both modes are the same controller: one Mamdani engine (see `fuzzy`) on
//! the pitch error `pitch - target` and the pitch rate, whose crisp output is
//! a normalised nose-up pitch-moment demand `u` in [-1, 1]. The demand is
//! shared by the corners as front `+u F_max`, rear `-u F_max`: a pure pitch
//! couple, so the active forces add no net heave force. The modes differ only
//! in the target:
//! - anti-pitch: target 0, the body is held level against the braking dive
//!   and the crash pitch;
//! - under-pitch: a nose-up (negative) target, scheduled on the expected
//!   impact speed, so the body is nose-up at impact; during the crash the
//!   error is large and positive and the engine saturates at the full nose-up
//!   moment, i.e. it keeps producing a nose-up moment through the crash.
//!
//! Both use what the driver-assistance system that triggers the VDCS knows
//! about the coming impact: its speed (the under-pitch target and the
//! anti-pitch error range are scheduled on it) and its time (a short crash
//! window of full nose-up demand, by default for anti-pitch, lets the
//! lagging actuator meet the crash at full force).
//!
//! Each corner command is limited to the force limit, then cut near the
//! travel limit in the direction that would go beyond it (the allowed force
//! falls linearly to zero over the last `travel_margin`, so a corner sitting
//! at the limit does not chatter), then passed through the actuator's
//! first-order lag. The same bound is applied again to the lagged force,
//! because a lagging actuator would otherwise keep pushing for a response
//! time after the corner reached its limit.
//!
//! Like an ECU, the controller samples at its own `sample_period` and
//! writes each decision `computation_delay` later, whatever the master's
//! communication step (`sampling`); the actuator lag runs exactly between
//! those instants.

use super::fuzzy::{Mamdani, Universe};
use super::lag_step;
use super::sampling::{Sampled, Schedule};
use crate::spec::{self, ParamError, ParamSpec};
use crate::{integer, real};
use serde::{Deserialize, Serialize};

/// What the active suspension does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Mode {
    /// No active force (the passive suspension alone).
    Passive,
    /// Keep the body level (target pitch 0).
    AntiPitch,
    /// Drive the body nose-up to the scheduled target and hold it.
    UnderPitch,
}

impl Mode {
    /// The FMU's Integer parameter `mode`: 0 passive, 1 anti-pitch,
    /// 2 under-pitch.
    pub fn from_code(code: i32) -> Result<Mode, ParamError> {
        match code {
            0 => Ok(Mode::Passive),
            1 => Ok(Mode::AntiPitch),
            2 => Ok(Mode::UnderPitch),
            _ => Err(ParamError::Rule(format!(
                "mode must be 0 (passive), 1 (anti-pitch) or 2 (under-pitch), got {code}"
            ))),
        }
    }
    pub fn code(self) -> i32 {
        match self {
            Mode::Passive => 0,
            Mode::AntiPitch => 1,
            Mode::UnderPitch => 2,
        }
    }
}

/// Names of the five fuzzy sets of every universe, in index order.
pub const SET_NAMES: [&str; 5] = ["NB", "NS", "ZE", "PS", "PB"];

/// The default rule table, `DEFAULT_RULES[i][j]` = output set (-2 = NB ..
/// 2 = PB) for pitch-error set `i` and pitch-rate set `j` (0 = NB .. 4 = PB).
/// A PD-like diagonal table: the demand is the saturated sum of the error and
/// rate classes, so the engine behaves like a saturating PD controller near
/// the target and like full authority far from it.
pub const DEFAULT_RULES: [[i32; 5]; 5] = [
    [-2, -2, -2, -2, 0],
    [-2, -2, -1, 0, 1],
    [-2, -1, 0, 1, 2],
    [-1, 0, 1, 2, 2],
    [0, 2, 2, 2, 2],
];

/// Design parameters (defaults and their reasoning: docs/controllers.md).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AsParams {
    pub mode: Mode,
    /// Force limit per corner, N.
    pub force_max: f64,
    /// Travel limit from static equilibrium, both directions, m.
    pub travel_limit: f64,
    /// Width of the band before the travel limit over which a force pushing
    /// further is faded out, m.
    pub travel_margin: f64,
    /// Time constant of the actuator's first-order lag, s.
    pub response_time: f64,
    /// The controller acts from this time on (t = 0 is the VDCS trigger), s.
    pub activation_time: f64,
    /// Pitch error mapped to the outer sets (NB / PB), rad.
    pub pitch_error_range: f64,
    /// Pitch rate mapped to the outer sets, rad/s.
    pub pitch_rate_range: f64,
    /// Anti-pitch only: extra pitch error range per m/s of expected impact
    /// speed below `error_range_speed`, rad/(m/s). Softens the hold for a
    /// mild crash (docs/controllers.md: why).
    pub error_range_slope: f64,
    /// Anti-pitch only: impact speed from which `pitch_error_range` applies
    /// unchanged, m/s.
    pub error_range_speed: f64,
    /// Under-pitch target at or below the offset speed, rad (negative = nose up).
    pub target_pitch: f64,
    /// Extra nose-up target per m/s of expected impact speed above
    /// `target_pitch_offset_speed`, rad/(m/s).
    pub target_pitch_gain: f64,
    pub target_pitch_offset_speed: f64,
    /// Most nose-up target allowed, rad.
    pub target_pitch_min: f64,
    /// Under-pitch: knee of the target schedule, m/s; above it the target
    /// becomes more nose-up by `target_pitch_gain_high` per m/s in addition
    /// (docs/controllers.md: why).
    pub target_pitch_knee_speed: f64,
    /// Under-pitch: extra nose-up target per m/s above the knee, rad/(m/s).
    pub target_pitch_gain_high: f64,
    /// Under-pitch: impact speed above which the approach phase is used, m/s
    /// (docs/controllers.md: why an approach instead of a knee).
    pub approach_speed: f64,
    /// Under-pitch: length of the approach phase before `impact_time` per
    /// m/s of impact speed above `approach_speed`, s/(m/s).
    pub approach_time_gain: f64,
    /// Under-pitch: longest approach phase, s.
    pub approach_time_max: f64,
    /// Under-pitch: the target during the approach phase, rad; beyond what
    /// the actuators can hold against braking, so the demand is at full
    /// nose-up with the fuzzy rate action still damping.
    pub approach_target: f64,
    /// Under-pitch: how fast the target moves from the schedule's to
    /// `approach_target` in the approach phase, rad/s (0: at once).
    pub approach_rate: f64,
    /// Expected impact speed (known to the driver-assistance system that
    /// triggers the VDCS), m/s.
    pub impact_speed: f64,
    /// Expected time of the impact after the VDCS trigger, s (the paper's
    /// VDCS acts 1.5 s before the impact; the driver-assistance system that
    /// triggers it knows the time to collision). 0 = unknown.
    pub impact_time: f64,
    /// Modes that hold a nose-up moment in the crash (`crash_modes`): full
    /// nose-up demand from this long before `impact_time`, s, so that the
    /// lagging actuator is at full force when the rails load.
    pub crash_lead: f64,
    /// ... until this long after `impact_time`, s (the crash lasts 60-80 ms;
    /// afterwards the fuzzy engine decides again).
    pub crash_hold: f64,
    /// Which modes use the crash window, a bit set: 1 anti-pitch,
    /// 2 under-pitch (3 both, 0 none).
    pub crash_modes: i32,
    /// Rule table, see `DEFAULT_RULES`.
    pub rules: [[i32; 5]; 5],
    /// The ECU's sampling period, s (independent of the communication step).
    pub sample_period: f64,
    /// From a sample to its command reaching the actuators, s (0 ..
    /// `sample_period`).
    pub computation_delay: f64,
}

impl Default for AsParams {
    fn default() -> Self {
        AsParams {
            mode: Mode::AntiPitch,
            force_max: 2000.0,
            travel_limit: 0.1,
            travel_margin: 0.01,
            response_time: 0.04,
            activation_time: 0.0,
            pitch_error_range: 0.5_f64.to_radians(),
            pitch_rate_range: 5.0_f64.to_radians(),
            // 0.5 deg + 0.6 deg per m/s below 60 km/h: 6.3 deg at 25 km/h,
            // 4.2 at 40, 1.2 at 55, tuned on the coupled plant
            // (docs/controllers.md).
            error_range_slope: 0.6_f64.to_radians(),
            error_range_speed: 60.0 / 3.6,
            target_pitch: 0.0,
            // -(v_kmh - 8) / 21.2 deg: 0.17 deg per m/s above 8 km/h,
            // tuned on the coupled plant (docs/controllers.md).
            target_pitch_gain: 0.17_f64.to_radians(),
            target_pitch_offset_speed: 8.0 / 3.6,
            // Capped at -1.5 deg (the 40 km/h target), where the loop still
            // has authority left to damp the ABS-driven swing; more nose-up
            // comes from the approach phase (docs/controllers.md, section 6).
            target_pitch_min: -1.5_f64.to_radians(),
            // No knee: the approach phase replaces it.
            target_pitch_knee_speed: 0.0,
            target_pitch_gain_high: 1.0_f64.to_radians(),
            // From 40 km/h on, 0.055 s per m/s, at most 0.6 s: 0.23 s
            // before a 55 km/h impact, 0.46 s before 70 km/h, 0.6 s before
            // 85 km/h, tuned on the coupled plant (docs/controllers.md).
            approach_speed: 40.0 / 3.6,
            approach_time_gain: 0.055,
            approach_time_max: 0.6,
            approach_target: -4.0_f64.to_radians(),
            approach_rate: 0.0,
            impact_speed: 55.0 / 3.6,
            impact_time: 1.5,
            // Anti-pitch only, from 10 ms before the impact to 100 ms after
            // (docs/controllers.md: why, and why not under-pitch).
            crash_lead: 0.01,
            crash_hold: 0.1,
            crash_modes: 1,
            rules: DEFAULT_RULES,
            sample_period: 1e-3,
            computation_delay: 0.0,
        }
    }
}

/// The reason of the first broken rule, in table order.
fn first_broken(rules: &[(bool, &'static str)]) -> Result<(), String> {
    match rules.iter().find(|(broken, _)| *broken) {
        Some((_, reason)) => Err((*reason).into()),
        None => Ok(()),
    }
}

fn deg(x: f64) -> f64 {
    x.to_degrees()
}

/// Every plain parameter of `AsParams`, one line each: FMU name, unit,
/// description (some quote the defaults), range and field (src/spec.rs).
/// The ActiveSuspension rows (src/models/active_suspension.rs),
/// `validate()`'s finiteness and range checks and `AsParams::set`/`get` come
/// from here. The order is the FMU's value reference order within each type
/// (append only: a new parameter is a line at the end). `mode` and the rule
/// table are not single fields: their rows stay in the model's file.
pub static SPECS: &[ParamSpec<AsParams>] = &[
    // --- the actuators and the fuzzy engine ---
    real!(AsParams.force_max, "force_max", "N", "Force limit of each corner's actuator").min(0.0),
    real!(AsParams.travel_limit, "travel_limit", "m", "Suspension travel limit from static equilibrium (both directions): no force pushes a corner beyond it").min(0.0),
    real!(AsParams.travel_margin, "travel_margin", "m", "Band before the travel limit over which a force pushing further is faded out (avoids chatter at the limit)").min(0.0),
    real!(AsParams.response_time, "response_time", "s", "Time constant of the actuators' first-order lag (0 = ideal actuator)").min(0.0),
    real!(AsParams.activation_time, "activation_time", "s", "Time from which the active suspension acts (t = 0 is the VDCS trigger, 1.5 s before the nominal impact)"),
    real!(AsParams.pitch_error_range, "pitch_error_range", "rad", "")
        .describe_with(|d| format!("Pitch error (pitch - target) at the peak of the outer fuzzy sets NB / PB (default {:.2} deg)", deg(d.pitch_error_range)))
        .display_unit("deg")
        .min(0.0),
    real!(AsParams.pitch_rate_range, "pitch_rate_range", "rad/s", "")
        .describe_with(|d| format!("Pitch rate at the peak of the outer fuzzy sets NB / PB (default {:.1} deg/s)", deg(d.pitch_rate_range)))
        .display_unit("deg/s")
        .min(0.0),
    // --- the under-pitch target schedule and the expected impact speed ---
    real!(AsParams.target_pitch, "target_pitch", "rad", "Under-pitch: target pitch at or below target_pitch_offset_speed (negative = nose up); with target_pitch_gain = 0 a fixed target").display_unit("deg"),
    real!(AsParams.target_pitch_gain, "target_pitch_gain", "rad.s/m", "")
        .describe_with(|d| format!("Under-pitch: extra nose-up target per m/s of impact speed above target_pitch_offset_speed (default {:.3} deg per m/s)", deg(d.target_pitch_gain)))
        .min(0.0),
    real!(AsParams.target_pitch_offset_speed, "target_pitch_offset_speed", "m/s", "")
        .describe_with(|d| format!("Under-pitch: impact speed below which only target_pitch applies (default {:.0} km/h)", d.target_pitch_offset_speed * 3.6)),
    real!(AsParams.target_pitch_min, "target_pitch_min", "rad", "Under-pitch: most nose-up target allowed").display_unit("deg").max(0.0),
    // FMU start 0, not the controller's tuned 55 km/h: an FMU user who
    // leaves it alone gets a target from the measured speed, not silently
    // the target of another impact speed (the study sets it on every run).
    real!(AsParams.impact_speed, "impact_speed", "m/s", "Expected impact speed (known to the driver-assistance system that triggers the VDCS): under-pitch target and anti-pitch error range schedules; 0 (default) = under-pitch schedules on the measured vehicle_speed instead (ratcheted nose-up), anti-pitch uses pitch_error_range")
        .fmu_start(0.0)
        .min(0.0),
    // --- appended after the outputs ---
    real!(AsParams.error_range_slope, "error_range_slope", "rad.s/m", "")
        .describe_with(|d| format!("Anti-pitch with impact_speed > 0: extra pitch_error_range per m/s of impact speed below error_range_speed (default {:.2} deg per m/s)", deg(d.error_range_slope)))
        .min(0.0),
    real!(AsParams.error_range_speed, "error_range_speed", "m/s", "Anti-pitch: impact speed from which pitch_error_range applies unchanged"),
    real!(AsParams.impact_time, "impact_time", "s", "Expected time of the impact after the VDCS trigger (known to the driver-assistance system; the paper: 1.5 s); 0 = unknown, no crash window").min(0.0),
    real!(AsParams.crash_lead, "crash_lead", "s", "Crash window: full nose-up demand from this long before impact_time (the actuator lag is then at full force when the rails load)").min(0.0),
    real!(AsParams.crash_hold, "crash_hold", "s", "Crash window: full nose-up demand until this long after impact_time, then the fuzzy engine again").min(0.0),
    real!(AsParams.target_pitch_knee_speed, "target_pitch_knee_speed", "m/s", "")
        .describe_with(|d| format!("Under-pitch: knee of the target schedule (default {:.0} km/h): above it the target gets more nose-up by target_pitch_gain_high per m/s, beyond what the actuators can hold, so they work at full authority with the fuzzy rate action still damping; 0 = no knee", d.target_pitch_knee_speed * 3.6))
        .min(0.0)
        .xml_after("target_pitch_offset_speed"),
    real!(AsParams.target_pitch_gain_high, "target_pitch_gain_high", "rad.s/m", "")
        .describe_with(|d| format!("Under-pitch: extra nose-up target per m/s of impact speed above target_pitch_knee_speed (default {:.2} deg per m/s)", deg(d.target_pitch_gain_high)))
        .min(0.0)
        .xml_after("target_pitch_knee_speed"),
    real!(AsParams.sample_period, "sample_period", "s", "The ECU's sampling period, independent of the communication step: a step of any length runs the samples that fall inside it (inputs held over the step)")
        .min(0.0)
        .xml_after("approach_rate"),
    real!(AsParams.computation_delay, "computation_delay", "s", "From a sample to its command reaching the actuators (0 .. sample_period)")
        .min(0.0)
        .xml_after("sample_period"),
    real!(AsParams.approach_speed, "approach_speed", "m/s", "")
        .describe_with(|d| format!("Under-pitch with impact_speed and impact_time > 0: impact speed above which the approach phase is used (default {:.0} km/h)", d.approach_speed * 3.6))
        .min(0.0),
    real!(AsParams.approach_time_gain, "approach_time_gain", "s2/m", "Under-pitch: length of the approach phase before impact_time per m/s of impact speed above approach_speed; in the approach phase the target is approach_target").min(0.0),
    real!(AsParams.approach_target, "approach_target", "rad", "Under-pitch: target in the approach phase, beyond what the actuators hold against braking (full nose-up demand, the fuzzy rate action still damping)")
        .display_unit("deg")
        .max(0.0),
    real!(AsParams.approach_rate, "approach_rate", "rad/s", "Under-pitch: rate at which the target moves from the schedule's to approach_target in the approach phase (0: at once)")
        .display_unit("deg/s")
        .min(0.0),
    real!(AsParams.approach_time_max, "approach_time_max", "s", "Under-pitch: longest approach phase")
        .min(0.0)
        .xml_after("approach_time_gain"),
    // --- Integer, appended after the rules ---
    integer!(AsParams.crash_modes, "crash_modes", "Modes that hold full nose-up moment in the crash window (bit set): 0 none, 1 anti-pitch, 2 under-pitch, 3 both").range(0.0, 3.0),
];

impl AsParams {
    /// Check every parameter; the reason names the first bad one.
    ///
    /// The checks run in a fixed order so that with several bad parameters
    /// the same one is always reported first: finiteness, the actuator and
    /// fuzzy ranges, the crash modes, the target and approach laws, the rule
    /// table, the sampling schedule.
    pub fn validate(&self) -> Result<(), ParamError> {
        self.cross_checks().map_err(ParamError::Rule)?;
        Schedule::<Command>::new(self.sample_period, self.computation_delay)?;
        // every spec's range (the rules already hold what they cover; a
        // new spec line is checked here without code)
        spec::check_all(SPECS, self)
    }

    /// The rules between parameters, in the order above (the sampling
    /// schedule's, with its own error, after them in `validate`).
    fn cross_checks(&self) -> Result<(), String> {
        if !spec::all_finite(SPECS, self) {
            return Err("active suspension parameters must be finite".into());
        }
        first_broken(&self.actuator_and_range_rules())?;
        self.check_crash_modes()?;
        first_broken(&self.target_and_approach_rules())?;
        self.check_rule_table()?;
        Ok(())
    }

    /// Set the parameter with FMU name `name` (a line of `SPECS`).
    pub fn set(&mut self, name: &str, x: f64) -> Result<(), ParamError> {
        spec::set(SPECS, self, name, x)
    }

    /// The value of the parameter with FMU name `name` (a line of `SPECS`).
    pub fn get(&self, name: &str) -> Result<f64, ParamError> {
        spec::get(SPECS, self, name)
    }

    /// (broken, reason) for the actuator, the fuzzy input ranges and the
    /// crash window, in reporting order.
    fn actuator_and_range_rules(&self) -> [(bool, &'static str); 5] {
        [
            (self.force_max < 0.0, "force_max must be >= 0"),
            (
                self.travel_limit <= 0.0
                    || self.travel_margin <= 0.0
                    || self.travel_margin > self.travel_limit,
                "need 0 < travel_margin <= travel_limit",
            ),
            (self.response_time < 0.0, "response_time must be >= 0"),
            (
                self.pitch_error_range <= 0.0 || self.pitch_rate_range <= 0.0,
                "pitch_error_range and pitch_rate_range must be > 0",
            ),
            (
                self.impact_time < 0.0 || self.crash_lead < 0.0 || self.crash_hold < 0.0,
                "impact_time, crash_lead and crash_hold must be >= 0",
            ),
        ]
    }

    fn check_crash_modes(&self) -> Result<(), String> {
        if !(0..=3).contains(&self.crash_modes) {
            return Err(format!(
                "crash_modes must be 0 (none), 1 (anti-pitch), 2 (under-pitch) or 3 (both), got {}",
                self.crash_modes
            ));
        }
        Ok(())
    }

    /// (broken, reason) for the error-range, target-pitch and approach laws,
    /// in reporting order.
    fn target_and_approach_rules(&self) -> [(bool, &'static str); 6] {
        [
            (
                self.error_range_slope < 0.0,
                "error_range_slope must be >= 0",
            ),
            (
                self.target_pitch_gain < 0.0 || self.target_pitch_gain_high < 0.0,
                "target_pitch_gain and target_pitch_gain_high must be >= 0 (a faster impact never asks for less nose-up)",
            ),
            (
                self.target_pitch_knee_speed < 0.0,
                "target_pitch_knee_speed must be >= 0 (0: no knee)",
            ),
            (
                self.approach_speed < 0.0
                    || self.approach_time_gain < 0.0
                    || self.approach_rate < 0.0
                    || self.approach_time_max < 0.0,
                "approach_speed, approach_time_gain, approach_time_max and approach_rate must be >= 0",
            ),
            (
                self.approach_target > 0.0,
                "approach_target must be <= 0 (nose-up)",
            ),
            (self.target_pitch_min > 0.0, "target_pitch_min must be <= 0"),
        ]
    }

    fn check_rule_table(&self) -> Result<(), String> {
        if let Some(r) = self.rules.iter().flatten().find(|r| !(-2..=2).contains(*r)) {
            return Err(format!("rule outputs must be -2 .. 2 (NB .. PB), got {r}"));
        }
        Ok(())
    }

    /// The pitch the controller drives the body to, rad.
    pub fn target(&self) -> f64 {
        match self.mode {
            Mode::Passive | Mode::AntiPitch => 0.0,
            Mode::UnderPitch => {
                let v = self.impact_speed.abs();
                let excess = (v - self.target_pitch_offset_speed).max(0.0);
                let above_knee = if self.target_pitch_knee_speed > 0.0 {
                    (v - self.target_pitch_knee_speed).max(0.0)
                } else {
                    0.0
                };
                (self.target_pitch
                    - self.target_pitch_gain * excess
                    - self.target_pitch_gain_high * above_knee)
                    .max(self.target_pitch_min)
            }
        }
    }

    /// The pitch error at the peak of the outer sets, rad: in anti-pitch mode
    /// with a known impact speed (`impact_speed` > 0) widened linearly below
    /// `error_range_speed`, otherwise `pitch_error_range`.
    pub fn error_range(&self) -> f64 {
        let v = self.impact_speed.abs();
        if self.mode == Mode::AntiPitch && v > 0.0 {
            self.pitch_error_range + self.error_range_slope * (self.error_range_speed - v).max(0.0)
        } else {
            self.pitch_error_range
        }
    }

    /// Length of the under-pitch approach phase before `impact_time`, s: 0
    /// up to `approach_speed`, then growing linearly with the impact speed
    /// up to `approach_time_max`.
    pub fn approach_time(&self) -> f64 {
        let excess = (self.impact_speed.abs() - self.approach_speed).max(0.0);
        if self.mode == Mode::UnderPitch && self.impact_time > 0.0 && self.impact_speed != 0.0 {
            (self.approach_time_gain * excess).min(self.approach_time_max)
        } else {
            0.0
        }
    }

    /// Whether `time` is in the under-pitch approach phase, where the target
    /// is `approach_target`: from `approach_time` before the expected impact
    /// on, through the crash (a target that fell back to the schedule's at
    /// the impact would meet a body more nose-up than it and push it down).
    pub fn in_approach(&self, time: f64) -> bool {
        self.approach_elapsed(time).is_some()
    }

    /// Time since the approach phase began, s, if it has.
    fn approach_elapsed(&self, time: f64) -> Option<f64> {
        let lead = self.approach_time();
        let start = self.impact_time - lead;
        (lead > 0.0 && time >= start - 1e-12).then(|| (time - start).max(0.0))
    }

    /// The approach phase's target at `time` for a schedule's `target`, rad:
    /// moving from it toward `approach_target` at `approach_rate`.
    pub fn approach_target_at(&self, time: f64, target: f64) -> Option<f64> {
        let elapsed = self.approach_elapsed(time)?;
        let goal = target.min(self.approach_target);
        Some(if self.approach_rate > 0.0 {
            (target - self.approach_rate * elapsed).max(goal)
        } else {
            goal
        })
    }

    /// Whether `time` is in the crash window, where the demand is held at full
    /// nose-up moment.
    pub fn in_crash_window(&self, time: f64) -> bool {
        let mode_uses = match self.mode {
            Mode::Passive => false,
            Mode::AntiPitch => self.crash_modes & 1 != 0,
            Mode::UnderPitch => self.crash_modes & 2 != 0,
        };
        mode_uses
            && self.impact_time > 0.0
            && time >= self.impact_time - self.crash_lead - 1e-12
            && time < self.impact_time + self.crash_hold - 1e-12
    }

    /// The fuzzy engine of these parameters, on normalised universes.
    pub fn engine(&self) -> Result<Mamdani, ParamError> {
        let rules = self
            .rules
            .iter()
            .map(|row| row.iter().map(|&r| (r + 2) as usize).collect())
            .collect();
        Mamdani::new(
            Universe::uniform(-1.0, 1.0, 5),
            Universe::uniform(-1.0, 1.0, 5),
            Universe::uniform(-1.0, 1.0, 5),
            rules,
        )
    }
}

/// Measurements at a sampling instant.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct AsInputs {
    /// Body pitch, rad, positive nose down.
    pub pitch: f64,
    /// Pitch rate, rad/s.
    pub pitch_rate: f64,
    /// Corner deflection from static equilibrium, m, positive = compressed,
    /// corners fR, fL, rR, rL.
    pub susp_defl: [f64; 4],
    pub enable: bool,
}

/// Controller state (serialized by the FMI layer).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PitchController {
    pub params: AsParams,
    pub engine: Mamdani,
    /// Actuator forces (lag states), N, positive pushes the body up.
    pub force: [f64; 4],
    /// Forces delivered to the plant: the lag states at the last sample
    /// instant (the ECU's clock, `sampling`), travel-gated with the
    /// deflections of the last sample, N.
    pub output: [f64; 4],
    /// Last normalised nose-up moment demand.
    pub demand: f64,
    /// Pitch target of the schedule, rad.
    pub target: f64,
    /// Pitch target the last sample drove toward (the approach phase's, in
    /// it), rad.
    pub target_in_use: f64,
    /// Corner commands in force (force-limited and travel-gated at their
    /// sample), N.
    pub command: [f64; 4],
    /// Deflections at the last sample (NaN read as 0), m.
    pub defl: [f64; 4],
    pub schedule: Schedule<Command>,
}

/// A sample's decision: the moment demand and the corner commands.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Command {
    pub demand: f64,
    pub forces: [f64; 4],
}

/// Which corners are front (true) or rear.
const FRONT: [bool; 4] = [true, true, false, false];

impl PitchController {
    pub fn new(params: AsParams) -> Result<Self, ParamError> {
        params.validate()?;
        let engine = params.engine()?;
        Ok(PitchController {
            params,
            engine,
            force: [0.0; 4],
            output: [0.0; 4],
            demand: 0.0,
            target: params.target(),
            target_in_use: params.target(),
            command: [0.0; 4],
            defl: [0.0; 4],
            schedule: Schedule::new(params.sample_period, params.computation_delay)?,
        })
    }

    /// Forces for the plant, N, corners fR, fL, rR, rL.
    pub fn forces(&self) -> [f64; 4] {
        self.output
    }

    /// Largest force (magnitude) allowed in the direction of sign `f` at
    /// deflection `defl`: a positive force extends the corner (deflection
    /// decreases), a negative one compresses it. The full limit until the
    /// corner is within `travel_margin` of the travel limit, then falling
    /// linearly to zero at the limit.
    fn allowed(&self, f: f64, defl: f64) -> f64 {
        let p = &self.params;
        let room = if f > 0.0 {
            p.travel_limit + defl
        } else {
            p.travel_limit - defl
        };
        p.force_max * (room / p.travel_margin).clamp(0.0, 1.0)
    }

    /// Clamp a force to what the travel at `defl` allows.
    fn gate(&self, f: f64, defl: f64) -> f64 {
        let a = self.allowed(f, defl);
        f.clamp(-a, a)
    }

    /// The normalised nose-up moment demand for a pitch and pitch rate.
    pub fn demand_for(&self, pitch: f64, pitch_rate: f64) -> f64 {
        self.demand_toward(self.target, pitch, pitch_rate)
    }

    /// The pitch the controller drives the body to at `time`: the scheduled
    /// target, or in the approach phase `approach_target` if more nose-up.
    pub fn target_at(&self, time: f64) -> f64 {
        self.params
            .approach_target_at(time, self.target)
            .unwrap_or(self.target)
    }

    fn demand_toward(&self, target: f64, pitch: f64, pitch_rate: f64) -> f64 {
        let p = &self.params;
        let e = (pitch - target) / p.error_range();
        let r = pitch_rate / p.pitch_rate_range;
        self.engine.evaluate(e, r).clamp(-1.0, 1.0)
    }

    /// Hold the inputs over `[time, time + h)`: the samples that fall inside
    /// decide, the actuators advance between them.
    pub fn step(&mut self, time: f64, h: f64, inputs: &AsInputs) {
        let mut schedule = self.schedule;
        schedule.run(&mut Ecu { ctrl: self, inputs }, time, h);
        self.schedule = schedule;
    }

    /// One sample: the demand and the corner commands it gives.
    fn sample(&mut self, time: f64, inputs: &AsInputs) -> Command {
        let p = self.params;
        let active = p.mode != Mode::Passive && inputs.enable && time >= p.activation_time - 1e-12;
        let finite = inputs.pitch.is_finite() && inputs.pitch_rate.is_finite();
        self.target_in_use = self.target_at(time);
        let demand = if active && p.in_crash_window(time) {
            1.0
        } else if active && finite {
            self.demand_toward(self.target_in_use, inputs.pitch, inputs.pitch_rate)
        } else {
            0.0
        };
        self.demand = demand;
        let mut forces = [0.0; 4];
        for (k, &front) in FRONT.iter().enumerate() {
            let d = inputs.susp_defl[k];
            self.defl[k] = if d.is_finite() { d } else { 0.0 };
            let sign = if front { 1.0 } else { -1.0 };
            forces[k] = self.gate(sign * demand * p.force_max, self.defl[k]);
        }
        Command { demand, forces }
    }

    fn advance(&mut self, dt: f64) {
        let tau = self.params.response_time;
        for (f, &cmd) in self.force.iter_mut().zip(&self.command) {
            *f = lag_step(*f, cmd, tau, dt);
        }
    }
}

/// The active suspension with the inputs held over one communication step.
struct Ecu<'a> {
    ctrl: &'a mut PitchController,
    inputs: &'a AsInputs,
}

impl Sampled for Ecu<'_> {
    type Command = Command;
    fn advance(&mut self, dt: f64) {
        self.ctrl.advance(dt);
    }
    fn sample(&mut self, time: f64) -> Command {
        self.ctrl.sample(time, self.inputs)
    }
    fn apply(&mut self, c: Command) {
        self.ctrl.command = c.forces;
    }
    fn refresh(&mut self) {
        let c = &mut *self.ctrl;
        for k in 0..4 {
            c.output[k] = c.gate(c.force[k], c.defl[k]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn level() -> AsInputs {
        AsInputs {
            pitch: 0.0,
            pitch_rate: 0.0,
            susp_defl: [0.0; 4],
            enable: true,
        }
    }

    fn settle(c: &mut PitchController, inputs: &AsInputs, seconds: f64) {
        let n = (seconds / 1e-3) as usize;
        for i in 0..n {
            c.step(i as f64 * 1e-3, 1e-3, inputs);
        }
    }

    /// Pitch moment of the corner forces, positive nose down (the plant's
    /// convention): front forces up lift the nose.
    fn moment(f: [f64; 4]) -> f64 {
        -(f[0] + f[1]) * 1.185 + (f[2] + f[3]) * 1.58
    }

    #[test]
    fn anti_pitch_opposes_nose_down() {
        let mut c = PitchController::new(AsParams::default()).unwrap();
        settle(
            &mut c,
            &AsInputs {
                pitch: 0.5_f64.to_radians(),
                ..level()
            },
            0.3,
        );
        let f = c.forces();
        assert!(
            f[0] > 0.0 && f[1] > 0.0 && f[2] < 0.0 && f[3] < 0.0,
            "{f:?}"
        );
        assert!(moment(f) < 0.0);
        assert!(
            f.iter().sum::<f64>().abs() < 1e-9,
            "a pure couple: no heave force"
        );
        // ... and nose up is opposed the other way round.
        settle(
            &mut c,
            &AsInputs {
                pitch: -0.5_f64.to_radians(),
                ..level()
            },
            0.3,
        );
        assert!(moment(c.forces()) > 0.0);
        // Level and still: no force.
        settle(&mut c, &level(), 0.5);
        assert!(c.forces().iter().all(|x| x.abs() < 1.0), "{:?}", c.forces());
    }

    #[test]
    fn under_pitch_pushes_nose_up_from_level_and_in_the_crash() {
        let p = AsParams {
            mode: Mode::UnderPitch,
            ..AsParams::default()
        };
        let mut c = PitchController::new(p).unwrap();
        assert!(c.target < 0.0);
        settle(&mut c, &level(), 0.3);
        assert!(moment(c.forces()) < 0.0, "nose-up moment from level");
        // At the target and still: (almost) no demand.
        let at_target = AsInputs {
            pitch: c.target,
            ..level()
        };
        settle(&mut c, &at_target, 0.5);
        assert!(c.demand.abs() < 1e-9);
        // Crash: large nose-down pitch and rate -> full nose-up moment.
        let crash = AsInputs {
            pitch: 8_f64.to_radians(),
            pitch_rate: 1.5,
            ..level()
        };
        settle(&mut c, &crash, 0.6);
        let f = c.forces();
        assert!(
            (f[0] - p.force_max).abs() < 1.0 && (f[3] + p.force_max).abs() < 1.0,
            "{f:?}"
        );
    }

    #[test]
    fn passive_and_disabled_give_no_force() {
        let crash = AsInputs {
            pitch: 0.1,
            pitch_rate: 1.0,
            susp_defl: [0.0; 4],
            enable: true,
        };
        let mut c = PitchController::new(AsParams {
            mode: Mode::Passive,
            ..AsParams::default()
        })
        .unwrap();
        settle(&mut c, &crash, 0.2);
        assert_eq!(c.forces(), [0.0; 4]);
        let mut c = PitchController::new(AsParams::default()).unwrap();
        settle(
            &mut c,
            &AsInputs {
                enable: false,
                ..crash
            },
            0.2,
        );
        assert_eq!(c.forces(), [0.0; 4]);
        let mut c = PitchController::new(AsParams {
            activation_time: 1.0,
            ..AsParams::default()
        })
        .unwrap();
        settle(&mut c, &crash, 0.5);
        assert_eq!(c.forces(), [0.0; 4]);
    }

    #[test]
    fn force_saturates_at_the_limit() {
        let p = AsParams {
            force_max: 1500.0,
            ..AsParams::default()
        };
        let mut c = PitchController::new(p).unwrap();
        let mut peak: f64 = 0.0;
        for i in 0..4000 {
            let x = i as f64 * 0.002;
            let inputs = AsInputs {
                pitch: 0.3 * x.sin(),
                pitch_rate: 5.0 * (3.0 * x).cos(),
                ..level()
            };
            c.step(i as f64 * 1e-3, 1e-3, &inputs);
            for f in c.forces() {
                assert!(f.abs() <= p.force_max);
                peak = peak.max(f.abs());
            }
        }
        assert!(peak > 0.99 * p.force_max, "the limit is reached: {peak}");
    }

    #[test]
    fn respects_travel_limit() {
        let p = AsParams::default();
        let mut c = PitchController::new(p).unwrap();
        // Nose down: wants front up (extension) and rear down (compression).
        let nose_down = AsInputs {
            pitch: 3_f64.to_radians(),
            ..level()
        };
        settle(&mut c, &nose_down, 0.3);
        assert!(c.forces()[0] > 0.9 * p.force_max);
        // Front right fully extended, rear left fully compressed: those two
        // corners must stop pushing further at once; the others keep going.
        let at_limit = AsInputs {
            susp_defl: [-p.travel_limit, 0.0, 0.0, p.travel_limit + 0.02],
            ..nose_down
        };
        c.step(0.3, 1e-3, &at_limit);
        let f = c.forces();
        assert_eq!(f[0], 0.0);
        assert_eq!(f[3], 0.0);
        assert!(
            f[1] > 0.9 * p.force_max && f[2] < -0.9 * p.force_max,
            "{f:?}"
        );
        // The opposite direction stays allowed at a limit: front fully
        // compressed can still push the body up.
        let compressed = AsInputs {
            susp_defl: [p.travel_limit + 0.05; 4],
            ..nose_down
        };
        settle(&mut c, &compressed, 0.3);
        assert!(c.forces()[0] > 0.9 * p.force_max && c.forces()[2] == 0.0);
        // Half way into the margin, half the force.
        let mut c = PitchController::new(AsParams {
            response_time: 0.0,
            ..p
        })
        .unwrap();
        let half = AsInputs {
            susp_defl: [-p.travel_limit + 0.5 * p.travel_margin, 0.0, 0.0, 0.0],
            ..nose_down
        };
        c.step(0.0, 1e-3, &half);
        let f = c.forces();
        assert!((f[0] - 0.5 * f[1]).abs() < 1e-9, "{f:?}");
    }

    #[test]
    fn actuator_lag_is_first_order() {
        let p = AsParams {
            response_time: 0.04,
            ..AsParams::default()
        };
        let mut c = PitchController::new(p).unwrap();
        let big = AsInputs {
            pitch: 10_f64.to_radians(),
            ..level()
        };
        // One response time after a full step: 1 - 1/e of the limit, for
        // 1 ms and 2 ms sampling alike.
        for h in [1e-3, 2e-3] {
            let mut c2 = c.clone();
            let n = (p.response_time / h).round() as usize;
            for i in 0..n {
                c2.step(i as f64 * h, h, &big);
            }
            let expected = p.force_max * (1.0 - (-1.0_f64).exp());
            assert!(
                (c2.forces()[0] - expected).abs() < 1e-6 * p.force_max,
                "h {h}: {}",
                c2.forces()[0]
            );
        }
        c.step(0.0, 1e-3, &big);
        assert!(c.forces()[0] < 0.05 * p.force_max, "no instant response");
    }

    #[test]
    fn target_schedule() {
        // The schedule of docs/paper-checks.md section 4, -(v - 10) / 31 deg with
        // v in km/h, expressed in the parameters; floored at
        // target_pitch_min.
        for (kmh, deg) in [
            (25.0, -15.0 / 31.0),
            (55.0, -45.0 / 31.0),
            (85.0, -75.0 / 31.0),
            (5.0, 0.0),
        ] {
            let p = AsParams {
                mode: Mode::UnderPitch,
                impact_speed: kmh / 3.6,
                target_pitch_gain: (3.6_f64 / 31.0).to_radians(),
                target_pitch_offset_speed: 10.0 / 3.6,
                target_pitch_knee_speed: 0.0,
                target_pitch_min: -4.0_f64.to_radians(),
                ..AsParams::default()
            };
            assert!(
                (p.target().to_degrees() - deg).abs() < 1e-9,
                "{kmh}: {}",
                p.target().to_degrees()
            );
        }
        let p = AsParams {
            mode: Mode::UnderPitch,
            impact_speed: 200.0,
            ..AsParams::default()
        };
        assert_eq!(p.target(), p.target_pitch_min);
        // a knee at 60 km/h: by hand, -(v - 8) / 21.2 deg below it (the
        // default 0.17 deg per m/s above 8 km/h), 1 deg per m/s more above it
        let at = |kmh: f64| {
            AsParams {
                mode: Mode::UnderPitch,
                impact_speed: kmh / 3.6,
                target_pitch_knee_speed: 60.0 / 3.6,
                target_pitch_min: -4.0_f64.to_radians(),
                ..AsParams::default()
            }
            .target()
            .to_degrees()
        };
        let below = |kmh: f64| -0.17 * (kmh - 8.0) / 3.6;
        assert!((at(55.0) - below(55.0)).abs() < 1e-9);
        assert!((at(60.0) - below(60.0)).abs() < 1e-9);
        assert!((at(62.0) - (below(62.0) - 2.0 / 3.6)).abs() < 1e-9);
        assert_eq!(at(70.0), -4.0);
        // the defaults: no knee, capped at -1.5 deg (from 40 km/h on)
        let default_at = |kmh: f64| {
            AsParams {
                mode: Mode::UnderPitch,
                impact_speed: kmh / 3.6,
                ..AsParams::default()
            }
            .target()
            .to_degrees()
        };
        assert!((default_at(25.0) - below(25.0)).abs() < 1e-9);
        assert!((default_at(70.0) + 1.5).abs() < 1e-9);
        let fixed = AsParams {
            mode: Mode::UnderPitch,
            target_pitch_gain: 0.0,
            target_pitch: -0.02,
            ..AsParams::default()
        };
        assert_eq!(fixed.target(), -0.02);
        assert_eq!(
            AsParams {
                mode: Mode::AntiPitch,
                ..fixed
            }
            .target(),
            0.0
        );
    }

    #[test]
    fn anti_pitch_error_range_schedule() {
        let base = AsParams::default();
        let range = |mode, kmh: f64| {
            AsParams {
                mode,
                impact_speed: kmh / 3.6,
                ..base
            }
            .error_range()
        };
        // Widened linearly below error_range_speed, unchanged above it.
        let expected =
            base.pitch_error_range + base.error_range_slope * (base.error_range_speed - 25.0 / 3.6);
        assert!((range(Mode::AntiPitch, 25.0) - expected).abs() < 1e-15);
        assert!(range(Mode::AntiPitch, 25.0) > range(Mode::AntiPitch, 40.0));
        let top = base.error_range_speed * 3.6;
        assert_eq!(range(Mode::AntiPitch, top), base.pitch_error_range);
        assert_eq!(range(Mode::AntiPitch, top + 30.0), base.pitch_error_range);
        // Not in under-pitch, and not without a known impact speed.
        assert_eq!(range(Mode::UnderPitch, 25.0), base.pitch_error_range);
        assert_eq!(range(Mode::AntiPitch, 0.0), base.pitch_error_range);
        // The same error asks for less moment in a milder crash.
        let demand = |kmh: f64| {
            PitchController::new(AsParams {
                impact_speed: kmh / 3.6,
                ..base
            })
            .unwrap()
            .demand_for(0.4_f64.to_radians(), 0.0)
        };
        assert!(
            demand(25.0) < 0.5 * demand(70.0),
            "{} {}",
            demand(25.0),
            demand(70.0)
        );
        assert!(AsParams {
            error_range_slope: -1e-3,
            ..base
        }
        .validate()
        .is_err());
    }

    #[test]
    fn crash_window_holds_full_nose_up_around_the_impact() {
        let p = AsParams::default();
        assert!(p.crash_modes & 1 != 0 && p.crash_modes & 2 == 0);
        let mut c = PitchController::new(p).unwrap();
        // Level and still: no demand before the window ...
        let before = ((p.impact_time - p.crash_lead) / 1e-3).round() as usize - 1;
        for i in 0..before {
            c.step(i as f64 * 1e-3, 1e-3, &level());
        }
        assert!(c.demand.abs() < 1e-9);
        assert!(c.forces().iter().all(|f| f.abs() < 1.0));
        // ... full nose-up demand inside it, whatever the measurements ...
        let crash_end = ((p.impact_time + p.crash_hold) / 1e-3).round() as usize;
        for i in before + 1..crash_end {
            c.step(i as f64 * 1e-3, 1e-3, &level());
            assert_eq!(c.demand, 1.0, "t = {}", i as f64 * 1e-3);
        }
        let f = c.forces();
        assert!(
            f[0] > 0.9 * p.force_max && f[2] < -0.9 * p.force_max,
            "{f:?}"
        );
        // ... and the fuzzy engine again afterwards.
        c.step(crash_end as f64 * 1e-3, 1e-3, &level());
        assert!(c.demand.abs() < 1e-9);
        // Not in under-pitch with the default modes; with bit 2 it is.
        for (modes, expect) in [(1, false), (2, true), (3, true), (0, false)] {
            let up = AsParams {
                mode: Mode::UnderPitch,
                crash_modes: modes,
                ..p
            };
            assert_eq!(up.in_crash_window(p.impact_time), expect, "{modes}");
        }
        // Unknown impact time: no window; bad settings rejected.
        let unknown = AsParams {
            impact_time: 0.0,
            ..p
        };
        assert!(!unknown.in_crash_window(0.0) && !unknown.in_crash_window(1.5));
        for bad in [
            AsParams {
                crash_modes: 4,
                ..p
            },
            AsParams {
                crash_lead: -0.1,
                ..p
            },
            AsParams {
                impact_time: f64::NAN,
                ..p
            },
        ] {
            assert!(bad.validate().is_err());
        }
    }

    // `pitch_plane` and `DIVE`, shared with examples/as_scan_ranges.rs
    include!("active_suspension_pitch_plane.rs");

    /// The pitch-plane body of `pitch_plane` under a Jacobi master with
    /// communication step `h` (the forces of the step's start held over
    /// it, 10 us integration steps): pitch and pitch rate after `seconds`.
    fn pitch_plane_jacobi(params: AsParams, h: f64, seconds: f64) -> (f64, f64) {
        let (lf, lr, iyy) = (1.185, 1.58, 1490.0);
        let (kf, kr, cf, cr) = (18250.0, 13750.0, 500.0, 425.0);
        let mut c = PitchController::new(params).unwrap();
        let (mut th, mut om) = (0.0, 0.0);
        let dt = 1e-5;
        let per_step = (h / dt).round() as usize;
        for i in 0..(seconds / h).round() as usize {
            let f = c.forces();
            let (df, dr) = (lf * th, -lr * th);
            let inputs = AsInputs {
                pitch: th,
                pitch_rate: om,
                susp_defl: [df, df, dr, dr],
                enable: true,
            };
            c.step(i as f64 * h, h, &inputs);
            for _ in 0..per_step {
                let susp = -2.0 * (kf * lf * th + cf * lf * lf * om)
                    - 2.0 * (kr * lr * th + cr * lr * lr * om);
                let act = -(f[0] + f[1]) * lf + (f[2] + f[3]) * lr;
                om += dt * (DIVE + susp + act) / iyy;
                th += dt * om;
            }
        }
        (th, om)
    }

    #[test]
    fn the_body_sees_the_same_forces_for_steps_that_divide_the_period() {
        // The controller's own 1 ms clock: under-pitch and anti-pitch through
        // the crash window, 1, 1/2 and 1/4 ms communication steps, the same
        // trajectory (up to the rounding of the body's own integration).
        for mode in [Mode::AntiPitch, Mode::UnderPitch] {
            let p = AsParams {
                mode,
                impact_time: 0.3,
                ..AsParams::default()
            };
            let reference = pitch_plane_jacobi(p, 1e-3, 0.6);
            assert!(reference.0.abs() > 1e-4, "{mode:?}: the body moves");
            for h in [5e-4, 2.5e-4] {
                let (th, om) = pitch_plane_jacobi(p, h, 0.6);
                assert!(
                    (th - reference.0).abs() < 1e-10 && (om - reference.1).abs() < 1e-8,
                    "{mode:?}, h {h}: {:?} vs {reference:?}",
                    (th, om)
                );
            }
        }
    }

    #[test]
    fn closed_loop_against_braking_dive() {
        // Static dive on the passive suspension: DIVE / pitch stiffness.
        let k_pitch = 2.0 * (18250.0 * 1.185f64.powi(2) + 13750.0 * 1.58f64.powi(2));
        let dive = DIVE / k_pitch;
        let (lo, hi) = pitch_plane(
            AsParams {
                mode: Mode::Passive,
                ..AsParams::default()
            },
            3.0,
        );
        assert!(lo > 0.5 * dive && hi < 1.5 * dive, "the dive is real");
        // Anti-pitch for a severe crash (base error range): settled (no
        // limit cycle) and close to level. No crash here, so no crash window.
        let severe = AsParams {
            impact_speed: 70.0 / 3.6,
            impact_time: 0.0,
            ..AsParams::default()
        };
        let (lo, hi) = pitch_plane(severe, 2.0);
        assert!(
            hi - lo < 0.1_f64.to_radians() && hi.abs().max(lo.abs()) < 0.25 * dive,
            "anti-pitch {} .. {} deg vs dive {} deg",
            lo.to_degrees(),
            hi.to_degrees(),
            dive.to_degrees()
        );
        // For a mild crash the hold is softer: settled too, nose-down by
        // more, but still well below the passive dive (slower: 3 s to settle).
        let (mlo, mhi) = pitch_plane(
            AsParams {
                impact_speed: 25.0 / 3.6,
                ..severe
            },
            3.0,
        );
        assert!(
            mhi - mlo < 0.1_f64.to_radians() && mlo > hi && mhi < 0.75 * dive,
            "mild anti-pitch {} .. {} deg",
            mlo.to_degrees(),
            mhi.to_degrees()
        );
        // Under-pitch: settled, nose-up, near the target (no impact time, so
        // no approach phase).
        let p = AsParams {
            mode: Mode::UnderPitch,
            impact_time: 0.0,
            ..AsParams::default()
        };
        let (lo, hi) = pitch_plane(p, 2.0);
        assert!(
            hi - lo < 0.1_f64.to_radians() && hi < 0.75 * p.target(),
            "under-pitch {} .. {} deg vs target {} deg",
            lo.to_degrees(),
            hi.to_degrees(),
            p.target().to_degrees()
        );
    }

    /// Under-pitch with an approach phase: 40 km/h, 0.05 s per m/s, so
    /// 0.625 s before the impact at 85 km/h (by hand: 0.05 x (85 - 40) / 3.6).
    fn approaching(kmh: f64, rate: f64) -> PitchController {
        PitchController::new(AsParams {
            mode: Mode::UnderPitch,
            impact_speed: kmh / 3.6,
            approach_speed: 40.0 / 3.6,
            approach_time_gain: 0.05,
            approach_time_max: 1.5,
            approach_rate: rate,
            ..AsParams::default()
        })
        .unwrap()
    }

    #[test]
    fn approach_phase_length_below_and_above_its_speed_and_without_an_impact() {
        // the defaults, by hand: 0.055 s per m/s above 40 km/h, at most 0.6 s
        let at = |kmh: f64, impact_time: f64| {
            AsParams {
                mode: Mode::UnderPitch,
                impact_speed: kmh / 3.6,
                impact_time,
                ..AsParams::default()
            }
            .approach_time()
        };
        assert!((at(55.0, 1.5) - 0.055 * 15.0 / 3.6).abs() < 1e-12);
        assert_eq!(at(85.0, 1.5), 0.6);
        assert_eq!(at(40.0, 1.5), 0.0);
        assert_eq!(at(85.0, 0.0), 0.0, "no impact time, no approach");
        assert_eq!(at(0.0, 1.5), 0.0, "measured schedule, no approach");
        let off = AsParams {
            mode: Mode::UnderPitch,
            impact_speed: 85.0 / 3.6,
            approach_time_gain: 0.0,
            ..AsParams::default()
        };
        assert_eq!(off.approach_time(), 0.0);
        assert!(!off.in_approach(1.49));
        let c = approaching(39.0, 0.0);
        assert_eq!(c.params.approach_time(), 0.0);
        assert_eq!(c.target_at(1.6), c.target);
        // anti-pitch never approaches
        let mut a = approaching(85.0, 0.0);
        a.params.mode = Mode::AntiPitch;
        assert_eq!(a.params.approach_time(), 0.0);
    }

    #[test]
    fn approach_phase_steps_to_its_target_and_holds_it_through_the_crash() {
        let c = approaching(85.0, 0.0);
        let lead = c.params.approach_time();
        assert!((lead - 0.625).abs() < 1e-12, "{lead}");
        let start = c.params.impact_time - lead;
        assert_eq!(c.target_at(start - 1e-3), c.target);
        assert_eq!(c.target_at(start), c.params.approach_target);
        assert_eq!(
            c.target_at(c.params.impact_time + 0.05),
            c.params.approach_target
        );
        // a schedule already beyond approach_target keeps its own
        let mut deep = approaching(85.0, 0.0);
        deep.target = -5.0_f64.to_radians();
        assert_eq!(deep.target_at(1.5), deep.target);
    }

    #[test]
    fn approach_phase_ramps_at_its_rate() {
        let rate = 2.0_f64.to_radians();
        let mut c = approaching(85.0, rate);
        c.target = -1.5_f64.to_radians();
        let start = c.params.impact_time - c.params.approach_time();
        let after = c.target_at(start + 0.25);
        assert!((after - (c.target - 0.25 * rate)).abs() < 1e-12);
        assert_eq!(c.target_at(start + 100.0), c.params.approach_target);
    }

    #[test]
    fn approach_parameters_are_checked() {
        for p in [
            AsParams {
                approach_speed: -1.0,
                ..AsParams::default()
            },
            AsParams {
                approach_time_gain: -0.1,
                ..AsParams::default()
            },
            AsParams {
                approach_rate: -0.1,
                ..AsParams::default()
            },
            AsParams {
                approach_target: 0.01,
                ..AsParams::default()
            },
            AsParams {
                approach_rate: f64::NAN,
                ..AsParams::default()
            },
        ] {
            assert!(p.validate().is_err(), "{p:?}");
        }
    }

    /// With several bad parameters the one checked first is named, and
    /// fixing it names the next.
    #[test]
    fn several_bad_parameters_are_reported_in_check_order() {
        let mut p = AsParams {
            force_max: -1.0,
            crash_modes: 7,
            approach_target: 0.1,
            ..AsParams::default()
        };
        p.rules[0][0] = 5;
        assert_eq!(
            p.validate().unwrap_err().to_string(),
            "force_max must be >= 0"
        );
        p.force_max = 1000.0;
        assert_eq!(
            p.validate().unwrap_err().to_string(),
            "crash_modes must be 0 (none), 1 (anti-pitch), 2 (under-pitch) or 3 (both), got 7"
        );
        p.crash_modes = 1;
        assert_eq!(
            p.validate().unwrap_err().to_string(),
            "approach_target must be <= 0 (nose-up)"
        );
        p.approach_target = 0.0;
        assert_eq!(
            p.validate().unwrap_err().to_string(),
            "rule outputs must be -2 .. 2 (NB .. PB), got 5"
        );
        p.rules[0][0] = 0;
        p.validate().unwrap();
    }

    #[test]
    fn approach_target_drives_the_demand_to_full_nose_up() {
        // the body held at the schedule's -1.5 deg: no demand before the
        // approach (error 0, rate 0), full nose-up in it (error 2.5 deg >
        // the 0.5 deg range)
        let mut c = approaching(85.0, 0.0);
        c.target = -1.5_f64.to_radians();
        let held = AsInputs {
            pitch: c.target,
            ..level()
        };
        c.step(0.0, 1e-3, &held);
        assert!(c.demand.abs() < 1e-9, "{}", c.demand);
        c.step(1.0, 1e-3, &held);
        assert!((c.demand - 1.0).abs() < 1e-9, "{}", c.demand);
        assert_eq!(c.target_in_use, c.params.approach_target);
    }
}
