//! The FMI 3.0 contract through the C ABI of the example models packed as
//! FMI 3.0 FMUs: the state table, the variable rules, hostile calls (wrong
//! token, unknown value references, wrong states, NULL, an FMI 2.0
//! instance passed as an FMI 3.0 one), the logging rules of 3.0 (nothing
//! with loggingOn = false, categories narrowing) and serialized FMU states
//! restoring bit for bit.

use fmi2_example_models::conformance::{self as test_model, vr};
use fmi2_export::description::xml3::{value_reference, TIME_VALUE_REFERENCE};
use fmi2_export::description::VarType;
use fmi2_export::fmi3::types::*;
use fmi2_export_testing::fmi3::{
    log_message, serialized_states_restore_bit_for_bit, unpack3, Inst, Sink, Unpacked3, DISCARD,
    ERROR, OK,
};
use std::ffi::{c_void, CString};
use std::ptr::{null, null_mut};

/// The example models as FMI 3.0 FMUs, packed and unpacked once.
fn unpacked() -> &'static [Unpacked3] {
    static U: std::sync::OnceLock<Vec<Unpacked3>> = std::sync::OnceLock::new();
    U.get_or_init(|| {
        let packed = fmi2_export_testing::pack_examples3("fmi3-contract");
        unpack3(
            packed,
            &fmi2_export_testing::scratch("fmi3-contract-unpacked"),
        )
    })
}

/// The unpacked example `id`.
fn example(id: &str) -> &'static Unpacked3 {
    unpacked()
        .iter()
        .find(|u| u.entry.identifier == id)
        .unwrap_or_else(|| panic!("{id} is an example"))
}

/// An instance of the conformance model logging only errors.
fn conformance() -> Inst {
    let i = Inst::new(example(test_model::IDENTIFIER), false);
    i.errors_only();
    i
}

const fn int(r: u32) -> u32 {
    value_reference(VarType::Integer, r)
}
const fn boolean(r: u32) -> u32 {
    value_reference(VarType::Boolean, r)
}
const fn string(r: u32) -> u32 {
    value_reference(VarType::String, r)
}

#[test]
fn wrong_token_null_and_fmi2_handles_are_refused() {
    let i = conformance();
    let api = i.api;
    unsafe {
        let other = CString::new(test_model::entry().guid.clone()).unwrap();
        let sink = Sink::default();
        let env = &sink as *const Sink as *mut c_void;
        let c = (api.instantiate)(
            c"x".as_ptr(),
            other.as_ptr(),
            null(),
            0,
            1,
            0,
            0,
            null(),
            0,
            env,
            Some(log_message),
            None,
        );
        assert!(c.is_null(), "the FMI 2.0 GUID is not the 3.0 token");
        assert!(
            sink.last().contains("instantiationToken"),
            "{}",
            sink.last()
        );
        // NULL token and NULL name: refused without a crash, and, with
        // loggingOn = false, without a call of the logger
        let n = sink.count();
        let c = (api.instantiate)(
            null(),
            null(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            env,
            Some(log_message),
            None,
        );
        assert!(c.is_null());
        assert_eq!(sink.count(), n, "logged with loggingOn = false");
        // NULL instance everywhere
        let mut x = 0.0;
        assert_eq!((api.enter_init)(null_mut(), 0, 0.0, 0.0, 0, 0.0), ERROR);
        assert_eq!((api.get_float64)(null_mut(), &0, 1, &mut x, 1), ERROR);
        let (mut a, mut b, mut e) = (false, false, false);
        assert_eq!(
            (api.do_step)(null_mut(), 0.0, 0.1, 0, &mut a, &mut b, &mut e, &mut x),
            ERROR
        );
        (api.free_instance)(null_mut());
        // an fmi2Component of the same library is no fmi3Instance, and the
        // other way round
        let guid = CString::new(test_model::entry().guid.clone()).unwrap();
        let cb = fmi2_export::fmi2::types::Fmi2CallbackFunctions {
            logger: None,
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: null_mut(),
        };
        let c2 = (api.fmi2_instantiate)(
            c"two".as_ptr(),
            1,
            guid.as_ptr(),
            c"file:///tmp".as_ptr(),
            &cb,
            0,
            0,
        );
        assert!(!c2.is_null());
        assert_eq!((api.enter_init)(c2, 0, 0.0, 0.0, 0, 0.0), ERROR);
        (api.free_instance)(c2); // ignored: not ours
        assert_eq!((api.fmi2_enter_init)(i.c), ERROR);
        (api.fmi2_free_instance)(i.c); // ignored: not a 2.0 instance
        assert_eq!(
            (api.fmi2_enter_init)(c2),
            OK,
            "the 2.0 instance still works"
        );
        (api.fmi2_free_instance)(c2);
    }
    i.init(None);
    assert_eq!(
        i.float64(TIME_VALUE_REFERENCE),
        0.0,
        "the 3.0 instance survived"
    );
}

#[test]
fn the_state_table_refuses_and_changes_nothing() {
    let i = conformance();
    let api = i.api;
    unsafe {
        let mut x = 7.0;
        i.refused(
            (api.get_float64)(i.c, &vr::X, 1, &mut x, 1),
            "not allowed in state Instantiated",
        );
        assert_eq!(x, 7.0, "a refused read wrote its array");
        i.refused((api.exit_init)(i.c), "not allowed in state Instantiated");
        i.refused(
            (api.enter_event_mode)(i.c),
            "fmi3EnterEventMode: illegal call sequence: not allowed in state Instantiated",
        );
        i.refused(i.step(0.0, 0.1).0, "not allowed in state Instantiated");
        // a refused set among valid ones sets nothing
        let refs = [vr::K, vr::U];
        i.refused(
            (api.set_float64)(i.c, refs.as_ptr(), 2, [5.0, f64::NAN].as_ptr(), 2),
            "not a finite number",
        );
        i.refused(
            (api.set_float64)(i.c, refs.as_ptr(), 2, [5.0, 1.0].as_ptr(), 1),
            "nValues = 1",
        );
        i.refused((api.set_float64)(i.c, &vr::X, 1, &1.0, 1), "may not be set");
        i.refused(
            (api.set_int32)(i.c, &vr::STEP_LIMIT, 1, &3, 1),
            "no Int32 variable has value reference 0",
        );
        i.refused(
            (api.set_float64)(i.c, &TIME_VALUE_REFERENCE, 1, &1.0, 1),
            "independent variable",
        );
        i.refused(
            (api.set_float64)(i.c, null(), 1, &1.0, 1),
            "valueReferences[] is NULL",
        );
        assert_eq!(
            (api.set_float64)(i.c, null(), 0, null(), 0),
            OK,
            "empty arrays may be NULL"
        );
    }
    i.init(Some(1.0));
    assert_eq!(i.float64(vr::K), 2.0, "a refused call set k");
    assert_eq!(i.float64(vr::U), 1.0);
    unsafe {
        i.refused((api.enter_event_mode)(i.c), "hasEventMode = false");
        let mut u = 0u64;
        i.refused(
            (api.get_uint64)(i.c, &vr::X, 1, &mut u, 1),
            "no UInt64 variable",
        );
        i.refused((api.set_float64)(i.c, &vr::K, 1, &4.0, 1), "may not be set");
        let mut st: Fmi3FmuState = null_mut();
        i.refused((api.get_state)(i.c, null_mut()), "FMUState is NULL");
        assert_eq!((api.get_state)(i.c, &mut st), OK);
        let mut junk = [0xdead_beefu64; 8];
        i.refused(
            (api.set_state)(i.c, junk.as_mut_ptr() as Fmi3FmuState),
            "is not an FMU state",
        );
        i.refused((api.set_state)(i.c, i.c), "is not an FMU state");
        assert_eq!((api.free_state)(i.c, &mut st), OK);
        assert!(st.is_null());
        let (mut ev, mut tm, mut er) = (false, false, false);
        i.refused(
            (api.do_step)(i.c, 0.0, 0.1, 0, &mut ev, &mut tm, &mut er, null_mut()),
            "lastSuccessfulTime is NULL",
        );
    }
    assert_eq!(
        i.float64(TIME_VALUE_REFERENCE),
        0.0,
        "the refused step advanced time"
    );
    let (s, term, last) = i.step(0.0, 0.25);
    assert_eq!((s, term, last), (OK, false, 0.25));
    i.refused(i.step(0.5, 0.25).0, "does not match");
    i.refused(i.step(0.25, 1.0).0, "past the stop time");
    unsafe {
        assert_eq!((api.terminate)(i.c), OK);
        i.refused((api.terminate)(i.c), "not allowed in state Terminated");
        assert_eq!((api.reset)(i.c), OK);
    }
    i.init(None);
    assert_eq!(i.float64(vr::X), 0.0, "reset went back to the start values");
}

#[test]
fn discard_asks_to_terminate_and_an_injected_panic_is_an_error() {
    let i = conformance();
    let api = i.api;
    unsafe {
        assert_eq!((api.set_int32)(i.c, &int(vr::STEP_LIMIT), 1, &2, 1), OK);
    }
    i.init(None);
    assert_eq!(i.step(0.0, 0.25).0, OK);
    assert_eq!(i.step(0.25, 0.25).0, OK);
    let (s, term, last) = i.step(0.5, 0.25);
    assert_eq!((s, term, last), (DISCARD, true, 0.5), "{}", i.sink.last());
    i.refused(i.step(0.5, 0.25).0, "not allowed in state StepDiscarded");
    assert_eq!(i.float64(TIME_VALUE_REFERENCE), 0.5);
    unsafe {
        assert_eq!((api.terminate)(i.c), OK);
        assert_eq!((api.reset)(i.c), OK);
    }
    i.init(None);
    unsafe {
        assert_eq!((api.set_int32)(i.c, &int(vr::FAULT), 1, &2, 1), OK);
    }
    let hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(|_| {}));
    let (s, _, last) = i.step(0.0, 0.1);
    std::panic::set_hook(hook);
    i.refused(s, "internal error (panic)");
    assert_eq!(
        last, 0.0,
        "lastSuccessfulTime written after the failed step"
    );
    assert!(i.float64(vr::X).is_finite(), "values readable in Error");
    i.refused(i.step(0.0, 0.1).0, "not allowed in state Error");
    unsafe {
        assert_eq!((api.reset)(i.c), OK);
    }
    i.init(None);
    assert_eq!(i.step(0.0, 0.1).0, OK);
}

#[test]
fn booleans_are_bytes_and_strings_copied() {
    let i = conformance();
    let api = i.api;
    unsafe {
        // any non-zero byte is true (a C master may hand over 2)
        assert_eq!((api.set_boolean)(i.c, &boolean(vr::HOLD), 1, &2u8, 1), OK);
        let label = CString::new("50% lag").unwrap();
        assert_eq!(
            (api.set_string)(i.c, &string(vr::LABEL), 1, &label.as_ptr(), 1),
            OK
        );
        drop(label);
        i.refused(
            (api.set_string)(i.c, &string(vr::LABEL), 1, &null(), 1),
            "a string value is NULL",
        );
    }
    i.init(None);
    unsafe {
        let mut b = [7u8; 2];
        let refs = [boolean(vr::HOLD), boolean(vr::POSITIVE)];
        assert_eq!(
            (api.get_boolean)(i.c, refs.as_ptr(), 2, b.as_mut_ptr(), 2),
            OK
        );
        assert_eq!(b[0], 1, "true is written as 1");
        assert!(b[1] <= 1);
        let mut s: Fmi3String = null();
        assert_eq!((api.get_string)(i.c, &string(vr::LABEL), 1, &mut s, 1), OK);
        assert_eq!(std::ffi::CStr::from_ptr(s).to_str().unwrap(), "50% lag");
    }
}

#[test]
fn logging_follows_the_3_0_rules() {
    // loggingOn = false: never called, not even for errors
    let quiet = Inst::new(example(test_model::IDENTIFIER), false);
    unsafe {
        assert_eq!((quiet.api.exit_init)(quiet.c), ERROR);
    }
    assert_eq!(
        quiet.sink.count(),
        0,
        "the logger was called with loggingOn = false"
    );
    // loggingOn = true: every category, the calls included
    let loud = Inst::new(example(test_model::IDENTIFIER), true);
    unsafe {
        assert_eq!((loud.api.exit_init)(loud.c), ERROR);
    }
    let lines = loud.sink.lines.lock().unwrap().clone();
    assert!(lines
        .iter()
        .any(|l| l.1 == "logCalls" && l.2.starts_with("fmi3ExitInitializationMode")));
    assert!(lines
        .iter()
        .any(|l| l.1 == "logStatusError" && l.0 == ERROR));
    // categories narrow: only errors
    loud.errors_only();
    let n = loud.sink.count();
    unsafe {
        assert_eq!((loud.api.exit_init)(loud.c), ERROR);
    }
    let lines = loud.sink.lines.lock().unwrap().clone();
    assert_eq!(lines.len(), n + 1, "only the error: {:?}", &lines[n..]);
    assert_eq!(lines[n].1, "logStatusError");
    unsafe {
        let bad = [c"noSuchCategory".as_ptr()];
        loud.refused(
            (loud.api.set_debug_logging)(loud.c, 1, 1, bad.as_ptr()),
            "unknown log category",
        );
    }
}

/// Every example: a state serialized half way restores the rest of the
/// run bit for bit in a second instance; corrupted bytes and the bytes of
/// the other example are refused.
#[test]
fn serialized_states_restore_bit_for_bit_in_every_example() {
    let all = unpacked();
    for u in all {
        let other = all
            .iter()
            .find(|o| o.entry.identifier != u.entry.identifier);
        serialized_states_restore_bit_for_bit(u, other);
    }
}
