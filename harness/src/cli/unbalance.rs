//! `gearkv unbalance`: a structure case's steady response to a rotating unbalance on one of
//! its discs over speed, the disc's orbit and each bearing's dynamic force
//! (`Gearbox::unbalance_response`), the unbalance by default ISO 21940-11's permissible one
//! for the grade.

use std::path::PathBuf;

use clap::Args;

use super::CaseArgs;
use crate::analysis::structure::Models;
use crate::plot::{Series, Style, PALETTE};
use crate::Error;
use gear_engineering::iso21940::permissible_residual_unbalance_g_mm;

#[derive(Args)]
pub struct UnbalanceArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The unbalanced disc (`gearkv modes` lists the structure's; "motor", the motor rotor,
    /// where the case places one).
    #[arg(long, default_value = "motor")]
    pub disc: String,
    /// The residual unbalance, g·mm [default: ISO 21940-11's permissible one for --grade at
    /// the disc's mass and its shaft's speed at --to].
    #[arg(long, allow_negative_numbers = true)]
    pub unbalance_g_mm: Option<f64>,
    /// Balance quality grade G, mm/s (ISO 21940-11 Table 1; G 2.5 for electric motors).
    #[arg(long, default_value_t = 2.5, allow_negative_numbers = true)]
    pub grade: f64,
    /// Lowest input (first pinion) speed, r/min.
    #[arg(long, default_value_t = 100.0, allow_negative_numbers = true)]
    pub from: f64,
    /// Highest input speed, r/min.
    #[arg(long, default_value_t = 18000.0, allow_negative_numbers = true)]
    pub to: f64,
    #[arg(long, default_value_t = 180)]
    pub points: usize,
    /// Each bearing's dynamic force against speed (SVG).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print the response as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: UnbalanceArgs) -> Result<(), Error> {
    if let Some(p) = &a.plot {
        crate::plot::check_plot_path(p)?;
    }
    super::check_speed_range(a.from, a.to)?;
    if !(2..=2000).contains(&a.points) {
        return Err(Error::Usage(format!(
            "--points {}: must be in 2..=2000",
            a.points
        )));
    }
    if !(a.grade.is_finite() && a.grade > 0.0) {
        return Err(Error::Usage(format!(
            "--grade {}: must be > 0 mm/s",
            a.grade
        )));
    }
    if let Some(u) = a.unbalance_g_mm.filter(|u| !(u.is_finite() && *u >= 0.0)) {
        return Err(Error::Usage(format!(
            "--unbalance-g-mm {u}: must be >= 0 g·mm"
        )));
    }
    let case = a.case.load()?;
    let name = case.case.case.name.clone();
    if case.case.structure.is_none() {
        return Err(Error::Usage(format!(
            "the case {name} has no [structure]: an unbalance response needs its shafts and bearings (see the shipped ev_gearbox_6dof)"
        )));
    }
    let rpm = case.case.operating.pinion_speed_rpm;
    let (plan, _) = crate::plan::case_plan(&case, rpm, crate::package::GEARMESH.identifier())?;
    let gearbox = Models::of(&case, &plan)?.gearbox;
    let disc = gearbox.structure.discs.iter().find(|d| d.name == a.disc);
    let unbalance_g_mm = match (a.unbalance_g_mm, disc) {
        (Some(u), _) => u,
        (None, Some(d)) => permissible_residual_unbalance_g_mm(
            a.grade,
            d.mass_kg,
            gearbox.shaft_speed(&d.shaft, a.to).abs(),
        ),
        (None, None) => 0.0, // the response names the discs there are
    };
    let rpms: Vec<f64> = (0..a.points)
        .map(|i| a.from + (a.to - a.from) * i as f64 / (a.points - 1) as f64)
        .collect();
    let modes = gearbox.model.modes()?;
    let points = gearbox.unbalance_response(&modes, &a.disc, unbalance_g_mm * 1e-6, &rpms)?;
    if let Some(p) = &a.plot {
        let names: Vec<&String> = points[0].bearing_force_n.iter().map(|b| &b.0).collect();
        let series: Vec<Series> = names
            .iter()
            .enumerate()
            .map(|(i, n)| {
                Series::new(
                    n.as_str(),
                    points
                        .iter()
                        .map(|p| (p.speed_rpm, p.bearing_force_n[i].1))
                        .collect(),
                    PALETTE[i % PALETTE.len()],
                    Style::Line(2),
                )
            })
            .collect();
        crate::plot::xy_plot(
            p,
            &format!(
                "{name}: bearing forces from {unbalance_g_mm:.2} g·mm on {}",
                a.disc
            ),
            "input speed (r/min)",
            "dynamic bearing force (N, major semi-axis)",
            &series,
        )?;
        super::wrote("the unbalance response (SVG)", p);
    }
    if a.json {
        super::print_json(
            &name,
            serde_json::json!({
                "disc": a.disc,
                "unbalance_g_mm": unbalance_g_mm,
                "points": points,
            }),
        );
        return Ok(());
    }
    println!(
        "unbalance response of {name}: {unbalance_g_mm:.3} g·mm on {} (the disc's orbit and each bearing's dynamic force, major semi-axes; the case's modal damping, gyroscopic terms on):",
        a.disc
    );
    let mut head = format!("{:>10} {:>10}", "speed_rpm", "orbit_um");
    for (b, _) in &points[0].bearing_force_n {
        head += &format!(" {b:>15}");
    }
    println!("{head}");
    for p in &points {
        let mut line = format!("{:>10.0} {:>10.4}", p.speed_rpm, p.disc_orbit_m * 1e6);
        for (_, f) in &p.bearing_force_n {
            line += &format!(" {f:>15.3}");
        }
        println!("{line}");
    }
    Ok(())
}
