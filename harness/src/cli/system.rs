//! `gearkv system`: a case's system plan as an SSP 1.0 archive and as an OSP system structure,
//! for co-simulation tools (libcosim, fmpy's SSP support).

use std::path::PathBuf;

use clap::Args;

use super::CaseArgs;
use crate::package;
use crate::system_structure::{write_osp, write_ssp, FmuArchives, SystemFile};
use crate::Error;

#[derive(Args)]
pub struct SystemArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Output folder: <DIR>/GearSystem.ssp and <DIR>/osp/OspSystemStructure.xml with the FMUs
    /// [default: target/system under the current folder].
    #[arg(long)]
    pub out_dir: Option<PathBuf>,
    /// Use this Element.fmu instead of the one built into gearkv [GearMesh.fmu: --fmu or
    /// $GEARMESH_FMU].
    #[arg(long)]
    pub element_fmu: Option<PathBuf>,
    /// Default stop time written into the files, s [default: the case's simulation.max_time_s].
    #[arg(long, allow_negative_numbers = true)]
    pub stop: Option<f64>,
}

/// The archive at `explicit`, else the FMU of `spec` built into gearkv.
fn archive(explicit: Option<PathBuf>, spec: &package::FmuSpec) -> Result<(String, Vec<u8>), Error> {
    let bytes = match explicit {
        Some(p) if p.is_file() => std::fs::read(&p).map_err(|e| Error::io(&p, e))?,
        Some(p) => return Err(Error::Usage(format!("{}: no such FMU file", p.display()))),
        None => package::embedded_fmu(spec).to_vec(),
    };
    Ok((spec.identifier().to_string(), bytes))
}

pub fn run(a: SystemArgs) -> Result<(), Error> {
    let case = a.case.load()?;
    let stop = a.stop.unwrap_or(case.case.simulation.max_time_s);
    if !(stop.is_finite() && stop > 0.0) {
        return Err(Error::Usage(format!(
            "--stop {stop}: the stop time must be a number > 0 (s)"
        )));
    }
    crate::case_run::refuse_structure(&case, "an SSP/OSP system")?;
    let (plan, _) = crate::plan::case_plan(
        &case,
        case.case.operating.pinion_speed_rpm,
        package::GEARMESH.identifier(),
    )?;
    let sys = SystemFile::new(&plan, stop)?;
    let gearmesh = a
        .case
        .fmu
        .clone()
        .or_else(|| std::env::var_os("GEARMESH_FMU").map(PathBuf::from));
    if let Some(path) = &gearmesh {
        // Checked before anything is written: a system with another FMU would only fail later,
        // in the tool that runs it.
        let fmu = fmi_import::Fmu::open(path)?;
        crate::plan::check_mesh_fmu(&fmu, &sys.plan, package::GEARMESH.identifier())?;
    }
    let fmus: FmuArchives = vec![
        archive(gearmesh, &package::GEARMESH)?,
        archive(a.element_fmu, &package::ELEMENT)?,
    ];
    let dir = a
        .out_dir
        .unwrap_or_else(|| PathBuf::from("target").join("system"));
    println!(
        "{}",
        write_ssp(&sys, &fmus, &dir.join("GearSystem.ssp"))?.display()
    );
    println!("{}", write_osp(&sys, &fmus, &dir.join("osp"))?.display());
    Ok(())
}
