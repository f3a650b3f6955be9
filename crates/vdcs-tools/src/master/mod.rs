//! The project's own FMI 2.0 co-simulation master.
//!
//! It loads packed .fmu files the way any importer does (unzip, read
//! modelDescription.xml, dlopen the binary, call the C functions), so the
//! study exercises exactly what users load, and it couples any FMI 2.0 CS
//! FMU, not only ours.

pub mod coupling;
pub mod description;
pub mod error;
pub mod ffi;
pub mod fmu;

pub use coupling::{FirstInputs, Mapping, Port, System, SystemState};
pub use description::{ModelInfo, ScalarVariable, VarKind};
pub use error::Error;
pub use fmu::{Fmu, LogMessage, Slave, SlaveState};
