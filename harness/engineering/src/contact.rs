//! The contact stiffness of the ADAMS IMPACT gear models the seeds build (seed 000 §3, eq. 12;
//! seed 002 §4): a Hertzian formula applied to the whole tooth contact.

use crate::error::{check_positive, check_range, Result};

/// K = 4/3·√R·E*, N/mm^1.5 (mm and N/mm² in), with 1/R = 1/R1 + 1/R2 and
/// 1/E* = (1 − ν1²)/E1 + (1 − ν2²)/E2 (seed 000 eq. 12, seed 002 §4).
///
/// R1 and R2 are the gears' working pitch radii: the seeds' "equivalent radius" is not
/// defined further, and the pitch radii are what reproduces seed 002's own K = 8.667e5 N/mm
/// for its 55/75 teeth, m 2 mm pair (test). That is the ADAMS practice the seeds follow, not
/// the flanks' curvature at the pitch point (r·sin αw, which would give a √sin αw smaller K).
/// The formula is Hertz's for a sphere on a plane; applied to a line contact of any face
/// width it is a modelling convention of those ADAMS studies, taken here as they take it.
pub fn impact_stiffness_n_per_mm1_5(
    pitch_radius_mm: [f64; 2],
    youngs_modulus_mpa: [f64; 2],
    poisson_ratio: [f64; 2],
) -> Result<f64> {
    let r1 = check_positive("R1 (pinion pitch radius, mm)", pitch_radius_mm[0])?;
    let r2 = check_positive("R2 (gear pitch radius, mm)", pitch_radius_mm[1])?;
    let e1 = check_positive("E1 (pinion Young's modulus, N/mm²)", youngs_modulus_mpa[0])?;
    let e2 = check_positive("E2 (gear Young's modulus, N/mm²)", youngs_modulus_mpa[1])?;
    let nu1 = check_range("nu1 (pinion Poisson ratio)", poisson_ratio[0], 0.0, 0.499)?;
    let nu2 = check_range("nu2 (gear Poisson ratio)", poisson_ratio[1], 0.0, 0.499)?;
    let r = r1 * r2 / (r1 + r2);
    let e_star = 1.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - nu2 * nu2) / e2);
    Ok(4.0 / 3.0 * r.sqrt() * e_star)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Seed 002: 45 steel, E = 210 GPa, 55/75 teeth of m 2 mm (pitch radii 55 and 75 mm),
    /// "K = 8.667 × 10⁵ N/mm". The seed states ν = 0.29 but its figure is that of ν = 0.3
    /// (0.29 gives 8.610e5, −0.66 %); with 0.3 the formula reproduces it within 0.02 %.
    #[test]
    fn reproduces_seed_002s_contact_stiffness() {
        let k = impact_stiffness_n_per_mm1_5([55.0, 75.0], [210e3; 2], [0.3; 2]).unwrap();
        assert!((k / 8.667e5 - 1.0).abs() < 2e-4, "K = {k:.6e} N/mm^1.5");
        let k029 = impact_stiffness_n_per_mm1_5([55.0, 75.0], [210e3; 2], [0.29; 2]).unwrap();
        assert!(
            (k029 / 8.667e5 - 1.0).abs() > 5e-3,
            "ν 0.29 gives {k029:.6e}"
        );
    }

    #[test]
    fn bad_inputs_are_named() {
        let e = impact_stiffness_n_per_mm1_5([0.0, 75.0], [210e3; 2], [0.3; 2]).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("R1 (pinion pitch radius, mm) = 0"),
            "{e}"
        );
    }
}
