//! The gear-mesh analyses of a plan, here because gearkv chose the mesh law and so knows what
//! a GearMesh component's start values mean (the engine does not):
//!
//! - [`MeteredPlan`]: the engine's [`Plan`] with the meshes whose Kv is metered, and
//!   [`MeteredSystem`], its running system;
//! - [`modal`]: natural frequencies of the plan's linearised torsional train (nalgebra), and
//!   the step limit of the explicit coupling ([`modal::check_coupling`]);
//! - [`frequency`]: the frequency-domain Kv of the linearised train;
//! - [`floquet`]: its stability with the mesh stiffness varying over the mesh cycle
//!   (Floquet multipliers: parametric resonances);
//! - [`kv_meter`]: a Kv meter per mesh on a running system, with steady-state detection;
//! - [`shooting`] and [`continuation`]: the periodic orbit and its branch over speed;
//! - [`mesh_law`]: a GearMesh component's mesh law read from its start values, as the FMU
//!   reads its variables;
//! - [`structure`]: a `[structure]` case's shafts and bearings: modes, frequency-domain Kv,
//!   whirl, static and unbalance loads;
//! - [`structure_time`]: the mesh law stepped in time on the structure's modes.

pub mod continuation;
pub mod floquet;
pub mod frequency;
pub mod kv_meter;
pub mod mesh_law;
pub mod modal;
pub mod shooting;
pub mod structure;
pub mod structure_time;

use std::collections::HashSet;

use cosim_engine::{Plan, System};
use fmi_import::Fmu;
use serde::{Deserialize, Serialize};

use crate::Error;

/// A mesh component whose Kv is metered, with its nominal operating point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshMeterPlan {
    /// The GearMesh component.
    pub component: String,
    pub z1: u32,
    pub z2: u32,
    /// Nominal pinion speed, rad/s.
    pub w1_rad_s: f64,
    /// Static mesh force T/rb along the line of action, N.
    pub static_force_n: f64,
    /// Mesh frequency, Hz.
    pub mesh_frequency_hz: f64,
    /// Mesh natural frequency fe, Hz: the mesh mode of the plan's linearised train
    /// ([`modal::LinearTrain::mesh_mode`]), as gearkv sets it.
    pub natural_frequency_hz: f64,
}

/// A plan and the meshes to meter. Serialized as one object (the plan's fields, then
/// `meshes`), which is the JSON `gearkv params --json` prints and the SSP/OSP writers and
/// gearkv_fmpy read.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeteredPlan {
    #[serde(flatten)]
    pub plan: Plan,
    #[serde(default)]
    pub meshes: Vec<MeshMeterPlan>,
}

/// The plan's fields read through (`components`, `step_s`, …), as every analysis does.
impl std::ops::Deref for MeteredPlan {
    type Target = Plan;
    fn deref(&self) -> &Plan {
        &self.plan
    }
}

impl std::ops::DerefMut for MeteredPlan {
    fn deref_mut(&mut self) -> &mut Plan {
        &mut self.plan
    }
}

impl MeteredPlan {
    /// The same system with every in-process element an Element.fmu
    /// ([`Plan::with_element_fmus`]), the same meshes.
    pub fn with_element_fmus(&self) -> MeteredPlan {
        MeteredPlan {
            plan: self.plan.with_element_fmus(),
            meshes: self.meshes.clone(),
        }
    }

    /// Meshes to meter that are no component of the plan.
    fn problems(&self, plan: &Plan) -> Vec<String> {
        let names: HashSet<&str> = plan.components.iter().map(|c| c.name.as_str()).collect();
        self.meshes
            .iter()
            .filter(|m| !names.contains(m.component.as_str()))
            .map(|m| format!("meshes: no component {:?} to meter", m.component))
            .collect()
    }

    /// The running system of this plan with the FMUs in `fmus`: the engine's checks, the
    /// meshes to meter, then the explicit coupling's step limit ([`modal::check_coupling`]).
    pub fn start(&self, fmus: &[Fmu]) -> Result<System, Error> {
        System::with_checks(
            self.plan.clone(),
            fmus,
            |p| self.problems(p),
            |_| modal::check_coupling(self),
        )
    }
}

/// A running system and the meshes of its plan to meter: what a Kv measurement steps.
pub struct MeteredSystem {
    pub system: System,
    pub meshes: Vec<MeshMeterPlan>,
}

impl MeteredSystem {
    /// The running system of `plan` with the FMUs in `fmus` ([`MeteredPlan::start`]).
    pub fn new(plan: MeteredPlan, fmus: &[Fmu]) -> Result<Self, Error> {
        Ok(Self {
            system: plan.start(fmus)?,
            meshes: plan.meshes,
        })
    }

    /// Terminates every component.
    pub fn finish(self) -> Result<(), Error> {
        Ok(self.system.finish()?)
    }
}

/// The system's steps and outputs read through.
impl std::ops::Deref for MeteredSystem {
    type Target = System;
    fn deref(&self) -> &System {
        &self.system
    }
}

impl std::ops::DerefMut for MeteredSystem {
    fn deref_mut(&mut self) -> &mut System {
        &mut self.system
    }
}

/// A plan the analyses cannot use, as the engine words an invalid plan.
pub(crate) fn plan_error(problems: Vec<String>) -> Error {
    cosim_engine::Error::Plan(problems).into()
}
