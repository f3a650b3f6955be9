//! The C side of the master: the standard's types, the function table of
//! the importer (`crate::import`, which knows only the standard's
//! header, not how our own exports are written: the master must load any
//! FMU), and the master's own variadic logger.

use libc::{c_char, c_int, c_void};

pub use crate::import::{status_name, Functions, DISCARD, ERROR, FATAL, OK, PENDING, WARNING};
pub use fmi2_export::fmi2::types::{
    Fmi2Boolean as Boolean, Fmi2CallbackFunctions as CallbackFunctions,
    Fmi2CallbackLogger as Logger, Fmi2Component as Component, Fmi2Status as Status,
    Fmi2ValueReference as ValueReference,
};

/// fmi2Type: the master only instantiates co-simulation slaves.
pub const CO_SIMULATION: c_int = fmi2_export::fmi2::types::FMI2_CO_SIMULATION;

/// What the C logger (src/logger.c) finds behind the component
/// environment: the finished message goes to `sink(ctx, ...)`.
#[repr(C)]
pub struct LogEnvironment {
    pub sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    pub ctx: *mut c_void,
}

extern "C" {
    /// The variadic logger compiled from src/logger.c.
    pub fn vdcs_master_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: Status,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}
