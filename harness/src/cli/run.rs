//! `gearkv run`: placeholder until the time-series command lands.
use clap::Args;

use super::CaseArgs;
use crate::Error;

#[derive(Args)]
pub struct RunArgs {
    #[command(flatten)]
    pub case: CaseArgs,
}

pub fn run(_a: RunArgs) -> Result<(), Error> {
    Err(Error::Usage("gearkv run is not implemented yet".into()))
}
