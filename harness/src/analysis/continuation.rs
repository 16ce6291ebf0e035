//! Continuation of the periodic orbit over speed: pseudo-arclength on the shooting map
//! ([`crate::analysis::shooting`]), with each point's stability and the folds where the branch turns.
//!
//! The unknowns are the orbit's state z and the speed λ (r/min), scaled by each unknown's
//! swing over the first orbit's period and by 1 % of the first speed. Along the branch the map
//! keeps its number of excitation periods and of communication steps per period, so that the
//! step follows the period (T/N) and the branch is one smooth curve. Per point: the predictor
//! x + ds·t along the unit tangent t; at the predicted point the matrix A = [∂R/∂z, ∂R/∂λ] of
//! R = P(z, λ) − z (one run of the map per unknown and one at a nudged speed); chord
//! corrector steps on [R; t·(x − x_pred)] = 0 with A bordered by t; the new tangent from the
//! same bordered matrix (A·t' = 0, t·t' = 1), which keeps the direction through a fold. A fold
//! is where the tangent's speed component changes sign between two points; its speed is where
//! that component, interpolated linearly in arclength, is zero (the branch a parabola there).
//! The multipliers at each point are those of ∂P/∂z at its predicted point: stable when all are
//! inside the unit circle. The step grows after quick corrections and halves after slow or
//! failed ones.
//!
//! A train without prescribed motion (a PI motor) is refused: its phase condition would take
//! one more row.

use nalgebra::{DMatrix, DVector};
use serde::Serialize;

use super::kv_meter::SteadyRule;
use super::shooting::{Fixed, Settings, Shooting};
use super::MeteredPlan;
use crate::Error;

/// How far and how finely a branch is followed.
#[derive(Debug, Clone, Copy)]
pub struct Range {
    /// r/min; the branch starts at `from_rpm` and ends when it leaves [from, to].
    pub from_rpm: f64,
    pub to_rpm: f64,
    /// Most points.
    pub max_points: usize,
    /// The largest step, as a fraction of the first speed where the branch runs along the
    /// speed axis (in the scaled unknowns: speed per 1 % and each state by its swing).
    pub max_step_fraction: f64,
}

/// One point of the branch.
#[derive(Debug, Clone, Serialize)]
pub struct Point {
    pub speed_rpm: f64,
    /// Kv per mesh, in the plan's order.
    pub kv: Vec<f64>,
    /// Largest |μ| of the orbit's multipliers.
    pub max_multiplier: f64,
    pub stable: bool,
    /// Arclength from the first point, in the scaled unknowns.
    pub arclength: f64,
    /// Corrector steps.
    pub iterations: usize,
    /// The communication step there (the period over the steps per period), s.
    pub step_s: f64,
}

/// Where the branch turns back in speed.
#[derive(Debug, Clone, Serialize)]
pub struct Fold {
    pub speed_rpm: f64,
    /// Kv of each mesh there (linear between the two points around it).
    pub kv: Vec<f64>,
    /// The points around it (indices into `Branch::points`).
    pub between: (usize, usize),
    /// The communication step there, s.
    pub step_s: f64,
}

/// A branch of periodic orbits over speed.
#[derive(Debug, Clone, Serialize)]
pub struct Branch {
    pub points: Vec<Point>,
    pub folds: Vec<Fold>,
    /// The meshes, in the order of each point's Kv.
    pub meshes: Vec<String>,
    /// Communication steps per period of the map, held along the branch.
    pub steps_per_period: usize,
    /// Simulated time over all runs of the map, s.
    pub simulated_s: f64,
}

/// Scale of the speed unknown: 1 % of the first speed.
const SPEED_SCALE: f64 = 0.01;
/// The forward difference in speed, as a fraction of it.
const SPEED_DIFFERENCE: f64 = 1e-6;
/// Most corrector steps per point.
const MAX_CORRECTIONS: usize = 8;
/// Converged when every residual is at most this fraction of its unknown's swing.
const TOLERANCE: f64 = 1e-7;
/// Longest accepted correction, as a fraction of the step.
const MAX_CORRECTION: f64 = 0.5;
/// The smallest step before the continuation gives up, scaled arclength.
const MIN_STEP: f64 = 1e-5;

/// Follows the periodic orbit of `plan_at(rpm)` (the plan at each speed) from
/// `range.from_rpm` upwards, through its folds, until it leaves the range.
pub fn over_speed(
    plan_at: &dyn Fn(f64) -> Result<MeteredPlan, Error>,
    fmus: &[fmi_import::Fmu],
    settings: Settings,
    rule: &SteadyRule,
    range: &Range,
) -> Result<Branch, Error> {
    let bad = Error::Shooting;
    let (first, start, meshes) = first_orbit(plan_at, fmus, settings, range)?;
    let fixed = first.period_steps();
    let mut simulated_s = first.simulated_s();
    let settings = Settings {
        fixed_period: Some(fixed),
        ..settings
    };
    let n = start.z.len();
    let scale = start.scale.clone();
    let lam_scale = SPEED_SCALE * range.from_rpm;
    // The speeds less their rigid rotation (proportional to the speed), so that the scaled
    // unknowns carry the response, not the speed itself.
    let per_rpm: Vec<f64> = first.nominal().iter().map(|w| w / range.from_rpm).collect();
    let mut runs = Runs {
        plan_at,
        fmus,
        settings,
        scale: &scale,
        per_rpm: &per_rpm,
        lam_scale,
        simulated_s: &mut simulated_s,
        at: None,
    };
    let to_x = |z: &[f64], lam: f64| -> DVector<f64> {
        DVector::from_fn(n + 1, |i, _| {
            if i < n {
                (z[i] - per_rpm[i] * lam) / scale[i]
            } else {
                lam / lam_scale
            }
        })
    };
    let from_x = |x: &DVector<f64>| -> (Vec<f64>, f64) {
        let lam = x[n] * lam_scale;
        (
            (0..n).map(|i| x[i] * scale[i] + per_rpm[i] * lam).collect(),
            lam,
        )
    };
    let mut x = to_x(&start.z, range.from_rpm);
    let (a, j) = runs.matrix(&start.z, range.from_rpm, &start.pz)?;
    let mut t = tangent(&a, &DVector::from_fn(n + 1, |i, _| f64::from(i == n)))?;
    let (max_multiplier, stable) = stability(j)?;
    let kv = runs.kv(&start.z, range.from_rpm, rule)?;
    let mut points = vec![Point {
        speed_rpm: range.from_rpm,
        kv,
        max_multiplier,
        stable,
        arclength: 0.0,
        iterations: start.iterations,
        step_s: first.plan().step_s,
    }];
    let mut folds = Vec::new();
    let max_step = range.max_step_fraction / SPEED_SCALE;
    let mut ds = 0.25 * max_step;
    while points.len() < range.max_points {
        let predicted = &x + &t * ds;
        let (zp, lp) = from_x(&predicted);
        if lp > range.to_rpm || lp < range.from_rpm * (1.0 - range.max_step_fraction) {
            break;
        }
        let Ok((pzp, _)) = runs.map(&zp, lp) else {
            ds *= 0.5;
            if ds < MIN_STEP {
                return Err(bad(format!("continuation: the map fails at {lp:.1} r/min")));
            }
            continue;
        };
        let (a, j) = runs.matrix(&zp, lp, &pzp)?;
        let mut bordered = DMatrix::zeros(n + 1, n + 1);
        bordered.view_mut((0, 0), (n, n + 1)).copy_from(&a);
        bordered.row_mut(n).copy_from(&t.transpose());
        let Corrected {
            iterations: converged,
            x: xk,
            bordered,
            j,
        } = correct(
            &mut runs,
            &from_x,
            &predicted,
            pzp,
            bordered,
            j,
            &t,
            &scale,
            ds * lam_scale,
        )?;
        // A correction longer than the step has left the branch (onto another across a
        // fold): take a shorter step.
        let converged = converged.filter(|_| (&xk - &predicted).norm() <= MAX_CORRECTION * ds);
        let Some(iterations) = converged else {
            ds *= 0.5;
            if ds < MIN_STEP {
                let (_, l) = from_x(&x);
                return Err(bad(format!(
                    "continuation: the corrector does not converge after {l:.1} r/min even with a step of {ds:.1e} (scaled)"
                )));
            }
            continue;
        };
        let t_new = tangent_bordered(&bordered, n)?;
        let (zk, lk) = from_x(&xk);
        let (max_multiplier, stable) = stability(j)?;
        let kv = runs.kv(&zk, lk, rule)?;
        let step = (&xk - &x).norm();
        let prev = points.last().expect("the first point");
        let arclength = prev.arclength + step;
        if t_new[n].signum() != t[n].signum() {
            let speed = (x[n] * lam_scale, lam_scale);
            folds.push(fold(prev, &kv, (t[n], t_new[n]), speed, step, points.len()));
        }
        points.push(Point {
            speed_rpm: lk,
            kv,
            max_multiplier,
            stable,
            arclength,
            iterations,
            step_s: points[0].step_s * range.from_rpm / lk,
        });
        x = xk;
        t = t_new;
        ds = next_step(ds, iterations, max_step);
    }
    let steps_per_period = fixed.1;
    Ok(Branch {
        points,
        folds,
        meshes,
        steps_per_period,
        simulated_s,
    })
}

/// The orbit at `range.from_rpm` where the branch starts: its shooting problem (a train with
/// prescribed motion), the fixed point, and the plan's metered meshes.
fn first_orbit<'a>(
    plan_at: &dyn Fn(f64) -> Result<MeteredPlan, Error>,
    fmus: &'a [fmi_import::Fmu],
    settings: Settings,
    range: &Range,
) -> Result<(Shooting<'a>, Fixed, Vec<String>), Error> {
    let bad = Error::Shooting;
    if !(range.from_rpm > 0.0 && range.to_rpm > range.from_rpm) {
        return Err(bad(format!(
            "continuation from {} to {} r/min: give 0 < from < to",
            range.from_rpm, range.to_rpm
        )));
    }
    let first_plan = plan_at(range.from_rpm)?;
    let meshes = first_plan
        .meshes
        .iter()
        .map(|m| m.component.clone())
        .collect();
    let mut first = Shooting::new(&first_plan, fmus, settings)?;
    if first.autonomous() {
        return Err(bad(
            "continuation needs a train with prescribed motion (a speed source); a PI-motor train is autonomous".into(),
        ));
    }
    let start = first.converge()?;
    Ok((first, start, meshes))
}

/// The fold between the branch's last point `prev` and the point `points_len` (Kv `kv`), where
/// the tangent's speed component goes from `t.0` to `t.1` over the step of arclength `step`
/// (scaled): that component, linear in arclength, is zero there. `speed` is the previous
/// point's speed (r/min) and the speed's scale (r/min per scaled unit).
fn fold(
    prev: &Point,
    kv: &[f64],
    t: (f64, f64),
    (speed_rpm, lam_scale): (f64, f64),
    step: f64,
    points_len: usize,
) -> Fold {
    let w = t.0 / (t.0 - t.1);
    let speed = speed_rpm + 0.5 * t.0 * w * step * lam_scale;
    let kv_fold = prev
        .kv
        .iter()
        .zip(kv)
        .map(|(a, b)| a + w * (b - a))
        .collect();
    Fold {
        speed_rpm: speed,
        // The step is inversely proportional to the speed (a fixed number per period).
        step_s: prev.step_s * prev.speed_rpm / speed,
        kv: kv_fold,
        between: (points_len - 1, points_len),
    }
}

/// The next step (scaled arclength) after a point corrected in `iterations` steps: longer
/// after quick corrections (up to `max_step`), half after slow ones.
fn next_step(ds: f64, iterations: usize, max_step: f64) -> f64 {
    if iterations <= 2 {
        (ds * 1.5).min(max_step)
    } else if iterations >= 5 {
        ds * 0.5
    } else {
        ds
    }
}

/// The corrector from `predicted` (P of it `pz`): chord steps with the bordered matrix of the
/// predicted point, rebuilt once at the current point when they stall (a contact event
/// appearing on the way changes the map's derivative); gives up when a step leaves the
/// neighbourhood (`reach_rpm` in speed) or the map fails there. Returns the steps taken if it
/// converged, the point, and the bordered matrix and ∂P/∂z it used last.
#[allow(clippy::too_many_arguments)]
fn correct(
    runs: &mut Runs<'_>,
    from_x: Unscale<'_>,
    predicted: &DVector<f64>,
    mut pz: Vec<f64>,
    mut bordered: DMatrix<f64>,
    mut j: DMatrix<f64>,
    t: &DVector<f64>,
    scale: &[f64],
    reach_rpm: f64,
) -> Result<Corrected, Error> {
    let n = scale.len();
    let mut xk = predicted.clone();
    let mut lu = bordered.clone().lu();
    let mut rebuilt = false;
    let mut last = f64::INFINITY;
    for k in 0..=2 * MAX_CORRECTIONS {
        let (zk, lk) = from_x(&xk);
        let r = DVector::from_fn(n + 1, |i, _| {
            if i < n {
                (pz[i] - zk[i]) / scale[i]
            } else {
                t.dot(&(&xk - predicted))
            }
        });
        let err = r.rows(0, n).amax();
        if err <= TOLERANCE {
            return Ok(Corrected {
                iterations: Some(k),
                x: xk,
                bordered,
                j,
            });
        }
        if k >= MAX_CORRECTIONS && rebuilt || k == 2 * MAX_CORRECTIONS {
            break;
        }
        if (err > 0.5 * last || k == MAX_CORRECTIONS) && !rebuilt {
            // Rebuild at the current point.
            let (a, j2) = runs.matrix(&zk, lk, &pz)?;
            bordered.view_mut((0, 0), (n, n + 1)).copy_from(&a);
            lu = bordered.clone().lu();
            j = j2;
            rebuilt = true;
        }
        last = err;
        let Some(dx) = lu.solve(&(-r)) else { break };
        xk += dx;
        let (zk, lk) = from_x(&xk);
        let (_, l0) = from_x(predicted);
        if (lk - l0).abs() > 4.0 * reach_rpm.max(1e-9) {
            break;
        }
        match runs.map(&zk, lk) {
            Ok((p, _)) => pz = p,
            Err(_) => break,
        }
    }
    Ok(Corrected {
        iterations: None,
        x: xk,
        bordered,
        j,
    })
}

/// The scaled unknowns back to (state, speed r/min).
type Unscale<'a> = &'a dyn Fn(&DVector<f64>) -> (Vec<f64>, f64);

/// What the corrector ends with.
struct Corrected {
    /// The steps taken, if it converged.
    iterations: Option<usize>,
    x: DVector<f64>,
    /// The bordered matrix and ∂P/∂z it used last.
    bordered: DMatrix<f64>,
    j: DMatrix<f64>,
}

/// The unit tangent: A·t = 0 with t·`guide` = 1.
fn tangent(a: &DMatrix<f64>, guide: &DVector<f64>) -> Result<DVector<f64>, Error> {
    let n = a.nrows();
    let mut b = DMatrix::zeros(n + 1, n + 1);
    b.view_mut((0, 0), (n, n + 1)).copy_from(a);
    b.row_mut(n).copy_from(&guide.transpose());
    tangent_bordered(&b, n)
}

/// The unit tangent from the bordered matrix [A; guide].
fn tangent_bordered(b: &DMatrix<f64>, n: usize) -> Result<DVector<f64>, Error> {
    let rhs = DVector::from_fn(n + 1, |i, _| f64::from(i == n));
    let t = b.clone().lu().solve(&rhs).ok_or_else(|| {
        Error::Shooting(
            "continuation: the tangent's bordered matrix is singular (a branch point)".into(),
        )
    })?;
    Ok(t.normalize())
}

/// The runs of the map at any speed, in the scaled unknowns.
struct Runs<'a> {
    plan_at: &'a dyn Fn(f64) -> Result<MeteredPlan, Error>,
    fmus: &'a [fmi_import::Fmu],
    settings: Settings,
    scale: &'a [f64],
    /// Each unknown's rigid-rotation part per r/min.
    per_rpm: &'a [f64],
    lam_scale: f64,
    simulated_s: &'a mut f64,
    /// The problem at the speed last run (the map, the matrix and the Kv of a point run at
    /// one speed: its plan is resolved once).
    at: Option<(f64, Shooting<'a>)>,
}

impl<'a> Runs<'a> {
    /// `f` on the problem at `rpm`, its simulated time counted.
    fn with<T>(
        &mut self,
        rpm: f64,
        f: impl FnOnce(&mut Shooting<'a>, &[f64]) -> Result<T, Error>,
    ) -> Result<T, Error> {
        if self.at.as_ref().is_none_or(|(r, _)| *r != rpm) {
            let fmus: &'a [fmi_import::Fmu] = self.fmus;
            let s = Shooting::new(&(self.plan_at)(rpm)?, fmus, self.settings)?;
            self.at = Some((rpm, s));
        }
        let (_, s) = self.at.as_mut().expect("just set");
        let before = s.simulated_s();
        let r = f(s, self.scale);
        *self.simulated_s += s.simulated_s() - before;
        r
    }

    fn map(&mut self, z: &[f64], rpm: f64) -> Result<(Vec<f64>, Vec<f64>), Error> {
        self.with(rpm, |s, _| s.map(z, false))
    }

    /// A = [∂R/∂z, ∂R/∂λ] at (z, rpm) with P(z) = `pz` given, scaled; and ∂P/∂z.
    fn matrix(
        &mut self,
        z: &[f64],
        rpm: f64,
        pz: &[f64],
    ) -> Result<(DMatrix<f64>, DMatrix<f64>), Error> {
        let n = z.len();
        let j = self.with(rpm, |s, scale| s.jacobian(z, pz, scale))?;
        // The speed nudged with the scaled unknowns held: the speeds move with it.
        let d = SPEED_DIFFERENCE * rpm;
        let z2: Vec<f64> = (0..n).map(|i| z[i] + self.per_rpm[i] * d).collect();
        let (p2, _) = self.map(&z2, rpm + d)?;
        let mut a = DMatrix::zeros(n, n + 1);
        a.view_mut((0, 0), (n, n))
            .copy_from(&(&j - DMatrix::identity(n, n)));
        for i in 0..n {
            let dr = (p2[i] - z2[i]) - (pz[i] - z[i]);
            a[(i, n)] = dr / d * self.lam_scale / self.scale[i];
        }
        Ok((a, j))
    }

    fn kv(&mut self, z: &[f64], rpm: f64, rule: &SteadyRule) -> Result<Vec<f64>, Error> {
        let r = self.with(rpm, |s, _| s.kv_over_period(z, rule))?;
        Ok(r.iter().map(|r| r.kv).collect())
    }
}

/// The largest multiplier of ∂P/∂z `j` and whether the orbit is stable (the train has
/// prescribed motion: no neutral multiplier).
fn stability(j: DMatrix<f64>) -> Result<(f64, bool), Error> {
    let (_, largest, stable) = crate::analysis::shooting::stability(j, false)?;
    Ok((largest, stable))
}
