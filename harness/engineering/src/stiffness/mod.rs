//! Time-varying mesh stiffness of an involute spur gear pair from its geometry, by the
//! potential-energy (Weber–Banaschek type) method, and its Fourier series for GearMesh.fmu.
//! Helical pairs (β > 0) by the thin-slice method on the transverse section: [`helical`]
//! (the public functions below dispatch to it, except [`pair_law_curves`], spur only).
//!
//! # Model
//! * **One tooth pair** ([`single_pair_curve`]): pinion and gear tooth each a non-uniform
//!   cantilever clamped at the root circle — bending, shear (factor 1.2) and axial compression
//!   integrated from the root to the load point (Yang & Lin 1987, Tian 2004; below the base
//!   circle the tooth is continued with its base-circle thickness) — on a fillet foundation
//!   (Sainsot et al. 2004), in series with the Hertzian line contact k_h = π·E·b/(4(1−ν²))
//!   (general materials: π·b·E*/2). The face width b is the effective (common) one,
//!   min(b1, b2), for every term: stiffness is exactly proportional to it.
//! * **Mesh cycle** ([`mesh_stiffness_curve`]): the pinion drives, so a pair enters contact at
//!   A (gear tip on the pinion root) and leaves at E (pinion tip), travelling the path of
//!   contact gα = εα·pb along the line of action. Pairs follow each other one base pitch pb
//!   apart; at mesh phase ψ pair j is at s_j = (ψ/2π + j)·pb from A and in contact while
//!   s_j ≤ gα. The mesh stiffness is the sum over the pairs in contact.
//! * **Phase convention**: ψ = z1·φ1 = 0 when a pair enters contact at A, i.e. at the start of
//!   a double-contact zone (for 1 < εα < 2: double contact for ψ/2π ∈ [0, εα − 1), single
//!   contact for ψ/2π ∈ [εα − 1, 1)). One mesh cycle 2π of ψ is one base pitch along the line
//!   of action.
//! * **Tip relief** ([`TipRelief`]): the relief of a tip is a separation e(s) along the line
//!   of action that the pair must close before it carries load — linear or parabolic, from 0 at
//!   the relief start to `amount_um` at the tip, over `length_mm` of the path of contact (pinion
//!   tip relief acts at the end of the path, gear tip relief at its start). At the nominal
//!   normal force F the mesh deflection δ(ψ) solves F = Σ k_j·max(0, δ − e_j); the pair's
//!   effective stiffness is the secant k_j·max(0, 1 − e_j/δ) and the mesh stiffness is F/δ.
//!   The relief's effect is thus wholly in k(ψ) at that load: do not add it to the TE too.
//!   Without relief the result does not depend on the load.
//! * **Fourier series** ([`mesh_stiffness_series`]): k(ψ) = k_mean + Σ k_cos\[n\]·cos nψ +
//!   k_sin\[n\]·sin nψ, N/m, with the exact projections k_cos\[n\] = (1/π)∫k(ψ)·cos nψ dψ etc.
//!   over one cycle. k(ψ) jumps where a pair enters or leaves contact, so a fit to uniform
//!   samples converges only to first order in their count (2048 samples: ~3·10⁻⁴ of k_mean).
//!   Instead each integral is split where k is not smooth — a pair leaving contact
//!   (x = ψ/2π = εα − j), a relief starting (e(s) is not smooth there: a kink if linear, a jump
//!   of e″ if parabolic), and a
//!   relieved pair's separation closing or opening (δ = e_j, located by regula falsi) — and
//!   integrated by composite Gauss–Legendre quadrature (Davis & Rabinowitz, *Methods of
//!   Numerical Integration*, 1984) on each smooth piece, panels at most one period of the highest
//!   harmonic wide ([`QUADRATURE_ORDER`] nodes each). Without relief this is the single-pair
//!   integral (1/pb)·∫₀^gα k_pair(s)·e^(−i·2πn·s/pb) ds in mesh-phase form. It converges
//!   spectrally: ~270 evaluations for 32 harmonics reach 10⁻¹⁰ of k_mean (tests).
//!   [`mesh_stiffness_fourier`] adds the residual and extremes over [`FOURIER_SAMPLES`]
//!   samples of the cycle, for inspection and plots.
//!
//! # Compared with ISO 6336-1
//! The mean mesh stiffness is expected within about ±25 % of ISO 6336's cγα·b (tests check
//! it). They differ because ISO's c′ is an empirical fit to measured single-pair stiffness of
//! solid steel gears, reduced by CM = 0.8 for the difference between theory and measurement,
//! and cγα = c′·(0.75εα + 0.25) assumes a rectangular single/double-contact wave in which a
//! double-contact zone is 1.75× as stiff; the energy method's single-pair stiffness instead falls
//! towards both ends of the path (tip loads bend the tooth most), has no empirical correction,
//! uses a beam rather than a plane-elastic tooth, and its Hertzian term is load independent.
//! Results (steel, ρf* = 0.38, no relief): aviation pair No. 3 (20/26, m 1.5 mm, 25°, b 3 mm)
//! k_mean = 5.31·10⁷ N/m vs cγα·b = 5.25·10⁷ N/m (ratio 1.01), peak to peak 3.1·10⁷ N/m;
//! 30/70, m 3 mm, 20°, b 50 mm: 9.85·10⁸ vs 10.8·10⁸ N/m (ratio 0.92), peak to peak 5.1·10⁸ N/m.
//! The 32-harmonic series leaves an RMS residual of ~3 % of the mean without relief (Gibbs ripple
//! at the single/double-contact jumps) and ~0.1 % with a relief deeper than the deflection.
//!
//! # Validity
//! Spur (helical: see [`helical`]), external, rack-generated teeth without undercut (rejected, with the smallest tooth
//! number that avoids it) and without interference below the form circle; εα ≥ 1. Sainsot's
//! polynomials were fitted for θf 0.01…0.12 rad and rf/r_bore 1.4…7: a bore outside the latter
//! is rejected, while θf above 0.12 (pinions below about 25 teeth) is extrapolated.
//!
//! # For plotting (`gearkv stiffness`)
//! [`single_pair_curve`] gives one pair along the path of contact with every compliance term;
//! [`mesh_stiffness_curve`] (or [`FourierStiffness::curve`]) gives each pair's share and the
//! total over one mesh cycle; [`StiffnessSeries::eval`] the series.
//!
//! Units: inputs as the crate's convention (mm, µm, N, MPa = N/mm²), outputs SI (m, N/m).

mod corner;
pub mod helical;
mod tooth;

#[cfg(test)]
mod tests;

pub use tooth::{hertz_stiffness_n_per_m, ToothCompliance};

use crate::geometry::GearPair;
use crate::{Error, Result};
use std::f64::consts::PI;
use tooth::{Tooth, ToothInput};

/// What the stiffness model needs of one gear beyond the pair geometry. Defaults: steel
/// (E = 206 000 MPa, ν = 0.3), no bore given, no tip relief.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ToothSpec {
    /// Young's modulus, MPa (N/mm²).
    pub youngs_modulus_mpa: f64,
    /// Poisson's ratio (1).
    pub poisson_ratio: f64,
    /// Bore (inner rim) diameter for the fillet-foundation term, mm; must give a root/bore
    /// radius ratio within 1.4…7. `None`: ratio 3 (a solid blank on a shaft of a third of the
    /// root diameter).
    pub bore_diameter_mm: Option<f64>,
    /// Relief of this gear's tips, if any.
    pub tip_relief: Option<TipRelief>,
}

impl Default for ToothSpec {
    fn default() -> Self {
        ToothSpec {
            youngs_modulus_mpa: 206_000.0,
            poisson_ratio: 0.3,
            bore_diameter_mm: None,
            tip_relief: None,
        }
    }
}

/// Shape of a tip relief along the path of contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ReliefShape {
    /// e = Ca·u, u the fraction of the relief length from the relief start towards the tip.
    Linear,
    /// e = Ca·u².
    Parabolic,
}

/// Tip relief of one gear, measured along the line of action.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TipRelief {
    /// Relief amount Ca at the tip, µm.
    pub amount_um: f64,
    /// Relief length along the line of action (roll length) from the tip, mm; at most gα.
    pub length_mm: f64,
    /// Linear or parabolic.
    pub shape: ReliefShape,
}

/// A pair for the stiffness model: the drawing ([`GearPair`], spur or helical; its effective
/// face width is used) plus the rack's root radius, materials, bores and reliefs.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StiffnessSpec {
    /// Pair geometry; the pinion drives.
    pub pair: GearPair,
    /// Root (rack tip) radius coefficient ρf* = ρfP/mn of the basic rack, default 0.38.
    #[serde(default = "default_root_radius")]
    pub root_radius_coeff: f64,
    /// Pinion material, bore, relief.
    #[serde(default)]
    pub pinion: ToothSpec,
    /// Gear (wheel) material, bore, relief.
    #[serde(default)]
    pub gear: ToothSpec,
    /// Nominal normal force along the (transverse) line of action, N, T1/rb1; needed only
    /// with tip relief.
    #[serde(default)]
    pub nominal_load_n: Option<f64>,
}

fn default_root_radius() -> f64 {
    0.38
}

impl StiffnessSpec {
    /// Steel pair without bore or relief, ρf* = 0.38.
    pub fn steel(pair: GearPair) -> StiffnessSpec {
        StiffnessSpec {
            pair,
            root_radius_coeff: default_root_radius(),
            pinion: ToothSpec::default(),
            gear: ToothSpec::default(),
            nominal_load_n: None,
        }
    }
}

/// Stiffness of one tooth pair at one position on the path of contact.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PairPoint {
    /// Distance from the start of contact A along the line of action, m.
    pub s_m: f64,
    /// Contact radius on the pinion, m.
    pub pinion_radius_m: f64,
    /// Contact radius on the gear, m.
    pub gear_radius_m: f64,
    /// Pair stiffness, N/m.
    pub k_n_per_m: f64,
    /// Hertzian contact compliance, m/N.
    pub hertz_m_per_n: f64,
    /// Pinion tooth compliances.
    pub pinion: ToothCompliance,
    /// Gear tooth compliances.
    pub gear: ToothCompliance,
}

/// The single-pair stiffness along the whole path of contact A…E.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SinglePairCurve {
    /// Transverse contact ratio εα.
    pub contact_ratio: f64,
    /// Base pitch pb, m.
    pub base_pitch_m: f64,
    /// Length of the path of contact gα, m.
    pub path_length_m: f64,
    /// Equally spaced points from A (s = 0) to E (s = gα).
    pub points: Vec<PairPoint>,
}

/// Mesh stiffness sampled over one mesh cycle.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MeshStiffnessCurve {
    /// Transverse contact ratio εα.
    pub contact_ratio: f64,
    /// Base pitch pb, m.
    pub base_pitch_m: f64,
    /// Mesh phase ψ_i = 2π·i/M, rad (ψ = 0: a pair enters contact at A).
    pub psi_rad: Vec<f64>,
    /// `pairs[j][i]`: effective stiffness of pair j (at s = (ψ/2π + j)·pb) at sample i, N/m;
    /// 0 where it is out of contact (or its relief is open).
    pub pairs_n_per_m: Vec<Vec<f64>>,
    /// Mesh stiffness k(ψ_i), N/m.
    pub total_n_per_m: Vec<f64>,
    /// With tip relief: static mesh deflection δ(ψ_i) under the nominal load, m.
    pub deflection_m: Option<Vec<f64>>,
}

/// Fourier series of the mesh stiffness, the form GearMesh.fmu takes.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FourierStiffness {
    /// The series (k_mean, k_cos, k_sin), which the fit's fields deref to.
    #[serde(flatten)]
    pub series: StiffnessSeries,
    /// RMS difference between the series and the sampled `curve`, N/m.
    pub fit_rms_n_per_m: f64,
    /// Largest sampled minus smallest sampled stiffness, N/m.
    pub peak_to_peak_n_per_m: f64,
    /// The mesh cycle sampled at [`FOURIER_SAMPLES`] phases.
    pub curve: MeshStiffnessCurve,
}

impl std::ops::Deref for FourierStiffness {
    type Target = StiffnessSeries;

    fn deref(&self) -> &StiffnessSeries {
        &self.series
    }
}

/// Fourier series of the mesh stiffness without the sampled curve ([`mesh_stiffness_series`]).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StiffnessSeries {
    /// k_mean, N/m.
    pub k_mean_n_per_m: f64,
    /// k_cos[n − 1] multiplies cos nψ, N/m.
    pub k_cos_n_per_m: Vec<f64>,
    /// k_sin[n − 1] multiplies sin nψ, N/m.
    pub k_sin_n_per_m: Vec<f64>,
}

impl StiffnessSeries {
    /// The series at mesh phase ψ (rad), N/m.
    pub fn eval(&self, psi_rad: f64) -> f64 {
        fourier_eval(
            self.k_mean_n_per_m,
            &self.k_cos_n_per_m,
            &self.k_sin_n_per_m,
            psi_rad,
        )
    }
}

/// Samples per mesh cycle of [`FourierStiffness::curve`] (and of `gearkv stiffness`).
pub const FOURIER_SAMPLES: usize = 2048;

/// Gauss–Legendre nodes per quadrature panel of [`mesh_stiffness_series`]; a panel spans at
/// most one period of the highest harmonic (tests: coefficients converged to ~1e-12 of k_mean).
pub const QUADRATURE_ORDER: usize = 8;

/// Most harmonics GearMesh.fmu accepts (`gearmesh_model::limits`).
pub const MAX_HARMONICS: usize = gearmesh_model::limits::MAX_HARMONICS as usize;

/// Single-pair stiffness at `points` (≥ 2) equally spaced positions from A to E.
///
/// For a helical pair (β > 0) this is its transverse section as a spur pair of the full face
/// width ([`helical`]): one tooth pair whose slices were all at the same roll position.
pub fn single_pair_curve(spec: &StiffnessSpec, points: usize) -> Result<SinglePairCurve> {
    let mesh = if spec.pair.helix_angle_deg == 0.0 {
        Mesh::new(spec)?
    } else {
        helical::Helical::new(spec)?.mesh
    };
    if points < 2 {
        return Err(Error::OutOfRange {
            name: "points along the path of contact",
            value: points as f64,
            range: "[2, ∞)".into(),
        });
    }
    let step = mesh.path_length / (points - 1) as f64;
    Ok(SinglePairCurve {
        contact_ratio: mesh.contact_ratio(),
        base_pitch_m: mesh.base_pitch,
        path_length_m: mesh.path_length,
        points: (0..points)
            .map(|i| mesh.pair_point(i as f64 * step))
            .collect(),
    })
}

/// What GearMesh's tooth-pair-resolved law takes of a pair: the single-pair stiffness and the
/// relief separation at the same equally spaced positions along the path of contact, and
/// beyond its ends where the tip corners can touch (premature and prolonged contact).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PairLawCurves {
    /// Transverse contact ratio εα.
    pub contact_ratio: f64,
    /// Mesh cycles the samples extend before A and after E (0 without corner contact).
    pub entry_extension: f64,
    pub exit_extension: f64,
    /// Single-pair stiffness at s_i = gα·i/(N − 1) from A, i from −n_entry to N − 1 +
    /// n_exit, N/m (no relief: the relief is geometry in that law). Beyond A and E it is held
    /// at its end value: there the tooth is loaded at the corner's tip as at the path's end,
    /// and the flank's load point moves by a fraction of the path (module doc).
    pub k_pair_n_per_m: Vec<f64>,
    /// The tip reliefs' separation e(s_i) of both gears, m (all 0 on the path without
    /// relief), plus beyond A and E the tip corner's separation from the mating flank.
    pub relief_m: Vec<f64>,
    /// Smallest and largest moment arm of a corner contact's normal on the corner's gear
    /// over its base radius, 1 (1, 1 without extension): how far the law's line-of-action
    /// arm is from the corner's own.
    pub corner_arm_ratio: (f64, f64),
}

/// How much separation the extensions beyond A and E cover, m: a tip corner farther from the
/// mating flank than this is taken as out of reach. Chosen above the largest overlap a pair
/// reaches in the shipped cases (peak dynamic deflection plus deviations, under 60 µm), so
/// that no pair enters or leaves its extended path under load.
pub const CORNER_SEPARATION_COVERED_M: f64 = 150e-6;

/// Most pairs the extended path may hold (GearMesh.fmu: εα + extensions < 3).
const EXTENDED_SPAN_MAX: f64 = gearmesh_model::limits::CONTACT_RATIO_MAX - 1e-6;

/// [`PairLawCurves`] at `points` (≥ 2) positions from A to E.
///
/// Spur pairs only: a helical pair's contact line spans several roll positions across the
/// face, so one curve along the path does not describe a tooth pair (an error for β > 0).
pub fn pair_law_curves(spec: &StiffnessSpec, points: usize) -> Result<PairLawCurves> {
    if spec.pair.helix_angle_deg != 0.0 {
        return Err(Error::NotValid {
            formula: "the tooth-pair-resolved law's single-pair curves",
            reason: format!(
                "they are for spur pairs only, and β = {}°: a helical pair's contact line spans several roll positions across the face",
                spec.pair.helix_angle_deg
            ),
        });
    }
    let mesh = Mesh::new(spec)?;
    if points < 2 {
        return Err(Error::OutOfRange {
            name: "points along the path of contact",
            value: points as f64,
            range: "[2, ∞)".into(),
        });
    }
    let s = |i: usize| mesh.path_length * i as f64 / (points - 1) as f64;
    Ok(PairLawCurves {
        contact_ratio: mesh.contact_ratio(),
        entry_extension: 0.0,
        exit_extension: 0.0,
        k_pair_n_per_m: (0..points)
            .map(|i| mesh.pair_point(s(i)).k_n_per_m)
            .collect(),
        relief_m: (0..points).map(|i| mesh.separation(s(i))).collect(),
        corner_arm_ratio: (1.0, 1.0),
    })
}

/// [`pair_law_curves`] extended beyond A and E by whole sample steps, until the tip corner's
/// separation reaches [`CORNER_SEPARATION_COVERED_M`] (or the corner leaves the flank, or the
/// extended path would hold more than three pairs, or the samples exceed `max_points`).
pub fn pair_law_curves_with_corners(
    spec: &StiffnessSpec,
    points: usize,
    max_points: usize,
) -> Result<PairLawCurves> {
    let nominal = pair_law_curves(spec, points)?;
    let mesh = Mesh::new(spec)?;
    let step = mesh.path_length / (points - 1) as f64;
    let entry = corner::CornerContact {
        rb_flank: mesh.pinion.rb,
        ra_flank: mesh.pinion.ra,
        rb_corner: mesh.gear.rb,
        ra_corner: mesh.gear.ra,
        tangent_length: mesh.tangent_length,
    };
    let exit = corner::CornerContact {
        rb_flank: mesh.gear.rb,
        ra_flank: mesh.gear.ra,
        rb_corner: mesh.pinion.rb,
        ra_corner: mesh.pinion.ra,
        tangent_length: mesh.tangent_length,
    };
    let cycles_per_step = nominal.contact_ratio / (points - 1) as f64;
    // Grow both ends a step at a time until each covers the separation or cannot grow.
    let contacts = [entry, exit];
    let mut sides: [Vec<f64>; 2] = [Vec::new(), Vec::new()];
    let mut open = [true, true];
    let mut arm = (1.0f64, 1.0f64);
    while open.iter().any(|&o| o) {
        for e in 0..2 {
            if !open[e] {
                continue;
            }
            let extra = sides[0].len() + sides[1].len() + 1;
            let span = cycles_per_step * (points - 1 + extra) as f64;
            match contacts[e].at(step * (sides[e].len() + 1) as f64) {
                Some(c) if points + extra <= max_points && span < EXTENDED_SPAN_MAX => {
                    arm = (arm.0.min(c.arm_ratio), arm.1.max(c.arm_ratio));
                    sides[e].push(c.separation_m);
                    open[e] = c.separation_m < CORNER_SEPARATION_COVERED_M;
                }
                _ => open[e] = false,
            }
        }
    }
    let [before, after] = sides;
    let (k, r) = (&nominal.k_pair_n_per_m, &nominal.relief_m);
    let (k_a, k_e, r_a, r_e) = (k[0], k[points - 1], r[0], r[points - 1]);
    let k_pair = std::iter::repeat_n(k_a, before.len())
        .chain(k.iter().copied())
        .chain(std::iter::repeat_n(k_e, after.len()))
        .collect();
    let relief = before
        .iter()
        .rev()
        .map(|g| r_a + g)
        .chain(r.iter().copied())
        .chain(after.iter().map(|g| r_e + g))
        .collect();
    Ok(PairLawCurves {
        entry_extension: cycles_per_step * before.len() as f64,
        exit_extension: cycles_per_step * after.len() as f64,
        k_pair_n_per_m: k_pair,
        relief_m: relief,
        corner_arm_ratio: arm,
        ..nominal
    })
}

/// Mesh stiffness at `samples` (≥ 8) equally spaced mesh phases over one mesh cycle.
///
/// A helical pair (β > 0) goes to [`helical::curve`] (the thin-slice sum).
pub fn mesh_stiffness_curve(spec: &StiffnessSpec, samples: usize) -> Result<MeshStiffnessCurve> {
    if spec.pair.helix_angle_deg != 0.0 {
        return helical::curve(spec, samples);
    }
    let mesh = Mesh::new(spec)?;
    if samples < 8 {
        return Err(Error::OutOfRange {
            name: "samples per mesh cycle",
            value: samples as f64,
            range: "[8, ∞)".into(),
        });
    }
    Ok(mesh.curve(samples))
}

/// The mesh stiffness as a Fourier series of `harmonics` (1…32) harmonics of the mesh phase,
/// with its residual on the sampled curve and the curve itself, for inspection and plots.
///
/// The coefficients are [`mesh_stiffness_series`]'s; `fit_rms` and `peak_to_peak` are taken
/// over [`FOURIER_SAMPLES`] samples of one mesh cycle (`curve`). The Kv path needs only the
/// series: call [`mesh_stiffness_series`], which does not sample the curve.
pub fn mesh_stiffness_fourier(spec: &StiffnessSpec, harmonics: usize) -> Result<FourierStiffness> {
    let series = mesh_stiffness_series(spec, harmonics)?;
    let curve = mesh_stiffness_curve(spec, FOURIER_SAMPLES)?;
    let sq: f64 = curve
        .psi_rad
        .iter()
        .zip(&curve.total_n_per_m)
        .map(|(&psi, &k)| (series.eval(psi) - k).powi(2))
        .sum();
    let (lo, hi) = curve
        .total_n_per_m
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &k| {
            (lo.min(k), hi.max(k))
        });
    Ok(FourierStiffness {
        series,
        fit_rms_n_per_m: (sq / curve.psi_rad.len() as f64).sqrt(),
        peak_to_peak_n_per_m: hi - lo,
        curve,
    })
}

/// The Fourier coefficients of the mesh stiffness alone (what GearMesh.fmu takes), `harmonics`
/// (1…32) harmonics, by Gauss–Legendre quadrature over the smooth pieces of one mesh cycle
/// (module doc, "Fourier series").
///
/// A helical pair (β > 0) goes to [`helical::series`] (thin-slice model: the transverse
/// section's series staggered across the face).
pub fn mesh_stiffness_series(spec: &StiffnessSpec, harmonics: usize) -> Result<StiffnessSeries> {
    fourier_quadrature_checked(harmonics)?;
    if spec.pair.helix_angle_deg != 0.0 {
        return helical::series(spec, harmonics);
    }
    Ok(Mesh::new(spec)?
        .fourier_quadrature(harmonics, QUADRATURE_ORDER)
        .0)
}

/// Accepts 1…[`MAX_HARMONICS`] stiffness harmonics.
fn fourier_quadrature_checked(harmonics: usize) -> Result<()> {
    if !(1..=MAX_HARMONICS).contains(&harmonics) {
        return Err(Error::OutOfRange {
            name: "stiffness harmonics",
            value: harmonics as f64,
            range: format!("[1, {MAX_HARMONICS}]"),
        });
    }
    Ok(())
}

pub(crate) fn fourier_eval(mean: f64, cos: &[f64], sin: &[f64], psi: f64) -> f64 {
    mean + cos
        .iter()
        .zip(sin)
        .enumerate()
        .map(|(i, (c, s))| {
            let (sn, cn) = ((i + 1) as f64 * psi).sin_cos();
            c * cn + s * sn
        })
        .sum::<f64>()
}

/// The pair's contact geometry along the line of action and its two teeth, SI.
struct Mesh {
    pinion: Tooth,
    gear: Tooth,
    /// Hertzian compliance, m/N.
    hertz: f64,
    /// Pinion roll length at A, m.
    rho1_start: f64,
    /// Tangent length T1T2 = aw·sin αw, m.
    tangent_length: f64,
    base_pitch: f64,
    path_length: f64,
    /// (relief separation at s, m) from both tips, `None` without relief.
    relief: Option<TipReliefs>,
    load: f64,
}

fn positive(name: &'static str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(Error::OutOfRange {
            name,
            value: v,
            range: "(0, ∞)".into(),
        })
    }
}

fn within(name: &'static str, v: f64, lo: f64, hi: f64) -> Result<f64> {
    if v.is_finite() && (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(Error::OutOfRange {
            name,
            value: v,
            range: format!("[{lo}, {hi}]"),
        })
    }
}

impl Mesh {
    /// The spur pair of `spec` (β must be 0; helical pairs go through [`helical`]).
    fn new(spec: &StiffnessSpec) -> Result<Mesh> {
        let p = &spec.pair;
        p.validate()?;
        if p.helix_angle_deg != 0.0 {
            return Err(Error::OutOfRange {
                name: "helix angle (deg) for the spur stiffness model",
                value: p.helix_angle_deg,
                range: "[0, 0]".into(),
            });
        }
        Mesh::build(spec, 1.0)
    }

    /// The pair of `spec` taken as spur, whatever its helix angle, with the Hertzian compliance
    /// multiplied by `hertz_scale` (1 for a spur pair; [`helical`] passes 1/cos βb).
    fn build(spec: &StiffnessSpec, hertz_scale: f64) -> Result<Mesh> {
        let p = &spec.pair;
        p.validate()?;
        let geo = p.geometry()?;
        let module = p.module_mm * 1e-3;
        let alpha = p.pressure_angle_deg.to_radians();
        let rho_f = within(
            "root radius coefficient ρf*",
            spec.root_radius_coeff,
            0.0,
            0.6,
        )?;
        let width = geo.effective_face_width_mm * 1e-3;
        let tooth = |which: usize, z: u32| {
            let (spec_of, shift) = match which {
                0 => (&spec.pinion, p.profile_shift[0]),
                _ => (&spec.gear, p.profile_shift[1]),
            };
            gear_tooth(
                which,
                spec_of,
                &ToothInput {
                    teeth: z,
                    module,
                    alpha,
                    shift,
                    addendum_coeff: p.addendum_coeff,
                    dedendum_coeff: p.dedendum_coeff,
                    root_radius_coeff: rho_f,
                    face_width: width,
                    youngs: 0.0,
                    poisson: 0.0,
                    bore_radius: None,
                },
            )
        };
        let pinion = tooth(0, p.z1)?;
        let gear = tooth(1, p.z2)?;

        let tangent_length = 1e-3
            * geo.working_centre_distance_mm
            * geo.working_pressure_angle_deg.to_radians().sin();
        let rho1_start = tangent_length - gear.rho_tip();
        let rho1_end = pinion.rho_tip();
        if rho1_start < pinion.rho_form {
            return Err(Error::Geometry(format!(
                "the gear tip meets the pinion below its involute form circle (roll length {:.4} mm < {:.4} mm): interference",
                rho1_start * 1e3,
                pinion.rho_form * 1e3
            )));
        }
        if tangent_length - rho1_end < gear.rho_form {
            return Err(Error::Geometry(format!(
                "the pinion tip meets the gear below its involute form circle (roll length {:.4} mm < {:.4} mm): interference",
                (tangent_length - rho1_end) * 1e3,
                gear.rho_form * 1e3
            )));
        }
        let base_pitch = 1e-3 * geo.transverse_base_pitch_mm;
        let path_length = rho1_end - rho1_start;
        let hertz = hertz_scale
            / hertz_stiffness_n_per_m(
                width,
                pinion.youngs,
                pinion.poisson,
                gear.youngs,
                gear.poisson,
            );

        let relief = tip_reliefs(spec, path_length)?;
        let load = match (relief.is_some(), spec.nominal_load_n) {
            (_, Some(f)) => positive("nominal normal load (N)", f)?,
            (true, None) => {
                return Err(Error::NotValid {
                    formula: "mesh stiffness with tip relief",
                    reason: "a nominal_load_n is needed to close the relief (none given)".into(),
                })
            }
            (false, None) => 0.0,
        };
        debug_assert!((path_length / base_pitch - geo.contact_ratio_transverse).abs() < 1e-9);
        Ok(Mesh {
            pinion,
            gear,
            hertz,
            rho1_start,
            tangent_length,
            base_pitch,
            path_length,
            relief,
            load,
        })
    }

    fn contact_ratio(&self) -> f64 {
        self.path_length / self.base_pitch
    }

    fn pair_point(&self, s: f64) -> PairPoint {
        let rho1 = self.rho1_start + s;
        let rho2 = self.tangent_length - rho1;
        let c1 = self.pinion.compliance(rho1);
        let c2 = self.gear.compliance(rho2);
        PairPoint {
            s_m: s,
            pinion_radius_m: self.pinion.rb.hypot(rho1),
            gear_radius_m: self.gear.rb.hypot(rho2),
            k_n_per_m: 1.0 / (self.hertz + c1.total_m_per_n() + c2.total_m_per_n()),
            hertz_m_per_n: self.hertz,
            pinion: c1,
            gear: c2,
        }
    }

    /// Relief separation at s, m: pinion tip near E, gear tip near A.
    fn separation(&self, s: f64) -> f64 {
        let Some([pin, gear]) = self.relief else {
            return 0.0;
        };
        let mut e = 0.0;
        if let Some((ca, len, p)) = pin {
            let u = (s - (self.path_length - len)) / len;
            if u > 0.0 {
                e += ca * u.min(1.0).powi(p);
            }
        }
        if let Some((ca, len, p)) = gear {
            let u = (len - s) / len;
            if u > 0.0 {
                e += ca * u.min(1.0).powi(p);
            }
        }
        e
    }

    /// Number of pairs in contact at mesh-cycle fraction x = ψ/2π ∈ [0, 1): pair j is at
    /// s = (x + j)·pb and in contact while s ≤ gα, so they are the slots 0..n.
    fn in_contact(&self, x: f64) -> usize {
        (0..self.contact_ratio().ceil() as usize)
            .take_while(|&j| (x + j as f64) * self.base_pitch <= self.path_length)
            .count()
    }

    /// (k_j, e_j) of the pairs 0..n at mesh-cycle fraction x: stiffness and relief separation.
    fn pairs_at(&self, x: f64, n: usize) -> Vec<(f64, f64)> {
        (0..n)
            .map(|j| {
                let s = (x + j as f64) * self.base_pitch;
                (self.pair_point(s).k_n_per_m, self.separation(s))
            })
            .collect()
    }

    /// Mesh stiffness of the pairs (k_j, e_j) sharing the load, and with relief the deflection
    /// δ: Σ k_j without relief, else F/δ.
    fn stiffness(&self, pairs: &[(f64, f64)]) -> (f64, Option<f64>) {
        match self.relief {
            None => (pairs.iter().map(|&(k, _)| k).sum(), None),
            Some(_) => {
                let delta = close_relief(self.load, pairs);
                (self.load / delta, Some(delta))
            }
        }
    }

    fn curve(&self, samples: usize) -> MeshStiffnessCurve {
        let slots = self.contact_ratio().ceil() as usize;
        let mut pairs = vec![vec![0.0; samples]; slots];
        let mut total = vec![0.0; samples];
        let mut deflection = self.relief.map(|_| vec![0.0; samples]);
        let psi: Vec<f64> = (0..samples)
            .map(|i| 2.0 * PI * i as f64 / samples as f64)
            .collect();
        for (i, &ps) in psi.iter().enumerate() {
            let x = ps / (2.0 * PI);
            let in_contact = self.pairs_at(x, self.in_contact(x));
            let (k, delta) = self.stiffness(&in_contact);
            total[i] = k;
            for (j, &(k, e)) in in_contact.iter().enumerate() {
                pairs[j][i] = match delta {
                    None => k,
                    Some(delta) => k * (1.0 - e / delta).max(0.0),
                };
            }
            if let (Some(d), Some(delta)) = (deflection.as_mut(), delta) {
                d[i] = delta;
            }
        }
        MeshStiffnessCurve {
            contact_ratio: self.contact_ratio(),
            base_pitch_m: self.base_pitch,
            psi_rad: psi,
            pairs_n_per_m: pairs,
            total_n_per_m: total,
            deflection_m: deflection,
        }
    }

    /// Intervals [a, b] of the mesh-cycle fraction x on which k is smooth, each with its number
    /// of pairs in contact: cut where a pair leaves contact, where a relief starts (e is not
    /// smooth there) and where a relieved pair's separation closes or opens (δ = e_j).
    fn smooth_pieces(&self, harmonics: usize) -> Vec<(f64, f64, usize)> {
        let mut events = vec![self.path_length];
        if let Some([pinion, gear]) = self.relief {
            if let Some((_, len, _)) = pinion {
                events.push(self.path_length - len);
            }
            if let Some((_, len, _)) = gear {
                events.push(len);
            }
        }
        let mut cuts = vec![0.0, 1.0];
        for s in events {
            for j in 0..=self.contact_ratio().ceil() as usize {
                let x = s / self.base_pitch - j as f64;
                if x > CUT_TOLERANCE && x < 1.0 - CUT_TOLERANCE {
                    cuts.push(x);
                }
            }
        }
        cuts.sort_by(f64::total_cmp);
        cuts.dedup_by(|b, a| *b - *a < CUT_TOLERANCE);
        let mut pieces = Vec::with_capacity(2 * cuts.len());
        for w in cuts.windows(2) {
            let (a, b) = (w[0], w[1]);
            let n = self.in_contact(0.5 * (a + b));
            let mut inner = vec![a];
            if self.relief.is_some() {
                inner.extend(self.relief_changes(a, b, n, harmonics));
            }
            inner.push(b);
            pieces.extend(inner.windows(2).map(|v| (v[0], v[1], n)));
        }
        pieces
    }

    /// Where in (a, b) a relieved pair of 0..n starts or stops carrying load (δ − e_j changes
    /// sign), found between probes one quadrature panel apart, sorted.
    fn relief_changes(&self, a: f64, b: f64, n: usize, harmonics: usize) -> Vec<f64> {
        let gaps = |x: f64| -> Vec<f64> {
            let pairs = self.pairs_at(x, n);
            let delta = self.stiffness(&pairs).1.expect("relief");
            pairs.iter().map(|&(_, e)| delta - e).collect()
        };
        let probes = ((b - a) * harmonics as f64).ceil().max(1.0) as usize;
        let mut changes = Vec::new();
        let (mut x0, mut g0) = (a, gaps(a));
        for p in 1..=probes {
            let x1 = a + (b - a) * p as f64 / probes as f64;
            let g1 = gaps(x1);
            for j in 0..n {
                if (g0[j] > 0.0) != (g1[j] > 0.0) {
                    let x = illinois(|x| gaps(x)[j], x0, g0[j], x1, g1[j]);
                    if x > a + CUT_TOLERANCE && x < b - CUT_TOLERANCE {
                        changes.push(x);
                    }
                }
            }
            (x0, g0) = (x1, g1);
        }
        changes.sort_by(f64::total_cmp);
        changes
    }

    /// Fourier coefficients of k(ψ) by Gauss–Legendre quadrature: `order` nodes on each panel,
    /// panels splitting the smooth pieces to at most one period of the highest harmonic.
    /// Returns the series and the number of stiffness evaluations (nodes) it took.
    fn fourier_quadrature(&self, harmonics: usize, order: usize) -> (StiffnessSeries, usize) {
        let rule = gauss_legendre(order);
        let (mut mean, mut cos, mut sin) = (0.0, vec![0.0; harmonics], vec![0.0; harmonics]);
        let mut nodes = 0;
        for (a, b, n) in self.smooth_pieces(harmonics) {
            let panels = ((b - a) * harmonics as f64).ceil().max(1.0) as usize;
            let half = 0.5 * (b - a) / panels as f64;
            for p in 0..panels {
                let mid = a + (2 * p + 1) as f64 * half;
                for &(t, w) in &rule {
                    let x = mid + half * t;
                    let k = self.stiffness(&self.pairs_at(x, n)).0 * half * w;
                    nodes += 1;
                    mean += k;
                    // cos nψ, sin nψ by rotation: (c + i·s)·e^{iψ}.
                    let (s1, c1) = (2.0 * PI * x).sin_cos();
                    let (mut c, mut s) = (c1, s1);
                    for (kc, ks) in cos.iter_mut().zip(sin.iter_mut()) {
                        *kc += 2.0 * k * c;
                        *ks += 2.0 * k * s;
                        (c, s) = (c * c1 - s * s1, s * c1 + c * s1);
                    }
                }
            }
        }
        let series = StiffnessSeries {
            k_mean_n_per_m: mean,
            k_cos_n_per_m: cos,
            k_sin_n_per_m: sin,
        };
        (series, nodes)
    }
}

/// Mesh-cycle fractions closer than this are one cut (the breaks coincide for the "long"
/// relief, whose starts are one base pitch from the exits).
const CUT_TOLERANCE: f64 = 1e-12;

/// Root of f in [a, b] with f(a), f(b) of opposite signs (Illinois regula falsi).
fn illinois(f: impl Fn(f64) -> f64, mut a: f64, mut fa: f64, mut b: f64, mut fb: f64) -> f64 {
    let mut side = 0;
    for _ in 0..100 {
        let c = (a * fb - b * fa) / (fb - fa);
        let fc = f(c);
        if fc == 0.0 || (b - a).abs() < 1e-14 {
            return c;
        }
        if (fc > 0.0) == (fb > 0.0) {
            (b, fb) = (c, fc);
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            (a, fa) = (c, fc);
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
    }
    0.5 * (a + b)
}

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on the Legendre polynomial Pn).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            for iteration in 0.. {
                // p1 = Pn(x), p0 = Pn−1(x) by the three-term recurrence.
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let k = k as f64;
                    (p0, p1) = (p1, ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k);
                }
                let dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-15 || iteration == 50 {
                    return (x, 2.0 / ((1.0 - x * x) * dp * dp));
                }
            }
            unreachable!()
        })
        .collect()
}

/// Deflection δ with F = Σ k_j·max(0, δ − e_j) over pairs (k_j, e_j).
fn close_relief(load: f64, pairs: &[(f64, f64)]) -> f64 {
    let mut sorted: Vec<(f64, f64)> = pairs.iter().map(|&(k, e)| (e, k)).collect();
    sorted.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (mut sum_k, mut sum_ke) = (0.0, 0.0);
    for (n, &(e, k)) in sorted.iter().enumerate() {
        sum_k += k;
        sum_ke += k * e;
        let delta = (load + sum_ke) / sum_k;
        if n + 1 == sorted.len() || delta <= sorted[n + 1].0 {
            return delta;
        }
    }
    unreachable!("at least one pair is always in contact (εα ≥ 1)")
}

/// The tooth of the pinion (`which` 0) or the gear (1) with its material and bore from
/// `g` (`input`'s own material and bore are replaced), checked, named for the messages.
fn gear_tooth(which: usize, g: &ToothSpec, input: &ToothInput) -> Result<Tooth> {
    let (name, names): (&str, [&'static str; 3]) = if which == 0 {
        (
            "pinion",
            [
                "pinion Young's modulus (MPa)",
                "pinion Poisson's ratio",
                "pinion bore diameter (mm)",
            ],
        )
    } else {
        (
            "gear",
            [
                "gear Young's modulus (MPa)",
                "gear Poisson's ratio",
                "gear bore diameter (mm)",
            ],
        )
    };
    let youngs = positive(names[0], g.youngs_modulus_mpa)? * 1e6;
    let poisson = within(names[1], g.poisson_ratio, 0.0, 0.5)?;
    let bore_radius = g
        .bore_diameter_mm
        .map(|d| positive(names[2], d).map(|d| 0.5e-3 * d))
        .transpose()?;
    let t = Tooth::new(
        name,
        &ToothInput {
            youngs,
            poisson,
            bore_radius,
            ..*input
        },
    )?;
    let (lo, hi) = tooth::SAINSOT_HF_RANGE;
    if let Some(rint) = bore_radius {
        if !(lo..=hi).contains(&t.h_f) {
            return Err(Error::OutOfRange {
                name: names[2],
                value: 2e3 * rint,
                range: format!("[{:.3}, {:.3}] (root/bore radius ratio 1.4…7 of the fillet-foundation formula)", 2e3 * t.rf / hi, 2e3 * t.rf / lo),
            });
        }
    }
    Ok(t)
}

/// Each gear's tip relief: (amount m, length m, power of the shape), `None` without.
type TipReliefs = [Option<(f64, f64, i32)>; 2];

/// Both gears' tip reliefs checked against the path of contact `path_length` (m): (amount m,
/// length m, power of the shape) per gear, `None` where neither has one.
fn tip_reliefs(spec: &StiffnessSpec, path_length: f64) -> Result<Option<TipReliefs>> {
    let mut relief = [None, None];
    for (i, g) in [&spec.pinion, &spec.gear].into_iter().enumerate() {
        if let Some(r) = g.tip_relief {
            let (amount_name, length_name) = if i == 0 {
                (
                    "pinion tip relief amount (µm)",
                    "pinion tip relief length (mm)",
                )
            } else {
                ("gear tip relief amount (µm)", "gear tip relief length (mm)")
            };
            let amount = within(amount_name, r.amount_um, 0.0, 1000.0)? * 1e-6;
            let g_alpha_mm = path_length * 1e3;
            if !(r.length_mm > 0.0 && r.length_mm <= g_alpha_mm) {
                return Err(Error::OutOfRange {
                    name: length_name,
                    value: r.length_mm,
                    range: format!("(0, {g_alpha_mm:.4}] (the path of contact gα, mm)"),
                });
            }
            let power = match r.shape {
                ReliefShape::Linear => 1,
                ReliefShape::Parabolic => 2,
            };
            relief[i] = Some((amount, r.length_mm * 1e-3, power));
        }
    }
    Ok(relief.iter().any(Option::is_some).then_some(relief))
}
