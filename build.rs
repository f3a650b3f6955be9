fn main() {
    // ---- study helper section (src/master): the master's C logger ----
    // FMI 2.0's logger callback is C-variadic; Rust can't define one on
    // stable, so it is compiled from C and linked into the rlib.
    println!("cargo:rerun-if-changed=src/master/logger.c");
    cc::Build::new()
        .file("src/master/logger.c")
        .warnings(true)
        .compile("vdcs_master_logger");
    // ---- end of study helper section ----
}
