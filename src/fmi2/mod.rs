//! Generic FMI 2.0 Co-Simulation export layer. Knows nothing about crashes.
pub mod model;
pub use model::{Log, LogLevel, Model, StepOutcome, Values};
