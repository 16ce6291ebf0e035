//! Plots (SVG via plotters): shared helpers for x–y line plots with units, legends and titles,
//! the mesh-stiffness plot of `gearkv stiffness`, and the Kv sweep with the standards' curves.
//!
//! Only SVG is written: the workspace's plotters has the SVG backend alone, and its bitmap
//! backend would need a TrueType font stack (font-kit with fontconfig/freetype system libraries)
//! to draw any text, so a `.png` path is refused with a message saying so.
//!
//! For further plots (time series, spectra) build a [`Series`] list and call [`xy_plot`], or
//! use [`open_svg`], [`padded_range`] and [`draw_series`] for a custom chart.

use std::ops::Range;
use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

pub use plotters::chart::SeriesLabelPosition;

use crate::standards::StandardsPoint;
use crate::Error;

/// Plot size in pixels.
pub const SIZE: (u32, u32) = (1000, 640);

/// Line colours in order (colour-blind safe Okabe–Ito palette).
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),   // blue
    RGBColor(213, 94, 0),    // vermillion
    RGBColor(0, 158, 115),   // bluish green
    RGBColor(204, 121, 167), // reddish purple
    RGBColor(230, 159, 0),   // orange
    RGBColor(86, 180, 233),  // sky blue
    RGBColor(240, 228, 66),  // yellow
    RGBColor(0, 0, 0),       // black
];

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Style {
    /// Solid line of this width (px).
    Line(u32),
    /// Dashed line of this width (px).
    Dashed(u32),
    /// Circles of this radius (px) joined by a thin line.
    LinePoints(u32),
    /// Circles of this radius (px).
    Points(u32),
}

/// One named curve. Points with a non-finite coordinate split the curve (a gap), so a quantity
/// that is undefined over part of the range is drawn only where it is defined.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend entry (empty: no entry).
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
    pub style: Style,
}

impl Series {
    pub fn new(
        label: impl Into<String>,
        points: Vec<(f64, f64)>,
        color: RGBColor,
        style: Style,
    ) -> Self {
        Series {
            label: label.into(),
            points,
            color,
            style,
        }
    }
}

fn plot_error(path: &Path, e: impl std::fmt::Display) -> Error {
    Error::Plot {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// Rejects a plot path this build cannot write (anything but `.svg`) or whose folder does not
/// exist, before any work is done.
pub fn check_plot_path(path: &Path) -> Result<(), Error> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("svg") => {}
        Some("png") => {
            return Err(plot_error(
                path,
                "PNG is not available in this build (plotters' bitmap backend needs system font libraries to draw text); use a .svg path",
            ))
        }
        _ => return Err(plot_error(path, "the plot file must end in .svg")),
    }
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    if !dir.is_dir() {
        return Err(plot_error(
            path,
            format!("the folder {} does not exist", dir.display()),
        ));
    }
    Ok(())
}

/// An SVG drawing area of [`SIZE`] at `path` (checked by [`check_plot_path`]), white.
pub fn open_svg(path: &Path) -> Result<DrawingArea<SVGBackend<'_>, Shift>, Error> {
    check_plot_path(path)?;
    let root = SVGBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
    Ok(root)
}

/// The range of the finite `values` widened by `pad` of its span on both sides (a unit span
/// around a constant; 0…1 if there are none).
pub fn padded_range(values: impl IntoIterator<Item = f64>, pad: f64) -> Range<f64> {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if !lo.is_finite() {
        return 0.0..1.0;
    }
    let span = hi - lo;
    if span <= f64::EPSILON * hi.abs().max(1.0) {
        let half = 0.5 * lo.abs().max(1.0) * if lo == 0.0 { 1.0 } else { 0.1 };
        return (lo - half)..(hi + half);
    }
    (lo - pad * span)..(hi + pad * span)
}

/// The runs of consecutive points whose coordinates are all finite.
fn finite_runs(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let mut runs = vec![Vec::new()];
    for &(x, y) in points {
        if x.is_finite() && y.is_finite() {
            runs.last_mut().expect("non-empty").push((x, y));
        } else if !runs.last().expect("non-empty").is_empty() {
            runs.push(Vec::new());
        }
    }
    runs.retain(|r| !r.is_empty());
    runs
}

type Chart<'a, 'b> = ChartContext<
    'a,
    SVGBackend<'b>,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// Draws `series` on `chart` with legend entries (one per labelled series).
pub fn draw_series<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    path: &Path,
    series: &[Series],
) -> Result<(), Error> {
    let err = |e| plot_error(path, e);
    for s in series {
        let color = s.color;
        let runs = finite_runs(&s.points);
        if runs.is_empty() && !s.label.is_empty() {
            // Keep the legend entry, saying there is nothing to draw.
            chart
                .draw_series(std::iter::empty::<Circle<(f64, f64), u32>>())
                .map_err(err)?
                .label(format!("{}: none in this range", s.label))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(1))
                });
        }
        for (i, run) in runs.into_iter().enumerate() {
            let annotation = match s.style {
                Style::Line(w) => chart
                    .draw_series(LineSeries::new(run, color.stroke_width(w)))
                    .map_err(err)?,
                Style::Dashed(w) => chart
                    .draw_series(DashedLineSeries::new(run, 8, 5, color.stroke_width(w)))
                    .map_err(err)?,
                Style::LinePoints(r) => {
                    chart
                        .draw_series(LineSeries::new(run.clone(), color.stroke_width(1)))
                        .map_err(err)?;
                    chart
                        .draw_series(run.into_iter().map(|p| Circle::new(p, r, color.filled())))
                        .map_err(err)?
                }
                Style::Points(r) => chart
                    .draw_series(run.into_iter().map(|p| Circle::new(p, r, color.filled())))
                    .map_err(err)?,
            };
            if i == 0 && !s.label.is_empty() {
                let style = s.style;
                annotation
                    .label(s.label.clone())
                    .legend(move |(x, y)| match style {
                        Style::Points(r) | Style::LinePoints(r) => {
                            Circle::new((x + 10, y), r, color.filled()).into_dyn()
                        }
                        Style::Line(w) | Style::Dashed(w) => {
                            PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(w))
                                .into_dyn()
                        }
                    });
            }
        }
    }
    Ok(())
}

fn draw_legend<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    path: &Path,
    position: SeriesLabelPosition,
) -> Result<(), Error> {
    chart
        .configure_series_labels()
        .position(position)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 15))
        .draw()
        .map_err(|e| plot_error(path, e))
}

/// An x–y line chart of `series` on `area` (a whole plot or one panel of it), with axis
/// descriptions (give the unit, e.g. "time (s)"), an optional caption and a legend at
/// `legend`. The axes span the series' points (y padded by 8 %).
#[allow(clippy::too_many_arguments)]
pub fn xy_panel(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    path: &Path,
    caption: Option<&str>,
    x_desc: &str,
    y_desc: &str,
    series: &[Series],
    legend: SeriesLabelPosition,
) -> Result<(), Error> {
    let err = |e| plot_error(path, e);
    let xs = padded_range(
        series.iter().flat_map(|s| s.points.iter().map(|p| p.0)),
        0.0,
    );
    let ys = padded_range(
        series.iter().flat_map(|s| s.points.iter().map(|p| p.1)),
        0.08,
    );
    let mut builder = ChartBuilder::on(area);
    if let Some(c) = caption {
        builder.caption(c, ("sans-serif", 22));
    }
    let mut chart = builder
        .margin(15)
        .x_label_area_size(50)
        .y_label_area_size(85)
        .build_cartesian_2d(xs, ys)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .axis_desc_style(("sans-serif", 17))
        .label_style(("sans-serif", 14))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(err)?;
    draw_series(&mut chart, path, series)?;
    draw_legend(&mut chart, path, legend)
}

/// An x–y line plot of `series` with axis descriptions (give the unit, e.g. "time (s)"),
/// a title and a legend at `legend`, written to the SVG `path`.
pub fn xy_plot(
    path: &Path,
    title: &str,
    x_desc: &str,
    y_desc: &str,
    series: &[Series],
    legend: SeriesLabelPosition,
) -> Result<(), Error> {
    let root = open_svg(path)?;
    xy_panel(&root, path, Some(title), x_desc, y_desc, series, legend)?;
    root.present().map_err(|e| plot_error(path, e))
}

/// Stacked panels at `path` under one title, each drawn by [`xy_panel`]:
/// (x description, y description, series).
pub fn stacked_plot(
    path: &Path,
    title: &str,
    panels: &[(&str, &str, Vec<Series>)],
) -> Result<(), Error> {
    check_plot_path(path)?;
    let err = |e| plot_error(path, e);
    let height = SIZE.1 * 3 / 5 * panels.len().max(1) as u32;
    let root = SVGBackend::new(path, (SIZE.0, height)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let root = root.titled(title, ("sans-serif", 22)).map_err(err)?;
    for (area, (x_desc, y_desc, series)) in root.split_evenly((panels.len(), 1)).iter().zip(panels)
    {
        xy_panel(
            area,
            path,
            None,
            x_desc,
            y_desc,
            series,
            SeriesLabelPosition::UpperRight,
        )?;
    }
    root.present().map_err(err)
}

/// The Kv sweep: simulated Kv (points on a line) against pinion speed with ISO 6336-1 Method
/// B, Method C and AGMA 2001 beside it (each only where valid), vertical markers at fm = fe
/// and at ISO's resonance speed nE1, the speed in r/min on the bottom axis and N = fm/fe on
/// the top one (fm = z1·n1/60, fe = `mesh_natural_frequency_hz`). Writes SVG.
pub fn plot_kv_sweep(
    path: &Path,
    simulated: &[(f64, f64)],
    standards: &[StandardsPoint],
    mesh_natural_frequency_hz: f64,
    z1: u32,
    title: &str,
) -> Result<(), Error> {
    if !(mesh_natural_frequency_hz.is_finite() && mesh_natural_frequency_hz > 0.0) {
        return Err(plot_error(
            path,
            format!(
                "mesh natural frequency {mesh_natural_frequency_hz} Hz is not allowed: must be > 0"
            ),
        ));
    }
    if z1 == 0 {
        return Err(plot_error(path, "z1 = 0 is not allowed: must be >= 1"));
    }
    let root = open_svg(path)?;
    let err = |e| plot_error(path, e);
    let ratio_n = |rpm: f64| f64::from(z1) * rpm / 60.0 / mesh_natural_frequency_hz;
    let rpm_at_fe = 60.0 * mesh_natural_frequency_hz / f64::from(z1);
    // ISO's nE1 from any point: speed / N.
    let ne1 = standards
        .iter()
        .find(|p| p.speed_ratio_n > 0.0)
        .map(|p| p.speed_rpm / p.speed_ratio_n);

    let speeds = simulated
        .iter()
        .map(|p| p.0)
        .chain(standards.iter().map(|p| p.speed_rpm));
    let xs = padded_range(speeds, 0.02);
    let xs = xs.start.max(0.0)..xs.end;
    let kvs = simulated
        .iter()
        .map(|p| p.1)
        .chain(
            standards
                .iter()
                .flat_map(|p| [p.iso_b, p.iso_c, p.agma])
                .flatten(),
        )
        .chain([1.0]);
    let ys = padded_range(kvs, 0.08);
    let ys = ys.start.min(0.95)..ys.end;
    let n_range = ratio_n(xs.start)..ratio_n(xs.end);

    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 22))
        .margin(15)
        .x_label_area_size(50)
        .top_x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(xs.clone(), ys.clone())
        .map_err(err)?
        .set_secondary_coord(n_range, ys.clone());
    chart
        .configure_mesh()
        .x_desc("pinion speed n1 (r/min)")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_desc("dynamic factor Kv (1)")
        .axis_desc_style(("sans-serif", 17))
        .label_style(("sans-serif", 14))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()
        .map_err(err)?;
    chart
        .configure_secondary_axes()
        .x_desc(format!(
            "N = fm/fe (1), fe = {mesh_natural_frequency_hz:.0} Hz"
        ))
        .axis_desc_style(("sans-serif", 17))
        .label_style(("sans-serif", 14))
        .y_labels(0)
        .draw()
        .map_err(err)?;

    let per = |f: fn(&StandardsPoint) -> Option<f64>| {
        standards
            .iter()
            .map(|p| (p.speed_rpm, f(p).unwrap_or(f64::NAN)))
            .collect::<Vec<_>>()
    };
    let mut series = vec![
        Series::new(
            "ISO 6336-1 Method B",
            per(|p| p.iso_b),
            PALETTE[2],
            Style::Line(2),
        ),
        Series::new(
            "ISO 6336-1 Method C (where valid)",
            per(|p| p.iso_c),
            PALETTE[4],
            Style::Dashed(2),
        ),
        Series::new(
            "AGMA 2001 (where valid)",
            per(|p| p.agma),
            PALETTE[1],
            Style::Dashed(2),
        ),
        Series::new(
            "simulated (GearMesh.fmu)",
            simulated.to_vec(),
            PALETTE[0],
            Style::LinePoints(3),
        ),
    ];
    let vertical = |x: f64| vec![(x, ys.start), (x, ys.end)];
    if xs.contains(&rpm_at_fe) {
        series.push(Series::new(
            format!("fm = fe ({rpm_at_fe:.0} r/min)"),
            vertical(rpm_at_fe),
            PALETTE[7],
            Style::Dashed(1),
        ));
    }
    if let Some(ne1) = ne1.filter(|n| xs.contains(n)) {
        series.push(Series::new(
            format!("ISO nE1 = {ne1:.0} r/min"),
            vertical(ne1),
            PALETTE[3],
            Style::Dashed(1),
        ));
    }
    draw_series(&mut chart, path, &series)?;
    draw_legend(&mut chart, path, SeriesLabelPosition::UpperLeft)?;
    root.present().map_err(err)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_split_at_gaps() {
        let r = finite_runs(&[
            (0.0, 1.0),
            (1.0, f64::NAN),
            (2.0, 2.0),
            (3.0, 3.0),
            (4.0, f64::INFINITY),
        ]);
        assert_eq!(r, vec![vec![(0.0, 1.0)], vec![(2.0, 2.0), (3.0, 3.0)]]);
        assert_eq!(padded_range([1.0, 3.0], 0.5), 0.0..4.0);
        assert_eq!(padded_range([f64::NAN], 0.5), 0.0..1.0);
        let c = padded_range([2.0, 2.0], 0.1);
        assert!(c.start < 2.0 && c.end > 2.0);
    }

    #[test]
    fn the_sweep_plot_has_both_speed_axes_and_a_legend() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sweep.svg");
        let standards: Vec<StandardsPoint> = (1..=10)
            .map(|i| StandardsPoint {
                speed_rpm: 6000.0 * f64::from(i),
                speed_ratio_n: 0.1 * f64::from(i),
                iso_b: Some(1.0 + 0.05 * f64::from(i)),
                iso_b_range: None,
                iso_c: (i < 5).then_some(1.1),
                agma: None,
            })
            .collect();
        let simulated = [(12_000.0, 1.05), (30_000.0, 1.3), (54_600.0, 1.2)];
        plot_kv_sweep(
            &path,
            &simulated,
            &standards,
            9002.7,
            20,
            "Kv against speed",
        )
        .unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        for text in [
            "pinion speed n1 (r/min)",
            "N = fm/fe",
            "dynamic factor Kv",
            "Method B",
            "Method C",
            "simulated",
            "Kv against speed",
            "fm = fe",
        ] {
            assert!(svg.contains(text), "{text} missing");
        }
        let png = dir.path().join("sweep.png");
        let e = plot_kv_sweep(&png, &simulated, &standards, 9002.7, 20, "t").unwrap_err();
        assert!(e.to_string().contains(".svg"), "{e}");
        assert!(plot_kv_sweep(&path, &simulated, &standards, 0.0, 20, "t").is_err());
    }
}
