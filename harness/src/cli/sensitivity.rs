//! `gearkv sensitivity`: which deviation drives Kv — the Sobol indices of Kv at one speed to
//! each group of a grade's deviations (see [`crate::sensitivity`] and
//! `gear_engineering::tolerance::GROUPS`), as a table, JSON and a bar plot.

use std::path::PathBuf;

use clap::Args;

use super::CaseArgs;
use crate::study::{Design, Sampling, Study};
use crate::Error;

#[derive(Args)]
pub struct SensitivityArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Rows of the Saltelli scheme (runs: rows × (groups + 2)).
    #[arg(long, default_value_t = 64)]
    pub rows: u64,
    /// Seed of the study.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// How the rows' deviates are placed: random (independent draws) or lhs (A and B two
    /// independent Latin hypercubes of --rows samples).
    #[arg(long, default_value_t = Sampling::default())]
    pub sampling: Sampling,
    /// Pinion speed, r/min [default: the case's operating speed].
    #[arg(long, allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// The mesh whose Kv is analysed (1-based, in power-flow order; every mesh's deviations
    /// are groups).
    #[arg(long, default_value_t = 1)]
    pub mesh: usize,
    /// Bar plot of the indices (SVG).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print the indices as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: SensitivityArgs) -> Result<(), Error> {
    if let Some(p) = &a.plot {
        crate::plot::check_plot_path(p)?;
    }
    crate::sensitivity::check_rows(a.rows)?;
    let case = a.case.load()?;
    let rpm = super::speed_of(a.speed, &case)?;
    let study = Study::new(&case, Design::new(a.seed, a.rows, a.sampling)?)?;
    let fmu = a.case.fmu()?;
    crate::kv::check_mesh(a.mesh, study.meshes())?;
    let not_applied = study.not_applied();
    let ranked = gear_engineering::tolerance::GROUPS.len() * study.meshes() - not_applied.len();
    let runs = a.rows * (ranked as u64 + 2);
    let bar = super::progress(runs, "runs", a.json);
    let (groups, mean, sd) = study.sensitivity(&fmu, rpm, a.mesh - 1, &bar)?;
    bar.finish_and_clear();
    if let Some(p) = &a.plot {
        crate::plot::sensitivity_bars(
            p,
            &format!(
                "Sobol indices of Kv{}, {} at {rpm:.0} r/min, ISO 1328 grade {} ({} rows, {runs} runs)",
                mesh_label(a.mesh, study.meshes()), case.case.case.name, case.case.material.iso1328_grade, a.rows
            ),
            &groups,
        )?;
        super::wrote("the bar plot (SVG)", p);
    }
    if a.json {
        super::print_json(
            &case.case.case.name,
            serde_json::json!({
                "speed_rpm": rpm,
                "mesh": a.mesh,
                "seed": a.seed,
                "sampling": a.sampling,
                "rows": a.rows,
                "runs": runs,
                "kv_mean": mean,
                "kv_sd": sd,
                "groups": groups,
                "not_applied": not_applied,
            }),
        );
        return Ok(());
    }
    println!(
        "Kv{} at {rpm:.0} r/min over pairs of grade {}: mean {mean:.4}, sd {sd:.4} ({} rows, {runs} runs)",
        mesh_label(a.mesh, study.meshes()), case.case.material.iso1328_grade, a.rows
    );
    println!(
        "{:<32} {:>16} {:>16}",
        "deviations", "first order S", "total S_T"
    );
    for g in &groups {
        let i = g.indices;
        println!(
            "{:<32} {:>8.3} ± {:<5.3} {:>8.3} ± {:<5.3}",
            g.group, i.first_order, i.first_order_ci95, i.total, i.total_ci95
        );
    }
    for g in not_applied {
        println!("{g:<32} not applied (the case's mesh law does not see it)");
    }
    // An estimate outside [0, S_T] is the estimator's sampling noise: say so, with its interval.
    let noisy: Vec<&str> = groups
        .iter()
        .filter(|g| g.indices.first_order < 0.0 || g.indices.first_order > g.indices.total)
        .map(|g| g.group.as_str())
        .collect();
    if !noisy.is_empty() {
        eprintln!(
            "gearkv: note: {}: a first-order index below 0 or above its total effect is sampling noise (true indices satisfy 0 ≤ S ≤ S_T); read it with its 95 % interval (±), which more --rows narrow (it shrinks as 1/√rows)",
            noisy.join(", ")
        );
    }
    Ok(())
}

/// " of mesh K" in a train, nothing for a pair.
fn mesh_label(mesh: usize, meshes: usize) -> String {
    if meshes > 1 {
        format!(" of mesh {mesh}")
    } else {
        String::new()
    }
}
