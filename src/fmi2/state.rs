//! The FMI 2.0 state machine (FMI 2.0.4, section 4.2.4 for Co-Simulation): which function may
//! be called in which state, as one table of state sets (the Reference FMUs' masks). A second
//! interface adds its states to [`FmiState`] and their bits to the rows of [`Function::allowed_in`].

/// The states of a Co-Simulation slave.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiState {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Initialized; the last step (if any) completed.
    StepComplete,
    /// A step failed (`fmi2DoStep` returned `fmi2Error`/`fmi2Discard` after changing state).
    StepFailed,
    /// After `fmi2Terminate`.
    Terminated,
    /// A panic was caught: only `fmi2FreeInstance` and `fmi2Reset` remain.
    Fatal,
}

/// A set of states, one bit each.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct States(u16);

impl States {
    /// The set of `states`.
    pub const fn of(states: &[FmiState]) -> Self {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= states[i].bit();
            i += 1;
        }
        Self(bits)
    }

    /// Whether `state` is in the set.
    #[inline]
    pub const fn contains(self, state: FmiState) -> bool {
        self.0 & state.bit() != 0
    }
}

impl FmiState {
    /// The state's bit in a [`States`] set.
    const fn bit(self) -> u16 {
        1 << self as u16
    }

    /// The state's name, for messages.
    pub fn name(self) -> &'static str {
        match self {
            FmiState::Instantiated => "instantiated",
            FmiState::InitializationMode => "initialization mode",
            FmiState::StepComplete => "step complete",
            FmiState::StepFailed => "step failed",
            FmiState::Terminated => "terminated",
            FmiState::Fatal => "fatal error",
        }
    }
}

use FmiState::*;

/// Every function that takes an instance, named as in C, with the states the standard allows
/// it in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Function {
    /// `fmi2SetDebugLogging`.
    SetDebugLogging,
    /// `fmi2SetupExperiment`.
    SetupExperiment,
    /// `fmi2EnterInitializationMode`.
    EnterInitializationMode,
    /// `fmi2ExitInitializationMode`.
    ExitInitializationMode,
    /// `fmi2Terminate`.
    Terminate,
    /// `fmi2Reset`.
    Reset,
    /// `fmi2GetReal`.
    GetReal,
    /// `fmi2GetInteger`.
    GetInteger,
    /// `fmi2GetBoolean`.
    GetBoolean,
    /// `fmi2GetString`.
    GetString,
    /// `fmi2SetReal`.
    SetReal,
    /// `fmi2SetInteger`.
    SetInteger,
    /// `fmi2SetBoolean`.
    SetBoolean,
    /// `fmi2SetString`.
    SetString,
    /// `fmi2GetFMUstate`.
    GetFMUstate,
    /// `fmi2SetFMUstate`.
    SetFMUstate,
    /// `fmi2FreeFMUstate`.
    FreeFMUstate,
    /// `fmi2SerializedFMUstateSize`.
    SerializedFMUstateSize,
    /// `fmi2SerializeFMUstate`.
    SerializeFMUstate,
    /// `fmi2DeSerializeFMUstate`.
    DeSerializeFMUstate,
    /// `fmi2GetDirectionalDerivative`.
    GetDirectionalDerivative,
    /// `fmi2SetRealInputDerivatives`.
    SetRealInputDerivatives,
    /// `fmi2GetRealOutputDerivatives`.
    GetRealOutputDerivatives,
    /// `fmi2DoStep`.
    DoStep,
    /// `fmi2CancelStep`.
    CancelStep,
    /// `fmi2GetStatus`.
    GetStatus,
    /// `fmi2GetRealStatus`.
    GetRealStatus,
    /// `fmi2GetIntegerStatus`.
    GetIntegerStatus,
    /// `fmi2GetBooleanStatus`.
    GetBooleanStatus,
    /// `fmi2GetStringStatus`.
    GetStringStatus,
}

impl Function {
    /// The C name.
    pub fn name(self) -> &'static str {
        match self {
            Function::SetDebugLogging => "fmi2SetDebugLogging",
            Function::SetupExperiment => "fmi2SetupExperiment",
            Function::EnterInitializationMode => "fmi2EnterInitializationMode",
            Function::ExitInitializationMode => "fmi2ExitInitializationMode",
            Function::Terminate => "fmi2Terminate",
            Function::Reset => "fmi2Reset",
            Function::GetReal => "fmi2GetReal",
            Function::GetInteger => "fmi2GetInteger",
            Function::GetBoolean => "fmi2GetBoolean",
            Function::GetString => "fmi2GetString",
            Function::SetReal => "fmi2SetReal",
            Function::SetInteger => "fmi2SetInteger",
            Function::SetBoolean => "fmi2SetBoolean",
            Function::SetString => "fmi2SetString",
            Function::GetFMUstate => "fmi2GetFMUstate",
            Function::SetFMUstate => "fmi2SetFMUstate",
            Function::FreeFMUstate => "fmi2FreeFMUstate",
            Function::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Function::SerializeFMUstate => "fmi2SerializeFMUstate",
            Function::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Function::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Function::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Function::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Function::DoStep => "fmi2DoStep",
            Function::CancelStep => "fmi2CancelStep",
            Function::GetStatus => "fmi2GetStatus",
            Function::GetRealStatus => "fmi2GetRealStatus",
            Function::GetIntegerStatus => "fmi2GetIntegerStatus",
            Function::GetBooleanStatus => "fmi2GetBooleanStatus",
            Function::GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// The states in which the standard allows the call (steps never run asynchronously,
    /// so "step in progress" and "step canceled" never occur).
    pub const fn allowed_in(self) -> States {
        match self {
            Function::SetDebugLogging | Function::Reset => States::of(&[
                Instantiated,
                InitializationMode,
                StepComplete,
                StepFailed,
                Terminated,
                Fatal,
            ]),
            Function::SetupExperiment | Function::EnterInitializationMode => {
                States::of(&[Instantiated])
            }
            Function::ExitInitializationMode => States::of(&[InitializationMode]),
            Function::Terminate => States::of(&[StepComplete, StepFailed]),
            Function::GetReal
            | Function::GetInteger
            | Function::GetBoolean
            | Function::GetString
            | Function::GetDirectionalDerivative => {
                States::of(&[InitializationMode, StepComplete, StepFailed, Terminated])
            }
            Function::SetReal
            | Function::SetInteger
            | Function::SetBoolean
            | Function::SetString
            | Function::SetRealInputDerivatives => {
                States::of(&[Instantiated, InitializationMode, StepComplete])
            }
            Function::GetFMUstate
            | Function::SetFMUstate
            | Function::FreeFMUstate
            | Function::SerializedFMUstateSize
            | Function::SerializeFMUstate
            | Function::DeSerializeFMUstate => States::of(&[
                Instantiated,
                InitializationMode,
                StepComplete,
                StepFailed,
                Terminated,
            ]),
            Function::GetRealOutputDerivatives => {
                States::of(&[StepComplete, StepFailed, Terminated])
            }
            Function::DoStep => States::of(&[StepComplete]),
            Function::CancelStep => States::of(&[]),
            Function::GetStatus
            | Function::GetRealStatus
            | Function::GetIntegerStatus
            | Function::GetBooleanStatus
            | Function::GetStringStatus => States::of(&[StepComplete, StepFailed, Terminated]),
        }
    }
}
