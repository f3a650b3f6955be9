//! The importer's side of the C API: the table of the 34 functions of
//! fmi2Functions.h, resolved by name from any FMU's shared library.
//!
//! It knows only the standard's header, not how this layer's exports are
//! written, so the same table drives FMUs written with `fmi2_export` and
//! FMUs written in C (the master, the C-ABI tests). That the exports of
//! `fmi2_export!` have exactly these types is checked at compile time by
//! this crate's test tests/export_types.rs, which builds one `Functions`
//! from the functions the macro generates.

use fmi2_export::fmi2::types::*;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};

/// The values of `fmi2Status` as the plain ints a library returns: an FMU
/// written in C may return any int, so an importer compares ints rather
/// than trusting an enum.
pub const OK: Fmi2Status = Status::Ok as Fmi2Status;
pub const WARNING: Fmi2Status = Status::Warning as Fmi2Status;
pub const DISCARD: Fmi2Status = Status::Discard as Fmi2Status;
pub const ERROR: Fmi2Status = Status::Error as Fmi2Status;
pub const FATAL: Fmi2Status = Status::Fatal as Fmi2Status;
pub const PENDING: Fmi2Status = Status::Pending as Fmi2Status;

/// The standard's name of a returned status, "unknown fmi2Status" for an
/// int that is none.
pub fn status_name(s: Fmi2Status) -> &'static str {
    Status::from_c(s).map_or("unknown fmi2Status", Status::name)
}

/// Why a library could not be imported.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ImportError {
    /// The path cannot be passed to dlopen.
    #[error("{}: library path holds NUL", .0.display())]
    NulInPath(PathBuf),
    /// dlopen refused the library; `why` is dlerror's text.
    #[error("dlopen {}: {why}", .path.display())]
    Dlopen { path: PathBuf, why: String },
    /// The library lacks one of the 34 functions (named as in the header).
    #[error("symbol {0} not found")]
    MissingSymbol(&'static str),
}

/// dlopen a library with RTLD_NOW | RTLD_LOCAL: every symbol is resolved
/// now, and each FMU's symbols stay private, so two FMUs that export the
/// same fmi2 names (all of them do) never mix.
///
/// # Safety
/// Loading a library runs its initialisers: `path` must be a library the
/// caller trusts to be loaded into this process.
pub unsafe fn dlopen(path: &Path) -> Result<*mut c_void, ImportError> {
    let c_path = CString::new(path.to_string_lossy().as_bytes())
        .map_err(|_| ImportError::NulInPath(path.to_path_buf()))?;
    let handle = libc::dlopen(c_path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL);
    if handle.is_null() {
        let e = libc::dlerror();
        let why = if e.is_null() {
            "unknown error".into()
        } else {
            CStr::from_ptr(e).to_string_lossy().into_owned()
        };
        return Err(ImportError::Dlopen {
            path: path.to_path_buf(),
            why,
        });
    }
    Ok(handle)
}

macro_rules! fmi2_functions {
    ($($field:ident : $symbol:literal : $ty:ty;)*) => {
        /// Every function of fmi2Functions.h, looked up at load time (as
        /// fmpy does): an FMU missing one is rejected when it is loaded,
        /// not in the middle of a run. Copies of the table are the same
        /// pointers, valid as long as the library stays loaded.
        #[derive(Clone, Copy)]
        pub struct Functions {
            $(pub $field: $ty,)*
        }

        impl Functions {
            /// # Safety
            /// `handle` must be a live handle returned by dlopen, of a
            /// library whose fmi2 symbols have the standard's types.
            pub unsafe fn load(handle: *mut c_void) -> Result<Functions, ImportError> {
                Ok(Functions {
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

type C = Fmi2Component;
type Vr = *const Fmi2ValueReference;
type Kind = Fmi2StatusKind;

fmi2_functions! {
    get_types_platform: "fmi2GetTypesPlatform": unsafe extern "C" fn() -> *const c_char;
    get_version: "fmi2GetVersion": unsafe extern "C" fn() -> *const c_char;
    set_debug_logging: "fmi2SetDebugLogging": unsafe extern "C" fn(C, Fmi2Boolean, usize, *const Fmi2String) -> Fmi2Status;
    instantiate: "fmi2Instantiate": unsafe extern "C" fn(Fmi2String, Fmi2Type, Fmi2String, Fmi2String, *const Fmi2CallbackFunctions, Fmi2Boolean, Fmi2Boolean) -> C;
    free_instance: "fmi2FreeInstance": unsafe extern "C" fn(C);
    setup_experiment: "fmi2SetupExperiment": unsafe extern "C" fn(C, Fmi2Boolean, Fmi2Real, Fmi2Real, Fmi2Boolean, Fmi2Real) -> Fmi2Status;
    enter_initialization_mode: "fmi2EnterInitializationMode": unsafe extern "C" fn(C) -> Fmi2Status;
    exit_initialization_mode: "fmi2ExitInitializationMode": unsafe extern "C" fn(C) -> Fmi2Status;
    terminate: "fmi2Terminate": unsafe extern "C" fn(C) -> Fmi2Status;
    reset: "fmi2Reset": unsafe extern "C" fn(C) -> Fmi2Status;
    get_real: "fmi2GetReal": unsafe extern "C" fn(C, Vr, usize, *mut Fmi2Real) -> Fmi2Status;
    get_integer: "fmi2GetInteger": unsafe extern "C" fn(C, Vr, usize, *mut Fmi2Integer) -> Fmi2Status;
    get_boolean: "fmi2GetBoolean": unsafe extern "C" fn(C, Vr, usize, *mut Fmi2Boolean) -> Fmi2Status;
    get_string: "fmi2GetString": unsafe extern "C" fn(C, Vr, usize, *mut Fmi2String) -> Fmi2Status;
    set_real: "fmi2SetReal": unsafe extern "C" fn(C, Vr, usize, *const Fmi2Real) -> Fmi2Status;
    set_integer: "fmi2SetInteger": unsafe extern "C" fn(C, Vr, usize, *const Fmi2Integer) -> Fmi2Status;
    set_boolean: "fmi2SetBoolean": unsafe extern "C" fn(C, Vr, usize, *const Fmi2Boolean) -> Fmi2Status;
    set_string: "fmi2SetString": unsafe extern "C" fn(C, Vr, usize, *const Fmi2String) -> Fmi2Status;
    get_fmu_state: "fmi2GetFMUstate": unsafe extern "C" fn(C, *mut Fmi2FmuState) -> Fmi2Status;
    set_fmu_state: "fmi2SetFMUstate": unsafe extern "C" fn(C, Fmi2FmuState) -> Fmi2Status;
    free_fmu_state: "fmi2FreeFMUstate": unsafe extern "C" fn(C, *mut Fmi2FmuState) -> Fmi2Status;
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize": unsafe extern "C" fn(C, Fmi2FmuState, *mut usize) -> Fmi2Status;
    serialize_fmu_state: "fmi2SerializeFMUstate": unsafe extern "C" fn(C, Fmi2FmuState, *mut Fmi2Byte, usize) -> Fmi2Status;
    deserialize_fmu_state: "fmi2DeSerializeFMUstate": unsafe extern "C" fn(C, *const Fmi2Byte, usize, *mut Fmi2FmuState) -> Fmi2Status;
    get_directional_derivative: "fmi2GetDirectionalDerivative": unsafe extern "C" fn(C, Vr, usize, Vr, usize, *const Fmi2Real, *mut Fmi2Real) -> Fmi2Status;
    set_real_input_derivatives: "fmi2SetRealInputDerivatives": unsafe extern "C" fn(C, Vr, usize, *const Fmi2Integer, *const Fmi2Real) -> Fmi2Status;
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives": unsafe extern "C" fn(C, Vr, usize, *const Fmi2Integer, *mut Fmi2Real) -> Fmi2Status;
    do_step: "fmi2DoStep": unsafe extern "C" fn(C, Fmi2Real, Fmi2Real, Fmi2Boolean) -> Fmi2Status;
    cancel_step: "fmi2CancelStep": unsafe extern "C" fn(C) -> Fmi2Status;
    get_status: "fmi2GetStatus": unsafe extern "C" fn(C, Kind, *mut Fmi2Status) -> Fmi2Status;
    get_real_status: "fmi2GetRealStatus": unsafe extern "C" fn(C, Kind, *mut Fmi2Real) -> Fmi2Status;
    get_integer_status: "fmi2GetIntegerStatus": unsafe extern "C" fn(C, Kind, *mut Fmi2Integer) -> Fmi2Status;
    get_boolean_status: "fmi2GetBooleanStatus": unsafe extern "C" fn(C, Kind, *mut Fmi2Boolean) -> Fmi2Status;
    get_string_status: "fmi2GetStringStatus": unsafe extern "C" fn(C, Kind, *mut Fmi2String) -> Fmi2Status;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn status_names_are_the_standards_and_unknown_ints_are_named_so() {
        assert_eq!(status_name(OK), "fmi2OK");
        assert_eq!(status_name(WARNING), "fmi2Warning");
        assert_eq!(status_name(DISCARD), "fmi2Discard");
        assert_eq!(status_name(ERROR), "fmi2Error");
        assert_eq!(status_name(FATAL), "fmi2Fatal");
        assert_eq!(status_name(PENDING), "fmi2Pending");
        assert_eq!(status_name(6), "unknown fmi2Status");
        assert_eq!(status_name(-1), "unknown fmi2Status");
    }

    #[test]
    fn a_library_that_is_not_there_is_a_clear_error() {
        let e = unsafe { dlopen(Path::new("/nonexistent/libnothing.so")) }.unwrap_err();
        assert!(
            matches!(&e, ImportError::Dlopen { path, .. } if path == Path::new("/nonexistent/libnothing.so")),
            "{e:?}"
        );
        assert!(
            e.to_string()
                .starts_with("dlopen /nonexistent/libnothing.so: "),
            "{e}"
        );
    }

    #[test]
    fn a_library_without_the_fmi2_functions_is_refused_by_name() {
        // the C library is loaded in every process and exports no fmi2 name
        let libc_so = unsafe { dlopen(Path::new("libc.so.6")) }.expect("libc.so.6");
        let e = unsafe { Functions::load(libc_so) }.err().expect("refused");
        assert_eq!(e, ImportError::MissingSymbol("fmi2GetTypesPlatform"));
        assert_eq!(e.to_string(), "symbol fmi2GetTypesPlatform not found");
    }
}
