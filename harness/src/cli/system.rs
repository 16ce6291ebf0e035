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
    /// [default: target/system under the current folder].
    #[arg(long)]
    pub out_dir: Option<PathBuf>,
    /// Use this Drivetrain.fmu instead of packaging one [GearMesh.fmu: --fmu or $GEARMESH_FMU].
    #[arg(long)]
    pub drivetrain_fmu: Option<PathBuf>,
    /// Default stop time written into the files, s [default: the case's simulation.max_time_s].
    #[arg(long)]
    pub stop: Option<f64>,
}

/// `explicit`, else the FMU of `spec` built into gearkv, written into `scratch`.
fn fmu_path(
    explicit: Option<PathBuf>,
    spec: &package::FmuSpec,
    scratch: &std::path::Path,
) -> Result<PathBuf, Error> {
    match explicit {
        Some(p) if p.is_file() => Ok(p),
        Some(p) => Err(Error::Usage(format!("{}: no such FMU file", p.display()))),
        None => {
            let path = scratch.join(format!("{}.fmu", spec.identifier()));
            package::write_fmu(spec, None, &path)?;
            Ok(path)
        }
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
    let scratch = tempfile::tempdir().map_err(|e| Error::io(&std::env::temp_dir(), e))?;
    let gearmesh = fmu_path(
        a.case
            .fmu
            .clone()
            .or_else(|| std::env::var_os("GEARMESH_FMU").map(PathBuf::from)),
        &package::GEARMESH,
        scratch.path(),
    )?;
    let drivetrain = fmu_path(a.drivetrain_fmu, &package::DRIVETRAIN, scratch.path())?;
    let dir = a
        .out_dir
        .unwrap_or_else(|| PathBuf::from("target").join("system"));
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
