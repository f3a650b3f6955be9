//! The plant as an FMI 3.0 FMU (fmus/fmi3/CrashPlant.fmu), driven through
//! its fmi3 C functions for `bench layer`: the same run and the same calls
//! per step as the FMI 2.0 measurement (set the coupled inputs, doStep, get
//! the outputs), so the two layers' costs are measured side by side.
//! The bench's own loader of the few functions it calls; its errors are
//! the message `bench` prints (see bench.rs).

use std::ffi::{c_char, c_void, CString};
use std::path::{Path, PathBuf};
use std::ptr::{null, null_mut};

type I = *mut c_void;
type S = i32;

type InstantiateFn = unsafe extern "C" fn(
    *const c_char,
    *const c_char,
    *const c_char,
    bool,
    bool,
    bool,
    bool,
    *const u32,
    usize,
    *mut c_void,
    *const c_void,
    *const c_void,
) -> I;
type FreeFn = unsafe extern "C" fn(I);
type EnterInitFn = unsafe extern "C" fn(I, bool, f64, f64, bool, f64) -> S;
type ExitInitFn = unsafe extern "C" fn(I) -> S;
type SetFloat64Fn = unsafe extern "C" fn(I, *const u32, usize, *const f64, usize) -> S;
type SetInt32Fn = unsafe extern "C" fn(I, *const u32, usize, *const i32, usize) -> S;
type GetFloat64Fn = unsafe extern "C" fn(I, *const u32, usize, *mut f64, usize) -> S;
type DoStepFn =
    unsafe extern "C" fn(I, f64, f64, bool, *mut bool, *mut bool, *mut bool, *mut f64) -> S;

/// The fmi3 functions of one loaded library that the benchmark calls.
pub struct Plant3 {
    instantiate: InstantiateFn,
    free_instance: FreeFn,
    enter_init: EnterInitFn,
    exit_init: ExitInitFn,
    set_float64: SetFloat64Fn,
    set_int32: SetInt32Fn,
    get_float64: GetFloat64Fn,
    do_step: DoStepFn,
    token: CString,
}

/// A live FMI 3.0 instance.
pub struct Instance3<'a> {
    api: &'a Plant3,
    c: I,
}

fn status(what: &str, s: S) -> Result<(), String> {
    if s <= 1 {
        Ok(())
    } else {
        Err(format!("{what} returned {s}"))
    }
}

impl Plant3 {
    /// Unpack `fmu` into `into` and resolve its library's functions.
    pub fn load(fmu: &Path, into: &Path) -> Result<Plant3, String> {
        let _ = std::fs::remove_dir_all(into);
        let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        zip::ZipArchive::new(file)
            .and_then(|mut z| z.extract(into))
            .map_err(|e| format!("{}: {e}", fmu.display()))?;
        let xml = std::fs::read_to_string(into.join("modelDescription.xml"))
            .map_err(|e| e.to_string())?;
        let attr = |name: &str| {
            let key = format!("{name}=\"");
            let at = xml
                .find(&key)
                .ok_or(format!("no {name} in {}", fmu.display()))?
                + key.len();
            let end = xml[at..].find('"').ok_or("unterminated attribute")?;
            Ok::<String, String>(xml[at..at + end].to_string())
        };
        let token = CString::new(attr("instantiationToken")?).map_err(|e| e.to_string())?;
        let id = attr("modelIdentifier")?;
        let so: PathBuf = into.join(format!("binaries/x86_64-linux/{id}.so"));
        let path = CString::new(so.to_string_lossy().into_owned()).map_err(|e| e.to_string())?;
        // SAFETY: dlopen/dlsym with NUL-terminated names; each symbol is
        // given the type fmi3FunctionTypes.h declares for it.
        unsafe {
            let lib = libc::dlopen(path.as_ptr(), libc::RTLD_NOW | libc::RTLD_LOCAL);
            if lib.is_null() {
                return Err(format!("dlopen {} failed", so.display()));
            }
            let sym = |name: &str| {
                let n = CString::new(name).expect("no NUL");
                let p = libc::dlsym(lib, n.as_ptr());
                if p.is_null() {
                    Err(format!("{} has no {name}", so.display()))
                } else {
                    Ok(p)
                }
            };
            Ok(Plant3 {
                instantiate: std::mem::transmute::<*mut c_void, InstantiateFn>(sym(
                    "fmi3InstantiateCoSimulation",
                )?),
                free_instance: std::mem::transmute::<*mut c_void, FreeFn>(sym("fmi3FreeInstance")?),
                enter_init: std::mem::transmute::<*mut c_void, EnterInitFn>(sym(
                    "fmi3EnterInitializationMode",
                )?),
                exit_init: std::mem::transmute::<*mut c_void, ExitInitFn>(sym(
                    "fmi3ExitInitializationMode",
                )?),
                set_float64: std::mem::transmute::<*mut c_void, SetFloat64Fn>(sym(
                    "fmi3SetFloat64",
                )?),
                set_int32: std::mem::transmute::<*mut c_void, SetInt32Fn>(sym("fmi3SetInt32")?),
                get_float64: std::mem::transmute::<*mut c_void, GetFloat64Fn>(sym(
                    "fmi3GetFloat64",
                )?),
                do_step: std::mem::transmute::<*mut c_void, DoStepFn>(sym("fmi3DoStep")?),
                token,
            })
        }
    }

    /// An initialized instance with the given Float64 and Int32 parameters set.
    pub fn instance(
        &self,
        reals: &[(u32, f64)],
        ints: &[(u32, i32)],
    ) -> Result<Instance3<'_>, String> {
        // SAFETY: the arguments fmi3InstantiateCoSimulation takes; no logger.
        let c = unsafe {
            (self.instantiate)(
                c"bench".as_ptr(),
                self.token.as_ptr(),
                null(),
                false,
                false,
                false,
                false,
                null(),
                0,
                null_mut(),
                null(),
                null(),
            )
        };
        if c.is_null() {
            return Err("fmi3InstantiateCoSimulation failed".into());
        }
        let i = Instance3 { api: self, c };
        for (vr, x) in reals {
            i.set(&[*vr], &[*x])?;
        }
        for (vr, x) in ints {
            // SAFETY: one value reference, one value.
            status("fmi3SetInt32", unsafe { (self.set_int32)(c, vr, 1, x, 1) })?;
        }
        // SAFETY: a live instance.
        unsafe {
            status(
                "fmi3EnterInitializationMode",
                (self.enter_init)(c, false, 0.0, 0.0, false, 0.0),
            )?;
            status("fmi3ExitInitializationMode", (self.exit_init)(c))?;
        }
        Ok(i)
    }
}

impl Instance3<'_> {
    pub fn set(&self, vr: &[u32], x: &[f64]) -> Result<(), String> {
        // SAFETY: arrays of the stated lengths.
        status("fmi3SetFloat64", unsafe {
            (self.api.set_float64)(self.c, vr.as_ptr(), vr.len(), x.as_ptr(), x.len())
        })
    }
    pub fn get(&self, vr: &[u32], y: &mut [f64]) -> Result<(), String> {
        // SAFETY: arrays of the stated lengths.
        status("fmi3GetFloat64", unsafe {
            (self.api.get_float64)(self.c, vr.as_ptr(), vr.len(), y.as_mut_ptr(), y.len())
        })
    }
    pub fn step(&self, t: f64, h: f64) -> Result<(), String> {
        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
        // SAFETY: four valid out-pointers.
        status("fmi3DoStep", unsafe {
            (self.api.do_step)(
                self.c, t, h, true, &mut ev, &mut term, &mut early, &mut last,
            )
        })
    }
}

impl Drop for Instance3<'_> {
    fn drop(&mut self) {
        // SAFETY: freed once, here.
        unsafe { (self.api.free_instance)(self.c) }
    }
}
