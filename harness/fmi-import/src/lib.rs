#![doc = include_str!("../README.md")]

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
