//! The FMI 2.0 Co-Simulation state machine (FMI 2.0.4, section 4.2.4): which function may be
//! called in which state.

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

impl FmiState {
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

/// Every function that takes an instance, with the states the standard allows it in.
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
    /// `fmi2GetReal` and its siblings.
    GetValues,
    /// `fmi2SetReal` and its siblings.
    SetValues,
    /// `fmi2GetFMUstate`, `fmi2SetFMUstate`, `fmi2FreeFMUstate` and serialization.
    FmuState,
    /// `fmi2GetDirectionalDerivative`.
    DirectionalDerivative,
    /// `fmi2SetRealInputDerivatives`.
    SetInputDerivatives,
    /// `fmi2GetRealOutputDerivatives`.
    GetOutputDerivatives,
    /// `fmi2DoStep`.
    DoStep,
    /// `fmi2CancelStep`.
    CancelStep,
    /// `fmi2GetStatus` and its siblings.
    GetStatus,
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
            Function::GetValues => "fmi2Get*",
            Function::SetValues => "fmi2Set*",
            Function::FmuState => "FMU state",
            Function::DirectionalDerivative => "fmi2GetDirectionalDerivative",
            Function::SetInputDerivatives => "fmi2SetRealInputDerivatives",
            Function::GetOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Function::DoStep => "fmi2DoStep",
            Function::CancelStep => "fmi2CancelStep",
            Function::GetStatus => "fmi2Get*Status",
        }
    }

    /// The states in which the standard allows the call (steps never run asynchronously,
    /// so "step in progress" and "step canceled" never occur).
    pub fn allowed_in(self) -> &'static [FmiState] {
        match self {
            Function::SetDebugLogging => &[
                Instantiated,
                InitializationMode,
                StepComplete,
                StepFailed,
                Terminated,
                Fatal,
            ],
            Function::SetupExperiment | Function::EnterInitializationMode => &[Instantiated],
            Function::ExitInitializationMode => &[InitializationMode],
            Function::Terminate => &[StepComplete, StepFailed],
            Function::Reset => &[
                Instantiated,
                InitializationMode,
                StepComplete,
                StepFailed,
                Terminated,
                Fatal,
            ],
            Function::GetValues | Function::DirectionalDerivative => {
                &[InitializationMode, StepComplete, StepFailed, Terminated]
            }
            Function::SetValues | Function::SetInputDerivatives => {
                &[Instantiated, InitializationMode, StepComplete]
            }
            Function::FmuState => &[
                Instantiated,
                InitializationMode,
                StepComplete,
                StepFailed,
                Terminated,
            ],
            Function::GetOutputDerivatives => &[StepComplete, StepFailed, Terminated],
            Function::DoStep => &[StepComplete],
            Function::CancelStep => &[],
            Function::GetStatus => &[StepComplete, StepFailed, Terminated],
        }
    }
}
