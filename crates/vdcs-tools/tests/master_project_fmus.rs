//! The master on the project's own packed FMUs (built from the sources by
//! the test), coupled with each other and with the C fixture FMU.

// The helpers shared with the FMU library's tests (crates/test-fmus).
use vdcs_test_fmus as common;

use vdcs_tools::master::{ffi, Error, Fmu, Port, Slave, System};

#[test]
fn abs_controller_brakes_a_rolling_wheel_and_releases_a_locked_one() {
    let dir = common::project_fmus();
    let fmu = Fmu::load(&dir.join("AbsController.fmu")).unwrap();
    assert_eq!(fmu.info.model_identifier, "AbsController");
    let mut abs = Slave::instantiate(&fmu, "abs", false).unwrap();
    abs.setup_experiment(0.0, None).unwrap();
    abs.enter_initialization_mode().unwrap();
    abs.exit_initialization_mode().unwrap();
    let r = abs.get_by_name("wheel_radius").unwrap();
    let v = 20.0;
    abs.set_by_name("vehicle_speed", v).unwrap();
    // fR, fL roll freely (slip 0): the ABS applies; rR, rL are locked
    // (slip 1): it releases.
    for (c, w) in [("fR", v / r), ("fL", v / r), ("rR", 0.0), ("rL", 0.0)] {
        abs.set_by_name(&format!("wheel_speed_{c}"), w).unwrap();
    }
    let h = 1e-3;
    for k in 0..100 {
        abs.do_step(k as f64 * h, h).unwrap();
    }
    let front = abs.get_by_name("brake_torque_fR").unwrap();
    let rear = abs.get_by_name("brake_torque_rR").unwrap();
    let max_front = abs.get_by_name("max_torque_front").unwrap();
    assert!(
        front > 0.5 * max_front && front <= max_front * (1.0 + 1e-12),
        "front {front} of {max_front}"
    );
    assert!(rear < 1e-6 * max_front, "rear {rear}");
    abs.terminate().unwrap();
}

#[test]
fn a_c_fmu_feeds_a_rust_fmu() {
    // Names differ, so the connection is explicit; the signal is
    // meaningless physically (a torque read as a pitch angle) but large
    // and of known sign, which is what the check needs.
    let dir = common::project_fmus();
    let scratch = common::scratch("master_mixed");
    let asf = Fmu::load(&dir.join("ActiveSuspension.fmu")).unwrap();
    let brake = Fmu::load(&common::build_third_party_fmu(&scratch, None)).unwrap();
    let mut sys = System::new(vec![
        Slave::instantiate(&asf, "suspension", false).unwrap(),
        Slave::instantiate(&brake, "brake", false).unwrap(),
    ])
    .unwrap();
    sys.connect(
        &Port::new("brake", "torque_front"),
        &Port::new("suspension", "pitch"),
    )
    .unwrap();
    sys.slave_mut("brake")
        .unwrap()
        .set_by_name("v", 10.0)
        .unwrap();
    sys.slave_mut("suspension")
        .unwrap()
        .set_by_name("mode", 1.0)
        .unwrap();
    sys.initialize(0.0, None).unwrap();
    for k in 0..200 {
        sys.step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    // The brake's torque (~2000) reached the suspension as a huge nose-down
    // "pitch": anti-pitch pushes the front up at its force limit.
    let f = sys
        .slave("suspension")
        .unwrap()
        .get_by_name("as_force_fR")
        .unwrap();
    let fmax = sys
        .slave("suspension")
        .unwrap()
        .get_by_name("force_max")
        .unwrap();
    assert!(f > 0.5 * fmax, "front force {f} of {fmax}");
    sys.terminate().unwrap();
}

#[test]
fn first_inputs_are_the_outputs_after_initialization_or_zero_on_request() {
    use vdcs_tools::master::FirstInputs;
    let dir = common::project_fmus();
    let scratch = common::scratch("master_first_inputs");
    let plant = Fmu::load(&dir.join("CrashPlant.fmu")).unwrap();
    let brake = Fmu::load(&common::build_third_party_fmu(&scratch, None)).unwrap();
    let decay: f64 = (-1e-3 / 0.01f64).exp();
    for (mode, late_steps) in [(FirstInputs::Outputs, 0), (FirstInputs::Zero, 1)] {
        let mut sys = System::new(vec![
            Slave::instantiate(&plant, "plant", false).unwrap(),
            Slave::instantiate(&brake, "brake", false).unwrap(),
        ])
        .unwrap();
        sys.set_first_inputs(mode);
        sys.connect(
            &Port::new("plant", "vehicle_speed"),
            &Port::new("brake", "v"),
        )
        .unwrap();
        sys.slave_mut("plant")
            .unwrap()
            .set_by_name("v0", 20.0)
            .unwrap();
        sys.slave_mut("plant")
            .unwrap()
            .set_by_name("d0", 1000.0)
            .unwrap();
        sys.initialize(0.0, None).unwrap();
        for k in 0..10 {
            sys.step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        // The brake sees 20 m/s (> v_off) from the first step, or from the
        // second when the first inputs are zero.
        let t = sys
            .slave("brake")
            .unwrap()
            .get_by_name("torque_front")
            .unwrap();
        let expect = 2000.0 * (1.0 - decay.powi(10 - late_steps));
        assert!((t - expect).abs() < 1e-9, "{mode:?}: {t} vs {expect}");
    }
}

#[test]
fn a_refused_step_is_a_step_error_with_its_time_and_size() {
    let dir = common::project_fmus();
    let fmu = Fmu::load(&dir.join("AbsController.fmu")).unwrap();
    let mut abs = Slave::instantiate(&fmu, "abs", false).unwrap();
    abs.setup_experiment(0.0, None).unwrap();
    abs.enter_initialization_mode().unwrap();
    abs.exit_initialization_mode().unwrap();
    let e = abs.do_step(0.0, -1.0).unwrap_err();
    match &e {
        Error::Step {
            instance,
            time,
            step,
            status,
            ..
        } => {
            assert_eq!(instance, "abs");
            assert_eq!((*time, *step), (0.0, -1.0));
            assert!(*status >= ffi::DISCARD, "{status}");
        }
        other => panic!("not a Step error: {other:?}"),
    }
    assert!(
        e.to_string()
            .starts_with("abs: fmi2DoStep(t = 0, h = -1) returned fmi2"),
        "{e}"
    );
    let e = abs.set_by_name("no_such_input", 1.0).unwrap_err();
    assert!(matches!(e, Error::UnknownVariable { .. }), "{e:?}");
}
