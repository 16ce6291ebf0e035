//! `gearkv fdsweep`: Kv against speed by the frequency-domain method (see
//! `crate::analysis::frequency`): the linearised train's steady response to each mesh's
//! excitation harmonics, for every mesh, at hundreds of speeds in milliseconds; with `--kv`
//! the time-domain sweep's points on the same plot, to show where the two differ.

use std::path::PathBuf;

use clap::Args;

use super::CaseArgs;
use crate::analysis::frequency::FrequencyDomain;
use crate::analysis::structure::ModelSweep;
use crate::analysis::structure_time::TimeSettings;
use crate::plot::{Series, Style, PALETTE};
use crate::Error;

#[derive(Args)]
pub struct FdSweepArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Lowest input (stage-1 pinion) speed, r/min.
    #[arg(long, default_value_t = 6000.0, allow_negative_numbers = true)]
    pub from: f64,
    /// Highest input speed, r/min.
    #[arg(long, default_value_t = 70000.0, allow_negative_numbers = true)]
    pub to: f64,
    /// Number of speeds, evenly spaced.
    #[arg(long, default_value_t = 400)]
    pub points: usize,
    /// A time-domain sweep's table (`gearkv sweep --out`, CSV or Parquet) to draw beside it; repeatable, one
    /// per mesh in mesh order (`gearkv sweep --mesh K --out`).
    #[arg(long)]
    pub kv: Vec<PathBuf>,
    /// A `[structure]` case: also step the structure in time (GearMesh's nonlinear mesh law on
    /// the structure's modes: contact loss, k(ψ) in full) at this many speeds evenly over the
    /// range, on both models; 0: none.
    #[arg(long, default_value_t = 0)]
    pub time_domain: usize,
    /// The time domain keeps the structure's modes up to this many times the highest
    /// exciting harmonic (those above as their static flexibility), ≥ 1.
    #[arg(long, default_value_t = TimeSettings::default().mode_span)]
    pub time_mode_span: f64,
    /// The time domain's step as ω·h of the fastest mode kept, rad, in (0, 1].
    #[arg(long, default_value_t = TimeSettings::default().omega_step)]
    pub time_omega_step: f64,
    /// Plot Kv against speed (SVG).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print the results as JSON.
    #[arg(long)]
    pub json: bool,
}

/// Coast (a negative static mesh force) on the tooth-pair-resolved law is refused: its back
/// flank carries every pair on the path without relief, a law the frequency domain does not
/// linearise. The lumped law's back flank is the drive flank's k(ψ) mirrored, so coast is
/// the same linearisation with a negative static deflection.
fn refuse_pair_law_coast(
    case: &crate::case::LoadedCase,
    plan: &crate::analysis::MeteredPlan,
) -> Result<(), Error> {
    use cosim_engine::plan::Value;
    let o = &case.case.operating;
    let torque = match (o.pinion_torque_nm, o.gear_torque_nm) {
        (Some(t), _) => format!("operating.pinion_torque_nm = {t} N·m"),
        (None, Some(t)) => format!("operating.gear_torque_nm = {t} N·m"),
        (None, None) => "the case's torque".into(),
    };
    for m in &plan.meshes {
        let pair_law = plan.component(&m.component).is_some_and(|c| {
            matches!(
                c.start.get(model_description::gearmesh::PAIR_LAW.name),
                Some(Value::Boolean(true))
            )
        });
        if pair_law && m.static_force_n < 0.0 {
            return Err(Error::Usage(format!(
                "fdsweep: {torque} loads {} on its back flank (coast, static mesh force {:.2} N): the frequency domain linearises the tooth-pair-resolved law (mesh.law = \"pairs\") on the drive flank only; use --set mesh.law=lumped (whose back flank is the drive flank's k(ψ)), gearkv kv or gearkv sweep, or a positive torque",
                m.component,
                m.static_force_n
            )));
        }
    }
    Ok(())
}

/// Kv against input speed (SVG) at `p`.
fn plot_kv(p: &std::path::Path, title: &str, series: &[Series]) -> Result<(), Error> {
    crate::plot::xy_plot(
        p,
        title,
        "input speed (r/min)",
        "dynamic factor Kv (1)",
        series,
    )?;
    super::wrote("the plot (SVG)", p);
    Ok(())
}

pub fn run(a: FdSweepArgs) -> Result<(), Error> {
    if let Some(p) = &a.plot {
        crate::plot::check_plot_path(p)?;
    }
    let speeds = crate::sweep::speeds(a.from, a.to, a.points)?;
    let case = a.case.load()?;
    let (plan, _) = crate::plan::case_plan(
        &case,
        case.case.operating.pinion_speed_rpm,
        crate::package::GEARMESH.identifier(),
    )?;
    refuse_pair_law_coast(&case, &plan)?;
    if case.case.structure.is_some() {
        return run_structure(&a, &case, &plan, &speeds);
    }
    if a.time_domain > 0 {
        return Err(Error::Usage(format!(
            "fdsweep --time-domain {}: steps a [structure] case, and {} has none; gearkv sweep steps this case's FMUs in time (and fdsweep --kv draws its table)",
            a.time_domain, case.case.case.name
        )));
    }
    let fd = FrequencyDomain::of(&plan)?;
    let results: Vec<_> = speeds.iter().map(|&rpm| fd.kv_at(rpm)).collect();
    let time_domain =
        a.kv.iter()
            .map(|p| super::sweep::read_sweep(p))
            .collect::<Result<Vec<_>, _>>()?;
    if let Some(p) = &a.plot {
        let mut series: Vec<Series> = plan
            .meshes
            .iter()
            .enumerate()
            .map(|(m, mesh)| {
                Series::new(
                    format!("{}: frequency domain (linearised train)", mesh.component),
                    speeds
                        .iter()
                        .zip(&results)
                        .map(|(&s, r)| (s, r[m].kv))
                        .collect(),
                    PALETTE[m % 6],
                    Style::Line(2),
                )
            })
            .collect();
        for (m, points) in time_domain.iter().enumerate() {
            let name = plan.meshes.get(m).map_or("mesh", |x| x.component.as_str());
            series.push(Series::new(
                format!("{name}: time domain (gearkv sweep)"),
                points.clone(),
                PALETTE[m % 6],
                Style::Points(3),
            ));
        }
        plot_kv(
            p,
            &format!(
                "Kv of {} against speed: frequency and time domain",
                case.case.case.name
            ),
            &series,
        )?;
    }
    let flat: Vec<_> = results.into_iter().flatten().collect();
    if a.json {
        super::print_json(&case.case.case.name, serde_json::json!({ "points": flat }));
        return Ok(());
    }
    println!("{:>12} {:>10} {:>8}", "speed_rpm", "mesh", "Kv_fd");
    for r in &flat {
        println!("{:>12.1} {:>10} {:>8.4}", r.speed_rpm, r.mesh, r.kv);
    }
    Ok(())
}

/// Kv of one mesh on one model at one speed, as `--json` lists it for a structure case.
#[derive(serde::Serialize)]
struct StructurePoint<'a> {
    model: &'a str,
    #[serde(flatten)]
    kv: &'a crate::analysis::frequency::FrequencyKv,
}

/// A case with `[structure]`: Kv against speed on the 6-DOF structure and on its
/// torsional-only restriction (the multibody-gearbox seed's Figure 10), with each curve's
/// peaks and the modes they sit on; with `--time-domain`, also stepped in time.
fn run_structure(
    a: &FdSweepArgs,
    case: &crate::case::LoadedCase,
    plan: &crate::analysis::MeteredPlan,
    speeds: &[f64],
) -> Result<(), Error> {
    let (settings, time_speeds) = time_domain_request(a)?;
    let results = crate::analysis::structure::fd_kv(case, plan, speeds, &time_speeds, settings)?;
    if let Some(p) = &a.plot {
        plot_structure(p, case, plan, speeds, &results)?;
    }
    if a.json {
        super::print_json(&case.case.case.name, structure_json(plan, &results));
        return Ok(());
    }
    print_structure(plan, speeds, &results);
    Ok(())
}

/// The time domain's settings and speeds that `a` asks for (no speeds: none), checked.
fn time_domain_request(a: &FdSweepArgs) -> Result<(TimeSettings, Vec<f64>), Error> {
    if !(a.time_mode_span.is_finite() && a.time_mode_span >= 1.0) {
        return Err(Error::Usage(format!(
            "--time-mode-span {}: must be a finite number ≥ 1 (modes kept up to that many times the highest exciting harmonic)",
            a.time_mode_span
        )));
    }
    if !(a.time_omega_step > 0.0 && a.time_omega_step <= 1.0) {
        return Err(Error::Usage(format!(
            "--time-omega-step {}: must be in (0, 1] rad (ω·h of the fastest mode kept)",
            a.time_omega_step
        )));
    }
    let settings = TimeSettings {
        mode_span: a.time_mode_span,
        omega_step: a.time_omega_step,
        ..TimeSettings::default()
    };
    let time_speeds = match a.time_domain {
        0 => Vec::new(),
        1 if a.from != a.to => {
            return Err(Error::Usage(format!(
                "--time-domain 1: need at least 2 speeds for the range {} to {} r/min (1 when --from = --to)",
                a.from, a.to
            )))
        }
        n => crate::sweep::speeds(a.from, a.to, n)?,
    };
    Ok((settings, time_speeds))
}

/// Each mesh's Kv on each model: frequency domain as lines, time domain as points.
fn plot_structure(
    p: &std::path::Path,
    case: &crate::case::LoadedCase,
    plan: &crate::analysis::MeteredPlan,
    speeds: &[f64],
    results: &[ModelSweep],
) -> Result<(), Error> {
    let mut series = Vec::new();
    for r in results {
        for (m, mesh) in plan.meshes.iter().enumerate() {
            let (label, style, points) = match r.model {
                "6dof" => ("6-DOF structure", Style::Line(2), Style::Points(3)),
                _ => ("torsional-only", Style::Dashed(2), Style::Points(2)),
            };
            series.push(Series::new(
                format!("{}: {label}", mesh.component),
                speeds
                    .iter()
                    .zip(&r.kv)
                    .map(|(&s, k)| (s, k[m].kv))
                    .collect(),
                PALETTE[m % 6],
                style,
            ));
            if !r.time_domain.is_empty() {
                series.push(Series::new(
                    format!("{}: {label}, time domain", mesh.component),
                    r.time_domain
                        .iter()
                        .map(|k| (k[m].speed_rpm, k[m].kv))
                        .collect(),
                    PALETTE[m % 6],
                    points,
                ));
            }
        }
    }
    let stepped = results.iter().any(|r| !r.time_domain.is_empty());
    plot_kv(
        p,
        &format!(
            "Kv of {} against speed: 6-DOF structure and torsional-only ({})",
            case.case.case.name,
            match stepped {
                false => "frequency domain",
                true => "lines: frequency domain, points: time domain",
            }
        ),
        &series,
    )
}

/// `--json`: every point, every peak and every time-domain point (with the frequency
/// domain's Kv at its speed), each with its model.
fn structure_json(
    plan: &crate::analysis::MeteredPlan,
    results: &[ModelSweep],
) -> serde_json::Value {
    let points: Vec<StructurePoint> = results
        .iter()
        .flat_map(|r| {
            r.kv.iter()
                .flatten()
                .map(move |kv| StructurePoint { model: r.model, kv })
        })
        .collect();
    let peaks: Vec<serde_json::Value> = results
        .iter()
        .flat_map(|r| {
            plan.meshes.iter().zip(&r.peaks).map(move |(mesh, p)| {
                serde_json::json!({ "model": r.model, "mesh": mesh.component, "peaks": p })
            })
        })
        .collect();
    let time_domain: Vec<serde_json::Value> = results
        .iter()
        .flat_map(|r| {
            r.time_domain
                .iter()
                .flatten()
                .zip(r.time_fd.iter().flatten())
                .map(move |(kv, fd)| {
                    let mut v = serde_json::to_value(kv).expect("a plain struct");
                    v["model"] = r.model.into();
                    v["kv_frequency_domain"] = fd.kv.into();
                    v
                })
        })
        .collect();
    serde_json::json!({ "points": points, "peaks": peaks, "time_domain": time_domain })
}

/// The tables: Kv on both models, the time domain beside the frequency domain, the peaks
/// with their modes' energy shares.
fn print_structure(plan: &crate::analysis::MeteredPlan, speeds: &[f64], results: &[ModelSweep]) {
    println!(
        "{:>12} {:>10} {:>10} {:>12}",
        "speed_rpm", "mesh", "Kv_6dof", "Kv_torsional"
    );
    for (i, &rpm) in speeds.iter().enumerate() {
        for (m, mesh) in plan.meshes.iter().enumerate() {
            println!(
                "{rpm:>12.1} {:>10} {:>10.4} {:>12.4}",
                mesh.component, results[0].kv[i][m].kv, results[1].kv[i][m].kv
            );
        }
    }
    if results.iter().any(|r| !r.time_domain.is_empty()) {
        println!(
            "\nTime domain (GearMesh's mesh law on the structure's modes):\n{:>12} {:>10} {:>10} {:>8} {:>12} {:>8} {:>8}",
            "speed_rpm", "mesh", "model", "Kv_td", "Kv_fd", "loss_%", "modes"
        );
        for r in results {
            for (k, fd) in r
                .time_domain
                .iter()
                .flatten()
                .zip(r.time_fd.iter().flatten())
            {
                println!(
                    "{:>12.1} {:>10} {:>10} {:>8.4} {:>12.4} {:>8.2} {:>8}{}",
                    k.speed_rpm,
                    k.mesh,
                    r.model,
                    k.kv,
                    fd.kv,
                    100.0 * k.loss_fraction,
                    k.modes,
                    if k.settled { "" } else { "  (not settled)" }
                );
            }
        }
    }
    for r in results {
        for (mesh, peaks) in plan.meshes.iter().zip(&r.peaks) {
            println!("\nKv peaks of {} on the {} model:", mesh.component, r.model);
            for p in peaks {
                let shares: Vec<String> = p
                    .energy_shares
                    .iter()
                    .map(|(l, e)| format!("{l} {:.0} %", 100.0 * e))
                    .collect();
                println!(
                    "  {:>8.0} r/min  Kv {:.4}  mode {:>8.1} Hz ({} harmonic {}): {}",
                    p.speed_rpm,
                    p.kv,
                    p.mode_hz,
                    p.excited_by,
                    p.harmonic,
                    shares.join(", ")
                );
            }
        }
    }
}
