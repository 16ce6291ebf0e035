//! `gearkv system`: the Drivetrain.fmu + GearMesh.fmu system of a case as an SSP 1.0 archive
//! and as an OSP system structure, for co-simulation tools (libcosim, fmpy's SSP support).

use std::path::PathBuf;

use clap::Args;

use super::CaseArgs;
use crate::package;
use crate::system::{write_osp, write_ssp, FmuFiles, SystemParams};
use crate::Error;

#[derive(Args)]
pub struct SystemArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Output folder: <DIR>/GearSystem.ssp and <DIR>/osp/OspSystemStructure.xml with the FMUs
    /// [default: target/system].
    #[arg(long)]
    pub out_dir: Option<PathBuf>,
    /// Use this Drivetrain.fmu instead of packaging one [GearMesh.fmu: --fmu or $GEARMESH_FMU].
    #[arg(long)]
    pub drivetrain_fmu: Option<PathBuf>,
    /// Default stop time written into the files, s [default: the case's simulation.max_time_s].
    #[arg(long)]
    pub stop: Option<f64>,
}

/// `explicit`, else the packaged FMU of `spec` (built now if needed).
fn fmu_path(explicit: Option<PathBuf>, spec: &package::FmuSpec) -> Result<PathBuf, Error> {
    match explicit {
        Some(p) if p.is_file() => Ok(p),
        Some(p) => Err(Error::Usage(format!("{}: no such FMU file", p.display()))),
        None => package::package(spec, None, &package::default_fmu_path(spec), None),
    }
}

pub fn run(a: SystemArgs) -> Result<(), Error> {
    let case = a.case.load()?;
    let resolved = case.resolve()?;
    let mut sys = SystemParams::new(&resolved, &case.case.simulation);
    if let Some(stop) = a.stop {
        if !(stop.is_finite() && stop > 0.0) {
            return Err(Error::Usage(format!(
                "--stop {stop}: the stop time must be a number > 0 (s)"
            )));
        }
        sys.stop_s = stop;
    }
    let gearmesh = fmu_path(
        a.case
            .fmu
            .clone()
            .or_else(|| std::env::var_os("GEARMESH_FMU").map(PathBuf::from)),
        &package::GEARMESH,
    )?;
    let drivetrain = fmu_path(a.drivetrain_fmu, &package::DRIVETRAIN)?;
    let dir = a.out_dir.unwrap_or_else(|| {
        package::default_fmu_path(&package::GEARMESH)
            .parent()
            .and_then(|p| p.parent())
            .expect("target/fmu/X.fmu")
            .join("system")
    });
    let fmus = FmuFiles {
        gearmesh: &gearmesh,
        drivetrain: &drivetrain,
    };
    println!(
        "{}",
        write_ssp(&sys, &fmus, &dir.join("GearSystem.ssp"))?.display()
    );
    println!("{}", write_osp(&sys, &fmus, &dir.join("osp"))?.display());
    Ok(())
}
