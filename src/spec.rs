//! One declaration per parameter: the spec line beside a parameter struct.
//!
//! A `ParamSpec` gives a parameter's FMU name, unit, legal range,
//! description and the field it lives in. From the specs of a struct come
//!
//! - the per-parameter checks of its `validate()` (`check_all`: finite and
//!   inside [min, max], in spec order, with the name in the message);
//! - the rows of its FMU's table (`src/models/spec_rows.rs`), hence the
//!   variables of the modelDescription; the start value is the field's
//!   value in the struct's `Default`, as before;
//! - setting and reading a parameter by its FMU name (`set`, `get`), for the
//!   fits and tests that move parameters by name.
//!
//! So a bound is written once: the FMU refuses a value outside it, and
//! `validate()` refuses it when the struct is filled from Rust. Checks that
//! involve several parameters (geometry, rail curves, reaching the barrier)
//! stay code beside `validate()`.
//!
//! This module knows nothing of FMI; `src/models` turns specs into rows.

/// Why a parameter value, or a set of them, is refused. The messages are
/// the ones the FMUs log and the study prints; the variants let a caller
/// tell an unknown name from a bad value without reading them.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamError {
    /// No parameter has this FMU name.
    Unknown(String),
    /// An Integer parameter given a value that is no whole number in i32.
    NotWhole { name: &'static str, value: f64 },
    /// A value outside the parameter's own range, or not finite.
    OutOfRange {
        name: &'static str,
        /// The value as the message shows it (an Integer without a point).
        shown: String,
        limit: Limit,
        /// A Real (whose message adds "finite and").
        real: bool,
    },
    /// A rule between parameters, or one on a curve or rule table: a
    /// message is all there is.
    Rule(String),
}

/// The bound an `OutOfRange` value broke.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Limit {
    AtLeast(f64),
    AtMost(f64),
    Finite,
}

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ParamError::Unknown(name) => write!(f, "unknown parameter {name}"),
            ParamError::NotWhole { name, value } => {
                write!(f, "{name} = {value} must be a whole number")
            }
            ParamError::OutOfRange {
                name,
                shown,
                limit,
                real,
            } => {
                let finite = if *real { "finite and " } else { "" };
                match limit {
                    Limit::AtLeast(min) => write!(f, "{name} = {shown} must be {finite}>= {min}"),
                    Limit::AtMost(max) => write!(f, "{name} = {shown} must be {finite}<= {max}"),
                    Limit::Finite => write!(f, "{name} = {shown} must be finite"),
                }
            }
            ParamError::Rule(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for ParamError {}

/// For the callers whose errors are messages (the examples' and the
/// tools' command lines): `?` turns the error into its message.
impl From<ParamError> for String {
    fn from(e: ParamError) -> String {
        e.to_string()
    }
}

impl ParamError {
    /// The one parameter refused, when a single parameter is (not for a
    /// rule between several).
    pub fn name(&self) -> Option<&str> {
        match self {
            ParamError::Unknown(name) => Some(name),
            ParamError::NotWhole { name, .. } | ParamError::OutOfRange { name, .. } => Some(name),
            ParamError::Rule(_) => None,
        }
    }
}

/// Where a parameter lives in its struct `P`: a Real (`f64`) or an Integer
/// (`i32`) field, read through `get` and written through `get_mut`.
pub enum Field<P: 'static> {
    Real(fn(&P) -> f64, fn(&mut P) -> &mut f64),
    Integer(fn(&P) -> i32, fn(&mut P) -> &mut i32),
}

/// When a parameter can change the motion. `AfterContact`: the approach
/// up to first contact (a rail carrying force) does not read it, so a run
/// that differs only in such parameters is bit-identical up to contact and
/// the study's initial-speed solve (whose pre-impact runs never reach the
/// barrier) can be shared between them. Declared beside the parameter, with
/// the reason in the comment there; tests/after_contact.rs checks it by
/// running the physics with each such parameter moved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Acts {
    /// From t = 0 (the default: claim nothing).
    Always,
    /// Only once the car touches the barrier.
    AfterContact,
}

/// One parameter: written once, beside its struct (see the module docs).
pub struct ParamSpec<P: 'static> {
    /// The FMU name (also the name `set`/`get` and the messages use).
    pub name: &'static str,
    /// The unit (Real parameters; "" for Integers).
    pub unit: &'static str,
    pub description: &'static str,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// A display unit of the modelDescription (e.g. "deg" for an angle).
    pub display_unit: Option<&'static str>,
    /// A description that quotes the defaults: computed from
    /// `P::default()` in place of `description`.
    pub describe: Option<fn(&P) -> String>,
    /// The FMU's start value when it is not the struct's default.
    pub fmu_start: Option<f64>,
    /// Show the FMU variable right after this one in the XML (a parameter
    /// appended later, listed with the ones it belongs with).
    pub xml_after: Option<&'static str>,
    /// When it acts (`Acts`); not part of the modelDescription.
    pub acts: Acts,
    pub field: Field<P>,
}

impl<P> ParamSpec<P> {
    /// A spec with no range; `real!`/`integer!` build it.
    pub const fn new(
        name: &'static str,
        unit: &'static str,
        description: &'static str,
        field: Field<P>,
    ) -> Self {
        ParamSpec {
            name,
            unit,
            description,
            min: None,
            max: None,
            display_unit: None,
            describe: None,
            fmu_start: None,
            xml_after: None,
            acts: Acts::Always,
            field,
        }
    }

    /// Legal range [min, max]: the FMU's min/max and `validate()`'s bound.
    pub const fn range(mut self, min: f64, max: f64) -> Self {
        self.min = Some(min);
        self.max = Some(max);
        self
    }

    pub const fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }

    pub const fn display_unit(mut self, unit: &'static str) -> Self {
        self.display_unit = Some(unit);
        self
    }

    /// The description computed from the defaults `d` (see `describe`).
    pub const fn describe_with(mut self, describe: fn(&P) -> String) -> Self {
        self.describe = Some(describe);
        self
    }

    pub const fn fmu_start(mut self, x: f64) -> Self {
        self.fmu_start = Some(x);
        self
    }

    pub const fn xml_after(mut self, name: &'static str) -> Self {
        self.xml_after = Some(name);
        self
    }

    /// Declare that the parameter acts only after first contact (`Acts`).
    pub const fn after_contact(mut self) -> Self {
        self.acts = Acts::AfterContact;
        self
    }

    pub const fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }

    /// The description, computed from the defaults `d` where it quotes them.
    pub fn description_for(&self, d: &P) -> String {
        match self.describe {
            Some(f) => f(d),
            None => self.description.to_string(),
        }
    }

    /// The value in `p` (an Integer as f64).
    pub fn value(&self, p: &P) -> f64 {
        match self.field {
            Field::Real(get, _) => get(p),
            Field::Integer(get, _) => get(p) as f64,
        }
    }

    /// Store `x` in `p` (an Integer must be a whole number in i32).
    pub fn store(&self, p: &mut P, x: f64) -> Result<(), ParamError> {
        match self.field {
            Field::Real(_, get_mut) => *get_mut(p) = x,
            Field::Integer(_, get_mut) => {
                if x.fract() != 0.0 || !(i32::MIN as f64..=i32::MAX as f64).contains(&x) {
                    return Err(ParamError::NotWhole {
                        name: self.name,
                        value: x,
                    });
                }
                *get_mut(p) = x as i32;
            }
        }
        Ok(())
    }

    /// The parameter's own check: a Real finite, both inside [min, max].
    /// The messages are "`name` = `x` must be finite and >= `min`" (or
    /// "<= `max`"); an Integer's drop "finite and".
    pub fn check(&self, p: &P) -> Result<(), ParamError> {
        let (x, real) = match self.field {
            Field::Real(get, _) => (get(p), true),
            Field::Integer(get, _) => (get(p) as f64, false),
        };
        let limit = match (self.min, self.max) {
            (Some(min), _) if !(x.is_finite() && x >= min) => Limit::AtLeast(min),
            (_, Some(max)) if !(x.is_finite() && x <= max) => Limit::AtMost(max),
            _ if !x.is_finite() => Limit::Finite,
            _ => return Ok(()),
        };
        let shown = match self.field {
            Field::Real(get, _) => format!("{}", get(p)),
            Field::Integer(get, _) => format!("{}", get(p)),
        };
        Err(ParamError::OutOfRange {
            name: self.name,
            shown,
            limit,
            real,
        })
    }
}

/// Every spec's own check, in spec order; the first failure is returned.
pub fn check_all<P>(specs: &[ParamSpec<P>], p: &P) -> Result<(), ParamError> {
    specs.iter().try_for_each(|s| s.check(p))
}

/// Every Real parameter is finite (an Integer always is).
pub fn all_finite<P>(specs: &[ParamSpec<P>], p: &P) -> bool {
    specs.iter().all(|s| s.value(p).is_finite())
}

/// The spec named `name`, or why there is none.
pub fn find<'a, P>(specs: &'a [ParamSpec<P>], name: &str) -> Result<&'a ParamSpec<P>, ParamError> {
    specs
        .iter()
        .find(|s| s.name == name)
        .ok_or_else(|| ParamError::Unknown(name.to_string()))
}

/// Set the parameter named `name` (its FMU name) in `p`.
pub fn set<P>(specs: &[ParamSpec<P>], p: &mut P, name: &str, x: f64) -> Result<(), ParamError> {
    find(specs, name)?.store(p, x)
}

/// When the parameter named `name` acts; `None` if no spec has that name.
pub fn acts<P>(specs: &[ParamSpec<P>], name: &str) -> Option<Acts> {
    specs.iter().find(|s| s.name == name).map(|s| s.acts)
}

/// The value of the parameter named `name` (its FMU name) in `p`.
pub fn get<P>(specs: &[ParamSpec<P>], p: &P, name: &str) -> Result<f64, ParamError> {
    Ok(find(specs, name)?.value(p))
}

/// A Real parameter's spec: `real!(Struct.field, "name", "unit", "description")`,
/// then `.range(min, max)` / `.min(min)` / `.display_unit(u)`.
#[macro_export]
macro_rules! real {
    ($t:ident . $f:ident, $name:expr, $unit:expr, $desc:expr) => {
        $crate::spec::ParamSpec::<$t>::new(
            $name,
            $unit,
            $desc,
            $crate::spec::Field::Real(|p: &$t| p.$f, |p: &mut $t| &mut p.$f),
        )
    };
}

/// An Integer parameter's spec: `integer!(Struct.field, "name", "description")`.
#[macro_export]
macro_rules! integer {
    ($t:ident . $f:ident, $name:expr, $desc:expr) => {
        $crate::spec::ParamSpec::<$t>::new(
            $name,
            "",
            $desc,
            $crate::spec::Field::Integer(|p: &$t| p.$f, |p: &mut $t| &mut p.$f),
        )
    };
}
