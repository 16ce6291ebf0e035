//! The model's parameters, checked for physical sense.

use serde::{Deserialize, Serialize};

use crate::excitation::{Excitation, FourierSeries, Runout};
use crate::limits;
use crate::pairs::PairMesh;
use crate::parameters as p;
use crate::ports::Port;
use crate::supports::{Friction, FrictionInput, Supports, SupportsInput};
use crate::tabulated::TabulatedExcitation;

/// The pair's equivalent mass along the line of action, m_e = J1·J2/(J1·rb2² + J2·rb1²), kg
/// (inertias kg·m², base radii m).
pub fn equivalent_mass_kg(j1: f64, j2: f64, rb1: f64, rb2: f64) -> f64 {
    j1 * j2 / (j1 * rb2 * rb2 + j2 * rb1 * rb1)
}

/// The mesh damping coefficient of a damping ratio ζ, c = 2ζ·√(K·m_e), N·s/m (K N/m, m_e
/// kg). One rule for both laws: K is the law's mean mesh stiffness with every pair loaded,
/// k_mean on the lumped law (which bakes the relief into it at the nominal load) and
/// ∫₀^εα k_pair dσ on the pair law ([`crate::PairMesh::k_mean`], relief as geometry): ζ is
/// then the damping ratio of the unrelieved mesh's mode.
pub fn damping_from_ratio(damping_ratio: f64, k_mean_n_per_m: f64, equivalent_mass: f64) -> f64 {
    2.0 * damping_ratio * (k_mean_n_per_m * equivalent_mass).sqrt()
}

/// A parameter outside what is physical or supported; the message names the variable, its
/// value and the allowed range.
#[derive(Debug, Clone, thiserror::Error)]
#[error("{name} = {value} {unit}: {allowed}")]
pub struct ParamError {
    pub name: String,
    pub value: String,
    pub unit: &'static str,
    pub allowed: String,
}

pub(crate) fn err(
    name: impl Into<String>,
    value: impl ToString,
    unit: &'static str,
    allowed: impl Into<String>,
) -> ParamError {
    ParamError {
        name: name.into(),
        value: value.to_string(),
        unit,
        allowed: allowed.into(),
    }
}

/// The tooth-pair-resolved mesh law as given ([`crate::PairMesh`], unchecked): curves
/// sampled uniformly along the path of contact, σ_i = εα·i/(N − 1) mesh cycles after a pair's
/// entry. Elements beyond a count must be 0, as for the other arrays.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PairLawInput {
    /// Contact ratio εα, 1: in (1, 3).
    pub contact_ratio: f64,
    /// Single-pair stiffness samples given, count
    /// ([`limits::MIN_PAIR_SAMPLES`]..=[`limits::MAX_PAIR_SAMPLES`]).
    pub k_pair_samples: i32,
    /// Single-pair stiffness k_pair(σ_i), N/m: ≥ 0 at the ends, > 0 inside.
    pub k_pair_n_per_m: Vec<f64>,
    /// Tip-relief samples given, count (0: no relief, else as `k_pair_samples`).
    pub relief_samples: i32,
    /// Relief e_relief(σ_i), an extra separation of the pair's flanks, m: ≥ 0.
    pub relief_m: Vec<f64>,
    /// Mesh cycles the path extends before its nominal start A (premature contact at the
    /// gear's tip corner), ≥ 0: the samples then lie on [−entry, εα + exit].
    #[serde(default)]
    pub entry_extension: f64,
    /// Mesh cycles the path extends after its nominal end E (prolonged contact at the
    /// pinion's tip corner), ≥ 0.
    #[serde(default)]
    pub exit_extension: f64,
    /// The mismatch of every pair's flanks across the face, m: in
    /// [0, [`limits::FACE_MISMATCH_MAX_M`]] (0: the flanks meet along the face at once);
    /// linear law only ([`crate::pairs::face_contact`]).
    #[serde(default)]
    pub face_mismatch_m: f64,
    /// The impact-contact law of the seed's ADAMS model (None: each pair is the linear spring
    /// k_pair(σ)); k_pair is then still checked but carries no force.
    #[serde(default)]
    pub impact: Option<crate::ImpactInput>,
}

/// The parameters as given, unchecked, in SI units; [`Params::new`] checks them. Integers stay
/// signed so that a negative count is reported rather than wrapped. Array element `i` (from 0)
/// is the FMU's `name[i+1]`; elements missing from a shorter `Vec` are 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ParamsInput {
    /// Pinion polar moment of inertia, kg·m².
    pub j1_kg_m2: f64,
    /// Gear polar moment of inertia, kg·m².
    pub j2_kg_m2: f64,
    /// Pinion base-circle radius, m.
    pub rb1_m: f64,
    /// Gear base-circle radius, m.
    pub rb2_m: f64,
    /// Pinion teeth.
    pub z1: i32,
    /// Gear teeth.
    pub z2: i32,
    /// Mean mesh stiffness, N/m.
    pub k_mean_n_per_m: f64,
    /// Stiffness harmonics used, count (0..=[`limits::MAX_HARMONICS`]).
    pub k_harmonics: i32,
    /// Stiffness coefficients of cos nψ, N/m.
    pub k_cos_n_per_m: Vec<f64>,
    /// Stiffness coefficients of sin nψ, N/m.
    pub k_sin_n_per_m: Vec<f64>,
    /// TE harmonics used, count (0..=[`limits::MAX_HARMONICS`]).
    pub te_harmonics: i32,
    /// TE coefficients of cos nψ, m.
    pub te_cos_m: Vec<f64>,
    /// TE coefficients of sin nψ, m.
    pub te_sin_m: Vec<f64>,
    /// Pinion once-per-revolution TE amplitude, m.
    pub runout1_amplitude_m: f64,
    /// Pinion runout phase, rad.
    pub runout1_phase_rad: f64,
    /// Gear once-per-revolution TE amplitude, m.
    pub runout2_amplitude_m: f64,
    /// Gear runout phase, rad.
    pub runout2_phase_rad: f64,
    /// Number of pinion teeth whose deviations `pitch_dev_m` gives, teeth (0..=128; a
    /// non-zero deviation beyond it is refused).
    pub pitch_teeth: i32,
    /// Position deviation of each pinion tooth along the line of action, m (all 0: none).
    pub pitch_dev_m: Vec<f64>,
    /// Number of gear teeth whose deviations `gear_pitch_dev_m` gives, teeth (0..=128).
    pub gear_pitch_teeth: i32,
    /// Position deviation of each gear tooth along the line of action, m (all 0: none),
    /// counted as a pinion tooth's is (positive adds to the TE: the pair carries load later).
    pub gear_pitch_dev_m: Vec<f64>,
    /// Half backlash b, m.
    pub backlash_half_m: f64,
    /// Mesh damping ratio ζ, 1 (used when `use_damping_ratio`).
    pub damping_ratio: f64,
    /// Mesh damping coefficient c, N·s/m (used when not `use_damping_ratio`).
    pub mesh_damping_n_s_per_m: f64,
    /// c = 2ζ·√(k_mean·m_e) (true) or c = `mesh_damping_n_s_per_m` (false).
    pub use_damping_ratio: bool,
    /// Whether c·ẋ acts inside the backlash gap too.
    pub damping_in_backlash: bool,
    /// Largest internal step as a fraction of the mesh period, 1.
    pub step_fraction_mesh: f64,
    /// Largest internal step as a fraction of the mesh's natural period, 1.
    pub step_fraction_natural: f64,
    /// Most internal steps in one communication step, count.
    pub max_substeps: i32,
    /// The pinion's shaft to its drive side (stiffness 0: none; τ1 is the torque input only).
    pub shaft1: Port,
    /// The gear's shaft to its load side (stiffness 0: none).
    pub shaft2: Port,
    /// The tooth-pair-resolved mesh law (None: the lumped law). With it the per-tooth
    /// deviations `pitch_dev_m`, `gear_pitch_dev_m` act per pair, unblended; the stiffness
    /// series `k_mean`, `k_cos`, `k_sin` is still checked but the force does not use it, and a
    /// damping ratio refers to the pair law's mean stiffness.
    #[serde(default)]
    pub pair_law: Option<PairLawInput>,
    /// The gears' lateral degrees of freedom on their bearings (None: rigid bearings, the
    /// torsional model).
    #[serde(default)]
    pub supports: Option<SupportsInput>,
    /// Flank friction (None or μ = 0: none).
    #[serde(default)]
    pub friction: Option<FrictionInput>,
    /// Base helix angle βb of a helical pair, rad (0: spur): the mesh force F is the
    /// transverse component, the axial one F·tan βb is reported.
    #[serde(default)]
    pub helix_angle_base_rad: f64,
    /// Profile slope deviation of each pinion tooth (the pair law only): how much the tooth's
    /// contribution to its pair's separation grows from the start of the path of contact to
    /// its end, m (all 0: none); as many as `pitch_teeth` says.
    #[serde(default)]
    pub profile_dev_m: Vec<f64>,
    /// The same of each gear tooth, counted along the path as a pinion tooth's, m; as many as
    /// `gear_pitch_teeth` says.
    #[serde(default)]
    pub gear_profile_dev_m: Vec<f64>,
}

/// Everything the equations need, in SI units.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Params {
    /// kg·m²
    pub j1: f64,
    /// kg·m²
    pub j2: f64,
    /// 1/J1 and 1/J2, 1/(kg·m²): the equations of motion multiply rather than divide.
    pub inv_j: [f64; 2],
    /// m
    pub rb1: f64,
    /// m
    pub rb2: f64,
    /// The excitation, tabulated (its series through `Deref`).
    pub excitation: TabulatedExcitation,
    /// Half backlash b, m.
    pub backlash_half: f64,
    /// Mesh damping coefficient c, N·s/m.
    pub damping: f64,
    /// Whether c·ẋ acts inside the backlash gap (seed eq. 9) or only in contact.
    pub damping_in_backlash: bool,
    /// Equivalent mass along the line of action, m_e = J1·J2/(J1·rb2² + J2·rb1²), kg.
    pub equivalent_mass: f64,
    /// Smallest and largest k(ψ) over a mesh cycle (with the pair law: of Σ_j k_pair(σ_j)),
    /// N/m.
    pub stiffness_range: (f64, f64),
    /// 1
    pub step_fraction_mesh: f64,
    /// 1
    pub step_fraction_natural: f64,
    /// count
    pub max_substeps: u64,
    /// The port shafts of pinion and gear.
    pub shaft1: Port,
    pub shaft2: Port,
    /// Fastest natural rate of a port shaft on its gear, √(k/J), rad/s (0 without shafts).
    pub port_natural_rate: f64,
    /// Fastest damping rate of a port shaft on its gear, c/J, 1/s.
    pub port_damping_rate: f64,
    /// The tooth-pair-resolved mesh law (None: the lumped law). It holds the per-tooth
    /// deviations then, and the excitation only the TE series and the runouts.
    #[serde(default)]
    pub pair_law: Option<PairMesh>,
    /// The lateral degrees of freedom (None: rigid bearings).
    #[serde(default)]
    pub supports: Option<Supports>,
    /// Flank friction (None: none).
    #[serde(default)]
    pub friction: Option<Friction>,
    /// tan βb, 1: the axial force is F·tan βb.
    #[serde(default)]
    pub tan_helix_base: f64,
}

/// `name[i+1]`, the FMU's name of array element `i`.
fn element(name: &str, i: usize) -> String {
    format!("{name}[{}]", i + 1)
}

pub(crate) fn positive(name: &str, x: f64, unit: &'static str) -> Result<f64, ParamError> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(err(name, x, unit, "must be a finite number > 0"))
    }
}

pub(crate) fn non_negative(name: &str, x: f64, unit: &'static str) -> Result<f64, ParamError> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(err(name, x, unit, "must be a finite number >= 0"))
    }
}

fn finite(name: &str, x: f64, unit: &'static str) -> Result<f64, ParamError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(err(name, x, unit, "must be a finite number"))
    }
}

/// `x` if it is a finite number in [0, `max`], else the error saying what is `allowed`.
fn up_to(
    name: &str,
    x: f64,
    unit: &'static str,
    max: f64,
    allowed: String,
) -> Result<f64, ParamError> {
    if x.is_finite() && (0.0..=max).contains(&x) {
        Ok(x)
    } else {
        Err(err(name, x, unit, allowed))
    }
}

fn harmonics(name: &str, n: i32) -> Result<usize, ParamError> {
    count(name, n, limits::MAX_HARMONICS, "harmonics supported")
}

/// A count parameter in `0..=max`.
fn count(name: &str, n: i32, max: u32, what: &str) -> Result<usize, ParamError> {
    if (0..=max as i32).contains(&n) {
        Ok(n as usize)
    } else {
        Err(err(name, n, "", format!("must be in 0..={max} ({what})")))
    }
}

/// The first `n` elements of a coefficient array; a non-zero element beyond `n` is refused
/// rather than silently ignored.
fn coefficients(
    name: &str,
    array: &[f64],
    n: usize,
    count_name: &str,
    unit: &'static str,
) -> Result<Vec<f64>, ParamError> {
    let mut out = Vec::with_capacity(n);
    for (i, &x) in array.iter().enumerate() {
        if !x.is_finite() {
            return Err(err(element(name, i), x, unit, "must be a finite number"));
        }
        if i < n {
            out.push(x);
        } else if x != 0.0 {
            return Err(err(element(name, i), x, unit, format!("is set but {count_name} = {n}: raise {count_name} to at least {} or set it to 0", i + 1)));
        }
    }
    out.resize(n, 0.0);
    Ok(out)
}

fn teeth(name: &str, z: i32) -> Result<u32, ParamError> {
    let min = limits::MIN_TEETH;
    if z >= min as i32 {
        Ok(z as u32)
    } else {
        Err(err(name, z, "teeth", format!("must be >= {min}")))
    }
}

fn fraction(name: &str, x: f64) -> Result<f64, ParamError> {
    if x.is_finite() && (limits::STEP_FRACTION_MIN..=limits::STEP_FRACTION_MAX).contains(&x) {
        Ok(x)
    } else {
        Err(err(name, x, "1", limits::step_fraction_allowed()))
    }
}

/// One gear's pitch deviations (array `name`, of the gear `teeth_name` = `z` teeth): empty
/// when all are 0, else one per tooth.
fn tooth_deviations(
    array: &[f64],
    z: u32,
    (name, teeth_name, gear): (&str, &str, &str),
) -> Result<Vec<f64>, ParamError> {
    for (i, &x) in array.iter().enumerate() {
        let name = || element(name, i);
        if !x.is_finite() {
            return Err(err(name(), x, "m", "must be a finite number"));
        }
        if i >= z as usize && x != 0.0 {
            return Err(err(
                name(),
                x,
                "m",
                format!("is set but the {gear} has only {teeth_name} = {z} teeth"),
            ));
        }
    }
    let given = &array[..array.len().min(z as usize)];
    if given.iter().all(|&x| x == 0.0) {
        return Ok(Vec::new());
    }
    let max = limits::MAX_PITCH_TEETH;
    if z > max {
        return Err(err(
            teeth_name,
            z,
            "teeth",
            format!("pitch deviations are supported for at most {max} teeth"),
        ));
    }
    Ok((0..z as usize)
        .map(|i| array.get(i).copied().unwrap_or(0.0))
        .collect())
}

/// The first `teeth` (a count parameter) elements of a gear's deviation array.
fn given_pitch(
    array: &[f64],
    teeth: i32,
    (name, count_name): (&str, &str),
) -> Result<Vec<f64>, ParamError> {
    let n = count(
        count_name,
        teeth,
        limits::MAX_PITCH_TEETH,
        "teeth whose deviations can be given",
    )?;
    coefficients(name, array, n, count_name, "m")
}

/// A sample count along the path of contact: `min..=MAX_PAIR_SAMPLES`, or 0 if `none` allows.
fn pair_samples(name: &str, n: i32, none: bool) -> Result<usize, ParamError> {
    let (min, max) = (limits::MIN_PAIR_SAMPLES as i32, limits::MAX_PAIR_SAMPLES);
    if (min..=max as i32).contains(&n) || (none && n == 0) {
        return Ok(n as usize);
    }
    let range = format!("{min}..={max} (samples along the path of contact)");
    let allowed = if none {
        format!("must be 0 (no relief) or in {range}")
    } else {
        format!("must be in {range}")
    };
    Err(err(name, n, "", allowed))
}

/// The pair law checked, with the gears' teeth and their per-tooth deviations.
fn pair_law(
    raw: &PairLawInput,
    teeth: (u32, u32),
    deviations: (Vec<f64>, Vec<f64>),
) -> Result<PairMesh, ParamError> {
    let eps = raw.contact_ratio;
    if !(eps.is_finite() && eps > limits::CONTACT_RATIO_MIN && eps < limits::CONTACT_RATIO_MAX) {
        return Err(err(
            p::PAIR_CONTACT_RATIO.name,
            eps,
            "1",
            limits::contact_ratio_allowed(),
        ));
    }
    let extension = |name: &str, v: f64| {
        up_to(
            name,
            v,
            "1",
            limits::PATH_EXTENSION_MAX,
            format!("must be in [0, {}] mesh cycles", limits::PATH_EXTENSION_MAX),
        )
    };
    let entry = extension(p::PAIR_ENTRY_EXTENSION.name, raw.entry_extension)?;
    let exit = extension(p::PAIR_EXIT_EXTENSION.name, raw.exit_extension)?;
    if entry + eps + exit >= limits::CONTACT_RATIO_MAX {
        return Err(err(
            "pair_entry_extension + pair_contact_ratio + pair_exit_extension",
            entry + eps + exit,
            "1",
            format!(
                "must be < {} mesh cycles: at most {} pairs on the extended path",
                limits::CONTACT_RATIO_MAX,
                limits::MAX_PAIRS_IN_CONTACT
            ),
        ));
    }
    let nk = pair_samples(p::PAIR_K_SAMPLES.name, raw.k_pair_samples, false)?;
    let k = coefficients(
        p::PAIR_K.name,
        &raw.k_pair_n_per_m,
        nk,
        p::PAIR_K_SAMPLES.name,
        "N/m",
    )?;
    for (i, &x) in k.iter().enumerate() {
        let end = i == 0 || i == nk - 1;
        if x < 0.0 || (x == 0.0 && !end) {
            return Err(err(
                element(p::PAIR_K.name, i),
                x,
                "N/m",
                "must be >= 0 at the ends of the path of contact and > 0 inside",
            ));
        }
    }
    let nr = pair_samples(p::RELIEF_SAMPLES.name, raw.relief_samples, true)?;
    let relief = coefficients(
        p::RELIEF.name,
        &raw.relief_m,
        nr,
        p::RELIEF_SAMPLES.name,
        "m",
    )?;
    for (i, &x) in relief.iter().enumerate() {
        non_negative(&element(p::RELIEF.name, i), x, "m")?;
    }
    let mesh = PairMesh::extended(
        teeth,
        (eps, entry, exit),
        &k,
        (nr > 0).then_some(&relief[..]),
        deviations,
    );
    // The interpolated curve may dip below 0 where it falls to 0 at an end (it is held at 0
    // there), by a little; the sum of the pairs on the path must stay > 0.
    let scale = k.iter().fold(0.0, |m: f64, &x| m.max(x));
    let dip = mesh.k_pair.min();
    if dip < -limits::PAIR_STIFFNESS_DIP * scale {
        return Err(err(
            p::PAIR_K.name,
            format!("min k_pair(sigma) = {dip:.6e}"),
            "N/m",
            format!("the interpolated single-pair stiffness dips below 0 by more than {} of the largest sample: smooth the samples", limits::PAIR_STIFFNESS_DIP),
        ));
    }
    if mesh.stiffness_range.0 <= 0.0 {
        return Err(err(
            p::PAIR_K.name,
            format!("min sum of k_pair = {:.6e}", mesh.stiffness_range.0),
            "N/m",
            "the mesh stiffness (the pairs on the path) must stay > 0",
        ));
    }
    let m = up_to(
        p::FACE_MISMATCH.name,
        raw.face_mismatch_m,
        "m",
        limits::FACE_MISMATCH_MAX_M,
        format!("must be in [0, {:e}] m", limits::FACE_MISMATCH_MAX_M),
    )?;
    match &raw.impact {
        None => Ok(mesh.with_face_mismatch(m)),
        Some(_) if m > 0.0 => Err(err(
            p::FACE_MISMATCH.name,
            m,
            "m",
            "must be 0 with impact_law: the impact law's teeth are rigid bodies touching at one point of the face",
        )),
        Some(i) => Ok(mesh.with_impact(crate::Impact::new(i)?)),
    }
}

/// The mesh stiffness series k(ψ) checked and trimmed, and its extremes over the cycle
/// (min, max), N/m: it must stay > 0.
fn stiffness_series(raw: &ParamsInput) -> Result<(FourierSeries, (f64, f64)), ParamError> {
    let nk = harmonics(p::K_HARMONICS.name, raw.k_harmonics)?;
    let mut stiffness = FourierSeries {
        mean: positive(p::K_MEAN.name, raw.k_mean_n_per_m, "N/m")?,
        cos: coefficients(
            p::K_COS.name,
            &raw.k_cos_n_per_m,
            nk,
            p::K_HARMONICS.name,
            "N/m",
        )?,
        sin: coefficients(
            p::K_SIN.name,
            &raw.k_sin_n_per_m,
            nk,
            p::K_HARMONICS.name,
            "N/m",
        )?,
    };
    stiffness.trim();
    let (k_min, k_max) = stiffness.extrema();
    if k_min <= 0.0 {
        return Err(err(
            "k_mean, k_cos, k_sin",
            format!("min k(psi) = {k_min:.6e}"),
            "N/m",
            "the mesh stiffness must stay > 0 over the whole mesh cycle: the harmonics' amplitudes exceed k_mean",
        ));
    }
    Ok((stiffness, (k_min, k_max)))
}

/// The transmission error's series checked and trimmed, m.
fn te_series(raw: &ParamsInput) -> Result<FourierSeries, ParamError> {
    let ne = harmonics(p::TE_HARMONICS.name, raw.te_harmonics)?;
    let mut te = FourierSeries {
        mean: 0.0,
        cos: coefficients(p::TE_COS.name, &raw.te_cos_m, ne, p::TE_HARMONICS.name, "m")?,
        sin: coefficients(p::TE_SIN.name, &raw.te_sin_m, ne, p::TE_HARMONICS.name, "m")?,
    };
    te.trim();
    Ok(te)
}

/// Both gears' runouts checked.
fn runouts(raw: &ParamsInput) -> Result<[Runout; 2], ParamError> {
    Ok([
        Runout {
            amplitude: non_negative(p::RUNOUT1_AMPLITUDE.name, raw.runout1_amplitude_m, "m")?,
            phase: finite(p::RUNOUT1_PHASE.name, raw.runout1_phase_rad, "rad")?,
        },
        Runout {
            amplitude: non_negative(p::RUNOUT2_AMPLITUDE.name, raw.runout2_amplitude_m, "m")?,
            phase: finite(p::RUNOUT2_PHASE.name, raw.runout2_phase_rad, "rad")?,
        },
    ])
}

/// The per-tooth deviations as the mesh law takes them.
struct ToothErrors {
    /// The pinion's and the gear's pitch deviations through the excitation, m per tooth
    /// (empty with the pair law, where they act per pair).
    pitch: Vec<f64>,
    gear_pitch: Vec<f64>,
    /// The pair law with every deviation.
    pair_law: Option<PairMesh>,
}

/// The per-tooth deviations and the pair law, checked.
fn tooth_deviations_and_pair_law(
    raw: &ParamsInput,
    (z1, z2): (u32, u32),
) -> Result<ToothErrors, ParamError> {
    // Per-tooth values of the pinion (counted by pitch_teeth, z1 teeth) and the gear.
    let pinion_teeth = |array: &[f64], name: &str| {
        tooth_deviations(
            &given_pitch(array, raw.pitch_teeth, (name, p::PITCH_TEETH.name))?,
            z1,
            (name, p::Z1.name, "pinion"),
        )
    };
    let gear_teeth = |array: &[f64], name: &str| {
        tooth_deviations(
            &given_pitch(
                array,
                raw.gear_pitch_teeth,
                (name, p::GEAR_PITCH_TEETH.name),
            )?,
            z2,
            (name, p::Z2.name, "gear"),
        )
    };
    let pitch = pinion_teeth(&raw.pitch_dev_m, p::PITCH_DEV.name)?;
    let gear_pitch = gear_teeth(&raw.gear_pitch_dev_m, p::GEAR_PITCH_DEV.name)?;
    let profile = pinion_teeth(&raw.profile_dev_m, p::PROFILE_SLOPE_DEV.name)?;
    let gear_profile = gear_teeth(&raw.gear_profile_dev_m, p::GEAR_PROFILE_SLOPE_DEV.name)?;
    let Some(law) = &raw.pair_law else {
        for (what, given) in [
            (p::PROFILE_SLOPE_DEV.name, &profile),
            (p::GEAR_PROFILE_SLOPE_DEV.name, &gear_profile),
        ] {
            if let Some(i) = given.iter().position(|&x| x != 0.0) {
                return Err(err(
                    element(what, i),
                    given[i],
                    "m",
                    "a per-tooth profile deviation acts only in the tooth-pair-resolved law: set pair_law = true (the lumped law has one k(psi) and TE for the whole mesh)",
                ));
            }
        }
        return Ok(ToothErrors {
            pitch,
            gear_pitch,
            pair_law: None,
        });
    };
    let mesh = pair_law(law, (z1, z2), (pitch, gear_pitch))?;
    Ok(ToothErrors {
        pitch: Vec::new(),
        gear_pitch: Vec::new(),
        pair_law: Some(mesh.with_profiles(profile, gear_profile)),
    })
}

/// The mesh damping, N·s/m: from the damping ratio at the mean stiffness `k_mean` (N/m) and
/// the equivalent mass (kg), or as given.
fn mesh_damping(
    raw: &ParamsInput,
    k_mean: f64,
    equivalent_mass_kg: f64,
) -> Result<f64, ParamError> {
    Ok(if raw.use_damping_ratio {
        damping_from_ratio(
            non_negative(p::DAMPING_RATIO.name, raw.damping_ratio, "1")?,
            k_mean,
            equivalent_mass_kg,
        )
    } else {
        non_negative(p::MESH_DAMPING.name, raw.mesh_damping_n_s_per_m, "N.s/m")?
    })
}

/// A port shaft checked, its stiffness and damping by the names `(k, c)`.
fn port(raw: &Port, (k, c): (&str, &str)) -> Result<Port, ParamError> {
    Ok(Port {
        stiffness_nm_per_rad: non_negative(k, raw.stiffness_nm_per_rad, "N.m/rad")?,
        damping_nm_s_per_rad: non_negative(c, raw.damping_nm_s_per_rad, "N.m.s/rad")?,
    })
}

/// The base helix angle checked, rad.
fn helix_angle_base(raw: &ParamsInput) -> Result<f64, ParamError> {
    let beta_b = non_negative(p::HELIX_ANGLE_BASE.name, raw.helix_angle_base_rad, "rad")?;
    if beta_b > limits::HELIX_ANGLE_BASE_MAX {
        return Err(err(
            p::HELIX_ANGLE_BASE.name,
            beta_b,
            "rad",
            format!(
                "must be in [0, {}] (45 degrees)",
                limits::HELIX_ANGLE_BASE_MAX
            ),
        ));
    }
    Ok(beta_b)
}

impl Params {
    /// Checks every parameter (in a fixed order: the first problem found is reported).
    pub fn new(raw: &ParamsInput) -> Result<Self, ParamError> {
        let j1 = positive(p::J1.name, raw.j1_kg_m2, "kg.m2")?;
        let j2 = positive(p::J2.name, raw.j2_kg_m2, "kg.m2")?;
        let rb1 = positive(p::RB1.name, raw.rb1_m, "m")?;
        let rb2 = positive(p::RB2.name, raw.rb2_m, "m")?;
        let z1 = teeth(p::Z1.name, raw.z1)?;
        let z2 = teeth(p::Z2.name, raw.z2)?;
        let (stiffness, k_extremes) = stiffness_series(raw)?;
        let te = te_series(raw)?;
        let runout = runouts(raw)?;
        let ToothErrors {
            pitch,
            gear_pitch,
            pair_law,
        } = tooth_deviations_and_pair_law(raw, (z1, z2))?;
        let (k_mean, stiffness_range) = match &pair_law {
            Some(m) => (m.k_mean, m.stiffness_range),
            None => (stiffness.mean, k_extremes),
        };
        let backlash_half = non_negative(p::BACKLASH_HALF.name, raw.backlash_half_m, "m")?;
        let equivalent_mass = equivalent_mass_kg(j1, j2, rb1, rb2);
        let damping = mesh_damping(raw, k_mean, equivalent_mass)?;
        let min_substeps = limits::MIN_SUBSTEPS;
        if raw.max_substeps < min_substeps as i32 {
            return Err(err(
                p::MAX_SUBSTEPS.name,
                raw.max_substeps,
                "",
                format!("must be >= {min_substeps}"),
            ));
        }
        let shaft1 = port(
            &raw.shaft1,
            (p::SHAFT1_STIFFNESS.name, p::SHAFT1_DAMPING.name),
        )?;
        let shaft2 = port(
            &raw.shaft2,
            (p::SHAFT2_STIFFNESS.name, p::SHAFT2_DAMPING.name),
        )?;
        let port_natural_rate = (shaft1.stiffness_nm_per_rad / j1)
            .max(shaft2.stiffness_nm_per_rad / j2)
            .sqrt();
        let port_damping_rate =
            (shaft1.damping_nm_s_per_rad / j1).max(shaft2.damping_nm_s_per_rad / j2);
        let supports = raw.supports.as_ref().map(Supports::new).transpose()?;
        let friction = match &raw.friction {
            Some(f) => Friction::new(f, [rb1, rb2], z1)?,
            None => None,
        };
        let beta_b = helix_angle_base(raw)?;
        Ok(Self {
            j1,
            j2,
            inv_j: [1.0 / j1, 1.0 / j2],
            rb1,
            rb2,
            excitation: Excitation {
                z1,
                z2,
                stiffness,
                te,
                runout,
                pitch,
                gear_pitch,
            }
            .into(),
            backlash_half,
            damping,
            damping_in_backlash: raw.damping_in_backlash,
            equivalent_mass,
            stiffness_range,
            step_fraction_mesh: fraction(p::STEP_FRACTION_MESH.name, raw.step_fraction_mesh)?,
            step_fraction_natural: fraction(
                p::STEP_FRACTION_NATURAL.name,
                raw.step_fraction_natural,
            )?,
            max_substeps: raw.max_substeps as u64,
            shaft1,
            shaft2,
            port_natural_rate,
            port_damping_rate,
            pair_law,
            supports,
            friction,
            tan_helix_base: beta_b.tan(),
        })
    }

    /// The same parameters with the excitation evaluated from its series at every call (the
    /// reference the table is checked against).
    pub fn with_analytic_excitation(mut self) -> Self {
        self.excitation = TabulatedExcitation::analytic_only(self.excitation.analytic().clone());
        self
    }

    /// Natural angular frequency of the mesh at its stiffest, rad/s; with lateral degrees of
    /// freedom an upper bound of the fastest mode: λmax of a sum of springs is at most the sum
    /// of theirs, the mesh's k_max·(1/m_e + 1/m1 + 1/m2) and the fastest bearing's k/m.
    pub fn natural_rate_max(&self) -> f64 {
        match &self.supports {
            None => (self.stiffness_range.1 / self.equivalent_mass).sqrt(),
            Some(s) => {
                let bearing = s.rates().0;
                (self.stiffness_range.1 * self.mesh_mobility(s) + bearing * bearing).sqrt()
            }
        }
    }

    /// The fastest damping rate of the mesh damper (and of the bearings' dampers), 1/s.
    pub fn damping_rate_max(&self) -> f64 {
        match &self.supports {
            None => self.mesh_damping_max() / self.equivalent_mass,
            Some(s) => self.mesh_damping_max() * self.mesh_mobility(s) + s.rates().1,
        }
    }

    /// The largest damping along the line of action: the mesh's c plus what the pairs'
    /// contacts can add (the impact law), N·s/m.
    fn mesh_damping_max(&self) -> f64 {
        self.damping
            + self
                .pair_law
                .as_ref()
                .map_or(0.0, PairMesh::contact_damping_bound)
    }

    /// The mesh spring's mobility with the gears on supports `s`: Σ c²/m over its degrees of
    /// freedom, 1/m_e + 1/m1 + 1/m2, 1/kg.
    fn mesh_mobility(&self, s: &Supports) -> f64 {
        1.0 / self.equivalent_mass + s.inv_mass[0] + s.inv_mass[1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn message(raw: &ParamsInput) -> String {
        Params::new(raw).expect_err("refused").to_string()
    }

    #[test]
    fn defaults_are_valid() {
        let p = Params::new(&ParamsInput::default()).unwrap();
        assert_eq!(p.excitation.z1, 20);
        assert!(p.excitation.pitch.is_empty() && p.excitation.stiffness.cos.is_empty());
        assert_eq!(p.max_substeps, u64::from(limits::MAX_SUBSTEPS_DEFAULT));
    }

    #[test]
    fn profile_deviations_are_refused_by_the_lumped_law_and_checked_per_tooth() {
        let mut raw = ParamsInput::default();
        raw.gear_profile_dev_m[3] = 2e-6;
        let m = message(&raw);
        assert!(
            m.starts_with("gear_profile_slope_dev[4] = 0.000002 m: a per-tooth profile deviation acts only in the tooth-pair-resolved law"),
            "{m}"
        );
        raw.gear_profile_dev_m[3] = 0.0;
        raw.profile_dev_m[25] = 1e-6;
        let m = message(&raw);
        assert!(
            m.contains("profile_slope_dev[26]") && m.contains("z1 = 20"),
            "{m}"
        );
        raw.profile_dev_m[25] = f64::NAN;
        assert!(message(&raw).contains("must be a finite number"));
    }

    #[test]
    fn messages_name_the_fmu_variable_value_unit_and_range() {
        let mut raw = ParamsInput {
            k_harmonics: 0,
            ..ParamsInput::default()
        };
        raw.k_cos_n_per_m[2] = 1e6;
        assert_eq!(
            message(&raw),
            "k_cos[3] = 1000000 N/m: is set but k_harmonics = 0: raise k_harmonics to at least 3 or set it to 0"
        );
        let raw = ParamsInput {
            j1_kg_m2: -1.0,
            ..ParamsInput::default()
        };
        assert_eq!(message(&raw), "J1 = -1 kg.m2: must be a finite number > 0");
        let raw = ParamsInput {
            te_harmonics: 33,
            ..ParamsInput::default()
        };
        assert_eq!(
            message(&raw),
            "te_harmonics = 33 : must be in 0..=32 (harmonics supported)"
        );
        let raw = ParamsInput {
            step_fraction_natural: 0.3,
            ..ParamsInput::default()
        };
        assert_eq!(
            message(&raw),
            "step_fraction_natural = 0.3 1: must be in [1e-4, 0.25]"
        );
        let raw = ParamsInput {
            max_substeps: 0,
            ..ParamsInput::default()
        };
        assert_eq!(message(&raw), "max_substeps = 0 : must be >= 1");
        let mut raw = ParamsInput {
            z1: 130,
            ..ParamsInput::default()
        };
        raw.pitch_dev_m[0] = 1e-6;
        assert_eq!(
            message(&raw),
            "z1 = 130 teeth: pitch deviations are supported for at most 128 teeth"
        );
        let mut raw = ParamsInput::default();
        raw.pitch_dev_m[25] = 1e-6;
        assert_eq!(
            message(&raw),
            "pitch_dev[26] = 0.000001 m: is set but the pinion has only z1 = 20 teeth"
        );
        let mut raw = ParamsInput {
            pitch_teeth: 10,
            ..ParamsInput::default()
        };
        raw.pitch_dev_m[11] = 1e-6;
        assert_eq!(
            message(&raw),
            "pitch_dev[12] = 0.000001 m: is set but pitch_teeth = 10: raise pitch_teeth to at least 12 or set it to 0"
        );
        let mut raw = ParamsInput::default();
        raw.gear_pitch_dev_m[26] = 1e-6;
        assert_eq!(
            message(&raw),
            "gear_pitch_dev[27] = 0.000001 m: is set but the gear has only z2 = 26 teeth"
        );
        let mut raw = ParamsInput {
            gear_pitch_teeth: 5,
            ..ParamsInput::default()
        };
        raw.gear_pitch_dev_m[5] = -1e-6;
        assert_eq!(
            message(&raw),
            "gear_pitch_dev[6] = -0.000001 m: is set but gear_pitch_teeth = 5: raise gear_pitch_teeth to at least 6 or set it to 0"
        );
        let raw = ParamsInput {
            pitch_teeth: 129,
            ..ParamsInput::default()
        };
        assert_eq!(
            message(&raw),
            "pitch_teeth = 129 : must be in 0..=128 (teeth whose deviations can be given)"
        );
    }

    #[test]
    fn short_arrays_are_padded_with_zeros_and_trailing_zero_harmonics_dropped() {
        let raw = ParamsInput {
            k_harmonics: 3,
            k_cos_n_per_m: vec![1e6, 0.0],
            k_sin_n_per_m: vec![0.0, 2e5],
            pitch_dev_m: vec![1e-6],
            ..ParamsInput::default()
        };
        let p = Params::new(&raw).unwrap();
        // Harmonic 3 is zero in both: dropped; harmonic 1's missing sine is 0.
        assert_eq!(p.excitation.stiffness.cos, [1e6, 0.0]);
        assert_eq!(p.excitation.stiffness.sin, [0.0, 2e5]);
        assert_eq!(p.excitation.pitch.len(), 20);
    }
}
