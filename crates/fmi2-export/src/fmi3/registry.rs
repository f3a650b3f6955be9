//! The models one library exports as FMI 3.0, and the choice of one at
//! fmi3InstantiateCoSimulation (by instantiation token, and by the
//! library's own file name, as `fmi2::registry` does by GUID).

use crate::description::{xml3, ModelDescription};
use crate::fmi2::instance::{Component, Instance, InstanceArgs};
use crate::fmi2::Model;

/// One exported model: its description, the generated 3.0 XML and its
/// instantiation token, and how to make an instance of it.
pub struct ModelEntry {
    pub identifier: &'static str,
    pub instantiation_token: String,
    pub description: &'static ModelDescription,
    /// The FMI 3.0 modelDescription.xml (the token is the hash of it).
    pub xml: String,
    create: fn(String, InstanceArgs) -> Box<dyn Component>,
}

fn create<M: Model>(token: String, args: InstanceArgs) -> Box<dyn Component> {
    Box::new(Instance::<M>::new(token, args))
}

impl std::fmt::Debug for ModelEntry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "ModelEntry3({} {})",
            self.identifier, self.instantiation_token
        )
    }
}

impl ModelEntry {
    pub fn of<M: Model>() -> Self {
        let md = M::description();
        let generated = xml3::generate(md);
        ModelEntry {
            identifier: &md.model_identifier,
            instantiation_token: generated.instantiation_token,
            description: md,
            xml: generated.xml,
            create: create::<M>,
        }
    }

    /// The version-neutral instance; its FMU states carry the token, so a
    /// state of the 2.0 FMU (another GUID) is refused by a 3.0 instance.
    pub fn instantiate(&self, args: InstanceArgs) -> Box<dyn Component> {
        (self.create)(self.instantiation_token.clone(), args)
    }
}

/// The model to instantiate for a token; a library named after one model
/// accepts only that model's token (see `fmi2::registry::select`); `Err`
/// is the message fmi3InstantiateCoSimulation logs.
pub fn select<'a>(
    registry: &'a [ModelEntry],
    token: &str,
    library_stem: Option<&str>,
) -> Result<&'a ModelEntry, String> {
    let entry = registry
        .iter()
        .find(|e| e.instantiation_token == token)
        .ok_or_else(|| {
            let known: Vec<String> = registry
                .iter()
                .map(|e| format!("{} {}", e.identifier, e.instantiation_token))
                .collect();
            format!(
                "instantiationToken {token} is none of this binary's models ({})",
                known.join(", ")
            )
        })?;
    if let Some(own) = library_stem.and_then(|s| registry.iter().find(|e| e.identifier == s)) {
        if own.identifier != entry.identifier {
            return Err(format!(
                "this binary is {} (instantiationToken {}); {token} belongs to {}",
                own.identifier, own.instantiation_token, entry.identifier
            ));
        }
    }
    Ok(entry)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::test_model::Conformance;

    #[test]
    fn select_by_token_not_by_guid() {
        let reg = vec![ModelEntry::of::<Conformance>()];
        let t = reg[0].instantiation_token.clone();
        assert!(select(&reg, &t, None).is_ok());
        assert!(select(&reg, &t, Some("Fmi2Conformance")).is_ok());
        let guid = crate::fmi2::ModelEntry::of::<Conformance>().guid;
        assert!(select(&reg, &guid, None).unwrap_err().contains("none of"));
    }
}
