//! modelDescription.xml of FMI 3.0 from the same variable table as the FMI
//! 2.0 one (`xml.rs`), and its instantiation token: a SHA-256 of the XML
//! written with an empty token, as the 2.0 GUID is. It is written through
//! the typed schema of 3.0 (`schema3`, whose common elements are
//! `schema`'s, built by the same functions as the 2.0 ones).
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

use super::schema::{Category, Double, LogCategories};
use super::schema3::{
    Boolean3, CoSimulation3, Float64, FmiModelDescription3, Int32, ModelStructure3, ModelVariable3,
    ModelVariables3, String3, StringStart, Unknown3,
};
use super::xml::{default_experiment, guid_of, unit_definitions};
use super::{Causality, Initial, ModelDescription, Value, VarType, Variability, Variable};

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
    let token = guid_of(&to_xml(md, ""));
    Generated3 {
        xml: to_xml(md, &token),
        instantiation_token: token,
    }
}

fn vr3(v: &Variable) -> u32 {
    value_reference(v.var_type(), v.value_reference)
}

/// The independent variable. Its unit is "s" where the model defines that
/// unit; otherwise left out, which the standard reads as seconds (a unit
/// attribute must name a defined unit).
fn time_variable(md: &ModelDescription) -> ModelVariable3 {
    let has_seconds = md.units.iter().any(|u| u.name == "s");
    ModelVariable3::Float64(Float64 {
        name: TIME_NAME.to_string(),
        value_reference: TIME_VALUE_REFERENCE,
        description: Some("Simulation time".to_string()),
        causality: Causality::Independent,
        variability: Variability::Continuous,
        unit: has_seconds.then(|| "s".to_string()),
        ..Float64::default()
    })
}

/// One table variable as its typed 3.0 element: the attributes of 2.0
/// (inputs without `initial`, as in 2.0), the 3.0 value reference.
fn variable(v: &Variable) -> ModelVariable3 {
    let name = v.name.clone();
    let value_reference = vr3(v);
    let description = (!v.description.is_empty()).then(|| v.description.clone());
    let (causality, variability) = (v.causality, v.variability);
    let initial = if v.causality == Causality::Input {
        None
    } else {
        v.initial
    };
    let start = v.has_start().then_some(&v.start);
    match v.var_type() {
        VarType::Real => ModelVariable3::Float64(Float64 {
            name,
            value_reference,
            description,
            causality,
            variability,
            initial,
            unit: v.unit.clone(),
            display_unit: v.display_unit.clone(),
            min: v.min.map(Double),
            max: v.max.map(Double),
            start: start.map(|s| match s {
                Value::Real(x) => Double(*x),
                other => unreachable!("a Real variable with start {other:?}"),
            }),
        }),
        VarType::Integer => ModelVariable3::Int32(Int32 {
            name,
            value_reference,
            description,
            causality,
            variability,
            initial,
            min: v.min.map(|x| x as i32),
            max: v.max.map(|x| x as i32),
            start: start.map(|s| match s {
                Value::Integer(x) => *x,
                other => unreachable!("an Integer variable with start {other:?}"),
            }),
        }),
        VarType::Boolean => ModelVariable3::Boolean(Boolean3 {
            name,
            value_reference,
            description,
            causality,
            variability,
            initial,
            start: start.map(|s| match s {
                Value::Boolean(x) => *x,
                other => unreachable!("a Boolean variable with start {other:?}"),
            }),
        }),
        VarType::String => ModelVariable3::String(String3 {
            name,
            value_reference,
            description,
            causality,
            variability,
            initial,
            start: start.map(|s| StringStart {
                value: match s {
                    Value::String(x) => x.clone(),
                    other => unreachable!("a String variable with start {other:?}"),
                },
            }),
        }),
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
fn model_structure(md: &ModelDescription) -> ModelStructure3 {
    let direct = |v: &Variable, u: &Variable| {
        u.causality == Causality::Input
            && v.dependencies.as_ref().is_some_and(|d| d.contains(&u.name))
    };
    let outputs = md
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| Unknown3 {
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
        .filter(|v| is_initial_unknown(v))
        .map(|v| Unknown3 {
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
    ModelStructure3 {
        outputs,
        initial_unknowns,
    }
}

/// The schema's 3.0 document of a model's table.
pub fn schema_of(md: &ModelDescription, token: &str) -> FmiModelDescription3 {
    let mut variables = vec![time_variable(md)];
    variables.extend(md.variables.iter().map(variable));
    FmiModelDescription3 {
        fmi_version: "3.0".into(),
        model_name: md.model_name.clone(),
        instantiation_token: token.into(),
        description: Some(md.description.clone()),
        author: Some(md.author.clone()),
        version: Some(md.version.clone()),
        generation_tool: Some(md.generation_tool.clone()),
        variable_naming_convention: Some("flat".into()),
        co_simulation: Some(co_simulation(md)),
        unit_definitions: unit_definitions(md),
        log_categories: Some(log_categories(md)),
        default_experiment: Some(default_experiment(md)),
        model_variables: ModelVariables3 { variables },
        model_structure: model_structure(md),
    }
}

/// The capabilities of the 3.0 layer (src/fmi3): variable steps, FMU state
/// get/set and serialization; no event mode, no early return, no
/// intermediate update, no derivatives of any kind.
fn co_simulation(md: &ModelDescription) -> CoSimulation3 {
    CoSimulation3 {
        model_identifier: md.model_identifier.clone(),
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        can_handle_variable_communication_step_size: true,
        ..CoSimulation3::default()
    }
}

fn to_xml(md: &ModelDescription, token: &str) -> String {
    schema_of(md, token).to_xml()
}

/// The log categories of a model as 2.0 declares them, with the 3.0 names of
/// the functions and statuses in their descriptions. FMI 3.0 reports errors
/// only under enabled categories (`fmi2::logging`), so its descriptions do
/// not promise they are always reported.
fn log_categories(md: &ModelDescription) -> LogCategories {
    LogCategories {
        categories: super::log_categories::categories(md)
            .into_iter()
            .map(|(name, description)| Category {
                name,
                description: Some(
                    description
                        .replace(" (always reported, whatever the settings)", "")
                        .replace("fmi2", "fmi3"),
                ),
            })
            .collect(),
    }
}

/// An initial unknown: an output computed at initialization (approx or
/// calculated) or a calculated parameter.
fn is_initial_unknown(v: &Variable) -> bool {
    (v.causality == Causality::Output
        && matches!(
            v.effective_initial(),
            Some(Initial::Approx | Initial::Calculated)
        ))
        || v.causality == Causality::CalculatedParameter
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

    /// What the writer writes, the schema reads back unchanged: one set of
    /// 3.0 types for both directions, as for 2.0.
    #[test]
    fn the_written_document_reads_back_equal() {
        let md = Conformance::description();
        let doc = schema_of(md, &generate(md).instantiation_token);
        let xml = doc.to_xml();
        assert_eq!(xml, generate(md).xml);
        let read = super::super::schema3::FmiModelDescription3::from_xml(&xml).unwrap();
        assert_eq!(read, doc, "{xml}");
        assert_eq!(read.model_variables.variables.len(), md.variables.len() + 1);
    }
}
