//! The FMI 2.0 state machines (FMI 2.0.4, section 3.2.3 for Model Exchange, 4.2.4 for
//! Co-Simulation): which function may be called in which state, as one table of state sets
//! for both interfaces (the Reference FMUs' masks). The two share their first and last states;
//! a function of one interface is refused in an instance of the other ([`Function::interface`]).

/// The interface an instance was instantiated for (`fmuType`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    /// `fmi2ModelExchange`: the importer's solver integrates the continuous states.
    ModelExchange,
    /// `fmi2CoSimulation`: the FMU steps itself, exactly.
    CoSimulation,
}

impl Interface {
    /// The interface's name, for messages.
    pub fn name(self) -> &'static str {
        match self {
            Interface::ModelExchange => "Model Exchange",
            Interface::CoSimulation => "Co-Simulation",
        }
    }
}

/// The states of an instance, of either interface.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiState {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Model Exchange: at an event (after initialization, `fmi2EnterEventMode`).
    EventMode,
    /// Model Exchange: between events, the solver integrating.
    ContinuousTimeMode,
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
            FmiState::EventMode => "event mode",
            FmiState::ContinuousTimeMode => "continuous-time mode",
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
    /// `fmi2EnterEventMode`.
    EnterEventMode,
    /// `fmi2NewDiscreteStates`.
    NewDiscreteStates,
    /// `fmi2EnterContinuousTimeMode`.
    EnterContinuousTimeMode,
    /// `fmi2CompletedIntegratorStep`.
    CompletedIntegratorStep,
    /// `fmi2SetTime`.
    SetTime,
    /// `fmi2SetContinuousStates`.
    SetContinuousStates,
    /// `fmi2GetDerivatives`.
    GetDerivatives,
    /// `fmi2GetEventIndicators`.
    GetEventIndicators,
    /// `fmi2GetContinuousStates`.
    GetContinuousStates,
    /// `fmi2GetNominalsOfContinuousStates`.
    GetNominalsOfContinuousStates,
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
            Function::EnterEventMode => "fmi2EnterEventMode",
            Function::NewDiscreteStates => "fmi2NewDiscreteStates",
            Function::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Function::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Function::SetTime => "fmi2SetTime",
            Function::SetContinuousStates => "fmi2SetContinuousStates",
            Function::GetDerivatives => "fmi2GetDerivatives",
            Function::GetEventIndicators => "fmi2GetEventIndicators",
            Function::GetContinuousStates => "fmi2GetContinuousStates",
            Function::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
        }
    }

    /// The interface the function belongs to (`None`: both).
    pub const fn interface(self) -> Option<Interface> {
        match self {
            Function::SetRealInputDerivatives
            | Function::GetRealOutputDerivatives
            | Function::DoStep
            | Function::CancelStep
            | Function::GetStatus
            | Function::GetRealStatus
            | Function::GetIntegerStatus
            | Function::GetBooleanStatus
            | Function::GetStringStatus => Some(Interface::CoSimulation),
            Function::EnterEventMode
            | Function::NewDiscreteStates
            | Function::EnterContinuousTimeMode
            | Function::CompletedIntegratorStep
            | Function::SetTime
            | Function::SetContinuousStates
            | Function::GetDerivatives
            | Function::GetEventIndicators
            | Function::GetContinuousStates
            | Function::GetNominalsOfContinuousStates => Some(Interface::ModelExchange),
            _ => None,
        }
    }

    /// The states in which the standard allows the call (steps never run asynchronously,
    /// so "step in progress" and "step canceled" never occur). A state of the other interface
    /// never occurs in an instance, so each row lists both interfaces' states.
    pub const fn allowed_in(self) -> States {
        match self {
            Function::SetDebugLogging | Function::Reset => States::of(&[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                StepComplete,
                StepFailed,
                Terminated,
                Fatal,
            ]),
            Function::SetupExperiment | Function::EnterInitializationMode => {
                States::of(&[Instantiated])
            }
            Function::ExitInitializationMode => States::of(&[InitializationMode]),
            Function::Terminate => {
                States::of(&[EventMode, ContinuousTimeMode, StepComplete, StepFailed])
            }
            Function::GetReal
            | Function::GetInteger
            | Function::GetBoolean
            | Function::GetString
            | Function::GetDirectionalDerivative => States::of(&[
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                StepComplete,
                StepFailed,
                Terminated,
            ]),
            // In continuous-time mode only continuous inputs (checked per variable).
            Function::SetReal => States::of(&[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                StepComplete,
            ]),
            Function::SetInteger | Function::SetBoolean | Function::SetString => {
                States::of(&[Instantiated, InitializationMode, EventMode, StepComplete])
            }
            Function::SetRealInputDerivatives => {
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
                EventMode,
                ContinuousTimeMode,
                StepComplete,
                StepFailed,
                Terminated,
            ]),
            Function::EnterEventMode | Function::SetTime => {
                States::of(&[EventMode, ContinuousTimeMode])
            }
            Function::NewDiscreteStates | Function::EnterContinuousTimeMode => {
                States::of(&[EventMode])
            }
            Function::CompletedIntegratorStep | Function::SetContinuousStates => {
                States::of(&[ContinuousTimeMode])
            }
            Function::GetEventIndicators | Function::GetContinuousStates => States::of(&[
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
            ]),
            Function::GetDerivatives => States::of(&[EventMode, ContinuousTimeMode, Terminated]),
            Function::GetNominalsOfContinuousStates => {
                States::of(&[Instantiated, EventMode, ContinuousTimeMode, Terminated])
            }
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
