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

use plotters::chart::MeshStyle;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::standards::StandardsPoint;
use crate::Error;

/// Plot size in pixels (the legend column included).
pub const SIZE: (u32, u32) = (1300, 640);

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

/// Draws `series` on `chart` (their legend goes in its own column, see [`draw_legend`]).
pub fn draw_series<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    path: &Path,
    series: &[Series],
) -> Result<(), Error> {
    let err = |e| plot_error(path, e);
    for s in series {
        let color = s.color;
        for run in finite_runs(&s.points) {
            match s.style {
                Style::Line(w) => chart
                    .draw_series(LineSeries::new(run, color.stroke_width(w)))
                    .map(drop),
                Style::Dashed(w) => chart
                    .draw_series(DashedLineSeries::new(run, 8, 5, color.stroke_width(w)))
                    .map(drop),
                Style::LinePoints(r) => {
                    chart
                        .draw_series(LineSeries::new(run.clone(), color.stroke_width(1)))
                        .map_err(err)?;
                    chart
                        .draw_series(run.into_iter().map(|p| Circle::new(p, r, color.filled())))
                        .map(drop)
                }
                Style::Points(r) => chart
                    .draw_series(run.into_iter().map(|p| Circle::new(p, r, color.filled())))
                    .map(drop),
            }
            .map_err(err)?;
        }
    }
    Ok(())
}

/// A long x-ordered series reduced to `bins` columns: the highest, lowest and mean point of
/// each column of consecutive points (at the column's mean x), so that a signal faster than a
/// pixel column is drawn as its envelope and its slow part instead of a solid block of lines.
#[derive(Debug, Clone, PartialEq)]
pub struct Envelope {
    pub upper: Vec<(f64, f64)>,
    pub lower: Vec<(f64, f64)>,
    pub mean: Vec<(f64, f64)>,
}

/// The [`Envelope`] of `points` in `bins` columns, or `None` when there are no more than two
/// points a column (drawn as they are) or a non-finite point (a gap, kept as it is).
pub fn envelope(points: &[(f64, f64)], bins: usize) -> Option<Envelope> {
    if bins == 0
        || points.len() <= 2 * bins
        || points.iter().any(|p| !(p.0.is_finite() && p.1.is_finite()))
    {
        return None;
    }
    let per = points.len().div_ceil(bins);
    let mut e = Envelope {
        upper: Vec::with_capacity(bins),
        lower: Vec::with_capacity(bins),
        mean: Vec::with_capacity(bins),
    };
    for chunk in points.chunks(per) {
        let n = chunk.len() as f64;
        let x = chunk.iter().map(|p| p.0).sum::<f64>() / n;
        let hi = chunk.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
        let lo = chunk.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
        e.upper.push((x, hi));
        e.lower.push((x, lo));
        e.mean.push((x, chunk.iter().map(|p| p.1).sum::<f64>() / n));
    }
    Some(e)
}

/// A series' legend entry ("…: none in this range" when it has no point to draw).
fn legend_label(s: &Series) -> String {
    if finite_runs(&s.points).is_empty() {
        format!("{}: none in this range", s.label)
    } else {
        s.label.clone()
    }
}

/// Width of the legend column beside a chart, px: room for the longest label (sans-serif at
/// 15 px averages under 8 px a character).
pub fn legend_width<'a>(series: impl IntoIterator<Item = &'a Series>) -> u32 {
    let longest = series
        .into_iter()
        .filter(|s| !s.label.is_empty())
        .map(|s| legend_label(s).chars().count())
        .max()
        .unwrap_or(0);
    (56 + 8 * longest as u32).clamp(140, 480)
}

/// Splits `area` into the chart (left) and a legend column (right), so that no legend ever
/// covers data.
fn with_legend_column<'a>(
    area: &DrawingArea<SVGBackend<'a>, Shift>,
    legend_px: u32,
) -> (
    DrawingArea<SVGBackend<'a>, Shift>,
    DrawingArea<SVGBackend<'a>, Shift>,
) {
    let width = area.dim_in_pixel().0;
    area.split_horizontally(width.saturating_sub(legend_px))
}

/// The legend of `series` in its own column `area`: one row per labelled series, its line or
/// marker beside its label, from the top.
fn draw_legend(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    path: &Path,
    series: &[Series],
) -> Result<(), Error> {
    let err = |e| plot_error(path, e);
    let font = ("sans-serif", 15).into_font();
    let mut y = 70;
    for s in series.iter().filter(|s| !s.label.is_empty()) {
        let c = s.color;
        let mid = y + 8;
        match s.style {
            Style::Line(w) => area
                .draw(&PathElement::new(
                    vec![(8, mid), (36, mid)],
                    c.stroke_width(w),
                ))
                .map_err(err)?,
            Style::Dashed(w) => {
                for x in [8, 22] {
                    area.draw(&PathElement::new(
                        vec![(x, mid), (x + 9, mid)],
                        c.stroke_width(w),
                    ))
                    .map_err(err)?;
                }
            }
            Style::LinePoints(r) | Style::Points(r) => area
                .draw(&Circle::new((22, mid), r, c.filled()))
                .map_err(err)?,
        }
        area.draw(&Text::new(legend_label(s), (44, y), font.clone()))
            .map_err(err)?;
        y += 24;
    }
    Ok(())
}

/// The mesh of every chart: axis descriptions in 17 px, labels in 14 px, light grey fine lines.
fn house_mesh<'m, 'a, 'b, X: Ranged, Y: Ranged, DB: DrawingBackend>(
    mesh: &'m mut MeshStyle<'a, 'b, X, Y, DB>,
) -> &'m mut MeshStyle<'a, 'b, X, Y, DB> {
    mesh.axis_desc_style(("sans-serif", 17))
        .label_style(("sans-serif", 14))
        .light_line_style(RGBColor(235, 235, 235))
}

/// Counts: whole ticks as integers, none between.
fn whole_ticks(y: &f64) -> String {
    if (y - y.round()).abs() < 1e-9 {
        format!("{y:.0}")
    } else {
        String::new()
    }
}

/// An x–y line chart of `series` on `area` (a whole plot or one panel of it), with axis
/// descriptions (give the unit, e.g. "time (s)"), an optional caption and the legend in a
/// column `legend_px` wide to the right ([`legend_width`]). The axes span the series' points
/// (y padded by 8 %).
#[allow(clippy::too_many_arguments)]
pub fn xy_panel(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    path: &Path,
    caption: Option<&str>,
    x_desc: &str,
    y_desc: &str,
    series: &[Series],
    legend_px: u32,
) -> Result<(), Error> {
    let (area, legend) = with_legend_column(area, legend_px);
    let err = |e| plot_error(path, e);
    let xs = padded_range(
        series.iter().flat_map(|s| s.points.iter().map(|p| p.0)),
        0.0,
    );
    let ys = padded_range(
        series.iter().flat_map(|s| s.points.iter().map(|p| p.1)),
        0.08,
    );
    let mut builder = ChartBuilder::on(&area);
    if let Some(c) = caption {
        builder.caption(c, ("sans-serif", 22));
    }
    let mut chart = builder
        .margin(15)
        .x_label_area_size(50)
        .y_label_area_size(85)
        .build_cartesian_2d(xs, ys)
        .map_err(err)?;
    house_mesh(&mut chart.configure_mesh())
        .x_desc(x_desc)
        .y_desc(y_desc)
        .draw()
        .map_err(err)?;
    draw_series(&mut chart, path, series)?;
    draw_legend(&legend, path, series)
}

/// An x–y line plot of `series` with axis descriptions (give the unit, e.g. "time (s)"),
/// a title and the legend beside the chart, written to the SVG `path`.
pub fn xy_plot(
    path: &Path,
    title: &str,
    x_desc: &str,
    y_desc: &str,
    series: &[Series],
) -> Result<(), Error> {
    let root = open_svg(path)?;
    xy_panel(
        &root,
        path,
        Some(title),
        x_desc,
        y_desc,
        series,
        legend_width(series),
    )?;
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
    // One legend width for all panels, so that their x axes line up.
    let legend_px = legend_width(panels.iter().flat_map(|p| &p.2));
    for (area, (x_desc, y_desc, series)) in root.split_evenly((panels.len(), 1)).iter().zip(panels)
    {
        xy_panel(area, path, None, x_desc, y_desc, series, legend_px)?;
    }
    root.present().map_err(err)
}

/// The Kv sweep: simulated Kv (points on a line; further simulated variants `compare`,
/// each labelled, beside it) against input speed with ISO 6336-1 Method B, Method C and AGMA 2001
/// beside it (each only where valid), vertical markers at fm = fe and at ISO's resonance speed
/// nE1, the speed in r/min on the bottom axis and N = fm/fe on the top one (fm = order·n1/60
/// with `mesh_order` the mesh cycles per input revolution, z1 for stage 1;
/// fe = `mesh_natural_frequency_hz`, the mesh mode of the linearised train, the same figure
/// `gearkv kv` prints). Writes SVG.
pub fn plot_kv_sweep(
    path: &Path,
    simulated: &[(f64, f64)],
    compare: &[(&str, &[(f64, f64)])],
    standards: &[StandardsPoint],
    mesh_natural_frequency_hz: f64,
    mesh_order: f64,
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
    if !(mesh_order.is_finite() && mesh_order > 0.0) {
        return Err(plot_error(
            path,
            format!("mesh order {mesh_order} is not allowed: must be > 0"),
        ));
    }
    let root = open_svg(path)?;
    let err = |e| plot_error(path, e);
    let root = root.titled(title, ("sans-serif", 22)).map_err(err)?;
    let ratio_n = |rpm: f64| mesh_order * rpm / 60.0 / mesh_natural_frequency_hz;
    let rpm_at_fe = 60.0 * mesh_natural_frequency_hz / mesh_order;
    // ISO's nE1 from any point: speed / N.
    let ne1 = standards
        .iter()
        .find(|p| p.speed_ratio_n > 0.0)
        .map(|p| p.speed_rpm / p.speed_ratio_n);

    let compared: Vec<(f64, f64)> = compare.iter().flat_map(|c| c.1.iter().copied()).collect();
    let speeds = simulated
        .iter()
        .chain(&compared)
        .map(|p| p.0)
        .chain(standards.iter().map(|p| p.speed_rpm));
    let xs = padded_range(speeds, 0.02);
    let xs = xs.start.max(0.0)..xs.end;
    let kvs = simulated
        .iter()
        .chain(&compared)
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
    // The variants in the colours the standards and markers leave most distinct first.
    const VARIANT_COLOURS: [usize; 6] = [3, 5, 1, 6, 2, 4];
    for (i, (label, points)) in compare.iter().enumerate() {
        series.push(Series::new(
            *label,
            points.to_vec(),
            PALETTE[VARIANT_COLOURS[i % VARIANT_COLOURS.len()]],
            Style::LinePoints(3),
        ));
    }
    let vertical = |x: f64| vec![(x, ys.start), (x, ys.end)];
    if xs.contains(&rpm_at_fe) {
        series.push(Series::new(
            format!("fm = fe, the mesh mode ({rpm_at_fe:.0} r/min)"),
            vertical(rpm_at_fe),
            PALETTE[7],
            Style::Dashed(1),
        ));
    }
    if let Some(ne1) = ne1.filter(|n| xs.contains(n)) {
        series.push(Series::new(
            format!("ISO nE1 = {ne1:.0} r/min (ISO's reduced mass and cγα)"),
            vertical(ne1),
            PALETTE[3],
            Style::Dashed(1),
        ));
    }
    let (area, legend) = with_legend_column(&root, legend_width(&series));
    let mut chart = ChartBuilder::on(&area)
        .margin(15)
        .x_label_area_size(50)
        .top_x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(xs.clone(), ys.clone())
        .map_err(err)?
        .set_secondary_coord(n_range, ys.clone());
    house_mesh(&mut chart.configure_mesh())
        .x_desc("input speed n1, the stage-1 pinion's (r/min)")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_desc("dynamic factor Kv (1)")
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

    draw_series(&mut chart, path, &series)?;
    draw_legend(&legend, path, &series)?;
    root.present().map_err(err)
}

/// A histogram of `values` (√n bins, at most 40) with the median, 5 % and 95 % of `band` as
/// vertical lines, written to the SVG `path`.
pub fn histogram(
    path: &Path,
    title: &str,
    x_desc: &str,
    values: &[f64],
    band: &crate::study::Band,
    marks: &[(String, f64)],
) -> Result<(), Error> {
    let err = |e| plot_error(path, e);
    let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    if finite.is_empty() {
        return Err(plot_error(path, "no finite value to plot"));
    }
    // Bins over the data; the axis also spans the marks.
    let data = padded_range(finite.iter().copied(), 0.05);
    // A margin beyond the last bar (and mark), so that neither sits on the frame.
    let xs = marks.iter().fold(data.clone(), |r, m| {
        r.start.min(m.1 - 0.02 * (r.end - r.start))..r.end.max(m.1)
    });
    let xs = xs.start..xs.end + 0.02 * (xs.end - xs.start);
    let bins = ((finite.len() as f64).sqrt().ceil() as usize).clamp(5, 40);
    let width = (data.end - data.start) / bins as f64;
    let mut counts = vec![0u32; bins];
    for v in &finite {
        let i = (((v - data.start) / width) as usize).min(bins - 1);
        counts[i] += 1;
    }
    let top = f64::from(*counts.iter().max().expect("bins")) * 1.1;
    let root = open_svg(path)?;
    let root = root.titled(title, ("sans-serif", 22)).map_err(err)?;
    let vertical = |x: f64| vec![(x, 0.0), (x, top)];
    let markers = vec![
        Series::new(
            format!("5 % {:.4}", band.p05),
            vertical(band.p05),
            PALETTE[2],
            Style::Dashed(2),
        ),
        Series::new(
            format!("median {:.4}", band.median),
            vertical(band.median),
            PALETTE[1],
            Style::Line(2),
        ),
        Series::new(
            format!("95 % {:.4}", band.p95),
            vertical(band.p95),
            PALETTE[2],
            Style::Dashed(2),
        ),
    ]
    .into_iter()
    .chain(marks.iter().enumerate().map(|(i, (label, x))| {
        Series::new(
            format!("{label} {x:.4}"),
            vertical(*x),
            PALETTE[(4 + i) % PALETTE.len()],
            Style::Dashed(3),
        )
    }))
    .collect::<Vec<_>>();
    let bars_label = Series::new(
        format!("{} pairs, {bins} bins", finite.len()),
        vec![(band.median, 0.0)],
        PALETTE[0],
        Style::Line(8),
    );
    let legend_series: Vec<Series> = std::iter::once(bars_label).chain(markers.clone()).collect();
    let (area, legend) = with_legend_column(&root, legend_width(&legend_series));
    let mut chart = ChartBuilder::on(&area)
        .margin(15)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(xs.clone(), 0.0..top)
        .map_err(err)?;
    house_mesh(&mut chart.configure_mesh())
        .x_desc(x_desc)
        .y_desc("pairs (1)")
        .y_label_formatter(&whole_ticks)
        .draw()
        .map_err(err)?;
    let bars = |style: ShapeStyle| {
        counts.iter().enumerate().map(move |(i, &c)| {
            let x0 = data.start + i as f64 * width;
            Rectangle::new([(x0, 0.0), (x0 + width, f64::from(c))], style)
        })
    };
    chart
        .draw_series(bars(PALETTE[0].mix(0.7).filled()))
        .map_err(err)?;
    // White edges keep neighbouring bars apart.
    chart
        .draw_series(bars(WHITE.stroke_width(1)))
        .map_err(err)?;
    draw_series(&mut chart, path, &markers)?;
    draw_legend(&legend, path, &legend_series)?;
    root.present().map_err(err)
}

/// A tolerance study over speed: the median Kv and its 5–95 % band against pinion speed,
/// written to the SVG `path`.
pub fn band_over_speed(
    path: &Path,
    title: &str,
    summary: &[crate::study::SpeedSummary],
) -> Result<(), Error> {
    let line = |label: &str, f: fn(&crate::study::SpeedSummary) -> f64, color, style| {
        Series::new(
            label,
            summary.iter().map(|s| (s.speed_rpm, f(s))).collect(),
            color,
            style,
        )
    };
    xy_plot(
        path,
        title,
        "pinion speed n1 (r/min)",
        "dynamic factor Kv (1)",
        &[
            line("95 %", |s| s.kv.p95, PALETTE[2], Style::Dashed(2)),
            line("median", |s| s.kv.median, PALETTE[1], Style::LinePoints(3)),
            line("5 %", |s| s.kv.p05, PALETTE[2], Style::Dashed(2)),
        ],
    )
}

/// Sobol indices as horizontal bars, one row per group of inputs: the first-order index and
/// the total effect side by side with their 95 % intervals, written to the SVG `path`.
pub fn sensitivity_bars(
    path: &Path,
    title: &str,
    groups: &[crate::study::GroupSensitivity],
) -> Result<(), Error> {
    let err = |e| plot_error(path, e);
    let n = groups.len();
    let hi = groups
        .iter()
        .map(|g| {
            (g.indices.total + g.indices.total_ci95)
                .max(g.indices.first_order + g.indices.first_order_ci95)
        })
        .fold(0.1, f64::max)
        .min(1.5);
    let lo = groups
        .iter()
        .map(|g| (g.indices.first_order - g.indices.first_order_ci95).min(0.0))
        .fold(0.0, f64::min)
        .max(-0.5);
    let root = open_svg(path)?;
    let root = root.titled(title, ("sans-serif", 20)).map_err(err)?;
    let keys = [
        Series::new(
            "first order S (alone)",
            vec![(0.0, 0.0)],
            PALETTE[0],
            Style::Line(10),
        ),
        Series::new(
            "total effect S_T (with interactions)",
            vec![(0.0, 0.0)],
            PALETTE[1],
            Style::Line(10),
        ),
        Series::new(
            "95 % bootstrap interval",
            vec![(0.0, 0.0)],
            PALETTE[7],
            Style::Line(1),
        ),
    ];
    let (area, legend) = with_legend_column(&root, legend_width(&keys));
    let names: Vec<&str> = groups.iter().map(|g| g.group.as_str()).collect();
    let mut chart = ChartBuilder::on(&area)
        .margin(15)
        .x_label_area_size(50)
        .y_label_area_size(180)
        .build_cartesian_2d(lo..hi * 1.05, -0.5..n as f64 - 0.5)
        .map_err(err)?;
    house_mesh(&mut chart.configure_mesh())
        .x_desc("Sobol index of Kv (1)")
        .y_labels(n)
        .y_label_formatter(&|y| {
            let i = y.round();
            if (y - i).abs() < 0.01 && i >= 0.0 && (i as usize) < names.len() {
                names[names.len() - 1 - i as usize].to_string()
            } else {
                String::new()
            }
        })
        .draw()
        .map_err(err)?;
    // Row of group k (the first at the top).
    let row = |k: usize| (n - 1 - k) as f64;
    for (k, g) in groups.iter().enumerate() {
        let y = row(k);
        for (value, half, offset, color) in [
            (
                g.indices.first_order,
                g.indices.first_order_ci95,
                0.18,
                PALETTE[0],
            ),
            (g.indices.total, g.indices.total_ci95, -0.18, PALETTE[1]),
        ] {
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(0.0, y + offset - 0.15), (value, y + offset + 0.15)],
                    color.mix(0.8).filled(),
                )))
                .map_err(err)?;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(value - half, y + offset), (value + half, y + offset)],
                    PALETTE[7].stroke_width(1),
                )))
                .map_err(err)?;
        }
    }
    draw_legend(&legend, path, &keys)?;
    root.present().map_err(err)
}

/// What a Campbell diagram draws of a plan's modes.
pub struct CampbellModes<'a> {
    /// The natural frequencies, Hz (horizontal lines).
    pub hz: &'a [f64],
    /// Whose modes they are, for the legend ("linearised train").
    pub of: &'a str,
    /// A spinning structure's forward and backward whirl modes, (input speed r/min, Hz).
    pub forward: &'a [(f64, f64)],
    pub backward: &'a [(f64, f64)],
}

/// The Campbell diagram: natural frequencies (horizontal lines; a spinning structure's
/// forward and backward whirl modes as points) against
/// input speed, the excitation orders as lines through the origin (mesh orders solid, shaft
/// orders dashed), their crossings as points and the Kv peaks of a sweep as vertical markers,
/// written to the SVG `path`.
pub fn campbell(
    path: &Path,
    title: &str,
    (from, to): (f64, f64),
    modes: &CampbellModes,
    orders: &[crate::campbell::Order],
    crossings: &[crate::campbell::Crossing],
    kv_peaks: &[(f64, f64)],
) -> Result<(), Error> {
    let CampbellModes {
        hz: modes_hz,
        of: modes_of,
        forward,
        backward,
    } = *modes;
    let top = modes_hz.iter().copied().fold(1.0, f64::max) * 1.25;
    let gap = (f64::NAN, f64::NAN);
    let mut series = Vec::new();
    let modes: Vec<(f64, f64)> = modes_hz
        .iter()
        .flat_map(|&f| [(from, f), (to, f), gap])
        .collect();
    // The legend names each mode line's frequency (the first eight, lowest first).
    const NAMED_MODES: usize = 8;
    let mut named: Vec<String> = modes_hz
        .iter()
        .take(NAMED_MODES)
        .map(|f| format!("{f:.0}"))
        .collect();
    if modes_hz.len() > NAMED_MODES {
        named.push("…".into());
    }
    series.push(Series::new(
        format!("natural frequencies ({modes_of}): {} Hz", named.join(", ")),
        modes,
        PALETTE[7],
        Style::Dashed(1),
    ));
    for (i, o) in orders.iter().enumerate() {
        // An order line, clipped to the frequency range shown.
        let end = to.min(top / o.hz_per_rpm);
        series.push(Series::new(
            o.name.clone(),
            vec![(from, from * o.hz_per_rpm), (end, end * o.hz_per_rpm)],
            PALETTE[i % 6],
            if o.mesh {
                Style::Line(2)
            } else {
                Style::Dashed(1)
            },
        ));
    }
    for (name, points, colour) in [
        ("forward whirl (spinning)", forward, PALETTE[2]),
        ("backward whirl (spinning)", backward, PALETTE[3]),
    ] {
        if !points.is_empty() {
            series.push(Series::new(name, points.to_vec(), colour, Style::Points(3)));
        }
    }
    series.push(Series::new(
        "crossings",
        crossings.iter().map(|c| (c.speed_rpm, c.mode_hz)).collect(),
        PALETTE[7],
        Style::Points(4),
    ));
    if !kv_peaks.is_empty() {
        series.push(Series::new(
            "Kv peaks of the sweep",
            kv_peaks
                .iter()
                .flat_map(|&(s, _)| [(s, 0.0), (s, top), gap])
                .collect(),
            PALETTE[1],
            Style::Dashed(2),
        ));
    }
    // Anchor the axes at 0 Hz and the top of the range.
    series.push(Series::new(
        "",
        vec![(from, 0.0), (to, top)],
        WHITE,
        Style::Points(0),
    ));
    xy_plot(
        path,
        title,
        "input speed (r/min)",
        "frequency (Hz)",
        &series,
    )
}

/// The branch of periodic orbits of a continuation (`gearkv sweep --continuation`): Kv of
/// mesh `mesh` against speed along the branch, stable parts solid, unstable parts dashed, the
/// folds as points. Writes SVG.
pub fn continuation(
    path: &Path,
    b: &crate::analysis::continuation::Branch,
    mesh: usize,
    title: &str,
) -> Result<(), Error> {
    let blue = RGBColor(31, 119, 180);
    let red = RGBColor(214, 39, 40);
    // Runs of equal stability, each ending on the first point of the next so that the curve
    // is continuous.
    let mut runs: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
    for p in &b.points {
        let xy = (p.speed_rpm, p.kv[mesh]);
        match runs.last_mut() {
            Some((stable, pts)) if *stable == p.stable => pts.push(xy),
            Some((_, pts)) => {
                pts.push(xy);
                runs.push((p.stable, vec![xy]));
            }
            None => runs.push((p.stable, vec![xy])),
        }
    }
    let (mut stable_seen, mut unstable_seen) = (false, false);
    let mut series: Vec<Series> = runs
        .into_iter()
        .map(|(stable, pts)| {
            let first = if stable { !stable_seen } else { !unstable_seen };
            if stable {
                stable_seen = true;
            } else {
                unstable_seen = true;
            }
            let label = match (first, stable) {
                (false, _) => String::new(),
                (true, true) => "stable orbit".to_string(),
                (true, false) => "unstable orbit".to_string(),
            };
            let style = if stable {
                Style::Line(2)
            } else {
                Style::Dashed(2)
            };
            Series::new(label, pts, blue, style)
        })
        .collect();
    if !b.folds.is_empty() {
        series.push(Series::new(
            "fold",
            b.folds.iter().map(|f| (f.speed_rpm, f.kv[mesh])).collect(),
            red,
            Style::Points(5),
        ));
    }
    xy_plot(path, title, "pinion speed (r/min)", "Kv", &series)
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
    fn the_envelope_keeps_every_extreme_in_few_points() {
        let pts: Vec<(f64, f64)> = (0..100_000)
            .map(|i| {
                let t = f64::from(i) * 1e-5;
                let spike = if i == 54_321 { 5.0 } else { 0.0 };
                (
                    t,
                    0.5 + (2.0 * std::f64::consts::PI * 1800.0 * t).sin() + spike,
                )
            })
            .collect();
        let e = envelope(&pts, 1000).unwrap();
        assert_eq!(e.upper.len(), 1000);
        let max = |v: &[(f64, f64)]| v.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        let min = |v: &[(f64, f64)]| v.iter().map(|p| p.1).fold(f64::MAX, f64::min);
        assert_eq!(max(&e.upper), max(&pts));
        assert_eq!(min(&e.lower), min(&pts));
        // The column means keep the slow part: the 0.5 offset (the 1.8 kHz averages out).
        let m = e.mean.iter().map(|p| p.1).sum::<f64>() / 1000.0;
        assert!((m - 0.5).abs() < 1e-2, "{m}");
        assert!(e.mean.windows(2).all(|w| w[0].0 < w[1].0), "not in x order");
        assert_eq!(envelope(&pts[..50], 1000), None);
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
            &[("simulated, variant", &[(20_000.0, 1.1)])],
            &standards,
            9002.7,
            20.0,
            "Kv against speed",
        )
        .unwrap();
        let svg = std::fs::read_to_string(&path).unwrap();
        // The legend stands right of every data point: no entry covers data.
        let lines: Vec<&str> = svg.lines().collect();
        let label_at = lines
            .iter()
            .position(|l| l.trim() == "simulated (GearMesh.fmu)")
            .unwrap();
        let attr = |tag: &str, name: &str| -> f64 {
            let at = tag.find(&format!("{name}=\"")).unwrap() + name.len() + 2;
            tag[at..].split('"').next().unwrap().parse().unwrap()
        };
        let legend_x = attr(lines[label_at - 1], "x");
        let data_x = lines
            .iter()
            .filter(|l| l.starts_with("<circle") && l.contains("#0072B2"))
            .map(|l| attr(l, "cx"))
            .collect::<Vec<_>>();
        assert_eq!(
            data_x.len(),
            simulated.len() + 1,
            "points and the legend's marker"
        );
        let marker_x = attr(lines[label_at - 2], "cx");
        assert!(
            data_x
                .iter()
                .filter(|&&x| x != marker_x)
                .all(|&x| x < marker_x - 20.0),
            "a data point under the legend: {data_x:?}, legend at {legend_x}"
        );
        for text in [
            "input speed n1",
            "simulated, variant",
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
        let e = plot_kv_sweep(&png, &simulated, &[], &standards, 9002.7, 20.0, "t").unwrap_err();
        assert!(e.to_string().contains(".svg"), "{e}");
        assert!(plot_kv_sweep(&path, &simulated, &[], &standards, 0.0, 20.0, "t").is_err());
    }
}
