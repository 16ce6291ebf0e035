//! One call that rates a gear pair at one operating point: geometry, ISO 1328 tolerances,
//! ISO 6336-1 stiffness and Kv by Methods B and C, and AGMA 2001 Kv. Feeds `gearkv rate`.
//!
//! ```
//! use gear_engineering::geometry::{FaceWidth, GearPair};
//! use gear_engineering::iso6336::Material;
//! use gear_engineering::rating::{rate, Load, OperatingPoint};
//! let pair = GearPair::new(20, 40, 3.0, 20.0, FaceWidth::Same(30.0)).unwrap();
//! let op = OperatingPoint::new(
//!     3000.0,
//!     Load::PinionTorqueNm(150.0),
//!     Material::CaseHardenedOrNitrided { sigma_hlim_n_per_mm2: 1500.0 },
//!     6,
//! );
//! let report = rate(&pair, &op).unwrap();
//! assert!(report.summary.kv_method_b.unwrap() > 1.0);
//! ```
//!
//! Assumptions: steel, solid blanks (CR = 1, rim ratio q = 0), one material kind for both
//! gears, fpb and ffα the larger of pinion and wheel, Av = ISO grade unless given. A failed
//! method does not fail the report: its [`Outcome`] says why. Only an invalid pair or
//! operating point is an error.

use crate::agma2001::{self, Agma};
use crate::error::{check_positive, check_range, Error, Result};
use crate::geometry::{GearPair, Geometry};
use crate::iso1328::{Edition, ToleranceSet};
use crate::iso6336::method_b::{self, MethodB, MethodBInput, SpeedRange};
use crate::iso6336::method_c::{self, MethodC};
use crate::iso6336::stiffness::{self, SingleStiffness};
use crate::iso6336::{Material, STEEL_DENSITY_KG_PER_MM3};
use serde::{Deserialize, Serialize};

/// Transmitted load at the operating point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Load {
    /// Nominal pinion torque T1, N·m (Ft = 2000·T1/d1).
    PinionTorqueNm(f64),
    /// Nominal transverse tangential force Ft at the reference circle, N.
    TangentialForceN(f64),
}

/// A stiffness to use instead of ISO 6336-1's c′ (e.g. from the potential-energy method).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum GivenStiffness {
    /// Single stiffness c′, N/(mm·µm); cγα = c′(0.75εα + 0.25).
    SingleNPerMmUm(f64),
    /// Mesh stiffness cγα, N/(mm·µm); c′ = cγα/(0.75εα + 0.25).
    MeshNPerMmUm(f64),
}

fn one() -> f64 {
    1.0
}
fn steel() -> f64 {
    STEEL_DENSITY_KG_PER_MM3
}

/// Operating point and manufacturing data.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OperatingPoint {
    /// Pinion speed n1, min⁻¹.
    pub pinion_speed_rpm: f64,
    /// Nominal load.
    pub load: Load,
    /// Application factor KA (1…10; default 1).
    #[serde(default = "one")]
    pub application_factor_ka: f64,
    /// Material / heat treatment for running-in and Cay.
    pub material: Material,
    /// ISO 1328-1:1995 accuracy grade of both gears.
    pub iso1328_grade: u8,
    /// AGMA transmission accuracy number Av; default: the ISO grade.
    #[serde(default)]
    pub agma_accuracy_av: Option<f64>,
    /// Tip relief Ca, µm; `None` uses Cay from running-in.
    #[serde(default)]
    pub tip_relief_um: Option<f64>,
    /// Stiffness to use instead of ISO 6336-1's.
    #[serde(default)]
    pub given_stiffness: Option<GivenStiffness>,
    /// Density of both gears, kg/mm³ (default steel, 7.83e-6).
    #[serde(default = "steel")]
    pub density_kg_per_mm3: f64,
}

impl OperatingPoint {
    /// Operating point with KA = 1, no tip relief, ISO stiffness, steel density, Av = grade.
    pub fn new(pinion_speed_rpm: f64, load: Load, material: Material, iso1328_grade: u8) -> Self {
        OperatingPoint {
            pinion_speed_rpm,
            load,
            application_factor_ka: 1.0,
            material,
            iso1328_grade,
            agma_accuracy_av: None,
            tip_relief_um: None,
            given_stiffness: None,
            density_kg_per_mm3: STEEL_DENSITY_KG_PER_MM3,
        }
    }
}

/// A method's result, or why it does not apply.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "status", rename_all = "snake_case")]
pub enum Outcome<T> {
    /// Inputs within the method's validity.
    Valid {
        /// The result.
        result: T,
    },
    /// The method does not apply; the reason names the value and limit.
    NotValid {
        /// Why.
        reason: String,
    },
}

impl<T> Outcome<T> {
    fn from_result(r: Result<T>) -> Self {
        match r {
            Ok(result) => Outcome::Valid { result },
            Err(e) => Outcome::NotValid {
                reason: e.to_string(),
            },
        }
    }
    /// The result if valid.
    pub fn valid(&self) -> Option<&T> {
        match self {
            Outcome::Valid { result } => Some(result),
            Outcome::NotValid { .. } => None,
        }
    }
}

/// Stiffness used for Method B.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct StiffnessUsed {
    /// ISO 6336-1 c′ with its factors (`None` when a stiffness was given).
    pub iso6336: Option<SingleStiffness>,
    /// c′ used, N/(mm·µm).
    pub single_n_per_mm_um: f64,
    /// cγα used, N/(mm·µm).
    pub mesh_gamma_alpha_n_per_mm_um: f64,
    /// cγβ = 0.85 cγα, N/(mm·µm).
    pub mesh_gamma_beta_n_per_mm_um: f64,
    /// True if from [`OperatingPoint::given_stiffness`].
    pub given: bool,
}

/// The headline numbers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Summary {
    /// Kv by ISO 6336-1 Method B.
    pub kv_method_b: Option<f64>,
    /// Range N falls in for Method B.
    pub method_b_range: Option<SpeedRange>,
    /// Resonance ratio N.
    pub resonance_ratio: Option<f64>,
    /// Kv by Method C (None if not valid).
    pub kv_method_c: Option<f64>,
    /// Kv by AGMA 2001 (None if not valid).
    pub kv_agma: Option<f64>,
}

/// Everything computed for one pair and operating point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RatingReport {
    /// The pair.
    pub pair: GearPair,
    /// The operating point.
    pub operating_point: OperatingPoint,
    /// Geometry including εα, εβ, εγ.
    pub geometry: Geometry,
    /// v = π d1 n1 / 60000, m/s.
    pub pitch_line_velocity_m_per_s: f64,
    /// Ft, N.
    pub tangential_force_n: f64,
    /// KA·Ft/b with b the effective face width, N/mm.
    pub line_load_n_per_mm: f64,
    /// ISO 1328-1:1995 tolerances of [pinion, wheel].
    pub tolerances: Outcome<[ToleranceSet; 2]>,
    /// c′, cγα, cγβ.
    pub stiffness: Outcome<StiffnessUsed>,
    /// ISO 6336-1 Method B (nE1, N, range, Bp, Bf, Bk, Kv …).
    pub method_b: Outcome<MethodB>,
    /// ISO 6336-1 Method C / DIN 3990-11.
    pub method_c: Outcome<MethodC>,
    /// AGMA 2001-D04.
    pub agma: Outcome<Agma>,
    /// Headline numbers.
    pub summary: Summary,
}

fn stiffness_used(
    pair: &GearPair,
    geo: &Geometry,
    op: &OperatingPoint,
    w: f64,
) -> Result<StiffnessUsed> {
    let ea = geo.contact_ratio_transverse;
    let (iso, c, cg) = match op.given_stiffness {
        None => {
            let s = stiffness::single_stiffness(pair, geo, w)?;
            let cg = stiffness::mesh_stiffness_gamma_alpha(s.c_prime_n_per_mm_um, ea)?;
            (Some(s), s.c_prime_n_per_mm_um, cg)
        }
        Some(GivenStiffness::SingleNPerMmUm(c)) => {
            (None, c, stiffness::mesh_stiffness_gamma_alpha(c, ea)?)
        }
        Some(GivenStiffness::MeshNPerMmUm(cg)) => {
            let c = check_positive("given cγα (N/(mm·µm))", cg)? / (0.75 * ea + 0.25);
            // Same validity as the forward relation.
            stiffness::mesh_stiffness_gamma_alpha(c, ea)?;
            (None, c, cg)
        }
    };
    Ok(StiffnessUsed {
        iso6336: iso,
        single_n_per_mm_um: c,
        mesh_gamma_alpha_n_per_mm_um: cg,
        mesh_gamma_beta_n_per_mm_um: stiffness::mesh_stiffness_gamma_beta(cg),
        given: iso.is_none(),
    })
}

/// Rates `pair` at `op`. Errors only if the pair or the operating point itself is invalid
/// (non-positive speed or load, KA outside 1…10, bad density); each method's own validity is
/// reported in its [`Outcome`].
pub fn rate(pair: &GearPair, op: &OperatingPoint) -> Result<RatingReport> {
    pair.validate()?;
    let geo = pair.geometry()?;
    let n1 = check_positive("pinion_speed_rpm", op.pinion_speed_rpm)?;
    let ka = check_range("application_factor_ka", op.application_factor_ka, 1.0, 10.0)?;
    check_range("density_kg_per_mm3", op.density_kg_per_mm3, 1e-6, 2e-5)?;
    let d1 = geo.pinion.reference_diameter_mm;
    let ft = match op.load {
        Load::PinionTorqueNm(t) => 2000.0 * check_positive("pinion torque (N·m)", t)? / d1,
        Load::TangentialForceN(f) => check_positive("tangential force (N)", f)?,
    };
    let b = geo.effective_face_width_mm;
    let w = ka * ft / b;
    let v = geo.pitch_line_velocity_m_per_s(n1);
    let at = geo.transverse_pressure_angle_deg;
    let grade = op.iso1328_grade;

    let tol = (|| -> Result<[ToleranceSet; 2]> {
        let [b1, b2] = pair.face_width_mm.widths_mm();
        Ok([
            // Method B of ISO 6336-1:2006 takes fpb and ffα from its normative reference,
            // ISO 1328-1:1995, whatever edition a case's tolerance model uses.
            ToleranceSet::new(Edition::Y1995, grade, pair.module_mm, d1, b1, at)?,
            ToleranceSet::new(
                Edition::Y1995,
                grade,
                pair.module_mm,
                geo.wheel.reference_diameter_mm,
                b2,
                at,
            )?,
        ])
    })();
    let stiff = stiffness_used(pair, &geo, op, w);

    let mb = match (&tol, &stiff) {
        (Ok(t), Ok(s)) => {
            let m_red = method_b::reduced_mass(
                geo.pinion.mean_diameter_mm,
                geo.pinion.base_diameter_mm,
                geo.gear_ratio,
                [op.density_kg_per_mm3; 2],
                [0.0; 2],
            );
            m_red.and_then(|m| {
                method_b::kv(&MethodBInput {
                    z1: pair.z1,
                    pinion_speed_rpm: n1,
                    pitch_line_velocity_m_per_s: v,
                    reduced_mass_kg_per_mm: m,
                    single_stiffness_n_per_mm_um: s.single_n_per_mm_um,
                    mesh_stiffness_n_per_mm_um: s.mesh_gamma_alpha_n_per_mm_um,
                    line_load_n_per_mm: w,
                    total_contact_ratio: geo.contact_ratio_total,
                    fpb_um: t[0].base_pitch_fpb_um.max(t[1].base_pitch_fpb_um),
                    ffa_um: t[0]
                        .profile_form_ff_alpha_um
                        .max(t[1].profile_form_ff_alpha_um),
                    material: op.material,
                    tip_relief_um: op.tip_relief_um,
                })
            })
        }
        (Err(e), _) | (_, Err(e)) => Err(Error::NotValid {
            formula: "ISO 6336-1 Method B",
            reason: format!("needs tolerances and stiffness: {e}"),
        }),
    };
    let mc = method_c::kv(
        grade,
        pair.z1,
        v,
        geo.gear_ratio,
        w,
        geo.contact_ratio_overlap,
    );
    let ag = agma2001::kv(op.agma_accuracy_av.unwrap_or(grade as f64), v);

    let summary = Summary {
        kv_method_b: mb.as_ref().ok().map(|r| r.kv),
        method_b_range: mb.as_ref().ok().map(|r| r.range),
        resonance_ratio: mb.as_ref().ok().map(|r| r.resonance_ratio),
        kv_method_c: mc.as_ref().ok().map(|r| r.kv),
        kv_agma: ag.as_ref().ok().map(|r| r.kv),
    };
    Ok(RatingReport {
        pair: pair.clone(),
        operating_point: op.clone(),
        geometry: geo,
        pitch_line_velocity_m_per_s: v,
        tangential_force_n: ft,
        line_load_n_per_mm: w,
        tolerances: Outcome::from_result(tol),
        stiffness: Outcome::from_result(stiff),
        method_b: Outcome::from_result(mb),
        method_c: Outcome::from_result(mc),
        agma: Outcome::from_result(ag),
        summary,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::FaceWidth;
    use crate::test_support::close;

    const CASE: Material = Material::CaseHardenedOrNitrided {
        sigma_hlim_n_per_mm2: 1500.0,
    };

    /// The spur pair of the module tests at 12000 min⁻¹ and 200 N/mm (Ft = 6000 N on b = 30,
    /// i.e. T1 = 6000·60/2000 = 180 N·m), grade 6: the report must agree with the hand values
    /// of the Method B / C tests.
    #[test]
    fn spur_report_matches_the_hand_values() {
        let pair = GearPair::new(20, 40, 3.0, 20.0, FaceWidth::Same(30.0)).unwrap();
        let op = OperatingPoint::new(12_000.0, Load::PinionTorqueNm(180.0), CASE, 6);
        let r = rate(&pair, &op).unwrap();
        close(r.tangential_force_n, 6000.0, 1e-9);
        close(r.line_load_n_per_mm, 200.0, 1e-9);
        // v = π·60·12000/60000 = 37.699112 m/s
        close(r.pitch_line_velocity_m_per_s, 37.699112, 1e-6);
        let s = r.stiffness.valid().unwrap();
        close(s.single_n_per_mm_um, 12.692575, 1e-6);
        close(s.mesh_gamma_alpha_n_per_mm_um, 18.739184, 1e-5);
        let b = r.method_b.valid().unwrap();
        close(b.kv, 1.295148, 1e-5);
        assert_eq!(r.summary.method_b_range, Some(SpeedRange::Subcritical));
        // Method C: parameter = 20·37.699112/100·0.894427 = 6.743822 < 10;
        // Kv = 1 + (14.9/200 + 0.0193)·6.743822 = 1.632570
        close(r.summary.kv_method_c.unwrap(), 1.632570, 1e-6);
        // AGMA Av 6: vt,max = 50 m/s; Kv = ((92 + √7539.822)/92)^0.25 = (178.832151/92)^0.25 = 1.180768
        close(r.summary.kv_agma.unwrap(), 1.180768, 1e-6);
    }

    #[test]
    fn invalid_methods_are_reported_not_failed() {
        // Aviation pair No.3 at 54,600 min⁻¹ and grade 5 (Av 5): AGMA has no formula for Av 5,
        // and Method C's parameter is 20·85.77/100·√(1.69/2.69) = 13.6 m/s, beyond 10 m/s.
        let pair = GearPair::new(20, 26, 1.5, 25.0, FaceWidth::PerGear([4.0, 3.0])).unwrap();
        let op = OperatingPoint::new(54_600.0, Load::TangentialForceN(60.0), CASE, 5);
        let r = rate(&pair, &op).unwrap();
        assert!(matches!(r.agma, Outcome::NotValid { ref reason } if reason.contains("Av")));
        assert!(
            matches!(r.method_c, Outcome::NotValid { ref reason } if reason.contains("10 m/s"))
        );
        assert!(r.summary.kv_method_b.is_some());
        // 60 N / 3 mm = 20 N/mm < 100: the low-load factor (0.2)^0.25 = 0.668740 is applied.
        let s = r.stiffness.valid().unwrap().iso6336.unwrap();
        close(s.low_load_factor, 0.668740, 1e-6);
        // Fβ is missing for the 3 mm wheel and noted.
        let t = r.tolerances.valid().unwrap();
        assert!(t[1].total_helix_f_beta_um.is_none());
    }

    #[test]
    fn given_stiffness_and_bad_operating_points() {
        let pair = GearPair::new(13, 16, 1.5, 25.0, FaceWidth::PerGear([4.0, 3.0])).unwrap();
        let mut op = OperatingPoint::new(14_788.0, Load::TangentialForceN(67.0), CASE, 5);
        op.given_stiffness = Some(GivenStiffness::MeshNPerMmUm(8.24));
        let r = rate(&pair, &op).unwrap();
        let s = r.stiffness.valid().unwrap();
        assert!(s.given && s.iso6336.is_none());
        // c′ = 8.24/(0.75·1.350731 + 0.25) = 8.24/1.263048 = 6.523901
        close(s.single_n_per_mm_um, 6.523901, 1e-5);
        op.application_factor_ka = 0.5;
        assert!(rate(&pair, &op).is_err());
        op.application_factor_ka = 1.0;
        op.pinion_speed_rpm = 0.0;
        assert!(rate(&pair, &op).is_err());
    }
}
