//! The layer's conformance model: a first-order lag `x' = -k x + u`.
//!
//! It is not one of the project's FMUs (the packager never writes it to
//! fmus/); it exists so that the C master and the fmpy tests can exercise
//! the whole C ABI with every variable type, and check the numbers against
//! the closed-form solution: the step is integrated exactly for an input held
//! constant, `x(t+h) = u/k + (x(t) - u/k) e^{-k h}`.
//!
//! It also has the two behaviours a conformance test needs but a real model
//! should never show on purpose: a step limit after which it discards, and a
//! tunable `fault` switch that makes `do_step` fail or panic.

use fmi2_export::description::{DefaultExperiment, ModelDescription, Unit, Variable};
use fmi2_export::fmi2::{Log, LogLevel, Model, ModelEntry, ModelError, StepOutcome, Values};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

pub const IDENTIFIER: &str = "Fmi2Conformance";

/// The model's entry: the same table and GUID as the model exported by the
/// conformance library (examples/fmi2_conformance.rs), for packers and tests
/// that are not that library.
pub fn entry() -> &'static ModelEntry {
    static E: OnceLock<ModelEntry> = OnceLock::new();
    E.get_or_init(ModelEntry::of::<Conformance>)
}

/// The model's FMI 3.0 entry (the conformance library exports both).
pub fn entry3() -> &'static fmi2_export::fmi3::ModelEntry {
    static E: OnceLock<fmi2_export::fmi3::ModelEntry> = OnceLock::new();
    E.get_or_init(fmi2_export::fmi3::ModelEntry::of::<Conformance>)
}

/// Value references (dense per type), numbered by hand: this model is not
/// written with the `Row` table (fmi2-export's src/fmi2/table.rs) that every other model
/// uses, on purpose. Its golden tests/modelDescription/Fmi2Conformance.xml must not
/// change, and the table cannot express it: `label` is a String parameter
/// (the table has no String rows), `gain` and `fault` are tunable parameters
/// read from `Values` during steps (the table's parameters are read once, at
/// initialization), `u` is an input with a start value and a range; and the
/// C-ABI tests address its variables through these constants.
pub mod vr {
    pub const X: u32 = 0;
    pub const U: u32 = 1;
    pub const K: u32 = 2;
    pub const X0: u32 = 3;
    pub const GAIN: u32 = 4;
    pub const Y: u32 = 5;
    // Integer
    pub const STEP_LIMIT: u32 = 0;
    pub const STEP_COUNT: u32 = 1;
    pub const FAULT: u32 = 2;
    // Boolean
    pub const HOLD: u32 = 0;
    pub const POSITIVE: u32 = 1;
    // String
    pub const LABEL: u32 = 0;
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Conformance {
    x: f64,
    k: f64,
    steps: i32,
    step_limit: i32,
}

fn build() -> ModelDescription {
    let variables = vec![
        Variable::output("x", vr::X, "1", "State of the lag"),
        Variable::input("u", vr::U, 1.0, "1", "Input, held constant over a step").range(-1e6, 1e6),
        Variable::parameter("k", vr::K, 2.0, "1/s", "Rate constant").range(1e-6, 1e6),
        Variable::parameter("x0", vr::X0, 0.0, "1", "Initial state"),
        Variable::parameter(
            "gain",
            vr::GAIN,
            1.0,
            "1",
            "Output gain, tunable between steps",
        )
        .tunable(),
        Variable::output("y", vr::Y, "1", "gain * x"),
        Variable::integer_parameter(
            "step_limit",
            vr::STEP_LIMIT,
            0,
            "Steps after which do_step discards; 0 = never",
        )
        .range(0.0, 1e9),
        Variable::integer_output("step_count", vr::STEP_COUNT, "Number of completed steps"),
        Variable::integer_parameter(
            "fault",
            vr::FAULT,
            0,
            "Fault injection for conformance tests: 0 none, 1 step returns an error, 2 step panics",
        )
        .range(0.0, 2.0)
        .tunable(),
        Variable::boolean_input("hold", vr::HOLD, false, "Freeze the state while true"),
        Variable::boolean_output("positive", vr::POSITIVE, "x > 0"),
        string_parameter(
            "label",
            vr::LABEL,
            "lag",
            "Free text, logged at initialization",
        ),
    ];
    ModelDescription {
        model_name: IDENTIFIER.to_string(),
        model_identifier: IDENTIFIER.to_string(),
        description: "Conformance model of the FMI 2.0 layer: first-order lag x' = -k x + u"
            .to_string(),
        author: "vdcs_crash developers".to_string(),
        version: "1.0".to_string(),
        // The layer was written inside the vdcs_crash crate; the golden
        // tests/modelDescription/Fmi2Conformance.xml (and so its GUID) names it.
        generation_tool: "vdcs_crash 0.1.0".to_string(),
        variables,
        units: vec![Unit::new("1", 0, 0, 0, 0), Unit::new("1/s", 0, 0, -1, 0)],
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 2.0,
            tolerance: 1e-6,
            step_size: 0.01,
        },
        log_categories: vec![(
            "logModel".to_string(),
            "Messages of the lag model".to_string(),
        )],
        documentation_html: "<p>First-order lag used to test the FMI 2.0 export layer.</p>"
            .to_string(),
    }
}

fn string_parameter(name: &str, vr: u32, start: &str, description: &str) -> Variable {
    let mut v = Variable::integer_parameter(name, vr, 0, description);
    v.start = fmi2_export::description::Value::String(start.to_string());
    v
}

impl Model for Conformance {
    fn description() -> &'static ModelDescription {
        static MD: OnceLock<ModelDescription> = OnceLock::new();
        MD.get_or_init(build)
    }

    fn initialize(
        values: &Values,
        _start_time: f64,
        log: &mut dyn Log,
    ) -> Result<Self, ModelError> {
        let k = values.real(vr::K);
        if k <= 0.0 {
            return Err(ModelError::parameter(
                "k",
                format!("k must be > 0, got {k}"),
            ));
        }
        log.log(
            LogLevel::Info,
            "logModel",
            &format!(
                "initialized '{}' with k = {k}",
                values.strings[vr::LABEL as usize]
            ),
        );
        Ok(Conformance {
            x: values.real(vr::X0),
            k,
            steps: 0,
            step_limit: values.integer(vr::STEP_LIMIT),
        })
    }

    fn write_outputs(&self, values: &mut Values) {
        values.set_real(vr::X, self.x);
        values.set_real(vr::Y, values.real(vr::GAIN) * self.x);
        values.set_integer(vr::STEP_COUNT, self.steps);
        values.set_boolean(vr::POSITIVE, self.x > 0.0);
    }

    fn do_step(&mut self, values: &Values, time: f64, h: f64, log: &mut dyn Log) -> StepOutcome {
        match values.integer(vr::FAULT) {
            1 => return StepOutcome::Error("fault = 1: injected step error".to_string()),
            2 => panic!("fault = 2: injected panic at t = {time}"),
            _ => {}
        }
        if self.step_limit > 0 && self.steps >= self.step_limit {
            return StepOutcome::Discard {
                reached_time: time,
                reason: format!("step_limit = {} reached", self.step_limit),
            };
        }
        if !values.boolean(vr::HOLD) {
            let u = values.real(vr::U);
            let xs = u / self.k;
            self.x = xs + (self.x - xs) * (-self.k * h).exp();
        }
        self.steps += 1;
        if self.steps == 1 {
            log.log(LogLevel::Info, "logModel", "first step done");
        }
        StepOutcome::Ok
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_export::fmi2::logging::Logger;

    #[test]
    fn step_matches_closed_form() {
        let md = Conformance::description();
        let mut values = Values::from_start(md);
        let mut log = Logger::silent(md);
        let mut m = Conformance::initialize(&values, 0.0, &mut log).unwrap();
        let mut t = 0.0;
        for _ in 0..100 {
            assert_eq!(m.do_step(&values, t, 0.01, &mut log), StepOutcome::Ok);
            t += 0.01;
        }
        m.write_outputs(&mut values);
        // x0 = 0, u = 1, k = 2: x(t) = (1 - e^{-2t}) / 2
        let exact = (1.0 - (-2.0f64).exp()) / 2.0;
        assert!(
            (values.real(vr::X) - exact).abs() < 1e-12,
            "{} vs {exact}",
            values.real(vr::X)
        );
        assert_eq!(values.integer(vr::STEP_COUNT), 100);
        assert!(values.boolean(vr::POSITIVE));
    }

    #[test]
    fn value_references_are_dense_per_type() {
        let md = Conformance::description();
        for t in [
            fmi2_export::description::VarType::Real,
            fmi2_export::description::VarType::Integer,
            fmi2_export::description::VarType::Boolean,
            fmi2_export::description::VarType::String,
        ] {
            let mut vrs: Vec<u32> = md.variables_of(t).map(|v| v.value_reference).collect();
            vrs.sort();
            assert_eq!(vrs, (0..vrs.len() as u32).collect::<Vec<_>>());
        }
    }
}
