//! modelDescription.xml of an FMI 2.0 FMU, parsed with quick-xml + serde (FMI 3.0 documents
//! are parsed by `model_description3` into the same types).
//!
//! The serde structs are the `fmi2-schema` crate's (`raw` here), which the writer of this
//! workspace's FMUs serializes too: every attribute is optional where the schema allows it,
//! unknown attributes and elements (Annotations, VendorAnnotations' tool-specific content, ...)
//! are skipped. They are then turned into the public types below, which is where the FMI rules
//! this importer relies on are checked.

use std::collections::HashMap;

pub use fmi2_schema::{
    BaseUnit, BooleanAttributes, Causality, DisplayUnit, EnumerationItem, Initial,
    IntegerAttributes, LogCategory, RealAttributes, StringAttributes, Variability,
};

use crate::Error;

/// The parsed model description.
#[derive(Debug, Clone)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub description: Option<String>,
    pub author: Option<String>,
    pub version: Option<String>,
    pub copyright: Option<String>,
    pub license: Option<String>,
    pub generation_tool: Option<String>,
    pub generation_date_and_time: Option<String>,
    /// "flat" (the default) or "structured".
    pub variable_naming_convention: String,
    pub number_of_event_indicators: Option<u32>,
    pub co_simulation: CoSimulation,
    /// The model-exchange `modelIdentifier`, if the FMU also supports model exchange.
    pub model_exchange_identifier: Option<String>,
    pub unit_definitions: Vec<UnitDefinition>,
    pub type_definitions: Vec<SimpleType>,
    pub log_categories: Vec<LogCategory>,
    pub default_experiment: Option<DefaultExperiment>,
    /// Names of the tools that left `<VendorAnnotations>`.
    pub vendor_annotation_tools: Vec<String>,
    pub variables: Vec<ScalarVariable>,
    pub model_structure: ModelStructure,
    pub(crate) by_name: HashMap<String, usize>,
    /// FMI 3.0: how the scalar view maps to the FMU's variables.
    pub(crate) fmi3: Option<std::sync::Arc<crate::layout3::Layout3>>,
}

/// The `<CoSimulation>` element: identifier and capability flags.
#[derive(Debug, Clone, PartialEq)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub can_interpolate_inputs: bool,
    pub max_output_derivative_order: u32,
    pub can_run_asynchronuously: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_not_use_memory_management_functions: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivative: bool,
    pub source_files: Vec<String>,
}

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// `<Unit>` of `<UnitDefinitions>`.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitDefinition {
    pub name: String,
    pub base_unit: Option<BaseUnit>,
    pub display_units: Vec<DisplayUnit>,
}

/// `<SimpleType>` of `<TypeDefinitions>`.
#[derive(Debug, Clone, PartialEq)]
pub struct SimpleType {
    pub name: String,
    pub description: Option<String>,
    pub kind: SimpleTypeKind,
}

#[derive(Debug, Clone, PartialEq)]
pub enum SimpleTypeKind {
    Real {
        quantity: Option<String>,
        unit: Option<String>,
        display_unit: Option<String>,
        relative_quantity: bool,
        min: Option<f64>,
        max: Option<f64>,
        nominal: Option<f64>,
        unbounded: bool,
    },
    Integer {
        quantity: Option<String>,
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean,
    String,
    Enumeration {
        quantity: Option<String>,
        items: Vec<EnumerationItem>,
    },
}

/// A `<ScalarVariable>`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub description: Option<String>,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub can_handle_multiple_set_per_time_instant: Option<bool>,
    pub kind: VariableKind,
}

/// The type element of a variable with its attributes.
#[derive(Debug, Clone, PartialEq)]
pub enum VariableKind {
    Real(RealAttributes),
    Integer(IntegerAttributes),
    Boolean(BooleanAttributes),
    String(StringAttributes),
    Enumeration(IntegerAttributes),
}

impl ScalarVariable {
    /// The variable's own `unit` attribute (Real only); see [`ModelDescription::unit_of`].
    pub fn unit(&self) -> Option<&str> {
        match &self.kind {
            VariableKind::Real(r) => r.unit.as_deref(),
            _ => None,
        }
    }

    pub fn declared_type(&self) -> Option<&str> {
        match &self.kind {
            VariableKind::Real(a) => a.declared_type.as_deref(),
            VariableKind::Integer(a) | VariableKind::Enumeration(a) => a.declared_type.as_deref(),
            VariableKind::Boolean(a) => a.declared_type.as_deref(),
            VariableKind::String(a) => a.declared_type.as_deref(),
        }
    }

    /// The Real start value, if this is a Real with one.
    pub fn real_start(&self) -> Option<f64> {
        match &self.kind {
            VariableKind::Real(r) => r.start,
            _ => None,
        }
    }

    /// "Real", "Integer", "Boolean", "String" or "Enumeration".
    pub fn type_name(&self) -> &'static str {
        match self.kind {
            VariableKind::Real(_) => "Real",
            VariableKind::Integer(_) => "Integer",
            VariableKind::Boolean(_) => "Boolean",
            VariableKind::String(_) => "String",
            VariableKind::Enumeration(_) => "Enumeration",
        }
    }
}

/// `<ModelStructure>`; indices are 1-based positions in `variables`, as in the XML.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelStructure {
    pub outputs: Vec<Unknown>,
    pub derivatives: Vec<Unknown>,
    pub initial_unknowns: Vec<Unknown>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Unknown {
    pub index: u32,
    /// `None`: depends on all knowns; `Some(vec![])`: on none.
    pub dependencies: Option<Vec<u32>>,
    pub dependencies_kind: Option<Vec<String>>,
}

impl ModelDescription {
    /// Whether this is an FMI 3.0 model description (seen as scalars: see the crate docs).
    pub fn is_fmi3(&self) -> bool {
        self.fmi3.is_some()
    }

    /// FMI 3.0: the FMU's own value reference of the scalar `vr` of this view and its
    /// element's 0-based row-major position in the array as declared (0 for a scalar
    /// variable). `None` for FMI 2.0 or an unknown `vr`.
    pub fn fmi3_value_reference(&self, vr: u32) -> Option<(u32, usize)> {
        let l = self.fmi3.as_ref()?;
        let s = l.scalars.get(vr as usize)?;
        Some((l.vars[s.var].vr, s.elem))
    }

    /// FMI 3.0: the value reference (in this view) of the input declared as the derivative of
    /// input `vr`, which carries FMI 2.0's input derivative. `None` for FMI 2.0, or when none
    /// is declared.
    pub fn input_derivative_of(&self, vr: u32) -> Option<u32> {
        self.fmi3.as_ref()?;
        let target = vr.checked_add(1)?;
        self.variables
            .iter()
            .find(|v| {
                v.causality == Causality::Input
                    && matches!(&v.kind, VariableKind::Real(r) if r.derivative == Some(target))
            })
            .map(|v| v.value_reference)
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, Error> {
        match self.by_name.get(name) {
            Some(&i) => Ok(&self.variables[i]),
            None => Err(Error::UnknownVariable {
                model: self.model_name.clone(),
                name: name.to_string(),
                suggestion: self.closest_name(name),
            }),
        }
    }

    /// The value reference of the variable called `name`.
    pub fn vr(&self, name: &str) -> Result<u32, Error> {
        self.variable(name).map(|v| v.value_reference)
    }

    /// The value references of several variables, in order; an error names every unknown one.
    pub fn vrs(&self, names: &[&str]) -> Result<Vec<u32>, Error> {
        let mut vrs = Vec::with_capacity(names.len());
        let mut unknown = Vec::new();
        for n in names {
            match self.by_name.get(*n) {
                Some(&i) => vrs.push(self.variables[i].value_reference),
                None => unknown.push((n.to_string(), self.closest_name(n))),
            }
        }
        match unknown.len() {
            0 => Ok(vrs),
            1 => {
                let (name, suggestion) = unknown.remove(0);
                Err(Error::UnknownVariable {
                    model: self.model_name.clone(),
                    name,
                    suggestion,
                })
            }
            _ => Err(Error::UnknownVariables {
                model: self.model_name.clone(),
                names: unknown,
            }),
        }
    }

    /// The variables listed in `<ModelStructure><Outputs>`, in order.
    pub fn outputs(&self) -> impl Iterator<Item = &ScalarVariable> {
        self.model_structure
            .outputs
            .iter()
            .map(|u| &self.variables[u.index as usize - 1])
    }

    /// The simple type a `declaredType` names.
    pub fn type_definition(&self, name: &str) -> Option<&SimpleType> {
        self.type_definitions.iter().find(|t| t.name == name)
    }

    /// The unit of a Real variable: its own, else its declared type's.
    pub fn unit_of<'a>(&'a self, var: &'a ScalarVariable) -> Option<&'a str> {
        var.unit().or_else(|| {
            let t = self.type_definition(var.declared_type()?)?;
            match &t.kind {
                SimpleTypeKind::Real { unit, .. } => unit.as_deref(),
                _ => None,
            }
        })
    }

    fn closest_name(&self, name: &str) -> Option<String> {
        let lower = name.to_lowercase();
        self.variables
            .iter()
            .map(|v| (edit_distance(&lower, &v.name.to_lowercase()), &v.name))
            .filter(|(d, _)| *d <= 2.max(name.len() / 3))
            .min_by_key(|(d, _)| *d)
            .map(|(_, n)| n.clone())
    }
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != *cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

pub(crate) fn deserialize<'de, T: serde::Deserialize<'de>>(
    xml: &'de str,
    file: &str,
) -> Result<T, Error> {
    let mut de = quick_xml::de::Deserializer::from_str(xml);
    T::deserialize(&mut de).map_err(|e| {
        let reader = de.get_ref().get_ref();
        let offset = match e {
            quick_xml::DeError::InvalidXml(_) => reader.error_position(),
            _ => reader.buffer_position(),
        };
        let (line, column) = line_column(xml, offset as usize);
        Error::Xml {
            file: file.to_string(),
            line,
            column,
            message: e.to_string(),
        }
    })
}

/// 1-based line and column of a byte offset.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let before = &text.as_bytes()[..offset.min(text.len())];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let line_start = before
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |p| p + 1);
    let column = String::from_utf8_lossy(&before[line_start..])
        .chars()
        .count()
        + 1;
    (line, column)
}

/// A [`ModelDescription`] from `raw`, either version's serde mirror of the document: the root's
/// attributes and elements both versions name alike, and the other fields as given.
macro_rules! model_description {
    ($raw:ident { $($field:ident $(: $value:expr)?,)* }) => {
        $crate::ModelDescription {
            model_name: $raw.model_name,
            description: $raw.description,
            author: $raw.author,
            version: $raw.version,
            copyright: $raw.copyright,
            license: $raw.license,
            generation_tool: $raw.generation_tool,
            generation_date_and_time: $raw.generation_date_and_time,
            variable_naming_convention: $raw
                .variable_naming_convention
                .unwrap_or_else(|| "flat".into()),
            model_exchange_identifier: $raw.model_exchange.map(|m| m.model_identifier),
            unit_definitions: $crate::model_description::unit_definitions($raw.unit_definitions),
            log_categories: $raw.log_categories.map(|l| l.categories).unwrap_or_default(),
            default_experiment: $crate::model_description::default_experiment(
                $raw.default_experiment,
            ),
            $($field $(: $value)?,)*
        }
    };
}
pub(crate) use model_description;

/// UnitDefinitions: alike in FMI 2.0 and 3.0 (fmi2-schema's types serve both).
pub(crate) fn unit_definitions(units: Option<raw::UnitDefinitions>) -> Vec<UnitDefinition> {
    units
        .map(|u| u.units)
        .unwrap_or_default()
        .into_iter()
        .map(|u| UnitDefinition {
            name: u.name,
            base_unit: u.base_unit,
            display_units: u.display_units,
        })
        .collect()
}

/// DefaultExperiment: alike in FMI 2.0 and 3.0.
pub(crate) fn default_experiment(
    experiment: Option<raw::DefaultExperiment>,
) -> Option<DefaultExperiment> {
    experiment.map(|d| DefaultExperiment {
        start_time: d.start_time,
        stop_time: d.stop_time,
        tolerance: d.tolerance,
        step_size: d.step_size,
    })
}

/// An FMI 2.0 document.
pub(crate) fn parse(xml: &str, file: &str) -> Result<ModelDescription, Error> {
    let raw: raw::ModelDescription = deserialize(xml, file)?;
    convert(raw, file)
}

/// The error of an invalid model description `file`.
fn invalid(file: &str, reason: String) -> Error {
    Error::InvalidModelDescription {
        file: file.to_string(),
        reason,
    }
}

fn convert(raw: raw::ModelDescription, file: &str) -> Result<ModelDescription, Error> {
    let cs = raw.co_simulation.ok_or_else(|| Error::NotCoSimulation {
        file: file.to_string(),
    })?;
    if cs.model_identifier.trim().is_empty() {
        return Err(invalid(
            file,
            "CoSimulation has an empty modelIdentifier".into(),
        ));
    }
    if raw.guid.trim().is_empty() {
        return Err(invalid(file, "the guid attribute is empty".into()));
    }
    let co_simulation = co_simulation(cs);
    let (variables, by_name) = scalar_variables(raw.model_variables.variables, file)?;
    let n = variables.len();
    let ms = raw.model_structure.unwrap_or_default();
    let model_structure = ModelStructure {
        outputs: unknowns(ms.outputs, "Outputs", n, file)?,
        derivatives: unknowns(ms.derivatives, "Derivatives", n, file)?,
        initial_unknowns: unknowns(ms.initial_unknowns, "InitialUnknowns", n, file)?,
    };
    let type_definitions = raw
        .type_definitions
        .map(|t| t.types)
        .unwrap_or_default()
        .into_iter()
        .map(|t| simple_type(t, file))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(model_description!(raw {
        fmi_version: raw.fmi_version,
        guid: raw.guid,
        number_of_event_indicators: raw.number_of_event_indicators,
        co_simulation,
        type_definitions,
        vendor_annotation_tools: raw
            .vendor_annotations
            .map(|v| v.tools.into_iter().map(|t| t.name).collect())
            .unwrap_or_default(),
        variables,
        model_structure,
        by_name,
        fmi3: None,
    }))
}

/// The CoSimulation element's capabilities.
fn co_simulation(cs: raw::CoSimulation) -> CoSimulation {
    CoSimulation {
        model_identifier: cs.model_identifier,
        needs_execution_tool: cs.needs_execution_tool,
        can_handle_variable_communication_step_size: cs.can_handle_variable_communication_step_size,
        can_interpolate_inputs: cs.can_interpolate_inputs,
        max_output_derivative_order: cs.max_output_derivative_order,
        can_run_asynchronuously: cs.can_run_asynchronuously,
        can_be_instantiated_only_once_per_process: cs.can_be_instantiated_only_once_per_process,
        can_not_use_memory_management_functions: cs.can_not_use_memory_management_functions,
        can_get_and_set_fmu_state: cs.can_get_and_set_fmu_state,
        can_serialize_fmu_state: cs.can_serialize_fmu_state,
        provides_directional_derivative: cs.provides_directional_derivative,
        source_files: cs
            .source_files
            .map(|s| s.files.into_iter().map(|f| f.name).collect())
            .unwrap_or_default(),
    }
}

/// ModelVariables: each with exactly one type element, no name twice; and each name's index.
fn scalar_variables(
    list: Vec<raw::ScalarVariable>,
    file: &str,
) -> Result<(Vec<ScalarVariable>, HashMap<String, usize>), Error> {
    let mut variables = Vec::with_capacity(list.len());
    let mut by_name = HashMap::with_capacity(list.len());
    for v in list {
        let kinds = [
            v.real.map(VariableKind::Real),
            v.integer.map(VariableKind::Integer),
            v.boolean.map(VariableKind::Boolean),
            v.string.map(VariableKind::String),
            v.enumeration.map(VariableKind::Enumeration),
        ];
        let mut kinds = kinds.into_iter().flatten();
        let kind = match (kinds.next(), kinds.next()) {
            (Some(k), None) => k,
            (None, _) => {
                return Err(invalid(
                    file,
                    format!(
                "variable \"{}\" has no type element (Real, Integer, Boolean, String, Enumeration)",
                v.name
            ),
                ))
            }
            (Some(_), Some(_)) => {
                return Err(invalid(
                    file,
                    format!("variable \"{}\" has more than one type element", v.name),
                ))
            }
        };
        if by_name.insert(v.name.clone(), variables.len()).is_some() {
            return Err(invalid(
                file,
                format!("variable name \"{}\" is declared twice", v.name),
            ));
        }
        variables.push(ScalarVariable {
            name: v.name,
            value_reference: v.value_reference,
            description: v.description,
            causality: v.causality.unwrap_or_default(),
            variability: v.variability.unwrap_or_default(),
            initial: v.initial,
            can_handle_multiple_set_per_time_instant: v.can_handle_multiple_set_per_time_instant,
            kind,
        });
    }
    Ok((variables, by_name))
}

/// A ModelStructure list `what` of unknowns, each index in 1..=`n` (the variables' count).
fn unknowns(
    list: Option<raw::Unknowns>,
    what: &str,
    n: usize,
    file: &str,
) -> Result<Vec<Unknown>, Error> {
    let mut out = Vec::new();
    for u in list.map(|l| l.unknowns).unwrap_or_default() {
        if u.index == 0 || u.index as usize > n {
            return Err(invalid(
                file,
                format!("ModelStructure/{what}: index {} is not in 1..={n}", u.index),
            ));
        }
        let dependencies = match u.dependencies {
            None => None,
            Some(s) => Some(
                s.split_whitespace()
                    .map(|d| {
                        d.parse::<u32>().map_err(|_| {
                            invalid(
                                file,
                                format!(
                                    "ModelStructure/{what}: dependency \"{d}\" is not an index"
                                ),
                            )
                        })
                    })
                    .collect::<Result<Vec<_>, _>>()?,
            ),
        };
        out.push(Unknown {
            index: u.index,
            dependencies,
            dependencies_kind: u
                .dependencies_kind
                .map(|s| s.split_whitespace().map(str::to_string).collect()),
        });
    }
    Ok(out)
}

/// A TypeDefinitions SimpleType, with exactly one type element.
fn simple_type(t: raw::SimpleType, file: &str) -> Result<SimpleType, Error> {
    let kind = if let Some(r) = t.real {
        SimpleTypeKind::Real {
            quantity: r.quantity,
            unit: r.unit,
            display_unit: r.display_unit,
            relative_quantity: r.relative_quantity,
            min: r.min,
            max: r.max,
            nominal: r.nominal,
            unbounded: r.unbounded,
        }
    } else if let Some(i) = t.integer {
        SimpleTypeKind::Integer {
            quantity: i.quantity,
            min: i.min,
            max: i.max,
        }
    } else if t.boolean.is_some() {
        SimpleTypeKind::Boolean
    } else if t.string.is_some() {
        SimpleTypeKind::String
    } else if let Some(e) = t.enumeration {
        SimpleTypeKind::Enumeration {
            quantity: e.quantity,
            items: e.items,
        }
    } else {
        return Err(invalid(
            file,
            format!("SimpleType \"{}\" has no type element", t.name),
        ));
    };
    Ok(SimpleType {
        name: t.name,
        description: t.description,
        kind,
    })
}

/// Serde mirror of the XML. Fields not listed are ignored by the deserializer.
use fmi2_schema as raw;
