//! Types of the variable table (FMI 2.0 ScalarVariable attributes).

use serde::{Deserialize, Serialize};

pub use super::schema::{Causality, Initial, Variability};

/// The type of a scalar variable; value references are numbered per type.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

/// A start value (its variant fixes the variable's type).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    pub fn var_type(&self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Integer(_) => VarType::Integer,
            Value::Boolean(_) => VarType::Boolean,
            Value::String(_) => VarType::String,
        }
    }
}

/// One scalar variable of the table.
///
/// Value references are dense per type: the Real variables of a model have
/// value references 0..n_real, the Integers 0..n_int, and so on, so that the
/// runtime stores them in plain vectors indexed by value reference.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Variable {
    pub name: String,
    pub value_reference: u32,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` leaves the attribute out (the standard's default applies).
    pub initial: Option<Initial>,
    /// Start value. Also the value an output has before the first step when
    /// `initial` is `Calculated` (written to the XML only where allowed).
    pub start: Value,
    /// Name of a unit from the model's unit table (Real only).
    pub unit: Option<String>,
    pub display_unit: Option<String>,
    pub description: String,
    /// Legal range (Real and Integer); enforced when the value is set.
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For an output: the inputs (by name) its value reads directly, so
    /// that it changes when one of them is set without a step. `None`
    /// declares nothing (the ModelStructure's `dependencies` attribute is
    /// left out: by the standard the output depends on every input);
    /// `Some(vec![])`, an output computed from the model's state alone.
    /// The model tables (`fmi2::table`) set it for every output row.
    #[serde(default)]
    pub dependencies: Option<Vec<String>>,
}

impl Variable {
    /// The `initial` attribute in force (the explicit one or the standard's
    /// default for the causality/variability combination).
    pub fn effective_initial(&self) -> Option<Initial> {
        if let Some(i) = self.initial {
            return Some(i);
        }
        match (self.causality, self.variability) {
            (Causality::Input, _) => None,
            (Causality::Parameter, _) => Some(Initial::Exact),
            (_, Variability::Constant) => Some(Initial::Exact),
            _ => Some(Initial::Calculated),
        }
    }

    /// Whether the variable carries a start value in the XML (and so may be
    /// set before initialization).
    pub fn has_start(&self) -> bool {
        self.causality == Causality::Input
            || matches!(
                self.effective_initial(),
                Some(Initial::Exact | Initial::Approx)
            )
    }

    fn new(
        name: &str,
        vr: u32,
        causality: Causality,
        variability: Variability,
        start: Value,
    ) -> Self {
        Variable {
            name: name.to_string(),
            value_reference: vr,
            causality,
            variability,
            initial: None,
            start,
            unit: None,
            display_unit: None,
            description: String::new(),
            min: None,
            max: None,
            dependencies: None,
        }
    }

    /// A Real parameter (fixed: set before initialization only).
    pub fn parameter(name: &str, vr: u32, start: f64, unit: &str, description: &str) -> Self {
        Variable::new(
            name,
            vr,
            Causality::Parameter,
            Variability::Fixed,
            Value::Real(start),
        )
        .unit(unit)
        .describe(description)
        .initial(Initial::Exact)
    }

    /// A Real continuous input.
    pub fn input(name: &str, vr: u32, start: f64, unit: &str, description: &str) -> Self {
        Variable::new(
            name,
            vr,
            Causality::Input,
            Variability::Continuous,
            Value::Real(start),
        )
        .unit(unit)
        .describe(description)
    }

    /// A Real continuous output (initial = calculated).
    pub fn output(name: &str, vr: u32, unit: &str, description: &str) -> Self {
        Variable::new(
            name,
            vr,
            Causality::Output,
            Variability::Continuous,
            Value::Real(0.0),
        )
        .unit(unit)
        .describe(description)
        .initial(Initial::Calculated)
    }

    /// An Integer parameter (fixed).
    pub fn integer_parameter(name: &str, vr: u32, start: i32, description: &str) -> Self {
        Variable::new(
            name,
            vr,
            Causality::Parameter,
            Variability::Fixed,
            Value::Integer(start),
        )
        .describe(description)
        .initial(Initial::Exact)
    }

    /// A Boolean discrete input.
    pub fn boolean_input(name: &str, vr: u32, start: bool, description: &str) -> Self {
        Variable::new(
            name,
            vr,
            Causality::Input,
            Variability::Discrete,
            Value::Boolean(start),
        )
        .describe(description)
    }

    /// A Boolean discrete output (initial = calculated).
    pub fn boolean_output(name: &str, vr: u32, description: &str) -> Self {
        Variable::new(
            name,
            vr,
            Causality::Output,
            Variability::Discrete,
            Value::Boolean(false),
        )
        .describe(description)
        .initial(Initial::Calculated)
    }

    /// An Integer discrete output (initial = calculated).
    pub fn integer_output(name: &str, vr: u32, description: &str) -> Self {
        Variable::new(
            name,
            vr,
            Causality::Output,
            Variability::Discrete,
            Value::Integer(0),
        )
        .describe(description)
        .initial(Initial::Calculated)
    }

    pub fn unit(mut self, unit: &str) -> Self {
        self.unit = if unit.is_empty() {
            None
        } else {
            Some(unit.to_string())
        };
        self
    }
    pub fn display_unit(mut self, unit: &str) -> Self {
        self.display_unit = Some(unit.to_string());
        self
    }
    pub fn describe(mut self, description: &str) -> Self {
        self.description = description.to_string();
        self
    }
    pub fn initial(mut self, initial: Initial) -> Self {
        self.initial = Some(initial);
        self
    }
    pub fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }
    pub fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    pub fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
    /// Make a parameter tunable (may be set again between steps).
    pub fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }
    pub fn var_type(&self) -> VarType {
        self.start.var_type()
    }
}

/// A unit: SI base-unit exponents, factor and offset, plus display units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Unit {
    pub name: String,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    pub factor: f64,
    /// Display units: (name, factor) with value_display = factor * value.
    pub display_units: Vec<(String, f64)>,
}

impl Unit {
    pub fn new(name: &str, kg: i32, m: i32, s: i32, rad: i32) -> Self {
        Unit {
            name: name.to_string(),
            kg,
            m,
            s,
            rad,
            factor: 1.0,
            display_units: Vec::new(),
        }
    }
    pub fn with_display(mut self, name: &str, factor: f64) -> Self {
        self.display_units.push((name.to_string(), factor));
        self
    }
}

/// The DefaultExperiment of a model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
}

/// Everything the modelDescription.xml of one model says.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelDescription {
    pub model_name: String,
    /// Also the name of the shared library inside the FMU.
    pub model_identifier: String,
    pub description: String,
    pub author: String,
    pub version: String,
    /// The generationTool attribute: the tool that made the FMU, so a
    /// model's crate names itself (e.g. `concat!(env!("CARGO_PKG_NAME"), " ",
    /// env!("CARGO_PKG_VERSION"))`), not this layer.
    pub generation_tool: String,
    pub variables: Vec<Variable>,
    pub units: Vec<Unit>,
    pub default_experiment: DefaultExperiment,
    /// (name, description) of each log category.
    pub log_categories: Vec<(String, String)>,
    /// Extra HTML for documentation/index.html (the variable table is added
    /// by the packager).
    pub documentation_html: String,
}

impl ModelDescription {
    /// The variable of this name.
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// All variables of one type, in value-reference order.
    pub fn variables_of(&self, t: VarType) -> impl Iterator<Item = &Variable> {
        self.variables.iter().filter(move |v| v.var_type() == t)
    }
}
