//! `gearkv report`: one self-contained HTML page for a case (see [`crate::report`]).

use std::path::PathBuf;

use clap::Args;

use super::CaseArgs;
use crate::report::{self, Options, DEFAULT_ROWS};
use crate::Error;

#[derive(Args)]
pub struct ReportArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// The page to write (HTML, self-contained: it fetches nothing when viewed).
    #[arg(long)]
    pub out: PathBuf,
    /// Lowest speed of the sweep and the Campbell diagram, r/min [default: 10 % of the case's
    /// operating speed].
    #[arg(long, allow_negative_numbers = true)]
    pub from: Option<f64>,
    /// Highest speed of the sweep and the Campbell diagram, r/min [default: 130 % of the
    /// case's operating speed].
    #[arg(long, allow_negative_numbers = true)]
    pub to: Option<f64>,
    /// Speeds of the sweep, evenly spaced.
    #[arg(long, default_value_t = 25)]
    pub points: usize,
    /// Pairs of the tolerance study (its Kv histogram), 0 for none [default: 100 when the
    /// case's teeth are a pair drawn from a study (te.model = "tolerance_sample"), else none].
    #[arg(long)]
    pub samples: Option<u64>,
    /// Rows of the study's Sobol indices (runs: rows × (groups + 2)).
    #[arg(long, default_value_t = DEFAULT_ROWS)]
    pub rows: u64,
}

pub fn run(a: ReportArgs) -> Result<(), Error> {
    super::check_output(&Some(a.out.clone()), "--out")?;
    let case = a.case.load()?;
    let exe = std::env::current_exe().map_err(|e| Error::io(&PathBuf::from("gearkv"), e))?;
    let mut case_args = Vec::new();
    if let Some(c) = &a.case.case {
        case_args.extend(["--case".to_string(), c.display().to_string()]);
    }
    for s in &a.case.set {
        case_args.extend(["--set".to_string(), s.clone()]);
    }
    let options = Options {
        from_rpm: a.from,
        to_rpm: a.to,
        points: a.points,
        samples: a.samples,
        rows: a.rows,
    };
    report::write(&exe, &case, case_args, a.case.fmu.clone(), &options, &a.out)?;
    super::wrote("the report (HTML)", &a.out);
    Ok(())
}
