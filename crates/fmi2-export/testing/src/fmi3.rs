//! The fmi3 functions the C-ABI tests call, resolved by name from an
//! FMU's library with the header's types (the tests' own table: the
//! importer of FMI 3.0 belongs to the master), a logger into a [`Sink`],
//! and one instance of an unpacked FMI 3.0 FMU ([`Inst`]).

use fmi2_export::fmi3::types::*;
use std::ffi::{c_char, c_int, CStr, CString};
use std::path::Path;
use std::sync::Mutex;

type I = Fmi3Instance;
type S = Fmi3Status;
type Vr = *const Fmi3ValueReference;

macro_rules! table {
    ($($field:ident : $name:literal : $ty:ty),+ $(,)?) => {
        /// Function pointers of one loaded library.
        #[derive(Clone, Copy)]
        pub struct Api { $(pub $field: $ty),+ }
        impl Api {
            /// # Safety
            /// `so` must be an FMI 3.0 library.
            pub unsafe fn load(so: &Path) -> Api {
                let path = CString::new(so.to_str().unwrap()).unwrap();
                let lib = libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL);
                assert!(!lib.is_null(), "dlopen {}", so.display());
                Api { $($field: {
                    let p = libc::dlsym(lib, concat!($name, "\0").as_ptr() as *const c_char);
                    assert!(!p.is_null(), "{} has no {}", so.display(), $name);
                    std::mem::transmute::<*mut std::ffi::c_void, $ty>(p)
                }),+ }
            }
        }
    };
}

table! {
    instantiate: "fmi3InstantiateCoSimulation": unsafe extern "C" fn(Fmi3String, Fmi3String, Fmi3String, u8, u8, u8, u8, Vr, usize, Fmi3InstanceEnvironment, Option<Fmi3LogMessageCallback>, Option<Fmi3IntermediateUpdateCallback>) -> I,
    free_instance: "fmi3FreeInstance": unsafe extern "C" fn(I),
    set_debug_logging: "fmi3SetDebugLogging": unsafe extern "C" fn(I, u8, usize, *const Fmi3String) -> S,
    enter_init: "fmi3EnterInitializationMode": unsafe extern "C" fn(I, u8, f64, f64, u8, f64) -> S,
    exit_init: "fmi3ExitInitializationMode": unsafe extern "C" fn(I) -> S,
    terminate: "fmi3Terminate": unsafe extern "C" fn(I) -> S,
    reset: "fmi3Reset": unsafe extern "C" fn(I) -> S,
    get_float64: "fmi3GetFloat64": unsafe extern "C" fn(I, Vr, usize, *mut f64, usize) -> S,
    set_float64: "fmi3SetFloat64": unsafe extern "C" fn(I, Vr, usize, *const f64, usize) -> S,
    get_int32: "fmi3GetInt32": unsafe extern "C" fn(I, Vr, usize, *mut i32, usize) -> S,
    set_int32: "fmi3SetInt32": unsafe extern "C" fn(I, Vr, usize, *const i32, usize) -> S,
    get_boolean: "fmi3GetBoolean": unsafe extern "C" fn(I, Vr, usize, *mut u8, usize) -> S,
    set_boolean: "fmi3SetBoolean": unsafe extern "C" fn(I, Vr, usize, *const u8, usize) -> S,
    get_string: "fmi3GetString": unsafe extern "C" fn(I, Vr, usize, *mut Fmi3String, usize) -> S,
    set_string: "fmi3SetString": unsafe extern "C" fn(I, Vr, usize, *const Fmi3String, usize) -> S,
    get_state: "fmi3GetFMUState": unsafe extern "C" fn(I, *mut Fmi3FmuState) -> S,
    set_state: "fmi3SetFMUState": unsafe extern "C" fn(I, Fmi3FmuState) -> S,
    free_state: "fmi3FreeFMUState": unsafe extern "C" fn(I, *mut Fmi3FmuState) -> S,
    state_size: "fmi3SerializedFMUStateSize": unsafe extern "C" fn(I, Fmi3FmuState, *mut usize) -> S,
    serialize: "fmi3SerializeFMUState": unsafe extern "C" fn(I, Fmi3FmuState, *mut u8, usize) -> S,
    deserialize: "fmi3DeserializeFMUState": unsafe extern "C" fn(I, *const u8, usize, *mut Fmi3FmuState) -> S,
    do_step: "fmi3DoStep": unsafe extern "C" fn(I, f64, f64, u8, *mut bool, *mut bool, *mut bool, *mut f64) -> S,
    enter_event_mode: "fmi3EnterEventMode": unsafe extern "C" fn(I) -> S,
    get_uint64: "fmi3GetUInt64": unsafe extern "C" fn(I, Vr, usize, *mut u64, usize) -> S,
    fmi2_instantiate: "fmi2Instantiate": unsafe extern "C" fn(*const c_char, c_int, *const c_char, *const c_char, *const fmi2_export::fmi2::types::Fmi2CallbackFunctions, c_int, c_int) -> *mut std::ffi::c_void,
    fmi2_free_instance: "fmi2FreeInstance": unsafe extern "C" fn(*mut std::ffi::c_void),
    fmi2_enter_init: "fmi2EnterInitializationMode": unsafe extern "C" fn(*mut std::ffi::c_void) -> c_int,
}

/// What an instance's logMessage received: (status, category, message).
#[derive(Default)]
pub struct Sink {
    pub lines: Mutex<Vec<(c_int, String, String)>>,
}

impl Sink {
    pub fn errors(&self) -> usize {
        self.lines
            .lock()
            .unwrap()
            .iter()
            .filter(|l| l.0 >= 3)
            .count()
    }
    pub fn count(&self) -> usize {
        self.lines.lock().unwrap().len()
    }
    pub fn last(&self) -> String {
        self.lines
            .lock()
            .unwrap()
            .last()
            .map(|l| l.2.clone())
            .unwrap_or_default()
    }
}

/// fmi3LogMessageCallback into the `Sink` the environment points to.
///
/// # Safety
/// `env` must point to a live `Sink`; `category` and `message` must be
/// NULL or NUL-terminated strings (the FMU's calling convention).
pub unsafe extern "C" fn log_message(
    env: Fmi3InstanceEnvironment,
    status: Fmi3Status,
    category: Fmi3String,
    message: Fmi3String,
) {
    let sink = &*(env as *const Sink);
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    sink.lines
        .lock()
        .unwrap()
        .push((status, text(category), text(message)));
}

/// The status codes of fmi3Status.
pub const OK: Fmi3Status = 0;
pub const WARNING: Fmi3Status = 1;
pub const DISCARD: Fmi3Status = 2;
pub const ERROR: Fmi3Status = 3;

/// An unpacked FMI 3.0 FMU: its entry, library and folder.
pub struct Unpacked3 {
    pub entry: &'static fmi2_export::fmi3::ModelEntry,
    pub so: std::path::PathBuf,
    pub dir: std::path::PathBuf,
}

/// Unpack packed FMI 3.0 FMUs (as `crate::pack3` returns them) into
/// `dir`/<id>/.
pub fn unpack3(
    packed: Vec<(
        &'static fmi2_export::fmi3::ModelEntry,
        &'static fmi2_export::fmi2::ModelEntry,
        std::path::PathBuf,
    )>,
    dir: &Path,
) -> Vec<Unpacked3> {
    packed
        .into_iter()
        .map(|(e3, _, fmu)| {
            let into = dir.join(e3.identifier);
            crate::unpack(&fmu, &into);
            let so = into.join(format!("binaries/x86_64-linux/{}.so", e3.identifier));
            Unpacked3 {
                entry: e3,
                so,
                dir: into,
            }
        })
        .collect()
}

/// One instance of an unpacked FMI 3.0 FMU, with its logger's sink; freed
/// on drop.
pub struct Inst {
    pub api: Api,
    pub c: Fmi3Instance,
    pub sink: Box<Sink>,
}

impl Inst {
    /// Instantiate (Co-Simulation, with the given loggingOn), panicking on
    /// refusal.
    pub fn new(u: &Unpacked3, logging_on: bool) -> Inst {
        let api = unsafe { Api::load(&u.so) };
        let sink = Box::<Sink>::default();
        let token = CString::new(u.entry.instantiation_token.clone()).unwrap();
        let res = CString::new(format!("{}/resources/", u.dir.display())).unwrap();
        let c = unsafe {
            (api.instantiate)(
                c"contract".as_ptr(),
                token.as_ptr(),
                res.as_ptr(),
                0,
                logging_on as u8,
                0,
                0,
                std::ptr::null(),
                0,
                &*sink as *const Sink as *mut std::ffi::c_void,
                Some(log_message),
                None,
            )
        };
        assert!(!c.is_null(), "{} instantiates", u.entry.identifier);
        Inst { api, c, sink }
    }

    /// Log only errors (every refusal must come with its reason).
    pub fn errors_only(&self) {
        let cats = [c"logStatusError".as_ptr()];
        assert_eq!(
            unsafe { (self.api.set_debug_logging)(self.c, 1, 1, cats.as_ptr()) },
            OK
        );
    }

    /// Enter and exit initialization (start time 0, the given stop time).
    pub fn init(&self, stop: Option<f64>) {
        unsafe {
            assert_eq!(
                (self.api.enter_init)(
                    self.c,
                    0,
                    0.0,
                    0.0,
                    stop.is_some() as u8,
                    stop.unwrap_or(0.0)
                ),
                OK
            );
            assert_eq!((self.api.exit_init)(self.c), OK);
        }
    }

    /// One fmi3DoStep: (status, terminateSimulation, lastSuccessfulTime).
    pub fn step(&self, t: f64, h: f64) -> (Fmi3Status, bool, f64) {
        let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        let s = unsafe {
            (self.api.do_step)(self.c, t, h, 1, &mut ev, &mut term, &mut early, &mut last)
        };
        if s <= DISCARD {
            assert!(!ev && !early, "eventHandlingNeeded / earlyReturn set");
        }
        (s, term, last)
    }

    /// One Float64, panicking with the logged reason on a refusal.
    pub fn float64(&self, r: u32) -> f64 {
        let mut x = f64::NAN;
        assert_eq!(
            unsafe { (self.api.get_float64)(self.c, &r, 1, &mut x, 1) },
            OK,
            "{}",
            self.sink.last()
        );
        x
    }

    /// Every Float64 of `vrs`, as bits.
    pub fn float64_bits(&self, vrs: &[u32]) -> Vec<u64> {
        let mut v = vec![0.0; vrs.len()];
        let s = unsafe {
            (self.api.get_float64)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len())
        };
        assert_eq!(s, OK, "{}", self.sink.last());
        v.iter().map(|x| x.to_bits()).collect()
    }

    /// A call that must be refused with fmi3Error and a logged reason
    /// containing `why`.
    pub fn refused(&self, s: Fmi3Status, why: &str) {
        assert_eq!(s, ERROR, "accepted; expected a refusal saying {why:?}");
        let last = self.sink.last();
        assert!(last.contains(why), "logged {last:?}, expected {why:?}");
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        unsafe { (self.api.free_instance)(self.c) }
    }
}

/// A state serialized half way through the default experiment of `u`
/// restores the rest of the run bit for bit in a second instance;
/// corrupted bytes are refused, and so are its bytes in an instance of
/// `other` (another model) when given.
pub fn serialized_states_restore_bit_for_bit(u: &Unpacked3, other: Option<&Unpacked3>) {
    let e = u.entry;
    let md = e.description;
    let de = &md.default_experiment;
    let h = de.step_size;
    let n = 40usize.min(((de.stop_time - de.start_time) / h).round() as usize);
    let half = n / 2;
    let reals: Vec<u32> = md
        .variables_of(fmi2_export::description::VarType::Real)
        .map(|v| v.value_reference)
        .collect();
    // steps from..n, every Float64 after each, as bits
    let run = |i: &Inst, from: usize| -> Vec<u64> {
        let mut out = Vec::new();
        for k in from..n {
            let t = de.start_time + k as f64 * h;
            assert_eq!(i.step(t, h).0, OK, "{}: {}", e.identifier, i.sink.last());
            out.extend(i.float64_bits(&reals));
        }
        out
    };
    let a = Inst::new(u, false);
    a.errors_only();
    unsafe {
        assert_eq!((a.api.enter_init)(a.c, 0, 0.0, de.start_time, 0, 0.0), OK);
        assert_eq!((a.api.exit_init)(a.c), OK);
    }
    for k in 0..half {
        assert_eq!(a.step(de.start_time + k as f64 * h, h).0, OK);
    }
    let bytes = serialized(&a);
    let original = run(&a, half);
    let b = Inst::new(u, false);
    b.errors_only();
    restore(&b, &bytes);
    assert_eq!(
        run(&b, half),
        original,
        "{}: restored run differs",
        e.identifier
    );
    if let Some(other) = other {
        let o = Inst::new(other, false);
        o.errors_only();
        let mut st: Fmi3FmuState = std::ptr::null_mut();
        unsafe {
            o.refused(
                (o.api.deserialize)(o.c, bytes.as_ptr(), bytes.len(), &mut st),
                "this instance is",
            );
        }
    }
}

/// The instance's state, serialized (a buffer one byte short refused).
fn serialized(a: &Inst) -> Vec<u8> {
    unsafe {
        let mut st: Fmi3FmuState = std::ptr::null_mut();
        assert_eq!((a.api.get_state)(a.c, &mut st), OK);
        let mut size = 0;
        assert_eq!((a.api.state_size)(a.c, st, &mut size), OK);
        let mut b = vec![0u8; size];
        a.refused(
            (a.api.serialize)(a.c, st, b.as_mut_ptr(), size - 1),
            "too small",
        );
        assert_eq!((a.api.serialize)(a.c, st, b.as_mut_ptr(), size), OK);
        assert_eq!((a.api.free_state)(a.c, &mut st), OK);
        b
    }
}

/// Deserialize `bytes` into `b` and set it; the same bytes with one bit
/// flipped are refused by their checksum.
fn restore(b: &Inst, bytes: &[u8]) {
    unsafe {
        let mut st: Fmi3FmuState = std::ptr::null_mut();
        assert_eq!(
            (b.api.deserialize)(b.c, bytes.as_ptr(), bytes.len(), &mut st),
            OK
        );
        assert_eq!((b.api.set_state)(b.c, st), OK, "{}", b.sink.last());
        assert_eq!((b.api.free_state)(b.c, &mut st), OK);
        let mut bad = bytes.to_vec();
        bad[bytes.len() / 2] ^= 0x10;
        let mut st: Fmi3FmuState = std::ptr::null_mut();
        b.refused(
            (b.api.deserialize)(b.c, bad.as_ptr(), bad.len(), &mut st),
            "checksum",
        );
        assert!(st.is_null());
    }
}
