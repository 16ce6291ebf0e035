//! ISO 1328-1:1995 tolerances (µm) for cylindrical gears, accuracy grades 0…12.
//!
//! Edition: **ISO 1328-1:1995** (not the 2013 edition, whose formulas differ, e.g.
//! fpT = (0.001d + 0.4mn + 5)·√2^(A−5)). Each value is the grade-5 formula evaluated at the
//! geometric means of the range bounds that contain mn, d and b, multiplied by the step
//! factor 2^(0.5(Q−5)) and rounded (clause 5.2 of the 1995 edition as encoded in
//! `gear-standards.md`): above 10 µm to whole µm, 5–10 µm to 0.5 µm, below 5 µm to 0.1 µm.
//!
//! Runout Fr is not part of ISO 1328-1 or the project's reference file; [`runout_fr_um`] uses
//! Fr = 0.8·Fp (grade-5 formula of ISO 1328-2:1997 Annex B) — unverified against a copy of the
//! standard, treat it as informative.

use crate::error::{check_range, Error, Result};
use serde::Serialize;

/// Reference-diameter range bounds d, mm (5 ≤ d ≤ 20, 20 < d ≤ 50, …).
pub const DIAMETER_BOUNDS_MM: [f64; 13] = [
    5.0, 20.0, 50.0, 125.0, 280.0, 560.0, 1000.0, 1600.0, 2500.0, 4000.0, 6000.0, 8000.0, 10000.0,
];
/// Normal-module range bounds mn, mm (0.5 ≤ m ≤ 2, 2 < m ≤ 3.5, …).
pub const MODULE_BOUNDS_MM: [f64; 9] = [0.5, 2.0, 3.5, 6.0, 10.0, 16.0, 25.0, 40.0, 70.0];
/// Face-width range bounds b, mm (4 ≤ b ≤ 10, 10 < b ≤ 20, …).
pub const WIDTH_BOUNDS_MM: [f64; 10] = [
    4.0, 10.0, 20.0, 40.0, 80.0, 160.0, 250.0, 400.0, 650.0, 1000.0,
];

/// Geometric mean √(lo·hi) of the range `lo < value ≤ hi` (first range closed at `lo`) that
/// contains `value`; error outside the table.
pub fn range_geometric_mean(name: &'static str, value: f64, bounds: &[f64]) -> Result<f64> {
    let (first, last) = (bounds[0], bounds[bounds.len() - 1]);
    check_range(name, value, first, last)?;
    let hi_idx = bounds
        .iter()
        .position(|&b| value <= b)
        .unwrap_or(bounds.len() - 1)
        .max(1);
    Ok((bounds[hi_idx - 1] * bounds[hi_idx]).sqrt())
}

/// Rounding rule of ISO 1328-1:1995: > 10 µm to 1 µm, 5–10 µm to 0.5 µm, < 5 µm to 0.1 µm.
pub fn round_tolerance_um(value_um: f64) -> f64 {
    let step = if value_um > 10.0 {
        1.0
    } else if value_um >= 5.0 {
        0.5
    } else {
        0.1
    };
    (value_um / step).round() * step
}

fn grade_factor(grade: u8) -> Result<f64> {
    if grade > 12 {
        return Err(Error::OutOfRange {
            name: "ISO 1328-1:1995 accuracy grade",
            value: grade as f64,
            range: "[0, 12]".into(),
        });
    }
    Ok(2f64.powf(0.5 * (grade as f64 - 5.0)))
}

fn mean_m(module_mm: f64) -> Result<f64> {
    range_geometric_mean("module_mm (ISO 1328-1)", module_mm, &MODULE_BOUNDS_MM)
}
fn mean_d(d_mm: f64) -> Result<f64> {
    range_geometric_mean(
        "reference diameter mm (ISO 1328-1)",
        d_mm,
        &DIAMETER_BOUNDS_MM,
    )
}
fn mean_b(b_mm: f64) -> Result<f64> {
    range_geometric_mean("face width mm (ISO 1328-1)", b_mm, &WIDTH_BOUNDS_MM)
}
fn scaled(grade: u8, grade5_um: f64) -> Result<f64> {
    Ok(round_tolerance_um(grade5_um * grade_factor(grade)?))
}

/// Single pitch deviation ±fpt, µm: grade 5: 0.3(m + 0.4√d) + 4.
pub fn single_pitch_fpt_um(grade: u8, module_mm: f64, d_mm: f64) -> Result<f64> {
    let (m, d) = (mean_m(module_mm)?, mean_d(d_mm)?);
    scaled(grade, 0.3 * (m + 0.4 * d.sqrt()) + 4.0)
}

/// Total cumulative pitch deviation Fp, µm: grade 5: 0.3m + 1.25√d + 7.
pub fn total_cumulative_pitch_fp_um(grade: u8, module_mm: f64, d_mm: f64) -> Result<f64> {
    let (m, d) = (mean_m(module_mm)?, mean_d(d_mm)?);
    scaled(grade, 0.3 * m + 1.25 * d.sqrt() + 7.0)
}

/// Total profile deviation Fα, µm: grade 5: 3.2√m + 0.22√d + 0.7.
pub fn total_profile_f_alpha_um(grade: u8, module_mm: f64, d_mm: f64) -> Result<f64> {
    let (m, d) = (mean_m(module_mm)?, mean_d(d_mm)?);
    scaled(grade, 3.2 * m.sqrt() + 0.22 * d.sqrt() + 0.7)
}

/// Profile form deviation ffα, µm: grade 5: 2.5√m + 0.17√d + 0.5.
pub fn profile_form_ff_alpha_um(grade: u8, module_mm: f64, d_mm: f64) -> Result<f64> {
    let (m, d) = (mean_m(module_mm)?, mean_d(d_mm)?);
    scaled(grade, 2.5 * m.sqrt() + 0.17 * d.sqrt() + 0.5)
}

/// Profile slope deviation ±fHα, µm: grade 5: 2√m + 0.14√d + 0.5.
pub fn profile_slope_fh_alpha_um(grade: u8, module_mm: f64, d_mm: f64) -> Result<f64> {
    let (m, d) = (mean_m(module_mm)?, mean_d(d_mm)?);
    scaled(grade, 2.0 * m.sqrt() + 0.14 * d.sqrt() + 0.5)
}

/// Total helix deviation Fβ, µm: grade 5: 0.1√d + 0.63√b + 4.2 (needs 4 ≤ b ≤ 1000 mm).
pub fn total_helix_f_beta_um(grade: u8, d_mm: f64, b_mm: f64) -> Result<f64> {
    let (d, b) = (mean_d(d_mm)?, mean_b(b_mm)?);
    scaled(grade, 0.1 * d.sqrt() + 0.63 * b.sqrt() + 4.2)
}

/// Runout Fr, µm: 0.8 × the unrounded grade-5 Fp, scaled and rounded like the others.
/// Source: ISO 1328-2:1997 Annex B from memory, not the project reference — informative only.
pub fn runout_fr_um(grade: u8, module_mm: f64, d_mm: f64) -> Result<f64> {
    let (m, d) = (mean_m(module_mm)?, mean_d(d_mm)?);
    scaled(grade, 0.8 * (0.3 * m + 1.25 * d.sqrt() + 7.0))
}

/// Transverse base pitch deviation fpb = fpt·cos αt, µm (ISO/TR 10064-1 relation; ISO
/// 1328-1:1995 has no fpb tolerance of its own, and ISO 6336-1 asks for fpb).
pub fn base_pitch_fpb_um(fpt_um: f64, transverse_pressure_angle_deg: f64) -> f64 {
    fpt_um * transverse_pressure_angle_deg.to_radians().cos()
}

/// All tolerances of one gear, µm, with the inputs they were taken at.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ToleranceSet {
    /// ISO 1328-1:1995 grade.
    pub grade: u8,
    /// Inputs: normal module, reference diameter, face width (mm).
    pub module_mm: f64,
    /// Reference diameter, mm.
    pub reference_diameter_mm: f64,
    /// Face width, mm.
    pub face_width_mm: f64,
    /// ±fpt.
    pub single_pitch_fpt_um: f64,
    /// fpb = fpt cos αt.
    pub base_pitch_fpb_um: f64,
    /// Fp.
    pub total_cumulative_pitch_fp_um: f64,
    /// Fα.
    pub total_profile_f_alpha_um: f64,
    /// ffα.
    pub profile_form_ff_alpha_um: f64,
    /// ±fHα.
    pub profile_slope_fh_alpha_um: f64,
    /// Fβ, `None` when b is outside the table (see `notes`).
    pub total_helix_f_beta_um: Option<f64>,
    /// Fr (informative, see [`runout_fr_um`]).
    pub runout_fr_um: f64,
    /// Why a value is missing, or caveats.
    pub notes: Vec<String>,
}

impl ToleranceSet {
    /// Tolerances of a gear of `grade`, normal module, reference diameter and face width (mm);
    /// αt (degrees) converts fpt to fpb. Module/diameter outside the tables is an error; a face
    /// width outside 4…1000 mm only drops Fβ (noted), since Kv does not use it.
    pub fn new(
        grade: u8,
        module_mm: f64,
        d_mm: f64,
        b_mm: f64,
        transverse_pressure_angle_deg: f64,
    ) -> Result<Self> {
        let fpt = single_pitch_fpt_um(grade, module_mm, d_mm)?;
        let mut notes = vec!["ISO 1328-1:1995; Fr informative (ISO 1328-2:1997 Annex B)".into()];
        let f_beta = match total_helix_f_beta_um(grade, d_mm, b_mm) {
            Ok(v) => Some(v),
            Err(e) => {
                notes.push(format!("Fβ not given: {e}"));
                None
            }
        };
        Ok(ToleranceSet {
            grade,
            module_mm,
            reference_diameter_mm: d_mm,
            face_width_mm: b_mm,
            single_pitch_fpt_um: fpt,
            base_pitch_fpb_um: base_pitch_fpb_um(fpt, transverse_pressure_angle_deg),
            total_cumulative_pitch_fp_um: total_cumulative_pitch_fp_um(grade, module_mm, d_mm)?,
            total_profile_f_alpha_um: total_profile_f_alpha_um(grade, module_mm, d_mm)?,
            profile_form_ff_alpha_um: profile_form_ff_alpha_um(grade, module_mm, d_mm)?,
            profile_slope_fh_alpha_um: profile_slope_fh_alpha_um(grade, module_mm, d_mm)?,
            total_helix_f_beta_um: f_beta,
            runout_fr_um: runout_fr_um(grade, module_mm, d_mm)?,
            notes,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }

    #[test]
    fn geometric_means_of_range_bounds() {
        // m = 3 lies in 2 < m ≤ 3.5 → √7; d = 60 in 50 < d ≤ 125 → √6250; the boundary value
        // belongs to the lower range (d = 20 → 5…20 → √100 = 10).
        close(
            range_geometric_mean("m", 3.0, &MODULE_BOUNDS_MM).unwrap(),
            7f64.sqrt(),
        );
        close(
            range_geometric_mean("d", 60.0, &DIAMETER_BOUNDS_MM).unwrap(),
            6250f64.sqrt(),
        );
        close(
            range_geometric_mean("d", 20.0, &DIAMETER_BOUNDS_MM).unwrap(),
            10.0,
        );
        close(
            range_geometric_mean("d", 5.0, &DIAMETER_BOUNDS_MM).unwrap(),
            10.0,
        );
        assert!(range_geometric_mean("d", 4.9, &DIAMETER_BOUNDS_MM).is_err());
        assert!(range_geometric_mean("m", 71.0, &MODULE_BOUNDS_MM).is_err());
    }

    #[test]
    fn rounding_rule() {
        close(round_tolerance_um(11.117), 11.0);
        close(round_tolerance_um(8.288), 8.5);
        close(round_tolerance_um(7.068), 7.0);
        close(round_tolerance_um(4.679), 4.7);
        close(round_tolerance_um(4.97), 5.0);
    }

    /// Spur pinion of the geometry example: grade 6, m 3, d 60, b 30.
    /// Means: m = √7 = 2.645751, d = √6250 = 79.056942 (√d = 8.891397), b = √800 = 28.284271;
    /// grade factor 2^0.5 = 1.414214.
    #[test]
    fn spur_pinion_grade_6() {
        // fpt5 = 0.3(2.645751 + 0.4·8.891397) + 4 = 5.860693 → ×1.414214 = 8.288272 → 8.5.
        close(single_pitch_fpt_um(6, 3.0, 60.0).unwrap(), 8.5);
        // Fp5 = 0.3·2.645751 + 1.25·8.891397 + 7 = 18.907972 → 26.739910 → 27.
        close(total_cumulative_pitch_fp_um(6, 3.0, 60.0).unwrap(), 27.0);
        // Fα5 = 3.2·1.626577 + 0.22·8.891397 + 0.7 = 7.861152 → 11.117348 → 11.
        close(total_profile_f_alpha_um(6, 3.0, 60.0).unwrap(), 11.0);
        // ffα5 = 2.5·1.626577 + 0.17·8.891397 + 0.5 = 6.077979 → 8.595560 → 8.5.
        close(profile_form_ff_alpha_um(6, 3.0, 60.0).unwrap(), 8.5);
        // fHα5 = 2·1.626577 + 0.14·8.891397 + 0.5 = 4.997949 → 7.068167 → 7.0.
        close(profile_slope_fh_alpha_um(6, 3.0, 60.0).unwrap(), 7.0);
        // Fβ5 = 0.1·8.891397 + 0.63·5.318296 + 4.2 = 8.439666 → 11.935490 → 12.
        close(total_helix_f_beta_um(6, 60.0, 30.0).unwrap(), 12.0);
        // Fr5 = 0.8·18.907972 = 15.126377 → 21.391928 → 21.
        close(runout_fr_um(6, 3.0, 60.0).unwrap(), 21.0);
        // fpb = 8.5·cos 20° = 7.987387.
        assert!((base_pitch_fpb_um(8.5, 20.0) - 7.987387).abs() < 1e-6);
    }

    /// Helical pinion of the geometry example: grade 7, mn 4 (3.5 < m ≤ 6 → √21 = 4.582576),
    /// d 78.68 (→ √6250), b 40 (20 < b ≤ 40 → √800); grade factor 2.
    #[test]
    fn helical_pinion_grade_7() {
        // fpt5 = 0.3(4.582576 + 3.556559) + 4 = 6.441741 → 12.883481 → 13.
        close(single_pitch_fpt_um(7, 4.0, 78.68).unwrap(), 13.0);
        // ffα5 = 2.5·2.140695 + 1.511537 + 0.5 = 7.363275 → 14.726551 → 15.
        close(profile_form_ff_alpha_um(7, 4.0, 78.68).unwrap(), 15.0);
        // Fp5 = 1.374773 + 11.114246 + 7 = 19.489019 → 38.978 → 39; Fα → 19; fHα → 12.
        close(total_cumulative_pitch_fp_um(7, 4.0, 78.68).unwrap(), 39.0);
        close(total_profile_f_alpha_um(7, 4.0, 78.68).unwrap(), 19.0);
        close(profile_slope_fh_alpha_um(7, 4.0, 78.68).unwrap(), 12.0);
        close(total_helix_f_beta_um(7, 78.68, 40.0).unwrap(), 17.0);
        let t = ToleranceSet::new(7, 4.0, 78.68, 40.0, 20.646896).unwrap();
        assert!(t.notes.len() == 1 && t.total_helix_f_beta_um == Some(17.0));
    }

    #[test]
    fn validity() {
        assert!(single_pitch_fpt_um(13, 3.0, 60.0).is_err());
        assert!(single_pitch_fpt_um(5, 0.3, 60.0).is_err());
        // The aviation wheels are 3 mm wide: below the table's 4 mm, so Fβ is dropped, noted.
        let t = ToleranceSet::new(5, 1.5, 24.0, 3.0, 25.0).unwrap();
        assert_eq!(t.total_helix_f_beta_um, None);
        assert!(t.notes.iter().any(|n| n.contains("Fβ")));
        // Grade 5, m 1.5 (→ 1.0), d 19.5 (→ 10): fpt = 0.3(1 + 1.264911) + 4 = 4.679 → 4.7.
        close(single_pitch_fpt_um(5, 1.5, 19.5).unwrap(), 4.7);
    }
}
