//! Pack the FMI layer's example models (the conformance model, Dahlquist)
//! into DIR/<id>.fmu and, as FMI 3.0, DIR/fmi3/<id>.fmu: the FMUs of the
//! layer's Python tests (crates/fmi2-export/tests/python), built from the
//! example libraries of this binary's profile (built first when stale).
//!
//! `cargo run --release -p fmi2-export-testing --bin pack-examples -- DIR`

use std::path::PathBuf;

fn main() {
    let mut args = std::env::args_os().skip(1);
    let (Some(dir), None) = (args.next(), args.next()) else {
        eprintln!("usage: pack-examples DIR");
        std::process::exit(2);
    };
    let dir = PathBuf::from(dir);
    for (e, fmu) in fmi2_export_testing::pack(fmi2_export_testing::example_models(), &dir) {
        println!("wrote {} (GUID {})", fmu.display(), e.guid);
    }
    let fmi3 = dir.join("fmi3");
    for (e, _, fmu) in fmi2_export_testing::pack3(fmi2_export_testing::example_models3(), &fmi3) {
        println!(
            "wrote {} (FMI 3.0, instantiationToken {})",
            fmu.display(),
            e.instantiation_token
        );
    }
}
