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
//! - [`GearPair`]: parameters, state and contact region together: start, step, outputs;
//! - [`PairMesh`]: the tooth-pair-resolved mesh law, opt-in ([`ParamsInput::pair_law`]);
//! - [`Impact`]: the seed's ADAMS impact contact as the pair law's per-pair force, opt-in
//!   ([`PairLawInput::impact`]).
//!
//! Two mesh laws. The *lumped* law above (the default) has one stiffness k(ψ) and one TE
//! e(φ1), which blends the per-tooth pitch deviations across each mesh cycle. The
//! *tooth-pair-resolved* law ([`PairMesh`]) sums the pairs on the path of contact,
//! `F = Σ_j k_pair(σ_j)·max(0, x − e_j − s_j·(σ_j/εα − ½) − e_relief(σ_j) − b) + F_back + c·ẋ`:
//! a single-pair stiffness along the path, each pair's own position and profile slope
//! deviations (pinion tooth j mod z1 with gear tooth j mod z2), tip relief as an extra separation, contact lost pair by pair; the back flanks
//! are one contact of all pairs on the path without deviations. For ideal teeth without
//! relief it is the lumped law with k(ψ) = Σ_j k_pair(σ_j). Its integrator locates each pair
//! taking up or losing load and entering or leaving the path.

mod error;
mod excitation;
mod impact;
pub mod integrator;
pub mod limits;
mod mesh;
mod pair;
mod pairs;
pub mod parameters;
pub use parameters::PAIR_LAW_PARAMETER_NAMES;
mod params;
mod ports;
mod state;
mod supports;
mod tabulated;

pub use error::Error;
pub use excitation::{Excitation, FourierSeries, Harmonics, Runout, TeValue};
pub use impact::{Impact, ImpactInput};
pub use integrator::{Inputs, StepStats};
pub use mesh::{Contact, Mesh, MeshState};
pub use pair::{GearPair, Outputs, Start};
pub use pairs::{
    Interpolation, PairMesh, PairOutputs, PairRegion, PairState, Piece, SampledCurve, MAX_PAIRS,
};
pub use params::{
    damping_from_ratio, equivalent_mass_kg, PairLawInput, ParamError, Params, ParamsInput,
};
pub use ports::{Boundary, Port, SupportMotion};
pub use state::{FullState, Lateral, Rigid, State, Translations};
pub use supports::{
    Bearing, Friction, FrictionArms, FrictionInput, LateralLoads, Supports, SupportsInput,
};
pub use tabulated::{TabulatedExcitation, CELLS as TABLE_CELLS};
