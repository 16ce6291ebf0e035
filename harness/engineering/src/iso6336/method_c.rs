//! Simplified dynamic factor of DIN 3990-11 / ISO 6336-1:2006 clause 6 Method C:
//! Kv = 1 + (K1/max(KA·Ft/b, 100) + K2)·(z1·v/100)·√(u²/(1 + u²)), v in m/s.
//!
//! Validity (enforced): (z1·v/100)·√(u²/(1+u²)) < 10 m/s, accuracy grade 5…11 (the K1 table),
//! steel solid-blank gears as Method C assumes. Helical pairs with overlap ratio εβ < 1 are
//! interpolated Kv = Kvα − εβ(Kvα − Kvβ) between the spur (α) and helical (β) constants —
//! an assumption from the author's knowledge of ISO 6336-1:2006, not from the reference file.

use crate::error::{check_positive, check_range, Error, Result};
use serde::Serialize;

/// K1 for grades 5…11, spur gears.
pub const K1_SPUR: [f64; 7] = [7.5, 14.9, 26.8, 39.1, 52.8, 76.6, 102.6];
/// K1 for grades 5…11, helical gears.
pub const K1_HELICAL: [f64; 7] = [6.7, 13.3, 23.9, 34.8, 47.0, 68.2, 91.4];
/// K2, spur gears.
pub const K2_SPUR: f64 = 0.0193;
/// K2, helical gears.
pub const K2_HELICAL: f64 = 0.0087;
/// Upper limit of the speed parameter (z1·v/100)·√(u²/(1+u²)), m/s.
pub const SPEED_PARAMETER_LIMIT_M_PER_S: f64 = 10.0;

/// Speed parameter (z1·v/100)·√(u²/(1+u²)), m/s.
pub fn speed_parameter_m_per_s(z1: u32, v_m_per_s: f64, gear_ratio_u: f64) -> f64 {
    let u2 = gear_ratio_u * gear_ratio_u;
    z1 as f64 * v_m_per_s / 100.0 * (u2 / (1.0 + u2)).sqrt()
}

/// Method C result.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MethodC {
    /// (z1·v/100)·√(u²/(1+u²)), m/s.
    pub speed_parameter_m_per_s: f64,
    /// max(KA·Ft/b, 100), N/mm.
    pub line_load_used_n_per_mm: f64,
    /// K1, K2 (spur constants).
    pub k1_spur: f64,
    /// K2 spur.
    pub k2_spur: f64,
    /// K1 helical.
    pub k1_helical: f64,
    /// K2 helical.
    pub k2_helical: f64,
    /// Overlap ratio εβ used for the spur/helical interpolation.
    pub overlap_ratio: f64,
    /// Kv.
    pub kv: f64,
    /// True if the speed parameter is below its limit (always true from [`kv`]).
    pub within_validity: bool,
}

/// Method C's Kv as [`kv`] gives it, evaluated also beyond its speed limit, for comparison
/// with published numbers only: beyond it the result carries `within_validity = false` and
/// must not be used for rating. Arguments as [`kv`]'s (v m/s, line load N/mm).
pub fn kv_beyond_validity(
    grade: u8,
    z1: u32,
    v: f64,
    u: f64,
    line_load: f64,
    eps_beta: f64,
) -> Result<MethodC> {
    if !(5..=11).contains(&grade) {
        return Err(Error::OutOfRange {
            name: "accuracy grade (ISO 6336-1 Method C K1 table)",
            value: grade as f64,
            range: "[5, 11]".into(),
        });
    }
    check_positive("pitch-line velocity v (m/s)", v)?;
    check_range("gear ratio u", u, 1.0, 1e4)?;
    check_positive("line load KA·Ft/b (N/mm)", line_load)?;
    check_range("overlap ratio εβ", eps_beta, 0.0, 1e3)?;
    let i = (grade - 5) as usize;
    let sp = speed_parameter_m_per_s(z1, v, u);
    let w = line_load.max(100.0);
    let kv_of = |k1: f64, k2: f64| 1.0 + (k1 / w + k2) * sp;
    let kv_a = kv_of(K1_SPUR[i], K2_SPUR);
    let kv_b = kv_of(K1_HELICAL[i], K2_HELICAL);
    let kv = if eps_beta >= 1.0 {
        kv_b
    } else {
        kv_a - eps_beta * (kv_a - kv_b)
    };
    Ok(MethodC {
        speed_parameter_m_per_s: sp,
        line_load_used_n_per_mm: w,
        k1_spur: K1_SPUR[i],
        k2_spur: K2_SPUR,
        k1_helical: K1_HELICAL[i],
        k2_helical: K2_HELICAL,
        overlap_ratio: eps_beta,
        kv,
        within_validity: sp < SPEED_PARAMETER_LIMIT_M_PER_S,
    })
}

/// Method C Kv for accuracy `grade` (ISO 1328-1, 5…11), pinion teeth z1, pitch-line velocity
/// v (m/s), gear ratio u, line load KA·Ft/b (N/mm) and overlap ratio εβ (0 for spur).
/// Errors with [`Error::NotValid`] when the speed parameter reaches 10 m/s.
pub fn kv(
    grade: u8,
    z1: u32,
    v_m_per_s: f64,
    gear_ratio_u: f64,
    line_load_n_per_mm: f64,
    overlap_ratio: f64,
) -> Result<MethodC> {
    let r = kv_beyond_validity(
        grade,
        z1,
        v_m_per_s,
        gear_ratio_u,
        line_load_n_per_mm,
        overlap_ratio,
    )?;
    if !r.within_validity {
        return Err(Error::NotValid {
            formula: "ISO 6336-1 Method C",
            reason: format!(
                "(z1·v/100)·√(u²/(1+u²)) = {:.3} m/s ≥ {SPEED_PARAMETER_LIMIT_M_PER_S} m/s",
                r.speed_parameter_m_per_s
            ),
        });
    }
    Ok(r)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::close;
    use std::f64::consts::PI;

    #[test]
    fn spur_worked_example() {
        // Spur 20/40, d1 60, 3000 min⁻¹: v = π·60·3000/60000 = 9.424778 m/s;
        // speed parameter = 20·9.424778/100·√(4/5) = 1.884956·0.894427 = 1.685956 m/s.
        let v = PI * 60.0 * 3000.0 / 60_000.0;
        close(speed_parameter_m_per_s(20, v, 2.0), 1.685956, 1e-6);
        // Grade 6, 200 N/mm: Kv = 1 + (14.9/200 + 0.0193)·1.685956 = 1 + 0.0938·1.685956 = 1.158143
        close(kv(6, 20, v, 2.0, 200.0, 0.0).unwrap().kv, 1.158143, 1e-6);
        // 50 N/mm is raised to 100: 1 + (0.149 + 0.0193)·1.685956 = 1.283746
        let r = kv(6, 20, v, 2.0, 50.0, 0.0).unwrap();
        close(r.line_load_used_n_per_mm, 100.0, 0.0);
        close(r.kv, 1.283746, 1e-6);
    }

    #[test]
    fn helical_worked_example() {
        // Helical 19/58, d1 78.680990, 1000 min⁻¹, grade 7, 300 N/mm, εβ = 0.823847:
        // v = 4.119727; parameter = 19·4.119727/100·√(9.318560/10.318560) = 0.782748·0.950308 = 0.743853
        let v = PI * 78.680990 * 1000.0 / 60_000.0;
        let u = 58.0 / 19.0;
        close(speed_parameter_m_per_s(19, v, u), 0.743853, 1e-6);
        // Kvα = 1 + (26.8/300 + 0.0193)·0.743853 = 1.080807;
        // Kvβ = 1 + (23.9/300 + 0.0087)·0.743853 = 1.065732;
        // εβ < 1: Kv = 1.080807 − 0.823847·(1.080807 − 1.065732) = 1.068387
        close(kv(7, 19, v, u, 300.0, 0.823847).unwrap().kv, 1.068387, 1e-6);
        // εβ ≥ 1 uses the helical constants alone.
        close(kv(7, 19, v, u, 300.0, 1.2).unwrap().kv, 1.065732, 1e-6);
    }

    #[test]
    fn validity_is_enforced() {
        // 20/40 at 20000 min⁻¹: v = 62.83 m/s → parameter 11.24 m/s ≥ 10.
        let v = PI * 60.0 * 20_000.0 / 60_000.0;
        let e = kv(6, 20, v, 2.0, 200.0, 0.0).unwrap_err();
        assert!(matches!(e, Error::NotValid { .. }), "{e}");
        assert!(e.to_string().contains("11.24"), "{e}");
        let r = kv_beyond_validity(6, 20, v, 2.0, 200.0, 0.0).unwrap();
        assert!(!r.within_validity);
        assert!(kv(4, 20, 5.0, 2.0, 200.0, 0.0).is_err());
        assert!(kv(12, 20, 5.0, 2.0, 200.0, 0.0).is_err());
    }
}
