//! The FMI 3.0 co-simulation call sequence as data (FMI 3.0, section 4.2, without Event Mode):
//! for every function, the set of modes in which it may be called.
//!
//! The instance itself is the shared [`crate::fmi2::Instance`], whose state is the FMI 2.0
//! one; [`Mode::of`] maps it onto the FMI 3.0 modes. The FMI 2.0 step states (step complete,
//! failed, in progress, cancelled) are all Step Mode: FMI 3.0 has no separate state after a
//! discarded step. Configuration, Reconfiguration, Event and Clock Activation Mode are never
//! entered (`hasEventMode="false"`, no structural parameters, no clocks), so no call leads
//! into them.

use crate::fmi2::State;

/// The FMI 3.0 co-simulation modes an instance can be in, each a bit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum Mode {
    /// After fmi3InstantiateCoSimulation or fmi3Reset.
    Instantiated = 1 << 0,
    /// Between fmi3EnterInitializationMode and fmi3ExitInitializationMode.
    InitializationMode = 1 << 1,
    /// After fmi3ExitInitializationMode (with `eventModeUsed = false`): fmi3DoStep is legal.
    StepMode = 1 << 2,
    /// After fmi3Terminate.
    Terminated = 1 << 3,
    /// After a call returned fmi3Error: restore a state, reset or free.
    Error = 1 << 4,
    /// After fmi3Fatal: only freeing is allowed.
    Fatal = 1 << 5,
}

impl Mode {
    /// The FMI 3.0 mode of an instance in the shared (FMI 2.0) state `s`.
    pub fn of(s: State) -> Mode {
        match s {
            State::Instantiated => Mode::Instantiated,
            State::InitializationMode => Mode::InitializationMode,
            State::StepComplete
            | State::StepInProgress
            | State::StepFailed
            | State::StepCanceled => Mode::StepMode,
            State::Terminated => Mode::Terminated,
            State::Error => Mode::Error,
            State::Fatal => Mode::Fatal,
        }
    }

    /// The mode as the FMI 3.0 specification names it, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Mode::Instantiated => "Instantiated",
            Mode::InitializationMode => "Initialization Mode",
            Mode::StepMode => "Step Mode",
            Mode::Terminated => "Terminated",
            Mode::Error => "the error state (after fmi3Error)",
            Mode::Fatal => "the fatal state (after fmi3Fatal)",
        }
    }
}

const INST: u8 = Mode::Instantiated as u8;
const INIT: u8 = Mode::InitializationMode as u8;
const STEP: u8 = Mode::StepMode as u8;
const TERM: u8 = Mode::Terminated as u8;
const ERR: u8 = Mode::Error as u8;

/// The FMI 3.0 functions this FMU provides, whose calls are checked against the table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    /// fmi3SetDebugLogging
    SetDebugLogging,
    /// fmi3EnterInitializationMode
    EnterInitializationMode,
    /// fmi3ExitInitializationMode
    ExitInitializationMode,
    /// fmi3Terminate
    Terminate,
    /// fmi3Reset
    Reset,
    /// fmi3GetFloat64, fmi3GetInt32, fmi3GetBoolean
    Get,
    /// fmi3SetFloat64, fmi3SetInt32, fmi3SetBoolean
    Set,
    /// fmi3GetNumberOfVariableDependencies, fmi3GetVariableDependencies
    Dependencies,
    /// fmi3Get/Set/FreeFMUState and the serialization functions
    FmuState,
    /// fmi3DoStep
    DoStep,
    /// A function of the standard that this FMU does not provide: refused in every mode.
    Unsupported(&'static str),
}

impl Call {
    /// The FMI function name, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi3SetDebugLogging",
            Call::EnterInitializationMode => "fmi3EnterInitializationMode",
            Call::ExitInitializationMode => "fmi3ExitInitializationMode",
            Call::Terminate => "fmi3Terminate",
            Call::Reset => "fmi3Reset",
            Call::Get => "fmi3Get*",
            Call::Set => "fmi3Set*",
            Call::Dependencies => "fmi3Get*VariableDependencies",
            Call::FmuState => "fmi3*FMUState",
            Call::DoStep => "fmi3DoStep",
            Call::Unsupported(name) => name,
        }
    }

    /// The modes in which the call is legal (a bit mask of [`Mode`]).
    pub const fn allowed(self) -> u8 {
        match self {
            Call::SetDebugLogging | Call::Reset | Call::FmuState => INST | INIT | STEP | TERM | ERR,
            Call::EnterInitializationMode => INST,
            Call::ExitInitializationMode => INIT,
            Call::Terminate => STEP,
            Call::Get => INIT | STEP | TERM | ERR,
            Call::Set => INST | INIT | STEP,
            Call::Dependencies => INST | INIT | STEP | TERM,
            Call::DoStep => STEP,
            // Checked by the body, which refuses with the reason in every mode but Fatal.
            Call::Unsupported(_) => INST | INIT | STEP | TERM | ERR,
        }
    }

    /// True when the call is legal in `mode`.
    pub fn is_allowed_in(self, mode: Mode) -> bool {
        self.allowed() & mode as u8 != 0
    }

    /// [`Self::allowed`] as a mask of the shared (FMI 2.0) states that [`Mode::of`] maps
    /// onto those modes, so that the check on every call is one test of the instance's state
    /// bit, as in FMI 2.0, instead of the state-to-mode mapping first.
    pub const fn allowed_states(self) -> u16 {
        const fn pick(m: u8, bit: u8, states: u16) -> u16 {
            if m & bit != 0 {
                states
            } else {
                0
            }
        }
        let m = self.allowed();
        pick(m, INST, State::Instantiated as u16)
            | pick(m, INIT, State::InitializationMode as u16)
            | pick(
                m,
                STEP,
                State::StepComplete as u16
                    | State::StepInProgress as u16
                    | State::StepFailed as u16
                    | State::StepCanceled as u16,
            )
            | pick(m, TERM, State::Terminated as u16)
            | pick(m, ERR, State::Error as u16)
            | pick(m, Mode::Fatal as u8, State::Fatal as u16)
    }

    /// True when the call is legal for an instance in the shared state `s` (the same answer
    /// as `self.is_allowed_in(Mode::of(s))`).
    #[inline(always)]
    pub fn is_allowed_in_state(self, s: State) -> bool {
        self.allowed_states() & s as u16 != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn do_step_only_in_step_mode() {
        for (s, ok) in [
            (State::Instantiated, false),
            (State::InitializationMode, false),
            (State::StepComplete, true),
            (State::StepFailed, true),
            (State::Terminated, false),
            (State::Error, false),
        ] {
            assert_eq!(Call::DoStep.is_allowed_in(Mode::of(s)), ok, "{s:?}");
        }
    }

    #[test]
    fn the_state_mask_agrees_with_the_mode_table() {
        let states = [
            State::Instantiated,
            State::InitializationMode,
            State::StepComplete,
            State::StepInProgress,
            State::StepFailed,
            State::StepCanceled,
            State::Terminated,
            State::Error,
            State::Fatal,
        ];
        for c in [
            Call::SetDebugLogging,
            Call::EnterInitializationMode,
            Call::ExitInitializationMode,
            Call::Terminate,
            Call::Reset,
            Call::Get,
            Call::Set,
            Call::Dependencies,
            Call::FmuState,
            Call::DoStep,
            Call::Unsupported("fmi3EnterEventMode"),
        ] {
            for s in states {
                assert_eq!(
                    c.is_allowed_in_state(s),
                    c.is_allowed_in(Mode::of(s)),
                    "{c:?} in {s:?}"
                );
            }
        }
    }

    #[test]
    fn nothing_but_free_is_legal_after_fatal() {
        for c in [
            Call::Get,
            Call::Set,
            Call::DoStep,
            Call::Reset,
            Call::FmuState,
            Call::Unsupported("fmi3EnterEventMode"),
        ] {
            assert!(!c.is_allowed_in(Mode::Fatal), "{c:?}");
        }
    }
}
