//! FMI 2.0 C types and the table of the 34 functions of a loaded library.
//!
//! Declared here rather than taken from `crate::fmi2` on purpose: the master
//! must load any FMU, so it depends only on the standard's header, not on how
//! our own export layer happens to be written.

use libc::{c_char, c_int, c_uint, c_void, size_t};

pub type Component = *mut c_void;
pub type ValueReference = c_uint;
pub type Status = c_int;
pub type Boolean = c_int;

pub const OK: Status = 0;
pub const WARNING: Status = 1;
pub const DISCARD: Status = 2;
pub const ERROR: Status = 3;
pub const FATAL: Status = 4;
pub const PENDING: Status = 5;

/// fmi2Type: the master only instantiates co-simulation slaves.
pub const CO_SIMULATION: c_int = 1;

pub type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, Status, *const c_char, *const c_char, ...);

/// fmi2CallbackFunctions (40 bytes; every callback may be NULL in C, hence
/// the Options).
#[repr(C)]
pub struct CallbackFunctions {
    pub logger: Option<Logger>,
    pub allocate_memory: Option<unsafe extern "C" fn(size_t, size_t) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, Status)>,
    pub component_environment: *mut c_void,
}

/// What the C logger (src/master/logger.c) finds behind the component
/// environment: the finished message goes to `sink(ctx, ...)`.
#[repr(C)]
pub struct LogEnvironment {
    pub sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    pub ctx: *mut c_void,
}

extern "C" {
    /// The variadic logger compiled from src/master/logger.c.
    pub fn vdcs_master_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: Status,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

macro_rules! fmi2_functions {
    ($($field:ident : $symbol:literal : $ty:ty;)*) => {
        /// Every function of fmi2Functions.h, looked up at load time (as
        /// fmpy does): an FMU missing one is rejected when it is loaded,
        /// not in the middle of a run.
        pub struct Functions {
            $(pub $field: $ty,)*
        }

        impl Functions {
            /// # Safety
            /// `handle` must be a live handle returned by dlopen.
            pub unsafe fn load(handle: *mut c_void) -> Result<Functions, String> {
                Ok(Functions {
                    $($field: {
                        let name = concat!($symbol, "\0");
                        let p = libc::dlsym(handle, name.as_ptr() as *const c_char);
                        if p.is_null() {
                            return Err(format!("symbol {} not found", $symbol));
                        }
                        std::mem::transmute::<*mut c_void, $ty>(p)
                    },)*
                })
            }
        }
    };
}

type C = Component;
type Vr = *const ValueReference;

fmi2_functions! {
    get_types_platform: "fmi2GetTypesPlatform": unsafe extern "C" fn() -> *const c_char;
    get_version: "fmi2GetVersion": unsafe extern "C" fn() -> *const c_char;
    set_debug_logging: "fmi2SetDebugLogging": unsafe extern "C" fn(C, Boolean, size_t, *const *const c_char) -> Status;
    instantiate: "fmi2Instantiate": unsafe extern "C" fn(*const c_char, c_int, *const c_char, *const c_char, *const CallbackFunctions, Boolean, Boolean) -> C;
    free_instance: "fmi2FreeInstance": unsafe extern "C" fn(C);
    setup_experiment: "fmi2SetupExperiment": unsafe extern "C" fn(C, Boolean, f64, f64, Boolean, f64) -> Status;
    enter_initialization_mode: "fmi2EnterInitializationMode": unsafe extern "C" fn(C) -> Status;
    exit_initialization_mode: "fmi2ExitInitializationMode": unsafe extern "C" fn(C) -> Status;
    terminate: "fmi2Terminate": unsafe extern "C" fn(C) -> Status;
    reset: "fmi2Reset": unsafe extern "C" fn(C) -> Status;
    get_real: "fmi2GetReal": unsafe extern "C" fn(C, Vr, size_t, *mut f64) -> Status;
    get_integer: "fmi2GetInteger": unsafe extern "C" fn(C, Vr, size_t, *mut c_int) -> Status;
    get_boolean: "fmi2GetBoolean": unsafe extern "C" fn(C, Vr, size_t, *mut Boolean) -> Status;
    get_string: "fmi2GetString": unsafe extern "C" fn(C, Vr, size_t, *mut *const c_char) -> Status;
    set_real: "fmi2SetReal": unsafe extern "C" fn(C, Vr, size_t, *const f64) -> Status;
    set_integer: "fmi2SetInteger": unsafe extern "C" fn(C, Vr, size_t, *const c_int) -> Status;
    set_boolean: "fmi2SetBoolean": unsafe extern "C" fn(C, Vr, size_t, *const Boolean) -> Status;
    set_string: "fmi2SetString": unsafe extern "C" fn(C, Vr, size_t, *const *const c_char) -> Status;
    get_fmu_state: "fmi2GetFMUstate": unsafe extern "C" fn(C, *mut *mut c_void) -> Status;
    set_fmu_state: "fmi2SetFMUstate": unsafe extern "C" fn(C, *mut c_void) -> Status;
    free_fmu_state: "fmi2FreeFMUstate": unsafe extern "C" fn(C, *mut *mut c_void) -> Status;
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize": unsafe extern "C" fn(C, *mut c_void, *mut size_t) -> Status;
    serialize_fmu_state: "fmi2SerializeFMUstate": unsafe extern "C" fn(C, *mut c_void, *mut c_char, size_t) -> Status;
    deserialize_fmu_state: "fmi2DeSerializeFMUstate": unsafe extern "C" fn(C, *const c_char, size_t, *mut *mut c_void) -> Status;
    get_directional_derivative: "fmi2GetDirectionalDerivative": unsafe extern "C" fn(C, Vr, size_t, Vr, size_t, *const f64, *mut f64) -> Status;
    set_real_input_derivatives: "fmi2SetRealInputDerivatives": unsafe extern "C" fn(C, Vr, size_t, *const c_int, *const f64) -> Status;
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives": unsafe extern "C" fn(C, Vr, size_t, *const c_int, *mut f64) -> Status;
    do_step: "fmi2DoStep": unsafe extern "C" fn(C, f64, f64, Boolean) -> Status;
    cancel_step: "fmi2CancelStep": unsafe extern "C" fn(C) -> Status;
    get_status: "fmi2GetStatus": unsafe extern "C" fn(C, c_int, *mut Status) -> Status;
    get_real_status: "fmi2GetRealStatus": unsafe extern "C" fn(C, c_int, *mut f64) -> Status;
    get_integer_status: "fmi2GetIntegerStatus": unsafe extern "C" fn(C, c_int, *mut c_int) -> Status;
    get_boolean_status: "fmi2GetBooleanStatus": unsafe extern "C" fn(C, c_int, *mut Boolean) -> Status;
    get_string_status: "fmi2GetStringStatus": unsafe extern "C" fn(C, c_int, *mut *const c_char) -> Status;
}

pub fn status_name(s: Status) -> &'static str {
    match s {
        OK => "fmi2OK",
        WARNING => "fmi2Warning",
        DISCARD => "fmi2Discard",
        ERROR => "fmi2Error",
        FATAL => "fmi2Fatal",
        PENDING => "fmi2Pending",
        _ => "unknown fmi2Status",
    }
}
