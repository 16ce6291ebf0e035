//! Shared builders of the integration tests.
#![allow(dead_code)]

use gear_structure::{Bearing, EnergyLabel, Material, Mode, Section, Shaft};

pub const PI: f64 = std::f64::consts::PI;

/// Steel: E = 210 GPa, G = 81 GPa, ρ = 7850 kg/m³.
pub fn steel() -> Material {
    Material {
        youngs_modulus_pa: 2.1e11,
        shear_modulus_pa: 8.1e10,
        density_kg_per_m3: 7850.0,
    }
}

/// A shaft of one section along z from `z_start_m`, axis at (x, y).
pub fn shaft(
    name: &str,
    (x, y): (f64, f64),
    z_start_m: f64,
    length_m: f64,
    od_m: f64,
    material: Material,
    elements: usize,
) -> Shaft {
    Shaft {
        name: name.into(),
        x_m: x,
        y_m: y,
        z_start_m,
        sections: vec![Section {
            length_m,
            outer_diameter_m: od_m,
            inner_diameter_m: 0.0,
            material,
        }],
        max_element_length_m: length_m / elements as f64,
    }
}

/// A grounded bearing with diagonal stiffness `k` (N/m, N·m/rad in the Dof order), undamped.
pub fn bearing(name: &str, shaft: &str, z_m: f64, k: [f64; 6]) -> Bearing {
    Bearing::diagonal(name, shaft, z_m, k, [0.0; 6])
}

/// Cowper's shear coefficient of a solid circle, κ = 6(1+ν)/(7+6ν), ν = E/(2G) − 1.
pub fn kappa_solid(m: &Material) -> f64 {
    let nu = m.youngs_modulus_pa / (2.0 * m.shear_modulus_pa) - 1.0;
    6.0 * (1.0 + nu) / (7.0 + 6.0 * nu)
}

/// The share of `label` in `mode`'s strain energy.
pub fn share(mode: &Mode, label: &EnergyLabel) -> f64 {
    mode.energy_shares
        .iter()
        .filter(|(l, _)| l == label)
        .map(|(_, s)| s)
        .sum()
}

/// Frequencies (Hz → rad/s) of the modes that are not rigid-body modes.
pub fn elastic_rad_s(modes: &[Mode]) -> Vec<f64> {
    modes
        .iter()
        .filter(|m| m.frequency_hz > 0.0)
        .map(|m| 2.0 * PI * m.frequency_hz)
        .collect()
}

/// |a/b − 1|.
pub fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}
