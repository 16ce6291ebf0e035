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
