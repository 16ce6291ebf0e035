//! `gearkv bench`: wall-clock cost of the main jobs on the built-in rated case.

use std::time::Instant;

use clap::Args;

use super::CaseArgs;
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

pub fn run(a: BenchArgs) -> Result<(), Error> {
    if a.repeat == 0 {
        return Err(Error::Usage(
            "--repeat 0: need at least one repetition".into(),
        ));
    }
    let case = a.case.load()?;
    let fmu = a.case.fmu()?;
    let rpm = case.case.operating.pinion_speed_rpm;
    let mut times = Vec::with_capacity(a.repeat);
    let mut cpu = Vec::with_capacity(a.repeat);
    let mut simulated = 0.0;
    let mut kv = 0.0;
    let bar = super::progress(a.repeat as u64, "rated Kv points timed", a.json);
    for _ in 0..a.repeat {
        let (start, cpu0) = (Instant::now(), cpu_seconds());
        let (r, _) = kv_at(&fmu, &case, rpm)?;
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
    let speeds = sweep::speeds(a.from, a.to, a.points)?;
    let bar = super::progress(speeds.len() as u64, "sweep speeds", a.json);
    let (start, cpu0) = (Instant::now(), cpu_seconds());
    let results = sweep::parallel(&fmu, &case, &speeds, &bar)?;
    let sweep_s = start.elapsed().as_secs_f64();
    let sweep_cpu_s = cpu_seconds() - cpu0;
    bar.finish_and_clear();
    let sweep_simulated: f64 = results.iter().map(|r| r.simulated_s).sum();
    let threads = rayon::current_num_threads();
    let figures = serde_json::json!({
        "kv_point_best_s": best,
        "kv_point_median_s": median,
        "kv_point_simulated_s": simulated,
        "kv_point_cpu_best_s": cpu_best,
        "kv": kv,
        "wall_s_per_simulated_s": best / simulated,
        "sweep_points": a.points,
        "sweep_wall_s": sweep_s,
        "sweep_simulated_s": sweep_simulated,
        "sweep_cpu_s": sweep_cpu_s,
        "sweep_cpu_s_per_simulated_s": sweep_cpu_s / sweep_simulated,
        "threads": threads,
    });
    if a.json {
        super::print_json(&case.case.case.name, figures);
    } else {
        println!("one Kv point at {rpm} r/min      {best:.3} s best, {median:.3} s median of {} wall; {cpu_best:.3} s CPU best ({simulated:.4} s simulated, Kv {kv:.4})", a.repeat);
        println!(
            "cost per simulated second       {:.2} s wall (single thread, FMU load included)",
            best / simulated
        );
        println!("{}-point sweep {}-{} r/min  {sweep_s:.2} s wall on {threads} threads ({sweep_simulated:.2} s simulated, {:.2} s CPU per simulated s)", a.points, a.from, a.to, sweep_cpu_s / sweep_simulated);
    }
    Ok(())
}
