//! The instance state machine of FMI 3.0 Co-Simulation.
//!
//! One table (`Call::allowed`) says, for every function of fmi3Functions.h,
//! in which states it may be called; the exports check it at every entry,
//! as `fmi2::state` does for 2.0 (and as the Reference-FMUs'
//! src/fmi3Functions.c does). The states are the standard's (section 4.2,
//! "Co-Simulation state machine"): Instantiated, Configuration Mode,
//! Initialization Mode, Event Mode, Step Mode, Terminated. This FMU has no
//! structural parameters and no event mode (hasEventMode = false), so
//! Configuration Mode and Event Mode are in the table but never entered:
//! after fmi3ExitInitializationMode a Co-Simulation instance is in Step Mode.
//! Beside them, like the 2.0 table: StepDiscarded (a step returned
//! fmi3Discard with terminateSimulation = true: values readable, no further
//! step), Error and Fatal.
//!
//! The state is not stored twice: `State::of` derives it from the state of
//! the version-neutral instance (`fmi2::instance`), which both layers drive.

use crate::fmi2::state::State as Core;

/// States of an FMI 3.0 Co-Simulation instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// After fmi3InstantiateCoSimulation or fmi3Reset.
    Instantiated,
    /// Never entered (no structural parameters).
    ConfigurationMode,
    InitializationMode,
    /// Never entered (hasEventMode = false).
    EventMode,
    StepMode,
    /// Step Mode after a step returned fmi3Discard.
    StepDiscarded,
    Terminated,
    Error,
    Fatal,
}

impl State {
    pub const fn bit(self) -> u32 {
        1 << self as u32
    }

    /// The 3.0 state of an instance in the core state `s`.
    pub const fn of(s: Core) -> State {
        match s {
            Core::Instantiated => State::Instantiated,
            Core::InitializationMode => State::InitializationMode,
            Core::StepComplete => State::StepMode,
            Core::StepFailed => State::StepDiscarded,
            Core::Terminated => State::Terminated,
            Core::Error => State::Error,
            Core::Fatal => State::Fatal,
        }
    }
}

const INSTANTIATED: u32 = State::Instantiated.bit();
const CONFIGURATION: u32 = State::ConfigurationMode.bit();
const INIT: u32 = State::InitializationMode.bit();
const EVENT: u32 = State::EventMode.bit();
const STEP: u32 = State::StepMode.bit();
const DISCARDED: u32 = State::StepDiscarded.bit();
const TERMINATED: u32 = State::Terminated.bit();
const ERROR: u32 = State::Error.bit();
const FATAL: u32 = State::Fatal.bit();
const ANY: u32 =
    INSTANTIATED | CONFIGURATION | INIT | EVENT | STEP | DISCARDED | TERMINATED | ERROR | FATAL;
const NOT_FATAL: u32 = ANY & !FATAL;
/// fmi3Get{VariableType}: the standard allows it from Initialization Mode
/// on (and in Error, where the last published values stay readable).
const READABLE: u32 = INIT | EVENT | STEP | DISCARDED | TERMINATED | ERROR;
/// fmi3Set{VariableType}: which variables may be set in which of these
/// states is the per-variable rule of `fmi2::instance` (causality,
/// variability, initial).
const SETTABLE: u32 = INSTANTIATED | CONFIGURATION | INIT | EVENT | STEP;

/// The functions of fmi3Functions.h (Co-Simulation, Model Exchange and
/// Scheduled Execution: a master may resolve them all).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    GetVersion,
    SetDebugLogging,
    InstantiateModelExchange,
    InstantiateCoSimulation,
    InstantiateScheduledExecution,
    FreeInstance,
    EnterInitializationMode,
    ExitInitializationMode,
    EnterEventMode,
    Terminate,
    Reset,
    /// fmi3Get{Float64, Int32, Boolean, String}: the types the tables have.
    Get(&'static str),
    Set(&'static str),
    /// Get/Set of a type no variable has (Float32, Int8 ... UInt64, Binary,
    /// Clock): nothing to read or write.
    GetOther(&'static str),
    SetOther(&'static str),
    GetNumberOfVariableDependencies,
    GetVariableDependencies,
    GetFMUState,
    SetFMUState,
    FreeFMUState,
    SerializedFMUStateSize,
    SerializeFMUState,
    DeserializeFMUState,
    GetDirectionalDerivative,
    GetAdjointDerivative,
    EnterConfigurationMode,
    ExitConfigurationMode,
    /// The clock functions (fmi3GetIntervalDecimal ... fmi3SetShiftFraction).
    Clock(&'static str),
    EvaluateDiscreteStates,
    UpdateDiscreteStates,
    /// The Model Exchange functions (fmi3EnterContinuousTimeMode ...).
    ModelExchange(&'static str),
    EnterStepMode,
    GetOutputDerivatives,
    DoStep,
    ActivateModelPartition,
}

impl Call {
    /// The table: bitmask of the states in which the function may be called.
    /// The functions of what this FMU does not support (its capability flags
    /// say so) are allowed wherever the instance is usable, so that the
    /// reason logged is "not supported", not a call sequence.
    pub const fn allowed(self) -> u32 {
        use Call::*;
        match self {
            GetVersion | FreeInstance => ANY,
            InstantiateModelExchange | InstantiateCoSimulation | InstantiateScheduledExecution => {
                ANY
            }
            SetDebugLogging | Reset => NOT_FATAL,
            EnterInitializationMode => INSTANTIATED,
            ExitInitializationMode => INIT,
            EnterEventMode => INIT | STEP,
            Terminate => EVENT | STEP | DISCARDED,
            Get(_) | GetOther(_) => READABLE,
            Set(_) | SetOther(_) => SETTABLE,
            GetFMUState | SetFMUState | FreeFMUState => NOT_FATAL,
            SerializedFMUStateSize | SerializeFMUState | DeserializeFMUState => NOT_FATAL,
            EnterConfigurationMode => INSTANTIATED | STEP,
            ExitConfigurationMode => CONFIGURATION,
            EnterStepMode => EVENT,
            DoStep => STEP,
            GetNumberOfVariableDependencies | GetVariableDependencies => NOT_FATAL,
            GetDirectionalDerivative | GetAdjointDerivative => NOT_FATAL,
            Clock(_) | EvaluateDiscreteStates | UpdateDiscreteStates => NOT_FATAL,
            ModelExchange(_) | GetOutputDerivatives | ActivateModelPartition => NOT_FATAL,
        }
    }

    pub fn name(self) -> String {
        use Call::*;
        match self {
            Get(t) | GetOther(t) => format!("fmi3Get{t}"),
            Set(t) | SetOther(t) => format!("fmi3Set{t}"),
            Clock(f) | ModelExchange(f) => format!("fmi3{f}"),
            other => format!("fmi3{other:?}"),
        }
    }

    /// `Err` is the message to log when the call is not allowed in `state`.
    pub fn check(self, state: State) -> Result<(), String> {
        if self.allowed() & state.bit() != 0 {
            Ok(())
        } else {
            Err(format!(
                "{}: illegal call sequence: not allowed in state {state:?}",
                self.name()
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stepping_only_in_step_mode() {
        assert!(Call::DoStep.check(State::StepMode).is_ok());
        for s in [
            State::Instantiated,
            State::InitializationMode,
            State::EventMode,
            State::StepDiscarded,
            State::Terminated,
            State::Error,
            State::Fatal,
        ] {
            let e = Call::DoStep.check(s).unwrap_err();
            assert!(
                e.contains("fmi3DoStep") && e.contains(&format!("{s:?}")),
                "{e}"
            );
        }
    }

    #[test]
    fn no_get_before_initialization_and_only_free_when_fatal() {
        assert!(Call::Get("Float64").check(State::Instantiated).is_err());
        assert!(Call::Get("Float64")
            .check(State::InitializationMode)
            .is_ok());
        assert!(Call::Set("Float64").check(State::Terminated).is_err());
        assert!(Call::FreeInstance.check(State::Fatal).is_ok());
        assert!(Call::Reset.check(State::Fatal).is_err());
        assert!(Call::GetFMUState.check(State::Fatal).is_err());
        assert_eq!(Call::Get("Int32").name(), "fmi3GetInt32");
        assert_eq!(Call::DoStep.name(), "fmi3DoStep");
    }

    #[test]
    fn initialization_is_entered_once_from_instantiated() {
        assert!(Call::EnterInitializationMode
            .check(State::Instantiated)
            .is_ok());
        assert!(Call::EnterInitializationMode
            .check(State::StepMode)
            .is_err());
        assert!(Call::ExitInitializationMode
            .check(State::InitializationMode)
            .is_ok());
        assert!(Call::EnterStepMode.check(State::StepMode).is_err());
        assert!(Call::Terminate.check(State::StepDiscarded).is_ok());
        assert!(Call::Terminate.check(State::Instantiated).is_err());
    }

    #[test]
    fn every_core_state_has_a_3_0_state() {
        assert_eq!(State::of(Core::StepComplete), State::StepMode);
        assert_eq!(State::of(Core::StepFailed), State::StepDiscarded);
        assert_eq!(State::of(Core::Fatal), State::Fatal);
    }
}
