//! The models this library exports as FMUs, one file each.
//!
//! Every model listed in `fmi2_export!` can be instantiated through the C ABI
//! (selected by GUID), and, listed in `fmi3_export!`, as FMI 3.0 (selected
//! by instantiation token). The conformance model of the FMI layer is not listed:
//! it is exported by a library of its own (crates/fmi2-export/examples/fmi2_conformance.rs), so
//! that the FMUs users get hold only the project's models.
pub mod abs;
pub mod active_suspension;
pub mod plant;

use crate::spec::{self, Acts, Field, ParamError, ParamSpec};
use fmi2_export::description::Causality;
use fmi2_export::fmi2::{family, Model, ModelError, Row};

/// A refused parameter as the FMI layer reports it: one parameter by its
/// name, a rule between several as the parameters refused together. The
/// `ParamError` is the source (its message is the one logged).
impl From<ParamError> for ModelError {
    fn from(e: ParamError) -> ModelError {
        match e.name() {
            Some(name) => ModelError::parameter(name.to_string(), e),
            None => ModelError::parameters(e),
        }
    }
}

/// One row per corner fR, fL, rR, rL (the order of every corner array of
/// the physics and the controllers): `row(k, corner)`.
fn per_corner<P, I, O>(row: impl Fn(usize, &'static str) -> Row<P, I, O>) -> Vec<Row<P, I, O>> {
    family(&crate::control::CORNERS, row)
}

/// The row of one parameter spec (src/spec.rs): its name, unit,
/// description, range and field as declared beside the struct; the start
/// value is the field in `P::default()`.
fn spec_row<P: Default + 'static, I: 'static, O: 'static>(s: &ParamSpec<P>) -> Row<P, I, O> {
    let description = s.description_for(&P::default());
    let mut r = match s.field {
        Field::Real(_, field) => Row::param(s.name, s.unit, description, field),
        Field::Integer(_, field) => Row::integer_param(s.name, description, field),
    };
    if let Some(u) = s.display_unit {
        r = r.display_unit(u);
    }
    if let Some(x) = s.fmu_start {
        r = r.start(x);
    }
    if let Some(min) = s.min {
        r = r.min(min);
    }
    if let Some(max) = s.max {
        r = r.max(max);
    }
    match s.xml_after {
        Some(a) => r.xml_after(a),
        None => r,
    }
}

/// The rows of a struct's specs, taken in spec order while a model's table
/// is built: `through(name)` the specs up to and including `name`, `one`
/// the next (which must be `name`), `rest` all that are left. The specs'
/// order is their value-reference order within each type; the names here
/// only place them among the model's other rows (and a mismatch panics
/// when the table is built, i.e. in every test).
pub(crate) struct SpecRows<P: 'static> {
    specs: &'static [ParamSpec<P>],
    next: usize,
}

impl<P: Default + 'static> SpecRows<P> {
    pub(crate) fn new(specs: &'static [ParamSpec<P>]) -> Self {
        SpecRows { specs, next: 0 }
    }

    pub(crate) fn through<I: 'static, O: 'static>(&mut self, name: &str) -> Vec<Row<P, I, O>> {
        let end = self.specs[self.next..]
            .iter()
            .position(|s| s.name == name)
            .unwrap_or_else(|| panic!("no spec {name} after the ones taken"))
            + self.next
            + 1;
        let v = self.specs[self.next..end].iter().map(spec_row).collect();
        self.next = end;
        v
    }

    pub(crate) fn one<I: 'static, O: 'static>(&mut self, name: &str) -> Row<P, I, O> {
        assert_eq!(self.specs.get(self.next).map(|s| s.name), Some(name));
        self.through(name).pop().unwrap()
    }

    pub(crate) fn rest<I: 'static, O: 'static>(&mut self) -> Vec<Row<P, I, O>> {
        let v = self.specs[self.next..].iter().map(spec_row).collect();
        self.next = self.specs.len();
        v
    }
}

/// A parameter of one of our FMUs and when it acts (spec::Acts): the list
/// `study --describe-json` gives, so the Python sweeps name no FMU variable
/// and no physics fact of their own.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamInfo {
    /// The FMU's model identifier (CrashPlant, AbsController, ActiveSuspension).
    pub fmu: String,
    pub name: String,
    /// The unit ("" for an Integer).
    pub unit: String,
    pub acts: Acts,
}

/// Every parameter of the three FMUs, each FMU's in the order of its
/// modelDescription.
pub fn parameters() -> Vec<ParamInfo> {
    let mut v = parameters_of::<plant::CrashPlant>(plant::acts);
    v.extend(parameters_of::<abs::AbsController>(|n| {
        spec::acts(crate::control::abs::SPECS, n).unwrap_or(Acts::Always)
    }));
    v.extend(parameters_of::<active_suspension::ActiveSuspension>(|n| {
        spec::acts(crate::control::active_suspension::SPECS, n).unwrap_or(Acts::Always)
    }));
    v
}

fn parameters_of<M: Model>(acts: impl Fn(&str) -> Acts) -> Vec<ParamInfo> {
    let md = M::description();
    md.variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
        .map(|v| ParamInfo {
            fmu: md.model_identifier.clone(),
            name: v.name.clone(),
            unit: v.unit.clone().unwrap_or_default(),
            acts: acts(&v.name),
        })
        .collect()
}

fmi2_export::fmi2_export!(
    plant::CrashPlant,
    abs::AbsController,
    active_suspension::ActiveSuspension,
);

// The same models as FMI 3.0 (fmi3* symbols of the same library, so the
// library is packed into either version's FMU).
fmi2_export::fmi3_export!(
    plant::CrashPlant,
    abs::AbsController,
    active_suspension::ActiveSuspension,
);
