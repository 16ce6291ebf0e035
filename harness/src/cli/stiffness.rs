//! `gearkv stiffness`: the mesh stiffness k(ψ) over one mesh cycle for the case's stiffness
//! model — each tooth pair's share, the total, and the Fourier series GearMesh.fmu gets (the
//! k_mean, k_cos, k_sin that `resolve()` passes) — as CSV and an SVG plot, with a summary
//! against ISO 6336-1's cγα·b. For a helical pair k(ψ) is the thin-slice model's (pairs are
//! the front face's, summed over the slices where they are in contact), shown beside its
//! transverse section alone (all slices in phase: the spur-like cycle the helix averages).

use std::f64::consts::PI;
use std::path::PathBuf;

use clap::Args;
use gear_engineering::stiffness::helical::{transverse_curve, HELICAL_SLICES};
use gear_engineering::stiffness::{mesh_stiffness_curve, FOURIER_SAMPLES};

use super::rate::CaseFileArgs;
use crate::case::{FmuParams, StiffnessModel};
use crate::cli::LoadedCase;
use crate::plot::{self, Series, Style, PALETTE};
use crate::standards::{rate_case, stiffness_spec, StiffnessSource};
use crate::table::{self, Table};
use crate::Error;

/// Colours of the pairs' curves (those of the total, fit, mean and ISO lines excluded).
const PAIR_COLORS: [plotters::style::RGBColor; 3] = [PALETTE[2], PALETTE[5], PALETTE[4]];

#[derive(Args)]
pub struct StiffnessArgs {
    #[command(flatten)]
    pub case: CaseFileArgs,
    /// Write k(ψ): Parquet for a `.parquet` file, else CSV (columns with units in the header).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Plot k(ψ) to this SVG file.
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// The Fourier series of the FMU's parameters: (k_mean, k_cos, k_sin), N/m.
fn fmu_series(p: &FmuParams) -> Result<(f64, Vec<f64>, Vec<f64>), Error> {
    let k_mean = p
        .get_real("k_mean")
        .ok_or_else(|| Error::Usage("the resolved case has no k_mean".into()))?;
    let n = p
        .integers
        .iter()
        .find(|(n, _)| n == "k_harmonics")
        .map(|(_, v)| *v as usize)
        .unwrap_or(0);
    let coeff = |name: &str| {
        (1..=n)
            .map(|i| p.get_real(&format!("{name}[{i}]")).unwrap_or(0.0))
            .collect::<Vec<_>>()
    };
    Ok((k_mean, coeff("k_cos"), coeff("k_sin")))
}

fn eval(mean: f64, cos: &[f64], sin: &[f64], psi: f64) -> f64 {
    mean + cos
        .iter()
        .zip(sin)
        .enumerate()
        .map(|(i, (c, s))| {
            let x = (i + 1) as f64 * psi;
            c * x.cos() + s * x.sin()
        })
        .sum::<f64>()
}

/// k(ψ) over one mesh cycle.
struct Cycle {
    psi_rad: Vec<f64>,
    /// (pair index j, k of pair j at each sample), pairs that carry load at some ψ.
    pairs: Vec<(usize, Vec<f64>)>,
    /// Sampled total (the model's), N/m; the fit where the case gives Fourier coefficients.
    total: Vec<f64>,
    fit: Vec<f64>,
    deflection_m: Option<Vec<f64>>,
    /// A helical pair's transverse section alone (slices in phase), N/m.
    transverse: Option<Vec<f64>>,
    derived: bool,
}

/// The cycle as a table (CSV or Parquet by the file's extension).
fn cycle_table(c: &Cycle) -> Table {
    let mut columns = vec!["psi_rad".to_string(), "mesh_cycle_fraction".to_string()];
    columns.extend(c.pairs.iter().map(|(j, _)| format!("k_pair{j}_n_per_m")));
    columns.extend(["k_total_n_per_m".to_string(), "k_fit_n_per_m".to_string()]);
    if c.transverse.is_some() {
        columns.push("k_transverse_unstaggered_n_per_m".into());
    }
    if c.deflection_m.is_some() {
        columns.push("static_deflection_um".into());
    }
    let rows = c.psi_rad.iter().enumerate().map(|(i, &psi)| {
        let mut row = vec![psi, psi / (2.0 * PI)];
        row.extend(c.pairs.iter().map(|(_, k)| k[i]));
        row.extend([c.total[i], c.fit[i]]);
        if let Some(t) = &c.transverse {
            row.push(t[i]);
        }
        if let Some(d) = &c.deflection_m {
            row.push(d[i] * 1e6);
        }
        row
    });
    Table::reals(columns, rows)
}

pub fn run(a: StiffnessArgs) -> Result<(), Error> {
    super::check_output(&a.out, "--out")?;
    if let Some(p) = &a.plot {
        plot::check_plot_path(p)?;
    }
    let case = a.case.load()?;
    let resolved = case.resolve()?;
    let (k_mean_fmu, k_cos, k_sin) = fmu_series(&resolved.params)?;
    let harmonics = k_cos.len();

    let cycle = cycle(&case, k_mean_fmu, &k_cos, &k_sin)?;
    let m = cycle.total.len() as f64;
    let mean = cycle.total.iter().sum::<f64>() / m;
    let (lo, hi) = cycle
        .total
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &k| {
            (lo.min(k), hi.max(k))
        });
    let rms = (cycle
        .total
        .iter()
        .zip(&cycle.fit)
        .map(|(k, f)| (k - f).powi(2))
        .sum::<f64>()
        / m)
        .sqrt();

    let (report, relief) = rate_case(
        &case,
        case.case.operating.pinion_speed_rpm,
        StiffnessSource::Iso,
    )?;
    let b = report.geometry.effective_face_width_mm;
    let iso = report.stiffness.valid().map(|s| {
        (
            s.mesh_gamma_alpha_n_per_mm_um,
            s.mesh_gamma_alpha_n_per_mm_um * b * 1e6,
        )
    });
    let cg_beta = report
        .stiffness
        .valid()
        .map(|s| s.mesh_gamma_beta_n_per_mm_um);
    let g = &report.geometry;
    let helical = case.case.pair.helix_angle_deg > 0.0;

    println!("case                      {}", resolved.name);
    match &case.case.stiffness {
        StiffnessModel::PotentialEnergy { .. } => {
            println!("stiffness model           potential energy (bending, shear, compression, fillet foundation, Hertz), Fourier fit of {harmonics} harmonics");
            if helical {
                println!(
                    "helical (thin slice)      β = {}°, βb = {:.4}°, εβ = {:.4}: the transverse section (mt = {:.4} mm, αt = {:.4}°) as spur slices across b, Hertz along contact lines inclined by βb, staggered by εβ·pbt; {}",
                    case.case.pair.helix_angle_deg,
                    g.base_helix_angle_deg,
                    g.contact_ratio_overlap,
                    case.case.pair.module_mm / case.case.pair.helix_angle_deg.to_radians().cos(),
                    g.transverse_pressure_angle_deg,
                    if relief.is_some() {
                        format!("with tip relief: {HELICAL_SLICES} slices sharing one deflection, per slice in the transverse plane")
                    } else {
                        "series in closed form (transverse harmonic n × sinc(π·n·εβ), phase −π·n·εβ)".to_string()
                    }
                );
            }
            match relief {
                Some(r) => println!("tip relief                Ca = {:.3} µm over {:.3} mm, {:?}, both gears; k(ψ) is the secant stiffness at the nominal Fn = {:.1} N", r.amount_um, r.length_mm, format!("{:?}", r.shape).to_lowercase(), resolved.nominal.static_force_n.abs()),
                None => println!("tip relief                none (k(ψ) does not depend on the load)"),
            }
        }
        StiffnessModel::Fourier { .. } => println!("stiffness model           Fourier coefficients given in the case ({harmonics} harmonics); no pair curves"),
    }
    println!("contact                   εα = {:.4}, base pitch pb = {:.4} mm; ψ = 0 when a pair enters contact at A", report.geometry.contact_ratio_transverse, report.geometry.transverse_base_pitch_mm);
    println!(
        "samples                   {} over one mesh cycle (2π of ψ = z1·φ1)",
        cycle.psi_rad.len()
    );
    println!("mean k                    {mean:.5e} N/m   (k_mean passed to the FMU: {k_mean_fmu:.5e} N/m)");
    println!("min / max                 {lo:.5e} / {hi:.5e} N/m");
    println!(
        "peak to peak              {:.5e} N/m   ({:.1} % of the mean)",
        hi - lo,
        100.0 * (hi - lo) / mean
    );
    if let Some(t) = &cycle.transverse {
        let tm = t.iter().sum::<f64>() / m;
        let (tlo, thi) = t
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &k| {
                (lo.min(k), hi.max(k))
            });
        println!(
            "transverse alone          mean {tm:.5e} N/m, peak to peak {:.5e} N/m ({:.1} % of its mean): the slices in phase (εβ taken as 0)",
            thi - tlo,
            100.0 * (thi - tlo) / tm
        );
    }
    if cycle.derived {
        println!("fit RMS                   {rms:.4e} N/m   ({:.2} % of the mean, {harmonics} harmonics)", 100.0 * rms / mean);
    }
    match iso {
        Some((cg, kb)) => {
            println!("ISO 6336-1 cγα·b          {kb:.5e} N/m   (cγα = {cg:.4} N/(mm·µm), b = {b} mm); mean / (cγα·b) = {:.4}", mean / kb);
            if let (true, Some(cgb)) = (helical, cg_beta) {
                println!("                          (ISO's cγβ = 0.85·cγα = {cgb:.4} N/(mm·µm) is the face load factor's stiffness, not compared)");
            }
        }
        None => println!(
            "ISO 6336-1 cγα·b          not available: {:?}",
            report.stiffness
        ),
    }
    if let Some(path) = &a.out {
        cycle_table(&cycle).write(path)?;
        super::wrote(
            &format!("the stiffness cycle ({})", table::format_of(path)),
            path,
        );
    }
    if let Some(path) = &a.plot {
        let title = format!(
            "Mesh stiffness over one mesh cycle: {} (z {}/{}, m {} mm)",
            resolved.name, case.case.pair.z1, case.case.pair.z2, case.case.pair.module_mm
        );
        let iso_kb = iso.map(|(_, kb)| kb);
        plot_cycle(path, &cycle, &title, helical, harmonics, mean, iso_kb)?;
        super::wrote("the stiffness plot (SVG)", path);
    }
    Ok(())
}

/// The stiffness over one mesh cycle: from the geometry where the case derives it (each
/// loaded pair, the total, the transverse section of a helical pair), else the case's series;
/// beside it the Fourier fit the FMU gets (`k_mean_fmu`, `k_cos`, `k_sin`, N/m).
fn cycle(case: &LoadedCase, k_mean_fmu: f64, k_cos: &[f64], k_sin: &[f64]) -> Result<Cycle, Error> {
    Ok(match stiffness_spec(case)? {
        Some(spec) => {
            let curve = mesh_stiffness_curve(&spec, FOURIER_SAMPLES)?;
            let transverse = if spec.pair.helix_angle_deg > 0.0 {
                Some(transverse_curve(&spec, FOURIER_SAMPLES)?.total_n_per_m)
            } else {
                None
            };
            let pairs = curve
                .pairs_n_per_m
                .iter()
                .enumerate()
                .filter(|(_, k)| k.iter().any(|&v| v > 0.0))
                .map(|(j, k)| (j, k.clone()))
                .collect();
            let fit = curve
                .psi_rad
                .iter()
                .map(|&psi| eval(k_mean_fmu, k_cos, k_sin, psi))
                .collect();
            Cycle {
                psi_rad: curve.psi_rad,
                pairs,
                total: curve.total_n_per_m,
                fit,
                deflection_m: curve.deflection_m,
                transverse,
                derived: true,
            }
        }
        None => {
            let psi_rad: Vec<f64> = (0..FOURIER_SAMPLES)
                .map(|i| 2.0 * PI * i as f64 / FOURIER_SAMPLES as f64)
                .collect();
            let fit: Vec<f64> = psi_rad
                .iter()
                .map(|&psi| eval(k_mean_fmu, k_cos, k_sin, psi))
                .collect();
            Cycle {
                psi_rad,
                pairs: Vec::new(),
                total: fit.clone(),
                fit,
                deflection_m: None,
                transverse: None,
                derived: false,
            }
        }
    })
}

/// The stiffness plot: each pair, the total, the fit, the mean and ISO's cγα·b (N/m) over ψ.
fn plot_cycle(
    path: &std::path::Path,
    cycle: &Cycle,
    title: &str,
    helical: bool,
    harmonics: usize,
    mean: f64,
    iso_kb: Option<f64>,
) -> Result<(), Error> {
    let to_n_per_um = 1e-6;
    let pts = |k: &[f64]| {
        cycle
            .psi_rad
            .iter()
            .zip(k)
            .map(|(&p, &k)| (p, k * to_n_per_um))
            .collect::<Vec<_>>()
    };
    let mut series: Vec<Series> = cycle
        .pairs
        .iter()
        .enumerate()
        .map(|(n, (j, k))| {
            Series::new(
                if helical {
                    format!("pair {j} (front face at s = (ψ/2π + {j})·pb from A)")
                } else {
                    format!("pair {j} (at s = (ψ/2π + {j})·pb from A)")
                },
                pts(k),
                PAIR_COLORS[n % PAIR_COLORS.len()],
                // A helical mesh has more pairs than colours: the next three dashed.
                if n < PAIR_COLORS.len() {
                    Style::Line(1)
                } else {
                    Style::Dashed(1)
                },
            )
        })
        .collect();
    if let Some(t) = &cycle.transverse {
        series.push(Series::new(
            "transverse section alone (slices in phase, spur-like)",
            pts(t),
            PALETTE[6],
            Style::Dashed(1),
        ));
    }
    if cycle.derived {
        series.push(Series::new(
            if helical {
                "total k(ψ), helical (thin slice)"
            } else {
                "total k(ψ), potential energy"
            },
            pts(&cycle.total),
            PALETTE[7],
            Style::Line(2),
        ));
    }
    series.push(Series::new(
        format!("Fourier fit, {harmonics} harmonics (FMU)"),
        pts(&cycle.fit),
        PALETTE[1],
        Style::Dashed(2),
    ));
    let flat = |v: f64| vec![(0.0, v * to_n_per_um), (2.0 * PI, v * to_n_per_um)];
    series.push(Series::new(
        format!("mean {:.2} N/µm", mean * to_n_per_um),
        flat(mean),
        PALETTE[0],
        Style::Dashed(1),
    ));
    if let Some(kb) = iso_kb {
        series.push(Series::new(
            format!("ISO 6336-1 cγα·b {:.2} N/µm", kb * to_n_per_um),
            flat(kb),
            PALETTE[3],
            Style::Dashed(1),
        ));
    }
    plot::xy_plot(
        path,
        title,
        "mesh phase ψ = z1·φ1 (rad)",
        "mesh stiffness k (N/µm)",
        &series,
    )?;
    Ok(())
}
