//! The parts of a modelDescription.xml a co-simulation master needs, read
//! through the schema the exporter writes with
//! (`fmi2_export::description::schema`): one set of types for both sides.
//!
//! The schema skips what it does not name (vendor annotations, extra
//! elements, TypeDefinitions), so third-party descriptions load; this
//! module flattens its document into the master's view, one
//! [`ScalarVariable`] per variable with its type element folded in.

use fmi2_export::description::schema::{self, FmiModelDescription};
pub use fmi2_export::description::schema::{Causality, Variability};
use std::collections::HashMap;

/// Why a modelDescription.xml cannot be loaded: a file that is not one
/// (or not readable), a version this reader does not load, an FMU without
/// co-simulation, or a part the master needs that is missing or invalid.
/// A caller can tell a description of the other version (try the other
/// reader) or a Model Exchange-only FMU from a broken file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DescriptionError {
    /// The file is unreadable, no well-formed XML, or not of the schema:
    /// the reader's message.
    #[error("modelDescription.xml: {0}")]
    Unreadable(String),
    /// `ModelInfo::parse` was given another fmiVersion than 2.0.
    #[error("fmiVersion is {found:?}, this master loads FMI 2.0 only")]
    NotFmi2 { found: String },
    /// `ModelInfo::parse3` was given another fmiVersion than 3.x.
    #[error("fmiVersion is {found:?}, not an FMI 3.0 description")]
    NotFmi3 { found: String },
    /// No CoSimulation element (e.g. a Model Exchange-only FMU);
    /// `version` is the reader's ("2.0" or "3.0").
    #[error("no CoSimulation element: not an FMI {version} co-simulation FMU")]
    NotCoSimulation { version: &'static str },
    /// A variable or an attribute the master needs is missing or not
    /// valid (a variable without a type element, a number that is none):
    /// the message names it.
    #[error("{0}")]
    Invalid(String),
}

/// Why a value is not one a variable can take (`ScalarVariable::check_value`):
/// its kind (a caller may round, or refuse) or its range (a caller may
/// clamp). The Display is one phrase, e.g. "2.5 is not an Integer".
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum ValueError {
    #[error("{0} is not a finite number")]
    NotFinite(f64),
    #[error("is a String, not a number")]
    StringVariable,
    #[error("{0} is not a Boolean (0 or 1)")]
    NotBoolean(f64),
    #[error("{0} is not an Integer")]
    NotInteger(f64),
    #[error("{x} is below its min {min}")]
    BelowMin { x: f64, min: f64 },
    #[error("{x} is above its max {max}")]
    AboveMax { x: f64, max: f64 },
}

/// Type of a scalar variable as the master sees it (Enumeration is
/// exchanged as Integer, as the standard prescribes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarKind {
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub kind: VarKind,
    /// FMI 2.0 causality; `Local` when absent.
    pub causality: Causality,
    /// FMI 2.0 variability; `Continuous` when absent.
    pub variability: Variability,
    /// The start value as text (a Real as the shortest text that reads
    /// back to the same bits, a Boolean as "true"/"false").
    pub start: Option<String>,
    pub unit: Option<String>,
    pub description: Option<String>,
    /// The type element's `min` and `max` (inline), when given.
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl ScalarVariable {
    /// The start value as a number (Real, Integer, Enumeration), as a
    /// master sets it: None without a start or for a Boolean or String.
    pub fn start_number(&self) -> Option<f64> {
        self.start.as_deref()?.trim().parse().ok()
    }

    /// Whether `x` is a value this variable can take, as its type and its
    /// `min`/`max` say: finite; Integers (and Enumerations) whole numbers in
    /// the 32-bit range; Booleans 0 or 1; none for Strings. The first rule
    /// broken, in that order, when not.
    pub fn check_value(&self, x: f64) -> Result<(), ValueError> {
        if !x.is_finite() {
            return Err(ValueError::NotFinite(x));
        }
        match self.kind {
            VarKind::String => return Err(ValueError::StringVariable),
            VarKind::Boolean if x != 0.0 && x != 1.0 => return Err(ValueError::NotBoolean(x)),
            VarKind::Integer
                if x.fract() != 0.0 || x < f64::from(i32::MIN) || x > f64::from(i32::MAX) =>
            {
                return Err(ValueError::NotInteger(x))
            }
            _ => {}
        }
        if let Some(min) = self.min.filter(|m| x < *m) {
            return Err(ValueError::BelowMin { x, min });
        }
        if let Some(max) = self.max.filter(|m| x > *m) {
            return Err(ValueError::AboveMax { x, max });
        }
        Ok(())
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct ModelInfo {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    /// Of the CoSimulation element; also the library's file stem.
    pub model_identifier: String,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_handle_variable_step: bool,
    /// canGetAndSetFMUstate: fmi2GetFMUstate / fmi2SetFMUstate work.
    pub can_get_and_set_fmu_state: bool,
    pub default_start: Option<f64>,
    pub default_stop: Option<f64>,
    pub default_step: Option<f64>,
    pub variables: Vec<ScalarVariable>,
    /// Names of the LogCategories the FMU declares.
    pub log_categories: Vec<String>,
    pub(crate) by_name: HashMap<String, usize>,
}

/// The master's variable of a schema ScalarVariable: its kind, start,
/// unit and range from its one type element.
fn scalar_variable(v: &schema::ScalarVariable) -> Result<ScalarVariable, DescriptionError> {
    let text = |x: Option<f64>| x.map(fmi2_export::description::fmt_real);
    let real = |x: Option<schema::Double>| x.map(|d| d.0);
    let int = |x: Option<i32>| x.map(f64::from);
    let (kind, start, unit, min, max) = if let Some(t) = &v.real {
        let start = text(real(t.start));
        (
            VarKind::Real,
            start,
            t.unit.clone(),
            real(t.min),
            real(t.max),
        )
    } else if let Some(t) = &v.integer {
        let start = t.start.map(|x| x.to_string());
        (VarKind::Integer, start, None, int(t.min), int(t.max))
    } else if let Some(t) = &v.enumeration {
        let start = t.start.map(|x| x.to_string());
        (VarKind::Integer, start, None, int(t.min), int(t.max))
    } else if let Some(t) = &v.boolean {
        let start = t.start.map(|x| x.to_string());
        (VarKind::Boolean, start, None, None, None)
    } else if let Some(t) = &v.string {
        (VarKind::String, t.start.clone(), None, None, None)
    } else {
        return Err(DescriptionError::Invalid(format!(
            "{}: ScalarVariable without a type element",
            v.name
        )));
    };
    Ok(ScalarVariable {
        name: v.name.clone(),
        value_reference: v.value_reference,
        kind,
        causality: v.causality,
        variability: v.variability,
        start,
        unit,
        description: v.description.clone(),
        min,
        max,
    })
}

impl ModelInfo {
    /// Read a modelDescription.xml: FMI 2.0 with a CoSimulation element,
    /// else the reason.
    pub fn parse(xml: &str) -> Result<ModelInfo, DescriptionError> {
        let unreadable = |e: quick_xml::DeError| DescriptionError::Unreadable(e.to_string());
        let version = schema::fmi_version_of(xml).map_err(unreadable)?;
        if version != "2.0" {
            return Err(DescriptionError::NotFmi2 { found: version });
        }
        let md = FmiModelDescription::from_xml(xml).map_err(unreadable)?;
        let Some(cs) = &md.co_simulation else {
            return Err(DescriptionError::NotCoSimulation { version: "2.0" });
        };
        let variables = md
            .scalar_variables()
            .map(scalar_variable)
            .collect::<Result<Vec<_>, _>>()?;
        let de = md.default_experiment.clone().unwrap_or_default();
        Ok(ModelInfo::from_parts(
            ModelInfo {
                fmi_version: version,
                model_name: md.model_name.clone(),
                guid: md.guid.clone().unwrap_or_default(),
                model_identifier: cs.model_identifier.clone(),
                can_be_instantiated_only_once_per_process: cs
                    .can_be_instantiated_only_once_per_process,
                can_handle_variable_step: cs.can_handle_variable_communication_step_size,
                can_get_and_set_fmu_state: cs.can_get_and_set_fmu_state,
                default_start: de.start_time.map(|d| d.0),
                default_stop: de.stop_time.map(|d| d.0),
                default_step: de.step_size.map(|d| d.0),
                variables: Vec::new(),
                log_categories: md
                    .log_categories
                    .iter()
                    .flat_map(|l| l.categories.iter().map(|c| c.name.clone()))
                    .collect(),
                by_name: HashMap::new(),
            },
            variables,
        ))
    }

    /// `info` with its variables and their index by name.
    pub(crate) fn from_parts(mut info: ModelInfo, variables: Vec<ScalarVariable>) -> ModelInfo {
        info.by_name = variables
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        info.variables = variables;
        info
    }

    /// Read a modelDescription.xml of either version: FMI 2.0 through
    /// [`ModelInfo::parse`], FMI 3.0 through [`ModelInfo::parse3`].
    pub fn parse_any(xml: &str) -> Result<ModelInfo, DescriptionError> {
        let version =
            schema::fmi_version_of(xml).map_err(|e| DescriptionError::Unreadable(e.to_string()))?;
        if version.starts_with("3.") {
            ModelInfo::parse3(xml)
        } else {
            ModelInfo::parse(xml)
        }
    }

    /// Whether this is an FMI 3.0 description (else FMI 2.0).
    pub fn is_fmi3(&self) -> bool {
        self.fmi_version.starts_with("3.")
    }

    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.by_name.get(name).map(|&i| &self.variables[i])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{abc}" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Mid" canBeInstantiatedOnlyOncePerProcess="true"/>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/></Unit></UnitDefinitions>
  <VendorAnnotations><Tool name="x"><Real name="not a variable"/></Tool></VendorAnnotations>
  <DefaultExperiment startTime="0" stopTime="2.5" stepSize="1e-3"/>
  <ModelVariables>
    <ScalarVariable name="x &amp; y" valueReference="3" causality="output">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="0" causality="parameter" variability="fixed">
      <Enumeration declaredType="E" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="on" valueReference="0"><Boolean/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn parses_variables_and_defaults() {
        let m = ModelInfo::parse(XML).unwrap();
        assert_eq!(m.guid, "{abc}");
        assert_eq!(m.model_identifier, "Mid");
        assert!(m.can_be_instantiated_only_once_per_process);
        assert_eq!(m.default_stop, Some(2.5));
        assert_eq!(m.default_step, Some(1e-3));
        assert_eq!(m.variables.len(), 3, "vendor annotations are not variables");
        let x = m.variable("x & y").unwrap();
        assert_eq!(
            (x.value_reference, x.kind, x.causality),
            (3, VarKind::Real, Causality::Output)
        );
        assert_eq!(x.unit.as_deref(), Some("m"));
        let mode = m.variable("mode").unwrap();
        assert_eq!(
            (mode.kind, mode.start.as_deref()),
            (VarKind::Integer, Some("2"))
        );
        let on = m.variable("on").unwrap();
        assert_eq!(
            (on.kind, on.causality, on.variability),
            (VarKind::Boolean, Causality::Local, Variability::Continuous)
        );
    }

    #[test]
    fn rejects_fmi1_and_model_exchange_only() {
        assert!(
            ModelInfo::parse(&XML.replace("fmiVersion=\"2.0\"", "fmiVersion=\"1.0\"")).is_err()
        );
        let me = XML.replace(
            "<CoSimulation modelIdentifier=\"Mid\" canBeInstantiatedOnlyOncePerProcess=\"true\"/>",
            "<ModelExchange modelIdentifier=\"Mid\"/>",
        );
        let e = ModelInfo::parse(&me).unwrap_err();
        assert_eq!(e, DescriptionError::NotCoSimulation { version: "2.0" });
        assert_eq!(
            e.to_string(),
            "no CoSimulation element: not an FMI 2.0 co-simulation FMU"
        );
    }
}
