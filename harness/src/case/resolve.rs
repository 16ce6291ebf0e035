//! From a case to GearMesh.fmu's parameters, the nominal operating point and the drivetrain:
//! the one place where the case file becomes FMU start values.

use std::f64::consts::PI;

use gear_drivetrain::{Drive, Drivetrain, Load, LoadTorque, StepRamp};
use gear_engineering::geometry::{Geometry, SolidBlank};
use gear_engineering::iso6336::stiffness::single_stiffness;
use gear_engineering::stiffness::{
    mesh_stiffness_series, pair_law_curves, pair_law_curves_with_corners, ReliefShape,
    StiffnessSpec, TipRelief, ToothSpec,
};
use gear_engineering::te::{GradeDeviations, TeExcitation};
use serde::Serialize;

use super::{
    Case, CaseError, DriveKind, InertiaSpec, LoadKind, LoadedCase, MeshLaw, ReliefDesign, Start,
    StiffnessModel, TeSource,
};

/// Start values for the FMU's parameters, by FMI variable name.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct FmuParams {
    pub reals: Vec<(String, f64)>,
    pub integers: Vec<(String, i32)>,
    pub booleans: Vec<(String, bool)>,
}

/// How close the calibrated mesh mode must come to `inertia.natural_frequency_hz`, relative.
pub const MESH_MODE_CALIBRATION_TOLERANCE: f64 = 1e-10;

/// Most fixed-point steps the calibration of the blanks' scale may take (it converges in a
/// few: the mesh mode is nearly ∝ 1/√scale).
const MESH_MODE_CALIBRATION_STEPS: usize = 100;

/// Points of the single-pair stiffness and relief curves along the path of contact given to
/// the pair law: the curves are smooth inside the path (relief starts are kinks the cubic
/// rounds over one interval, 1/64 of the path).
const PAIR_LAW_POINTS: usize = 65;

/// GearMesh.fmu's variables, by which the parameters are named (never typed by hand).
use model_description::gearmesh as v;
use model_description::VarRef;

impl FmuParams {
    fn real(&mut self, var: VarRef, x: f64) {
        self.reals.push((var.name.to_string(), x));
    }
    fn integer(&mut self, var: VarRef, x: i32) {
        self.integers.push((var.name.to_string(), x));
    }
    fn boolean(&mut self, var: VarRef, x: bool) {
        self.booleans.push((var.name.to_string(), x));
    }
    /// The first `values.len()` elements of array `var` (its length is checked when the case
    /// is validated).
    fn array(&mut self, var: VarRef, values: &[f64]) {
        for (i, x) in values.iter().enumerate() {
            self.reals.push((format!("{}[{}]", var.name, i + 1), *x));
        }
    }
    pub fn get_real(&self, name: &str) -> Option<f64> {
        self.reals.iter().find(|(n, _)| n == name).map(|(_, v)| *v)
    }
    /// Sets real `var` (already given) to `x`.
    fn set_real(&mut self, var: VarRef, x: f64) {
        if let Some(r) = self.reals.iter_mut().find(|(n, _)| n == var.name) {
            r.1 = x;
        }
    }
}

/// The nominal operating point and the mesh's characteristic numbers.
#[derive(Debug, Clone, Serialize)]
pub struct Nominal {
    /// m
    pub rb1_m: f64,
    /// m
    pub rb2_m: f64,
    pub z1: u32,
    pub z2: u32,
    /// Base helix angle βb, rad (tan βb = tan β·cos αt; 0 for a spur pair): the mesh force
    /// along the transverse line of action F has the axial component F·tan βb.
    pub helix_angle_base_rad: f64,
    /// Pinion speed, rad/s.
    pub w1_rad_s: f64,
    pub speed_rpm: f64,
    /// Nominal pinion torque T1, N·m.
    pub pinion_torque_nm: f64,
    /// Nominal gear torque T2 = T1·z2/z1, N·m.
    pub gear_torque_nm: f64,
    /// Static mesh force T1/rb1 along the (transverse) line of action, N.
    pub static_force_n: f64,
    /// kg·m²
    pub j1_kg_m2: f64,
    /// kg·m²
    pub j2_kg_m2: f64,
    /// Equivalent mass m_e = J1·J2/(J1·rb2² + J2·rb1²), kg.
    pub equivalent_mass_kg: f64,
    /// Mean mesh stiffness k_mean of the lumped law's k(ψ) (the secant stiffness of the
    /// loaded mesh over a cycle), N/m.
    pub k_mean_n_per_m: f64,
    /// The stiffness of the law in use linearised about the static load, N/m: k_mean for the
    /// lumped law; for the pair law the mean over a mesh cycle of the loaded pairs' tangent
    /// stiffness (`gearmesh_model::PairMesh::mean_loaded_stiffness`, ideal teeth). The mesh
    /// spring of the linearised train.
    pub k_linearised_n_per_m: f64,
    /// Mesh frequency fm = z1·n1/60, Hz.
    pub mesh_frequency_hz: f64,
    /// Mesh natural frequency fe, Hz: the mesh mode of the pair's linearised train
    /// (`crate::analysis::modal::LinearTrain::mesh_mode`: the pair in its drivetrain, its mesh
    /// spring `k_linearised_n_per_m`) — the one fe gearkv calibrates to, prints and divides
    /// fm by. For the bare pair it would be √(k_linearised/m_e)/2π (seed thesis eq. 5); the
    /// drivetrain's couplings move it a little.
    pub natural_frequency_hz: f64,
    /// N = fm/fe.
    pub speed_ratio_n: f64,
}

impl Nominal {
    /// The same operating point at another pinion speed (r/min).
    pub fn at_speed(&self, rpm: f64) -> Nominal {
        let mut n = self.clone();
        n.speed_rpm = rpm;
        n.w1_rad_s = rpm * 2.0 * PI / 60.0;
        n.mesh_frequency_hz = f64::from(self.z1) * rpm / 60.0;
        n.speed_ratio_n = n.mesh_frequency_hz / n.natural_frequency_hz;
        n
    }
}

/// A case ready to run.
#[derive(Debug, Clone, Serialize)]
pub struct Resolved {
    pub name: String,
    pub params: FmuParams,
    pub nominal: Nominal,
    #[serde(skip)]
    pub geometry: Geometry,
    pub drivetrain: Drivetrain,
    pub start: Start,
}

/// Whether the dotted `key` appears in the case text.
fn locate_key(text: &str, key: &str) -> bool {
    let (table, field) = key.rsplit_once('.').unwrap_or(("", key));
    let mut current = String::new();
    for line in text.lines() {
        let l = line.split('#').next().unwrap_or("").trim();
        if let Some(h) = l.strip_prefix('[').and_then(|l| l.strip_suffix(']')) {
            current = h.trim().to_string();
        } else if current == table && l.split('=').next().map(str::trim) == Some(field) {
            return true;
        }
    }
    false
}

impl LoadedCase {
    /// The same case with its mesh stiffness given as the Fourier series it resolves to, so
    /// that runs at many speeds or with many TEs do not repeat the potential-energy
    /// computation (which depends on neither). A train's stages keep their own cases, and
    /// the tooth-pair law keeps its potential-energy model (its single-pair curve comes from it).
    pub fn with_frozen_stiffness(&self) -> Result<LoadedCase, CaseError> {
        if !self.case.stage.is_empty()
            || self.case.mesh.law.per_pair()
            || matches!(self.case.stiffness, StiffnessModel::Fourier { .. })
        {
            return Ok(self.clone());
        }
        let resolved = self.resolve()?;
        let series = |prefix: &str| -> Vec<f64> {
            resolved
                .params
                .reals
                .iter()
                .filter(|(n, _)| n.starts_with(prefix) && n.ends_with(']'))
                .map(|(_, v)| *v)
                .collect()
        };
        let mut frozen = self.clone();
        frozen.case.stiffness = StiffnessModel::Fourier {
            k_mean_n_per_m: resolved.nominal.k_mean_n_per_m,
            k_cos_n_per_m: series("k_cos["),
            k_sin_n_per_m: series("k_sin["),
        };
        Ok(frozen)
    }

    /// Resolves the case at its operating speed.
    pub fn resolve(&self) -> Result<Resolved, CaseError> {
        self.resolve_at(self.case.operating.pinion_speed_rpm)
    }

    /// Resolves the case at pinion speed `rpm` (the excitation does not depend on speed; the
    /// drivetrain's target does).
    pub fn resolve_at(&self, rpm: f64) -> Result<Resolved, CaseError> {
        if self.case.te.model == TeSource::ToleranceSample {
            return self.with_drawn_te()?.resolve_at(rpm);
        }
        let c: &Case = &self.case;
        let geometry = c.pair.geometry().map_err(|e| self.engineering("pair", e))?;
        let rb1 = geometry.pinion.base_diameter_mm * 0.5e-3;
        let rb2 = geometry.wheel.base_diameter_mm * 0.5e-3;
        let (z1, z2) = (c.pair.z1, c.pair.z2);
        let ratio = f64::from(z2) / f64::from(z1);
        let t1 = match (c.operating.pinion_torque_nm, c.operating.gear_torque_nm) {
            (Some(t1), _) => t1,
            (None, Some(t2)) => t2 / ratio,
            (None, None) => unreachable!("validated"),
        };
        let t2 = t1 * ratio;
        let static_force = t1 / rb1;

        let mut p = FmuParams::default();
        p.real(v::RB1, rb1);
        p.real(v::RB2, rb2);
        p.integer(v::Z1, z1 as i32);
        p.integer(v::Z2, z2 as i32);

        let k_mean = self.set_stiffness(&mut p, &geometry, t1, static_force)?;
        self.set_te(&mut p, &geometry)?;
        let (j1, j2) = self.set_inertias_and_mesh(&mut p, &geometry, static_force)?;
        self.set_supports_and_friction(&mut p, &geometry);

        let me = gearmesh_model::equivalent_mass_kg(j1, j2, rb1, rb2);
        let w1 = rpm * 2.0 * PI / 60.0;
        let fm = f64::from(z1) * rpm / 60.0;
        let nominal = Nominal {
            rb1_m: rb1,
            rb2_m: rb2,
            z1,
            z2,
            helix_angle_base_rad: c.pair.base_helix_angle_rad(),
            w1_rad_s: w1,
            speed_rpm: rpm,
            pinion_torque_nm: t1,
            gear_torque_nm: t2,
            static_force_n: static_force,
            j1_kg_m2: j1,
            j2_kg_m2: j2,
            equivalent_mass_kg: me,
            k_mean_n_per_m: k_mean,
            // Both set by `set_mesh_mode` from the linearised train.
            k_linearised_n_per_m: f64::NAN,
            mesh_frequency_hz: fm,
            natural_frequency_hz: f64::NAN,
            speed_ratio_n: f64::NAN,
        };
        let drivetrain = self.drivetrain(&nominal)?;
        let mut resolved = Resolved {
            name: c.case.name.clone(),
            params: p,
            nominal,
            geometry,
            drivetrain,
            start: c.drivetrain.start,
        };
        let target_hz = match c.inertia {
            InertiaSpec::BlankScaledToNaturalFrequency {
                natural_frequency_hz,
            } => Some(natural_frequency_hz),
            _ => None,
        };
        self.set_mesh_mode(&mut resolved, target_hz)?;
        Ok(resolved)
    }

    /// `engineering`'s error as a case error: an out-of-range input of a section is blamed on
    /// its own key where the name says which (`z1 (pinion teeth)` → pair.z1), else on the
    /// section `key`.
    fn engineering(&self, key: &str, e: gear_engineering::Error) -> CaseError {
        let field = match &e {
            gear_engineering::Error::OutOfRange { name, .. } => name
                .split([' ', '('])
                .next()
                .filter(|f| {
                    !f.is_empty() && f.chars().all(|ch| ch.is_ascii_alphanumeric() || ch == '_')
                })
                .map(|f| format!("{key}.{f}"))
                .filter(|k| locate_key(&self.text, k)),
            _ => None,
        };
        self.error(field.as_deref().unwrap_or(key), e.to_string())
    }

    /// The mesh stiffness (its series, and the pair law's curves): the mean stiffness, N/m.
    fn set_stiffness(
        &self,
        p: &mut FmuParams,
        geometry: &Geometry,
        t1: f64,
        static_force: f64,
    ) -> Result<f64, CaseError> {
        let c: &Case = &self.case;
        Ok(match &c.stiffness {
            StiffnessModel::PotentialEnergy { harmonics, .. } => {
                let spec = self
                    .stiffness_spec(geometry, t1, static_force)?
                    .expect("a potential-energy model");
                let fit = mesh_stiffness_series(&spec, *harmonics)
                        .map_err(|e| {
                            let relief_designed = matches!(
                                &c.stiffness,
                                StiffnessModel::PotentialEnergy { tip_relief_design: Some(_), .. }
                            );
                            if relief_designed && e.to_string().contains("tip relief") {
                                // The relief is designed to the torque: the torque is what is wrong.
                                let key = if c.operating.pinion_torque_nm.is_some() {
                                    "operating.pinion_torque_nm"
                                } else {
                                    "operating.gear_torque_nm"
                                };
                                self.error(key, format!(
                                    "T1 = {t1} N·m is beyond what this pair can carry: the tip relief designed to it (stiffness.tip_relief_design) fails ({e})"
                                ))
                            } else {
                                self.engineering("stiffness", e)
                            }
                        })?;
                p.real(v::K_MEAN, fit.k_mean_n_per_m);
                p.integer(v::K_HARMONICS, *harmonics as i32);
                p.array(v::K_COS, &fit.k_cos_n_per_m);
                p.array(v::K_SIN, &fit.k_sin_n_per_m);
                if c.mesh.law.per_pair() {
                    let curves = if c.mesh.corner_contact {
                        pair_law_curves_with_corners(
                            &spec,
                            PAIR_LAW_POINTS,
                            v::PAIR_K.count as usize,
                        )
                    } else {
                        pair_law_curves(&spec, PAIR_LAW_POINTS)
                    }
                    .map_err(|e| self.engineering("stiffness", e))?;
                    let samples = curves.k_pair_n_per_m.len() as i32;
                    p.boolean(v::PAIR_LAW, true);
                    p.real(v::PAIR_CONTACT_RATIO, curves.contact_ratio);
                    p.real(v::PAIR_ENTRY_EXTENSION, curves.entry_extension);
                    p.real(v::PAIR_EXIT_EXTENSION, curves.exit_extension);
                    p.real(v::FACE_MISMATCH, c.mesh.face_mismatch_um * 1e-6);
                    p.integer(v::PAIR_K_SAMPLES, samples);
                    p.array(v::PAIR_K, &curves.k_pair_n_per_m);
                    p.integer(v::RELIEF_SAMPLES, samples);
                    p.array(v::RELIEF, &curves.relief_m);
                }
                fit.k_mean_n_per_m
            }
            StiffnessModel::Fourier {
                k_mean_n_per_m,
                k_cos_n_per_m,
                k_sin_n_per_m,
            } => {
                let n = k_cos_n_per_m.len().max(k_sin_n_per_m.len());
                let pad = |v: &Vec<f64>| {
                    let mut v = v.clone();
                    v.resize(n, 0.0);
                    v
                };
                p.real(v::K_MEAN, *k_mean_n_per_m);
                p.integer(v::K_HARMONICS, n as i32);
                p.array(v::K_COS, &pad(k_cos_n_per_m));
                p.array(v::K_SIN, &pad(k_sin_n_per_m));
                *k_mean_n_per_m
            }
        })
    }

    /// The static transmission error: harmonics, runouts and the per-tooth deviations.
    fn set_te(&self, p: &mut FmuParams, geometry: &Geometry) -> Result<(), CaseError> {
        let c: &Case = &self.case;
        let z1 = c.pair.z1;
        let te = &c.te;
        let mut excitation = match te.model {
            TeSource::Grade => {
                let deviations = match te.deviations_um {
                    Some(d) => d,
                    None => grade_deviations(c, geometry)
                        .map_err(|e| self.engineering("material.iso1328_grade", e))?,
                };
                let deviations = if te.include_runout {
                    deviations
                } else {
                    GradeDeviations {
                        runout_pinion_um: 0.0,
                        runout_gear_um: 0.0,
                        ..deviations
                    }
                };
                // A helical pair's TE is the transverse rule's, face-averaged over the stagger.
                TeExcitation::from_grade(&deviations, te.harmonics)
                    .map_err(|e| self.engineering("te", e))?
                    .staggered(geometry.contact_ratio_overlap)
            }
            // A drawn pair's TE was made Fourier above.
            TeSource::Fourier | TeSource::None | TeSource::ToleranceSample => {
                TeExcitation::zero(0).expect("zero harmonics")
            }
        };
        if te.model == TeSource::Fourier {
            let n = te.te_cos_m.len().max(te.te_sin_m.len());
            excitation.te_cos_m = te.te_cos_m.clone();
            excitation.te_sin_m = te.te_sin_m.clone();
            excitation.te_cos_m.resize(n, 0.0);
            excitation.te_sin_m.resize(n, 0.0);
        }
        p.integer(v::TE_HARMONICS, excitation.te_cos_m.len() as i32);
        p.array(v::TE_COS, &excitation.te_cos_m);
        p.array(v::TE_SIN, &excitation.te_sin_m);
        p.real(
            v::RUNOUT1_AMPLITUDE,
            excitation.runout1_amplitude_m + te.runout1_amplitude_m,
        );
        p.real(v::RUNOUT1_PHASE, te.runout1_phase_rad);
        p.real(
            v::RUNOUT2_AMPLITUDE,
            excitation.runout2_amplitude_m + te.runout2_amplitude_m,
        );
        p.real(v::RUNOUT2_PHASE, te.runout2_phase_rad);
        let mut pitch = te.pitch_dev_m.clone();
        if te.pitch_sinusoid_um > 0.0 || te.pitch_random_um > 0.0 {
            let scenario = gear_engineering::te::pitch_scenario(
                z1,
                te.pitch_sinusoid_um,
                te.pitch_random_um,
                te.pitch_seed,
            );
            pitch.resize(z1 as usize, 0.0);
            for (p, s) in pitch.iter_mut().zip(scenario) {
                *p += s * 1e-6;
            }
        }
        p.array(v::PITCH_DEV, &pitch);
        p.array(v::PROFILE_SLOPE_DEV, &te.profile_slope_dev_m);
        p.array(v::GEAR_PROFILE_SLOPE_DEV, &te.gear_profile_slope_dev_m);
        p.array(v::GEAR_PITCH_DEV, &te.gear_pitch_dev_m);

        Ok(())
    }

    /// The inertias (kg·m², returned), backlash, damping, the impact law and the step rules.
    fn set_inertias_and_mesh(
        &self,
        p: &mut FmuParams,
        geometry: &Geometry,
        static_force: f64,
    ) -> Result<(f64, f64), CaseError> {
        let c: &Case = &self.case;
        let [b1, b2] = c.pair.face_width_mm.widths_mm();
        let disc = |d_mm: f64, b_mm: f64| {
            SolidBlank::new(d_mm, b_mm, c.material.density_kg_per_m3).polar_inertia_kg_m2
        };
        let blank = (
            disc(geometry.pinion.mean_diameter_mm, b1),
            disc(geometry.wheel.mean_diameter_mm, b2),
        );
        // A calibrated case starts from the blanks: the scale is set below, on the linearised
        // train.
        let (j1, j2) = match c.inertia {
            InertiaSpec::Given { j1_kg_m2, j2_kg_m2 } => (j1_kg_m2, j2_kg_m2),
            InertiaSpec::Blank {
                extra_j1_kg_m2,
                extra_j2_kg_m2,
            } => (blank.0 + extra_j1_kg_m2, blank.1 + extra_j2_kg_m2),
            InertiaSpec::BlankScaledToNaturalFrequency { .. } => blank,
        };
        p.real(v::J1, j1);
        p.real(v::J2, j2);
        p.real(v::BACKLASH_HALF, c.mesh.backlash_half_m);
        p.real(v::DAMPING_RATIO, c.mesh.damping_ratio);
        // The impact law's contact is all the mesh damping there is (`set_impact`).
        p.boolean(v::USE_DAMPING_RATIO, c.mesh.law != MeshLaw::Impact);
        p.boolean(v::DAMPING_IN_BACKLASH, c.mesh.damping_in_backlash);
        if c.mesh.law == MeshLaw::Impact {
            self.set_impact(p, geometry, static_force)?;
        }
        p.real(v::STEP_FRACTION_MESH, c.simulation.step_fraction_mesh);
        p.real(v::STEP_FRACTION_NATURAL, c.simulation.step_fraction_natural);
        p.real(v::HELIX_ANGLE_BASE, c.pair.base_helix_angle_rad());

        Ok((j1, j2))
    }

    /// The lateral degrees of freedom (masses, bearings) and the flank friction.
    fn set_supports_and_friction(&self, p: &mut FmuParams, geometry: &Geometry) {
        let c: &Case = &self.case;
        let [b1, b2] = c.pair.face_width_mm.widths_mm();
        if let Some(s) = c.supports.as_ref().filter(|_| c.simulation.lateral_dofs) {
            let mass = |d_mm: f64, b_mm: f64| {
                SolidBlank::new(d_mm, b_mm, c.material.density_kg_per_m3).mass_kg
            };
            p.boolean(v::LATERAL, true);
            p.real(
                v::M1,
                s.pinion_mass_kg
                    .unwrap_or_else(|| mass(geometry.pinion.mean_diameter_mm, b1)),
            );
            p.real(
                v::M2,
                s.gear_mass_kg
                    .unwrap_or_else(|| mass(geometry.wheel.mean_diameter_mm, b2)),
            );
            let bearings = [
                (
                    &s.pinion_bearing,
                    [
                        v::BEARING1_KX,
                        v::BEARING1_KY,
                        v::BEARING1_CX,
                        v::BEARING1_CY,
                    ],
                ),
                (
                    &s.gear_bearing,
                    [
                        v::BEARING2_KX,
                        v::BEARING2_KY,
                        v::BEARING2_CX,
                        v::BEARING2_CY,
                    ],
                ),
            ];
            for (b, [kx, ky, cx, cy]) in bearings {
                p.real(kx, b.stiffness_x_n_per_m);
                p.real(ky, b.stiffness_y_n_per_m);
                p.real(cx, b.damping_x_n_s_per_m);
                p.real(cy, b.damping_y_n_s_per_m);
            }
        }
        if let Some(f) = &c.friction {
            // The path of contact: A, where the gear's tip circle cuts the line of action,
            // to the pitch point, in transverse base pitches (the approach contact ratio).
            let ra2 = geometry.wheel.tip_diameter_mm * 0.5;
            let rb2_mm = geometry.wheel.base_diameter_mm * 0.5;
            let alpha_w = geometry.working_pressure_angle_deg.to_radians();
            let approach_mm = (ra2 * ra2 - rb2_mm * rb2_mm).sqrt() - rb2_mm * alpha_w.tan();
            p.real(v::FRICTION_COEFFICIENT, f.coefficient);
            if !c.mesh.law.per_pair() {
                // (The pair law has set the contact ratio of its own path.)
                p.real(v::PAIR_CONTACT_RATIO, geometry.contact_ratio_transverse);
            }
            p.real(
                v::PITCH_POINT_CYCLES,
                approach_mm / geometry.transverse_base_pitch_mm,
            );
            p.real(v::PRESSURE_ANGLE_OPERATING, alpha_w);
        }
    }

    /// The impact law's parameters (`mesh.impact`) in SI: K from Hertz (seed 000 eq. 12) on the
    /// working pitch radii unless given, the internal step sized for `penetration_bound` times
    /// one pair's static penetration under `static_force` (N). The contact is all the mesh
    /// damping there is, as in the seed's ADAMS model: the mesh's own c is 0.
    fn set_impact(
        &self,
        p: &mut FmuParams,
        geometry: &Geometry,
        static_force: f64,
    ) -> Result<(), CaseError> {
        let (c, i) = (&self.case, &self.case.mesh.impact);
        let alpha_w = geometry.working_pressure_angle_deg.to_radians();
        let pitch_radius = |base_diameter_mm: f64| 0.5 * base_diameter_mm / alpha_w.cos();
        let k_mm = match i.stiffness_n_per_mm_e {
            Some(k) => k,
            None => gear_engineering::contact::impact_stiffness_n_per_mm1_5(
                [
                    pitch_radius(geometry.pinion.base_diameter_mm),
                    pitch_radius(geometry.wheel.base_diameter_mm),
                ],
                [c.material.youngs_modulus_mpa; 2],
                [c.material.poisson_ratio; 2],
            )
            .map_err(|e| self.error("mesh.impact", e.to_string()))?,
        };
        // N/mm^e to N/m^e.
        let k = k_mm * 1e3f64.powf(i.exponent);
        let single = (static_force.abs() / k).powf(1.0 / i.exponent);
        p.boolean(v::IMPACT_LAW, true);
        p.real(v::IMPACT_STIFFNESS, k);
        p.real(v::IMPACT_EXPONENT, i.exponent);
        p.real(v::IMPACT_DAMPING, i.damping_n_s_per_mm * 1e3);
        p.real(v::IMPACT_DEPTH, i.penetration_depth_mm * 1e-3);
        p.real(v::IMPACT_PENETRATION_MAX, i.penetration_bound * single);
        p.real(v::MESH_DAMPING, 0.0);
        Ok(())
    }

    /// Sets the pair's mesh natural frequency fe (and N = fm/fe) to the mesh mode of its
    /// linearised train (`crate::analysis::modal`: the pair in its drivetrain, the law in use
    /// linearised about the static load), and the linearised mesh stiffness. With `target_hz`
    /// (`inertia.natural_frequency_hz`) first scales both inertias by one common factor so
    /// that this mode is `target_hz` within [`MESH_MODE_CALIBRATION_TOLERANCE`]: the
    /// calibration, fe, N, the plots' fm = fe and the Campbell crossing are one figure.
    fn set_mesh_mode(&self, r: &mut Resolved, target_hz: Option<f64>) -> Result<(), CaseError> {
        let component = crate::plan::mesh_name(0, 1);
        let plan = crate::plan::pair_plan(
            r,
            self.case.simulation.communication_step_s,
            crate::package::GEARMESH.identifier(),
        );
        let mut train = crate::analysis::modal::LinearTrain::of(&plan)
            .map_err(|e| self.error("mesh", e.to_string()))?;
        let k = train.mesh_spring(&component).map_or(0.0, |s| s.stiffness);
        let (t1, rb1, rb2) = (r.nominal.pinion_torque_nm, r.nominal.rb1_m, r.nominal.rb2_m);
        let no_mode = || {
            let key = if self.case.operating.pinion_torque_nm.is_some() {
                "operating.pinion_torque_nm"
            } else {
                "operating.gear_torque_nm"
            };
            self.error(
                key,
                format!(
                    "T1 = {t1} N·m: the mesh law linearised about this load has the stiffness {k:.4e} N/m, so the linearised train has no mesh mode to give the mesh natural frequency fe (no pair carries load in its linearisation)"
                ),
            )
        };
        let mut mode = train.mesh_mode(&component).ok_or_else(no_mode)?;
        if let Some(target) = target_hz {
            let dof = |v: VarRef| {
                let name = format!("{component}.{}", v.name);
                train
                    .dofs
                    .iter()
                    .position(|d| *d == name)
                    .expect("a pair's angles")
            };
            let (i1, i2) = (dof(v::PHI1), dof(v::PHI2));
            let blank = (r.nominal.j1_kg_m2, r.nominal.j2_kg_m2);
            // From the bare pair's √(k/m_e) = 2π·target (m_e ∝ the common scale), then fixed
            // point steps on the train's mesh mode, which the couplings move a little.
            let me_blank = gearmesh_model::equivalent_mass_kg(blank.0, blank.1, rb1, rb2);
            let mut scale = k / (2.0 * PI * target).powi(2) / me_blank;
            let mut converged = false;
            for _ in 0..MESH_MODE_CALIBRATION_STEPS {
                train.inertia_kg_m2[i1] = scale * blank.0;
                train.inertia_kg_m2[i2] = scale * blank.1;
                mode = train.mesh_mode(&component).ok_or_else(no_mode)?;
                let ratio = mode.frequency_hz / target;
                if (ratio - 1.0).abs() <= MESH_MODE_CALIBRATION_TOLERANCE {
                    converged = true;
                    break;
                }
                scale *= ratio * ratio;
            }
            if !converged {
                return Err(self.error(
                    "inertia.natural_frequency_hz",
                    format!(
                        "{target} Hz cannot be reached by scaling the blanks' inertias: the mesh mode of the linearised train is {:.1} Hz after {MESH_MODE_CALIBRATION_STEPS} steps (the drivetrain's couplings dominate it)",
                        mode.frequency_hz
                    ),
                ));
            }
            let (j1, j2) = (scale * blank.0, scale * blank.1);
            r.params.set_real(v::J1, j1);
            r.params.set_real(v::J2, j2);
            r.nominal.j1_kg_m2 = j1;
            r.nominal.j2_kg_m2 = j2;
            r.nominal.equivalent_mass_kg = gearmesh_model::equivalent_mass_kg(j1, j2, rb1, rb2);
        }
        r.nominal.k_linearised_n_per_m = k;
        r.nominal.natural_frequency_hz = mode.frequency_hz;
        r.nominal.speed_ratio_n = r.nominal.mesh_frequency_hz / mode.frequency_hz;
        Ok(())
    }

    /// The tip relief of both gears the stiffness model has: given, or designed to the
    /// nominal load (pinion torque `t1` in N·m, normal force `fn_n` in N); `None` without one.
    pub fn tip_relief(
        &self,
        geometry: &Geometry,
        t1: f64,
        fn_n: f64,
    ) -> Result<Option<TipRelief>, CaseError> {
        match &self.case.stiffness {
            StiffnessModel::PotentialEnergy {
                tip_relief_design: Some(design),
                ..
            } => design_relief(&self.case, geometry, t1, fn_n, *design)
                .map(Some)
                .map_err(|e| self.error("stiffness.tip_relief_design", e.to_string())),
            StiffnessModel::PotentialEnergy { tip_relief, .. } => Ok(*tip_relief),
            StiffnessModel::Fourier { .. } => Ok(None),
        }
    }

    /// The potential-energy stiffness model GearMesh's k(ψ) is fitted to (material, root
    /// radius, relief, nominal load), at pinion torque `t1` (N·m) and normal force `fn_n` (N);
    /// `None` for a case that gives Fourier coefficients.
    pub fn stiffness_spec(
        &self,
        geometry: &Geometry,
        t1: f64,
        fn_n: f64,
    ) -> Result<Option<StiffnessSpec>, CaseError> {
        let c = &self.case;
        let StiffnessModel::PotentialEnergy {
            root_radius_coeff, ..
        } = &c.stiffness
        else {
            return Ok(None);
        };
        let tooth = ToothSpec {
            youngs_modulus_mpa: c.material.youngs_modulus_mpa,
            poisson_ratio: c.material.poisson_ratio,
            bore_diameter_mm: None,
            tip_relief: self.tip_relief(geometry, t1, fn_n)?,
        };
        let mut spec = StiffnessSpec::steel(c.pair.clone());
        if let Some(r) = root_radius_coeff {
            spec.root_radius_coeff = *r;
        }
        spec.pinion = tooth.clone();
        spec.gear = tooth;
        spec.nominal_load_n = Some(fn_n.abs());
        Ok(Some(spec))
    }

    fn drivetrain(&self, n: &Nominal) -> Result<Drivetrain, CaseError> {
        let d = &self.case.drivetrain;
        let ramp = d.start == Start::Ramp;
        let speed = if ramp {
            StepRamp {
                start_s: d.speed_ramp_s[0],
                from: 0.0,
                end_s: d.speed_ramp_s[1],
                to: n.w1_rad_s,
            }
        } else {
            StepRamp::constant(n.w1_rad_s)
        };
        let w2 = n.w1_rad_s * f64::from(n.z1) / f64::from(n.z2);
        let load_torque = match d.load {
            LoadKind::Constant if ramp => LoadTorque::Step {
                torque: StepRamp {
                    start_s: d.load_ramp_s[0],
                    from: 0.0,
                    end_s: d.load_ramp_s[1],
                    to: n.gear_torque_nm,
                },
            },
            LoadKind::Constant => LoadTorque::Constant {
                torque_nm: n.gear_torque_nm,
            },
            LoadKind::SpeedProportional => LoadTorque::SpeedProportional {
                coefficient_nm_s_per_rad: n.gear_torque_nm / w2,
            },
        };
        let drive = match d.drive {
            DriveKind::SpeedSource => Drive::SpeedSource {
                speed,
                angle_offset_rad: 0.0,
            },
            DriveKind::PiMotor => Drive::PiMotor {
                speed,
                inertia_kg_m2: d.motor_inertia_kg_m2.unwrap_or_default(),
                kp_nm_s_per_rad: d.kp_nm_s_per_rad.unwrap_or_default(),
                ki_nm_per_rad: d.ki_nm_per_rad.unwrap_or_default(),
                torque_limit_nm: d.torque_limit_nm.unwrap_or_default(),
            },
            DriveKind::ConstantTorque => Drive::ConstantTorque {
                pinion_torque_nm: n.pinion_torque_nm,
                gear_torque_nm: n.pinion_torque_nm * n.rb2_m / n.rb1_m,
            },
        };
        let constant = d.drive == DriveKind::ConstantTorque;
        let dt = Drivetrain {
            drive,
            input_shaft: if constant { None } else { d.input_shaft },
            output_shaft: if constant { None } else { d.output_shaft },
            load: (!constant).then_some(Load {
                inertia_kg_m2: d.load_inertia_kg_m2.unwrap_or_default(),
                torque: load_torque,
            }),
        };
        dt.validate()
            .map_err(|e| self.error(&format!("drivetrain.{}", e.name), e.to_string()))?;
        Ok(dt)
    }
}

/// The tip relief of [`ReliefDesign`]: Ca = Fn/(c′·b), length (εα − 1)·pbt (long) or half.
pub fn design_relief(
    c: &Case,
    g: &Geometry,
    pinion_torque_nm: f64,
    normal_force_n: f64,
    design: ReliefDesign,
) -> Result<TipRelief, gear_engineering::Error> {
    let b = g.effective_face_width_mm;
    let ft = 2000.0 * pinion_torque_nm.abs() / g.pinion.reference_diameter_mm;
    let c_prime = single_stiffness(&c.pair, g, ft / b)?.c_prime_n_per_mm_um;
    let double_contact = (g.contact_ratio_transverse - 1.0) * g.transverse_base_pitch_mm;
    Ok(TipRelief {
        amount_um: normal_force_n.abs() / (c_prime * b),
        length_mm: match design {
            ReliefDesign::Long => double_contact,
            ReliefDesign::Short => 0.5 * double_contact,
        },
        shape: ReliefShape::Parabolic,
    })
}

/// The ISO 1328-1 deviations of both gears at the case's grade and edition
/// (`material.iso1328_edition`), µm: each tolerance at its limit.
fn grade_deviations(c: &Case, g: &Geometry) -> Result<GradeDeviations, gear_engineering::Error> {
    let [t1, t2] = super::drawn::tolerance_sets(c, g)?;
    Ok(GradeDeviations {
        base_pitch_um: t1.base_pitch_fpb_um.max(t2.base_pitch_fpb_um),
        profile_form_pinion_um: t1.profile_form_ff_alpha_um,
        profile_form_gear_um: t2.profile_form_ff_alpha_um,
        runout_pinion_um: t1.runout_fr_um,
        runout_gear_um: t2.runout_fr_um,
    })
}
