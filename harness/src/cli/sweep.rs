//! `gearkv sweep`: Kv against pinion speed (see [`crate::sweep`]).

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use super::{check_output, CaseArgs};
use crate::kv::KvResult;
use crate::sweep;
use crate::table::{self, Cell, Table};
use crate::Error;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Direction {
    Up,
    Down,
}

/// What kind of sweep was run, as the JSON, the CSV notice and the plot title say it.
fn kind(direction: Option<Direction>) -> &'static str {
    match direction {
        None => "independent points (each started afresh)",
        Some(Direction::Up) => "up-sweep (state carried from point to point, speed rising)",
        Some(Direction::Down) => "down-sweep (state carried from point to point, speed falling)",
    }
}

#[derive(Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Stop after this much wall-clock time, s (as --set simulation.max_wall_s=SECONDS).
    #[arg(long, value_name = "SECONDS", allow_negative_numbers = true)]
    pub max_wall: Option<f64>,
    /// Lowest pinion speed, r/min.
    #[arg(long, allow_negative_numbers = true)]
    pub from: f64,
    /// Highest pinion speed, r/min.
    #[arg(long, allow_negative_numbers = true)]
    pub to: f64,
    /// Number of speeds, evenly spaced [default: 20]; with --continuation the most points of
    /// the branch [default: 400].
    #[arg(long)]
    pub points: Option<usize>,
    /// Carry the state from one speed to the next, sweeping up or down.
    #[arg(long, value_enum)]
    pub direction: Option<Direction>,
    /// Length of the speed ramp between points of a directed sweep, in pinion revolutions.
    #[arg(long, default_value_t = 50.0, allow_negative_numbers = true)]
    pub ramp_revolutions: f64,
    /// Write the results: Parquet for a `.parquet` file, else CSV (one row per speed).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Plot Kv against speed (SVG).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print the results as JSON.
    #[arg(long)]
    pub json: bool,
    /// The mesh of a gear train to report, 1 = stage 1 (speeds stay the input speed).
    #[arg(long, default_value_t = 1)]
    pub mesh: usize,
    /// A variant run on the same speeds: overrides as `--set` takes them, several joined by
    /// `;` (`--vs "simulation.lateral_dofs=false"`, `--vs "operating.pinion_torque_nm=80"`);
    /// repeatable, one variant each. All are plotted; the CSV carries `kv_vs1`, `steady_vs1`,
    /// … and the JSON `variants`.
    #[arg(long, value_name = "KEY=VALUE[;KEY=VALUE...]")]
    pub vs: Vec<String>,
    /// Follow the periodic orbit from --from up to --to by pseudo-arclength continuation
    /// (shooting): stable and unstable branches, and the folds where the response jumps;
    /// --points is then the most points of the branch [default 400].
    #[arg(long)]
    pub continuation: bool,
}

/// The sweep as a table (CSV or Parquet by `--out`'s extension): one row per speed, each
/// variant's Kv and steady flag as `kv_vs1`, `steady_vs1`, ….
fn sweep_table(results: &[KvResult], vs: &[Vec<KvResult>]) -> Table {
    let mut columns: Vec<String> = [
        "speed_rpm",
        "speed_ratio_n",
        "kv",
        "max_force_n",
        "min_force_n",
        "mean_force_n",
        "static_force_n",
        "contact_loss_fraction",
        "back_contact_fraction",
        "dte_amplitude_m",
        "steady",
    ]
    .map(String::from)
    .to_vec();
    columns.extend((1..=vs.len()).flat_map(|i| [format!("kv_vs{i}"), format!("steady_vs{i}")]));
    let rows = results
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let mut row: Vec<Cell> = [
                r.speed_rpm,
                r.speed_ratio_n,
                r.kv,
                r.max_force_n,
                r.min_force_n,
                r.mean_force_n,
                r.static_force_n,
                r.contact_loss_fraction,
                r.back_contact_fraction,
                r.dte_amplitude_m,
            ]
            .map(Cell::Real)
            .to_vec();
            row.push(Cell::Bool(r.steady));
            for v in vs {
                row.extend([Cell::Real(v[i].kv), Cell::Bool(v[i].steady)]);
            }
            row
        })
        .collect();
    Table { columns, rows }
}

/// (speed_rpm, kv) of a sweep table [`sweep_table`] wrote, CSV or Parquet (read by campbell
/// and fdsweep `--kv`), in speed order.
pub(crate) fn read_sweep(path: &std::path::Path) -> Result<Vec<(f64, f64)>, Error> {
    let rows = table::read_columns(path, &["speed_rpm", "kv"]).map_err(|e| {
        Error::Usage(format!(
            "--kv {}: {e} (expected a gearkv sweep --out table, CSV or Parquet)",
            path.display()
        ))
    })?;
    let mut out: Vec<(f64, f64)> = rows.into_iter().map(|r| (r[0], r[1])).collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    Ok(out)
}

/// Speeds of a sweep unless `--points` says otherwise.
const SWEEP_POINTS: usize = 20;
/// Most points of a continuation's branch unless `--points` says otherwise.
const BRANCH_POINTS: usize = 400;

/// `--mesh` counts from 1.
fn check_mesh_flag(mesh: usize) -> Result<(), Error> {
    if mesh == 0 {
        return Err(Error::Usage(
            "--mesh 0 is not allowed: meshes count from 1 (stage 1)".into(),
        ));
    }
    Ok(())
}

pub fn run(a: SweepArgs) -> Result<(), Error> {
    check_output(&a.out, "--out")?;
    if let Some(p) = &a.plot {
        crate::plot::check_plot_path(p)?;
    }
    let mut a = a;
    if let Some(w) = a.max_wall {
        a.case.set.push(format!("simulation.max_wall_s={w}"));
    }
    let case = a.case.load()?;
    if a.continuation {
        return continuation(&a, &case);
    }
    let mut list = sweep::speeds(a.from, a.to, a.points.unwrap_or(SWEEP_POINTS))?;
    if a.direction == Some(Direction::Down) {
        list.reverse();
    }
    check_mesh_flag(a.mesh)?;
    if a.direction.is_some() && (a.mesh != 1 || !a.vs.is_empty()) {
        return Err(Error::Usage(
            "--direction sweeps report mesh 1 alone: --mesh and --vs are for independent points"
                .into(),
        ));
    }
    let variants: Vec<Vec<String>> =
        a.vs.iter()
            .map(|v| v.split(';').map(|o| o.trim().to_string()).collect())
            .collect();
    let vs_cases = variants
        .iter()
        .map(|overrides| {
            let mut c = a.case.clone();
            c.set.extend(overrides.iter().cloned());
            c.load()
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mesh = a.mesh - 1;
    let fmu = a.case.fmu()?;
    let bar = super::progress(((1 + vs_cases.len()) * list.len()) as u64, "speeds", a.json);
    let results = match a.direction {
        None => sweep::parallel_mesh(&fmu, &case, &list, mesh, &bar)?,
        Some(_) => sweep::directed(&fmu, &case, &list, a.ramp_revolutions, &bar)?,
    };
    let vs = vs_cases
        .iter()
        .map(|c| sweep::parallel_mesh(&fmu, c, &list, mesh, &bar))
        .collect::<Result<Vec<_>, _>>()?;
    bar.finish_and_clear();
    if let Some(path) = &a.out {
        sweep_table(&results, &vs).write(path)?;
        super::wrote(&format!("the sweep ({})", table::format_of(path)), path);
    }
    if let Some(path) = &a.plot {
        plot_sweep(path, &a, &case, &list, (&results, &variants, &vs))?;
    }
    if a.json {
        super::print_json(
            &case.case.case.name,
            serde_json::json!({
                "sweep": kind(a.direction),
                "mesh": a.mesh,
                "points": results,
                "variants": variants.iter().zip(&vs).map(|(o, v)| serde_json::json!({
                    "set": o,
                    "kv": v.iter().map(|r| r.kv).collect::<Vec<_>>(),
                    "steady": v.iter().map(|r| r.steady).collect::<Vec<_>>(),
                })).collect::<Vec<_>>(),
            }),
        );
    } else {
        print_sweep(a.direction, &results, &variants, &vs);
    }
    let unsteady = results
        .iter()
        .chain(vs.iter().flatten())
        .filter(|r| !r.steady)
        .count();
    if unsteady > 0 {
        eprintln!(
            "gearkv: warning: {unsteady} of {} points did not reach a steady state within simulation.max_time_s; their Kv is from the last window",
            results.len() * (1 + vs.len())
        );
    }
    Ok(())
}

/// The results of a sweep: the case's points, the variants' overrides and their points.
type SweepResults<'a> = (&'a [KvResult], &'a [Vec<String>], &'a [Vec<KvResult>]);

/// `--plot`: the simulated Kv (and each variant's) against speed, with the standards' Kv for
/// stage 1's pair and the resonance speeds.
fn plot_sweep(
    path: &std::path::Path,
    a: &SweepArgs,
    case: &crate::case::LoadedCase,
    list: &[f64],
    (results, variants, vs): SweepResults<'_>,
) -> Result<(), Error> {
    let mesh = a.mesh - 1;
    let simulated: Vec<(f64, f64)> = results.iter().map(|r| (r.speed_rpm, r.kv)).collect();
    let mut sorted = list.to_vec();
    sorted.sort_by(f64::total_cmp);
    // The standards rate stage 1's pair; a later mesh is drawn without them.
    let standards = if mesh == 0 {
        crate::standards::standards_kv(case, &sorted)?
    } else {
        Vec::new()
    };
    let first = &results[0];
    let mesh_order = first.mesh_frequency_hz * 60.0 / first.speed_rpm;
    let compare: Vec<(String, Vec<(f64, f64)>)> = variants
        .iter()
        .zip(vs)
        .map(|(overrides, v)| {
            (
                format!("simulated, {}", overrides.join(", ")),
                v.iter().map(|r| (r.speed_rpm, r.kv)).collect(),
            )
        })
        .collect();
    let compare: Vec<(&str, &[(f64, f64)])> = compare
        .iter()
        .map(|(l, p)| (l.as_str(), p.as_slice()))
        .collect();
    crate::plot::plot_kv_sweep(
        path,
        &simulated,
        &compare,
        &standards,
        first.natural_frequency_hz,
        mesh_order,
        &format!(
            "Kv of {}{} against input speed: {}",
            case.case.case.name,
            if mesh > 0 {
                format!(", mesh {}", a.mesh)
            } else {
                String::new()
            },
            kind(a.direction)
        ),
    )?;
    super::wrote("the sweep plot (SVG)", path);
    Ok(())
}

/// The sweep's table: each point with each variant's Kv.
fn print_sweep(
    direction: Option<Direction>,
    results: &[KvResult],
    variants: &[Vec<String>],
    vs: &[Vec<KvResult>],
) {
    println!("sweep: {}", kind(direction));
    for (i, o) in variants.iter().enumerate() {
        println!("variant vs{}: --set {}", i + 1, o.join(" --set "));
    }
    let vs_heads: String = (1..=vs.len())
        .map(|i| format!(" {:>8}", format!("Kv_vs{i}")))
        .collect();
    println!(
        "{:>12} {:>8} {:>8} {:>12} {:>12} {:>10} {:>7}{vs_heads}",
        "speed_rpm", "N", "Kv", "max_force_n", "min_force_n", "loss_frac", "steady"
    );
    for (i, r) in results.iter().enumerate() {
        let vs_kv: String = vs.iter().map(|v| format!(" {:>8.4}", v[i].kv)).collect();
        println!(
            "{:>12.1} {:>8.3} {:>8.4} {:>12.2} {:>12.2} {:>10.4} {:>7}{vs_kv}",
            r.speed_rpm,
            r.speed_ratio_n,
            r.kv,
            r.max_force_n,
            r.min_force_n,
            r.contact_loss_fraction,
            r.steady
        );
    }
}

/// `gearkv sweep --continuation`: the branch of periodic orbits, its folds, table and plot.
fn continuation(a: &SweepArgs, case: &crate::case::LoadedCase) -> Result<(), Error> {
    if a.direction.is_some() || !a.vs.is_empty() {
        return Err(Error::Usage(
            "--continuation follows one branch upwards from --from: --direction and --vs do not apply".into(),
        ));
    }
    check_mesh_flag(a.mesh)?;
    let max_points = a.points.unwrap_or(BRANCH_POINTS).max(2);
    let fmu = a.case.fmu()?;
    let b = sweep::continuation(&fmu, case, a.from, a.to, max_points)?;
    let mesh = a.mesh - 1;
    crate::kv::check_mesh(a.mesh, b.meshes.len())?;
    if let Some(path) = &a.out {
        let rows = b.points.iter().map(|p| {
            vec![
                Cell::Real(p.speed_rpm),
                Cell::Real(p.kv[mesh]),
                Cell::Bool(p.stable),
                Cell::Real(p.max_multiplier),
                Cell::Real(p.arclength),
                Cell::Real(p.step_s),
            ]
        });
        Table {
            columns: [
                "speed_rpm",
                "kv",
                "stable",
                "max_multiplier",
                "arclength",
                "communication_step_s",
            ]
            .map(String::from)
            .to_vec(),
            rows: rows.collect(),
        }
        .write(path)?;
        super::wrote(&format!("the branch ({})", table::format_of(path)), path);
    }
    if let Some(path) = &a.plot {
        crate::plot::continuation(
            path,
            &b,
            mesh,
            &format!(
                "Kv of {}{}: periodic orbits by continuation (unstable dashed, folds marked)",
                case.case.case.name,
                if mesh > 0 {
                    format!(", mesh {}", a.mesh)
                } else {
                    String::new()
                }
            ),
        )?;
        super::wrote("the branch plot (SVG)", path);
    }
    if a.json {
        super::print_json(
            &case.case.case.name,
            serde_json::to_value(&b).expect("serializable"),
        );
        return Ok(());
    }
    println!(
        "{:>10} {:>8} {:>9} {:>8}",
        "r/min", "Kv", "stable", "max|mu|"
    );
    for p in &b.points {
        println!(
            "{:>10.1} {:>8.4} {:>9} {:>8.4}",
            p.speed_rpm,
            p.kv[mesh],
            if p.stable { "yes" } else { "no" },
            p.max_multiplier
        );
    }
    for f in &b.folds {
        println!(
            "fold at {:.1} r/min, Kv {:.4}: the branch turns back; a sweep through it jumps",
            f.speed_rpm, f.kv[mesh]
        );
    }
    println!(
        "{} points, {} folds, {} steps per period, {:.3} s simulated",
        b.points.len(),
        b.folds.len(),
        b.steps_per_period,
        b.simulated_s
    );
    Ok(())
}
