//! The gear-mesh physics: two torsional degrees of freedom coupled by a mesh of time-varying
//! stiffness with backlash, excited by the static transmission error.
//!
//! State `y = [φ1 (rad), ω1 (rad/s), q (m), q̇ (m/s)]` with `q = rb1·φ1 − rb2·φ2` the relative
//! displacement along the line of action. Storing `q` rather than `φ2` keeps the millimetre-
//! scale mesh deflection exact when the angles grow large over a long run.
//!
//! Equations (seed thesis, eqs. 9–10, in two-DOF form):
//! `J1·ω̇1 = τ1 − rb1·F`, `J2·ω̇2 = rb2·F − τ2`, `F = k(ψ)·g(x) + c·ẋ`, `x = q − e(φ1)`,
//! `ψ = z1·φ1`, g the dead zone of half width b.

mod excitation;
mod mesh;
mod params;

pub use excitation::{Excitation, FourierSeries, Runout};
pub use mesh::{Contact, Mesh, MeshState};
pub use params::{ParamError, Params};
