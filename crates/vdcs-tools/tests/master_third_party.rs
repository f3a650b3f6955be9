//! The master against an FMU that has nothing of ours in it: a C fixture
//! compiled and zipped by the test, loaded through dlopen.

// The helpers shared with the FMU library's tests (crates/test-fmus).
use vdcs_test_fmus as common;

use vdcs_tools::master::{ffi, Causality, DescriptionError, Error, Fmu, Port, Slave, System};

#[test]
fn couples_two_instances_of_a_c_fmu_with_jacobi_delay() {
    let dir = common::scratch("master_c_fmu");
    let fmu = Fmu::load(&common::build_third_party_fmu(&dir, None)).unwrap();
    assert_eq!(fmu.info.model_identifier, "ThirdPartyBrake");
    let a = Slave::instantiate(&fmu, "a", false).unwrap();
    let b = Slave::instantiate(&fmu, "b", false).unwrap();
    let mut sys = System::new(vec![a, b]).unwrap();
    sys.connect(&Port::new("a", "torque_front"), &Port::new("b", "v"))
        .unwrap();
    sys.slave_mut("a").unwrap().set_by_name("v", 10.0).unwrap();
    sys.slave_mut("b")
        .unwrap()
        .set_by_name("front_torque", 100.0)
        .unwrap();
    sys.initialize(0.0, Some(1.0)).unwrap();
    let h = 1e-3;
    let decay: f64 = (-h / 0.01f64).exp();
    for k in 0..50 {
        sys.step(k as f64 * h, h).unwrap();
        let n = k + 1;
        let ta = sys.slave("a").unwrap().get_by_name("torque_front").unwrap();
        let tb = sys.slave("b").unwrap().get_by_name("torque_front").unwrap();
        assert!(
            (ta - 2000.0 * (1.0 - decay.powi(n))).abs() < 1e-9,
            "step {n}: a = {ta}"
        );
        // b sees a's output of the previous communication point: at the
        // first step that is 0 (below v_off), so b starts one step late.
        let expect_b = 100.0 * (1.0 - decay.powi(n - 1));
        assert!(
            (tb - expect_b).abs() < 1e-9,
            "step {n}: b = {tb}, expected {expect_b}"
        );
    }
    sys.terminate().unwrap();
}

#[test]
fn connections_are_checked_against_the_description() {
    let dir = common::scratch("master_c_fmu_checks");
    let fmu = Fmu::load(&common::build_third_party_fmu(&dir, None)).unwrap();
    let a = Slave::instantiate(&fmu, "a", false).unwrap();
    let b = Slave::instantiate(&fmu, "b", false).unwrap();
    let mut sys = System::new(vec![a, b]).unwrap();
    let e = sys
        .connect(&Port::new("a", "v"), &Port::new("b", "v"))
        .unwrap_err();
    assert!(e.to_string().contains("not an output"), "{e}");
    assert!(
        matches!(&e, Error::NotAnOutput { port, causality } if port == "a.v" && *causality == Causality::Input),
        "{e:?}"
    );
    let e = sys
        .connect(&Port::new("a", "torque_rear"), &Port::new("b", "tau"))
        .unwrap_err();
    assert!(e.to_string().contains("not an input"), "{e}");
    assert!(matches!(e, Error::NotAnInput { .. }), "{e:?}");
    let e = sys
        .connect(&Port::new("a", "nope"), &Port::new("b", "v"))
        .unwrap_err();
    assert!(e.to_string().contains("no variable"), "{e}");
    assert_eq!(
        e,
        Error::UnknownVariable {
            model: "ThirdPartyBrake".into(),
            name: "nope".into()
        }
    );
    sys.connect(&Port::new("a", "torque_rear"), &Port::new("b", "v"))
        .unwrap();
    let e = sys
        .connect(&Port::new("a", "torque_front"), &Port::new("b", "v"))
        .unwrap_err();
    assert!(e.to_string().contains("already fed"), "{e}");
    assert_eq!(
        e,
        Error::AlreadyConnected {
            to: "b.v".into(),
            from: "a.torque_rear".into()
        }
    );
    let e = sys
        .connect(&Port::new("c", "torque_rear"), &Port::new("b", "v"))
        .unwrap_err();
    assert_eq!(e, Error::UnknownComponent { name: "c".into() });
    assert_eq!(sys.unconnected_inputs("a").unwrap(), vec!["v".to_string()]);
}

#[test]
fn a_failing_instantiate_reports_the_fmus_own_message() {
    // The description's GUID differs from the binary's: the C FMU refuses
    // and logs through the variadic logger with a "%s" argument.
    let dir = common::scratch("master_c_fmu_guid");
    let fmu = Fmu::load(&common::build_third_party_fmu(&dir, Some("{other}"))).unwrap();
    let e = Slave::instantiate(&fmu, "x", false)
        .err()
        .expect("instantiate must fail");
    assert!(e.to_string().contains("wrong GUID {other}"), "{e}");
    match e {
        Error::Instantiate {
            instance,
            model,
            messages,
        } => {
            assert_eq!(
                (instance.as_str(), model.as_str()),
                ("x", "ThirdPartyBrake")
            );
            assert!(
                messages.iter().any(|m| m.contains("wrong GUID")),
                "{messages:?}"
            );
        }
        other => panic!("not an Instantiate error: {other:?}"),
    }
}

#[test]
fn a_step_error_carries_the_instance_name() {
    let dir = common::scratch("master_c_fmu_err");
    let fmu = Fmu::load(&common::build_third_party_fmu(&dir, None)).unwrap();
    let mut s = Slave::instantiate(&fmu, "brake", false).unwrap();
    s.set_by_name("tau", -1.0).unwrap();
    s.setup_experiment(0.0, None).unwrap();
    s.enter_initialization_mode().unwrap();
    let err = s.exit_initialization_mode().unwrap_err();
    let e = err.to_string();
    assert!(
        e.contains("brake") && e.contains("tau must be > 0") && e.contains("fmi2Error"),
        "{e}"
    );
    assert!(
        matches!(&err, Error::Status { instance, call: "fmi2ExitInitializationMode", status: ffi::ERROR, messages }
            if instance == "brake" && messages.last().is_some_and(|m| m == "tau must be > 0")),
        "{err:?}"
    );
}

#[test]
fn loading_rejects_what_is_not_an_fmu() {
    let dir = common::scratch("master_not_fmu");
    let p = dir.join("junk.fmu");
    std::fs::write(&p, b"not a zip").unwrap();
    let junk = Fmu::load(&p).err().expect("junk must be refused");
    assert!(
        matches!(&junk, Error::Load { path, .. } if *path == p),
        "{junk:?}"
    );
    let missing = dir.join("missing.fmu");
    let e = Fmu::load(&missing)
        .err()
        .expect("a missing file must be refused");
    assert!(
        matches!(&e, Error::Load { path, .. } if *path == missing),
        "{e:?}"
    );
    // A zip without a modelDescription.xml is a description error.
    let empty = dir.join("empty.fmu");
    zip::ZipWriter::new(std::fs::File::create(&empty).unwrap())
        .finish()
        .unwrap();
    let e = Fmu::load(&empty)
        .err()
        .expect("an empty zip must be refused");
    assert!(
        matches!(
            &e,
            Error::Description {
                reason: DescriptionError::Unreadable(_),
                ..
            }
        ),
        "{e:?}"
    );
}

#[test]
fn every_load_unpacks_into_its_own_folder_removed_on_drop() {
    let dir = common::scratch("master_unpack_dirs");
    let path = common::build_third_party_fmu(&dir, None);
    let loads: Vec<_> = std::thread::scope(|s| {
        let hs: Vec<_> = (0..4)
            .map(|_| s.spawn(|| Fmu::load(&path).unwrap()))
            .collect();
        hs.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let folders: std::collections::HashSet<String> =
        loads.iter().map(|f| f.resource_uri()).collect();
    assert_eq!(folders.len(), 4, "{folders:?}");
    let one = loads[0].resource_uri();
    let local = one
        .trim_start_matches("file://")
        .trim_end_matches("/resources")
        .to_string();
    assert!(std::path::Path::new(&local).exists(), "{local}");
    drop(loads);
    assert!(
        !std::path::Path::new(&local).exists(),
        "{local} left behind"
    );
}
