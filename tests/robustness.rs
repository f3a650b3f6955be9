//! Robustness of the project FMUs driven through their C ABI (dlopen of the
//! packed .so files): the plant coupled with both controllers by signal name
//! (docs/interfaces.md), as a master would run them.
//!
//! - threads: N coupled systems stepping on N threads at once give the same
//!   bits as the same runs one after another;
//! - FMU state: saved at random points (fmi2GetFMUstate/SetFMUstate and
//!   serialize/deserialize into fresh instances), continued, restored,
//!   continued again: identical bits; states of another model, of another
//!   version, truncated or corrupted are refused with a reason;
//! - reset: run, reset, run again equals a fresh instance;
//! - hostile but legal physics: 200 km/h, zero / tiny / very high friction,
//!   brake torque far over the limit, active forces at and far over the
//!   limit from the first step, a barrier never reached, stop times of
//!   100 s: a physically sensible result or a clear error, never a NaN or an
//!   infinite output.

use vdcs_test_fmus as common;

use common::unpack_project;
use fmi2_export::description::{Causality, VarType};
use fmi2_export::fmi2::instance::{frame, unframe, STATE_MAGIC};
use fmi2_export::fmi2::types::*;
use fmi2_master::abi::*;
use fmi2_master::import::OK;
use std::ptr::null_mut;

struct Fmus {
    units: Vec<Unpacked>,
    apis: Vec<Functions>,
}

impl Fmus {
    fn load(tag: &str) -> Fmus {
        let units = unpack_project(tag);
        let apis = units.iter().map(|u| unsafe { load(&u.so) }).collect();
        Fmus { units, apis }
    }
    fn index(&self, id: &str) -> usize {
        self.units.iter().position(|u| u.identifier == id).unwrap()
    }
    fn inst(&self, id: &str, name: &str) -> Inst {
        let k = self.index(id);
        Inst::new(self.apis[k], &self.units[k], name)
    }
}

/// The calls these tests make beyond fmi2_master::abi's.
trait Calls {
    fn has(&self, name: &str) -> bool;
    fn ok(&self, what: &str, s: Fmi2Status);
    fn all_reals(&self) -> Vec<f64>;
    fn setup(&self, stop: f64);
    fn init(&self) -> Fmi2Status;
    fn save(&self) -> (Fmi2FmuState, Vec<u8>);
    fn restore(&self, st: Fmi2FmuState);
    fn deserialize(&self, b: &[u8]) -> Result<Fmi2FmuState, String>;
    fn free_state(&self, st: Fmi2FmuState);
}

impl Calls for Inst {
    fn has(&self, name: &str) -> bool {
        self.md.variable(name).is_some()
    }
    fn ok(&self, what: &str, s: Fmi2Status) {
        self.check(&format!("{} {what}", self.md.model_identifier), s);
    }
    fn all_reals(&self) -> Vec<f64> {
        let n = self.md.variables_of(VarType::Real).count();
        let vrs: Vec<u32> = (0..n as u32).collect();
        let mut x = vec![f64::NAN; n];
        self.ok("GetReal(all)", unsafe {
            (self.api.get_real)(self.c, vrs.as_ptr(), n, x.as_mut_ptr())
        });
        x
    }
    fn setup(&self, stop: f64) {
        self.ok("setup", unsafe {
            (self.api.setup_experiment)(self.c, 0, 0.0, 0.0, 1, stop)
        });
    }
    fn init(&self) -> Fmi2Status {
        unsafe {
            let s = (self.api.enter_initialization_mode)(self.c);
            self.ok("enter", s);
            (self.api.exit_initialization_mode)(self.c)
        }
    }
    fn save(&self) -> (Fmi2FmuState, Vec<u8>) {
        unsafe {
            let mut st: Fmi2FmuState = null_mut();
            self.ok("GetFMUstate", (self.api.get_fmu_state)(self.c, &mut st));
            let mut size = 0;
            self.ok(
                "size",
                (self.api.serialized_fmu_state_size)(self.c, st, &mut size),
            );
            let mut b = vec![0u8; size];
            self.ok(
                "serialize",
                (self.api.serialize_fmu_state)(self.c, st, b.as_mut_ptr() as *mut Fmi2Byte, size),
            );
            (st, b)
        }
    }
    fn restore(&self, st: Fmi2FmuState) {
        self.ok("SetFMUstate", unsafe {
            (self.api.set_fmu_state)(self.c, st)
        });
    }
    fn deserialize(&self, b: &[u8]) -> Result<Fmi2FmuState, String> {
        let mut st: Fmi2FmuState = null_mut();
        let e0 = self.sink.errors();
        let s = unsafe {
            (self.api.deserialize_fmu_state)(
                self.c,
                b.as_ptr() as *const Fmi2Byte,
                b.len(),
                &mut st,
            )
        };
        if s == OK {
            Ok(st)
        } else {
            assert!(self.sink.errors() > e0, "refused without a reason");
            assert!(st.is_null());
            Err(self.sink.last_error())
        }
    }
    fn free_state(&self, mut st: Fmi2FmuState) {
        self.ok("FreeFMUstate", unsafe {
            (self.api.free_fmu_state)(self.c, &mut st)
        });
    }
}

/// Connections by name: (from, output vr, to, input vr).
type Link = (usize, u32, usize, u32);

/// The plant with both controllers, coupled by signal name.
struct System {
    fmus: Vec<Inst>,
    links: Vec<Link>,
    h: f64,
    stop: f64,
    t: f64,
}

#[derive(Clone, Copy)]
struct Setup {
    v0: f64,
    mode: i32,
    stop: f64,
    h: f64,
}

impl Setup {
    fn nominal(v0_kmh: f64) -> Setup {
        Setup {
            v0: v0_kmh / 3.6,
            mode: 2,
            stop: 2.5,
            h: 1e-3,
        }
    }
}

impl System {
    fn new(f: &Fmus, name: &str) -> System {
        let fmus = vec![
            f.inst("CrashPlant", &format!("{name}.plant")),
            f.inst("AbsController", &format!("{name}.abs")),
            f.inst("ActiveSuspension", &format!("{name}.as")),
        ];
        let mut links = Vec::new();
        for (to, dst) in fmus.iter().enumerate() {
            for v in dst
                .md
                .variables_of(VarType::Real)
                .filter(|v| v.causality == Causality::Input)
            {
                for (from, src) in fmus.iter().enumerate() {
                    if from != to && src.has(&v.name) {
                        let sv = src.md.variable(&v.name).unwrap();
                        if sv.causality == Causality::Output {
                            links.push((from, sv.value_reference, to, v.value_reference));
                        }
                    }
                }
            }
        }
        assert!(
            links.len() >= 8 + 4 + 3,
            "coupled by name: {} links",
            links.len()
        );
        System {
            fmus,
            links,
            h: 1e-3,
            stop: 0.0,
            t: 0.0,
        }
    }

    fn start(&mut self, s: Setup) {
        self.h = s.h;
        self.stop = s.stop;
        self.t = 0.0;
        for f in &self.fmus {
            f.setup(s.stop);
        }
        self.fmus[0].ok("v0", self.fmus[0].set("v0", s.v0));
        self.fmus[2].ok("mode", self.fmus[2].set_int("mode", s.mode));
        for f in &self.fmus {
            f.ok("init", f.init());
        }
    }

    /// One communication step (Gauss-Seidel: plant outputs feed the
    /// controllers, whose outputs feed the plant); hashes every Real.
    fn step(&mut self, hash: &mut u64) {
        for &(from, ovr, to, ivr) in &self.links {
            let (a, b) = (&self.fmus[from], &self.fmus[to]);
            let mut x = 0.0;
            a.ok("link get", unsafe {
                (a.api.get_real)(a.c, &ovr, 1, &mut x)
            });
            b.ok("link set", unsafe { (b.api.set_real)(b.c, &ivr, 1, &x) });
        }
        for f in &self.fmus {
            f.ok("DoStep", f.step(self.t, self.h));
        }
        self.t += self.h;
        for f in &self.fmus {
            for x in f.all_reals() {
                assert!(x.is_finite(), "{} output not finite", f.md.model_identifier);
                *hash = (*hash ^ x.to_bits()).wrapping_mul(0x0000_0100_0000_01B3);
            }
        }
    }

    fn steps(&self) -> usize {
        (self.stop / self.h).round() as usize
    }

    fn run_from(&mut self, k0: usize) -> u64 {
        let mut hash = 0xcbf2_9ce4_8422_2325;
        for _ in k0..self.steps() {
            self.step(&mut hash);
        }
        hash
    }

    fn run(f: &Fmus, name: &str, s: Setup) -> u64 {
        let mut sys = System::new(f, name);
        sys.start(s);
        sys.run_from(0)
    }
}

#[test]
fn coupled_systems_on_threads_match_sequential_runs_bit_for_bit() {
    let f = Fmus::load("robust-threads");
    let setups: Vec<Setup> = [50.0, 64.0, 70.0, 80.0]
        .iter()
        .enumerate()
        .map(|(k, &v)| Setup {
            mode: (k % 3) as i32,
            ..Setup::nominal(v)
        })
        .collect();
    let alone: Vec<u64> = setups
        .iter()
        .enumerate()
        .map(|(k, &s)| System::run(&f, &format!("seq{k}"), s))
        .collect();
    let together: Vec<u64> = std::thread::scope(|sc| {
        let hs: Vec<_> = setups
            .iter()
            .enumerate()
            .map(|(k, &s)| {
                let f = &f;
                sc.spawn(move || System::run(f, &format!("thr{k}"), s))
            })
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(alone, together);
    let distinct: std::collections::HashSet<_> = alone.iter().collect();
    assert_eq!(
        distinct.len(),
        setups.len(),
        "different setups give different runs"
    );
    println!(
        "threads: {} coupled systems ({} instances), {} steps each, identical on {} threads",
        setups.len(),
        3 * setups.len(),
        (setups[0].stop / setups[0].h).round(),
        setups.len()
    );
}

#[test]
fn restored_states_continue_bit_for_bit() {
    let f = Fmus::load("robust-state");
    let s = Setup::nominal(70.0);
    let mut rng = 0x5eed_u64;
    let mut next = |n: usize| {
        rng = rng
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (rng >> 33) as usize % n
    };
    let n = (s.stop / s.h).round() as usize;
    // before, during and after the impact at 1.5 s, plus random points
    let mut points = vec![1400, 1530, 1800];
    points.extend((0..3).map(|_| next(n - 1)));
    for &k in &points {
        let mut sys = System::new(&f, "orig");
        sys.start(s);
        let mut h = 0;
        for _ in 0..k {
            sys.step(&mut h);
        }
        let saved: Vec<(Fmi2FmuState, Vec<u8>)> = sys.fmus.iter().map(|x| x.save()).collect();
        let t_saved = sys.t;
        let a = sys.run_from(k);
        // get/set in the same instances
        for (x, (st, _)) in sys.fmus.iter().zip(&saved) {
            x.restore(*st);
        }
        sys.t = t_saved;
        let b = sys.run_from(k);
        assert_eq!(a, b, "fmi2SetFMUstate at step {k}");
        // deserialized into fresh instances (in state Instantiated)
        let mut fresh = System::new(&f, "fresh");
        for (x, (_, bytes)) in fresh.fmus.iter().zip(&saved) {
            let st = x.deserialize(bytes).unwrap();
            x.restore(st);
            x.free_state(st);
        }
        fresh.h = s.h;
        fresh.stop = s.stop;
        fresh.t = t_saved;
        let c = fresh.run_from(k);
        assert_eq!(a, c, "fmi2DeSerializeFMUstate at step {k}");
        for (x, (st, _)) in sys.fmus.iter().zip(saved) {
            x.free_state(st);
        }
    }
    println!(
        "state: {} save points x 3 FMUs: get/set and serialize/deserialize continue bit for bit",
        points.len()
    );
}

#[test]
fn foreign_truncated_and_corrupted_states_are_refused() {
    let f = Fmus::load("robust-refuse");
    let mut sys = System::new(&f, "r");
    sys.start(Setup::nominal(70.0));
    let mut h = 0;
    for _ in 0..1600 {
        sys.step(&mut h);
    }
    let saved: Vec<(Fmi2FmuState, Vec<u8>)> = sys.fmus.iter().map(|x| x.save()).collect();
    let mut refused = 0;
    for (i, x) in sys.fmus.iter().enumerate() {
        for (j, (st, bytes)) in saved.iter().enumerate() {
            if i == j {
                continue;
            }
            // another model's state, serialized: the GUID says so
            let e = x.deserialize(bytes).unwrap_err();
            assert!(e.contains("GUID"), "{e}");
            refused += 1;
            // another model's FMUstate pointer (the libraries are separate
            // copies: each refuses what it did not allocate or another GUID)
            let e0 = x.sink.errors();
            assert_eq!(unsafe { (x.api.set_fmu_state)(x.c, *st) }, 3);
            assert!(x.sink.errors() > e0);
            refused += 1;
        }
        let bytes = &saved[i].1;
        // truncated at every length of the header and at many of the payload
        for cut in (0..bytes.len()).filter(|c| *c < 64 || c % 97 == 0) {
            assert!(x.deserialize(&bytes[..cut]).is_err(), "cut at {cut}");
            refused += 1;
        }
        // another version of the layer's format (the u32 after the magic)
        let mut v = bytes.clone();
        let version_at = STATE_MAGIC.len();
        v[version_at] = v[version_at].wrapping_add(1);
        assert!(x.deserialize(&v).unwrap_err().contains("format version"));
        // another version of the model: same layout, other GUID (the GUID is
        // the hash of the modelDescription, which carries the version)
        let guid = x.md_guid();
        let mut payload = unframe(bytes).expect("genuine bytes").to_vec();
        let pos = payload
            .windows(guid.len())
            .position(|w| w == guid.as_bytes())
            .expect("GUID in the payload");
        payload[pos + 1] = if payload[pos + 1] == b'0' { b'1' } else { b'0' };
        let e = x.deserialize(&frame(&payload)).unwrap_err();
        assert!(e.contains("GUID"), "{e}");
        // corrupted anywhere
        for at in (0..bytes.len()).step_by(13) {
            let mut b = bytes.clone();
            b[at] ^= 0x01;
            assert!(x.deserialize(&b).is_err(), "bit flip at {at}");
            refused += 1;
        }
        refused += 2;
        // the genuine bytes still work
        let st = x.deserialize(bytes).unwrap();
        x.free_state(st);
    }
    for (x, (st, _)) in sys.fmus.iter().zip(saved) {
        x.free_state(st);
    }
    println!("state: {refused} foreign, truncated, other-version and corrupted states refused with a reason");
}

trait Guid {
    fn md_guid(&self) -> String;
}
impl Guid for Inst {
    fn md_guid(&self) -> String {
        vdcs_test_fmus::project_models()
            .into_iter()
            .map(|(e, _)| e)
            .find(|e| e.identifier == self.md.model_identifier)
            .unwrap()
            .guid
            .clone()
    }
}

#[test]
fn reset_then_run_equals_a_fresh_instance() {
    let f = Fmus::load("robust-reset");
    let s = Setup::nominal(64.0);
    let fresh = System::run(&f, "fresh", s);
    let mut sys = System::new(&f, "reused");
    // a different first run, so that reset has something to undo
    sys.start(Setup {
        v0: 90.0 / 3.6,
        mode: 1,
        ..s
    });
    let first = sys.run_from(0);
    assert_ne!(first, fresh);
    for x in &sys.fmus {
        unsafe {
            x.ok("terminate", (x.api.terminate)(x.c));
            x.ok("reset", (x.api.reset)(x.c));
        }
    }
    sys.start(s);
    assert_eq!(sys.run_from(0), fresh, "after fmi2Reset");
    // reset from the middle of a run, without terminating
    for x in &sys.fmus {
        x.ok("reset", unsafe { (x.api.reset)(x.c) });
    }
    sys.start(s);
    assert_eq!(sys.run_from(0), fresh, "after fmi2Reset mid-run");
    println!("reset: 2 resets of the coupled system reproduce a fresh run bit for bit");
}

/// What a hostile case must end in, declared per case and asserted.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Outcome {
    /// Refused by the FMI call named (fmi2SetReal: a parameter's range;
    /// fmi2ExitInitializationMode: the plant's own checks), with a reason
    /// naming the setting; the raw physics refuses it too.
    Refused {
        call: &'static str,
        naming: &'static str,
    },
    /// Runs to the stop time; `hit`: the car reaches the barrier.
    Runs { hit: bool },
}

/// One hostile case on the plant alone: parameters, constant inputs.
struct Case {
    name: &'static str,
    reals: Vec<(&'static str, f64)>,
    ints: Vec<(&'static str, i32)>,
    inputs: Vec<(&'static str, f64)>,
    stop: f64,
    h: f64,
    expect: Outcome,
    /// Also run on the raw physics (state and outputs checked every step):
    /// chosen here, not by how long the FMU run took. The locked-wheel
    /// cases cost seconds of CPU and run there with ROBUST_LONG=1 only.
    raw_physics: bool,
    /// A known excess over the geometric crush bound (the model
    /// extrapolating its rails): the largest crush allowed [m]. The case
    /// fails when its crush comes back inside the bound, so that the
    /// exemption is removed.
    crush_beyond_geometry: Option<f64>,
}

fn case(name: &'static str) -> Case {
    Case {
        name,
        reals: vec![],
        ints: vec![],
        inputs: vec![],
        stop: 3.5,
        h: 1e-3,
        expect: Outcome::Runs { hit: true },
        raw_physics: true,
        crush_beyond_geometry: None,
    }
}

/// (reached time, final reals by name), or the reason of a refusal/failure.
type CaseResult = Result<(f64, Vec<(String, f64)>), String>;

/// Run a case; returns (reached time, final reals by name) or the reason of
/// a refusal/failure. Checks every output after every step.
fn run_case(f: &Fmus, c: &Case) -> CaseResult {
    let p = f.inst("CrashPlant", c.name);
    p.setup(c.stop);
    for (n, x) in &c.reals {
        // a value outside the parameter's range is refused by fmi2SetReal
        // already (modelDescription min/max), before initialization
        let s = p.set(n, *x);
        if s == 3 {
            // the logged reason starts with the call: "fmi2SetReal: ..."
            return Err(p.sink.last_error());
        }
        p.ok(n, s);
    }
    for (n, x) in &c.ints {
        p.ok(n, p.set_int(n, *x));
    }
    for (n, x) in &c.inputs {
        p.ok(n, p.set(n, *x));
    }
    let s = p.init();
    if s != OK && s != 1 {
        assert_eq!(s, 3);
        return Err(p.sink.last_error());
    }
    let n = (c.stop / c.h).round() as usize;
    let mut t = 0.0;
    let names: Vec<String> =
        p.md.variables_of(VarType::Real)
            .map(|v| v.name.clone())
            .collect();
    for k in 0..n {
        let s = p.step(t, c.h);
        for (i, x) in p.all_reals().iter().enumerate() {
            assert!(x.is_finite(), "{}: {} = {x} at step {k}", c.name, names[i]);
        }
        match s {
            0 | 1 => t = c.h * (k + 1) as f64,
            2 => {
                let mut lt = 0.0;
                unsafe { (p.api.get_real_status)(p.c, FMI2_LAST_SUCCESSFUL_TIME, &mut lt) };
                return Err(format!("discarded at {lt}: {}", p.sink.last_error()));
            }
            _ => {
                let e = p.sink.last_error();
                assert!(!e.is_empty(), "{}: error without a reason", c.name);
                return Err(format!("step error at {t}: {e}"));
            }
        }
    }
    let vals = p.all_reals();
    Ok((t, names.into_iter().zip(vals).collect()))
}

/// The same case on the pure-Rust physics, under the FMU mapping: the raw
/// state and every output are checked finite after every step (the FMU
/// checks only the outputs it maps). Ok(steps run), or the reason the
/// parameters or the plant were refused, or why a step failed.
fn physics_case(c: &Case) -> Result<usize, String> {
    use fmi2_export::fmi2::{Model, Values};
    use vdcs_crash::models::plant::{params_from_values, CrashPlant};
    let md = CrashPlant::description();
    let mut values = Values::from_start(md);
    let find = |n: &str| md.variable(n).unwrap().value_reference;
    for (n, x) in &c.reals {
        values.set_real(find(n), *x);
    }
    for (n, x) in &c.ints {
        values.set_integer(find(n), *x);
    }
    let p = params_from_values(&values).map_err(|e| e.to_string())?;
    let mut plant = vdcs_crash::physics::Plant::new(p, 0.0)?;
    let mut u = vdcs_crash::physics::Inputs::default();
    for (n, x) in &c.inputs {
        let k = ["fR", "fL", "rR", "rL"]
            .iter()
            .position(|k| n.ends_with(k))
            .unwrap();
        if n.starts_with("brake") {
            u.brake_torque[k] = *x;
        } else {
            u.as_force[k] = *x;
        }
    }
    let n = (c.stop / c.h).round() as usize;
    for k in 0..n {
        plant
            .step(u, c.h)
            .map_err(|e| format!("step {k} failed: {e:?}"))?;
        assert!(
            plant.y.iter().all(|x| x.is_finite()),
            "{}: physics state not finite at step {k}",
            c.name
        );
        let o = format!("{:?}", plant.outputs());
        assert!(
            !o.contains("NaN") && !o.contains("inf"),
            "{}: physics outputs at step {k}: {o}",
            c.name
        );
    }
    Ok(n)
}

/// The same constant input on all four corners.
fn all_corners(prefix: &str, x: f64) -> Vec<(&'static str, f64)> {
    ["fR", "fL", "rR", "rL"]
        .iter()
        .map(|k| (corner(prefix, k), x))
        .collect()
}

/// A case simulated for 100 s at a 10 ms step.
fn long_case(name: &'static str) -> Case {
    let mut c = case(name);
    c.stop = 100.0;
    c.h = 1e-2;
    c
}

/// Impact speeds far above the paper's range, on both scenarios.
fn speed_cases() -> Vec<Case> {
    [(0, "200 km/h full"), (1, "200 km/h offset")]
        .into_iter()
        .map(|(scen, name)| {
            let mut c = case(name);
            c.reals = vec![("v0", 200.0 / 3.6)];
            c.ints = vec![("scenario", scen)];
            if scen == 1 {
                // 4.45 m in the paper formulation (4.01 m in the rigid
                // body): at 200 km/h, 2.4 times the calibrated range, the
                // offset rails run far past their curves on the last,
                // extrapolated stage, and the model has no compartment or
                // rear structure to stop the crush (the plant warns above
                // 85 km/h)
                c.crush_beyond_geometry = Some(4.6);
            }
            c
        })
        .collect()
}

/// Tyre friction from none (refused) through tiny to implausibly high.
fn friction_cases() -> Vec<Case> {
    let mut cases = Vec::new();
    let mut c = case("zero friction");
    c.reals = vec![("mu_o", 0.0)];
    c.expect = Outcome::Refused {
        call: "fmi2SetReal",
        naming: "mu_o",
    };
    cases.push(c);
    let mut c = case("near-zero friction, full braking");
    c.reals = vec![("mu_o", 1e-4)];
    c.inputs = all_corners("brake_torque_", 3000.0);
    cases.push(c);
    for mu in [3.0, 10.0] {
        let mut c = case(if mu == 3.0 {
            "friction 3, full braking"
        } else {
            "friction 10, full braking"
        });
        c.reals = vec![("mu_o", mu)];
        c.inputs = all_corners("brake_torque_", 1e4);
        // 3 g and more stop the car in less than 7 m of the 29 m
        c.expect = Outcome::Runs { hit: false };
        cases.push(c);
    }
    cases
}

/// Brake torques and active forces far beyond the controllers' outputs.
fn input_cases() -> Vec<Case> {
    let mut cases = Vec::new();
    let mut c = case("brake torque 1e6 N.m from t = 0");
    c.inputs = all_corners("brake_torque_", 1e6);
    c.raw_physics = long_form();
    cases.push(c);
    for fa in [2000.0, -2000.0, 1e5] {
        let mut c = case(match fa as i64 {
            2000 => "active force +2000 N from t = 0",
            -2000 => "active force -2000 N from t = 0",
            _ => "active force 1e5 N from t = 0",
        });
        c.inputs = all_corners("as_force_", fa);
        cases.push(c);
    }
    cases
}

/// Long runs: no impact at all, a crash followed by a long rest, and
/// everything extreme at once.
fn long_cases() -> Vec<Case> {
    let mut c = long_case("barrier never reached, 100 s");
    c.reals = vec![("d0", 1e4)];
    c.expect = Outcome::Runs { hit: false };
    let mut cases = vec![c];
    for (name, v0) in [
        ("standing still, 100 s", 0.0),
        ("driving away, 100 s", -10.0),
    ] {
        let mut c = long_case(name);
        c.reals = vec![("v0", v0)];
        c.expect = Outcome::Refused {
            call: "fmi2ExitInitializationMode",
            naming: "v0",
        };
        cases.push(c);
    }
    cases.push(long_case("default crash, stop time 100 s"));
    let mut c = long_case("200 km/h, braking 1e6, forces 1e5, long");
    c.reals = vec![("v0", 200.0 / 3.6)];
    c.inputs = ["fR", "fL", "rR", "rL"]
        .iter()
        .flat_map(|k| {
            [
                (corner("brake_torque_", k), 1e6),
                (corner("as_force_", k), 1e5),
            ]
        })
        .collect();
    // Wheels locked by 1e6 N.m cost the plant about 1 s of CPU per
    // simulated second (measured, docs/robustness.md): 3.5 s here, 100 s
    // with ROBUST_LONG=1
    c.stop = if long_form() { 100.0 } else { 3.5 };
    c.raw_physics = long_form();
    cases.push(c);
    cases
}

/// ROBUST_LONG=1: the long form (docs/robustness.md).
fn long_form() -> bool {
    std::env::var_os("ROBUST_LONG").is_some()
}

fn hostile_cases() -> Vec<Case> {
    let mut cases = speed_cases();
    cases.extend(friction_cases());
    cases.extend(input_cases());
    cases.extend(long_cases());
    cases
}

/// A parameter of the case, or its default.
fn setting(c: &Case, name: &str, default: f64) -> f64 {
    c.reals
        .iter()
        .find(|(n, _)| *n == name)
        .map_or(default, |x| x.1)
}

/// Checks one case's outcome against the outcome it declares; returns its
/// report line.
fn judge(c: &Case, r: &CaseResult, secs: f64) -> String {
    match (r, c.expect) {
        (Err(e), Outcome::Refused { call, naming }) => {
            assert!(
                e.starts_with(call) && e.contains(naming),
                "{}: refused, but not by {call} with a reason naming {naming}: {e}",
                c.name
            );
            format!("{} ({secs:.1} s CPU): refused: {e}", c.name)
        }
        (Ok(_), Outcome::Refused { call, .. }) => {
            panic!("{}: ran, but {call} should have refused it", c.name)
        }
        (Err(e), Outcome::Runs { .. }) => panic!("{}: should have run, but: {e}", c.name),
        (Ok((t, vals)), Outcome::Runs { hit }) => judge_run(c, *t, vals, hit, secs),
    }
}

/// The raw physics agrees with the FMU: it refuses what the FMU refused
/// (naming the same setting), and runs every step of what the FMU ran.
fn judge_physics(c: &Case, r: &Result<usize, String>) {
    let n = (c.stop / c.h).round() as usize;
    match (r, c.expect) {
        (Err(e), Outcome::Refused { naming, .. }) => assert!(
            e.contains(naming),
            "{}: raw physics refused, naming no {naming}: {e}",
            c.name
        ),
        (Ok(k), Outcome::Refused { .. }) => {
            panic!("{}: raw physics ran {k} steps of a refused case", c.name)
        }
        (Err(e), Outcome::Runs { .. }) => panic!("{}: raw physics: {e}", c.name),
        (Ok(k), Outcome::Runs { .. }) => assert_eq!(*k, n, "{}: raw physics steps", c.name),
    }
}

/// A run that went through: energy, speed, crush and deceleration within
/// what physics allows, and the case's own expectations.
fn judge_run(c: &Case, t: f64, vals: &[(String, f64)], expect_hit: bool, secs: f64) -> String {
    let d = vdcs_crash::physics::params::VehicleParams::default();
    let g = |n: &str| vals.iter().find(|(m, _)| m == n).unwrap().1;
    let v0 = setting(c, "v0", d.v0);
    let mass = d.m;
    // wheel spin energy bound: omega = v / rw at the start
    let e0 = 0.5 * mass * v0 * v0 + 4.0 * 0.5 * d.iw * (v0 / d.rw).powi(2);
    let absorbed = g("energy_rails");
    assert!(
        absorbed >= 0.0 && absorbed <= 1.02 * e0 + 1.0,
        "{}: rails absorbed {absorbed} J of {e0} J",
        c.name
    );
    assert!(
        g("vehicle_speed").abs() <= v0.abs() + 0.5,
        "{}: speed grew to {}",
        c.name,
        g("vehicle_speed")
    );
    assert!(
        (t - c.stop).abs() < 1e-9 * c.stop,
        "{}: ran to {t}, not to {}",
        c.name,
        c.stop
    );
    let hit = g("impact_time") >= 0.0;
    assert_eq!(hit, expect_hit, "{}: reached the barrier", c.name);
    check_crush_and_braking(c, t, v0, hit, &g);
    check_crush_bounds(c, absorbed, &g);
    check_expected_impact(c, v0, hit, absorbed, &g);
    format!(
        "{} ({secs:.1} s CPU): ran to t = {t:.1} s; impact {:.2} m/s, max crush {:.3} m (rail length la = {} m), max decel {:.1} g, max pitch {:.2} deg, rails {:.0} kJ of {:.0} kJ",
        c.name,
        g("impact_speed"),
        g("max_crush"),
        d.la,
        g("max_decel_g"),
        g("max_pitch").to_degrees(),
        absorbed / 1e3,
        e0 / 1e3
    )
}

/// Kinematic bounds: the crush and the braking before the impact.
fn check_crush_and_braking(c: &Case, t: f64, v0: f64, hit: bool, g: &dyn Fn(&str) -> f64) {
    // the front cannot crush more than the car travelled since
    // the contact, at no more than its initial speed (when
    // active forces push on the ground, the tyres carry more
    // than the weight and friction more than mu m g)
    let travel = if hit {
        v0.abs() * (t - g("impact_time"))
    } else {
        0.0
    };
    assert!(
        g("max_crush") <= travel + 1e-9,
        "{}: crush {} m after {travel} m of travel",
        c.name,
        g("max_crush")
    );
    // no brake can decelerate the car harder than the friction
    // allows before the impact (the tyres carry the weight)
    if hit && !c.inputs.iter().any(|(n, _)| n.starts_with("as_force")) {
        let d = vdcs_crash::physics::params::VehicleParams::default();
        let mu = setting(c, "mu_o", d.mu_o);
        let floor = v0 - 1.01 * mu * 9.81 * g("impact_time");
        assert!(
            g("impact_speed") >= floor,
            "{}: impact at {} m/s, friction allows no less than {floor}",
            c.name,
            g("impact_speed")
        );
    }
}

/// Geometric and energy bounds of the crush. Geometric: the front cannot
/// crush past the rear axle (bumper face to front wheel `lb`, then `lf` +
/// `lr` to the rear axle) -- a case known to exceed it declares its largest
/// crush, and fails once back inside. Energy: the crush is counted while a
/// rail is being crushed, so the rails absorbed at least the energy of the
/// weaker of the two rail curves crushed that far.
fn check_crush_bounds(c: &Case, absorbed: f64, g: &dyn Fn(&str) -> f64) {
    let d = vdcs_crash::physics::params::VehicleParams::default();
    let crush = g("max_crush");
    let geometric = d.lb + d.lf + d.lr;
    match c.crush_beyond_geometry {
        None => assert!(
            crush <= geometric,
            "{}: crush {crush} m beyond the rear axle ({geometric} m behind the bumper)",
            c.name
        ),
        Some(largest) => {
            assert!(
                crush > geometric,
                "{}: crush {crush} m is inside the geometric bound {geometric} m again: \
                 remove its crush_beyond_geometry",
                c.name
            );
            assert!(
                crush <= largest,
                "{}: crush {crush} m beyond its known {largest} m",
                c.name
            );
        }
    }
    let weakest = d.rail_upper.energy(crush).min(d.rail_lower.energy(crush));
    assert!(
        weakest <= 1.02 * absorbed + 1.0,
        "{}: a crush of {crush} m takes at least {weakest} J of one rail, the rails absorbed {absorbed} J",
        c.name
    );
}

/// What the case declares: no rail energy when the car never gets there,
/// the set speed at the barrier when nothing brakes or pushes (the plant
/// has no rolling resistance).
fn check_expected_impact(c: &Case, v0: f64, hit: bool, absorbed: f64, g: &dyn Fn(&str) -> f64) {
    if !hit {
        assert_eq!(absorbed, 0.0, "{}: rail energy without an impact", c.name);
        assert_eq!(g("max_crush"), 0.0, "{}: crush without an impact", c.name);
    }
    let braked = c
        .inputs
        .iter()
        .any(|(n, x)| *x != 0.0 && (n.starts_with("brake") || n.starts_with("as_force")));
    if hit && !braked {
        assert!(
            (g("impact_speed") - v0).abs() < 0.01 * v0,
            "{}: impact at {} m/s, set {v0} m/s and nothing braking",
            c.name,
            g("impact_speed")
        );
    }
}

#[test]
fn hostile_but_legal_physics_is_sensible_or_a_clear_error() {
    let f = Fmus::load("robust-hostile");
    let cases = hostile_cases();
    let mut report = Vec::new();
    let mut physics_checked = 0;
    for c in &cases {
        let t0 = std::time::Instant::now();
        let r = run_case(&f, c);
        let secs = t0.elapsed().as_secs_f64();
        report.push(judge(c, &r, secs));
        if c.raw_physics {
            judge_physics(c, &physics_case(c));
            physics_checked += 1;
        }
    }
    // the selection is static: 13 of the 15 in CI, all with ROBUST_LONG=1
    let expected = if long_form() {
        cases.len()
    } else {
        cases.len() - 2
    };
    assert_eq!(
        physics_checked, expected,
        "cases checked on the raw physics"
    );
    for r in &report {
        println!("hostile: {r}");
    }
    println!(
        "hostile: {} cases through the FMU, {physics_checked} also on the raw physics state and outputs",
        cases.len()
    );
}

fn corner(prefix: &str, k: &str) -> &'static str {
    Box::leak(format!("{prefix}{k}").into_boxed_str())
}

/// The asserted form of src/physics/tests.rs `bad_run_fails_without_nan`,
/// which passes whether the run succeeds or fails (issue #28, item 7; the
/// physics branch owns src/physics, so it lives here): a lower rail 1e12
/// N/m stiff in its first stage makes the integrator work hard, and the
/// run must still reach its end with every state finite, the car stopped
/// by the barrier, and no more rail energy than the car had.
#[test]
fn an_absurdly_stiff_rail_runs_to_the_end_finite_and_bounded() {
    use vdcs_crash::physics::params::VehicleParams;
    let mut p = VehicleParams {
        v0: 30.0,
        d0: 0.05,
        ..Default::default()
    };
    p.rail_lower.k[0] = 1e12;
    let e0 = 0.5 * p.m * p.v0 * p.v0 + 4.0 * 0.5 * p.iw * (p.v0 / p.rw).powi(2);
    let (t_end, h) = (0.2, 1e-3);
    let plant = vdcs_crash::physics::scenario::run(p, h, t_end, |_, _| {
        vdcs_crash::physics::Inputs::default()
    })
    .unwrap_or_else(|e| panic!("the stiff-rail run failed: {e}"));
    assert!(plant.y.iter().all(|v| v.is_finite()), "{:?}", plant.y);
    let o = plant.outputs();
    let rails = plant.y[vdcs_crash::physics::vehicle::ix::E_RAIL];
    println!(
        "stiff rail: front crush {} m, speed {} m/s, rails {rails} J of {e0} J",
        o.front_crush, o.vehicle_speed
    );
    assert!(o.front_crush > 0.0, "no crush: {o:?}");
    assert!(
        rails > 0.0 && rails <= 1.02 * e0,
        "rails absorbed {rails} J of {e0} J"
    );
}
