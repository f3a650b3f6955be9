//! The list of models one library exports, and the choice of a model at
//! fmi2Instantiate (by GUID, and by the library's own file name).

use super::instance::{Component, Instance, InstanceArgs};
use super::Model;
use crate::description::{self, ModelDescription};
use std::ffi::{c_void, CStr};
use std::path::Path;

/// One exported model: its description, the generated XML and GUID, and how
/// to make an instance of it.
pub struct ModelEntry {
    pub identifier: &'static str,
    pub guid: String,
    pub description: &'static ModelDescription,
    /// The modelDescription.xml of the model (the GUID is the hash of it).
    pub xml: String,
    create: fn(String, InstanceArgs) -> Box<dyn Component>,
}

fn create<M: Model>(guid: String, args: InstanceArgs) -> Box<dyn Component> {
    Box::new(Instance::<M>::new(guid, args))
}

impl std::fmt::Debug for ModelEntry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "ModelEntry({} {})", self.identifier, self.guid)
    }
}

impl ModelEntry {
    pub fn of<M: Model>() -> Self {
        let md = M::description();
        let generated = description::generate(md);
        ModelEntry {
            identifier: &md.model_identifier,
            guid: generated.guid,
            description: md,
            xml: generated.xml,
            create: create::<M>,
        }
    }

    pub fn instantiate(&self, args: InstanceArgs) -> Box<dyn Component> {
        (self.create)(self.guid.clone(), args)
    }
}

/// The model to instantiate for a GUID. The library is copied into each FMU
/// as binaries/linux64/<modelIdentifier>.so: when its file name names one of
/// the models, only that model's GUID is accepted (an FMU of one model must
/// not silently run another); under its build name (libvdcs_crash.so) any
/// exported model is. `Err` is the message fmi2Instantiate logs before
/// returning NULL (all a master gets).
pub fn select<'a>(
    registry: &'a [ModelEntry],
    guid: &str,
    library_stem: Option<&str>,
) -> Result<&'a ModelEntry, String> {
    let known = || {
        registry
            .iter()
            .map(|e| format!("{} {}", e.identifier, e.guid))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let entry = registry
        .iter()
        .find(|e| e.guid == guid)
        .ok_or_else(|| format!("GUID {guid} is none of this binary's models ({})", known()))?;
    if let Some(own) = library_stem.and_then(|s| registry.iter().find(|e| e.identifier == s)) {
        if own.identifier != entry.identifier {
            return Err(format!(
                "this binary is {} (GUID {}); GUID {guid} belongs to {}",
                own.identifier, own.guid, entry.identifier
            ));
        }
    }
    Ok(entry)
}

/// File stem of the shared library this code was loaded from (dladdr).
pub fn own_library_stem() -> Option<String> {
    let mut info: libc::Dl_info = unsafe { std::mem::zeroed() };
    let addr = own_library_stem as *const c_void;
    // SAFETY: dladdr only reads the address and fills `info`.
    if unsafe { libc::dladdr(addr, &mut info) } == 0 || info.dli_fname.is_null() {
        return None;
    }
    // SAFETY: dli_fname is a NUL-terminated path owned by the loader.
    let path = unsafe { CStr::from_ptr(info.dli_fname) }
        .to_string_lossy()
        .into_owned();
    Path::new(&path)
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::test_model::Conformance;

    #[test]
    fn select_by_guid_and_library_name() {
        let reg = vec![ModelEntry::of::<Conformance>()];
        let g = reg[0].guid.clone();
        assert!(select(&reg, &g, None).is_ok());
        assert!(select(&reg, &g, Some("libvdcs_crash")).is_ok());
        assert!(select(&reg, &g, Some("Fmi2Conformance")).is_ok());
        assert!(select(&reg, "{00000000-0000-0000-0000-000000000000}", None)
            .unwrap_err()
            .contains("none of"));
    }

    #[test]
    fn a_library_named_after_a_model_accepts_only_that_model() {
        let mut other = ModelEntry::of::<Conformance>();
        other.identifier = "Other";
        other.guid = "{other}".to_string();
        let reg = vec![ModelEntry::of::<Conformance>(), other];
        let mine = reg[0].guid.clone();
        assert!(select(&reg, "{other}", Some("libvdcs_crash")).is_ok());
        assert!(select(&reg, "{other}", Some("Other")).is_ok());
        let e = select(&reg, "{other}", Some("Fmi2Conformance")).unwrap_err();
        assert!(
            e.contains("this binary is Fmi2Conformance") && e.contains("belongs to Other"),
            "{e}"
        );
        assert!(select(&reg, &mine, Some("Other")).is_err());
    }

    #[test]
    fn own_library_is_found() {
        // In a test binary the code lives in the executable itself.
        assert!(own_library_stem().is_some());
    }
}
