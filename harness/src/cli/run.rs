//! `gearkv run`: a time series of the co-simulation and the Hann-windowed spectrum of the
//! mesh force.

use std::path::{Path, PathBuf};

use clap::Args;

use super::{check_output, CaseArgs};
use crate::case_run::{simulate, Sample};
use crate::plot::{stacked_plot, Series, Style, PALETTE};
use crate::spectrum::{aliased_harmonics, amplitude_spectrum, peak_between, Line};
use crate::table::{self, Cell, Table};
use crate::Error;

#[derive(Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Simulated time, s [default: the case's simulation.run_time_s].
    #[arg(long, allow_negative_numbers = true)]
    pub stop: Option<f64>,
    /// Start of the steady part (means and spectrum), s [default: 0.05 s after the
    /// drivetrain's STEP ramps end (a run-up case), else the second half of the run].
    #[arg(long, allow_negative_numbers = true)]
    pub spectrum_from: Option<f64>,
    /// Write the time series: Parquet for a `.parquet` file, else CSV.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write the mesh-force spectrum: Parquet for a `.parquet` file, else CSV.
    #[arg(long)]
    pub spectrum: Option<PathBuf>,
    /// Plot the time series and the spectrum (SVG).
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

/// The time series as a table (CSV or Parquet by the file's extension).
fn series_table(samples: &[Sample]) -> Table {
    let columns = [
        "time_s",
        "phi1_rad",
        "w1_rad_s",
        "phi2_rad",
        "w2_rad_s",
        "mesh_force_n",
        "mesh_force_max_n",
        "mesh_force_min_n",
        "dte_m",
        "mesh_stiffness_n_per_m",
        "contact_state",
        "tau1_nm",
        "tau2_nm",
    ]
    .map(String::from)
    .to_vec();
    let rows = samples.iter().map(|s| {
        let mut row: Vec<Cell> = [
            s.t,
            s.phi1,
            s.w1,
            s.phi2,
            s.w2,
            s.force,
            s.force_max,
            s.force_min,
            s.dte,
            s.stiffness,
        ]
        .map(Cell::Real)
        .to_vec();
        row.push(Cell::Int(i64::from(s.contact_state)));
        row.extend([Cell::Real(s.tau1), Cell::Real(s.tau2)]);
        row
    });
    Table {
        columns,
        rows: rows.collect(),
    }
}

/// The mesh-force spectrum as a table.
fn spectrum_table(lines: &[Line]) -> Table {
    Table::reals(
        vec!["frequency_hz".into(), "mesh_force_amplitude_n".into()],
        lines.iter().map(|l| vec![l.frequency_hz, l.amplitude]),
    )
}

/// Mesh harmonics the spectrum panel shows.
const SHOWN_HARMONICS: u32 = 6;

/// Columns of a decimated time series: about one per pixel of the chart.
const ENVELOPE_BINS: usize = 800;

fn plot(
    path: &Path,
    title: &str,
    samples: &[Sample],
    lines: &[Line],
    mesh_hz: f64,
    h: f64,
    aliases: &[(u32, f64)],
) -> Result<(), Error> {
    // A series denser than the plot's pixel columns is drawn as its envelope (`band`: the
    // extremes of each column) or its column means (`slow`), not as a solid block.
    #[derive(Clone, Copy)]
    enum Dense {
        Upper,
        Lower,
        Band,
        Slow,
    }
    let series = |label: &str, color: usize, dense: Dense, f: &dyn Fn(&Sample) -> f64| {
        let points: Vec<(f64, f64)> = samples.iter().map(|s| (s.t, f(s))).collect();
        let line =
            |label: String, points| Series::new(label, points, PALETTE[color], Style::Line(1));
        match crate::plot::envelope(&points, ENVELOPE_BINS) {
            None => vec![line(label.to_string(), points)],
            Some(e) => match dense {
                Dense::Upper => vec![line(format!("{label} (highest per column)"), e.upper)],
                Dense::Lower => vec![line(format!("{label} (lowest per column)"), e.lower)],
                Dense::Slow => vec![line(format!("{label} (mean per column)"), e.mean)],
                Dense::Band => vec![
                    line(format!("{label} (band per column)"), e.upper),
                    line(String::new(), e.lower),
                ],
            },
        }
    };
    let rpm = 60.0 / (2.0 * std::f64::consts::PI);
    let nyquist = 0.5 / h;
    let f_max = (f64::from(SHOWN_HARMONICS) * mesh_hz)
        .min(lines.last().map_or(1.0, |l| l.frequency_hz))
        .max(1.0);
    let shown: Vec<(f64, f64)> = lines
        .iter()
        .filter(|l| l.frequency_hz <= f_max)
        .map(|l| (l.frequency_hz, l.amplitude))
        .collect();
    let a_max = shown.iter().map(|p| p.1).fold(0.0, f64::max);
    // The mesh harmonics as vertical lines, separated by non-finite points (gaps).
    let harmonics: Vec<(f64, f64)> = (1..)
        .map(|k| f64::from(k) * mesh_hz)
        .take_while(|f| *f <= f_max)
        .flat_map(|f| [(f, 0.0), (f, a_max), (f64::NAN, f64::NAN)])
        .collect();
    let markers = |fs: &mut dyn Iterator<Item = f64>| -> Vec<(f64, f64)> {
        fs.flat_map(|f| [(f, 0.0), (f, a_max), (f64::NAN, f64::NAN)])
            .collect()
    };
    let mut spectrum = vec![
        Series::new("Hann-windowed spectrum", shown, PALETTE[7], Style::Line(1)),
        Series::new(
            "mesh frequency and harmonics",
            harmonics,
            PALETTE[2],
            Style::Dashed(1),
        ),
    ];
    if !aliases.is_empty() {
        spectrum.push(Series::new(
            format!(
                "Nyquist limit {:.1} kHz (communication step)",
                nyquist / 1e3
            ),
            markers(&mut std::iter::once(nyquist)),
            PALETTE[1],
            Style::Line(2),
        ));
        spectrum.push(Series::new(
            "aliases of harmonics above it (not physical)",
            markers(&mut aliases.iter().map(|a| a.1).filter(|f| *f <= f_max)),
            PALETTE[3],
            Style::Dashed(1),
        ));
    }
    let panels = [
        (
            "time (s)",
            "mesh force (N)",
            [
                series("max within step", 1, Dense::Upper, &|s| s.force_max),
                series("min within step", 0, Dense::Lower, &|s| s.force_min),
                series("at step end", 7, Dense::Slow, &|s| s.force),
            ]
            .concat(),
        ),
        (
            "time (s)",
            "speed (r/min)",
            [
                series("pinion", 1, Dense::Band, &|s| s.w1 * rpm),
                series("gear", 0, Dense::Band, &|s| s.w2 * rpm),
            ]
            .concat(),
        ),
        ("frequency (Hz)", "mesh force amplitude (N)", spectrum),
    ];
    stacked_plot(path, title, &panels)
}

pub fn run(a: RunArgs) -> Result<(), Error> {
    check_output(&a.out, "--out")?;
    check_output(&a.spectrum, "--spectrum")?;
    if let Some(p) = &a.plot {
        crate::plot::check_plot_path(p)?;
    }
    let case = a.case.load()?;
    let stop = a
        .stop
        .or(case.case.simulation.run_time_s)
        .unwrap_or(case.case.simulation.max_time_s);
    if !(stop.is_finite() && stop > 0.0) {
        return Err(Error::Usage(format!(
            "--stop {stop}: the simulated time must be a number > 0 (s)"
        )));
    }
    let d = &case.case.drivetrain;
    // A run-up's steady part starts 0.05 s after its ramps end; otherwise the second half.
    let steady_from = if d.start == crate::case::Start::Ramp {
        d.speed_ramp_s[1].max(d.load_ramp_s[1]) + 0.05
    } else {
        0.5 * stop
    };
    let from = a.spectrum_from.unwrap_or(steady_from.min(0.9 * stop));
    if !(from.is_finite() && (0.0..stop).contains(&from)) {
        return Err(Error::Usage(format!(
            "--spectrum-from {from}: must be in [0, {stop}) s"
        )));
    }
    let fmu = a.case.fmu()?;
    let resolved = case.resolve()?;
    let nominal = resolved.nominal;
    // The excitation's harmonics of fm: the most of the stiffness and the TE series.
    let harmonics = ["k_harmonics", "te_harmonics"]
        .iter()
        .filter_map(|n| resolved.params.integers.iter().find(|(k, _)| k == n))
        .map(|(_, v)| u32::try_from(*v).unwrap_or(0))
        .max()
        .unwrap_or(1)
        .max(1);
    let (samples, h) = simulate(&fmu, &case, stop)?;
    let window: Vec<f64> = samples
        .iter()
        .filter(|s| s.t > from)
        .map(|s| s.force)
        .collect();
    let lines = amplitude_spectrum(&window, h);
    let aliases = aliased_harmonics(nominal.mesh_frequency_hz, harmonics, h);
    if let Some(&(k, _)) = aliases.first() {
        let at: Vec<String> = aliases
            .iter()
            .take(4)
            .map(|a| format!("{:.1}", a.1 / 1e3))
            .collect();
        eprintln!(
            "gearkv: warning: the {h} s communication step samples the mesh force up to the Nyquist limit {:.1} kHz; the excitation's harmonics {k}·fm to {harmonics}·fm lie above it and alias to {}{} kHz in the spectrum (lines there are not physical); a step of at most {:.2e} s (--set simulation.communication_step_s=…) resolves the harmonics up to {SHOWN_HARMONICS}·fm",
            0.5e-3 / h,
            at.join(", "),
            if aliases.len() > 4 { ", …" } else { "" },
            1.0 / (2.0 * f64::from(SHOWN_HARMONICS) * nominal.mesh_frequency_hz)
        );
    }
    if let Some(p) = &a.out {
        series_table(&samples).write(p)?;
        super::wrote(&format!("the time series ({})", table::format_of(p)), p);
    }
    if let Some(p) = &a.spectrum {
        spectrum_table(&lines).write(p)?;
        super::wrote(
            &format!("the mesh-force spectrum ({})", table::format_of(p)),
            p,
        );
    }
    if let Some(p) = &a.plot {
        plot(
            p,
            &format!(
                "{}: time series and mesh-force spectrum",
                case.case.case.name
            ),
            &samples,
            &lines,
            nominal.mesh_frequency_hz,
            h,
            &aliases,
        )?;
        super::wrote("the plot (SVG)", p);
    }
    let last = samples.last().expect("at least one step");
    let n = window.len().max(1) as f64;
    let mean_force = window.iter().sum::<f64>() / n;
    let w2_mean = samples
        .iter()
        .filter(|s| s.t > from)
        .map(|s| s.w2)
        .sum::<f64>()
        / n;
    println!(
        "simulated                 {stop} s in {} steps of {h} s",
        samples.len()
    );
    println!(
        "pinion / gear speed       {:.3} / {:.3} rad/s at the end ({:.2} / {:.2} deg/s)",
        last.w1,
        last.w2,
        last.w1.to_degrees(),
        last.w2.to_degrees()
    );
    println!(
        "mean gear speed           {:.3} deg/s from t = {from} s",
        w2_mean.to_degrees()
    );
    println!(
        "mean mesh force           {mean_force:.2} N from t = {from} s (static {:.2} N)",
        nominal.static_force_n
    );
    println!(
        "mesh frequency fm         {:.2} Hz",
        nominal.mesh_frequency_hz
    );
    if let Some(p) = peak_between(
        &lines,
        0.5 * nominal.mesh_frequency_hz,
        1.5 * nominal.mesh_frequency_hz,
    ) {
        println!(
            "strongest line near fm    {:.2} Hz, {:.3} N",
            p.frequency_hz, p.amplitude
        );
    }
    Ok(())
}
