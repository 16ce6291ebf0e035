//! `gearkv stability`: the Floquet stability map of the case's linearised train over speed ×
//! mesh damping ratio (see [`crate::stability`] and [`crate::analysis::floquet`]).

use std::path::PathBuf;

use clap::Args;

use super::CaseArgs;
use crate::plot::{Series, Style, PALETTE};
use crate::stability::{self, Map};
use crate::Error;

/// The damping ratios of the map by default (the case's own is added).
const DEFAULT_ZETAS: [f64; 7] = [0.0, 0.01, 0.02, 0.03, 0.05, 0.07, 0.1];

#[derive(Args)]
pub struct StabilityArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Lowest pinion speed, r/min [default: 10 % of the case's operating speed].
    #[arg(long, allow_negative_numbers = true)]
    pub from: Option<f64>,
    /// Highest pinion speed, r/min [default: 130 % of the case's operating speed].
    #[arg(long, allow_negative_numbers = true)]
    pub to: Option<f64>,
    /// Speeds of the map, evenly spaced.
    #[arg(long, default_value_t = 241)]
    pub points: usize,
    /// Mesh damping ratios ζ of the map, comma-separated (each as --set
    /// mesh.damping_ratio=ζ) [default: 0, 0.01, 0.02, 0.03, 0.05, 0.07, 0.1 and the case's].
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub zeta: Vec<f64>,
    /// The map (SVG): the unstable points over speed × ζ, the operating point, fm = 2·fe.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print the map as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: StabilityArgs) -> Result<(), Error> {
    if let Some(p) = &a.plot {
        crate::plot::check_plot_path(p)?;
    }
    let case = a.case.load()?;
    let operating = case.case.operating.pinion_speed_rpm;
    let own = case.case.mesh.damping_ratio;
    let fraction = crate::sweep::DEFAULT_RANGE_FRACTION;
    let from = a.from.unwrap_or((fraction.0 * operating).round());
    let to = a.to.unwrap_or((fraction.1 * operating).round());
    let speeds = crate::sweep::speeds(from, to, a.points)?;
    if !case.case.stage.is_empty() && !a.zeta.is_empty() {
        return Err(Error::Usage(
            "--zeta: a gear train's stages keep their own mesh damping ratios; the map of a train is at the case's damping".into(),
        ));
    }
    let mut zetas: Vec<f64> = if !case.case.stage.is_empty() {
        vec![own]
    } else if a.zeta.is_empty() {
        DEFAULT_ZETAS.iter().copied().chain([own]).collect()
    } else {
        a.zeta.clone()
    };
    if let Some(z) = zetas
        .iter()
        .find(|z| !(z.is_finite() && (0.0..=1.0).contains(*z)))
    {
        return Err(Error::Usage(format!(
            "--zeta {z}: a mesh damping ratio must be in [0, 1]"
        )));
    }
    zetas.sort_by(f64::total_cmp);
    zetas.dedup();
    let rows = zetas
        .iter()
        .map(|&z| {
            let mut c = a.case.clone();
            if case.case.stage.is_empty() {
                c.set.push(format!("mesh.damping_ratio={z}"));
            }
            Ok((z, c.load()?))
        })
        .collect::<Result<Vec<_>, Error>>()?;
    let map = stability::map(&case, &rows, &speeds)?;
    let at_operating = &map.operating;
    if let Some(p) = &a.plot {
        plot(p, &case.case.case.name, &map, (operating, own))?;
        super::wrote("the stability map (SVG)", p);
    }
    if a.json {
        super::print_json(
            &case.case.case.name,
            serde_json::json!({
                "operating_point": {
                    "speed_rpm": operating,
                    "damping_ratio": own,
                    "floquet": at_operating,
                },
                "mesh_mode_hz": map.mesh_mode_hz,
                "twice_mode_rpm": map.twice_mode_rpm,
                "mode_rpm": map.mode_rpm,
                "speeds_rpm": map.speeds_rpm,
                "rows": map.rows.iter().map(|r| serde_json::json!({
                    "damping_ratio": r.damping_ratio,
                    "unstable_bands": r.unstable_bands,
                    "max_modulus": r.points.iter().map(|p| p.max_modulus).collect::<Vec<_>>(),
                })).collect::<Vec<_>>(),
            }),
        );
        return Ok(());
    }
    println!(
        "Floquet stability of {}'s linearised train (each mesh's stiffness over its cycle, the loaded pairs' tangent on the pair law), {from}–{to} r/min in {} speeds",
        case.case.case.name,
        speeds.len()
    );
    if let (Some(fe), Some(twice), Some(once)) =
        (map.mesh_mode_hz, map.twice_mode_rpm, map.mode_rpm)
    {
        println!(
            "mesh mode fe {fe:.1} Hz: fm = 2·fe (principal parametric resonance) at {twice:.0} r/min, fm = fe at {once:.0} r/min"
        );
    }
    println!(
        "{:>8}  {:>10}  unstable speed bands (r/min, largest |μ|)",
        "ζ", "max |μ|"
    );
    for r in &map.rows {
        let max = r.points.iter().map(|p| p.max_modulus).fold(0.0, f64::max);
        let bands: Vec<String> = r
            .unstable_bands
            .iter()
            .map(|b| format!("{:.0}–{:.0} ({:.4})", b.from_rpm, b.to_rpm, b.max_modulus))
            .collect();
        println!(
            "{:>8.4}  {max:>10.4}  {}{}",
            r.damping_ratio,
            if bands.is_empty() {
                "none".to_string()
            } else {
                bands.join(", ")
            },
            if r.damping_ratio == own {
                "   (the case's ζ)"
            } else {
                ""
            }
        );
    }
    println!(
        "operating point {operating} r/min at ζ {own}: largest |μ| {:.4} over the period {:.4e} s, {} rate {:.2} 1/s: {}",
        at_operating.max_modulus,
        at_operating.period_s,
        if at_operating.stable() { "decay" } else { "growth" },
        at_operating.growth_rate_per_s.abs(),
        if at_operating.stable() { "stable" } else { "UNSTABLE (a parametric resonance: the linear response grows until contact loss bounds it)" }
    );
    Ok(())
}

/// The map's figure: unstable and stable grid points over speed × ζ, the operating point,
/// and the speeds of fm = 2·fe and fm = fe.
fn plot(path: &std::path::Path, name: &str, map: &Map, operating: (f64, f64)) -> Result<(), Error> {
    let (unstable, stable): (Vec<_>, Vec<_>) = map
        .rows
        .iter()
        .flat_map(|r| r.points.iter().map(move |p| (p, r.damping_ratio)))
        .partition(|(p, _)| !p.stable());
    let xy = |v: Vec<(&crate::analysis::floquet::Floquet, f64)>| -> Vec<(f64, f64)> {
        v.into_iter().map(|(p, z)| (p.speed_rpm, z)).collect()
    };
    let (unstable, stable) = (xy(unstable), xy(stable));
    let (z_lo, z_hi) = map
        .rows
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), r| {
            (lo.min(r.damping_ratio), hi.max(r.damping_ratio))
        });
    let gap = (f64::NAN, f64::NAN);
    let vertical = |rpm: f64| vec![(rpm, z_lo), (rpm, z_hi), gap];
    let mut series = vec![
        Series::new(
            "stable (every |μ| < 1)",
            stable,
            PALETTE[5],
            Style::Points(1),
        ),
        Series::new(
            "unstable (largest |μ| ≥ 1)",
            unstable,
            PALETTE[1],
            Style::Points(3),
        ),
        Series::new(
            format!(
                "operating point ({:.0} r/min, the case's ζ {})",
                operating.0, operating.1
            ),
            vec![operating],
            PALETTE[7],
            Style::Points(6),
        ),
    ];
    if let Some(rpm) = map.twice_mode_rpm {
        series.push(Series::new(
            format!("fm = 2·fe ({rpm:.0} r/min)"),
            vertical(rpm),
            PALETTE[2],
            Style::Dashed(1),
        ));
    }
    if let Some(rpm) = map.mode_rpm {
        series.push(Series::new(
            format!("fm = fe ({rpm:.0} r/min)"),
            vertical(rpm),
            PALETTE[3],
            Style::Dashed(1),
        ));
    }
    crate::plot::xy_plot(
        path,
        &format!("Floquet stability of {name}'s linearised train"),
        "pinion speed (r/min)",
        "mesh damping ratio ζ (1)",
        &series,
    )
}
