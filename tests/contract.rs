//! What a newcomer relies on, through the C ABI of the packed FMUs (dlopen
//! of the .so files a master gets): the refusals docs/interfaces.md
//! promises (negative, NaN and infinite brake torques, the previous value
//! kept), the plant parameters' min/max refused at fmi2SetReal, log
//! categories that narrow what loggingOn enabled, and ActiveSuspension's
//! start values and initialization message.

use vdcs_test_fmus as common;

use common::unpack_project;
use fmi2_export::description::{Causality, VarType};
use fmi2_master::abi::*;
use fmi2_master::import::{ERROR, OK};
use std::ffi::{c_int, CString};

/// The packed project FMUs, unpacked once per test binary.
fn fmus() -> &'static Vec<(Unpacked, Functions)> {
    static F: std::sync::OnceLock<Vec<(Unpacked, Functions)>> = std::sync::OnceLock::new();
    F.get_or_init(|| {
        unpack_project("contract")
            .into_iter()
            .map(|u| {
                let api = unsafe { load(&u.so) };
                (u, api)
            })
            .collect()
    })
}

/// One instance of the packed model `id`.
fn instance(id: &str, logging_on: bool) -> Inst {
    let (u, api) = fmus()
        .iter()
        .find(|(u, _)| u.identifier == id)
        .unwrap_or_else(|| panic!("{id} packed"));
    Inst::with_logging(*api, u, id, logging_on)
}

/// The calls these tests make beyond fmi2_master::abi's.
trait Calls {
    fn enter(&self, stop: f64);
    fn exit(&self) -> c_int;
    fn init(&self, stop: f64) -> c_int;
    fn debug_logging(&self, on: bool, categories: &[&str]) -> c_int;
    fn lines(&self) -> Vec<(c_int, String, String)>;
}

impl Calls for Inst {
    fn enter(&self, stop: f64) {
        let api = self.api;
        unsafe {
            self.check(
                "setup",
                (api.setup_experiment)(self.c, 0, 0.0, 0.0, 1, stop),
            );
            self.check("enter", (api.enter_initialization_mode)(self.c));
        }
    }
    fn exit(&self) -> c_int {
        unsafe { (self.api.exit_initialization_mode)(self.c) }
    }
    fn init(&self, stop: f64) -> c_int {
        self.enter(stop);
        self.exit()
    }
    fn debug_logging(&self, on: bool, categories: &[&str]) -> c_int {
        let c: Vec<CString> = categories
            .iter()
            .map(|s| CString::new(*s).unwrap())
            .collect();
        let p: Vec<*const std::ffi::c_char> = c.iter().map(|s| s.as_ptr()).collect();
        unsafe { (self.api.set_debug_logging)(self.c, on as i32, p.len(), p.as_ptr()) }
    }
    fn lines(&self) -> Vec<(c_int, String, String)> {
        self.sink.lines.lock().unwrap().clone()
    }
}

/// The plant's Real parameters with their start value and range.
fn plant_parameters(p: &Inst) -> Vec<(String, f64, f64, f64)> {
    p.md.variables_of(VarType::Real)
        .filter(|v| v.causality == Causality::Parameter)
        .map(|v| {
            let (min, max) = (v.min, v.max);
            assert!(
                min.is_some() && max.is_some(),
                "{} has no range in the XML",
                v.name
            );
            let start = match v.start {
                fmi2_export::description::Value::Real(x) => x,
                _ => unreachable!("a Real"),
            };
            (v.name.clone(), start, min.unwrap(), max.unwrap())
        })
        .collect()
}

/// A legal value of the parameter near its start value but not equal to
/// it: what the instance must hold after the refusals that follow it.
fn mark(start: f64, min: f64, max: f64) -> f64 {
    let d = 1e-3 * (max - min).min(start.abs().max(1.0));
    let m = if start + d <= max {
        start + d
    } else {
        start - d
    };
    assert!(
        m != start && (min..=max).contains(&m),
        "{start} {min} {max}"
    );
    m
}

/// Both values just outside [min, max], refused with a reason naming the
/// parameter and the bound.
fn refuse_both_sides(p: &Inst, name: &str, min: f64, max: f64, after_each: &dyn Fn()) {
    for bad in [min - 1e-3 * min.abs().max(1e-9), max * 1.5 + 1.0] {
        let errors = p.sink.errors();
        assert_eq!(p.set(name, bad), ERROR, "{name} = {bad} accepted");
        assert!(p.sink.errors() > errors, "{name}: no reason logged");
        let e = p.sink.last_error();
        assert!(
            e.contains(name) && (e.contains("below its min") || e.contains("above its max")),
            "{name}: {e}"
        );
        after_each();
    }
}

#[test]
fn every_plant_parameter_range_is_refused_at_set_real_and_the_old_value_kept() {
    let p = instance("CrashPlant", false);
    let params = plant_parameters(&p);
    assert!(params.len() >= 60, "only {} parameters", params.len());
    // Instantiated (no fmi2GetReal before initialization mode): min and max
    // accepted, then a mark of each parameter, then both refusals; the marks
    // are read back below, so a refused value that was stored shows
    for (name, start, min, max) in &params {
        assert_eq!(p.set(name, *min), OK, "{name} = min {min} refused");
        assert_eq!(p.set(name, *max), OK, "{name} = max {max} refused");
        assert_eq!(p.set(name, mark(*start, *min, *max)), OK, "{name}");
        refuse_both_sides(&p, name, *min, *max, &|| {});
    }
    p.enter(3.5);
    for (name, start, min, max) in &params {
        assert_eq!(
            p.get(name),
            mark(*start, *min, *max),
            "{name}: a value refused in Instantiated was kept"
        );
    }
    // initialization mode: read back right after each refusal
    for (name, start, min, max) in &params {
        let m = mark(*start, *min, *max);
        refuse_both_sides(&p, name, *min, *max, &|| {
            assert_eq!(
                p.get(name),
                m,
                "{name}: a value refused in initialization mode was kept"
            );
        });
        assert_eq!(p.set(name, *start), OK);
        assert_eq!(p.get(name), *start);
    }
    assert_eq!(p.exit(), OK, "{}", p.sink.last_error());
}

#[test]
fn a_refused_brake_torque_keeps_the_previous_one() {
    let p = instance("CrashPlant", false);
    assert_eq!(p.init(3.5), OK);
    assert_eq!(p.set("brake_torque_fR", 100.0), OK);
    for bad in [-100.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(p.set("brake_torque_fR", bad), ERROR, "{bad} accepted");
        let e = p.sink.last_error();
        assert!(e.contains("brake_torque_fR"), "{e}");
        assert_eq!(p.get("brake_torque_fR"), 100.0);
    }
    assert_eq!(p.step(0.0, 1e-3), OK);
    assert_eq!(p.get("brake_torque_fR"), 100.0);
}

#[test]
fn categories_narrow_what_logging_on_at_instantiation_enabled() {
    let p = instance("CrashPlant", true);
    let v0 = 90.0 / 3.6;
    // before narrowing: every call is logged
    assert_eq!(p.set("v0", v0), OK);
    assert!(p.lines().iter().any(|(_, c, _)| c == "logCalls"));
    assert_eq!(p.debug_logging(true, &["logWarnings"]), OK);
    let from = p.lines().len();
    assert_eq!(p.set("d0", 1.5 * v0), OK);
    assert_eq!(p.init(2.0), OK);
    let h = 1e-3;
    for k in 0..1600 {
        assert!(p.step(k as f64 * h, h) <= 1, "{}", p.sink.last_error());
    }
    let after: Vec<_> = p.lines()[from..].to_vec();
    // the impact above 85 km/h is warned under logWarnings; the calls and
    // the plant's events (logEvents) are not logged any more
    assert!(
        after
            .iter()
            .any(|(s, c, m)| *s == 1 && c == "logWarnings" && m.contains("km/h")),
        "{after:?}"
    );
    assert!(
        after.iter().all(|(_, c, _)| c == "logWarnings"),
        "{:?}",
        after.iter().map(|(_, c, _)| c).collect::<Vec<_>>()
    );
}

#[test]
fn active_suspension_starts_on_the_measured_speed_and_says_so() {
    let s = instance("ActiveSuspension", true);
    assert_eq!(s.set_int("mode", 2), OK);
    s.enter(3.0);
    assert_eq!(s.get("impact_speed"), 0.0);
    assert_eq!(s.exit(), OK);
    let init: Vec<String> = s
        .lines()
        .into_iter()
        .filter(|(_, c, _)| c == "logEvents")
        .map(|(_, _, m)| m)
        .collect();
    assert!(
        init.iter()
            .any(|m| m.contains("mode 2 under-pitch") && m.contains("measured vehicle_speed")),
        "{init:?}"
    );
    // the measured speed schedules the target (70 km/h: the schedule's knee
    // asks more than the actuators hold, the most nose-up target applies)
    let vr = s.vr("vehicle_speed");
    let v = 70.0 / 3.6;
    unsafe { (s.api.set_real)(s.c, &vr, 1, &v) };
    assert_eq!(s.step(0.0, 1e-3), OK);
    assert!(s.get("pitch_target") < 0.0);

    let a = instance("ActiveSuspension", true);
    assert_eq!(a.set("impact_speed", 55.0 / 3.6), OK);
    assert_eq!(a.init(3.0), OK);
    assert!(
        a.lines()
            .iter()
            .any(|(_, _, m)| m.contains("mode 1 anti-pitch") && m.contains("55.0 km/h")),
        "{:?}",
        a.lines()
    );
}

/// The FMUs users get hold the project's models only: the layer's
/// conformance model is neither selectable nor named by their library, and
/// none of its code is in it (it has a library of its own).
#[test]
fn the_shipped_library_holds_no_test_model() {
    let conformance = fmi2_example_models::conformance::entry();
    let lib = common::release_library();
    let bytes = std::fs::read(&lib).unwrap();
    let marker = b"Fault injection for conformance tests";
    assert!(
        !bytes.windows(marker.len()).any(|w| w == marker),
        "{} holds the conformance model",
        lib.display()
    );
    let own = std::fs::read(common::conformance_library()).unwrap();
    assert!(own.windows(marker.len()).any(|w| w == marker));
    assert!(vdcs_crash::project_models()
        .iter()
        .all(|e| e.identifier != conformance.identifier));
    let dahlquist = b"Dahlquist test equation";
    assert!(!bytes.windows(dahlquist.len()).any(|w| w == dahlquist));
    for (u, api) in fmus() {
        let sink = Box::<LogSink>::default();
        let cb = callbacks(&sink);
        let g = CString::new(conformance.guid.as_str()).unwrap();
        let resources = u.resource_uri();
        let c = unsafe {
            (api.instantiate)(
                c"x".as_ptr(),
                fmi2_export::fmi2::types::FMI2_CO_SIMULATION,
                g.as_ptr(),
                resources.as_ptr(),
                &cb,
                0,
                0,
            )
        };
        assert!(
            c.is_null(),
            "{} instantiated the conformance model",
            u.identifier
        );
        let e = sink.last_error();
        assert!(e.contains("none of this binary's models"), "{e}");
        assert!(!e.contains(conformance.identifier), "{}: {e}", u.identifier);
        assert!(
            !e.contains(fmi2_example_models::dahlquist::IDENTIFIER),
            "{e}"
        );
        for m in vdcs_crash::project_models() {
            assert!(e.contains(m.identifier), "{e}");
        }
    }
}
