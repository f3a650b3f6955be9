//! The importer's side of the FMI 3.0 C API: the fmi3 functions a
//! Co-Simulation master calls, resolved by name from an FMU's library
//! with the types of fmi3Functions.h (as `crate::import` does for 2.0).
//!
//! Only the functions the master drives are in the table: an FMU lacking
//! one is refused when loaded, not in the middle of a run.

use crate::import::ImportError;
use fmi2_export::fmi3::types::*;
use std::ffi::{c_char, c_void};

type I = Fmi3Instance;
type S = Fmi3Status;
type Vr = *const Fmi3ValueReference;

macro_rules! fmi3_functions {
    ($($field:ident : $symbol:literal : $ty:ty;)*) => {
        /// The fmi3 functions the master calls, looked up at load time.
        /// Copies are the same pointers, valid while the library is loaded.
        #[derive(Clone, Copy)]
        pub struct Functions3 {
            $(pub $field: $ty,)*
        }

        impl Functions3 {
            /// # Safety
            /// `handle` must be a live handle returned by dlopen, of a
            /// library whose fmi3 symbols have the standard's types.
            pub unsafe fn load(handle: *mut c_void) -> Result<Functions3, ImportError> {
                Ok(Functions3 {
                    $($field: {
                        let name = concat!($symbol, "\0");
                        let p = libc::dlsym(handle, name.as_ptr() as *const c_char);
                        if p.is_null() {
                            return Err(ImportError::MissingSymbol($symbol));
                        }
                        std::mem::transmute::<*mut c_void, $ty>(p)
                    },)*
                })
            }
        }
    };
}

fmi3_functions! {
    get_version: "fmi3GetVersion": unsafe extern "C" fn() -> *const c_char;
    set_debug_logging: "fmi3SetDebugLogging": unsafe extern "C" fn(I, Fmi3BooleanByte, usize, *const Fmi3String) -> S;
    instantiate_co_simulation: "fmi3InstantiateCoSimulation": unsafe extern "C" fn(Fmi3String, Fmi3String, Fmi3String, Fmi3BooleanByte, Fmi3BooleanByte, Fmi3BooleanByte, Fmi3BooleanByte, Vr, usize, Fmi3InstanceEnvironment, Option<Fmi3LogMessageCallback>, Option<Fmi3IntermediateUpdateCallback>) -> I;
    free_instance: "fmi3FreeInstance": unsafe extern "C" fn(I);
    enter_initialization_mode: "fmi3EnterInitializationMode": unsafe extern "C" fn(I, Fmi3BooleanByte, f64, f64, Fmi3BooleanByte, f64) -> S;
    exit_initialization_mode: "fmi3ExitInitializationMode": unsafe extern "C" fn(I) -> S;
    terminate: "fmi3Terminate": unsafe extern "C" fn(I) -> S;
    reset: "fmi3Reset": unsafe extern "C" fn(I) -> S;
    get_float64: "fmi3GetFloat64": unsafe extern "C" fn(I, Vr, usize, *mut f64, usize) -> S;
    set_float64: "fmi3SetFloat64": unsafe extern "C" fn(I, Vr, usize, *const f64, usize) -> S;
    get_int32: "fmi3GetInt32": unsafe extern "C" fn(I, Vr, usize, *mut i32, usize) -> S;
    set_int32: "fmi3SetInt32": unsafe extern "C" fn(I, Vr, usize, *const i32, usize) -> S;
    get_boolean: "fmi3GetBoolean": unsafe extern "C" fn(I, Vr, usize, *mut Fmi3Boolean, usize) -> S;
    set_boolean: "fmi3SetBoolean": unsafe extern "C" fn(I, Vr, usize, *const Fmi3Boolean, usize) -> S;
    get_fmu_state: "fmi3GetFMUState": unsafe extern "C" fn(I, *mut Fmi3FmuState) -> S;
    set_fmu_state: "fmi3SetFMUState": unsafe extern "C" fn(I, Fmi3FmuState) -> S;
    free_fmu_state: "fmi3FreeFMUState": unsafe extern "C" fn(I, *mut Fmi3FmuState) -> S;
    serialized_fmu_state_size: "fmi3SerializedFMUStateSize": unsafe extern "C" fn(I, Fmi3FmuState, *mut usize) -> S;
    do_step: "fmi3DoStep": unsafe extern "C" fn(I, f64, f64, Fmi3BooleanByte, *mut Fmi3Boolean, *mut Fmi3Boolean, *mut Fmi3Boolean, *mut f64) -> S;
}

/// The standard's name of an fmi3Status, "unknown fmi3Status" for an int
/// that is none (FMI 3.0 has no Pending).
pub fn status_name(s: Fmi3Status) -> &'static str {
    match s {
        0 => "fmi3OK",
        1 => "fmi3Warning",
        2 => "fmi3Discard",
        3 => "fmi3Error",
        4 => "fmi3Fatal",
        _ => "unknown fmi3Status",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_library_without_the_fmi3_functions_is_refused_by_name() {
        let libc_so =
            unsafe { crate::import::dlopen(std::path::Path::new("libc.so.6")) }.expect("libc.so.6");
        let e = unsafe { Functions3::load(libc_so) }.err().expect("refused");
        assert_eq!(e, ImportError::MissingSymbol("fmi3GetVersion"));
    }

    #[test]
    fn status_names_are_the_standards() {
        assert_eq!(status_name(0), "fmi3OK");
        assert_eq!(status_name(3), "fmi3Error");
        assert_eq!(status_name(5), "unknown fmi3Status");
    }
}
