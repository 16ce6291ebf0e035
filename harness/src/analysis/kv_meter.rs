//! A Kv meter per mesh of a running system, with steady-state detection.
//!
//! Kv = maximum mesh force / static mesh force over a steady window of whole pinion
//! revolutions (the multibody-gearbox seed takes the maximum over one input-shaft
//! revolution). The mesh's per-step `mesh_force_max`/`mesh_force_min` give the peaks between
//! communication points. A window is a whole number of hunting-tooth periods
//! ([`window_revolutions`]), so that both runouts and every tooth pair repeat in each window.
//! Steady when two consecutive windows agree in peak, minimum and mean force (relative to the
//! static force) and in pinion speed within the tolerance, and the reported window starts
//! after the slow modes of the train have settled ([`settling`]).
//!
//! Why both: agreement of consecutive windows alone accepts a window in which a slow, lightly
//! damped mode still decays, when its decay over one window is below the tolerance — the
//! two-stage demo's 29.7 Hz vehicle mode (ζ 0.008, time constant 0.64 s) left stage 1's Kv
//! 1.1 % high after two windows had agreed within 0.5 %. A free transient of a linear(ised) train is a
//! sum of its modes, each decaying as e^(−ζωt): after [`SETTLING_TIME_CONSTANTS`] time
//! constants 1/(ζω) of the slowest mode below the mesh frequency every start transient is
//! down by e^(−N) whatever its amplitude was, which the window agreement cannot tell. The
//! modes at or above the mesh frequency are left out: the mesh drives them every mesh period,
//! their response is part of the steady state, and they decay within a few mesh periods.
//! The rule needs only the linearised train (no fit of a decay to noisy window peaks, which
//! an envelope extrapolation would be), costs nothing where every slow mode is well damped
//! (the windows' agreement comes later anyway), and adds exactly the time a lightly damped
//! mode needs.

use serde::Serialize;

use super::modal::{Decay, LinearTrain};
use super::{MeshMeterPlan, MeteredPlan};
use crate::Error;
use cosim_engine::master::{Handle, System};

/// Statistics of one window.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct Window {
    /// s
    pub start_s: f64,
    pub end_s: f64,
    /// N
    pub max_force_n: f64,
    pub min_force_n: f64,
    pub mean_force_n: f64,
    /// m
    pub dte_max_m: f64,
    pub dte_min_m: f64,
    /// Fraction of the window out of drive-flank contact (separated or on the back flank).
    pub contact_loss_fraction: f64,
    /// Fraction of the window on the back flank.
    pub back_contact_fraction: f64,
    /// Mean pinion speed, rad/s.
    pub mean_w1_rad_s: f64,
}

/// The flank that carries the load.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Flank {
    /// A positive static mesh force: the pinion drives.
    Drive,
    /// A negative one: coast, the back flanks carry the load.
    Back,
}

impl Window {
    /// Kv on the loaded flank (the largest force magnitude on it over the static force's,
    /// `static_force_n` signed), the fraction of the window out of contact on that flank, and
    /// which flank it is.
    pub fn on_loaded_flank(&self, static_force_n: f64) -> (f64, f64, Flank) {
        let (kv, flank) = kv_on_loaded_flank(self.max_force_n, self.min_force_n, static_force_n);
        let loss = match flank {
            // 1 − (back-contact time)/span: the step sums' round-off can leave −1e-12; a
            // fraction of time is not negative.
            Flank::Back => (1.0 - self.back_contact_fraction).max(0.0),
            Flank::Drive => self.contact_loss_fraction,
        };
        (kv, loss, flank)
    }
}

/// Kv on the loaded flank, the largest force magnitude on it over the static force's, from
/// the largest and smallest mesh force (N) and the signed static force (N): the drive flank
/// for a positive static force, the back flank (coast) for a negative one.
pub fn kv_on_loaded_flank(max_force_n: f64, min_force_n: f64, static_force_n: f64) -> (f64, Flank) {
    if static_force_n < 0.0 {
        (min_force_n / static_force_n, Flank::Back)
    } else {
        (max_force_n / static_force_n, Flank::Drive)
    }
}

/// The Kv of one mesh at one operating point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct KvResult {
    /// The mesh component.
    pub mesh: String,
    /// On the loaded flank: max |F| over |F static|.
    pub kv: f64,
    /// The flank that carries the load (the back flank when coasting).
    pub loaded_flank: Flank,
    pub speed_rpm: f64,
    pub static_force_n: f64,
    pub max_force_n: f64,
    pub min_force_n: f64,
    pub mean_force_n: f64,
    /// Fraction of the window out of contact on the loaded flank.
    pub contact_loss_fraction: f64,
    pub back_contact_fraction: f64,
    /// Half the peak-to-peak dynamic transmission error, m.
    pub dte_amplitude_m: f64,
    pub mesh_frequency_hz: f64,
    pub natural_frequency_hz: f64,
    pub speed_ratio_n: f64,
    /// Whether consecutive windows agreed within the tolerance, the reported one starting after
    /// the train's settling time ([`settling`]).
    pub steady: bool,
    /// Time at which the reported window starts, s.
    pub window_start_s: f64,
    /// s
    pub window_s: f64,
    /// Simulated time, s.
    pub simulated_s: f64,
}

/// The pinion revolutions after which the same pinion tooth meets the same gear tooth again
/// (the hunting-tooth period), z2/gcd(z1, z2).
pub fn hunting_revolutions(z1: u32, z2: u32) -> u32 {
    let g = crate::analysis::frequency::gcd(u64::from(z1), u64::from(z2)) as u32;
    z2 / g.max(1)
}

/// At least `requested` pinion revolutions, rounded up to whole hunting-tooth periods.
pub fn window_revolutions(requested: u32, z1: u32, z2: u32) -> u32 {
    let period = hunting_revolutions(z1, z2).max(1);
    requested.div_ceil(period).max(1) * period
}

/// The number of time constants 1/(ζω) of the slowest mode of the linearised train below the
/// mesh frequency that the reported window must start after, 1.
///
/// Why 6: a start transient decays to e^(−6) = 0.25 % of its amplitude. The largest on the
/// shipped cases, the two-stage demo's, is about a tenth of Kv in its first window, which
/// leaves 0.02 %; 5 time constants left its stage 1
/// at +0.055 % of the converged Kv, over the 0.05 % every shipped figure must be within.
/// `tests/tests/steady_state.rs` reruns every pinned time-marched Kv with a ten times tighter
/// tolerance and twice the settling time and checks the 0.05 %.
pub const SETTLING_TIME_CONSTANTS: f64 = 6.0;

/// The slowest decay the verdict waits for, and how long that takes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Settling {
    /// The slowest mode of the linearised train below the mesh frequency (None: there is
    /// none).
    pub slowest: Option<Decay>,
    /// [`SETTLING_TIME_CONSTANTS`] of its time constant (0 without one; infinite for an
    /// undamped mode), s.
    pub time_s: f64,
}

/// The settling of `plan`'s train: its slowest mode below the highest mesh frequency of its
/// meshes ([`LinearTrain::decays`]) and [`SETTLING_TIME_CONSTANTS`] of its time constant.
pub fn settling(plan: &MeteredPlan) -> Result<Settling, Error> {
    let below_hz = plan
        .meshes
        .iter()
        .map(|m| m.mesh_frequency_hz)
        .fold(0.0, f64::max);
    let slowest = LinearTrain::of(plan)?.decays(below_hz)?.first().copied();
    Ok(Settling {
        slowest,
        time_s: slowest.map_or(0.0, |d| SETTLING_TIME_CONSTANTS * d.time_constant_s()),
    })
}

/// When a run is steady, and how long it may take.
#[derive(Debug, Clone, Copy)]
pub struct SteadyRule {
    /// No steady verdict for a window that starts earlier than this after the start, s: the
    /// train's [`settling`] time.
    pub settle_s: f64,
    /// No steady-state check before this time after the start, s.
    pub min_time_s: f64,
    /// Give up after this time, s.
    pub max_time_s: f64,
    /// Requested window length, pinion revolutions (rounded up to hunting-tooth periods).
    pub window_revolutions: u32,
    /// Relative agreement of consecutive windows.
    pub tolerance: f64,
    /// Give up after this much wall-clock time, s (None: no limit).
    pub max_wall_s: Option<f64>,
}

#[derive(Debug, Clone, Copy)]
struct Acc {
    start: f64,
    n: usize,
    max: f64,
    min: f64,
    force_sum: f64,
    dte_max: f64,
    dte_min: f64,
    out: f64,
    back: f64,
    w_sum: f64,
}

impl Acc {
    fn new(start: f64) -> Self {
        Self {
            start,
            n: 0,
            max: f64::NEG_INFINITY,
            min: f64::INFINITY,
            force_sum: 0.0,
            dte_max: f64::NEG_INFINITY,
            dte_min: f64::INFINITY,
            out: 0.0,
            back: 0.0,
            w_sum: 0.0,
        }
    }
    fn finish(&self, end: f64) -> Window {
        let span = end - self.start;
        let n = self.n.max(1) as f64;
        Window {
            start_s: self.start,
            end_s: end,
            max_force_n: self.max,
            min_force_n: self.min,
            mean_force_n: self.force_sum / n,
            dte_max_m: self.dte_max,
            dte_min_m: self.dte_min,
            contact_loss_fraction: self.out / span,
            back_contact_fraction: self.back / span,
            mean_w1_rad_s: self.w_sum / n,
        }
    }
}

/// The outputs of a GearMesh component that a Kv meter reads.
pub const METERED: [&str; 8] = [
    "mesh_force_max",
    "mesh_force_min",
    "mesh_force_mean",
    "dte_max",
    "dte_min",
    "time_separated",
    "time_back_contact",
    "w1",
];

/// The Kv meter of one mesh.
#[derive(Debug, Clone)]
pub struct KvMeter {
    pub mesh: MeshMeterPlan,
    handles: Vec<Handle>,
    steps_per_window: usize,
    acc: Acc,
    last: Option<Window>,
    current: Option<Window>,
    steady: bool,
    tolerance: f64,
    /// The earliest start of a window that may be steady, s ([`SteadyRule::settle_s`] after
    /// the meter's creation).
    settled_s: f64,
}

impl KvMeter {
    /// A meter of `mesh` in `sys`, with windows per `rule`.
    pub fn new(sys: &mut System, mesh: &MeshMeterPlan, rule: &SteadyRule) -> Result<Self, Error> {
        let revolution = 2.0 * std::f64::consts::PI / mesh.w1_rad_s.abs();
        let revs = window_revolutions(rule.window_revolutions, mesh.z1, mesh.z2);
        let steps_per_window = ((f64::from(revs) * revolution) / sys.step_size())
            .round()
            .max(1.0) as usize;
        Self::with_window(sys, mesh, rule, steps_per_window)
    }

    /// A meter of `mesh` whose windows are `steps_per_window` communication steps (one
    /// period of a periodic orbit, `crate::analysis::shooting`), otherwise per `rule`.
    pub fn with_window(
        sys: &mut System,
        mesh: &MeshMeterPlan,
        rule: &SteadyRule,
        steps_per_window: usize,
    ) -> Result<Self, Error> {
        let paths: Vec<String> = METERED
            .iter()
            .map(|v| format!("{}.{v}", mesh.component))
            .collect();
        let handles = sys.handles(&paths)?;
        Ok(Self {
            mesh: mesh.clone(),
            handles,
            steps_per_window: steps_per_window.max(1),
            acc: Acc::new(sys.time()),
            last: None,
            current: None,
            steady: false,
            tolerance: rule.tolerance,
            settled_s: sys.time() + rule.settle_s - 0.5 * sys.step_size(),
        })
    }

    /// Starts a fresh window now (after a transient).
    pub fn restart(&mut self, t: f64) {
        self.acc = Acc::new(t);
        self.last = None;
        self.current = None;
        self.steady = false;
    }

    /// Takes the current communication point into the window.
    pub fn observe(&mut self, sys: &System) {
        let v: Vec<f64> = self.handles.iter().map(|&h| sys.value(h)).collect();
        let a = &mut self.acc;
        a.n += 1;
        a.max = a.max.max(v[0]);
        a.min = a.min.min(v[1]);
        a.force_sum += v[2];
        a.dte_max = a.dte_max.max(v[3]);
        a.dte_min = a.dte_min.min(v[4]);
        a.out += v[5] + v[6];
        a.back += v[6];
        a.w_sum += v[7];
        if a.n >= self.steps_per_window {
            let w = a.finish(sys.time());
            self.last = self.current.replace(w);
            self.steady = w.start_s >= self.settled_s && self.agrees();
            self.acc = Acc::new(sys.time());
        }
    }

    fn agrees(&self) -> bool {
        let (Some(a), Some(b)) = (&self.last, &self.current) else {
            return false;
        };
        let (f0, tol, w0) = (
            self.mesh.static_force_n.abs(),
            self.tolerance,
            self.mesh.w1_rad_s,
        );
        (b.mean_w1_rad_s - w0).abs() <= tol * w0.abs()
            && (a.max_force_n - b.max_force_n).abs() <= tol * f0
            && (a.min_force_n - b.min_force_n).abs() <= tol * f0
            && (a.mean_force_n - b.mean_force_n).abs() <= tol * f0
            && (a.mean_w1_rad_s - b.mean_w1_rad_s).abs() <= tol * a.mean_w1_rad_s.abs().max(1e-9)
    }

    /// Whether the last two windows agreed and the last started after the settling time.
    pub fn is_steady(&self) -> bool {
        self.steady
    }

    /// The result of the last complete window, if any.
    pub fn result(&self, simulated_s: f64) -> Option<KvResult> {
        let w = self.current?;
        let m = &self.mesh;
        let f0 = m.static_force_n;
        let rpm = m.w1_rad_s * 60.0 / (2.0 * std::f64::consts::PI);
        let (kv, loss, loaded_flank) = w.on_loaded_flank(f0);
        Some(KvResult {
            mesh: m.component.clone(),
            kv,
            loaded_flank,
            speed_rpm: rpm,
            static_force_n: f0,
            max_force_n: w.max_force_n,
            min_force_n: w.min_force_n,
            mean_force_n: w.mean_force_n,
            contact_loss_fraction: loss,
            back_contact_fraction: w.back_contact_fraction,
            dte_amplitude_m: 0.5 * (w.dte_max_m - w.dte_min_m),
            mesh_frequency_hz: m.mesh_frequency_hz,
            natural_frequency_hz: m.natural_frequency_hz,
            speed_ratio_n: m.mesh_frequency_hz / m.natural_frequency_hz,
            steady: self.steady,
            window_start_s: w.start_s,
            window_s: w.end_s - w.start_s,
            simulated_s,
        })
    }

    /// The last complete window.
    pub fn window(&self) -> Option<Window> {
        self.current
    }
}

/// Steps `sys` until every meter is steady (or `rule.max_time_s` after the current time) and
/// returns each meter's Kv, in order. `on_step` sees every communication point.
pub fn run_to_steady(
    sys: &mut System,
    meters: &mut [KvMeter],
    rule: &SteadyRule,
    mut on_step: impl FnMut(&System),
) -> Result<Vec<KvResult>, Error> {
    let t0 = sys.time();
    let started = std::time::Instant::now();
    let mut steps: u64 = 0;
    let mut wall = |sys: &System| -> Result<(), Error> {
        steps += 1;
        if let Some(limit) = rule.max_wall_s {
            if steps.is_multiple_of(256) && started.elapsed().as_secs_f64() > limit {
                return Err(Error::WallLimit(format!(
                    "stopped after {limit} s of wall-clock time (the wall limit) at t = {:.4} s simulated, before a steady state",
                    sys.time() - t0
                )));
            }
        }
        Ok(())
    };
    while sys.time() < t0 + rule.min_time_s - 0.5 * sys.step_size() {
        sys.step()?;
        wall(sys)?;
        on_step(sys);
    }
    for m in meters.iter_mut() {
        m.restart(sys.time());
    }
    loop {
        sys.step()?;
        wall(sys)?;
        on_step(sys);
        for m in meters.iter_mut() {
            m.observe(sys);
        }
        let all_steady = meters.iter().all(KvMeter::is_steady);
        let have_all = meters.iter().all(|m| m.window().is_some());
        if (all_steady || sys.time() - t0 >= rule.max_time_s) && have_all {
            let simulated = sys.time() - t0;
            return Ok(meters
                .iter()
                .map(|m| m.result(simulated).expect("a window"))
                .collect());
        }
    }
}
