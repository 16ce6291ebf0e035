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

fn connect(c: &mut Vec<Connection>, from: &str, to: &str) {
    c.push(Connection::new(from, to));
}

/// The plan of `chain`.
pub fn chain_plan(chain: &Chain) -> MeteredPlan {
    let n = chain.stages.len();
    assert!(
        n >= 1 && chain.shafts.len() + 1 == n,
        "one shaft between consecutive stages"
    );
    let at_speed = chain.start == Start::AtSpeed;
    let meshes: Vec<String> = (0..n).map(|i| mesh_name(i, n)).collect();
    let m = |i: usize, v: &str| format!("{}.{v}", meshes[i]);
    // An Element.fmu variable of component `c`.
    let el = |c: &str, var: VarRef| format!("{c}.{}", var.name);
    let mut components = Vec::new();
    let mut conns = Vec::new();
    let dt = chain.drivetrain;
    let first = &chain.stages[0].nominal;
    let last = &chain.stages[n - 1].nominal;
    // Static torques and start angles along the chain (angles at t = 0 of each pinion; the
    // gears follow rigidly, the mesh deflections are left to the meshes' own equilibrium start).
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
    let last_gear_angle = phi1[n - 1] * last.rb1_m / last.rb2_m;

    // Drive.
    let w1 = if at_speed { first.w1_rad_s } else { 0.0 };
    let twist = match (at_speed, dt.input_shaft) {
        (true, Some(s)) => first.pinion_torque_nm / s.stiffness_nm_per_rad,
        _ => 0.0,
    };
    let held_torque_nm = if at_speed {
        first.pinion_torque_nm
    } else {
        0.0
    };
    components.push(ComponentPlan {
        name: match dt.drive {
            Drive::ConstantTorque { .. } => "drive",
            _ => "motor",
        }
        .into(),
        kind: dt.drive.kind(twist, w1, held_torque_nm),
        start: BTreeMap::new(),
    });
    // Shafts on a mesh's gear are the mesh's port shafts (integrated with the pair, the far
    // end from the master): start values of the mesh components, collected here.
    let mut extra: Vec<BTreeMap<String, Value>> = vec![BTreeMap::new(); n];
    let mut port = |i: usize, which: u8, s: Shaft, far: (f64, f64)| {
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
        extra[i].insert(k.into(), Value::Real(s.stiffness_nm_per_rad));
        extra[i].insert(c.into(), Value::Real(s.damping_nm_s_per_rad));
        extra[i].insert(phi.into(), Value::Real(far.0));
        extra[i].insert(w.into(), Value::Real(far.1));
    };
    // The torque inputs' start values (the equilibrium start deflects each mesh by its
    // driving torque); a port shaft supplies its torque itself.
    let torques_at_start = |nm: &crate::case::Nominal| {
        if at_speed {
            (nm.pinion_torque_nm, nm.gear_torque_nm)
        } else {
            (0.0, 0.0)
        }
    };
    let mut tau_start: Vec<(f64, f64)> = chain
        .stages
        .iter()
        .map(|s| torques_at_start(&s.nominal))
        .collect();
    match (&dt.drive, dt.input_shaft) {
        (Drive::ConstantTorque { .. }, _) | (_, None) => {
            connect(&mut conns, &m(0, v::W1.name), &el("drive", e::SPEED_IN));
            connect(&mut conns, &el("drive", e::TORQUE), &m(0, v::TAU1.name));
        }
        (drive, Some(s)) => {
            let angle0 = match &components[0].kind {
                Kind::SpeedSource {
                    angle_offset_rad, ..
                } => *angle_offset_rad,
                Kind::PiMotor { start, .. } => start[0],
                _ => 0.0,
            };
            port(0, 1, s, (angle0, w1));
            tau_start[0].0 = 0.0;
            connect(&mut conns, &el("motor", e::PHI), &m(0, v::PHI1_DRIVE.name));
            connect(&mut conns, &el("motor", e::W), &m(0, v::W1_DRIVE.name));
            if matches!(drive, Drive::PiMotor { .. }) {
                connect(
                    &mut conns,
                    &m(0, v::SHAFT1_TORQUE.name),
                    &el("motor", e::TORQUE_IN),
                );
            }
        }
    }
    // Shafts between stages: a port of the lighter of the two gears it joins (its fast motion
    // is then integrated with the shaft; the heavier gear, whose motion the master
    // extrapolates, takes the shaft's torque), the far end the other gear.
    for (i, s) in chain.shafts.iter().enumerate() {
        let (a, b) = (&chain.stages[i].nominal, &chain.stages[i + 1].nominal);
        let w_next = if at_speed { b.w1_rad_s } else { 0.0 };
        if a.j2_kg_m2 <= b.j1_kg_m2 {
            port(i, 2, *s, (phi1[i + 1], w_next));
            tau_start[i].1 = 0.0;
            connect(
                &mut conns,
                &m(i + 1, v::PHI1.name),
                &m(i, v::PHI2_LOAD.name),
            );
            connect(&mut conns, &m(i + 1, v::W1.name), &m(i, v::W2_LOAD.name));
            connect(
                &mut conns,
                &m(i, v::SHAFT2_TORQUE.name),
                &m(i + 1, v::TAU1.name),
            );
        } else {
            let gear_angle = phi1[i] * a.rb1_m / a.rb2_m;
            port(i + 1, 1, *s, (gear_angle, w_next));
            tau_start[i + 1].0 = 0.0;
            connect(
                &mut conns,
                &m(i, v::PHI2.name),
                &m(i + 1, v::PHI1_DRIVE.name),
            );
            connect(&mut conns, &m(i, v::W2.name), &m(i + 1, v::W1_DRIVE.name));
            connect(
                &mut conns,
                &m(i + 1, v::SHAFT1_TORQUE.name),
                &m(i, v::TAU2.name),
            );
        }
    }
    // Output side.
    let w_out = if at_speed {
        last.w1_rad_s * f64::from(last.z1) / f64::from(last.z2)
    } else {
        0.0
    };
    let mut load_inertia = None;
    let torque_load = |law: LoadTorque| ComponentPlan {
        name: "load".into(),
        kind: Kind::Torque { law },
        start: BTreeMap::new(),
    };
    match (&dt.drive, dt.output_shaft, dt.load) {
        (Drive::ConstantTorque { .. }, ..) => {
            components.push(torque_load(LoadTorque::Constant {
                torque_nm: last.gear_torque_nm,
            }));
            connect(&mut conns, &m(n - 1, v::W2.name), &el("load", e::SPEED_IN));
            connect(&mut conns, &el("load", e::TORQUE), &m(n - 1, v::TAU2.name));
        }
        (
            _,
            Some(s),
            Some(Load {
                inertia_kg_m2,
                torque,
            }),
        ) => {
            let twist = if at_speed {
                last.gear_torque_nm / s.stiffness_nm_per_rad
            } else {
                0.0
            };
            let angle0 = last_gear_angle - twist;
            port(n - 1, 2, s, (angle0, w_out));
            tau_start[n - 1].1 = 0.0;
            connect(
                &mut conns,
                &el("load", e::PHI),
                &m(n - 1, v::PHI2_LOAD.name),
            );
            connect(&mut conns, &el("load", e::W), &m(n - 1, v::W2_LOAD.name));
            connect(
                &mut conns,
                &m(n - 1, v::SHAFT2_TORQUE.name),
                &el("load", e::TORQUE_IN),
            );
            load_inertia = Some(ComponentPlan {
                name: "load".into(),
                kind: Kind::Inertia {
                    inertia_kg_m2,
                    load: torque,
                    start: [angle0, w_out],
                },
                start: BTreeMap::new(),
            });
        }
        (_, None, load) => {
            let law = load.map_or(LoadTorque::Constant { torque_nm: 0.0 }, |l| l.torque);
            components.push(torque_load(law));
            connect(&mut conns, &m(n - 1, v::W2.name), &el("load", e::SPEED_IN));
            connect(&mut conns, &el("load", e::TORQUE), &m(n - 1, v::TAU2.name));
        }
        (_, Some(_), None) => unreachable!("validated: an output shaft has a load"),
    }
    // The meshes, then the load inertia (it integrates with the gear's motion of the step).
    let mut meters = Vec::new();
    for (i, stage) in chain.stages.iter().enumerate() {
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
        let (t1, t2) = tau_start[i];
        start.append(&mut extra[i]);
        start.insert(v::PHI1_START.name.into(), Value::Real(phi1[i]));
        start.insert(
            v::W1_START.name.into(),
            Value::Real(if at_speed { nm.w1_rad_s } else { 0.0 }),
        );
        start.insert(v::START_IN_EQUILIBRIUM.name.into(), Value::Boolean(true));
        start.insert(v::TAU1.name.into(), Value::Real(t1));
        start.insert(v::TAU2.name.into(), Value::Real(t2));
        components.push(ComponentPlan {
            name: meshes[i].clone(),
            kind: Kind::Fmu {
                model: chain.fmu_model.into(),
                rates: vec![
                    (v::PHI1.name.into(), v::W1.name.into()),
                    (v::PHI2.name.into(), v::W2.name.into()),
                ],
            },
            start,
        });
        meters.push(MeshMeterPlan {
            component: meshes[i].clone(),
            z1: nm.z1,
            z2: nm.z2,
            w1_rad_s: nm.w1_rad_s,
            static_force_n: nm.static_force_n,
            mesh_frequency_hz: nm.mesh_frequency_hz,
            natural_frequency_hz: nm.natural_frequency_hz,
        });
    }
    components.extend(load_inertia);
    MeteredPlan {
        plan: Plan {
            name: chain.name.into(),
            step_s: chain.step_s,
            components,
            connections: conns,
        },
        meshes: meters,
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
