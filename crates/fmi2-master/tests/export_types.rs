//! The exports of `fmi2_export!` have exactly the types of the importer's
//! table (`fmi2_master::import::Functions`, written from fmi2Functions.h):
//! `same_types_as_the_import_table` builds one `Functions` from the
//! functions the macro generates, so a signature that differs from the
//! header is a compile error of this test, not a crash of a C master.
//! The check lives here, not in the macro, so that the exporter does not
//! depend on its importer.

use fmi2_export::description::{DefaultExperiment, ModelDescription};
use fmi2_export::fmi2::{Log, Model, ModelError, StepOutcome, Values};
use fmi2_master::import::Functions;
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// The least a model is: no variables, nothing happens in a step.
#[derive(Clone, Serialize, Deserialize)]
struct Still;

impl Model for Still {
    fn description() -> &'static ModelDescription {
        static MD: OnceLock<ModelDescription> = OnceLock::new();
        MD.get_or_init(|| ModelDescription {
            model_name: "Still".into(),
            model_identifier: "Still".into(),
            description: "a model without variables".into(),
            author: String::new(),
            version: "1.0".into(),
            generation_tool: "fmi2-master tests".into(),
            variables: Vec::new(),
            units: Vec::new(),
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 1.0,
                tolerance: 1e-6,
                step_size: 0.1,
            },
            log_categories: Vec::new(),
            documentation_html: String::new(),
        })
    }
    fn initialize(_: &Values, _: f64, _: &mut dyn Log) -> Result<Self, ModelError> {
        Ok(Still)
    }
    fn write_outputs(&self, _: &mut Values) {}
    fn do_step(&mut self, _: &Values, _: f64, _: f64, _: &mut dyn Log) -> StepOutcome {
        StepOutcome::Ok
    }
}

fmi2_export::fmi2_export!(Still);

/// Checked by the compiler; calling it only proves the table is complete.
fn same_types_as_the_import_table() -> Functions {
    use fmi2_exports::*;
    Functions {
        get_types_platform: fmi2GetTypesPlatform,
        get_version: fmi2GetVersion,
        set_debug_logging: fmi2SetDebugLogging,
        instantiate: fmi2Instantiate,
        free_instance: fmi2FreeInstance,
        setup_experiment: fmi2SetupExperiment,
        enter_initialization_mode: fmi2EnterInitializationMode,
        exit_initialization_mode: fmi2ExitInitializationMode,
        terminate: fmi2Terminate,
        reset: fmi2Reset,
        get_real: fmi2GetReal,
        get_integer: fmi2GetInteger,
        get_boolean: fmi2GetBoolean,
        get_string: fmi2GetString,
        set_real: fmi2SetReal,
        set_integer: fmi2SetInteger,
        set_boolean: fmi2SetBoolean,
        set_string: fmi2SetString,
        get_fmu_state: fmi2GetFMUstate,
        set_fmu_state: fmi2SetFMUstate,
        free_fmu_state: fmi2FreeFMUstate,
        serialized_fmu_state_size: fmi2SerializedFMUstateSize,
        serialize_fmu_state: fmi2SerializeFMUstate,
        deserialize_fmu_state: fmi2DeSerializeFMUstate,
        get_directional_derivative: fmi2GetDirectionalDerivative,
        set_real_input_derivatives: fmi2SetRealInputDerivatives,
        get_real_output_derivatives: fmi2GetRealOutputDerivatives,
        do_step: fmi2DoStep,
        cancel_step: fmi2CancelStep,
        get_status: fmi2GetStatus,
        get_real_status: fmi2GetRealStatus,
        get_integer_status: fmi2GetIntegerStatus,
        get_boolean_status: fmi2GetBooleanStatus,
        get_string_status: fmi2GetStringStatus,
    }
}

#[test]
fn the_exports_fill_the_import_table_and_answer_through_it() {
    let f = same_types_as_the_import_table();
    let version = unsafe { std::ffi::CStr::from_ptr((f.get_version)()) };
    assert_eq!(version.to_str(), Ok("2.0"));
    assert_eq!(registry().len(), 1);
}
