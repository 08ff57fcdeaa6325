//! The FMI 2.0 co-simulation call sequence as data (FMI 2.0.4, section 4.2.4): for every
//! function, the set of instance states in which it may be called.

/// The states of a co-simulation instance, each a bit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[repr(u16)]
pub enum State {
    /// Instantiated, before setup/initialization.
    Instantiated = 1 << 0,
    /// Initialization mode.
    InitializationMode = 1 << 1,
    /// Ready for a step.
    StepComplete = 1 << 2,
    /// A step is running (never observed: steps are synchronous).
    StepInProgress = 1 << 3,
    /// The last step returned Discard.
    StepFailed = 1 << 4,
    /// A step was cancelled.
    StepCanceled = 1 << 5,
    /// After fmi2Terminate.
    Terminated = 1 << 6,
    /// After fmi2Error.
    Error = 1 << 7,
    /// After fmi2Fatal: only freeing is allowed (and even that is not required).
    Fatal = 1 << 8,
}

const INST: u16 = State::Instantiated as u16;
const INIT: u16 = State::InitializationMode as u16;
const DONE: u16 = State::StepComplete as u16;
const PROG: u16 = State::StepInProgress as u16;
const FAIL: u16 = State::StepFailed as u16;
const CANC: u16 = State::StepCanceled as u16;
const TERM: u16 = State::Terminated as u16;
const ERR: u16 = State::Error as u16;

/// The functions whose calls are checked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    /// fmi2SetDebugLogging
    SetDebugLogging,
    /// fmi2FreeInstance
    FreeInstance,
    /// fmi2SetupExperiment
    SetupExperiment,
    /// fmi2EnterInitializationMode
    EnterInitializationMode,
    /// fmi2ExitInitializationMode
    ExitInitializationMode,
    /// fmi2Terminate
    Terminate,
    /// fmi2Reset
    Reset,
    /// fmi2Get{Real,Integer,Boolean,String}
    Get,
    /// fmi2Set{Real,Integer,Boolean,String}
    Set,
    /// fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate, serialization
    FmuState,
    /// fmi2GetDirectionalDerivative
    GetDirectionalDerivative,
    /// fmi2SetRealInputDerivatives
    SetRealInputDerivatives,
    /// fmi2GetRealOutputDerivatives
    GetRealOutputDerivatives,
    /// fmi2DoStep
    DoStep,
    /// fmi2CancelStep
    CancelStep,
    /// fmi2Get*Status
    GetStatus,
}

impl Call {
    /// The FMI function name, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::FreeInstance => "fmi2FreeInstance",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::Get => "fmi2Get*",
            Call::Set => "fmi2Set*",
            Call::FmuState => "fmi2*FMUstate",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2Get*Status",
        }
    }

    /// The states in which the call is legal (a bit mask of [`State`]).
    pub const fn allowed(self) -> u16 {
        match self {
            Call::SetDebugLogging => INST | INIT | DONE | PROG | FAIL | CANC | TERM | ERR,
            Call::FreeInstance => INST | INIT | DONE | FAIL | CANC | TERM | ERR,
            Call::SetupExperiment => INST,
            Call::EnterInitializationMode => INST,
            Call::ExitInitializationMode => INIT,
            Call::Terminate => DONE | FAIL,
            Call::Reset => INST | INIT | DONE | FAIL | CANC | TERM | ERR,
            Call::Get => INIT | DONE | FAIL | CANC | TERM | ERR,
            Call::Set => INST | INIT | DONE,
            Call::FmuState => INST | INIT | DONE | FAIL | CANC | TERM | ERR,
            Call::GetDirectionalDerivative => INIT | DONE | FAIL | CANC | TERM | ERR,
            Call::SetRealInputDerivatives => INST | INIT | DONE,
            Call::GetRealOutputDerivatives => DONE | FAIL | CANC | TERM | ERR,
            Call::DoStep => DONE,
            Call::CancelStep => PROG,
            Call::GetStatus => DONE | PROG | FAIL | TERM,
        }
    }

    /// True when the call is legal in `state`.
    pub fn is_allowed_in(self, state: State) -> bool {
        self.allowed() & state as u16 != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_after_initialization() {
        assert!(!Call::DoStep.is_allowed_in(State::Instantiated));
        assert!(!Call::DoStep.is_allowed_in(State::InitializationMode));
        assert!(Call::DoStep.is_allowed_in(State::StepComplete));
        assert!(!Call::DoStep.is_allowed_in(State::Terminated));
    }

    #[test]
    fn no_call_is_legal_after_fatal() {
        for c in [
            Call::Get,
            Call::Set,
            Call::DoStep,
            Call::Reset,
            Call::FreeInstance,
        ] {
            assert!(!c.is_allowed_in(State::Fatal), "{c:?}");
        }
    }
}
