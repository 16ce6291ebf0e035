//! modelDescription.xml written from the variable table with quick-xml + serde.

use serde::Serialize;

use crate::{
    guid_of, Causality, Error, Initial, Start, VarDef, VarType, Variability, VariableTable,
};

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct FmiModelDescription {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'static str,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@author")]
    author: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@generationTool")]
    generation_tool: &'static str,
    #[serde(rename = "@variableNamingConvention")]
    variable_naming_convention: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    number_of_event_indicators: u32,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: UnitDefinitions,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    model_structure: ModelStructure,
}

#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@canInterpolateInputs")]
    can_interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    can_run_asynchronuously: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    can_not_use_memory_management_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    provides_directional_derivative: bool,
}

#[derive(Serialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<UnitXml>,
}

#[derive(Serialize)]
struct UnitXml {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base: BaseUnit,
}

#[derive(Serialize)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    s: i32,
    #[serde(rename = "@rad", skip_serializing_if = "is_zero")]
    rad: i32,
}

fn is_zero(v: &i32) -> bool {
    *v == 0
}

#[derive(Serialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<Category>,
}

#[derive(Serialize)]
struct Category {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: f64,
    #[serde(rename = "@stopTime")]
    stop_time: f64,
    #[serde(rename = "@stepSize")]
    step_size: f64,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@causality")]
    causality: &'static str,
    #[serde(rename = "@variability")]
    variability: &'static str,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<&'static str>,
    #[serde(rename = "$value")]
    ty: TypeElement,
}

#[derive(Serialize)]
enum TypeElement {
    Real(RealAttrs),
    Integer(IntegerAttrs),
    Boolean(BooleanAttrs),
}

#[derive(Serialize)]
struct RealAttrs {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<f64>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<f64>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<f64>,
}

#[derive(Serialize)]
struct IntegerAttrs {
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<i32>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<i32>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<i32>,
}

#[derive(Serialize)]
struct BooleanAttrs {
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<bool>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Unknowns,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Unknowns,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<Unknown>,
}

#[derive(Serialize)]
struct Unknown {
    /// 1-based position in ModelVariables.
    #[serde(rename = "@index")]
    index: usize,
    /// The 1-based positions of the inputs it depends on directly, space separated.
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

fn causality_str(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability_str(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial_str(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// Checks the FMI 2.0 rules that the XML schema alone does not: unique names, a start value
/// exactly where one is required, types of start values, Real-only continuity.
fn check(table: &VariableTable) -> Result<(), Error> {
    let fail = |reason: String| Error::Table {
        model: table.info.model_name.to_string(),
        reason,
    };
    let mut names = std::collections::HashSet::new();
    for def in table.vars {
        if !names.insert(def.name) {
            return Err(fail(format!("variable name {} declared twice", def.name)));
        }
        if def.count == 0 {
            return Err(fail(format!("array {} has no elements", def.name)));
        }
        let needs_start = matches!(def.causality, Causality::Input | Causality::Parameter)
            || matches!(def.initial, Some(Initial::Exact) | Some(Initial::Approx));
        let forbids_start = matches!(def.initial, Some(Initial::Calculated))
            || def.causality == Causality::Independent;
        let typed_start = matches!(
            (def.ty, def.start),
            (VarType::Real, Start::Real(_))
                | (VarType::Integer, Start::Integer(_))
                | (VarType::Boolean, Start::Boolean(_))
        );
        if needs_start && !typed_start {
            return Err(fail(format!(
                "{} needs a start value of its own type",
                def.name
            )));
        }
        if forbids_start && def.start != Start::None {
            return Err(fail(format!("{} must not have a start value", def.name)));
        }
        if def.ty != VarType::Real && def.variability == Variability::Continuous {
            return Err(fail(format!(
                "{} is not Real and so cannot be continuous",
                def.name
            )));
        }
    }
    Ok(())
}

fn type_element(def: &VarDef) -> TypeElement {
    match def.ty {
        VarType::Real => TypeElement::Real(RealAttrs {
            unit: def.unit,
            min: def.min,
            max: def.max,
            start: match def.start {
                Start::Real(v) => Some(v),
                _ => None,
            },
        }),
        VarType::Integer => TypeElement::Integer(IntegerAttrs {
            min: def.min.map(|v| v as i32),
            max: def.max.map(|v| v as i32),
            start: match def.start {
                Start::Integer(v) => Some(v),
                _ => None,
            },
        }),
        VarType::Boolean => TypeElement::Boolean(BooleanAttrs {
            start: match def.start {
                Start::Boolean(v) => Some(v),
                _ => None,
            },
        }),
    }
}

/// The 1-based ModelVariables positions of the scalar inputs `names`, space separated.
fn dependency_list(table: &VariableTable, names: &[&str]) -> Result<String, Error> {
    let positions: Vec<(String, usize, Causality)> = table
        .scalars()
        .enumerate()
        .map(|(i, (_, def, k))| (def.element_name(k), i + 1, def.causality))
        .collect();
    let mut out = Vec::new();
    for name in names {
        match positions.iter().find(|(n, ..)| n == name) {
            Some((_, i, Causality::Input)) => out.push(i.to_string()),
            _ => {
                return Err(Error::Table {
                    model: table.info.model_name.into(),
                    reason: format!("an output depends on {name:?}, which is not an input"),
                })
            }
        }
    }
    Ok(out.join(" "))
}

/// Writes the complete modelDescription.xml of `table`.
pub fn write_model_description(table: &VariableTable) -> Result<String, Error> {
    check(table)?;
    let info = &table.info;
    let caps = &info.capabilities;
    let mut variables = Vec::new();
    let mut outputs = Vec::new();
    let mut initial_unknowns = Vec::new();
    for (vr, def, i) in table.scalars() {
        variables.push(ScalarVariable {
            name: def.element_name(i),
            value_reference: vr,
            description: def.description,
            causality: causality_str(def.causality),
            variability: variability_str(def.variability),
            initial: def.initial.map(initial_str),
            ty: type_element(def),
        });
        let index = variables.len();
        if def.causality == Causality::Output {
            let dependencies = def
                .depends_on
                .map(|inputs| dependency_list(table, inputs))
                .transpose()?;
            outputs.push(Unknown {
                index,
                dependencies,
            });
        }
        let initial_unknown = (def.causality == Causality::Output
            && matches!(
                def.initial,
                Some(Initial::Approx) | Some(Initial::Calculated)
            ))
            || def.causality == Causality::CalculatedParameter;
        if initial_unknown {
            initial_unknowns.push(Unknown {
                index,
                dependencies: None,
            });
        }
    }
    let doc = FmiModelDescription {
        fmi_version: "2.0",
        model_name: info.model_name,
        guid: guid_of(table),
        description: info.description,
        author: info.author,
        version: info.version,
        generation_tool: concat!("GearMesh modelDescription ", env!("CARGO_PKG_VERSION")),
        variable_naming_convention: "structured",
        number_of_event_indicators: 0,
        co_simulation: CoSimulation {
            model_identifier: info.model_identifier,
            needs_execution_tool: false,
            can_handle_variable_communication_step_size: caps
                .can_handle_variable_communication_step_size,
            can_interpolate_inputs: caps.can_interpolate_inputs,
            max_output_derivative_order: caps.max_output_derivative_order,
            can_run_asynchronuously: false,
            can_be_instantiated_only_once_per_process: false,
            can_not_use_memory_management_functions: true,
            can_get_and_set_fmu_state: caps.can_get_and_set_fmu_state,
            can_serialize_fmu_state: caps.can_serialize_fmu_state,
            provides_directional_derivative: caps.provides_directional_derivative,
        },
        unit_definitions: UnitDefinitions {
            units: info
                .units
                .iter()
                .map(|u| UnitXml {
                    name: u.name,
                    base: BaseUnit {
                        kg: u.kg,
                        m: u.m,
                        s: u.s,
                        rad: u.rad,
                    },
                })
                .collect(),
        },
        log_categories: LogCategories {
            categories: info
                .log_categories
                .iter()
                .map(|(name, description)| Category { name, description })
                .collect(),
        },
        default_experiment: DefaultExperiment {
            start_time: info.default_experiment.start_time,
            stop_time: info.default_experiment.stop_time,
            step_size: info.default_experiment.step_size,
        },
        model_variables: ModelVariables { variables },
        model_structure: ModelStructure {
            outputs: Unknowns { unknowns: outputs },
            initial_unknowns: Unknowns {
                unknowns: initial_unknowns,
            },
        },
    };
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    doc.serialize(ser)?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}
