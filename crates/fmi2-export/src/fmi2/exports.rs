//! The 34 C entry points of fmi2Functions.h.
//!
//! `fmi2_export!(ModelA, ModelB, ...)` (invoked once, in src/models/mod.rs)
//! generates the `#[no_mangle] extern "C"` functions; each is a one-line
//! call into the plain functions below, which do the work shared by all of
//! them: check pointers, check the state table, catch panics, log why a call
//! failed. Only fmi2Instantiate needs the list of models.
//!
//! # Safety
//! Every `unsafe fn` here takes the arguments of the fmi2 function of the
//! same name, as the master passed them: the contract is the standard's
//! (valid or NULL pointers, arrays of the stated lengths, an fmi2Component
//! returned by fmi2Instantiate and not yet freed). NULL pointers are checked.
#![allow(clippy::missing_safety_doc)]

use super::instance::{Component, FmuState, InstanceArgs};
use super::logging::{to_cstring, Logger};
use super::registry::{own_library_stem, select, ModelEntry};
use super::state::{Call, State};
use super::types::*;
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

/// The opaque fmi2Component is a thin pointer to this. The tag comes first
/// so that a pointer which is not one of our live instances (a pointer to
/// other memory of the master, an fmi2FMUstate passed as a component, an
/// instance freed with fmi2FreeInstance while its memory is still mapped) is
/// recognised and refused before anything else of it is used. This guards
/// the mistakes a master can make with pointers it got from us; a random
/// address can still fault when its first 8 bytes are read, and nothing in
/// C can guard that.
#[repr(C)]
struct Handle {
    tag: u64,
    comp: Box<dyn Component>,
}

/// "VDCSINST" in ASCII: the tag of a live instance.
const INSTANCE_TAG: u64 = u64::from_be_bytes(*b"VDCSINST");
/// Written over the tag by fmi2FreeInstance.
const FREED_TAG: u64 = u64::from_be_bytes(*b"freedIns");

/// The live instance behind a component pointer, or why there is none.
unsafe fn handle<'a>(c: Fmi2Component) -> Option<&'a mut Handle> {
    if c.is_null() || !(c as usize).is_multiple_of(std::mem::align_of::<Handle>()) {
        return None;
    }
    let h = c as *mut Handle;
    if std::ptr::addr_of!((*h).tag).read() != INSTANCE_TAG {
        return None;
    }
    Some(&mut *h)
}

pub(crate) fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".to_string())
}

/// Last line of defence: whatever happens inside, nothing unwinds into C.
pub(crate) fn guard<T>(on_panic: T, f: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(on_panic)
}

/// A slice from a C array; NULL is fine for an empty array.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(format!("{what} is NULL"))
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}

pub(crate) unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], String> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(format!("{what} is NULL"))
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

pub(crate) unsafe fn out<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, String> {
    p.as_mut().ok_or_else(|| format!("{what} is NULL"))
}

pub(crate) unsafe fn string(p: *const c_char) -> Option<String> {
    (!p.is_null()).then(|| CStr::from_ptr(p).to_string_lossy().into_owned())
}

/// The shared entry of every instance function: pointer, state table,
/// `logCalls`, panic catching, and logging of the reason of a failure.
unsafe fn call(
    c: Fmi2Component,
    which: Call,
    args: impl FnOnce() -> String,
    f: impl FnOnce(&mut dyn Component) -> Result<Status, String>,
) -> Fmi2Status {
    // Not one of our instances: there is no logger to say why.
    let Some(handle) = handle(c) else {
        return Status::Error.into();
    };
    let comp: &mut dyn Component = handle.comp.as_mut();
    guard(Status::Fatal.into(), || {
        comp.logger()
            .call(|| format!("{}({})", which.name(), args()));
        if let Err(e) = which.check(comp.state()) {
            comp.logger().error(&e);
            return Status::Error.into();
        }
        match catch_unwind(AssertUnwindSafe(|| f(&mut *comp))) {
            Ok(Ok(s)) => s.into(),
            Ok(Err(e)) => {
                comp.logger().error(&format!("{}: {e}", which.name()));
                Status::Error.into()
            }
            Err(p) => {
                // A panic in Reset leaves nothing to go back to.
                let (state, status) = if which == Call::Reset {
                    (State::Fatal, Status::Fatal)
                } else {
                    (State::Error, Status::Error)
                };
                comp.fail(state);
                comp.logger().status(
                    status,
                    &format!(
                        "{}: internal error (panic): {}; instance is now in state {state:?}",
                        which.name(),
                        panic_message(&*p)
                    ),
                );
                status.into()
            }
        }
    })
}

fn unsupported(what: &str, flag: &str) -> Result<Status, String> {
    Err(format!(
        "{what} is not supported ({flag} = false in modelDescription.xml)"
    ))
}

pub fn get_types_platform() -> *const c_char {
    TYPES_PLATFORM.as_ptr()
}

pub fn get_version() -> *const c_char {
    VERSION.as_ptr()
}

/// Parse the resource location URI: `file:///path`, `file:/path` or
/// `file://localhost/path`, percent-encoded. The folder need not exist.
/// `Err` is the message fmi2Instantiate logs (a message is all a master
/// gets from it).
pub fn parse_resource_location(uri: &str) -> Result<PathBuf, String> {
    use std::os::unix::ffi::OsStringExt;
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("resource location \"{uri}\" is not a file: URI"))?;
    let path = if let Some(auth) = rest.strip_prefix("//") {
        let (host, path) = auth.split_at(auth.find('/').unwrap_or(auth.len()));
        if !(host.is_empty() || host == "localhost") {
            return Err(format!(
                "resource location \"{uri}\" names a remote host \"{host}\""
            ));
        }
        path
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!("resource location \"{uri}\" has no absolute path"));
    }
    let bytes = path.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok());
            let b = hex
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| format!("resource location \"{uri}\" has a bad percent escape"))?;
            decoded.push(b);
            i += 3;
        } else {
            decoded.push(bytes[i]);
            i += 1;
        }
    }
    Ok(PathBuf::from(std::ffi::OsString::from_vec(decoded)))
}

/// fmi2Instantiate. Returns NULL, with the reason logged, for anything it
/// cannot accept; copies every string it keeps.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate(
    registry: &[ModelEntry],
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    guard(std::ptr::null_mut(), || {
        let Some(functions) = functions.as_ref() else {
            return std::ptr::null_mut();
        };
        let name = string(instance_name);
        let refuse = |why: &str| {
            if let Some(cb) = functions.logger {
                let n = to_cstring(name.as_deref().unwrap_or(""));
                let m = to_cstring(&format!("fmi2Instantiate: {why}"));
                cb(
                    functions.component_environment,
                    n.as_ptr(),
                    Status::Error.into(),
                    c"logStatusError".as_ptr(),
                    c"%s".as_ptr(),
                    m.as_ptr(),
                );
            }
            std::ptr::null_mut()
        };
        let Some(name) = name.clone() else {
            return refuse("instanceName is NULL");
        };
        if fmu_type != FMI2_CO_SIMULATION {
            return refuse(&format!(
                "only Co-Simulation is supported (fmuType = {fmu_type}, fmi2CoSimulation = 1)"
            ));
        }
        let Some(guid) = string(guid) else {
            return refuse("fmuGUID is NULL");
        };
        let entry = match select(registry, &guid, own_library_stem().as_deref()) {
            Ok(e) => e,
            Err(e) => return refuse(&e),
        };
        let Some(location) = string(resource_location) else {
            return refuse("fmuResourceLocation is NULL");
        };
        let resource_dir = match parse_resource_location(&location) {
            Ok(p) => p,
            Err(e) => return refuse(&e),
        };
        let logger = Logger::new(
            functions.logger,
            functions.component_environment,
            &name,
            logging_on != 0,
            entry.description,
        );
        let comp = entry.instantiate(InstanceArgs {
            resource_dir,
            logger,
        });
        Box::into_raw(Box::new(Handle {
            tag: INSTANCE_TAG,
            comp,
        })) as Fmi2Component
    })
}

pub unsafe fn free_instance(c: Fmi2Component) {
    guard((), || {
        // NULL and pointers that are not a live instance are ignored (the
        // function has no status to refuse them with).
        if let Some(h) = handle(c) {
            h.comp.logger().call(|| "fmi2FreeInstance()".to_string());
            h.tag = FREED_TAG;
            drop(Box::from_raw(h as *mut Handle));
        }
    })
}

pub unsafe fn set_debug_logging(
    c: Fmi2Component,
    on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    call(
        c,
        Call::SetDebugLogging,
        || format!("loggingOn={on}, nCategories={n}"),
        |comp| {
            let cats = slice(categories, n, "categories")?
                .iter()
                .map(|&p| string(p).ok_or("a category is NULL".to_string()))
                .collect::<Result<Vec<_>, _>>()?;
            comp.logger().set_debug_logging(on != 0, &cats)?;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn setup_experiment(
    c: Fmi2Component,
    tolerance_defined: Fmi2Boolean,
    tolerance: f64,
    start: f64,
    stop_defined: Fmi2Boolean,
    stop: f64,
) -> Fmi2Status {
    call(
        c,
        Call::SetupExperiment,
        || {
            format!("tolerance={tolerance} ({tolerance_defined}), start={start}, stop={stop} ({stop_defined})")
        },
        |comp| {
            comp.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start,
                (stop_defined != 0).then_some(stop),
            )
        },
    )
}

pub unsafe fn enter_initialization_mode(c: Fmi2Component) -> Fmi2Status {
    call(c, Call::EnterInitializationMode, String::new, |comp| {
        comp.enter_initialization_mode()
    })
}

pub unsafe fn exit_initialization_mode(c: Fmi2Component) -> Fmi2Status {
    call(c, Call::ExitInitializationMode, String::new, |comp| {
        comp.exit_initialization_mode()
    })
}

pub unsafe fn terminate(c: Fmi2Component) -> Fmi2Status {
    call(c, Call::Terminate, String::new, |comp| comp.terminate())
}

pub unsafe fn reset(c: Fmi2Component) -> Fmi2Status {
    call(c, Call::Reset, String::new, |comp| comp.reset())
}

macro_rules! get_set {
    ($get:ident, $set:ident, $t:ty, $getc:ident, $setc:ident, $gm:ident, $sm:ident) => {
        pub unsafe fn $get(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            n: usize,
            value: *mut $t,
        ) -> Fmi2Status {
            call(
                c,
                Call::$getc,
                || format!("nvr={n}"),
                |comp| {
                    let vr = slice(vr, n, "vr[]")?;
                    let value = slice_mut(value, n, "value[]")?;
                    comp.$gm(vr, value)
                },
            )
        }
        pub unsafe fn $set(
            c: Fmi2Component,
            vr: *const Fmi2ValueReference,
            n: usize,
            value: *const $t,
        ) -> Fmi2Status {
            call(
                c,
                Call::$setc,
                || format!("nvr={n}"),
                |comp| {
                    let vr = slice(vr, n, "vr[]")?;
                    let value = slice(value, n, "value[]")?;
                    comp.$sm(vr, value)
                },
            )
        }
    };
}

get_set!(get_real, set_real, Fmi2Real, GetReal, SetReal, get_real, set_real);
get_set!(
    get_integer,
    set_integer,
    Fmi2Integer,
    GetInteger,
    SetInteger,
    get_integer,
    set_integer
);
get_set!(
    get_boolean,
    set_boolean,
    Fmi2Boolean,
    GetBoolean,
    SetBoolean,
    get_boolean,
    set_boolean
);

pub unsafe fn get_string(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    call(
        c,
        Call::GetString,
        || format!("nvr={n}"),
        |comp| {
            let vr = slice(vr, n, "vr[]")?;
            let value = slice_mut(value, n, "value[]")?;
            comp.get_string(vr, value)
        },
    )
}

pub unsafe fn set_string(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    call(
        c,
        Call::SetString,
        || format!("nvr={n}"),
        |comp| {
            let vr = slice(vr, n, "vr[]")?;
            let strings = slice(value, n, "value[]")?
                .iter()
                .map(|&p| string(p).ok_or("a string value is NULL".to_string()))
                .collect::<Result<Vec<_>, _>>()?;
            comp.set_string(vr, &strings)
        },
    )
}

/// An fmi2FMUstate is a thin pointer to this; tagged like `Handle`.
#[repr(C)]
pub(crate) struct StateBox {
    pub(crate) tag: u64,
    pub(crate) state: FmuState,
}

/// "VDCSSTAT": the tag of a live FMU state.
const STATE_TAG: u64 = u64::from_be_bytes(*b"VDCSSTAT");
pub(crate) const FREED_STATE_TAG: u64 = u64::from_be_bytes(*b"freedSta");

/// The state behind a non-NULL fmi2FMUstate, if it is one of ours.
pub(crate) unsafe fn state_box<'a>(s: Fmi2FmuState) -> Result<&'a mut StateBox, String> {
    if s.is_null() {
        return Err("FMUstate is NULL".to_string());
    }
    let b = s as *mut StateBox;
    if !(s as usize).is_multiple_of(std::mem::align_of::<StateBox>())
        || std::ptr::addr_of!((*b).tag).read() != STATE_TAG
    {
        return Err(format!(
            "FMUstate {s:p} is not an FMU state of this FMU (freed, or never returned by fmi2GetFMUstate / fmi2DeSerializeFMUstate)"
        ));
    }
    Ok(&mut *b)
}

pub(crate) unsafe fn fmu_state<'a>(s: Fmi2FmuState) -> Result<&'a FmuState, String> {
    state_box(s).map(|b| &b.state)
}

/// Store a state where the master asked: over the one it passed, or new.
/// The slot is checked before the state is computed (`make`), so that a
/// refused call changes nothing.
pub(crate) unsafe fn put_state(
    slot: &mut Fmi2FmuState,
    make: impl FnOnce() -> Result<FmuState, String>,
) -> Result<(), String> {
    if slot.is_null() {
        let state = make()?;
        *slot = Box::into_raw(Box::new(StateBox {
            tag: STATE_TAG,
            state,
        })) as Fmi2FmuState;
    } else {
        let b = state_box(*slot)
            .map_err(|e| format!("{e}; to get a new state, pass a pointer to NULL"))?;
        b.state = make()?;
    }
    Ok(())
}

pub unsafe fn get_fmu_state(c: Fmi2Component, s: *mut Fmi2FmuState) -> Fmi2Status {
    call(c, Call::GetFMUstate, String::new, |comp| {
        let slot = out(s, "FMUstate")?;
        put_state(slot, || Ok(comp.get_fmu_state()))?;
        Ok(Status::Ok)
    })
}

pub unsafe fn set_fmu_state(c: Fmi2Component, s: Fmi2FmuState) -> Fmi2Status {
    call(c, Call::SetFMUstate, String::new, |comp| {
        comp.set_fmu_state(fmu_state(s)?)
    })
}

pub unsafe fn free_fmu_state(c: Fmi2Component, s: *mut Fmi2FmuState) -> Fmi2Status {
    call(c, Call::FreeFMUstate, String::new, |_| {
        let slot = out(s, "FMUstate")?;
        if !slot.is_null() {
            let b = state_box(*slot)?;
            b.tag = FREED_STATE_TAG;
            drop(Box::from_raw(b as *mut StateBox));
            *slot = std::ptr::null_mut();
        }
        Ok(Status::Ok)
    })
}

pub unsafe fn serialized_fmu_state_size(
    c: Fmi2Component,
    s: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    call(c, Call::SerializedFMUstateSize, String::new, |comp| {
        let size = out(size, "size")?;
        *size = comp.serialize_fmu_state(fmu_state(s)?)?.len();
        Ok(Status::Ok)
    })
}

pub unsafe fn serialize_fmu_state(
    c: Fmi2Component,
    s: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    call(
        c,
        Call::SerializeFMUstate,
        || format!("size={size}"),
        |comp| {
            let data = comp.serialize_fmu_state(fmu_state(s)?)?;
            if size < data.len() {
                return Err(format!(
                    "buffer of {size} bytes is too small for {} bytes",
                    data.len()
                ));
            }
            let buf = slice_mut(bytes as *mut u8, data.len(), "serializedState")?;
            buf.copy_from_slice(&data);
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn deserialize_fmu_state(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    s: *mut Fmi2FmuState,
) -> Fmi2Status {
    call(
        c,
        Call::DeSerializeFMUstate,
        || format!("size={size}"),
        |comp| {
            let slot = out(s, "FMUstate")?;
            let data = slice(bytes as *const u8, size, "serializedState")?;
            put_state(slot, || comp.deserialize_fmu_state(data))?;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn get_directional_derivative(c: Fmi2Component) -> Fmi2Status {
    call(c, Call::GetDirectionalDerivative, String::new, |_| {
        unsupported(
            "fmi2GetDirectionalDerivative",
            "providesDirectionalDerivative",
        )
    })
}

pub unsafe fn set_real_input_derivatives(c: Fmi2Component) -> Fmi2Status {
    call(c, Call::SetRealInputDerivatives, String::new, |_| {
        unsupported("fmi2SetRealInputDerivatives", "canInterpolateInputs")
    })
}

pub unsafe fn get_real_output_derivatives(c: Fmi2Component) -> Fmi2Status {
    call(c, Call::GetRealOutputDerivatives, String::new, |_| {
        Err("output derivatives are not supported (maxOutputDerivativeOrder = 0)".to_string())
    })
}

pub unsafe fn do_step(c: Fmi2Component, t: f64, h: f64, _no_set_prior: Fmi2Boolean) -> Fmi2Status {
    call(
        c,
        Call::DoStep,
        || format!("t={t}, h={h}"),
        |comp| comp.do_step(t, h),
    )
}

pub unsafe fn cancel_step(c: Fmi2Component) -> Fmi2Status {
    call(c, Call::CancelStep, String::new, |_| {
        unsupported(
            "fmi2CancelStep (stepping is synchronous, no step is ever pending)",
            "canRunAsynchronuously",
        )
    })
}

fn no_status(f: &str, kind: Fmi2StatusKind) -> Result<Status, String> {
    Err(format!(
        "{f}: status kind {kind} is not available (only fmi2LastSuccessfulTime via fmi2GetRealStatus and \
         fmi2Terminated via fmi2GetBooleanStatus; stepping is synchronous)"
    ))
}

pub unsafe fn get_status(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    _value: *mut Fmi2Status,
) -> Fmi2Status {
    call(
        c,
        Call::GetStatus,
        || format!("kind={kind}"),
        |_| no_status("fmi2GetStatus", kind),
    )
}

pub unsafe fn get_real_status(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    call(
        c,
        Call::GetRealStatus,
        || format!("kind={kind}"),
        |comp| {
            if kind != FMI2_LAST_SUCCESSFUL_TIME {
                return no_status("fmi2GetRealStatus", kind);
            }
            *out(value, "value")? = comp.last_successful_time();
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn get_integer_status(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    _value: *mut Fmi2Integer,
) -> Fmi2Status {
    call(
        c,
        Call::GetIntegerStatus,
        || format!("kind={kind}"),
        |_| no_status("fmi2GetIntegerStatus", kind),
    )
}

pub unsafe fn get_boolean_status(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    call(
        c,
        Call::GetBooleanStatus,
        || format!("kind={kind}"),
        |comp| {
            if kind != FMI2_TERMINATED {
                return no_status("fmi2GetBooleanStatus", kind);
            }
            *out(value, "value")? = comp.terminated() as Fmi2Boolean;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn get_string_status(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    _value: *mut Fmi2String,
) -> Fmi2Status {
    call(
        c,
        Call::GetStringStatus,
        || format!("kind={kind}"),
        |_| no_status("fmi2GetStringStatus", kind),
    )
}

/// Generates the 34 exported functions of fmi2Functions.h and `registry()`,
/// the list of exported models. Invoke once per library.
#[macro_export]
macro_rules! fmi2_export {
    ($($model:ty),+ $(,)?) => {
        /// The models this library exports.
        pub fn registry() -> &'static [$crate::fmi2::ModelEntry] {
            static REGISTRY: ::std::sync::OnceLock<::std::vec::Vec<$crate::fmi2::ModelEntry>> =
                ::std::sync::OnceLock::new();
            REGISTRY.get_or_init(|| ::std::vec![$($crate::fmi2::ModelEntry::of::<$model>()),+])
        }

        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod fmi2_exports {
            use $crate::fmi2::exports as x;
            use $crate::fmi2::types::*;
            use ::std::ffi::c_char;

            #[no_mangle] pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char { x::get_types_platform() }
            #[no_mangle] pub extern "C" fn fmi2GetVersion() -> *const c_char { x::get_version() }
            #[no_mangle] pub unsafe extern "C" fn fmi2SetDebugLogging(c: Fmi2Component, on: Fmi2Boolean, n: usize, cats: *const Fmi2String) -> Fmi2Status { x::set_debug_logging(c, on, n, cats) }
            #[no_mangle] pub unsafe extern "C" fn fmi2Instantiate(name: Fmi2String, t: Fmi2Type, guid: Fmi2String, res: Fmi2String, f: *const Fmi2CallbackFunctions, visible: Fmi2Boolean, logging: Fmi2Boolean) -> Fmi2Component { x::instantiate(super::registry(), name, t, guid, res, f, visible, logging) }
            #[no_mangle] pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) { x::free_instance(c) }
            #[no_mangle] pub unsafe extern "C" fn fmi2SetupExperiment(c: Fmi2Component, tol_def: Fmi2Boolean, tol: Fmi2Real, start: Fmi2Real, stop_def: Fmi2Boolean, stop: Fmi2Real) -> Fmi2Status { x::setup_experiment(c, tol_def, tol, start, stop_def, stop) }
            #[no_mangle] pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status { x::enter_initialization_mode(c) }
            #[no_mangle] pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status { x::exit_initialization_mode(c) }
            #[no_mangle] pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status { x::terminate(c) }
            #[no_mangle] pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status { x::reset(c) }
            #[no_mangle] pub unsafe extern "C" fn fmi2GetReal(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, v: *mut Fmi2Real) -> Fmi2Status { x::get_real(c, vr, n, v) }
            #[no_mangle] pub unsafe extern "C" fn fmi2GetInteger(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, v: *mut Fmi2Integer) -> Fmi2Status { x::get_integer(c, vr, n, v) }
            #[no_mangle] pub unsafe extern "C" fn fmi2GetBoolean(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, v: *mut Fmi2Boolean) -> Fmi2Status { x::get_boolean(c, vr, n, v) }
            #[no_mangle] pub unsafe extern "C" fn fmi2GetString(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, v: *mut Fmi2String) -> Fmi2Status { x::get_string(c, vr, n, v) }
            #[no_mangle] pub unsafe extern "C" fn fmi2SetReal(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, v: *const Fmi2Real) -> Fmi2Status { x::set_real(c, vr, n, v) }
            #[no_mangle] pub unsafe extern "C" fn fmi2SetInteger(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, v: *const Fmi2Integer) -> Fmi2Status { x::set_integer(c, vr, n, v) }
            #[no_mangle] pub unsafe extern "C" fn fmi2SetBoolean(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, v: *const Fmi2Boolean) -> Fmi2Status { x::set_boolean(c, vr, n, v) }
            #[no_mangle] pub unsafe extern "C" fn fmi2SetString(c: Fmi2Component, vr: *const Fmi2ValueReference, n: usize, v: *const Fmi2String) -> Fmi2Status { x::set_string(c, vr, n, v) }
            #[no_mangle] pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, s: *mut Fmi2FmuState) -> Fmi2Status { x::get_fmu_state(c, s) }
            #[no_mangle] pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, s: Fmi2FmuState) -> Fmi2Status { x::set_fmu_state(c, s) }
            #[no_mangle] pub unsafe extern "C" fn fmi2FreeFMUstate(c: Fmi2Component, s: *mut Fmi2FmuState) -> Fmi2Status { x::free_fmu_state(c, s) }
            #[no_mangle] pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: Fmi2Component, s: Fmi2FmuState, size: *mut usize) -> Fmi2Status { x::serialized_fmu_state_size(c, s, size) }
            #[no_mangle] pub unsafe extern "C" fn fmi2SerializeFMUstate(c: Fmi2Component, s: Fmi2FmuState, b: *mut Fmi2Byte, size: usize) -> Fmi2Status { x::serialize_fmu_state(c, s, b, size) }
            #[no_mangle] pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: Fmi2Component, b: *const Fmi2Byte, size: usize, s: *mut Fmi2FmuState) -> Fmi2Status { x::deserialize_fmu_state(c, b, size, s) }
            #[no_mangle] pub unsafe extern "C" fn fmi2GetDirectionalDerivative(c: Fmi2Component, _u: *const Fmi2ValueReference, _nu: usize, _k: *const Fmi2ValueReference, _nk: usize, _dk: *const Fmi2Real, _du: *mut Fmi2Real) -> Fmi2Status { x::get_directional_derivative(c) }
            #[no_mangle] pub unsafe extern "C" fn fmi2SetRealInputDerivatives(c: Fmi2Component, _vr: *const Fmi2ValueReference, _n: usize, _order: *const Fmi2Integer, _v: *const Fmi2Real) -> Fmi2Status { x::set_real_input_derivatives(c) }
            #[no_mangle] pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(c: Fmi2Component, _vr: *const Fmi2ValueReference, _n: usize, _order: *const Fmi2Integer, _v: *mut Fmi2Real) -> Fmi2Status { x::get_real_output_derivatives(c) }
            #[no_mangle] pub unsafe extern "C" fn fmi2DoStep(c: Fmi2Component, t: Fmi2Real, h: Fmi2Real, no_set_prior: Fmi2Boolean) -> Fmi2Status { x::do_step(c, t, h, no_set_prior) }
            #[no_mangle] pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status { x::cancel_step(c) }
            #[no_mangle] pub unsafe extern "C" fn fmi2GetStatus(c: Fmi2Component, k: Fmi2StatusKind, v: *mut Fmi2Status) -> Fmi2Status { x::get_status(c, k, v) }
            #[no_mangle] pub unsafe extern "C" fn fmi2GetRealStatus(c: Fmi2Component, k: Fmi2StatusKind, v: *mut Fmi2Real) -> Fmi2Status { x::get_real_status(c, k, v) }
            #[no_mangle] pub unsafe extern "C" fn fmi2GetIntegerStatus(c: Fmi2Component, k: Fmi2StatusKind, v: *mut Fmi2Integer) -> Fmi2Status { x::get_integer_status(c, k, v) }
            #[no_mangle] pub unsafe extern "C" fn fmi2GetBooleanStatus(c: Fmi2Component, k: Fmi2StatusKind, v: *mut Fmi2Boolean) -> Fmi2Status { x::get_boolean_status(c, k, v) }
            #[no_mangle] pub unsafe extern "C" fn fmi2GetStringStatus(c: Fmi2Component, k: Fmi2StatusKind, v: *mut Fmi2String) -> Fmi2Status { x::get_string_status(c, k, v) }
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::test_model::vr;
    use std::ptr::{null, null_mut};

    fn callbacks() -> Fmi2CallbackFunctions {
        Fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: null_mut(),
        }
    }

    /// The conformance model alone, as its own library exports it.
    fn test_registry() -> &'static [ModelEntry] {
        static R: std::sync::OnceLock<Vec<ModelEntry>> = std::sync::OnceLock::new();
        R.get_or_init(|| vec![ModelEntry::of::<crate::fmi2::test_model::Conformance>()])
    }

    unsafe fn new_instance(cb: &Fmi2CallbackFunctions) -> Fmi2Component {
        let reg = test_registry();
        let guid = to_cstring(&test_registry()[0].guid);
        instantiate(
            reg,
            c"t".as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            c"file:///tmp".as_ptr(),
            cb,
            0,
            0,
        )
    }

    const ERR: Fmi2Status = Status::Error as Fmi2Status;

    #[test]
    fn null_instance_is_refused_everywhere() {
        let c = null_mut();
        let mut x = 0.0;
        unsafe {
            assert_eq!(set_debug_logging(c, 1, 0, null()), ERR);
            assert_eq!(setup_experiment(c, 0, 0.0, 0.0, 0, 1.0), ERR);
            assert_eq!(enter_initialization_mode(c), ERR);
            assert_eq!(exit_initialization_mode(c), ERR);
            assert_eq!(terminate(c), ERR);
            assert_eq!(reset(c), ERR);
            assert_eq!(get_real(c, &0, 1, &mut x), ERR);
            assert_eq!(set_real(c, &0, 1, &x), ERR);
            assert_eq!(get_fmu_state(c, null_mut()), ERR);
            assert_eq!(set_fmu_state(c, null_mut()), ERR);
            assert_eq!(do_step(c, 0.0, 1.0, 0), ERR);
            assert_eq!(get_real_status(c, FMI2_LAST_SUCCESSFUL_TIME, &mut x), ERR);
            free_instance(c);
        }
    }

    #[test]
    fn null_arrays_and_out_pointers_are_refused() {
        let cb = callbacks();
        unsafe {
            assert!(instantiate(test_registry(), null(), 1, null(), null(), &cb, 0, 0).is_null());
            assert!(instantiate(
                test_registry(),
                c"x".as_ptr(),
                1,
                null(),
                null(),
                null(),
                0,
                0
            )
            .is_null());
            let c = new_instance(&cb);
            assert!(!c.is_null());
            assert_eq!(set_real(c, null(), 1, &1.0), ERR);
            assert_eq!(set_real(c, &vr::K, 1, null()), ERR);
            assert_eq!(
                set_real(c, null(), 0, null()),
                0,
                "empty arrays may be NULL"
            );
            assert_eq!(set_string(c, &vr::LABEL, 1, &null()), ERR);
            assert_eq!(set_debug_logging(c, 1, 1, null()), ERR);
            assert_eq!(get_fmu_state(c, null_mut()), ERR);
            assert_eq!(set_fmu_state(c, null_mut()), ERR);
            assert_eq!(serialized_fmu_state_size(c, null_mut(), null_mut()), ERR);
            assert_eq!(enter_initialization_mode(c), 0);
            assert_eq!(exit_initialization_mode(c), 0);
            assert_eq!(get_real(c, &vr::X, 1, null_mut()), ERR);
            assert_eq!(get_boolean_status(c, FMI2_TERMINATED, null_mut()), ERR);
            assert_eq!(get_status(c, FMI2_DO_STEP_STATUS, null_mut()), ERR);
            let mut st: Fmi2FmuState = null_mut();
            assert_eq!(get_fmu_state(c, &mut st), 0);
            assert_eq!(deserialize_fmu_state(c, null(), 10, &mut st), ERR);
            assert_eq!(free_fmu_state(c, &mut st), 0);
            assert!(st.is_null());
            assert_eq!(free_fmu_state(c, &mut st), 0, "freeing NULL is fine");
            free_instance(c);
        }
    }

    #[test]
    fn panic_in_a_step_becomes_an_error_and_reset_recovers() {
        let cb = callbacks();
        unsafe {
            let c = new_instance(&cb);
            assert_eq!(enter_initialization_mode(c), 0);
            assert_eq!(exit_initialization_mode(c), 0);
            assert_eq!(set_integer(c, &vr::FAULT, 1, &2), 0);
            let hook = std::panic::take_hook();
            std::panic::set_hook(Box::new(|_| {}));
            let s = do_step(c, 0.0, 0.1, 0);
            std::panic::set_hook(hook);
            assert_eq!(s, ERR);
            assert_eq!(do_step(c, 0.0, 0.1, 0), ERR, "Error state: no more steps");
            let mut x = -1.0;
            assert_eq!(get_real(c, &vr::X, 1, &mut x), 0, "values stay readable");
            assert_eq!(reset(c), 0);
            assert_eq!(enter_initialization_mode(c), 0);
            assert_eq!(exit_initialization_mode(c), 0);
            assert_eq!(do_step(c, 0.0, 0.1, 0), 0);
            free_instance(c);
        }
    }

    #[test]
    fn pointers_that_are_not_our_instances_or_states_are_refused() {
        let cb = callbacks();
        unsafe {
            let c = new_instance(&cb);
            let mut zeros = [0u64; 8];
            let mut junk = [0xdead_beef_dead_beefu64; 8];
            let mut st: Fmi2FmuState = null_mut();
            assert_eq!(get_fmu_state(c, &mut st), 0);
            for fake in [
                zeros.as_mut_ptr() as Fmi2Component,
                junk.as_mut_ptr() as Fmi2Component,
                st as Fmi2Component,
                (junk.as_mut_ptr() as *mut u8).add(1) as Fmi2Component,
            ] {
                assert_eq!(enter_initialization_mode(fake), ERR);
                assert_eq!(do_step(fake, 0.0, 0.1, 0), ERR);
                free_instance(fake); // ignored
            }
            // an instance, zeros or junk where a state is expected
            for fake in [
                c,
                zeros.as_mut_ptr() as Fmi2FmuState,
                junk.as_mut_ptr() as Fmi2FmuState,
            ] {
                assert_eq!(set_fmu_state(c, fake), ERR);
                let mut size = 0;
                assert_eq!(serialized_fmu_state_size(c, fake, &mut size), ERR);
                let mut slot = fake;
                assert_eq!(free_fmu_state(c, &mut slot), ERR);
                assert_eq!(get_fmu_state(c, &mut slot), ERR, "not overwritten");
                assert_eq!(slot, fake);
            }
            assert_eq!(free_fmu_state(c, &mut st), 0);
            assert!(st.is_null());
            free_instance(c);
        }
    }

    #[test]
    fn a_non_finite_computed_output_is_an_error_not_a_value() {
        let cb = callbacks();
        unsafe {
            let c = new_instance(&cb);
            assert_eq!(
                set_real(c, [vr::K, vr::U].as_ptr(), 2, [1e-6, 1e6].as_ptr()),
                0
            );
            assert_eq!(enter_initialization_mode(c), 0);
            assert_eq!(exit_initialization_mode(c), 0);
            assert_eq!(set_real(c, &vr::GAIN, 1, &1e308), 0);
            // y = gain * x overflows once x > 1.8
            assert_eq!(do_step(c, 0.0, 1.0, 0), ERR);
            let mut y = f64::NAN;
            assert_eq!(get_real(c, &vr::Y, 1, &mut y), 0);
            assert!(y.is_finite(), "y = {y} read in Error");
            assert_eq!(do_step(c, 1.0, 1.0, 0), ERR, "Error state");
            free_instance(c);
        }
    }

    #[test]
    fn resource_locations() {
        assert_eq!(
            parse_resource_location("file:///tmp/a%20b/res").unwrap(),
            PathBuf::from("/tmp/a b/res")
        );
        assert_eq!(
            parse_resource_location("file:/tmp/x").unwrap(),
            PathBuf::from("/tmp/x")
        );
        assert_eq!(
            parse_resource_location("file://localhost/tmp/x").unwrap(),
            PathBuf::from("/tmp/x")
        );
        assert!(parse_resource_location("http://example.org/x").is_err());
        assert!(parse_resource_location("file://server/share").is_err());
        assert!(parse_resource_location("file:///bad%2").is_err());
        assert!(parse_resource_location("file:relative").is_err());
    }
}
