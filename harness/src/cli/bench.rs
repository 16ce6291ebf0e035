//! `gearkv bench`: wall-clock and CPU cost of the main jobs on a case (the built-in rated one
//! by default) as given and, when it is on the pair law, on the lumped law too; the Kv point
//! both time-marched and by shooting, in the same run.

use std::time::Instant;

use clap::Args;

use super::CaseArgs;
use crate::case::{self, LoadedCase, MeshLaw};
use crate::kv::kv_at;
use crate::sweep;
use crate::Error;

#[derive(Args)]
pub struct BenchArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Repetitions of the single Kv point (the fastest is reported, and the median).
    #[arg(long, default_value_t = 5)]
    pub repeat: usize,
    /// Points of the timed sweep.
    #[arg(long, default_value_t = 200)]
    pub points: usize,
    /// Sweep range, r/min.
    #[arg(long, default_value_t = 6000.0, allow_negative_numbers = true)]
    pub from: f64,
    #[arg(long, default_value_t = 70000.0, allow_negative_numbers = true)]
    pub to: f64,
    /// Print the figures as JSON.
    #[arg(long)]
    pub json: bool,
}

/// CPU time of this process so far (all threads, user + system), s.
#[cfg(unix)]
fn cpu_seconds() -> f64 {
    // SAFETY: getrusage writes into the zeroed struct it is given and reads nothing else.
    let usage = unsafe {
        let mut u: libc::rusage = std::mem::zeroed();
        libc::getrusage(libc::RUSAGE_SELF, &mut u);
        u
    };
    let s = |t: libc::timeval| t.tv_sec as f64 + t.tv_usec as f64 * 1e-6;
    s(usage.ru_utime) + s(usage.ru_stime)
}

#[cfg(not(unix))]
fn cpu_seconds() -> f64 {
    f64::NAN
}

/// The mesh law of a loaded case, as the case file spells it.
fn law_name(case: &LoadedCase) -> &'static str {
    case.case.mesh.law.name()
}

pub fn run(a: BenchArgs) -> Result<(), Error> {
    if a.repeat == 0 {
        return Err(Error::Usage(
            "--repeat 0: need at least one repetition".into(),
        ));
    }
    let given = a.case.load()?;
    let fmu = a.case.fmu()?;
    // The case as given, then (unless it already is) the same case on the lumped law: the
    // law the SciPy reference implements, and the one whose step the targets name.
    let mut cases = vec![(
        format!("the case as given (mesh.law = {})", law_name(&given)),
        given,
    )];
    if cases[0].1.case.mesh.law != MeshLaw::Lumped {
        let mut set = a.case.set.clone();
        set.push(LUMPED_OVERRIDE.into());
        let lumped = case::load(a.case.case.as_deref(), &set)?;
        cases.push((
            format!("the same case with --set {LUMPED_OVERRIDE}"),
            lumped,
        ));
    }
    let name = cases[0].1.case.case.name.clone();
    let mut laws = Vec::with_capacity(cases.len());
    for (label, case) in &cases {
        if !a.json {
            eprintln!("gearkv bench: {label}");
        }
        let f = measure(&a, &fmu, case)?;
        if !a.json {
            println!("{label}:");
            print_text(&a, case.case.operating.pinion_speed_rpm, &f);
        }
        let mut row = serde_json::json!({ "law": law_name(case), "label": label });
        let fields = serde_json::to_value(&f).expect("serializable");
        row.as_object_mut()
            .expect("an object")
            .extend(fields.as_object().expect("an object").clone());
        laws.push(row);
    }
    if a.json {
        super::print_json(&name, serde_json::json!({ "laws": laws }));
    }
    Ok(())
}

/// The `--set` that puts a case on the lumped law.
pub const LUMPED_OVERRIDE: &str = "mesh.law=lumped";

/// The figures of one case (one mesh law). Times in s; "simulated" is simulated time, s.
#[derive(serde::Serialize)]
struct Figures {
    kv_point_best_s: f64,
    kv_point_median_s: f64,
    kv_point_simulated_s: f64,
    /// The fastest repetition's CPU time (all threads, start-up included), s.
    kv_point_cpu_best_s: f64,
    kv: f64,
    /// The same point by shooting (`gearkv kv --steady shooting`), timed the same way.
    shooting_kv_point_cpu_best_s: f64,
    shooting_kv_point_median_s: f64,
    shooting_simulated_s: f64,
    shooting_kv: f64,
    wall_s_per_simulated_s: f64,
    cpu_s_per_simulated_s: f64,
    sweep_points: usize,
    sweep_wall_s: f64,
    sweep_simulated_s: f64,
    sweep_cpu_s: f64,
    sweep_cpu_s_per_simulated_s: f64,
    threads: usize,
}

/// Times `a.repeat` Kv points at the case's speed and one sweep of `a.points` speeds.
fn measure(a: &BenchArgs, fmu: &fmi_import::Fmu, case: &LoadedCase) -> Result<Figures, Error> {
    let rpm = case.case.operating.pinion_speed_rpm;
    let mut times = Vec::with_capacity(a.repeat);
    let mut cpu = Vec::with_capacity(a.repeat);
    let mut simulated = 0.0;
    let mut kv = 0.0;
    let bar = super::progress(a.repeat as u64, "rated Kv points timed", a.json);
    for _ in 0..a.repeat {
        let (start, cpu0) = (Instant::now(), cpu_seconds());
        let (r, _) = kv_at(fmu, case, rpm)?;
        times.push(start.elapsed().as_secs_f64());
        cpu.push(cpu_seconds() - cpu0);
        simulated = r.simulated_s;
        kv = r.kv;
        bar.inc(1);
    }
    bar.finish_and_clear();
    cpu.sort_by(f64::total_cmp);
    let cpu_best = cpu[0];
    times.sort_by(f64::total_cmp);
    let (best, median) = (times[0], times[times.len() / 2]);
    // The same point by shooting, in the same run.
    let (mut s_times, mut s_cpu) = (Vec::with_capacity(a.repeat), Vec::with_capacity(a.repeat));
    let (mut s_simulated, mut s_kv) = (0.0, 0.0);
    let bar = super::progress(a.repeat as u64, "rated Kv points by shooting timed", a.json);
    for _ in 0..a.repeat {
        let (start, cpu0) = (Instant::now(), cpu_seconds());
        let (orbit, _) = crate::kv::kv_shooting(fmu, case, rpm, 1)?;
        s_times.push(start.elapsed().as_secs_f64());
        s_cpu.push(cpu_seconds() - cpu0);
        s_simulated = orbit.simulated_s;
        s_kv = orbit.kv[0].kv;
        bar.inc(1);
    }
    bar.finish_and_clear();
    s_cpu.sort_by(f64::total_cmp);
    s_times.sort_by(f64::total_cmp);
    let speeds = sweep::speeds(a.from, a.to, a.points)?;
    let bar = super::progress(speeds.len() as u64, "sweep speeds", a.json);
    let (start, cpu0) = (Instant::now(), cpu_seconds());
    let results = sweep::parallel(fmu, case, &speeds, &bar)?;
    let sweep_s = start.elapsed().as_secs_f64();
    let sweep_cpu_s = cpu_seconds() - cpu0;
    bar.finish_and_clear();
    let sweep_simulated: f64 = results.iter().map(|r| r.simulated_s).sum();
    Ok(Figures {
        kv_point_best_s: best,
        kv_point_median_s: median,
        kv_point_simulated_s: simulated,
        kv_point_cpu_best_s: cpu_best,
        kv,
        shooting_kv_point_cpu_best_s: s_cpu[0],
        shooting_kv_point_median_s: s_times[s_times.len() / 2],
        shooting_simulated_s: s_simulated,
        shooting_kv: s_kv,
        wall_s_per_simulated_s: best / simulated,
        cpu_s_per_simulated_s: cpu_best / simulated,
        sweep_points: a.points,
        sweep_wall_s: sweep_s,
        sweep_simulated_s: sweep_simulated,
        sweep_cpu_s,
        sweep_cpu_s_per_simulated_s: sweep_cpu_s / sweep_simulated,
        threads: rayon::current_num_threads(),
    })
}

fn print_text(a: &BenchArgs, rpm: f64, f: &Figures) {
    println!(
        "  one Kv point at {rpm} r/min      {:.3} s best, {:.3} s median of {} wall; {:.3} s CPU best ({:.4} s simulated, Kv {:.4})",
        f.kv_point_best_s, f.kv_point_median_s, a.repeat, f.kv_point_cpu_best_s, f.kv_point_simulated_s, f.kv
    );
    println!(
        "  the same point by shooting      {:.3} s CPU best, {:.3} s median wall ({:.4} s simulated, Kv {:.4})",
        f.shooting_kv_point_cpu_best_s, f.shooting_kv_point_median_s, f.shooting_simulated_s, f.shooting_kv
    );
    println!(
        "  cost per simulated second       {:.3} s CPU, {:.3} s wall (single thread, FMU load included)",
        f.cpu_s_per_simulated_s, f.wall_s_per_simulated_s
    );
    println!(
        "  {}-point sweep {}-{} r/min  {:.2} s wall on {} threads ({:.2} s simulated, {:.3} s CPU per simulated s)",
        a.points, a.from, a.to, f.sweep_wall_s, f.threads, f.sweep_simulated_s, f.sweep_cpu_s_per_simulated_s
    );
}
