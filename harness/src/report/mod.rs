//! `gearkv report`: one self-contained HTML page for a case — the case and its sources, Kv at
//! the operating point beside ISO 6336-1 and AGMA, the sweep with the standards overlaid, the
//! modes with their strain-energy shares, the Campbell diagram, the Floquet stability map, the
//! mesh stiffness, the time
//! series and spectrum, and for a tolerance study the Kv histogram and the Sobol indices.
//!
//! Every section is made by the gearkv command a user would type for it (`kv --json`,
//! `sweep --plot`, …), run as a child process of this gearkv, and the page shows that command
//! under the section: the report has no figure of its own to drift from the commands', and a
//! reader can rerun any section. The commands' JSON fills the tables, their SVG plots are
//! inlined, their warnings are shown where they belong.

mod html;
mod runner;
mod sections;

use std::path::{Path, PathBuf};

pub use html::{escape, Page, Section};
pub use runner::{remove_scratch, Arg, Ran, Runner};

use crate::case::{LoadedCase, TeSource};
use crate::Error;

pub use crate::sweep::DEFAULT_RANGE_FRACTION;

/// Pairs of the tolerance study's histogram by default (`--samples`).
pub const DEFAULT_SAMPLES: u64 = 100;

/// Rows of the Sobol study by default (`--rows`): rows × (groups + 2) runs, about a minute on
/// two cores for the rated aviation pair.
pub const DEFAULT_ROWS: u64 = 32;

/// What the report covers.
#[derive(Debug, Clone)]
pub struct Options {
    /// Sweep and Campbell range, r/min [default: [`DEFAULT_RANGE_FRACTION`] of the operating
    /// speed].
    pub from_rpm: Option<f64>,
    pub to_rpm: Option<f64>,
    /// Speeds of the sweep.
    pub points: usize,
    /// Pairs of the tolerance study; `None`: [`DEFAULT_SAMPLES`] when the case's teeth are a
    /// pair drawn from a study (`te.model = "tolerance_sample"`), else no study; 0: none.
    pub samples: Option<u64>,
    /// Rows of the Sobol study (when there is a study).
    pub rows: u64,
}

/// The sweep's lowest speed by default: [`DEFAULT_RANGE_FRACTION`]`.0` of the operating speed,
/// raised in steps of [`FROM_STEP_FRACTION`] of it to the first speed whose point reaches a
/// verdict within the case's `simulation.max_time_s` (a slow point needs more time for its
/// windows of whole revolutions); whole r/min; the operating speed if none below it does.
fn default_from(case: &LoadedCase) -> Result<f64, Error> {
    let operating = case.case.operating.pinion_speed_rpm;
    let mut fraction = DEFAULT_RANGE_FRACTION.0;
    while fraction < 1.0 {
        let rpm = (fraction * operating).round();
        if crate::kv::within_budget(case, rpm)? {
            return Ok(rpm);
        }
        fraction += FROM_STEP_FRACTION;
    }
    Ok(operating)
}

/// Step of the search for the default lowest speed, a fraction of the operating speed.
const FROM_STEP_FRACTION: f64 = 0.05;

/// The tolerance study the report runs, if any: (pairs, its seed).
fn study_of(case: &LoadedCase, samples: Option<u64>) -> Option<(u64, u64)> {
    let sample = case
        .case
        .te
        .sample
        .filter(|_| case.case.te.model == TeSource::ToleranceSample);
    match (samples, sample) {
        (Some(0), _) => None,
        (Some(n), s) => Some((n, s.map_or(1, |s| s.seed))),
        (None, Some(s)) => Some((DEFAULT_SAMPLES, s.seed)),
        (None, None) => None,
    }
}

/// Writes the report of `case` (loaded from `case_args`, the `--case`, `--set` and `--fmu`
/// arguments the sections' commands get) to `out`.
pub fn write(
    exe: &Path,
    case: &LoadedCase,
    case_args: Vec<String>,
    fmu: Option<PathBuf>,
    options: &Options,
    out: &Path,
) -> Result<(), Error> {
    let operating = case.case.operating.pinion_speed_rpm;
    let from = match options.from_rpm {
        Some(rpm) => rpm,
        None => default_from(case)?,
    };
    let to = options
        .to_rpm
        .unwrap_or((DEFAULT_RANGE_FRACTION.1 * operating).round());
    crate::sweep::speeds(from, to, options.points)?;
    if options.points < 2 || to <= from {
        return Err(Error::Usage(format!(
            "--from {from} --to {to} --points {}: the report's sweep needs a range (from < to) of at least 2 speeds",
            options.points
        )));
    }
    let study = study_of(case, options.samples);
    if study.is_some() {
        crate::sensitivity::check_rows(options.rows)?;
    }
    let runner = Runner::new(exe, case_args, fmu.clone())?;
    let range = sections::Range {
        from_rpm: from,
        to_rpm: to,
        points: options.points,
    };
    let steps = 8 + if study.is_some() { 2 } else { 0 };
    let progress = sections::Progress::new(steps);
    // Run in the order that fails soonest on a bad case (the operating point first), laid
    // out in the reading order below.
    let (point, pair_kv) = sections::operating_point(&runner, &progress)?;
    let (standards, method_b_kv) = sections::standards(&runner, &progress, case, pair_kv)?;
    let sweep = sections::sweep(&runner, &progress, &range)?;
    let modes = sections::modes(&runner, &progress)?;
    let campbell = sections::campbell(&runner, &progress, &range)?;
    let stability = sections::stability(&runner, &progress, &range)?;
    let stiffness = sections::stiffness(&runner, &progress)?;
    let time_series = sections::time_series(&runner, &progress)?;
    let study = match study {
        Some((samples, seed)) => Some(sections::study(
            &runner,
            &progress,
            &sections::StudySpec {
                samples,
                seed,
                rows: options.rows,
                marks: std::iter::once(("this case's pair".to_string(), pair_kv))
                    .chain(method_b_kv.map(|kv| ("ISO 6336-1 Method B".to_string(), kv)))
                    .collect(),
            },
        )?),
        None => None,
    };

    let meta = &case.case.case;
    let mut page = Page::new(
        &format!("GearMesh report: {}", meta.name),
        &if meta.description.is_empty() {
            format!("{} at {operating} r/min", meta.name)
        } else {
            meta.description.clone()
        },
    );
    page.push(sections::case_section(case, fmu.as_deref()));
    page.push(point);
    page.push(standards);
    page.push(sweep);
    page.push(modes);
    page.push(campbell);
    page.push(stability);
    page.push(stiffness);
    page.push(time_series);
    if let Some(study) = study {
        for s in study {
            page.push(s);
        }
    }
    page.footer(&format!(
        "Written by gearkv {} (GearMesh). Every figure and table above is the output of the gearkv command shown under it; the page is self-contained (no script, nothing fetched when it is viewed).",
        env!("CARGO_PKG_VERSION")
    ));
    std::fs::write(out, page.finish()).map_err(|e| Error::io(out, e))
}
