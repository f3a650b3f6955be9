//! One co-simulation run of a case: building the coupled system from the
//! FMUs, the pre-impact solve, the crash run and its stop rule.

use super::cases::{Case, Scenario};
use super::error::{OverrideError, RunError, UnknownName};
use super::profile::{self, Meter, Phase};
use super::signals as sig;
use super::solve::{self, PreImpact, Solution};
use super::Job;
use crate::master::{
    Causality, Error, FirstInputs, Fmu, Mapping, ScalarVariable, Slave, System, SystemState,
    VarKind,
};
use std::path::Path;
use std::sync::Arc;

pub use super::rules::{
    CONTACT_ITERATIONS, CONTACT_TIME_TOLERANCE, FAR_AWAY, SPEED_REQUIRED, SPEED_TOLERANCE,
    SPEED_USABLE, T_IMPACT,
};

/// When a crash run ends. The car has "come to rest" when, after the
/// contact has begun and ended, pitch rate and yaw rate are below
/// `rate_limit` (2 deg/s: the anti-pitch suspension holds the body in a
/// slow limit cycle of about 1.5 deg/s, level for every purpose of the
/// study) and the longitudinal deceleration below `decel_limit`
/// at every communication point for `hold` seconds (a free-rolling car
/// that rebounds keeps rolling backwards at constant speed, so the rule is
/// on accelerations and rotation rates, not on speed). `t_max` caps the run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RestRule {
    pub rate_limit: f64,
    pub decel_limit: f64,
    pub hold: f64,
    pub t_max: f64,
}

impl Default for RestRule {
    fn default() -> Self {
        RestRule {
            rate_limit: 2.0 / sig::DEG,
            decel_limit: 0.02,
            hold: 0.2,
            t_max: 6.5,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum End {
    Rest(RestRule),
    /// Fixed end time (for comparisons with masters that have no stop rule).
    At(f64),
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Communication step [s].
    pub step: f64,
    pub end: End,
    pub first_inputs: FirstInputs,
    /// A wall-time limit on everything run with these settings (the batch
    /// engine's per-point limit); None: no limit.
    pub deadline: Option<Deadline>,
}

impl Default for Settings {
    fn default() -> Self {
        Settings {
            step: 1e-3,
            end: End::Rest(RestRule::default()),
            first_inputs: FirstInputs::Outputs,
            deadline: None,
        }
    }
}

/// A wall-time limit: checked at every communication point of every
/// co-simulation of a run (the initial-speed solve included).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Deadline {
    pub at: std::time::Instant,
    /// The limit it was set from [s], for the message.
    pub limit_s: f64,
}

impl Deadline {
    /// `limit_s` seconds from now.
    pub fn after(limit_s: f64) -> Deadline {
        let now = std::time::Instant::now();
        let at = std::time::Duration::try_from_secs_f64(limit_s)
            .ok()
            .and_then(|d| now.checked_add(d))
            .unwrap_or(now);
        Deadline { at, limit_s }
    }

    fn check(deadline: Option<Deadline>, t: f64) -> Result<(), Error> {
        match deadline {
            Some(d) if std::time::Instant::now() >= d.at => Err(Error::new(format!(
                "wall-time limit of {} s reached (at t = {t} s of a co-simulation); \
                 the point was stopped",
                num_text(d.limit_s)
            ))),
            _ => Ok(()),
        }
    }
}

/// The smallest and largest communication step, as multiples of the
/// plant's DefaultExperiment stepSize (1 ms): a step far below what the
/// plant resolves only multiplies the steps (1e-12 s would be 5e12 of them),
/// one far above it skips the crash (it lasts 60-80 ms) and the
/// controllers' 1 ms samples.
pub const STEP_RANGE_FACTORS: (f64, f64) = (1e-2, 10.0);
/// The latest end of a run (`--t-end`, `--t-max`), as a multiple of the
/// plant's DefaultExperiment stopTime (3.5 s).
pub const END_FACTOR: f64 = 20.0;

/// A number as a user reads it: `1e-12` rather than `0.000000000001`.
pub fn num_text(x: f64) -> String {
    if x != 0.0 && x.is_finite() && (x.abs() < 1e-4 || x.abs() >= 1e7) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// The bounds `check_settings` applies with `plant`'s description:
/// (step min, step max, latest end) [s].
pub fn settings_bounds(plant: &crate::master::ModelInfo) -> (f64, f64, f64) {
    let step = plant.default_step.filter(|h| *h > 0.0).unwrap_or(1e-3);
    let stop = plant.default_stop.filter(|t| *t > 0.0).unwrap_or(3.5);
    (
        step * STEP_RANGE_FACTORS.0,
        step * STEP_RANGE_FACTORS.1,
        stop * END_FACTOR,
    )
}

/// Run settings no run can finish with (`run::check_settings`); `option`
/// is the setting's name as the caller's user spells it (`--step`,
/// `step`), and the message gives the bounds, so a caller may clamp.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SettingsError {
    /// The communication step is not finite or outside `lo ..= hi`.
    #[error(
        "{option} {}: the communication step must be within {} ... {} s \
         (1/100 to 10 times the plant's step size of its modelDescription)",
        num_text(*.step), num_text(*.lo), num_text(*.hi)
    )]
    Step {
        option: String,
        step: f64,
        lo: f64,
        hi: f64,
    },
    /// The end time is not finite, not after the impact (plus one step),
    /// or beyond `latest`.
    #[error(
        "{option} {}: the run must end after the impact at {T_IMPACT} s and by {latest} s \
         ({END_FACTOR} times the plant's stop time of its modelDescription)",
        num_text(*.end)
    )]
    End {
        option: String,
        end: f64,
        latest: f64,
    },
}

/// Refuse settings no run can finish with: a step outside `settings_bounds`
/// or not finite, an end time that is not finite, comes before the impact
/// at T_IMPACT, or lies beyond the latest end. `names` are the step's and
/// the two end times' names as the caller's user spells them
/// (`--step`, `--t-end`, `--t-max` or `step`, `t_end`, `t_max`).
pub fn check_settings(
    settings: &Settings,
    plant: &crate::master::ModelInfo,
    names: [&str; 3],
) -> Result<(), SettingsError> {
    let (lo, hi, end_max) = settings_bounds(plant);
    let h = settings.step;
    if !(h.is_finite() && (lo..=hi).contains(&h)) {
        return Err(SettingsError::Step {
            option: names[0].to_string(),
            step: h,
            lo,
            hi,
        });
    }
    let (t, name) = match settings.end {
        End::At(t) => (t, names[1]),
        End::Rest(r) => (r.t_max, names[2]),
    };
    if !(t.is_finite() && t > T_IMPACT + h && t <= end_max) {
        return Err(SettingsError::End {
            option: name.to_string(),
            end: t,
            latest: end_max,
        });
    }
    Ok(())
}

/// Which of our controllers a user's FMU replaces.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    Abs,
    Suspension,
}

impl Role {
    pub fn component(self) -> &'static str {
        match self {
            Role::Abs => sig::ABS,
            Role::Suspension => sig::SUSPENSION,
        }
    }
}

pub struct Replacement {
    pub role: Role,
    pub fmu: Arc<Fmu>,
    /// Connections and parameters for it; inputs it leaves unconnected fall
    /// back to coupling by equal names.
    pub mapping: Mapping,
}

/// The FMUs of the study, loaded once and shared by all runs.
pub struct FmuSet {
    pub plant: Arc<Fmu>,
    pub abs: Arc<Fmu>,
    pub suspension: Arc<Fmu>,
    pub replacement: Option<Replacement>,
    /// Parameter values the user sets on every run, as
    /// (component.variable, value); set last, so they win over the case's.
    pub overrides: Vec<(String, f64)>,
}

/// The FMI version a study runs its own three FMUs in (`study --fmi`):
/// the same models, tables and results, through fmi2* or fmi3* calls.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FmiVersion {
    #[default]
    V2,
    V3,
}

impl FmiVersion {
    /// `--fmi`'s value: "2" or "3".
    pub fn parse(s: &str) -> Result<FmiVersion, UnknownName> {
        match s {
            "2" | "2.0" => Ok(FmiVersion::V2),
            "3" | "3.0" => Ok(FmiVersion::V3),
            other => Err(UnknownName::FmiVersion(other.to_string())),
        }
    }

    /// The standard's name, as modelDescription.xml spells it.
    pub fn name(self) -> &'static str {
        match self {
            FmiVersion::V2 => "2.0",
            FmiVersion::V3 => "3.0",
        }
    }

    /// Where `package` writes this version's FMUs, under the FMI 2.0 folder.
    pub fn default_dir(self, fmi2_dir: &Path) -> std::path::PathBuf {
        match self {
            FmiVersion::V2 => fmi2_dir.to_path_buf(),
            FmiVersion::V3 => fmi2_dir.join("fmi3"),
        }
    }
}

impl FmuSet {
    /// Our three FMUs from `dir`, each of whatever FMI version it is.
    pub fn load(dir: &Path) -> Result<FmuSet, Error> {
        Ok(FmuSet {
            plant: Fmu::load(&dir.join(sig::PLANT_FMU))?,
            abs: Fmu::load(&dir.join(sig::ABS_FMU))?,
            suspension: Fmu::load(&dir.join(sig::SUSPENSION_FMU))?,
            replacement: None,
            overrides: Vec::new(),
        })
    }

    /// `load`, refusing any of the three that is not FMI `version`: a
    /// study asked to run through FMI 3.0 must not silently run 2.0.
    pub fn load_version(dir: &Path, version: FmiVersion) -> Result<FmuSet, Error> {
        let set = FmuSet::load(dir)?;
        for fmu in [&set.plant, &set.abs, &set.suspension] {
            if fmu.is_fmi3() != (version == FmiVersion::V3) {
                return Err(Error::new(format!(
                    "{} is an FMI {} FMU, not FMI {} (FMI 2.0 FMUs are in fmus/, FMI 3.0 ones in fmus/fmi3/)",
                    fmu.source.display(),
                    fmu.info.fmi_version,
                    version.name()
                )));
            }
        }
        Ok(set)
    }

    /// Set `overrides` after checking that each names a parameter or
    /// variable of one of our three FMUs (component.variable) and that its
    /// value is one the variable can take (type, min/max: `check_value`),
    /// so that a study bound to fail stops before it starts.
    pub fn set_overrides(&mut self, overrides: Vec<(String, f64)>) -> Result<(), OverrideError> {
        for (name, value) in &overrides {
            let (component, variable) = name.split_once('.').unwrap_or((name, ""));
            let fmu = match component {
                sig::PLANT => &self.plant,
                sig::ABS => &self.abs,
                sig::SUSPENSION => &self.suspension,
                _ => return Err(OverrideError::UnknownComponent { name: name.clone() }),
            };
            let Some(var) = fmu.info.variable(variable) else {
                return Err(OverrideError::UnknownVariable {
                    name: name.clone(),
                    model: fmu.info.model_name.clone(),
                    variable: variable.to_string(),
                });
            };
            if let Some(option) = set_by_the_study(component, variable) {
                return Err(OverrideError::SetByTheStudy {
                    name: name.clone(),
                    variable: variable.to_string(),
                    option,
                });
            }
            if !matches!(var.causality.as_str(), "parameter" | "input") {
                return Err(OverrideError::NotSettable {
                    name: name.clone(),
                    value: *value,
                    model: fmu.info.model_name.clone(),
                    variable: variable.to_string(),
                    causality: var.causality,
                });
            }
            if let Err(reason) = var.check_value(*value) {
                return Err(OverrideError::BadValue {
                    name: name.clone(),
                    value: *value,
                    model: fmu.info.model_name.clone(),
                    reason,
                });
            }
        }
        self.overrides = overrides;
        Ok(())
    }

    /// The FMU a mapping's component names: the user's for the role it
    /// replaces, else ours.
    fn mapped_fmu(&self, component: &str) -> Option<&Arc<Fmu>> {
        let user = self
            .replacement
            .as_ref()
            .filter(|r| r.role.component() == component);
        match (component, user) {
            (_, Some(r)) => Some(&r.fmu),
            (sig::PLANT, None) => Some(&self.plant),
            (sig::ABS, None) => Some(&self.abs),
            (sig::SUSPENSION, None) => Some(&self.suspension),
            _ => None,
        }
    }

    /// Refuse, before any run, a user's controller and mapping that cannot
    /// do what they say: a connection naming an unknown component or
    /// variable, or not from an output to an input; a `set` line on a
    /// parameter the study sets itself or with a value the variable cannot
    /// take; and a controller that drives none of the plant inputs the
    /// controller it replaces drives (it would run the case uncontrolled
    /// under our controller's name). The reason is a message naming the
    /// mapping line's port and what to change: the study prints it and
    /// stops, and no caller does anything else with it.
    pub fn check_replacement(&self) -> Result<(), String> {
        let Some(r) = &self.replacement else {
            return Ok(());
        };
        let role = r.role.component();
        let var = |port: &crate::master::Port| -> Result<(&Arc<Fmu>, &ScalarVariable), String> {
            let fmu = self.mapped_fmu(&port.component).ok_or_else(|| {
                format!(
                    "mapping: {port}: unknown component {:?} (components: {}, {}, {})",
                    port.component,
                    sig::PLANT,
                    sig::ABS,
                    sig::SUSPENSION
                )
            })?;
            let v = fmu.info.variable(&port.variable).ok_or_else(|| {
                format!(
                    "mapping: {port}: {} has no variable {:?}",
                    fmu.info.model_name, port.variable
                )
            })?;
            Ok((fmu, v))
        };
        for (from, to) in &r.mapping.connections {
            let (_, f) = var(from)?;
            let (_, t) = var(to)?;
            if f.causality != Causality::Output || t.causality != Causality::Input {
                return Err(format!(
                    "mapping: {from} -> {to}: connects an output to an input \
                     ({from} is {}, {to} is {})",
                    f.causality, t.causality
                ));
            }
        }
        for (port, value) in &r.mapping.parameters {
            let (fmu, v) = var(port)?;
            if let Some(option) = set_by_the_study(&port.component, &port.variable) {
                return Err(format!(
                    "mapping: set {port}: the study sets {} itself on every run ({option})",
                    port.variable
                ));
            }
            if !matches!(v.causality.as_str(), "parameter" | "input") {
                return Err(format!(
                    "mapping: set {port}: {} is {}, not a parameter",
                    port.variable, v.causality
                ));
            }
            v.check_value(*value).map_err(|e| {
                format!(
                    "mapping: set {port} = {value}: {e} ({})",
                    fmu.info.model_name
                )
            })?;
        }
        // the plant inputs our controller of this role drives (by equal names)
        let ours = match r.role {
            Role::Abs => &self.abs,
            Role::Suspension => &self.suspension,
        };
        let plant_input = |name: &str| {
            self.plant
                .info
                .variable(name)
                .is_some_and(|v| v.causality == Causality::Input)
        };
        let replaced: Vec<&str> = ours
            .info
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output && plant_input(&v.name))
            .map(|v| v.name.as_str())
            .collect();
        let mapped: Vec<&str> = r
            .mapping
            .connections
            .iter()
            .filter(|(f, t)| f.component == role && t.component == sig::PLANT)
            .map(|(_, t)| t.variable.as_str())
            .collect();
        let by_name = r
            .fmu
            .info
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Output && plant_input(&v.name))
            .map(|v| v.name.as_str());
        let drives: Vec<&str> = mapped.iter().copied().chain(by_name).collect();
        if !replaced.iter().any(|n| drives.contains(n)) {
            return Err(format!(
                "{} ({}) drives none of the plant inputs our {role} drives ({}): \
                 connect its outputs to them in the mapping (`{role}.out -> plant.{}`)",
                r.fmu.source.display(),
                r.fmu.info.model_name,
                replaced.join(", "),
                replaced.first().copied().unwrap_or("input")
            ));
        }
        Ok(())
    }

    /// Whether the FMUs of `sys` can save and restore their states; if one
    /// cannot (canGetAndSetFMUstate="false", e.g. a user's controller), the
    /// runs that would continue from saved states run from t = 0 instead,
    /// which the log says once per process.
    pub fn states_usable(&self, sys: &System) -> bool {
        static SAID: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);
        if sys.can_get_and_set_state() {
            return true;
        }
        if !SAID.swap(true, std::sync::atomic::Ordering::Relaxed) {
            let which: Vec<String> = [&self.plant, &self.abs, &self.suspension]
                .into_iter()
                .chain(self.replacement.as_ref().map(|r| &r.fmu))
                .filter(|f| !f.info.can_get_and_set_fmu_state)
                .map(|f| f.source.display().to_string())
                .collect();
            eprintln!(
                "note: {} cannot save its FMU state (canGetAndSetFMUstate is not \"true\"): \
                 crash runs are simulated from t = 0 instead of continuing from a saved approach",
                which.join(", ")
            );
        }
        false
    }

    /// Whether runs may go in parallel threads.
    pub fn allows_parallel_instances(&self) -> bool {
        let mut all = vec![&self.plant, &self.abs, &self.suspension];
        if let Some(r) = &self.replacement {
            all.push(&r.fmu);
        }
        all.iter()
            .all(|f| !f.info.can_be_instantiated_only_once_per_process)
    }

    /// Components (name, FMU) of a case.
    pub fn components(&self, case: Case) -> Vec<(&'static str, Arc<Fmu>)> {
        let pick = |role: Role, ours: &Arc<Fmu>| match &self.replacement {
            Some(r) if r.role == role => r.fmu.clone(),
            _ => ours.clone(),
        };
        let mut v = vec![(sig::PLANT, self.plant.clone())];
        if case.uses_abs() {
            v.push((sig::ABS, pick(Role::Abs, &self.abs)));
        }
        if case.suspension_mode().is_some() {
            v.push((sig::SUSPENSION, pick(Role::Suspension, &self.suspension)));
        }
        v
    }

    /// Instantiate and connect the case's system and set its parameters
    /// (not yet initialized).
    pub fn build(
        &self,
        scenario: Scenario,
        case: Case,
        speed_kmh: f64,
        v0: f64,
        d0: f64,
    ) -> Result<System, Error> {
        let mut slaves = Vec::new();
        for (name, fmu) in self.components(case) {
            let mut slave = Slave::instantiate(&fmu, name, true)?;
            slave.log_all_but_calls()?;
            slaves.push(slave);
        }
        let mut sys = System::new(slaves)?;
        if let Some(r) = &self.replacement {
            let present = |c: &str| self.components(case).iter().any(|(n, _)| *n == c);
            for (from, to) in &r.mapping.connections {
                if present(&from.component) && present(&to.component) {
                    sys.connect(from, to)?;
                }
            }
        }
        sys.connect_by_name()?;
        for (name, value) in self.parameters(scenario, case, speed_kmh, v0, d0) {
            let (c, v) = name
                .split_once('.')
                .expect("parameter names are component.variable");
            sys.slave_mut(c)?.set_by_name(v, value)?;
        }
        Ok(sys)
    }

    /// Parameters of a case as (component.variable, value), in the order they
    /// are set; also written into the SSP files.
    pub fn parameters(
        &self,
        scenario: Scenario,
        case: Case,
        speed_kmh: f64,
        v0: f64,
        d0: f64,
    ) -> Vec<(String, f64)> {
        let mut p = vec![
            (
                format!("{}.{}", sig::PLANT, sig::P_SCENARIO),
                scenario.plant_code() as f64,
            ),
            (format!("{}.{}", sig::PLANT, sig::P_V0), v0),
            (format!("{}.{}", sig::PLANT, sig::P_D0), d0),
        ];
        let replaced = |role: Role| {
            self.replacement
                .as_ref()
                .map(|r| r.role == role)
                .unwrap_or(false)
        };
        if let Some(mode) = case.suspension_mode() {
            if !replaced(Role::Suspension) {
                p.push((format!("{}.{}", sig::SUSPENSION, sig::AS_MODE), mode as f64));
                if self
                    .suspension
                    .info
                    .variable(sig::AS_IMPACT_SPEED)
                    .is_some()
                {
                    p.push((
                        format!("{}.{}", sig::SUSPENSION, sig::AS_IMPACT_SPEED),
                        speed_kmh / 3.6,
                    ));
                }
            }
        }
        if let Some(r) = &self.replacement {
            let present = self
                .components(case)
                .iter()
                .any(|(n, _)| *n == r.role.component());
            for (port, value) in &r.mapping.parameters {
                if present || port.component == sig::PLANT {
                    p.push((port.to_string(), *value));
                }
            }
        }
        let present = self.components(case);
        for (name, value) in &self.overrides {
            let component = name.split_once('.').map(|(c, _)| c).unwrap_or("");
            if present.iter().any(|(n, _)| *n == component) {
                p.push((name.clone(), *value));
            }
        }
        p
    }
}

/// Number of communication steps to reach `t` (times are k * h, never
/// accumulated, so every master computes the same communication points).
pub fn steps_to(t: f64, h: f64) -> u64 {
    (t / h).round() as u64
}

/// One run of the study and what it runs on: the FMUs, the case
/// (scenario, VDCS case, nominal impact speed) and the master's settings.
/// Every step of a run (the initial-speed solve, the barrier placement, the
/// crash run) takes it, so they cannot disagree on any of them.
#[derive(Clone, Copy)]
pub struct RunSpec<'a> {
    pub fmus: &'a FmuSet,
    pub job: Job,
    pub settings: &'a Settings,
}

impl<'a> RunSpec<'a> {
    pub fn new(fmus: &'a FmuSet, job: Job, settings: &'a Settings) -> Self {
        RunSpec {
            fmus,
            job,
            settings,
        }
    }

    /// The case's system built, with initial conditions `v0` and `d0`,
    /// and initialized at t = 0.
    fn start(&self, v0: f64, d0: f64) -> Result<System, Error> {
        let Job {
            scenario,
            case,
            speed_kmh,
        } = self.job;
        let _meter = Meter::new(Phase::Setup);
        let mut sys = self.fmus.build(scenario, case, speed_kmh, v0, d0)?;
        sys.set_first_inputs(self.settings.first_inputs);
        sys.initialize(0.0, None)?;
        Ok(sys)
    }
}

/// Co-simulate the case up to the nominal impact time with the barrier far
/// away: speed and travelled distance then, for the solver.
pub fn pre_impact(spec: &RunSpec, v0: f64) -> Result<PreImpact, Error> {
    let mut sys = spec.start(v0, FAR_AWAY)?;
    let h = spec.settings.step;
    let n = steps_to(T_IMPACT, h);
    let mut meter = Meter::new(Phase::Solve);
    for k in 0..n {
        Deadline::check(spec.settings.deadline, k as f64 * h)?;
        profile::step(&mut meter, &mut sys, k as f64 * h, h)?;
    }
    let plant = sys.slave(sig::PLANT)?;
    let speed = plant.get_by_name(sig::SPEED)?;
    let travelled = FAR_AWAY - plant.get_by_name(sig::DISTANCE)?;
    sys.terminate()?;
    Ok(PreImpact { speed, travelled })
}

/// Time of first contact with the barrier at `d0` (the plant's
/// `impact_time`, located inside its steps), running no further than
/// needed.
pub fn first_contact(spec: &RunSpec, v0: f64, d0: f64) -> Result<f64, RunError> {
    Ok(approach_checked(spec, v0, d0, Keep::Nothing)?.impact_time)
}

/// `approach` to first contact within 2 T_IMPACT, which must come.
fn approach_checked(spec: &RunSpec, v0: f64, d0: f64, keep: Keep) -> Result<Approach, RunError> {
    let limit = steps_to(2.0 * T_IMPACT, spec.settings.step);
    let a = approach(spec, v0, d0, limit, keep)?;
    if a.impact_time < 0.0 {
        return Err(RunError::NoContact {
            job: spec.job,
            within: 2.0 * T_IMPACT,
            d0,
        });
    }
    Ok(a)
}

/// What an `approach` keeps besides the system just after the contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Keep {
    Nothing,
    /// The FMU states at the last communication point before the contact
    /// (when every FMU can save its state), to run the crash from there
    /// again later (`Approach::crash_again`).
    States,
}

/// A run's co-simulation from t = 0 up to first contact: the system just
/// after the communication step in which the plant saw the contact, the
/// history recorded so far, and, if asked for, the FMU states at the last
/// communication point before that step. The crash run continues from it
/// (`finish`), so the approach the barrier placement has simulated is not
/// simulated again; up to the contact a crash run is that very
/// co-simulation, so the result is the same to the last bit.
pub struct Approach {
    sys: System,
    recorder: Recorder,
    /// The communication point the system is at (time k h).
    k: u64,
    /// The plant's impact_time there; < 0: no contact within the limit.
    pub impact_time: f64,
    /// States at point `saved_k` = k - 1, the last before the contact.
    saved: Option<(SystemState, u64)>,
    /// The system has left point `k` (a `crash_again` ran).
    moved: bool,
    v0: f64,
    d0: f64,
}

/// The plant's outputs the approach watches: impact_time, the gap to the
/// barrier and the speed.
struct Watch {
    vrs: [u32; 3],
    values: [f64; 3],
}

impl Watch {
    fn new(plant: &Fmu) -> Result<Watch, Error> {
        let vr = |n: &str| plant.variable(n).map(|v| v.value_reference);
        Ok(Watch {
            vrs: [vr(sig::IMPACT_TIME)?, vr(sig::DISTANCE)?, vr(sig::SPEED)?],
            values: [0.0; 3],
        })
    }

    /// Read the plant: (impact_time, gap, speed).
    fn read(&mut self, sys: &System) -> Result<[f64; 3], Error> {
        sys.slave(sig::PLANT)?
            .get_real(&self.vrs, &mut self.values)?;
        Ok(self.values)
    }
}

/// Steps of margin for saving the states before the contact: the gap
/// closes by about speed x step per step (a pitching body adds its nose's
/// vertical travel, a few percent of that), so a gap below this many steps'
/// travel may close within the next step.
const SAVE_MARGIN_STEPS: f64 = 3.0;

/// Co-simulate from t = 0 with the barrier at `d0` until the plant reports
/// the first contact, or for `limit` steps, recording the crash run's
/// history on the way (see `Approach`).
pub fn approach(
    spec: &RunSpec,
    v0: f64,
    d0: f64,
    limit: u64,
    keep: Keep,
) -> Result<Approach, Error> {
    let mut sys = spec.start(v0, d0)?;
    let h = spec.settings.step;
    let mut recorder = Recorder::new(&spec.fmus.plant);
    let mut watch = Watch::new(&spec.fmus.plant)?;
    let save = keep == Keep::States && spec.fmus.states_usable(&sys);
    let mut saved: Option<(SystemState, u64)> = None;
    recorder.record(&sys, 0.0)?;
    let mut k = 0u64;
    let mut impact_time = -1.0;
    let mut meter = Meter::new(Phase::Approach);
    while k < limit {
        if save {
            let [_, gap, speed] = watch.read(&sys)?;
            if gap <= SAVE_MARGIN_STEPS * speed.abs() * h {
                if let Some((old, _)) = saved.take() {
                    sys.free_states(old)?;
                }
                saved = Some((sys.get_states()?, k));
            }
        }
        Deadline::check(spec.settings.deadline, k as f64 * h)?;
        profile::step(&mut meter, &mut sys, k as f64 * h, h)?;
        k += 1;
        recorder.record(&sys, k as f64 * h)?;
        impact_time = watch.read(&sys)?[0];
        if impact_time >= 0.0 {
            break;
        }
    }
    // Only the states of the point right before the contact step are of use.
    if let Some((st, at)) = saved.take() {
        if impact_time >= 0.0 && at + 1 == k {
            saved = Some((st, at));
        } else {
            sys.free_states(st)?;
        }
    }
    Ok(Approach {
        sys,
        recorder,
        k,
        impact_time,
        saved,
        moved: false,
        v0,
        d0,
    })
}

impl Approach {
    /// Whether it kept the states before the contact (`Keep::States`).
    pub fn has_states(&self) -> bool {
        self.saved.is_some()
    }

    /// The initial conditions it was run with.
    pub fn initial(&self) -> (f64, f64) {
        (self.v0, self.d0)
    }

    /// The crash run: continue from the contact until the car is at rest.
    pub fn finish(mut self, spec: &RunSpec, solution: Solution) -> Result<RunResult, RunError> {
        let r = if self.moved {
            self.crash_again(spec, solution, &[])
                .ok_or_else(|| Error::new("an approach without states ran twice"))??
        } else {
            continue_crash(spec, solution, &mut self.sys, self.recorder, self.k)?
        };
        self.sys.terminate()?;
        Ok(r)
    }

    /// The crash run again from the states saved before the contact (the
    /// FMUs go back there; the approach stays usable for another run), with
    /// the plant's tunable parameters in `retune` (`plant.name`, value) set
    /// there: they act only after contact, so the run is the one started
    /// with them from t = 0. None when no states were kept.
    pub fn crash_again(
        &mut self,
        spec: &RunSpec,
        solution: Solution,
        retune: &[(String, f64)],
    ) -> Option<Result<RunResult, RunError>> {
        let (states, at) = self.saved.as_ref()?;
        let at = *at;
        self.moved = true;
        if let Err(e) = self.sys.set_states(states) {
            return Some(Err(e.into()));
        }
        for (name, x) in retune {
            let (component, variable) = name.split_once('.').unwrap_or((sig::PLANT, name));
            let set = self
                .sys
                .slave_mut(component)
                .and_then(|p| p.set_by_name(variable, *x));
            if let Err(e) = set {
                return Some(Err(e.into()));
            }
        }
        let recorder = self.recorder.up_to(at);
        Some(continue_crash(spec, solution, &mut self.sys, recorder, at))
    }
}

/// Initial speed and barrier distance of a run: the speed at T_IMPACT is
/// the nominal one (pre-impact runs with the barrier far away), and the
/// barrier is placed so that the first rail touches it at T_IMPACT. The
/// travelled distance alone is not enough: a pitched body reaches the
/// barrier with its upper (nose down) or lower (nose up) rail a few mm
/// before its centre line does.
pub fn solve_case(spec: &RunSpec) -> Result<Solution, RunError> {
    solve_case_with_hint(spec, None)
}

/// `solve_case`, trying `hint` first: the initial speed solved for the same
/// case and speed in another scenario. Before the contact the scenario
/// plays no part, so one pre-impact run at the hint normally shows it
/// meets the tolerance; if not, the solver starts from scratch as without
/// a hint (the hint's run is counted, nothing else of it is used).
pub fn solve_case_with_hint(spec: &RunSpec, hint: Option<Hint>) -> Result<Solution, RunError> {
    Ok(solve_case_keeping(spec, hint, Keep::Nothing)?.0)
}

/// `solve_case_with_hint`, handing back the approach of the barrier
/// placement whose first contact met the tolerance (a crash run continues
/// from it), with what `keep` asks for.
pub fn solve_case_keeping(
    spec: &RunSpec,
    hint: Option<Hint>,
    keep: Keep,
) -> Result<(Solution, Approach), RunError> {
    let s = solve_speed_with_hint(spec, hint)?;
    place_barrier(s, spec.job, |s, _| {
        let a = approach_checked(spec, s.v0, s.d0, keep)?;
        Ok((a.impact_time, a))
    })
}

/// Correct the barrier distance until first contact is at T_IMPACT.
/// `contact(s, i)` runs iteration i with the solution `s` and returns the
/// first-contact time with whatever else that run produced, which is handed
/// back with the solution that met the tolerance.
fn place_barrier<T>(
    mut s: Solution,
    job: Job,
    mut contact: impl FnMut(&Solution, usize) -> Result<(f64, T), RunError>,
) -> Result<(Solution, T), RunError> {
    for i in 0..CONTACT_ITERATIONS {
        let (t, produced) = contact(&s, i)?;
        let late = t - T_IMPACT;
        if late.abs() < CONTACT_TIME_TOLERANCE {
            return Ok((s, produced));
        }
        s.d0 -= s.speed * late;
        s.evaluations += 1;
    }
    Err(RunError::ContactNotPlaced { job })
}

/// What another scenario's solve of the same case and speed found: its
/// initial speed and the speed at T_IMPACT it accepted there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hint {
    pub v0: f64,
    pub speed: f64,
}

impl Hint {
    pub fn of(s: &Solution) -> Hint {
        Hint {
            v0: s.v0,
            speed: s.speed,
        }
    }
}

/// The initial-speed part of `solve_case_with_hint` (d0 = travelled distance).
/// The hint is taken when its pre-impact run meets the tolerance, or gives
/// the very speed (to the bit) the other scenario's solve accepted there:
/// then this scenario's response is that one's, and so would be its solve
/// (where the ABS staircase leaves no initial speed within the tolerance,
/// that solve ends in the 200-run scan, which would only be repeated).
pub fn solve_speed_with_hint(spec: &RunSpec, hint: Option<Hint>) -> Result<Solution, RunError> {
    let v_nominal = spec.job.speed_kmh / 3.6;
    let mut hinted = None;
    let mut spent = 0;
    if let Some(h) = hint {
        let p = pre_impact(spec, h.v0)?;
        spent = 1;
        let same = p.speed.to_bits() == h.speed.to_bits();
        if (p.speed - v_nominal).abs() < SPEED_TOLERANCE || same {
            hinted = Some(Solution {
                v0: h.v0,
                d0: p.travelled,
                speed: p.speed,
                evaluations: 1,
            });
        }
    }
    let s = match hinted {
        Some(s) => s,
        None => {
            let mut s =
                solve::solve_initial_speed(v_nominal, SPEED_TOLERANCE, SPEED_USABLE, |v0| {
                    pre_impact(spec, v0)
                })
                .map_err(|source| RunError::InitialSpeed {
                    job: spec.job,
                    source,
                })?;
            s.evaluations += spent;
            s
        }
    };
    Ok(s)
}

/// The maxima of one run (SI units, as the plant reports them).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Maxima {
    pub crush: f64,
    pub decel_g: f64,
    pub pitch: f64,
    pub pitch_acc: f64,
    pub yaw: f64,
    pub yaw_rate: f64,
    pub yaw_acc: f64,
    /// Largest |energy residual| / initial kinetic energy (NaN for a plant
    /// without the output).
    pub energy_residual: f64,
}

/// A recorded time history: column names and one row per communication
/// point (time first).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct History {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
    /// Trailing columns left out of the CSV file (`signals::DRAWN`).
    pub in_memory_only: usize,
}

impl History {
    pub fn column(&self, name: &str) -> Option<Vec<(f64, f64)>> {
        let i = self.columns.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| (r[0], r[i])).collect())
    }

    pub fn write_csv(&self, path: &Path) -> std::io::Result<()> {
        use std::io::Write;
        let mut w = std::io::BufWriter::new(std::fs::File::create(path)?);
        let n = self.columns.len().saturating_sub(self.in_memory_only);
        writeln!(w, "{}", self.columns[..n].join(","))?;
        for r in &self.rows {
            let cells: Vec<String> = r[..n].iter().map(|x| format!("{x:e}")).collect();
            writeln!(w, "{}", cells.join(","))?;
        }
        w.flush()
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct RunResult {
    pub scenario: Scenario,
    pub case: Case,
    pub speed_kmh: f64,
    pub solution: Solution,
    pub maxima: Maxima,
    /// First contact as the plant saw it.
    pub impact_time: f64,
    pub impact_speed: f64,
    pub end_time: f64,
    /// Whether the rest rule ended the run (false: t_max or a fixed end).
    pub came_to_rest: bool,
    pub history: History,
}

impl RunResult {
    /// The run it is the result of.
    pub fn job(&self) -> Job {
        Job {
            scenario: self.scenario,
            case: self.case,
            speed_kmh: self.speed_kmh,
        }
    }

    /// How far the impact speed the plant saw is from the nominal [m/s].
    pub fn impact_speed_off(&self) -> f64 {
        self.impact_speed - self.speed_kmh / 3.6
    }
}

/// Records the time history of a crash run: the plant's `signals::HISTORY`
/// columns, then its `signals::DRAWN` ones (kept in memory only), at each
/// communication point.
struct Recorder {
    /// (column, variable, scale factor) of each recorded plant variable.
    recorded: Vec<(&'static str, ScalarVariable, f64)>,
    /// One fmi2GetReal per step for the Real columns (the rest one by
    /// one): the history costs the plant 2 calls per step instead of 12.
    real_cols: Vec<usize>,
    real_vrs: Vec<u32>,
    real_values: Vec<f64>,
    history: History,
}

impl Recorder {
    /// The columns the plant has (a user's plant may lack some).
    fn new(plant: &Fmu) -> Recorder {
        let present = |list: &'static [(&'static str, &'static str, f64)]| {
            list.iter()
                .filter_map(|(col, name, f)| {
                    plant.info.variable(name).map(|v| (*col, v.clone(), *f))
                })
                .collect::<Vec<_>>()
        };
        let drawn = present(sig::DRAWN);
        let mut recorded = present(sig::HISTORY);
        let mut history = History {
            columns: vec!["time_s".to_string()],
            rows: Vec::new(),
            in_memory_only: drawn.len(),
        };
        recorded.extend(drawn);
        history
            .columns
            .extend(recorded.iter().map(|(c, _, _)| c.to_string()));
        let real_cols: Vec<usize> = (0..recorded.len())
            .filter(|&i| recorded[i].1.kind == VarKind::Real)
            .collect();
        let real_vrs: Vec<u32> = real_cols
            .iter()
            .map(|&i| recorded[i].1.value_reference)
            .collect();
        Recorder {
            recorded,
            real_cols,
            real_values: vec![0.0; real_vrs.len()],
            real_vrs,
            history,
        }
    }

    /// A copy holding the rows of communication points 0..=k only.
    fn up_to(&self, k: u64) -> Recorder {
        let mut history = History {
            columns: self.history.columns.clone(),
            rows: self.history.rows[..(k as usize + 1).min(self.history.rows.len())].to_vec(),
            in_memory_only: self.history.in_memory_only,
        };
        history.rows.reserve(self.history.rows.capacity());
        Recorder {
            recorded: self.recorded.clone(),
            real_cols: self.real_cols.clone(),
            real_vrs: self.real_vrs.clone(),
            real_values: self.real_values.clone(),
            history,
        }
    }

    /// Append the row of time `t`.
    fn record(&mut self, sys: &System, t: f64) -> Result<(), Error> {
        let plant = sys.slave(sig::PLANT)?;
        plant.get_real(&self.real_vrs, &mut self.real_values)?;
        let mut row = vec![0.0; self.recorded.len() + 1];
        row[0] = t;
        for (&i, &x) in self.real_cols.iter().zip(&self.real_values) {
            row[i + 1] = x * self.recorded[i].2;
        }
        for (i, (_, v, f)) in self.recorded.iter().enumerate() {
            if v.kind != VarKind::Real {
                row[i + 1] = plant.get_as_f64(v)? * f;
            }
        }
        self.history.rows.push(row);
        Ok(())
    }
}

/// Applies the `RestRule` at each communication point: counts the points
/// in a row at which the car is still after the contact, and says when
/// they span the rule's `hold`. With a fixed end (`rule` None) the car is
/// never at rest.
struct RestDetector {
    rule: Option<RestRule>,
    /// Value references of impact_time, pitch_rate, yaw_rate, decel_g.
    vrs: [u32; 4],
    contact: ScalarVariable,
    hold_steps: u64,
    quiet: u64,
}

impl RestDetector {
    fn new(plant: &Fmu, rule: Option<RestRule>, h: f64) -> Result<RestDetector, Error> {
        let var = |n: &str| plant.variable(n).cloned();
        let (contact, pitch_rate, yaw_rate, decel, impact_time) = (
            var(sig::CONTACT)?,
            var(sig::PITCH_RATE)?,
            var(sig::YAW_RATE)?,
            var(sig::DECEL_G)?,
            var(sig::IMPACT_TIME)?,
        );
        Ok(RestDetector {
            rule,
            vrs: [
                impact_time.value_reference,
                pitch_rate.value_reference,
                yaw_rate.value_reference,
                decel.value_reference,
            ],
            contact,
            hold_steps: rule.map(|r| steps_to(r.hold, h)).unwrap_or(0),
            quiet: 0,
        })
    }

    /// Take the communication point just reached; true once the car has
    /// been at rest for `hold`.
    fn at_rest(&mut self, sys: &System) -> Result<bool, Error> {
        let Some(r) = self.rule else {
            return Ok(false);
        };
        let p = sys.slave(sig::PLANT)?;
        let mut x = [0.0; 4];
        p.get_real(&self.vrs, &mut x)?;
        let [impact_time, pitch_rate, yaw_rate, decel] = x;
        let after_contact = impact_time >= 0.0 && p.get_as_f64(&self.contact)? < 0.5;
        let still = pitch_rate.abs() < r.rate_limit
            && yaw_rate.abs() < r.rate_limit
            && decel.abs() < r.decel_limit;
        self.quiet = if after_contact && still {
            self.quiet + 1
        } else {
            0
        };
        Ok(self.quiet >= self.hold_steps)
    }
}

/// The rest rule of an end, if any, and the number of steps that ends the
/// run at the latest.
fn end_rule(end: End, h: f64) -> (u64, Option<RestRule>) {
    match end {
        End::Rest(r) => (steps_to(r.t_max, h), Some(r)),
        End::At(t) => (steps_to(t, h), None),
    }
}

/// The crash run: from the trigger until the car is at rest.
pub fn crash_run(spec: &RunSpec, solution: Solution) -> Result<RunResult, RunError> {
    let (n_max, _) = end_rule(spec.settings.end, spec.settings.step);
    approach(spec, solution.v0, solution.d0, n_max, Keep::Nothing)?.finish(spec, solution)
}

/// The crash run from communication point `k` of `sys` (the history
/// recorded up to there in `recorder`) until the car is at rest or the
/// end: the rest rule is applied from point k on (before the contact it
/// never counts a point, so the points of the approach need no check).
fn continue_crash(
    spec: &RunSpec,
    solution: Solution,
    sys: &mut System,
    mut recorder: Recorder,
    mut k: u64,
) -> Result<RunResult, RunError> {
    let h = spec.settings.step;
    let (n_max, rule) = end_rule(spec.settings.end, h);
    let mut rest = RestDetector::new(&spec.fmus.plant, rule, h)?;
    let mut came_to_rest = k > 0 && k <= n_max && rest.at_rest(sys)?;
    let mut meter = Meter::new(Phase::Approach);
    while k < n_max && !came_to_rest {
        Deadline::check(spec.settings.deadline, k as f64 * h)?;
        profile::step(&mut meter, sys, k as f64 * h, h)?;
        k += 1;
        recorder.record(sys, k as f64 * h)?;
        came_to_rest = rest.at_rest(sys)?;
        if let Some(m) = &mut meter {
            let phase = phase_of(sys)?;
            if phase != m.phase() {
                m.switch(phase);
            }
        }
    }
    let (maxima, impact_time, impact_speed) = final_values(sys)?;
    let Job {
        scenario,
        case,
        speed_kmh,
    } = spec.job;
    Ok(RunResult {
        scenario,
        case,
        speed_kmh,
        solution,
        maxima,
        impact_time,
        impact_speed,
        end_time: k as f64 * h,
        came_to_rest,
        history: recorder.history,
    })
}

/// The phase of a crash run at the communication point `sys` is at (for
/// `profile`): before the contact, while a rail carries force, after.
fn phase_of(sys: &System) -> Result<Phase, Error> {
    let p = sys.slave(sig::PLANT)?;
    Ok(if p.get_by_name(sig::IMPACT_TIME)? < 0.0 {
        Phase::Approach
    } else if p.get_by_name(sig::CONTACT)? >= 0.5 {
        Phase::Crash
    } else {
        Phase::PostCrash
    })
}

/// The plant's maxima, impact time and impact speed at the end of a run.
fn final_values(sys: &System) -> Result<(Maxima, f64, f64), Error> {
    let p = sys.slave(sig::PLANT)?;
    let g = |n: &str| p.get_by_name(n);
    let maxima = Maxima {
        crush: g(sig::MAX_CRUSH)?,
        decel_g: g(sig::MAX_DECEL_G)?,
        pitch: g(sig::MAX_PITCH)?,
        pitch_acc: g(sig::MAX_PITCH_ACC)?,
        yaw: g(sig::MAX_YAW)?,
        yaw_rate: g(sig::MAX_YAW_RATE)?,
        yaw_acc: g(sig::MAX_YAW_ACC)?,
        energy_residual: g(sig::MAX_ENERGY_RESIDUAL).unwrap_or(f64::NAN),
    };
    Ok((maxima, g(sig::IMPACT_TIME)?, g(sig::IMPACT_SPEED)?))
}

/// Solve and run one case at one nominal impact speed.
pub fn run(spec: &RunSpec) -> Result<RunResult, RunError> {
    run_with_hint(spec, None)
}

/// `run` with a hint for the initial speed (see `solve_case_with_hint`).
pub fn run_with_hint(spec: &RunSpec, hint: Option<Hint>) -> Result<RunResult, RunError> {
    // As solve_case_with_hint, except that the crash run continues from the
    // barrier placement's last approach (the one whose contact met the
    // tolerance): up to the contact it is the same co-simulation.
    let (s, a) = solve_case_keeping(spec, hint, Keep::Nothing)?;
    let (n_max, _) = end_rule(spec.settings.end, spec.settings.step);
    let r = if a.k <= n_max {
        a.finish(spec, s)?
    } else {
        crash_run(spec, s)?
    };
    check_impact(&r)?;
    Ok(r)
}

/// The crash run itself must show the impact the solve aimed at: first
/// contact at T_IMPACT and the nominal speed then, as the plant saw them.
pub fn check_impact(r: &RunResult) -> Result<(), RunError> {
    let dv = r.impact_speed_off();
    if dv.is_nan() || dv.abs() >= SPEED_USABLE {
        return Err(RunError::ImpactSpeedOff {
            job: r.job(),
            impact_speed: r.impact_speed,
            off: dv,
        });
    }
    // The barrier is placed to CONTACT_TIME_TOLERANCE; allow for the
    // plant's event location.
    let dt = r.impact_time - T_IMPACT;
    if dt.is_nan() || dt.abs() >= 1e-6 {
        return Err(RunError::ContactTimeOff {
            job: r.job(),
            impact_time: r.impact_time,
        });
    }
    Ok(())
}

/// The option that sets a parameter the study owns (the impact-speed solve's
/// v0 and d0, the scenario, the suspension's mode and schedule), if it is one:
/// `--set` must not fight the study over it.
fn set_by_the_study(component: &str, variable: &str) -> Option<&'static str> {
    match (component, variable) {
        (sig::PLANT, sig::P_V0 | sig::P_D0) => Some("solved from --speeds"),
        (sig::PLANT, sig::P_SCENARIO) => Some("--scenarios"),
        (sig::SUSPENSION, sig::AS_MODE) => Some("--cases"),
        (sig::SUSPENSION, sig::AS_IMPACT_SPEED) => Some("--speeds"),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn result(impact_time: f64, impact_speed: f64) -> RunResult {
        RunResult {
            scenario: Scenario::Full,
            case: Case::Abs,
            speed_kmh: 36.0,
            solution: Solution {
                v0: 20.0,
                d0: 20.0,
                speed: 10.0,
                evaluations: 2,
            },
            maxima: Maxima::default(),
            impact_time,
            impact_speed,
            end_time: 3.0,
            came_to_rest: true,
            history: History::default(),
        }
    }

    #[test]
    fn the_impact_check_holds_the_run_to_the_usable_limit() {
        assert!(check_impact(&result(1.5, 10.0009)).is_ok());
        assert!(check_impact(&result(1.5 + 5e-7, 9.9991)).is_ok());
        // outside the requirement but usable: kept (the report lists it)
        assert!(check_impact(&result(1.5, 10.0011)).is_ok());
        assert!(check_impact(&result(1.5, 9.951)).is_ok());
        let e = check_impact(&result(1.5, 10.0501)).unwrap_err();
        assert!(
            matches!(e, RunError::ImpactSpeedOff { impact_speed, .. } if impact_speed == 10.0501),
            "{e}"
        );
        assert!(e.to_string().contains("off the nominal"), "{e}");
        let e = check_impact(&result(1.4994, 10.0)).unwrap_err();
        assert!(
            matches!(e, RunError::ContactTimeOff { impact_time, .. } if impact_time == 1.4994),
            "{e}"
        );
        assert!(e.to_string().contains("first contact"), "{e}");
        // No contact at all: the plant reports -1.
        assert!(matches!(
            check_impact(&result(-1.0, -1.0)),
            Err(RunError::ImpactSpeedOff { .. })
        ));
        assert!(matches!(
            check_impact(&result(f64::NAN, 10.0)),
            Err(RunError::ContactTimeOff { .. })
        ));
    }

    #[test]
    fn communication_points_are_counted_not_accumulated() {
        assert_eq!(steps_to(1.5, 1e-3), 1500);
        assert_eq!(steps_to(6.5, 1e-3), 6500);
        assert_eq!(steps_to(0.2, 1e-3), 200);
        assert_eq!(steps_to(1.5, 2e-3), 750);
    }
}
