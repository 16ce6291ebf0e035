#![doc = include_str!("../README.md")]
//! Conventions (one frame for the whole structure):
//! - Global frame: every shaft axis is parallel to z; x and y span the transverse plane.
//! - Each node has [`DOF_PER_NODE`] degrees of freedom in the order of [`Dof`]:
//!   ux, uy, uz (m), θx, θy, θz (rad). θz is the shaft's twist (right-handed about +z).
//! - Matrices are dense (`nalgebra::DMatrix`); a gearbox has a few hundred degrees of freedom.
//! - SI throughout: m, kg, kg·m², N/m, N·s/m, N·m/rad, Pa, kg/m³, rad/s, Hz.

mod assemble;
mod beam;
mod check;
mod error;
mod mesh;
mod model;
mod modes;
mod statics;

pub use error::Error;
pub use mesh::{external_pair, ExternalPair, GearSeat, Hand};
pub use model::{Bearing, BearingEnd, Disc, Material, MeshLink, Section, Shaft, Structure};
pub use modes::{ModalSpan, Mode, Whirl, WhirlMode};
pub use statics::BearingLoad;

use serde::{Deserialize, Serialize};

/// Degrees of freedom per node, 1.
pub const DOF_PER_NODE: usize = 6;

/// One degree of freedom of a node, in the order they are numbered within the node.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Dof {
    /// Translation along x, m.
    Ux = 0,
    /// Translation along y, m.
    Uy = 1,
    /// Axial translation along z, m.
    Uz = 2,
    /// Rotation about x (tilt), rad.
    Rx = 3,
    /// Rotation about y (tilt), rad.
    Ry = 4,
    /// Rotation about z (twist), rad.
    Rz = 5,
}

impl Dof {
    pub const ALL: [Dof; DOF_PER_NODE] = [Dof::Ux, Dof::Uy, Dof::Uz, Dof::Rx, Dof::Ry, Dof::Rz];
}

/// Where a stiffness (and its strain energy) comes from; every part of the assembled
/// stiffness carries one, so that a mode's strain energy splits into shares by label.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum EnergyLabel {
    /// Bending of shaft `.0` (both planes, with shear).
    ShaftBending(String),
    /// Torsion of shaft `.0`.
    ShaftTorsion(String),
    /// Axial stretch of shaft `.0`.
    ShaftAxial(String),
    /// Bearing `.0` (all its directions).
    Bearing(String),
    /// Gear mesh `.0` (its spring along the line of action).
    Mesh(String),
}

/// A degree of freedom of the assembled model: which shaft, which node (0 at the shaft's
/// first end), where the node is (z, m) and which of its six.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DofLabel {
    pub shaft: String,
    pub node: usize,
    pub z_m: f64,
    pub dof: Dof,
}

/// The assembled linear structure: M q̈ + (C + Σ Ωs·Gs) q̇ + K q = f on the degrees of
/// freedom `dofs`.
#[derive(Debug, Clone)]
pub struct Model {
    pub dofs: Vec<DofLabel>,
    /// kg, kg·m² (consistent mass of the beams plus the discs).
    pub mass: nalgebra::DMatrix<f64>,
    /// N/m, N/rad, N·m/rad: the sum of `parts`.
    pub stiffness: nalgebra::DMatrix<f64>,
    /// N·s/m … (bearings' and meshes' viscous damping).
    pub damping: nalgebra::DMatrix<f64>,
    /// The gyroscopic matrix of each shaft per rad/s of its spin speed (skew-symmetric),
    /// kg·m² on the tilt degrees of freedom: (shaft name, G).
    pub gyroscopic: Vec<(String, nalgebra::DMatrix<f64>)>,
    /// Each labelled stiffness contribution (the stiffness is their sum).
    pub parts: Vec<(EnergyLabel, nalgebra::DMatrix<f64>)>,
    /// Each mesh's stretch along its normal line of action per unit q (stretch = vᵀq, m per
    /// unit of each degree of freedom): (mesh name, v); the mesh's stiffness is k·v·vᵀ.
    pub mesh_directions: Vec<(String, nalgebra::DVector<f64>)>,
}
