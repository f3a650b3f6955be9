//! The FMI 3.0 contract through the C ABI of the project's packed FMI 3.0
//! FMUs: serialized FMU states restoring bit for bit (and refused when
//! corrupted or of another model), instances on threads. The contract on
//! the layer's example models -- the state table, hostile calls, the
//! logging rules -- is crates/fmi2-export/tests/fmi3_contract.rs.

use vdcs_test_fmus as common;

use fmi2_export::description::VarType;
use fmi2_export_testing::fmi3::{serialized_states_restore_bit_for_bit, Inst, Unpacked3, OK};

/// Every project FMI 3.0 model, packed and unpacked once.
fn unpacked() -> &'static [Unpacked3] {
    static U: std::sync::OnceLock<Vec<Unpacked3>> = std::sync::OnceLock::new();
    U.get_or_init(|| common::fmi3::unpack_project3("fmi3-contract"))
}

/// Every model: a state serialized half way restores the rest of the run
/// bit for bit in a second instance; corrupted bytes and the bytes of
/// another model are refused.
#[test]
fn serialized_states_restore_bit_for_bit_in_every_model() {
    let all = unpacked();
    assert!(all.len() >= 3, "the three project models");
    for u in all {
        let other = all
            .iter()
            .find(|o| o.entry.identifier != u.entry.identifier);
        serialized_states_restore_bit_for_bit(u, other);
    }
}

/// Four FMI 3.0 instances of the plant stepping on four threads give, bit
/// for bit, what one instance gives alone (the library has no global
/// mutable state; every instance owns its own).
#[test]
fn instances_on_four_threads_give_the_bits_of_one_alone() {
    let plant = unpacked()
        .iter()
        .find(|u| u.entry.identifier == "CrashPlant")
        .expect("the plant is packed");
    let md = plant.entry.description;
    let h = md.default_experiment.step_size;
    let reals: Vec<u32> = md
        .variables_of(VarType::Real)
        .map(|v| v.value_reference)
        .collect();
    let run = || -> Vec<u64> {
        let i = Inst::new(plant, false);
        i.init(None);
        let mut out = Vec::new();
        for k in 0..300 {
            assert_eq!(i.step(k as f64 * h, h).0, OK);
        }
        out.extend(i.float64_bits(&reals));
        out
    };
    let alone = run();
    std::thread::scope(|s| {
        let threads: Vec<_> = (0..4).map(|_| s.spawn(run)).collect();
        for t in threads {
            assert_eq!(t.join().unwrap(), alone, "a thread's run differs");
        }
    });
}
