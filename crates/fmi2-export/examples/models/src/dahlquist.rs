//! An example model unrelated to any project: the Dahlquist test equation
//! `der(x) = -k x` of the Modelica Reference-FMUs, exported by
//! examples/dahlquist.rs. It shows what a model written against this crate
//! needs (a state struct, a parameter struct, a table of rows, three
//! methods) and, having a closed-form
//! solution, checks the layer end to end against numbers derived by hand.
//!
//! As in the Reference-FMUs' Co-Simulation interface, the state is advanced
//! with forward Euler at a fixed solver step of 0.1 s (a communication step
//! is split into `substeps(h)` equal sub-steps of at most 0.1 s), so after n sub-steps of
//! length dt the state is exactly `x0 (1 - k dt)^n` and, for
//! `0 <= k dt <= 1`, lies within `x0 k^2 dt t / 2` of `x0 exp(-k t)`.
//!
//! Differences from the Reference-FMUs' Dahlquist, kept so the layer's rules
//! hold: the initial state is the parameter `x0` (the layer's outputs are
//! calculated, not settable), `der(x)` is an output rather than a local, the
//! variables have units, and there is no `time` variable.

use fmi2_export::description::{units, DefaultExperiment, ModelDescription};
use fmi2_export::fmi2::{Log, Model, ModelEntry, ModelError, StepOutcome, Table, Values, XmlOrder};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

pub const IDENTIFIER: &str = "Dahlquist";

/// The fixed step of the internal forward Euler solver, s (the
/// Reference-FMUs' FIXED_SOLVER_STEP).
pub const SOLVER_STEP: f64 = 0.1;

/// The state: what fmi2GetFMUstate saves.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Dahlquist {
    x: f64,
    k: f64,
}

/// The parameters, read once at initialization; their defaults are the
/// start values of the XML.
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    pub k: f64,
    pub x0: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params { k: 1.0, x0: 1.0 }
    }
}

/// The equation is autonomous: no inputs.
#[derive(Debug, Default)]
pub struct Inputs;

type Row = fmi2_export::fmi2::Row<Params, Inputs, Dahlquist>;

/// Every variable, in value-reference order (the position within its type;
/// append only). The XML lists them in this order too.
fn rows() -> Vec<Row> {
    vec![
        Row::output("x", "1", "the only state", |m| m.x),
        Row::output("der(x)", "1/s", "its derivative -k x", |m| -m.k * m.x),
        Row::param("k", "1/s", "rate constant", |p| &mut p.k).range(0.0, 1.0 / SOLVER_STEP),
        Row::param("x0", "1", "initial state", |p| &mut p.x0).range(-1e12, 1e12),
    ]
}

const UNITS: [&str; 2] = ["1", "1/s"];

fn table() -> &'static Table<Params, Inputs, Dahlquist> {
    static T: OnceLock<Table<Params, Inputs, Dahlquist>> = OnceLock::new();
    T.get_or_init(|| Table::new(XmlOrder::ByReference, rows()))
}

/// The value reference of a variable, for masters written in Rust and
/// tests (the model itself never looks a variable up by name).
pub fn vr(name: &str) -> Option<u32> {
    table().vr(name)
}

/// The model's entry (table, XML, GUID) for packers and tests.
pub fn entry() -> &'static ModelEntry {
    static E: OnceLock<ModelEntry> = OnceLock::new();
    E.get_or_init(ModelEntry::of::<Dahlquist>)
}

/// The model's FMI 3.0 entry (table, XML, instantiation token).
pub fn entry3() -> &'static fmi2_export::fmi3::ModelEntry {
    static E: OnceLock<fmi2_export::fmi3::ModelEntry> = OnceLock::new();
    E.get_or_init(fmi2_export::fmi3::ModelEntry::of::<Dahlquist>)
}

fn build() -> ModelDescription {
    ModelDescription {
        model_name: IDENTIFIER.to_string(),
        model_identifier: IDENTIFIER.to_string(),
        description: "This model implements the Dahlquist test equation".to_string(),
        author: "fmi2-export developers".to_string(),
        version: "1.0".to_string(),
        generation_tool: concat!("fmi2-export ", env!("CARGO_PKG_VERSION")).to_string(),
        variables: table().variables(),
        units: units::pick(&UNITS, &[]),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: 1e-6,
            step_size: SOLVER_STEP,
        },
        log_categories: vec![(
            "logModel".to_string(),
            "Messages of the Dahlquist model".to_string(),
        )],
        documentation_html:
            "<p>The Dahlquist test equation der(x) = -k x, integrated with \
             forward Euler at a fixed step of 0.1 s: an example model of the fmi2-export crate.</p>"
                .to_string(),
    }
}

/// The number of equal sub-steps of a communication step `h`: the fewest
/// no longer than `SOLVER_STEP`, with a relative slack of 1e-9 so that a
/// step a master computes as 0.30000000000000004 - 0.2 is one sub-step,
/// not two.
pub fn substeps(h: f64) -> u64 {
    (h / SOLVER_STEP - 1e-9).ceil().max(1.0) as u64
}

/// Forward Euler from `x` over `h` in `substeps(h)` equal sub-steps.
pub fn euler(x: f64, k: f64, h: f64) -> f64 {
    let n = substeps(h);
    let dt = h / n as f64;
    let mut x = x;
    for _ in 0..n {
        x += dt * (-k * x);
    }
    x
}

impl Model for Dahlquist {
    fn description() -> &'static ModelDescription {
        static MD: OnceLock<ModelDescription> = OnceLock::new();
        MD.get_or_init(build)
    }

    fn initialize(
        values: &Values,
        _start_time: f64,
        _log: &mut dyn Log,
    ) -> Result<Self, ModelError> {
        let p = table().params(values, Params::default())?;
        let k = p.k;
        // Beyond k dt = 1 forward Euler at the fixed step oscillates or
        // diverges; the table's range says the same, this guards Rust callers.
        if k.is_nan() || k < 0.0 || k * SOLVER_STEP > 1.0 {
            return Err(ModelError::parameter(
                "k",
                format!(
                    "k = {k} 1/s: 0 <= k * {SOLVER_STEP} s <= 1 is needed by the fixed-step solver"
                ),
            ));
        }
        Ok(Dahlquist { x: p.x0, k })
    }

    fn write_outputs(&self, values: &mut Values) {
        table().write_outputs(self, values);
    }

    fn do_step(&mut self, _values: &Values, _time: f64, h: f64, _log: &mut dyn Log) -> StepOutcome {
        self.x = euler(self.x, self.k, h);
        StepOutcome::Ok
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::description::validate::validate;
    use fmi2_export::description::Value;
    use fmi2_export::fmi2::NoLog;

    fn at(name: &str) -> u32 {
        vr(name).unwrap_or_else(|| panic!("{name}"))
    }

    fn run(k: f64, x0: f64, h: f64, steps: usize) -> f64 {
        let md = Dahlquist::description();
        let mut values = Values::from_start(md);
        values.set_real(at("k"), k);
        values.set_real(at("x0"), x0);
        let mut m = Dahlquist::initialize(&values, 0.0, &mut NoLog).unwrap();
        for i in 0..steps {
            assert_eq!(
                m.do_step(&values, i as f64 * h, h, &mut NoLog),
                StepOutcome::Ok
            );
        }
        m.write_outputs(&mut values);
        assert_eq!(values.real(at("der(x)")), -k * values.real(at("x")));
        values.real(at("x"))
    }

    #[test]
    fn euler_is_the_discrete_closed_form() {
        // 10 communication steps of 0.1 s = 10 sub-steps: x0 (1 - k dt)^10.
        let x = run(1.0, 1.0, 0.1, 10);
        assert!((x - 0.9f64.powi(10)).abs() < 1e-15, "{x}");
        // one step of 0.25 s = 3 sub-steps of 0.25/3 s.
        let x = run(2.0, 3.0, 0.25, 1);
        assert!(
            (x - 3.0 * (1.0 - 2.0 * 0.25 / 3.0f64).powi(3)).abs() < 1e-14,
            "{x}"
        );
    }

    #[test]
    fn within_the_euler_bound_of_the_analytic_solution() {
        for (k, x0, h, steps) in [
            (1.0, 1.0, 0.1, 10),
            (0.5, 2.0, 0.05, 100),
            (3.0, -1.0, 1.0, 4),
        ] {
            let t = h * steps as f64;
            let x = run(k, x0, h, steps);
            let exact = x0 * (-k * t).exp();
            let dt = h / substeps(h) as f64;
            let bound = x0.abs() * k * k * dt * t / 2.0;
            assert!(
                (x - exact).abs() <= bound,
                "k {k} t {t}: {x} vs {exact}, bound {bound}"
            );
            assert!((x - exact).abs() > 0.0, "Euler is not exact");
        }
    }

    #[test]
    fn a_step_a_hair_over_the_solver_step_is_one_sub_step() {
        assert_eq!(substeps(0.30000000000000004 - 0.2), 1);
        assert_eq!(substeps(0.1), 1);
        assert_eq!(substeps(0.2), 2);
        assert_eq!(substeps(0.25), 3);
        assert_eq!(substeps(1e-6), 1);
    }

    #[test]
    fn a_rate_too_stiff_for_the_fixed_step_is_refused() {
        let md = Dahlquist::description();
        let mut values = Values::from_start(md);
        values.set_real(at("k"), 20.0);
        let e = Dahlquist::initialize(&values, 0.0, &mut NoLog).unwrap_err();
        assert!(e.to_string().contains("k = 20"), "{e}");
        assert_eq!(e.parameter_name(), Some("k"));
    }

    #[test]
    fn table_follows_the_standard() {
        let p = validate(Dahlquist::description());
        assert!(p.is_empty(), "{}", p.join("\n"));
        assert_eq!(table().problems(), Vec::<String>::new());
        assert_eq!(units::unknown(&UNITS, &[]), Vec::<String>::new());
    }

    #[test]
    fn value_references_are_the_positions_of_the_rows() {
        // The interface masters and scripts already use: appending a row
        // must not move these.
        let vrs: Vec<u32> = ["x", "der(x)", "k", "x0"].iter().map(|n| at(n)).collect();
        assert_eq!(vrs, [0, 1, 2, 3]);
        assert_eq!(vr("time"), None);
    }

    #[test]
    fn start_values_are_the_parameter_defaults() {
        let md = Dahlquist::description();
        let d = Params::default();
        assert_eq!(md.variable("k").unwrap().start, Value::Real(d.k));
        assert_eq!(md.variable("x0").unwrap().start, Value::Real(d.x0));
    }
}
