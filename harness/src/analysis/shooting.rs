//! The periodic steady state by shooting: Newton on the period map of the stepped system.
//!
//! A co-simulation stepped at a fixed communication step is a discrete map. Its state is every
//! component's state and the master's history ([`System::history`]: the outputs one step ago
//! that the next step's extrapolated inputs read). The train's excitation repeats with a
//! period T: per mesh one mesh cycle with ideal teeth, one pinion (gear) revolution with the
//! pinion's (gear's) tooth deviations or runout, the hunting period with both
//! ([`excitation_cycles`]); the train's T is the meshes' common period. With the step set to
//! T/N (the nearest step at or below the plan's that divides T), the period map P takes the
//! state at t = 0 to the state N steps later less the rigid rotation of each angle over T. A
//! steady state of the time-marched run is a fixed point of P, and any fixed point is a
//! periodic orbit, stable or not.
//!
//! Newton on P(z) − z = 0: a forward-difference Jacobian J of P (one run of the map per
//! unknown), then chord steps with that J while the residual falls at least by half per step,
//! J rebuilt otherwise. The corrections are solved by SVD in coordinates scaled by each
//! unknown's swing over the first period, with singular values below 1e-10 of the largest
//! dropped: the least-squares step leaves alone the neutral direction of a train without
//! prescribed motion (a shift along the orbit). J at the fixed point is the monodromy matrix
//! of the co-simulated orbit: its eigenvalues are the orbit's Floquet multipliers (stable
//! inside the unit circle; one neutral multiplier 1 where no component prescribes the motion).
//!
//! A state is given to a fresh system through start values, the FMI way to give a
//! co-simulation FMU its state: fmi2GetFMUstate/fmi2SetFMUstate restore an opaque state and
//! cannot perturb one. GearMesh takes `phi1_start`, `w1_start`, `phi2_start`, `w2_start` with
//! `start_in_equilibrium` false; an inertia and a PI motor their `start`. GearMesh with lateral
//! degrees of freedom (no start values for the translations), Element.fmu and other FMUs are
//! refused. Speed ramps and stepped load torques are held at their final values: the orbit is
//! the steady state after the ramps.

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use super::kv_meter::{KvMeter, KvResult, SteadyRule};
use super::modal::LinearTrain;
use cosim_engine::elements::{Inertia, PiMotor};
use cosim_engine::plan::{Kind, Value, ELEMENT_FMU};

use super::MeteredPlan;
use crate::Error;
use cosim_engine::master::{Handle, System};
use gear_drivetrain::{LoadTorque, StepRamp};
use model_description::gearmesh as g;

/// Largest multiple of a mesh's excitation frequency that the train's common period may take
/// (the meshes' periods must be commensurate within it).
const MAX_COMMON_ORDER: u64 = 4096;

/// Singular values of the scaled Newton matrix below this fraction of the largest are taken
/// as zero (the neutral direction of an autonomous train).
const SINGULAR_CUTOFF: f64 = 1e-10;

/// A forward-difference step is this fraction of the unknown's swing over a period.
const DIFFERENCE_FRACTION: f64 = 1e-6;

/// A forward-difference step is at least this fraction of the unknown's magnitude over the
/// period (round-off in the map's result is about 1e-16 of it).
const ROUND_OFF_FRACTION: f64 = 1e-9;

/// The communication step of the orbit is at most this fraction below the plan's.
const STEP_CHANGE: f64 = 2e-3;

/// Most excitation periods one period of the map may span to keep its step within
/// [`STEP_CHANGE`] of the plan's.
const MAX_PERIOD_MULTIPLE: usize = 64;

/// How the shooting runs.
#[derive(Debug, Clone, Copy)]
pub struct Settings {
    /// Time-marched before the first Newton step (the start transient's first part), s;
    /// rounded up to whole periods, at least one.
    pub warmup_s: f64,
    /// Converged when every unknown's residual is at most this fraction of its swing.
    pub tolerance: f64,
    /// Most Newton steps from one start.
    pub max_iterations: usize,
    /// Most simulated time over all runs of the map, s (a case's `simulation.max_time_s`).
    pub budget_s: f64,
    /// The orbit's period in excitation periods: 1, or k for a subharmonic orbit of period
    /// k·T.
    pub subharmonic: u32,
    /// (excitation periods per map period, steps per map period) held along a branch of
    /// continuation (None: chosen from the plan's step).
    pub fixed_period: Option<(usize, usize)>,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            warmup_s: 0.0,
            tolerance: 1e-7,
            max_iterations: 30,
            budget_s: 1.0,
            subharmonic: 1,
            fixed_period: None,
        }
    }
}

/// The converged periodic orbit.
#[derive(Debug, Clone, Serialize)]
pub struct Orbit {
    /// The period of the map, s: whole periods of the train's excitation (as many as keep
    /// the step within 0.2 % of the plan's), times the subharmonic order.
    pub period_s: f64,
    /// The excitation periods in it.
    pub excitation_periods: usize,
    /// Communication steps per period.
    pub steps_per_period: usize,
    /// The communication step T/N, s.
    pub step_s: f64,
    /// The unknowns ("component.variable"; the master's history entries as "history of …").
    pub unknowns: Vec<String>,
    /// Newton steps taken.
    pub iterations: usize,
    /// Jacobians built (each one run of the map per unknown).
    pub jacobians: usize,
    /// Runs of the period map, the warm-up and the Kv period included.
    pub periods_run: usize,
    /// Simulated time over all runs, s.
    pub simulated_s: f64,
    /// Largest residual over the unknown's swing at the fixed point.
    pub residual: f64,
    /// |μ| of the orbit's Floquet multipliers over `period_s`, largest first.
    pub multiplier_moduli: Vec<f64>,
    /// ln(largest |μ| that is not the neutral one)/`period_s`: the slowest decay (< 0) or the
    /// growth (> 0) of a disturbance of the orbit, 1/s.
    pub growth_rate_per_s: f64,
    /// Whether every multiplier but the neutral one of an autonomous train is inside the unit
    /// circle.
    pub stable: bool,
    /// The Kv of each mesh over one period of the orbit.
    pub kv: Vec<KvResult>,
}

/// A converged fixed point of the period map.
#[derive(Debug, Clone)]
pub(crate) struct Fixed {
    /// The state, and P of it.
    pub z: Vec<f64>,
    pub pz: Vec<f64>,
    /// Each unknown's swing over the first period (the scale of the residual).
    pub scale: Vec<f64>,
    /// Largest residual over the swing.
    pub residual: f64,
    pub iterations: usize,
    pub jacobians: usize,
}

/// Where an unknown is read from and written to.
#[derive(Debug, Clone)]
enum Slot {
    /// A GearMesh output (the unknown's name) and the start value that sets it.
    Fmu { start: &'static str },
    /// An in-process element's state entry (its `start` index).
    Element(usize),
    /// The master's history entry.
    History(usize),
}

#[derive(Debug, Clone)]
struct Unknown {
    component: usize,
    name: String,
    slot: Slot,
    /// The rigid rotation rate of an angle, rad/s (0 for anything else).
    drift_rad_s: f64,
    /// The rigid rotation rate of a speed, rad/s (0 for anything else): its value on the
    /// rigidly turning train.
    nominal_rad_s: f64,
}

/// The angle output whose rate the speed output `path` is ("c.w1" → "c.phi1", "c.w" →
/// "c.phi"), None for another output.
fn angle_of(path: &str) -> Option<String> {
    let (c, v) = path.rsplit_once('.')?;
    let angle = match v {
        "w" => "phi".to_string(),
        _ => format!(
            "phi{}",
            v.strip_prefix('w').filter(|d| d.parse::<u32>().is_ok())?
        ),
    };
    Some(format!("{c}.{angle}"))
}

/// The mesh cycles after which the excitation of GearMesh component `c` (z1, z2 teeth)
/// repeats: 1 with ideal teeth (the stiffness and the harmonic TE are mesh-periodic), z1 with
/// pinion tooth deviations or runout, z2 with the gear's (its runout turns with φ1·z1/z2),
/// lcm(z1, z2) with both.
pub fn excitation_cycles(
    start: &std::collections::BTreeMap<String, Value>,
    z1: u32,
    z2: u32,
) -> u64 {
    let nonzero = |prefix: &str| {
        start.iter().any(|(k, v)| {
            (k == prefix || k.starts_with(&format!("{prefix}[")))
                && matches!(v, Value::Real(x) if *x != 0.0)
        })
    };
    let pinion = nonzero(g::PITCH_DEV.name)
        || nonzero(g::PROFILE_SLOPE_DEV.name)
        || nonzero(g::RUNOUT1_AMPLITUDE.name);
    let gear = nonzero(g::GEAR_PITCH_DEV.name)
        || nonzero(g::GEAR_PROFILE_SLOPE_DEV.name)
        || nonzero(g::RUNOUT2_AMPLITUDE.name);
    let (z1, z2) = (u64::from(z1.max(1)), u64::from(z2.max(1)));
    match (pinion, gear) {
        (false, false) => 1,
        (true, false) => z1,
        (false, true) => z2,
        (true, true) => z1 / crate::analysis::frequency::gcd(z1, z2) * z2,
    }
}

fn held(r: &StepRamp) -> StepRamp {
    StepRamp::constant(r.to)
}

fn held_load(l: &LoadTorque) -> LoadTorque {
    match l {
        LoadTorque::Step { torque } => LoadTorque::Constant {
            torque_nm: torque.to,
        },
        other => *other,
    }
}

/// The shooting problem of one plan.
pub struct Shooting<'a> {
    fmus: &'a [fmi_import::Fmu],
    /// The plan with ramps held and the adjusted step, as the warm-up runs it.
    warm: MeteredPlan,
    /// The same with GearMesh starting from its start values (not in equilibrium).
    base: MeteredPlan,
    unknowns: Vec<Unknown>,
    period_s: f64,
    steps: usize,
    settings: Settings,
    periods_run: usize,
    excitation_periods: usize,
    /// The unknown held fixed where no component prescribes the motion (the first mesh's
    /// pinion angle): the phase condition that picks one orbit of the family an autonomous
    /// train has (each shifted along the orbit).
    pinned: Option<usize>,
}

/// `warm`'s time laws held at their end values, and its states as unknowns: (component,
/// path, where it is set). Refuses a component whose state shooting cannot set.
fn hold_and_collect_states(warm: &mut MeteredPlan) -> Result<Vec<(usize, String, Slot)>, Error> {
    let refuse = Error::Shooting;
    let mut states: Vec<(usize, String, Slot)> = Vec::new();
    for (ci, c) in warm.components.iter_mut().enumerate() {
        let path = |v: &str| format!("{}.{v}", c.name);
        match &mut c.kind {
            Kind::Fmu { model, .. } if model == ELEMENT_FMU => {
                return Err(refuse(format!(
                    "{}: an Element.fmu component; shooting sets the elements' states through their in-process start values (run with in-process elements)",
                    c.name
                )))
            }
            Kind::Fmu { model, .. } => {
                if !c.start.contains_key(g::K_MEAN.name) {
                    return Err(refuse(format!(
                        "{}: FMU {model:?} is not a GearMesh: shooting has no start values to set its state through",
                        c.name
                    )));
                }
                if matches!(c.start.get(g::LATERAL.name), Some(Value::Boolean(true))) {
                    return Err(refuse(format!(
                        "{}: a GearMesh with lateral degrees of freedom; its translations have no start values, so shooting cannot set them (set mesh lateral off, or time-march)",
                        c.name
                    )));
                }
                for (output, start) in [
                    (g::PHI1.name, g::PHI1_START.name),
                    (g::W1.name, g::W1_START.name),
                    (g::PHI2.name, g::PHI2_START.name),
                    (g::W2.name, g::W2_START.name),
                ] {
                    states.push((ci, path(output), Slot::Fmu { start }));
                }
            }
            Kind::SpeedSource { speed, .. } => *speed = held(speed),
            Kind::PiMotor { speed, .. } => {
                *speed = held(speed);
                for (i, v) in ["phi", "w", "integral"].iter().enumerate() {
                    states.push((ci, path(v), Slot::Element(i)));
                }
            }
            Kind::Shaft { .. } => {}
            Kind::Inertia { load, .. } => {
                *load = held_load(load);
                for (i, v) in ["phi", "w"].iter().enumerate() {
                    states.push((ci, path(v), Slot::Element(i)));
                }
            }
            Kind::Torque { law } => *law = held_load(law),
        }
    }
    Ok(states)
}

/// The excitation's period of `plan`, s: the meshes' excitation frequencies' common period,
/// times the subharmonic order of `settings`.
fn excitation_period_s(plan: &MeteredPlan, settings: &Settings) -> Result<f64, Error> {
    let refuse = Error::Shooting;
    let mut repeat_hz = Vec::new();
    for m in &plan.meshes {
        let c = plan
            .components
            .iter()
            .find(|c| c.name == m.component)
            .ok_or_else(|| refuse(format!("mesh {}: no such component", m.component)))?;
        let cycles = excitation_cycles(&c.start, m.z1, m.z2);
        repeat_hz.push(m.mesh_frequency_hz.abs() / cycles as f64);
    }
    if repeat_hz.iter().any(|f| !(f.is_finite() && *f > 0.0)) {
        return Err(refuse(
            "the train must turn (a mesh frequency above 0 Hz)".into(),
        ));
    }
    let orders = crate::analysis::frequency::common_orders(&repeat_hz, MAX_COMMON_ORDER).ok_or_else(|| {
        refuse(format!(
            "the meshes' excitations have no common period within {MAX_COMMON_ORDER} repetitions of each ({} Hz): the train's steady state is not periodic enough to shoot",
            repeat_hz.iter().map(|f| format!("{f:.4}")).collect::<Vec<_>>().join(", ")
        ))
    })?;
    if settings.subharmonic == 0 {
        return Err(refuse(
            "a subharmonic orbit of 0 excitation periods: give 1 or more".into(),
        ));
    }
    Ok(orders[0] as f64 / repeat_hz[0] * f64::from(settings.subharmonic))
}

/// (excitation periods, communication steps) per period of the map: whole excitation
/// periods whose step is within STEP_CHANGE of the plan's `step_s` (a short period divides
/// badly into the plan's step: the aviation pair's 54.9 µs mesh period takes 3 steps of
/// 18.3 µs against the case's 20 µs, 8 % finer), unless `settings` fixes them.
fn period_steps(excitation_s: f64, step_s: f64, settings: &Settings) -> (usize, usize) {
    let steps_over = |p: f64| (p / step_s * (1.0 - 1e-12)).ceil().max(1.0);
    let multiple = (1..=MAX_PERIOD_MULTIPLE)
        .find(|&m| {
            let p = excitation_s * m as f64;
            p / steps_over(p) >= step_s * (1.0 - STEP_CHANGE)
        })
        .unwrap_or(1);
    settings.fixed_period.unwrap_or((
        multiple,
        steps_over(excitation_s * multiple as f64) as usize,
    ))
}

impl<'a> Shooting<'a> {
    /// The problem of `plan`, with its FMUs `fmus`. Errors name the component that cannot be
    /// shot and why.
    pub fn new(
        plan: &MeteredPlan,
        fmus: &'a [fmi_import::Fmu],
        settings: Settings,
    ) -> Result<Self, Error> {
        if plan.meshes.is_empty() {
            return Err(Error::Shooting("a metered mesh is needed".into()));
        }
        let mut warm = plan.clone();
        let states = hold_and_collect_states(&mut warm)?;
        let excitation_s = excitation_period_s(plan, &settings)?;
        let (multiple, steps) = period_steps(excitation_s, plan.step_s, &settings);
        let period_s = excitation_s * multiple as f64;
        warm.step_s = period_s / steps as f64;
        let mut base = warm.clone();
        for c in &mut base.components {
            if c.start.contains_key(g::K_MEAN.name) {
                c.start
                    .insert(g::START_IN_EQUILIBRIUM.name.into(), Value::Boolean(false));
            }
        }
        // Each angle's rigid rotation: the train's rigid-body motion, scaled to the first
        // mesh's pinion speed.
        let rates = rigid_rates(&warm)?;
        let rate = |path: &str| rates.iter().find(|(p, _)| p == path).map_or(0.0, |r| r.1);
        let mut unknowns: Vec<Unknown> = states
            .into_iter()
            .map(|(component, name, slot)| Unknown {
                component,
                drift_rad_s: rate(&name),
                nominal_rad_s: angle_of(&name).map_or(0.0, |a| rate(&a)),
                name,
                slot,
            })
            .collect();
        let sys = warm.start(fmus)?;
        for (k, path) in sys.history_paths().into_iter().enumerate() {
            let component = warm
                .components
                .iter()
                .position(|c| path.starts_with(&format!("{}.", c.name)))
                .expect("a history path names its component");
            unknowns.push(Unknown {
                component,
                drift_rad_s: rate(&path),
                nominal_rad_s: angle_of(&path).map_or(0.0, |a| rate(&a)),
                name: format!("history of {path}"),
                slot: Slot::History(k),
            });
        }
        sys.finish()?;
        let autonomous = !warm
            .components
            .iter()
            .any(|c| matches!(c.kind, Kind::SpeedSource { .. }));
        let pinion = format!("{}.{}", plan.meshes[0].component, g::PHI1.name);
        let pinned = autonomous
            .then(|| unknowns.iter().position(|u| u.name == pinion))
            .flatten();
        Ok(Self {
            excitation_periods: multiple,
            pinned,
            fmus,
            warm,
            base,
            unknowns,
            period_s,
            steps,
            settings,
            periods_run: 0,
        })
    }

    /// The period of the map, s.
    pub fn period_s(&self) -> f64 {
        self.period_s
    }

    /// (excitation periods, communication steps) per period of the map.
    pub fn period_steps(&self) -> (usize, usize) {
        (self.excitation_periods, self.steps)
    }

    /// Each unknown's value on the rigidly turning train (a speed's rotation rate, 0 for the
    /// others): what scales with the speed alone.
    pub fn nominal(&self) -> Vec<f64> {
        self.unknowns.iter().map(|u| u.nominal_rad_s).collect()
    }

    /// Whether the train is autonomous (no prescribed motion: a phase condition holds the
    /// first pinion's angle).
    pub fn autonomous(&self) -> bool {
        self.pinned.is_some()
    }

    /// The plan the orbit is computed on (ramps held, the step dividing the period).
    pub fn plan(&self) -> &MeteredPlan {
        &self.warm
    }

    /// Handles of the unknowns that are outputs (None for the others).
    fn handles(&self, sys: &mut System) -> Result<Vec<Option<Handle>>, Error> {
        self.unknowns
            .iter()
            .map(|u| match &u.slot {
                Slot::Fmu { .. } | Slot::Element(0) | Slot::Element(1) => {
                    Ok(Some(sys.handle(&u.name)?))
                }
                _ => Ok(None),
            })
            .collect()
    }

    /// The unknowns' values in `sys` now.
    fn read(&self, sys: &mut System, handles: &[Option<Handle>]) -> Vec<f64> {
        let history = sys.history();
        self.unknowns
            .iter()
            .zip(handles)
            .map(|(u, h)| match (&u.slot, h) {
                (_, Some(h)) => sys.value(*h),
                (Slot::History(k), None) => history[*k],
                (Slot::Element(i), None) => {
                    let name = &self.warm.components[u.component].name;
                    let any = sys
                        .component_mut(name)
                        .expect("a component of the plan")
                        .as_any_mut();
                    if let Some(m) = any.downcast_mut::<PiMotor>() {
                        m.state()[*i]
                    } else if let Some(m) = any.downcast_mut::<Inertia>() {
                        m.state()[*i]
                    } else {
                        unreachable!("element unknowns are of PI motors and inertias")
                    }
                }
                (Slot::Fmu { .. }, None) => unreachable!("FMU unknowns have handles"),
            })
            .collect()
    }

    /// A fresh system at state `z` at t = 0.
    fn system_at(&self, z: &[f64]) -> Result<System, Error> {
        let mut plan = self.base.clone();
        let mut history = Vec::new();
        for (u, &x) in self.unknowns.iter().zip(z) {
            let c = &mut plan.components[u.component];
            match (&u.slot, &mut c.kind) {
                (Slot::Fmu { start, .. }, _) => {
                    c.start.insert((*start).into(), Value::Real(x));
                }
                (Slot::Element(i), Kind::PiMotor { start, .. }) => start[*i] = x,
                (Slot::Element(i), Kind::Inertia { start, .. }) => start[*i] = x,
                (Slot::History(_), _) => history.push(x),
                (Slot::Element(_), _) => {
                    unreachable!("element unknowns are of PI motors and inertias")
                }
            }
        }
        let mut sys = plan.start(self.fmus)?;
        sys.set_history(&history)?;
        Ok(sys)
    }

    /// The state `steps` steps on from `sys`, less the rigid rotation over that time, calling
    /// `each` after every step.
    fn march(
        &mut self,
        sys: &mut System,
        periods: usize,
        mut each: impl FnMut(&mut System, &[f64]),
        track: bool,
    ) -> Result<Vec<f64>, Error> {
        let handles = self.handles(sys)?;
        let t0 = sys.time();
        for _ in 0..periods * self.steps {
            sys.step()?;
            if track {
                let z = self.read(sys, &handles);
                each(sys, &z);
            } else {
                each(sys, &[]);
            }
        }
        self.periods_run += periods;
        let elapsed = sys.time() - t0;
        let mut z = self.read(sys, &handles);
        for (x, u) in z.iter_mut().zip(&self.unknowns) {
            *x -= u.drift_rad_s * elapsed;
        }
        Ok(z)
    }

    /// P(z), and each unknown's swing over the period when `swing` is asked for.
    pub(crate) fn map(&mut self, z: &[f64], swing: bool) -> Result<(Vec<f64>, Vec<f64>), Error> {
        let mut sys = self.system_at(z)?;
        let n = self.unknowns.len();
        let (mut lo, mut hi) = (vec![f64::INFINITY; n], vec![f64::NEG_INFINITY; n]);
        let drift: Vec<f64> = self.unknowns.iter().map(|u| u.drift_rad_s).collect();
        let p = self.march(
            &mut sys,
            1,
            |s, x| {
                let t = s.time();
                for i in 0..x.len() {
                    let v = x[i] - drift[i] * t;
                    lo[i] = lo[i].min(v);
                    hi[i] = hi[i].max(v);
                }
            },
            swing,
        )?;
        sys.finish()?;
        let range = lo.iter().zip(&hi).map(|(a, b)| b - a).collect();
        Ok((p, range))
    }

    /// The forward-difference Jacobian of P at `z` (P(z) = `pz` given), in the scaled
    /// coordinates z/`scale`.
    pub(crate) fn jacobian(
        &mut self,
        z: &[f64],
        pz: &[f64],
        scale: &[f64],
    ) -> Result<DMatrix<f64>, Error> {
        let n = z.len();
        let mut j = DMatrix::zeros(n, n);
        for k in 0..n {
            let mut zk = z.to_vec();
            // A fraction of the swing, but not so small against the value after a period
            // (an angle grows by its rigid rotation) that round-off swamps the difference.
            let magnitude = z[k].abs() + (self.unknowns[k].drift_rad_s * self.period_s).abs();
            let dz = (DIFFERENCE_FRACTION * scale[k]).max(ROUND_OFF_FRACTION * magnitude);
            zk[k] += dz;
            let dz = zk[k] - z[k];
            let (pk, _) = self.map(&zk, false)?;
            for i in 0..n {
                j[(i, k)] = (pk[i] - pz[i]) / dz * scale[k] / scale[i];
            }
        }
        Ok(j)
    }

    /// Newton from `z`: the fixed point, P of it, the scale, the residual, the Newton steps
    /// and Jacobians taken; or why it stalled.
    fn newton(&mut self, mut z: Vec<f64>) -> Result<Result<Fixed, String>, Error> {
        let n = z.len();
        let (mut pz, swing) = self.map(&z, true)?;
        let scale: Vec<f64> = swing
            .iter()
            .zip(&z)
            .map(|(s, x)| s.max(1e-9 * x.abs()).max(f64::MIN_POSITIVE.sqrt()))
            .collect();
        let error = |z: &[f64], pz: &[f64]| {
            (0..n)
                .map(|i| (pz[i] - z[i]).abs() / scale[i])
                .fold(0.0, f64::max)
        };
        let mut err = error(&z, &pz);
        let (mut jacobians, mut iterations, mut fresh) = (0, 0, true);
        let mut j = DMatrix::zeros(0, 0);
        while err > self.settings.tolerance {
            if jacobians == 0 {
                j = self.jacobian(&z, &pz, &scale)?;
                jacobians = 1;
            }
            if iterations >= self.settings.max_iterations {
                return Ok(Err(format!(
                    "no convergence in {iterations} Newton steps: the largest residual is {err:.3e} of its unknown's swing (tolerance {:.1e}); the orbit may not be periodic with T = {:.6e} s",
                    self.settings.tolerance, self.period_s
                )));
            }
            let mut m = &j - DMatrix::identity(n, n);
            if let Some(k) = self.pinned {
                // The phase condition: the pinned angle keeps its value.
                m.column_mut(k).fill(0.0);
            }
            let r = DVector::from_fn(n, |i, _| (z[i] - pz[i]) / scale[i]);
            let svd = m.svd(true, true);
            let largest = svd.singular_values.iter().cloned().fold(0.0, f64::max);
            let step = svd
                .solve(&r, SINGULAR_CUTOFF * largest)
                .map_err(|e| Error::Shooting(format!("the Newton step: {e}")))?;
            // The full step, or (with a fresh Jacobian) a half or a quarter of it.
            let mut accepted = None;
            let mut e_full = f64::NAN;
            for fraction in if fresh {
                &[1.0, 0.5, 0.25][..]
            } else {
                &[1.0][..]
            } {
                let trial: Vec<f64> = (0..n)
                    .map(|i| z[i] + fraction * step[i] * scale[i])
                    .collect();
                let (p_trial, _) = self.map(&trial, false)?;
                let e_trial = error(&trial, &p_trial);
                if e_full.is_nan() {
                    e_full = e_trial;
                }
                if e_trial <= 0.5 * err || (fresh && e_trial < err) {
                    accepted = Some((trial, p_trial, e_trial));
                    break;
                }
            }
            iterations += 1;
            match accepted {
                Some(a) => {
                    (z, pz, err) = a;
                    fresh = false;
                }
                None if fresh => {
                    return Ok(Err(format!(
                        "a Newton step with a fresh Jacobian did not lower the residual ({err:.3e} to {e_full:.3e} of the swing)"
                    )))
                }
                None => {
                    j = self.jacobian(&z, &pz, &scale)?;
                    jacobians += 1;
                    fresh = true;
                }
            }
        }
        Ok(Ok(Fixed {
            z,
            pz,
            scale,
            residual: err,
            iterations,
            jacobians,
        }))
    }

    /// The fixed point from the plan's own start: time-marched over whole periods (the
    /// warm-up), then Newton; where Newton stalls (a start outside the orbit's basin, contact
    /// events changing within the step), the march goes on over as many periods again,
    /// within the budget.
    pub(crate) fn converge(&mut self) -> Result<Fixed, Error> {
        let mut periods = ((self.settings.warmup_s / self.period_s).ceil() as usize).max(1);
        // The fewest runs of the map: the warm-up, the first period, a Jacobian, the
        // monodromy matrix and the Kv period.
        let fewest = periods + 2 * self.unknowns.len() + 2;
        let needed_s = fewest as f64 * self.period_s;
        if needed_s > self.settings.budget_s {
            return Err(Error::Shooting(format!(
                "the orbit needs at least {needed_s:.3} s simulated ({fewest} periods of {:.4e} s: the warm-up, a Jacobian of {} unknowns, the monodromy matrix and the Kv period), more than the budget of {} s (simulation.max_time_s): raise it, or time-march",
                self.period_s,
                self.unknowns.len(),
                self.settings.budget_s
            )));
        }
        let mut sys = self.warm.start(self.fmus)?;
        let mut z = self.march(&mut sys, periods, |_, _| {}, false)?;
        sys.finish()?;
        loop {
            match self.newton(z.clone())? {
                Ok(done) => return Ok(done),
                Err(why) => {
                    let spent = self.periods_run as f64 * self.period_s;
                    if spent + periods as f64 * self.period_s > self.settings.budget_s {
                        return Err(Error::Shooting(format!(
                            "{why}; gave up after {spent:.4} s simulated (the budget is {} s: simulation.max_time_s)",
                            self.settings.budget_s
                        )));
                    }
                    let mut sys = self.system_at(&z)?;
                    z = self.march(&mut sys, periods, |_, _| {}, false)?;
                    sys.finish()?;
                    periods *= 2;
                }
            }
        }
    }

    /// [`stability`] of the monodromy matrix `j` of this train.
    pub(crate) fn stability(&self, j: DMatrix<f64>) -> Result<(Vec<f64>, f64, bool), Error> {
        stability(j, self.pinned.is_some())
    }

    /// The Kv of each mesh over one period from state `z`, meters per `rule`.
    pub(crate) fn kv_over_period(
        &mut self,
        z: &[f64],
        rule: &SteadyRule,
    ) -> Result<Vec<KvResult>, Error> {
        let mut sys = self.system_at(z)?;
        let mut meters = self
            .warm
            .meshes
            .clone()
            .iter()
            .map(|m| KvMeter::with_window(&mut sys, m, rule, self.steps))
            .collect::<Result<Vec<_>, _>>()?;
        self.march(
            &mut sys,
            1,
            |s, _| {
                for m in meters.iter_mut() {
                    m.observe(s);
                }
            },
            false,
        )?;
        sys.finish()?;
        let simulated_s = self.simulated_s();
        Ok(meters
            .iter()
            .map(|m| {
                let mut r = m.result(simulated_s).expect("one whole window");
                r.steady = true;
                r
            })
            .collect())
    }

    /// Simulated time over all runs so far, s.
    pub(crate) fn simulated_s(&self) -> f64 {
        self.periods_run as f64 * self.period_s
    }

    /// The periodic orbit and its Kv per mesh, with `rule`'s tolerance for the meters.
    pub fn solve(mut self, rule: &SteadyRule) -> Result<Orbit, Error> {
        let f = self.converge()?;
        // The monodromy matrix at the fixed point, and the Kv over one period of the orbit.
        let monodromy = self.jacobian(&f.z, &f.pz, &f.scale)?;
        let (moduli, largest, stable) = self.stability(monodromy)?;
        let kv = self.kv_over_period(&f.z, rule)?;
        Ok(Orbit {
            period_s: self.period_s,
            excitation_periods: self.excitation_periods,
            growth_rate_per_s: largest.ln() / self.period_s,
            steps_per_period: self.steps,
            step_s: self.warm.step_s,
            unknowns: self.unknowns.iter().map(|u| u.name.clone()).collect(),
            iterations: f.iterations,
            jacobians: f.jacobians + 1,
            periods_run: self.periods_run,
            simulated_s: self.simulated_s(),
            residual: f.residual,
            multiplier_moduli: moduli,
            stable,
            kv,
        })
    }
}

/// |μ| of the multipliers of the monodromy matrix `j` (largest first), the largest that is
/// not the neutral one of an `autonomous` train (a shift along the orbit), and whether that is
/// below 1.
pub(crate) fn stability(j: DMatrix<f64>, autonomous: bool) -> Result<(Vec<f64>, f64, bool), Error> {
    let moduli = crate::analysis::floquet::moduli(j)?;
    let neutral = moduli
        .iter()
        .enumerate()
        .filter(|(_, m)| autonomous && (**m - 1.0).abs() < 1e-3)
        .min_by(|a, b| (a.1 - 1.0).abs().total_cmp(&(b.1 - 1.0).abs()))
        .map(|(i, _)| i);
    let largest = moduli
        .iter()
        .enumerate()
        .filter(|(i, _)| Some(*i) != neutral)
        .map(|(_, m)| *m)
        .fold(0.0, f64::max);
    Ok((moduli, largest, largest < 1.0))
}

/// Each angle output's rigid rotation rate ("component.variable", rad/s): the train's
/// rigid-body motion (the null vector of its stiffness, the prescribed angles included),
/// scaled so that the first mesh's pinion turns at its nominal speed.
fn rigid_rates(plan: &MeteredPlan) -> Result<Vec<(String, f64)>, Error> {
    let train = LinearTrain::of(plan)?;
    let n = train.dofs.len();
    let svd = train.stiffness.clone().svd(false, true);
    let v_t = svd.v_t.as_ref().expect("asked for");
    let (mut order, sv) = ((0..n).collect::<Vec<_>>(), &svd.singular_values);
    order.sort_by(|&a, &b| sv[a].total_cmp(&sv[b]));
    let largest = sv.iter().cloned().fold(0.0, f64::max);
    if n > 1 && sv[order[1]] <= 1e-9 * largest {
        return Err(Error::Shooting(
            "the train has more than one rigid-body motion (parts not connected)".into(),
        ));
    }
    let null: Vec<f64> = (0..n).map(|i| v_t[(order[0], i)]).collect();
    let first = &plan.meshes[0];
    let pinion = format!("{}.{}", first.component, g::PHI1.name);
    let at = train
        .dofs
        .iter()
        .position(|d| *d == pinion)
        .ok_or_else(|| Error::Shooting(format!("no degree of freedom {pinion}")))?;
    let s = first.w1_rad_s / null[at];
    Ok(train
        .dofs
        .iter()
        .zip(&null)
        .map(|(d, x)| (d.clone(), x * s))
        .collect())
}
