//! GearMesh as an FMI model: parameters from the variable table, the state, the outputs.

use fmi2_slave::{Model, ModelError, Store};
use model_description::gearmesh as v;
use model_description::VariableTable;
use serde::{Deserialize, Serialize};

use crate::integrator::{advance, StepStats};
use crate::model::{Contact, Mesh, Params};

/// The GearMesh model: parameters (fixed after initialization) and the state
/// `[φ1 (rad), ω1 (rad/s), q (m), q̇ (m/s)]`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GearMesh {
    params: Option<Params>,
    y: [f64; 4],
    region: Contact,
}

impl GearMesh {
    /// Writes the instantaneous outputs, and the step statistics.
    fn write_outputs(&self, store: &mut Store, stats: &StepStats, h: f64) {
        let p = self.params.as_ref().expect("written after initialization");
        let mesh = Mesh { p };
        let m = mesh.state(&self.y, self.region);
        let [phi1, w1, q, q_rate] = self.y;
        store.set_real(v::PHI1, phi1);
        store.set_real(v::W1, w1);
        store.set_real(v::PHI2, (p.rb1 * phi1 - q) / p.rb2);
        store.set_real(v::W2, (p.rb1 * w1 - q_rate) / p.rb2);
        store.set_real(v::MESH_FORCE, m.force);
        store.set_real(v::DTE, m.x);
        store.set_real(v::DTE_RATE, m.x_rate);
        store.set_real(v::MESH_STIFFNESS, m.k);
        store.set_real(v::TE, m.te.e);
        store.set_real(v::MESH_PHASE, f64::from(p.excitation.z1) * phi1);
        store.set_real(v::MESH_FORCE_MAX, stats.force_max);
        store.set_real(v::MESH_FORCE_MIN, stats.force_min);
        store.set_real(
            v::MESH_FORCE_MEAN,
            if h > 0.0 {
                stats.force_mean(h)
            } else {
                m.force
            },
        );
        store.set_real(v::DTE_MAX, stats.dte_max);
        store.set_real(v::DTE_MIN, stats.dte_min);
        store.set_real(v::TIME_SEPARATED, stats.time_separated);
        store.set_real(v::TIME_BACK_CONTACT, stats.time_back);
        store.set_integer(v::CONTACT_STATE, self.region.code());
        store.set_integer(v::CONTACT_LOSSES, stats.contact_losses as i32);
        store.set_integer(v::BACK_IMPACTS, stats.back_impacts as i32);
        store.set_integer(v::SUBSTEPS, stats.substeps.min(i32::MAX as u64) as i32);
    }

    fn stats_now(&self, t: f64) -> StepStats {
        let p = self.params.as_ref().expect("after initialization");
        let m = Mesh { p }.state(&self.y, self.region);
        StepStats::start(t, m.force, m.x, self.region)
    }
}

impl Model for GearMesh {
    const TABLE: VariableTable = v::TABLE;

    fn new() -> Self {
        Self {
            params: None,
            y: [0.0; 4],
            region: Contact::Drive,
        }
    }

    fn initialize(&mut self, store: &mut Store, start_time: f64) -> Result<(), ModelError> {
        let p = Params::from_store(store).map_err(|e| ModelError::Invalid(e.to_string()))?;
        let phi1 = store.real(v::PHI1_START);
        let w1 = store.real(v::W1_START);
        let (k, te) = p.excitation.at(phi1);
        let (w1, q, q_rate) = if store.boolean(v::START_IN_EQUILIBRIUM) {
            // The static deflection under the driving torque at the start phase, with no
            // relative motion other than following the TE: q̇ = de/dt. That relative speed is
            // shared between the gears so that the pair's angular momentum is that of rigid
            // rotation at w1_start (else a steep TE flank at the start phase would shift the
            // free pair's mean speed).
            let force = store.input(v::TAU1, start_time) / p.rb1;
            let b = p.backlash_half;
            let x = if force > 0.0 {
                b + force / k
            } else if force < 0.0 {
                -b + force / k
            } else {
                0.0
            };
            // Solve rb1·ω1 − rb2·ω2 = de/dφ1·ω1 and J1·ω1 + J2·ω2·rb1/rb2 = (J1 + J2·(rb1/rb2)²)·w1_start.
            let r = p.rb1 / p.rb2;
            let momentum = (p.j1 + p.j2 * r * r) * w1;
            let w1_split = momentum / (p.j1 + p.j2 * r * (r - te.de / p.rb2));
            (w1_split, x + te.e, te.de * w1_split)
        } else {
            let phi2 = store.real(v::PHI2_START);
            let w2 = store.real(v::W2_START);
            (w1, p.rb1 * phi1 - p.rb2 * phi2, p.rb1 * w1 - p.rb2 * w2)
        };
        self.y = [phi1, w1, q, q_rate];
        if !self.y.iter().all(|x| x.is_finite()) {
            return Err(ModelError::Invalid(format!(
                "the initial state {:?} is not finite",
                self.y
            )));
        }
        let mesh = Mesh { p: &p };
        self.region = mesh.classify(mesh.state(&self.y, Contact::Drive).x);
        self.params = Some(p);
        let stats = self.stats_now(start_time);
        self.write_outputs(store, &stats, 0.0);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError> {
        let p = self
            .params
            .as_ref()
            .ok_or_else(|| ModelError::StepFailed("the model is not initialized".into()))?;
        let mesh = Mesh { p };
        let inputs = |time: f64| (store.input(v::TAU1, time), store.input(v::TAU2, time));
        let mut stats = self.stats_now(t);
        let (mut y, mut region) = (self.y, self.region);
        advance(&mesh, &inputs, t, h, &mut y, &mut region, &mut stats)
            .map_err(ModelError::StepFailed)?;
        self.y = y;
        self.region = region;
        self.write_outputs(store, &stats, h);
        Ok(())
    }
}
