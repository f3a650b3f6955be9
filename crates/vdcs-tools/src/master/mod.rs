//! The project's own FMI 2.0 co-simulation master.
//!
//! It loads packed .fmu files the way any importer does (unzip, read
//! modelDescription.xml, dlopen the binary, call the C functions), so the
//! study exercises exactly what users load, and it couples any FMI 2.0 CS
//! FMU, not only ours.

pub mod coupling;
pub mod description;
pub mod ffi;
pub mod fmu;

pub use coupling::{FirstInputs, Mapping, Port, System};
pub use description::{ModelInfo, ScalarVariable, VarKind};
pub use fmu::{Fmu, LogMessage, Slave};

/// An error of the master, with enough context to tell which FMU, instance
/// and call failed.
#[derive(Debug, Clone, PartialEq)]
pub struct Error(pub String);

impl Error {
    pub fn new(s: impl Into<String>) -> Error {
        Error(s.into())
    }
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Error {}
