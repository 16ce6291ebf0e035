//! The pair of the integration bench and of the tabulation accuracy test: the rated aviation
//! pair's inertias and mesh at 54,600 r/min under 9 N·m, with backlash, both runouts and
//! pitch deviations, at any number of harmonics.

use gearmesh_model::{Boundary, GearPair, Params, ParamsInput, Start};

/// Pinion torque, N·m.
pub const TAU1: f64 = 9.0;
/// Gear load torque balancing it, N·m.
pub const TAU2: f64 = 9.0 * 0.017673 / 0.0135946;

/// The parameters at `nk` stiffness and `ne` TE harmonics with both step fractions `fraction`.
pub fn params(nk: usize, ne: usize, fraction: f64) -> Params {
    Params::new(&input(nk, ne, fraction)).unwrap()
}

/// [`params`] as given, unchecked.
pub fn input(nk: usize, ne: usize, fraction: f64) -> ParamsInput {
    let k = 5.0e7;
    let mut raw = ParamsInput {
        j1_kg_m2: 5.7e-6,
        j2_kg_m2: 1.2e-5,
        k_mean_n_per_m: k,
        damping_ratio: 0.03,
        k_harmonics: nk as i32,
        te_harmonics: ne as i32,
        backlash_half_m: 2.3e-5,
        runout1_amplitude_m: 5.0e-6,
        runout1_phase_rad: 0.3,
        runout2_amplitude_m: 4.0e-6,
        runout2_phase_rad: -1.1,
        step_fraction_mesh: fraction,
        step_fraction_natural: fraction,
        ..ParamsInput::default()
    };
    for n in 1..=nk {
        raw.k_cos_n_per_m[n - 1] = 0.2 * k / (n * n) as f64;
        raw.k_sin_n_per_m[n - 1] = 0.05 * k / (n * n) as f64;
    }
    for n in 1..=ne {
        raw.te_sin_m[n - 1] = -1.5e-6 / n as f64;
    }
    for (j, p) in raw.pitch_dev_m.iter_mut().take(20).enumerate() {
        *p = 1.0e-6 * ((j * 7) % 5) as f64 - 2.0e-6;
    }
    raw
}

/// The pair started at speed in equilibrium under `TAU1`.
pub fn start(params: Params) -> GearPair {
    let start = Start {
        w1_rad_s: 5717.7,
        ..Start::default()
    };
    GearPair::start(params, &start, &Boundary::torques(TAU1, 0.0)).unwrap()
}
