//! `gearkv run`: a time series of the co-simulation and the Hann-windowed spectrum of the
//! mesh force.

use std::path::{Path, PathBuf};

use clap::Args;
use plotters::prelude::*;

use super::{check_output, CaseArgs};
use crate::master::{simulate, Sample};
use crate::spectrum::{amplitude_spectrum, peak_between, Line};
use crate::Error;

#[derive(Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Simulated time, s [default: the case's simulation.run_time_s].
    #[arg(long)]
    pub stop: Option<f64>,
    /// Start of the spectrum's window, s [default: the second half of the run].
    #[arg(long)]
    pub spectrum_from: Option<f64>,
    /// Write the time series as CSV.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write the mesh-force spectrum as CSV.
    #[arg(long)]
    pub spectrum: Option<PathBuf>,
    /// Plot the time series and the spectrum (SVG).
    #[arg(long)]
    pub plot: Option<PathBuf>,
}

fn csv_error(path: &Path, e: impl std::fmt::Display) -> Error {
    Error::Usage(format!("{}: {e}", path.display()))
}

fn write_series(path: &Path, samples: &[Sample]) -> Result<(), Error> {
    let mut w = csv::Writer::from_path(path).map_err(|e| csv_error(path, e))?;
    w.write_record([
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
    ])
    .map_err(|e| csv_error(path, e))?;
    for s in samples {
        let row = [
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
            f64::from(s.contact_state),
            s.tau1,
            s.tau2,
        ];
        w.write_record(row.iter().map(|v| v.to_string()))
            .map_err(|e| csv_error(path, e))?;
    }
    w.flush().map_err(|e| Error::io(path, e))
}

fn write_spectrum(path: &Path, lines: &[Line]) -> Result<(), Error> {
    let mut w = csv::Writer::from_path(path).map_err(|e| csv_error(path, e))?;
    w.write_record(["frequency_hz", "mesh_force_amplitude_n"])
        .map_err(|e| csv_error(path, e))?;
    for l in lines {
        w.write_record([l.frequency_hz.to_string(), l.amplitude.to_string()])
            .map_err(|e| csv_error(path, e))?;
    }
    w.flush().map_err(|e| Error::io(path, e))
}

fn plot_error(e: impl std::fmt::Display) -> Error {
    Error::Usage(format!("plotting: {e}"))
}

fn range(values: impl Iterator<Item = f64> + Clone) -> (f64, f64) {
    let lo = values.clone().fold(f64::INFINITY, f64::min);
    let hi = values.fold(f64::NEG_INFINITY, f64::max);
    let pad = ((hi - lo) * 0.05).max(1e-9 * hi.abs().max(1.0));
    (lo - pad, hi + pad)
}

fn plot(
    path: &Path,
    title: &str,
    samples: &[Sample],
    lines: &[Line],
    mesh_hz: f64,
) -> Result<(), Error> {
    let root = SVGBackend::new(path, (1000, 1100)).into_drawing_area();
    root.fill(&WHITE).map_err(plot_error)?;
    let root = root.titled(title, ("sans-serif", 22)).map_err(plot_error)?;
    let panels = root.split_evenly((3, 1));
    let t_end = samples.last().map_or(1.0, |s| s.t);

    let (lo, hi) = range(samples.iter().flat_map(|s| [s.force_max, s.force_min]));
    let mut c = ChartBuilder::on(&panels[0])
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..t_end, lo..hi)
        .map_err(plot_error)?;
    c.configure_mesh()
        .x_desc("time (s)")
        .y_desc("mesh force (N)")
        .draw()
        .map_err(plot_error)?;
    c.draw_series(LineSeries::new(
        samples.iter().map(|s| (s.t, s.force_max)),
        RED.mix(0.6),
    ))
    .map_err(plot_error)?
    .label("max within step")
    .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED));
    c.draw_series(LineSeries::new(
        samples.iter().map(|s| (s.t, s.force_min)),
        BLUE.mix(0.6),
    ))
    .map_err(plot_error)?
    .label("min within step")
    .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLUE));
    c.draw_series(LineSeries::new(
        samples.iter().map(|s| (s.t, s.force)),
        BLACK,
    ))
    .map_err(plot_error)?
    .label("at step end")
    .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK));
    c.configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(plot_error)?;

    let rpm = 60.0 / (2.0 * std::f64::consts::PI);
    let (lo, hi) = range(samples.iter().flat_map(|s| [s.w1 * rpm, s.w2 * rpm]));
    let mut c = ChartBuilder::on(&panels[1])
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..t_end, lo..hi)
        .map_err(plot_error)?;
    c.configure_mesh()
        .x_desc("time (s)")
        .y_desc("speed (r/min)")
        .draw()
        .map_err(plot_error)?;
    c.draw_series(LineSeries::new(
        samples.iter().map(|s| (s.t, s.w1 * rpm)),
        RED,
    ))
    .map_err(plot_error)?
    .label("pinion")
    .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RED));
    c.draw_series(LineSeries::new(
        samples.iter().map(|s| (s.t, s.w2 * rpm)),
        BLUE,
    ))
    .map_err(plot_error)?
    .label("gear")
    .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLUE));
    c.configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(plot_error)?;

    let f_max = (6.0 * mesh_hz)
        .min(lines.last().map_or(1.0, |l| l.frequency_hz))
        .max(1.0);
    let shown: Vec<&Line> = lines.iter().filter(|l| l.frequency_hz <= f_max).collect();
    let a_max = shown
        .iter()
        .map(|l| l.amplitude)
        .fold(0.0, f64::max)
        .max(1e-12)
        * 1.1;
    let mut c = ChartBuilder::on(&panels[2])
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..f_max, 0.0..a_max)
        .map_err(plot_error)?;
    c.configure_mesh()
        .x_desc("frequency (Hz)")
        .y_desc("mesh force amplitude (N)")
        .draw()
        .map_err(plot_error)?;
    c.draw_series(LineSeries::new(
        shown.iter().map(|l| (l.frequency_hz, l.amplitude)),
        BLACK,
    ))
    .map_err(plot_error)?
    .label("Hann-windowed spectrum")
    .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], BLACK));
    let mut k = 1.0;
    while k * mesh_hz <= f_max {
        c.draw_series(LineSeries::new(
            [(k * mesh_hz, 0.0), (k * mesh_hz, a_max)],
            GREEN.mix(0.4),
        ))
        .map_err(plot_error)?;
        k += 1.0;
    }
    c.configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(plot_error)?;
    root.present().map_err(plot_error)
}

pub fn run(a: RunArgs) -> Result<(), Error> {
    for (p, flag) in [
        (&a.out, "--out"),
        (&a.spectrum, "--spectrum"),
        (&a.plot, "--plot"),
    ] {
        check_output(p, flag)?;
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
    let from = a.spectrum_from.unwrap_or(0.5 * stop);
    if !(from.is_finite() && (0.0..stop).contains(&from)) {
        return Err(Error::Usage(format!(
            "--spectrum-from {from}: must be in [0, {stop}) s"
        )));
    }
    let fmu = a.case.fmu()?;
    let nominal = case.resolve()?.nominal;
    let (samples, h) = simulate(&fmu, &case, stop)?;
    let window: Vec<f64> = samples
        .iter()
        .filter(|s| s.t > from)
        .map(|s| s.force)
        .collect();
    let lines = amplitude_spectrum(&window, h);
    if let Some(p) = &a.out {
        write_series(p, &samples)?;
    }
    if let Some(p) = &a.spectrum {
        write_spectrum(p, &lines)?;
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
        )?;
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
