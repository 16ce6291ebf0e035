//! Errors of the slave layer, each mapped to an FMI status.

use crate::ffi::Status;
use crate::State;

/// What a model reports from initialization or a step.
#[derive(Debug, Clone, thiserror::Error)]
pub enum ModelError {
    /// A parameter or input outside what is physical or supported.
    #[error("{0}")]
    Invalid(String),
    /// The step could not be completed (non-finite state, step too long, ...).
    #[error("{0}")]
    StepFailed(String),
}

/// An FMI call that cannot be carried out.
#[derive(Debug, thiserror::Error)]
pub enum FmiError {
    #[error("{function} is not allowed in state {state:?}")]
    WrongState {
        function: &'static str,
        state: State,
    },
    #[error("{function}: argument {argument} is a null pointer")]
    NullPointer {
        function: &'static str,
        argument: &'static str,
    },
    #[error("{function}: value reference {vr} is not a {expected} variable of this FMU")]
    UnknownVr {
        function: &'static str,
        vr: u32,
        expected: &'static str,
    },
    #[error("{function}: {name} (causality {causality}) cannot be set in state {state:?}")]
    NotSettable {
        function: &'static str,
        name: String,
        causality: String,
        state: State,
    },
    #[error("{function}: {name} = {value} is not a finite number")]
    NonFinite {
        function: &'static str,
        name: String,
        value: f64,
    },
    #[error("{function}: {name} = {value} is outside the allowed range [{min}, {max}]")]
    OutOfRange {
        function: &'static str,
        name: String,
        value: f64,
        min: f64,
        max: f64,
    },
    #[error("{function}: {reason}")]
    InvalidArgument {
        function: &'static str,
        reason: String,
    },
    #[error("{function} is not supported: {reason}")]
    Unsupported {
        function: &'static str,
        reason: &'static str,
    },
    #[error("{function}: {source}")]
    Model {
        function: &'static str,
        #[source]
        source: ModelError,
    },
    #[error("FMU state: {0}")]
    State(#[from] serde_json::Error),
}

impl FmiError {
    /// The status an FMI function returns for this error: fmi2Discard for a step the model
    /// could not complete (the master may restore a state and retry with a shorter step),
    /// fmi2Error for everything else.
    pub fn status(&self) -> Status {
        match self {
            FmiError::Model {
                function: "fmi2DoStep",
                source: ModelError::StepFailed(_),
            } => Status::Discard,
            _ => Status::Error,
        }
    }
}
