#![doc = include_str!("../README.md")]

mod fmu;
pub mod params;

pub use fmu::GearMesh;

fmi2_slave::export_fmi2!(crate::GearMesh);
fmi2_slave::export_fmi3!(crate::GearMesh);
