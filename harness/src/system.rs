//! The two-FMU gear system, Drivetrain.fmu + GearMesh.fmu, as a standard System Structure and
//! Parameterization archive (SSP 1.0, `.ssp`) and as an Open Simulation Platform system
//! structure (`OspSystemStructure.xml`), generated from a resolved case.
//!
//! Both files connect Drivetrain's `tau1`, `tau2` to GearMesh's inputs and GearMesh's `phi1`,
//! `w1`, `phi2`, `w2` back to Drivetrain's inputs, and carry every start value gearkv's own
//! master uses ([`gearmesh_params`], [`drivetrain_params`]), so that a co-simulation tool runs
//! the same case as `gearkv kv`.

use std::io::Write;
use std::path::{Path, PathBuf};

use gear_drivetrain::{Drive, LoadTorque};
use model_description::drivetrain as d;
use model_description::{Causality, VarRef, VarType, VariableTable};
use serde::Serialize;

use crate::case::{FmuParams, Nominal, Resolved, Simulation, Start};
use crate::Error;

/// Component (instance) names in the system.
pub const GEARMESH_NAME: &str = "gearmesh";
pub const DRIVETRAIN_NAME: &str = "drivetrain";

/// The connections, (from component, variable, to component, variable).
pub const CONNECTIONS: [(&str, &str, &str, &str); 6] = [
    (DRIVETRAIN_NAME, "tau1", GEARMESH_NAME, "tau1"),
    (DRIVETRAIN_NAME, "tau2", GEARMESH_NAME, "tau2"),
    (GEARMESH_NAME, "phi1", DRIVETRAIN_NAME, "phi1"),
    (GEARMESH_NAME, "w1", DRIVETRAIN_NAME, "w1"),
    (GEARMESH_NAME, "phi2", DRIVETRAIN_NAME, "phi2"),
    (GEARMESH_NAME, "w2", DRIVETRAIN_NAME, "w2"),
];

/// Everything a system file holds: the two FMUs' start values and the experiment.
#[derive(Debug, Clone, Serialize)]
pub struct SystemParams {
    pub case: String,
    /// Fixed communication step of the master, s ([`jacobi_step`]).
    pub step_s: f64,
    /// Default stop time, s.
    pub stop_s: f64,
    pub gearmesh: FmuParams,
    pub drivetrain: FmuParams,
    pub nominal: Nominal,
}

fn real(p: &mut FmuParams, var: VarRef, v: f64) {
    p.reals.push((d::VARIABLES[var.index].name.to_string(), v));
}
fn integer(p: &mut FmuParams, var: VarRef, v: i32) {
    p.integers
        .push((d::VARIABLES[var.index].name.to_string(), v));
}
fn boolean(p: &mut FmuParams, var: VarRef, v: bool) {
    p.booleans
        .push((d::VARIABLES[var.index].name.to_string(), v));
}

/// GearMesh.fmu's start values as gearkv's master sets them: the case's parameters, the
/// pinion at angle 0 and the operating speed (or at rest for a ramped start), the mesh in
/// static equilibrium under the nominal torques given as the inputs' initial values.
pub fn gearmesh_params(r: &Resolved) -> FmuParams {
    let mut p = r.params.clone();
    let n = &r.nominal;
    let (w1, tau1, tau2) = match r.start {
        Start::AtSpeed => (n.w1_rad_s, n.pinion_torque_nm, n.gear_torque_nm),
        Start::Ramp => (0.0, 0.0, 0.0),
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

/// Drivetrain.fmu's start values for the case's drivetrain: its drive, shafts and load, and a
/// steady start at the operating speed (or a start from rest for a ramped start).
pub fn drivetrain_params(r: &Resolved) -> FmuParams {
    let mut p = FmuParams::default();
    let train = &r.drivetrain;
    let ramp = |p: &mut FmuParams, s: &gear_drivetrain::StepRamp| {
        real(p, d::SPEED_RAMP_START, s.start_s);
        real(p, d::SPEED_FROM, s.from);
        real(p, d::SPEED_RAMP_END, s.end_s);
        real(p, d::SPEED_TO, s.to);
    };
    match train.drive {
        Drive::SpeedSource {
            speed,
            angle_offset_rad,
        } => {
            integer(&mut p, d::DRIVE, d::DRIVE_SPEED_SOURCE);
            ramp(&mut p, &speed);
            real(&mut p, d::MOTOR_ANGLE_START, angle_offset_rad);
        }
        Drive::PiMotor {
            speed,
            inertia_kg_m2,
            kp_nm_s_per_rad,
            ki_nm_per_rad,
            torque_limit_nm,
        } => {
            integer(&mut p, d::DRIVE, d::DRIVE_PI_MOTOR);
            ramp(&mut p, &speed);
            real(&mut p, d::MOTOR_INERTIA, inertia_kg_m2);
            real(&mut p, d::KP, kp_nm_s_per_rad);
            real(&mut p, d::KI, ki_nm_per_rad);
            real(&mut p, d::TORQUE_LIMIT, torque_limit_nm);
        }
        Drive::ConstantTorque {
            pinion_torque_nm,
            gear_torque_nm,
        } => {
            integer(&mut p, d::DRIVE, d::DRIVE_CONSTANT_TORQUE);
            real(&mut p, d::PINION_TORQUE, pinion_torque_nm);
            real(&mut p, d::GEAR_TORQUE, gear_torque_nm);
        }
    }
    if let Some(s) = train.input_shaft {
        real(&mut p, d::INPUT_SHAFT_STIFFNESS, s.stiffness_nm_per_rad);
        real(&mut p, d::INPUT_SHAFT_DAMPING, s.damping_nm_s_per_rad);
    }
    if !matches!(train.drive, Drive::ConstantTorque { .. }) {
        // Without an output shaft the load torque acts on the gear: stiffness 0 says so.
        let s = train.output_shaft.unwrap_or(gear_drivetrain::Shaft {
            stiffness_nm_per_rad: 0.0,
            damping_nm_s_per_rad: 0.0,
        });
        real(&mut p, d::OUTPUT_SHAFT_STIFFNESS, s.stiffness_nm_per_rad);
        real(&mut p, d::OUTPUT_SHAFT_DAMPING, s.damping_nm_s_per_rad);
    }
    if let Some(l) = train.load {
        real(&mut p, d::LOAD_INERTIA, l.inertia_kg_m2);
        match l.torque {
            LoadTorque::Constant { torque_nm } => {
                integer(&mut p, d::LOAD_KIND, d::LOAD_CONSTANT);
                real(&mut p, d::LOAD_TORQUE_CONSTANT, torque_nm);
            }
            LoadTorque::Step { torque } => {
                integer(&mut p, d::LOAD_KIND, d::LOAD_STEP);
                real(&mut p, d::LOAD_RAMP_START, torque.start_s);
                real(&mut p, d::LOAD_FROM, torque.from);
                real(&mut p, d::LOAD_RAMP_END, torque.end_s);
                real(&mut p, d::LOAD_TO, torque.to);
            }
            LoadTorque::SpeedProportional {
                coefficient_nm_s_per_rad,
            } => {
                integer(&mut p, d::LOAD_KIND, d::LOAD_SPEED_PROPORTIONAL);
                real(&mut p, d::LOAD_COEFFICIENT, coefficient_nm_s_per_rad);
            }
        }
    }
    let n = &r.nominal;
    real(&mut p, d::GEAR_RATIO, f64::from(n.z2) / f64::from(n.z1));
    boolean(&mut p, d::STEADY_START, r.start == Start::AtSpeed);
    p
}

/// Largest ω_c·h for the system files' fixed step, ω_c the fastest shaft coupling frequency.
/// A fixed-step master such as libcosim's couples the FMUs explicitly (Jacobi) and holds the
/// torques over each step, a delay of about 1.5 h that takes ≈ 0.75·ω_c·h of damping ratio
/// from the shaft modes: at 0.12 the rated case's couplings (ζ ≈ 0.2) keep more than half of
/// theirs, and its Kv is converged in h to 0.1 %; at 0.21 (the case's own step) it is unstable.
pub const MAX_JACOBI_PRODUCT: f64 = 0.12;

/// The system's fixed step: the case's communication step, halved until every shaft
/// coupling frequency ω_c satisfies ω_c·h ≤ [`MAX_JACOBI_PRODUCT`].
pub fn jacobi_step(r: &Resolved, case_step_s: f64) -> f64 {
    let n = &r.nominal;
    let rate = r
        .drivetrain
        .shaft_rates(n.j1_kg_m2, n.j2_kg_m2)
        .into_iter()
        .map(|(_, w)| w)
        .fold(0.0, f64::max);
    let mut h = case_step_s;
    while rate * h > MAX_JACOBI_PRODUCT {
        h *= 0.5;
    }
    h
}

impl SystemParams {
    /// The system for a resolved case, with the step of [`jacobi_step`] and the case's
    /// `max_time_s` as the default stop time.
    pub fn new(r: &Resolved, sim: &Simulation) -> Self {
        Self {
            case: r.name.clone(),
            step_s: jacobi_step(r, sim.communication_step_s),
            stop_s: sim.max_time_s,
            gearmesh: gearmesh_params(r),
            drivetrain: drivetrain_params(r),
            nominal: r.nominal.clone(),
        }
    }
}

/// Escapes text for an XML attribute value.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\'', "&apos;")
}

/// A double as xs:double text that reads back to the same value.
fn num(v: f64) -> String {
    format!("{v:?}")
}

/// The connectors of a component: every input and output of its variable table.
fn connectors(table: &VariableTable) -> Vec<(String, &'static str, VarType)> {
    table
        .scalars()
        .filter_map(|(_, def, i)| {
            let kind = match def.causality {
                Causality::Input => "input",
                Causality::Output => "output",
                _ => return None,
            };
            Some((def.element_name(i), kind, def.ty))
        })
        .collect()
}

fn type_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
    }
}

/// `(name, type, value text)` of every start value.
fn values(p: &FmuParams) -> Vec<(String, &'static str, String)> {
    let mut out: Vec<(String, &'static str, String)> = p
        .reals
        .iter()
        .map(|(n, v)| (n.clone(), "Real", num(*v)))
        .collect();
    out.extend(
        p.integers
            .iter()
            .map(|(n, v)| (n.clone(), "Integer", v.to_string())),
    );
    out.extend(
        p.booleans
            .iter()
            .map(|(n, v)| (n.clone(), "Boolean", v.to_string())),
    );
    out
}

/// The FMUs of the system, with the start values of each.
fn components(sys: &SystemParams) -> [(&'static str, &'static VariableTable, &FmuParams); 2] {
    [
        (DRIVETRAIN_NAME, &d::TABLE, &sys.drivetrain),
        (
            GEARMESH_NAME,
            &model_description::gearmesh::TABLE,
            &sys.gearmesh,
        ),
    ]
}

/// The FMU file name of a component (`GearMesh.fmu`, `Drivetrain.fmu`).
pub fn fmu_file_name(table: &VariableTable) -> String {
    format!("{}.fmu", table.info.model_identifier)
}

/// SystemStructure.ssd (SSP 1.0) with the FMUs at `resources/<modelIdentifier>.fmu`, inline
/// parameter sets, and the OSP fixed-step algorithm annotation that libcosim reads.
pub fn ssd_xml(sys: &SystemParams) -> String {
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str(&format!(
        "<ssd:SystemStructureDescription version=\"1.0\" name=\"{}\"\n    xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"\n    xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\"\n    xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"\n    xmlns:osp=\"http://opensimulationplatform.com/SSP/OSPAnnotations\">\n",
        esc(&format!("GearSystem_{}", sys.case))
    ));
    x.push_str(&format!(
        "  <ssd:System name=\"GearSystem\" description=\"{}\">\n    <ssd:Elements>\n",
        esc(&format!(
            "Drivetrain.fmu driving GearMesh.fmu, case {}",
            sys.case
        ))
    ));
    for (name, table, params) in components(sys) {
        x.push_str(&format!(
            "      <ssd:Component name=\"{name}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{}\">\n        <ssd:Connectors>\n",
            fmu_file_name(table)
        ));
        for (cname, kind, ty) in connectors(table) {
            x.push_str(&format!(
                "          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:{}/></ssd:Connector>\n",
                esc(&cname),
                type_name(ty)
            ));
        }
        x.push_str("        </ssd:Connectors>\n        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n");
        x.push_str(&format!("              <ssv:ParameterSet version=\"1.0\" name=\"{name}_{}\">\n                <ssv:Parameters>\n", esc(&sys.case)));
        for (pname, ty, value) in values(params) {
            x.push_str(&format!("                  <ssv:Parameter name=\"{}\"><ssv:{ty} value=\"{value}\"/></ssv:Parameter>\n", esc(&pname)));
        }
        x.push_str("                </ssv:Parameters>\n              </ssv:ParameterSet>\n            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n      </ssd:Component>\n");
    }
    x.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for (a, va, b, vb) in CONNECTIONS {
        x.push_str(&format!("      <ssd:Connection startElement=\"{a}\" startConnector=\"{va}\" endElement=\"{b}\" endConnector=\"{vb}\"/>\n"));
    }
    x.push_str("    </ssd:Connections>\n  </ssd:System>\n");
    x.push_str(&format!(
        "  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{}\">\n    <ssd:Annotations>\n      <ssc:Annotation type=\"com.opensimulationplatform\">\n        <osp:Algorithm>\n          <osp:FixedStepAlgorithm baseStepSize=\"{}\"/>\n        </osp:Algorithm>\n      </ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:DefaultExperiment>\n",
        num(sys.stop_s),
        num(sys.step_s)
    ));
    x.push_str("</ssd:SystemStructureDescription>\n");
    x
}

/// OspSystemStructure.xml with the FMUs next to it (`source="<modelIdentifier>.fmu"`).
pub fn osp_xml(sys: &SystemParams) -> String {
    let mut x = String::new();
    x.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    x.push_str("<OspSystemStructure xmlns=\"http://opensimulationplatform.com/MSMI/OSPSystemStructure\" version=\"0.1\">\n");
    x.push_str("  <StartTime>0.0</StartTime>\n");
    x.push_str(&format!(
        "  <BaseStepSize>{}</BaseStepSize>\n",
        num(sys.step_s)
    ));
    x.push_str("  <Algorithm>fixedStep</Algorithm>\n  <Simulators>\n");
    for (name, table, params) in components(sys) {
        x.push_str(&format!("    <Simulator name=\"{name}\" source=\"{}\" stepSize=\"{}\">\n      <InitialValues>\n", fmu_file_name(table), num(sys.step_s)));
        for (pname, ty, value) in values(params) {
            x.push_str(&format!(
                "        <InitialValue variable=\"{}\"><{ty} value=\"{value}\"/></InitialValue>\n",
                esc(&pname)
            ));
        }
        x.push_str("      </InitialValues>\n    </Simulator>\n");
    }
    x.push_str("  </Simulators>\n  <Connections>\n");
    for (a, va, b, vb) in CONNECTIONS {
        x.push_str(&format!(
            "    <VariableConnection>\n      <Variable simulator=\"{a}\" name=\"{va}\"/>\n      <Variable simulator=\"{b}\" name=\"{vb}\"/>\n    </VariableConnection>\n"
        ));
    }
    x.push_str("  </Connections>\n</OspSystemStructure>\n");
    x
}

/// The two FMU archives a system file needs.
pub struct FmuFiles<'a> {
    pub gearmesh: &'a Path,
    pub drivetrain: &'a Path,
}

fn read(path: &Path) -> Result<Vec<u8>, Error> {
    std::fs::read(path).map_err(|e| Error::io(path, e))
}

/// Writes the `.ssp` archive at `out`: SystemStructure.ssd and resources/*.fmu.
pub fn write_ssp(sys: &SystemParams, fmus: &FmuFiles, out: &Path) -> Result<PathBuf, Error> {
    let entries = [
        ("SystemStructure.ssd".to_string(), ssd_xml(sys).into_bytes()),
        (
            format!(
                "resources/{}",
                fmu_file_name(&model_description::gearmesh::TABLE)
            ),
            read(fmus.gearmesh)?,
        ),
        (
            format!("resources/{}", fmu_file_name(&d::TABLE)),
            read(fmus.drivetrain)?,
        ),
    ];
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    }
    let tmp = out.with_extension("ssp.partial");
    let file = std::fs::File::create(&tmp).map_err(|e| Error::io(&tmp, e))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, data) in entries {
        zip.start_file(name.as_str(), options)?;
        zip.write_all(&data).map_err(|e| Error::io(&tmp, e))?;
    }
    zip.finish()?;
    std::fs::rename(&tmp, out).map_err(|e| Error::io(out, e))?;
    Ok(out.to_path_buf())
}

/// Writes `dir/OspSystemStructure.xml` and copies the FMUs beside it; returns the XML's path.
pub fn write_osp(sys: &SystemParams, fmus: &FmuFiles, dir: &Path) -> Result<PathBuf, Error> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    for (src, table) in [
        (fmus.gearmesh, &model_description::gearmesh::TABLE),
        (fmus.drivetrain, &d::TABLE),
    ] {
        let dst = dir.join(fmu_file_name(table));
        std::fs::copy(src, &dst).map_err(|e| Error::io(&dst, e))?;
    }
    let path = dir.join("OspSystemStructure.xml");
    std::fs::write(&path, osp_xml(sys)).map_err(|e| Error::io(&path, e))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rated() -> SystemParams {
        let case = crate::case::load(None, &[]).unwrap();
        let r = case.resolve().unwrap();
        SystemParams::new(&r, &case.case.simulation)
    }

    #[test]
    fn every_start_value_names_a_settable_variable_of_its_fmu() {
        let sys = rated();
        for (_, table, params) in components(&sys) {
            for (name, ty, _) in values(params) {
                let vr = table
                    .vr_by_name(&name)
                    .unwrap_or_else(|| panic!("{}: no variable {name}", table.info.model_name));
                let (def, _) = table.lookup(vr).unwrap();
                assert_eq!(type_name(def.ty), ty, "{name}");
                assert!(def.settable_before_init(), "{name}");
            }
        }
        // Drivetrain's steady start uses the case's ratio and nominal load.
        let n = &sys.nominal;
        assert_eq!(
            sys.drivetrain.get_real("gear_ratio"),
            Some(f64::from(n.z2) / f64::from(n.z1))
        );
        assert_eq!(
            sys.drivetrain.get_real("load_torque_constant"),
            Some(n.gear_torque_nm)
        );
        assert_eq!(sys.gearmesh.get_real("tau1"), Some(n.pinion_torque_nm));
    }

    #[test]
    fn connections_join_outputs_to_inputs_of_the_same_unit() {
        let tables = [
            (DRIVETRAIN_NAME, &d::TABLE),
            (GEARMESH_NAME, &model_description::gearmesh::TABLE),
        ];
        let find = |c: &str, v: &str| {
            let t = tables.iter().find(|(n, _)| *n == c).unwrap().1;
            t.lookup(t.vr_by_name(v).unwrap()).unwrap().0
        };
        for (a, va, b, vb) in CONNECTIONS {
            let (from, to) = (find(a, va), find(b, vb));
            assert_eq!(from.causality, Causality::Output, "{a}.{va}");
            assert_eq!(to.causality, Causality::Input, "{b}.{vb}");
            assert_eq!(from.unit, to.unit, "{a}.{va} -> {b}.{vb}");
        }
    }

    #[test]
    fn the_files_name_both_fmus_and_every_connection() {
        let sys = rated();
        let ssd = ssd_xml(&sys);
        let osp = osp_xml(&sys);
        for x in [&ssd, &osp] {
            assert!(x.contains("GearMesh.fmu") && x.contains("Drivetrain.fmu"));
            assert!(x.contains(&num(sys.step_s)));
        }
        assert_eq!(ssd.matches("<ssd:Connection ").count(), CONNECTIONS.len());
        assert_eq!(
            osp.matches("<VariableConnection>").count(),
            CONNECTIONS.len()
        );
        assert!(
            ssd.contains("name=\"k_cos[1]\""),
            "the stiffness harmonics are parameters"
        );
        // numbers read back exactly
        let k = sys.gearmesh.get_real("k_mean").unwrap();
        assert_eq!(num(k).parse::<f64>().unwrap(), k);
    }
}
