//! The gearbox as it is built (`[structure]`): the case's shafts as Timoshenko beams, its
//! gears as discs seated on them, bearings, the motor rotor and the load, and each mesh as a
//! spring along its normal line of action between two shafts' nodes (`gear-structure`), with
//! the mean mesh stiffness and damping of the case's linearised train. The same structure with
//! only the twist free is the torsional-only model the multibody-gearbox seed compares with.
//!
//! A mesh's stiffness in the train is transverse (its force and stretch in the transverse
//! plane, as GearMesh reports them); along the normal the spring is k/cos²βb and its stretch
//! the transverse one times cos βb, so that the transverse force on the structure is the
//! train's. [`Gearbox::transverse_directions`] gives each mesh's transverse stretch per unit
//! displacement: the frequency domain's mesh direction.

use std::f64::consts::PI;

use gear_structure::{
    external_pair, Bearing, Disc, Dof, EnergyLabel, ExternalPair, GearSeat, Material, Mode, Model,
    Section, Shaft, Structure,
};
use nalgebra::{Complex, DVector};
use serde::Serialize;

use gear_engineering::geometry::SolidBlank;

use super::frequency::{FrequencyDomain, FrequencyKv};
use super::modal::LinearTrain;
use super::structure_time::{TimeDomain, TimeKv, TimeSettings};
use super::{plan_error, MeteredPlan};
use crate::case::structure::StructureSpec;
use crate::case::LoadedCase;
use crate::Error;
use cosim_engine::plan::Value;
use model_description::gearmesh as g;

/// One mesh of the plan on the structure.
#[derive(Debug, Clone)]
pub struct StructureMesh {
    /// The GearMesh component of the plan (the mesh's name in the structure too).
    pub component: String,
    /// cos βb of the mesh, 1.
    pub cos_helix_base: f64,
}

/// The case's gearbox as a structure.
#[derive(Debug, Clone)]
pub struct Gearbox {
    pub structure: Structure,
    /// Every degree of freedom (six per node).
    pub model: Model,
    /// In the plan's mesh order.
    pub meshes: Vec<StructureMesh>,
    /// The structure's modal damping ratio, if the case gives one, 1.
    pub modal_damping_ratio: Option<f64>,
    /// Each shaft's spin per unit spin of the first mesh's pinion (signed: a mesh reverses
    /// the sense, and scales it by z1/z2), 1; a shaft no mesh reaches does not spin.
    pub shaft_speed_ratio: Vec<(String, f64)>,
}

fn start_real(plan: &MeteredPlan, component: &str, name: &str) -> Result<f64, Error> {
    match plan.component(component).and_then(|c| c.start.get(name)) {
        Some(Value::Real(x)) => Ok(*x),
        Some(Value::Integer(x)) => Ok(*x as f64),
        _ => Err(plan_error(vec![format!(
            "{component}.{name}: the structure needs this start value"
        )])),
    }
}

/// The case of each mesh (the case itself for stage 1, then each stage's).
fn stage_cases(case: &LoadedCase) -> Result<Vec<LoadedCase>, Error> {
    let mut cases = vec![case.clone()];
    for k in 0..case.case.stage.len() {
        cases.push(case.stage_case(k)?);
    }
    Ok(cases)
}

/// The shafts' axes in the transverse plane, m: the first mesh's pinion shaft at the origin,
/// each gear's shaft at the working centre distance from its pinion's in the mesh's
/// direction; a shaft that two meshes place must be placed alike.
fn axes(spec: &StructureSpec, centre_m: &[f64]) -> Result<Vec<(String, [f64; 2])>, Error> {
    let mut at: Vec<(String, [f64; 2])> = Vec::new();
    let find = |at: &[(String, [f64; 2])], s: &str| at.iter().find(|x| x.0 == s).map(|x| x.1);
    at.push((spec.mesh[0].pinion.shaft.clone(), [0.0, 0.0]));
    for (i, m) in spec.mesh.iter().enumerate() {
        let (c, s) = (
            m.direction_deg.to_radians().cos(),
            m.direction_deg.to_radians().sin(),
        );
        let a = centre_m[i];
        let key = format!("structure.mesh[{}]", i + 1);
        match (find(&at, &m.pinion.shaft), find(&at, &m.gear.shaft)) {
            (Some(p), None) => at.push((m.gear.shaft.clone(), [p[0] + a * c, p[1] + a * s])),
            (None, Some(q)) => at.push((m.pinion.shaft.clone(), [q[0] - a * c, q[1] - a * s])),
            (Some(p), Some(q)) => {
                let d = ((q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2)).sqrt();
                if (d - a).abs() > 1e-9 * a {
                    return Err(Error::Usage(format!(
                        "{key}: the shafts \"{}\" and \"{}\" are {:.4} mm apart as the earlier meshes place them, but this mesh's working centre distance is {:.4} mm",
                        m.pinion.shaft, m.gear.shaft, d * 1e3, a * 1e3
                    )));
                }
            }
            (None, None) => {
                return Err(Error::Usage(format!(
                    "{key}: neither \"{}\" nor \"{}\" is placed by an earlier mesh: list the meshes so that each shares a shaft with one before it",
                    m.pinion.shaft, m.gear.shaft
                )))
            }
        }
    }
    for s in &spec.shaft {
        if find(&at, &s.name).is_none() {
            at.push((s.name.clone(), [0.0, 0.0]));
        }
    }
    Ok(at)
}

impl Gearbox {
    /// The structure of `case` (which has a `[structure]`) with the meshes of its `plan`.
    pub fn of(case: &LoadedCase, plan: &MeteredPlan) -> Result<Self, Error> {
        let spec = case.case.structure.as_ref().ok_or_else(|| {
            Error::Usage(format!(
                "{}: the case has no [structure] (shafts, bearings, gear seats)",
                case.source
            ))
        })?;
        let cases = stage_cases(case)?;
        let rpm = case.case.operating.pinion_speed_rpm;
        let train = case.resolve_train_at(rpm)?;
        if plan.meshes.len() != spec.mesh.len() || train.stages.len() != spec.mesh.len() {
            return Err(plan_error(vec![format!(
                "the plan meters {} meshes, [structure] seats {}",
                plan.meshes.len(),
                spec.mesh.len()
            )]));
        }
        let centre: Vec<f64> = train
            .stages
            .iter()
            .map(|r| r.geometry.working_centre_distance_mm * 1e-3)
            .collect();
        let axes = axes(spec, &centre)?;
        let m = &case.case.material;
        let material = Material {
            youngs_modulus_pa: m.youngs_modulus_mpa * 1e6,
            shear_modulus_pa: m.youngs_modulus_mpa * 1e6 / (2.0 * (1.0 + m.poisson_ratio)),
            density_kg_per_m3: m.density_kg_per_m3,
        };
        let mut structure = Structure {
            shafts: spec
                .shaft
                .iter()
                .map(|s| {
                    let xy = axes
                        .iter()
                        .find(|a| a.0 == s.name)
                        .map_or([0.0; 2], |a| a.1);
                    Shaft {
                        name: s.name.clone(),
                        x_m: xy[0],
                        y_m: xy[1],
                        z_start_m: s.z_start_mm * 1e-3,
                        sections: s
                            .sections
                            .iter()
                            .map(|c| Section {
                                length_m: c.length_mm * 1e-3,
                                outer_diameter_m: c.outer_diameter_mm * 1e-3,
                                inner_diameter_m: c.inner_diameter_mm * 1e-3,
                                material,
                            })
                            .collect(),
                        max_element_length_m: spec.max_element_length_mm * 1e-3,
                    }
                })
                .collect(),
            ..Structure::default()
        };
        add_discs_and_bearings(&mut structure, case, spec)?;
        let linear = LinearTrain::of(plan)?;
        let mut meshes = Vec::new();
        let mut sense: Vec<(String, f64)> = vec![(spec.mesh[0].pinion.shaft.clone(), 1.0)];
        for (i, seats) in spec.mesh.iter().enumerate() {
            let component = plan.meshes[i].component.clone();
            let geometry = &train.stages[i].geometry;
            let stage = &cases[i].case;
            let [b1, b2] = stage.pair.face_width_mm.widths_mm();
            let rho = stage.material.density_kg_per_m3;
            let j1 = start_real(plan, &component, g::J1.name)?;
            let j2 = start_real(plan, &component, g::J2.name)?;
            for (name, seat, d_mm, b_mm, j) in [
                (
                    "pinion",
                    &seats.pinion,
                    geometry.pinion.mean_diameter_mm,
                    b1,
                    j1,
                ),
                ("gear", &seats.gear, geometry.wheel.mean_diameter_mm, b2, j2),
            ] {
                structure
                    .discs
                    .push(blank(&component, name, seat, d_mm, b_mm, rho, j));
            }
            let beta_b = geometry.base_helix_angle_deg.to_radians();
            let spring = linear.mesh_spring(&component).ok_or_else(|| {
                plan_error(vec![format!(
                    "{component}: not a mesh of the linearised train"
                )])
            })?;
            let a_turns = sense
                .iter()
                .find(|s| s.0 == seats.pinion.shaft)
                .map_or(1.0, |s| s.1.signum());
            let z = f64::from(plan.meshes[i].z1) / f64::from(plan.meshes[i].z2);
            sense.push((seats.gear.shaft.clone(), -a_turns * z));
            let cos2 = beta_b.cos().powi(2);
            let link = external_pair(
                &structure,
                &ExternalPair {
                    name: component.clone(),
                    a: GearSeat {
                        shaft: seats.pinion.shaft.clone(),
                        z_m: seats.pinion.z_mm * 1e-3,
                        base_radius_m: start_real(plan, &component, g::RB1.name)?,
                    },
                    b: GearSeat {
                        shaft: seats.gear.shaft.clone(),
                        z_m: seats.gear.z_mm * 1e-3,
                        base_radius_m: start_real(plan, &component, g::RB2.name)?,
                    },
                    a_turns,
                    helix_angle_base_rad: beta_b,
                    hand_a: seats.pinion_hand,
                    stiffness_n_per_m: spring.stiffness / cos2,
                    damping_n_s_per_m: spring.damping / cos2,
                },
            )?;
            structure.meshes.push(link);
            meshes.push(StructureMesh {
                component,
                cos_helix_base: beta_b.cos(),
            });
        }
        let model = structure.assemble()?;
        Ok(Gearbox {
            structure,
            model,
            meshes,
            modal_damping_ratio: spec.modal_damping_ratio,
            shaft_speed_ratio: sense,
        })
    }

    /// Shaft `shaft`'s spin (rad/s, signed; 0 for one no mesh turns) with the first mesh's
    /// pinion at `rpm`.
    pub fn shaft_speed(&self, shaft: &str, rpm: f64) -> f64 {
        self.shaft_speed_ratio
            .iter()
            .find(|(s, _)| s == shaft)
            .map_or(0.0, |r| r.1 * (rpm * PI / 30.0))
    }

    /// Each shaft's spin (rad/s, signed) with the first mesh's pinion at `rpm`.
    pub fn shaft_speeds(&self, rpm: f64) -> Vec<(String, f64)> {
        let w1 = rpm * PI / 30.0;
        self.shaft_speed_ratio
            .iter()
            .map(|(s, r)| (s.clone(), r * w1))
            .collect()
    }

    /// The static state under the drive torque `torque_nm` (N·m, about +z on the motor rotor,
    /// or the first pinion where the case places no motor) with the load's twist held (the
    /// vehicle, or the last gear): each bearing's load and each mesh's transverse and axial
    /// force. What a gearbox designer reads first (bearing loads for their lives, the thrust on
    /// the locating bearings).
    pub fn static_loads(&self, torque_nm: f64) -> Result<StaticLoads, Error> {
        let disc = |names: [String; 2]| {
            names
                .into_iter()
                .find_map(|n| self.structure.discs.iter().find(|d| d.name == n))
                .expect("every mesh places its blanks as discs")
        };
        let (first, last) = (&self.meshes[0], &self.meshes[self.meshes.len() - 1]);
        let drive = disc(["motor".into(), format!("{}.pinion", first.component)]);
        let held = disc(["load".into(), format!("{}.gear", last.component)]);
        let full = &self.model;
        let held_at = full
            .dof_index(&held.shaft, held.z_m, Dof::Rz)
            .expect("a disc's node");
        let model = full.restricted(|d| *d != full.dofs[held_at]);
        let mut force = DVector::zeros(model.dofs.len());
        let at = model
            .dof_index(&drive.shaft, drive.z_m, Dof::Rz)
            .expect("the drive's twist is free");
        force[at] = torque_nm;
        // The held twist back in its place, at 0.
        let q = model.static_displacement(&force)?.insert_row(held_at, 0.0);
        let meshes = self
            .meshes
            .iter()
            .zip(self.transverse_directions(full))
            .map(|(m, transverse)| {
                let link = self
                    .structure
                    .meshes
                    .iter()
                    .find(|l| l.name == m.component)
                    .expect("each mesh linked");
                // k·vᵀq along the normal; `transverse` is v/cos βb.
                let normal = link.stiffness_n_per_m * m.cos_helix_base * transverse.dot(&q);
                MeshLoad {
                    mesh: m.component.clone(),
                    transverse_n: normal * m.cos_helix_base,
                    axial_n: normal * (1.0 - m.cos_helix_base.powi(2)).sqrt(),
                }
            })
            .collect();
        Ok(StaticLoads {
            torque_nm,
            bearings: full.bearing_loads(&self.structure, &q),
            meshes,
        })
    }

    /// The steady response to a rotating unbalance `unbalance_kg_m` (kg·m) on the disc `disc`
    /// with the first mesh's pinion at each of `rpms` (every shaft at its speed, gyroscopic
    /// terms on, the case's modal damping), at the unbalanced shaft's speed: the disc's orbit
    /// and each bearing's dynamic force, as the major semi-axes of their ellipses. Solved on
    /// the span of every mode of `modes` (of [`Gearbox::model`]; all of them: the full
    /// model's response).
    pub fn unbalance_response(
        &self,
        modes: &[Mode],
        disc: &str,
        unbalance_kg_m: f64,
        rpms: &[f64],
    ) -> Result<Vec<UnbalancePoint>, Error> {
        let d = self
            .structure
            .discs
            .iter()
            .find(|d| d.name == disc)
            .ok_or_else(|| {
                let known: Vec<&str> = self
                    .structure
                    .discs
                    .iter()
                    .map(|d| d.name.as_str())
                    .collect();
                Error::Usage(format!(
                    "--disc {disc}: no such disc; the structure has {}",
                    known.join(", ")
                ))
            })?;
        let model = &self.model;
        let index = |dof| {
            model
                .dof_index(&d.shaft, d.z_m, dof)
                .expect("a disc's node")
        };
        let (ux, uy) = (index(Dof::Ux), index(Dof::Uy));
        let span = model.modal_span(modes, self.modal_damping_ratio)?;
        rpms.iter()
            .map(|&rpm| {
                // F = UΩ²(cos Ωt, ±sin Ωt) for spin about ±z, the complex amplitudes on ux, uy.
                let spin = self.shaft_speed(&d.shaft, rpm);
                let w = spin.abs();
                let mut f = DVector::from_element(model.dofs.len(), Complex::new(0.0, 0.0));
                f[ux] = Complex::new(unbalance_kg_m * w * w, 0.0);
                f[uy] = Complex::new(0.0, -spin.signum() * unbalance_kg_m * w * w);
                let q = span.harmonic_response(&self.shaft_speeds(rpm), w, &f)?;
                // Each bearing's force in the real and the imaginary part of q.
                let re = model.bearing_loads(&self.structure, &q.map(|c| c.re));
                let im = model.bearing_loads(&self.structure, &q.map(|c| c.im));
                let bearings = re
                    .into_iter()
                    .zip(im)
                    .map(|(r, i)| {
                        let at = |k: usize| Complex::new(r.force_n[k], i.force_n[k]);
                        (r.bearing, major_semi_axis(at(0), at(1)))
                    })
                    .collect();
                Ok(UnbalancePoint {
                    speed_rpm: rpm,
                    disc_orbit_m: major_semi_axis(q[ux], q[uy]),
                    bearing_force_n: bearings,
                })
            })
            .collect()
    }

    /// The whirl modes up to `up_to_hz` of the 6-DOF structure with the first mesh's pinion at
    /// each of `rpms` (each shaft at its speed, gyroscopic terms on, the case's modal damping
    /// on each mode), ascending per speed: on
    /// the span of the structure's modes `modes` (of [`Gearbox::model`]) up to
    /// [`WHIRL_MODE_SPAN`] times `up_to_hz`.
    pub fn whirl_over(
        &self,
        rpms: &[f64],
        modes: &[Mode],
        up_to_hz: f64,
    ) -> Result<Vec<Vec<gear_structure::WhirlMode>>, Error> {
        let kept: Vec<Mode> = modes
            .iter()
            .filter(|m| m.frequency_hz <= WHIRL_MODE_SPAN * up_to_hz)
            .cloned()
            .collect();
        let span = self.model.modal_span(&kept, self.modal_damping_ratio)?;
        rpms.iter()
            .map(|&rpm| {
                let mut whirl = span.whirl(&self.shaft_speeds(rpm))?;
                whirl.retain(|w| w.frequency_hz <= up_to_hz);
                Ok(whirl)
            })
            .collect()
    }

    /// Each mesh's transverse stretch per unit displacement of `model`'s degrees of freedom
    /// (the structure's, or a restriction of it), m per unit: vᵀ/cos βb.
    pub fn transverse_directions(&self, model: &Model) -> Vec<DVector<f64>> {
        self.meshes
            .iter()
            .map(|m| {
                model
                    .mesh_directions
                    .iter()
                    .find(|(name, _)| *name == m.component)
                    .map_or_else(
                        || DVector::zeros(model.dofs.len()),
                        |(_, v)| v / m.cos_helix_base,
                    )
            })
            .collect()
    }
}

/// A gear blank as a rigid disc: a solid cylinder of the mean tooth diameter and the face
/// width for its mass and diametral inertia, the plan's J for its polar inertia.
fn blank(
    component: &str,
    member: &str,
    seat: &crate::case::structure::Seat,
    d_mm: f64,
    b_mm: f64,
    rho: f64,
    polar_kg_m2: f64,
) -> Disc {
    let b = b_mm * 1e-3;
    let mass = SolidBlank::new(d_mm, b_mm, rho).mass_kg;
    Disc {
        name: format!("{component}.{member}"),
        shaft: seat.shaft.clone(),
        z_m: seat.z_mm * 1e-3,
        mass_kg: mass,
        polar_inertia_kg_m2: polar_kg_m2,
        diametral_inertia_kg_m2: polar_kg_m2 / 2.0 + mass * b * b / 12.0,
        spins: true,
    }
}

/// The case's further discs, motor rotor, load and bearings.
fn add_discs_and_bearings(
    structure: &mut Structure,
    case: &LoadedCase,
    spec: &StructureSpec,
) -> Result<(), Error> {
    for d in &spec.disc {
        structure.discs.push(Disc {
            name: d.name.clone(),
            shaft: d.shaft.clone(),
            z_m: d.z_mm * 1e-3,
            mass_kg: d.mass_kg,
            polar_inertia_kg_m2: d.polar_inertia_kg_m2,
            diametral_inertia_kg_m2: d.diametral_inertia_kg_m2,
            spins: true,
        });
    }
    let dt = &case.case.drivetrain;
    for (name, place, polar, key) in [
        (
            "motor",
            &spec.motor,
            dt.motor_inertia_kg_m2,
            "drivetrain.motor_inertia_kg_m2",
        ),
        (
            "load",
            &spec.load,
            dt.load_inertia_kg_m2,
            "drivetrain.load_inertia_kg_m2",
        ),
    ] {
        if let Some(p) = place {
            let polar = polar.ok_or_else(|| {
                Error::Case(case.error(
                    key,
                    format!("structure.{name} places the {name} on a shaft; its polar inertia is {key}, which the case does not give"),
                ))
            })?;
            structure.discs.push(Disc {
                name: name.into(),
                shaft: p.shaft.clone(),
                z_m: p.z_mm * 1e-3,
                mass_kg: p.mass_kg,
                polar_inertia_kg_m2: polar,
                diametral_inertia_kg_m2: p.diametral_inertia_kg_m2,
                // The motor's rotor turns with the input shaft; the load is the vehicle's
                // inertia reflected through the wheels, not a body on the shaft's end.
                spins: name == "motor",
            });
        }
    }
    for b in &spec.bearing {
        let (kr, ka, kt) = (b.radial_n_per_m, b.axial_n_per_m, b.tilt_nm_per_rad);
        let (cr, ca) = (b.radial_damping_n_s_per_m, b.axial_damping_n_s_per_m);
        structure.bearings.push(Bearing::diagonal(
            &b.name,
            &b.shaft,
            b.z_mm * 1e-3,
            [kr, kr, ka, kt, kt, 0.0],
            [cr, cr, ca, 0.0, 0.0, 0.0],
        ));
    }
    Ok(())
}

/// The gearbox's static state under a drive torque ([`Gearbox::static_loads`]).
#[derive(Debug, Clone, Serialize)]
pub struct StaticLoads {
    /// N·m.
    pub torque_nm: f64,
    pub bearings: Vec<gear_structure::BearingLoad>,
    pub meshes: Vec<MeshLoad>,
}

/// A mesh's static force.
#[derive(Debug, Clone, Serialize)]
pub struct MeshLoad {
    pub mesh: String,
    /// In the transverse plane along the line of action, N.
    pub transverse_n: f64,
    /// Along the axes (the helical thrust), N.
    pub axial_n: f64,
}

/// The unbalance response at one speed ([`Gearbox::unbalance_response`]).
#[derive(Debug, Clone, Serialize)]
pub struct UnbalancePoint {
    /// The first mesh's pinion, r/min.
    pub speed_rpm: f64,
    /// The unbalanced disc's orbit, major semi-axis, m.
    pub disc_orbit_m: f64,
    /// Each bearing's dynamic force, major semi-axis of its ellipse, N.
    pub bearing_force_n: Vec<(String, f64)>,
}

/// The major semi-axis of the ellipse Re((a, b)·e^{iωt}): √((|a|² + |b|² + |a² + b²|)/2).
fn major_semi_axis(a: Complex<f64>, b: Complex<f64>) -> f64 {
    ((a.norm_sqr() + b.norm_sqr() + (a * a + b * b).norm()) / 2.0).sqrt()
}

/// The two models of a structure case.
pub struct Models {
    pub gearbox: Gearbox,
    pub torsional: Model,
}

impl Models {
    pub fn of(case: &LoadedCase, plan: &MeteredPlan) -> Result<Self, Error> {
        let gearbox = Gearbox::of(case, plan)?;
        let torsional = gearbox.model.torsional_only();
        Ok(Models { gearbox, torsional })
    }

    /// ("6dof", the full model), ("torsional", the twist only).
    pub fn both(&self) -> [(&'static str, &Model); 2] {
        [
            ("6dof", &self.gearbox.model),
            ("torsional", &self.torsional),
        ]
    }
}

/// An energy label as the text names it.
pub fn label(l: &EnergyLabel) -> String {
    match l {
        EnergyLabel::ShaftBending(s) => format!("{s} bending"),
        EnergyLabel::ShaftTorsion(s) => format!("{s} torsion"),
        EnergyLabel::ShaftAxial(s) => format!("{s} axial"),
        EnergyLabel::Bearing(b) => format!("bearing {b}"),
        EnergyLabel::Mesh(m) => format!("mesh {m}"),
    }
}

/// Strain-energy shares a peak's mode lists (the largest), 1.
const PEAK_SHARES: usize = 4;

/// The whirl modes are solved on the span of the structure's undamped modes up to this many
/// times the highest frequency asked for: the modes left out move those kept by 2e-4 on an
/// overhung-disc rotor (`harness/structure/tests/rotor.rs`), and the reduced problem is small.
pub const WHIRL_MODE_SPAN: f64 = 5.0;

/// A local maximum of a mesh's Kv against speed and the mode it sits on: the one that
/// contributes most to the mesh's dynamic force there (over every harmonic of every mesh's
/// excitation).
#[derive(Debug, Clone, Serialize)]
pub struct Peak {
    pub speed_rpm: f64,
    pub kv: f64,
    pub mode_hz: f64,
    /// The mode's index in [`gear_structure::Model::modes`] of its model.
    pub mode: usize,
    /// The mesh whose harmonic meets the mode, and which harmonic.
    pub excited_by: String,
    pub harmonic: u32,
    /// The mode's largest strain-energy shares, 1.
    pub energy_shares: Vec<(String, f64)>,
}

/// One model's sweep: the frequency-domain Kv per speed per mesh, each mesh's peaks, and the
/// time domain's Kv per time-domain speed per mesh.
#[derive(Debug, Clone)]
pub struct ModelSweep {
    pub model: &'static str,
    pub kv: Vec<Vec<FrequencyKv>>,
    pub peaks: Vec<Vec<Peak>>,
    pub time_domain: Vec<Vec<TimeKv>>,
    /// The frequency domain's Kv at the time domain's speeds.
    pub time_fd: Vec<Vec<FrequencyKv>>,
}

/// Mesh `m`'s Kv peak `kv` at `rpm` as the mode that contributes most to its dynamic force
/// there ([`FrequencyDomain::dominant_mode`]).
fn peak(
    plan: &MeteredPlan,
    fd: &FrequencyDomain,
    modes: &[Mode],
    m: usize,
    (rpm, kv): (f64, f64),
) -> Option<Peak> {
    let (index, src, n) = fd.dominant_mode(m, rpm)?;
    let mode = &modes[index];
    let shares: Vec<(String, f64)> = mode
        .energy_shares
        .iter()
        .take(PEAK_SHARES)
        .map(|(l, e)| (label(l), *e))
        .collect();
    Some(Peak {
        speed_rpm: rpm,
        kv,
        mode_hz: mode.frequency_hz,
        mode: index,
        excited_by: plan.meshes[src].component.clone(),
        harmonic: n,
        energy_shares: shares,
    })
}

/// The frequency-domain Kv of every mesh on the 6-DOF structure and on its torsional-only
/// restriction at each speed of `speeds`, with each curve's peaks and their modes, and the
/// time domain's ([`TimeDomain`], stepped with `settings`) at each of `time_speeds` (r/min).
pub fn fd_kv(
    case: &LoadedCase,
    plan: &MeteredPlan,
    speeds: &[f64],
    time_speeds: &[f64],
    settings: TimeSettings,
) -> Result<Vec<ModelSweep>, Error> {
    let models = Models::of(case, plan)?;
    models
        .both()
        .into_iter()
        .map(|(name, model)| {
            let modes = model.modes()?;
            let fd = FrequencyDomain::on_structure(plan, &models.gearbox, model, &modes)?;
            let kv: Vec<Vec<_>> = speeds.iter().map(|&rpm| fd.kv_at(rpm)).collect();
            let peaks = (0..plan.meshes.len())
                .map(|m| {
                    let curve: Vec<(f64, f64)> =
                        speeds.iter().zip(&kv).map(|(&s, k)| (s, k[m].kv)).collect();
                    crate::campbell::peaks(&curve)
                        .into_iter()
                        .filter_map(|p| peak(plan, &fd, &modes, m, p))
                        .collect()
                })
                .collect();
            let time_domain = match time_speeds {
                [] => Vec::new(),
                _ => {
                    let td =
                        TimeDomain::on_structure(plan, &models.gearbox, model, &modes, settings)?;
                    time_speeds
                        .iter()
                        .map(|&rpm| td.kv_at(rpm))
                        .collect::<Result<_, _>>()?
                }
            };
            Ok(ModelSweep {
                model: name,
                kv,
                peaks,
                time_domain,
                time_fd: time_speeds.iter().map(|&rpm| fd.kv_at(rpm)).collect(),
            })
        })
        .collect()
}
