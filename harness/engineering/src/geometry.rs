//! Involute spur and helical gear geometry (ISO 21771 conventions; formulas as in
//! `gear-standards.md` §Geometry). External gears only. Lengths in mm, angles in degrees in the
//! public fields (radians only inside).
//!
//! Assumptions: tip diameters are not shortened for profile shift (no tip-shortening k·mn),
//! and the active profile is assumed to start at the base circle (interference is rejected,
//! root-form diameters are not checked).

use crate::error::{check_range, Error, Result};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Involute function inv α = tan α − α (α in rad).
pub fn involute(alpha_rad: f64) -> f64 {
    alpha_rad.tan() - alpha_rad
}

/// Inverse of [`involute`] by Newton's method, for 0 < inv ≤ inv(80°).
pub fn inverse_involute(inv: f64) -> Result<f64> {
    check_range(
        "involute function value",
        inv,
        1e-12,
        involute(80f64.to_radians()),
    )?;
    // inv α ≈ α³/3 for small α gives the start; Newton converges monotonically from below.
    let mut a = (3.0 * inv).cbrt().min(1.3);
    for _ in 0..60 {
        let t = a.tan();
        let step = (t - a - inv) / (t * t);
        a -= step;
        if step.abs() < 1e-15 {
            break;
        }
    }
    Ok(a)
}

/// Face widths: one for both gears, or pinion/wheel separately (the aviation pairs have 4/3 mm).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(
    untagged,
    expecting = "a face width in mm: one number for both gears, or [pinion, wheel]"
)]
pub enum FaceWidth {
    /// Same width b (mm) on both gears.
    Same(f64),
    /// [pinion, wheel] widths in mm.
    PerGear([f64; 2]),
}

impl FaceWidth {
    /// [pinion, wheel] widths in mm.
    pub fn widths_mm(self) -> [f64; 2] {
        match self {
            FaceWidth::Same(b) => [b, b],
            FaceWidth::PerGear(w) => w,
        }
    }
    /// Width in mesh, mm: the smaller of the two (the overhang of the wider gear carries no load).
    pub fn effective_mm(self) -> f64 {
        let [b1, b2] = self.widths_mm();
        b1.min(b2)
    }
}

fn default_addendum() -> f64 {
    1.0
}
fn default_dedendum() -> f64 {
    1.25
}

/// Deserialisation mirror of [`GearPair`]; converting it runs the validation.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct GearPairSpec {
    z1: u32,
    z2: u32,
    module_mm: f64,
    pressure_angle_deg: f64,
    face_width_mm: FaceWidth,
    #[serde(default)]
    helix_angle_deg: f64,
    #[serde(default)]
    profile_shift: [f64; 2],
    #[serde(default = "default_addendum")]
    addendum_coeff: f64,
    #[serde(default = "default_dedendum")]
    dedendum_coeff: f64,
}

impl TryFrom<GearPairSpec> for GearPair {
    type Error = Error;
    fn try_from(s: GearPairSpec) -> Result<Self> {
        let p = GearPair {
            z1: s.z1,
            z2: s.z2,
            module_mm: s.module_mm,
            pressure_angle_deg: s.pressure_angle_deg,
            face_width_mm: s.face_width_mm,
            helix_angle_deg: s.helix_angle_deg,
            profile_shift: s.profile_shift,
            addendum_coeff: s.addendum_coeff,
            dedendum_coeff: s.dedendum_coeff,
        };
        p.validate()?;
        Ok(p)
    }
}

/// An external spur or helical gear pair, pinion (1) driving wheel (2), on a standard basic
/// rack described by `addendum_coeff` (ha*), `dedendum_coeff` (hf* = hfP/mn) and the normal
/// `pressure_angle_deg` (αn = αPn). Deserialising validates (TOML/JSON fields as named here;
/// `face_width_mm` is a number or `[pinion, wheel]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "GearPairSpec")]
pub struct GearPair {
    /// Pinion teeth z1 (the smaller gear; z1 ≤ z2).
    pub z1: u32,
    /// Wheel teeth z2.
    pub z2: u32,
    /// Normal module mn, mm.
    pub module_mm: f64,
    /// Normal pressure angle αn of the basic rack, degrees.
    pub pressure_angle_deg: f64,
    /// Face widths, mm.
    pub face_width_mm: FaceWidth,
    /// Helix angle β at the reference circle, degrees (0 = spur; hand is not modelled).
    pub helix_angle_deg: f64,
    /// Profile shift coefficients [x1, x2].
    pub profile_shift: [f64; 2],
    /// Addendum coefficient ha* (tip = d + 2mn(ha* + x)).
    pub addendum_coeff: f64,
    /// Dedendum coefficient hf* (root = d − 2mn(hf* − x)); also the basic-rack hfP/mn for CB.
    pub dedendum_coeff: f64,
}

impl GearPair {
    /// A standard spur pair (β = 0, x = 0, ha* = 1, hf* = 1.25), validated.
    pub fn new(
        z1: u32,
        z2: u32,
        module_mm: f64,
        pressure_angle_deg: f64,
        face_width_mm: FaceWidth,
    ) -> Result<Self> {
        let p = GearPair {
            z1,
            z2,
            module_mm,
            pressure_angle_deg,
            face_width_mm,
            helix_angle_deg: 0.0,
            profile_shift: [0.0, 0.0],
            addendum_coeff: default_addendum(),
            dedendum_coeff: default_dedendum(),
        };
        p.validate()?;
        Ok(p)
    }

    /// Same pair with helix angle β (degrees), validated.
    pub fn with_helix_angle_deg(mut self, beta_deg: f64) -> Result<Self> {
        self.helix_angle_deg = beta_deg;
        self.validate()?;
        Ok(self)
    }

    /// Same pair with profile shift coefficients x1, x2, validated.
    pub fn with_profile_shift(mut self, x1: f64, x2: f64) -> Result<Self> {
        self.profile_shift = [x1, x2];
        self.validate()?;
        Ok(self)
    }

    /// Same pair with basic-rack addendum ha* and dedendum hf* coefficients, validated.
    pub fn with_rack(mut self, addendum_coeff: f64, dedendum_coeff: f64) -> Result<Self> {
        self.addendum_coeff = addendum_coeff;
        self.dedendum_coeff = dedendum_coeff;
        self.validate()?;
        Ok(self)
    }

    /// Base helix angle βb, rad: tan βb = tan β·cos αt with tan αt = tan αn / cos β (ISO 21771);
    /// 0 for a spur pair. The same angle [`Geometry::base_helix_angle_deg`] gives, without
    /// computing the rest of the geometry. The mesh force normal to the teeth has the transverse
    /// component F (along the transverse line of action) and the axial component F·tan βb.
    pub fn base_helix_angle_rad(&self) -> f64 {
        let beta = self.helix_angle_deg.to_radians();
        let alpha_t = (self.pressure_angle_deg.to_radians().tan() / beta.cos()).atan();
        (beta.tan() * alpha_t.cos()).atan()
    }

    /// Checks every field against the range this crate supports and that the pair can mesh
    /// (see [`GearPair::geometry`]). Ranges are the crate's, chosen to cover ISO 6336's scope.
    pub fn validate(&self) -> Result<()> {
        check_range("z1 (pinion teeth)", self.z1 as f64, 6.0, 1000.0)?;
        check_range("z2 (wheel teeth)", self.z2 as f64, self.z1 as f64, 10000.0)?;
        check_range("module_mm", self.module_mm, 0.1, 100.0)?;
        check_range("pressure_angle_deg", self.pressure_angle_deg, 10.0, 35.0)?;
        // ISO 6336-1 covers β up to 45°; hand is irrelevant to the formulas here.
        check_range("helix_angle_deg", self.helix_angle_deg, 0.0, 45.0)?;
        for b in self.face_width_mm.widths_mm() {
            check_range("face_width_mm", b, 0.1, 5000.0)?;
        }
        for x in self.profile_shift {
            check_range("profile_shift", x, -1.0, 2.0)?;
        }
        check_range("addendum_coeff", self.addendum_coeff, 0.5, 1.5)?;
        // Root clearance c* = hf* − ha* must be ≥ 0.
        check_range(
            "dedendum_coeff",
            self.dedendum_coeff,
            self.addendum_coeff,
            2.0,
        )?;
        self.geometry().map(|_| ())
    }

    /// Computes the pair's geometry; errors if the teeth are pointed, the involutes interfere or
    /// εα ≤ 1.
    pub fn geometry(&self) -> Result<Geometry> {
        let mn = self.module_mm;
        let an = self.pressure_angle_deg.to_radians();
        let beta = self.helix_angle_deg.to_radians();
        let cb = beta.cos();
        let at = (an.tan() / cb).atan();
        let z = [self.z1 as f64, self.z2 as f64];
        let x = self.profile_shift;
        let b = self.face_width_mm.effective_mm();

        // inv αwt = inv αt + 2 tan αn (x1 + x2)/(z1 + z2).
        let inv_awt = involute(at) + 2.0 * an.tan() * (x[0] + x[1]) / (z[0] + z[1]);
        let awt = inverse_involute(inv_awt).map_err(|_| {
            Error::Geometry(format!(
                "x1 + x2 = {} gives no working pressure angle",
                x[0] + x[1]
            ))
        })?;
        let a = (z[0] + z[1]) * mn / (2.0 * cb);
        let aw = a * at.cos() / awt.cos();
        let beta_b = self.base_helix_angle_rad();

        let mut gears = [GearGeometry::default(); 2];
        for i in 0..2 {
            let d = z[i] * mn / cb;
            let db = d * at.cos();
            let da = d + 2.0 * mn * (self.addendum_coeff + x[i]);
            let df = d - 2.0 * mn * (self.dedendum_coeff - x[i]);
            // Transverse tooth thickness at the tip: sat = da (st/d + inv αt − inv αat).
            let st = mn * (PI / 2.0 + 2.0 * x[i] * an.tan()) / cb;
            let aat = (db / da).acos();
            let sat = da * (st / d + involute(at) - involute(aat));
            if sat <= 0.0 {
                return Err(Error::Geometry(format!(
                    "gear {} has a pointed tip (transverse tip thickness {sat:.3} mm)",
                    i + 1
                )));
            }
            if df <= 0.0 {
                return Err(Error::Geometry(format!(
                    "gear {} root diameter {df:.3} mm ≤ 0",
                    i + 1
                )));
            }
            gears[i] = GearGeometry {
                reference_diameter_mm: d,
                base_diameter_mm: db,
                tip_diameter_mm: da,
                root_diameter_mm: df,
                mean_diameter_mm: (da + df) / 2.0,
                tip_thickness_transverse_mm: sat,
                virtual_teeth: z[i] / (beta_b.cos().powi(2) * cb),
            };
        }

        let g1 = (gears[0].tip_diameter_mm.powi(2) - gears[0].base_diameter_mm.powi(2)).sqrt();
        let g2 = (gears[1].tip_diameter_mm.powi(2) - gears[1].base_diameter_mm.powi(2)).sqrt();
        let line = 2.0 * aw * awt.sin(); // 2 × length T1T2 of the line of action, mm
                                         // The contact path must stay between the base-circle tangent points T1 and T2.
        for (i, g) in [g2, g1].into_iter().enumerate() {
            if g > line {
                return Err(Error::Geometry(format!(
                    "gear {} tip reaches inside gear {}'s base circle (involute interference)",
                    2 - i,
                    i + 1
                )));
            }
        }
        let pbt = PI * mn * at.cos() / cb;
        let eps_a = (g1 + g2 - line) / (2.0 * pbt);
        if eps_a <= 1.0 {
            return Err(Error::Geometry(format!(
                "transverse contact ratio εα = {eps_a:.4} ≤ 1"
            )));
        }
        let eps_b = b * beta.sin() / (PI * mn);
        Ok(Geometry {
            gear_ratio: z[1] / z[0],
            transverse_pressure_angle_deg: at.to_degrees(),
            working_pressure_angle_deg: awt.to_degrees(),
            base_helix_angle_deg: beta_b.to_degrees(),
            reference_centre_distance_mm: a,
            working_centre_distance_mm: aw,
            transverse_base_pitch_mm: pbt,
            effective_face_width_mm: b,
            contact_ratio_transverse: eps_a,
            contact_ratio_overlap: eps_b,
            contact_ratio_total: eps_a + eps_b,
            pinion: gears[0],
            wheel: gears[1],
        })
    }
}

/// One gear's diameters (mm) and virtual tooth number.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct GearGeometry {
    /// d = z·mn / cos β.
    pub reference_diameter_mm: f64,
    /// db = d·cos αt.
    pub base_diameter_mm: f64,
    /// da = d + 2mn(ha* + x).
    pub tip_diameter_mm: f64,
    /// df = d − 2mn(hf* − x).
    pub root_diameter_mm: f64,
    /// dm = (da + df)/2, the diameter ISO 6336-1 uses for the reduced mass.
    pub mean_diameter_mm: f64,
    /// Transverse tooth thickness at the tip circle.
    pub tip_thickness_transverse_mm: f64,
    /// zn = z / (cos²βb · cos β).
    pub virtual_teeth: f64,
}

/// A gear blank as a solid cylinder of diameter `diameter_mm`, width `width_mm` and density
/// `density_kg_per_m3`: what GearMesh takes for a gear's body where none is given (the mean
/// diameter and the face width of the gear, its material's density).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SolidBlank {
    /// m = ρ π r² b, kg.
    pub mass_kg: f64,
    /// J = ½ ρ π r⁴ b, kg·m².
    pub polar_inertia_kg_m2: f64,
}

impl SolidBlank {
    pub fn new(diameter_mm: f64, width_mm: f64, density_kg_per_m3: f64) -> Self {
        let r = diameter_mm * 0.5e-3;
        Self {
            mass_kg: density_kg_per_m3 * PI * r * r * width_mm * 1e-3,
            polar_inertia_kg_m2: 0.5 * density_kg_per_m3 * PI * r.powi(4) * width_mm * 1e-3,
        }
    }
}

/// Geometry of a meshing pair.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Geometry {
    /// u = z2/z1.
    pub gear_ratio: f64,
    /// αt, tan αt = tan αn / cos β.
    pub transverse_pressure_angle_deg: f64,
    /// αwt from inv αwt = inv αt + 2 tan αn (x1+x2)/(z1+z2).
    pub working_pressure_angle_deg: f64,
    /// βb, tan βb = tan β cos αt.
    pub base_helix_angle_deg: f64,
    /// a = (z1+z2) mn / (2 cos β).
    pub reference_centre_distance_mm: f64,
    /// aw = a cos αt / cos αwt.
    pub working_centre_distance_mm: f64,
    /// pbt = π mn cos αt / cos β.
    pub transverse_base_pitch_mm: f64,
    /// Smaller of the two face widths.
    pub effective_face_width_mm: f64,
    /// εα.
    pub contact_ratio_transverse: f64,
    /// εβ = b sin β / (π mn).
    pub contact_ratio_overlap: f64,
    /// εγ = εα + εβ.
    pub contact_ratio_total: f64,
    /// Pinion (gear 1).
    pub pinion: GearGeometry,
    /// Wheel (gear 2).
    pub wheel: GearGeometry,
}

impl Geometry {
    /// Pitch-line velocity v = π d1 n1 / 60000, m/s, for pinion speed n1 in min⁻¹.
    pub fn pitch_line_velocity_m_per_s(&self, pinion_speed_rpm: f64) -> f64 {
        PI * self.pinion.reference_diameter_mm * pinion_speed_rpm / 60_000.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::close;

    /// Spur 20/40, m 3, 20°, b 30, x = 0; hand arithmetic in the comments.
    #[test]
    fn spur_worked_example() {
        let g = GearPair::new(20, 40, 3.0, 20.0, FaceWidth::Same(30.0))
            .unwrap()
            .geometry()
            .unwrap();
        // d = z·m: 60, 120. db = d·cos 20° (0.9396926208): 56.381557, 112.763114.
        close(g.pinion.reference_diameter_mm, 60.0, 1e-12);
        close(g.wheel.reference_diameter_mm, 120.0, 1e-12);
        close(g.pinion.base_diameter_mm, 56.381557, 1e-6);
        close(g.wheel.base_diameter_mm, 112.763114, 1e-6);
        // da = d + 2·3·1 = 66, 126; df = d − 2·3·1.25 = 52.5, 112.5; dm1 = (66 + 52.5)/2.
        close(g.pinion.tip_diameter_mm, 66.0, 1e-12);
        close(g.wheel.root_diameter_mm, 112.5, 1e-12);
        close(g.pinion.mean_diameter_mm, 59.25, 1e-12);
        // x1 + x2 = 0 → αw = α = 20°, aw = a = (20 + 40)·3/2 = 90.
        close(g.working_pressure_angle_deg, 20.0, 1e-9);
        close(g.working_centre_distance_mm, 90.0, 1e-9);
        // √(66² − 56.381557²) = √1177.12 = 34.309182; √(126² − 112.763114²) = 56.218147;
        // 2aw sin αw = 180·0.3420201 = 61.563624; pbt = π·3·0.9396926 = 8.856394;
        // εα = (34.309182 + 56.218147 − 61.563624)/(2·8.856394) = 28.963705/17.712789 = 1.635186.
        close(g.transverse_base_pitch_mm, 8.856394, 1e-6);
        close(g.contact_ratio_transverse, 1.635186, 1e-6);
        close(g.contact_ratio_overlap, 0.0, 1e-15);
        close(g.contact_ratio_total, 1.635186, 1e-6);
        close(g.pinion.virtual_teeth, 20.0, 1e-12);
    }

    /// Helical 19/58, mn 4, αn 20°, β 15°, b 40, x = +0.2/−0.1.
    #[test]
    fn helical_worked_example() {
        let g = GearPair::new(19, 58, 4.0, 20.0, FaceWidth::Same(40.0))
            .unwrap()
            .with_helix_angle_deg(15.0)
            .unwrap()
            .with_profile_shift(0.2, -0.1)
            .unwrap()
            .geometry()
            .unwrap();
        // tan αt = tan 20°/cos 15° = 0.3639702/0.9659258 = 0.3768096 → αt = 20.646896°.
        close(g.transverse_pressure_angle_deg, 20.646896, 1e-6);
        // inv αt = 0.3768096 − 0.3603538 = 0.0164558; + 2·0.3639702·0.1/77 = 0.00094538
        // → inv αwt = 0.0174012 → αwt = 21.020926° (Newton by hand/calculator).
        close(g.working_pressure_angle_deg, 21.020926, 1e-5);
        // a = 77·4/(2·0.9659258) = 159.432532; aw = a cos αt/cos αwt
        //   = 159.432532·0.9357640/0.9334427 = 159.829087.
        close(g.reference_centre_distance_mm, 159.432532, 1e-6);
        close(g.working_centre_distance_mm, 159.829087, 1e-5);
        // d1 = 19·4/0.9659258 = 78.680990; da1 = 78.680990 + 8·(1 + 0.2) = 88.280990;
        // df2 = 240.184074 − 8·(1.25 + 0.1) = 229.384074; db1 = 78.680990·0.9357640 = 73.627407.
        close(g.pinion.reference_diameter_mm, 78.680990, 1e-6);
        close(g.pinion.tip_diameter_mm, 88.280990, 1e-6);
        close(g.wheel.root_diameter_mm, 229.384074, 1e-6);
        close(g.pinion.base_diameter_mm, 73.627407, 1e-6);
        // tan βb = tan 15°·cos αt = 0.2679492·0.9357640 = 0.2507372 → βb = 14.076095°;
        // zn1 = 19/(cos²βb·cos β) = 19/(0.9400292·0.9659258) = 20.906918.
        close(g.base_helix_angle_deg, 14.076095, 1e-6);
        close(g.pinion.virtual_teeth, 20.906918, 1e-5);
        // εα = (48.708706 + 103.358668 − 2·159.829087·sin 21.020926°)/(2·12.174070)
        //    = (152.067374 − 114.665230)/24.348139 = 1.536181.
        close(g.transverse_base_pitch_mm, 12.174070, 1e-6);
        close(g.contact_ratio_transverse, 1.536181, 1e-5);
        // εβ = 40·sin 15°/(π·4) = 40·0.2588190/12.566371 = 0.823847.
        close(g.contact_ratio_overlap, 0.823847, 1e-6);
        close(g.contact_ratio_total, 2.360027, 1e-5);
    }

    #[test]
    fn base_helix_angle_rad_matches_the_geometry() {
        let p = GearPair::new(19, 58, 4.0, 20.0, FaceWidth::Same(40.0))
            .unwrap()
            .with_helix_angle_deg(15.0)
            .unwrap();
        // tan βb = tan 15°·cos αt = 0.2679492·0.9357640 → βb = 14.076095° (worked example above).
        close(p.base_helix_angle_rad().to_degrees(), 14.076095, 1e-6);
        close(
            p.base_helix_angle_rad().to_degrees(),
            p.geometry().unwrap().base_helix_angle_deg,
            1e-12,
        );
        let spur = GearPair::new(20, 40, 3.0, 20.0, FaceWidth::Same(30.0)).unwrap();
        assert_eq!(spur.base_helix_angle_rad(), 0.0);
    }

    #[test]
    fn per_gear_face_width_uses_the_smaller() {
        let p = GearPair::new(13, 16, 1.5, 25.0, FaceWidth::PerGear([4.0, 3.0])).unwrap();
        assert_eq!(p.geometry().unwrap().effective_face_width_mm, 3.0);
    }

    #[test]
    fn involute_round_trip() {
        let a = 0.4;
        close(inverse_involute(involute(a)).unwrap(), a, 1e-13);
        assert!(inverse_involute(-0.1).is_err());
    }

    #[test]
    fn errors_name_value_and_range() {
        let e = GearPair::new(3, 40, 3.0, 20.0, FaceWidth::Same(30.0)).unwrap_err();
        assert!(
            matches!(e, Error::OutOfRange { name, value, .. } if name.starts_with("z1") && value == 3.0)
        );
        assert!(e.to_string().contains("[6, 1000]"), "{e}");
        let e = GearPair::new(20, 40, 3.0, 40.0, FaceWidth::Same(30.0)).unwrap_err();
        assert!(e.to_string().contains("pressure_angle_deg = 40"), "{e}");
        let p = GearPair::new(20, 40, 3.0, 20.0, FaceWidth::Same(30.0)).unwrap();
        assert!(p.clone().with_helix_angle_deg(50.0).is_err());
        assert!(p.clone().with_profile_shift(2.5, 0.0).is_err());
        assert!(p.clone().with_rack(1.0, 0.9).is_err());
        assert!(GearPair::new(20, 40, 3.0, 20.0, FaceWidth::PerGear([30.0, 0.0])).is_err());
        // Large positive shift on a small pinion makes the tip pointed.
        let e = GearPair::new(20, 40, 3.0, 20.0, FaceWidth::Same(30.0))
            .unwrap()
            .with_profile_shift(1.5, 0.0)
            .unwrap_err();
        assert!(
            matches!(e, Error::Geometry(ref s) if s.contains("pointed")),
            "{e}"
        );
    }

    #[test]
    fn interference_and_low_contact_ratio_are_errors() {
        // 7 teeth at 14.5° against a rack-like wheel: the wheel tip cuts below the pinion base.
        let e = GearPair::new(7, 200, 2.0, 14.5, FaceWidth::Same(20.0)).unwrap_err();
        assert!(
            matches!(e, Error::Geometry(ref s) if s.contains("interference")),
            "{e}"
        );
        // Stub teeth (ha* = 0.5) on a 35° rack give εα < 1.
        let e = GearPair::new(20, 20, 2.0, 35.0, FaceWidth::Same(20.0))
            .unwrap()
            .with_rack(0.5, 0.75)
            .unwrap_err();
        assert!(
            matches!(e, Error::Geometry(ref s) if s.contains("εα")),
            "{e}"
        );
    }

    #[test]
    fn deserialisation_validates() {
        let spec = GearPairSpec {
            z1: 20,
            z2: 10,
            module_mm: 3.0,
            pressure_angle_deg: 20.0,
            face_width_mm: FaceWidth::Same(30.0),
            helix_angle_deg: 0.0,
            profile_shift: [0.0; 2],
            addendum_coeff: default_addendum(),
            dedendum_coeff: default_dedendum(),
        };
        let e = GearPair::try_from(spec).unwrap_err();
        assert!(e.to_string().contains("z2"), "{e}");
    }
}
