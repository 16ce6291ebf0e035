//! The dynamic factor Kv from a co-simulation run.
//!
//! Kv = maximum mesh force / static mesh force (T1/rb1) over a steady-state window of whole
//! pinion revolutions (the multibody-gearbox seed takes the maximum over one input-shaft
//! revolution; a window of several revolutions also covers the runout and pitch-error orders).
//! The FMU's per-step `mesh_force_max`/`mesh_force_min` give the peaks between communication
//! points. A window is a whole number of hunting-tooth periods (see [`window_revolutions`]).
//! Steady state is detected: consecutive windows must agree in peak and mean force
//! (relative to the static force) and in pinion speed to within the case's tolerance.

use serde::Serialize;

use crate::case::{LoadedCase, Nominal, Resolved, Simulation};
use crate::master::{Cosim, Sample};
use crate::Error;

/// Statistics of one window of whole revolutions.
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

/// Accumulates samples into a [`Window`].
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
    fn add(&mut self, s: &Sample) {
        self.n += 1;
        self.max = self.max.max(s.force_max);
        self.min = self.min.min(s.force_min);
        self.force_sum += s.force_mean;
        self.dte_max = self.dte_max.max(s.dte_max);
        self.dte_min = self.dte_min.min(s.dte_min);
        self.out += s.separated_s + s.back_contact_s;
        self.back += s.back_contact_s;
        self.w_sum += s.w1;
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

/// The Kv of one operating point.
#[derive(Debug, Clone, Serialize)]
pub struct KvResult {
    pub kv: f64,
    pub speed_rpm: f64,
    pub static_force_n: f64,
    pub max_force_n: f64,
    pub min_force_n: f64,
    pub mean_force_n: f64,
    pub contact_loss_fraction: f64,
    pub back_contact_fraction: f64,
    /// Half the peak-to-peak dynamic transmission error, m.
    pub dte_amplitude_m: f64,
    pub mesh_frequency_hz: f64,
    pub natural_frequency_hz: f64,
    pub speed_ratio_n: f64,
    /// Whether consecutive windows agreed within the tolerance.
    pub steady: bool,
    /// Time at which the reported window starts, s.
    pub window_start_s: f64,
    /// s
    pub window_s: f64,
    /// Simulated time, s.
    pub simulated_s: f64,
}

impl KvResult {
    fn from_window(w: &Window, n: &Nominal, steady: bool, simulated: f64) -> Self {
        let f0 = n.static_force_n;
        KvResult {
            kv: w.max_force_n / f0,
            speed_rpm: n.speed_rpm,
            static_force_n: f0,
            max_force_n: w.max_force_n,
            min_force_n: w.min_force_n,
            mean_force_n: w.mean_force_n,
            contact_loss_fraction: w.contact_loss_fraction,
            back_contact_fraction: w.back_contact_fraction,
            dte_amplitude_m: 0.5 * (w.dte_max_m - w.dte_min_m),
            mesh_frequency_hz: n.mesh_frequency_hz,
            natural_frequency_hz: n.natural_frequency_hz,
            speed_ratio_n: n.speed_ratio_n,
            steady,
            window_start_s: w.start_s,
            window_s: w.end_s - w.start_s,
            simulated_s: simulated,
        }
    }
}

/// Two windows agree: peak and mean within `tol` of the static force, speed within `tol`.
fn agree(a: &Window, b: &Window, f0: f64, tol: f64) -> bool {
    let f0 = f0.abs();
    (a.max_force_n - b.max_force_n).abs() <= tol * f0
        && (a.min_force_n - b.min_force_n).abs() <= tol * f0
        && (a.mean_force_n - b.mean_force_n).abs() <= tol * f0
        && (a.mean_w1_rad_s - b.mean_w1_rad_s).abs() <= tol * a.mean_w1_rad_s.abs().max(1e-9)
}

/// The pinion revolutions after which the same pinion tooth meets the same gear tooth again
/// (the hunting-tooth period), z2/gcd(z1, z2): only then do both gears' runouts and every
/// pitch deviation repeat.
pub fn hunting_revolutions(z1: u32, z2: u32) -> u32 {
    let gcd = |mut a: u32, mut b: u32| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    z2 / gcd(z1, z2).max(1)
}

/// The window length actually used: at least `requested` pinion revolutions, rounded up to a
/// whole number of hunting-tooth periods, so that consecutive windows of a periodic response
/// see the same excitation.
pub fn window_revolutions(requested: u32, z1: u32, z2: u32) -> u32 {
    let period = hunting_revolutions(z1, z2).max(1);
    requested.div_ceil(period).max(1) * period
}

/// Runs `cosim` until steady at the operating point `nominal` (or until `max_time_s` after
/// its current time) and returns the Kv of the last window. `on_window` sees each window.
pub fn measure(
    cosim: &mut Cosim,
    sim: &Simulation,
    nominal: &Nominal,
    mut on_window: impl FnMut(&Window),
) -> Result<KvResult, Error> {
    let t0 = cosim.t;
    let revolution = 2.0 * std::f64::consts::PI / nominal.w1_rad_s;
    let revolutions = window_revolutions(sim.window_revolutions, nominal.z1, nominal.z2);
    let steps = ((f64::from(revolutions) * revolution) / cosim.h)
        .round()
        .max(1.0) as usize;
    while cosim.t < t0 + sim.min_time_s {
        cosim.step()?;
    }
    let mut previous: Option<Window> = None;
    loop {
        let mut acc = Acc::new(cosim.t);
        for _ in 0..steps {
            acc.add(&cosim.step()?);
        }
        let w = acc.finish(cosim.t);
        on_window(&w);
        let speed_ok =
            (w.mean_w1_rad_s - nominal.w1_rad_s).abs() <= sim.steady_tolerance * nominal.w1_rad_s;
        let steady = speed_ok
            && previous
                .is_some_and(|p| agree(&p, &w, nominal.static_force_n, sim.steady_tolerance));
        if steady || cosim.t - t0 >= sim.max_time_s {
            return Ok(KvResult::from_window(&w, nominal, steady, cosim.t - t0));
        }
        previous = Some(w);
    }
}

/// Kv of `case` at `rpm` with `fmu`.
pub fn kv_at(
    fmu: &fmi2_import::Fmu,
    case: &LoadedCase,
    rpm: f64,
) -> Result<(KvResult, Resolved), Error> {
    let resolved = case.resolve_at(rpm)?;
    let sim = &case.case.simulation;
    let mut cosim = Cosim::new(fmu, &resolved, sim.communication_step_s, "gearkv")?;
    let result = measure(&mut cosim, sim, &resolved.nominal, |_| {})?;
    cosim.finish()?;
    Ok((result, resolved))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn windows_cover_whole_hunting_tooth_periods() {
        assert_eq!(hunting_revolutions(20, 26), 13);
        assert_eq!(window_revolutions(20, 20, 26), 26);
        assert_eq!(window_revolutions(2, 30, 70), 7);
        assert_eq!(window_revolutions(1, 17, 17), 1);
    }
}
