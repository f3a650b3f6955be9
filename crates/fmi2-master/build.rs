//! FMI 2.0's logger callback is C-variadic; Rust can't define one on
//! stable, so the master's logger (src/logger.c) is compiled from C
//! into a static library linked into this crate (every user of the master links it
//! through this crate).

fn main() {
    println!("cargo:rerun-if-changed=src/logger.c");
    println!("cargo:rerun-if-changed=build.rs");
    cc::Build::new()
        .file("src/logger.c")
        .warnings(true)
        .compile("vdcs_master_logger");
}
