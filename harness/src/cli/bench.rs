//! `gearkv bench`: wall-clock cost of the main jobs on the built-in rated case.

use std::time::Instant;

use clap::Args;
use indicatif::ProgressBar;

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
    let mut simulated = 0.0;
    let mut kv = 0.0;
    for _ in 0..a.repeat {
        let start = Instant::now();
        let (r, _) = kv_at(&fmu, &case, rpm)?;
        times.push(start.elapsed().as_secs_f64());
        simulated = r.simulated_s;
        kv = r.kv;
    }
    times.sort_by(f64::total_cmp);
    let (best, median) = (times[0], times[times.len() / 2]);
    let speeds = sweep::speeds(a.from, a.to, a.points)?;
    let start = Instant::now();
    let results = sweep::parallel(&fmu, &case, &speeds, &ProgressBar::hidden())?;
    let sweep_s = start.elapsed().as_secs_f64();
    let sweep_simulated: f64 = results.iter().map(|r| r.simulated_s).sum();
    let threads = rayon::current_num_threads();
    let figures = serde_json::json!({
        "kv_point_best_s": best,
        "kv_point_median_s": median,
        "kv_point_simulated_s": simulated,
        "kv": kv,
        "wall_s_per_simulated_s": best / simulated,
        "sweep_points": a.points,
        "sweep_wall_s": sweep_s,
        "sweep_simulated_s": sweep_simulated,
        "sweep_cpu_s_per_simulated_s": sweep_s * threads as f64 / sweep_simulated,
        "threads": threads,
    });
    if a.json {
        super::print_json(&case.case.case.name, figures);
    } else {
        println!("one Kv point at {rpm} r/min      {best:.3} s best, {median:.3} s median of {} ({simulated:.4} s simulated, Kv {kv:.4})", a.repeat);
        println!(
            "cost per simulated second       {:.2} s wall (single thread, FMU load included)",
            best / simulated
        );
        println!("{}-point sweep {}-{} r/min  {sweep_s:.2} s wall on {threads} threads ({sweep_simulated:.2} s simulated, {:.2} s CPU per simulated s)", a.points, a.from, a.to, sweep_s * threads as f64 / sweep_simulated);
    }
    Ok(())
}
