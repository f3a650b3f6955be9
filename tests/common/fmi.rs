//! The 34 functions of an FMU's shared library, resolved with dlsym, and a
//! logger that counts what the FMU reports: what the robustness tests use to
//! drive the FMUs exactly as a C master does.

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use vdcs_crash::fmi2::types::*;

pub type Vr = Fmi2ValueReference;

/// Function pointers of one loaded library (copies of the same pointers are
/// fine on every thread: the library has no global mutable state).
#[derive(Clone, Copy)]
#[allow(clippy::type_complexity)]
pub struct Api {
    pub get_types_platform: unsafe extern "C" fn() -> *const c_char,
    pub get_version: unsafe extern "C" fn() -> *const c_char,
    pub set_debug_logging:
        unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, usize, *const Fmi2String) -> Fmi2Status,
    pub instantiate: unsafe extern "C" fn(
        Fmi2String,
        Fmi2Type,
        Fmi2String,
        Fmi2String,
        *const Fmi2CallbackFunctions,
        Fmi2Boolean,
        Fmi2Boolean,
    ) -> Fmi2Component,
    pub free_instance: unsafe extern "C" fn(Fmi2Component),
    pub setup_experiment:
        unsafe extern "C" fn(Fmi2Component, Fmi2Boolean, f64, f64, Fmi2Boolean, f64) -> Fmi2Status,
    pub enter_initialization_mode: unsafe extern "C" fn(Fmi2Component) -> Fmi2Status,
    pub exit_initialization_mode: unsafe extern "C" fn(Fmi2Component) -> Fmi2Status,
    pub terminate: unsafe extern "C" fn(Fmi2Component) -> Fmi2Status,
    pub reset: unsafe extern "C" fn(Fmi2Component) -> Fmi2Status,
    pub get_real: unsafe extern "C" fn(Fmi2Component, *const Vr, usize, *mut f64) -> Fmi2Status,
    pub get_integer:
        unsafe extern "C" fn(Fmi2Component, *const Vr, usize, *mut Fmi2Integer) -> Fmi2Status,
    pub get_boolean:
        unsafe extern "C" fn(Fmi2Component, *const Vr, usize, *mut Fmi2Boolean) -> Fmi2Status,
    pub get_string:
        unsafe extern "C" fn(Fmi2Component, *const Vr, usize, *mut Fmi2String) -> Fmi2Status,
    pub set_real: unsafe extern "C" fn(Fmi2Component, *const Vr, usize, *const f64) -> Fmi2Status,
    pub set_integer:
        unsafe extern "C" fn(Fmi2Component, *const Vr, usize, *const Fmi2Integer) -> Fmi2Status,
    pub set_boolean:
        unsafe extern "C" fn(Fmi2Component, *const Vr, usize, *const Fmi2Boolean) -> Fmi2Status,
    pub set_string:
        unsafe extern "C" fn(Fmi2Component, *const Vr, usize, *const Fmi2String) -> Fmi2Status,
    pub get_fmu_state: unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> Fmi2Status,
    pub set_fmu_state: unsafe extern "C" fn(Fmi2Component, Fmi2FmuState) -> Fmi2Status,
    pub free_fmu_state: unsafe extern "C" fn(Fmi2Component, *mut Fmi2FmuState) -> Fmi2Status,
    pub serialized_fmu_state_size:
        unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut usize) -> Fmi2Status,
    pub serialize_fmu_state:
        unsafe extern "C" fn(Fmi2Component, Fmi2FmuState, *mut Fmi2Byte, usize) -> Fmi2Status,
    pub deserialize_fmu_state: unsafe extern "C" fn(
        Fmi2Component,
        *const Fmi2Byte,
        usize,
        *mut Fmi2FmuState,
    ) -> Fmi2Status,
    pub get_directional_derivative: unsafe extern "C" fn(
        Fmi2Component,
        *const Vr,
        usize,
        *const Vr,
        usize,
        *const f64,
        *mut f64,
    ) -> Fmi2Status,
    pub set_real_input_derivatives: unsafe extern "C" fn(
        Fmi2Component,
        *const Vr,
        usize,
        *const Fmi2Integer,
        *const f64,
    ) -> Fmi2Status,
    pub get_real_output_derivatives: unsafe extern "C" fn(
        Fmi2Component,
        *const Vr,
        usize,
        *const Fmi2Integer,
        *mut f64,
    ) -> Fmi2Status,
    pub do_step: unsafe extern "C" fn(Fmi2Component, f64, f64, Fmi2Boolean) -> Fmi2Status,
    pub cancel_step: unsafe extern "C" fn(Fmi2Component) -> Fmi2Status,
    pub get_status:
        unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2Status) -> Fmi2Status,
    pub get_real_status:
        unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut f64) -> Fmi2Status,
    pub get_integer_status:
        unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2Integer) -> Fmi2Status,
    pub get_boolean_status:
        unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2Boolean) -> Fmi2Status,
    pub get_string_status:
        unsafe extern "C" fn(Fmi2Component, Fmi2StatusKind, *mut Fmi2String) -> Fmi2Status,
}

unsafe fn sym<T: Copy>(lib: *mut c_void, name: &str) -> T {
    let n = CString::new(name).unwrap();
    let p = libc::dlsym(lib, n.as_ptr());
    assert!(!p.is_null(), "{name} not exported");
    std::mem::transmute_copy(&p)
}

/// dlopen a library and resolve the 34 functions.
///
/// # Safety
/// `so` must be an FMI 2.0 library (ours): the symbols are given their
/// standard types.
pub unsafe fn load(so: &Path) -> Api {
    let path = CString::new(so.to_str().unwrap()).unwrap();
    let lib = libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL);
    assert!(
        !lib.is_null(),
        "dlopen {}: {}",
        so.display(),
        CStr::from_ptr(libc::dlerror()).to_string_lossy()
    );
    Api {
        get_types_platform: sym(lib, "fmi2GetTypesPlatform"),
        get_version: sym(lib, "fmi2GetVersion"),
        set_debug_logging: sym(lib, "fmi2SetDebugLogging"),
        instantiate: sym(lib, "fmi2Instantiate"),
        free_instance: sym(lib, "fmi2FreeInstance"),
        setup_experiment: sym(lib, "fmi2SetupExperiment"),
        enter_initialization_mode: sym(lib, "fmi2EnterInitializationMode"),
        exit_initialization_mode: sym(lib, "fmi2ExitInitializationMode"),
        terminate: sym(lib, "fmi2Terminate"),
        reset: sym(lib, "fmi2Reset"),
        get_real: sym(lib, "fmi2GetReal"),
        get_integer: sym(lib, "fmi2GetInteger"),
        get_boolean: sym(lib, "fmi2GetBoolean"),
        get_string: sym(lib, "fmi2GetString"),
        set_real: sym(lib, "fmi2SetReal"),
        set_integer: sym(lib, "fmi2SetInteger"),
        set_boolean: sym(lib, "fmi2SetBoolean"),
        set_string: sym(lib, "fmi2SetString"),
        get_fmu_state: sym(lib, "fmi2GetFMUstate"),
        set_fmu_state: sym(lib, "fmi2SetFMUstate"),
        free_fmu_state: sym(lib, "fmi2FreeFMUstate"),
        serialized_fmu_state_size: sym(lib, "fmi2SerializedFMUstateSize"),
        serialize_fmu_state: sym(lib, "fmi2SerializeFMUstate"),
        deserialize_fmu_state: sym(lib, "fmi2DeSerializeFMUstate"),
        get_directional_derivative: sym(lib, "fmi2GetDirectionalDerivative"),
        set_real_input_derivatives: sym(lib, "fmi2SetRealInputDerivatives"),
        get_real_output_derivatives: sym(lib, "fmi2GetRealOutputDerivatives"),
        do_step: sym(lib, "fmi2DoStep"),
        cancel_step: sym(lib, "fmi2CancelStep"),
        get_status: sym(lib, "fmi2GetStatus"),
        get_real_status: sym(lib, "fmi2GetRealStatus"),
        get_integer_status: sym(lib, "fmi2GetIntegerStatus"),
        get_boolean_status: sym(lib, "fmi2GetBooleanStatus"),
        get_string_status: sym(lib, "fmi2GetStringStatus"),
    }
}

/// What one instance's logger received (the component environment).
#[derive(Default)]
pub struct LogSink {
    pub messages: AtomicUsize,
    pub errors: AtomicUsize,
    pub last_error: Mutex<String>,
    /// Print every message to stderr.
    pub echo: bool,
    /// Every message as (status, category, text).
    pub lines: Mutex<Vec<(c_int, String, String)>>,
}

impl LogSink {
    pub fn errors(&self) -> usize {
        self.errors.load(Ordering::Relaxed)
    }
    pub fn last_error(&self) -> String {
        self.last_error.lock().unwrap().clone()
    }
}

/// The logger, with the one variadic argument our FMUs pass spelt out.
///
/// Stable Rust cannot define a C-variadic function. The layer always calls
/// the logger as `logger(env, name, status, category, "%s", message)`; on
/// x86_64 System V a variadic callee receives its first six integer
/// arguments in the same registers as a non-variadic one, so this function
/// reads them correctly. A format other than "%s" is taken as the message.
unsafe extern "C" fn counting_logger(
    env: Fmi2ComponentEnvironment,
    name: Fmi2String,
    status: Fmi2Status,
    category: Fmi2String,
    format: Fmi2String,
    arg: *const c_char,
) {
    let Some(sink) = (env as *const LogSink).as_ref() else {
        return;
    };
    let text = |p: *const c_char| {
        if p.is_null() {
            "(null)".to_string()
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    let fmt = text(format);
    let msg = if fmt == "%s" { text(arg) } else { fmt };
    sink.messages.fetch_add(1, Ordering::Relaxed);
    if status >= Status::Error as c_int {
        sink.errors.fetch_add(1, Ordering::Relaxed);
        *sink.last_error.lock().unwrap() = msg.clone();
    }
    if sink.echo {
        eprintln!("[{}] {status} {}: {msg}", text(name), text(category));
    }
    sink.lines
        .lock()
        .unwrap()
        .push((status, text(category), msg));
}

/// The counting logger as the standard's callback type.
pub fn logger() -> Fmi2CallbackLogger {
    // SAFETY: see `counting_logger`: same registers for the six arguments.
    unsafe {
        std::mem::transmute::<
            unsafe extern "C" fn(
                Fmi2ComponentEnvironment,
                Fmi2String,
                Fmi2Status,
                Fmi2String,
                Fmi2String,
                *const c_char,
            ),
            Fmi2CallbackLogger,
        >(counting_logger)
    }
}

/// Callback functions logging into `sink` (which must outlive the instance).
pub fn callbacks(sink: &LogSink) -> Fmi2CallbackFunctions {
    Fmi2CallbackFunctions {
        logger: Some(logger()),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: sink as *const LogSink as *mut c_void,
    }
}

/// An unpacked FMU: its directory, library and GUID.
pub struct Unpacked {
    pub identifier: &'static str,
    pub guid: String,
    pub dir: PathBuf,
    pub so: PathBuf,
    pub entry: &'static vdcs_crash::fmi2::ModelEntry,
}

impl Unpacked {
    pub fn resource_uri(&self) -> CString {
        CString::new(format!("file://{}/resources", self.dir.display())).unwrap()
    }
}

/// Pack every exported model from the freshly built library and unpack it
/// into target/test-fmus/<tag>-unpacked/<id>/.
pub fn unpack_all(tag: &str) -> Vec<Unpacked> {
    super::pack_all(tag)
        .into_iter()
        .map(|(e, fmu)| {
            let dir = super::root()
                .join("target")
                .join("test-fmus")
                .join(format!("{tag}-unpacked"))
                .join(e.identifier);
            super::unpack(&fmu, &dir);
            let so = dir
                .join("binaries/linux64")
                .join(format!("{}.so", e.identifier));
            Unpacked {
                identifier: e.identifier,
                guid: e.guid.clone(),
                dir,
                so,
                entry: e,
            }
        })
        .collect()
}

/// One instance with its logger, freed on drop.
pub struct Inst {
    pub api: Api,
    pub c: Fmi2Component,
    pub sink: Box<LogSink>,
}

impl Inst {
    /// Instantiate (Co-Simulation, logging off), panicking on refusal.
    pub fn new(api: Api, fmu: &Unpacked, name: &str) -> Inst {
        Inst::with_logging(api, fmu, name, false)
    }

    /// Instantiate with the given loggingOn, panicking on refusal.
    pub fn with_logging(api: Api, fmu: &Unpacked, name: &str, logging_on: bool) -> Inst {
        let sink = Box::<LogSink>::default();
        let cb = callbacks(&sink);
        let n = CString::new(name).unwrap();
        let g = CString::new(fmu.guid.as_str()).unwrap();
        let r = fmu.resource_uri();
        let c = unsafe {
            (api.instantiate)(
                n.as_ptr(),
                FMI2_CO_SIMULATION,
                g.as_ptr(),
                r.as_ptr(),
                &cb,
                0,
                logging_on as Fmi2Boolean,
            )
        };
        assert!(!c.is_null(), "{}: instantiation refused", fmu.identifier);
        Inst { api, c, sink }
    }

    pub fn check(&self, what: &str, s: Fmi2Status) -> Fmi2Status {
        assert!(
            s <= Status::Warning as c_int,
            "{what} returned {s}: {}",
            self.sink.last_error()
        );
        s
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { (self.api.free_instance)(self.c) }
    }
}
