//! The structure's description: shafts of uniform sections, discs, bearings and mesh links.

use serde::{Deserialize, Serialize};

/// An isotropic elastic material.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// E, Pa.
    pub youngs_modulus_pa: f64,
    /// G, Pa.
    pub shear_modulus_pa: f64,
    /// ρ, kg/m³.
    pub density_kg_per_m3: f64,
}

/// A length of shaft of one uniform annular cross-section.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Section {
    /// m, > 0.
    pub length_m: f64,
    /// m, > 0.
    pub outer_diameter_m: f64,
    /// m, 0 ≤ inner < outer (0: solid).
    pub inner_diameter_m: f64,
    pub material: Material,
}

/// A straight shaft along z: its sections end to end from `z_start_m`, its axis through
/// (`x_m`, `y_m`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shaft {
    pub name: String,
    /// Axis position in the transverse plane, m.
    pub x_m: f64,
    pub y_m: f64,
    /// z of the shaft's first end, m.
    pub z_start_m: f64,
    pub sections: Vec<Section>,
    /// No beam element longer than this, m (> 0): sections are subdivided evenly.
    pub max_element_length_m: f64,
}

/// A rigid disc (gear blank, motor rotor, a lumped inertia) on a shaft at axial position `z_m`
/// (a node is placed there).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Disc {
    pub name: String,
    pub shaft: String,
    /// m, within the shaft's length.
    pub z_m: f64,
    /// kg, ≥ 0.
    pub mass_kg: f64,
    /// About the shaft axis, kg·m², ≥ 0.
    pub polar_inertia_kg_m2: f64,
    /// About a diameter, kg·m², ≥ 0.
    pub diametral_inertia_kg_m2: f64,
    /// Whether the polar inertia is a body turning with the shaft, whose gyroscopic moments
    /// act on its tilt (a gear blank, a rotor); false for an inertia reflected onto the shaft
    /// from elsewhere (the vehicle through the wheels), which adds to the twist only.
    #[serde(default = "spins")]
    pub spins: bool,
}

fn spins() -> bool {
    true
}

/// What the other side of a bearing is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "snake_case")]
pub enum BearingEnd {
    /// The rigid housing.
    Ground,
    /// A node of another shaft at `z_m` (an inter-shaft bearing).
    Shaft { shaft: String, z_m: f64 },
}

/// A bearing between a shaft node and the housing or another shaft: a 6×6 stiffness and
/// damping on the relative motion (q_shaft − q_other) in the [`crate::Dof`] order
/// (N/m, N/rad, N·m/rad, …). Usually diagonal; symmetric and positive semi-definite.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bearing {
    pub name: String,
    pub shaft: String,
    /// m, within the shaft's length.
    pub z_m: f64,
    pub to: BearingEnd,
    pub stiffness: [[f64; 6]; 6],
    pub damping: [[f64; 6]; 6],
}

impl Bearing {
    /// A bearing with diagonal stiffness `k` and damping `c` per [`crate::Dof`] to the housing.
    pub fn diagonal(name: &str, shaft: &str, z_m: f64, k: [f64; 6], c: [f64; 6]) -> Self {
        let mut stiffness = [[0.0; 6]; 6];
        let mut damping = [[0.0; 6]; 6];
        for i in 0..6 {
            stiffness[i][i] = k[i];
            damping[i][i] = c[i];
        }
        Bearing {
            name: name.into(),
            shaft: shaft.into(),
            z_m,
            to: BearingEnd::Ground,
            stiffness,
            damping,
        }
    }
}

/// A gear mesh as a linear spring between the nodes of two shafts (at `z_a_m` on `shaft_a`
/// and `z_b_m` on `shaft_b`) acting at the contact point `point_m` along the unit normal
/// `normal` (both in the global frame). Its stretch (compression, m) is
/// normal · [(u_a + θ_a × (P − N_a)) − (u_b + θ_b × (P − N_b))], N_a, N_b the node positions:
/// so the helical mesh's axial component and the moment arms of the contact are in it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshLink {
    pub name: String,
    pub shaft_a: String,
    pub z_a_m: f64,
    pub shaft_b: String,
    pub z_b_m: f64,
    /// Contact point P, m.
    pub point_m: [f64; 3],
    /// Unit normal of the line of action, pointing so that a positive stretch pushes gear b
    /// along +normal (and gear a along −normal).
    pub normal: [f64; 3],
    /// Mean mesh stiffness along the normal, N/m, ≥ 0.
    pub stiffness_n_per_m: f64,
    /// Viscous mesh damping along the normal, N·s/m, ≥ 0.
    pub damping_n_s_per_m: f64,
}

/// The whole structure.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Structure {
    pub shafts: Vec<Shaft>,
    pub discs: Vec<Disc>,
    pub bearings: Vec<Bearing>,
    pub meshes: Vec<MeshLink>,
}
