//! The 34 functions of an FMU's shared library (the importer's table)
//! driven directly, and a logger that counts what the FMU reports: what the
//! C-ABI tests of an FMU library use to drive it exactly as a C master does.
//! Every helper here panics with the reason on a failure: they are for
//! tests, where a panic is the report.

use crate::import::dlopen;
pub use crate::import::Functions;
use fmi2_export::description::ModelDescription;
use fmi2_export::fmi2::types::*;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

pub type Vr = Fmi2ValueReference;

/// dlopen a library and resolve the 34 functions into the FMI layer's
/// importer table (the master's too), panicking with the reason when either
/// fails. Copies of the table are fine on every thread: the library has no
/// global mutable state.
///
/// # Safety
/// `so` must be an FMI 2.0 library: the symbols are given their standard
/// types.
pub unsafe fn load(so: &Path) -> Functions {
    let lib = dlopen(so).unwrap_or_else(|e| panic!("{e}"));
    Functions::load(lib).unwrap_or_else(|e| panic!("{}: {e}", so.display()))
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
    pub entry: &'static fmi2_export::fmi2::ModelEntry,
}

impl Unpacked {
    pub fn resource_uri(&self) -> CString {
        CString::new(format!("file://{}/resources", self.dir.display())).unwrap()
    }
}

/// One instance with its logger and its model's description (for lookups
/// by variable name), freed on drop.
pub struct Inst {
    pub api: Functions,
    pub c: Fmi2Component,
    pub sink: Box<LogSink>,
    pub md: &'static ModelDescription,
}

impl Inst {
    /// Instantiate (Co-Simulation, logging off), panicking on refusal.
    pub fn new(api: Functions, fmu: &Unpacked, name: &str) -> Inst {
        Inst::with_logging(api, fmu, name, false)
    }

    /// Instantiate with the given loggingOn, panicking on refusal.
    pub fn with_logging(api: Functions, fmu: &Unpacked, name: &str, logging_on: bool) -> Inst {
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
        Inst {
            api,
            c,
            sink,
            md: fmu.entry.description,
        }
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

/// Calls by variable name, the ones every C-ABI test makes.
impl Inst {
    pub fn vr(&self, name: &str) -> Vr {
        self.md
            .variable(name)
            .unwrap_or_else(|| panic!("{} has no variable {name}", self.md.model_identifier))
            .value_reference
    }
    pub fn set(&self, name: &str, x: f64) -> Fmi2Status {
        unsafe { (self.api.set_real)(self.c, &self.vr(name), 1, &x) }
    }
    pub fn set_int(&self, name: &str, x: i32) -> Fmi2Status {
        unsafe { (self.api.set_integer)(self.c, &self.vr(name), 1, &x) }
    }
    /// The value of a Real, panicking with the logged reason on a refusal.
    pub fn get(&self, name: &str) -> f64 {
        let mut x = f64::NAN;
        let s = unsafe { (self.api.get_real)(self.c, &self.vr(name), 1, &mut x) };
        self.check(&format!("{} GetReal {name}", self.md.model_identifier), s);
        x
    }
    pub fn step(&self, t: f64, h: f64) -> Fmi2Status {
        unsafe { (self.api.do_step)(self.c, t, h, 1) }
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { (self.api.free_instance)(self.c) }
    }
}

/// Compile one C master program (a single C99 file that includes the
/// standard's headers from `include`, such as fmi2-export's
/// tests/c_master/c_master.c) into the executable `out`, with the system C
/// compiler ($CC, else `cc`), panicking with the compiler's messages on
/// failure. `debug` adds -g (for valgrind's stack traces). The tests that
/// run a C master build it themselves, so no build of an FMU library
/// compiles a test program.
pub fn compile_c_master(source: &Path, include: &Path, out: &Path, debug: bool) -> PathBuf {
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    }
    let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
    let mut cmd = Command::new(&cc);
    cmd.args([
        "-std=c99",
        "-D_POSIX_C_SOURCE=200809L",
        "-Wall",
        "-Wextra",
        "-Werror",
        "-O1",
    ])
    .arg(format!("-I{}", include.display()));
    if debug {
        cmd.arg("-g");
    }
    let done = cmd
        .arg(source)
        .arg("-o")
        .arg(out)
        .args(["-ldl", "-lm"])
        .output()
        .unwrap_or_else(|e| panic!("running the C compiler {cc:?}: {e}"));
    assert!(
        done.status.success(),
        "compiling {} failed:\n{}",
        source.display(),
        String::from_utf8_lossy(&done.stderr)
    );
    out.to_path_buf()
}

/// The 34 functions of fmi2Functions.h a Co-Simulation FMU defines.
const FMI2_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

fn tool(name: &str, args: &[&str], lib: &Path) -> String {
    let out = Command::new(name)
        .args(args)
        .arg(lib)
        .output()
        .unwrap_or_else(|e| panic!("running {name} (binutils): {e}"));
    assert!(
        out.status.success(),
        "{name} {args:?} {}: {}",
        lib.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The defined dynamic symbols of `lib`, sorted.
fn exported(lib: &Path) -> Vec<String> {
    let mut v: Vec<String> = tool("nm", &["-D", "--defined-only"], lib)
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2).map(str::to_string))
        .collect();
    v.sort();
    v
}

/// Assert that `lib` is what an FMU's library must be: the 34 functions
/// of fmi2Functions.h and the names in `also` (a library that exports FMI
/// 3.0 too: `fmi3_functions`) its only exported symbols, and no debug info.
pub fn assert_fmu_library(lib: &Path, also: &[String]) {
    let mut expected: Vec<String> = FMI2_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    expected.extend(also.iter().cloned());
    expected.sort();
    assert_eq!(exported(lib), expected, "{}", lib.display());
    let sections = tool("readelf", &["-S", "-W"], lib);
    assert!(
        !sections.contains(".debug_"),
        "{} carries debug info:\n{sections}",
        lib.display()
    );
}

/// Every function an fmi3Functions.h declares (`FMI3_Export fmi3XTYPE
/// fmi3X;`), read from the standard's header at `header`.
pub fn fmi3_functions(header: &Path) -> Vec<String> {
    let text =
        std::fs::read_to_string(header).unwrap_or_else(|e| panic!("{}: {e}", header.display()));
    text.lines()
        .filter_map(|l| l.trim().strip_prefix("FMI3_Export "))
        .filter_map(|rest| {
            let mut it = rest.split_whitespace();
            let (ty, name) = (it.next()?, it.next()?.trim_end_matches(';'));
            (ty.ends_with("TYPE") && name.starts_with("fmi3")).then(|| name.to_string())
        })
        .collect()
}
