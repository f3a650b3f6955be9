//! `cargo run --release --bin package [-- OPTIONS]`: writes fmus/NAME.fmu
//! (FMI 2.0) and fmus/fmi3/NAME.fmu (FMI 3.0) for every project model from
//! target/release/libvdcs_crash.so (one library, exporting both versions).
//!
//! The binary cannot build the library it packs: run `cargo build --release`
//! first (scripts/study.sh and scripts/test-all.sh do).
//!
//! Options:
//!   --out DIR                 where to write the FMUs (default: fmus)
//!   --lib PATH                library to pack (default: target/release/libvdcs_crash.so)
//!   --conformance DIR         also write the export layer's example FMUs
//!                             (Fmi2Conformance, Dahlquist) to DIR and DIR/fmi3
//!   --update-descriptions     rewrite modelDescription/*.xml from the code
//!   --check-descriptions      fail if modelDescription/*.xml differ from the code

use std::error::Error;
use std::path::PathBuf;
use std::process::ExitCode;
use vdcs_tools::packaging::{self, PackError};

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("package: {e}");
            ExitCode::FAILURE
        }
    }
}

/// The command; its error, typed (`PackError`) or a message of the
/// command line's own, is printed as it displays.
fn run() -> Result<(), Box<dyn Error>> {
    let root = packaging::workspace_root();
    let mut out = root.join("fmus");
    let mut lib = None;
    let mut conformance = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            "--out" => out = PathBuf::from(value()?),
            "--lib" => lib = Some(PathBuf::from(value()?)),
            "--conformance" => conformance = Some(PathBuf::from(value()?)),
            "--update-descriptions" => {
                packaging::write_descriptions(&root.join("modelDescription"))?;
                println!("rewrote {}", root.join("modelDescription").display());
                return Ok(());
            }
            "--check-descriptions" => {
                let problems = packaging::check_descriptions(&root.join("modelDescription"));
                if problems.is_empty() {
                    println!("modelDescription/ is up to date");
                    return Ok(());
                }
                return Err(format!(
                    "{}\nrun `cargo run --release --bin package -- --update-descriptions`",
                    problems.join("\n")
                )
                .into());
            }
            other => {
                return Err(format!(
                    "unknown argument {other} (see crates/vdcs-tools/src/bin/package.rs)"
                )
                .into())
            }
        }
    }
    let lib = match lib {
        Some(l) => l,
        None => packaging::find_release_library(&root)?,
    };
    let models = packaging::project_models();
    if models.is_empty() {
        println!("no project models registered in src/models/mod.rs yet");
    }
    for e in models {
        let path = out.join(format!("{}.fmu", e.identifier));
        packaging::write_fmu(e, &lib, &path)?;
        println!("wrote {} (GUID {})", path.display(), e.guid);
    }
    for e in packaging::project_models3() {
        let path = out
            .join(packaging::FMI3_SUBDIR)
            .join(format!("{}.fmu", e.identifier));
        packaging::write_fmu3(e, &lib, &path)?;
        println!(
            "wrote {} (FMI 3.0, instantiationToken {})",
            path.display(),
            e.instantiation_token
        );
    }
    if let Some(dir) = conformance {
        for (e, example) in fmi2_example_models::example_models() {
            let path = dir.join(format!("{}.fmu", e.identifier));
            let lib = fmi2_export::packaging::example_library(&root, example);
            if !lib.is_file() {
                return Err(PackError::NotBuilt {
                    library: lib,
                    build: format!("cargo build --release -p fmi2-export --example {example}"),
                }
                .into());
            }
            packaging::write_fmu(e, &lib, &path)?;
            println!("wrote {} (GUID {})", path.display(), e.guid);
        }
        for (e, example) in fmi2_example_models::example_models3() {
            let path = dir
                .join(packaging::FMI3_SUBDIR)
                .join(format!("{}.fmu", e.identifier));
            let lib = fmi2_export::packaging::example_library(&root, example);
            packaging::write_fmu3(e, &lib, &path)?;
            println!(
                "wrote {} (FMI 3.0, instantiationToken {})",
                path.display(),
                e.instantiation_token
            );
        }
    }
    Ok(())
}
