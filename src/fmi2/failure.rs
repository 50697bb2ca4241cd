//! A refused or failed call: the status it returns and the message it logs. Every layer of
//! the FMI code reports failures this one way.

use super::types::fmi2Status;

/// A refused or failed call: the status to return and the message to log.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// `fmi2Error`, `fmi2Discard` or `fmi2Fatal`.
    pub status: fmi2Status,
    /// What went wrong, naming the variable and the value where there is one.
    pub message: String,
}

impl Failure {
    /// An `fmi2Error`.
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            status: fmi2Status::fmi2Error,
            message: message.into(),
        }
    }

    /// An `fmi2Discard`.
    pub fn discard(message: impl Into<String>) -> Self {
        Self {
            status: fmi2Status::fmi2Discard,
            message: message.into(),
        }
    }
}

/// What an instance call returns.
pub type CallResult = Result<fmi2Status, Failure>;
