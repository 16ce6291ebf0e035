//! ISO 6336-1:2006 clause 9 (Method B): single stiffness c′ and mesh stiffness cγα, cγβ,
//! N/(mm·µm), for steel/steel external gears.

use crate::error::{check_range, Error, Result};
use crate::geometry::{GearPair, Geometry};
use serde::Serialize;

/// Coefficients C1…C9 of q′ (ISO 6336-1:2006 clause 9, Method B table).
pub const Q_PRIME_C: [f64; 9] = [
    0.04723, 0.15551, 0.25791, -0.00635, -0.11654, -0.00193, -0.24188, 0.00529, 0.00182,
];

/// Theoretical correction factor CM (ISO 6336-1:2006 clause 9), accounts for the difference
/// between the theory behind q′ and measured stiffness.
pub const C_M: f64 = 0.8;

/// Minimum flexibility of a tooth pair q′, mm·µm/N (ISO 6336-1:2006 clause 9):
/// q′ = C1 + C2/zn1 + C3/zn2 + C4x1 + C5x1/zn1 + C6x2 + C7x2/zn2 + C8x1² + C9x2².
/// Validity (checked): external gears, −0.5 ≤ x1 + x2 ≤ 2.0.
pub fn minimum_flexibility_q_prime(zn1: f64, zn2: f64, x1: f64, x2: f64) -> Result<f64> {
    check_range("virtual teeth zn1", zn1, 5.0, 1e5)?;
    check_range("virtual teeth zn2", zn2, 5.0, 1e5)?;
    check_range("x1 + x2 (ISO 6336-1 q′)", x1 + x2, -0.5, 2.0)?;
    let c = Q_PRIME_C;
    Ok(c[0]
        + c[1] / zn1
        + c[2] / zn2
        + c[3] * x1
        + c[4] * x1 / zn1
        + c[5] * x2
        + c[6] * x2 / zn2
        + c[7] * x1 * x1
        + c[8] * x2 * x2)
}

/// Theoretical single stiffness c′th = 1/q′, N/(mm·µm) (ISO 6336-1:2006 clause 9).
pub fn theoretical_single_stiffness(q_prime_mm_um_per_n: f64) -> Result<f64> {
    Ok(1.0 / crate::error::check_positive("q′ (mm·µm/N)", q_prime_mm_um_per_n)?)
}

/// Gear blank factor CR (ISO 6336-1:2006 clause 9) for a webbed blank of web thickness bs
/// and rim thickness sR: CR = 1 + ln(bs/b)/(5·e^{sR/(5mn)}), bs/b clamped to 0.2…1.2 as the
/// standard specifies; sR/mn must be ≥ 1 (error otherwise). Solid blanks: CR = 1.
pub fn gear_blank_factor_cr(
    web_to_face_ratio: f64,
    rim_thickness_mm: f64,
    mn_mm: f64,
) -> Result<f64> {
    crate::error::check_positive("web thickness / face width bs/b", web_to_face_ratio)?;
    check_range(
        "rim thickness / module sR/mn",
        rim_thickness_mm / mn_mm,
        1.0,
        1e6,
    )?;
    let ratio = web_to_face_ratio.clamp(0.2, 1.2);
    Ok(1.0 + ratio.ln() / (5.0 * (rim_thickness_mm / (5.0 * mn_mm)).exp()))
}

/// Basic rack factor of one gear CBi = [1 + 0.5(1.2 − hfP/mn)]·[1 − 0.02(20° − αPn)]
/// (ISO 6336-1:2006 clause 9); αPn in degrees. The pair uses CB = ½(CB1 + CB2).
pub fn basic_rack_factor_cb(hfp_over_mn: f64, alpha_pn_deg: f64) -> Result<f64> {
    check_range("basic rack dedendum hfP/mn", hfp_over_mn, 1.0, 1.6)?;
    check_range(
        "basic rack pressure angle αPn (deg)",
        alpha_pn_deg,
        10.0,
        35.0,
    )?;
    Ok((1.0 + 0.5 * (1.2 - hfp_over_mn)) * (1.0 - 0.02 * (20.0 - alpha_pn_deg)))
}

/// Low-load factor on c′ for KA·Ft/b < 100 N/mm: (KA·Ft/b / 100)^0.25, else 1.
/// The reference file says "check the standard's factor": assumed to be the 0.25 power of
/// ISO 6336-1:2006 clause 9 (c′ below 100 N/mm), from the author's knowledge of the standard.
pub fn low_load_factor(line_load_n_per_mm: f64) -> Result<f64> {
    crate::error::check_positive("line load KA·Ft/b (N/mm)", line_load_n_per_mm)?;
    Ok(if line_load_n_per_mm < 100.0 {
        (line_load_n_per_mm / 100.0).powf(0.25)
    } else {
        1.0
    })
}

/// Every factor of c′ = c′th · CM · CR · CB · cos β · (low-load factor).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SingleStiffness {
    /// q′, mm·µm/N.
    pub q_prime_mm_um_per_n: f64,
    /// c′th = 1/q′, N/(mm·µm).
    pub c_th_n_per_mm_um: f64,
    /// CM.
    pub c_m: f64,
    /// CR (1 for solid blanks).
    pub c_r: f64,
    /// CB = ½(CB1 + CB2).
    pub c_b: f64,
    /// cos β.
    pub cos_beta: f64,
    /// (KA·Ft/b/100)^0.25 below 100 N/mm, else 1.
    pub low_load_factor: f64,
    /// c′, N/(mm·µm).
    pub c_prime_n_per_mm_um: f64,
}

/// Single stiffness c′ of a steel pair with solid blanks (CR = 1) on the pair's own basic
/// rack (both gears), at line load KA·Ft/b in N/mm (ISO 6336-1:2006 clause 9).
pub fn single_stiffness(
    pair: &GearPair,
    geometry: &Geometry,
    line_load_n_per_mm: f64,
) -> Result<SingleStiffness> {
    let [x1, x2] = pair.profile_shift;
    let q = minimum_flexibility_q_prime(
        geometry.pinion.virtual_teeth,
        geometry.wheel.virtual_teeth,
        x1,
        x2,
    )?;
    let c_th = theoretical_single_stiffness(q)?;
    let cb_i = basic_rack_factor_cb(pair.dedendum_coeff, pair.pressure_angle_deg)?;
    let c_b = 0.5 * (cb_i + cb_i);
    let cos_beta = pair.helix_angle_deg.to_radians().cos();
    let low = low_load_factor(line_load_n_per_mm)?;
    let c_r = 1.0;
    Ok(SingleStiffness {
        q_prime_mm_um_per_n: q,
        c_th_n_per_mm_um: c_th,
        c_m: C_M,
        c_r,
        c_b,
        cos_beta,
        low_load_factor: low,
        c_prime_n_per_mm_um: c_th * C_M * c_r * c_b * cos_beta * low,
    })
}

/// Mesh stiffness cγα = c′(0.75εα + 0.25), N/(mm·µm) (ISO 6336-1:2006 clause 9).
/// Valid for εα ≥ 1.2 (error below; for lower εα the standard's mean is not representative).
pub fn mesh_stiffness_gamma_alpha(c_prime_n_per_mm_um: f64, eps_alpha: f64) -> Result<f64> {
    crate::error::check_positive("c′ (N/(mm·µm))", c_prime_n_per_mm_um)?;
    if eps_alpha.is_nan() || eps_alpha < 1.2 {
        return Err(Error::NotValid {
            formula: "ISO 6336-1 cγα = c′(0.75εα + 0.25)",
            reason: format!("εα = {eps_alpha:.4} < 1.2"),
        });
    }
    Ok(c_prime_n_per_mm_um * (0.75 * eps_alpha + 0.25))
}

/// Mesh stiffness for the face load factor cγβ = 0.85 cγα, N/(mm·µm) (ISO 6336-1:2006 clause 9).
pub fn mesh_stiffness_gamma_beta(c_gamma_alpha_n_per_mm_um: f64) -> f64 {
    0.85 * c_gamma_alpha_n_per_mm_um
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::FaceWidth;
    use crate::test_support::close;

    #[test]
    fn spur_worked_example() {
        let p = GearPair::new(20, 40, 3.0, 20.0, FaceWidth::Same(30.0)).unwrap();
        let g = p.geometry().unwrap();
        let s = single_stiffness(&p, &g, 200.0).unwrap();
        // q′ = 0.04723 + 0.15551/20 + 0.25791/40 = 0.04723 + 0.0077755 + 0.00644775 = 0.06145325
        close(s.q_prime_mm_um_per_n, 0.06145325, 1e-12);
        // c′th = 1/0.06145325 = 16.272532
        close(s.c_th_n_per_mm_um, 16.272532, 1e-6);
        // CB = [1 + 0.5(1.2 − 1.25)]·[1 − 0.02(20 − 20)] = 0.975
        close(s.c_b, 0.975, 1e-12);
        // c′ = 16.272532·0.8·1·0.975·1 = 12.692575 (200 N/mm: no low-load factor)
        close(s.low_load_factor, 1.0, 0.0);
        close(s.c_prime_n_per_mm_um, 12.692575, 1e-6);
        // cγα = 12.692575·(0.75·1.635186 + 0.25) = 12.692575·1.476390 = 18.739184
        let cg = mesh_stiffness_gamma_alpha(s.c_prime_n_per_mm_um, g.contact_ratio_transverse);
        close(cg.unwrap(), 18.739184, 1e-5);
        // cγβ = 0.85·18.739184 = 15.928307
        close(mesh_stiffness_gamma_beta(18.739184), 15.928306, 1e-6);
        // At 50 N/mm: c′ × (50/100)^0.25 = 12.692575·0.840896 = 10.673138
        let s50 = single_stiffness(&p, &g, 50.0).unwrap();
        close(s50.c_prime_n_per_mm_um, 10.673138, 1e-5);
    }

    #[test]
    fn helical_worked_example() {
        let p = GearPair::new(19, 58, 4.0, 20.0, FaceWidth::Same(40.0))
            .unwrap()
            .with_helix_angle_deg(15.0)
            .unwrap()
            .with_profile_shift(0.2, -0.1)
            .unwrap();
        let g = p.geometry().unwrap();
        let s = single_stiffness(&p, &g, 300.0).unwrap();
        // zn = 20.906918, 63.821119 (geometry test). Terms of q′:
        // 0.04723 + 0.0074382 + 0.0040411 − 0.00127 − 0.0011148 + 0.000193 + 0.0003790
        //   + 0.0002116 + 0.0000182 = 0.0571263
        close(s.q_prime_mm_um_per_n, 0.0571263, 1e-7);
        // c′ = (1/0.0571263)·0.8·0.975·cos 15° = 17.505073·0.78·0.9659258 = 13.188710
        close(s.c_prime_n_per_mm_um, 13.188710, 2e-5);
        // cγα = 13.188710·(0.75·1.536181 + 0.25) = 13.188710·1.402136 = 18.492360
        let cg = mesh_stiffness_gamma_alpha(s.c_prime_n_per_mm_um, g.contact_ratio_transverse);
        close(cg.unwrap(), 18.492360, 3e-5);
    }

    #[test]
    fn factors_and_validity() {
        // 25° rack, hfP = 1.25 mn: CB = 0.975·[1 − 0.02(20 − 25)] = 0.975·1.1 = 1.0725
        close(basic_rack_factor_cb(1.25, 25.0).unwrap(), 1.0725, 1e-12);
        // bs/b = 0.5, sR = 3mn: CR = 1 + ln 0.5/(5·e^0.6) = 1 − 0.693147/9.110594 = 0.923918
        close(gear_blank_factor_cr(0.5, 6.0, 2.0).unwrap(), 0.923918, 1e-6);
        // bs/b clamped at 0.2: 1 + ln 0.2/(5e^0.6) = 1 − 1.609438/9.110594 = 0.823344
        close(gear_blank_factor_cr(0.1, 6.0, 2.0).unwrap(), 0.823344, 1e-6);
        assert!(gear_blank_factor_cr(0.5, 1.0, 2.0).is_err());
        assert!(minimum_flexibility_q_prime(20.0, 40.0, 1.5, 0.8).is_err());
        assert!(mesh_stiffness_gamma_alpha(12.0, 1.15).is_err());
        assert!(low_load_factor(0.0).is_err());
    }
}
