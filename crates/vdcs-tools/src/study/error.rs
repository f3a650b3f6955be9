//! Why a run of the study, or a parameter override, was refused or failed:
//! values a caller can match on (a sweep retries a master failure but not
//! an impact the solve could not place), with the messages users see.

use super::rules::{CONTACT_ITERATIONS, T_IMPACT};
use super::signals as sig;
use super::solve::SolveError;
use super::Job;
use crate::master;
use crate::master::{Causality, ValueError};

/// A run that failed: its FMUs, the solve for its impact conditions, or
/// the impact check of its crash run.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The master or an FMU failed (instantiation, a plant that discards
    /// or errors in a step, a variable missing or unreadable).
    #[error(transparent)]
    Master(#[from] master::Error),
    /// No initial speed gives the nominal impact speed, or a pre-impact
    /// co-simulation failed on the way.
    #[error("{job}: {source}")]
    InitialSpeed {
        job: Job,
        source: SolveError<master::Error>,
    },
    /// The car did not reach the barrier at `d0` within `within` seconds.
    #[error("no contact within {within} s with d0 = {d0} m")]
    NoContact { job: Job, within: f64, d0: f64 },
    /// The barrier correction did not converge on first contact at T_IMPACT.
    #[error("{job}: first contact not placed at {t} s in {n} iterations", t = T_IMPACT, n = CONTACT_ITERATIONS)]
    ContactNotPlaced { job: Job },
    /// The crash run's impact speed, as the plant saw it, is beyond
    /// SPEED_USABLE of the nominal one (`off` [m/s], NaN without impact).
    #[error("{job}: impact speed {impact_speed} m/s is {off:e} m/s off the nominal")]
    ImpactSpeedOff {
        job: Job,
        impact_speed: f64,
        off: f64,
    },
    /// The crash run's first contact is not at T_IMPACT.
    #[error("{job}: first contact at {impact_time} s, not {t} s", t = T_IMPACT)]
    ContactTimeOff { job: Job, impact_time: f64 },
}

impl RunError {
    /// The run it is about, where the error knows it (a master error does not).
    pub fn job(&self) -> Option<Job> {
        match self {
            RunError::Master(_) => None,
            RunError::InitialSpeed { job, .. }
            | RunError::NoContact { job, .. }
            | RunError::ContactNotPlaced { job }
            | RunError::ImpactSpeedOff { job, .. }
            | RunError::ContactTimeOff { job, .. } => Some(*job),
        }
    }
}

/// A name the study does not know for one of its choices (a scenario, a
/// case, an FMI version), with the names it knows in the message.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum UnknownName {
    #[error("unknown scenario {0:?} (full, offset)")]
    Scenario(String),
    #[error("unknown case {0:?} (free_rolling, abs, anti_pitch, under_pitch)")]
    Case(String),
    /// `--fmi`'s value.
    #[error("--fmi {0:?}: 2 or 3")]
    FmiVersion(String),
}

/// A parameter override (`--set`, a sweep's `component.variable=value`)
/// refused before any run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum OverrideError {
    #[error("{name}: components are {p}, {a}, {s}", p = sig::PLANT, a = sig::ABS, s = sig::SUSPENSION)]
    UnknownComponent { name: String },
    #[error("{name}: {model} has no variable {variable:?}")]
    UnknownVariable {
        name: String,
        model: String,
        variable: String,
    },
    /// A parameter the study solves for or sets from its own options;
    /// `option` says which.
    #[error(
        "{name}: the study sets {variable} itself on every run ({option}); \
         an override would break what it solves for"
    )]
    SetByTheStudy {
        name: String,
        variable: String,
        option: &'static str,
    },
    /// A value the variable cannot take (type, min/max of the FMU's
    /// modelDescription, not finite).
    #[error("{name}={value}: {reason} ({model})")]
    BadValue {
        name: String,
        value: f64,
        model: String,
        reason: ValueError,
    },
    /// A variable that is neither a parameter nor an input (an output, a
    /// local ...): nothing the master may set.
    #[error(
        "{name}={value}: {variable} is {article} {causality}, not a parameter or an input ({model})",
        article = if *.causality == Causality::Output { "an" } else { "a" }
    )]
    NotSettable {
        name: String,
        value: f64,
        model: String,
        variable: String,
        causality: Causality,
    },
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::study::{Case, Scenario};

    fn job() -> Job {
        Job::new(Scenario::Offset, Case::UnderPitch, 55.0)
    }

    /// The texts users, the report and the Python scripts' messages know.
    #[test]
    fn run_errors_name_the_run_and_say_what_failed() {
        let text = |e: RunError| e.to_string();
        assert_eq!(
            text(RunError::ContactNotPlaced { job: job() }),
            "offset under_pitch 55 km/h: first contact not placed at 1.5 s in 10 iterations"
        );
        assert_eq!(
            text(RunError::NoContact {
                job: job(),
                within: 3.0,
                d0: 20.5
            }),
            "no contact within 3 s with d0 = 20.5 m"
        );
        assert_eq!(
            text(RunError::InitialSpeed {
                job: job(),
                source: SolveError::NoConvergence {
                    v0: 16.25,
                    residual: -0.5
                }
            }),
            "offset under_pitch 55 km/h: initial speed not found \
             (closest: v0 = 16.25 m/s, speed error -0.5 m/s)"
        );
        assert_eq!(
            text(RunError::ImpactSpeedOff {
                job: job(),
                impact_speed: 15.0,
                off: -0.25
            }),
            "offset under_pitch 55 km/h: impact speed 15 m/s is -2.5e-1 m/s off the nominal"
        );
        assert_eq!(
            text(RunError::ContactTimeOff {
                job: job(),
                impact_time: 1.25
            }),
            "offset under_pitch 55 km/h: first contact at 1.25 s, not 1.5 s"
        );
        let master = RunError::from(master::Error::new("plant: fmi2DoStep returned fmi2Discard"));
        assert_eq!(text(master), "plant: fmi2DoStep returned fmi2Discard");
    }

    #[test]
    fn a_run_error_knows_its_run_unless_the_master_failed() {
        assert_eq!(RunError::ContactNotPlaced { job: job() }.job(), Some(job()));
        assert_eq!(RunError::Master(master::Error::new("x")).job(), None);
    }

    #[test]
    fn override_errors_name_the_parameter_and_what_to_use_instead() {
        let e = OverrideError::UnknownComponent {
            name: "wheel.mu".into(),
        };
        assert_eq!(
            e.to_string(),
            "wheel.mu: components are plant, abs, suspension"
        );
        let e = OverrideError::UnknownVariable {
            name: "abs.nope".into(),
            model: "AbsController".into(),
            variable: "nope".into(),
        };
        assert_eq!(
            e.to_string(),
            "abs.nope: AbsController has no variable \"nope\""
        );
        let e = OverrideError::SetByTheStudy {
            name: "plant.v0".into(),
            variable: "v0".into(),
            option: "solved from --speeds",
        };
        assert_eq!(
            e.to_string(),
            "plant.v0: the study sets v0 itself on every run (solved from --speeds); \
             an override would break what it solves for"
        );
        let e = OverrideError::BadValue {
            name: "abs.mode".into(),
            value: 2.5,
            model: "AbsController".into(),
            reason: ValueError::NotInteger(2.5),
        };
        assert_eq!(
            e.to_string(),
            "abs.mode=2.5: 2.5 is not an Integer (AbsController)"
        );
        let e = OverrideError::NotSettable {
            name: "plant.pitch".into(),
            value: 1.0,
            model: "CrashPlant".into(),
            variable: "pitch".into(),
            causality: Causality::Output,
        };
        assert_eq!(
            e.to_string(),
            "plant.pitch=1: pitch is an output, not a parameter or an input (CrashPlant)"
        );
    }
}
