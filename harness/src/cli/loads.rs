//! `gearkv loads`: a structure case's static state under a drive torque: what each bearing
//! carries and each mesh's transverse and axial force (`Gearbox::static_loads`).

use clap::Args;

use super::CaseArgs;
use crate::analysis::structure::Models;
use crate::Error;

#[derive(Args)]
pub struct LoadsArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Drive torque, N·m [default: the case's operating.pinion_torque_nm].
    #[arg(long, allow_negative_numbers = true)]
    pub torque: Option<f64>,
    /// Print the loads as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: LoadsArgs) -> Result<(), Error> {
    let case = a.case.load()?;
    let name = case.case.case.name.clone();
    if case.case.structure.is_none() {
        return Err(Error::Usage(format!(
            "the case {name} has no [structure]: bearing loads need its shafts and bearings (see the shipped ev_gearbox_6dof)"
        )));
    }
    let torque = match a.torque {
        Some(t) => t,
        None => case.resolve()?.nominal.pinion_torque_nm,
    };
    if !torque.is_finite() {
        return Err(Error::Usage(format!(
            "--torque {torque}: must be a finite number of N·m"
        )));
    }
    let rpm = case.case.operating.pinion_speed_rpm;
    let (plan, _) = crate::plan::case_plan(&case, rpm, crate::package::GEARMESH.identifier())?;
    let loads = Models::of(&case, &plan)?.gearbox.static_loads(torque)?;
    if a.json {
        super::print_json(&name, &loads);
        return Ok(());
    }
    println!(
        "static loads of {name} under {torque} N·m on the drive, the load's twist held (the shaft's force on each bearing, structure axes, z along the shafts):"
    );
    println!(
        "{:<18} {:>10} {:>10} {:>10} {:>10}",
        "bearing", "Fx_N", "Fy_N", "Fz_N", "radial_N"
    );
    for b in &loads.bearings {
        println!(
            "{:<18} {:>10.1} {:>10.1} {:>10.1} {:>10.1}",
            b.bearing,
            b.force_n[0],
            b.force_n[1],
            b.force_n[2],
            b.radial_n()
        );
    }
    println!("{:<18} {:>14} {:>10}", "mesh", "transverse_N", "axial_N");
    for m in &loads.meshes {
        println!(
            "{:<18} {:>14.1} {:>10.1}",
            m.mesh, m.transverse_n, m.axial_n
        );
    }
    Ok(())
}
