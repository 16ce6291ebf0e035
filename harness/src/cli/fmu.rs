//! `gearkv fmu`, and finding the FMU the other commands run.

use std::path::{Path, PathBuf};

use clap::Args;

use crate::package;
use crate::Error;

#[derive(Args)]
pub struct FmuArgs {
    /// Which FMU to build: gearmesh or drivetrain.
    #[arg(long, default_value = "gearmesh", value_parser = ["gearmesh", "drivetrain"])]
    pub model: String,
    /// Output path of the FMU [default: target/fmu/<GearMesh|Drivetrain>.fmu].
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Package this prebuilt shared library instead of building one with cargo.
    #[arg(long)]
    pub lib: Option<PathBuf>,
}

pub fn run(a: FmuArgs) -> Result<(), Error> {
    let spec = package::by_name(&a.model).ok_or_else(|| {
        Error::Usage(format!(
            "--model {}: expected gearmesh or drivetrain",
            a.model
        ))
    })?;
    let out = a.out.unwrap_or_else(|| package::default_fmu_path(spec));
    let path = package::package(spec, a.lib.as_deref(), &out, None)?;
    println!("{}", path.display());
    Ok(())
}

/// The FMU to run: `--fmu`, else $GEARMESH_FMU, else this project's, packaged now (cargo
/// rebuilds it only when its sources changed).
pub fn open(explicit: Option<&Path>) -> Result<fmi2_import::Fmu, Error> {
    let path = match explicit {
        Some(p) => p.to_path_buf(),
        None => match std::env::var_os("GEARMESH_FMU") {
            Some(p) => PathBuf::from(p),
            None => {
                let spec = &package::GEARMESH;
                let out = package::default_fmu_path(spec);
                match package::package(spec, None, &out, None) {
                    Ok(p) => p,
                    Err(e) if out.is_file() => {
                        eprintln!(
                            "gearkv: warning: could not rebuild the FMU ({e}); using {}",
                            out.display()
                        );
                        out
                    }
                    Err(e) => return Err(e),
                }
            }
        },
    };
    Ok(fmi2_import::Fmu::open(&path)?)
}
