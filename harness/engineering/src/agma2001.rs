//! AGMA 2001-D04 / 2101-D04 (metric) dynamic factor Kv from the transmission accuracy number
//! Av (ANSI/AGMA 2015-1-A01 accuracy; numerically close to ISO 1328-1 grades, which is the
//! mapping [`crate::rating`] uses when no Av is given).
//!
//! Kv = ((A + √(200·vt))/A)^B, B = 0.25(Av − 5)^0.667, A = 50 + 56(1 − B), vt in m/s, valid
//! for vt ≤ vt,max = [A + (14 − Av)]²/200. Av is accepted in 6…12, the range of the standard's
//! curves; for Av ≤ 5 (very accurate gearing) AGMA gives no formula (B → 0 would silently
//! give Kv = 1), so that is an error too.

use crate::error::{check_range, Error, Result};
use serde::Serialize;

/// AGMA Kv with its constants.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Agma {
    /// Transmission accuracy number Av.
    pub accuracy_av: f64,
    /// B.
    pub b: f64,
    /// A.
    pub a: f64,
    /// Pitch-line velocity vt, m/s.
    pub pitch_line_velocity_m_per_s: f64,
    /// vt,max, m/s.
    pub max_pitch_line_velocity_m_per_s: f64,
    /// Kv.
    pub kv: f64,
}

/// Exponent B = 0.25(Av − 5)^0.667.
pub fn exponent_b(av: f64) -> Result<f64> {
    let av = check_range("AGMA transmission accuracy number Av", av, 6.0, 12.0)?;
    Ok(0.25 * (av - 5.0).powf(0.667))
}

/// A = 50 + 56(1 − B).
pub fn constant_a(b: f64) -> f64 {
    50.0 + 56.0 * (1.0 - b)
}

/// vt,max = [A + (14 − Av)]²/200, m/s.
pub fn max_pitch_line_velocity_m_per_s(av: f64) -> Result<f64> {
    let a = constant_a(exponent_b(av)?);
    Ok((a + (14.0 - av)).powi(2) / 200.0)
}

/// Kv for accuracy Av (6…12) at pitch-line velocity vt (m/s); error beyond vt,max.
pub fn kv(av: f64, vt_m_per_s: f64) -> Result<Agma> {
    let b = exponent_b(av)?;
    let a = constant_a(b);
    let vmax = (a + (14.0 - av)).powi(2) / 200.0;
    check_range(
        "pitch-line velocity vt (m/s)",
        vt_m_per_s,
        0.0,
        f64::INFINITY,
    )?;
    if vt_m_per_s > vmax {
        return Err(Error::NotValid {
            formula: "AGMA 2001-D04 Kv",
            reason: format!("vt = {vt_m_per_s:.3} m/s > vt,max = {vmax:.3} m/s for Av = {av}"),
        });
    }
    Ok(Agma {
        accuracy_av: av,
        b,
        a,
        pitch_line_velocity_m_per_s: vt_m_per_s,
        max_pitch_line_velocity_m_per_s: vmax,
        kv: ((a + (200.0 * vt_m_per_s).sqrt()) / a).powf(b),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::close;

    #[test]
    fn worked_examples() {
        // Av 8: B = 0.25·3^0.667 = 0.25·2.080846 = 0.520211; A = 50 + 56·0.479789 = 76.868160;
        // vt,max = (76.868160 + 6)²/200 = 34.335660 m/s;
        // vt = 20: Kv = ((76.868160 + √4000)/76.868160)^0.520211 = (140.113713/76.868160)^0.520211
        //        = 1.822775^0.520211 = 1.366586
        let r = kv(8.0, 20.0).unwrap();
        close(r.b, 0.520211, 1e-6);
        close(r.a, 76.868160, 1e-5);
        close(r.max_pitch_line_velocity_m_per_s, 34.335660, 1e-5);
        close(r.kv, 1.366586, 1e-6);
        // Av 6: B = 0.25, A = 92, vt,max = 100²/200 = 50; at 50 m/s Kv = (192/92)^0.25 = 1.201928
        let r = kv(6.0, 50.0).unwrap();
        close(r.kv, 1.201928, 1e-6);
        // Av 11 at 5 m/s: B = 0.25·6^0.667 = 0.825975, A = 59.745401, Kv = 1.420315
        close(kv(11.0, 5.0).unwrap().kv, 1.420315, 1e-6);
    }

    #[test]
    fn validity_is_enforced() {
        let e = kv(8.0, 34.4).unwrap_err();
        assert!(e.to_string().contains("vt,max = 34.336"), "{e}");
        assert!(kv(5.0, 10.0).is_err());
        assert!(kv(13.0, 10.0).is_err());
        assert!(kv(8.0, -1.0).is_err());
    }
}
