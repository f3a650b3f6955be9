//! An FMI 2.0 (and FMI 3.0) Co-Simulation importer and master.
//!
//! It loads packed .fmu files the way any importer does (unzip, read
//! modelDescription.xml, dlopen the binary, call the C functions), so a
//! study run through it exercises exactly what users load, and it couples
//! any FMI 2.0 CS FMU, not only ones written with `fmi2_export`.
//!
//! - [`import`]: the 34 functions of fmi2Functions.h resolved from a library;
//! - [`import3`], [`description3`]: the same for FMI 3.0 Co-Simulation
//!   FMUs (the fmi3 functions the master calls; a 3.0 modelDescription.xml
//!   read into the same [`ModelInfo`]). Each [`Fmu`] knows its version and
//!   its [`Slave`]s call fmi2* or fmi3* behind the same methods, so one
//!   [`System`] couples FMUs of both versions;
//! - [`fmu`]: an unpacked .fmu ([`Fmu`]) and its instances ([`Slave`]);
//! - [`coupling`]: slaves connected output to input, stepped together;
//! - [`description`]: what the master reads of modelDescription.xml;
//! - [`abi`]: the C functions driven directly, as a C master does (the
//!   C-ABI tests of FMU libraries use it: `load`, `LogSink`, `Inst`).

pub mod abi;
pub mod coupling;
pub mod description;
pub mod description3;
pub mod error;
pub mod ffi;
pub mod fmu;
pub mod import;
pub mod import3;

pub use coupling::{FirstInputs, Mapping, Port, System, SystemState};
pub use description::{
    Causality, DescriptionError, ModelInfo, ScalarVariable, ValueError, VarKind, Variability,
};
pub use error::Error;
pub use fmu::{Fmu, LogMessage, Slave, SlaveState};
