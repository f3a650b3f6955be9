//! The FMI 2.0 C master (tests/c_master/c_master.c, against the standard's
//! headers) on the layer's example FMUs: every value it reads at the end
//! is bit-identical to the same run done in-process through the Rust API,
//! and the conformance model's lag matches its closed form.

use fmi2_example_models::conformance;
use fmi2_export_testing::c_master::{check, run_c_master};

#[test]
fn c_master_on_the_example_fmus_matches_the_in_process_run() {
    let packed = fmi2_export_testing::pack_examples("c-master");
    assert_eq!(packed.len(), 2, "the conformance model and Dahlquist");
    let dir = fmi2_export_testing::scratch("c-master-unpacked");
    for (e, fmu) in packed {
        check(e, &fmu, &dir.join(e.identifier));
    }
}

#[test]
fn c_master_conformance_values_match_the_closed_form() {
    let e = conformance::entry();
    let u = fmi2_export_testing::unpack_examples("c-master-closed-form")
        .into_iter()
        .find(|u| u.identifier == e.identifier)
        .expect("the conformance model is an example");
    let c = run_c_master(e, &u.dir);
    let x = f64::from_bits(u64::from_str_radix(&c["real 0"], 16).unwrap());
    // the C master sets k = 3.5 and u = 1 (c_master::settings)
    let (k, u, t) = (3.5, 1.0, e.description.default_experiment.stop_time);
    let exact = u / k * (1.0 - f64::exp(-k * t));
    assert!(
        (x - exact).abs() < 1e-12,
        "x({t}) = {x}, closed form {exact}"
    );
    assert_eq!(c["integer 1"], "200");
    assert_eq!(c["string 0"], "100% lag");
}
