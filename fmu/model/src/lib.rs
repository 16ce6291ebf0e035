//! The gear-mesh physics, free of FMI: two torsional degrees of freedom coupled by a mesh of
//! time-varying stiffness with backlash, excited by the static transmission error.
//!
//! State ([`State`]) `[φ1 (rad), ω1 (rad/s), q (m), q̇ (m/s)]` with `q = rb1·φ1 − rb2·φ2` the
//! relative displacement along the line of action.
//!
//! Equations (seed thesis, eqs. 9–10, in two-DOF form):
//! `J1·ω̇1 = τ1 − rb1·F`, `J2·ω̇2 = rb2·F − τ2`, `F = k(ψ)·g(x) + c·ẋ`, `x = q − e(φ1)`,
//! `ψ = z1·φ1`, g the dead zone of half width b. τ1 and τ2 are the torque inputs plus, where a
//! port shaft is given ([`Port`]), the torque of that shaft to its far end ([`Boundary`]).
//!
//! - [`limits`]: every supported limit, defined once;
//! - [`Params`]: the parameters, checked from a plain [`ParamsInput`];
//! - [`Excitation`], [`Mesh`]: stiffness, TE and the mesh law with backlash;
//! - [`TabulatedExcitation`]: the excitation tabulated over a mesh cycle for the integrator;
//! - [`integrator`]: fixed-step RK4 with location of the backlash contact transitions;
//! - [`GearPair`]: parameters, state and contact region together: start, step, outputs.

mod excitation;
pub mod integrator;
pub mod limits;
mod mesh;
mod pair;
mod params;
mod ports;
mod state;
mod tabulated;

pub use excitation::{Excitation, FourierSeries, Harmonics, Runout, TeValue};
pub use integrator::{Inputs, StepStats};
pub use mesh::{Contact, Mesh, MeshState};
pub use pair::{GearPair, Outputs, Start};
pub use params::{
    damping_from_ratio, equivalent_mass_kg, ParamError, Params, ParamsInput, PARAMETER_NAMES,
};
pub use ports::{Boundary, Port};
pub use state::State;
pub use tabulated::{TabulatedExcitation, CELLS as TABLE_CELLS};
