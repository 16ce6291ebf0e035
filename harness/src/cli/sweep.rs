//! `gearkv sweep`: placeholder until the sweep command lands.
use clap::Args;

use super::CaseArgs;
use crate::Error;

#[derive(Args)]
pub struct SweepArgs {
    #[command(flatten)]
    pub case: CaseArgs,
}

pub fn run(_a: SweepArgs) -> Result<(), Error> {
    Err(Error::Usage("gearkv sweep is not implemented yet".into()))
}
