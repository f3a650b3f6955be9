//! Loading a packed .fmu (unzip, modelDescription.xml, dlopen) and driving
//! one co-simulation instance of it through the C functions.

use super::description::{DescriptionError, ModelInfo, ScalarVariable, VarKind};
use super::ffi::{self, CallbackFunctions, Component, Functions, LogEnvironment};
use super::import3::Functions3;
use super::Error;
use libc::{c_char, c_int, c_void};
use std::ffi::{CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// The function table of a loaded library, of the FMI version its
/// modelDescription.xml declares: each FMU knows its own version, so one
/// system can couple FMI 2.0 and FMI 3.0 slaves.
#[derive(Clone, Copy)]
enum Api {
    V2(Functions),
    V3(Functions3),
}

/// A loaded FMU: unpacked to a private folder (removed on drop), its
/// description parsed and its shared library opened. Shared by all the
/// instances made from it, from any thread.
pub struct Fmu {
    pub info: ModelInfo,
    pub source: PathBuf,
    unpack_dir: PathBuf,
    handle: *mut c_void,
    api: Api,
}

// The library handle and function pointers are process-wide and immutable
// after loading; instances carry their own state.
unsafe impl Send for Fmu {}
unsafe impl Sync for Fmu {}

impl Fmu {
    /// Unpack `path` and open its library: binaries/linux64/ for FMI 2.0,
    /// binaries/x86_64-linux/ for FMI 3.0 (the version its
    /// modelDescription.xml declares).
    pub fn load(path: &Path) -> Result<Arc<Fmu>, Error> {
        let load = |e: &dyn std::fmt::Display| Error::Load {
            path: path.to_path_buf(),
            reason: e.to_string(),
        };
        let file = std::fs::File::open(path).map_err(|e| load(&e))?;
        let mut archive = zip::ZipArchive::new(file).map_err(|e| load(&e))?;
        let stem = path.file_stem().and_then(|s| s.to_str()).unwrap_or("fmu");
        let unpack_dir = fresh_dir(stem)?;
        // From here on the folder is ours to clean up, also on error.
        let guard = DirGuard(Some(unpack_dir.clone()));
        archive.extract(&unpack_dir).map_err(|e| Error::Unpack {
            path: path.to_path_buf(),
            reason: e.to_string(),
        })?;
        let description = |reason: DescriptionError| Error::Description {
            path: path.to_path_buf(),
            reason,
        };
        let xml = std::fs::read_to_string(unpack_dir.join("modelDescription.xml"))
            .map_err(|e| description(DescriptionError::Unreadable(e.to_string())))?;
        let info = ModelInfo::parse_any(&xml).map_err(description)?;
        let platform = if info.is_fmi3() {
            platform_tuple()
        } else {
            platform_folder()
        };
        let lib = unpack_dir
            .join("binaries")
            .join(platform)
            .join(format!("{}.so", info.model_identifier));
        if !lib.exists() {
            return Err(Error::MissingBinary {
                path: path.to_path_buf(),
                library: lib,
            });
        }
        let c_lib = CString::new(lib.to_string_lossy().as_bytes()).map_err(|_| Error::Nul {
            what: "library path",
        })?;
        // RTLD_LOCAL: each FMU's symbols stay private, so two FMUs that
        // export the same fmi2 names (all of them do) never mix.
        let handle = unsafe { libc::dlopen(c_lib.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL) };
        if handle.is_null() {
            return Err(Error::Dlopen {
                library: lib,
                reason: dlerror(),
            });
        }
        let loaded = if info.is_fmi3() {
            unsafe { Functions3::load(handle) }.map(Api::V3)
        } else {
            unsafe { Functions::load(handle) }.map(Api::V2)
        };
        let api = match loaded {
            Ok(f) => f,
            Err(e) => {
                unsafe { libc::dlclose(handle) };
                return Err(Error::MissingFunction {
                    library: lib,
                    reason: e.to_string(),
                });
            }
        };
        let (version, expected) = match api {
            Api::V2(f) => (unsafe { (f.get_version)() }, "2.0"),
            Api::V3(f) => (unsafe { (f.get_version)() }, "3.0"),
        };
        let version = if version.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(version) }
                .to_string_lossy()
                .into_owned()
        };
        if version != expected {
            unsafe { libc::dlclose(handle) };
            return Err(Error::Version {
                library: lib,
                version,
            });
        }
        std::mem::forget(guard);
        Ok(Arc::new(Fmu {
            info,
            source: path.to_path_buf(),
            unpack_dir,
            handle,
            api,
        }))
    }

    /// Whether this FMU is FMI 3.0 (else FMI 2.0).
    pub fn is_fmi3(&self) -> bool {
        matches!(self.api, Api::V3(_))
    }

    /// FMI 3.0's resourcePath: the resources folder as a file system path
    /// ending in '/', where FMI 2.0 passes a URI.
    pub fn resource_path(&self) -> String {
        format!("{}/", self.unpack_dir.join("resources").display())
    }

    /// `file:///...` URI of the resources folder, as fmpy passes it.
    pub fn resource_uri(&self) -> String {
        let dir = self.unpack_dir.join("resources");
        let mut uri = String::from("file://");
        for b in dir.to_string_lossy().bytes() {
            match b {
                b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'/' | b'-' | b'_' | b'.' | b'~' => {
                    uri.push(b as char)
                }
                _ => uri.push_str(&format!("%{b:02X}")),
            }
        }
        uri
    }

    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, Error> {
        self.info
            .variable(name)
            .ok_or_else(|| Error::UnknownVariable {
                model: self.info.model_identifier.clone(),
                name: name.to_string(),
            })
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { libc::dlclose(self.handle) };
        let _ = std::fs::remove_dir_all(&self.unpack_dir);
    }
}

/// The prefix of the unpack folders of the process `pid` in the temp dir:
/// a process removes its own on a signal (`remove_unpacked`), any process
/// the ones of a process that no longer runs (`remove_stale_unpacked`).
pub fn unpack_prefix(pid: u32) -> String {
    format!("vdcs_master_{pid}_")
}

/// Remove this process's unpack folders (for a signal handler about to end
/// the process: the FMUs' Drop will not run).
pub fn remove_unpacked() {
    let prefix = unpack_prefix(std::process::id());
    for e in std::fs::read_dir(std::env::temp_dir())
        .into_iter()
        .flatten()
        .flatten()
    {
        if e.file_name().to_string_lossy().starts_with(&prefix) {
            let _ = std::fs::remove_dir_all(e.path());
        }
    }
}

/// Remove unpack folders left in the temp dir by processes of this master
/// that were killed (their pid no longer runs).
pub fn remove_stale_unpacked() {
    for e in std::fs::read_dir(std::env::temp_dir())
        .into_iter()
        .flatten()
        .flatten()
    {
        let name = e.file_name().to_string_lossy().into_owned();
        let Some(rest) = name.strip_prefix("vdcs_master_") else {
            continue;
        };
        let Some(pid) = rest.split('_').next().and_then(|p| p.parse::<i32>().ok()) else {
            continue;
        };
        // SAFETY: signal 0 only asks whether the process exists
        let alive = pid > 0
            && (unsafe { libc::kill(pid, 0) } == 0
                || std::io::Error::last_os_error().raw_os_error() == Some(libc::EPERM));
        if !alive && e.path().is_dir() {
            let _ = std::fs::remove_dir_all(e.path());
        }
    }
}

/// A new, empty folder under the temp dir for one loaded FMU. create_dir is
/// atomic, so FMUs loaded at the same time (threads, processes) never share
/// one; no counter (global state) needed.
fn fresh_dir(stem: &str) -> Result<PathBuf, Error> {
    let base = std::env::temp_dir();
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos())
        .unwrap_or(0);
    for attempt in 0..1000 {
        let d = base.join(format!(
            "{}{nanos}_{attempt}_{stem}",
            unpack_prefix(std::process::id())
        ));
        match std::fs::create_dir(&d) {
            Ok(()) => return Ok(d),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => {
                return Err(Error::Load {
                    path: d,
                    reason: e.to_string(),
                })
            }
        }
    }
    Err(Error::NoUnpackFolder {
        stem: stem.to_string(),
        dir: base,
    })
}

struct DirGuard(Option<PathBuf>);
impl Drop for DirGuard {
    fn drop(&mut self) {
        if let Some(d) = self.0.take() {
            let _ = std::fs::remove_dir_all(d);
        }
    }
}

fn platform_folder() -> &'static str {
    if cfg!(all(target_os = "linux", target_pointer_width = "64")) {
        "linux64"
    } else if cfg!(target_os = "linux") {
        "linux32"
    } else if cfg!(target_os = "macos") {
        "darwin64"
    } else {
        "win64"
    }
}

/// FMI 3.0's platform tuple of this machine (binaries/<tuple>/).
fn platform_tuple() -> &'static str {
    if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
        "x86_64-linux"
    } else if cfg!(all(target_os = "linux", target_arch = "aarch64")) {
        "aarch64-linux"
    } else if cfg!(target_os = "macos") {
        "x86_64-darwin"
    } else {
        "x86_64-windows"
    }
}

fn dlerror() -> String {
    let p = unsafe { libc::dlerror() };
    if p.is_null() {
        "unknown error".into()
    } else {
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// A message an FMU sent to the logger callback.
#[derive(Debug, Clone, PartialEq)]
pub struct LogMessage {
    pub instance: String,
    pub status: ffi::Status,
    pub category: String,
    pub message: String,
}

/// Messages kept per instance: the latest ones explain a failure; a chatty
/// FMU must not grow the master's memory over a long run.
const KEPT_MESSAGES: usize = 64;

/// Collects one instance's latest messages; warnings and errors are also
/// echoed to stderr so a failing run explains itself.
struct LogSink {
    messages: Mutex<Vec<LogMessage>>,
    echo: bool,
    /// The instance's name: FMI 3.0's logMessage does not pass it.
    instance: String,
    /// Whether statuses are fmi3Status (named so when echoed).
    fmi3: bool,
}

impl LogSink {
    /// Keep `m` (dropping the oldest beyond KEPT_MESSAGES), echoing
    /// warnings and worse.
    fn record(&self, m: LogMessage) {
        if self.echo && m.status >= ffi::WARNING {
            eprintln!(
                "[{}] {} {}: {}",
                m.instance,
                if self.fmi3 {
                    crate::import3::status_name(m.status)
                } else {
                    ffi::status_name(m.status)
                },
                m.category,
                m.message
            );
        }
        if let Ok(mut v) = self.messages.lock() {
            if v.len() >= KEPT_MESSAGES {
                v.remove(0);
            }
            v.push(m);
        }
    }
}

/// C text, empty for NULL.
///
/// # Safety
/// `p` must be NULL or a NUL-terminated string.
unsafe fn c_text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}

/// fmi3LogMessageCallback: `env` is the instance's `LogSink`.
unsafe extern "C" fn log_message3(
    env: *mut c_void,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // Called from C: must not unwind.
    let _ = std::panic::catch_unwind(|| {
        let sink = &*(env as *const LogSink);
        sink.record(LogMessage {
            instance: sink.instance.clone(),
            status,
            category: c_text(category),
            message: c_text(message),
        });
    });
}

unsafe extern "C" fn log_sink(
    ctx: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    // Called from C: must not unwind.
    let _ = std::panic::catch_unwind(|| {
        let sink = &*(ctx as *const LogSink);
        sink.record(LogMessage {
            instance: c_text(instance),
            status,
            category: c_text(category),
            message: c_text(message),
        });
    });
}

unsafe extern "C" fn allocate(n: libc::size_t, size: libc::size_t) -> *mut c_void {
    libc::calloc(n, size)
}

unsafe extern "C" fn free(p: *mut c_void) {
    libc::free(p)
}

/// The lifecycle state the master has driven an instance to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    Instantiated,
    Initialization,
    Stepping,
    Terminated,
}

/// One co-simulation instance. Every call checks the returned status:
/// fmi2Warning passes, anything worse becomes an `Error` that carries the
/// instance's last log messages.
pub struct Slave {
    fmu: Arc<Fmu>,
    component: Component,
    name: String,
    phase: Phase,
    // Kept alive as long as the instance: the FMU may keep these pointers.
    _callbacks: Box<CallbackFunctions>,
    _env: Box<LogEnvironment>,
    sink: Box<LogSink>,
    /// FMU states saved by `get_state` and not yet freed: freed with the
    /// instance.
    states: Vec<*mut c_void>,
    /// FMI 3.0: start and stop time from `setup_experiment`, passed to
    /// fmi3EnterInitializationMode (3.0 has no fmi3SetupExperiment).
    experiment: (f64, Option<f64>),
}

/// An FMU state one `Slave` saved (fmi2FMUstate); only that instance can
/// set it, and frees it (`Slave::free_state`, or when dropped).
#[derive(Debug)]
pub struct SlaveState {
    ptr: *mut c_void,
}

// A handle only: the FMU state itself is used through its instance.
unsafe impl Send for SlaveState {}

unsafe impl Send for Slave {}

impl Slave {
    pub fn instantiate(
        fmu: &Arc<Fmu>,
        instance_name: &str,
        logging_on: bool,
    ) -> Result<Slave, Error> {
        let sink = Box::new(LogSink {
            messages: Mutex::new(Vec::new()),
            echo: true,
            instance: instance_name.to_string(),
            fmi3: fmu.is_fmi3(),
        });
        let env = Box::new(LogEnvironment {
            sink: log_sink,
            ctx: &*sink as *const LogSink as *mut c_void,
        });
        let callbacks = Box::new(CallbackFunctions {
            logger: Some(ffi::vdcs_master_logger),
            allocate_memory: Some(allocate),
            free_memory: Some(free),
            step_finished: None,
            component_environment: &*env as *const LogEnvironment as *mut c_void,
        });
        let nul = |what: &'static str| move |_| Error::Nul { what };
        let c_name = CString::new(instance_name).map_err(nul("instance name"))?;
        let c_guid = CString::new(fmu.info.guid.as_str()).map_err(nul("GUID"))?;
        let component = match fmu.api {
            Api::V2(f) => {
                let c_uri = CString::new(fmu.resource_uri()).map_err(nul("resource URI"))?;
                unsafe {
                    (f.instantiate)(
                        c_name.as_ptr(),
                        ffi::CO_SIMULATION,
                        c_guid.as_ptr(),
                        c_uri.as_ptr(),
                        &*callbacks,
                        0,
                        logging_on as c_int,
                    )
                }
            }
            Api::V3(f) => {
                let c_path = CString::new(fmu.resource_path()).map_err(nul("resource path"))?;
                unsafe {
                    (f.instantiate_co_simulation)(
                        c_name.as_ptr(),
                        c_guid.as_ptr(),
                        c_path.as_ptr(),
                        0,
                        logging_on as u8,
                        0,
                        0,
                        std::ptr::null(),
                        0,
                        &*sink as *const LogSink as *mut c_void,
                        Some(log_message3),
                        None,
                    )
                }
            }
        };
        if component.is_null() {
            let log = sink.messages.lock().map(|v| v.clone()).unwrap_or_default();
            return Err(Error::Instantiate {
                instance: instance_name.to_string(),
                model: fmu.info.model_identifier.clone(),
                messages: log.into_iter().map(|m| m.message).collect(),
            });
        }
        Ok(Slave {
            fmu: fmu.clone(),
            component,
            name: instance_name.to_string(),
            phase: Phase::Instantiated,
            _callbacks: callbacks,
            _env: env,
            sink,
            states: Vec::new(),
            experiment: (0.0, None),
        })
    }

    pub fn name(&self) -> &str {
        &self.name
    }

    pub fn fmu(&self) -> &Arc<Fmu> {
        &self.fmu
    }

    /// The latest messages (up to KEPT_MESSAGES) logged by this instance.
    pub fn messages(&self) -> Vec<LogMessage> {
        self.sink
            .messages
            .lock()
            .map(|v| v.clone())
            .unwrap_or_default()
    }

    fn check(&self, call: &'static str, status: ffi::Status) -> Result<(), Error> {
        if status == ffi::OK || status == ffi::WARNING {
            return Ok(());
        }
        Err(Error::Status {
            instance: self.name.clone(),
            call,
            status,
            messages: self.last_messages(),
        })
    }

    /// The texts of the last (up to 3) messages: what explains a failure.
    fn last_messages(&self) -> Vec<String> {
        let log = self.messages();
        let first = log.len().saturating_sub(3);
        log[first..].iter().map(|m| m.message.clone()).collect()
    }

    /// FMI 2.0: fmi2SetupExperiment (no tolerance). FMI 3.0 has no such
    /// call: start and stop are kept and passed to
    /// fmi3EnterInitializationMode, with the same "no tolerance".
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Error> {
        let f = match self.fmu.api {
            Api::V2(f) => f,
            Api::V3(_) => {
                self.experiment = (start, stop);
                return Ok(());
            }
        };
        let s = unsafe {
            (f.setup_experiment)(
                self.component,
                0,
                0.0,
                start,
                stop.is_some() as c_int,
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s)
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), Error> {
        let (call, s) = match self.fmu.api {
            Api::V2(f) => ("fmi2EnterInitializationMode", unsafe {
                (f.enter_initialization_mode)(self.component)
            }),
            Api::V3(f) => {
                let (start, stop) = self.experiment;
                let s = unsafe {
                    (f.enter_initialization_mode)(
                        self.component,
                        0,
                        0.0,
                        start,
                        stop.is_some() as u8,
                        stop.unwrap_or(0.0),
                    )
                };
                ("fmi3EnterInitializationMode", s)
            }
        };
        self.check(call, s)?;
        self.phase = Phase::Initialization;
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), Error> {
        let (call, s) = match self.fmu.api {
            Api::V2(f) => ("fmi2ExitInitializationMode", unsafe {
                (f.exit_initialization_mode)(self.component)
            }),
            Api::V3(f) => ("fmi3ExitInitializationMode", unsafe {
                (f.exit_initialization_mode)(self.component)
            }),
        };
        self.check(call, s)?;
        self.phase = Phase::Stepping;
        Ok(())
    }

    /// One communication step from `t` over `h`. FMI 3.0's out-arguments:
    /// a step that asks for event handling, ends the simulation or
    /// returns early is refused as a failed step (the master couples
    /// event-free co-simulation slaves at fixed steps).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        let (call, s) = match self.fmu.api {
            Api::V2(f) => ("fmi2DoStep", unsafe {
                (f.do_step)(self.component, t, h, 1)
            }),
            Api::V3(f) => {
                let (mut event, mut terminate, mut early) = (false, false, false);
                let mut last = t;
                let s = unsafe {
                    (f.do_step)(
                        self.component,
                        t,
                        h,
                        1,
                        &mut event,
                        &mut terminate,
                        &mut early,
                        &mut last,
                    )
                };
                if (s == ffi::OK || s == ffi::WARNING) && (event || terminate || early) {
                    ("fmi3DoStep", ffi::DISCARD)
                } else {
                    ("fmi3DoStep", s)
                }
            }
        };
        if s == ffi::OK || s == ffi::WARNING {
            return Ok(());
        }
        Err(Error::Step {
            instance: self.name.clone(),
            call,
            time: t,
            step: h,
            status: s,
            messages: self.last_messages(),
        })
    }

    /// Get an FMU state (fmi2GetFMUstate / fmi3GetFMUState) not yet
    /// recorded in `states`.
    fn raw_get_state(&mut self) -> Result<*mut c_void, Error> {
        let mut state: *mut c_void = std::ptr::null_mut();
        let (call, s) = match self.fmu.api {
            Api::V2(f) => ("fmi2GetFMUstate", unsafe {
                (f.get_fmu_state)(self.component, &mut state)
            }),
            Api::V3(f) => ("fmi3GetFMUState", unsafe {
                (f.get_fmu_state)(self.component, &mut state)
            }),
        };
        self.check(call, s)?;
        Ok(state)
    }

    /// Free an FMU state (fmi2FreeFMUstate / fmi3FreeFMUState).
    fn raw_free_state(&self, mut state: *mut c_void) -> (&'static str, ffi::Status) {
        match self.fmu.api {
            Api::V2(f) => ("fmi2FreeFMUstate", unsafe {
                (f.free_fmu_state)(self.component, &mut state)
            }),
            Api::V3(f) => ("fmi3FreeFMUState", unsafe {
                (f.free_fmu_state)(self.component, &mut state)
            }),
        }
    }

    /// Bytes of this instance's state serialized now (GetFMUstate +
    /// SerializedFMUstateSize), for sizing snapshots.
    pub fn serialized_state_size(&mut self) -> Result<usize, Error> {
        let state = self.raw_get_state()?;
        let mut size: libc::size_t = 0;
        let (call, s) = match self.fmu.api {
            Api::V2(f) => ("fmi2SerializedFMUstateSize", unsafe {
                (f.serialized_fmu_state_size)(self.component, state, &mut size)
            }),
            Api::V3(f) => ("fmi3SerializedFMUStateSize", unsafe {
                (f.serialized_fmu_state_size)(self.component, state, &mut size)
            }),
        };
        let (free_call, freed) = self.raw_free_state(state);
        self.check(call, s)?;
        self.check(free_call, freed)?;
        Ok(size)
    }

    /// GetFMUstate: a copy of this instance's whole state now, to
    /// continue from later with `set_state` (the study saves the approach
    /// to the barrier once instead of simulating it again). Freed by
    /// `free_state` or when the instance is dropped.
    pub fn get_state(&mut self) -> Result<SlaveState, Error> {
        let state = self.raw_get_state()?;
        self.states.push(state);
        Ok(SlaveState { ptr: state })
    }

    /// SetFMUstate: continue from a state `get_state` of this instance
    /// returned (parameters, inputs, outputs and time included).
    pub fn set_state(&mut self, state: &SlaveState) -> Result<(), Error> {
        if !self.states.contains(&state.ptr) {
            return Err(Error::new(format!(
                "{}: an FMU state this instance did not save (or freed)",
                self.name
            )));
        }
        let (call, s) = match self.fmu.api {
            Api::V2(f) => ("fmi2SetFMUstate", unsafe {
                (f.set_fmu_state)(self.component, state.ptr)
            }),
            Api::V3(f) => ("fmi3SetFMUState", unsafe {
                (f.set_fmu_state)(self.component, state.ptr)
            }),
        };
        self.check(call, s)?;
        self.phase = Phase::Stepping;
        Ok(())
    }

    /// FreeFMUstate of a state this instance saved.
    pub fn free_state(&mut self, state: SlaveState) -> Result<(), Error> {
        let Some(i) = self.states.iter().position(|p| *p == state.ptr) else {
            return Ok(());
        };
        let ptr = self.states.swap_remove(i);
        let (call, s) = self.raw_free_state(ptr);
        self.check(call, s)
    }

    /// SetDebugLogging: `on` for the given categories (all when empty).
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), Error> {
        let c: Vec<CString> = categories
            .iter()
            .map(|s| CString::new(*s).map_err(|_| Error::Nul { what: "category" }))
            .collect::<Result<_, _>>()?;
        let ptrs: Vec<*const std::os::raw::c_char> = c.iter().map(|s| s.as_ptr()).collect();
        let (call, s) = match self.fmu.api {
            Api::V2(f) => ("fmi2SetDebugLogging", unsafe {
                (f.set_debug_logging)(self.component, on as c_int, ptrs.len(), ptrs.as_ptr())
            }),
            Api::V3(f) => ("fmi3SetDebugLogging", unsafe {
                (f.set_debug_logging)(self.component, on as u8, ptrs.len(), ptrs.as_ptr())
            }),
        };
        self.check(call, s)
    }

    /// Log every declared category except the per-call trace (`logCalls`,
    /// and `logAll` which includes it): a master that keeps an FMU's
    /// messages for diagnosis should not pay for formatting and passing a
    /// message at every fmi2GetReal / fmi2SetReal / fmi2DoStep.
    pub fn log_all_but_calls(&mut self) -> Result<(), Error> {
        let fmu = self.fmu.clone();
        let keep: Vec<&str> = fmu
            .info
            .log_categories
            .iter()
            .map(|s| s.as_str())
            .filter(|n| *n != "logCalls" && *n != "logAll")
            .collect();
        if keep.len() == fmu.info.log_categories.len() {
            // Nothing to switch off (no categories declared, or no call trace).
            return Ok(());
        }
        self.set_debug_logging(false, &[])?;
        if keep.is_empty() {
            return Ok(());
        }
        self.set_debug_logging(true, &keep)
    }

    pub fn terminate(&mut self) -> Result<(), Error> {
        let (call, s) = self.raw_terminate();
        self.phase = Phase::Terminated;
        self.check(call, s)
    }

    fn raw_terminate(&self) -> (&'static str, ffi::Status) {
        match self.fmu.api {
            Api::V2(f) => ("fmi2Terminate", unsafe { (f.terminate)(self.component) }),
            Api::V3(f) => ("fmi3Terminate", unsafe { (f.terminate)(self.component) }),
        }
    }

    /// GetReal / GetFloat64 (FMI 3.0's nValues: one value per reference).
    pub fn get_real(&self, vrs: &[u32], out: &mut [f64]) -> Result<(), Error> {
        assert_eq!(vrs.len(), out.len());
        let (c, n, o) = (self.component, vrs.len(), out.as_mut_ptr());
        let (call, s) = match self.fmu.api {
            Api::V2(f) => ("fmi2GetReal", unsafe {
                (f.get_real)(c, vrs.as_ptr(), n, o)
            }),
            Api::V3(f) => ("fmi3GetFloat64", unsafe {
                (f.get_float64)(c, vrs.as_ptr(), n, o, n)
            }),
        };
        self.check(call, s)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Error> {
        assert_eq!(vrs.len(), values.len());
        let (c, n, v) = (self.component, vrs.len(), values.as_ptr());
        let (call, s) = match self.fmu.api {
            Api::V2(f) => ("fmi2SetReal", unsafe {
                (f.set_real)(c, vrs.as_ptr(), n, v)
            }),
            Api::V3(f) => ("fmi3SetFloat64", unsafe {
                (f.set_float64)(c, vrs.as_ptr(), n, v, n)
            }),
        };
        self.check(call, s)
    }

    pub fn get_integer(&self, vrs: &[u32], out: &mut [i32]) -> Result<(), Error> {
        assert_eq!(vrs.len(), out.len());
        let (c, n, o) = (self.component, vrs.len(), out.as_mut_ptr());
        let (call, s) = match self.fmu.api {
            Api::V2(f) => ("fmi2GetInteger", unsafe {
                (f.get_integer)(c, vrs.as_ptr(), n, o)
            }),
            Api::V3(f) => ("fmi3GetInt32", unsafe {
                (f.get_int32)(c, vrs.as_ptr(), n, o, n)
            }),
        };
        self.check(call, s)
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error> {
        assert_eq!(vrs.len(), values.len());
        let (c, n, v) = (self.component, vrs.len(), values.as_ptr());
        let (call, s) = match self.fmu.api {
            Api::V2(f) => ("fmi2SetInteger", unsafe {
                (f.set_integer)(c, vrs.as_ptr(), n, v)
            }),
            Api::V3(f) => ("fmi3SetInt32", unsafe {
                (f.set_int32)(c, vrs.as_ptr(), n, v, n)
            }),
        };
        self.check(call, s)
    }

    /// GetBoolean: FMI 2.0's are ints, FMI 3.0's C99 bools.
    pub fn get_boolean(&self, vrs: &[u32], out: &mut [bool]) -> Result<(), Error> {
        assert_eq!(vrs.len(), out.len());
        let (c, n) = (self.component, vrs.len());
        let (call, s) = match self.fmu.api {
            Api::V2(f) => {
                let mut raw = vec![0 as c_int; n];
                let s = unsafe { (f.get_boolean)(c, vrs.as_ptr(), n, raw.as_mut_ptr()) };
                for (o, r) in out.iter_mut().zip(raw) {
                    *o = r != 0;
                }
                ("fmi2GetBoolean", s)
            }
            Api::V3(f) => ("fmi3GetBoolean", unsafe {
                (f.get_boolean)(c, vrs.as_ptr(), n, out.as_mut_ptr(), n)
            }),
        };
        self.check(call, s)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), Error> {
        assert_eq!(vrs.len(), values.len());
        let (c, n) = (self.component, vrs.len());
        let (call, s) = match self.fmu.api {
            Api::V2(f) => {
                let raw: Vec<c_int> = values.iter().map(|&b| b as c_int).collect();
                ("fmi2SetBoolean", unsafe {
                    (f.set_boolean)(c, vrs.as_ptr(), n, raw.as_ptr())
                })
            }
            Api::V3(f) => ("fmi3SetBoolean", unsafe {
                (f.set_boolean)(c, vrs.as_ptr(), n, values.as_ptr(), n)
            }),
        };
        self.check(call, s)
    }

    /// Read one variable of any numeric type as f64 (Booleans as 0/1).
    pub fn get_as_f64(&self, var: &ScalarVariable) -> Result<f64, Error> {
        let vr = [var.value_reference];
        Ok(match var.kind {
            VarKind::Real => {
                let mut x = [0.0];
                self.get_real(&vr, &mut x)?;
                x[0]
            }
            VarKind::Integer => {
                let mut x = [0];
                self.get_integer(&vr, &mut x)?;
                x[0] as f64
            }
            VarKind::Boolean => {
                let mut x = [false];
                self.get_boolean(&vr, &mut x)?;
                x[0] as i32 as f64
            }
            VarKind::String => {
                return Err(Error::StringVariable {
                    instance: self.name.clone(),
                    variable: var.name.clone(),
                })
            }
        })
    }

    /// Set one variable of any numeric type from f64 (Integers must be
    /// whole numbers, Booleans 0 or 1).
    pub fn set_from_f64(&mut self, var: &ScalarVariable, x: f64) -> Result<(), Error> {
        let vr = [var.value_reference];
        match var.kind {
            VarKind::Real => self.set_real(&vr, &[x]),
            VarKind::Integer => {
                if x.fract() != 0.0 || !x.is_finite() {
                    return Err(Error::NotAnInteger {
                        instance: self.name.clone(),
                        variable: var.name.clone(),
                        value: x,
                    });
                }
                self.set_integer(&vr, &[x as i32])
            }
            VarKind::Boolean => self.set_boolean(&vr, &[x != 0.0]),
            VarKind::String => Err(Error::StringVariable {
                instance: self.name.clone(),
                variable: var.name.clone(),
            }),
        }
    }

    /// Set a variable by name (parameters before initialization, inputs).
    pub fn set_by_name(&mut self, name: &str, x: f64) -> Result<(), Error> {
        let fmu = self.fmu.clone();
        let var = fmu.variable(name)?;
        self.set_from_f64(var, x)
    }

    pub fn get_by_name(&self, name: &str) -> Result<f64, Error> {
        let var = self.fmu.variable(name)?;
        self.get_as_f64(var)
    }
}

impl Drop for Slave {
    fn drop(&mut self) {
        for ptr in std::mem::take(&mut self.states) {
            self.raw_free_state(ptr);
        }
        if self.phase == Phase::Stepping {
            self.raw_terminate();
        }
        match self.fmu.api {
            Api::V2(f) => unsafe { (f.free_instance)(self.component) },
            Api::V3(f) => unsafe { (f.free_instance)(self.component) },
        }
    }
}
