//! modelDescription.xml from the variable table, written through the
//! serde types of `schema`, and the GUID: a SHA-256 of the XML written with
//! an empty GUID, so that any change of the interface (a variable, a unit,
//! a start value, a capability flag) changes the GUID, and the binary,
//! built from the same table, checks it.

use super::schema::{
    self, BaseUnit, Category, CoSimulation, DisplayUnit, Double, FmiModelDescription,
    LogCategories, ModelStructure, ModelVariable, ModelVariables, UnitDefinitions, Unknown,
    Unknowns,
};
use super::{Causality, Initial, ModelDescription, Value, VarType, Variability, Variable};
use sha2::{Digest, Sha256};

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

/// The first 128 bits of the SHA-256 of `xml`, as a GUID (the 3.0
/// instantiation token is made the same way).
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

fn scalar_variable(v: &Variable) -> schema::ScalarVariable {
    let mut sv = schema::ScalarVariable {
        name: v.name.clone(),
        value_reference: v.value_reference,
        description: (!v.description.is_empty()).then(|| v.description.clone()),
        causality: v.causality,
        variability: v.variability,
        initial: if v.causality == Causality::Input {
            None
        } else {
            v.initial
        },
        real: None,
        integer: None,
        boolean: None,
        string: None,
        enumeration: None,
    };
    let start = v.has_start().then_some(&v.start);
    match v.var_type() {
        VarType::Real => {
            sv.real = Some(schema::RealType {
                declared_type: None,
                unit: v.unit.clone(),
                display_unit: v.display_unit.clone(),
                start: start.map(|s| match s {
                    Value::Real(x) => Double(*x),
                    _ => unreachable!("a Real's start is a Real"),
                }),
                min: v.min.map(Double),
                max: v.max.map(Double),
            })
        }
        VarType::Integer => {
            sv.integer = Some(schema::IntegerType {
                declared_type: None,
                start: start.map(|s| match s {
                    Value::Integer(x) => *x,
                    _ => unreachable!("an Integer's start is an Integer"),
                }),
                // Integer bounds are integers in the XSD.
                min: v.min.map(|x| x as i32),
                max: v.max.map(|x| x as i32),
            })
        }
        VarType::Boolean => {
            sv.boolean = Some(schema::BooleanType {
                declared_type: None,
                start: start.map(|s| matches!(s, Value::Boolean(true))),
            })
        }
        VarType::String => {
            sv.string = Some(schema::StringType {
                declared_type: None,
                start: start.map(|s| match s {
                    Value::String(x) => x.clone(),
                    _ => unreachable!("a String's start is a String"),
                }),
            })
        }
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

/// The schema's document of a model's table.
pub fn schema_of(md: &ModelDescription, guid: &str) -> FmiModelDescription {
    FmiModelDescription {
        fmi_version: "2.0".into(),
        model_name: md.model_name.clone(),
        guid: Some(guid.into()),
        description: Some(md.description.clone()),
        author: Some(md.author.clone()),
        version: Some(md.version.clone()),
        copyright: None,
        license: None,
        generation_tool: Some(md.generation_tool.clone()),
        variable_naming_convention: Some("flat".into()),
        number_of_event_indicators: Some(0),
        co_simulation: Some(co_simulation(md)),
        unit_definitions: unit_definitions(md),
        log_categories: Some(LogCategories {
            categories: super::log_categories::categories(md)
                .into_iter()
                .map(|(name, description)| Category {
                    name,
                    description: Some(description),
                })
                .collect(),
        }),
        default_experiment: Some(default_experiment(md)),
        model_variables: ModelVariables {
            variables: md
                .variables
                .iter()
                .map(|v| ModelVariable::ScalarVariable(scalar_variable(v)))
                .collect(),
        },
        model_structure: model_structure(md),
    }
}

fn to_xml(md: &ModelDescription, guid: &str) -> String {
    schema_of(md, guid).to_xml()
}

/// The capabilities the export layer implements for every model: variable
/// steps, FMU state get/set and serialization, no directional derivatives.
fn co_simulation(md: &ModelDescription) -> CoSimulation {
    CoSimulation {
        model_identifier: md.model_identifier.clone(),
        needs_execution_tool: false,
        can_handle_variable_communication_step_size: true,
        can_interpolate_inputs: false,
        max_output_derivative_order: 0,
        can_run_asynchronuously: false,
        can_be_instantiated_only_once_per_process: false,
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: true,
        can_serialize_fmu_state: true,
        provides_directional_derivative: false,
    }
}

/// The units in SI base exponents; a factor only where it is not 1, and
/// no element at all for a model without units.
pub(super) fn unit_definitions(md: &ModelDescription) -> Option<UnitDefinitions> {
    (!md.units.is_empty()).then(|| UnitDefinitions {
        units: md
            .units
            .iter()
            .map(|u| schema::Unit {
                name: u.name.clone(),
                base_unit: Some(BaseUnit {
                    kg: u.kg,
                    m: u.m,
                    s: u.s,
                    rad: u.rad,
                    factor: (u.factor != 1.0).then_some(Double(u.factor)),
                    ..BaseUnit::default()
                }),
                display_units: u
                    .display_units
                    .iter()
                    .map(|(n, f)| DisplayUnit {
                        name: n.clone(),
                        factor: Some(Double(*f)),
                        offset: None,
                    })
                    .collect(),
            })
            .collect(),
    })
}

/// `<DefaultExperiment>`, every attribute given (2.0 and 3.0 alike).
pub(super) fn default_experiment(md: &ModelDescription) -> schema::DefaultExperiment {
    let de = &md.default_experiment;
    schema::DefaultExperiment {
        start_time: Some(Double(de.start_time)),
        stop_time: Some(Double(de.stop_time)),
        tolerance: Some(Double(de.tolerance)),
        step_size: Some(Double(de.step_size)),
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
        derivatives: None,
        outputs: unknowns(
            md,
            |v| v.causality == Causality::Output,
            |v| {
                v.dependencies
                    .as_ref()
                    .map(|_| index_list(md, |u| direct(v, u)))
            },
        ),
        initial_unknowns: unknowns(
            md,
            |v| {
                (v.causality == Causality::Output
                    && matches!(
                        v.effective_initial(),
                        Some(Initial::Approx | Initial::Calculated)
                    ))
                    || v.causality == Causality::CalculatedParameter
            },
            |v| {
                v.dependencies.as_ref().map(|_| {
                    index_list(md, |u| {
                        direct(v, u)
                            || (u.effective_initial() == Some(Initial::Exact)
                                && u.variability != Variability::Constant)
                    })
                })
            },
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::test_model::Conformance;
    use crate::fmi2::Model;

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
