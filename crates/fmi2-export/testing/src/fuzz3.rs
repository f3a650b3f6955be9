//! Call-sequence fuzzing of every FMI 3.0 FMU through its C ABI, with a
//! deterministic PRNG: random sequences of fmi3 calls in random states with
//! random arguments (NULL arrays, wrong nValues, unknown value references,
//! the independent variable, NaN, non-finite and reversed step sizes,
//! foreign and stale FMU states).
//!
//! The oracle is independent of the layer's code: the Co-Simulation state
//! machine of the FMI 3.0 standard (section 2.3, without Event Mode) is
//! written out below, as the set of states the instance may be in (a call
//! that fails with fmi3Error may have been refused, leaving the state as it
//! was, or have failed, leaving the instance in an error state; the oracle
//! keeps both until a later call tells them apart). Checked on every call:
//! - the status is one the standard allows (fmi3Discard only from
//!   fmi3DoStep, never fmi3Fatal: no model here fails fatally);
//! - a call the state machine forbids in every possible state, and a call
//!   with an argument wrong by the standard alone, returns fmi3Error;
//! - every fmi3Error comes with a logged reason (logStatusError enabled);
//! - every Float64 read is finite.
//!
//! The engine and its oracle, for any set of unpacked FMI 3.0 FMUs: a test
//! makes the [`Model`]s and calls [`fuzz`]. Short deterministic form in
//! `cargo test`; FMI3_FUZZ_SEQUENCES (default 120) and FMI3_FUZZ_SEED
//! (default 1) for longer runs.

use crate::fmi3::{log_message, Api, Sink, Unpacked3};
use fmi2_export::description::xml3::{value_reference, TIME_VALUE_REFERENCE};
use fmi2_export::description::VarType;
use fmi2_export::fmi3::types::*;
use std::ffi::{c_void, CString};
use std::path::PathBuf;
use std::ptr::{null, null_mut};

use crate::fmi3::{DISCARD, ERROR, OK, WARNING};

/// splitmix64.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn chance(&mut self, percent: u64) -> bool {
        self.next() % 100 < percent
    }
}

/// The standard's states (Co-Simulation, hasEventMode = false), plus the
/// state after a failed computation (only Reset, Free, Get and the FMU
/// state functions are of use there) and Step Mode after a discarded step.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum St {
    Instantiated,
    Initialization,
    Step,
    Discarded,
    Terminated,
    Failed,
}

const ALL_STATES: [St; 6] = [
    St::Instantiated,
    St::Initialization,
    St::Step,
    St::Discarded,
    St::Terminated,
    St::Failed,
];

/// A set of states.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
struct States(u8);

impl States {
    fn one(s: St) -> States {
        States(1 << s as u8)
    }
    fn has(self, s: St) -> bool {
        self.0 & (1 << s as u8) != 0
    }
    fn iter(self) -> impl Iterator<Item = St> {
        ALL_STATES.into_iter().filter(move |s| self.has(*s))
    }
    fn with(self, s: St) -> States {
        States(self.0 | (1 << s as u8))
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum F {
    EnterInit,
    ExitInit,
    DoStep,
    Terminate,
    Reset,
    GetFloat64,
    SetFloat64,
    GetInt32,
    SetInt32,
    GetBoolean,
    SetBoolean,
    GetState,
    SetState,
    Serialize,
}

const FUNCTIONS: [F; 14] = [
    F::EnterInit,
    F::ExitInit,
    F::DoStep,
    F::Terminate,
    F::Reset,
    F::GetFloat64,
    F::SetFloat64,
    F::GetInt32,
    F::SetInt32,
    F::GetBoolean,
    F::SetBoolean,
    F::GetState,
    F::SetState,
    F::Serialize,
];

/// The standard's table: may `f` be called in `s` at all (`None`: the
/// standard leaves it to the FMU, e.g. reading values after an error)?
fn legal(f: F, s: St) -> Option<bool> {
    use St::*;
    Some(match f {
        F::EnterInit => s == Instantiated,
        F::ExitInit => s == Initialization,
        F::DoStep => match s {
            Step => true,
            Discarded => return None,
            _ => false,
        },
        F::Terminate => matches!(s, Step | Discarded),
        F::Reset => true,
        F::GetFloat64 | F::GetInt32 | F::GetBoolean => match s {
            Instantiated => false,
            Failed => return None,
            _ => true,
        },
        F::SetFloat64 | F::SetInt32 | F::SetBoolean => match s {
            Terminated => false,
            Failed | Discarded => return None,
            _ => true,
        },
        F::GetState | F::SetState | F::Serialize => return None,
    })
}

/// The state after `f` succeeded in `s`.
fn after(f: F, s: St, status: Fmi3Status) -> St {
    match (f, status) {
        (F::EnterInit, _) => St::Initialization,
        (F::ExitInit, _) => St::Step,
        (F::DoStep, DISCARD) => St::Discarded,
        (F::Terminate, _) => St::Terminated,
        (F::Reset, _) => St::Instantiated,
        _ => s,
    }
}

/// A call that may fail as a computation (not only be refused).
fn computes(f: F) -> bool {
    matches!(
        f,
        F::ExitInit | F::DoStep | F::GetFloat64 | F::GetInt32 | F::GetBoolean
    )
}

/// One model: its unpacked library and variables by type (3.0 references).
pub struct Model {
    id: &'static str,
    so: PathBuf,
    dir: PathBuf,
    token: String,
    refs: [Vec<u32>; 3],
    step: f64,
}

impl Model {
    /// The fuzzer's view of an unpacked FMI 3.0 FMU.
    pub fn new(u: &Unpacked3) -> Model {
        let e3 = u.entry;
        let of = |t| {
            e3.description
                .variables_of(t)
                .map(|v| value_reference(t, v.value_reference))
                .collect()
        };
        Model {
            id: e3.identifier,
            so: u.so.clone(),
            dir: u.dir.clone(),
            token: e3.instantiation_token.clone(),
            refs: [
                of(VarType::Real),
                of(VarType::Integer),
                of(VarType::Boolean),
            ],
            step: e3.description.default_experiment.step_size,
        }
    }
}

struct Fuzz<'a> {
    api: Api,
    m: &'a Model,
    c: Fmi3Instance,
    sink: Box<Sink>,
    states: States,
    time: f64,
    saved: Vec<(Fmi3FmuState, States)>,
    calls: usize,
}

impl Fuzz<'_> {
    /// A value reference of type slot `t`: mostly a real one, sometimes one
    /// of another type, an unknown one or the independent variable.
    fn reference(&self, r: &mut Rng, t: usize) -> (u32, bool) {
        let refs = &self.m.refs[t];
        match r.below(10) {
            0 => (999_999, false),
            1 => (TIME_VALUE_REFERENCE, t == 0),
            2 => {
                let other = &self.m.refs[(t + 1) % 3];
                (other.first().copied().unwrap_or(999_998), false)
            }
            _ if !refs.is_empty() => (refs[r.below(refs.len())], true),
            _ => (999_997, false),
        }
    }

    /// Call `f` with random arguments; `Some(false)` when the arguments
    /// alone make the call wrong by the standard.
    fn call(&mut self, r: &mut Rng, f: F) -> (Fmi3Status, bool) {
        let a = self.api;
        let c = self.c;
        let null_array = r.chance(5);
        let wrong_count = r.chance(5);
        unsafe {
            match f {
                F::EnterInit => {
                    let start = if r.chance(5) { f64::NAN } else { 0.0 };
                    let s = (a.enter_init)(c, 0, 0.0, start, 0, 0.0);
                    if s == OK {
                        self.time = 0.0;
                    }
                    (s, start.is_finite())
                }
                F::ExitInit => ((a.exit_init)(c), true),
                F::DoStep => {
                    let h = match r.below(12) {
                        0 => -self.m.step,
                        1 => f64::INFINITY,
                        2 => 0.0,
                        _ => self.m.step,
                    };
                    let t = if r.chance(5) {
                        self.time + 0.5
                    } else {
                        self.time
                    };
                    let args_ok = h > 0.0 && h.is_finite() && t == self.time;
                    let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
                    let s = (a.do_step)(c, t, h, 1, &mut ev, &mut term, &mut early, &mut last);
                    if s == OK || s == WARNING {
                        self.time = last;
                    }
                    (s, args_ok)
                }
                F::Terminate => ((a.terminate)(c), true),
                F::Reset => {
                    let s = (a.reset)(c);
                    if s == OK {
                        self.time = 0.0;
                    }
                    (s, true)
                }
                F::GetFloat64 | F::GetInt32 | F::GetBoolean => {
                    let slot = match f {
                        F::GetFloat64 => 0,
                        F::GetInt32 => 1,
                        _ => 2,
                    };
                    let n = 1 + r.below(3);
                    let picks: Vec<(u32, bool)> = (0..n).map(|_| self.reference(r, slot)).collect();
                    let vr: Vec<u32> = picks.iter().map(|p| p.0).collect();
                    let ok_args = picks.iter().all(|p| p.1) && !null_array && !wrong_count;
                    let vrp = if null_array { null() } else { vr.as_ptr() };
                    let nv = if wrong_count { n + 1 } else { n };
                    let s = match slot {
                        0 => {
                            let mut v = vec![0.0; n + 1];
                            let s = (a.get_float64)(c, vrp, n, v.as_mut_ptr(), nv);
                            if s == OK {
                                assert!(
                                    v[..n].iter().all(|x| x.is_finite()),
                                    "{}: read {v:?}",
                                    self.m.id
                                );
                            }
                            s
                        }
                        1 => {
                            let mut v = vec![0i32; n + 1];
                            (a.get_int32)(c, vrp, n, v.as_mut_ptr(), nv)
                        }
                        _ => {
                            let mut v = vec![0u8; n + 1];
                            let s = (a.get_boolean)(c, vrp, n, v.as_mut_ptr(), nv);
                            if s == OK {
                                assert!(v[..n].iter().all(|&b| b <= 1), "bools {v:?}");
                            }
                            s
                        }
                    };
                    (s, ok_args)
                }
                F::SetFloat64 | F::SetInt32 | F::SetBoolean => {
                    let slot = match f {
                        F::SetFloat64 => 0,
                        F::SetInt32 => 1,
                        _ => 2,
                    };
                    let (vr, known) = self.reference(r, slot);
                    let refs = [vr];
                    let vrp = if null_array { null() } else { refs.as_ptr() };
                    let nv = if wrong_count { 2 } else { 1 };
                    let s = match slot {
                        0 => {
                            let x = match r.below(8) {
                                0 => f64::NAN,
                                1 => f64::NEG_INFINITY,
                                _ => r.below(100) as f64 * 0.01,
                            };
                            let v = [x, x];
                            (a.set_float64)(c, vrp, 1, v.as_ptr(), nv)
                        }
                        1 => (a.set_int32)(c, vrp, 1, [r.below(3) as i32; 2].as_ptr(), nv),
                        _ => (a.set_boolean)(c, vrp, 1, [r.below(256) as u8; 2].as_ptr(), nv),
                    };
                    // A set may be refused by the variable's own rules
                    // (causality, range): that is not an argument error
                    // the standard alone decides, except the ones below.
                    let wrong = !known || vr == TIME_VALUE_REFERENCE || null_array || wrong_count;
                    (s, !wrong)
                }
                F::GetState => {
                    let mut st: Fmi3FmuState = null_mut();
                    let s = (a.get_state)(c, &mut st);
                    if s == OK {
                        self.saved.push((st, self.states));
                    }
                    (s, true)
                }
                F::SetState => {
                    if self.saved.is_empty() || r.chance(10) {
                        let mut junk = [0u64; 8];
                        let s = (a.set_state)(c, junk.as_mut_ptr() as Fmi3FmuState);
                        return (s, false);
                    }
                    let (st, states) = self.saved[r.below(self.saved.len())];
                    let s = (a.set_state)(c, st);
                    if s == OK {
                        // the instance is now in one of the states it was
                        // in when the state was taken, at its time then
                        self.states = states;
                        let mut t = 0.0;
                        let got = (a.get_float64)(c, &TIME_VALUE_REFERENCE, 1, &mut t, 1);
                        self.time = if got == OK { t } else { 0.0 };
                    }
                    (s, true)
                }
                F::Serialize => {
                    let Some(&(st, states)) = self.saved.last() else {
                        return ((a.serialize)(c, null_mut(), null_mut(), 0), false);
                    };
                    let mut size = 0;
                    assert_eq!((a.state_size)(c, st, &mut size), OK, "{}", self.sink.last());
                    let mut b = vec![0u8; size];
                    assert_eq!((a.serialize)(c, st, b.as_mut_ptr(), size), OK);
                    if r.chance(30) {
                        b[r.below(size)] ^= 1 << r.below(8);
                        let mut out: Fmi3FmuState = null_mut();
                        let s = (a.deserialize)(c, b.as_ptr(), size, &mut out);
                        return (s, false);
                    }
                    let mut out: Fmi3FmuState = null_mut();
                    let s = (a.deserialize)(c, b.as_ptr(), size, &mut out);
                    assert_eq!(s, OK, "{}: deserialize of fresh bytes", self.m.id);
                    self.saved.push((out, states));
                    (s, true)
                }
            }
        }
    }

    fn step(&mut self, r: &mut Rng) {
        let f = FUNCTIONS[r.below(FUNCTIONS.len())];
        let errors_before = self.sink.errors();
        let before = self.states;
        let (s, args_ok) = self.call(r, f);
        self.calls += 1;
        let what = format!("{} call {} {f:?} in {before:?}", self.m.id, self.calls);
        assert!(
            s == OK || s == WARNING || s == ERROR || (s == DISCARD && f == F::DoStep),
            "{what}: status {s}"
        );
        if s == ERROR {
            assert!(
                self.sink.errors() > errors_before,
                "{what}: fmi3Error without a logged reason"
            );
        }
        let always_illegal = before.iter().all(|st| legal(f, st) == Some(false));
        if always_illegal || !args_ok {
            assert_eq!(
                s, ERROR,
                "{what}: accepted (illegal: {always_illegal}, bad arguments: {})",
                !args_ok
            );
        }
        if f == F::SetState && s == OK {
            return;
        }
        self.states = if s == ERROR {
            // refused (nothing changed) or failed (an error state)
            if computes(f) && args_ok {
                before.with(St::Failed)
            } else {
                before
            }
        } else {
            let mut next = States(0);
            for st in before.iter().filter(|st| legal(f, *st) != Some(false)) {
                next = next.with(after(f, st, s));
            }
            assert_ne!(next.0, 0, "{what}: succeeded in no possible state");
            next
        };
        if f == F::Reset && s == OK {
            self.states = States::one(St::Instantiated);
        }
    }
}

fn run_sequence(api: Api, m: &Model, seed: u64, calls: usize) {
    let mut r = Rng(seed);
    let sink = Box::<Sink>::default();
    let token = CString::new(m.token.clone()).unwrap();
    let res = CString::new(format!("{}/resources/", m.dir.display())).unwrap();
    let c = unsafe {
        (api.instantiate)(
            c"fuzz".as_ptr(),
            token.as_ptr(),
            res.as_ptr(),
            0,
            0,
            0,
            0,
            null(),
            0,
            &*sink as *const Sink as *mut c_void,
            Some(log_message),
            None,
        )
    };
    assert!(!c.is_null());
    let cats = [c"logStatusError".as_ptr()];
    assert_eq!(
        unsafe { (api.set_debug_logging)(c, 1, 1, cats.as_ptr()) },
        OK
    );
    let mut z = Fuzz {
        api,
        m,
        c,
        sink,
        states: States::one(St::Instantiated),
        time: 0.0,
        saved: Vec::new(),
        calls: 0,
    };
    for _ in 0..calls {
        z.step(&mut r);
    }
    unsafe {
        for (mut st, _) in std::mem::take(&mut z.saved) {
            assert_eq!((api.free_state)(c, &mut st), OK);
        }
        (api.free_instance)(c);
    }
}

/// FMI3_FUZZ_SEQUENCES sequences (default 120) of 60 calls of the seed
/// FMI3_FUZZ_SEED (default 1), on `models` in turn.
pub fn fuzz(models: &[Model]) {
    let env = |n: &str, d: u64| {
        std::env::var(n)
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(d)
    };
    let sequences = env("FMI3_FUZZ_SEQUENCES", 120);
    let seed = env("FMI3_FUZZ_SEED", 1);
    // The conformance model's `fault = 2` (a value the fuzzer sets) panics
    // inside a step on purpose; the layer turns it into fmi3Error. Its
    // message is noise; every other panic (an assertion) is printed.
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        if !info.to_string().contains("injected panic") {
            default(info)
        }
    }));
    let apis: Vec<Api> = models.iter().map(|m| unsafe { Api::load(&m.so) }).collect();
    for k in 0..sequences {
        let i = k as usize % models.len();
        run_sequence(
            apis[i],
            &models[i],
            seed.wrapping_mul(1_000_003).wrapping_add(k),
            60,
        );
    }
    println!(
        "{sequences} FMI 3.0 sequences of 60 calls (seed {seed}) on {} FMUs",
        models.len()
    );
}
