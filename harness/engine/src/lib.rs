#![doc = include_str!("../README.md")]

pub mod component;
pub mod elements;
pub mod fmu;
pub mod master;
pub mod observe;
pub mod plan;

pub use component::{Causality, Component, VarKind, Variable};
pub use master::System;
pub use plan::{ComponentPlan, Connection, Kind, Plan, Value};

/// Errors of the engine.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The plan does not describe a runnable system; every problem is listed.
    #[error("the system plan is not valid:\n  - {}", .0.join("\n  - "))]
    Plan(Vec<String>),
    /// A component refused a call or failed a step.
    #[error("component {component}: {source}")]
    Component {
        component: String,
        #[source]
        source: Box<Error>,
    },
    /// A start value a component refused.
    #[error("{variable}: {source}")]
    Start {
        variable: String,
        #[source]
        source: Box<Error>,
    },
    /// A variable index that is none of the component's.
    #[error("no variable with index {0}")]
    NoVariable(usize),
    /// A variable index given where the call needs an input.
    #[error("variable index {0} is not an input")]
    NotAnInput(usize),
    /// A variable index given where the call needs an output.
    #[error("variable index {0} is not an output")]
    NotAnOutput(usize),
    /// A connection into an Integer or Boolean input.
    #[error("only Real inputs can be connected")]
    NotRealInput,
    /// A start value for an in-process element (its parameters are its plan kind's).
    #[error("an in-process element takes its parameters from the plan's component kind, not as start values")]
    ElementStart,
    /// An Integer start value beyond FMI's 32-bit Integer.
    #[error("{name} = {value}: outside the 32-bit Integer range")]
    IntegerRange { name: String, value: i64 },
    /// A start value of another type than its variable's.
    #[error("{name} is {kind:?}; the start value {value:?} has another type")]
    StartType {
        name: String,
        kind: VarKind,
        value: Value,
    },
    /// An FMU call of a running component failed (boxed as [`Error::Fmi`]).
    #[error(transparent)]
    FmiCall(Box<fmi_import::Error>),
    /// An FMU call failed (boxed: the importer's error is large, and this enum is returned
    /// on every path).
    #[error("component {component}: {source}")]
    Fmi {
        component: String,
        #[source]
        source: Box<fmi_import::Error>,
    },
    /// No FMU was supplied for a component's model.
    #[error("component {component}: no FMU for model {model:?} (supplied: {supplied})")]
    MissingFmu {
        component: String,
        model: String,
        supplied: String,
    },
}

impl Error {
    /// `source`, raised by a call of component `component`.
    pub fn in_component(component: &str, source: Error) -> Self {
        Error::Component {
            component: component.into(),
            source: Box::new(source),
        }
    }
}
