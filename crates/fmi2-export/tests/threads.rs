//! Several instances in one process, stepping on different threads at once,
//! through the C ABI of a packed FMU (dlopen), from two copies of the
//! library: there is no global mutable state to share or to corrupt.

use fmi2_export_testing as common;

use fmi2_example_models::conformance::{self, vr};
use fmi2_export::fmi2::types::*;
use fmi2_master::abi::{load, Functions};
use std::ffi::CString;

/// Run the lag with rate k for n steps of h; final x.
fn run(api: Functions, guid: &str, k: f64, n: usize, h: f64) -> f64 {
    let name = CString::new(format!("k{k}")).unwrap();
    let guid = CString::new(guid).unwrap();
    let res = c"file:///nonexistent/resources";
    let cb = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    unsafe {
        let c = (api.instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            res.as_ptr(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!((api.setup_experiment)(c, 0, 0.0, 0.0, 1, n as f64 * h), 0);
        assert_eq!((api.set_real)(c, &vr::K, 1, &k), 0);
        assert_eq!((api.enter_initialization_mode)(c), 0);
        assert_eq!((api.exit_initialization_mode)(c), 0);
        for i in 0..n {
            assert_eq!((api.do_step)(c, i as f64 * h, h, 1), 0);
        }
        let mut x = 0.0;
        assert_eq!((api.get_real)(c, &vr::X, 1, &mut x), 0);
        (api.free_instance)(c);
        x
    }
}

#[test]
fn instances_step_concurrently_on_threads() {
    let e = conformance::entry();
    let (_, fmu) = common::pack_examples("threads")
        .into_iter()
        .find(|(x, _)| x.identifier == e.identifier)
        .unwrap();
    let base = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("threads-unpacked");
    let a = common::unpack(&fmu, &base.join("a"));
    let b = common::unpack(&fmu, &base.join("b"));
    let so = |d: &std::path::Path| {
        d.join("binaries/linux64")
            .join(format!("{}.so", e.identifier))
    };
    let apis = unsafe { [load(&so(&a)), load(&so(&b))] };
    let (n, h) = (20_000, 1e-4);
    let alone: Vec<f64> = (0..4)
        .map(|i| run(apis[0], &e.guid, 1.0 + i as f64, n, h))
        .collect();
    let together: Vec<f64> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..4)
            .map(|i| {
                let api = apis[i % 2];
                let guid = e.guid.clone();
                s.spawn(move || run(api, &guid, 1.0 + i as f64, n, h))
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    assert_eq!(
        alone.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        together.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    for (i, x) in together.iter().enumerate() {
        let k = 1.0 + i as f64;
        let exact = (1.0 - f64::exp(-k * n as f64 * h)) / k;
        assert!((x - exact).abs() < 1e-12, "k = {k}: {x} vs {exact}");
    }
}
