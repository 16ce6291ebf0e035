//! Statics: what each bearing carries in a static state of the structure.

use nalgebra::DVector;
use serde::Serialize;

use crate::{Dof, EnergyLabel, Model, Structure};

/// What a bearing carries: the force and moment the shaft exerts on it at its node, in the
/// structure's x, y, z (z along the shafts).
#[derive(Debug, Clone, Serialize)]
pub struct BearingLoad {
    pub bearing: String,
    /// N.
    pub force_n: [f64; 3],
    /// N·m (the tilt stiffness's; 0 for a bearing without one).
    pub moment_nm: [f64; 3],
}

impl BearingLoad {
    /// √(Fx² + Fy²), N.
    pub fn radial_n(&self) -> f64 {
        self.force_n[0].hypot(self.force_n[1])
    }
}

impl Model {
    /// Each bearing of `structure` (from which this model was assembled, or a restriction of
    /// it) in the displacement `q` (on [`Model::dofs`]): its stiffness times q at the node of
    /// its shaft (the spring's force on its other side, the housing or the other shaft).
    /// A degree of freedom the model holds carries nothing into it.
    pub fn bearing_loads(&self, structure: &Structure, q: &DVector<f64>) -> Vec<BearingLoad> {
        use Dof::{Rx, Ry, Rz, Ux, Uy, Uz};
        structure
            .bearings
            .iter()
            .map(|b| {
                let label = EnergyLabel::Bearing(b.name.clone());
                let f = self
                    .parts
                    .iter()
                    .filter(|(l, _)| *l == label)
                    .fold(DVector::zeros(q.len()), |f, (_, k)| f + k * q);
                let at = |dof: Dof| self.dof_index(&b.shaft, b.z_m, dof).map_or(0.0, |i| f[i]);
                BearingLoad {
                    bearing: b.name.clone(),
                    force_n: [at(Ux), at(Uy), at(Uz)],
                    moment_nm: [at(Rx), at(Ry), at(Rz)],
                }
            })
            .collect()
    }
}
