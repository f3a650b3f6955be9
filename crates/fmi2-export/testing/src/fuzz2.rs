//! Call-sequence fuzzing of every FMU through its C ABI (dlopen of the
//! packed .so, the 34 functions resolved by name), with a deterministic PRNG:
//! random sequences of FMI calls in random states with random arguments --
//! NULL pointers, fake and foreign instance handles, NaN and infinities,
//! unknown value references, zero and huge array lengths, negative, reversed
//! and huge step sizes, FMU states of other models, bytes that are not a
//! serialized state.
//!
//! The oracle is independent of the layer's code: the calling-sequence table
//! of the FMI 2.0 standard (section 4.2.4, Co-Simulation) is written out
//! below. Checked on every call:
//! - the status is one the standard allows for that function (no
//!   fmi2Pending, fmi2Discard only from fmi2DoStep, never fmi2Fatal);
//! - a call the table forbids in the current state, and a call with an
//!   argument that is wrong by the standard alone, returns fmi2Error;
//! - every fmi2Error of an instance comes with a logged reason;
//! - values read are finite, strings are readable C strings, the time stays
//!   finite;
//! - nothing crashes or hangs (AddressSanitizer checks out-of-bounds access
//!   in the long run: scripts/fuzz-asan.sh).
//!
//! The engine and its oracle, for any set of unpacked FMUs: a test makes
//! the [`Model`]s and [`Lib`]s (a library per FMU, [`libraries`], or one
//! exporting several models) and calls [`fuzz`]. Short deterministic form
//! in `cargo test`; the long run takes FMI_FUZZ_SEQUENCES (default 240),
//! FMI_FUZZ_SEED (default 1) and FMI_FUZZ_ONLY (re-run one failing
//! sequence); FMI_FUZZ_TRACE=1 prints every call.

use fmi2_export::description::{Causality, ModelDescription, Value, VarType};
use fmi2_export::fmi2::instance::frame;
use fmi2_export::fmi2::types::*;
use fmi2_master::abi::*;
use fmi2_master::import::{DISCARD, ERROR, OK, WARNING};
use std::collections::BTreeMap;
use std::ffi::{c_char, c_int, CStr, CString};
use std::path::Path;
use std::ptr::{null, null_mut};
use std::time::{Duration, Instant};

/// FNV-1a step over a 64-bit word: the digest that shows two versions of
/// this harness make the same calls (same draws, same statuses).
fn mix(h: u64, x: u64) -> u64 {
    (h ^ x).wrapping_mul(0x0000_0100_0000_01B3)
}

const DIGEST_START: u64 = 0xCBF2_9CE4_8422_2325;

/// splitmix64: small, fast, deterministic; it keeps a digest of its draws.
struct Rng {
    state: u64,
    draws: u64,
    digest: u64,
}

impl Rng {
    fn new(seed: u64) -> Rng {
        Rng {
            state: seed,
            draws: 0,
            digest: DIGEST_START,
        }
    }
    fn next(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        let z = z ^ (z >> 31);
        self.draws += 1;
        self.digest = mix(self.digest, z);
        z
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }
}

/// States of the standard's Co-Simulation state machine that a synchronous
/// FMU can be in (no stepInProgress / stepCanceled), for the harness' mirror.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum St {
    Instantiated,
    Init,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
}

use St::*;

/// An array argument as the master passes it: its data, or NULL.
fn in_ptr<T>(v: &[T], as_null: bool) -> *const T {
    if as_null {
        null()
    } else {
        v.as_ptr()
    }
}

/// An output array argument: its storage, or NULL.
fn out_ptr<T>(v: &mut [T], as_null: bool) -> *mut T {
    if as_null {
        null_mut()
    } else {
        v.as_mut_ptr()
    }
}

/// The functions with an instance argument.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum F {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    // without a (live) instance argument
    Instantiate,
    FreeInstance,
    GetTypesPlatform,
    GetVersion,
}

/// Every function; a long enough run calls each.
pub const ALL: [F; 34] = [
    F::SetDebugLogging,
    F::SetupExperiment,
    F::EnterInitializationMode,
    F::ExitInitializationMode,
    F::Terminate,
    F::Reset,
    F::GetReal,
    F::GetInteger,
    F::GetBoolean,
    F::GetString,
    F::SetReal,
    F::SetInteger,
    F::SetBoolean,
    F::SetString,
    F::GetFMUstate,
    F::SetFMUstate,
    F::FreeFMUstate,
    F::SerializedFMUstateSize,
    F::SerializeFMUstate,
    F::DeSerializeFMUstate,
    F::GetDirectionalDerivative,
    F::SetRealInputDerivatives,
    F::GetRealOutputDerivatives,
    F::DoStep,
    F::CancelStep,
    F::GetStatus,
    F::GetRealStatus,
    F::GetIntegerStatus,
    F::GetBooleanStatus,
    F::GetStringStatus,
    F::Instantiate,
    F::FreeInstance,
    F::GetTypesPlatform,
    F::GetVersion,
];

/// FMI 2.0 standard, section 4.2.4, table of the Co-Simulation calling
/// sequence (written from the standard, not from the layer).
fn allowed(f: F, s: St) -> bool {
    let any_but_fatal = true;
    match f {
        F::SetDebugLogging | F::Reset => any_but_fatal,
        F::GetFMUstate | F::SetFMUstate | F::FreeFMUstate => any_but_fatal,
        F::SerializedFMUstateSize | F::SerializeFMUstate | F::DeSerializeFMUstate => any_but_fatal,
        F::SetupExperiment | F::EnterInitializationMode => s == Instantiated,
        F::ExitInitializationMode => s == Init,
        F::Terminate => matches!(s, StepComplete | StepFailed),
        F::GetReal | F::GetInteger | F::GetBoolean | F::GetString => {
            matches!(s, Init | StepComplete | StepFailed | Terminated | Error)
        }
        F::GetDirectionalDerivative => {
            matches!(s, Init | StepComplete | StepFailed | Terminated | Error)
        }
        F::SetReal | F::SetInteger | F::SetBoolean | F::SetString | F::SetRealInputDerivatives => {
            matches!(s, Instantiated | Init | StepComplete)
        }
        F::GetRealOutputDerivatives => matches!(s, StepComplete | StepFailed | Terminated | Error),
        F::DoStep => s == StepComplete,
        // only in stepInProgress, which a synchronous FMU never enters
        F::CancelStep => false,
        F::GetStatus
        | F::GetRealStatus
        | F::GetIntegerStatus
        | F::GetBooleanStatus
        | F::GetStringStatus => matches!(s, StepComplete | StepFailed | Terminated),
        F::Instantiate | F::FreeInstance | F::GetTypesPlatform | F::GetVersion => true,
    }
}

/// Calls that advance a sequence from each state (the fuzzer prefers them
/// half of the time, so that deep states are reached).
fn progress(s: St) -> &'static [F] {
    match s {
        Instantiated => &[
            F::SetupExperiment,
            F::SetReal,
            F::SetInteger,
            F::EnterInitializationMode,
            F::EnterInitializationMode,
        ],
        Init => &[
            F::SetReal,
            F::GetReal,
            F::ExitInitializationMode,
            F::ExitInitializationMode,
        ],
        StepComplete => &[
            F::DoStep,
            F::DoStep,
            F::DoStep,
            F::DoStep,
            F::GetReal,
            F::SetReal,
            F::GetFMUstate,
            F::SetFMUstate,
            F::SerializeFMUstate,
            F::DeSerializeFMUstate,
            F::GetInteger,
            F::GetBoolean,
            F::GetString,
            F::Terminate,
        ],
        StepFailed => &[
            F::GetRealStatus,
            F::GetBooleanStatus,
            F::Reset,
            F::Terminate,
        ],
        Terminated => &[F::GetReal, F::Reset, F::SetFMUstate],
        Error => &[F::Reset, F::SetFMUstate, F::GetReal],
    }
}

/// One model as the fuzzer sees it.
pub struct Model {
    id: &'static str,
    guid: CString,
    res: CString,
    md: &'static ModelDescription,
    counts: [usize; 4],
    step: f64,
    categories: Vec<CString>,
}

impl Model {
    pub fn new(u: &Unpacked) -> Model {
        let md = u.entry.description;
        let count = |t| md.variables_of(t).count();
        Model {
            id: u.identifier,
            guid: CString::new(u.guid.as_str()).unwrap(),
            res: u.resource_uri(),
            md,
            counts: [
                count(VarType::Real),
                count(VarType::Integer),
                count(VarType::Boolean),
                count(VarType::String),
            ],
            step: md.default_experiment.step_size,
            categories: fmi2_export::fmi2::logging::categories(md)
                .into_iter()
                .map(|(n, _)| CString::new(n).unwrap())
                .collect(),
        }
    }
    fn var(&self, t: VarType, vr: u32) -> Option<&'static fmi2_export::description::Variable> {
        self.md.variables_of(t).find(|v| v.value_reference == vr)
    }
}

fn slot(t: VarType) -> usize {
    match t {
        VarType::Real => 0,
        VarType::Integer => 1,
        VarType::Boolean => 2,
        VarType::String => 3,
    }
}

/// The drawn arguments of one fmi2Instantiate.
struct Instantiation {
    model: usize,
    /// which argument is wrong (0..=5), if any
    r: usize,
    guid: CString,
    fmu_type: c_int,
    res: CString,
    /// which pointer is NULL (0..=3) or no logger (4)
    nulls: usize,
    must_fail: bool,
}

/// A live instance and the harness' mirror of it.
struct Live {
    c: Fmi2Component,
    lib: usize,
    model: usize,
    sink: Box<LogSink>,
    has_logger: bool,
    st: St,
    time: f64,
    stop: Option<f64>,
}

/// An FMU state in the pool: which model, library and mirrored situation.
struct Saved {
    ptr: Fmi2FmuState,
    lib: usize,
    model: usize,
    st: St,
    time: f64,
    stop: Option<f64>,
}

struct Blob {
    bytes: Vec<u8>,
    model: usize,
    st: St,
    time: f64,
    stop: Option<f64>,
}

/// A library: its functions and the models it may instantiate (indices
/// into the run's models).
pub struct Lib {
    pub api: Functions,
    pub models: Vec<usize>,
}

/// What a run did, and the digests that show two runs made the same calls.
#[derive(Default)]
pub struct Figures {
    pub sequences: usize,
    pub calls: usize,
    pub by_function: BTreeMap<F, usize>,
    pub statuses: [usize; 6],
    pub illegal_in_state: usize,
    pub illegal_args: usize,
    pub fake_handles: usize,
    pub null_handles: usize,
    pub foreign_states: usize,
    pub bad_bytes: usize,
    pub errors_logged: usize,
    pub unchanged_checked: usize,
    /// Digest of (function, status) of every checked call, in order.
    pub status_digest: u64,
    /// Digest of every sequence's random draws, and their number.
    pub draw_digest: u64,
    pub draws: u64,
    pub slowest: Duration,
    pub slowest_call: String,
}

struct Fuzz<'a> {
    rng: Rng,
    libs: &'a [Lib],
    models: &'a [Model],
    live: Vec<Live>,
    pool: Vec<Saved>,
    blobs: Vec<Blob>,
    fig: &'a mut Figures,
    seq: u64,
    /// Buffers that look like handles but are not (zeros, random bytes).
    fakes: Vec<[u64; 16]>,
}

/// What the harness knows about a call before making it.
#[derive(Default, Clone, Copy)]
struct Expect {
    /// Wrong by the standard alone: must return fmi2Error.
    must_fail: bool,
}

/// One call in the making, as its family of functions fills it in.
struct Call {
    /// The instance it is meant for, and its model.
    i: usize,
    m: usize,
    /// The handle passed: the instance's, or NULL / fake when `wrong_handle`.
    c: Fmi2Component,
    wrong_handle: bool,
    /// Errors the instance had logged before the call.
    e0: usize,
    exp: Expect,
    /// The arguments, for the messages.
    what: String,
}

/// The type a Get/Set function reads or writes.
fn value_type(f: F) -> VarType {
    match f {
        F::GetReal | F::SetReal => VarType::Real,
        F::GetInteger | F::SetInteger => VarType::Integer,
        F::GetBoolean | F::SetBoolean => VarType::Boolean,
        _ => VarType::String,
    }
}

impl Fuzz<'_> {
    fn ctx(&self, what: &str) -> String {
        format!("sequence {} (FMI_FUZZ_ONLY={}): {what}", self.seq, self.seq)
    }

    fn new_instance(&mut self, lib: usize, model: usize, logging: bool) -> Option<usize> {
        let sink = Box::<LogSink>::default();
        let cb = callbacks(&sink);
        let m = &self.models[model];
        let name = CString::new(format!("fuzz{}", self.live.len())).unwrap();
        let c = unsafe {
            (self.libs[lib].api.instantiate)(
                name.as_ptr(),
                FMI2_CO_SIMULATION,
                m.guid.as_ptr(),
                m.res.as_ptr(),
                &cb,
                1,
                logging as c_int,
            )
        };
        assert!(!c.is_null(), "{}", self.ctx(&format!("{} refused", m.id)));
        let start = m.md.default_experiment.start_time;
        self.live.push(Live {
            c,
            lib,
            model,
            sink,
            has_logger: true,
            st: Instantiated,
            time: start,
            stop: None,
        });
        Some(self.live.len() - 1)
    }

    fn api(&self, i: usize) -> Functions {
        self.libs[self.live[i].lib].api
    }

    /// Record and check one status of an instance call.
    #[allow(clippy::too_many_arguments)]
    fn check(&mut self, i: usize, f: F, what: &str, s: c_int, e0: usize, exp: Expect, t0: Instant) {
        let dt = t0.elapsed();
        self.fig.calls += 1;
        *self.fig.by_function.entry(f).or_default() += 1;
        if dt > self.fig.slowest {
            self.fig.slowest = dt;
            self.fig.slowest_call = format!(
                "{} {f:?}{what}, FMI_FUZZ_ONLY={}",
                self.models[self.live[i].model].id, self.seq
            );
        }
        let ctx = self.ctx(&format!(
            "{} {f:?}{what} in {:?}",
            self.models[self.live[i].model].id, self.live[i].st
        ));
        let ctx = || ctx.clone();
        if std::env::var_os("FMI_FUZZ_TRACE").is_some() {
            eprintln!("{} -> {s} ({:.3} s)", ctx(), dt.as_secs_f64());
        }
        assert!(
            (0..=4).contains(&s),
            "{}: status {s} is not an fmi2Status",
            ctx()
        );
        self.fig.statuses[s as usize] += 1;
        self.fig.status_digest = mix(self.fig.status_digest, ((f as u64) << 8) | s as u64);
        assert!(s != 4, "{}: fmi2Fatal", ctx());
        assert!(
            s != DISCARD || f == F::DoStep,
            "{}: fmi2Discard from a function that cannot discard",
            ctx()
        );
        let legal = allowed(f, self.live[i].st);
        if !legal {
            self.fig.illegal_in_state += 1;
        }
        if exp.must_fail {
            self.fig.illegal_args += 1;
        }
        if !legal || exp.must_fail {
            assert_eq!(
                s,
                ERROR,
                "{}: an illegal call did not return fmi2Error",
                ctx()
            );
        }
        if s >= ERROR && self.live[i].has_logger {
            let e1 = self.live[i].sink.errors();
            assert!(e1 > e0, "{}: fmi2Error without a logged reason", ctx());
            self.fig.errors_logged += 1;
        }
    }

    /// Bits of every Real and of the last successful time, where readable.
    fn snapshot(&self, i: usize) -> Option<Vec<u64>> {
        let l = &self.live[i];
        if !allowed(F::GetReal, l.st) {
            return None;
        }
        let api = self.api(i);
        let n = self.models[l.model].counts[0];
        let vrs: Vec<u32> = (0..n as u32).collect();
        let mut x = vec![0.0f64; n];
        let mut t = 0.0;
        unsafe {
            if (api.get_real)(l.c, vrs.as_ptr(), n, x.as_mut_ptr()) != OK {
                return None;
            }
            if allowed(F::GetRealStatus, l.st) {
                assert_eq!(
                    (api.get_real_status)(l.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t),
                    OK
                );
            }
        }
        x.push(t);
        Some(x.iter().map(|v| v.to_bits()).collect())
    }

    fn probe_after_step_error(&mut self, i: usize) {
        // fmi2GetRealStatus is allowed in stepComplete, not in error.
        let mut t = 0.0;
        let s = unsafe {
            (self.api(i).get_real_status)(self.live[i].c, FMI2_LAST_SUCCESSFUL_TIME, &mut t)
        };
        self.live[i].st = if s == OK { StepComplete } else { Error };
    }

    fn real_value(&mut self, m: usize, vr: u32) -> (f64, bool) {
        let var = self.models[m].var(VarType::Real, vr);
        let r = self.rng.below(20);
        match r {
            0 => (f64::NAN, true),
            1 => (f64::INFINITY, true),
            2 => (f64::NEG_INFINITY, true),
            3 => (
                *self.rng.pick(&[1e308, -1e308, 5e-324, -0.0, 1e-300]),
                false,
            ),
            4 => {
                // outside [min, max] when the variable has one
                match var.and_then(|v| v.max.map(|x| (x, true)).or(v.min.map(|x| (x, false)))) {
                    Some((x, above)) => {
                        let y = if above {
                            x + 1.0 + x.abs()
                        } else {
                            x - 1.0 - x.abs()
                        };
                        (y, y.is_finite())
                    }
                    None => (self.rng.unit() * 1e6 - 5e5, false),
                }
            }
            5..=7 => (self.rng.unit() * 200.0 - 100.0, false),
            _ => {
                // near the start value (or inside the range)
                let start = match var.map(|v| &v.start) {
                    Some(Value::Real(x)) => *x,
                    _ => 0.0,
                };
                let mut x = start * (0.5 + self.rng.unit())
                    + if start == 0.0 { self.rng.unit() } else { 0.0 };
                if let Some(v) = var {
                    if let Some(lo) = v.min {
                        x = x.max(lo);
                    }
                    if let Some(hi) = v.max {
                        x = x.min(hi);
                    }
                }
                (x, false)
            }
        }
    }

    /// Value references for a Get/Set of type t: (vrs, n passed, must fail).
    fn vrs(&mut self, m: usize, t: VarType) -> (Vec<u32>, usize, bool) {
        let count = self.models[m].counts[slot(t)];
        let r = self.rng.below(20);
        let n = match r {
            0 => 0,
            1 => count,
            2 => 100_000,
            3..=10 => 1,
            _ => 1 + self.rng.below(6),
        };
        let mut bad = false;
        let vrs = (0..n)
            .map(|_| {
                if count == 0 || self.rng.chance(0.03) {
                    bad = true;
                    *self
                        .rng
                        .pick(&[count as u32, count as u32 + 7, u32::MAX, 1 << 31])
                } else {
                    self.rng.below(count) as u32
                }
            })
            .collect();
        (vrs, n, bad)
    }

    /// An instance handle for a call: the live one, or a wrong one.
    fn handle(&mut self, i: usize) -> (Fmi2Component, bool) {
        let r = self.rng.below(100);
        match r {
            0..=1 => {
                self.fig.null_handles += 1;
                (null_mut(), true)
            }
            2..=3 => {
                self.fig.fake_handles += 1;
                let k = self.rng.below(self.fakes.len());
                (self.fakes[k].as_mut_ptr() as Fmi2Component, true)
            }
            4 if !self.pool.is_empty() => {
                // an FMU state is a pointer of the library, not an instance
                self.fig.fake_handles += 1;
                let k = self.rng.below(self.pool.len());
                (self.pool[k].ptr as Fmi2Component, true)
            }
            _ => (self.live[i].c, false),
        }
    }

    /// One random call: pick an instance, a function (half of the time one
    /// that advances the instance's state), a handle and maybe a snapshot,
    /// make the call through its family, then check and mirror it.
    fn one_call(&mut self) {
        let i = self.rng.below(self.live.len());
        let st = self.live[i].st;
        let f = if self.rng.chance(0.5) {
            *self.rng.pick(progress(st))
        } else {
            *self.rng.pick(&ALL)
        };
        let m = self.live[i].model;
        let e0 = self.live[i].sink.errors();
        let (c, wrong_handle) = if matches!(
            f,
            F::Instantiate | F::FreeInstance | F::GetTypesPlatform | F::GetVersion
        ) {
            (self.live[i].c, false)
        } else {
            self.handle(i)
        };
        let mut call = Call {
            i,
            m,
            c,
            wrong_handle,
            e0,
            exp: Expect {
                must_fail: wrong_handle,
            },
            what: String::new(),
        };
        // Sometimes take a snapshot of every Real and of the time, to check
        // that a refused call changed nothing.
        let before = if self.rng.chance(0.15)
            && !matches!(
                f,
                F::DoStep | F::ExitInitializationMode | F::Instantiate | F::FreeInstance
            ) {
            self.snapshot(i)
        } else {
            None
        };
        let t0 = Instant::now();
        // SAFETY: every pointer passed is either valid for the call or one the
        // standard requires the FMU to refuse (NULL, fake, foreign).
        let Some(s) = (unsafe { self.dispatch(f, &mut call) }) else {
            return;
        };
        self.after_call(f, &call, s, before, t0);
    }

    /// The family of calls `f` belongs to; None when there is no status to
    /// check (the functions without an instance, a skipped step).
    unsafe fn dispatch(&mut self, f: F, call: &mut Call) -> Option<c_int> {
        let api = self.api(call.i);
        let c = call.c;
        Some(match f {
            F::GetTypesPlatform | F::GetVersion | F::Instantiate | F::FreeInstance => {
                self.without_instance(f, call.i);
                return None;
            }
            F::SetDebugLogging => self.set_debug_logging(call),
            F::SetupExperiment => self.setup_experiment(call),
            F::EnterInitializationMode => (api.enter_initialization_mode)(c),
            F::ExitInitializationMode => (api.exit_initialization_mode)(c),
            F::Terminate => (api.terminate)(c),
            F::Reset => (api.reset)(c),
            F::GetReal | F::GetInteger | F::GetBoolean | F::GetString => self.get_values(f, call),
            F::SetReal | F::SetInteger | F::SetBoolean | F::SetString => self.set_values(f, call),
            F::GetFMUstate => self.get_fmu_state(call),
            F::SetFMUstate => self.set_fmu_state(call),
            F::FreeFMUstate => self.free_fmu_state(call),
            F::SerializedFMUstateSize => self.serialized_size(call),
            F::SerializeFMUstate => self.serialize(call),
            F::DeSerializeFMUstate => self.deserialize(call),
            F::GetDirectionalDerivative
            | F::SetRealInputDerivatives
            | F::GetRealOutputDerivatives => self.derivatives(f, call),
            F::DoStep => self.do_step(call)?,
            F::CancelStep => (api.cancel_step)(c),
            F::GetStatus
            | F::GetRealStatus
            | F::GetIntegerStatus
            | F::GetBooleanStatus
            | F::GetStringStatus => self.status(f, call),
        })
    }

    /// The functions without a (live) instance argument: checked here, as
    /// their results are not an fmi2Status of the instance.
    unsafe fn without_instance(&mut self, f: F, i: usize) {
        let api = self.api(i);
        match f {
            F::GetTypesPlatform => {
                let p = (api.get_types_platform)();
                assert_eq!(CStr::from_ptr(p).to_str().unwrap(), "default");
                self.fig.calls += 1;
                *self.fig.by_function.entry(f).or_default() += 1;
            }
            F::GetVersion => {
                let p = (api.get_version)();
                assert_eq!(CStr::from_ptr(p).to_str().unwrap(), "2.0");
                self.fig.calls += 1;
                *self.fig.by_function.entry(f).or_default() += 1;
            }
            F::Instantiate => self.random_instantiate(self.live[i].lib),
            F::FreeInstance => self.free_instance(i),
            _ => unreachable!("{f:?} has an instance argument"),
        }
    }

    /// Check the status of a call, that a refusal changed nothing, and
    /// mirror the state transition the standard defines.
    fn after_call(&mut self, f: F, call: &Call, s: c_int, before: Option<Vec<u64>>, t0: Instant) {
        let (i, what) = (call.i, &call.what);
        if call.wrong_handle {
            self.wrong_handle_refused(f, s);
            return;
        }
        let legal = allowed(f, self.live[i].st);
        self.check(i, f, what, s, call.e0, call.exp, t0);
        if s == ERROR {
            if let Some(b) = before {
                let after = self.snapshot(i);
                assert!(
                    after.as_ref() == Some(&b),
                    "{}",
                    self.ctx(&format!("refused {f:?}{what} changed the instance"))
                );
                self.fig.unchanged_checked += 1;
            }
        }
        if legal {
            self.mirror(i, f, s);
        }
    }

    /// A NULL or fake instance handle: fmi2Error, nothing else to check (no
    /// instance to log the reason to).
    fn wrong_handle_refused(&mut self, f: F, s: c_int) {
        assert_eq!(
            s,
            ERROR,
            "{}",
            self.ctx(&format!("{f:?} on a wrong handle returned {s}"))
        );
        self.fig.calls += 1;
        *self.fig.by_function.entry(f).or_default() += 1;
        self.fig.statuses[s as usize] += 1;
        self.fig.status_digest = mix(self.fig.status_digest, ((f as u64) << 8) | s as u64);
    }

    /// The transitions of the standard's state machine after a legal call.
    fn mirror(&mut self, i: usize, f: F, s: c_int) {
        let m = self.live[i].model;
        let l = &mut self.live[i];
        match (f, s) {
            (F::EnterInitializationMode, OK | WARNING) => l.st = Init,
            (F::ExitInitializationMode, OK | WARNING) => l.st = StepComplete,
            (F::ExitInitializationMode, _) => l.st = Error,
            (F::Terminate, OK | WARNING) => l.st = Terminated,
            (F::Reset, OK | WARNING) => {
                l.st = Instantiated;
                l.time = self.models[m].md.default_experiment.start_time;
                l.stop = None;
            }
            (F::DoStep, DISCARD) => l.st = StepFailed,
            (F::DoStep, ERROR) => self.probe_after_step_error(i),
            _ => {}
        }
    }

    /// fmi2SetDebugLogging: known, unknown and NULL categories, a NULL array.
    unsafe fn set_debug_logging(&mut self, call: &mut Call) -> c_int {
        let api = self.api(call.i);
        let mo = &self.models[call.m];
        let n = *self.rng.pick(&[0usize, 1, 2, 3]);
        let mut cats: Vec<*const c_char> = (0..n)
            .map(|_| self.rng.pick(&mo.categories).as_ptr())
            .collect();
        let r = self.rng.below(10);
        if r == 0 && n > 0 {
            cats[0] = c"noSuchCategory".as_ptr();
            call.exp.must_fail = true;
        } else if r == 1 && n > 0 {
            cats[n - 1] = null();
            call.exp.must_fail = true;
        }
        let arr = if r == 2 && n > 0 {
            call.exp.must_fail = true;
            null()
        } else {
            cats.as_ptr()
        };
        let on = *self.rng.pick(&[0, 1, 1, 7]);
        call.what = format!("(on={on}, n={n})");
        (api.set_debug_logging)(call.c, on, n, arr)
    }

    /// fmi2SetupExperiment: tolerances, start and stop times, some of them
    /// NaN, infinite, negative or before the start.
    unsafe fn setup_experiment(&mut self, call: &mut Call) -> c_int {
        let api = self.api(call.i);
        let tol_def = self.rng.below(2) as c_int;
        let tol = *self
            .rng
            .pick(&[1e-6, 1e-4, 0.0, -1.0, f64::NAN, f64::INFINITY]);
        let start = *self.rng.pick(&[
            0.0,
            0.0,
            0.0,
            1.0,
            -2.5,
            1e9,
            f64::NAN,
            f64::INFINITY,
            -1e300,
        ]);
        let stop_def = self.rng.below(2) as c_int;
        let stop = start
            + *self
                .rng
                .pick(&[0.5, 2.0, 10.0, 0.0, -1.0, f64::NAN, f64::INFINITY]);
        let mut bad = !start.is_finite();
        if stop_def != 0 && (stop.is_nan() || stop < start) {
            bad = true;
        }
        if tol_def != 0 && (tol.is_nan() || tol <= 0.0) {
            bad = true;
        }
        call.exp.must_fail |= bad;
        call.what = format!("(tol {tol} ({tol_def}), start {start}, stop {stop} ({stop_def}))");
        let s = (api.setup_experiment)(call.c, tol_def, tol, start, stop_def, stop);
        if s <= WARNING && !call.wrong_handle {
            self.live[call.i].time = start;
            self.live[call.i].stop = (stop_def != 0).then_some(stop);
        }
        s
    }

    /// The arrays of an fmi2Get*/fmi2Set* call: the value references (a
    /// few unknown, any length) and whether the references' or the values'
    /// pointer is passed as NULL; every such refusal is noted in `call`.
    fn array_args(&mut self, call: &mut Call, t: VarType) -> (Vec<u32>, bool, bool) {
        let (vrs, n, bad) = self.vrs(call.m, t);
        call.exp.must_fail |= bad;
        let null_vr = n > 0 && self.rng.chance(0.03);
        let null_data = n > 0 && self.rng.chance(0.03);
        call.exp.must_fail |= null_vr || null_data;
        call.what = format!("(n={n}{})", if bad { ", unknown vr" } else { "" });
        (vrs, null_vr, null_data)
    }

    /// fmi2Get{Real,Integer,Boolean,String}: value references (a few
    /// unknown), zero to huge lengths, NULL arrays.
    unsafe fn get_values(&mut self, f: F, call: &mut Call) -> c_int {
        let t = value_type(f);
        let (vrs, null_vr, null_out) = self.array_args(call, t);
        let (n, vp) = (vrs.len(), in_ptr(&vrs, null_vr));
        match t {
            VarType::Real => self.get_reals(call, &vrs, vp, null_out),
            VarType::Integer => self.get_integers(call, vp, n, null_out),
            VarType::Boolean => self.get_booleans(call, vp, n, null_out),
            VarType::String => self.get_strings(call, vp, n, null_out),
        }
    }

    /// Reals read must be finite.
    unsafe fn get_reals(&self, call: &Call, vrs: &[u32], vp: *const Vr, null_out: bool) -> c_int {
        let n = vrs.len();
        let mut out = vec![0.0f64; n];
        let op = out_ptr(&mut out, null_out);
        let s = (self.api(call.i).get_real)(call.c, vp, n, op);
        if s <= WARNING {
            for (k, x) in out.iter().enumerate() {
                assert!(
                    x.is_finite(),
                    "{}",
                    self.ctx(&format!(
                        "{} real vr {} = {x}",
                        self.models[call.m].id, vrs[k]
                    ))
                );
            }
        }
        s
    }

    unsafe fn get_integers(&self, call: &Call, vp: *const Vr, n: usize, null_out: bool) -> c_int {
        let mut out = vec![0i32; n];
        let op = out_ptr(&mut out, null_out);
        (self.api(call.i).get_integer)(call.c, vp, n, op)
    }

    /// Booleans read must be fmi2True or fmi2False.
    unsafe fn get_booleans(&self, call: &Call, vp: *const Vr, n: usize, null_out: bool) -> c_int {
        let mut out = vec![-5i32; n];
        let op = out_ptr(&mut out, null_out);
        let s = (self.api(call.i).get_boolean)(call.c, vp, n, op);
        if s <= WARNING {
            assert!(
                out.iter().all(|&b| b == 0 || b == 1),
                "{}",
                self.ctx("fmi2Boolean not 0/1")
            );
        }
        s
    }

    /// Strings read must be non-NULL, readable C strings.
    unsafe fn get_strings(&self, call: &Call, vp: *const Vr, n: usize, null_out: bool) -> c_int {
        let mut out = vec![null(); n];
        let op = out_ptr(&mut out, null_out);
        let s = (self.api(call.i).get_string)(call.c, vp, n, op);
        if s <= WARNING {
            for p in &out {
                assert!(!p.is_null(), "{}", self.ctx("NULL string"));
                let _ = CStr::from_ptr(*p).to_bytes().len();
            }
        }
        s
    }

    /// fmi2Set{Real,Integer,Boolean,String}: as the getters, plus outputs
    /// (never settable) and values the variable's range or type refuses.
    unsafe fn set_values(&mut self, f: F, call: &mut Call) -> c_int {
        let t = value_type(f);
        let (vrs, null_vr, null_val) = self.array_args(call, t);
        let (n, vp) = (vrs.len(), in_ptr(&vrs, null_vr));
        // outputs have no start value: never settable
        let mo = &self.models[call.m];
        if vrs.iter().any(|&r| {
            mo.var(t, r)
                .is_some_and(|v| v.causality == Causality::Output)
        }) {
            call.exp.must_fail = true;
        }
        match t {
            VarType::Real => self.set_reals(call, &vrs, vp, null_val),
            VarType::Integer => self.set_integers(call, &vrs, vp, null_val),
            VarType::Boolean => self.set_booleans(call, vp, n, null_val),
            VarType::String => self.set_strings(call, vp, n, null_val),
        }
    }

    /// NaN, infinities, extremes and values outside [min, max].
    unsafe fn set_reals(
        &mut self,
        call: &mut Call,
        vrs: &[u32],
        vp: *const Vr,
        null_val: bool,
    ) -> c_int {
        let n = vrs.len();
        let mut vals = Vec::with_capacity(n);
        for &r in vrs {
            let (x, b) = self.real_value(call.m, r);
            call.exp.must_fail |= b;
            vals.push(x);
        }
        let p = in_ptr(&vals, null_val);
        (self.api(call.i).set_real)(call.c, vp, n, p)
    }

    /// Extremes, random bits and values outside the variable's range.
    unsafe fn set_integers(
        &mut self,
        call: &mut Call,
        vrs: &[u32],
        vp: *const Vr,
        null_val: bool,
    ) -> c_int {
        let n = vrs.len();
        let vals: Vec<i32> = (0..n)
            .map(|_| match self.rng.below(8) {
                0 => i32::MIN,
                1 => i32::MAX,
                2 => -1,
                3 => self.rng.next() as i32,
                _ => self.rng.below(4) as i32,
            })
            .collect();
        let mo = &self.models[call.m];
        for (&r, &x) in vrs.iter().zip(&vals) {
            if let Some(v) = mo.var(VarType::Integer, r) {
                if v.min.is_some_and(|lo| (x as f64) < lo)
                    || v.max.is_some_and(|hi| (x as f64) > hi)
                {
                    call.exp.must_fail = true;
                }
            }
        }
        let p = in_ptr(&vals, null_val);
        (self.api(call.i).set_integer)(call.c, vp, n, p)
    }

    /// fmi2Boolean values other than 0 and 1 (which C masters do pass).
    unsafe fn set_booleans(
        &mut self,
        call: &Call,
        vp: *const Vr,
        n: usize,
        null_val: bool,
    ) -> c_int {
        let vals: Vec<i32> = (0..n)
            .map(|_| *self.rng.pick(&[0, 1, 1, 0, 7, -1]))
            .collect();
        let p = in_ptr(&vals, null_val);
        (self.api(call.i).set_boolean)(call.c, vp, n, p)
    }

    /// Format directives, long, non-UTF-8, empty and NULL strings.
    unsafe fn set_strings(
        &mut self,
        call: &mut Call,
        vp: *const Vr,
        n: usize,
        null_val: bool,
    ) -> c_int {
        let strings: Vec<CString> = (0..n)
            .map(|_| match self.rng.below(5) {
                0 => CString::new("%s%n%x%%").unwrap(),
                1 if n <= 10 => CString::new(vec![b'x'; 10_000]).unwrap(),
                2 => CString::new(vec![0xff, 0xfe, b'a']).unwrap(),
                3 => CString::new("").unwrap(),
                _ => CString::new(format!("label {}", self.rng.next())).unwrap(),
            })
            .collect();
        let mut ptrs: Vec<*const c_char> = strings.iter().map(|s| s.as_ptr()).collect();
        if n > 0 && self.rng.chance(0.05) {
            ptrs[self.rng.below(n)] = null();
            call.exp.must_fail = true;
        }
        let p = in_ptr(&ptrs, null_val);
        (self.api(call.i).set_string)(call.c, vp, n, p)
    }

    /// fmi2GetFMUstate: a NULL pointer, overwriting a state of the pool, or
    /// a new state added to the pool with the mirrored situation.
    unsafe fn get_fmu_state(&mut self, call: &mut Call) -> c_int {
        let (i, m, c) = (call.i, call.m, call.c);
        let api = self.api(i);
        let r = self.rng.below(10);
        if r == 0 {
            call.exp.must_fail = true;
            (api.get_fmu_state)(c, null_mut())
        } else if r <= 2 && !self.pool.is_empty() {
            // overwrite a state of this library
            let lib = self.live[i].lib;
            match self.pool.iter().position(|p| p.lib == lib) {
                Some(k) => {
                    let mut p = self.pool[k].ptr;
                    let s = (api.get_fmu_state)(c, &mut p);
                    if s <= WARNING && !call.wrong_handle {
                        assert_eq!(
                            p,
                            self.pool[k].ptr,
                            "{}",
                            self.ctx("overwritten state moved")
                        );
                        let l = &self.live[i];
                        self.pool[k] = Saved {
                            ptr: p,
                            lib,
                            model: m,
                            st: l.st,
                            time: l.time,
                            stop: l.stop,
                        };
                    }
                    s
                }
                None => OK,
            }
        } else {
            let mut p: Fmi2FmuState = null_mut();
            let s = (api.get_fmu_state)(c, &mut p);
            if s <= WARNING && !call.wrong_handle {
                assert!(!p.is_null());
                let l = &self.live[i];
                self.pool.push(Saved {
                    ptr: p,
                    lib: l.lib,
                    model: m,
                    st: l.st,
                    time: l.time,
                    stop: l.stop,
                });
            } else {
                assert!(
                    p.is_null(),
                    "{}",
                    self.ctx("failed GetFMUstate returned a state")
                );
            }
            s
        }
    }

    /// fmi2SetFMUstate: an accepted state brings back its mirrored situation.
    unsafe fn set_fmu_state(&mut self, call: &mut Call) -> c_int {
        let i = call.i;
        let (p, k) = self.some_state(i, &mut call.exp);
        let s = (self.api(i).set_fmu_state)(call.c, p);
        if s <= WARNING && !call.wrong_handle {
            let k = k.expect("only pool states can be accepted");
            let sv = &self.pool[k];
            let (st, time, stop) = (sv.st, sv.time, sv.stop);
            let l = &mut self.live[i];
            l.st = st;
            l.time = time;
            l.stop = stop;
        }
        s
    }

    /// fmi2FreeFMUstate: NULL, a pointer to NULL, a fake state, or a state
    /// of the pool (which must come back as NULL).
    unsafe fn free_fmu_state(&mut self, call: &mut Call) -> c_int {
        let (i, c) = (call.i, call.c);
        let api = self.api(i);
        let r = self.rng.below(10);
        if r == 0 {
            call.exp.must_fail = true;
            (api.free_fmu_state)(c, null_mut())
        } else if r == 1 {
            let mut p: Fmi2FmuState = null_mut();
            (api.free_fmu_state)(c, &mut p)
        } else if r == 2 {
            call.exp.must_fail = true;
            self.fig.fake_handles += 1;
            let k = self.rng.below(self.fakes.len());
            let mut p = self.fakes[k].as_mut_ptr() as Fmi2FmuState;
            (api.free_fmu_state)(c, &mut p)
        } else {
            let lib = self.live[i].lib;
            match self.pool.iter().position(|p| p.lib == lib) {
                Some(k) if !call.wrong_handle => {
                    let mut p = self.pool[k].ptr;
                    let s = (api.free_fmu_state)(c, &mut p);
                    if s <= WARNING {
                        assert!(p.is_null(), "{}", self.ctx("FreeFMUstate left the pointer"));
                        self.pool.swap_remove(k);
                    }
                    s
                }
                _ => {
                    let mut p: Fmi2FmuState = null_mut();
                    (api.free_fmu_state)(c, &mut p)
                }
            }
        }
    }

    /// fmi2SerializedFMUstateSize, sometimes into a NULL size.
    unsafe fn serialized_size(&mut self, call: &mut Call) -> c_int {
        let (p, _) = self.some_state(call.i, &mut call.exp);
        let mut size = 0usize;
        let null_size = self.rng.chance(0.05);
        call.exp.must_fail |= null_size;
        (self.api(call.i).serialized_fmu_state_size)(
            call.c,
            p,
            if null_size { null_mut() } else { &mut size },
        )
    }

    /// fmi2SerializeFMUstate into a buffer too short, empty, longer or
    /// exact; the bytes written join the blobs deserialization picks from.
    unsafe fn serialize(&mut self, call: &mut Call) -> c_int {
        let c = call.c;
        let api = self.api(call.i);
        let (p, k) = self.some_state(call.i, &mut call.exp);
        let mut size = 0usize;
        let s0 = if call.wrong_handle {
            ERROR
        } else {
            (api.serialized_fmu_state_size)(c, p, &mut size)
        };
        if s0 > WARNING {
            return (api.serialize_fmu_state)(c, p, null_mut(), 0);
        }
        let r = self.rng.below(10);
        let (len, buf_len) = match r {
            0 => (size - 1, size),
            1 => (0, 0),
            2 => (size + 100_000, size + 100_000),
            _ => (size, size),
        };
        if len < size {
            call.exp.must_fail = true;
        }
        let mut buf = vec![0u8; buf_len];
        let s = (api.serialize_fmu_state)(c, p, buf.as_mut_ptr() as *mut Fmi2Byte, len);
        if s <= WARNING {
            let k = k.expect("pool state");
            let sv = &self.pool[k];
            buf.truncate(size);
            self.blobs.push(Blob {
                bytes: buf,
                model: sv.model,
                st: sv.st,
                time: sv.time,
                stop: sv.stop,
            });
            if self.blobs.len() > 8 {
                self.blobs.remove(0);
            }
        }
        s
    }

    /// The derivative functions: a Co-Simulation FMU without
    /// canGetDirectionalDerivative / canInterpolateInputs /
    /// maxOutputDerivativeOrder must refuse them all.
    unsafe fn derivatives(&mut self, f: F, call: &mut Call) -> c_int {
        let (api, c) = (self.api(call.i), call.c);
        call.exp.must_fail = true;
        match f {
            F::GetDirectionalDerivative => {
                let vr = [0u32; 2];
                let dv = [1.0; 2];
                let mut out = [0.0; 2];
                if self.rng.chance(0.5) {
                    (api.get_directional_derivative)(
                        c,
                        vr.as_ptr(),
                        2,
                        vr.as_ptr(),
                        2,
                        dv.as_ptr(),
                        out.as_mut_ptr(),
                    )
                } else {
                    (api.get_directional_derivative)(
                        c,
                        null(),
                        1_000_000,
                        null(),
                        7,
                        null(),
                        null_mut(),
                    )
                }
            }
            F::SetRealInputDerivatives => {
                let order = [1];
                let v = [f64::NAN];
                (api.set_real_input_derivatives)(c, [0u32].as_ptr(), 1, order.as_ptr(), v.as_ptr())
            }
            F::GetRealOutputDerivatives => {
                (api.get_real_output_derivatives)(c, null(), 5, null(), null_mut())
            }
            _ => unreachable!("{f:?} is not a derivative function"),
        }
    }

    /// fmi2DoStep at the instance's time or elsewhere, with zero, negative,
    /// NaN, tiny, huge and ordinary step sizes; the mirror follows the time
    /// (to the last successful time on fmi2Discard). None: a legal step so
    /// long that it is skipped.
    unsafe fn do_step(&mut self, call: &mut Call) -> Option<c_int> {
        let (i, c) = (call.i, call.c);
        let api = self.api(i);
        let l = &self.live[i];
        let hstep = self.models[call.m].step;
        let now = l.time;
        let r = self.rng.below(40);
        let (t, h) = match r {
            0 => (now, 0.0),
            1 => (now, -hstep),
            2 => (now, f64::NAN),
            3 => (now, f64::INFINITY),
            4 => (f64::NAN, hstep),
            5 => (now + 0.5 * hstep + 1.0, hstep),
            6 => (now - hstep - 1.0, hstep),
            7 => (now, 1e-300),
            8 => (now, *self.rng.pick(&[1e300, 1.7e308, 1e30])),
            9 => (now, 1.0 + 5.0 * self.rng.unit()),
            _ => (now, hstep * (0.25 + 2.0 * self.rng.unit())),
        };
        let end = t + h;
        let mut bad = !(t.is_finite() && h.is_finite() && h > 0.0)
            || (t - now).abs() > 1e-6 * now.abs().max(1.0);
        bad |= !end.is_finite();
        if let Some(stop) = l.stop {
            if end > stop + 1e-6 * stop.abs().max(1.0) {
                bad = true;
            }
        }
        // An unbounded huge step without a stop time would keep the
        // plant integrating for its whole internal step budget:
        // legal but slow, skipped (a stop time bounds it).
        if !bad && h > 20.0 {
            return None;
        }
        call.exp.must_fail |= bad;
        call.what = format!("(t={t}, h={h}) at {now}");
        let s = (api.do_step)(c, t, h, self.rng.below(2) as c_int);
        if !call.wrong_handle && allowed(F::DoStep, self.live[i].st) {
            match s {
                OK | WARNING => self.live[i].time = end,
                DISCARD => {
                    let mut lt = f64::NAN;
                    assert_eq!(
                        (api.get_real_status)(c, FMI2_LAST_SUCCESSFUL_TIME, &mut lt),
                        OK
                    );
                    assert!(
                        lt.is_finite() && lt >= now && lt <= end,
                        "{}",
                        self.ctx(&format!("last successful time {lt}"))
                    );
                    self.live[i].time = lt;
                }
                _ => {}
            }
        }
        Some(s)
    }

    /// The fmi2Get*Status functions: only fmi2LastSuccessfulTime (Real) and
    /// fmi2Terminated (Boolean) exist for a synchronous FMU; the Boolean must
    /// match the mirrored state.
    unsafe fn status(&mut self, f: F, call: &mut Call) -> c_int {
        let (api, c) = (self.api(call.i), call.c);
        match f {
            F::GetStatus => {
                call.exp.must_fail = true;
                let mut v = 0;
                (api.get_status)(c, *self.rng.pick(&[0, 1, 2, 3, 99, -1]), &mut v)
            }
            F::GetIntegerStatus => {
                call.exp.must_fail = true;
                let mut v = 0;
                (api.get_integer_status)(c, *self.rng.pick(&[0, 1, 2, 3, 99]), &mut v)
            }
            F::GetStringStatus => {
                call.exp.must_fail = true;
                let mut v = null();
                (api.get_string_status)(c, *self.rng.pick(&[0, 1, 2, 3, 99]), &mut v)
            }
            F::GetRealStatus => self.real_status(call),
            F::GetBooleanStatus => self.boolean_status(call),
            _ => unreachable!("{f:?} is not a status function"),
        }
    }

    unsafe fn real_status(&mut self, call: &mut Call) -> c_int {
        let kind = *self.rng.pick(&[2, 2, 2, 0, 1, 3, 77]);
        let null_out = self.rng.chance(0.1);
        call.exp.must_fail |= kind != FMI2_LAST_SUCCESSFUL_TIME || null_out;
        let mut v = f64::NAN;
        let s = (self.api(call.i).get_real_status)(
            call.c,
            kind,
            if null_out { null_mut() } else { &mut v },
        );
        if s <= WARNING {
            assert!(
                v.is_finite(),
                "{}",
                self.ctx("last successful time not finite")
            );
        }
        s
    }

    unsafe fn boolean_status(&mut self, call: &mut Call) -> c_int {
        let kind = *self.rng.pick(&[3, 3, 3, 0, 1, 2, -7]);
        let null_out = self.rng.chance(0.1);
        call.exp.must_fail |= kind != FMI2_TERMINATED || null_out;
        let mut v = -1;
        let s = (self.api(call.i).get_boolean_status)(
            call.c,
            kind,
            if null_out { null_mut() } else { &mut v },
        );
        if s <= WARNING {
            let st = self.live[call.i].st;
            assert!(v == 0 || v == 1);
            assert_eq!(
                v == 1,
                st == StepFailed || (v == 1 && st == Terminated),
                "{}",
                self.ctx("fmi2Terminated does not match the state")
            );
        }
        s
    }

    /// A state argument: from the pool (maybe of another model), NULL or fake.
    fn some_state(&mut self, i: usize, exp: &mut Expect) -> (Fmi2FmuState, Option<usize>) {
        let r = self.rng.below(20);
        if r == 0 {
            exp.must_fail = true;
            return (null_mut(), None);
        }
        if r == 1 {
            exp.must_fail = true;
            self.fig.fake_handles += 1;
            let k = self.rng.below(self.fakes.len());
            return (self.fakes[k].as_mut_ptr() as Fmi2FmuState, None);
        }
        if r == 2 {
            // an instance is not a state
            exp.must_fail = true;
            self.fig.fake_handles += 1;
            let k = self.rng.below(self.live.len());
            return (self.live[k].c as Fmi2FmuState, None);
        }
        let lib = self.live[i].lib;
        let m = self.live[i].model;
        let same: Vec<usize> = (0..self.pool.len())
            .filter(|&k| self.pool[k].lib == lib)
            .collect();
        if same.is_empty() {
            exp.must_fail = true;
            return (null_mut(), None);
        }
        let k = *self.rng.pick(&same);
        if self.pool[k].model != m {
            exp.must_fail = true;
            self.fig.foreign_states += 1;
        }
        (self.pool[k].ptr, Some(k))
    }

    /// fmi2DeSerializeFMUstate of bytes serialized before (intact,
    /// truncated, with a flipped bit, extended), of another model, or of
    /// bytes that are no state at all.
    unsafe fn deserialize(&mut self, call: &mut Call) -> c_int {
        let (i, c) = (call.i, call.c);
        let api = self.api(i);
        let m = self.live[i].model;
        let (bytes, origin) = self.state_bytes(m, &mut call.exp);
        call.what = format!("({} bytes)", bytes.len());
        let mut p: Fmi2FmuState = null_mut();
        let s = if self.rng.chance(0.03) {
            call.exp.must_fail = true;
            (api.deserialize_fmu_state)(c, null(), 1 << 40, &mut p)
        } else {
            (api.deserialize_fmu_state)(c, bytes.as_ptr() as *const Fmi2Byte, bytes.len(), &mut p)
        };
        if s <= WARNING && !p.is_null() && c == self.live[i].c {
            self.track_deserialized(i, p, origin);
        } else {
            assert!(
                p.is_null(),
                "{}",
                self.ctx("failed deserialization returned a state")
            );
        }
        s
    }

    /// Bytes to deserialize into model `m`, and the blob they are an intact
    /// copy of (None when they must be refused).
    fn state_bytes(&mut self, m: usize, exp: &mut Expect) -> (Vec<u8>, Option<usize>) {
        let r = self.rng.below(12);
        let own: Vec<usize> = (0..self.blobs.len())
            .filter(|&k| self.blobs[k].model == m)
            .collect();
        if own.is_empty() || r >= 9 {
            exp.must_fail = true;
            self.fig.bad_bytes += 1;
            (self.not_a_state(m), None)
        } else {
            self.own_blob(&own, r, exp)
        }
    }

    /// Bytes that are not a serialized state of model `m`: empty, random,
    /// another model's, zeros, or framed with a valid header and checksum
    /// around a huge length prefix the decoder must not believe.
    fn not_a_state(&mut self, m: usize) -> Vec<u8> {
        match self.rng.below(5) {
            0 => Vec::new(),
            1 => (0..self.rng.below(4096))
                .map(|_| self.rng.next() as u8)
                .collect(),
            2 if self.blobs.iter().any(|b| b.model != m) => {
                let other: Vec<usize> = (0..self.blobs.len())
                    .filter(|&k| self.blobs[k].model != m)
                    .collect();
                self.blobs[*self.rng.pick(&other)].bytes.clone()
            }
            3 => {
                let len: u64 = *self.rng.pick(&[u64::MAX, 1 << 40, 1 << 33, 1 << 20]);
                let mut payload = len.to_le_bytes().to_vec();
                payload.extend_from_slice(&[b'{'; 56]);
                frame(&payload)
            }
            _ => vec![0u8; 1 + self.rng.below(200)],
        }
    }

    /// One of the model's own blobs, intact or (r = 0, 1, 2) truncated, with
    /// one bit flipped, or extended.
    fn own_blob(&mut self, own: &[usize], r: usize, exp: &mut Expect) -> (Vec<u8>, Option<usize>) {
        let k = *self.rng.pick(own);
        let mut b = self.blobs[k].bytes.clone();
        match r {
            0 => {
                // truncated
                exp.must_fail = true;
                self.fig.bad_bytes += 1;
                b.truncate(self.rng.below(b.len()));
            }
            1 => {
                // one bit flipped anywhere
                exp.must_fail = true;
                self.fig.bad_bytes += 1;
                let at = self.rng.below(b.len());
                b[at] ^= 1 << self.rng.below(8);
            }
            2 => {
                exp.must_fail = true;
                self.fig.bad_bytes += 1;
                b.extend_from_slice(&[0, 1, 2]);
            }
            _ => {}
        }
        (b, (!exp.must_fail).then_some(k))
    }

    /// A state the library accepted joins the pool with the situation of
    /// the blob it came from.
    fn track_deserialized(&mut self, i: usize, p: Fmi2FmuState, origin: Option<usize>) {
        let (lib, model) = (self.live[i].lib, self.live[i].model);
        let saved = match origin {
            Some(k) => {
                let b = &self.blobs[k];
                Saved {
                    ptr: p,
                    lib,
                    model,
                    st: b.st,
                    time: b.time,
                    stop: b.stop,
                }
            }
            // accepted bytes that are not a state: still tracked so that it
            // is freed, and the check reports the failure
            None => Saved {
                ptr: p,
                lib,
                model,
                st: Error,
                time: 0.0,
                stop: None,
            },
        };
        self.pool.push(saved);
    }

    /// fmi2Instantiate with drawn arguments: a legal call must give an
    /// instance, an illegal one NULL with a logged reason.
    fn random_instantiate(&mut self, lib: usize) {
        let sink = Box::<LogSink>::default();
        let mut cb = callbacks(&sink);
        let call = self.draw_instantiation(lib);
        if call.nulls == 4 {
            cb.logger = None;
        }
        let e0 = sink.errors();
        let c = self.instantiate_with(lib, &call, &cb);
        self.fig.calls += 1;
        *self.fig.by_function.entry(F::Instantiate).or_default() += 1;
        if call.must_fail {
            self.check_refused_instantiation(c, &call, &sink, e0);
        } else {
            self.adopt_instance(c, lib, &call, sink);
        }
    }

    /// Draws the arguments of one fmi2Instantiate (case `r` picks what is
    /// wrong, `nulls` which pointer is NULL or whether the logger is absent).
    fn draw_instantiation(&mut self, lib: usize) -> Instantiation {
        let r = self.rng.below(12);
        let model = *self.rng.pick(&self.libs[lib].models);
        let mut must_fail = false;
        let guid = self.draw_guid(lib, model, r, &mut must_fail);
        let fmu_type = if r == 2 {
            must_fail = true;
            *self.rng.pick(&[0, 2, -1, 1000])
        } else {
            FMI2_CO_SIMULATION
        };
        let res = self.draw_resource_uri(model, r, &mut must_fail);
        let nulls = self.rng.below(16);
        if nulls <= 3 {
            must_fail = true;
        }
        Instantiation {
            model,
            r,
            guid,
            fmu_type,
            res,
            nulls,
            must_fail,
        }
    }

    /// The model's GUID, or (r = 0, 1) a zero GUID or another library's.
    fn draw_guid(&mut self, lib: usize, model: usize, r: usize, must_fail: &mut bool) -> CString {
        let foreign: Vec<usize> = (0..self.models.len())
            .filter(|k| !self.libs[lib].models.contains(k))
            .collect();
        match r {
            0 => {
                *must_fail = true;
                CString::new("{00000000-0000-0000-0000-000000000000}").unwrap()
            }
            1 if !foreign.is_empty() => {
                *must_fail = true;
                self.models[*self.rng.pick(&foreign)].guid.clone()
            }
            _ => self.models[model].guid.clone(),
        }
    }

    /// The model's resource URI, or (r = 3, 4, 5) one that is not a usable
    /// file URI.
    fn draw_resource_uri(&self, model: usize, r: usize, must_fail: &mut bool) -> CString {
        let bad = match r {
            3 => "http://example.org/resources",
            4 => "file:relative/path",
            5 => "file:///bad%zz",
            _ => return self.models[model].res.clone(),
        };
        *must_fail = true;
        CString::new(bad).unwrap()
    }

    /// The C call itself; the visibility and logging flags are drawn here,
    /// after the other arguments.
    fn instantiate_with(
        &mut self,
        lib: usize,
        call: &Instantiation,
        cb: &Fmi2CallbackFunctions,
    ) -> Fmi2Component {
        let name = CString::new("inst %s %n").unwrap();
        let nulls = call.nulls;
        unsafe {
            (self.libs[lib].api.instantiate)(
                if nulls == 0 { null() } else { name.as_ptr() },
                call.fmu_type,
                if nulls == 1 {
                    null()
                } else {
                    call.guid.as_ptr()
                },
                if nulls == 2 {
                    null()
                } else {
                    call.res.as_ptr()
                },
                if nulls == 3 { null() } else { cb },
                self.rng.below(2) as c_int,
                *self.rng.pick(&[0, 1, 3]),
            )
        }
    }

    /// An illegal instantiation gives NULL, and a reason when there is a
    /// logger to give it to.
    fn check_refused_instantiation(
        &mut self,
        c: Fmi2Component,
        call: &Instantiation,
        sink: &LogSink,
        e0: usize,
    ) {
        let (r, nulls) = (call.r, call.nulls);
        self.fig.illegal_args += 1;
        assert!(
            c.is_null(),
            "{}",
            self.ctx(&format!(
                "illegal instantiation accepted (case {r}, nulls {nulls})"
            ))
        );
        if nulls != 3 && nulls != 4 {
            assert!(
                sink.errors() > e0,
                "{}",
                self.ctx("refused instantiation without a logged reason")
            );
            self.fig.errors_logged += 1;
        }
    }

    /// A legal instantiation gives an instance, which joins the live ones
    /// (at most four: a full set first loses a random one).
    fn adopt_instance(
        &mut self,
        c: Fmi2Component,
        lib: usize,
        call: &Instantiation,
        sink: Box<LogSink>,
    ) {
        let m = &self.models[call.model];
        assert!(
            !c.is_null(),
            "{}",
            self.ctx(&format!(
                "legal instantiation of {} refused: {}",
                m.id,
                sink.last_error()
            ))
        );
        if self.live.len() >= 4 {
            let k = self.rng.below(self.live.len());
            self.free_instance(k);
        }
        self.live.push(Live {
            c,
            lib,
            model: call.model,
            sink,
            has_logger: call.nulls != 4,
            st: Instantiated,
            time: m.md.default_experiment.start_time,
            stop: None,
        });
    }

    /// Free an instance; keep at least one instance per library alive (the
    /// pool's states of that library are freed through it at the end).
    fn free_instance(&mut self, k: usize) {
        let lib = self.live[k].lib;
        if !self
            .live
            .iter()
            .enumerate()
            .any(|(j, l)| j != k && l.lib == lib)
        {
            let model = *self.rng.pick(&self.libs[lib].models);
            self.new_instance(lib, model, false);
        }
        let l = self.live.swap_remove(k);
        unsafe { (self.libs[l.lib].api.free_instance)(l.c) };
        self.fig.calls += 1;
        *self.fig.by_function.entry(F::FreeInstance).or_default() += 1;
    }

    fn finish(&mut self) {
        for s in std::mem::take(&mut self.pool) {
            let l = self
                .live
                .iter()
                .find(|l| l.lib == s.lib)
                .expect("an instance of the library");
            let mut p = s.ptr;
            let st = unsafe { (self.libs[l.lib].api.free_fmu_state)(l.c, &mut p) };
            assert_eq!(st, OK, "{}", self.ctx("freeing a pool state"));
        }
        for l in std::mem::take(&mut self.live) {
            unsafe { (self.libs[l.lib].api.free_instance)(l.c) };
        }
        unsafe {
            // NULL and fake handles: ignored
            (self.libs[0].api.free_instance)(null_mut());
            for f in &mut self.fakes {
                (self.libs[0].api.free_instance)(f.as_mut_ptr() as Fmi2Component);
            }
        }
    }
}

/// An environment variable as a number, else `default`.
pub fn env_usize(name: &str, default: usize) -> usize {
    std::env::var(name)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// One sequence: its own PRNG seeded by `id`, one library, a few
/// instances, then random calls; its draws join the digest.
pub fn run_sequence(id: u64, libs: &[Lib], models: &[Model], fig: &mut Figures) {
    let mut rng = Rng::new(id);
    let lib = rng.below(libs.len());
    let calls = 20 + rng.below(300);
    let fakes = vec![
        [0u64; 16],
        std::array::from_fn(|_| rng.next()),
        [u64::MAX; 16],
    ];
    let mut fz = Fuzz {
        rng,
        libs,
        models,
        live: Vec::new(),
        pool: Vec::new(),
        blobs: Vec::new(),
        fig,
        seq: id,
        fakes,
    };
    let n0 = 1 + fz.rng.below(3);
    for _ in 0..n0 {
        let model = *fz.rng.pick(&libs[lib].models);
        let logging = fz.rng.chance(0.2);
        fz.new_instance(lib, model, logging);
    }
    for _ in 0..calls {
        fz.one_call();
    }
    fz.finish();
    fz.fig.draws += fz.rng.draws;
    fz.fig.draw_digest = mix(fz.fig.draw_digest, fz.rng.digest);
}

/// The figures of a run, ending with the digest line that two versions of
/// the harness must print identically.
pub fn print_figures(fig: &Figures, secs: f64, seed: u64) {
    let st = &fig.statuses;
    println!(
        "fuzz: {} sequences, {} calls in {secs:.1} s (seed {seed}); statuses OK {} Warning {} Discard {} Error {} Fatal {}",
        fig.sequences, fig.calls, st[0], st[1], st[2], st[3], st[4]
    );
    println!(
        "fuzz: {} calls illegal in their state, {} with illegal arguments, {} on NULL and {} on fake handles, \
         {} foreign-model states, {} non-state byte strings: all refused; {} errors with a logged reason; \
         {} refusals checked to leave every Real and the time unchanged",
        fig.illegal_in_state, fig.illegal_args, fig.null_handles, fig.fake_handles, fig.foreign_states, fig.bad_bytes, fig.errors_logged,
        fig.unchanged_checked
    );
    println!(
        "fuzz: slowest call {:.3} s, argument generation included ({})",
        fig.slowest.as_secs_f64(),
        fig.slowest_call
    );
    println!("fuzz: calls per function {:?}", fig.by_function);
    println!(
        "fuzz: digest of the sequences: {} random draws, draws {:016x}, statuses {:016x}",
        fig.draws, fig.draw_digest, fig.status_digest
    );
}

/// The id of sequence `seq` of a run with `seed`.
pub fn sequence_id(seed: u64, seq: u64) -> u64 {
    seed.wrapping_mul(1_000_003).wrapping_add(seq)
}

/// The CI run's digest, and the GUIDs of the packed models it drew from, as
/// the golden file holds them; `command` is the test's (said in the
/// header).
fn digest_record(fig: &Figures, fmus: &[Unpacked], command: &str) -> String {
    let mut s = format!(
        "# The digest of `{command}` (seed 1, 240 sequences):\n\
         # the number of random draws, the FNV-1a hash of every sequence's draws, and\n\
         # the hash of the (function, status) of every checked call. It changes when\n\
         # the harness makes other calls, when the FMUs answer a call with another\n\
         # status, or when the packed models change (their variables are drawn).\n\
         # A change on purpose: UPDATE_FUZZ_DIGEST=1 {command}\n",
    );
    s += &format!(
        "digest: {} random draws, draws {:016x}, statuses {:016x}\n",
        fig.draws, fig.draw_digest, fig.status_digest
    );
    for u in fmus {
        s += &format!("model: {} {}\n", u.identifier, u.guid);
    }
    s
}

/// Compare the CI run's digest with the golden file `path` (or rewrite it
/// with UPDATE_FUZZ_DIGEST=1); the message says whether the models changed.
pub fn check_golden_digest(fig: &Figures, fmus: &[Unpacked], path: &Path, command: &str) {
    let now = digest_record(fig, fmus, command);
    if std::env::var_os("UPDATE_FUZZ_DIGEST").is_some() {
        std::fs::write(path, &now).expect("golden digest written");
    }
    let golden = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{}: {e} (UPDATE_FUZZ_DIGEST=1 writes it)", path.display()));
    if golden == now {
        return;
    }
    let lines = |s: &str, key: &str| -> Vec<String> {
        s.lines()
            .filter(|l| l.starts_with(key))
            .map(str::to_string)
            .collect()
    };
    let why = if lines(&golden, "model:") != lines(&now, "model:") {
        "the packed models changed (another GUID): if the harness did not change, \
         regenerate the golden digest"
    } else {
        "the models are the ones it was made with: the harness makes other calls, or \
         the FMUs answer with other statuses"
    };
    panic!(
        "fuzz digest differs from {}: {why} (UPDATE_FUZZ_DIGEST=1 {command})\n\
         golden:\n{}\nnow:\n{}",
        path.display(),
        lines(&golden, "").join("\n"),
        lines(&now, "").join("\n")
    );
}

/// One library per unpacked FMU, each instantiating its own model only.
pub fn libraries(fmus: &[Unpacked]) -> Vec<Lib> {
    fmus.iter()
        .enumerate()
        .map(|(k, u)| Lib {
            api: unsafe { load(&u.so) },
            models: vec![k],
        })
        .collect()
}

/// The fuzzer's run over `fmus` (`models` made from them, `libs` loading
/// them): FMI_FUZZ_SEQUENCES sequences (default 240) of the seed
/// FMI_FUZZ_SEED (default 1), or only FMI_FUZZ_ONLY; every function must
/// have been called, and the default run's digest must be the golden file's
/// (`golden`, written by `command` with UPDATE_FUZZ_DIGEST=1).
pub fn fuzz(fmus: &[Unpacked], models: &[Model], libs: &[Lib], golden: &Path, command: &str) {
    let sequences = env_usize("FMI_FUZZ_SEQUENCES", 240);
    let seed = env_usize("FMI_FUZZ_SEED", 1) as u64;
    let only = std::env::var("FMI_FUZZ_ONLY")
        .ok()
        .and_then(|s| s.parse::<u64>().ok());
    let mut fig = Figures::default();
    let started = Instant::now();
    for seq in 0..sequences as u64 {
        let id = sequence_id(seed, seq);
        if only.is_some_and(|o| o != id) {
            continue;
        }
        run_sequence(id, libs, models, &mut fig);
        fig.sequences += 1;
        if fig.sequences % 500 == 0 {
            eprintln!(
                "fuzz: {} sequences, {} calls, {:.0} s",
                fig.sequences,
                fig.calls,
                started.elapsed().as_secs_f64()
            );
        }
    }
    print_figures(&fig, started.elapsed().as_secs_f64(), seed);
    for f in ALL {
        assert!(
            only.is_some() || fig.by_function.get(&f).copied().unwrap_or(0) > 0,
            "{f:?} was never called"
        );
    }
    if (seed, sequences, only) == (1, 240, None) {
        check_golden_digest(&fig, fmus, golden, command);
    }
}

/// Re-run the sequences `regressions` (id, status digest, what it found)
/// that long runs found failing: each must still make the calls that found
/// its fault (the same digest of statuses); when the harness or the models
/// change, it must be replaced by an explicit replay of its calls
/// (FMI_FUZZ_ONLY=<id> FMI_FUZZ_TRACE=1 prints them).
pub fn regressions(libs: &[Lib], models: &[Model], regressions: &[(u64, u64, &str)]) {
    for &(id, digest, what) in regressions {
        let mut fig = Figures::default();
        run_sequence(id, libs, models, &mut fig);
        println!(
            "fuzz regression {id}: {} calls, statuses {:016x} ({what})",
            fig.calls, fig.status_digest
        );
        assert_eq!(
            fig.status_digest, digest,
            "sequence {id} ({what}) no longer makes the calls that found it: replace it \
             by an explicit replay (FMI_FUZZ_ONLY={id} FMI_FUZZ_TRACE=1 prints the calls)"
        );
    }
}
