//! A resolved case as one system plan for the engine (`cosim-engine`): the drive, the input
//! shaft, one GearMesh component per stage with the shafts between stages, the output shaft
//! and the load. The same plan is what gearkv's master runs and what `gearkv params --json`
//! prints; the start conditions (meshes in static equilibrium, shafts pre-twisted by the
//! torque they carry) exist only here.

use std::collections::BTreeMap;

use cosim_engine::{ComponentPlan, Connection, Kind, Plan, Value};

use crate::analysis::{MeshMeterPlan, MeteredPlan};
use gear_drivetrain::{Drive, Drivetrain, Load, LoadTorque, Shaft};
use model_description::{element as e, gearmesh as v, VarRef};

use crate::case::{Resolved, Start};

/// The name of stage `i`'s mesh component (of `n`): "mesh" for a single pair, else "mesh1"….
pub fn mesh_name(i: usize, n: usize) -> String {
    if n == 1 {
        "mesh".into()
    } else {
        format!("mesh{}", i + 1)
    }
}

/// A chain of stages: the drive on the first pinion, `shafts[i]` from stage i's gear to stage
/// i+1's pinion, the drivetrain's output side on the last gear (its load torque is at the last
/// gear's speed).
pub struct Chain<'a> {
    pub name: &'a str,
    pub stages: &'a [Resolved],
    pub shafts: &'a [Shaft],
    pub drivetrain: &'a Drivetrain,
    pub start: Start,
    /// Communication step, s.
    pub step_s: f64,
    /// Model identifier of the GearMesh FMU that the mesh components instantiate.
    pub fmu_model: &'a str,
}

/// The plan of `chain`: the drive, the shafts between stages, the output side, then the
/// meshes (whose start values the shafts and ends before them add to).
pub fn chain_plan(chain: &Chain) -> MeteredPlan {
    let mut b = ChainBuilder::new(chain);
    b.drive();
    b.interstage_shafts();
    let load_inertia = b.output_side();
    let meters = b.meshes();
    b.components.extend(load_inertia);
    MeteredPlan {
        plan: Plan {
            name: chain.name.into(),
            step_s: chain.step_s,
            components: b.components,
            connections: b.conns,
        },
        meshes: meters,
    }
}

/// A chain's plan as it is put together: its components and connections so far, and the
/// mesh components' start values that the shafts and ends add.
struct ChainBuilder<'a> {
    chain: &'a Chain<'a>,
    at_speed: bool,
    /// The mesh components' names, stage order.
    meshes: Vec<String>,
    components: Vec<ComponentPlan>,
    conns: Vec<Connection>,
    /// Start angle of each stage's pinion at t = 0, rad (the gears follow rigidly, the mesh
    /// deflections are left to the meshes' own equilibrium start).
    phi1: Vec<f64>,
    /// Start values of the mesh components from their port shafts.
    extra: Vec<BTreeMap<String, Value>>,
    /// Each mesh's torque inputs' start values (τ1, τ2), N·m: the equilibrium start deflects
    /// each mesh by its driving torque; a port shaft supplies its torque itself (0 here).
    tau_start: Vec<(f64, f64)>,
}

impl<'a> ChainBuilder<'a> {
    fn new(chain: &'a Chain<'a>) -> Self {
        let n = chain.stages.len();
        assert!(
            n >= 1 && chain.shafts.len() + 1 == n,
            "one shaft between consecutive stages"
        );
        let at_speed = chain.start == Start::AtSpeed;
        // Static torques and start angles along the chain.
        let mut phi1 = vec![0.0; n];
        for i in 1..n {
            let s = &chain.stages[i - 1].nominal;
            let gear_angle = phi1[i - 1] * s.rb1_m / s.rb2_m;
            let twist = if at_speed {
                chain.stages[i].nominal.pinion_torque_nm / chain.shafts[i - 1].stiffness_nm_per_rad
            } else {
                0.0
            };
            phi1[i] = gear_angle - twist;
        }
        let tau_start = chain
            .stages
            .iter()
            .map(|s| match at_speed {
                true => (s.nominal.pinion_torque_nm, s.nominal.gear_torque_nm),
                false => (0.0, 0.0),
            })
            .collect();
        Self {
            chain,
            at_speed,
            meshes: (0..n).map(|i| mesh_name(i, n)).collect(),
            components: Vec::new(),
            conns: Vec::new(),
            phi1,
            extra: vec![BTreeMap::new(); n],
            tau_start,
        }
    }

    /// Variable `var` of mesh `i`.
    fn m(&self, i: usize, var: &str) -> String {
        format!("{}.{var}", self.meshes[i])
    }

    /// An Element.fmu variable of component `c`.
    fn el(c: &str, var: VarRef) -> String {
        format!("{c}.{}", var.name)
    }

    fn connect(&mut self, from: &str, to: &str) {
        self.conns.push(Connection::new(from, to));
    }

    /// `s` as a port shaft of mesh `i` on its pinion (`which` 1) or gear (2), its far end at
    /// angle `far.0` (rad) and speed `far.1` (rad/s): integrated with the pair, the far end
    /// from the master.
    fn port(&mut self, i: usize, which: u8, s: Shaft, far: (f64, f64)) {
        let (k, c, phi, w) = if which == 1 {
            (
                v::SHAFT1_STIFFNESS.name,
                v::SHAFT1_DAMPING.name,
                v::PHI1_DRIVE.name,
                v::W1_DRIVE.name,
            )
        } else {
            (
                v::SHAFT2_STIFFNESS.name,
                v::SHAFT2_DAMPING.name,
                v::PHI2_LOAD.name,
                v::W2_LOAD.name,
            )
        };
        let extra = &mut self.extra[i];
        extra.insert(k.into(), Value::Real(s.stiffness_nm_per_rad));
        extra.insert(c.into(), Value::Real(s.damping_nm_s_per_rad));
        extra.insert(phi.into(), Value::Real(far.0));
        extra.insert(w.into(), Value::Real(far.1));
        match which {
            1 => self.tau_start[i].0 = 0.0,
            _ => self.tau_start[i].1 = 0.0,
        }
    }

    /// The drive on the first pinion, through the input shaft if there is one.
    fn drive(&mut self) {
        let dt = self.chain.drivetrain;
        let first = &self.chain.stages[0].nominal;
        let w1 = if self.at_speed { first.w1_rad_s } else { 0.0 };
        let twist = match (self.at_speed, dt.input_shaft) {
            (true, Some(s)) => first.pinion_torque_nm / s.stiffness_nm_per_rad,
            _ => 0.0,
        };
        let held_torque_nm = if self.at_speed {
            first.pinion_torque_nm
        } else {
            0.0
        };
        let kind = dt.drive.kind(twist, w1, held_torque_nm);
        let angle0 = match &kind {
            Kind::SpeedSource {
                angle_offset_rad, ..
            } => *angle_offset_rad,
            Kind::PiMotor { start, .. } => start[0],
            _ => 0.0,
        };
        self.components.push(ComponentPlan {
            name: match dt.drive {
                Drive::ConstantTorque { .. } => "drive",
                _ => "motor",
            }
            .into(),
            kind,
            start: BTreeMap::new(),
        });
        match (&dt.drive, dt.input_shaft) {
            (Drive::ConstantTorque { .. }, _) | (_, None) => {
                self.connect(&self.m(0, v::W1.name), &Self::el("drive", e::SPEED_IN));
                self.connect(&Self::el("drive", e::TORQUE), &self.m(0, v::TAU1.name));
            }
            (drive, Some(s)) => {
                self.port(0, 1, s, (angle0, w1));
                self.connect(&Self::el("motor", e::PHI), &self.m(0, v::PHI1_DRIVE.name));
                self.connect(&Self::el("motor", e::W), &self.m(0, v::W1_DRIVE.name));
                if matches!(drive, Drive::PiMotor { .. }) {
                    self.connect(
                        &self.m(0, v::SHAFT1_TORQUE.name),
                        &Self::el("motor", e::TORQUE_IN),
                    );
                }
            }
        }
    }

    /// Shafts between stages: a port of the lighter of the two gears it joins (its fast
    /// motion is then integrated with the shaft; the heavier gear, whose motion the master
    /// extrapolates, takes the shaft's torque), the far end the other gear.
    fn interstage_shafts(&mut self) {
        for (i, s) in self.chain.shafts.iter().enumerate() {
            let (a, b) = (
                &self.chain.stages[i].nominal,
                &self.chain.stages[i + 1].nominal,
            );
            let w_next = if self.at_speed { b.w1_rad_s } else { 0.0 };
            if a.j2_kg_m2 <= b.j1_kg_m2 {
                self.port(i, 2, *s, (self.phi1[i + 1], w_next));
                self.connect(&self.m(i + 1, v::PHI1.name), &self.m(i, v::PHI2_LOAD.name));
                self.connect(&self.m(i + 1, v::W1.name), &self.m(i, v::W2_LOAD.name));
                self.connect(
                    &self.m(i, v::SHAFT2_TORQUE.name),
                    &self.m(i + 1, v::TAU1.name),
                );
            } else {
                let gear_angle = self.phi1[i] * a.rb1_m / a.rb2_m;
                self.port(i + 1, 1, *s, (gear_angle, w_next));
                self.connect(&self.m(i, v::PHI2.name), &self.m(i + 1, v::PHI1_DRIVE.name));
                self.connect(&self.m(i, v::W2.name), &self.m(i + 1, v::W1_DRIVE.name));
                self.connect(
                    &self.m(i + 1, v::SHAFT1_TORQUE.name),
                    &self.m(i, v::TAU2.name),
                );
            }
        }
    }

    /// The drivetrain's output side on the last gear: a torque load on it, or the load
    /// inertia through the output shaft (returned: it goes after the meshes, as it integrates
    /// with the gear's motion of the step).
    fn output_side(&mut self) -> Option<ComponentPlan> {
        let (dt, n) = (self.chain.drivetrain, self.meshes.len());
        let last = &self.chain.stages[n - 1].nominal;
        let torque_load = |law: LoadTorque| ComponentPlan {
            name: "load".into(),
            kind: Kind::Torque { law },
            start: BTreeMap::new(),
        };
        let law = match (&dt.drive, dt.output_shaft, dt.load) {
            (Drive::ConstantTorque { .. }, ..) => LoadTorque::Constant {
                torque_nm: last.gear_torque_nm,
            },
            (
                _,
                Some(s),
                Some(Load {
                    inertia_kg_m2,
                    torque,
                }),
            ) => {
                let w_out = if self.at_speed {
                    last.w1_rad_s * f64::from(last.z1) / f64::from(last.z2)
                } else {
                    0.0
                };
                let twist = if self.at_speed {
                    last.gear_torque_nm / s.stiffness_nm_per_rad
                } else {
                    0.0
                };
                let last_gear_angle = self.phi1[n - 1] * last.rb1_m / last.rb2_m;
                let angle0 = last_gear_angle - twist;
                self.port(n - 1, 2, s, (angle0, w_out));
                self.connect(&Self::el("load", e::PHI), &self.m(n - 1, v::PHI2_LOAD.name));
                self.connect(&Self::el("load", e::W), &self.m(n - 1, v::W2_LOAD.name));
                self.connect(
                    &self.m(n - 1, v::SHAFT2_TORQUE.name),
                    &Self::el("load", e::TORQUE_IN),
                );
                return Some(ComponentPlan {
                    name: "load".into(),
                    kind: Kind::Inertia {
                        inertia_kg_m2,
                        load: torque,
                        start: [angle0, w_out],
                    },
                    start: BTreeMap::new(),
                });
            }
            (_, None, load) => load.map_or(LoadTorque::Constant { torque_nm: 0.0 }, |l| l.torque),
            (_, Some(_), None) => unreachable!("validated: an output shaft has a load"),
        };
        self.components.push(torque_load(law));
        self.connect(&self.m(n - 1, v::W2.name), &Self::el("load", e::SPEED_IN));
        self.connect(&Self::el("load", e::TORQUE), &self.m(n - 1, v::TAU2.name));
        None
    }

    /// The mesh components with their start values (the stage's parameters, the port
    /// shafts', the start state), and the meter of each.
    fn meshes(&mut self) -> Vec<MeshMeterPlan> {
        let mut meters = Vec::new();
        for (i, stage) in self.chain.stages.iter().enumerate() {
            let nm = &stage.nominal;
            let mut start = BTreeMap::new();
            for (k, v) in &stage.params.reals {
                start.insert(k.clone(), Value::Real(*v));
            }
            for (k, v) in &stage.params.integers {
                start.insert(k.clone(), Value::Integer(i64::from(*v)));
            }
            for (k, v) in &stage.params.booleans {
                start.insert(k.clone(), Value::Boolean(*v));
            }
            let (t1, t2) = self.tau_start[i];
            start.append(&mut self.extra[i]);
            start.insert(v::PHI1_START.name.into(), Value::Real(self.phi1[i]));
            start.insert(
                v::W1_START.name.into(),
                Value::Real(if self.at_speed { nm.w1_rad_s } else { 0.0 }),
            );
            start.insert(v::START_IN_EQUILIBRIUM.name.into(), Value::Boolean(true));
            start.insert(v::TAU1.name.into(), Value::Real(t1));
            start.insert(v::TAU2.name.into(), Value::Real(t2));
            self.components.push(ComponentPlan {
                name: self.meshes[i].clone(),
                kind: Kind::Fmu {
                    model: self.chain.fmu_model.into(),
                    rates: vec![
                        (v::PHI1.name.into(), v::W1.name.into()),
                        (v::PHI2.name.into(), v::W2.name.into()),
                    ],
                },
                start,
            });
            meters.push(MeshMeterPlan {
                component: self.meshes[i].clone(),
                z1: nm.z1,
                z2: nm.z2,
                w1_rad_s: nm.w1_rad_s,
                static_force_n: nm.static_force_n,
                mesh_frequency_hz: nm.mesh_frequency_hz,
                natural_frequency_hz: nm.natural_frequency_hz,
            });
        }
        meters
    }
}

/// The plan of a train.
pub fn train_plan(train: &crate::case::Train, step_s: f64, fmu_model: &str) -> MeteredPlan {
    chain_plan(&Chain {
        name: &train.name,
        stages: &train.stages,
        shafts: &train.shafts,
        drivetrain: &train.drivetrain,
        start: train.start,
        step_s,
        fmu_model,
    })
}

/// The plan of `case` (a pair or a train) at stage 1's pinion speed `rpm`, its meshes
/// instances of the FMU with model identifier `fmu_model`, and the resolved train.
pub fn case_plan(
    case: &crate::case::LoadedCase,
    rpm: f64,
    fmu_model: &str,
) -> Result<(MeteredPlan, crate::case::Train), crate::Error> {
    let train = case.resolve_train_at(rpm)?;
    let mut plan = train_plan(&train, case.case.simulation.communication_step_s, fmu_model);
    // Each mesh's fe is its mode in the whole train (a stage resolved on its own has its mode
    // in its own case's drivetrain; a single pair's is the same figure).
    let linear = crate::analysis::modal::LinearTrain::of(&plan)?;
    for m in &mut plan.meshes {
        m.natural_frequency_hz = linear
            .mesh_mode(&m.component)
            .ok_or_else(|| {
                crate::Error::Usage(format!(
                    "{}: the linearised train has no mode that strains this mesh, so it has no mesh natural frequency fe",
                    m.component
                ))
            })?
            .frequency_hz;
    }
    Ok((plan, train))
}

/// The plan of a single pair (`resolved`) with its drivetrain.
pub fn pair_plan(resolved: &Resolved, step_s: f64, fmu_model: &str) -> MeteredPlan {
    chain_plan(&Chain {
        name: &resolved.name,
        stages: std::slice::from_ref(resolved),
        shafts: &[],
        drivetrain: &resolved.drivetrain,
        start: resolved.start,
        step_s,
        fmu_model,
    })
}

/// Checks that `fmu` can be every mesh component of `plan` (model `mesh_model`): every variable
/// the plan sets or connects on a mesh exists in it, with the right causality. The error lists
/// every missing one.
pub fn check_mesh_fmu(
    fmu: &fmi_import::Fmu,
    plan: &MeteredPlan,
    mesh_model: &str,
) -> Result<(), crate::Error> {
    use fmi_import::Causality as C;
    let md = fmu.model_description();
    let mut problems = Vec::new();
    for c in &plan.components {
        if !matches!(&c.kind, Kind::Fmu { model, .. } if model == mesh_model) {
            continue;
        }
        let mut need: Vec<(String, &[C])> = c
            .start
            .keys()
            .map(|k| (k.clone(), &[C::Parameter, C::Input][..]))
            .collect();
        for conn in &plan.connections {
            if let Some(v) = conn.to.strip_prefix(&format!("{}.", c.name)) {
                need.push((v.to_string(), &[C::Input]));
            }
            if let Some(v) = conn.from.strip_prefix(&format!("{}.", c.name)) {
                need.push((v.to_string(), &[C::Output]));
            }
        }
        for m in &plan.meshes {
            if m.component == c.name {
                for v in crate::analysis::kv_meter::METERED {
                    need.push((v.to_string(), &[C::Output]));
                }
            }
        }
        need.sort_by(|a, b| a.0.cmp(&b.0));
        need.dedup_by(|a, b| a.0 == b.0);
        for (name, causalities) in need {
            match md.variable(&name) {
                Ok(v) if causalities.contains(&v.causality) => {}
                Ok(v) => problems.push(format!("{name} is {:?}, not {causalities:?}", v.causality)),
                Err(_) => problems.push(format!("{name} is missing")),
            }
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(crate::Error::Usage(format!(
            "{} ({}) cannot be GearMesh in this system: {}",
            fmu.path().display(),
            md.co_simulation.model_identifier,
            problems.join("; ")
        )))
    }
}
