//! The modelDescription.xml schema as serde types: one set of types that
//! the exporter writes (`description::xml`, from a model's variable table)
//! and an importer reads (the master of the crate fmi2-master), in the
//! spirit of rust-fmi's fmi-schema.
//!
//! The types follow the XML, not a model: attributes are `@name` fields,
//! child elements are fields named after the element, and field order is
//! the order the exporter writes (its golden files are byte-identical to
//! what this module's predecessor wrote; the GUID is a hash of the XML).
//! What the standard allows to be absent is an `Option` or has a
//! `#[serde(default)]` (the standard's default value), so a third-party
//! description reads; elements and attributes not listed here (vendor
//! annotations, TypeDefinitions, ModelExchange) are skipped when reading.
//!
//! FMI 3.0 is `schema3`: its own root, CoSimulation, typed variables and
//! ModelStructure (3.0 spells them otherwise), with this module's
//! elements where the versions agree (units, log categories, the default
//! experiment, causality, variability, initial, `Double`). `fmi_version`
//! (read first by [`fmi_version_of`]) says which of the two a document is.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// An xs:double attribute: written as the shortest text that reads back
/// to the same bits (`fmt_real`), read with `INF`, `-INF` and `NaN`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Double(pub f64);

/// An f64 as xs:double accepts it: INF, -INF, NaN; the shortest
/// representation that reads back to the same bits; exponent notation
/// outside [1e-5, 1e16) so that 1e-300 does not become 300 digits.
pub fn fmt_real(x: f64) -> String {
    if x.is_nan() {
        "NaN".to_string()
    } else if x.is_infinite() {
        if x > 0.0 { "INF" } else { "-INF" }.to_string()
    } else if x == 0.0 || (1e-5..1e16).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

impl Serialize for Double {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&fmt_real(self.0))
    }
}

impl<'de> Deserialize<'de> for Double {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Double, D::Error> {
        let text = String::deserialize(d)?;
        // Rust's f64 parser reads "INF", "-INF" and "NaN" as xs:double
        // writes them (case-insensitively).
        text.trim()
            .parse::<f64>()
            .map(Double)
            .map_err(|e| serde::de::Error::custom(format!("{text:?} is not an xs:double: {e}")))
    }
}

/// FMI causality of a variable (FMI 2.0 section 2.2.7); `local` when the
/// attribute is absent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    #[default]
    Local,
    /// The independent variable (time). Read from third-party FMUs; the
    /// export layer declares none (time is the step's argument).
    Independent,
}

/// FMI variability of a variable; `continuous` when absent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    #[default]
    Continuous,
}

/// FMI `initial` attribute; absent means the standard's default for the
/// causality and variability (see `Variable::effective_initial`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

macro_rules! xml_names {
    ($ty:ident { $($variant:ident => $name:literal),* $(,)? }) => {
        impl $ty {
            /// The attribute value the standard spells.
            pub fn as_str(self) -> &'static str {
                match self {
                    $($ty::$variant => $name,)*
                }
            }
        }

        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}

xml_names!(Causality {
    Parameter => "parameter",
    CalculatedParameter => "calculatedParameter",
    Input => "input",
    Output => "output",
    Local => "local",
    Independent => "independent",
});
xml_names!(Variability {
    Constant => "constant",
    Fixed => "fixed",
    Tunable => "tunable",
    Discrete => "discrete",
    Continuous => "continuous",
});
xml_names!(Initial {
    Exact => "exact",
    Approx => "approx",
    Calculated => "calculated",
});

/// The root element, `<fmiModelDescription>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
pub struct FmiModelDescription {
    /// "2.0" for FMI 2.0; an importer checks it before anything else.
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// FMI 2.0's GUID (FMI 3.0: `instantiationToken`).
    #[serde(rename = "@guid", default, skip_serializing_if = "Option::is_none")]
    pub guid: Option<String>,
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
        rename = "@copyright",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub copyright: Option<String>,
    #[serde(rename = "@license", default, skip_serializing_if = "Option::is_none")]
    pub license: Option<String>,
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
    #[serde(
        rename = "@numberOfEventIndicators",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub number_of_event_indicators: Option<u32>,
    /// Absent in a Model Exchange-only FMU.
    #[serde(
        rename = "CoSimulation",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub co_simulation: Option<CoSimulation>,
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
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure", default)]
    pub model_structure: ModelStructure,
}

/// `<CoSimulation>`: the library's name and the capability flags (each
/// `false`, or 0, when absent, as the standard says).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CoSimulation {
    /// Also the file stem of the shared library in binaries/<platform>/.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(rename = "@needsExecutionTool", default)]
    pub needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs", default)]
    pub can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder", default)]
    pub max_output_derivative_order: u32,
    /// The standard's own spelling (sic).
    #[serde(rename = "@canRunAsynchronuously", default)]
    pub can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions", default)]
    pub can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative", default)]
    pub provides_directional_derivative: bool,
}

/// `<UnitDefinitions>`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub units: Vec<Unit>,
}

/// One `<Unit>`: its name and its SI base-unit exponents.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "BaseUnit", default, skip_serializing_if = "Option::is_none")]
    pub base_unit: Option<BaseUnit>,
    #[serde(rename = "DisplayUnit", default, skip_serializing_if = "Vec::is_empty")]
    pub display_units: Vec<DisplayUnit>,
}

fn is_zero(x: &i32) -> bool {
    *x == 0
}

/// `<BaseUnit>`: exponents of the SI base units (0, and not written, when
/// absent) and `value_SI = factor * value + offset`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct BaseUnit {
    #[serde(rename = "@kg", default, skip_serializing_if = "is_zero")]
    pub kg: i32,
    #[serde(rename = "@m", default, skip_serializing_if = "is_zero")]
    pub m: i32,
    #[serde(rename = "@s", default, skip_serializing_if = "is_zero")]
    pub s: i32,
    #[serde(rename = "@A", default, skip_serializing_if = "is_zero")]
    pub a: i32,
    #[serde(rename = "@K", default, skip_serializing_if = "is_zero")]
    pub k: i32,
    #[serde(rename = "@mol", default, skip_serializing_if = "is_zero")]
    pub mol: i32,
    #[serde(rename = "@cd", default, skip_serializing_if = "is_zero")]
    pub cd: i32,
    #[serde(rename = "@rad", default, skip_serializing_if = "is_zero")]
    pub rad: i32,
    /// 1 when absent.
    #[serde(rename = "@factor", default, skip_serializing_if = "Option::is_none")]
    pub factor: Option<Double>,
    /// 0 when absent.
    #[serde(rename = "@offset", default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<Double>,
}

/// `<DisplayUnit>`: `value_unit = factor * value_display + offset`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DisplayUnit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@factor", default, skip_serializing_if = "Option::is_none")]
    pub factor: Option<Double>,
    #[serde(rename = "@offset", default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<Double>,
}

/// `<LogCategories>`: what `fmi2SetDebugLogging` may name.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct LogCategories {
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

/// One `<Category>`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Category {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(
        rename = "@description",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub description: Option<String>,
}

/// `<DefaultExperiment>`: each attribute optional.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct DefaultExperiment {
    #[serde(
        rename = "@startTime",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub start_time: Option<Double>,
    #[serde(rename = "@stopTime", default, skip_serializing_if = "Option::is_none")]
    pub stop_time: Option<Double>,
    #[serde(
        rename = "@tolerance",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub tolerance: Option<Double>,
    #[serde(rename = "@stepSize", default, skip_serializing_if = "Option::is_none")]
    pub step_size: Option<Double>,
}

/// `<ModelVariables>`: the variables in document order (their 1-based
/// position is the index `ModelStructure` refers to).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "$value", default)]
    pub variables: Vec<ModelVariable>,
}

/// One element of `<ModelVariables>`, named by its variant. FMI 2.0 has
/// one kind, `ScalarVariable`; FMI 3.0's typed elements (`Float64`,
/// `Int32`, `Boolean`, ...) are variants to add here.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ModelVariable {
    ScalarVariable(ScalarVariable),
}

/// FMI 2.0's `<ScalarVariable>`: its attributes and exactly one type
/// element (`real`, `integer`, `boolean`, `string` or `enumeration`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ScalarVariable {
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
    #[serde(rename = "Real", default, skip_serializing_if = "Option::is_none")]
    pub real: Option<RealType>,
    #[serde(rename = "Integer", default, skip_serializing_if = "Option::is_none")]
    pub integer: Option<IntegerType>,
    #[serde(rename = "Boolean", default, skip_serializing_if = "Option::is_none")]
    pub boolean: Option<BooleanType>,
    #[serde(rename = "String", default, skip_serializing_if = "Option::is_none")]
    pub string: Option<StringType>,
    /// Exchanged as an Integer (FMI 2.0 section 2.2.3).
    #[serde(
        rename = "Enumeration",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub enumeration: Option<EnumerationType>,
}

/// `<Real>` of a ScalarVariable.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RealType {
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    #[serde(rename = "@unit", default, skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    #[serde(
        rename = "@displayUnit",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub display_unit: Option<String>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<Double>,
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<Double>,
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<Double>,
}

/// `<Integer>` of a ScalarVariable.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct IntegerType {
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<i32>,
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<i32>,
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<i32>,
}

/// `<Boolean>` of a ScalarVariable.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct BooleanType {
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<bool>,
}

/// `<String>` of a ScalarVariable.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct StringType {
    #[serde(
        rename = "@declaredType",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub declared_type: Option<String>,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<String>,
}

/// `<Enumeration>` of a ScalarVariable (its items are in TypeDefinitions,
/// which this schema does not read).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct EnumerationType {
    #[serde(rename = "@declaredType", default)]
    pub declared_type: String,
    #[serde(rename = "@start", default, skip_serializing_if = "Option::is_none")]
    pub start: Option<i32>,
    #[serde(rename = "@min", default, skip_serializing_if = "Option::is_none")]
    pub min: Option<i32>,
    #[serde(rename = "@max", default, skip_serializing_if = "Option::is_none")]
    pub max: Option<i32>,
}

/// `<ModelStructure>`: which variables are outputs and initial unknowns,
/// and what each depends on.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct ModelStructure {
    #[serde(rename = "Outputs", default, skip_serializing_if = "Option::is_none")]
    pub outputs: Option<Unknowns>,
    #[serde(
        rename = "Derivatives",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub derivatives: Option<Unknowns>,
    #[serde(
        rename = "InitialUnknowns",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub initial_unknowns: Option<Unknowns>,
}

/// A list of `<Unknown>`s.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Unknowns {
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

/// One `<Unknown>`: a variable by its 1-based index in ModelVariables.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    #[serde(rename = "@index")]
    pub index: usize,
    /// The indices it depends on, space separated ("" = none); absent, it
    /// depends on every known.
    #[serde(
        rename = "@dependencies",
        default,
        skip_serializing_if = "Option::is_none"
    )]
    pub dependencies: Option<String>,
}

/// The `fmiVersion` of a modelDescription.xml, read before the rest so
/// that an importer can refuse (or pick the schema of) another standard
/// with a reason rather than a parse error.
pub fn fmi_version_of(xml: &str) -> Result<String, quick_xml::DeError> {
    #[derive(Deserialize)]
    struct Root {
        #[serde(rename = "@fmiVersion", default)]
        fmi_version: String,
    }
    quick_xml::de::from_str::<Root>(xml).map(|r| r.fmi_version)
}

impl FmiModelDescription {
    /// The document as text: the XML declaration, then the elements
    /// indented by two spaces, ending with a newline.
    pub fn to_xml(&self) -> String {
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::new(&mut body);
        ser.indent(' ', 2);
        self.serialize(ser).expect("the description serializes");
        format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
    }

    /// Read a modelDescription.xml.
    pub fn from_xml(xml: &str) -> Result<FmiModelDescription, quick_xml::DeError> {
        quick_xml::de::from_str(xml)
    }

    /// The FMI 2.0 ScalarVariables in document order.
    pub fn scalar_variables(&self) -> impl Iterator<Item = &ScalarVariable> {
        self.model_variables.variables.iter().map(|v| match v {
            ModelVariable::ScalarVariable(sv) => sv,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_are_xsd_doubles_that_round_trip() {
        assert_eq!(fmt_real(f64::INFINITY), "INF");
        assert_eq!(fmt_real(f64::NEG_INFINITY), "-INF");
        assert_eq!(fmt_real(f64::NAN), "NaN");
        assert_eq!(fmt_real(1e-300), "1e-300");
        assert_eq!(fmt_real(0.1), "0.1");
        assert_eq!(fmt_real(1500.0), "1500");
        assert_eq!(fmt_real(2.5e20), "2.5e20");
        for x in [0.1 + 0.2, 1.0 / 3.0, 6.02214076e23, -1.5e-7, 123456.789] {
            assert_eq!(fmt_real(x).parse::<f64>().unwrap().to_bits(), x.to_bits());
        }
    }

    /// What the writer writes the reader reads back, unchanged, including
    /// the doubles xs:double spells as words.
    #[test]
    fn a_written_description_reads_back_equal() {
        let sv = ScalarVariable {
            name: "x".into(),
            value_reference: 3,
            description: Some("a & b".into()),
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: None,
            real: Some(RealType {
                unit: Some("m".into()),
                start: Some(Double(1e-300)),
                min: Some(Double(f64::NEG_INFINITY)),
                max: Some(Double(f64::INFINITY)),
                ..RealType::default()
            }),
            integer: None,
            boolean: None,
            string: None,
            enumeration: None,
        };
        let md = FmiModelDescription {
            fmi_version: "2.0".into(),
            model_name: "M".into(),
            guid: Some("{g}".into()),
            description: None,
            author: None,
            version: None,
            copyright: None,
            license: None,
            generation_tool: None,
            variable_naming_convention: None,
            number_of_event_indicators: Some(0),
            co_simulation: None,
            unit_definitions: None,
            log_categories: Some(LogCategories {
                categories: vec![Category {
                    name: "logAll".into(),
                    description: None,
                }],
            }),
            default_experiment: Some(DefaultExperiment {
                step_size: Some(Double(1e-3)),
                ..DefaultExperiment::default()
            }),
            model_variables: ModelVariables {
                variables: vec![ModelVariable::ScalarVariable(sv)],
            },
            model_structure: ModelStructure::default(),
        };
        let xml = md.to_xml();
        assert!(xml.contains("<Real unit=\"m\" start=\"1e-300\" min=\"-INF\" max=\"INF\"/>"));
        assert_eq!(FmiModelDescription::from_xml(&xml).unwrap(), md, "{xml}");
    }

    #[test]
    fn absent_attributes_take_the_standards_defaults() {
        let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g">
          <ModelVariables><ScalarVariable name="v" valueReference="0"><Boolean/></ScalarVariable></ModelVariables>
        </fmiModelDescription>"#;
        let md = FmiModelDescription::from_xml(xml).unwrap();
        let v = md.scalar_variables().next().unwrap();
        assert_eq!(
            (v.causality, v.variability, v.initial),
            (Causality::Local, Variability::Continuous, None)
        );
        assert_eq!(
            Causality::CalculatedParameter.to_string(),
            "calculatedParameter"
        );
        assert!(md.co_simulation.is_none() && md.default_experiment.is_none());
    }
}
