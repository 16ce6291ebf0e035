//! A case's system plan as a standard System Structure and Parameterization archive (SSP 1.0,
//! `.ssp`) and as an Open Simulation Platform system structure (`OspSystemStructure.xml`).
//!
//! The files hold the plan of FMUs ([`crate::analysis::MeteredPlan::with_element_fmus`]): one
//! component per plan component (GearMesh.fmu per mesh, Element.fmu per motor, shaft, inertia or
//! torque source) with its start values as parameters, and the plan's connections, so that a
//! co-simulation tool runs the system gearkv's master runs. Written with quick-xml's serde
//! serializer.

use std::io::Write;
use std::path::{Path, PathBuf};

use cosim_engine::{Kind, Value};

use crate::analysis::MeteredPlan;
use model_description::{Causality, VarType, VariableTable};
use serde::Serialize;

use crate::Error;

/// Largest ω_c·h for the system files' fixed step, ω_c the fastest shaft coupling frequency of
/// the plan. A fixed-step master such as libcosim's couples the FMUs explicitly (Jacobi) and
/// holds each input over a step: a delay of about 1.5 h that takes ≈ 0.75·ω_c·h of damping ratio
/// from the coupled modes; at 0.12 they keep most of theirs.
pub const MAX_JACOBI_PRODUCT: f64 = 0.12;

/// The system a file describes: the plan of FMUs, its fixed step and a default stop time.
#[derive(Debug, Clone)]
pub struct SystemFile {
    pub plan: MeteredPlan,
    /// Fixed communication step, s ([`jacobi_step`]).
    pub step_s: f64,
    /// Default stop time, s.
    pub stop_s: f64,
}

/// The plan's step halved until every shaft coupling frequency ω_c satisfies ω_c·h ≤
/// [`MAX_JACOBI_PRODUCT`].
pub fn jacobi_step(plan: &MeteredPlan) -> Result<f64, Error> {
    let rate = crate::analysis::modal::LinearTrain::of(plan)?
        .shaft_rates
        .iter()
        .map(|(_, w)| *w)
        .fold(0.0, f64::max);
    let mut h = plan.step_s;
    while rate * h > MAX_JACOBI_PRODUCT {
        h *= 0.5;
    }
    Ok(h)
}

impl SystemFile {
    /// The system of `plan` (in-process elements become Element.fmu instances).
    pub fn new(plan: &MeteredPlan, stop_s: f64) -> Result<Self, Error> {
        let mut plan = plan.with_element_fmus();
        let step_s = jacobi_step(&plan)?;
        plan.step_s = step_s;
        Ok(Self {
            plan,
            step_s,
            stop_s,
        })
    }

    /// Every FMU model the system instantiates, each once.
    pub fn models(&self) -> Vec<String> {
        let mut m: Vec<String> = self
            .plan
            .components
            .iter()
            .filter_map(|c| match &c.kind {
                Kind::Fmu { model, .. } => Some(model.clone()),
                _ => None,
            })
            .collect();
        m.sort();
        m.dedup();
        m
    }
}

/// The variable table of an FMU model this workspace builds.
pub fn table_of(model: &str) -> Result<&'static VariableTable, Error> {
    crate::package::by_name(model)
        .map(|s| &s.table)
        .ok_or_else(|| {
            Error::Usage(format!(
                "the system uses model {model:?}, which this workspace does not build"
            ))
        })
}

fn type_of(table: &VariableTable, name: &str) -> Result<VarType, Error> {
    table
        .vr_by_name(name)
        .and_then(|vr| table.lookup(vr))
        .map(|(d, _)| d.ty)
        .ok_or_else(|| {
            Error::Usage(format!(
                "{}: no variable {name} for a start value",
                table.info.model_name
            ))
        })
}

/// A start value as the FMU variable's type: (type, value text).
fn typed(table: &VariableTable, name: &str, v: &Value) -> Result<(VarType, String), Error> {
    let ty = type_of(table, name)?;
    let text = match (ty, v) {
        (VarType::Real, Value::Real(x)) => format!("{x:?}"),
        (VarType::Real, Value::Integer(x)) => format!("{:?}", *x as f64),
        (VarType::Integer, Value::Integer(x)) => x.to_string(),
        (VarType::Boolean, Value::Boolean(x)) => x.to_string(),
        (ty, v) => {
            return Err(Error::Usage(format!(
                "{}.{name} is {ty:?}; the plan's start value {v:?} is not",
                table.info.model_name
            )))
        }
    };
    Ok((ty, text))
}

/// A component's start values as (name, FMU type, value text).
fn typed_starts(
    c: &cosim_engine::ComponentPlan,
    table: &VariableTable,
) -> Result<Vec<(String, VarType, String)>, Error> {
    c.start
        .iter()
        .map(|(name, v)| typed(table, name, v).map(|(ty, text)| (name.clone(), ty, text)))
        .collect()
}

/// (component name, model, table) of every component.
fn components(sys: &SystemFile) -> Result<Vec<(&str, &str, &'static VariableTable)>, Error> {
    sys.plan
        .components
        .iter()
        .map(|c| match &c.kind {
            Kind::Fmu { model, .. } => Ok((c.name.as_str(), model.as_str(), table_of(model)?)),
            _ => Err(Error::Usage(format!("component {} is not an FMU", c.name))),
        })
        .collect()
}

// ---- SSP 1.0 SystemStructure.ssd ----

#[derive(Serialize)]
#[serde(rename = "ssd:SystemStructureDescription")]
struct Ssd<'a> {
    #[serde(rename = "@version")]
    version: &'a str,
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@xmlns:ssd")]
    ns_ssd: &'a str,
    #[serde(rename = "@xmlns:ssc")]
    ns_ssc: &'a str,
    #[serde(rename = "@xmlns:ssv")]
    ns_ssv: &'a str,
    #[serde(rename = "@xmlns:osp")]
    ns_osp: &'a str,
    #[serde(rename = "ssd:System")]
    system: System<'a>,
    #[serde(rename = "ssd:DefaultExperiment")]
    experiment: Experiment,
}

#[derive(Serialize)]
struct System<'a> {
    #[serde(rename = "@name")]
    name: &'a str,
    #[serde(rename = "@description")]
    description: String,
    #[serde(rename = "ssd:Elements")]
    elements: Elements,
    #[serde(rename = "ssd:Connections")]
    connections: Connections,
}

#[derive(Serialize)]
struct Elements {
    #[serde(rename = "ssd:Component")]
    components: Vec<Component>,
}

#[derive(Serialize)]
struct Component {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@type")]
    ty: &'static str,
    #[serde(rename = "@source")]
    source: String,
    #[serde(rename = "ssd:Connectors")]
    connectors: Connectors,
    #[serde(rename = "ssd:ParameterBindings")]
    bindings: Bindings,
}

#[derive(Serialize)]
struct Connectors {
    #[serde(rename = "ssd:Connector")]
    connectors: Vec<Connector>,
}

#[derive(Serialize)]
struct Connector {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@kind")]
    kind: &'static str,
    #[serde(rename = "$value")]
    ty: ConnectorType,
}

#[derive(Serialize)]
enum ConnectorType {
    #[serde(rename = "ssc:Real")]
    Real,
    #[serde(rename = "ssc:Integer")]
    Integer,
    #[serde(rename = "ssc:Boolean")]
    Boolean,
}

#[derive(Serialize)]
struct Bindings {
    #[serde(rename = "ssd:ParameterBinding")]
    binding: Binding,
}

#[derive(Serialize)]
struct Binding {
    #[serde(rename = "ssd:ParameterValues")]
    values: ParameterValues,
}

#[derive(Serialize)]
struct ParameterValues {
    #[serde(rename = "ssv:ParameterSet")]
    set: ParameterSet,
}

#[derive(Serialize)]
struct ParameterSet {
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "ssv:Parameters")]
    parameters: Parameters,
}

#[derive(Serialize)]
struct Parameters {
    #[serde(rename = "ssv:Parameter")]
    parameters: Vec<Parameter>,
}

#[derive(Serialize)]
struct Parameter {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "$value")]
    value: ParameterValue,
}

/// A start value of type `ty` as the element its format names for the type, with the value as
/// its `value` attribute: `$ty::new(ty, value)`.
macro_rules! typed_value {
    ($name:ident: $real:literal, $integer:literal, $boolean:literal) => {
        #[derive(Serialize)]
        enum $name {
            #[serde(rename = $real)]
            Real {
                #[serde(rename = "@value")]
                value: String,
            },
            #[serde(rename = $integer)]
            Integer {
                #[serde(rename = "@value")]
                value: String,
            },
            #[serde(rename = $boolean)]
            Boolean {
                #[serde(rename = "@value")]
                value: String,
            },
        }

        impl $name {
            fn new(ty: VarType, value: String) -> $name {
                match ty {
                    VarType::Real => $name::Real { value },
                    VarType::Integer => $name::Integer { value },
                    VarType::Boolean => $name::Boolean { value },
                }
            }
        }
    };
}

typed_value!(ParameterValue: "ssv:Real", "ssv:Integer", "ssv:Boolean");

#[derive(Serialize)]
struct Connections {
    #[serde(rename = "ssd:Connection")]
    connections: Vec<SsdConnection>,
}

#[derive(Serialize)]
struct SsdConnection {
    #[serde(rename = "@startElement")]
    start_element: String,
    #[serde(rename = "@startConnector")]
    start_connector: String,
    #[serde(rename = "@endElement")]
    end_element: String,
    #[serde(rename = "@endConnector")]
    end_connector: String,
}

#[derive(Serialize)]
struct Experiment {
    #[serde(rename = "@startTime")]
    start_time: f64,
    #[serde(rename = "@stopTime")]
    stop_time: f64,
    #[serde(rename = "ssd:Annotations")]
    annotations: Annotations,
}

#[derive(Serialize)]
struct Annotations {
    #[serde(rename = "ssc:Annotation")]
    annotation: Annotation,
}

#[derive(Serialize)]
struct Annotation {
    #[serde(rename = "@type")]
    ty: &'static str,
    #[serde(rename = "osp:Algorithm")]
    algorithm: Algorithm,
}

#[derive(Serialize)]
struct Algorithm {
    #[serde(rename = "osp:FixedStepAlgorithm")]
    fixed_step: FixedStep,
}

#[derive(Serialize)]
struct FixedStep {
    #[serde(rename = "@baseStepSize")]
    base_step_size: f64,
}

fn to_xml(value: &impl Serialize) -> Result<String, Error> {
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let mut ser = quick_xml::se::Serializer::new(&mut out);
    ser.indent(' ', 2);
    value
        .serialize(ser)
        .map_err(|e| Error::Usage(format!("writing the system file: {e}")))?;
    out.push('\n');
    Ok(out)
}

/// `path` split into (component, variable).
fn split(path: &str) -> (String, String) {
    let (c, v) = cosim_engine::plan::split(path).unwrap_or((path, ""));
    (c.to_string(), v.to_string())
}

/// Each connection of the plan as its two ends, (component, variable) from and to.
fn ends(sys: &SystemFile) -> impl Iterator<Item = ((String, String), (String, String))> + '_ {
    (sys.plan.connections.iter()).map(|c| (split(&c.from), split(&c.to)))
}

/// SystemStructure.ssd (SSP 1.0) with the FMUs at `resources/<modelIdentifier>.fmu`, inline
/// parameter sets, and the OSP fixed-step algorithm annotation that libcosim reads.
pub fn ssd_xml(sys: &SystemFile) -> Result<String, Error> {
    let mut elements = Vec::new();
    for (c, (name, model, table)) in sys.plan.components.iter().zip(components(sys)?) {
        // Every output, and the inputs the plan connects (an SSP importer may expect every
        // input connector to be connected; the others keep their start values).
        let connected = |v: &str| {
            sys.plan
                .connections
                .iter()
                .any(|k| k.to == format!("{name}.{v}"))
        };
        let connectors = table
            .scalars()
            .filter_map(|(_, def, i)| {
                let kind = match def.causality {
                    Causality::Input if connected(&def.element_name(i)) => "input",
                    Causality::Output => "output",
                    _ => return None,
                };
                let ty = match def.ty {
                    VarType::Real => ConnectorType::Real,
                    VarType::Integer => ConnectorType::Integer,
                    VarType::Boolean => ConnectorType::Boolean,
                };
                Some(Connector {
                    name: def.element_name(i),
                    kind,
                    ty,
                })
            })
            .collect();
        let parameters = typed_starts(c, table)?
            .into_iter()
            .map(|(name, ty, value)| Parameter {
                name,
                value: ParameterValue::new(ty, value),
            })
            .collect();
        elements.push(Component {
            name: name.to_string(),
            ty: "application/x-fmu-sharedlibrary",
            source: format!("resources/{model}.fmu"),
            connectors: Connectors { connectors },
            bindings: Bindings {
                binding: Binding {
                    values: ParameterValues {
                        set: ParameterSet {
                            version: "1.0",
                            name: format!("{name}_{}", sys.plan.name),
                            parameters: Parameters { parameters },
                        },
                    },
                },
            },
        });
    }
    let connections = ends(sys)
        .map(|((a, va), (b, vb))| SsdConnection {
            start_element: a,
            start_connector: va,
            end_element: b,
            end_connector: vb,
        })
        .collect();
    to_xml(&Ssd {
        version: "1.0",
        name: format!("GearSystem_{}", sys.plan.name),
        ns_ssd: "http://ssp-standard.org/SSP1/SystemStructureDescription",
        ns_ssc: "http://ssp-standard.org/SSP1/SystemStructureCommon",
        ns_ssv: "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
        ns_osp: "http://opensimulationplatform.com/SSP/OSPAnnotations",
        system: System {
            name: "GearSystem",
            description: format!("gearkv system plan of case {}", sys.plan.name),
            elements: Elements {
                components: elements,
            },
            connections: Connections { connections },
        },
        experiment: Experiment {
            start_time: 0.0,
            stop_time: sys.stop_s,
            annotations: Annotations {
                annotation: Annotation {
                    ty: "com.opensimulationplatform",
                    algorithm: Algorithm {
                        fixed_step: FixedStep {
                            base_step_size: sys.step_s,
                        },
                    },
                },
            },
        },
    })
}

// ---- OspSystemStructure.xml ----

#[derive(Serialize)]
#[serde(rename = "OspSystemStructure")]
struct Osp {
    #[serde(rename = "@xmlns")]
    ns: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "StartTime")]
    start_time: f64,
    #[serde(rename = "BaseStepSize")]
    base_step_size: f64,
    #[serde(rename = "Algorithm")]
    algorithm: &'static str,
    #[serde(rename = "Simulators")]
    simulators: Simulators,
    #[serde(rename = "Connections")]
    connections: OspConnections,
}

#[derive(Serialize)]
struct Simulators {
    #[serde(rename = "Simulator")]
    simulators: Vec<Simulator>,
}

#[derive(Serialize)]
struct Simulator {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@source")]
    source: String,
    #[serde(rename = "@stepSize")]
    step_size: f64,
    #[serde(rename = "InitialValues")]
    initial: InitialValues,
}

#[derive(Serialize)]
struct InitialValues {
    #[serde(rename = "InitialValue")]
    values: Vec<InitialValue>,
}

#[derive(Serialize)]
struct InitialValue {
    #[serde(rename = "@variable")]
    variable: String,
    #[serde(rename = "$value")]
    value: OspValue,
}

typed_value!(OspValue: "Real", "Integer", "Boolean");

#[derive(Serialize)]
struct OspConnections {
    #[serde(rename = "VariableConnection")]
    connections: Vec<VariableConnection>,
}

#[derive(Serialize)]
struct VariableConnection {
    #[serde(rename = "Variable")]
    variables: [OspVariable; 2],
}

#[derive(Serialize)]
struct OspVariable {
    #[serde(rename = "@simulator")]
    simulator: String,
    #[serde(rename = "@name")]
    name: String,
}

/// OspSystemStructure.xml with the FMUs next to it (`source="<modelIdentifier>.fmu"`).
pub fn osp_xml(sys: &SystemFile) -> Result<String, Error> {
    let mut simulators = Vec::new();
    for (c, (name, model, table)) in sys.plan.components.iter().zip(components(sys)?) {
        let values = typed_starts(c, table)?
            .into_iter()
            .map(|(variable, ty, value)| InitialValue {
                variable,
                value: OspValue::new(ty, value),
            })
            .collect();
        simulators.push(Simulator {
            name: name.to_string(),
            source: format!("{model}.fmu"),
            step_size: sys.step_s,
            initial: InitialValues { values },
        });
    }
    let connections = ends(sys)
        .map(|((a, va), (b, vb))| VariableConnection {
            variables: [
                OspVariable {
                    simulator: a,
                    name: va,
                },
                OspVariable {
                    simulator: b,
                    name: vb,
                },
            ],
        })
        .collect();
    to_xml(&Osp {
        ns: "http://opensimulationplatform.com/MSMI/OSPSystemStructure",
        version: "0.1",
        start_time: 0.0,
        base_step_size: sys.step_s,
        algorithm: "fixedStep",
        simulators: Simulators { simulators },
        connections: OspConnections { connections },
    })
}

/// The FMU archive of each model the system needs, (model, bytes).
pub type FmuArchives = Vec<(String, Vec<u8>)>;

fn archive<'a>(fmus: &'a FmuArchives, model: &str) -> Result<&'a [u8], Error> {
    fmus.iter()
        .find(|(m, _)| m == model)
        .map(|(_, b)| b.as_slice())
        .ok_or_else(|| Error::Usage(format!("no FMU archive for model {model}")))
}

/// Writes the `.ssp` archive at `out`: SystemStructure.ssd and resources/<model>.fmu.
pub fn write_ssp(sys: &SystemFile, fmus: &FmuArchives, out: &Path) -> Result<PathBuf, Error> {
    let mut entries = vec![(
        "SystemStructure.ssd".to_string(),
        ssd_xml(sys)?.into_bytes(),
    )];
    for model in sys.models() {
        entries.push((
            format!("resources/{model}.fmu"),
            archive(fmus, &model)?.to_vec(),
        ));
    }
    let mut buf = std::io::Cursor::new(Vec::new());
    {
        let mut zip = zip::ZipWriter::new(&mut buf);
        let options = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        for (name, data) in entries {
            zip.start_file(name.as_str(), options)?;
            zip.write_all(&data).map_err(|e| Error::io(out, e))?;
        }
        zip.finish()?;
    }
    fmu_packaging::write_atomically(out, &buf.into_inner())?;
    Ok(out.to_path_buf())
}

/// Writes `dir/OspSystemStructure.xml` and the FMUs beside it; returns the XML's path.
pub fn write_osp(sys: &SystemFile, fmus: &FmuArchives, dir: &Path) -> Result<PathBuf, Error> {
    for model in sys.models() {
        fmu_packaging::write_atomically(&dir.join(format!("{model}.fmu")), archive(fmus, &model)?)?;
    }
    let path = dir.join("OspSystemStructure.xml");
    fmu_packaging::write_atomically(&path, osp_xml(sys)?.as_bytes())?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rated() -> SystemFile {
        let case = crate::case::load(None, &[]).unwrap();
        let (plan, _) = crate::plan::case_plan(&case, 54_600.0, "GearMesh").unwrap();
        SystemFile::new(&plan, 0.2).unwrap()
    }

    #[test]
    fn every_start_value_names_a_settable_variable_of_its_fmu() {
        let sys = rated();
        for (c, (_, _, table)) in sys.plan.components.iter().zip(components(&sys).unwrap()) {
            for name in c.start.keys() {
                let (def, _) = table.lookup(table.vr_by_name(name).unwrap()).unwrap();
                assert!(def.settable_before_init(), "{}.{name}", c.name);
            }
        }
    }

    #[test]
    fn connections_join_outputs_to_inputs() {
        let sys = rated();
        let tables = components(&sys).unwrap();
        let find = |path: &str| {
            let (c, v) = split(path);
            let t = tables.iter().find(|(n, ..)| *n == c).unwrap().2;
            t.lookup(t.vr_by_name(&v).unwrap()).unwrap().0
        };
        for c in &sys.plan.connections {
            assert_eq!(find(&c.from).causality, Causality::Output, "{}", c.from);
            assert_eq!(find(&c.to).causality, Causality::Input, "{}", c.to);
            assert_eq!(
                find(&c.from).unit,
                find(&c.to).unit,
                "{} -> {}",
                c.from,
                c.to
            );
        }
    }

    #[test]
    fn the_files_name_every_fmu_and_connection() {
        let sys = rated();
        let ssd = ssd_xml(&sys).unwrap();
        let osp = osp_xml(&sys).unwrap();
        for x in [&ssd, &osp] {
            assert!(x.contains("GearMesh.fmu") && x.contains("Element.fmu"));
        }
        let n = sys.plan.connections.len();
        assert_eq!(ssd.matches("<ssd:Connection ").count(), n, "{ssd}");
        assert_eq!(osp.matches("<VariableConnection>").count(), n, "{osp}");
        assert!(
            ssd.contains("name=\"k_cos[1]\""),
            "the stiffness harmonics are parameters"
        );
        assert!(ssd.contains("<ssc:Real/>"), "{}", &ssd[..2000]);
        assert!(ssd.contains("<ssv:Real value="), "{}", &ssd[..3000]);
    }
}
