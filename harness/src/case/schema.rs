//! The case-file schema. Every quantity carries its unit in its key.

use super::DEFAULT_TE_HARMONICS;
use gear_drivetrain::Shaft;
use gear_engineering::geometry::GearPair;
use gear_engineering::iso6336::Material;
use gear_engineering::stiffness::TipRelief;
use gear_engineering::te::GradeDeviations;
use gearmesh_model::limits::{
    MAX_HARMONICS, MAX_PITCH_TEETH, STEP_FRACTION_MAX, STEP_FRACTION_MESH_DEFAULT,
    STEP_FRACTION_MIN, STEP_FRACTION_NATURAL_DEFAULT,
};
use serde::{Deserialize, Serialize};

/// GearMesh.fmu's harmonics limit as a length.
const MAX_N: usize = MAX_HARMONICS as usize;

/// A complete case: the gear pair, its excitation, the drivetrain and the run.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    pub case: Meta,
    /// The drawing data (gear-engineering's `GearPair`).
    pub pair: GearPair,
    pub material: MaterialSpec,
    pub stiffness: StiffnessModel,
    pub te: TeModel,
    pub mesh: MeshSpec,
    pub inertia: InertiaSpec,
    pub drivetrain: DrivetrainSpec,
    pub operating: Operating,
    pub simulation: Simulation,
    /// Further stages of a gear train after this case's own pair (stage 1), in power-flow
    /// order; the drivetrain's output side and load act on the last stage's gear.
    #[serde(default)]
    pub stage: Vec<StageSpec>,
    /// Lateral degrees of freedom of both gears on their bearings (seed 002's
    /// translational–rotational pair); absent: rigid bearings, the torsional model.
    #[serde(default)]
    pub supports: Option<SupportsSpec>,
    /// Flank friction; absent: none.
    #[serde(default)]
    pub friction: Option<FrictionSpec>,
    /// The gearbox as it is built: shafts as Timoshenko beams, bearings, the gears seated on
    /// the shafts (`gearkv modes`, `gearkv fdsweep`); absent: the lumped model.
    #[serde(default)]
    pub structure: Option<super::structure::StructureSpec>,
}

/// `[supports]`: the gears' masses and bearings.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SupportsSpec {
    /// Pinion mass with its share of shaft and bearing, kg (default: the blank, a solid disc
    /// of the mean tooth diameter and the face width).
    #[serde(default)]
    pub pinion_mass_kg: Option<f64>,
    /// Gear mass, kg (default: its blank).
    #[serde(default)]
    pub gear_mass_kg: Option<f64>,
    /// The pinion's bearing (both of its bearings together, as one support of the gear).
    pub pinion_bearing: BearingSpec,
    /// The gear's bearing.
    pub gear_bearing: BearingSpec,
    /// Where the values come from (shown by `gearkv params`).
    #[serde(default)]
    pub source: String,
}

/// A bearing as linear springs and dampers across (x) and along (y) the line of action.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BearingSpec {
    pub stiffness_x_n_per_m: f64,
    pub stiffness_y_n_per_m: f64,
    #[serde(default)]
    pub damping_x_n_s_per_m: f64,
    #[serde(default)]
    pub damping_y_n_s_per_m: f64,
}

/// `[friction]`: the flanks' sliding friction (the path of contact, the pitch point and the
/// operating pressure angle come from the pair's geometry).
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FrictionSpec {
    /// Friction coefficient μ, 1.
    pub coefficient: f64,
}

/// A further stage of a gear train.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StageSpec {
    /// A pair case file (relative to this case file's folder) whose `[pair]`, `[material]`,
    /// `[stiffness]`, `[te]`, `[mesh]` and `[inertia]` describe the stage; its drivetrain,
    /// operating point and simulation are not used (the train's are).
    pub case: std::path::PathBuf,
    /// Overrides of that file, as `--set` takes them (`"mesh.damping_ratio=0.05"`).
    #[serde(default)]
    pub set: Vec<String>,
    /// The shaft from the previous stage's gear to this stage's pinion.
    pub shaft: Shaft,
    /// The stage's TE as a tolerance study sets it (a drawn pair's), replacing its case's
    /// `[te]`; not a case key.
    #[serde(skip)]
    pub te: Option<Box<TeModel>>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Meta {
    pub name: String,
    #[serde(default)]
    pub description: String,
}

fn default_cp() -> f64 {
    gear_engineering::tolerance::DEFAULT_PROCESS_CAPABILITY
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialSpec {
    /// MPa
    pub youngs_modulus_mpa: f64,
    pub poisson_ratio: f64,
    /// kg/m³
    pub density_kg_per_m3: f64,
    /// Heat treatment and σHlim, for ISO 6336's running-in allowances.
    pub heat_treatment: Material,
    /// ISO 1328-1 accuracy grade (1995) or flank tolerance class (2013) of both gears.
    pub iso1328_grade: u8,
    /// The edition of ISO 1328-1 the tolerances are taken from: 2013 (the default, classes
    /// 1…11) or 1995 (grades 1…12). The tolerance model and `te.model = "grade"` use it; the
    /// ISO 6336-1:2006 rating keeps the 1995 edition, its normative reference.
    #[serde(default)]
    pub iso1328_edition: gear_engineering::iso1328::Edition,
    /// The process capability index Cp of the tolerance model: each deviation's standard
    /// deviation is σ = T/(3·Cp) of its tolerance T (`gear_engineering::tolerance`, default
    /// 1.33, a capable process).
    #[serde(default = "default_cp")]
    pub process_capability_cp: f64,
    /// AGMA transmission accuracy number Av (default: the ISO grade).
    #[serde(default)]
    pub agma_accuracy_av: Option<f64>,
}

/// The mesh stiffness k(ψ).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case", deny_unknown_fields)]
pub enum StiffnessModel {
    /// Derived from the geometry by the potential-energy method, Fourier-fitted; a helical
    /// pair (pair.helix_angle_deg > 0) by its thin-slice form (gear-engineering's
    /// `stiffness::helical`).
    PotentialEnergy {
        harmonics: usize,
        /// Basic-rack root radius coefficient ρf* (default 0.38).
        #[serde(default)]
        root_radius_coeff: Option<f64>,
        /// Tip relief of both gears, given: amount Ca (µm) and length (mm) along the
        /// (transverse) line of action; for a helical pair applied per slice in the transverse
        /// plane. ISO 6336-1 Method B (`gearkv rate`) takes its amount as Ca.
        #[serde(default)]
        tip_relief: Option<TipRelief>,
        /// Tip relief of both gears designed to the nominal load instead: see
        /// [`ReliefDesign`].
        #[serde(default)]
        tip_relief_design: Option<ReliefDesign>,
    },
    /// Given Fourier coefficients in mesh phase ψ = z1·φ1.
    Fourier {
        k_mean_n_per_m: f64,
        #[serde(default)]
        k_cos_n_per_m: Vec<f64>,
        #[serde(default)]
        k_sin_n_per_m: Vec<f64>,
    },
}

/// The usual design rule for profile modification: a parabolic tip relief whose amount is the
/// single-pair deflection at the nominal load, Ca = Fn/(c′·b) (c′ from ISO 6336-1), over the
/// double-contact roll length (εα − 1)·pbt from the tip ("long") or half of it ("short").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ReliefDesign {
    Long,
    Short,
}

/// The static transmission error.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TeModel {
    /// `grade`: from ISO 1328 tolerances of the quality grade (rule in gear-engineering's `te`),
    /// every tolerance at its limit (the worst case); `tolerance_sample`: the deviations of
    /// one pair drawn by the tolerance study's statistical model (`te.sample` names which);
    /// `fourier`: the coefficients below; `none`.
    pub model: TeSource,
    /// The drawn pair of `model = "tolerance_sample"` (kept but unused under another model, so
    /// that `--set te.model=grade` works on a case that names one).
    #[serde(default)]
    pub sample: Option<SampleSpec>,
    /// Harmonics of the grade-derived base-pitch sawtooth (1..=[`MAX_HARMONICS`]).
    #[serde(default)]
    pub harmonics: usize,
    /// Include the once-per-revolution runout Fr/2 of each gear in a grade-derived TE.
    #[serde(default)]
    pub include_runout: bool,
    /// Deviations to use instead of the grade's tolerances, µm.
    #[serde(default)]
    pub deviations_um: Option<GradeDeviations>,
    #[serde(default)]
    pub te_cos_m: Vec<f64>,
    #[serde(default)]
    pub te_sin_m: Vec<f64>,
    /// Extra pinion runout (m) and its phase (rad).
    #[serde(default)]
    pub runout1_amplitude_m: f64,
    #[serde(default)]
    pub runout1_phase_rad: f64,
    #[serde(default)]
    pub runout2_amplitude_m: f64,
    #[serde(default)]
    pub runout2_phase_rad: f64,
    /// Position deviation of each pinion tooth along the line of action, m.
    #[serde(default)]
    pub pitch_dev_m: Vec<f64>,
    /// Position deviation of each wheel tooth along the line of action, m, counted as a
    /// pinion tooth's (a pair's deviation is the sum of its two teeth's).
    #[serde(default)]
    pub gear_pitch_dev_m: Vec<f64>,
    /// A pitch-error scenario on the pinion (gear-engineering's `te::pitch_scenario`): tooth
    /// j's position deviation A·sin(2πj/z1) plus a seeded uniform random ±R, added to
    /// `pitch_dev_m`. A, µm (0: none).
    #[serde(default)]
    pub pitch_sinusoid_um: f64,
    /// R, µm (0: none).
    #[serde(default)]
    pub pitch_random_um: f64,
    /// The random part's seed.
    #[serde(default = "one")]
    pub pitch_seed: u64,
    /// Profile slope deviation of each pinion tooth (needs `mesh.law = "pairs"`): how much the
    /// tooth's contribution to its pair's separation grows from the start of the path of
    /// contact to its end, m.
    #[serde(default)]
    pub profile_slope_dev_m: Vec<f64>,
    /// The same of each wheel tooth, counted along the path as a pinion tooth's, m.
    #[serde(default)]
    pub gear_profile_slope_dev_m: Vec<f64>,
}

fn one() -> u64 {
    1
}

/// One pair of a tolerance study (`te.sample`): sample `index` of the study with `seed`, drawn
/// by gear-engineering's `tolerance` model at the case's ISO 1328 grade, exactly as
/// `gearkv montecarlo --seed SEED --samples SAMPLES --sampling SAMPLING` draws it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SampleSpec {
    pub seed: u64,
    pub index: u64,
    /// The study's N (a Latin-hypercube sample depends on it; a random one does not, and then
    /// it only has to exceed `index`); default `index + 1`.
    #[serde(default)]
    pub samples: Option<u64>,
    /// `random` (the default) or `lhs`.
    #[serde(default)]
    pub sampling: gear_engineering::tolerance::Sampling,
}

impl SampleSpec {
    /// The study's N: `samples`, or `index + 1`.
    pub fn samples(&self) -> u64 {
        self.samples.unwrap_or(self.index + 1)
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TeSource {
    Grade,
    ToleranceSample,
    Fourier,
    None,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshSpec {
    /// Half the backlash along the line of action, m.
    pub backlash_half_m: f64,
    /// Mesh damping ratio ζ (c = 2ζ√(K·m_e), K the law's mean stiffness with every pair
    /// loaded: k_mean on the lumped law, ∫₀^εα k_pair dσ on the pair law).
    pub damping_ratio: f64,
    /// Damping also inside the backlash gap (the seed thesis's eq. 9).
    #[serde(default = "yes")]
    pub damping_in_backlash: bool,
    /// The mesh law: `lumped` (one k(ψ) and one TE for the whole mesh, the default) or `pairs`
    /// (resolved per tooth pair: each pair's stiffness along its path, its own pitch
    /// deviations and contact loss, tip relief as geometry; needs the potential-energy
    /// stiffness model, from which the single-pair curve comes).
    #[serde(default)]
    pub law: MeshLaw,
    /// With the pair law: let tip corners touch beyond the nominal path of contact
    /// (premature contact before A, prolonged contact after E, from the tooth geometry), so
    /// that a pair's load grows and falls continuously (default true); false: the nominal
    /// path only, a pair whose deviation exceeds its relief entering with a force step.
    #[serde(default = "yes")]
    pub corner_contact: bool,
    /// With the pair law: how far a pair's flanks are apart at one end of the face when they
    /// touch at the other, µm (a helix slope mismatch plus misalignment, ISO 6336-1's Fβy;
    /// 0, the default: the whole face touches at once). A pair's contact line then grows with
    /// its overlap, so it takes up load without a step in its stiffness.
    #[serde(default)]
    pub face_mismatch_um: f64,
    /// The impact contact of `law = "impact"` (its defaults are the seed's ADAMS model).
    #[serde(default)]
    pub impact: ImpactSpec,
}

/// The impact-contact law (`mesh.law = "impact"`): rigid teeth touching through the ADAMS
/// IMPACT force per pair, K·δ^e plus a damping ramped in over the penetration depth (seed
/// 000 §3 and its table of contact parameters). Defaults: that table.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImpactSpec {
    /// K, N/mm^e (ADAMS units); None: Hertz 4/3·√R·E* from the pitch radii and the material
    /// (seed 000 eq. 12, `gear_engineering::contact`).
    #[serde(default)]
    pub stiffness_n_per_mm_e: Option<f64>,
    /// Force exponent e, 1 (seed 000: 1.5).
    #[serde(default = "impact_exponent")]
    pub exponent: f64,
    /// Largest contact damping c_max, N·s/mm (seed 000: 50).
    #[serde(default = "impact_damping")]
    pub damping_n_s_per_mm: f64,
    /// Penetration over which the damping ramps up to c_max, mm (seed 000: 0.1).
    #[serde(default = "impact_depth")]
    pub penetration_depth_mm: f64,
    /// The deepest pair penetration the FMU's internal step is sized for, as a multiple of a
    /// single pair's static penetration under the nominal load (numerics, not physics: a
    /// deeper pair stops the run with an error naming this key).
    #[serde(default = "impact_penetration_bound")]
    pub penetration_bound: f64,
}

fn impact_exponent() -> f64 {
    1.5
}
fn impact_damping() -> f64 {
    50.0
}
fn impact_depth() -> f64 {
    0.1
}
fn impact_penetration_bound() -> f64 {
    2.5
}

impl Default for ImpactSpec {
    fn default() -> Self {
        Self {
            stiffness_n_per_mm_e: None,
            exponent: impact_exponent(),
            damping_n_s_per_mm: impact_damping(),
            penetration_depth_mm: impact_depth(),
            penetration_bound: impact_penetration_bound(),
        }
    }
}

/// GearMesh's mesh law (`mesh.law`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeshLaw {
    #[default]
    Lumped,
    Pairs,
    /// The pair law's paths with the seed's ADAMS impact contact per pair ([`ImpactSpec`]).
    Impact,
}

impl MeshLaw {
    /// Whether the law is resolved per tooth pair (the pair law and the impact law).
    pub fn per_pair(self) -> bool {
        matches!(self, MeshLaw::Pairs | MeshLaw::Impact)
    }

    /// Its name in case files.
    pub fn name(self) -> &'static str {
        match self {
            MeshLaw::Lumped => "lumped",
            MeshLaw::Pairs => "pairs",
            MeshLaw::Impact => "impact",
        }
    }
}

fn yes() -> bool {
    true
}

/// Polar moments of inertia of pinion and gear.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case", deny_unknown_fields)]
pub enum InertiaSpec {
    Given {
        j1_kg_m2: f64,
        j2_kg_m2: f64,
    },
    /// Solid discs of the mean tooth diameter (da + df)/2 and the face width, from the
    /// material density, plus hub and shaft shares.
    Blank {
        #[serde(default)]
        extra_j1_kg_m2: f64,
        #[serde(default)]
        extra_j2_kg_m2: f64,
    },
    /// The blank discs scaled by one common factor (the hubs and shafts a drawing of the
    /// wheels alone does not show) so that the mesh mode of the pair's linearised train (the
    /// law in use linearised about the static load, in the case's drivetrain) is the given
    /// frequency, Hz, e.g. a measured or FE-computed torsional mesh mode: a calibration.
    BlankScaledToNaturalFrequency {
        natural_frequency_hz: f64,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DriveKind {
    /// Prescribed motor speed through the input shaft.
    SpeedSource,
    /// PI speed-controlled motor with its inertia.
    PiMotor,
    /// Balanced constant torques on the free pair (isolated mesh).
    ConstantTorque,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Start {
    /// In steady rotation at the operating speed, shafts pre-twisted by the nominal torque.
    AtSpeed,
    /// From rest: motor speed and load torque follow STEP ramps.
    Ramp,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LoadKind {
    /// The nominal gear torque T2 = T1·z2/z1 (STEP-ramped from 0 when starting from rest).
    Constant,
    /// T = c·ω with c chosen to give T2 at the operating speed.
    SpeedProportional,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DrivetrainSpec {
    pub drive: DriveKind,
    #[serde(default = "at_speed")]
    pub start: Start,
    /// STEP ramp of the motor speed, s (start = "ramp").
    #[serde(default)]
    pub speed_ramp_s: [f64; 2],
    /// STEP ramp of the load torque, s (start = "ramp").
    #[serde(default)]
    pub load_ramp_s: [f64; 2],
    #[serde(default)]
    pub motor_inertia_kg_m2: Option<f64>,
    /// N·m·s/rad
    #[serde(default)]
    pub kp_nm_s_per_rad: Option<f64>,
    /// N·m/rad
    #[serde(default)]
    pub ki_nm_per_rad: Option<f64>,
    #[serde(default)]
    pub torque_limit_nm: Option<f64>,
    #[serde(default)]
    pub input_shaft: Option<Shaft>,
    /// Gear to load; without it the load torque acts on the gear directly.
    #[serde(default)]
    pub output_shaft: Option<Shaft>,
    #[serde(default)]
    pub load_inertia_kg_m2: Option<f64>,
    #[serde(default = "constant_load")]
    pub load: LoadKind,
}

fn at_speed() -> Start {
    Start::AtSpeed
}
fn constant_load() -> LoadKind {
    LoadKind::Constant
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Operating {
    /// Pinion speed, r/min.
    pub pinion_speed_rpm: f64,
    /// Nominal pinion torque T1, N·m (give this or `gear_torque_nm`).
    #[serde(default)]
    pub pinion_torque_nm: Option<f64>,
    /// Nominal gear torque T2, N·m.
    #[serde(default)]
    pub gear_torque_nm: Option<f64>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Simulation {
    /// Master communication step, s.
    pub communication_step_s: f64,
    /// Give up on steady state after this time, s.
    pub max_time_s: f64,
    /// No steady-state check before this time, s.
    #[serde(default)]
    pub min_time_s: f64,
    /// Length of a Kv window in whole pinion revolutions.
    pub window_revolutions: u32,
    /// Steady when two consecutive windows' peak and mean force differ by less than this
    /// fraction.
    pub steady_tolerance: f64,
    /// Default stop time of `gearkv run`, s.
    #[serde(default)]
    pub run_time_s: Option<f64>,
    /// Stop a Kv run after this much wall-clock time, s (`gearkv kv --max-wall`; none: no limit).
    #[serde(default)]
    pub max_wall_s: Option<f64>,
    /// Internal step of GearMesh.fmu as fractions of the mesh and natural periods.
    #[serde(default = "fraction_mesh")]
    pub step_fraction_mesh: f64,
    #[serde(default = "fraction_natural")]
    pub step_fraction_natural: f64,
    /// Give every stage with `[supports]` its lateral degrees of freedom (false: rigid
    /// bearings everywhere, the torsional-only model of the same case).
    #[serde(default = "yes")]
    pub lateral_dofs: bool,
}

fn fraction_mesh() -> f64 {
    STEP_FRACTION_MESH_DEFAULT
}

fn fraction_natural() -> f64 {
    STEP_FRACTION_NATURAL_DEFAULT
}

pub(super) type Invalid = (String, String);

pub(super) fn require(
    key: &str,
    ok: bool,
    value: impl std::fmt::Display,
    allowed: &str,
) -> Result<(), Invalid> {
    if ok {
        Ok(())
    } else {
        Err((
            key.to_string(),
            format!("{value} is not allowed: {allowed}"),
        ))
    }
}

pub(super) fn positive(key: &str, v: f64) -> Result<(), Invalid> {
    require(
        key,
        v.is_finite() && v > 0.0,
        v,
        "must be a finite number > 0",
    )
}

pub(super) fn non_negative(key: &str, v: f64) -> Result<(), Invalid> {
    require(
        key,
        v.is_finite() && v >= 0.0,
        v,
        "must be a finite number >= 0",
    )
}

impl Case {
    /// Range checks beyond the schema; the error names the dotted key.
    pub fn validate(&self) -> Result<(), Invalid> {
        self.validate_supports()?;
        self.validate_friction()?;
        self.validate_stages()?;
        self.validate_pair_and_material()?;
        self.validate_stiffness()?;
        self.validate_te()?;
        self.validate_mesh()?;
        self.validate_inertia()?;
        self.validate_drivetrain()?;
        self.validate_operating()?;
        self.validate_simulation()?;
        if let Some(s) = &self.structure {
            s.validate(1 + self.stage.len())?;
        }
        Ok(())
    }

    /// Checks the lateral supports: masses and bearings.
    fn validate_supports(&self) -> Result<(), Invalid> {
        if let Some(s) = &self.supports {
            for (key, m) in [
                ("supports.pinion_mass_kg", s.pinion_mass_kg),
                ("supports.gear_mass_kg", s.gear_mass_kg),
            ] {
                if let Some(m) = m {
                    positive(key, m)?;
                }
            }
            for (name, b) in [
                ("pinion_bearing", &s.pinion_bearing),
                ("gear_bearing", &s.gear_bearing),
            ] {
                positive(
                    &format!("supports.{name}.stiffness_x_n_per_m"),
                    b.stiffness_x_n_per_m,
                )?;
                positive(
                    &format!("supports.{name}.stiffness_y_n_per_m"),
                    b.stiffness_y_n_per_m,
                )?;
                non_negative(
                    &format!("supports.{name}.damping_x_n_s_per_m"),
                    b.damping_x_n_s_per_m,
                )?;
                non_negative(
                    &format!("supports.{name}.damping_y_n_s_per_m"),
                    b.damping_y_n_s_per_m,
                )?;
            }
        }
        Ok(())
    }

    /// Checks the flank friction coefficient.
    fn validate_friction(&self) -> Result<(), Invalid> {
        if let Some(f) = &self.friction {
            let max = gearmesh_model::limits::FRICTION_COEFFICIENT_MAX;
            require(
                "friction.coefficient",
                f.coefficient.is_finite() && (0.0..=max).contains(&f.coefficient),
                f.coefficient,
                &format!("must be in [0, {max}] (lubricated steel flanks: 0.03-0.1)"),
            )?;
        }
        Ok(())
    }

    /// Checks the further stages' shafts.
    fn validate_stages(&self) -> Result<(), Invalid> {
        // Stage K (as gearkv numbers meshes: 1 the case's own pair) is `[[stage]]` table K − 1.
        for (k, st) in (2..).zip(&self.stage) {
            positive(
                &format!("stage[{k}].shaft.stiffness_nm_per_rad"),
                st.shaft.stiffness_nm_per_rad,
            )?;
            non_negative(
                &format!("stage[{k}].shaft.damping_nm_s_per_rad"),
                st.shaft.damping_nm_s_per_rad,
            )?;
        }
        Ok(())
    }

    /// Checks the helix angle, the material and its ISO 1328 grade.
    fn validate_pair_and_material(&self) -> Result<(), Invalid> {
        // gear-engineering's GearPair accepts β ≤ 45° (ISO 6336's scope); the case format keeps
        // below it, where the transverse section of the thin-slice stiffness stays well posed.
        require(
            "pair.helix_angle_deg",
            (0.0..45.0).contains(&self.pair.helix_angle_deg),
            self.pair.helix_angle_deg,
            "must be in [0, 45) degrees (0: spur)",
        )?;
        let m = &self.material;
        positive("material.youngs_modulus_mpa", m.youngs_modulus_mpa)?;
        require(
            "material.poisson_ratio",
            (0.0..0.5).contains(&m.poisson_ratio),
            m.poisson_ratio,
            "must be in [0, 0.5)",
        )?;
        positive("material.density_kg_per_m3", m.density_kg_per_m3)?;
        match m.iso1328_edition {
            gear_engineering::iso1328::Edition::Y2013 => require(
                "material.iso1328_grade",
                gear_engineering::iso1328::y2013::CLASSES.contains(&m.iso1328_grade),
                m.iso1328_grade,
                "must be in 1..=11 (ISO 1328-1:2013's flank tolerance classes; iso1328_edition = 1995 for grade 12)",
            )?,
            gear_engineering::iso1328::Edition::Y1995 => require(
                "material.iso1328_grade",
                (1..=12).contains(&m.iso1328_grade),
                m.iso1328_grade,
                "must be in 1..=12",
            )?,
        }
        let (lo, hi) = gear_engineering::tolerance::PROCESS_CAPABILITY_RANGE;
        require(
            "material.process_capability_cp",
            (lo..=hi).contains(&m.process_capability_cp),
            m.process_capability_cp,
            &format!("must be in [{lo}, {hi}] (σ = T/(3·Cp))"),
        )?;
        Ok(())
    }

    /// Checks the mesh stiffness model.
    fn validate_stiffness(&self) -> Result<(), Invalid> {
        match &self.stiffness {
            StiffnessModel::PotentialEnergy {
                harmonics,
                tip_relief,
                tip_relief_design,
                ..
            } => {
                require(
                    "stiffness.harmonics",
                    (1..=MAX_N).contains(harmonics),
                    harmonics,
                    &format!("must be in 1..={MAX_N} (GearMesh.fmu's limit)"),
                )?;
                require(
                    "stiffness.tip_relief_design",
                    !(tip_relief.is_some() && tip_relief_design.is_some()),
                    "both",
                    "give tip_relief or tip_relief_design, not both",
                )?;
            }
            StiffnessModel::Fourier {
                k_mean_n_per_m,
                k_cos_n_per_m,
                k_sin_n_per_m,
            } => {
                positive("stiffness.k_mean_n_per_m", *k_mean_n_per_m)?;
                require(
                    "stiffness.k_cos_n_per_m",
                    k_cos_n_per_m.len() <= MAX_N,
                    k_cos_n_per_m.len(),
                    &format!("at most {MAX_N} harmonics"),
                )?;
                require(
                    "stiffness.k_sin_n_per_m",
                    k_sin_n_per_m.len() <= MAX_N,
                    k_sin_n_per_m.len(),
                    &format!("at most {MAX_N} harmonics"),
                )?;
            }
        }
        Ok(())
    }

    /// Checks the transmission error and the per-tooth deviations.
    fn validate_te(&self) -> Result<(), Invalid> {
        let te = &self.te;
        if te.model == TeSource::ToleranceSample {
            let Some(sample) = te.sample else {
                return Err((
                    "te.sample".to_string(),
                    "is missing: te.model = \"tolerance_sample\" needs the pair, e.g. sample = { seed = 1, index = 0 }".to_string(),
                ));
            };
            let lhs = sample.sampling == gear_engineering::tolerance::Sampling::Lhs;
            if lhs && sample.samples.is_none() {
                return Err((
                    "te.sample".to_string(),
                    "needs samples = N with sampling = \"lhs\": a Latin-hypercube sample depends on the study's N".to_string(),
                ));
            }
            if let Some(n) = sample.samples.filter(|n| sample.index >= *n) {
                return Err((
                    "te.sample".to_string(),
                    format!(
                        "index {} is not a sample of a study of samples = {n} (0…{})",
                        sample.index,
                        n.saturating_sub(1)
                    ),
                ));
            }
            require(
                "te.harmonics",
                te.harmonics <= MAX_N,
                te.harmonics,
                &format!(
                    "must be in 1..={MAX_N} (or 0: {DEFAULT_TE_HARMONICS}) for a drawn pair's TE"
                ),
            )?;
        }
        if te.model == TeSource::Grade {
            require(
                "te.harmonics",
                (1..=MAX_N).contains(&te.harmonics),
                te.harmonics,
                &format!("must be in 1..={MAX_N} for a grade-derived TE"),
            )?;
        }
        require(
            "te.te_cos_m",
            te.te_cos_m.len() <= MAX_N,
            te.te_cos_m.len(),
            &format!("at most {MAX_N} harmonics"),
        )?;
        require(
            "te.te_sin_m",
            te.te_sin_m.len() <= MAX_N,
            te.te_sin_m.len(),
            &format!("at most {MAX_N} harmonics"),
        )?;
        non_negative("te.runout1_amplitude_m", te.runout1_amplitude_m)?;
        for (key, v) in [
            ("te.pitch_sinusoid_um", te.pitch_sinusoid_um),
            ("te.pitch_random_um", te.pitch_random_um),
        ] {
            require(
                key,
                v.is_finite() && (0.0..=1000.0).contains(&v),
                v,
                "must be in [0, 1000] µm",
            )?;
        }
        require(
            "te.pitch_sinusoid_um",
            (te.pitch_sinusoid_um == 0.0 && te.pitch_random_um == 0.0)
                || self.pair.z1 <= MAX_PITCH_TEETH,
            self.pair.z1,
            &format!("a pitch scenario needs z1 <= {MAX_PITCH_TEETH} (GearMesh.fmu's limit)"),
        )?;
        non_negative("te.runout2_amplitude_m", te.runout2_amplitude_m)?;
        // Per-tooth values: one per tooth or none; the profile deviations act in the pair
        // law alone.
        let (z1, z2) = (self.pair.z1, self.pair.z2);
        for (key, v, (z, z_name, gear), profile) in [
            (
                "te.pitch_dev_m",
                &te.pitch_dev_m,
                (z1, "z1", "pinion"),
                false,
            ),
            (
                "te.gear_pitch_dev_m",
                &te.gear_pitch_dev_m,
                (z2, "z2", "wheel"),
                false,
            ),
            (
                "te.profile_slope_dev_m",
                &te.profile_slope_dev_m,
                (z1, "z1", "pinion"),
                true,
            ),
            (
                "te.gear_profile_slope_dev_m",
                &te.gear_profile_slope_dev_m,
                (z2, "z2", "wheel"),
                true,
            ),
        ] {
            require(
                key,
                v.is_empty() || v.len() == z as usize,
                v.len(),
                &format!("needs one value per {gear} tooth ({z_name}) or none"),
            )?;
            require(
                key,
                v.len() <= MAX_PITCH_TEETH as usize,
                v.len(),
                &format!("at most {MAX_PITCH_TEETH} teeth (GearMesh.fmu's limit)"),
            )?;
            if !profile {
                continue;
            }
            require(
                key,
                v.iter().all(|x| x.is_finite()),
                "a value",
                "must be finite numbers",
            )?;
            require(
                key,
                v.iter().all(|&x| x == 0.0) || self.mesh.law.per_pair(),
                "given",
                "a per-tooth profile deviation needs mesh.law = \"pairs\" (the lumped law has one k(psi) and TE for the whole mesh)",
            )?;
        }
        Ok(())
    }

    /// Checks the mesh law and what it allows.
    fn validate_mesh(&self) -> Result<(), Invalid> {
        non_negative("mesh.backlash_half_m", self.mesh.backlash_half_m)?;
        require(
            "mesh.law",
            self.mesh.law == MeshLaw::Lumped
                || matches!(self.stiffness, StiffnessModel::PotentialEnergy { .. }),
            format!("\"{}\"", self.mesh.law.name()),
            "needs stiffness.model = \"potential_energy\" (the single-pair stiffness and the path come from it)",
        )?;
        require(
            "mesh.law",
            self.mesh.law == MeshLaw::Lumped || self.pair.helix_angle_deg == 0.0,
            format!("\"{}\"", self.mesh.law.name()),
            &format!(
                "the tooth-pair-resolved law is for spur pairs only, and pair.helix_angle_deg = {}: a helical pair's contact lines span several roll positions across the face, so one single-pair curve along the path does not describe a tooth pair; use mesh.law = \"lumped\" (the helical k(ψ) by the thin-slice model)",
                self.pair.helix_angle_deg
            ),
        )?;
        require(
            "mesh.damping_ratio",
            (0.0..=1.0).contains(&self.mesh.damping_ratio),
            self.mesh.damping_ratio,
            "must be in [0, 1]",
        )?;
        let mismatch_max_um = gearmesh_model::limits::FACE_MISMATCH_MAX_M * 1e6;
        require(
            "mesh.face_mismatch_um",
            (0.0..=mismatch_max_um).contains(&self.mesh.face_mismatch_um),
            self.mesh.face_mismatch_um,
            &format!("must be in [0, {mismatch_max_um}] µm"),
        )?;
        require(
            "mesh.face_mismatch_um",
            self.mesh.face_mismatch_um == 0.0 || self.mesh.law == MeshLaw::Pairs,
            self.mesh.face_mismatch_um,
            &format!(
                "must be 0 with mesh.law = \"{}\": the face's contact is resolved per tooth pair on the pair law only (the lumped law has one mesh stiffness, the impact law rigid teeth touching at a point)",
                self.mesh.law.name()
            ),
        )?;
        if self.mesh.law == MeshLaw::Impact {
            let i = &self.mesh.impact;
            if let Some(k) = i.stiffness_n_per_mm_e {
                positive("mesh.impact.stiffness_n_per_mm_e", k)?;
            }
            let (lo, hi) = (
                gearmesh_model::limits::IMPACT_EXPONENT_MIN,
                gearmesh_model::limits::IMPACT_EXPONENT_MAX,
            );
            require(
                "mesh.impact.exponent",
                (lo..=hi).contains(&i.exponent),
                i.exponent,
                &format!("must be in [{lo}, {hi}]"),
            )?;
            require(
                "mesh.impact.exponent",
                i.stiffness_n_per_mm_e.is_some() || i.exponent == 1.5,
                i.exponent,
                "Hertz's K = 4/3·sqrt(R)·E* (the default stiffness) is for the exponent 1.5: give mesh.impact.stiffness_n_per_mm_e with another exponent",
            )?;
            non_negative("mesh.impact.damping_n_s_per_mm", i.damping_n_s_per_mm)?;
            positive("mesh.impact.penetration_depth_mm", i.penetration_depth_mm)?;
            require(
                "mesh.impact.penetration_bound",
                i.penetration_bound.is_finite() && i.penetration_bound >= 1.0,
                i.penetration_bound,
                "must be >= 1 (a multiple of one pair's static penetration)",
            )?;
        }
        Ok(())
    }

    /// Checks the gear inertias.
    fn validate_inertia(&self) -> Result<(), Invalid> {
        match &self.inertia {
            InertiaSpec::Given { j1_kg_m2, j2_kg_m2 } => {
                positive("inertia.j1_kg_m2", *j1_kg_m2)?;
                positive("inertia.j2_kg_m2", *j2_kg_m2)?;
            }
            InertiaSpec::Blank {
                extra_j1_kg_m2,
                extra_j2_kg_m2,
            } => {
                non_negative("inertia.extra_j1_kg_m2", *extra_j1_kg_m2)?;
                non_negative("inertia.extra_j2_kg_m2", *extra_j2_kg_m2)?;
            }
            InertiaSpec::BlankScaledToNaturalFrequency {
                natural_frequency_hz,
            } => positive("inertia.natural_frequency_hz", *natural_frequency_hz)?,
        }
        Ok(())
    }

    /// Checks the drive, the shafts and the ramps.
    fn validate_drivetrain(&self) -> Result<(), Invalid> {
        let d = &self.drivetrain;
        if d.drive != DriveKind::ConstantTorque {
            let input = d.input_shaft.ok_or((
                "drivetrain.input_shaft".to_string(),
                "is required for this drive".to_string(),
            ))?;
            positive(
                "drivetrain.input_shaft.stiffness_nm_per_rad",
                input.stiffness_nm_per_rad,
            )?;
            non_negative(
                "drivetrain.input_shaft.damping_nm_s_per_rad",
                input.damping_nm_s_per_rad,
            )?;
            if let Some(o) = d.output_shaft {
                positive(
                    "drivetrain.output_shaft.stiffness_nm_per_rad",
                    o.stiffness_nm_per_rad,
                )?;
                non_negative(
                    "drivetrain.output_shaft.damping_nm_s_per_rad",
                    o.damping_nm_s_per_rad,
                )?;
                positive(
                    "drivetrain.load_inertia_kg_m2",
                    d.load_inertia_kg_m2.unwrap_or(f64::NAN),
                )?;
            } else if d.load_inertia_kg_m2.is_some() {
                return Err(("drivetrain.load_inertia_kg_m2".into(), "without an output_shaft the load torque acts on the gear directly: leave the load inertia out (add it to the gear's)".into()));
            }
        }
        if d.drive == DriveKind::PiMotor {
            positive(
                "drivetrain.motor_inertia_kg_m2",
                d.motor_inertia_kg_m2.unwrap_or(f64::NAN),
            )?;
            non_negative(
                "drivetrain.kp_nm_s_per_rad",
                d.kp_nm_s_per_rad.unwrap_or(f64::NAN),
            )?;
            non_negative(
                "drivetrain.ki_nm_per_rad",
                d.ki_nm_per_rad.unwrap_or(f64::NAN),
            )?;
            positive(
                "drivetrain.torque_limit_nm",
                d.torque_limit_nm.unwrap_or(f64::NAN),
            )?;
        }
        if d.start == Start::Ramp {
            for (key, [a, b]) in [
                ("drivetrain.speed_ramp_s", d.speed_ramp_s),
                ("drivetrain.load_ramp_s", d.load_ramp_s),
            ] {
                require(
                    key,
                    a.is_finite() && b.is_finite() && 0.0 <= a && a <= b,
                    format!("[{a}, {b}]"),
                    "must be [start, end] with 0 <= start <= end",
                )?;
            }
        }
        Ok(())
    }

    /// Checks the operating point.
    fn validate_operating(&self) -> Result<(), Invalid> {
        let o = &self.operating;
        positive("operating.pinion_speed_rpm", o.pinion_speed_rpm)?;
        match (o.pinion_torque_nm, o.gear_torque_nm) {
            (Some(t), None) => require(
                "operating.pinion_torque_nm",
                t.is_finite() && t != 0.0,
                t,
                "must be finite and non-zero",
            )?,
            (None, Some(t)) => require(
                "operating.gear_torque_nm",
                t.is_finite() && t != 0.0,
                t,
                "must be finite and non-zero",
            )?,
            _ => {
                return Err((
                    "operating".into(),
                    "give exactly one of pinion_torque_nm and gear_torque_nm".into(),
                ))
            }
        }
        Ok(())
    }

    /// Checks the run's time limits, steady-state rule and step.
    fn validate_simulation(&self) -> Result<(), Invalid> {
        let s = &self.simulation;
        positive("simulation.communication_step_s", s.communication_step_s)?;
        positive("simulation.max_time_s", s.max_time_s)?;
        non_negative("simulation.min_time_s", s.min_time_s)?;
        require(
            "simulation.min_time_s",
            s.min_time_s < s.max_time_s,
            s.min_time_s,
            "must be below max_time_s",
        )?;
        require(
            "simulation.window_revolutions",
            s.window_revolutions >= 1,
            s.window_revolutions,
            "must be >= 1",
        )?;
        require(
            "simulation.steady_tolerance",
            s.steady_tolerance > 0.0 && s.steady_tolerance < 0.5,
            s.steady_tolerance,
            "must be in (0, 0.5)",
        )?;
        if let Some(t) = s.max_wall_s {
            positive("simulation.max_wall_s", t)?;
        }
        if let Some(t) = s.run_time_s {
            positive("simulation.run_time_s", t)?;
        }
        for (key, v) in [
            ("simulation.step_fraction_mesh", s.step_fraction_mesh),
            ("simulation.step_fraction_natural", s.step_fraction_natural),
        ] {
            require(
                key,
                (STEP_FRACTION_MIN..=STEP_FRACTION_MAX).contains(&v),
                v,
                &gearmesh_model::limits::step_fraction_allowed(),
            )?;
        }
        Ok(())
    }
}
