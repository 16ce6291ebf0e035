//! ISO 6336-1 load capacity factors used for the dynamic factor Kv.
//!
//! Edition: ISO 6336-1:2006 (Method B of clause 6.3 and its Annex-free simplified Method C,
//! which is also DIN 3990-11); formulas as encoded in `gear-standards.md`. Clause numbers in
//! the doc comments refer to that edition; where the reference file says "check", the
//! assumption is stated at the function.

pub mod method_b;
pub mod method_c;
pub mod stiffness;

pub use stiffness::{mesh_stiffness_gamma_alpha, mesh_stiffness_gamma_beta, single_stiffness};

use serde::{Deserialize, Serialize};

/// Material and heat treatment of the pair, for the running-in allowances (ISO 6336-1 6.3.2,
/// yα) and Cay. Both gears are assumed to be of the same kind; ISO takes the mean of the
/// pinion's and wheel's allowances for mixed pairs, which this crate does not model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Material {
    /// Through-hardened (or structural/normalised) steel with allowable contact stress σHlim.
    ThroughHardened {
        /// σHlim, N/mm².
        sigma_hlim_n_per_mm2: f64,
    },
    /// Case-hardened or nitrided steel with σHlim.
    CaseHardenedOrNitrided {
        /// σHlim, N/mm².
        sigma_hlim_n_per_mm2: f64,
    },
}

impl Material {
    /// σHlim, N/mm².
    pub fn sigma_hlim_n_per_mm2(self) -> f64 {
        match self {
            Material::ThroughHardened {
                sigma_hlim_n_per_mm2,
            }
            | Material::CaseHardenedOrNitrided {
                sigma_hlim_n_per_mm2,
            } => sigma_hlim_n_per_mm2,
        }
    }
}

/// Density of steel used for the reduced mass, kg/mm³ (7.83 g/cm³ as in ISO 6336 examples).
pub const STEEL_DENSITY_KG_PER_MM3: f64 = 7.83e-6;
