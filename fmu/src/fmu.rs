//! GearMesh as an FMI model: the pair's parameters and start from the variable table, its
//! outputs back into it.

use fmi2_slave::{Model, ModelError, Store};
use gearmesh_model::limits::MAX_PAIRS_IN_CONTACT;
use gearmesh_model::{GearPair, Outputs, Params};
use model_description::gearmesh as v;
use model_description::{VarRef, VariableTable};
use serde::{Deserialize, Serialize};

use gearmesh_model::Inputs;

use crate::params::{params_input, start, BoundaryInputs};

/// The GearMesh model: the gear pair, once initialized.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GearMesh {
    pair: Option<GearPair>,
}

/// Which optional groups of outputs a pair's parameters can make other than 0: the lateral,
/// friction and axial ones, and the pair law's. A group that cannot is written once, at
/// initialization, not at every step.
#[derive(Clone, Copy)]
struct Groups {
    supports: bool,
    pairs: bool,
}

impl Groups {
    const ALL: Groups = Groups {
        supports: true,
        pairs: true,
    };

    fn of(p: &Params) -> Self {
        Self {
            supports: p.supports.is_some() || p.friction.is_some() || p.tan_helix_base != 0.0,
            pairs: p.pair_law.is_some(),
        }
    }
}

/// The Real outputs and their values: one list that both writing and checking use.
fn real_outputs(o: &Outputs) -> [(VarRef, f64); 19] {
    let s = &o.stats;
    [
        (v::PHI1, o.phi1),
        (v::W1, o.w1),
        (v::PHI2, o.phi2),
        (v::W2, o.w2),
        (v::MESH_FORCE, o.mesh_force),
        (v::DTE, o.dte),
        (v::DTE_RATE, o.dte_rate),
        (v::MESH_STIFFNESS, o.mesh_stiffness),
        (v::TE, o.te),
        (v::MESH_PHASE, o.mesh_phase),
        (v::MESH_FORCE_MAX, s.force_max),
        (v::MESH_FORCE_MIN, s.force_min),
        (v::MESH_FORCE_MEAN, o.mesh_force_mean),
        (v::DTE_MAX, s.dte_max),
        (v::DTE_MIN, s.dte_min),
        (v::TIME_SEPARATED, s.time_separated),
        (v::TIME_BACK_CONTACT, s.time_back),
        (v::SHAFT1_TORQUE, o.shaft1_torque),
        (v::SHAFT2_TORQUE, o.shaft2_torque),
    ]
}

/// The outputs of the lateral degrees of freedom, the friction and the axial force.
fn support_outputs(o: &Outputs) -> [(VarRef, f64); 10] {
    [
        (v::X1, o.lateral.x1_m),
        (v::Y1, o.lateral.y1_m),
        (v::X2, o.lateral.x2_m),
        (v::Y2, o.lateral.y2_m),
        (v::BEARING1_FORCE_X, o.bearing_forces[0][0]),
        (v::BEARING1_FORCE_Y, o.bearing_forces[0][1]),
        (v::BEARING2_FORCE_X, o.bearing_forces[1][0]),
        (v::BEARING2_FORCE_Y, o.bearing_forces[1][1]),
        (v::FRICTION_FORCE, o.friction_force),
        (v::AXIAL_FORCE, o.axial_force),
    ]
}

/// Writes the instantaneous outputs, and the step statistics, of the groups `g`.
fn write_outputs(store: &mut Store, o: &Outputs, g: Groups) {
    for (var, x) in real_outputs(o) {
        store.set_real(var, x);
    }
    if g.supports {
        for (var, x) in support_outputs(o) {
            store.set_real(var, x);
        }
    }
    let stats = &o.stats;
    store.set_integer(v::CONTACT_STATE, o.region.code());
    store.set_integer(v::CONTACT_LOSSES, stats.contact_losses as i32);
    store.set_integer(v::BACK_IMPACTS, stats.back_impacts as i32);
    store.set_integer(v::SUBSTEPS, stats.substeps.min(i32::MAX as u64) as i32);
    if !g.pairs {
        return;
    }
    let (on_path, sigma, force) = pair_outputs(o);
    store.set_integer(v::PAIRS_ON_PATH, on_path);
    for i in 0..v::PAIR_FORCE.count {
        store.set_real_at(v::PAIR_SIGMA, i, sigma[i as usize]);
        store.set_real_at(v::PAIR_FORCE, i, force[i as usize]);
    }
}

/// The pair law's outputs: pairs on the path, and each slot's σ and force (zeros beyond the
/// pairs on the path, and with the lumped law).
fn pair_outputs(
    o: &Outputs,
) -> (
    i32,
    [f64; MAX_PAIRS_IN_CONTACT],
    [f64; MAX_PAIRS_IN_CONTACT],
) {
    let Some(p) = &o.pairs else {
        return (0, [0.0; MAX_PAIRS_IN_CONTACT], [0.0; MAX_PAIRS_IN_CONTACT]);
    };
    let n = usize::from(p.region.on_path).min(MAX_PAIRS_IN_CONTACT);
    let keep =
        |a: &[f64; MAX_PAIRS_IN_CONTACT]| std::array::from_fn(|i| if i < n { a[i] } else { 0.0 });
    (n as i32, keep(&p.sigma), keep(&p.force))
}

/// The first output of the groups `g` that is not a finite number, by its FMU name.
fn non_finite(o: &Outputs, g: Groups) -> Option<(&'static str, f64)> {
    let (_, sigma, force) = pair_outputs(o);
    let pairs = sigma
        .into_iter()
        .map(|x| (v::PAIR_SIGMA, x))
        .chain(force.into_iter().map(|x| (v::PAIR_FORCE, x)))
        .filter(|_| g.pairs);
    let supports = support_outputs(o).into_iter().filter(|_| g.supports);
    real_outputs(o)
        .into_iter()
        .chain(supports)
        .chain(pairs)
        .find(|(_, x)| !x.is_finite())
        .map(|(var, x)| (v::VARIABLES[var.index].name, x))
}

impl Model for GearMesh {
    const TABLE: VariableTable = v::TABLE;

    fn new() -> Self {
        Self { pair: None }
    }

    fn initialize(&mut self, store: &mut Store, start_time: f64) -> Result<(), ModelError> {
        let p =
            Params::new(&params_input(store)).map_err(|e| ModelError::Invalid(e.to_string()))?;
        let inputs = BoundaryInputs::read(store, start_time);
        let (b, s) = (inputs.boundary(start_time), inputs.supports(start_time));
        let pair = GearPair::start_on(p, &start(store), &b, &s)
            .map_err(|e| ModelError::Invalid(e.to_string()))?;
        let stats = pair.stats_now(start_time);
        write_outputs(store, &pair.outputs_on(&stats, 0.0, &b, &s), Groups::ALL);
        self.pair = Some(pair);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError> {
        let pair = self
            .pair
            .as_mut()
            .ok_or_else(|| ModelError::StepFailed("the model is not initialized".into()))?;
        let inputs = BoundaryInputs::read(store, t);
        let saved = (pair.state, pair.region, pair.pairs);
        let stats = pair
            .step(&inputs, t, h)
            .map_err(|e| ModelError::StepFailed(e.to_string()))?;
        let end = inputs.boundary(t + h);
        let out = pair.outputs_on(&stats, h, &end, &inputs.supports(t + h));
        let groups = Groups::of(&pair.params);
        // Every output is checked, not only the state (an extreme far-end input can make a
        // port torque infinite); the step is then undone and discarded.
        if let Some((name, x)) = non_finite(&out, groups) {
            (pair.state, pair.region, pair.pairs) = saved;
            return Err(ModelError::StepFailed(format!(
                "output {name} = {x} at t = {} s is not finite: an input or parameter is extreme",
                t + h
            )));
        }
        write_outputs(store, &out, groups);
        Ok(())
    }

    /// The restored pair's parameters are derived afresh from the restored variables, with
    /// every check of initialization, and its state must be finite.
    fn validate_restored(&mut self, store: &mut Store) -> Result<(), ModelError> {
        if let Some(pair) = &mut self.pair {
            pair.params = Params::new(&params_input(store))
                .map_err(|e| ModelError::Invalid(e.to_string()))?;
            if !pair.state.is_finite() {
                return Err(ModelError::Invalid(format!(
                    "the restored state ({}) is not finite",
                    pair.state
                )));
            }
        }
        Ok(())
    }

    /// The port shafts' torques and the bearing forces follow the far ends and supports the
    /// importer sets between steps.
    fn update_outputs(&mut self, store: &mut Store, t: f64) -> Result<(), ModelError> {
        if let Some(pair) = &self.pair {
            let inputs = BoundaryInputs::read(store, t);
            let (b, supports) = (inputs.boundary(t), inputs.supports(t));
            let mesh = gearmesh_model::Mesh { p: &pair.params };
            let (tau1, tau2) = mesh.torques(&pair.state, &b);
            store.set_real(v::SHAFT1_TORQUE, tau1 - b.tau1_nm);
            store.set_real(v::SHAFT2_TORQUE, tau2 - b.tau2_nm);
            if let Some(s) = &pair.params.supports {
                let f = s.bearing_forces(&pair.state.lateral, &supports);
                store.set_real(v::BEARING1_FORCE_X, f[0][0]);
                store.set_real(v::BEARING1_FORCE_Y, f[0][1]);
                store.set_real(v::BEARING2_FORCE_X, f[1][0]);
                store.set_real(v::BEARING2_FORCE_Y, f[1][1]);
            }
        }
        Ok(())
    }
}
