//! `gearkv fdsweep`: Kv against speed by the frequency-domain method (see
//! `crate::analysis::frequency`): the linearised train's steady response to each mesh's
//! excitation harmonics, for every mesh, at hundreds of speeds in milliseconds; with `--kv`
//! the time-domain sweep's points on the same plot, to show where the two differ.

use std::path::PathBuf;

use clap::Args;

use super::CaseArgs;
use crate::analysis::frequency::FrequencyDomain;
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
        crate::plot::xy_plot(
            p,
            &format!(
                "Kv of {} against speed: frequency and time domain",
                case.case.case.name
            ),
            "input speed (r/min)",
            "dynamic factor Kv (1)",
            &series,
        )?;
        super::wrote("the plot (SVG)", p);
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
