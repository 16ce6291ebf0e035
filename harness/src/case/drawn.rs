//! The TE of a pair drawn by the tolerance study's statistical model: [`PairDraws`] serves the
//! case model `te.model = "tolerance_sample"` and every mesh of every sample of a study.

use gear_engineering::geometry::Geometry;
use gear_engineering::iso1328::ToleranceSet;
use gear_engineering::tolerance::{Design, DrawnPair, Inspection, PairModel, GROUPS};

use super::{Case, CaseError, LoadedCase, MeshLaw, TeModel, TeSource};

/// TE harmonics of a drawn pair's base-pitch sawtooth when the case names none.
pub const DEFAULT_TE_HARMONICS: usize = 6;

/// The ISO 1328 tolerances of the case's pinion and wheel at its grade and edition
/// (`material.iso1328_edition`), on the mesh's face.
pub(super) fn tolerance_sets(
    case: &Case,
    g: &Geometry,
) -> Result<[ToleranceSet; 2], gear_engineering::Error> {
    let (edition, grade) = (case.material.iso1328_edition, case.material.iso1328_grade);
    let m = case.pair.module_mm;
    let b = g.effective_face_width_mm;
    let alpha_t = g.transverse_pressure_angle_deg;
    Ok([
        ToleranceSet::new(
            edition,
            grade,
            m,
            g.pinion.reference_diameter_mm,
            b,
            alpha_t,
        )?,
        ToleranceSet::new(edition, grade, m, g.wheel.reference_diameter_mm, b, alpha_t)?,
    ])
}

/// `pair` without the deviations mesh law `law` does not see: the lumped law has no term for
/// per-tooth profile slopes, so its pairs carry none (no output shows a deviation that did
/// not act).
fn acting(mut pair: DrawnPair, law: MeshLaw) -> DrawnPair {
    if !law.per_pair() {
        pair.profile_slope_pinion_um.clear();
        pair.profile_slope_wheel_um.clear();
    }
    pair
}

/// Makes `te` the Fourier TE of `pair` (sawtooth of `te.harmonics`, or
/// [`DEFAULT_TE_HARMONICS`], profile harmonics, runouts, per-tooth pitch and profile slope
/// deviations of both gears), face-averaged over a helical pair's stagger.
fn set_drawn_te(
    te: &mut TeModel,
    pair: &DrawnPair,
    g: &Geometry,
) -> Result<(), gear_engineering::Error> {
    let harmonics = match te.harmonics {
        0 => DEFAULT_TE_HARMONICS,
        n => n,
    };
    let e = pair
        .excitation(harmonics, g.transverse_pressure_angle_deg)?
        .staggered(g.contact_ratio_overlap);
    te.model = TeSource::Fourier;
    te.sample = None;
    te.te_cos_m = e.te_cos_m;
    te.te_sin_m = e.te_sin_m;
    te.runout1_amplitude_m = e.runout1_amplitude_m;
    te.runout1_phase_rad = e.runout1_phase_rad;
    te.runout2_amplitude_m = e.runout2_amplitude_m;
    te.runout2_phase_rad = e.runout2_phase_rad;
    te.pitch_dev_m = e.pitch_dev_m;
    te.gear_pitch_dev_m = e.gear_pitch_dev_m;
    [te.profile_slope_dev_m, te.gear_profile_slope_dev_m] = pair.profile_slope_dev_m();
    Ok(())
}

/// What is drawn for one pair case: the model of its pairs (tolerances, teeth, process
/// capability), its geometry, the TE spec a drawn pair replaces (its harmonics), its mesh law
/// and the design of its draws.
pub struct PairDraws {
    model: PairModel,
    geometry: Geometry,
    te: TeModel,
    law: MeshLaw,
    pub design: Design,
}

/// A drawn pair (without the deviations its law does not see) and its inspection (of every
/// drawn deviation).
#[derive(Debug, Clone, PartialEq)]
pub struct Inspected {
    pub pair: DrawnPair,
    pub inspection: Inspection,
}

impl PairDraws {
    /// The draws of `design` for the pair of `case` (its grade, edition, process capability,
    /// geometry, TE and law).
    pub fn of(case: &LoadedCase, design: Design) -> Result<PairDraws, CaseError> {
        let fail = |key: &str, e: gear_engineering::Error| case.error(key, e.to_string());
        let g = case.case.pair.geometry().map_err(|e| fail("pair", e))?;
        let [pinion, wheel] =
            tolerance_sets(&case.case, &g).map_err(|e| fail("material.iso1328_grade", e))?;
        let model = PairModel::new(
            pinion,
            wheel,
            [case.case.pair.z1, case.case.pair.z2],
            case.case.material.process_capability_cp,
            g.transverse_pressure_angle_deg,
        )
        .map_err(|e| fail("material.process_capability_cp", e))?;
        Ok(PairDraws {
            model,
            geometry: g,
            te: case.case.te.clone(),
            law: case.case.mesh.law,
            design,
        })
    }

    /// The pair whose group g is that of sample `sample` of `sources[g]` (this design or an
    /// independent one), inspected as drawn, without the groups the law does not see.
    pub fn mixed(
        &self,
        sample: u64,
        sources: [&Design; GROUPS.len()],
    ) -> Result<Inspected, gear_engineering::Error> {
        let pair = DrawnPair::mixed(&self.model, sample, sources)?;
        let inspection = pair.inspect(&self.model)?;
        Ok(Inspected {
            pair: acting(pair, self.law),
            inspection,
        })
    }

    /// Whether group `group` of [`GROUPS`] acts on this pair: the profile slopes only on the
    /// pair law.
    pub fn applies(&self, group: usize) -> bool {
        self.law.per_pair() || !gear_engineering::tolerance::SLOPE_GROUPS.contains(&group)
    }

    /// Sample `sample` of the design, inspected.
    pub fn pair(&self, sample: u64) -> Result<Inspected, gear_engineering::Error> {
        self.mixed(sample, [&self.design; GROUPS.len()])
    }

    /// The case's TE with `pair`'s deviations (those the law sees), as Fourier series.
    pub fn te_of(&self, pair: &DrawnPair) -> Result<TeModel, gear_engineering::Error> {
        let mut te = self.te.clone();
        set_drawn_te(&mut te, &acting(pair.clone(), self.law), &self.geometry)?;
        Ok(te)
    }
}

impl LoadedCase {
    /// The case with a `tolerance_sample` TE replaced by the Fourier TE of its drawn pair
    /// (any other case unchanged); an error naming the exceeded tolerances if the pair fails
    /// its inspection (a rejected gear is not built).
    pub fn with_drawn_te(&self) -> Result<LoadedCase, CaseError> {
        let mut c = self.clone();
        let Some(s) = self
            .case
            .te
            .sample
            .filter(|_| self.case.te.model == TeSource::ToleranceSample)
        else {
            return Ok(c);
        };
        let fail = |key: &str, e: gear_engineering::Error| self.error(key, e.to_string());
        let design =
            Design::new(s.seed, s.samples(), s.sampling).map_err(|e| fail("te.sample", e))?;
        let draws = PairDraws::of(self, design)?;
        let drawn = draws.pair(s.index).map_err(|e| fail("te.sample", e))?;
        if !drawn.inspection.accepted() {
            return Err(self.error(
                "te.sample",
                format!(
                    "sample {} of seed {} fails its inspection ({}): a rejected pair is not built; name an accepted sample",
                    s.index,
                    s.seed,
                    drawn.inspection.failures().join(", ")
                ),
            ));
        }
        c.case.te = draws.te_of(&drawn.pair).map_err(|e| fail("te", e))?;
        Ok(c)
    }
}
