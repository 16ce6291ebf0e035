#![doc = include_str!("../README.md")]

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
