//! The instance state machine of FMI 2.0 Co-Simulation.
//!
//! One table (`Call::allowed`) says, for every function, in which states it
//! may be called; `check` is called at the entry of every export. This is the
//! scheme of the Modelica Reference-FMUs (src/fmi2Functions.c), restricted to
//! Co-Simulation and to synchronous stepping (no StepInProgress/StepCanceled).

use serde::{Deserialize, Serialize};

/// States of a Co-Simulation instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    InitializationMode,
    /// Between steps ("slaveInitialized" / stepComplete in the standard).
    StepComplete,
    /// A step returned fmi2Discard: only the status and the values may be
    /// read, then the master terminates, resets or frees.
    StepFailed,
    Terminated,
    /// A computation failed (fmi2Error); values can still be read, the
    /// instance can be reset or a saved FMU state restored.
    Error,
    /// Unusable: only fmi2FreeInstance is allowed.
    Fatal,
}

impl State {
    pub const fn bit(self) -> u32 {
        1 << self as u32
    }
}

const INSTANTIATED: u32 = State::Instantiated.bit();
const INIT: u32 = State::InitializationMode.bit();
const STEP_COMPLETE: u32 = State::StepComplete.bit();
const STEP_FAILED: u32 = State::StepFailed.bit();
const TERMINATED: u32 = State::Terminated.bit();
const ERROR: u32 = State::Error.bit();
const FATAL: u32 = State::Fatal.bit();
const ANY: u32 = INSTANTIATED | INIT | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR | FATAL;
const NOT_FATAL: u32 = ANY & !FATAL;
const READABLE: u32 = INIT | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;
const SETTABLE: u32 = INSTANTIATED | INIT | STEP_COMPLETE;
const STATUS: u32 = STEP_COMPLETE | STEP_FAILED | TERMINATED;

/// The 34 functions of fmi2Functions.h.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    Instantiate,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

impl Call {
    /// The table: bitmask of the states in which the function may be called.
    pub const fn allowed(self) -> u32 {
        use Call::*;
        match self {
            GetTypesPlatform | GetVersion | Instantiate | FreeInstance => ANY,
            SetDebugLogging | Reset => NOT_FATAL,
            SetupExperiment | EnterInitializationMode => INSTANTIATED,
            ExitInitializationMode => INIT,
            Terminate => STEP_COMPLETE | STEP_FAILED,
            GetReal | GetInteger | GetBoolean | GetString => READABLE,
            SetReal | SetInteger | SetBoolean | SetString => SETTABLE,
            GetFMUstate | SetFMUstate | FreeFMUstate => NOT_FATAL,
            SerializedFMUstateSize | SerializeFMUstate | DeSerializeFMUstate => NOT_FATAL,
            GetDirectionalDerivative => READABLE,
            SetRealInputDerivatives => SETTABLE,
            GetRealOutputDerivatives => STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR,
            DoStep => STEP_COMPLETE,
            // Never pending (stepping is synchronous): the export says so.
            CancelStep => STATUS,
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
                STATUS
            }
        }
    }

    pub fn name(self) -> String {
        format!("fmi2{self:?}")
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
    fn stepping_only_between_steps() {
        assert!(Call::DoStep.check(State::StepComplete).is_ok());
        for s in [
            State::Instantiated,
            State::InitializationMode,
            State::StepFailed,
            State::Terminated,
            State::Error,
        ] {
            let e = Call::DoStep.check(s).unwrap_err();
            assert!(
                e.contains("fmi2DoStep") && e.contains(&format!("{s:?}")),
                "{e}"
            );
        }
    }

    #[test]
    fn fatal_allows_only_free() {
        assert!(Call::FreeInstance.check(State::Fatal).is_ok());
        assert!(Call::Reset.check(State::Fatal).is_err());
        assert!(Call::GetReal.check(State::Fatal).is_err());
        assert!(Call::GetFMUstate.check(State::Fatal).is_err());
    }

    #[test]
    fn setup_before_initialization_only() {
        assert!(Call::SetupExperiment.check(State::Instantiated).is_ok());
        assert!(Call::SetupExperiment
            .check(State::InitializationMode)
            .is_err());
        assert!(Call::GetReal.check(State::Instantiated).is_err());
        assert!(Call::SetReal.check(State::Terminated).is_err());
        assert!(Call::Terminate.check(State::StepFailed).is_ok());
    }
}
