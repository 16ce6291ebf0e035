//! GearMesh.fmu: the thin FMI 2.0 co-simulation binding of [`gearmesh_model`].
//!
//! - [`GearMesh`]: the [`fmi2_slave::Model`] that reads the variable table in
//!   `model_description::gearmesh` into the model's plain inputs, steps the
//!   [`gearmesh_model::GearPair`] and writes its outputs back; the generic FMI layer
//!   (`fmi2-slave`) does the rest.

mod fmu;
pub mod params;

pub use fmu::GearMesh;

fmi2_slave::export_fmi2!(crate::GearMesh);
fmi2_slave::export_fmi3!(crate::GearMesh);
