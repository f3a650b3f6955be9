//! What a model must provide to be exported by the generic FMI 2.0 layer.
//!
//! The layer owns the variable values (`Values`), the instance state machine,
//! logging and state serialization; a model only turns parameters into an
//! initialized state, advances it over one communication step, and writes its
//! outputs. It never sees an FMI type.

use super::ModelError;
use crate::description::{ModelDescription, Value, VarType};
use serde::{de::DeserializeOwned, Deserialize, Serialize};

/// Current values of all variables of one instance, indexed by value
/// reference within each type (value references are dense per type).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Values {
    pub reals: Vec<f64>,
    pub integers: Vec<i32>,
    pub booleans: Vec<bool>,
    pub strings: Vec<String>,
}

impl Values {
    /// The start values of a description.
    pub fn from_start(md: &ModelDescription) -> Self {
        let mut v = Values {
            reals: Vec::new(),
            integers: Vec::new(),
            booleans: Vec::new(),
            strings: Vec::new(),
        };
        for t in [
            VarType::Real,
            VarType::Integer,
            VarType::Boolean,
            VarType::String,
        ] {
            for var in md.variables_of(t) {
                let i = var.value_reference as usize;
                match &var.start {
                    Value::Real(x) => set_at(&mut v.reals, i, *x),
                    Value::Integer(x) => set_at(&mut v.integers, i, *x),
                    Value::Boolean(x) => set_at(&mut v.booleans, i, *x),
                    Value::String(x) => set_at(&mut v.strings, i, x.clone()),
                }
            }
        }
        v
    }
    pub fn real(&self, vr: u32) -> f64 {
        self.reals[vr as usize]
    }
    pub fn set_real(&mut self, vr: u32, x: f64) {
        self.reals[vr as usize] = x;
    }
    pub fn integer(&self, vr: u32) -> i32 {
        self.integers[vr as usize]
    }
    pub fn set_integer(&mut self, vr: u32, x: i32) {
        self.integers[vr as usize] = x;
    }
    pub fn boolean(&self, vr: u32) -> bool {
        self.booleans[vr as usize]
    }
    pub fn set_boolean(&mut self, vr: u32, x: bool) {
        self.booleans[vr as usize] = x;
    }
}

fn set_at<T: Default + Clone>(v: &mut Vec<T>, i: usize, x: T) {
    if v.len() <= i {
        v.resize(i + 1, T::default());
    }
    v[i] = x;
}

/// Severity of a message a model logs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LogLevel {
    Info,
    Warning,
    Error,
}

/// Where a model sends its messages; the layer forwards them to the master's
/// logger under the given category if that category is enabled.
pub trait Log {
    fn log(&mut self, level: LogLevel, category: &str, message: &str);

    /// Whether `log` would pass a message on: a model asks before it
    /// formats one it sends often (an event at every switching), so that a
    /// master with logging off pays nothing for it.
    fn wants(&self, level: LogLevel, category: &str) -> bool {
        let _ = (level, category);
        true
    }
}

/// A `Log` that drops every message: for running a model from Rust without
/// a master (the models' own tests).
pub struct NoLog;

impl Log for NoLog {
    fn log(&mut self, _: LogLevel, _: &str, _: &str) {}
    fn wants(&self, _: LogLevel, _: &str) -> bool {
        false
    }
}

/// Result of one communication step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// The whole step was done.
    Ok,
    /// The model could not complete the step; the state was advanced to
    /// `reached_time` (<= t + h) and is valid there. The layer returns
    /// fmi2Discard and reports `reached_time` as the last successful time.
    Discard { reached_time: f64, reason: String },
    /// Unrecoverable: the layer returns fmi2Error and the instance enters the
    /// error state.
    Error(String),
}

/// A model exported as an FMI 2.0 Co-Simulation FMU.
pub trait Model: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// The variable table and metadata. Called often: build it once (e.g. in a
    /// `std::sync::OnceLock`) and return the same reference.
    fn description() -> &'static ModelDescription;

    /// Called at fmi2ExitInitializationMode (and, tentatively, when a master
    /// reads outputs during initialization mode): check every parameter and
    /// build the initial state. `Err` says which parameter, or which rule
    /// between them, is refused; its Display is logged with fmi2Error.
    fn initialize(values: &Values, start_time: f64, log: &mut dyn Log) -> Result<Self, ModelError>;

    /// Write outputs (and calculated parameters) of the current state.
    fn write_outputs(&self, values: &mut Values);

    /// Advance the state from `time` to `time + h`, reading the inputs (held
    /// constant over the step) from `values`. The layer calls
    /// `write_outputs` afterwards.
    fn do_step(&mut self, values: &Values, time: f64, h: f64, log: &mut dyn Log) -> StepOutcome;

    /// Called before `do_step` when a tunable parameter may have changed
    /// since the model last took its parameters: one was set after
    /// initialization, or an FMU state was restored (its values may hold a
    /// set that no step took yet). So a model that keeps its parameters in
    /// its own state compares them here, once, rather than at every step;
    /// it may find nothing changed. `Err` fails the step with fmi2Error
    /// (a message is all a step's failure carries, as in `StepOutcome`).
    /// The default does nothing: right for a model that has no tunable
    /// parameter or reads them from `values` in every step.
    fn parameters_changed(&mut self, values: &Values) -> Result<(), String> {
        let _ = values;
        Ok(())
    }
}
