//! FMI 2.0 co-simulation import.
//!
//! [`Fmu::open`] unpacks an FMU into a temporary directory, parses its `modelDescription.xml`
//! into a [`ModelDescription`], loads `binaries/linux64/<modelIdentifier>.so` and resolves all
//! FMI 2.0 common and co-simulation functions once. [`Fmu::instantiate`] gives an [`Instance`]
//! whose methods wrap the FMI functions one to one, returning [`Error`] for any status other
//! than fmi2OK, with the FMU's log messages of that call.
//!
//! ```no_run
//! # fn main() -> Result<(), fmi_import::Error> {
//! let fmu = fmi_import::Fmu::open("GearMesh.fmu")?;
//! let md = fmu.model_description();
//! let (tau1, w1) = (md.vr("tau1")?, md.vr("w1")?);
//! let mut inst = fmu.instantiate("mesh", false)?;
//! inst.setup_experiment(None, 0.0, None)?;
//! inst.enter_initialization_mode()?;
//! inst.exit_initialization_mode()?;
//! let mut w = [0.0];
//! for k in 0..100 {
//!     inst.set_real(&[tau1], &[10.0])?;
//!     inst.do_step(k as f64 * 1e-3, 1e-3, true)?;
//!     inst.get_real(&[w1], &mut w)?;
//! }
//! inst.terminate()?;
//! # Ok(()) }
//! ```
//!
//! Threads: `Fmu` is `Clone + Send + Sync` (an `Arc` inside); `Instance` is `Send` but not
//! `Sync`, which matches FMI 2.0's rule that one instance is driven by one thread at a time.

mod archive;
mod error;
mod ffi;
mod fmu;
mod instance;
mod log;
mod model_description;
mod unpacked;

pub use archive::ArchiveLimits;
pub use error::Error;
pub use fmu::{Fmu, PLATFORM};
pub use instance::{FmuState, Instance, StatusKind};
pub use log::{LogRecord, Status};
pub use model_description::{
    BaseUnit, BooleanAttributes, Causality, CoSimulation, DefaultExperiment, DisplayUnit,
    EnumerationItem, Initial, IntegerAttributes, LogCategory, ModelDescription, ModelStructure,
    RealAttributes, ScalarVariable, SimpleType, SimpleTypeKind, StringAttributes, UnitDefinition,
    Unknown, Variability, VariableKind,
};
pub use unpacked::remove_unpacked;

/// The FMI 2.0 C functions of a loaded binary, unchecked ([`Fmu::raw_functions`]): for tests
/// of a binary's own argument checks, such as fuzzing its C API with calls [`Instance`] would
/// refuse. Every call is `unsafe`; nothing is checked on this side.
pub mod raw {
    pub use crate::ffi::{CallbackFunctions, Component, FmuStatePtr, Functions, ValueReference};
}

/// Alias for results of this crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;

#[cfg(test)]
mod send_sync {
    fn send<T: Send>() {}
    fn sync<T: Sync>() {}

    #[test]
    fn bounds() {
        send::<super::Fmu>();
        sync::<super::Fmu>();
        send::<super::Instance>();
        send::<super::FmuState>();
        sync::<super::FmuState>();
    }
}
