//! `gearkv modes` and `gearkv campbell`: the natural modes of the case's linearised train
//! (mean mesh stiffnesses) with the share of strain energy in each mesh and shaft, and the
//! Campbell diagram against input speed.

use std::path::PathBuf;

use clap::Args;

use super::CaseArgs;
use crate::analysis::modal::LinearTrain;
use crate::campbell::{crossings, orders, peaks};
use crate::Error;

#[derive(Args)]
pub struct ModesArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Print the modes as JSON.
    #[arg(long)]
    pub json: bool,
    /// A case with `[structure]`: list its modes up to this frequency, Hz.
    #[arg(long, default_value_t = 20000.0)]
    pub up_to_hz: f64,
    /// A case with `[structure]`: draw the mode nearest this frequency (Hz) along each shaft
    /// into --plot.
    #[arg(long, requires = "plot")]
    pub shape_at: Option<f64>,
    /// The mode shape (SVG), with --shape-at.
    #[arg(long, requires = "shape_at")]
    pub plot: Option<PathBuf>,
}

#[derive(Args)]
pub struct CampbellArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Lowest input (stage-1 pinion) speed, r/min.
    #[arg(long, default_value_t = 1000.0, allow_negative_numbers = true)]
    pub from: f64,
    /// Highest input speed, r/min.
    #[arg(long, default_value_t = 70000.0, allow_negative_numbers = true)]
    pub to: f64,
    /// Harmonics of each mesh frequency drawn.
    #[arg(long, default_value_t = 3)]
    pub harmonics: u32,
    /// A sweep's table (`gearkv sweep --out`, CSV or Parquet): its Kv peaks are marked on the diagram.
    #[arg(long)]
    pub kv: Option<PathBuf>,
    /// The diagram (SVG).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print modes, orders and crossings as JSON.
    #[arg(long)]
    pub json: bool,
    /// A case with `[structure]`: also the whirl modes (gyroscopic terms of every shaft at its
    /// speed: the forward and backward split) at 13 speeds over --from..--to, drawn as points;
    /// the text lists those at --to.
    #[arg(long)]
    pub whirl: bool,
}

fn train(
    case: &CaseArgs,
) -> Result<
    (
        crate::case::LoadedCase,
        crate::analysis::MeteredPlan,
        LinearTrain,
    ),
    Error,
> {
    let loaded = case.load()?;
    let rpm = loaded.case.operating.pinion_speed_rpm;
    let (plan, _) = crate::plan::case_plan(&loaded, rpm, crate::package::GEARMESH.identifier())?;
    let train = LinearTrain::of(&plan)?;
    Ok((loaded, plan, train))
}

pub fn run_modes(a: ModesArgs) -> Result<(), Error> {
    let (case, plan, train) = train(&a.case)?;
    if case.case.structure.is_some() {
        let shape = a.shape_at.zip(a.plot.as_deref());
        if let Some((_, p)) = shape {
            crate::plot::check_plot_path(p)?;
        }
        return super::structure::run_modes(&case, &plan, a.up_to_hz, a.json, shape);
    }
    if a.shape_at.is_some() {
        return Err(Error::Usage(format!(
            "--shape-at: {} has no [structure]; the linearised train's mode shapes are in the text and --json",
            case.source
        )));
    }
    let modes = train.modes();
    let below_hz = plan
        .meshes
        .iter()
        .map(|m| m.mesh_frequency_hz)
        .fold(0.0, f64::max);
    let decays = train.decays(below_hz)?;
    let settle = crate::analysis::kv_meter::settling(&plan)?;
    if a.json {
        super::print_json(
            &case.case.case.name,
            serde_json::json!({
                "dofs": train.dofs,
                "springs": train.springs,
                "rigid_body_modes": train.rigid_body_modes(),
                "modes": modes,
                "decays_below_hz": below_hz,
                "decays": decays,
                "settling_time_s": settle.time_s,
            }),
        );
        return Ok(());
    }
    println!(
        "natural modes of {} (linearised train, mean mesh stiffnesses, prescribed motions held)",
        case.case.case.name
    );
    let rigid = train.rigid_body_modes();
    if rigid > 0 {
        println!("rigid-body modes (0 Hz, left out): {rigid}");
    }
    for (i, m) in modes.iter().enumerate() {
        println!("\nmode {}   {:.1} Hz", i + 1, m.frequency_hz);
        let mut dofs: Vec<(usize, f64)> = m.shape.iter().copied().enumerate().collect();
        dofs.sort_by(|x, y| y.1.abs().total_cmp(&x.1.abs()));
        let shape: Vec<String> = dofs
            .iter()
            .filter(|d| d.1.abs() >= 0.05)
            .map(|(d, x)| format!("{} {x:+.3}", train.dofs[*d]))
            .collect();
        println!("  shape (largest 1)        {}", shape.join(", "));
        let mut energy: Vec<(usize, f64)> = m.strain_energy.iter().copied().enumerate().collect();
        energy.sort_by(|x, y| y.1.total_cmp(&x.1));
        let shares: Vec<String> = energy
            .iter()
            .filter(|e| e.1 >= 0.01)
            .map(|(s, e)| format!("{} {:.1} %", train.springs[*s].name, 100.0 * e))
            .collect();
        println!("  strain energy            {}", shares.join(", "));
    }
    println!("\nshapes: rotations in rad, translations (x, y on a bearing) in m");
    println!(
        "\ndecay of the damped train's modes below the mesh frequency {below_hz:.1} Hz (with the speed controller and a speed-proportional load), slowest first:"
    );
    for d in &decays {
        println!(
            "  {:>10.1} Hz   ζ {:.4}   time constant 1/(ζω) {:.4} s",
            d.frequency_hz,
            d.damping_ratio,
            d.time_constant_s()
        );
    }
    println!(
        "a steady verdict waits {} time constants of the slowest: {:.4} s",
        crate::analysis::kv_meter::SETTLING_TIME_CONSTANTS,
        settle.time_s
    );
    Ok(())
}

pub fn run_campbell(a: CampbellArgs) -> Result<(), Error> {
    if let Some(p) = &a.plot {
        crate::plot::check_plot_path(p)?;
    }
    super::check_speed_range(a.from, a.to)?;
    if !(1..=32).contains(&a.harmonics) {
        return Err(Error::Usage(format!(
            "--harmonics {}: must be in 1..=32",
            a.harmonics
        )));
    }
    let (case, plan, train) = train(&a.case)?;
    let orders = orders(&plan, a.harmonics);
    let top_hz = orders
        .iter()
        .map(|o| o.hz_per_rpm * a.to)
        .fold(0.0, f64::max);
    let (modes, whirl, modes_of) = match case.case.structure {
        Some(_) => {
            let (modes, whirl) = super::structure::campbell_modes(
                &case,
                &plan,
                top_hz,
                a.whirl.then_some((a.from, a.to)),
            )?;
            (modes, whirl, "structure at rest")
        }
        None => (
            train.natural_frequencies_hz(),
            Vec::new(),
            "linearised train",
        ),
    };
    let crossings = crossings(&orders, &modes, a.from, a.to);
    let kv_peaks = match &a.kv {
        Some(p) => peaks(&super::sweep::read_sweep(p)?),
        None => Vec::new(),
    };
    if let Some(p) = &a.plot {
        let [forward, backward] = whirl_points(&whirl);
        crate::plot::campbell(
            p,
            &format!("Campbell diagram of {}", case.case.case.name),
            (a.from, a.to),
            &crate::plot::CampbellModes {
                hz: &modes,
                of: modes_of,
                forward: &forward,
                backward: &backward,
            },
            &orders,
            &crossings,
            &kv_peaks,
        )?;
        super::wrote("the Campbell diagram (SVG)", p);
    }
    if a.json {
        super::print_json(
            &case.case.case.name,
            serde_json::json!({
                "modes_hz": modes,
                "whirl": whirl.last().map(|w| &w.modes),
                "whirl_over_speed": whirl,
                "orders": orders,
                "crossings": crossings,
                "kv_peaks": kv_peaks.iter().map(|(s, k)| serde_json::json!({"speed_rpm": s, "kv": k})).collect::<Vec<_>>(),
            }),
        );
        return Ok(());
    }
    println!(
        "crossings of the excitation orders with the natural frequencies, {}–{} r/min:",
        a.from, a.to
    );
    println!("{:>12} {:>12}  order", "speed_rpm", "mode_hz");
    for c in &crossings {
        println!("{:>12.0} {:>12.1}  {}", c.speed_rpm, c.mode_hz, c.order);
    }
    for (s, k) in &kv_peaks {
        println!("Kv peak of the sweep at {s:.0} r/min: {k:.4}");
    }
    if let Some(top) = whirl.last() {
        println!(
            "\nwhirl of the structure's modes at {} r/min (gyroscopic terms on), up to {top_hz:.0} Hz:",
            top.speed_rpm
        );
        for w in &top.modes {
            println!(
                "  {:>10.1} Hz  {:?}  ζ {:.4}",
                w.frequency_hz, w.whirl, w.damping_ratio
            );
        }
    }
    Ok(())
}

/// The forward and the backward whirl modes as (speed r/min, frequency Hz) points.
fn whirl_points(whirl: &[super::structure::WhirlAt]) -> [Vec<(f64, f64)>; 2] {
    let of = |sense: gear_structure::Whirl| {
        whirl
            .iter()
            .flat_map(|w| {
                w.modes
                    .iter()
                    .filter(move |m| m.whirl == sense)
                    .map(move |m| (w.speed_rpm, m.frequency_hz))
            })
            .collect()
    };
    [
        of(gear_structure::Whirl::Forward),
        of(gear_structure::Whirl::Backward),
    ]
}
