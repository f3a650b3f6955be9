//! Compiles the C master of the tests (tests/c_master/c_master.c) into an
//! executable and tells the tests where it is (env C_MASTER_EXE). It is an
//! executable, not an object linked into the crate: C objects are not linked
//! into the integration tests of a cdylib crate, and a separate process is
//! what a real master is.

use std::path::PathBuf;
use std::process::Command;

fn main() {
    println!("cargo:rerun-if-changed=tests/c_master");
    println!("cargo:rerun-if-changed=build.rs");
    let out = PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR")).join("c_master");
    let compiler = cc::Build::new().opt_level(1).get_compiler();
    let mut cmd: Command = compiler.to_command();
    cmd.args([
        "-std=c99",
        "-D_POSIX_C_SOURCE=200809L",
        "-Wall",
        "-Wextra",
        "-Itests/c_master/include",
    ])
    .arg("tests/c_master/c_master.c")
    .arg("-o")
    .arg(&out)
    .args(["-ldl", "-lm"]);
    let status = cmd.status().expect("the C compiler runs");
    assert!(
        status.success(),
        "compiling tests/c_master/c_master.c failed"
    );
    println!("cargo:rustc-env=C_MASTER_EXE={}", out.display());

    // The instantiate/step/free cycler run under valgrind (tests/valgrind.rs).
    let cycles = out.with_file_name("c_cycles");
    let status = compiler
        .to_command()
        .args([
            "-std=c99",
            "-D_POSIX_C_SOURCE=200809L",
            "-Wall",
            "-Wextra",
            "-g",
            "-Itests/c_master/include",
        ])
        .arg("tests/c_master/c_cycles.c")
        .arg("-o")
        .arg(&cycles)
        .arg("-ldl")
        .status()
        .expect("the C compiler runs");
    assert!(
        status.success(),
        "compiling tests/c_master/c_cycles.c failed"
    );
    println!("cargo:rustc-env=C_CYCLES_EXE={}", cycles.display());
}
