//! GearMesh: an FMI 2.0 co-simulation unit of nonlinear spur gear-mesh dynamics.
//!
//! - [`model`]: the physics (parameters, excitation, mesh force), free of FMI;
//! - [`integrator`]: fixed-step RK4 with location of the backlash contact transitions;
//! - [`GearMesh`]: the [`fmi2_slave::Model`] that ties them to the variable table in
//!   `model_description::gearmesh`; the generic FMI layer (`fmi2-slave`) does the rest.

pub mod integrator;
pub mod model;

mod fmu;

pub use fmu::GearMesh;

fmi2_slave::export_fmi2!(crate::GearMesh);
