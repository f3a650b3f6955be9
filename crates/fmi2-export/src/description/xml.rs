//! modelDescription.xml from the variable table (serde + quick-xml), and the
//! GUID: a SHA-256 of the XML written with an empty GUID, so that any change
//! of the interface (a variable, a unit, a start value, a capability flag)
//! changes the GUID, and the binary, built from the same table, checks it.

use super::{Causality, Initial, ModelDescription, Value, VarType, Variability, Variable};
use serde::Serialize;
use sha2::{Digest, Sha256};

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

/// The XML and its GUID.
pub struct Generated {
    pub xml: String,
    pub guid: String,
}

pub fn generate(md: &ModelDescription) -> Generated {
    let guid = guid_of(&to_xml(md, ""));
    Generated {
        xml: to_xml(md, &guid),
        guid,
    }
}

pub(super) fn guid_of(xml: &str) -> String {
    let h = Sha256::digest(xml.as_bytes());
    let hex: String = h.iter().take(16).map(|b| format!("{b:02x}")).collect();
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct Fmd<'a> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'a str,
    #[serde(rename = "@modelName")]
    model_name: &'a str,
    #[serde(rename = "@guid")]
    guid: &'a str,
    #[serde(rename = "@description")]
    description: &'a str,
    #[serde(rename = "@author")]
    author: &'a str,
    #[serde(rename = "@version")]
    version: &'a str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'a str,
    #[serde(rename = "@numberOfEventIndicators")]
    event_indicators: u32,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation<'a>,
    #[serde(rename = "UnitDefinitions", skip_serializing_if = "Option::is_none")]
    units: Option<UnitDefinitions>,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
}

#[derive(Serialize)]
struct CoSimulation<'a> {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    asynchronous: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
pub(super) struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<UnitEl>,
}

#[derive(Serialize)]
struct UnitEl {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "BaseUnit")]
    base: BaseUnit,
    #[serde(rename = "DisplayUnit", skip_serializing_if = "Vec::is_empty")]
    display: Vec<DisplayUnit>,
}

#[derive(Serialize)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    s: i32,
    #[serde(rename = "@rad", skip_serializing_if = "is_zero")]
    rad: i32,
    #[serde(rename = "@factor", skip_serializing_if = "Option::is_none")]
    factor: Option<String>,
}

fn is_zero(x: &i32) -> bool {
    *x == 0
}

#[derive(Serialize)]
struct DisplayUnit {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@factor")]
    factor: String,
}

#[derive(Serialize)]
pub(super) struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<Category>,
}

#[derive(Serialize)]
struct Category {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@description")]
    description: String,
}

#[derive(Serialize)]
pub(super) struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start: String,
    #[serde(rename = "@stopTime")]
    stop: String,
    #[serde(rename = "@tolerance")]
    tolerance: String,
    #[serde(rename = "@stepSize")]
    step: String,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description", skip_serializing_if = "String::is_empty")]
    description: String,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none")]
    real: Option<TypeEl>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none")]
    integer: Option<TypeEl>,
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none")]
    boolean: Option<TypeEl>,
    #[serde(rename = "String", skip_serializing_if = "Option::is_none")]
    string: Option<TypeEl>,
}

/// The type element of a variable (attributes that do not apply stay None).
#[derive(Serialize, Default)]
struct TypeEl {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<String>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none")]
    outputs: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Option::is_none")]
    initial_unknowns: Option<Unknowns>,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

pub(super) fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

pub(super) fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(super) fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

fn scalar_variable(v: &Variable) -> ScalarVariable {
    let start = v.has_start().then(|| match &v.start {
        Value::Real(x) => fmt_real(*x),
        Value::Integer(x) => x.to_string(),
        Value::Boolean(x) => x.to_string(),
        Value::String(x) => x.clone(),
    });
    let mut el = TypeEl {
        start,
        ..Default::default()
    };
    let mut sv = ScalarVariable {
        name: v.name.clone(),
        value_reference: v.value_reference,
        description: v.description.clone(),
        causality: causality(v.causality),
        variability: variability(v.variability),
        initial: if v.causality == Causality::Input {
            None
        } else {
            v.initial.map(initial)
        },
        real: None,
        integer: None,
        boolean: None,
        string: None,
    };
    match v.var_type() {
        VarType::Real => {
            el.unit = v.unit.clone();
            el.display_unit = v.display_unit.clone();
            el.min = v.min.map(fmt_real);
            el.max = v.max.map(fmt_real);
            sv.real = Some(el);
        }
        VarType::Integer => {
            // Integer bounds are integers in the XSD.
            el.min = v.min.map(|x| (x as i64).to_string());
            el.max = v.max.map(|x| (x as i64).to_string());
            sv.integer = Some(el);
        }
        VarType::Boolean => sv.boolean = Some(el),
        VarType::String => sv.string = Some(el),
    }
    sv
}

/// The ScalarVariable indices (1-based, ascending, space separated) of
/// the variables `keep` selects: a `dependencies` attribute.
fn index_list(md: &ModelDescription, keep: impl Fn(&Variable) -> bool) -> String {
    md.variables
        .iter()
        .enumerate()
        .filter(|(_, v)| keep(v))
        .map(|(i, _)| (i + 1).to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

fn unknowns(
    md: &ModelDescription,
    keep: impl Fn(&Variable) -> bool,
    dependencies: impl Fn(&Variable) -> Option<String>,
) -> Option<Unknowns> {
    let unknowns: Vec<Unknown> = md
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| keep(v))
        .map(|(i, v)| Unknown {
            index: i + 1,
            dependencies: dependencies(v),
        })
        .collect();
    (!unknowns.is_empty()).then_some(Unknowns { unknowns })
}

fn to_xml(md: &ModelDescription, guid: &str) -> String {
    let fmd = Fmd {
        fmi_version: "2.0",
        model_name: &md.model_name,
        guid,
        description: &md.description,
        author: &md.author,
        version: &md.version,
        generation_tool: md.generation_tool.clone(),
        naming: "flat",
        event_indicators: 0,
        co_simulation: co_simulation(md),
        units: unit_definitions(md),
        log_categories: log_categories(md, "fmi2"),
        default_experiment: default_experiment(md),
        model_variables: ModelVariables {
            variables: md.variables.iter().map(scalar_variable).collect(),
        },
        model_structure: model_structure(md),
    };
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    fmd.serialize(ser).expect("the description serializes");
    format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
}

/// The log categories of a model; `prefix` names the version's functions
/// and statuses in the descriptions ("fmi2", "fmi3"). FMI 3.0 reports
/// errors only under enabled categories (`fmi2::logging`), so its
/// descriptions do not promise they are always reported.
pub(super) fn log_categories(md: &ModelDescription, prefix: &str) -> LogCategories {
    LogCategories {
        categories: super::log_categories::categories(md)
            .into_iter()
            .map(|(name, description)| Category {
                name,
                description: if prefix == "fmi2" {
                    description
                } else {
                    description
                        .replace(" (always reported, whatever the settings)", "")
                        .replace("fmi2", prefix)
                },
            })
            .collect(),
    }
}

/// An initial unknown: an output computed at initialization (approx or
/// calculated) or a calculated parameter.
pub(super) fn is_initial_unknown(v: &Variable) -> bool {
    (v.causality == Causality::Output
        && matches!(
            v.effective_initial(),
            Some(Initial::Approx | Initial::Calculated)
        ))
        || v.causality == Causality::CalculatedParameter
}

/// The capabilities the export layer implements for every model: variable
/// steps, FMU state get/set and serialization, no directional derivatives.
fn co_simulation(md: &ModelDescription) -> CoSimulation<'_> {
    CoSimulation {
        model_identifier: &md.model_identifier,
        needs_execution_tool: false,
        variable_step: true,
        interpolate_inputs: false,
        max_output_derivative_order: 0,
        asynchronous: false,
        once_per_process: false,
        no_memory_functions: true,
        get_set_state: true,
        serialize_state: true,
        directional_derivative: false,
    }
}

/// The units in SI base exponents; a factor only where it is not 1, and
/// no element at all for a model without units.
pub(super) fn unit_definitions(md: &ModelDescription) -> Option<UnitDefinitions> {
    (!md.units.is_empty()).then(|| UnitDefinitions {
        units: md
            .units
            .iter()
            .map(|u| UnitEl {
                name: u.name.clone(),
                base: BaseUnit {
                    kg: u.kg,
                    m: u.m,
                    s: u.s,
                    rad: u.rad,
                    factor: (u.factor != 1.0).then(|| fmt_real(u.factor)),
                },
                display: u
                    .display_units
                    .iter()
                    .map(|(n, f)| DisplayUnit {
                        name: n.clone(),
                        factor: fmt_real(*f),
                    })
                    .collect(),
            })
            .collect(),
    })
}

pub(super) fn default_experiment(md: &ModelDescription) -> DefaultExperiment {
    let de = &md.default_experiment;
    DefaultExperiment {
        start: fmt_real(de.start_time),
        stop: fmt_real(de.stop_time),
        tolerance: fmt_real(de.tolerance),
        step: fmt_real(de.step_size),
    }
}

/// Outputs, and as initial unknowns the outputs computed at initialization
/// (approx or calculated) and the calculated parameters.
///
/// Dependencies, for a variable that declares them (`Variable::dependencies`,
/// set by the model tables for every output):
/// - in `<Outputs>` (Co-Simulation: the knowns at a communication point are
///   the inputs), the inputs it reads directly; empty for an output computed
///   from the model's state, which setting an input without a step does not
///   change.
/// - in `<InitialUnknowns>` (FMI 2.0 section 2.2.8: the knowns in
///   Initialization Mode are the inputs, the variables with initial="exact"
///   and the independent variable), those inputs and every non-constant
///   variable with initial="exact": during initialization the layer computes
///   the outputs from `Model::initialize`, which is given all of them (the
///   parameters), so none is left out. Not narrowed per output.
///
/// A variable that declares nothing gets no attribute (it then depends on
/// every known, the standard's default).
fn model_structure(md: &ModelDescription) -> ModelStructure {
    let direct = |v: &Variable, u: &Variable| {
        u.causality == Causality::Input
            && v.dependencies.as_ref().is_some_and(|d| d.contains(&u.name))
    };
    ModelStructure {
        outputs: unknowns(
            md,
            |v| v.causality == Causality::Output,
            |v| {
                v.dependencies
                    .as_ref()
                    .map(|_| index_list(md, |u| direct(v, u)))
            },
        ),
        initial_unknowns: unknowns(md, is_initial_unknown, |v| {
            v.dependencies.as_ref().map(|_| {
                index_list(md, |u| {
                    direct(v, u)
                        || (u.effective_initial() == Some(Initial::Exact)
                            && u.variability != Variability::Constant)
                })
            })
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::test_model::Conformance;
    use crate::fmi2::Model;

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

    #[test]
    fn guid_changes_with_the_interface() {
        let md = Conformance::description().clone();
        let a = generate(&md);
        let mut changed = md.clone();
        changed.variables[1].start = Value::Real(1.5);
        let b = generate(&changed);
        assert_ne!(a.guid, b.guid);
        assert_eq!(a.guid, generate(&md).guid);
        assert!(a.xml.contains(&format!("guid=\"{}\"", a.guid)));
    }

    #[test]
    fn structure_and_start_rules() {
        let xml = generate(Conformance::description()).xml;
        // outputs (initial calculated) carry no start, inputs and parameters do
        assert!(xml.contains("<Real unit=\"1\"/>"), "{xml}");
        assert!(xml.contains("name=\"u\""));
        assert!(xml.contains("<Outputs>") && xml.contains("<InitialUnknowns>"));
        assert!(xml.contains("<Unknown index=\"1\"/>"));
        assert!(xml.contains("<Category name=\"logStatusError\""));
        assert!(xml.contains("<String start=\"lag\"/>"));
        assert!(xml.contains("<Integer start=\"0\" min=\"0\" max=\"1000000000\"/>"));
    }

    /// Declared dependencies: the direct inputs in Outputs; those and the
    /// initial="exact" variables in InitialUnknowns; indices ascending.
    #[test]
    fn declared_dependencies_are_written_as_indices() {
        let mut md = Conformance::description().clone();
        let idx = |md: &ModelDescription, n: &str| {
            md.variables.iter().position(|v| v.name == n).unwrap() + 1
        };
        let x = idx(&md, "x");
        let u = idx(&md, "u");
        let exact: Vec<usize> = md
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                v.effective_initial() == Some(Initial::Exact)
                    && v.variability != Variability::Constant
            })
            .map(|(i, _)| i + 1)
            .collect();
        md.variables[x - 1].dependencies = Some(vec![]);
        let xml = generate(&md).xml;
        assert!(
            xml.contains(&format!("<Unknown index=\"{x}\" dependencies=\"\"/>")),
            "{xml}"
        );
        let list = |mut v: Vec<usize>| {
            v.sort_unstable();
            v.iter()
                .map(|i| i.to_string())
                .collect::<Vec<_>>()
                .join(" ")
        };
        let init = format!(
            "<Unknown index=\"{x}\" dependencies=\"{}\"/>",
            list(exact.clone())
        );
        assert!(xml.contains(&init), "{xml}");
        md.variables[x - 1].dependencies = Some(vec!["u".into()]);
        let xml = generate(&md).xml;
        assert!(xml.contains(&format!("<Unknown index=\"{x}\" dependencies=\"{u}\"/>")));
        let mut with_u = exact;
        with_u.push(u);
        let init = format!("<Unknown index=\"{x}\" dependencies=\"{}\"/>", list(with_u));
        assert!(xml.contains(&init), "{xml}");
    }
}
