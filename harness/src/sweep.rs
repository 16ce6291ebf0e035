//! Kv against pinion speed.
//!
//! Independent points run in parallel on all cores, each started at its speed. A directed
//! sweep carries one run's state from each speed to the next (a STEP ramp of the drive's speed
//! between points), so that the jumps of a nonlinear response with contact loss show
//! (Kahraman & Singh).

use indicatif::ProgressBar;
use rayon::prelude::*;

use crate::analysis::kv_meter::{run_to_steady, KvMeter};
use crate::case::{DriveKind, LoadedCase};
use cosim_engine::elements::{PiMotor, SpeedSource};

use crate::case_run::{case_plan, start};
use crate::kv::{kv_at_mesh, steady_rule, KvResult};
use crate::Error;

/// The speeds of a sweep, r/min, ascending.
/// A speed range by default (the report's sweep and Campbell diagram, `gearkv stability`), as
/// fractions of the case's operating speed: a tenth of it up to 30 % above, where the sub- and
/// supercritical ranges of a high-speed pair and the margin above its rated point lie.
pub const DEFAULT_RANGE_FRACTION: (f64, f64) = (0.1, 1.3);

pub fn speeds(from: f64, to: f64, points: usize) -> Result<Vec<f64>, Error> {
    if !(from.is_finite() && to.is_finite() && from > 0.0 && to >= from) {
        return Err(Error::Usage(format!(
            "--from {from} --to {to}: speeds must be > 0 r/min with from <= to"
        )));
    }
    if points == 0 || (points == 1 && to > from) {
        return Err(Error::Usage(format!(
            "--points {points}: need at least 2 points for a range (1 when from = to)"
        )));
    }
    Ok((0..points)
        .map(|i| {
            if points == 1 {
                from
            } else {
                from + (to - from) * i as f64 / (points - 1) as f64
            }
        })
        .collect())
}

/// Independent points in parallel; `bar` advances as points finish.
pub fn parallel(
    fmu: &fmi_import::Fmu,
    case: &LoadedCase,
    speeds: &[f64],
    bar: &ProgressBar,
) -> Result<Vec<KvResult>, Error> {
    parallel_mesh(fmu, case, speeds, 0, bar)
}

/// [`parallel`] for the metered mesh `mesh` (0-based, in power-flow order) of a train; each
/// point's `speed_rpm` is the input (stage-1 pinion) speed swept.
pub fn parallel_mesh(
    fmu: &fmi_import::Fmu,
    case: &LoadedCase,
    speeds: &[f64],
    mesh: usize,
    bar: &ProgressBar,
) -> Result<Vec<KvResult>, Error> {
    let case = &case.with_frozen_stiffness()?;
    let results: Vec<Result<KvResult, Error>> = speeds
        .par_iter()
        .map(|rpm| {
            let r = kv_at_mesh(fmu, case, *rpm, mesh).map(|r| KvResult {
                speed_rpm: *rpm,
                ..r
            });
            bar.inc(1);
            r
        })
        .collect();
    results
        .into_iter()
        .zip(speeds)
        .map(|(r, rpm)| r.map_err(|e| Error::Usage(format!("at {rpm} r/min: {e}"))))
        .collect()
}

/// One run carried from speed to speed in the given order, ramping the drive over
/// `ramp_revolutions` pinion revolutions between points.
pub fn directed(
    fmu: &fmi_import::Fmu,
    case: &LoadedCase,
    speeds: &[f64],
    ramp_revolutions: f64,
    bar: &ProgressBar,
) -> Result<Vec<KvResult>, Error> {
    if case.case.drivetrain.drive == DriveKind::ConstantTorque {
        return Err(case
            .error("drivetrain.drive", "a directed sweep changes the speed through the drive: use speed_source or pi_motor, not constant_torque")
            .into());
    }
    if !(ramp_revolutions.is_finite() && ramp_revolutions > 0.0) {
        return Err(Error::Usage(format!(
            "--ramp-revolutions {ramp_revolutions}: must be > 0"
        )));
    }
    let sim = &case.case.simulation;
    let (plan, train) = case_plan(fmu, case, speeds[0])?;
    let first = &train.stages[0];
    let mut sys = start(fmu, plan.clone())?;
    let motor = match plan.components.first() {
        Some(c) if c.name == "motor" => c.name.clone(),
        _ => {
            return Err(Error::Coupling(
                "a directed sweep needs a motor component".into(),
            ))
        }
    };
    let mut out = Vec::with_capacity(speeds.len());
    for (i, rpm) in speeds.iter().enumerate() {
        let nominal = first.nominal.at_speed(*rpm);
        let mut rule = steady_rule(sim, &plan)?;
        if i > 0 {
            let ramp_s = ramp_revolutions * 2.0 * std::f64::consts::PI / nominal.w1_rad_s;
            let m = sys
                .component_mut(&motor)
                .expect("the plan's motor")
                .as_any_mut();
            if let Some(s) = m.downcast_mut::<SpeedSource>() {
                s.retarget(nominal.w1_rad_s, ramp_s);
            } else if let Some(p) = m.downcast_mut::<PiMotor>() {
                p.retarget(nominal.w1_rad_s, ramp_s);
            }
            rule.min_time_s += ramp_s;
            rule.max_time_s += ramp_s;
            // The ramp excites the slow modes again: they settle after it.
            rule.settle_s += ramp_s;
        }
        let mut mesh = plan.meshes[0].clone();
        mesh.w1_rad_s = nominal.w1_rad_s;
        mesh.mesh_frequency_hz = nominal.mesh_frequency_hz;
        let mut meters = [KvMeter::new(&mut sys, &mesh, &rule)?];
        let r = run_to_steady(&mut sys, &mut meters, &rule, |_| {})
            .map_err(|e| Error::Usage(format!("at {rpm} r/min: {e}")))?;
        out.extend(r);
        bar.inc(1);
    }
    sys.finish()?;
    Ok(out)
}

/// The branch of periodic orbits of `case` from `from_rpm` up to `to_rpm` by continuation
/// over speed (`crate::analysis::continuation`): stable and unstable parts and the folds between
/// them, at most `max_points` points.
pub fn continuation(
    fmu: &fmi_import::Fmu,
    case: &crate::case::LoadedCase,
    from_rpm: f64,
    to_rpm: f64,
    max_points: usize,
) -> Result<crate::analysis::continuation::Branch, Error> {
    let sim = &case.case.simulation;
    let (first, _) = crate::case_run::case_plan(fmu, case, from_rpm)?;
    let rule = crate::kv::steady_rule(sim, &first)?;
    let plan_at = |rpm: f64| {
        crate::case_run::case_plan(fmu, case, rpm)
            .map(|p| p.0)
            .map_err(|e| {
                Error::from(cosim_engine::Error::Plan(vec![format!(
                    "the plan at {rpm:.2} r/min: {e}"
                )]))
            })
    };
    let settings = crate::analysis::shooting::Settings {
        warmup_s: sim.min_time_s,
        budget_s: sim.max_time_s,
        ..Default::default()
    };
    let range = crate::analysis::continuation::Range {
        from_rpm,
        to_rpm,
        max_points,
        max_step_fraction: CONTINUATION_MAX_STEP,
    };
    crate::analysis::continuation::over_speed(
        &plan_at,
        std::slice::from_ref(fmu),
        settings,
        &rule,
        &range,
    )
}

/// The largest step of a continuation along the speed axis, as a fraction of the first speed:
/// 0.5 %, fine enough that a Kv peak is drawn by several points.
pub const CONTINUATION_MAX_STEP: f64 = 0.005;
