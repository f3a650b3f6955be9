//! FMI 3.0 counterparts of the packing helpers: every model packed as an
//! FMI 3.0 FMU from the same library as its FMI 2.0 one.

use fmi2_export::fmi3::ModelEntry;
use fmi2_export::packaging;
use std::path::PathBuf;

/// The project's models and the export layer's examples, as FMI 3.0, each
/// with its FMI 2.0 entry (the same table) and the library exporting both.
pub fn packed_models3() -> Vec<(
    &'static ModelEntry,
    &'static fmi2_export::fmi2::ModelEntry,
    PathBuf,
)> {
    let two = super::packed_models();
    let mut threes: Vec<&'static ModelEntry> = vdcs_crash::project_models3();
    threes.extend(
        fmi2_example_models::example_models3()
            .into_iter()
            .map(|(e, _)| e),
    );
    threes
        .into_iter()
        .map(|e3| {
            let (e2, so) = two
                .iter()
                .find(|(e2, _)| e2.identifier == e3.identifier)
                .expect("every FMI 3.0 model is exported as FMI 2.0 too");
            (e3, *e2, so.clone())
        })
        .collect()
}

/// Pack every FMI 3.0 model into target/test-fmus/<tag>/fmi3/.
pub fn pack_all3(
    tag: &str,
) -> Vec<(
    &'static ModelEntry,
    &'static fmi2_export::fmi2::ModelEntry,
    PathBuf,
)> {
    let dir = super::root()
        .join("target")
        .join("test-fmus")
        .join(tag)
        .join("fmi3");
    packed_models3()
        .into_iter()
        .map(|(e3, e2, so)| {
            let path = dir.join(format!("{}.fmu", e3.identifier));
            packaging::write_fmu3(e3, &so, &path).expect("packing works");
            (e3, e2, path)
        })
        .collect()
}

/// The fmi3 functions the C-ABI tests call, resolved by name from an
/// FMU's library with the header's types (the test's own table: the
/// importer of FMI 3.0 belongs to the master).
pub mod api {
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
}

/// The project's FMI 3.0 FMUs: $VDCS_FMUS/fmi3 (where `package` writes
/// them beside the FMI 2.0 ones) when $VDCS_FMUS is set, else packed once
/// per test binary by `pack_all3` into target/test-fmus/study/fmi3/,
/// beside `project_fmus()`'s FMI 2.0 ones.
pub fn project_fmus3() -> PathBuf {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| match std::env::var_os("VDCS_FMUS") {
        Some(d) => PathBuf::from(d).join("fmi3"),
        None => {
            let packed = pack_all3("study");
            packed[0]
                .2
                .parent()
                .expect("packed into a folder")
                .to_path_buf()
        }
    })
    .clone()
}
