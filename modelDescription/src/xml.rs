//! modelDescription.xml written from the variable table with quick-xml + serde, as the
//! `fmi2-schema` types the importer reads.

use fmi2_schema as x;
use serde::Serialize;

use crate::{
    guid_of, Causality, Error, Initial, Start, VarDef, VarType, Variability, VariableTable,
};

fn causality(c: Causality) -> x::Causality {
    match c {
        Causality::Parameter => x::Causality::Parameter,
        Causality::CalculatedParameter => x::Causality::CalculatedParameter,
        Causality::Input => x::Causality::Input,
        Causality::Output => x::Causality::Output,
        Causality::Local => x::Causality::Local,
        Causality::Independent => x::Causality::Independent,
    }
}

fn variability(v: Variability) -> x::Variability {
    match v {
        Variability::Constant => x::Variability::Constant,
        Variability::Fixed => x::Variability::Fixed,
        Variability::Tunable => x::Variability::Tunable,
        Variability::Discrete => x::Variability::Discrete,
        Variability::Continuous => x::Variability::Continuous,
    }
}

fn initial(i: Initial) -> x::Initial {
    match i {
        Initial::Exact => x::Initial::Exact,
        Initial::Approx => x::Initial::Approx,
        Initial::Calculated => x::Initial::Calculated,
    }
}

/// Checks the FMI 2.0 rules that the XML schema alone does not: unique names, a start value
/// exactly where one is required, types of start values, Real-only continuity.
pub(crate) fn check(table: &VariableTable) -> Result<(), Error> {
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

/// The variable's `<ScalarVariable>` element.
fn scalar_variable(def: &VarDef, vr: u32, i: u32) -> x::ScalarVariable {
    let mut v = x::ScalarVariable {
        name: def.element_name(i),
        value_reference: vr,
        description: Some(def.description.to_string()),
        causality: Some(causality(def.causality)),
        variability: Some(variability(def.variability)),
        initial: def.initial.map(initial),
        can_handle_multiple_set_per_time_instant: None,
        real: None,
        integer: None,
        boolean: None,
        string: None,
        enumeration: None,
    };
    match def.ty {
        VarType::Real => {
            v.real = Some(x::RealAttributes {
                unit: def.unit.map(str::to_string),
                min: def.min,
                max: def.max,
                start: match def.start {
                    Start::Real(s) => Some(s),
                    _ => None,
                },
                ..Default::default()
            })
        }
        VarType::Integer => {
            v.integer = Some(x::IntegerAttributes {
                min: def.min.map(|m| m as i32),
                max: def.max.map(|m| m as i32),
                start: match def.start {
                    Start::Integer(s) => Some(s),
                    _ => None,
                },
                ..Default::default()
            })
        }
        VarType::Boolean => {
            v.boolean = Some(x::BooleanAttributes {
                start: match def.start {
                    Start::Boolean(s) => Some(s),
                    _ => None,
                },
                ..Default::default()
            })
        }
    }
    v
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
        variables.push(scalar_variable(def, vr, i));
        let index = variables.len() as u32;
        if def.causality == Causality::Output {
            let dependencies = def
                .depends_on
                .map(|inputs| dependency_list(table, inputs))
                .transpose()?;
            outputs.push(x::Unknown {
                index,
                dependencies,
                dependencies_kind: None,
            });
        }
        if def.is_initial_unknown() {
            initial_unknowns.push(x::Unknown {
                index,
                dependencies: None,
                dependencies_kind: None,
            });
        }
    }
    let owned = |s: &str| Some(s.to_string());
    let doc = x::ModelDescription {
        fmi_version: "2.0".into(),
        model_name: info.model_name.into(),
        guid: guid_of(table),
        description: owned(info.description),
        author: owned(info.author),
        version: owned(info.version),
        copyright: None,
        license: None,
        generation_tool: owned(concat!(
            "GearMesh modelDescription ",
            env!("CARGO_PKG_VERSION")
        )),
        generation_date_and_time: None,
        variable_naming_convention: owned("structured"),
        number_of_event_indicators: Some(0),
        model_exchange: None,
        co_simulation: Some(x::CoSimulation {
            model_identifier: info.model_identifier.into(),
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
            source_files: None,
        }),
        unit_definitions: Some(x::UnitDefinitions {
            units: info
                .units
                .iter()
                .map(|u| x::Unit {
                    name: u.name.into(),
                    base_unit: Some(x::BaseUnit {
                        kg: u.kg,
                        m: u.m,
                        s: u.s,
                        a: 0,
                        k: 0,
                        mol: 0,
                        cd: 0,
                        rad: u.rad,
                        factor: 1.0,
                        offset: 0.0,
                    }),
                    display_units: Vec::new(),
                })
                .collect(),
        }),
        type_definitions: None,
        log_categories: Some(x::LogCategories {
            categories: info
                .log_categories
                .iter()
                .map(|(name, description)| x::LogCategory {
                    name: name.to_string(),
                    description: Some(description.to_string()),
                })
                .collect(),
        }),
        default_experiment: Some(x::DefaultExperiment {
            start_time: Some(info.default_experiment.start_time),
            stop_time: Some(info.default_experiment.stop_time),
            tolerance: None,
            step_size: Some(info.default_experiment.step_size),
        }),
        vendor_annotations: None,
        model_variables: x::ModelVariables { variables },
        model_structure: Some(x::ModelStructure {
            outputs: Some(x::Unknowns { unknowns: outputs }),
            derivatives: None,
            initial_unknowns: Some(x::Unknowns {
                unknowns: initial_unknowns,
            }),
        }),
    };
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    doc.serialize(ser)?;
    Ok(format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n"
    ))
}
