//! The C types of the FMI 2.0 standard (fmi2TypesPlatform.h, fmi2FunctionTypes.h).
//!
//! Every type here has exactly the layout a C master compiled against the
//! standard's headers expects: enums are plain `c_int` constants (a C master
//! may pass any int, and a Rust enum holding an invalid discriminant would be
//! undefined behaviour), callbacks are `Option`s of function pointers (masters
//! pass NULL for the ones they do not provide).

use std::ffi::{c_char, c_int, c_uint, c_void};

pub type Fmi2Component = *mut c_void;
pub type Fmi2ComponentEnvironment = *mut c_void;
pub type Fmi2FmuState = *mut c_void;
pub type Fmi2ValueReference = c_uint;
pub type Fmi2Real = f64;
pub type Fmi2Integer = c_int;
/// `fmi2Boolean` is an int in FMI 2.0, not a C99 bool.
pub type Fmi2Boolean = c_int;
pub type Fmi2Char = c_char;
pub type Fmi2String = *const c_char;
pub type Fmi2Byte = c_char;

pub const FMI2_TRUE: Fmi2Boolean = 1;
pub const FMI2_FALSE: Fmi2Boolean = 0;

/// `fmi2Status`.
pub type Fmi2Status = c_int;

/// The values of `fmi2Status`, ordered by severity so that `max` combines them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

impl Status {
    /// The status a returned int stands for, None for an int that is none
    /// (what an importer must be ready for from a library written in C).
    pub fn from_c(s: Fmi2Status) -> Option<Status> {
        [
            Status::Ok,
            Status::Warning,
            Status::Discard,
            Status::Error,
            Status::Fatal,
            Status::Pending,
        ]
        .into_iter()
        .find(|&k| k as Fmi2Status == s)
    }

    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        }
    }
}

impl From<Status> for Fmi2Status {
    fn from(s: Status) -> Self {
        s as Fmi2Status
    }
}

/// `fmi2Type`: fmi2ModelExchange = 0, fmi2CoSimulation = 1.
pub type Fmi2Type = c_int;
pub const FMI2_MODEL_EXCHANGE: Fmi2Type = 0;
pub const FMI2_CO_SIMULATION: Fmi2Type = 1;

/// `fmi2StatusKind`.
pub type Fmi2StatusKind = c_int;
pub const FMI2_DO_STEP_STATUS: Fmi2StatusKind = 0;
pub const FMI2_PENDING_STATUS: Fmi2StatusKind = 1;
pub const FMI2_LAST_SUCCESSFUL_TIME: Fmi2StatusKind = 2;
pub const FMI2_TERMINATED: Fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: C-variadic. Rust cannot define such a function on
/// stable, but it can call one; the layer always calls it with the format
/// "%s" and the message as the single argument, so a '%' in a message is
/// never interpreted by the master's vsnprintf.
pub type Fmi2CallbackLogger = unsafe extern "C" fn(
    env: Fmi2ComponentEnvironment,
    instance_name: Fmi2String,
    status: Fmi2Status,
    category: Fmi2String,
    message: Fmi2String,
    ...
);
pub type Fmi2CallbackAllocateMemory = unsafe extern "C" fn(n: usize, size: usize) -> *mut c_void;
pub type Fmi2CallbackFreeMemory = unsafe extern "C" fn(obj: *mut c_void);
pub type Fmi2StepFinished = unsafe extern "C" fn(env: Fmi2ComponentEnvironment, status: Fmi2Status);

/// `fmi2CallbackFunctions` (40 bytes on x86_64, fields at 0/8/16/24/32).
#[repr(C)]
#[derive(Clone, Copy)]
pub struct Fmi2CallbackFunctions {
    pub logger: Option<Fmi2CallbackLogger>,
    pub allocate_memory: Option<Fmi2CallbackAllocateMemory>,
    pub free_memory: Option<Fmi2CallbackFreeMemory>,
    pub step_finished: Option<Fmi2StepFinished>,
    pub component_environment: Fmi2ComponentEnvironment,
}

/// Returned by fmi2GetTypesPlatform.
pub const TYPES_PLATFORM: &std::ffi::CStr = c"default";
/// Returned by fmi2GetVersion.
pub const VERSION: &std::ffi::CStr = c"2.0";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn callback_struct_has_the_standard_layout() {
        assert_eq!(std::mem::size_of::<Fmi2CallbackFunctions>(), 40);
        assert_eq!(std::mem::offset_of!(Fmi2CallbackFunctions, logger), 0);
        assert_eq!(
            std::mem::offset_of!(Fmi2CallbackFunctions, step_finished),
            24
        );
        assert_eq!(
            std::mem::offset_of!(Fmi2CallbackFunctions, component_environment),
            32
        );
        assert_eq!(std::mem::size_of::<Fmi2Boolean>(), 4);
    }

    #[test]
    fn status_order_is_severity() {
        assert!(Status::Ok < Status::Warning && Status::Warning < Status::Discard);
        assert!(Status::Discard < Status::Error && Status::Error < Status::Fatal);
        assert_eq!(Fmi2Status::from(Status::Error), 3);
    }

    #[test]
    fn every_status_comes_back_from_its_int_and_no_other_int_does() {
        for k in 0..=5 {
            assert_eq!(Status::from_c(k).map(Fmi2Status::from), Some(k));
        }
        assert_eq!(Status::from_c(6), None);
        assert_eq!(Status::from_c(-1), None);
    }
}
