//! ISO 21940-11:2016, rigid rotors' balance quality.

/// The permissible residual unbalance of a rigid rotor, g·mm (ISO 21940-11:2016 clause 6.2,
/// formula (3)): U_per = 1000 · G · m / Ω, for the balance quality grade G (the product
/// e_per·Ω, mm/s: 2.5 for G 2.5, Table 1's grade for electric motors of shaft height
/// ≥ 80 mm and high speed), the rotor's mass m (kg) and its maximum service speed Ω (rad/s).
pub fn permissible_residual_unbalance_g_mm(
    grade_mm_per_s: f64,
    rotor_mass_kg: f64,
    max_speed_rad_s: f64,
) -> f64 {
    1000.0 * grade_mm_per_s * rotor_mass_kg / max_speed_rad_s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn g2_5_motor_rotor() {
        // 12 kg at 18,000 r/min (1,884.96 rad/s), G 2.5: 1000·2.5·12/1884.96 = 15.92 g·mm,
        // an eccentricity of 1.33 µm.
        let w = 18_000.0 * std::f64::consts::PI / 30.0;
        let u = permissible_residual_unbalance_g_mm(2.5, 12.0, w);
        assert!((u - 15.915_494).abs() < 1e-5, "{u}");
    }
}
