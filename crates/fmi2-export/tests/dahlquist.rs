//! The export layer's second example model, the Reference-FMUs' Dahlquist
//! test equation der(x) = -k x, through the C ABI of its packed FMU: the
//! values a master reads are the forward Euler solution x0 (1 - k dt)^n of
//! the model's fixed 0.1 s solver step, bit for bit, and within that
//! scheme's error bound x0 k^2 dt t / 2 of the analytic x0 exp(-k t).

use fmi2_export_testing as common;

use fmi2_example_models::dahlquist::{self, substeps, IDENTIFIER};
use fmi2_export::fmi2::types::*;
use fmi2_master::abi::{load, Inst, Unpacked};

fn dahlquist() -> &'static Unpacked {
    static U: std::sync::OnceLock<Vec<Unpacked>> = std::sync::OnceLock::new();
    U.get_or_init(|| common::unpack_examples("dahlquist"))
        .iter()
        .find(|u| u.identifier == IDENTIFIER)
        .expect("Dahlquist is packed with the layer's examples")
}

/// The value reference of a Dahlquist variable, from the model's table.
fn vr(name: &str) -> u32 {
    dahlquist::vr(name).unwrap_or_else(|| panic!("Dahlquist has no variable {name}"))
}

fn real(i: &Inst, vr: u32) -> f64 {
    let mut x = f64::NAN;
    i.check("fmi2GetReal", unsafe {
        (i.api.get_real)(i.c, &vr, 1, &mut x)
    });
    x
}

/// Values of x after each of `steps` communication steps of `h`.
fn simulate(k: f64, x0: f64, h: f64, steps: usize) -> Vec<f64> {
    let u = dahlquist();
    let api = unsafe { load(&u.so) };
    let i = Inst::new(api, u, "dahlquist");
    let stop = h * steps as f64;
    unsafe {
        i.check(
            "fmi2SetupExperiment",
            (api.setup_experiment)(i.c, FMI2_FALSE, 0.0, 0.0, FMI2_TRUE, stop),
        );
        i.check("fmi2SetReal", (api.set_real)(i.c, &vr("k"), 1, &k));
        i.check("fmi2SetReal", (api.set_real)(i.c, &vr("x0"), 1, &x0));
        i.check(
            "fmi2EnterInitializationMode",
            (api.enter_initialization_mode)(i.c),
        );
        i.check(
            "fmi2ExitInitializationMode",
            (api.exit_initialization_mode)(i.c),
        );
    }
    assert_eq!(real(&i, vr("x")), x0);
    (0..steps)
        .map(|n| {
            let t = n as f64 * h;
            let s = unsafe { (api.do_step)(i.c, t, h, FMI2_TRUE) };
            assert_eq!(s, Status::Ok as i32, "fmi2DoStep at t = {t}");
            let x = real(&i, vr("x"));
            assert_eq!(real(&i, vr("der(x)")), -k * x);
            x
        })
        .collect()
}

#[test]
fn x_is_the_euler_solution_and_near_the_analytic_one() {
    for (k, x0, h, steps) in [
        (1.0, 1.0, 0.1, 100),
        (0.5, 2.0, 0.25, 40),
        (4.0, -3.0, 0.01, 300),
    ] {
        let xs = simulate(k, x0, h, steps);
        let subs = substeps(h);
        let dt = h / subs as f64;
        let mut euler = x0;
        for (n, x) in xs.iter().enumerate() {
            for _ in 0..subs {
                euler += dt * (-k * euler);
            }
            assert_eq!(*x, euler, "k {k} h {h}: step {n}");
            let t = (n + 1) as f64 * h;
            let exact = x0 * (-k * t).exp();
            let bound = x0.abs() * k * k * dt * t / 2.0;
            assert!(
                (x - exact).abs() <= bound,
                "k {k} t {t}: x {x}, analytic {exact}, Euler bound {bound}"
            );
        }
    }
}

#[test]
fn a_rate_outside_the_range_is_refused_and_the_old_one_kept() {
    let u = dahlquist();
    let api = unsafe { load(&u.so) };
    let i = Inst::new(api, u, "dahlquist-range");
    let k = 11.0;
    let s = unsafe { (api.set_real)(i.c, &vr("k"), 1, &k) };
    assert_eq!(s, Status::Error as i32);
    assert!(
        i.sink.last_error().contains("max"),
        "{}",
        i.sink.last_error()
    );
    unsafe {
        let setup = (api.setup_experiment)(i.c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0);
        i.check("fmi2SetupExperiment", setup);
        let enter = (api.enter_initialization_mode)(i.c);
        i.check("fmi2EnterInitializationMode", enter);
    }
    assert_eq!(real(&i, vr("k")), 1.0);
}
