//! A generic co-simulation engine for gear trains of any topology.
//!
//! - [`component`]: the [`Component`] trait that an imported FMU ([`fmu::FmuComponent`]) and
//!   an in-process model ([`elements`]) both implement;
//! - [`plan`]: a system as data — components with their start values, connections by
//!   variable name, the communication step, the meshes to meter — serializable, so the same
//!   plan feeds the master, the SSP/OSP writers and `gearkv params --json`;
//! - [`system`]: the master algorithm (sequential, in plan order, inputs ramped by their
//!   rates);
//! - [`observe`]: observers of a running system — a [`observe::Recorder`] and a Kv meter per
//!   mesh ([`observe::KvMeter`]), with steady-state detection;
//! - [`modal`]: natural frequencies of the plan's linearised torsional train (nalgebra);
//! - [`floquet`]: its stability with the mesh stiffness varying over the mesh cycle
//!   (Floquet multipliers: parametric resonances).
//!
//! Adding a component type touches [`plan::Kind`] and [`elements`]; adding a mesh or a shaft to
//! a train touches only the plan.

pub mod component;
pub mod continuation;
pub mod elements;
pub mod floquet;
pub mod fmu;
pub mod frequency;
pub mod modal;
pub mod observe;
pub mod plan;
pub mod shooting;
pub mod system;

pub use component::{Causality, Component, VarKind, Variable};
pub use plan::{ComponentPlan, Connection, Kind, MeshMeterPlan, Plan, Value};
pub use system::System;

/// Errors of the engine.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The plan does not describe a runnable system; every problem is listed.
    #[error("the system plan is not valid:\n  - {}", .0.join("\n  - "))]
    Plan(Vec<String>),
    /// A component refused a call or failed a step.
    #[error("component {component}: {message}")]
    Component { component: String, message: String },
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
    /// A run reached its wall-clock limit.
    #[error("{0}")]
    WallLimit(String),
    /// The master's stability check failed.
    #[error("co-simulation: {0}")]
    Coupling(String),
    /// A periodic orbit could not be set up or found (`shooting`, `continuation`).
    #[error("shooting: {0}")]
    Shooting(String),
}
