//! The project's packaging: which FMUs (the models of `vdcs_crash`; the
//! export layer's example models only on request, `--conformance`) and where (fmus/, modelDescription/ and
//! target/ of the workspace). The .fmu writer itself is
//! `fmi2_export::packaging`.

pub use fmi2_export::packaging::{documentation_html, write_fmu, write_fmu3, PackError};
pub use vdcs_crash::{project_models, project_models3, LIBRARY_FILE};

use std::path::{Path, PathBuf};

/// The workspace's root folder (this crate is crates/vdcs-tools in it).
pub fn workspace_root() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest
        .parent()
        .and_then(Path::parent)
        .unwrap_or(manifest)
        .to_path_buf()
}

/// Where cargo writes the release build of the FMU library.
pub fn release_library(project_root: &Path) -> PathBuf {
    fmi2_export::packaging::release_library(project_root, LIBRARY_FILE)
}

/// The FMU library, or `PackError::NotBuilt` saying how to get it.
pub fn find_release_library(project_root: &Path) -> Result<PathBuf, PackError> {
    fmi2_export::packaging::find_release_library(project_root, LIBRARY_FILE)
}

/// Where the FMI 3.0 FMUs and descriptions go under the FMI 2.0 ones'
/// folder (fmus/fmi3/, modelDescription/fmi3/).
pub const FMI3_SUBDIR: &str = "fmi3";

/// Compare modelDescription/ in `dir` with the code, for every described
/// model, in both versions (the 3.0 ones in `dir`/fmi3/).
pub fn check_descriptions(dir: &Path) -> Vec<String> {
    let mut p = fmi2_export::packaging::check_descriptions(dir, &project_models());
    p.extend(fmi2_export::packaging::check_descriptions3(
        &dir.join(FMI3_SUBDIR),
        &project_models3(),
    ));
    p
}

/// Rewrite modelDescription/ in `dir` from the code (both versions).
pub fn write_descriptions(dir: &Path) -> Result<(), PackError> {
    fmi2_export::packaging::write_descriptions(dir, &project_models())?;
    fmi2_export::packaging::write_descriptions3(&dir.join(FMI3_SUBDIR), &project_models3())
}
