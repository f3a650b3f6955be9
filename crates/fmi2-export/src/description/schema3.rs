//! The FMI 3.0 modelDescription.xml as serde types, beside the FMI 2.0 ones
//! of `schema` and sharing every element the two versions spell alike:
//! `UnitDefinitions`, `LogCategories`, `DefaultExperiment`, the
//! `Causality` / `Variability` / `Initial` attributes and `Double`. What 3.0
//! spells otherwise has its own type here: the root's
//! `instantiationToken`, the `CoSimulation` flags (other names, other
//! order), one element per variable type (`Float64`, `Int32`, `Boolean`,
//! `String`, no ScalarVariable wrapper) and a ModelStructure by value
//! reference. The exporter writes it (`description::xml3`); the field
//! order is the order it writes (the 3.0 goldens are byte-identical to what
//! the writer wrote before it moved to these types), and what the standard
//! lets be absent reads as its default, so an importer can read with it.

use super::schema::{Causality, DefaultExperiment, Double, Initial, LogCategories};
use super::schema::{UnitDefinitions, Variability};
use serde::{Deserialize, Serialize};

/// The root element of an FMI 3.0 description, `<fmiModelDescription
/// fmiVersion="3.0">`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
pub struct FmiModelDescription3 {
    /// "3.0".
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// The 3.0 counterpart of the 2.0 GUID.
    #[serde(rename = "@instantiationToken")]
    pub instantiation_token: String,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    #[serde(rename = "@author", default, skip_serializing_if = "Option::is_none")]
    pub author: Option<String>,
    #[serde(rename = "@version", default, skip_serializing_if = "Option::is_none")]
    pub version: Option<String>,
    #[serde(
        rename = "@generationTool",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub generation_tool: Option<String>,
    #[serde(
        rename = "@variableNamingConvention",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub variable_naming_convention: Option<String>,
    /// Absent in an FMU without Co-Simulation.
    #[serde(
        rename = "CoSimulation",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub co_simulation: Option<CoSimulation3>,
    #[serde(
        rename = "UnitDefinitions",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub unit_definitions: Option<UnitDefinitions>,
    #[serde(
        rename = "LogCategories",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub log_categories: Option<LogCategories>,
    #[serde(
        rename = "DefaultExperiment",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables", default)]
    pub model_variables: ModelVariables3,
    #[serde(rename = "ModelStructure", default)]
    pub model_structure: ModelStructure3,
}

/// FMI 3.0's `<CoSimulation>`: the library's name and the capability flags
/// (each `false`, or 0, when absent).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct CoSimulation3 {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool", default)]
    pub needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState", default)]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState", default)]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives", default)]
    pub provides_directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives", default)]
    pub provides_adjoint_derivatives: bool,
    #[serde(rename = "@providesPerElementDependencies", default)]
    pub provides_per_element_dependencies: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@maxOutputDerivativeOrder", default)]
    pub max_output_derivative_order: u32,
    #[serde(rename = "@providesIntermediateUpdate", default)]
    pub provides_intermediate_update: bool,
    #[serde(rename = "@mightReturnEarlyFromDoStep", default)]
    pub might_return_early_from_do_step: bool,
    #[serde(rename = "@canReturnEarlyAfterIntermediateUpdate", default)]
    pub can_return_early_after_intermediate_update: bool,
    #[serde(rename = "@hasEventMode", default)]
    pub has_event_mode: bool,
    #[serde(rename = "@providesEvaluateDiscreteStates", default)]
    pub provides_evaluate_discrete_states: bool,
}

/// `<ModelVariables>` of FMI 3.0: the typed variable elements in document
/// order.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ModelVariables3 {
    #[serde(rename = "$value", default)]
    pub variables: Vec<ModelVariable3>,
}

/// One variable, its element named by its type (the types the layer
/// exports; 3.0's others, Float32, Int8 .. UInt64, Binary, Clock,
/// Enumeration, are variants to add).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ModelVariable3 {
    Float64(Float64),
    Int32(Int32),
    Boolean(Boolean3),
    String(String3),
}

/// `<Float64>`: the attributes every variable has, then its unit, range
/// and start.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Float64 {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    #[serde(rename = "@causality", default)]
    pub causality: Causality,
    #[serde(rename = "@variability", default)]
    pub variability: Variability,
    #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<Initial>,
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    #[serde(
        rename = "@displayUnit",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub display_unit: Option<String>,
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<Double>,
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<Double>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<Double>,
}

/// `<Int32>`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Int32 {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    #[serde(rename = "@causality", default)]
    pub causality: Causality,
    #[serde(rename = "@variability", default)]
    pub variability: Variability,
    #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<Initial>,
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<i32>,
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<i32>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<i32>,
}

/// FMI 3.0's `<Boolean>` (a C `bool` at the C ABI).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Boolean3 {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    #[serde(rename = "@causality", default)]
    pub causality: Causality,
    #[serde(rename = "@variability", default)]
    pub variability: Variability,
    #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<Initial>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<bool>,
}

/// FMI 3.0's `<String>`: its start value is a child element, `<Start
/// value=".."/>` (an array variable has one per element).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct String3 {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
    #[serde(rename = "@causality", default)]
    pub causality: Causality,
    #[serde(rename = "@variability", default)]
    pub variability: Variability,
    #[serde(rename = "@initial", default, skip_serializing_if = "Option::is_none")]
    pub initial: Option<Initial>,
    #[serde(rename = "Start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<StringStart>,
}

/// `<Start value=".."/>` of a String.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct StringStart {
    #[serde(rename = "@value")]
    pub value: String,
}

/// FMI 3.0's `<ModelStructure>`: outputs and initial unknowns, each by
/// value reference (the layer declares no continuous-state derivatives,
/// clocked states or event indicators).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ModelStructure3 {
    #[serde(rename = "Output", default)]
    pub outputs: Vec<Unknown3>,
    #[serde(rename = "InitialUnknown", default)]
    pub initial_unknowns: Vec<Unknown3>,
}

/// `<Output>` or `<InitialUnknown>`: a variable by value reference.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unknown3 {
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// The value references it depends on, space separated ("" = none);
    /// absent, it depends on every known.
    #[serde(
        rename = "@dependencies",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub dependencies: Option<String>,
}

impl FmiModelDescription3 {
    /// The document as text, as `FmiModelDescription::to_xml` writes 2.0.
    pub fn to_xml(&self) -> String {
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::new(&mut body);
        ser.indent(' ', 2);
        self.serialize(ser).expect("the description serializes");
        format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
    }

    /// Read an FMI 3.0 modelDescription.xml.
    pub fn from_xml(xml: &str) -> Result<FmiModelDescription3, quick_xml::DeError> {
        quick_xml::de::from_str(xml)
    }
}
