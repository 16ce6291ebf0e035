//! `gearkv fmu`, and finding the FMU the other commands run.

use std::path::{Path, PathBuf};

use clap::Args;

use crate::package;
use crate::Error;

#[derive(Args)]
pub struct FmuArgs {
    /// Which FMU to write: gearmesh (FMI 2.0), gearmesh3 (the same model as FMI 3.0) or element.
    #[arg(long, default_value = "gearmesh", value_parser = ["gearmesh", "gearmesh3", "element"])]
    pub model: String,
    /// Output path of the FMU [default: target/fmu/<GearMesh|GearMesh3|Element>.fmu under the current folder].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Package this prebuilt shared library instead of the binary built into gearkv.
    #[arg(long)]
    pub lib: Option<PathBuf>,
}

pub fn run(a: FmuArgs) -> Result<(), Error> {
    let spec = package::by_name(&a.model).ok_or_else(|| {
        Error::Usage(format!(
            "--model {}: expected gearmesh, gearmesh3 or element",
            a.model
        ))
    })?;
    let out = a.out.unwrap_or_else(|| package::default_fmu_path(spec));
    package::write_fmu(spec, a.lib.as_deref(), &out)?;
    println!("{}", out.display());
    Ok(())
}

/// The FMU to run: `--fmu`, else $GEARMESH_FMU, else the one built into gearkv.
pub fn open(explicit: Option<&Path>) -> Result<fmi_import::Fmu, Error> {
    package::open_gearmesh(explicit)
}
