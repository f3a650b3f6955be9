//! FMI 2.0's logger callback is C-variadic; Rust can't define one on
//! stable, so the master's logger (src/master/logger.c) is compiled from C
//! into a static library linked into this crate (the study binary and the
//! tests use the master through it).

fn main() {
    println!("cargo:rerun-if-changed=src/master/logger.c");
    println!("cargo:rerun-if-changed=build.rs");
    cc::Build::new()
        .file("src/master/logger.c")
        .warnings(true)
        .compile("vdcs_master_logger");
}
