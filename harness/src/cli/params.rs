//! `gearkv params`: the FMU start values a case resolves to, for other tools (the Python
//! scripts in harness/fmpy read them, so that both sides run exactly the same parameters).

use clap::Args;
use serde_json::{json, Map, Value};

use super::CaseArgs;
use crate::case::FmuParams;
use crate::system_structure::SystemFile;
use crate::Error;

#[derive(Args)]
pub struct ParamsArgs {
    #[command(flatten)]
    pub case: CaseArgs,
    /// Pinion speed, r/min [default: the case's operating speed].
    #[arg(long, allow_negative_numbers = true)]
    pub speed: Option<f64>,
    /// Print JSON: {"plan": the system plan gearkv's master runs (components with their start
    /// values, connections, step, metered meshes), "fmu_plan": the same with every in-process
    /// element as an Element.fmu instance, "gearmesh": GearMesh.fmu's start values for the pair alone {name: value}, "drivetrain",
    /// "nominal", "simulation", "start", "step_s" (the case's), "system_step_s" (the system
    /// files'), "stop_s"}; JSON numbers with a fraction are Reals, without one Integers,
    /// true/false Booleans.
    #[arg(long)]
    pub json: bool,
}

/// `{name: value}` with Reals as JSON floats, Integers as JSON integers.
fn to_map(p: &FmuParams) -> Map<String, Value> {
    let mut m = Map::new();
    for (n, v) in &p.reals {
        // serde_json writes every f64 with a fraction or an exponent, so it reads back as a float
        m.insert(n.clone(), json!(*v));
    }
    for (n, v) in &p.integers {
        m.insert(n.clone(), json!(*v));
    }
    for (n, v) in &p.booleans {
        m.insert(n.clone(), json!(*v));
    }
    m
}

/// GearMesh.fmu's start values for the pair alone, driven by its torque inputs (no port
/// shafts): the case's parameters, the pinion at angle 0 and the operating speed (at rest for
/// a ramped start), in static equilibrium under the nominal torques as the inputs' start values.
fn standalone_gearmesh(r: &crate::case::Resolved) -> FmuParams {
    let mut p = r.params.clone();
    let n = &r.nominal;
    let (w1, tau1, tau2) = match r.start {
        crate::case::Start::AtSpeed => (n.w1_rad_s, n.pinion_torque_nm, n.gear_torque_nm),
        crate::case::Start::Ramp => (0.0, 0.0, 0.0),
    };
    p.reals.extend([
        ("phi1_start".into(), 0.0),
        ("w1_start".into(), w1),
        ("tau1".into(), tau1),
        ("tau2".into(), tau2),
    ]);
    p.booleans.push(("start_in_equilibrium".into(), true));
    p
}

/// The JSON document `gearkv params --json` prints.
pub fn params_json(case: &crate::case::LoadedCase, rpm: f64) -> Result<Value, Error> {
    let resolved = case.resolve_at(rpm)?;
    let (plan, _) = crate::plan::case_plan(case, rpm, crate::package::GEARMESH.identifier())?;
    crate::analysis::modal::check_coupling(&plan)?;
    let sys = SystemFile::new(&plan, case.case.simulation.max_time_s)?;
    Ok(json!({
        "case": resolved.name,
        "plan": plan,
        "fmu_plan": plan.with_element_fmus(),
        "step_s": case.case.simulation.communication_step_s,
        "system_step_s": sys.step_s,
        "stop_s": sys.stop_s,
        "start": resolved.start,
        "gearmesh": to_map(&standalone_gearmesh(&resolved)),
        "drivetrain": resolved.drivetrain,
        "nominal": resolved.nominal,
        "simulation": case.case.simulation,
        // The steady verdict's settling time and the slowest mode it waits for.
        "settling": crate::analysis::kv_meter::settling(&plan)?,
    }))
}

pub fn run(a: ParamsArgs) -> Result<(), Error> {
    let case = a.case.load()?;
    let rpm = super::speed_of(a.speed, &case)?;
    let v = params_json(&case, rpm)?;
    if a.case.fmu.is_some() {
        // --fmu: check that it can run this case's meshes.
        let fmu = a.case.fmu()?;
        let (plan, _) = crate::plan::case_plan(&case, rpm, crate::package::GEARMESH.identifier())?;
        crate::plan::check_mesh_fmu(&fmu, &plan, crate::package::GEARMESH.identifier())?;
    }
    if a.json {
        super::print_json(v["case"].as_str().unwrap_or_default(), &v);
        return Ok(());
    }
    println!(
        "case {} at {rpm} r/min",
        v["case"].as_str().unwrap_or_default()
    );
    // In the order the case resolves them (k_cos[1], k_cos[2], … k_cos[10]), not sorted.
    let p = standalone_gearmesh(&case.resolve_at(rpm)?);
    println!("\nGearMesh.fmu (the pair alone) start values:");
    for (n, x) in &p.reals {
        println!("  {n:<24} {x:e}");
    }
    for (n, x) in &p.integers {
        println!("  {n:<24} {x}");
    }
    for (n, x) in &p.booleans {
        println!("  {n:<24} {x}");
    }
    Ok(())
}
