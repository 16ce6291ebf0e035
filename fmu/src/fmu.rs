//! GearMesh as an FMI model: the pair's parameters and start from the variable table, its
//! outputs back into it.

use fmi2_slave::{Model, ModelError, Store};
use gearmesh_model::{GearPair, Outputs, Params};
use model_description::gearmesh as v;
use model_description::VariableTable;
use serde::{Deserialize, Serialize};

use gearmesh_model::Inputs;

use crate::params::{params_input, start, BoundaryInputs};

/// The GearMesh model: the gear pair, once initialized.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GearMesh {
    pair: Option<GearPair>,
}

/// Writes the instantaneous outputs, and the step statistics.
fn write_outputs(store: &mut Store, o: &Outputs) {
    let stats = &o.stats;
    store.set_real(v::PHI1, o.phi1);
    store.set_real(v::W1, o.w1);
    store.set_real(v::PHI2, o.phi2);
    store.set_real(v::W2, o.w2);
    store.set_real(v::MESH_FORCE, o.mesh_force);
    store.set_real(v::DTE, o.dte);
    store.set_real(v::DTE_RATE, o.dte_rate);
    store.set_real(v::MESH_STIFFNESS, o.mesh_stiffness);
    store.set_real(v::TE, o.te);
    store.set_real(v::MESH_PHASE, o.mesh_phase);
    store.set_real(v::MESH_FORCE_MAX, stats.force_max);
    store.set_real(v::MESH_FORCE_MIN, stats.force_min);
    store.set_real(v::MESH_FORCE_MEAN, o.mesh_force_mean);
    store.set_real(v::DTE_MAX, stats.dte_max);
    store.set_real(v::DTE_MIN, stats.dte_min);
    store.set_real(v::TIME_SEPARATED, stats.time_separated);
    store.set_real(v::TIME_BACK_CONTACT, stats.time_back);
    store.set_integer(v::CONTACT_STATE, o.region.code());
    store.set_integer(v::CONTACT_LOSSES, stats.contact_losses as i32);
    store.set_integer(v::BACK_IMPACTS, stats.back_impacts as i32);
    store.set_integer(v::SUBSTEPS, stats.substeps.min(i32::MAX as u64) as i32);
    store.set_real(v::SHAFT1_TORQUE, o.shaft1_torque);
    store.set_real(v::SHAFT2_TORQUE, o.shaft2_torque);
}

/// The first output that is not a finite number, by its FMU name.
fn non_finite(o: &Outputs) -> Option<(&'static str, f64)> {
    let s = &o.stats;
    [
        ("phi1", o.phi1),
        ("w1", o.w1),
        ("phi2", o.phi2),
        ("w2", o.w2),
        ("mesh_force", o.mesh_force),
        ("dte", o.dte),
        ("dte_rate", o.dte_rate),
        ("mesh_stiffness", o.mesh_stiffness),
        ("te", o.te),
        ("mesh_phase", o.mesh_phase),
        ("mesh_force_mean", o.mesh_force_mean),
        ("mesh_force_max", s.force_max),
        ("mesh_force_min", s.force_min),
        ("dte_max", s.dte_max),
        ("dte_min", s.dte_min),
        ("shaft1_torque", o.shaft1_torque),
        ("shaft2_torque", o.shaft2_torque),
    ]
    .into_iter()
    .find(|(_, x)| !x.is_finite())
}

impl Model for GearMesh {
    const TABLE: VariableTable = v::TABLE;

    fn new() -> Self {
        Self { pair: None }
    }

    fn initialize(&mut self, store: &mut Store, start_time: f64) -> Result<(), ModelError> {
        let p =
            Params::new(&params_input(store)).map_err(|e| ModelError::Invalid(e.to_string()))?;
        let b = BoundaryInputs::read(store, start_time).boundary(start_time);
        let pair = GearPair::start(p, &start(store), &b).map_err(ModelError::Invalid)?;
        let stats = pair.stats_now(start_time);
        write_outputs(store, &pair.outputs(&stats, 0.0, &b));
        self.pair = Some(pair);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError> {
        let pair = self
            .pair
            .as_mut()
            .ok_or_else(|| ModelError::StepFailed("the model is not initialized".into()))?;
        let inputs = BoundaryInputs::read(store, t);
        let saved = (pair.state, pair.region);
        let stats = pair.step(&inputs, t, h).map_err(ModelError::StepFailed)?;
        let end = inputs.boundary(t + h);
        let out = pair.outputs(&stats, h, &end);
        // Every output is checked, not only the state (an extreme far-end input can make a
        // port torque infinite); the step is then undone and discarded.
        if let Some((name, x)) = non_finite(&out) {
            (pair.state, pair.region) = saved;
            return Err(ModelError::StepFailed(format!(
                "output {name} = {x} at t = {} s is not finite: an input or parameter is extreme",
                t + h
            )));
        }
        write_outputs(store, &out);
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

    /// The port shafts' torques follow the far ends the importer sets between steps.
    fn update_outputs(&mut self, store: &mut Store, t: f64) -> Result<(), ModelError> {
        if let Some(pair) = &self.pair {
            let b = BoundaryInputs::read(store, t).boundary(t);
            let mesh = gearmesh_model::Mesh { p: &pair.params };
            let (tau1, tau2) = mesh.torques(&pair.state, &b);
            store.set_real(v::SHAFT1_TORQUE, tau1 - b.tau1_nm);
            store.set_real(v::SHAFT2_TORQUE, tau2 - b.tau2_nm);
        }
        Ok(())
    }
}
