//! modelDescription.xml of FMI 3.0 from the same variable table as the FMI
//! 2.0 one (`xml.rs`), and its instantiation token: a SHA-256 of the XML
//! written with an empty token, as the 2.0 GUID is.
//!
//! What differs from 2.0 (docs/guide.md, "One table, two versions"):
//! - one element per type, no ScalarVariable wrapper: Real becomes
//!   `<Float64>`, Integer `<Int32>`, Boolean and String keep their names;
//!   unit, min, max and start are attributes of that element (a String's
//!   start is a `<Start value=""/>` child);
//! - value references are unique across all variables (2.0 numbers them per
//!   type): see `value_reference`;
//! - the independent variable `time` is declared (2.0 leaves it implicit);
//! - ModelStructure names variables by value reference (`<Output
//!   valueReference=..>`, `<InitialUnknown ..>`), 2.0 by 1-based index;
//! - the capability flags of the CoSimulation element have their 3.0 names
//!   (canGetAndSetFMUState, canSerializeFMUState, hasEventMode, ...).
//!
//! Names, units, display units, ranges, descriptions, start values,
//! causality, variability and initial are those of 2.0, so a master, an SSP
//! file or a user's mapping switches versions without renaming.

use super::{Causality, Initial, ModelDescription, Value, VarType, Variability, Variable};
use serde::Serialize;

/// The FMI 3.0 value reference of a variable: the 2.0 one plus the base of
/// its type. Float64 keeps the 2.0 number (the bulk of every model), the
/// other types are moved past it; 2.0's per-type numbering would give the
/// first Real, Integer and Boolean the same reference, which 3.0 forbids.
/// Stable for as long as the 2.0 references are (tables are append-only).
pub const fn value_reference(t: VarType, vr: u32) -> u32 {
    type_base(t) + vr
}

/// Where the value references of a type start in FMI 3.0.
pub const fn type_base(t: VarType) -> u32 {
    match t {
        VarType::Real => 0,
        VarType::Integer => INT32_BASE,
        VarType::Boolean => BOOLEAN_BASE,
        VarType::String => STRING_BASE,
    }
}

/// First value reference of the Int32 variables (Integer vr 0).
pub const INT32_BASE: u32 = 1_000_000;
/// First value reference of the Boolean variables.
pub const BOOLEAN_BASE: u32 = 2_000_000;
/// First value reference of the String variables.
pub const STRING_BASE: u32 = 3_000_000;
/// The value reference of the independent variable `time`: the block after
/// the types (vr 0, where the Reference-FMUs put it, is the first Float64).
pub const TIME_VALUE_REFERENCE: u32 = 4_000_000;
/// Name of the independent variable.
pub const TIME_NAME: &str = "time";

/// What an FMI 3.0 value reference stands for: the independent variable or
/// a table variable of a type under its 2.0 number; `None` past the blocks.
pub fn split_value_reference(vr: u32) -> Option<(Option<VarType>, u32)> {
    match vr {
        TIME_VALUE_REFERENCE => Some((None, 0)),
        v if v < INT32_BASE => Some((Some(VarType::Real), v)),
        v if v < BOOLEAN_BASE => Some((Some(VarType::Integer), v - INT32_BASE)),
        v if v < STRING_BASE => Some((Some(VarType::Boolean), v - BOOLEAN_BASE)),
        v if v < TIME_VALUE_REFERENCE => Some((Some(VarType::String), v - STRING_BASE)),
        _ => None,
    }
}

/// The 3.0 type name of a table type.
pub fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// The XML and its instantiation token.
pub struct Generated3 {
    pub xml: String,
    pub instantiation_token: String,
}

pub fn generate(md: &ModelDescription) -> Generated3 {
    let token = shared::guid_of(&to_xml(md, ""));
    Generated3 {
        xml: to_xml(md, &token),
        instantiation_token: token,
    }
}

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct Fmd<'a> {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'a str,
    #[serde(rename = "@modelName")]
    model_name: &'a str,
    #[serde(rename = "@instantiationToken")]
    token: &'a str,
    #[serde(rename = "@description")]
    description: &'a str,
    #[serde(rename = "@author")]
    author: &'a str,
    #[serde(rename = "@version")]
    version: &'a str,
    #[serde(rename = "@generationTool")]
    generation_tool: &'a str,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'a str,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation<'a>,
    #[serde(rename = "UnitDefinitions", skip_serializing_if = "Option::is_none")]
    units: Option<shared::UnitDefinitions>,
    #[serde(rename = "LogCategories")]
    log_categories: shared::LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: shared::DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
}

/// The capabilities of the 3.0 layer (src/fmi3): variable steps, FMU state
/// get/set and serialization; no event mode, no early return, no
/// intermediate update, no derivatives of any kind.
#[derive(Serialize)]
struct CoSimulation<'a> {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'a str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    directional: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    adjoint: bool,
    #[serde(rename = "@providesPerElementDependencies")]
    per_element: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@providesIntermediateUpdate")]
    intermediate_update: bool,
    #[serde(rename = "@mightReturnEarlyFromDoStep")]
    early_return: bool,
    #[serde(rename = "@canReturnEarlyAfterIntermediateUpdate")]
    early_after_update: bool,
    #[serde(rename = "@hasEventMode")]
    event_mode: bool,
    #[serde(rename = "@providesEvaluateDiscreteStates")]
    evaluate_discrete_states: bool,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "$value")]
    variables: Vec<Var>,
}

/// One variable: the element name is the type.
#[derive(Serialize)]
enum Var {
    Float64(Attrs),
    Int32(Attrs),
    Boolean(Attrs),
    String(Attrs),
}

#[derive(Serialize, Default)]
struct Attrs {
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
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<String>,
    #[serde(rename = "@displayUnit", skip_serializing_if = "Option::is_none")]
    display_unit: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
    /// A String's start value (3.0 writes it as a child element).
    #[serde(rename = "Start", skip_serializing_if = "Option::is_none")]
    string_start: Option<StringStart>,
}

#[derive(Serialize)]
struct StringStart {
    #[serde(rename = "@value")]
    value: String,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Output")]
    outputs: Vec<Unknown>,
    #[serde(rename = "InitialUnknown")]
    initial_unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

fn vr3(v: &Variable) -> u32 {
    value_reference(v.var_type(), v.value_reference)
}

/// The independent variable. Its unit is "s" where the model defines that
/// unit; otherwise left out, which the standard reads as seconds (a unit
/// attribute must name a defined unit).
fn time_variable(md: &ModelDescription) -> Var {
    let has_seconds = md.units.iter().any(|u| u.name == "s");
    Var::Float64(Attrs {
        name: TIME_NAME.to_string(),
        value_reference: TIME_VALUE_REFERENCE,
        description: "Simulation time".to_string(),
        causality: "independent",
        variability: "continuous",
        unit: has_seconds.then(|| "s".to_string()),
        ..Default::default()
    })
}

fn variable(v: &Variable) -> Var {
    let mut a = Attrs {
        name: v.name.clone(),
        value_reference: vr3(v),
        description: v.description.clone(),
        causality: shared::causality(v.causality),
        variability: shared::variability(v.variability),
        initial: if v.causality == Causality::Input {
            None
        } else {
            v.initial.map(shared::initial)
        },
        ..Default::default()
    };
    let start = v.has_start().then_some(&v.start);
    match v.var_type() {
        VarType::Real => {
            a.unit = v.unit.clone();
            a.display_unit = v.display_unit.clone();
            a.min = v.min.map(super::fmt_real);
            a.max = v.max.map(super::fmt_real);
            a.start = start.map(|s| match s {
                Value::Real(x) => super::fmt_real(*x),
                other => unreachable!("a Real variable with start {other:?}"),
            });
            Var::Float64(a)
        }
        VarType::Integer => {
            a.min = v.min.map(|x| (x as i64).to_string());
            a.max = v.max.map(|x| (x as i64).to_string());
            a.start = start.map(|s| match s {
                Value::Integer(x) => x.to_string(),
                other => unreachable!("an Integer variable with start {other:?}"),
            });
            Var::Int32(a)
        }
        VarType::Boolean => {
            a.start = start.map(|s| match s {
                Value::Boolean(x) => x.to_string(),
                other => unreachable!("a Boolean variable with start {other:?}"),
            });
            Var::Boolean(a)
        }
        VarType::String => {
            a.string_start = start.map(|s| StringStart {
                value: match s {
                    Value::String(x) => x.clone(),
                    other => unreachable!("a String variable with start {other:?}"),
                },
            });
            Var::String(a)
        }
    }
}

/// Value references (ascending, space separated) of the variables `keep`
/// selects: a 3.0 `dependencies` attribute.
fn reference_list(md: &ModelDescription, keep: impl Fn(&Variable) -> bool) -> String {
    let mut refs: Vec<u32> = md.variables.iter().filter(|v| keep(v)).map(vr3).collect();
    refs.sort_unstable();
    refs.iter()
        .map(u32::to_string)
        .collect::<Vec<_>>()
        .join(" ")
}

/// The same unknowns and dependencies as the 2.0 ModelStructure
/// (`xml::model_structure` explains them), by value reference.
fn model_structure(md: &ModelDescription) -> ModelStructure {
    let direct = |v: &Variable, u: &Variable| {
        u.causality == Causality::Input
            && v.dependencies.as_ref().is_some_and(|d| d.contains(&u.name))
    };
    let outputs = md
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| Unknown {
            value_reference: vr3(v),
            dependencies: v
                .dependencies
                .as_ref()
                .map(|_| reference_list(md, |u| direct(v, u))),
        })
        .collect();
    let initial_unknowns = md
        .variables
        .iter()
        .filter(|v| shared::is_initial_unknown(v))
        .map(|v| Unknown {
            value_reference: vr3(v),
            dependencies: v.dependencies.as_ref().map(|_| {
                reference_list(md, |u| {
                    direct(v, u)
                        || (u.effective_initial() == Some(Initial::Exact)
                            && u.variability != Variability::Constant)
                })
            }),
        })
        .collect();
    ModelStructure {
        outputs,
        initial_unknowns,
    }
}

fn to_xml(md: &ModelDescription, token: &str) -> String {
    let mut variables = vec![time_variable(md)];
    variables.extend(md.variables.iter().map(variable));
    let fmd = Fmd {
        fmi_version: "3.0",
        model_name: &md.model_name,
        token,
        description: &md.description,
        author: &md.author,
        version: &md.version,
        generation_tool: &md.generation_tool,
        naming: "flat",
        co_simulation: CoSimulation {
            model_identifier: &md.model_identifier,
            needs_execution_tool: false,
            once_per_process: false,
            get_set_state: true,
            serialize_state: true,
            directional: false,
            adjoint: false,
            per_element: false,
            variable_step: true,
            max_output_derivative_order: 0,
            intermediate_update: false,
            early_return: false,
            early_after_update: false,
            event_mode: false,
            evaluate_discrete_states: false,
        },
        units: shared::unit_definitions(md),
        log_categories: shared::log_categories(md, "fmi3"),
        default_experiment: shared::default_experiment(md),
        model_variables: ModelVariables { variables },
        model_structure: model_structure(md),
    };
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    fmd.serialize(ser).expect("the description serializes");
    format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
}

/// The elements FMI 3.0 writes as FMI 2.0 did (units, log categories, the
/// default experiment, the attribute spellings), in the serde types of the
/// writer before the 2.0 side moved to `schema`: the 3.0 descriptions are
/// pinned byte for byte by their goldens with these.
mod shared {
    use crate::description::{
        fmt_real, Causality, Initial, ModelDescription, Variability, Variable,
    };
    use serde::Serialize;
    use sha2::{Digest, Sha256};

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

    pub(super) fn causality(c: Causality) -> &'static str {
        match c {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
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

    /// The log categories of a model; `prefix` names the version's functions
    /// and statuses in the descriptions ("fmi2", "fmi3"). FMI 3.0 reports
    /// errors only under enabled categories (`fmi2::logging`), so its
    /// descriptions do not promise they are always reported.
    pub(super) fn log_categories(md: &ModelDescription, prefix: &str) -> LogCategories {
        LogCategories {
            categories: crate::description::log_categories::categories(md)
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
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::test_model::Conformance;
    use crate::fmi2::Model;

    #[test]
    fn references_are_unique_and_split_back() {
        let md = Conformance::description();
        let mut seen: Vec<u32> = md.variables.iter().map(vr3).collect();
        seen.push(TIME_VALUE_REFERENCE);
        let n = seen.len();
        seen.sort_unstable();
        seen.dedup();
        assert_eq!(seen.len(), n, "a value reference is used twice");
        for v in &md.variables {
            assert_eq!(
                split_value_reference(vr3(v)),
                Some((Some(v.var_type()), v.value_reference))
            );
        }
        assert_eq!(split_value_reference(TIME_VALUE_REFERENCE), Some((None, 0)));
        assert_eq!(split_value_reference(TIME_VALUE_REFERENCE + 1), None);
    }

    #[test]
    fn same_names_units_and_ranges_as_2_0() {
        let md = Conformance::description();
        let x3 = generate(md).xml;
        assert!(x3.contains("fmiVersion=\"3.0\""));
        assert!(!x3.contains("guid=") && !x3.contains("ScalarVariable"));
        assert!(x3.contains(
            "<Float64 name=\"time\" valueReference=\"4000000\" description=\"Simulation time\" causality=\"independent\" variability=\"continuous\"/>"
        ), "{x3}");
        assert!(x3.contains("<Start value=\"lag\"/>"), "{x3}");
        assert!(x3.contains("canGetAndSetFMUState=\"true\""));
        assert!(x3.contains("canSerializeFMUState=\"true\""));
        assert!(x3.contains("hasEventMode=\"false\""));
        for v in &md.variables {
            let tag = format!(
                "<{} name=\"{}\" valueReference=\"{}\"",
                type_name(v.var_type()),
                v.name,
                vr3(v)
            );
            assert!(x3.contains(&tag), "{tag} missing");
        }
        assert!(x3.contains("Messages with status fmi3Warning"));
    }

    #[test]
    fn token_is_the_hash_and_differs_from_the_guid() {
        let md = Conformance::description();
        let g = generate(md);
        assert!(g
            .xml
            .contains(&format!("instantiationToken=\"{}\"", g.instantiation_token)));
        assert_ne!(g.instantiation_token, crate::description::generate(md).guid);
        let mut changed = md.clone();
        changed.variables[0].description.push('!');
        assert_ne!(
            generate(&changed).instantiation_token,
            g.instantiation_token
        );
    }
}
