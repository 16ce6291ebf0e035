#![doc = include_str!("../README.md")]

mod error;
pub mod ffi;
mod instance;
mod log;
pub mod shim;
pub mod shim3;
mod store;

pub use error::{FmiError, ModelError};
pub use instance::{state_checksum, Api, Instance, State};
pub use log::Category;
pub use log::Logger;
pub use store::Store;

use model_description::VariableTable;
use serde::{de::DeserializeOwned, Serialize};

/// A model's equations. The layer calls [`Model::initialize`] when initialization ends (and
/// whenever outputs are read during initialization), and [`Model::do_step`] once per
/// communication step. Parameters and inputs come from the [`Store`]; outputs go into it.
pub trait Model: Clone + Serialize + DeserializeOwned {
    /// The model's variable table (from the `model-description` crate).
    const TABLE: VariableTable;

    /// A model in its state before initialization.
    fn new() -> Self;

    /// Validates the parameters, sets the initial state at `start_time` (s) and writes the
    /// initial outputs. An invalid parameter is a [`ModelError::Invalid`] naming it and the
    /// allowed range.
    fn initialize(&mut self, store: &mut Store, start_time: f64) -> Result<(), ModelError>;

    /// Advances from `t` by `h` (s) and writes the outputs at `t + h`.
    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError>;

    /// Rewrites the outputs at the current time `t` (s) after the importer changed inputs
    /// between steps. Only a model whose outputs depend directly on its inputs (direct
    /// feedthrough) needs it; the default leaves the outputs of the last step.
    fn update_outputs(&mut self, store: &mut Store, t: f64) -> Result<(), ModelError> {
        let _ = (store, t);
        Ok(())
    }

    /// Checks a model restored from an FMU state (fmi2SetFMUstate) as initialization checks
    /// one: its parameters in `store` and its state. The default accepts it.
    fn validate_restored(&mut self, store: &mut Store) -> Result<(), ModelError> {
        let _ = store;
        Ok(())
    }
}

/// Exports the complete FMI 2.0 API (common, co-simulation, and model-exchange entry points
/// that report that model exchange is not supported) for one [`Model`] type. Invoke it once,
/// in the model's cdylib crate.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        $crate::__export_fmi2_impl!($model);
    };
}

/// Exports the complete FMI 3.0 API for one [`Model`] type: co-simulation, with every other
/// entry point (model exchange, scheduled execution, event mode, clocks) present and
/// refusing with a logged reason. It can share a cdylib with [`export_fmi2!`]: the two
/// versions' function names differ.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        $crate::__export_fmi3_impl!($model);
    };
}
