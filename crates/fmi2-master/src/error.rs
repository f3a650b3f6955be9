//! The master's errors, one variant per way a load, an instantiation, a call
//! or a coupling can fail, so a library user can tell them apart (retry a
//! step with a smaller h, report a missing variable, give up on a broken
//! .fmu) without parsing a message. The Display texts are the messages the
//! master has always printed: scripts and users read them.

use super::description::{Causality, DescriptionError};
use super::ffi;
use std::path::PathBuf;

/// An error of the master, with enough context to tell which FMU, instance
/// and call failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// The .fmu (or a folder to unpack it into) could not be opened or read.
    #[error("{}: {reason}", .path.display())]
    Load { path: PathBuf, reason: String },

    /// The archive opened but could not be extracted.
    #[error("unpacking {}: {reason}", .path.display())]
    Unpack { path: PathBuf, reason: String },

    /// No free folder under the temp dir to unpack an FMU into.
    #[error("no free folder for unpacking {stem} in {}", .dir.display())]
    NoUnpackFolder { stem: String, dir: PathBuf },

    /// modelDescription.xml is missing or not a description the master
    /// loads (`reason` says which way).
    #[error("{}: {reason}", .path.display())]
    Description {
        path: PathBuf,
        reason: DescriptionError,
    },

    /// The archive has no shared library for this platform.
    #[error("{}: no {}", .path.display(), .library.display())]
    MissingBinary { path: PathBuf, library: PathBuf },

    /// dlopen refused the shared library.
    #[error("dlopen {}: {reason}", .library.display())]
    Dlopen { library: PathBuf, reason: String },

    /// The library lacks an fmi2 function.
    #[error("{}: {reason}", .library.display())]
    MissingFunction { library: PathBuf, reason: String },

    /// fmi2GetVersion did not return "2.0" (fmi3GetVersion "3.0" for an
    /// FMI 3.0 FMU).
    #[error("{}: GetVersion returned {version:?}, not the version its modelDescription.xml declares", .library.display())]
    Version { library: PathBuf, version: String },

    /// A string handed to C holds a NUL byte (`what` names it).
    #[error("{what} holds NUL")]
    Nul { what: &'static str },

    /// fmi2Instantiate returned NULL; `messages` are what the FMU logged.
    #[error("fmi2Instantiate of {instance} ({model}) returned NULL: {}", .messages.join("; "))]
    Instantiate {
        instance: String,
        model: String,
        messages: Vec<String>,
    },

    /// A call other than fmi2DoStep returned fmi2Discard or worse;
    /// `messages` are the instance's last (up to 3) log messages.
    #[error("{instance}: {call} returned {}: {}", status_name_of(call, *.status), .messages.join("; "))]
    Status {
        instance: String,
        call: &'static str,
        status: ffi::Status,
        messages: Vec<String>,
    },

    /// DoStep (`call`: fmi2DoStep or fmi3DoStep) from `time` over `step`
    /// returned Discard or worse (FMI 3.0: or asked for an event, early
    /// return or the end of the simulation, which this master does not
    /// handle).
    #[error("{instance}: {call}(t = {time}, h = {step}) returned {}: {}", status_name_of(call, *.status), .messages.join("; "))]
    Step {
        instance: String,
        call: &'static str,
        time: f64,
        step: f64,
        status: ffi::Status,
        messages: Vec<String>,
    },

    /// The model declares no variable of that name.
    #[error("{model} has no variable {name:?}")]
    UnknownVariable { model: String, name: String },

    /// A String variable where a number was wanted.
    #[error("{instance}: {variable} is a String")]
    StringVariable { instance: String, variable: String },

    /// A value that is not a whole number for an Integer variable.
    #[error("{instance}: {variable} is an Integer, got {value}")]
    NotAnInteger {
        instance: String,
        variable: String,
        value: f64,
    },

    /// Two slaves of a system with the same name.
    #[error("two components named {name:?}")]
    DuplicateComponent { name: String },

    /// No slave of that name in the system.
    #[error("no component {name:?}")]
    UnknownComponent { name: String },

    /// A port that is not `component.variable`.
    #[error("{text:?} is not of the form component.variable")]
    BadPort { text: String },

    /// The source of a connection is not an output.
    #[error("{port} is not an output (causality {causality})")]
    NotAnOutput { port: String, causality: Causality },

    /// The destination of a connection is not an input.
    #[error("{port} is not an input (causality {causality})")]
    NotAnInput { port: String, causality: Causality },

    /// A connection between variables of different (or String) types.
    #[error("{from} ({from_kind:?}) cannot feed {to} ({to_kind:?})")]
    TypeMismatch {
        from: String,
        from_kind: super::VarKind,
        to: String,
        to_kind: super::VarKind,
    },

    /// An input that a connection already feeds.
    #[error("{to} is already fed by {from}")]
    AlreadyConnected { to: String, from: String },

    /// An input whose name is an output of several other components.
    #[error("{to}: output {name:?} of several components {components:?}")]
    AmbiguousSource {
        to: String,
        name: String,
        components: Vec<String>,
    },

    /// A line of a mapping file that is not of the expected form.
    #[error("{text:?}: expected {expected}")]
    Syntax {
        text: String,
        expected: &'static str,
    },

    /// A value in a mapping file that is not a number (or true/false).
    #[error("{text:?}: {reason}")]
    BadNumber { text: String, reason: String },

    /// An error at a (1-based) line of a mapping file.
    #[error("mapping line {line}: {error}")]
    MappingLine {
        line: usize,
        #[source]
        error: Box<Error>,
    },

    /// A failure described by its caller (the study's own checks), which
    /// has no variant of its own here.
    #[error("{0}")]
    Other(String),
}

/// The standard's name of `status` as the version of `call` (fmi2... or
/// fmi3...) spells it.
fn status_name_of(call: &str, status: ffi::Status) -> &'static str {
    if call.starts_with("fmi3") {
        crate::import3::status_name(status)
    } else {
        ffi::status_name(status)
    }
}

impl Error {
    /// An `Other` error: for callers on top of the master whose failures
    /// are not the master's.
    pub fn new(s: impl Into<String>) -> Error {
        Error::Other(s.into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn status_names_the_instance_call_status_and_last_messages() {
        let e = Error::Status {
            instance: "plant".into(),
            call: "fmi2SetReal",
            status: ffi::ERROR,
            messages: vec!["a".into(), "b".into()],
        };
        assert_eq!(e.to_string(), "plant: fmi2SetReal returned fmi2Error: a; b");
    }

    #[test]
    fn fmi3_calls_name_fmi3_statuses() {
        let e = Error::Step {
            instance: "abs".into(),
            call: "fmi3DoStep",
            time: 0.25,
            step: 0.001,
            status: ffi::ERROR,
            messages: vec!["why".into()],
        };
        assert_eq!(
            e.to_string(),
            "abs: fmi3DoStep(t = 0.25, h = 0.001) returned fmi3Error: why"
        );
        let e = Error::Status {
            instance: "plant".into(),
            call: "fmi3SetFloat64",
            status: ffi::DISCARD,
            messages: vec![],
        };
        assert_eq!(
            e.to_string(),
            "plant: fmi3SetFloat64 returned fmi3Discard: "
        );
    }

    #[test]
    fn step_names_time_and_step_as_before() {
        let e = Error::Step {
            instance: "abs".into(),
            call: "fmi2DoStep",
            time: 0.25,
            step: 0.001,
            status: ffi::DISCARD,
            messages: vec![],
        };
        assert_eq!(
            e.to_string(),
            "abs: fmi2DoStep(t = 0.25, h = 0.001) returned fmi2Discard: "
        );
    }

    #[test]
    fn mapping_line_wraps_its_cause() {
        let e = Error::MappingLine {
            line: 3,
            error: Box::new(Error::BadPort { text: "x".into() }),
        };
        assert_eq!(
            e.to_string(),
            "mapping line 3: \"x\" is not of the form component.variable"
        );
        assert!(std::error::Error::source(&e).is_some());
    }
}
