//! Running a resolved case on the engine (`cosim-engine`): its plan, the system, and the
//! single-pair view of a run (one [`Sample`] per communication step) that `gearkv run` writes.

use cosim_engine::observe::Recorder;
use cosim_engine::{Plan, System};
use fmi_import::Fmu;

use crate::analysis::{MeteredPlan, MeteredSystem};
use crate::case::{LoadedCase, Resolved};
use crate::plan::pair_plan;
use crate::Error;

/// The plan of the pair `resolved` with `fmu` as its mesh, at communication step `h` s.
pub fn plan_for(fmu: &Fmu, resolved: &Resolved, h: f64) -> MeteredPlan {
    pair_plan(
        resolved,
        h,
        &fmu.model_description().co_simulation.model_identifier,
    )
}

/// The plan of `case` (a pair or a train) at stage 1's pinion speed `rpm`, with `fmu` as
/// every mesh, and the resolved train.
pub fn case_plan(
    fmu: &Fmu,
    case: &LoadedCase,
    rpm: f64,
) -> Result<(MeteredPlan, crate::case::Train), Error> {
    refuse_structure(case, "a time-domain run")?;
    crate::plan::case_plan(
        case,
        rpm,
        &fmu.model_description().co_simulation.model_identifier,
    )
}

/// A case with `[structure]` is analysed on its structure by `gearkv modes`, `fdsweep` (with
/// `--time-domain` in time), `campbell`, `loads` and `unbalance`; the FMU co-simulation does
/// not step the structure, so
/// `what` (a time-domain run, a system file) would silently run the lumped model instead:
/// refused, naming the key.
pub fn refuse_structure(case: &LoadedCase, what: &str) -> Result<(), Error> {
    if case.case.structure.is_none() {
        return Ok(());
    }
    Err(Error::Case(case.error(
        "structure",
        format!("{what} does not step the shaft–bearing structure (only gearkv modes, fdsweep, campbell, loads and unbalance use it; `gearkv fdsweep --time-domain N` steps it in time), and without it would run another model than the case describes: remove [structure] for the lumped model (e.g. the shipped ev_gearbox), or use those"),
    )))
}

/// The running system of `plan` with `fmu` as every mesh.
pub fn start(fmu: &Fmu, plan: MeteredPlan) -> Result<MeteredSystem, Error> {
    MeteredSystem::new(plan, std::slice::from_ref(fmu))
}

/// The mesh outputs a [`Sample`] holds, in its field order after `t`.
const SAMPLED: [&str; 15] = [
    "phi1",
    "w1",
    "phi2",
    "w2",
    "mesh_force",
    "mesh_force_max",
    "mesh_force_min",
    "mesh_force_mean",
    "dte",
    "dte_max",
    "dte_min",
    "time_separated",
    "time_back_contact",
    "mesh_stiffness",
    "contact_state",
];

/// One communication point of a single-mesh run.
#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct Sample {
    /// s (end of the step)
    pub t: f64,
    pub phi1: f64,
    pub w1: f64,
    pub phi2: f64,
    pub w2: f64,
    /// N
    pub force: f64,
    pub force_max: f64,
    pub force_min: f64,
    pub force_mean: f64,
    /// m
    pub dte: f64,
    pub dte_max: f64,
    pub dte_min: f64,
    /// s within the step
    pub separated_s: f64,
    pub back_contact_s: f64,
    /// N/m
    pub stiffness: f64,
    /// 1 drive, 0 separated, −1 back
    pub contact_state: i32,
    /// Torques on the pinion and the gear at the point, N·m.
    pub tau1: f64,
    pub tau2: f64,
}

/// The output that feeds input `to` in `plan`.
fn source_of<'a>(plan: &'a Plan, to: &str) -> Option<&'a str> {
    plan.connections
        .iter()
        .find(|c| c.to == to)
        .map(|c| c.from.as_str())
}

/// Records a single mesh's [`Sample`]s.
pub struct SampleRecorder {
    rec: Recorder,
}

impl SampleRecorder {
    pub fn new(sys: &mut System, mesh: &str) -> Result<Self, Error> {
        let mut paths: Vec<String> = SAMPLED.iter().map(|v| format!("{mesh}.{v}")).collect();
        // The torque on each gear: its torque input's source, else its port shaft's torque.
        for (input, shaft) in [("tau1", "shaft1_torque"), ("tau2", "shaft2_torque")] {
            let to = format!("{mesh}.{input}");
            let from = source_of(&sys.plan, &to)
                .map(str::to_string)
                .unwrap_or_else(|| format!("{mesh}.{shaft}"));
            paths.push(from);
        }
        Ok(Self {
            rec: Recorder::new(sys, &paths)?,
        })
    }
    pub fn record(&mut self, sys: &System) {
        self.rec.record(sys);
    }
    pub fn samples(&self) -> Vec<Sample> {
        self.rec
            .rows
            .iter()
            .map(|r| Sample {
                t: r[0],
                phi1: r[1],
                w1: r[2],
                phi2: r[3],
                w2: r[4],
                force: r[5],
                force_max: r[6],
                force_min: r[7],
                force_mean: r[8],
                dte: r[9],
                dte_max: r[10],
                dte_min: r[11],
                separated_s: r[12],
                back_contact_s: r[13],
                stiffness: r[14],
                contact_state: r[15] as i32,
                tau1: r[16],
                tau2: r[17],
            })
            .collect()
    }
}

/// The samples of a run of `case` from 0 to `stop` s (the first at t = 0 left out), and the
/// communication step.
pub fn simulate(fmu: &Fmu, case: &LoadedCase, stop: f64) -> Result<(Vec<Sample>, f64), Error> {
    let h = case.case.simulation.communication_step_s;
    let (plan, _) = case_plan(fmu, case, case.case.operating.pinion_speed_rpm)?;
    let mut sys = start(fmu, plan)?;
    let mesh = sys.meshes[0].component.clone();
    let mut rec = SampleRecorder::new(&mut sys, &mesh)?;
    let steps = (stop / h).round().max(1.0) as usize;
    for _ in 0..steps {
        sys.step()?;
        rec.record(&sys);
    }
    sys.finish()?;
    let mut samples = rec.samples();
    samples.remove(0);
    Ok((samples, h))
}
