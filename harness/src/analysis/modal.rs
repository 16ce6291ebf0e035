//! The plan's torsional train linearised: inertias on the angle outputs, shaft stiffnesses
//! between the angles that feed them, the mean mesh stiffness along each mesh's line of
//! action. Gives the natural frequencies (nalgebra), the decay rate of every slow mode of the
//! damped train ([`LinearTrain::decays`], which the steady-state verdict waits for) and the
//! explicit-coupling stability check.

use std::collections::HashMap;

use nalgebra::{DMatrix, DVector, SymmetricEigen};

use cosim_engine::plan::{kind_from_element_fmu_start, Kind, Value, ELEMENT_FMU};

use super::plan_error;
use super::MeteredPlan;
use crate::Error;
use model_description::gearmesh as g;
use model_description::VarRef;

/// Largest ω_c·h accepted for a shaft coupled explicitly between two components, where ω_c is
/// the shaft's natural angular frequency between its two end inertias.
pub const MAX_COUPLING_PRODUCT: f64 = 0.3;

/// An eigenvalue of the mass-normalised stiffness at most this fraction of the largest is a
/// rigid-body mode (0 Hz, round-off), 1.
const RIGID_BODY_EIGENVALUE: f64 = 1e-9;

/// The linearised train: one degree of freedom per angle output ("component.variable"), and
/// per translation output (`x1`, `y1`, `x2`, `y2`) of a GearMesh with lateral degrees of
/// freedom.
#[derive(Debug, Clone)]
pub struct LinearTrain {
    pub dofs: Vec<String>,
    /// kg·m² for a rotation, kg for a translation (infinite for a prescribed motion).
    pub inertia_kg_m2: Vec<f64>,
    /// N·m/rad
    pub stiffness: DMatrix<f64>,
    /// (shaft component, its ω_c in rad/s)
    pub shaft_rates: Vec<(String, f64)>,
    /// Every spring of the train, as assembled into `stiffness`.
    pub springs: Vec<Spring>,
    /// The speed-dependent torques to the fixed frame, linearised: a PI motor's controller
    /// (ki N·m/rad as a spring to its reference angle, kp N·m·s/rad as a damper), a
    /// speed-proportional load (its coefficient as a damper). Left out of `stiffness` and of
    /// [`LinearTrain::modes`] (the free train, as `gearkv modes` reports it); taken into
    /// [`LinearTrain::decays`], where they set how fast the train's speed settles.
    pub grounds: Vec<Spring>,
}

impl Spring {
    /// The stretch of the spring for displacements `u` of the degrees of freedom.
    pub fn stretch(&self, u: &[f64]) -> f64 {
        self.terms.iter().map(|&(d, c)| c * u[d]).sum()
    }
}

/// A spring on degrees of freedom: its stretch is Σ c·u over its terms (dof, c) — a mesh:
/// rb1·φ1 − rb2·φ2 (+ y1 − y2 with lateral degrees of freedom), a shaft: φa − φb, a bearing:
/// its gear's translation.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Spring {
    /// "component" for a shaft element, "component.shaft1"/"shaft2" for a port shaft,
    /// "component.mesh" for a mesh, "component.bearing1_x" … for a bearing.
    pub name: String,
    /// (degree of freedom, coefficient): m for a mesh's rotations, 1 for a translation or a
    /// shaft's rotation.
    pub terms: Vec<(usize, f64)>,
    /// N/m for a mesh, N·m/rad for a shaft.
    pub stiffness: f64,
    /// The viscous damping in parallel: N·s/m for a mesh, N·m·s/rad for a shaft.
    pub damping: f64,
}

/// How fast one mode of the damped linearised train decays: an eigenvalue λ of its first-order
/// system (free motion ∝ e^(λt)).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Decay {
    /// |λ|/2π: the mode's undamped natural frequency for a lightly damped mode, Hz.
    pub frequency_hz: f64,
    /// −Re λ = ζω, 1/s; the mode's time constant is its inverse.
    pub decay_rate_per_s: f64,
    /// −Re λ/|λ| = ζ, 1.
    pub damping_ratio: f64,
}

impl Decay {
    /// 1/(ζω), s (infinite for an undamped mode).
    pub fn time_constant_s(&self) -> f64 {
        if self.decay_rate_per_s > 0.0 {
            1.0 / self.decay_rate_per_s
        } else {
            f64::INFINITY
        }
    }
}

/// An eigenvalue of the scaled first-order system of at most this magnitude (|λ|/ω_cut) is the
/// free train's rigid-body drift (a double zero, which round-off splits by about √ε), 1.
const RIGID_BODY_DECAY: f64 = 1e-6;

/// A natural mode of the free train.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Mode {
    pub frequency_hz: f64,
    /// Angle of each degree of freedom ([`LinearTrain::dofs`]), scaled so that the largest is
    /// 1 (0 for a prescribed motion), rad.
    pub shape: Vec<f64>,
    /// Share of the mode's strain energy in each spring, in the order of
    /// [`LinearTrain::springs`]; they sum to 1.
    pub strain_energy: Vec<f64>,
}

fn real(
    start: &std::collections::BTreeMap<String, Value>,
    name: &str,
    component: &str,
) -> Result<f64, Error> {
    match start.get(name) {
        Some(Value::Real(x)) => Ok(*x),
        Some(Value::Integer(x)) => Ok(*x as f64),
        _ => Err(plan_error(vec![format!(
            "{component}.{name}: a GearMesh component needs this start value for the linearised train"
        )])),
    }
}

/// The mean mesh stiffness of a GearMesh component on the tooth-pair-resolved law, linearised
/// about its static state under `force_n` (N): the model's own `PairMesh` from its start values
/// (single-pair stiffness, relief, contact ratio; ideal teeth), the mean over a mesh cycle of
/// the loaded pairs' stiffness, and the mean of Σ k_pair that GearMesh's damping ratio refers
/// to, N/m; and on the impact law the mean of the loaded contacts' damping, N·s/m (else 0).
fn pair_law_mean(
    start: &std::collections::BTreeMap<String, Value>,
    component: &str,
    force_n: f64,
) -> Result<(f64, f64, f64), Error> {
    let (mesh, b) = pair_mesh(start, component)?;
    Ok((
        mesh.mean_loaded_stiffness(force_n, b),
        mesh.k_mean,
        mesh.mean_loaded_damping(force_n, b),
    ))
}

/// The model's own `PairMesh` of a GearMesh component on the pair law, from its start values
/// (ideal teeth), and its half backlash, m.
fn pair_mesh(
    start: &std::collections::BTreeMap<String, Value>,
    component: &str,
) -> Result<(gearmesh_model::PairMesh, f64), Error> {
    let array = |count: VarRef, var: VarRef| -> Vec<f64> {
        let n = match start.get(count.name) {
            Some(Value::Integer(n)) => (*n).clamp(0, i64::from(var.count)) as u32,
            _ => var.count,
        };
        (0..n)
            .map(
                |i| match start.get(&g::VARIABLES[var.index].element_name(i)) {
                    Some(Value::Real(x)) => *x,
                    _ => 0.0,
                },
            )
            .collect()
    };
    let k = array(g::PAIR_K_SAMPLES, g::PAIR_K);
    let relief = array(g::RELIEF_SAMPLES, g::RELIEF);
    if k.len() < 2 {
        return Err(plan_error(vec![format!(
            "{component}.{}: the pair law needs at least 2 single-pair stiffness samples for the linearised train",
            g::PAIR_K_SAMPLES.name
        )]));
    }
    let teeth = |name: &str| real(start, name, component).map(|z| z as u32);
    let extension = |name: &str| real(start, name, component).unwrap_or(0.0);
    let mesh = gearmesh_model::PairMesh::extended(
        (teeth(g::Z1.name)?, teeth(g::Z2.name)?),
        (
            real(start, g::PAIR_CONTACT_RATIO.name, component)?,
            extension(g::PAIR_ENTRY_EXTENSION.name),
            extension(g::PAIR_EXIT_EXTENSION.name),
        ),
        &k,
        (relief.len() >= 2).then_some(relief.as_slice()),
        (Vec::new(), Vec::new()),
    );
    let mesh = match start.get(g::IMPACT_LAW.name) {
        Some(Value::Boolean(true)) => {
            let r = |v: VarRef| real(start, v.name, component);
            let law = gearmesh_model::Impact::new(&gearmesh_model::ImpactInput {
                stiffness: r(g::IMPACT_STIFFNESS)?,
                exponent: r(g::IMPACT_EXPONENT)?,
                damping_n_s_per_m: r(g::IMPACT_DAMPING)?,
                depth_m: r(g::IMPACT_DEPTH)?,
                penetration_max_m: r(g::IMPACT_PENETRATION_MAX)?,
            })
            .map_err(|e| plan_error(vec![format!("{component}.{e}")]))?;
            mesh.with_impact(law)
        }
        _ => mesh.with_face_mismatch(extension(g::FACE_MISMATCH.name)),
    };
    let b = real(start, g::BACKLASH_HALF.name, component).unwrap_or(0.0);
    Ok((mesh, b))
}

/// Samples of a mesh cycle: at the midpoints (i + ½)/[`CYCLE_SAMPLES`] of the roll position,
/// the points the pair law's cycle means are taken at, so that the samples' mean is the
/// train's mean mesh stiffness.
pub const CYCLE_SAMPLES: usize = 512;

/// The static mesh force of GearMesh component `c` in `plan`, N: its metered mesh's, else
/// the pinion torque over rb1.
fn static_force_n(plan: &MeteredPlan, c: &cosim_engine::ComponentPlan) -> Result<f64, Error> {
    let rb1 = real(&c.start, g::RB1.name, &c.name)?;
    Ok(plan
        .meshes
        .iter()
        .find(|m| m.component == c.name)
        .map(|m| m.static_force_n)
        .unwrap_or_else(|| real(&c.start, g::TAU1.name, &c.name).unwrap_or(0.0) / rb1))
}

/// The mesh stiffness of GearMesh component `component` over one mesh cycle, linearised about
/// its static state, at the [`CYCLE_SAMPLES`] midpoints, N/m: on the pair law the loaded
/// pairs' tangent stiffness at the static deflection under the static mesh force (its mean
/// is the train's mesh spring), else the Fourier series k_mean + Σ k_cos[n]·cos nψ +
/// k_sin[n]·sin nψ of the start values (ψ = 2π × the roll position).
pub fn mesh_stiffness_cycle(plan: &MeteredPlan, component: &str) -> Result<Vec<f64>, Error> {
    let c = plan
        .component(component)
        .ok_or_else(|| plan_error(vec![format!("no component {component}")]))?;
    let at = |i: usize| (i as f64 + 0.5) / CYCLE_SAMPLES as f64;
    if let Some(Value::Boolean(true)) = c.start.get(g::PAIR_LAW.name) {
        let force = static_force_n(plan, c)?;
        let (mesh, b) = pair_mesh(&c.start, component)?;
        return Ok((0..CYCLE_SAMPLES)
            .map(|i| mesh.loaded_stiffness(at(i), force, b))
            .collect());
    }
    let harmonics = match c.start.get(g::K_HARMONICS.name) {
        Some(Value::Integer(n)) => (*n).clamp(0, i64::from(g::K_COS.count)) as u32,
        _ => g::K_COS.count,
    };
    let coefficient =
        |array: VarRef, n: u32| match c.start.get(&g::VARIABLES[array.index].element_name(n)) {
            Some(Value::Real(x)) => *x,
            _ => 0.0,
        };
    let series = gearmesh_model::FourierSeries {
        mean: real(&c.start, g::K_MEAN.name, component)?,
        cos: (0..harmonics).map(|n| coefficient(g::K_COS, n)).collect(),
        sin: (0..harmonics).map(|n| coefficient(g::K_SIN, n)).collect(),
    };
    Ok((0..CYCLE_SAMPLES)
        .map(|i| {
            let psi = 2.0 * std::f64::consts::PI * at(i);
            series.value(&gearmesh_model::Harmonics::new(psi, harmonics as usize))
        })
        .collect())
}

/// The pinion's start angle φ1(0) of a GearMesh component, rad (0 when not set).
pub fn pinion_start_angle(c: &cosim_engine::ComponentPlan) -> f64 {
    match c.start.get(g::PHI1_START.name) {
        Some(Value::Real(x)) => *x,
        _ => 0.0,
    }
}

/// `plan` with its Element.fmu components as their in-process elements (borrowed as it is
/// where it has none).
fn elements_in_process(plan: &MeteredPlan) -> std::borrow::Cow<'_, MeteredPlan> {
    let is_element = |k: &Kind| matches!(k, Kind::Fmu { model, .. } if model == ELEMENT_FMU);
    if !plan.components.iter().any(|c| is_element(&c.kind)) {
        return std::borrow::Cow::Borrowed(plan);
    }
    let mut p = plan.clone();
    for c in &mut p.components {
        if is_element(&c.kind) {
            if let Some(k) = kind_from_element_fmu_start(&c.start) {
                c.kind = k;
                c.start.clear();
            }
        }
    }
    std::borrow::Cow::Owned(p)
}

/// A mesh spring as read from a component: its component, its terms (degree of freedom's
/// path, coefficient: m for a rotation, 1 for a translation), stiffness N/m, damping N·s/m.
type MeshTerms = (String, Vec<(String, f64)>, f64, f64);

/// A bearing as read from a component: the translation's path, the component, its stiffness
/// variable's name, stiffness N/m, damping N·s/m.
type BearingTerms = (String, String, &'static str, f64, f64);

/// The train's degrees of freedom and the springs on them, as the plan's components are
/// read in order.
#[derive(Default)]
struct TrainDofs {
    /// Each degree of freedom's path, "component.variable".
    dofs: Vec<String>,
    /// kg·m² for a rotation, kg for a translation (infinite: a prescribed motion).
    inertia: Vec<f64>,
    at: HashMap<String, usize>,
    meshes: Vec<MeshTerms>,
    bearings: Vec<BearingTerms>,
    /// (dof path, stiffness, damping) to the fixed frame.
    to_ground: Vec<(String, f64, f64)>,
}

impl TrainDofs {
    fn add(&mut self, path: String, j: f64) {
        self.at.insert(path.clone(), self.dofs.len());
        self.dofs.push(path);
        self.inertia.push(j);
    }

    /// The degrees of freedom and springs of component `c` of `plan`.
    fn component(
        &mut self,
        plan: &MeteredPlan,
        c: &cosim_engine::ComponentPlan,
    ) -> Result<(), Error> {
        let p = |v: &str| format!("{}.{v}", c.name);
        match &c.kind {
            Kind::Fmu { .. } if c.start.contains_key(g::K_MEAN.name) => self.gearmesh(plan, c)?,
            Kind::Fmu { .. } | Kind::Torque { .. } | Kind::Shaft { .. } => {}
            Kind::SpeedSource { .. } => self.add(p("phi"), f64::INFINITY),
            Kind::PiMotor {
                inertia_kg_m2,
                kp_nm_s_per_rad,
                ki_nm_per_rad,
                ..
            } => {
                self.add(p("phi"), *inertia_kg_m2);
                self.to_ground
                    .push((p("phi"), *ki_nm_per_rad, *kp_nm_s_per_rad));
            }
            Kind::Inertia {
                inertia_kg_m2,
                load,
                ..
            } => {
                self.add(p("phi"), *inertia_kg_m2);
                if let gear_drivetrain::LoadTorque::SpeedProportional {
                    coefficient_nm_s_per_rad,
                } = load
                {
                    self.to_ground
                        .push((p("phi"), 0.0, *coefficient_nm_s_per_rad));
                }
            }
        }
        Ok(())
    }

    /// A GearMesh (or any FMU with its parameters): two inertias and a mesh spring, and on
    /// the lateral model each gear's translations on its bearing.
    fn gearmesh(
        &mut self,
        plan: &MeteredPlan,
        c: &cosim_engine::ComponentPlan,
    ) -> Result<(), Error> {
        let p = |v: &str| format!("{}.{v}", c.name);
        let r = |n: &str| real(&c.start, n, &c.name);
        let (j1, j2, rb1, rb2) = (
            r(g::J1.name)?,
            r(g::J2.name)?,
            r(g::RB1.name)?,
            r(g::RB2.name)?,
        );
        self.add(p(g::PHI1.name), j1);
        self.add(p(g::PHI2.name), j2);
        let (km, km_damping, c_contact) = match c.start.get(g::PAIR_LAW.name) {
            Some(Value::Boolean(true)) => {
                pair_law_mean(&c.start, &c.name, static_force_n(plan, c)?)?
            }
            _ => {
                let k = r(g::K_MEAN.name)?;
                (k, k, 0.0)
            }
        };
        // The mesh damping as GearMesh computes it from its parameters.
        // (plus, on the impact law, its contacts' damping linearised likewise).
        let c_mesh = c_contact
            + match c.start.get(g::USE_DAMPING_RATIO.name) {
                Some(Value::Boolean(false)) => r(g::MESH_DAMPING.name).unwrap_or(0.0),
                _ => gearmesh_model::damping_from_ratio(
                    r(g::DAMPING_RATIO.name)?,
                    km_damping,
                    gearmesh_model::equivalent_mass_kg(j1, j2, rb1, rb2),
                ),
            };
        let mut terms = vec![(p(g::PHI1.name), rb1), (p(g::PHI2.name), -rb2)];
        if let Some(Value::Boolean(true)) = c.start.get(g::LATERAL.name) {
            // Each gear's translations on its bearing; the mesh spring stretches
            // with y1 − y2 too (flank friction is left out: it is not symmetric).
            let gears = [
                (
                    g::M1,
                    [
                        (g::X1, g::BEARING1_KX, g::BEARING1_CX),
                        (g::Y1, g::BEARING1_KY, g::BEARING1_CY),
                    ],
                ),
                (
                    g::M2,
                    [
                        (g::X2, g::BEARING2_KX, g::BEARING2_CX),
                        (g::Y2, g::BEARING2_KY, g::BEARING2_CY),
                    ],
                ),
            ];
            for (mass, dirs) in gears {
                let m = r(mass.name)?;
                for (dof, k_b, c_b) in dirs {
                    self.add(p(dof.name), m);
                    let damping = r(c_b.name).unwrap_or(0.0);
                    self.bearings.push((
                        p(dof.name),
                        c.name.clone(),
                        k_b.name,
                        r(k_b.name)?,
                        damping,
                    ));
                }
            }
            terms.push((p(g::Y1.name), 1.0));
            terms.push((p(g::Y2.name), -1.0));
        }
        self.meshes.push((c.name.clone(), terms, km, c_mesh));
        Ok(())
    }
}

/// The springs of a train as they are assembled into its stiffness matrix.
struct SpringSet {
    /// N/m, N·m/rad.
    k: DMatrix<f64>,
    springs: Vec<Spring>,
    /// Each shaft's rate √(k·(1/Ja + 1/Jb)), rad/s.
    shaft_rates: Vec<(String, f64)>,
}

impl SpringSet {
    fn add(&mut self, name: String, terms: Vec<(usize, f64)>, (stiffness, damping): (f64, f64)) {
        for &(a, ca) in &terms {
            for &(b, cb) in &terms {
                self.k[(a, b)] += stiffness * ca * cb;
            }
        }
        self.springs.push(Spring {
            name,
            terms,
            stiffness,
            damping,
        });
    }

    /// A shaft `name` of stiffness `k` (N·m/rad) and damping `c` (N·m·s/rad) between the
    /// rotations `a` and `b` of inertias `inertia`.
    fn shaft(&mut self, name: String, (a, b): (usize, usize), (k, c): (f64, f64), inertia: &[f64]) {
        self.add(name.clone(), vec![(a, 1.0), (b, -1.0)], (k, c));
        self.shaft_rates
            .push((name, (k * (1.0 / inertia[a] + 1.0 / inertia[b])).sqrt()));
    }
}

/// Port shafts of FMU components: `<port>_stiffness` between an angle output and the angle
/// that feeds the port's far-end input.
const PORTS: [(VarRef, VarRef, VarRef, VarRef); 2] = [
    (
        g::SHAFT1_STIFFNESS,
        g::SHAFT1_DAMPING,
        g::PHI1,
        g::PHI1_DRIVE,
    ),
    (
        g::SHAFT2_STIFFNESS,
        g::SHAFT2_DAMPING,
        g::PHI2,
        g::PHI2_LOAD,
    ),
];

impl LinearTrain {
    /// Builds the train of `plan`. FMU components with GearMesh's parameters contribute J1 at `phi1`, J2 at
    /// `phi2` and k_mean along δ = rb1·φ1 − rb2·φ2, from their start values.
    pub fn of(plan: &MeteredPlan) -> Result<Self, Error> {
        let plan = &*elements_in_process(plan);
        let mut d = TrainDofs::default();
        for c in &plan.components {
            d.component(plan, c)?;
        }
        let n = d.dofs.len();
        let mut set = SpringSet {
            k: DMatrix::<f64>::zeros(n, n),
            springs: Vec::new(),
            shaft_rates: Vec::new(),
        };
        for (component, terms, km, c) in &d.meshes {
            let terms = terms.iter().map(|(dof, x)| (d.at[dof], *x)).collect();
            set.add(mesh_spring_name(component), terms, (*km, *c));
        }
        for (dof, component, k_name, k_b, c_b) in &d.bearings {
            let name = format!("{component}.{}", k_name.replace("_k", "_"));
            set.add(name, vec![(d.at[dof], 1.0)], (*k_b, *c_b));
        }
        let feeding = |to: String| -> Option<usize> {
            let from = &plan.connections.iter().find(|c| c.to == to)?.from;
            d.at.get(from).copied()
        };
        for c in &plan.components {
            if !matches!(c.kind, Kind::Fmu { .. }) {
                continue;
            }
            for (stiffness, damping, own, far) in PORTS {
                let (stiffness, own, far) = (stiffness.name, own.name, far.name);
                let c_port = match c.start.get(damping.name) {
                    Some(Value::Real(c)) => *c,
                    _ => 0.0,
                };
                let k_port = match c.start.get(stiffness) {
                    Some(Value::Real(k)) if *k > 0.0 => *k,
                    _ => continue,
                };
                let (Some(&a), Some(b)) = (
                    d.at.get(&format!("{}.{own}", c.name)),
                    feeding(format!("{}.{far}", c.name)),
                ) else {
                    return Err(plan_error(vec![format!(
                        "{}: {stiffness} is set but {}.{far} is not fed by an angle output of an inertia",
                        c.name, c.name
                    )]));
                };
                let name = format!("{}.{}", c.name, &stiffness[..6]);
                set.shaft(name, (a, b), (k_port, c_port), &d.inertia);
            }
        }
        for c in &plan.components {
            if let Kind::Shaft { shaft } = &c.kind {
                let ends = (
                    feeding(format!("{}.phi_a", c.name)),
                    feeding(format!("{}.phi_b", c.name)),
                );
                let (Some(a), Some(b)) = ends else {
                    return Err(plan_error(vec![format!(
                        "shaft {}: phi_a and phi_b must both be fed by angle outputs of inertias",
                        c.name
                    )]));
                };
                set.shaft(
                    c.name.clone(),
                    (a, b),
                    (shaft.stiffness_nm_per_rad, shaft.damping_nm_s_per_rad),
                    &d.inertia,
                );
            }
        }
        let grounds = d
            .to_ground
            .iter()
            .map(|(dof, stiffness, damping)| Spring {
                name: format!("{dof}.ground"),
                terms: vec![(d.at[dof], 1.0)],
                stiffness: *stiffness,
                damping: *damping,
            })
            .collect();
        Ok(Self {
            dofs: d.dofs,
            inertia_kg_m2: d.inertia,
            stiffness: set.k,
            shaft_rates: set.shaft_rates,
            springs: set.springs,
            grounds,
        })
    }

    /// The train of `plan` linearised, its first metered mesh and its free degrees of
    /// freedom ([`Self::free_dofs`]): where the Floquet map and the frequency domain start.
    pub fn metered(plan: &MeteredPlan) -> Result<(Self, &super::MeshMeterPlan, Vec<usize>), Error> {
        let train = Self::of(plan)?;
        let first = plan
            .meshes
            .first()
            .ok_or_else(|| plan_error(vec!["the plan meters no mesh".into()]))?;
        let free = train.free_dofs();
        Ok((train, first, free))
    }

    /// The free degrees of freedom (finite inertia; a prescribed motion is held), in order.
    pub fn free_dofs(&self) -> Vec<usize> {
        (0..self.dofs.len())
            .filter(|&i| self.inertia_kg_m2[i].is_finite())
            .collect()
    }

    /// `spring`'s direction in the coordinates `free` ([`Self::free_dofs`]): its stretch is
    /// g·q; terms on a held degree of freedom drop out.
    pub fn direction(spring: &Spring, free: &[usize]) -> DVector<f64> {
        let mut g = DVector::zeros(free.len());
        for &(d, c) in &spring.terms {
            if let Some(r) = free.iter().position(|&f| f == d) {
                g[r] += c;
            }
        }
        g
    }

    /// The mesh spring of GearMesh component `component`.
    pub fn mesh_spring(&self, component: &str) -> Option<&Spring> {
        self.springs
            .iter()
            .find(|s| s.name == mesh_spring_name(component))
    }

    /// The mesh mode of GearMesh component `component`: of the natural modes ([`Self::modes`]),
    /// the one with the largest share of its strain energy in that mesh's spring. `None` when
    /// the train has no such mesh, or its linearised stiffness is not positive (N/m), so that
    /// no mode strains it. This is the one mesh natural frequency fe that gearkv calibrates
    /// to, prints, and divides fm by (N = fm/fe).
    pub fn mesh_mode(&self, component: &str) -> Option<Mode> {
        let name = mesh_spring_name(component);
        let spring = self
            .springs
            .iter()
            .position(|s| s.name == name && s.stiffness > 0.0)?;
        self.modes()
            .into_iter()
            .filter(|m| m.strain_energy[spring] > 0.0)
            .max_by(|a, b| a.strain_energy[spring].total_cmp(&b.strain_energy[spring]))
    }

    /// Natural frequencies of the free (undamped) train with prescribed motions held, Hz,
    /// ascending; rigid-body modes (0 Hz) left out.
    pub fn natural_frequencies_hz(&self) -> Vec<f64> {
        self.modes().iter().map(|m| m.frequency_hz).collect()
    }

    /// The free degrees of freedom and the eigen-decomposition of the mass-normalised
    /// stiffness M^-½ K M^-½ over them (symmetric), with the largest eigenvalue.
    fn eigen(&self) -> Option<(Vec<usize>, SymmetricEigen<f64, nalgebra::Dyn>, f64)> {
        let free = self.free_dofs();
        let m = free.len();
        if m == 0 {
            return None;
        }
        let a = DMatrix::from_fn(m, m, |i, j| {
            let (p, q) = (free[i], free[j]);
            self.stiffness[(p, q)] / (self.inertia_kg_m2[p] * self.inertia_kg_m2[q]).sqrt()
        });
        let eig = SymmetricEigen::new(a);
        let largest = eig.eigenvalues.iter().cloned().fold(0.0, f64::max);
        Some((free, eig, largest))
    }

    /// The number of rigid-body modes (0 Hz) of the free train, count.
    pub fn rigid_body_modes(&self) -> usize {
        self.eigen().map_or(0, |(_, eig, largest)| {
            eig.eigenvalues
                .iter()
                .filter(|&&l| l <= RIGID_BODY_EIGENVALUE * largest)
                .count()
        })
    }

    /// The natural modes of the free (undamped) train with prescribed motions held, ascending
    /// in frequency; rigid-body modes (0 Hz) left out.
    pub fn modes(&self) -> Vec<Mode> {
        let Some((free, eig, largest)) = self.eigen() else {
            return Vec::new();
        };
        let m = free.len();
        let mut modes: Vec<Mode> = (0..m)
            .filter(|&i| eig.eigenvalues[i] > RIGID_BODY_EIGENVALUE * largest)
            .map(|i| {
                let mut shape = vec![0.0; self.dofs.len()];
                for (r, &p) in free.iter().enumerate() {
                    shape[p] = eig.eigenvectors[(r, i)] / self.inertia_kg_m2[p].sqrt();
                }
                let scale = shape
                    .iter()
                    .fold(0.0f64, |s, x| if x.abs() > s.abs() { *x } else { s });
                shape.iter_mut().for_each(|x| *x /= scale);
                let energy: Vec<f64> = self
                    .springs
                    .iter()
                    .map(|s| 0.5 * s.stiffness * s.stretch(&shape).powi(2))
                    .collect();
                let total: f64 = energy.iter().sum();
                Mode {
                    frequency_hz: eig.eigenvalues[i].sqrt() / (2.0 * std::f64::consts::PI),
                    shape,
                    strain_energy: energy.iter().map(|e| e / total).collect(),
                }
            })
            .collect();
        modes.sort_by(|x, y| x.frequency_hz.total_cmp(&y.frequency_hz));
        modes
    }
}

impl LinearTrain {
    /// The decay of every mode of the damped train below `below_hz`, slowest first: the
    /// eigenvalues of the first-order system ẋ = A·x, x = (q, q̇), of the free degrees of
    /// freedom with every spring's stiffness and viscous damping and the [`grounds`]
    /// (controllers, speed-proportional loads).
    ///
    /// Solved in the basis of the undamped modes (of the stiffness with the grounds) below
    /// `below_hz`, mass-normalised, with the damping projected on them (modal truncation: the
    /// modes above couple to these only through the damping, which is light), and time scaled
    /// by ω_cut = 2π·`below_hz` so that the matrix is of order 1. A rigid-body mode (a free
    /// train's angle) has no decay and is left out; so is a pair λ, λ̄'s second member.
    /// Errors when the eigenvalue iteration does not converge.
    ///
    /// [`grounds`]: LinearTrain::grounds
    pub fn decays(&self, below_hz: f64) -> Result<Vec<Decay>, Error> {
        let free = self.free_dofs();
        let m = free.len();
        if m == 0 || below_hz <= 0.0 {
            return Ok(Vec::new());
        }
        let n = self.dofs.len();
        let mut k = self.stiffness.clone();
        let mut c = DMatrix::<f64>::zeros(n, n);
        for (s, with_stiffness) in self
            .springs
            .iter()
            .map(|s| (s, false))
            .chain(self.grounds.iter().map(|s| (s, true)))
        {
            for &(a, ca) in &s.terms {
                for &(b, cb) in &s.terms {
                    c[(a, b)] += s.damping * ca * cb;
                    if with_stiffness {
                        k[(a, b)] += s.stiffness * ca * cb;
                    }
                }
            }
        }
        let normalised = |x: &DMatrix<f64>| {
            DMatrix::from_fn(m, m, |i, j| {
                let (p, q) = (free[i], free[j]);
                x[(p, q)] / (self.inertia_kg_m2[p] * self.inertia_kg_m2[q]).sqrt()
            })
        };
        let eig = SymmetricEigen::new(normalised(&k));
        let largest = eig.eigenvalues.iter().cloned().fold(0.0, f64::max);
        let w_cut = 2.0 * std::f64::consts::PI * below_hz;
        let kept: Vec<usize> = (0..m)
            .filter(|&i| eig.eigenvalues[i] < w_cut * w_cut)
            .collect();
        let r = kept.len();
        if r == 0 {
            return Ok(Vec::new());
        }
        let phi = DMatrix::from_fn(m, r, |i, j| eig.eigenvectors[(i, kept[j])]);
        let c_modal = phi.transpose() * normalised(&c) * &phi;
        let mut a = DMatrix::<f64>::zeros(2 * r, 2 * r);
        for i in 0..r {
            a[(i, r + i)] = 1.0;
            let l = eig.eigenvalues[kept[i]];
            let w2 = if l <= RIGID_BODY_EIGENVALUE * largest {
                0.0
            } else {
                l
            };
            a[(r + i, i)] = -w2 / (w_cut * w_cut);
            for j in 0..r {
                a[(r + i, r + j)] = -c_modal[(i, j)] / w_cut;
            }
        }
        let schur = nalgebra::linalg::Schur::try_new(a, 1e-14, 100_000).ok_or_else(|| {
            plan_error(vec![
                "the decay rates of the linearised train: the eigenvalue iteration did not converge"
                    .into(),
            ])
        })?;
        let mut out: Vec<Decay> = schur
            .complex_eigenvalues()
            .iter()
            .filter(|l| l.im >= 0.0 && l.norm() > RIGID_BODY_DECAY)
            .map(|l| Decay {
                frequency_hz: l.norm() * w_cut / (2.0 * std::f64::consts::PI),
                decay_rate_per_s: -l.re * w_cut,
                damping_ratio: -l.re / l.norm(),
            })
            .collect();
        out.sort_by(|x, y| x.decay_rate_per_s.total_cmp(&y.decay_rate_per_s));
        Ok(out)
    }
}

/// The name of a GearMesh component's mesh spring in the train.
fn mesh_spring_name(component: &str) -> String {
    format!("{component}.mesh")
}

/// Refuses a plan whose step is too long for an explicit shaft coupling (ω_c·h >
/// [`MAX_COUPLING_PRODUCT`]), naming the shaft and the largest step allowed.
pub fn check_coupling(plan: &MeteredPlan) -> Result<(), Error> {
    let train = LinearTrain::of(plan)?;
    for (name, rate) in &train.shaft_rates {
        if rate * plan.step_s > MAX_COUPLING_PRODUCT {
            return Err(Error::Coupling(format!(
                "the communication step {} s is too long for shaft {name} (coupling frequency {rate:.0} rad/s): the explicit coupling needs a step <= {:.3e} s",
                plan.step_s,
                MAX_COUPLING_PRODUCT / rate
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An inertia `j` (kg·m²) on a shaft (k N·m/rad, c N·m·s/rad) to a held motion, and the
    /// grounds given.
    fn oscillator(j: f64, k: f64, c: f64, grounds: Vec<Spring>) -> LinearTrain {
        LinearTrain {
            dofs: vec!["motor.phi".into(), "load.phi".into()],
            inertia_kg_m2: vec![f64::INFINITY, j],
            stiffness: DMatrix::from_row_slice(2, 2, &[k, -k, -k, k]),
            shaft_rates: Vec::new(),
            springs: vec![Spring {
                name: "shaft".into(),
                terms: vec![(0, 1.0), (1, -1.0)],
                stiffness: k,
                damping: c,
            }],
            grounds,
        }
    }

    /// A damped single-DOF oscillator decays at c/(2J) with ζ = c/(2√(kJ)), its frequency
    /// √(k/J); below a cut-off under it, nothing is reported.
    #[test]
    fn a_damped_oscillator_decays_at_its_zeta_omega() {
        let (j, k, c) = (0.5, 2.0e4, 2.0);
        let d = oscillator(j, k, c, Vec::new()).decays(1e4).unwrap();
        assert_eq!(d.len(), 1, "{d:?}");
        let w = (k / j).sqrt();
        assert!(
            (d[0].decay_rate_per_s - c / (2.0 * j)).abs() < 1e-9 * w,
            "{d:?}"
        );
        assert!((d[0].damping_ratio - c / (2.0 * (k * j).sqrt())).abs() < 1e-12);
        assert!((d[0].frequency_hz * 2.0 * std::f64::consts::PI - w).abs() < 1e-9 * w);
        assert!((d[0].time_constant_s() - 2.0 * j / c).abs() < 1e-9);
        let below = oscillator(j, k, c, Vec::new()).decays(0.5 * w / (2.0 * std::f64::consts::PI));
        assert!(below.unwrap().is_empty());
    }

    /// An overdamped mode gives two real eigenvalues, the slow one first; a free rigid body
    /// none; a PI controller to the frame (ki as a spring, kp as a damper) turns the free
    /// inertia's rigid-body mode into one that decays at kp/(2J).
    #[test]
    fn overdamped_rigid_and_controlled_modes() {
        let (j, k): (f64, f64) = (1.0, 100.0);
        let c = 4.0 * (k * j).sqrt(); // ζ = 2
        let d = oscillator(j, k, c, Vec::new()).decays(1e3).unwrap();
        assert_eq!(d.len(), 2, "{d:?}");
        let disc = (c * c / (4.0 * j * j) - k / j).sqrt();
        let slow = c / (2.0 * j) - disc;
        assert!((d[0].decay_rate_per_s - slow).abs() < 1e-9 * slow, "{d:?}");

        let mut free = oscillator(2.0, 0.0, 0.0, Vec::new());
        free.inertia_kg_m2[0] = 3.0;
        free.stiffness[(0, 0)] = 1e4;
        free.stiffness[(0, 1)] = -1e4;
        free.stiffness[(1, 0)] = -1e4;
        free.stiffness[(1, 1)] = 1e4;
        free.springs[0].stiffness = 1e4;
        free.springs[0].damping = 1.0;
        let flexible = free.decays(1e4).unwrap();
        assert_eq!(
            flexible.len(),
            1,
            "the rigid-body mode has no decay: {flexible:?}"
        );

        let (kp, ki) = (2.0, 40.0);
        let pi = Spring {
            name: "load.phi.ground".into(),
            terms: vec![(1, 1.0)],
            stiffness: ki,
            damping: kp,
        };
        let d = oscillator(j, 0.0, 0.0, vec![pi]).decays(1e3).unwrap();
        assert_eq!(d.len(), 1, "{d:?}");
        assert!(
            (d[0].decay_rate_per_s - kp / (2.0 * j)).abs() < 1e-9,
            "{d:?}"
        );
    }
}
