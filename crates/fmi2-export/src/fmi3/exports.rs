//! The C entry points of fmi3Functions.h.
//!
//! `fmi3_export!(ModelA, ...)` (invoked beside `fmi2_export!`, so one cdylib
//! serves both versions under their distinct fmi2*/fmi3* names) generates
//! every function of the header: a master resolves them by name, and fmpy's
//! FMU3Slave resolves all of them when it loads the library. Each is a
//! one-line call into the plain functions below, which check pointers and
//! lengths, the 3.0 state table (`state::Call`), catch panics and log why a
//! call failed. What this FMU does not support (Model Exchange, Scheduled
//! Execution, event mode, clocks, derivatives, variable types none of its
//! variables has) returns fmi3Error with the reason, as its capability flags
//! in modelDescription.xml say.
//!
//! # Safety
//! Every `unsafe fn` takes the arguments of the fmi3 function of the same
//! name as the master passed them (the standard's contract: valid or NULL
//! pointers, arrays of the stated lengths, an fmi3Instance returned by
//! fmi3InstantiateCoSimulation and not yet freed). NULL pointers are checked.
#![allow(clippy::missing_safety_doc)]

use super::instance::Instance;
use super::registry::{select, ModelEntry};
use super::state::{Call, State};
use super::types::*;
use crate::fmi2::exports::StateBox;
use crate::fmi2::exports::{
    fmu_state, guard, out, panic_message, put_state, slice, slice_mut, state_box, string,
    FREED_STATE_TAG,
};
use crate::fmi2::instance::InstanceArgs;
use crate::fmi2::logging::{to_cstring, Callback, Logger};
use crate::fmi2::registry::own_library_stem;
use crate::fmi2::types::Status;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

/// The opaque fmi3Instance is a thin pointer to this; tagged as the 2.0
/// handle is, with another tag, so that an fmi2Component (or anything else)
/// passed to an fmi3 function is refused.
#[repr(C)]
struct Handle {
    tag: u64,
    inst: Instance,
}

/// "VDCSIN3\0": the tag of a live FMI 3.0 instance.
const INSTANCE_TAG: u64 = u64::from_be_bytes(*b"VDCSIN3\0");
const FREED_TAG: u64 = u64::from_be_bytes(*b"freedIn3");

unsafe fn handle<'a>(c: Fmi3Instance) -> Option<&'a mut Handle> {
    if c.is_null() || !(c as usize).is_multiple_of(std::mem::align_of::<Handle>()) {
        return None;
    }
    let h = c as *mut Handle;
    if std::ptr::addr_of!((*h).tag).read() != INSTANCE_TAG {
        return None;
    }
    Some(&mut *h)
}

/// The shared entry of every instance function: pointer, state table,
/// `logCalls`, panic catching, and logging of the reason of a failure.
unsafe fn call(
    c: Fmi3Instance,
    which: Call,
    args: impl FnOnce() -> String,
    f: impl FnOnce(&mut Instance) -> Result<Status, String>,
) -> Fmi3Status {
    let Some(handle) = handle(c) else {
        return Status::Error.into();
    };
    let inst = &mut handle.inst;
    guard(Status::Fatal.into(), || {
        inst.logger()
            .call(|| format!("{}({})", which.name(), args()));
        if let Err(e) = which.check(inst.state()) {
            inst.logger().error(&e);
            return Status::Error.into();
        }
        match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
            Ok(Ok(s)) => s.into(),
            Ok(Err(e)) => {
                inst.logger().error(&format!("{}: {e}", which.name()));
                Status::Error.into()
            }
            Err(p) => {
                let (state, status) = if which == Call::Reset {
                    (State::Fatal, Status::Fatal)
                } else {
                    (State::Error, Status::Error)
                };
                inst.fail(state);
                inst.logger().status(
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

/// An optional function this FMU does not provide: fmi3Error and why.
pub unsafe fn unsupported(c: Fmi3Instance, which: Call, why: &'static str) -> Fmi3Status {
    call(c, which, String::new, |_| {
        Err(format!("not supported: {why}"))
    })
}

pub fn get_version() -> *const std::ffi::c_char {
    VERSION.as_ptr()
}

/// The resources folder from fmi3's resourcePath: a native absolute path
/// (3.0 passes no URI), NULL when the master has none to give. `Err` is
/// the message the instantiation logs.
pub fn parse_resource_path(path: Option<&str>) -> Result<PathBuf, String> {
    match path {
        None => Ok(PathBuf::new()),
        Some(p) if p.starts_with('/') => Ok(PathBuf::from(p)),
        Some(p) if p.starts_with("file:") => Err(format!(
            "resourcePath \"{p}\" is a URI: FMI 3.0 passes a native path (FMI 2.0 passed a URI)"
        )),
        Some(p) => Err(format!("resourcePath \"{p}\" is not an absolute path")),
    }
}

/// Calls the master's logger for an instantiation it refuses (there is no
/// instance yet, so no categories: 3.0 then allows it only with loggingOn).
unsafe fn refuse_instantiation(
    log: Option<Fmi3LogMessageCallback>,
    env: Fmi3InstanceEnvironment,
    logging_on: bool,
    function: &str,
    why: &str,
) -> Fmi3Instance {
    if let (Some(cb), true) = (log, logging_on) {
        let m = to_cstring(&format!("{function}: {why}"));
        cb(
            env,
            Status::Error.into(),
            c"logStatusError".as_ptr(),
            m.as_ptr(),
        );
    }
    std::ptr::null_mut()
}

/// The arguments of fmi3InstantiateCoSimulation.
pub struct InstantiateArgs {
    pub instance_name: Fmi3String,
    pub instantiation_token: Fmi3String,
    pub resource_path: Fmi3String,
    pub visible: Fmi3BooleanByte,
    pub logging_on: Fmi3BooleanByte,
    pub event_mode_used: Fmi3BooleanByte,
    pub early_return_allowed: Fmi3BooleanByte,
    pub required_intermediate_variables: *const Fmi3ValueReference,
    pub n_required_intermediate_variables: usize,
    pub instance_environment: Fmi3InstanceEnvironment,
    pub log_message: Option<Fmi3LogMessageCallback>,
    pub intermediate_update: Option<Fmi3IntermediateUpdateCallback>,
}

/// fmi3InstantiateCoSimulation. NULL, with the reason logged (when
/// loggingOn), for anything it cannot accept; copies every string it keeps.
pub unsafe fn instantiate_co_simulation(
    registry: &[ModelEntry],
    a: InstantiateArgs,
) -> Fmi3Instance {
    guard(std::ptr::null_mut(), || {
        let logging_on = a.logging_on != 0;
        let refuse = |why: &str| {
            refuse_instantiation(
                a.log_message,
                a.instance_environment,
                logging_on,
                "fmi3InstantiateCoSimulation",
                why,
            )
        };
        let name = match string(a.instance_name) {
            Some(n) if !n.trim().is_empty() => n,
            Some(_) => return refuse("instanceName is empty"),
            None => return refuse("instanceName is NULL"),
        };
        let Some(token) = string(a.instantiation_token) else {
            return refuse("instantiationToken is NULL");
        };
        let entry = match select(registry, &token, own_library_stem().as_deref()) {
            Ok(e) => e,
            Err(e) => return refuse(&e),
        };
        if a.event_mode_used != 0 {
            return refuse(
                "eventModeUsed = true, but this FMU has no Event Mode (hasEventMode = false)",
            );
        }
        if a.n_required_intermediate_variables != 0 {
            return refuse(&format!(
                "{} requiredIntermediateVariables, but this FMU provides no intermediate update (providesIntermediateUpdate = false)",
                a.n_required_intermediate_variables
            ));
        }
        let resource_dir = match parse_resource_path(string(a.resource_path).as_deref()) {
            Ok(p) => p,
            Err(e) => return refuse(&e),
        };
        let logger = Logger::with_callback(
            a.log_message.map(Callback::Fmi3),
            a.instance_environment,
            &name,
            logging_on,
            entry.description,
        );
        let core = entry.instantiate(InstanceArgs {
            resource_dir,
            logger,
        });
        Box::into_raw(Box::new(Handle {
            tag: INSTANCE_TAG,
            inst: Instance::new(core, entry.description),
        })) as Fmi3Instance
    })
}

/// fmi3InstantiateModelExchange and fmi3InstantiateScheduledExecution.
pub unsafe fn instantiate_other(
    function: &str,
    env: Fmi3InstanceEnvironment,
    logging_on: Fmi3BooleanByte,
    log: Option<Fmi3LogMessageCallback>,
) -> Fmi3Instance {
    guard(std::ptr::null_mut(), || {
        refuse_instantiation(
            log,
            env,
            logging_on != 0,
            function,
            "only Co-Simulation is supported (modelDescription.xml has only a <CoSimulation> element)",
        )
    })
}

pub unsafe fn free_instance(c: Fmi3Instance) {
    guard((), || {
        if let Some(h) = handle(c) {
            h.inst.logger().call(|| "fmi3FreeInstance()".to_string());
            h.tag = FREED_TAG;
            drop(Box::from_raw(h as *mut Handle));
        }
    })
}

pub unsafe fn set_debug_logging(
    c: Fmi3Instance,
    on: Fmi3BooleanByte,
    n: usize,
    categories: *const Fmi3String,
) -> Fmi3Status {
    call(
        c,
        Call::SetDebugLogging,
        || format!("loggingOn={on}, nCategories={n}"),
        |inst| {
            let cats = slice(categories, n, "categories")?
                .iter()
                .map(|&p| string(p).ok_or("a category is NULL".to_string()))
                .collect::<Result<Vec<_>, _>>()?;
            inst.logger().set_debug_logging(on != 0, &cats)?;
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn enter_initialization_mode(
    c: Fmi3Instance,
    tolerance_defined: Fmi3BooleanByte,
    tolerance: f64,
    start: f64,
    stop_defined: Fmi3BooleanByte,
    stop: f64,
) -> Fmi3Status {
    call(
        c,
        Call::EnterInitializationMode,
        || {
            format!("tolerance={tolerance} ({tolerance_defined}), start={start}, stop={stop} ({stop_defined})")
        },
        |inst| {
            inst.enter_initialization_mode(
                (tolerance_defined != 0).then_some(tolerance),
                start,
                (stop_defined != 0).then_some(stop),
            )
        },
    )
}

pub unsafe fn exit_initialization_mode(c: Fmi3Instance) -> Fmi3Status {
    call(c, Call::ExitInitializationMode, String::new, |inst| {
        inst.exit_initialization_mode()
    })
}

pub unsafe fn terminate(c: Fmi3Instance) -> Fmi3Status {
    call(c, Call::Terminate, String::new, |inst| inst.terminate())
}

pub unsafe fn reset(c: Fmi3Instance) -> Fmi3Status {
    call(c, Call::Reset, String::new, |inst| inst.reset())
}

/// nValues must equal nValueReferences: every variable is a scalar.
fn check_counts(nvr: usize, nvalues: usize) -> Result<(), String> {
    if nvr == nvalues {
        Ok(())
    } else {
        Err(format!(
            "nValues = {nvalues}, but the {nvr} variables referenced are scalars ({nvr} values)"
        ))
    }
}

macro_rules! get_set {
    ($get:ident, $set:ident, $t:ty, $name:literal, $gm:ident, $sm:ident) => {
        pub unsafe fn $get(
            c: Fmi3Instance,
            vr: *const Fmi3ValueReference,
            nvr: usize,
            values: *mut $t,
            nvalues: usize,
        ) -> Fmi3Status {
            call(
                c,
                Call::Get($name),
                || format!("nValueReferences={nvr}, nValues={nvalues}"),
                |inst| {
                    check_counts(nvr, nvalues)?;
                    let vr = slice(vr, nvr, "valueReferences[]")?;
                    let values = slice_mut(values, nvalues, "values[]")?;
                    inst.$gm(vr, values)
                },
            )
        }
        pub unsafe fn $set(
            c: Fmi3Instance,
            vr: *const Fmi3ValueReference,
            nvr: usize,
            values: *const $t,
            nvalues: usize,
        ) -> Fmi3Status {
            call(
                c,
                Call::Set($name),
                || format!("nValueReferences={nvr}, nValues={nvalues}"),
                |inst| {
                    check_counts(nvr, nvalues)?;
                    let vr = slice(vr, nvr, "valueReferences[]")?;
                    let values = slice(values, nvalues, "values[]")?;
                    inst.$sm(vr, values)
                },
            )
        }
    };
}

get_set!(
    get_float64,
    set_float64,
    Fmi3Float64,
    "Float64",
    get_float64,
    set_float64
);
get_set!(get_int32, set_int32, Fmi3Int32, "Int32", get_int32, set_int32);

/// fmi3GetBoolean writes C `bool`s.
pub unsafe fn get_boolean(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut Fmi3Boolean,
    nvalues: usize,
) -> Fmi3Status {
    call(
        c,
        Call::Get("Boolean"),
        || format!("nValueReferences={nvr}, nValues={nvalues}"),
        |inst| {
            check_counts(nvr, nvalues)?;
            let vr = slice(vr, nvr, "valueReferences[]")?;
            let values = slice_mut(values, nvalues, "values[]")?;
            inst.get_boolean(vr, values)
        },
    )
}

/// fmi3SetBoolean reads the master's `bool`s as bytes (non-zero is true).
pub unsafe fn set_boolean(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *const Fmi3BooleanByte,
    nvalues: usize,
) -> Fmi3Status {
    call(
        c,
        Call::Set("Boolean"),
        || format!("nValueReferences={nvr}, nValues={nvalues}"),
        |inst| {
            check_counts(nvr, nvalues)?;
            let vr = slice(vr, nvr, "valueReferences[]")?;
            let values = slice(values, nvalues, "values[]")?;
            inst.set_boolean(vr, values)
        },
    )
}

pub unsafe fn get_string(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut Fmi3String,
    nvalues: usize,
) -> Fmi3Status {
    call(
        c,
        Call::Get("String"),
        || format!("nValueReferences={nvr}, nValues={nvalues}"),
        |inst| {
            check_counts(nvr, nvalues)?;
            let vr = slice(vr, nvr, "valueReferences[]")?;
            let values = slice_mut(values, nvalues, "values[]")?;
            inst.get_string(vr, values)
        },
    )
}

pub unsafe fn set_string(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *const Fmi3String,
    nvalues: usize,
) -> Fmi3Status {
    call(
        c,
        Call::Set("String"),
        || format!("nValueReferences={nvr}, nValues={nvalues}"),
        |inst| {
            check_counts(nvr, nvalues)?;
            let vr = slice(vr, nvr, "valueReferences[]")?;
            let strings = slice(values, nvalues, "values[]")?
                .iter()
                .map(|&p| string(p).ok_or("a string value is NULL".to_string()))
                .collect::<Result<Vec<_>, _>>()?;
            inst.set_string(vr, &strings)
        },
    )
}

/// Get/Set of a type no variable of this FMU has: with no value reference
/// there is nothing to do (fmi3OK); any value reference names no variable.
pub unsafe fn other_type(c: Fmi3Instance, which: Call, nvr: usize, first: u32) -> Fmi3Status {
    call(
        c,
        which,
        || format!("nValueReferences={nvr}"),
        |_| {
            if nvr == 0 {
                return Ok(Status::Ok);
            }
            let t = match which {
                Call::GetOther(t) | Call::SetOther(t) => t,
                _ => "this type",
            };
            Err(format!(
                "no {t} variable has value reference {first} (this FMU has only Float64, Int32, Boolean and String variables)"
            ))
        },
    )
}

/// The first value reference of a non-empty array (for the message).
pub unsafe fn first_ref(vr: *const Fmi3ValueReference, n: usize) -> u32 {
    if n == 0 || vr.is_null() {
        0
    } else {
        *vr
    }
}

pub unsafe fn get_fmu_state(c: Fmi3Instance, s: *mut Fmi3FmuState) -> Fmi3Status {
    call(c, Call::GetFMUState, String::new, |inst| {
        let slot = out(s, "FMUState")?;
        put_state(slot, || Ok(inst.get_fmu_state()))?;
        Ok(Status::Ok)
    })
}

pub unsafe fn set_fmu_state(c: Fmi3Instance, s: Fmi3FmuState) -> Fmi3Status {
    call(c, Call::SetFMUState, String::new, |inst| {
        inst.set_fmu_state(fmu_state(s)?)
    })
}

pub unsafe fn free_fmu_state(c: Fmi3Instance, s: *mut Fmi3FmuState) -> Fmi3Status {
    call(c, Call::FreeFMUState, String::new, |_| {
        let slot = out(s, "FMUState")?;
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
    c: Fmi3Instance,
    s: Fmi3FmuState,
    size: *mut usize,
) -> Fmi3Status {
    call(c, Call::SerializedFMUStateSize, String::new, |inst| {
        let size = out(size, "size")?;
        *size = inst.serialize_fmu_state(fmu_state(s)?)?.len();
        Ok(Status::Ok)
    })
}

pub unsafe fn serialize_fmu_state(
    c: Fmi3Instance,
    s: Fmi3FmuState,
    bytes: *mut Fmi3Byte,
    size: usize,
) -> Fmi3Status {
    call(
        c,
        Call::SerializeFMUState,
        || format!("size={size}"),
        |inst| {
            let data = inst.serialize_fmu_state(fmu_state(s)?)?;
            if size < data.len() {
                return Err(format!(
                    "buffer of {size} bytes is too small for {} bytes",
                    data.len()
                ));
            }
            let buf = slice_mut(bytes, data.len(), "serializedState")?;
            buf.copy_from_slice(&data);
            Ok(Status::Ok)
        },
    )
}

pub unsafe fn deserialize_fmu_state(
    c: Fmi3Instance,
    bytes: *const Fmi3Byte,
    size: usize,
    s: *mut Fmi3FmuState,
) -> Fmi3Status {
    call(
        c,
        Call::DeserializeFMUState,
        || format!("size={size}"),
        |inst| {
            let slot = out(s, "FMUState")?;
            let data = slice(bytes, size, "serializedState")?;
            put_state(slot, || inst.deserialize_fmu_state(data))?;
            Ok(Status::Ok)
        },
    )
}

/// The out-arguments of fmi3DoStep.
pub struct StepOut {
    pub event_handling_needed: *mut Fmi3Boolean,
    pub terminate_simulation: *mut Fmi3Boolean,
    pub early_return: *mut Fmi3Boolean,
    pub last_successful_time: *mut Fmi3Float64,
}

/// fmi3DoStep. All four out-arguments are checked before the step and
/// written after it, whatever its status: no event handling (no event
/// mode), no early return, terminateSimulation when the model could not go
/// on (a discarded step), the time the instance reached.
pub unsafe fn do_step(
    c: Fmi3Instance,
    t: f64,
    h: f64,
    _no_set_prior: Fmi3BooleanByte,
    o: StepOut,
) -> Fmi3Status {
    call(
        c,
        Call::DoStep,
        || format!("t={t}, h={h}"),
        |inst| {
            let event = out(o.event_handling_needed, "eventHandlingNeeded")?;
            let terminate = out(o.terminate_simulation, "terminateSimulation")?;
            let early = out(o.early_return, "earlyReturn")?;
            let last = out(o.last_successful_time, "lastSuccessfulTime")?;
            // Written before the step too, so that they hold the time before
            // it when the step fails (a panic included).
            *event = false;
            *early = false;
            *terminate = inst.terminate_requested();
            *last = inst.last_successful_time();
            let result = inst.do_step(t, h);
            *terminate = inst.terminate_requested();
            *last = inst.last_successful_time();
            result
        },
    )
}

/// Generates every function of fmi3Functions.h and `registry3()`, the list
/// of models exported as FMI 3.0. Invoke once per library, beside
/// `fmi2_export!` with the same models.
#[macro_export]
macro_rules! fmi3_export {
    (@other_get $($f:ident $name:literal $t:ty),+) => {
        $(#[no_mangle] pub unsafe extern "C" fn $f(c: I, vr: Vr, nvr: usize, _v: *mut $t, _nv: usize) -> S { x::other_type(c, Call::GetOther($name), nvr, x::first_ref(vr, nvr)) })+
    };
    (@other_set $($f:ident $name:literal $t:ty),+) => {
        $(#[no_mangle] pub unsafe extern "C" fn $f(c: I, vr: Vr, nvr: usize, _v: *const $t, _nv: usize) -> S { x::other_type(c, Call::SetOther($name), nvr, x::first_ref(vr, nvr)) })+
    };
    ($($model:ty),+ $(,)?) => {
        /// The models this library exports as FMI 3.0.
        pub fn registry3() -> &'static [$crate::fmi3::ModelEntry] {
            static REGISTRY: ::std::sync::OnceLock<::std::vec::Vec<$crate::fmi3::ModelEntry>> =
                ::std::sync::OnceLock::new();
            REGISTRY.get_or_init(|| ::std::vec![$($crate::fmi3::ModelEntry::of::<$model>()),+])
        }

        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        mod fmi3_exports {
            use $crate::fmi3::exports as x;
            use $crate::fmi3::state::Call;
            use $crate::fmi3::types::*;
            use ::std::ffi::c_char;
            type I = Fmi3Instance;
            type S = Fmi3Status;
            type B = Fmi3BooleanByte;
            type Vr = *const Fmi3ValueReference;

            #[no_mangle] pub extern "C" fn fmi3GetVersion() -> *const c_char { x::get_version() }
            #[no_mangle] pub unsafe extern "C" fn fmi3SetDebugLogging(c: I, on: B, n: usize, cats: *const Fmi3String) -> S { x::set_debug_logging(c, on, n, cats) }
            #[no_mangle] pub unsafe extern "C" fn fmi3InstantiateModelExchange(_name: Fmi3String, _token: Fmi3String, _res: Fmi3String, _visible: B, logging: B, env: Fmi3InstanceEnvironment, log: Option<Fmi3LogMessageCallback>) -> I { x::instantiate_other("fmi3InstantiateModelExchange", env, logging, log) }
            #[no_mangle] pub unsafe extern "C" fn fmi3InstantiateCoSimulation(name: Fmi3String, token: Fmi3String, res: Fmi3String, visible: B, logging: B, event_mode_used: B, early_return_allowed: B, required: Vr, n_required: usize, env: Fmi3InstanceEnvironment, log: Option<Fmi3LogMessageCallback>, update: Option<Fmi3IntermediateUpdateCallback>) -> I {
                x::instantiate_co_simulation(super::registry3(), x::InstantiateArgs {
                    instance_name: name, instantiation_token: token, resource_path: res, visible, logging_on: logging,
                    event_mode_used, early_return_allowed, required_intermediate_variables: required,
                    n_required_intermediate_variables: n_required, instance_environment: env, log_message: log, intermediate_update: update,
                })
            }
            #[no_mangle] pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(_name: Fmi3String, _token: Fmi3String, _res: Fmi3String, _visible: B, logging: B, env: Fmi3InstanceEnvironment, log: Option<Fmi3LogMessageCallback>, _clock: Option<Fmi3ClockUpdateCallback>, _lock: Option<Fmi3LockPreemptionCallback>, _unlock: Option<Fmi3UnlockPreemptionCallback>) -> I { x::instantiate_other("fmi3InstantiateScheduledExecution", env, logging, log) }
            #[no_mangle] pub unsafe extern "C" fn fmi3FreeInstance(c: I) { x::free_instance(c) }
            #[no_mangle] pub unsafe extern "C" fn fmi3EnterInitializationMode(c: I, tol_def: B, tol: f64, start: f64, stop_def: B, stop: f64) -> S { x::enter_initialization_mode(c, tol_def, tol, start, stop_def, stop) }
            #[no_mangle] pub unsafe extern "C" fn fmi3ExitInitializationMode(c: I) -> S { x::exit_initialization_mode(c) }
            #[no_mangle] pub unsafe extern "C" fn fmi3EnterEventMode(c: I) -> S { x::unsupported(c, Call::EnterEventMode, "Event Mode (hasEventMode = false)") }
            #[no_mangle] pub unsafe extern "C" fn fmi3Terminate(c: I) -> S { x::terminate(c) }
            #[no_mangle] pub unsafe extern "C" fn fmi3Reset(c: I) -> S { x::reset(c) }

            #[no_mangle] pub unsafe extern "C" fn fmi3GetFloat64(c: I, vr: Vr, nvr: usize, v: *mut Fmi3Float64, nv: usize) -> S { x::get_float64(c, vr, nvr, v, nv) }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetInt32(c: I, vr: Vr, nvr: usize, v: *mut Fmi3Int32, nv: usize) -> S { x::get_int32(c, vr, nvr, v, nv) }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetBoolean(c: I, vr: Vr, nvr: usize, v: *mut Fmi3Boolean, nv: usize) -> S { x::get_boolean(c, vr, nvr, v, nv) }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetString(c: I, vr: Vr, nvr: usize, v: *mut Fmi3String, nv: usize) -> S { x::get_string(c, vr, nvr, v, nv) }
            #[no_mangle] pub unsafe extern "C" fn fmi3SetFloat64(c: I, vr: Vr, nvr: usize, v: *const Fmi3Float64, nv: usize) -> S { x::set_float64(c, vr, nvr, v, nv) }
            #[no_mangle] pub unsafe extern "C" fn fmi3SetInt32(c: I, vr: Vr, nvr: usize, v: *const Fmi3Int32, nv: usize) -> S { x::set_int32(c, vr, nvr, v, nv) }
            #[no_mangle] pub unsafe extern "C" fn fmi3SetBoolean(c: I, vr: Vr, nvr: usize, v: *const B, nv: usize) -> S { x::set_boolean(c, vr, nvr, v, nv) }
            #[no_mangle] pub unsafe extern "C" fn fmi3SetString(c: I, vr: Vr, nvr: usize, v: *const Fmi3String, nv: usize) -> S { x::set_string(c, vr, nvr, v, nv) }

            $crate::fmi3_export!(@other_get fmi3GetFloat32 "Float32" Fmi3Float32, fmi3GetInt8 "Int8" Fmi3Int8, fmi3GetUInt8 "UInt8" Fmi3UInt8,
                fmi3GetInt16 "Int16" Fmi3Int16, fmi3GetUInt16 "UInt16" Fmi3UInt16, fmi3GetUInt32 "UInt32" Fmi3UInt32,
                fmi3GetInt64 "Int64" Fmi3Int64, fmi3GetUInt64 "UInt64" Fmi3UInt64);
            $crate::fmi3_export!(@other_set fmi3SetFloat32 "Float32" Fmi3Float32, fmi3SetInt8 "Int8" Fmi3Int8, fmi3SetUInt8 "UInt8" Fmi3UInt8,
                fmi3SetInt16 "Int16" Fmi3Int16, fmi3SetUInt16 "UInt16" Fmi3UInt16, fmi3SetUInt32 "UInt32" Fmi3UInt32,
                fmi3SetInt64 "Int64" Fmi3Int64, fmi3SetUInt64 "UInt64" Fmi3UInt64);
            #[no_mangle] pub unsafe extern "C" fn fmi3GetBinary(c: I, vr: Vr, nvr: usize, _sizes: *mut usize, _v: *mut Fmi3Binary, _nv: usize) -> S { x::other_type(c, Call::GetOther("Binary"), nvr, x::first_ref(vr, nvr)) }
            #[no_mangle] pub unsafe extern "C" fn fmi3SetBinary(c: I, vr: Vr, nvr: usize, _sizes: *const usize, _v: *const Fmi3Binary, _nv: usize) -> S { x::other_type(c, Call::SetOther("Binary"), nvr, x::first_ref(vr, nvr)) }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetClock(c: I, vr: Vr, nvr: usize, _v: *mut Fmi3Clock) -> S { x::other_type(c, Call::GetOther("Clock"), nvr, x::first_ref(vr, nvr)) }
            #[no_mangle] pub unsafe extern "C" fn fmi3SetClock(c: I, vr: Vr, nvr: usize, _v: *const B) -> S { x::other_type(c, Call::SetOther("Clock"), nvr, x::first_ref(vr, nvr)) }

            #[no_mangle] pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(c: I, _vr: Fmi3ValueReference, _n: *mut usize) -> S { x::unsupported(c, Call::GetNumberOfVariableDependencies, "providesPerElementDependencies = false (the dependencies are in modelDescription.xml)") }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetVariableDependencies(c: I, _dep: Fmi3ValueReference, _ei: *mut usize, _ind: *mut Fmi3ValueReference, _eii: *mut usize, _kinds: *mut Fmi3DependencyKind, _n: usize) -> S { x::unsupported(c, Call::GetVariableDependencies, "providesPerElementDependencies = false (the dependencies are in modelDescription.xml)") }

            #[no_mangle] pub unsafe extern "C" fn fmi3GetFMUState(c: I, s: *mut Fmi3FmuState) -> S { x::get_fmu_state(c, s) }
            #[no_mangle] pub unsafe extern "C" fn fmi3SetFMUState(c: I, s: Fmi3FmuState) -> S { x::set_fmu_state(c, s) }
            #[no_mangle] pub unsafe extern "C" fn fmi3FreeFMUState(c: I, s: *mut Fmi3FmuState) -> S { x::free_fmu_state(c, s) }
            #[no_mangle] pub unsafe extern "C" fn fmi3SerializedFMUStateSize(c: I, s: Fmi3FmuState, size: *mut usize) -> S { x::serialized_fmu_state_size(c, s, size) }
            #[no_mangle] pub unsafe extern "C" fn fmi3SerializeFMUState(c: I, s: Fmi3FmuState, b: *mut Fmi3Byte, size: usize) -> S { x::serialize_fmu_state(c, s, b, size) }
            #[no_mangle] pub unsafe extern "C" fn fmi3DeserializeFMUState(c: I, b: *const Fmi3Byte, size: usize, s: *mut Fmi3FmuState) -> S { x::deserialize_fmu_state(c, b, size, s) }

            #[no_mangle] pub unsafe extern "C" fn fmi3GetDirectionalDerivative(c: I, _u: Vr, _nu: usize, _k: Vr, _nk: usize, _seed: *const f64, _ns: usize, _sens: *mut f64, _nsens: usize) -> S { x::unsupported(c, Call::GetDirectionalDerivative, "providesDirectionalDerivatives = false") }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetAdjointDerivative(c: I, _u: Vr, _nu: usize, _k: Vr, _nk: usize, _seed: *const f64, _ns: usize, _sens: *mut f64, _nsens: usize) -> S { x::unsupported(c, Call::GetAdjointDerivative, "providesAdjointDerivatives = false") }
            #[no_mangle] pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: I) -> S { x::unsupported(c, Call::EnterConfigurationMode, "Configuration Mode (this FMU has no structural parameters)") }
            #[no_mangle] pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: I) -> S { x::unsupported(c, Call::ExitConfigurationMode, "Configuration Mode (this FMU has no structural parameters)") }

            #[no_mangle] pub unsafe extern "C" fn fmi3GetIntervalDecimal(c: I, _vr: Vr, _n: usize, _i: *mut f64, _q: *mut Fmi3IntervalQualifier) -> S { x::unsupported(c, Call::Clock("GetIntervalDecimal"), "clocks (this FMU has none)") }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetIntervalFraction(c: I, _vr: Vr, _n: usize, _cnt: *mut u64, _res: *mut u64, _q: *mut Fmi3IntervalQualifier) -> S { x::unsupported(c, Call::Clock("GetIntervalFraction"), "clocks (this FMU has none)") }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetShiftDecimal(c: I, _vr: Vr, _n: usize, _s: *mut f64) -> S { x::unsupported(c, Call::Clock("GetShiftDecimal"), "clocks (this FMU has none)") }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetShiftFraction(c: I, _vr: Vr, _n: usize, _cnt: *mut u64, _res: *mut u64) -> S { x::unsupported(c, Call::Clock("GetShiftFraction"), "clocks (this FMU has none)") }
            #[no_mangle] pub unsafe extern "C" fn fmi3SetIntervalDecimal(c: I, _vr: Vr, _n: usize, _i: *const f64) -> S { x::unsupported(c, Call::Clock("SetIntervalDecimal"), "clocks (this FMU has none)") }
            #[no_mangle] pub unsafe extern "C" fn fmi3SetIntervalFraction(c: I, _vr: Vr, _n: usize, _cnt: *const u64, _res: *const u64) -> S { x::unsupported(c, Call::Clock("SetIntervalFraction"), "clocks (this FMU has none)") }
            #[no_mangle] pub unsafe extern "C" fn fmi3SetShiftDecimal(c: I, _vr: Vr, _n: usize, _s: *const f64) -> S { x::unsupported(c, Call::Clock("SetShiftDecimal"), "clocks (this FMU has none)") }
            #[no_mangle] pub unsafe extern "C" fn fmi3SetShiftFraction(c: I, _vr: Vr, _n: usize, _cnt: *const u64, _res: *const u64) -> S { x::unsupported(c, Call::Clock("SetShiftFraction"), "clocks (this FMU has none)") }
            #[no_mangle] pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: I) -> S { x::unsupported(c, Call::EvaluateDiscreteStates, "providesEvaluateDiscreteStates = false") }
            #[no_mangle] pub unsafe extern "C" fn fmi3UpdateDiscreteStates(c: I, _need_update: *mut Fmi3Boolean, _terminate: *mut Fmi3Boolean, _nominals_changed: *mut Fmi3Boolean, _values_changed: *mut Fmi3Boolean, _next_defined: *mut Fmi3Boolean, _next_time: *mut f64) -> S { x::unsupported(c, Call::UpdateDiscreteStates, "Event Mode (hasEventMode = false)") }

            #[no_mangle] pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: I) -> S { x::unsupported(c, Call::ModelExchange("EnterContinuousTimeMode"), "Model Exchange") }
            #[no_mangle] pub unsafe extern "C" fn fmi3CompletedIntegratorStep(c: I, _no_set: B, _enter: *mut Fmi3Boolean, _term: *mut Fmi3Boolean) -> S { x::unsupported(c, Call::ModelExchange("CompletedIntegratorStep"), "Model Exchange") }
            #[no_mangle] pub unsafe extern "C" fn fmi3SetTime(c: I, _t: f64) -> S { x::unsupported(c, Call::ModelExchange("SetTime"), "Model Exchange (in Co-Simulation fmi3DoStep advances time)") }
            #[no_mangle] pub unsafe extern "C" fn fmi3SetContinuousStates(c: I, _x: *const f64, _n: usize) -> S { x::unsupported(c, Call::ModelExchange("SetContinuousStates"), "Model Exchange") }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(c: I, _d: *mut f64, _n: usize) -> S { x::unsupported(c, Call::ModelExchange("GetContinuousStateDerivatives"), "Model Exchange") }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetEventIndicators(c: I, _e: *mut f64, _n: usize) -> S { x::unsupported(c, Call::ModelExchange("GetEventIndicators"), "Model Exchange") }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetContinuousStates(c: I, _x: *mut f64, _n: usize) -> S { x::unsupported(c, Call::ModelExchange("GetContinuousStates"), "Model Exchange") }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(c: I, _x: *mut f64, _n: usize) -> S { x::unsupported(c, Call::ModelExchange("GetNominalsOfContinuousStates"), "Model Exchange") }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(c: I, _n: *mut usize) -> S { x::unsupported(c, Call::ModelExchange("GetNumberOfEventIndicators"), "Model Exchange") }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(c: I, _n: *mut usize) -> S { x::unsupported(c, Call::ModelExchange("GetNumberOfContinuousStates"), "Model Exchange") }

            #[no_mangle] pub unsafe extern "C" fn fmi3EnterStepMode(c: I) -> S { x::unsupported(c, Call::EnterStepMode, "Event Mode (hasEventMode = false): after fmi3ExitInitializationMode the instance is in Step Mode") }
            #[no_mangle] pub unsafe extern "C" fn fmi3GetOutputDerivatives(c: I, _vr: Vr, _n: usize, _o: *const Fmi3Int32, _v: *mut f64, _nv: usize) -> S { x::unsupported(c, Call::GetOutputDerivatives, "maxOutputDerivativeOrder = 0") }
            #[no_mangle] pub unsafe extern "C" fn fmi3DoStep(c: I, t: f64, h: f64, no_set_prior: B, event: *mut Fmi3Boolean, terminate: *mut Fmi3Boolean, early: *mut Fmi3Boolean, last: *mut f64) -> S {
                x::do_step(c, t, h, no_set_prior, x::StepOut { event_handling_needed: event, terminate_simulation: terminate, early_return: early, last_successful_time: last })
            }
            #[no_mangle] pub unsafe extern "C" fn fmi3ActivateModelPartition(c: I, _clock: Fmi3ValueReference, _t: f64) -> S { x::unsupported(c, Call::ActivateModelPartition, "Scheduled Execution") }
        }
    };
}
