//! ISO 1328-1 tolerances (µm) for cylindrical gears, in two editions: [`y2013`] (ISO
//! 1328-1:2013, the default, [`Edition::Y2013`]) and [`y1995`] (ISO 1328-1:1995, kept as an
//! option: `material.iso1328_edition = 1995` in a case file). [`ToleranceSet`] holds one gear's
//! tolerances of either edition.
//!
//! The 2013 edition's formulas take the gear's own mn, d and b (not range means) and give the
//! tolerances of flank tolerance classes 1…11; the 1995 edition's take the geometric means of
//! the range bounds and grades 0…12. Both scale a class-5 (grade-5) value by √2 per step.
//!
//! Runout Fr is informative in both: Fr = 0.9·FpT in the 2013 edition (its informative annex on
//! allowable values of runout), 0.8·Fp for the 1995 one (ISO 1328-2:1997 Annex B).

use crate::error::{check_range, Error, Result};
use serde::Serialize;

/// The edition of ISO 1328-1 a set of tolerances is taken from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize)]
pub enum Edition {
    /// ISO 1328-1:2013 (flank tolerance classes 1…11), the default.
    #[default]
    #[serde(rename = "2013")]
    Y2013,
    /// ISO 1328-1:1995 (accuracy grades 0…12).
    #[serde(rename = "1995")]
    Y1995,
}

impl Edition {
    /// The editions, as a case file names them (`iso1328_edition = 2013`).
    pub const YEARS: [u16; 2] = [2013, 1995];

    /// The edition of year `year` (2013 or 1995).
    pub fn of_year(year: i64) -> std::result::Result<Edition, String> {
        match year {
            2013 => Ok(Edition::Y2013),
            1995 => Ok(Edition::Y1995),
            _ => Err(format!(
                "ISO 1328-1 edition {year} is not one of 2013, 1995"
            )),
        }
    }

    /// The year of the edition.
    pub fn year(self) -> u16 {
        match self {
            Edition::Y2013 => 2013,
            Edition::Y1995 => 1995,
        }
    }
}

impl std::fmt::Display for Edition {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "ISO 1328-1:{}", self.year())
    }
}

impl<'de> serde::Deserialize<'de> for Edition {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let year = i64::deserialize(d)?;
        Edition::of_year(year).map_err(serde::de::Error::custom)
    }
}

/// ISO 1328-1:2013's formulas (clause 5.3), µm, for flank tolerance class `class` (A, 1…11),
/// normal module `mn`, reference diameter `d` and face width `b` (mm), unrounded; [`round_um`]
/// is the edition's rounding (clause 5.2.3). Formula numbers as in the standard; the formulas
/// checked against four independent public implementations, none of them the standard's text.
pub mod y2013 {
    use super::{check_range, Error, Result};

    /// Flank tolerance classes of the edition.
    pub const CLASSES: std::ops::RangeInclusive<u8> = 1..=11;

    /// The step factor √2^(A − 5) of class A (clause 5.2.2); an error outside 1…11.
    pub fn class_factor(class: u8) -> Result<f64> {
        if !CLASSES.contains(&class) {
            return Err(Error::OutOfRange {
                name: "ISO 1328-1:2013 flank tolerance class",
                value: class as f64,
                range: "[1, 11]".into(),
            });
        }
        Ok(2f64.sqrt().powi(class as i32 - 5))
    }

    /// The edition's scope (clause 1): 0.5 ≤ mn ≤ 70 mm, 5 ≤ d ≤ 15,000 mm.
    fn check_size(mn: f64, d: f64) -> Result<()> {
        check_range("module_mm (ISO 1328-1:2013)", mn, 0.5, 70.0)?;
        check_range("reference diameter mm (ISO 1328-1:2013)", d, 5.0, 15_000.0)?;
        Ok(())
    }

    /// The scope's face widths (clause 1): 4 ≤ b ≤ 1,200 mm.
    fn check_width(b: f64) -> Result<()> {
        check_range("face width mm (ISO 1328-1:2013)", b, 4.0, 1_200.0)?;
        Ok(())
    }

    /// Rounding of clause 5.2.3: above 10 µm to 1 µm, 5–10 µm to 0.5 µm, below 5 µm to 0.1 µm
    /// (as the public implementations that cite the clause encode it; one other rounds every
    /// value below 10 µm to 0.1 µm — check against the standard's text).
    pub fn round_um(value_um: f64) -> f64 {
        super::round_tolerance_um(value_um)
    }

    /// Single pitch tolerance fpT, formula (5): (0.001d + 0.4mn + 5)·√2^(A−5).
    pub fn fpt_um(class: u8, mn: f64, d: f64) -> Result<f64> {
        check_size(mn, d)?;
        Ok((0.001 * d + 0.4 * mn + 5.0) * class_factor(class)?)
    }

    /// Total cumulative pitch tolerance FpT, formula (6): (0.002d + 0.55√d + 0.7mn + 12)·√2^(A−5).
    pub fn fp_um(class: u8, mn: f64, d: f64) -> Result<f64> {
        check_size(mn, d)?;
        Ok((0.002 * d + 0.55 * d.sqrt() + 0.7 * mn + 12.0) * class_factor(class)?)
    }

    /// Profile slope tolerance fHαT (±), formula (7): (0.4mn + 0.001d + 4)·√2^(A−5).
    pub fn fh_alpha_um(class: u8, mn: f64, d: f64) -> Result<f64> {
        check_size(mn, d)?;
        Ok((0.4 * mn + 0.001 * d + 4.0) * class_factor(class)?)
    }

    /// Profile form tolerance ffαT, formula (8): (0.55mn + 5)·√2^(A−5).
    pub fn ff_alpha_um(class: u8, mn: f64, d: f64) -> Result<f64> {
        check_size(mn, d)?;
        Ok((0.55 * mn + 5.0) * class_factor(class)?)
    }

    /// Total profile tolerance FαT, formula (9): √(fHαT² + ffαT²) of the unrounded parts.
    pub fn f_alpha_um(class: u8, mn: f64, d: f64) -> Result<f64> {
        Ok(fh_alpha_um(class, mn, d)?.hypot(ff_alpha_um(class, mn, d)?))
    }

    /// Helix slope tolerance fHβT (±), formula (10): (0.05√d + 0.35√b + 4)·√2^(A−5).
    pub fn fh_beta_um(class: u8, mn: f64, d: f64, b: f64) -> Result<f64> {
        check_size(mn, d)?;
        check_width(b)?;
        Ok((0.05 * d.sqrt() + 0.35 * b.sqrt() + 4.0) * class_factor(class)?)
    }

    /// Helix form tolerance ffβT, formula (11): (0.07√d + 0.45√b + 4)·√2^(A−5).
    pub fn ff_beta_um(class: u8, mn: f64, d: f64, b: f64) -> Result<f64> {
        check_size(mn, d)?;
        check_width(b)?;
        Ok((0.07 * d.sqrt() + 0.45 * b.sqrt() + 4.0) * class_factor(class)?)
    }

    /// Total helix tolerance FβT, formula (12): √(fHβT² + ffβT²) of the unrounded parts.
    pub fn f_beta_um(class: u8, mn: f64, d: f64, b: f64) -> Result<f64> {
        Ok(fh_beta_um(class, mn, d, b)?.hypot(ff_beta_um(class, mn, d, b)?))
    }

    /// Runout tolerance FrT = 0.9·FpT (the edition's informative annex on allowable values of
    /// runout; informative, not an acceptance criterion of the standard).
    pub fn fr_um(class: u8, mn: f64, d: f64) -> Result<f64> {
        Ok(0.9 * fp_um(class, mn, d)?)
    }
}

/// ISO 1328-1:1995's grade-5 formulas (clause 5.2 as encoded in `gear-standards.md`), each
/// evaluated at the geometric means of the range bounds that contain mn, d and b, multiplied
/// by the step factor 2^(0.5(Q−5)) and rounded: above 10 µm to whole µm, 5–10 µm to 0.5 µm,
/// below 5 µm to 0.1 µm.
pub mod y1995 {
    use super::{check_range, round_tolerance_um, Error, Result};

    /// Reference-diameter range bounds d, mm (5 ≤ d ≤ 20, 20 < d ≤ 50, …).
    pub const DIAMETER_BOUNDS_MM: [f64; 13] = [
        5.0, 20.0, 50.0, 125.0, 280.0, 560.0, 1000.0, 1600.0, 2500.0, 4000.0, 6000.0, 8000.0,
        10000.0,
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

    /// Fp of grade 5, unrounded, at the range means m and d, µm.
    fn fp_grade5_um(m: f64, d: f64) -> f64 {
        0.3 * m + 1.25 * d.sqrt() + 7.0
    }

    /// Total cumulative pitch deviation Fp, µm: grade 5: 0.3m + 1.25√d + 7.
    pub fn total_cumulative_pitch_fp_um(grade: u8, module_mm: f64, d_mm: f64) -> Result<f64> {
        let (m, d) = (mean_m(module_mm)?, mean_d(d_mm)?);
        scaled(grade, fp_grade5_um(m, d))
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
        scaled(grade, 0.8 * fp_grade5_um(m, d))
    }
}

/// Rounding rule of ISO 1328-1:1995 (and, as encoded, of the 2013 edition's clause 5.2.3): > 10 µm to 1 µm, 5–10 µm to 0.5 µm, < 5 µm to 0.1 µm.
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

/// Transverse base pitch deviation fpb = fpt·cos αt, µm (ISO/TR 10064-1 relation; ISO
/// 1328-1:1995 has no fpb tolerance of its own, and ISO 6336-1 asks for fpb).
pub fn base_pitch_fpb_um(fpt_um: f64, transverse_pressure_angle_deg: f64) -> f64 {
    fpt_um * transverse_pressure_angle_deg.to_radians().cos()
}

/// All tolerances of one gear, µm, with the inputs they were taken at.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ToleranceSet {
    /// The edition the values are from.
    pub edition: Edition,
    /// The accuracy grade (1995) or flank tolerance class (2013).
    pub grade: u8,
    /// Inputs: normal module, reference diameter, face width (mm).
    pub module_mm: f64,
    /// Reference diameter, mm.
    pub reference_diameter_mm: f64,
    /// Face width, mm.
    pub face_width_mm: f64,
    /// ±fpt (2013: fpT).
    pub single_pitch_fpt_um: f64,
    /// fpb = fpt cos αt.
    pub base_pitch_fpb_um: f64,
    /// Fp (2013: FpT).
    pub total_cumulative_pitch_fp_um: f64,
    /// Fα (2013: FαT).
    pub total_profile_f_alpha_um: f64,
    /// ffα (2013: ffαT).
    pub profile_form_ff_alpha_um: f64,
    /// ±fHα (2013: fHαT).
    pub profile_slope_fh_alpha_um: f64,
    /// Fβ, `None` when b is outside the edition's range (see `notes`).
    pub total_helix_f_beta_um: Option<f64>,
    /// Fr (informative: [`y2013::fr_um`], [`y1995::runout_fr_um`]).
    pub runout_fr_um: f64,
    /// Why a value is missing, or caveats.
    pub notes: Vec<String>,
}

impl ToleranceSet {
    /// Tolerances of `edition` for a gear of `grade` (class), normal module, reference
    /// diameter and face width (mm), each rounded by the edition's rule; αt (degrees) converts
    /// fpt to fpb. A grade, module or diameter outside the edition is an error; a face width
    /// outside it only drops Fβ (noted), since Kv does not use it.
    pub fn new(
        edition: Edition,
        grade: u8,
        module_mm: f64,
        d_mm: f64,
        b_mm: f64,
        transverse_pressure_angle_deg: f64,
    ) -> Result<Self> {
        let (m, d, b) = (module_mm, d_mm, b_mm);
        let (fpt, fp, f_alpha, ff_alpha, fh_alpha, f_beta, fr, note) = match edition {
            Edition::Y2013 => {
                use y2013::*;
                let r = round_um;
                (
                    r(fpt_um(grade, m, d)?),
                    r(fp_um(grade, m, d)?),
                    r(f_alpha_um(grade, m, d)?),
                    r(ff_alpha_um(grade, m, d)?),
                    r(fh_alpha_um(grade, m, d)?),
                    f_beta_um(grade, m, d, b).map(r),
                    r(fr_um(grade, m, d)?),
                    "ISO 1328-1:2013; Fr informative (FrT = 0.9·FpT, the edition's annex)",
                )
            }
            Edition::Y1995 => {
                use y1995::*;
                (
                    single_pitch_fpt_um(grade, m, d)?,
                    total_cumulative_pitch_fp_um(grade, m, d)?,
                    total_profile_f_alpha_um(grade, m, d)?,
                    profile_form_ff_alpha_um(grade, m, d)?,
                    profile_slope_fh_alpha_um(grade, m, d)?,
                    total_helix_f_beta_um(grade, d, b),
                    runout_fr_um(grade, m, d)?,
                    "ISO 1328-1:1995; Fr informative (ISO 1328-2:1997 Annex B)",
                )
            }
        };
        let mut notes = vec![note.to_string()];
        let f_beta = match f_beta {
            Ok(v) => Some(v),
            Err(e) => {
                notes.push(format!("Fβ not given: {e}"));
                None
            }
        };
        Ok(ToleranceSet {
            edition,
            grade,
            module_mm,
            reference_diameter_mm: d_mm,
            face_width_mm: b_mm,
            single_pitch_fpt_um: fpt,
            base_pitch_fpb_um: base_pitch_fpb_um(fpt, transverse_pressure_angle_deg),
            total_cumulative_pitch_fp_um: fp,
            total_profile_f_alpha_um: f_alpha,
            profile_form_ff_alpha_um: ff_alpha,
            profile_slope_fh_alpha_um: fh_alpha,
            total_helix_f_beta_um: f_beta,
            runout_fr_um: fr,
            notes,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::y1995::*;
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
        let t = ToleranceSet::new(Edition::Y1995, 7, 4.0, 78.68, 40.0, 20.646896).unwrap();
        assert!(t.notes.len() == 1 && t.total_helix_f_beta_um == Some(17.0));
    }

    #[test]
    fn validity() {
        assert!(single_pitch_fpt_um(13, 3.0, 60.0).is_err());
        assert!(single_pitch_fpt_um(5, 0.3, 60.0).is_err());
        // The aviation wheels are 3 mm wide: below the table's 4 mm, so Fβ is dropped, noted.
        let t = ToleranceSet::new(Edition::Y1995, 5, 1.5, 24.0, 3.0, 25.0).unwrap();
        assert_eq!(t.total_helix_f_beta_um, None);
        assert!(t.notes.iter().any(|n| n.contains("Fβ")));
        // Grade 5, m 1.5 (→ 1.0), d 19.5 (→ 10): fpt = 0.3(1 + 1.264911) + 4 = 4.679 → 4.7.
        close(single_pitch_fpt_um(5, 1.5, 19.5).unwrap(), 4.7);
    }

    /// The rated pair's pinion (aviation No. 3: m 1.5 mm, z 20, d 30 mm, b 3 mm), class 5:
    /// fpT = 0.03 + 0.6 + 5 = 5.63, FpT = 0.06 + 0.55·√30 + 1.05 + 12 = 16.122, fHαT = 0.6 +
    /// 0.03 + 4 = 4.63, ffαT = 0.825 + 5 = 5.825, FαT = √(4.63² + 5.825²) = 7.441, FrT =
    /// 0.9·16.122 = 14.510 µm; rounded (clause 5.2.3) 5.5, 16, 4.6, 6.0, 7.5, 15. The 1995
    /// edition's: 5.0, 14, 3.3.
    #[test]
    fn the_2013_formulas_on_the_rated_pinion() {
        let near = |a: f64, b: f64| assert!((a - b).abs() < 5e-4, "{a} vs {b}");
        near(y2013::fpt_um(5, 1.5, 30.0).unwrap(), 5.63);
        near(y2013::fp_um(5, 1.5, 30.0).unwrap(), 16.122);
        near(y2013::fh_alpha_um(5, 1.5, 30.0).unwrap(), 4.63);
        near(y2013::ff_alpha_um(5, 1.5, 30.0).unwrap(), 5.825);
        near(y2013::f_alpha_um(5, 1.5, 30.0).unwrap(), 7.441);
        near(y2013::fr_um(5, 1.5, 30.0).unwrap(), 14.510);
        // Class 6: one step of √2; the helix at b = 20 mm: 0.05·√30 + 0.35·√20 + 4 = 5.839,
        // 0.07·√30 + 0.45·√20 + 4 = 6.396, FβT = 8.660.
        near(
            y2013::fpt_um(6, 1.5, 30.0).unwrap(),
            5.63 * std::f64::consts::SQRT_2,
        );
        near(y2013::f_beta_um(5, 1.5, 30.0, 20.0).unwrap(), 8.6604);
        let t = ToleranceSet::new(Edition::Y2013, 5, 1.5, 30.0, 3.0, 25.0).unwrap();
        close(t.single_pitch_fpt_um, 5.5);
        close(t.total_cumulative_pitch_fp_um, 16.0);
        close(t.profile_slope_fh_alpha_um, 4.6);
        close(t.profile_form_ff_alpha_um, 6.0);
        close(t.total_profile_f_alpha_um, 7.5);
        close(t.runout_fr_um, 15.0);
        // b = 3 mm is below the edition's 4 mm: Fβ dropped, noted.
        assert_eq!(t.total_helix_f_beta_um, None);
        assert!(t.notes.iter().any(|n| n.contains("Fβ")), "{:?}", t.notes);
        let old = ToleranceSet::new(Edition::Y1995, 5, 1.5, 30.0, 3.0, 25.0).unwrap();
        close(old.single_pitch_fpt_um, 5.0);
        close(old.total_cumulative_pitch_fp_um, 14.0);
        close(old.profile_slope_fh_alpha_um, 3.3);
        // Out of the edition: class 12, a module of 0.4 mm; an edition by its year.
        let e = y2013::fpt_um(12, 1.5, 30.0).unwrap_err().to_string();
        assert!(e.contains("12") && e.contains("[1, 11]"), "{e}");
        assert!(y2013::fp_um(5, 0.4, 30.0).is_err());
        assert_eq!(Edition::of_year(1995), Ok(Edition::Y1995));
        let e = Edition::of_year(2008).unwrap_err();
        assert!(e.contains("2008") && e.contains("2013, 1995"), "{e}");
    }
}
