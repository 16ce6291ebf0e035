//! Natural frequencies of the linearised drivetrain with the mean mesh stiffness (nalgebra).
//!
//! Degrees of freedom: motor (PI motor only; a speed source is fixed), pinion, gear, load.
//! The mesh couples rb1·φ1 and rb2·φ2 with k_mean; shafts couple their two ends.

use gear_drivetrain::{Drive, Drivetrain};
use nalgebra::{DMatrix, SymmetricEigen};

use crate::case::Nominal;

/// Undamped natural frequencies, Hz, ascending (rigid-body modes at 0 included).
pub fn natural_frequencies_hz(n: &Nominal, dt: &Drivetrain) -> Vec<f64> {
    let mut inertia = Vec::new();
    let motor = match dt.drive {
        Drive::PiMotor { inertia_kg_m2, .. } => {
            inertia.push(inertia_kg_m2);
            Some(0)
        }
        _ => None,
    };
    let pinion = inertia.len();
    inertia.push(n.j1_kg_m2);
    let gear = inertia.len();
    inertia.push(n.j2_kg_m2);
    let load = match (dt.load, dt.output_shaft) {
        (Some(l), Some(_)) => {
            inertia.push(l.inertia_kg_m2);
            Some(inertia.len() - 1)
        }
        _ => None,
    };
    let size = inertia.len();
    let mut k = DMatrix::<f64>::zeros(size, size);
    let mut spring = |a: Option<usize>, b: usize, ka: f64, kb: f64, stiffness: f64| {
        // Torque stiffness of a spring acting on (ka·φa − kb·φb).
        k[(b, b)] += stiffness * kb * kb;
        if let Some(a) = a {
            k[(a, a)] += stiffness * ka * ka;
            k[(a, b)] -= stiffness * ka * kb;
            k[(b, a)] -= stiffness * ka * kb;
        }
    };
    spring(Some(pinion), gear, n.rb1_m, n.rb2_m, n.k_mean_n_per_m);
    if let Some(s) = dt.input_shaft {
        spring(motor, pinion, 1.0, 1.0, s.stiffness_nm_per_rad);
    }
    if let (Some(s), Some(l)) = (dt.output_shaft, load) {
        spring(Some(gear), l, 1.0, 1.0, s.stiffness_nm_per_rad);
    }
    // M^{-1/2} K M^{-1/2} is symmetric with the same eigenvalues ω².
    let scaled = DMatrix::from_fn(size, size, |i, j| {
        k[(i, j)] / (inertia[i] * inertia[j]).sqrt()
    });
    let mut f: Vec<f64> = SymmetricEigen::new(scaled)
        .eigenvalues
        .iter()
        .map(|l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
        .collect();
    f.sort_by(|a, b| a.total_cmp(b));
    f
}
