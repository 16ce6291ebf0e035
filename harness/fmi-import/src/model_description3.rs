//! modelDescription.xml of an FMI 3.0 FMU, parsed into the same [`ModelDescription`] as FMI 2.0
//! as a *scalar view*:
//!
//! - Float64/Float32 variables are Real; Int8 ... UInt64 are Integer (those whose start, min
//!   or max does not fit an i32 are left out of the view; a value beyond i32 met at run time is
//!   an error naming the variable); Boolean, String and Enumeration (Int64 in FMI 3.0) keep
//!   their kind; Binary and Clock variables are left out of the view (a co-simulation without
//!   event mode cannot drive clocks, and the harness has no binary values), and so are
//!   dependencies on them.
//! - `structuralParameter` is a Parameter; the independent variable (`time`) is kept as
//!   Independent, which callers skip as for FMI 2.0.
//! - An array (`<Dimension start="n"/>` or `<Dimension valueReference="vr of a structural
//!   parameter"/>`) is expanded to scalars `name[1]` ... `name[n]` (`name[i,j]`, row-major, for
//!   more dimensions), sized by the Dimension's start or the structural parameter's start.
//! - Every scalar gets a synthetic value reference: its position in `variables`. The crate
//!   keeps the map back to (FMI 3.0 value reference, element) in a [`Layout3`].
//! - ModelStructure's value references (of unknowns and dependencies) become the scalar
//!   view's 1-based indices, an array's entry applying to each of its elements.

use std::collections::HashMap;
use std::sync::Arc;

use crate::layout3::{element_label, Dim3, Layout3, Scalar3, Var3, MAX_ELEMENTS};
use crate::model_description::{
    model_description, CoSimulation, ModelDescription, ModelStructure, ScalarVariable, SimpleType,
    SimpleTypeKind, Unknown, VariableKind,
};
use crate::values::Values;
use crate::{
    BooleanAttributes, Causality, EnumerationItem, Error, Initial, IntegerAttributes,
    RealAttributes, StringAttributes, Variability,
};

/// Serde mirror of the FMI 3.0 XML: what the scalar view needs; the rest is skipped.
mod raw {
    use serde::Deserialize;

    pub use fmi2_schema::{DefaultExperiment, LogCategories, UnitDefinitions};

    #[derive(Deserialize)]
    #[serde(rename = "fmiModelDescription")]
    pub struct ModelDescription {
        #[serde(rename = "@fmiVersion")]
        pub fmi_version: String,
        #[serde(rename = "@modelName")]
        pub model_name: String,
        #[serde(rename = "@instantiationToken")]
        pub instantiation_token: String,
        #[serde(rename = "@description")]
        pub description: Option<String>,
        #[serde(rename = "@author")]
        pub author: Option<String>,
        #[serde(rename = "@version")]
        pub version: Option<String>,
        #[serde(rename = "@copyright")]
        pub copyright: Option<String>,
        #[serde(rename = "@license")]
        pub license: Option<String>,
        #[serde(rename = "@generationTool")]
        pub generation_tool: Option<String>,
        #[serde(rename = "@generationDateAndTime")]
        pub generation_date_and_time: Option<String>,
        #[serde(rename = "@variableNamingConvention")]
        pub variable_naming_convention: Option<String>,
        #[serde(rename = "ModelExchange")]
        pub model_exchange: Option<Interface>,
        #[serde(rename = "CoSimulation")]
        pub co_simulation: Option<CoSimulation>,
        #[serde(rename = "UnitDefinitions")]
        pub unit_definitions: Option<UnitDefinitions>,
        #[serde(rename = "TypeDefinitions")]
        pub type_definitions: Option<TypeDefinitions>,
        #[serde(rename = "LogCategories")]
        pub log_categories: Option<LogCategories>,
        #[serde(rename = "DefaultExperiment")]
        pub default_experiment: Option<DefaultExperiment>,
        #[serde(rename = "ModelVariables")]
        pub model_variables: Option<ModelVariables>,
        #[serde(rename = "ModelStructure")]
        pub model_structure: Option<ModelStructure>,
    }

    #[derive(Deserialize)]
    pub struct Interface {
        #[serde(rename = "@modelIdentifier")]
        pub model_identifier: String,
    }

    #[derive(Deserialize)]
    pub struct CoSimulation {
        #[serde(rename = "@modelIdentifier")]
        pub model_identifier: String,
        #[serde(rename = "@needsExecutionTool", default)]
        pub needs_execution_tool: bool,
        #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
        pub can_be_instantiated_only_once_per_process: bool,
        #[serde(rename = "@canGetAndSetFMUState", default)]
        pub can_get_and_set_fmu_state: bool,
        #[serde(rename = "@canSerializeFMUState", default)]
        pub can_serialize_fmu_state: bool,
        #[serde(rename = "@providesDirectionalDerivatives", default)]
        pub provides_directional_derivatives: bool,
        #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
        pub can_handle_variable_communication_step_size: bool,
        #[serde(rename = "@maxOutputDerivativeOrder", default)]
        pub max_output_derivative_order: u32,
    }

    #[derive(Deserialize, Default)]
    pub struct TypeDefinitions {
        #[serde(rename = "$value", default)]
        pub types: Vec<TypeDefinition>,
    }

    #[derive(Deserialize)]
    pub enum TypeDefinition {
        Float32Type(Type),
        Float64Type(Type),
        Int8Type(Type),
        UInt8Type(Type),
        Int16Type(Type),
        UInt16Type(Type),
        Int32Type(Type),
        UInt32Type(Type),
        Int64Type(Type),
        UInt64Type(Type),
        BooleanType(Type),
        StringType(Type),
        BinaryType(serde::de::IgnoredAny),
        EnumerationType(Type),
        ClockType(serde::de::IgnoredAny),
        Annotations(serde::de::IgnoredAny),
    }

    /// A struct of its own fields and then the attributes that FMI 3.0 types and variables
    /// share (quantity, unit, displayUnit, relativeQuantity, unbounded, min, max, nominal):
    /// every one optional, so the order of the fields changes no error.
    macro_rules! with_type_attributes {
        ($(#[$meta:meta])* pub struct $name:ident {
            $($(#[$field_meta:meta])* pub $field:ident: $ty:ty,)*
        }) => {
            $(#[$meta])*
            pub struct $name {
                $($(#[$field_meta])* pub $field: $ty,)*
                #[serde(rename = "@quantity")]
                pub quantity: Option<String>,
                #[serde(rename = "@unit")]
                pub unit: Option<String>,
                #[serde(rename = "@displayUnit")]
                pub display_unit: Option<String>,
                #[serde(rename = "@relativeQuantity", default)]
                pub relative_quantity: bool,
                #[serde(rename = "@unbounded", default)]
                pub unbounded: bool,
                #[serde(rename = "@min")]
                pub min: Option<String>,
                #[serde(rename = "@max")]
                pub max: Option<String>,
                #[serde(rename = "@nominal")]
                pub nominal: Option<f64>,
            }
        };
    }

    with_type_attributes! {
        #[derive(Deserialize)]
        pub struct Type {
            #[serde(rename = "@name")]
            pub name: String,
            #[serde(rename = "@description")]
            pub description: Option<String>,
            #[serde(rename = "Item", default)]
            pub items: Vec<Item>,
        }
    }

    #[derive(Deserialize)]
    pub struct Item {
        #[serde(rename = "@name")]
        pub name: String,
        #[serde(rename = "@value")]
        pub value: i64,
        #[serde(rename = "@description")]
        pub description: Option<String>,
    }

    #[derive(Deserialize, Default)]
    pub struct ModelVariables {
        #[serde(rename = "$value", default)]
        pub variables: Vec<Variable>,
    }

    #[derive(Deserialize)]
    pub enum Variable {
        Float32(Var),
        Float64(Var),
        Int8(Var),
        UInt8(Var),
        Int16(Var),
        UInt16(Var),
        Int32(Var),
        UInt32(Var),
        Int64(Var),
        UInt64(Var),
        Boolean(Var),
        String(Var),
        Binary(Var),
        Enumeration(Var),
        Clock(Var),
        Annotations(serde::de::IgnoredAny),
    }

    impl Variable {
        /// The element name and the variable (None for Annotations).
        pub fn split(self) -> Option<(&'static str, Var)> {
            Some(match self {
                Variable::Float32(v) => ("Float32", v),
                Variable::Float64(v) => ("Float64", v),
                Variable::Int8(v) => ("Int8", v),
                Variable::UInt8(v) => ("UInt8", v),
                Variable::Int16(v) => ("Int16", v),
                Variable::UInt16(v) => ("UInt16", v),
                Variable::Int32(v) => ("Int32", v),
                Variable::UInt32(v) => ("UInt32", v),
                Variable::Int64(v) => ("Int64", v),
                Variable::UInt64(v) => ("UInt64", v),
                Variable::Boolean(v) => ("Boolean", v),
                Variable::String(v) => ("String", v),
                Variable::Binary(v) => ("Binary", v),
                Variable::Enumeration(v) => ("Enumeration", v),
                Variable::Clock(v) => ("Clock", v),
                Variable::Annotations(_) => return None,
            })
        }
    }

    with_type_attributes! {
        #[derive(Deserialize)]
        pub struct Var {
            #[serde(rename = "@name")]
            pub name: String,
            #[serde(rename = "@valueReference")]
            pub value_reference: u32,
            #[serde(rename = "@description")]
            pub description: Option<String>,
            #[serde(rename = "@causality")]
            pub causality: Option<String>,
            #[serde(rename = "@variability")]
            pub variability: Option<String>,
            #[serde(rename = "@initial")]
            pub initial: Option<String>,
            #[serde(rename = "@canHandleMultipleSetPerTimeInstant")]
            pub can_handle_multiple_set_per_time_instant: Option<bool>,
            #[serde(rename = "@declaredType")]
            pub declared_type: Option<String>,
            #[serde(rename = "@start")]
            pub start: Option<String>,
            /// Value reference of the variable this is the derivative of.
            #[serde(rename = "@derivative")]
            pub derivative: Option<u32>,
            #[serde(rename = "@reinit", default)]
            pub reinit: bool,
            #[serde(rename = "Dimension", default)]
            pub dimensions: Vec<Dimension>,
            /// String and Binary start values are elements.
            #[serde(rename = "Start", default)]
            pub start_elements: Vec<Start>,
        }
    }

    #[derive(Deserialize)]
    pub struct Dimension {
        #[serde(rename = "@start")]
        pub start: Option<u64>,
        #[serde(rename = "@valueReference")]
        pub value_reference: Option<u32>,
    }

    #[derive(Deserialize)]
    pub struct Start {
        #[serde(rename = "@value", default)]
        pub value: String,
    }

    #[derive(Deserialize, Default)]
    pub struct ModelStructure {
        #[serde(rename = "$value", default)]
        pub entries: Vec<Entry>,
    }

    #[derive(Deserialize)]
    pub enum Entry {
        Output(Unknown),
        ContinuousStateDerivative(Unknown),
        ClockedState(serde::de::IgnoredAny),
        InitialUnknown(Unknown),
        EventIndicator(serde::de::IgnoredAny),
        Annotations(serde::de::IgnoredAny),
    }

    #[derive(Deserialize)]
    pub struct Unknown {
        #[serde(rename = "@valueReference")]
        pub value_reference: u32,
        #[serde(rename = "@dependencies")]
        pub dependencies: Option<String>,
        #[serde(rename = "@dependenciesKind")]
        pub dependencies_kind: Option<String>,
    }
}

/// Parses an FMI 3.0 document (its version already checked), naming it `file` in errors.
pub(crate) fn parse(xml: &str, file: &str) -> Result<ModelDescription, Error> {
    let raw: raw::ModelDescription = crate::model_description::deserialize(xml, file)?;
    convert(raw, file)
}

fn causality(s: Option<&str>) -> Option<(Causality, bool)> {
    Some(match s.unwrap_or("local") {
        "parameter" => (Causality::Parameter, false),
        "structuralParameter" => (Causality::Parameter, true),
        "calculatedParameter" => (Causality::CalculatedParameter, false),
        "input" => (Causality::Input, false),
        "output" => (Causality::Output, false),
        "local" => (Causality::Local, false),
        "independent" => (Causality::Independent, false),
        _ => return None,
    })
}

fn variability(s: &str) -> Option<Variability> {
    Some(match s {
        "constant" => Variability::Constant,
        "fixed" => Variability::Fixed,
        "tunable" => Variability::Tunable,
        "discrete" => Variability::Discrete,
        "continuous" => Variability::Continuous,
        _ => return None,
    })
}

fn initial(s: &str) -> Option<Initial> {
    Some(match s {
        "exact" => Initial::Exact,
        "approx" => Initial::Approx,
        "calculated" => Initial::Calculated,
        _ => return None,
    })
}

/// Parsed FMI 3.0 variable before the view is built.
struct Pending {
    raw: raw::Var,
    type_name: &'static str,
    causality: Causality,
    structural: bool,
    variability: Variability,
    initial: Option<Initial>,
    start: Values,
}

fn convert(raw: raw::ModelDescription, file: &str) -> Result<ModelDescription, Error> {
    let mut co_simulation = co_simulation(raw.co_simulation, &raw.instantiation_token, file)?;
    let declared = declared(raw.model_variables.unwrap_or_default().variables, file)?;
    let vars = arrays(&declared.pending, &declared.by_vr, file)?;
    let mut view = scalar_view(&declared.pending, &vars, file)?;
    link_derivatives(&mut view, &declared, file)?;
    let structure = raw.model_structure.unwrap_or_default();
    let model_structure = model_structure(structure, &view, &declared, file)?;
    let type_definitions = type_definitions(raw.type_definitions.unwrap_or_default(), file)?;
    co_simulation.can_interpolate_inputs = can_interpolate_inputs(&view.variables);
    let View {
        variables,
        scalars,
        by_name,
        ..
    } = view;

    Ok(model_description!(raw {
        fmi_version: raw.fmi_version.trim().to_string(),
        guid: raw.instantiation_token,
        number_of_event_indicators: None,
        co_simulation,
        type_definitions,
        vendor_annotation_tools: Vec::new(),
        variables,
        model_structure,
        by_name,
        fmi3: Some(Arc::new(Layout3 { vars, scalars })),
    }))
}

/// The `InvalidModelDescription` error of document `file`.
fn invalid_in(file: &str, reason: String) -> Error {
    Error::InvalidModelDescription {
        file: file.to_string(),
        reason,
    }
}

/// The co-simulation interface, in FMI 2.0's terms; the instantiation token must not be empty.
fn co_simulation(
    cs: Option<raw::CoSimulation>,
    token: &str,
    file: &str,
) -> Result<CoSimulation, Error> {
    let invalid = |reason: String| invalid_in(file, reason);
    let cs = cs.ok_or_else(|| Error::NotCoSimulation {
        file: file.to_string(),
    })?;
    if cs.model_identifier.trim().is_empty() {
        return Err(invalid("CoSimulation has an empty modelIdentifier".into()));
    }
    if token.trim().is_empty() {
        return Err(invalid("the instantiationToken attribute is empty".into()));
    }
    Ok(CoSimulation {
        model_identifier: cs.model_identifier,
        needs_execution_tool: cs.needs_execution_tool,
        can_handle_variable_communication_step_size: cs.can_handle_variable_communication_step_size,
        // FMI 3.0 has no fmi3SetRealInputDerivatives; inputs declared as derivatives of
        // inputs take their place (set below).
        can_interpolate_inputs: false,
        max_output_derivative_order: cs.max_output_derivative_order,
        can_run_asynchronuously: false,
        can_be_instantiated_only_once_per_process: cs.can_be_instantiated_only_once_per_process,
        // FMI 3.0 has no memory callbacks.
        can_not_use_memory_management_functions: true,
        can_get_and_set_fmu_state: cs.can_get_and_set_fmu_state,
        can_serialize_fmu_state: cs.can_serialize_fmu_state,
        provides_directional_derivative: cs.provides_directional_derivatives,
        source_files: Vec::new(),
    })
}

/// The declared variables but Binary and Clock ones (whose value references are kept to
/// check references to them), by value reference.
struct Declared {
    pending: Vec<Pending>,
    by_vr: HashMap<u32, usize>,
    skipped_vrs: Vec<u32>,
}

/// Pass 1: every variable with its type, causality and start values.
fn declared(variables: Vec<raw::Variable>, file: &str) -> Result<Declared, Error> {
    let invalid = |reason: String| invalid_in(file, reason);
    // Pass 1: every variable with its type, causality and start values.
    let mut pending: Vec<Pending> = Vec::new();
    let mut by_vr: HashMap<u32, usize> = HashMap::new();
    let mut skipped_vrs: Vec<u32> = Vec::new();
    for v in variables {
        let Some((type_name, v)) = v.split() else {
            continue;
        };
        let what =
            |reason: String| invalid(format!("{type_name} variable \"{}\": {reason}", v.name));
        if by_vr.contains_key(&v.value_reference) || skipped_vrs.contains(&v.value_reference) {
            return Err(what(format!(
                "valueReference {} is used twice",
                v.value_reference
            )));
        }
        if matches!(type_name, "Binary" | "Clock") {
            skipped_vrs.push(v.value_reference);
            continue;
        }
        let (causality, structural) = causality(v.causality.as_deref()).ok_or_else(|| {
            what(format!(
                "causality \"{}\" is not an FMI 3.0 causality",
                v.causality.as_deref().unwrap_or_default()
            ))
        })?;
        let variability = match v.variability.as_deref() {
            None if matches!(type_name, "Float32" | "Float64") => Variability::Continuous,
            None => Variability::Discrete,
            Some(s) => variability(s).ok_or_else(|| {
                what(format!("variability \"{s}\" is not an FMI 3.0 variability"))
            })?,
        };
        let initial = match v.initial.as_deref() {
            None => None,
            Some(s) => Some(initial(s).ok_or_else(|| {
                what(format!(
                    "initial \"{s}\" is not exact, approx or calculated"
                ))
            })?),
        };
        let mut start = Values::empty(type_name).ok_or_else(|| what("unknown type".into()))?;
        if type_name == "String" {
            for s in &v.start_elements {
                start
                    .push_token(&s.value)
                    .map_err(|e| what(format!("start: {e}")))?;
            }
        } else if let Some(s) = &v.start {
            for token in s.split_whitespace() {
                start
                    .push_token(token)
                    .map_err(|e| what(format!("start: {e}")))?;
            }
        }
        by_vr.insert(v.value_reference, pending.len());
        pending.push(Pending {
            raw: v,
            type_name,
            causality,
            structural,
            variability,
            initial,
            start,
        });
    }
    Ok(Declared {
        pending,
        by_vr,
        skipped_vrs,
    })
}

/// Pass 2: each variable's dimensions, from fixed sizes or the start of a structural
/// parameter, and which arrays each structural parameter sizes.
fn arrays(
    pending: &[Pending],
    by_vr: &HashMap<u32, usize>,
    file: &str,
) -> Result<Vec<Var3>, Error> {
    let invalid = |reason: String| invalid_in(file, reason);
    // Pass 2: dimensions, from fixed sizes or the start of a structural parameter.
    let mut vars: Vec<Var3> = Vec::with_capacity(pending.len());
    for p in pending {
        let what = |reason: String| {
            invalid(format!(
                "{} variable \"{}\": {reason}",
                p.type_name, p.raw.name
            ))
        };
        let mut dims = Vec::with_capacity(p.raw.dimensions.len());
        let mut view_dims = Vec::with_capacity(p.raw.dimensions.len());
        for d in &p.raw.dimensions {
            match (d.start, d.value_reference) {
                (Some(n), None) => {
                    let n = usize::try_from(n)
                        .ok()
                        .filter(|&n| n <= MAX_ELEMENTS)
                        .ok_or_else(|| {
                            what(format!("Dimension start {n} exceeds {MAX_ELEMENTS}"))
                        })?;
                    dims.push(Dim3::Fixed(n));
                    view_dims.push(n);
                }
                (None, Some(vr)) => {
                    let &k = by_vr.get(&vr).ok_or_else(|| {
                        what(format!("Dimension valueReference {vr} is no variable"))
                    })?;
                    let q = &pending[k];
                    if !q.start.is_integer()
                        || !q.raw.dimensions.is_empty()
                        || !(q.structural || q.variability == Variability::Constant)
                    {
                        return Err(what(format!(
                            "Dimension valueReference {vr} ({}) is not a scalar integer structural parameter or constant",
                            q.raw.name
                        )));
                    }
                    let n = q.start.int(0).ok_or_else(|| {
                        what(format!(
                            "Dimension variable {} has no start value",
                            q.raw.name
                        ))
                    })?;
                    let n = usize::try_from(n)
                        .ok()
                        .filter(|&n| n <= MAX_ELEMENTS)
                        .ok_or_else(|| {
                            what(format!(
                                "Dimension variable {} starts at {n}, not in 0..={MAX_ELEMENTS}",
                                q.raw.name
                            ))
                        })?;
                    dims.push(Dim3::Param(k));
                    view_dims.push(n);
                }
                _ => {
                    return Err(what(
                        "a Dimension needs exactly one of start and valueReference".into(),
                    ))
                }
            }
        }
        let n = view_dims
            .iter()
            .try_fold(1usize, |a, &d| a.checked_mul(d))
            .filter(|&n| n <= MAX_ELEMENTS)
            .ok_or_else(|| what(format!("more than {MAX_ELEMENTS} elements")))?;
        let given = p.start.len();
        if given > 1 && given != n {
            return Err(what(format!("{given} start values for {n} elements")));
        }
        vars.push(Var3 {
            name: p.raw.name.clone(),
            vr: p.raw.value_reference,
            type_name: p.type_name,
            structural: p.structural,
            dims,
            view_dims,
            start: p.start.clone(),
            sizes: Vec::new(),
        });
    }
    for i in 0..vars.len() {
        let params: Vec<usize> = vars[i]
            .dims
            .iter()
            .filter_map(|d| match d {
                Dim3::Param(k) => Some(*k),
                Dim3::Fixed(_) => None,
            })
            .collect();
        for k in params {
            if !vars[k].sizes.contains(&i) {
                vars[k].sizes.push(i);
            }
        }
    }
    Ok(vars)
}

/// The scalar view: the variables as FMI 2.0 scalars, where each scalar comes from in the
/// layout, and each FMI 3.0 value reference's (first position, count) in the view.
struct View {
    variables: Vec<ScalarVariable>,
    scalars: Vec<Scalar3>,
    by_name: HashMap<String, usize>,
    first: HashMap<u32, (usize, usize)>,
}

/// Pass 3: the scalar view, arrays expanded element by element.
fn scalar_view(pending: &[Pending], vars: &[Var3], file: &str) -> Result<View, Error> {
    let invalid = |reason: String| invalid_in(file, reason);
    // Pass 3: the scalar view.
    let mut variables: Vec<ScalarVariable> = Vec::new();
    let mut scalars: Vec<Scalar3> = Vec::new();
    let mut by_name: HashMap<String, usize> = HashMap::new();
    // FMI 3.0 vr -> range of scalar positions.
    let mut first: HashMap<u32, (usize, usize)> = HashMap::new();
    let total: usize = vars
        .iter()
        .map(|v| v.view_dims.iter().product::<usize>())
        .try_fold(0usize, |a, n| a.checked_add(n))
        .filter(|&n| n <= MAX_ELEMENTS)
        .ok_or_else(|| invalid(format!("more than {MAX_ELEMENTS} scalar variables")))?;
    variables.reserve(total);
    for (vi, (p, var)) in pending.iter().zip(vars).enumerate() {
        let n: usize = var.view_dims.iter().product();
        let fit = |s: &Option<String>| -> Result<Option<Option<i32>>, Error> {
            // Some(None): absent; Some(Some(x)): fits; None: does not fit i32.
            match s {
                None => Ok(Some(None)),
                Some(t) => {
                    let x: i128 = t.trim().parse().map_err(|_| {
                        invalid(format!(
                            "{} variable \"{}\": \"{t}\" is not an integer",
                            p.type_name, p.raw.name
                        ))
                    })?;
                    Ok(i32::try_from(x).ok().map(Some))
                }
            }
        };
        let integer = var.start.is_integer();
        let (min_i, max_i) = if integer {
            (fit(&p.raw.min)?, fit(&p.raw.max)?)
        } else {
            (Some(None), Some(None))
        };
        let starts_fit =
            (0..p.start.len()).all(|i| p.start.int(i).is_none_or(|x| i32::try_from(x).is_ok()));
        if integer && (min_i.is_none() || max_i.is_none() || !starts_fit) {
            // An integer beyond i32: not in the scalar view.
            continue;
        }
        let real_bound = |s: &Option<String>| -> Result<Option<f64>, Error> {
            s.as_ref()
                .map(|t| {
                    t.trim().parse::<f64>().map_err(|_| {
                        invalid(format!(
                            "{} variable \"{}\": \"{t}\" is not a number",
                            p.type_name, p.raw.name
                        ))
                    })
                })
                .transpose()
        };
        let (min_r, max_r) = if integer {
            (None, None)
        } else {
            (real_bound(&p.raw.min)?, real_bound(&p.raw.max)?)
        };
        let element_start = |i: usize| if p.start.len() == 1 { 0 } else { i };
        let at = variables.len();
        first.insert(var.vr, (at, n));
        for e in 0..n {
            let name = if var.is_array() {
                format!("{}[{}]", var.name, element_label(&var.view_dims, e))
            } else {
                var.name.clone()
            };
            let kind = scalar_kind(
                p,
                element_start(e),
                (min_i.flatten(), max_i.flatten()),
                (min_r, max_r),
            );
            if by_name.insert(name.clone(), variables.len()).is_some() {
                return Err(invalid(format!(
                    "variable name \"{name}\" is declared twice"
                )));
            }
            scalars.push(Scalar3 { var: vi, elem: e });
            variables.push(ScalarVariable {
                name,
                value_reference: variables.len() as u32,
                description: p.raw.description.clone(),
                causality: p.causality,
                variability: p.variability,
                initial: p.initial,
                can_handle_multiple_set_per_time_instant: p
                    .raw
                    .can_handle_multiple_set_per_time_instant,
                kind,
            });
        }
    }
    Ok(View {
        variables,
        scalars,
        by_name,
        first,
    })
}

/// The kind and attributes of one scalar of `p`, its start value the `s`-th, with the bounds
/// of the view's type (integers as i32, reals as f64).
fn scalar_kind(
    p: &Pending,
    s: usize,
    (min_i, max_i): (Option<i32>, Option<i32>),
    (min_r, max_r): (Option<f64>, Option<f64>),
) -> VariableKind {
    match &p.start {
        Values::F32(_) | Values::F64(_) => VariableKind::Real(RealAttributes {
            declared_type: p.raw.declared_type.clone(),
            quantity: p.raw.quantity.clone(),
            unit: p.raw.unit.clone(),
            display_unit: p.raw.display_unit.clone(),
            relative_quantity: p.raw.relative_quantity,
            min: min_r,
            max: max_r,
            nominal: p.raw.nominal,
            unbounded: p.raw.unbounded,
            start: p.start.real(s),
            derivative: None,
            reinit: p.raw.reinit,
        }),
        Values::Bool(_) => VariableKind::Boolean(BooleanAttributes {
            declared_type: p.raw.declared_type.clone(),
            start: p.start.boolean(s),
        }),
        Values::Str(_) => VariableKind::String(StringAttributes {
            declared_type: p.raw.declared_type.clone(),
            start: p.start.string(s),
        }),
        _ => {
            let attrs = IntegerAttributes {
                declared_type: p.raw.declared_type.clone(),
                quantity: p.raw.quantity.clone(),
                min: min_i,
                max: max_i,
                start: p.start.int(s).and_then(|x| i32::try_from(x).ok()),
            };
            if p.type_name == "Enumeration" {
                VariableKind::Enumeration(attrs)
            } else {
                VariableKind::Integer(attrs)
            }
        }
    }
}

/// Derivatives: FMI 3.0 names the state's value reference; the view, its 1-based index.
fn link_derivatives(view: &mut View, declared: &Declared, file: &str) -> Result<(), Error> {
    let invalid = |reason: String| invalid_in(file, reason);
    let View {
        first, variables, ..
    } = view;
    let (pending, by_vr) = (&declared.pending, &declared.by_vr);
    for p in pending {
        let (Some(of), Some(&(at, n))) = (p.raw.derivative, first.get(&p.raw.value_reference))
        else {
            continue;
        };
        let Some(&(state_at, state_n)) = first.get(&of) else {
            if by_vr.contains_key(&of) {
                continue;
            }
            return Err(invalid(format!(
                "variable \"{}\": derivative {of} is no variable",
                p.raw.name
            )));
        };
        if state_n != n {
            continue;
        }
        for e in 0..n {
            if let VariableKind::Real(r) = &mut variables[at + e].kind {
                r.derivative = Some((state_at + e + 1) as u32);
            }
        }
    }
    Ok(())
}

/// ModelStructure, in the view's 1-based indices; entries of variables outside the view
/// are left out.
fn model_structure(
    structure: raw::ModelStructure,
    view: &View,
    declared: &Declared,
    file: &str,
) -> Result<ModelStructure, Error> {
    let invalid = |reason: String| invalid_in(file, reason);
    let (first, by_vr, skipped_vrs) = (&view.first, &declared.by_vr, &declared.skipped_vrs);
    let mut model_structure = ModelStructure::default();
    for entry in structure.entries {
        let (list, what, u) = match entry {
            raw::Entry::Output(u) => (&mut model_structure.outputs, "Output", u),
            raw::Entry::ContinuousStateDerivative(u) => (
                &mut model_structure.derivatives,
                "ContinuousStateDerivative",
                u,
            ),
            raw::Entry::InitialUnknown(u) => {
                (&mut model_structure.initial_unknowns, "InitialUnknown", u)
            }
            raw::Entry::ClockedState(_)
            | raw::Entry::EventIndicator(_)
            | raw::Entry::Annotations(_) => continue,
        };
        let known = |vr: u32| by_vr.contains_key(&vr) || skipped_vrs.contains(&vr);
        if !known(u.value_reference) {
            return Err(invalid(format!(
                "ModelStructure/{what}: valueReference {} is no variable",
                u.value_reference
            )));
        }
        let Some(&(at, n)) = first.get(&u.value_reference) else {
            continue; // Binary, Clock or a wide integer: not in the view.
        };
        let deps: Option<Vec<u32>> = u
            .dependencies
            .as_deref()
            .map(|s| {
                s.split_whitespace()
                    .map(|d| {
                        d.parse::<u32>().ok().filter(|&vr| known(vr)).ok_or_else(|| {
                            invalid(format!(
                                "ModelStructure/{what} {}: dependency \"{d}\" is no variable's valueReference",
                                u.value_reference
                            ))
                        })
                    })
                    .collect::<Result<Vec<_>, _>>()
            })
            .transpose()?;
        let kinds: Option<Vec<String>> = u
            .dependencies_kind
            .as_deref()
            .map(|s| s.split_whitespace().map(str::to_string).collect());
        if let (Some(d), Some(k)) = (&deps, &kinds) {
            if d.len() != k.len() {
                return Err(invalid(format!(
                    "ModelStructure/{what} {}: {} dependencies but {} dependenciesKind",
                    u.value_reference,
                    d.len(),
                    k.len()
                )));
            }
        }
        // Each dependency becomes the indices of its elements, its kind repeated.
        let (mut dependencies, mut dependencies_kind) = (Vec::new(), Vec::new());
        for (j, vr) in deps.iter().flatten().enumerate() {
            if let Some(&(dat, dn)) = first.get(vr) {
                for e in 0..dn {
                    dependencies.push((dat + e + 1) as u32);
                    if let Some(k) = &kinds {
                        dependencies_kind.push(k[j].clone());
                    }
                }
            }
        }
        for e in 0..n {
            list.push(Unknown {
                index: (at + e + 1) as u32,
                dependencies: deps.as_ref().map(|_| dependencies.clone()),
                dependencies_kind: kinds.as_ref().map(|_| dependencies_kind.clone()),
            });
        }
    }
    Ok(model_structure)
}

/// TypeDefinitions but Binary and Clock types, in FMI 2.0's kinds.
fn type_definitions(types: raw::TypeDefinitions, file: &str) -> Result<Vec<SimpleType>, Error> {
    let invalid = |reason: String| invalid_in(file, reason);
    let mut type_definitions = Vec::new();
    for t in types.types {
        use raw::TypeDefinition as T;
        let (t, kind) = match t {
            T::Float32Type(t) | T::Float64Type(t) => {
                let bound = |s: &Option<String>| -> Result<Option<f64>, Error> {
                    s.as_ref()
                        .map(|x| {
                            x.trim().parse::<f64>().map_err(|_| {
                                invalid(format!("type \"{}\": \"{x}\" is not a number", t.name))
                            })
                        })
                        .transpose()
                };
                let kind = SimpleTypeKind::Real {
                    quantity: t.quantity.clone(),
                    unit: t.unit.clone(),
                    display_unit: t.display_unit.clone(),
                    relative_quantity: t.relative_quantity,
                    min: bound(&t.min)?,
                    max: bound(&t.max)?,
                    nominal: t.nominal,
                    unbounded: t.unbounded,
                };
                (t, kind)
            }
            T::Int8Type(t)
            | T::UInt8Type(t)
            | T::Int16Type(t)
            | T::UInt16Type(t)
            | T::Int32Type(t)
            | T::UInt32Type(t)
            | T::Int64Type(t)
            | T::UInt64Type(t) => {
                // Bounds beyond i32 are dropped (the view's integers are i32).
                let bound =
                    |s: &Option<String>| s.as_ref().and_then(|x| x.trim().parse::<i32>().ok());
                let kind = SimpleTypeKind::Integer {
                    quantity: t.quantity.clone(),
                    min: bound(&t.min),
                    max: bound(&t.max),
                };
                (t, kind)
            }
            T::BooleanType(t) => (t, SimpleTypeKind::Boolean),
            T::StringType(t) => (t, SimpleTypeKind::String),
            T::EnumerationType(t) => {
                let items = t
                    .items
                    .iter()
                    .map(|i| {
                        Ok(EnumerationItem {
                            name: i.name.clone(),
                            value: i32::try_from(i.value).map_err(|_| {
                                invalid(format!(
                                    "type \"{}\": item {} value {} is beyond i32",
                                    t.name, i.name, i.value
                                ))
                            })?,
                            description: i.description.clone(),
                        })
                    })
                    .collect::<Result<Vec<_>, Error>>()?;
                let kind = SimpleTypeKind::Enumeration {
                    quantity: t.quantity.clone(),
                    items,
                };
                (t, kind)
            }
            T::BinaryType(_) | T::ClockType(_) | T::Annotations(_) => continue,
        };
        type_definitions.push(SimpleType {
            name: t.name,
            description: t.description,
            kind,
        });
    }
    Ok(type_definitions)
}

/// Inputs that are derivatives of other Real inputs (`derivative` = that input) carry
/// FMI 2.0's input derivatives: with one for every other Real input, the FMU can
/// interpolate its inputs through this view's set_real_input_derivatives.
fn can_interpolate_inputs(variables: &[ScalarVariable]) -> bool {
    let is_input = |v: &ScalarVariable| v.causality == Causality::Input;
    let derivative_of = |v: &ScalarVariable| match &v.kind {
        VariableKind::Real(r) if is_input(v) => r
            .derivative
            .and_then(|i| variables.get((i as usize).checked_sub(1)?))
            .filter(|u| is_input(u) && matches!(u.kind, VariableKind::Real(_))),
        _ => None,
    };
    let with_rate: std::collections::HashSet<u32> = variables
        .iter()
        .filter_map(|v| derivative_of(v).map(|u| u.value_reference))
        .collect();
    !with_rate.is_empty()
        && variables.iter().all(|v| {
            !(is_input(v) && matches!(v.kind, VariableKind::Real(_)))
                || derivative_of(v).is_some()
                || with_rate.contains(&v.value_reference)
        })
}
