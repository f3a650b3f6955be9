//! The parts of an FMI 3.0 modelDescription.xml a co-simulation master
//! needs, flattened into the same [`ModelInfo`] as FMI 2.0's: one
//! [`ScalarVariable`] per Float64 / Int32 / Boolean / String (/
//! Enumeration) element, the instantiationToken where 2.0 has its GUID.
//!
//! Read element by element (the 3.0 variable list is a sequence of
//! differently named elements, and everything the master does not name,
//! such as Annotations, TypeDefinitions or other integer widths, is
//! skipped), so third-party 3.0 descriptions load as long as the
//! variables the master exchanges have the four types it exchanges.

use crate::description::{
    Causality, DescriptionError, ModelInfo, ScalarVariable, VarKind, Variability,
};
use quick_xml::events::{BytesStart, Event};
use std::collections::HashMap;

/// The attributes of one element, unescaped, by name.
fn attributes(e: &BytesStart) -> Result<HashMap<String, String>, String> {
    let mut out = HashMap::new();
    for a in e.attributes() {
        let a = a.map_err(|e| e.to_string())?;
        let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
        let value = a.unescape_value().map_err(|e| e.to_string())?.into_owned();
        out.insert(key, value);
    }
    Ok(out)
}

fn number(a: &HashMap<String, String>, key: &str) -> Result<Option<f64>, String> {
    a.get(key)
        .map(|s| {
            s.trim()
                .parse::<f64>()
                .map_err(|e| format!("{key}={s:?}: {e}"))
        })
        .transpose()
}

fn flag(a: &HashMap<String, String>, key: &str) -> bool {
    a.get(key).is_some_and(|s| s == "true")
}

fn causality(s: Option<&String>) -> Result<Causality, String> {
    Ok(match s.map(String::as_str) {
        None | Some("local") => Causality::Local,
        Some("parameter") => Causality::Parameter,
        Some("calculatedParameter") => Causality::CalculatedParameter,
        Some("input") => Causality::Input,
        Some("output") => Causality::Output,
        Some("independent") => Causality::Independent,
        Some(other) => {
            return Err(format!(
                "causality {other:?} is not one the master exchanges"
            ))
        }
    })
}

fn variability(s: Option<&String>) -> Result<Variability, String> {
    Ok(match s.map(String::as_str) {
        None | Some("continuous") => Variability::Continuous,
        Some("constant") => Variability::Constant,
        Some("fixed") => Variability::Fixed,
        Some("tunable") => Variability::Tunable,
        Some("discrete") => Variability::Discrete,
        Some(other) => return Err(format!("variability {other:?} is unknown")),
    })
}

/// The master's kind of a 3.0 variable element, None for elements that
/// are not variables the master exchanges.
fn kind_of(element: &[u8]) -> Option<VarKind> {
    match element {
        b"Float64" => Some(VarKind::Real),
        b"Int32" | b"Enumeration" => Some(VarKind::Integer),
        b"Boolean" => Some(VarKind::Boolean),
        b"String" => Some(VarKind::String),
        _ => None,
    }
}

/// One variable element, its start value written as FMI 2.0's reader
/// writes it (a Float64 as the shortest text that reads back to the same
/// bits), so both versions' `ModelInfo`s compare equal variable by variable.
fn variable(kind: VarKind, a: &HashMap<String, String>) -> Result<ScalarVariable, String> {
    let name = a.get("name").cloned().ok_or("a variable without a name")?;
    let context = |e: String| format!("{name}: {e}");
    let value_reference = a
        .get("valueReference")
        .ok_or_else(|| context("no valueReference".into()))?
        .trim()
        .parse::<u32>()
        .map_err(|e| context(e.to_string()))?;
    let start = match kind {
        VarKind::Real => number(a, "start")
            .map_err(context)?
            .map(fmi2_export::description::fmt_real),
        _ => a.get("start").cloned(),
    };
    let (min, max) = match kind {
        VarKind::Real | VarKind::Integer => (
            number(a, "min").map_err(context)?,
            number(a, "max").map_err(context)?,
        ),
        _ => (None, None),
    };
    Ok(ScalarVariable {
        value_reference,
        kind,
        causality: causality(a.get("causality")).map_err(context)?,
        variability: variability(a.get("variability")).map_err(context)?,
        start,
        unit: a.get("unit").filter(|_| kind == VarKind::Real).cloned(),
        description: a.get("description").cloned(),
        min,
        max,
        name,
    })
}

/// What the reader collects while walking the document.
#[derive(Default)]
struct Parts {
    root: Option<HashMap<String, String>>,
    co_simulation: Option<HashMap<String, String>>,
    default_experiment: HashMap<String, String>,
    variables: Vec<ScalarVariable>,
    log_categories: Vec<String>,
}

impl Parts {
    /// Take one start (or empty) element at `depth` (1 = the root).
    fn element(&mut self, e: &BytesStart, parent: &[u8], depth: usize) -> Result<(), String> {
        let name = e.name();
        let name = name.as_ref();
        match (depth, name) {
            (1, b"fmiModelDescription") => self.root = Some(attributes(e)?),
            (2, b"CoSimulation") => self.co_simulation = Some(attributes(e)?),
            (2, b"DefaultExperiment") => self.default_experiment = attributes(e)?,
            (3, b"Category") if parent == b"LogCategories" => {
                if let Some(n) = attributes(e)?.remove("name") {
                    self.log_categories.push(n);
                }
            }
            (3, _) if parent == b"ModelVariables" => {
                if let Some(kind) = kind_of(name) {
                    self.variables.push(variable(kind, &attributes(e)?)?);
                }
            }
            _ => {}
        }
        Ok(())
    }
}

fn read_parts(xml: &str) -> Result<Parts, String> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut parts = Parts::default();
    let mut path: Vec<Vec<u8>> = Vec::new();
    loop {
        let event = reader.read_event().map_err(|e| e.to_string())?;
        let parent = path.last().cloned().unwrap_or_default();
        match event {
            Event::Start(e) => {
                parts.element(&e, &parent, path.len() + 1)?;
                path.push(e.name().as_ref().to_vec());
            }
            Event::Empty(e) => parts.element(&e, &parent, path.len() + 1)?,
            Event::End(_) => {
                path.pop();
            }
            Event::Eof => return Ok(parts),
            _ => {}
        }
    }
}

impl ModelInfo {
    /// Read an FMI 3.0 modelDescription.xml with a CoSimulation element,
    /// else the reason. `fmi_version` is "3.0"; `guid` holds the
    /// instantiationToken (what fmi3InstantiateCoSimulation is passed).
    pub fn parse3(xml: &str) -> Result<ModelInfo, DescriptionError> {
        let parts = read_parts(xml).map_err(DescriptionError::Unreadable)?;
        let root = parts
            .root
            .ok_or_else(|| DescriptionError::Unreadable("no fmiModelDescription element".into()))?;
        let version = root.get("fmiVersion").cloned().unwrap_or_default();
        if !version.starts_with("3.") {
            return Err(DescriptionError::NotFmi3 { found: version });
        }
        let cs = parts
            .co_simulation
            .ok_or(DescriptionError::NotCoSimulation { version: "3.0" })?;
        let model_identifier = cs.get("modelIdentifier").cloned().ok_or_else(|| {
            DescriptionError::Invalid("CoSimulation without modelIdentifier".into())
        })?;
        let de = &parts.default_experiment;
        let number = |key| number(de, key).map_err(DescriptionError::Invalid);
        Ok(ModelInfo::from_parts(
            ModelInfo {
                fmi_version: version,
                model_name: root.get("modelName").cloned().unwrap_or_default(),
                guid: root.get("instantiationToken").cloned().unwrap_or_default(),
                model_identifier,
                can_be_instantiated_only_once_per_process: flag(
                    &cs,
                    "canBeInstantiatedOnlyOncePerProcess",
                ),
                can_handle_variable_step: flag(&cs, "canHandleVariableCommunicationStepSize"),
                can_get_and_set_fmu_state: flag(&cs, "canGetAndSetFMUState"),
                default_start: number("startTime")?,
                default_stop: number("stopTime")?,
                default_step: number("stepSize")?,
                variables: Vec::new(),
                log_categories: parts.log_categories,
                by_name: HashMap::new(),
            },
            parts.variables,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{abc}">
  <CoSimulation modelIdentifier="Mid" canGetAndSetFMUState="true" canHandleVariableCommunicationStepSize="true"/>
  <LogCategories><Category name="logCalls"/><Category name="logModel"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="2.5" stepSize="1e-3"/>
  <ModelVariables>
    <Float64 name="time" valueReference="4000000" causality="independent"/>
    <Float64 name="x &amp; y" valueReference="3" causality="output" unit="m" min="-1" start="0.1"/>
    <Int32 name="mode" valueReference="1000000" causality="parameter" variability="fixed" start="2"/>
    <Boolean name="on" valueReference="2000000"><Annotations/></Boolean>
    <UInt8 name="skipped" valueReference="7"/>
  </ModelVariables>
  <ModelStructure><Output valueReference="3"/></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn parses_variables_token_and_defaults() {
        let m = ModelInfo::parse3(XML).unwrap();
        assert_eq!((m.fmi_version.as_str(), m.guid.as_str()), ("3.0", "{abc}"));
        assert_eq!(m.model_identifier, "Mid");
        assert!(m.can_get_and_set_fmu_state && m.can_handle_variable_step);
        assert!(!m.can_be_instantiated_only_once_per_process);
        assert_eq!((m.default_stop, m.default_step), (Some(2.5), Some(1e-3)));
        assert_eq!(m.log_categories, ["logCalls", "logModel"]);
        assert_eq!(m.variables.len(), 4, "UInt8 is not exchanged");
        let x = m.variable("x & y").unwrap();
        assert_eq!((x.value_reference, x.kind), (3, VarKind::Real));
        assert_eq!((x.min, x.start.as_deref()), (Some(-1.0), Some("0.1")));
        let mode = m.variable("mode").unwrap();
        assert_eq!(
            (mode.value_reference, mode.kind, mode.variability),
            (1_000_000, VarKind::Integer, Variability::Fixed)
        );
        let on = m.variable("on").unwrap();
        assert_eq!(
            (on.kind, on.causality),
            (VarKind::Boolean, Causality::Local)
        );
        assert_eq!(
            m.variable("time").unwrap().causality,
            Causality::Independent
        );
    }

    #[test]
    fn refuses_fmi2_and_model_exchange_only() {
        let two = XML.replace("fmiVersion=\"3.0\"", "fmiVersion=\"2.0\"");
        let e = ModelInfo::parse3(&two).unwrap_err();
        assert_eq!(
            e,
            DescriptionError::NotFmi3 {
                found: "2.0".into()
            }
        );
        assert!(e.to_string().contains("not an FMI 3.0"), "{e}");
        let me = XML.replace("<CoSimulation ", "<ModelExchange ");
        let e = ModelInfo::parse3(&me).unwrap_err();
        assert_eq!(e, DescriptionError::NotCoSimulation { version: "3.0" });
        assert!(e.to_string().contains("co-simulation"), "{e}");
    }
}
