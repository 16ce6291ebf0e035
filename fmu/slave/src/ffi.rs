//! The C types of the FMI 2.0 API, from the `fmi2-types` crate the importer shares.

pub use fmi2_types::*;
