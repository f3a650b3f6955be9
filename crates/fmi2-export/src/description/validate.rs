//! Checks of a variable table against the FMI 2.0 rules (and the project's
//! own: a unit on every Real, a description on every variable), so that a
//! model's mistake shows in `cargo test` and not only in `fmpy validate`.

use super::{Causality, Initial, ModelDescription, Value, VarType, Variability, Variable};
use std::collections::HashSet;

fn legal_initials(v: &Variable) -> Option<&'static [Option<Initial>]> {
    use Causality::*;
    use Initial::*;
    use Variability::*;
    Some(match (v.causality, v.variability) {
        (Parameter, Fixed | Tunable) => &[None, Some(Exact)],
        (CalculatedParameter, Fixed | Tunable) => &[None, Some(Approx), Some(Calculated)],
        (Input, Discrete | Continuous) => &[None],
        (Output, Constant) => &[None, Some(Exact)],
        (Output, Discrete | Continuous) => &[None, Some(Exact), Some(Approx), Some(Calculated)],
        (Local, Constant) => &[None, Some(Exact)],
        (Local, Fixed | Tunable) => &[None, Some(Approx), Some(Calculated)],
        (Local, Discrete | Continuous) => &[None, Some(Exact), Some(Approx), Some(Calculated)],
        _ => return None,
    })
}

/// Every problem found, one message each; empty when the table is fine.
pub fn validate(md: &ModelDescription) -> Vec<String> {
    let mut p = Vec::new();
    let mut names = HashSet::new();
    let units: HashSet<&str> = md.units.iter().map(|u| u.name.as_str()).collect();
    for v in &md.variables {
        let n = &v.name;
        if !names.insert(n.as_str()) {
            p.push(format!("{n}: duplicate name"));
        }
        match legal_initials(v) {
            None => p.push(format!(
                "{n}: causality {:?} with variability {:?} is illegal",
                v.causality, v.variability
            )),
            Some(ok) if !ok.contains(&v.initial) => p.push(format!(
                "{n}: initial {:?} is illegal for {:?}/{:?}",
                v.initial, v.causality, v.variability
            )),
            _ => {}
        }
        if v.variability == Variability::Continuous && v.var_type() != VarType::Real {
            p.push(format!("{n}: only Real variables can be continuous"));
        }
        if v.description.trim().is_empty() {
            p.push(format!("{n}: no description"));
        }
        match (&v.start, &v.unit) {
            (Value::Real(_), None) => p.push(format!("{n}: a Real without unit")),
            (Value::Real(_), Some(u)) if !units.contains(u.as_str()) => {
                p.push(format!("{n}: unit {u} is not in the unit table"))
            }
            (Value::Real(x), _) if !x.is_finite() && v.has_start() => {
                p.push(format!("{n}: start value {x} is not finite"))
            }
            _ => {}
        }
        if let (Some(d), Some(u)) = (&v.display_unit, &v.unit) {
            let unit = md.units.iter().find(|x| &x.name == u);
            if !unit.is_some_and(|x| x.display_units.iter().any(|(n, _)| n == d)) {
                p.push(format!(
                    "{n}: display unit {d} is not a display unit of {u}"
                ));
            }
        }
        let start = match v.start {
            Value::Real(x) => Some(x),
            Value::Integer(x) => Some(x as f64),
            _ => None,
        };
        if let (Some(x), true) = (start, v.has_start()) {
            if v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m) {
                p.push(format!("{n}: start {x} outside [{:?}, {:?}]", v.min, v.max));
            }
        }
    }
    for v in &md.variables {
        let Some(deps) = &v.dependencies else {
            continue;
        };
        if v.causality != Causality::Output {
            p.push(format!("{}: dependencies declared on a non-output", v.name));
        }
        for d in deps {
            if md
                .variable(d)
                .is_none_or(|u| u.causality != Causality::Input)
            {
                p.push(format!("{}: depends on {d}, which is not an input", v.name));
            }
        }
    }
    for t in [
        VarType::Real,
        VarType::Integer,
        VarType::Boolean,
        VarType::String,
    ] {
        let mut vrs: Vec<u32> = md.variables_of(t).map(|v| v.value_reference).collect();
        vrs.sort_unstable();
        if vrs.iter().enumerate().any(|(i, &r)| r != i as u32) {
            p.push(format!(
                "{t:?} value references are not 0..{} without gaps or repeats: {vrs:?}",
                vrs.len()
            ));
        }
    }
    let de = &md.default_experiment;
    if !(de.step_size > 0.0 && de.stop_time > de.start_time && de.tolerance > 0.0) {
        p.push(format!(
            "default experiment {de:?} is not a valid experiment"
        ));
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::test_model::Conformance;
    use crate::fmi2::Model;

    #[test]
    fn conformance_model_is_valid() {
        assert_eq!(validate(Conformance::description()), Vec::<String>::new());
    }

    #[test]
    fn mistakes_are_found() {
        let mut md = Conformance::description().clone();
        md.variables[0].causality = Causality::Parameter; // continuous parameter
        md.variables[1].unit = Some("furlong".into());
        md.variables[2].value_reference = 7;
        md.variables[3].description.clear();
        let p = validate(&md);
        assert!(p.iter().any(|m| m.contains("illegal")), "{p:?}");
        assert!(p.iter().any(|m| m.contains("furlong")), "{p:?}");
        assert!(p.iter().any(|m| m.contains("value references")), "{p:?}");
        assert!(p.iter().any(|m| m.contains("no description")), "{p:?}");
    }

    #[test]
    fn dependencies_must_name_inputs_of_an_output() {
        let mut md = Conformance::description().clone();
        let out = md.variables.iter().position(|v| v.name == "x").unwrap();
        md.variables[out].dependencies = Some(vec!["u".into()]);
        assert_eq!(validate(&md), Vec::<String>::new());
        md.variables[out].dependencies = Some(vec!["k".into(), "nope".into()]);
        let p = validate(&md);
        assert!(p.iter().any(|m| m.contains("depends on k")), "{p:?}");
        assert!(p.iter().any(|m| m.contains("depends on nope")), "{p:?}");
        let inp = md.variables.iter().position(|v| v.name == "u").unwrap();
        md.variables[inp].dependencies = Some(vec![]);
        assert!(validate(&md).iter().any(|m| m.contains("non-output")));
    }
}
