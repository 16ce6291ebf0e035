//! FMI 2.0 and FMI 3.0 co-simulation import.
//!
//! [`Fmu::open`] unpacks an FMU into a temporary directory, parses its `modelDescription.xml`
//! into a [`ModelDescription`], loads the binary (`binaries/linux64/<modelIdentifier>.so` for
//! FMI 2.0, `binaries/x86_64-linux/<modelIdentifier>.so` for FMI 3.0, chosen by `fmiVersion`)
//! and resolves the co-simulation functions of that version once. [`Fmu::instantiate`] gives an
//! [`Instance`] whose methods wrap the FMI functions, returning [`Error`] for any status other
//! than OK, with the FMU's log messages of that call.
//!
//! # FMI 3.0 behind the FMI 2.0 API
//!
//! An FMI 3.0 FMU is seen through the same scalar API:
//!
//! - Its model description becomes a *scalar view*: Float64/Float32 are Real, Int8 ... UInt64
//!   Integer (left out when a start, min or max does not fit i32), Boolean, String and
//!   Enumeration keep their kind, Binary and Clock variables are left out; a
//!   `structuralParameter` is a Parameter, `independent` stays Independent. An array is
//!   expanded to `name[1]` ... `name[n]` (`name[i,j]` row-major), sized by its Dimension's
//!   start or its structural parameter's start. Each scalar has a synthetic value reference
//!   (its position in [`ModelDescription::variables`]); [`ModelDescription::fmi3_value_reference`]
//!   maps it back. ModelStructure is translated to the view's indices. `guid` is the
//!   instantiationToken; `can_interpolate_inputs` is false.
//! - [`Instance::enter_initialization_mode`] defers fmi3EnterInitializationMode to the next
//!   call that needs Initialization Mode (a get, `exit_initialization_mode`, `terminate`,
//!   `get_fmu_state`), so parameters set after it still go to the FMU in Instantiated state
//!   and structural parameters inside fmi3EnterConfigurationMode / ExitConfigurationMode.
//! - FMI 3.0 sets and gets whole arrays: the instance keeps a shadow copy of each variable's
//!   values, patches the elements set and sends the whole array; a get fetches whole arrays.
//!   A structural parameter that changes resizes the arrays it sizes; a scalar of the view
//!   beyond an array's current size is an [`Error::BeyondArraySize`].
//! - FMI 2.0 calls FMI 3.0 does not have (`set_real_input_derivatives`, `cancel_step`, most
//!   status queries) are an [`Error::NotInFmi3`]; LastSuccessfulTime and Terminated come from
//!   the last fmi3DoStep.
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
//! `Sync`, which matches FMI's rule that one instance is driven by one thread at a time.

mod archive;
mod error;
mod ffi;
mod ffi3;
mod fmu;
mod instance;
mod instance2;
mod instance3;
mod layout3;
mod log;
mod model_description;
mod model_description3;
mod parse;
mod session;
mod symbols;
mod unpacked;
mod values;

pub use archive::ArchiveLimits;
pub use error::Error;
pub use fmu::{Fmu, PLATFORM, PLATFORM_FMI3};
pub use instance::Instance;
pub use log::{LogRecord, Status};
pub use model_description::{
    BaseUnit, BooleanAttributes, Causality, CoSimulation, DefaultExperiment, DisplayUnit,
    EnumerationItem, Initial, IntegerAttributes, LogCategory, ModelDescription, ModelStructure,
    RealAttributes, ScalarVariable, SimpleType, SimpleTypeKind, StringAttributes, UnitDefinition,
    Unknown, Variability, VariableKind,
};
pub use session::{FmuState, StatusKind};
pub use unpacked::remove_unpacked;

/// The FMI 2.0 C functions of a loaded binary, unchecked ([`Fmu::raw_functions`]): for tests
/// of a binary's own argument checks, such as fuzzing its C API with calls [`Instance`] would
/// refuse. Every call is `unsafe`; nothing is checked on this side.
pub mod raw {
    pub use crate::ffi::{CallbackFunctions, Component, FmuStatePtr, Functions, ValueReference};

    /// The FMI 3.0 C functions of a loaded binary ([`crate::Fmu::raw_functions3`]).
    pub mod fmi3 {
        pub use crate::ffi3::{
            Fmi3Boolean, Fmi3FmuState, Fmi3Instance, Fmi3Status, Fmi3ValueReference, Functions3,
        };
    }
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
