//! The dynamic factor Kv of a case: its plan run on the engine with a Kv meter per mesh until
//! steady (see `crate::analysis::kv_meter` for the definition and the windows).

pub use crate::analysis::kv_meter::{
    hunting_revolutions, window_revolutions, Flank, KvResult, Window,
};
use crate::analysis::kv_meter::{run_to_steady, settling, KvMeter, Settling, SteadyRule};
use crate::analysis::shooting::{Orbit, Settings, Shooting};
use crate::analysis::{MeteredPlan, MeteredSystem};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::case::{LoadedCase, Resolved, Simulation};
use crate::case_run::{case_plan, start};
use crate::Error;

/// The steady-state rule of a case's `[simulation]` for its plan `plan` (whose linearised
/// train sets the settling time, `crate::analysis::kv_meter::settling`).
pub fn steady_rule(sim: &Simulation, plan: &MeteredPlan) -> Result<SteadyRule, Error> {
    Ok(rule_with(sim, &settling(plan)?))
}

fn rule_with(sim: &Simulation, settle: &Settling) -> SteadyRule {
    SteadyRule {
        settle_s: settle.time_s,
        min_time_s: sim.min_time_s,
        max_time_s: sim.max_time_s,
        window_revolutions: sim.window_revolutions,
        tolerance: sim.steady_tolerance,
        max_wall_s: sim.max_wall_s,
    }
}

/// The simulated time after which a steady verdict is first possible: the end of the second
/// window after `min_time_s` whose start is at least `settle_s` (windows of `window_s` follow
/// each other from `min_time_s`), s.
pub fn first_verdict_s(min_time_s: f64, settle_s: f64, window_s: f64) -> f64 {
    let k = ((settle_s - min_time_s) / window_s).ceil().max(1.0);
    min_time_s + (k + 1.0) * window_s
}

/// Runs `sys` until every mesh of its plan is steady and returns the Kv of each mesh.
pub fn measure_all(sys: &mut MeteredSystem, rule: &SteadyRule) -> Result<Vec<KvResult>, Error> {
    measure_all_shown(sys, rule, &mut PointProgress::hidden())
}

/// [`measure_all`], telling `progress` the simulated time after every step.
pub fn measure_all_shown(
    sys: &mut MeteredSystem,
    rule: &SteadyRule,
    progress: &mut PointProgress,
) -> Result<Vec<KvResult>, Error> {
    let meshes = sys.meshes.clone();
    let mut meters = meshes
        .iter()
        .map(|m| KvMeter::new(sys, m, rule))
        .collect::<Result<Vec<_>, _>>()?;
    progress.start(rule.max_time_s);
    let r = run_to_steady(sys, &mut meters, rule, |s| progress.observe(s.time()));
    progress.finish();
    r
}

/// Progress of one Kv run: a bar of simulated time against `max_time_s` that appears only
/// once the run has taken longer than a delay (a quick point prints nothing), on a target
/// such as stderr (which indicatif leaves blank when it is not a terminal).
pub struct PointProgress {
    bar: ProgressBar,
    /// Attached to the bar once `delay` has passed; `None` once attached, or never to show.
    target: Option<ProgressDrawTarget>,
    delay: std::time::Duration,
    started: std::time::Instant,
    calls: u32,
}

impl PointProgress {
    /// No progress shown (sweeps, which show their own, and library callers).
    pub fn hidden() -> Self {
        PointProgress {
            bar: ProgressBar::hidden(),
            target: None,
            delay: std::time::Duration::ZERO,
            started: std::time::Instant::now(),
            calls: 0,
        }
    }

    /// Progress drawn on `target` once a run has taken longer than `delay`.
    pub fn after(delay: std::time::Duration, target: ProgressDrawTarget) -> Self {
        PointProgress {
            target: Some(target),
            delay,
            ..Self::hidden()
        }
    }

    fn start(&mut self, max_time_s: f64) {
        self.bar = ProgressBar::with_draw_target(
            Some((max_time_s * 1e3).ceil().max(1.0) as u64),
            ProgressDrawTarget::hidden(),
        );
        self.bar.set_style(
            ProgressStyle::with_template(
                "{spinner} Kv run [{elapsed_precise}] {bar:30} {pos}/{len} ms simulated (stops at a steady state, at most max_time_s)",
            )
            .expect("valid template"),
        );
        self.started = std::time::Instant::now();
    }

    fn observe(&mut self, t_s: f64) {
        self.calls = self.calls.wrapping_add(1);
        if !self.calls.is_multiple_of(32) {
            return;
        }
        if self.target.is_some() && self.started.elapsed() >= self.delay {
            self.bar
                .set_draw_target(self.target.take().expect("checked"));
        }
        self.bar.set_position((t_s * 1e3) as u64);
    }

    fn finish(&mut self) {
        self.bar.finish_and_clear();
    }
}

/// Most internal mesh steps one Kv run may take (about 8 minutes at 1 µs a step): a case whose
/// estimate exceeds it is refused up front instead of running for hours.
pub const MAX_INTERNAL_STEPS_PER_RUN: f64 = 5e8;

/// The internal steps a run of `plan` up to `sim.max_time_s` needs at most, estimated from each
/// mesh's frequencies and internal step fractions.
pub fn estimated_internal_steps(plan: &MeteredPlan, sim: &Simulation) -> f64 {
    let fraction = |c: &cosim_engine::ComponentPlan, key: &str, default: f64| match c.start.get(key)
    {
        Some(cosim_engine::Value::Real(x)) if *x > 0.0 => *x,
        _ => default,
    };
    plan.meshes
        .iter()
        .filter_map(|m| {
            let c = plan.component(&m.component)?;
            let per_s = (m.mesh_frequency_hz
                / fraction(c, "step_fraction_mesh", sim.step_fraction_mesh))
            .max(
                m.natural_frequency_hz
                    / fraction(c, "step_fraction_natural", sim.step_fraction_natural),
            );
            Some(per_s * sim.max_time_s)
        })
        .sum()
}

/// Refuses a run that cannot reach a verdict: one whose steady state cannot be detected
/// within `max_time_s` (two windows of whole hunting-tooth periods after `min_time_s`, the
/// reported one starting after the train's `settle` time), or whose
/// [`estimated_internal_steps`] exceed [`MAX_INTERNAL_STEPS_PER_RUN`].
pub fn check_budget(plan: &MeteredPlan, sim: &Simulation, settle: &Settling) -> Result<(), Error> {
    for m in &plan.meshes {
        let revs = window_revolutions(sim.window_revolutions, m.z1, m.z2);
        let window = f64::from(revs) * 2.0 * std::f64::consts::PI / m.w1_rad_s.abs();
        let need = first_verdict_s(sim.min_time_s, settle.time_s, window);
        if need > sim.max_time_s {
            let slow = match settle.slowest {
                Some(d) if settle.time_s > sim.min_time_s + window => format!(
                    ", the reported one starting after {} time constants of the slowest mode of the linearised train below the mesh frequency ({:.1} Hz, ζ {:.4}, time constant {:.3} s: {:.3} s)",
                    crate::analysis::kv_meter::SETTLING_TIME_CONSTANTS,
                    d.frequency_hz,
                    d.damping_ratio,
                    d.time_constant_s(),
                    settle.time_s
                ),
                _ => String::new(),
            };
            if !need.is_finite() {
                return Err(Error::Usage(format!(
                    "{}: no steady state can be detected{slow}: the mode is undamped; give it damping (mesh.damping_ratio, the shafts' damping_nm_s_per_rad)",
                    m.component
                )));
            }
            return Err(Error::Usage(format!(
                "{}: a steady state needs two windows of {revs} pinion revolutions ({window:.3} s each, whole hunting-tooth periods) after simulation.min_time_s = {} s{slow}, {need:.3} s in all, more than simulation.max_time_s = {} s: raise max_time_s (--set simulation.max_time_s={:.1}), or use gearkv run for a run-up",
                m.component,
                sim.min_time_s,
                sim.max_time_s,
                (need * 1.5).ceil()
            )));
        }
    }
    let steps = estimated_internal_steps(plan, sim);
    if steps > MAX_INTERNAL_STEPS_PER_RUN {
        let rpm = plan
            .meshes
            .first()
            .map_or(0.0, |m| m.w1_rad_s * 30.0 / std::f64::consts::PI);
        return Err(Error::Usage(format!(
            "at {rpm:.0} r/min a run up to simulation.max_time_s = {} s needs about {steps:.2e} internal steps, more than the {MAX_INTERNAL_STEPS_PER_RUN:.0e} one run may take: lower the speed or max_time_s",
            sim.max_time_s
        )));
    }
    Ok(())
}

/// Whether a Kv point of `case` at stage 1's pinion speed `rpm` passes [`check_budget`]
/// (can reach a verdict within the case's `max_time_s`), found without running it.
pub fn within_budget(case: &LoadedCase, rpm: f64) -> Result<bool, Error> {
    let (plan, _) = crate::plan::case_plan(case, rpm, crate::package::GEARMESH.identifier())?;
    let settle = settling(&plan)?;
    Ok(check_budget(&plan, &case.case.simulation, &settle).is_ok())
}

/// Kv of every mesh of `plan` with `fmu` as each mesh.
pub fn kv_of_plan(
    fmu: &fmi_import::Fmu,
    plan: MeteredPlan,
    sim: &Simulation,
    progress: &mut PointProgress,
) -> Result<Vec<KvResult>, Error> {
    let settle = settling(&plan)?;
    check_budget(&plan, sim, &settle)?;
    let mut sys = start(fmu, plan)?;
    let r = measure_all_shown(&mut sys, &rule_with(sim, &settle), progress)?;
    sys.finish()?;
    Ok(r)
}

/// Kv of every mesh of `case` (a pair or a train) at stage 1's pinion speed `rpm`, with the
/// plan that was run.
pub fn kv_case(
    fmu: &fmi_import::Fmu,
    case: &LoadedCase,
    rpm: f64,
    progress: &mut PointProgress,
) -> Result<(Vec<KvResult>, MeteredPlan), Error> {
    let (plan, _) = case_plan(fmu, case, rpm)?;
    let r = kv_of_plan(fmu, plan.clone(), &case.case.simulation, progress)?;
    Ok((r, plan))
}

/// How a Kv point finds its steady state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Steady {
    /// Time-march until consecutive windows agree (`[simulation]`'s rule).
    March,
    /// Newton on the period map: the periodic orbit itself (`crate::analysis::shooting`).
    Shooting,
}

/// The periodic orbit of `case` at stage 1's pinion speed `rpm` (its Kv per mesh in
/// `Orbit::kv`), with the plan it was computed on. The warm-up is the case's `min_time_s`.
pub fn kv_shooting(
    fmu: &fmi_import::Fmu,
    case: &LoadedCase,
    rpm: f64,
    subharmonic: u32,
) -> Result<(Orbit, MeteredPlan), Error> {
    let (plan, _) = case_plan(fmu, case, rpm)?;
    let sim = &case.case.simulation;
    let rule = rule_with(sim, &settling(&plan)?);
    let settings = Settings {
        warmup_s: sim.min_time_s,
        budget_s: sim.max_time_s,
        subharmonic,
        ..Settings::default()
    };
    let fmus = std::slice::from_ref(fmu);
    let shooting = Shooting::new(&plan, fmus, settings)?;
    let plan = shooting.plan().clone();
    Ok((shooting.solve(&rule)?, plan))
}

/// Kv of `case`'s first mesh at `rpm` with `fmu`, and stage 1 resolved.
pub fn kv_at(
    fmu: &fmi_import::Fmu,
    case: &LoadedCase,
    rpm: f64,
) -> Result<(KvResult, Resolved), Error> {
    let (r, train) = kv_of_mesh(fmu, case, rpm, 0)?;
    Ok((r, train.stages.into_iter().next().expect("stage 1")))
}

/// The Kv of metered mesh `mesh` (0-based, in power-flow order) of the case at input speed
/// `rpm`; errors naming the meshes there are when the case has fewer.
pub fn kv_at_mesh(
    fmu: &fmi_import::Fmu,
    case: &LoadedCase,
    rpm: f64,
    mesh: usize,
) -> Result<KvResult, Error> {
    kv_of_mesh(fmu, case, rpm, mesh).map(|(r, _)| r)
}

/// `--mesh K` (1-based) against a case of `meshes` meshes: an error naming both unless
/// 1 ≤ K ≤ meshes.
pub fn check_mesh(mesh: usize, meshes: usize) -> Result<(), Error> {
    if (1..=meshes).contains(&mesh) {
        return Ok(());
    }
    Err(Error::Usage(format!(
        "--mesh {mesh} is not allowed: the case has {meshes} mesh{} (1..={meshes})",
        if meshes == 1 { "" } else { "es" }
    )))
}

/// [`kv_at_mesh`] with the resolved train; the mesh number is checked before the run.
fn kv_of_mesh(
    fmu: &fmi_import::Fmu,
    case: &LoadedCase,
    rpm: f64,
    mesh: usize,
) -> Result<(KvResult, crate::case::Train), Error> {
    let (plan, train) = case_plan(fmu, case, rpm)?;
    check_mesh(mesh + 1, plan.meshes.len())?;
    let r = kv_of_plan(
        fmu,
        plan,
        &case.case.simulation,
        &mut PointProgress::hidden(),
    )?
    .swap_remove(mesh);
    Ok((r, train))
}

/// Pairs `gearkv kv` draws beside a drawn pair: about 0.4 CPU-s each on the rated case, so a
/// few seconds on two cores; its 5 % and 95 % points are interpolated between two pairs each
/// (`gearkv montecarlo` for more).
pub const DEFAULT_POPULATION: u64 = 40;

/// The seed's ADAMS Kv of aviation pair No.3 at its rated speed (shared seed 000 §3: "a
/// dynamic factor of approximately 1.22"): rigid ideal involutes.
pub const SEED_ADAMS_KV: f64 = 1.22;

/// The seed's own grade-5 formula for pair No.3, as its table gives it (shared seed 000 §5,
/// table of Kv against speed for No.3): (speed r/min, Kv).
pub const SEED_FORMULA_KV: (f64, f64) = (54_000.0, 1.5636);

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

    /// A point that takes longer than the delay shows its progress; one that does not, none.
    #[test]
    fn a_long_point_shows_its_progress() {
        let fmu = crate::package::open_gearmesh(None).unwrap();
        let case = crate::case::load(None, &[]).unwrap();
        let rpm = case.case.operating.pinion_speed_rpm;
        let term = indicatif::InMemoryTerm::new(4, 160);
        let mut shown = PointProgress::after(
            std::time::Duration::ZERO,
            ProgressDrawTarget::term_like(Box::new(term.clone())),
        );
        // The bar is drawn at most 20 times a second: hold the run until one draw is due.
        let (plan, _) = case_plan(&fmu, &case, rpm).unwrap();
        let rule = steady_rule(&case.case.simulation, &plan).unwrap();
        let mut sys = start(&fmu, plan).unwrap();
        shown.start(rule.max_time_s);
        for _ in 0..64 {
            sys.step().unwrap();
            shown.observe(sys.time());
        }
        std::thread::sleep(std::time::Duration::from_millis(120));
        for _ in 0..64 {
            sys.step().unwrap();
            shown.observe(sys.time());
        }
        let text = term.contents();
        assert!(text.contains("ms simulated"), "no progress drawn: {text:?}");
        assert!(shown.bar.position() > 0);

        let quiet_term = indicatif::InMemoryTerm::new(4, 160);
        let mut quiet = PointProgress::after(
            std::time::Duration::from_secs(3600),
            ProgressDrawTarget::term_like(Box::new(quiet_term.clone())),
        );
        let r = kv_case(&fmu, &case, rpm, &mut quiet).unwrap();
        assert!(r.0[0].kv > 1.0);
        assert_eq!(quiet_term.contents(), "", "a quick point drew progress");
    }
}
