//! FMI 3.0 counterparts of the packing helpers: every model packed as an
//! FMI 3.0 FMU from the same library as its FMI 2.0 one.

use fmi2_export::fmi3::ModelEntry;
use fmi2_export::packaging;
use std::path::PathBuf;

/// The project's models and the export layer's examples, as FMI 3.0, each
/// with its FMI 2.0 entry (the same table) and the library exporting both.
pub fn packed_models3() -> Vec<(
    &'static ModelEntry,
    &'static fmi2_export::fmi2::ModelEntry,
    PathBuf,
)> {
    let two = super::packed_models();
    let mut threes: Vec<&'static ModelEntry> = vdcs_crash::project_models3();
    threes.extend(
        fmi2_example_models::example_models3()
            .into_iter()
            .map(|(e, _)| e),
    );
    threes
        .into_iter()
        .map(|e3| {
            let (e2, so) = two
                .iter()
                .find(|(e2, _)| e2.identifier == e3.identifier)
                .expect("every FMI 3.0 model is exported as FMI 2.0 too");
            (e3, *e2, so.clone())
        })
        .collect()
}

/// The project's models as FMI 3.0, each with its FMI 2.0 entry and the
/// freshly built library.
pub fn project_models3() -> Vec<(
    &'static ModelEntry,
    &'static fmi2_export::fmi2::ModelEntry,
    PathBuf,
)> {
    let lib = super::release_library();
    vdcs_crash::project_models3()
        .into_iter()
        .map(|e3| {
            let e2 = vdcs_crash::project_models()
                .into_iter()
                .find(|e2| e2.identifier == e3.identifier)
                .expect("every FMI 3.0 model is exported as FMI 2.0 too");
            (e3, e2, lib.clone())
        })
        .collect()
}

/// Pack the project's FMI 3.0 models into target/test-fmus/<tag>/fmi3/.
pub fn pack_project3(
    tag: &str,
) -> Vec<(
    &'static ModelEntry,
    &'static fmi2_export::fmi2::ModelEntry,
    PathBuf,
)> {
    let dir = super::root()
        .join("target/test-fmus")
        .join(tag)
        .join("fmi3");
    fmi2_export_testing::pack3(project_models3(), &dir)
}

/// Pack and unpack the project's FMI 3.0 models into
/// target/test-fmus/<tag>-unpacked3/<id>/.
pub fn unpack_project3(tag: &str) -> Vec<api::Unpacked3> {
    let dir = super::root()
        .join("target/test-fmus")
        .join(format!("{tag}-unpacked3"));
    api::unpack3(pack_project3(tag), &dir)
}

/// Pack every FMI 3.0 model into target/test-fmus/<tag>/fmi3/.
pub fn pack_all3(
    tag: &str,
) -> Vec<(
    &'static ModelEntry,
    &'static fmi2_export::fmi2::ModelEntry,
    PathBuf,
)> {
    let dir = super::root()
        .join("target")
        .join("test-fmus")
        .join(tag)
        .join("fmi3");
    packed_models3()
        .into_iter()
        .map(|(e3, e2, so)| {
            let path = dir.join(format!("{}.fmu", e3.identifier));
            packaging::write_fmu3(e3, &so, &path).expect("packing works");
            (e3, e2, path)
        })
        .collect()
}

/// The fmi3 functions the C-ABI tests call, one instance, the logger (the
/// layer's harness).
pub use fmi2_export_testing::fmi3 as api;

/// The project's FMI 3.0 FMUs: $VDCS_FMUS/fmi3 (where `package` writes
/// them beside the FMI 2.0 ones) when $VDCS_FMUS is set, else packed once
/// per test binary by `pack_all3` into target/test-fmus/study/fmi3/,
/// beside `project_fmus()`'s FMI 2.0 ones.
pub fn project_fmus3() -> PathBuf {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| match std::env::var_os("VDCS_FMUS") {
        Some(d) => PathBuf::from(d).join("fmi3"),
        None => {
            let packed = pack_all3("study");
            packed[0]
                .2
                .parent()
                .expect("packed into a folder")
                .to_path_buf()
        }
    })
    .clone()
}
