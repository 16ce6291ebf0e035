//! The FMI 3.0 view of a variable table, and its modelDescription.xml.
//!
//! The same table declares both FMUs; FMI 3.0 sees it as:
//! - value reference 0 is the mandatory independent variable `time`; table variable `i` has
//!   value reference `i + 1` (an array is one variable, not one per element);
//! - Real → Float64, Boolean → Boolean, Integer → Int32, except an Integer parameter that gives
//!   the size of arrays ([`crate::VarDef::sized_by`]): it is a UInt64 `structuralParameter`, and
//!   each array it sizes has `<Dimension valueReference=…/>` pointing at it. Its start value
//!   (the table's, for both FMI versions) is the arrays' full length, so that the FMU starts
//!   with every element available (all zeros) and a tool can give fewer by lowering it;
//! - units come through `TypeDefinitions`: one Float64Type per unit, named after it, and
//!   `declaredType` on the variables (as valid as a `unit` attribute, and read by importers
//!   whose schema refuses `unit` on a variable, such as fmi-sim 0.7);
//! - an array of fixed size has `<Dimension start=…/>`;
//! - each Real input u has an input `der(u)` (value references after the table's), declared
//!   with `derivative` = u's value reference: FMI 2.0's input derivative (fmi3SetFloat64 on
//!   it sets the rate at which u ramps from the communication point; setting u again holds it
//!   constant until the rate is set again).

use std::fmt::Write as _;

use crate::{
    guid_of, Causality, Error, Initial, Start, VarDef, VarType, Variability, VariableTable,
};

/// Value reference of `time`, the independent variable.
pub const TIME_VR: u32 = 0;

/// FMI 3.0 type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type3 {
    Float64,
    Int32,
    UInt64,
    Boolean,
}

impl Type3 {
    /// The element name in modelDescription.xml (and the suffix of fmi3Get…/fmi3Set…).
    pub fn name(self) -> &'static str {
        match self {
            Type3::Float64 => "Float64",
            Type3::Int32 => "Int32",
            Type3::UInt64 => "UInt64",
            Type3::Boolean => "Boolean",
        }
    }
}

/// The FMI 3.0 value reference of table variable `index`.
pub const fn vr3(index: usize) -> u32 {
    index as u32 + 1
}

/// The table variable behind FMI 3.0 value reference `vr` (not `time`): its position and
/// declaration.
pub fn variable(table: &VariableTable, vr: u32) -> Option<(usize, &'static VarDef)> {
    let index = (vr as usize).checked_sub(1)?;
    table.vars.get(index).map(|d| (index, d))
}

/// The input derivatives: (table position of the Real input u, value reference of `der(u)`).
pub fn derivative_inputs(table: &VariableTable) -> impl Iterator<Item = (usize, u32)> + '_ {
    let first = vr3(table.vars.len());
    table
        .vars
        .iter()
        .enumerate()
        .filter(|(_, d)| d.causality == Causality::Input && d.ty == VarType::Real)
        .enumerate()
        .map(move |(k, (index, _))| (index, first + k as u32))
}

/// The table position of the input whose derivative `der(u)` has value reference `vr`.
pub fn input_of_derivative(table: &VariableTable, vr: u32) -> Option<usize> {
    derivative_inputs(table)
        .find(|(_, d)| *d == vr)
        .map(|(i, _)| i)
}

/// The FMI 3.0 type of `def`.
pub fn type3(table: &VariableTable, def: &VarDef) -> Type3 {
    match def.ty {
        VarType::Real => Type3::Float64,
        VarType::Boolean => Type3::Boolean,
        VarType::Integer if table.is_structural(def) => Type3::UInt64,
        VarType::Integer => Type3::Int32,
    }
}

/// The table's position of the structural parameter that sizes `def` (an array), if any.
pub fn size_parameter(table: &VariableTable, def: &VarDef) -> Option<usize> {
    let name = def.sized_by?;
    table.vars.iter().position(|v| v.name == name)
}

/// Checks the FMI 3.0 rules the table's own checks do not cover: each `sized_by` names an
/// Integer parameter in `0..=count` whose arrays all have the same length.
fn check(table: &VariableTable) -> Result<(), Error> {
    let fail = |reason: String| Error::Table {
        model: table.info.model_name.to_string(),
        reason,
    };
    for def in table.vars {
        let Some(name) = def.sized_by else { continue };
        let Some(p) = size_parameter(table, def).map(|i| &table.vars[i]) else {
            return Err(fail(format!(
                "{} is sized by {name}, which is not declared",
                def.name
            )));
        };
        let fits = p.ty == VarType::Integer
            && p.causality == Causality::Parameter
            && p.min == Some(0.0)
            && p.max == Some(f64::from(def.count))
            && p.start == Start::Integer(def.count as i32);
        if !fits {
            return Err(fail(format!(
                "{} is sized by {name}, which must be an Integer parameter with min 0, max and start {}",
                def.name, def.count
            )));
        }
    }
    Ok(())
}

fn causality(table: &VariableTable, def: &VarDef) -> &'static str {
    match def.causality {
        Causality::Parameter if table.is_structural(def) => "structuralParameter",
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// XML attribute text: `&`, `<`, `>` and `"` escaped.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The start attribute's text: one value per element.
fn start_text(table: &VariableTable, def: &VarDef) -> Option<String> {
    let one = match def.start {
        Start::None => return None,
        Start::Real(v) => format!("{v:?}"),
        Start::Integer(_) if table.is_structural(def) => {
            // A structural parameter starts at its arrays' full length.
            let len = table
                .sized_arrays(def)
                .map(|(_, a)| a.count)
                .max()
                .unwrap_or(0);
            return Some(len.to_string());
        }
        Start::Integer(v) => v.to_string(),
        Start::Boolean(v) => v.to_string(),
    };
    Some(vec![one; def.count as usize].join(" "))
}

/// One `<Float64 …/>` (or Int32, UInt64, Boolean) element.
fn variable_element(table: &VariableTable, index: usize, def: &VarDef, out: &mut String) {
    let ty = type3(table, def).name();
    let _ = write!(
        out,
        "    <{ty} name=\"{}\" valueReference=\"{}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        esc(def.name),
        vr3(index),
        esc(def.description),
        causality(table, def),
        variability(def.variability),
    );
    if def.causality != Causality::Input {
        if let Some(i) = def.initial {
            let i = match i {
                Initial::Exact => "exact",
                Initial::Approx => "approx",
                Initial::Calculated => "calculated",
            };
            let _ = write!(out, " initial=\"{i}\"");
        }
    }
    if let Some(u) = def.unit {
        let _ = write!(out, " declaredType=\"{}\"", esc(u));
    }
    let bound = |x: f64| match def.ty {
        VarType::Real => format!("{x:?}"),
        _ => format!("{}", x as i64),
    };
    if let Some(min) = def.min {
        let _ = write!(out, " min=\"{}\"", bound(min));
    }
    if let Some(max) = def.max {
        let _ = write!(out, " max=\"{}\"", bound(max));
    }
    if let Some(s) = start_text(table, def) {
        let _ = write!(out, " start=\"{s}\"");
    }
    if def.count == 1 {
        out.push_str("/>\n");
        return;
    }
    out.push_str(">\n");
    match size_parameter(table, def) {
        Some(p) => {
            let _ = writeln!(out, "      <Dimension valueReference=\"{}\"/>", vr3(p));
        }
        None => {
            let _ = writeln!(out, "      <Dimension start=\"{}\"/>", def.count);
        }
    }
    let _ = writeln!(out, "    </{ty}>");
}

/// The FMI 3.0 value references of the inputs `names`, space separated.
fn dependencies(table: &VariableTable, names: &[&str]) -> Result<String, Error> {
    names
        .iter()
        .map(
            |name| match table.vars.iter().position(|v| v.name == *name) {
                Some(i) if table.vars[i].causality == Causality::Input => Ok(vr3(i).to_string()),
                _ => Err(Error::Table {
                    model: table.info.model_name.into(),
                    reason: format!("an output depends on {name:?}, which is not an input"),
                }),
            },
        )
        .collect::<Result<Vec<_>, _>>()
        .map(|v| v.join(" "))
}

/// Writes the FMI 3.0 co-simulation modelDescription.xml of `table` (instantiationToken = the
/// table's GUID, the same as the FMI 2.0 description's).
pub fn write_model_description3(table: &VariableTable) -> Result<String, Error> {
    crate::xml::check(table)?;
    check(table)?;
    let info = &table.info;
    let caps = &info.capabilities;
    let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let _ = writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{}\" instantiationToken=\"{}\" description=\"{}\" author=\"{}\" version=\"{}\" generationTool=\"GearMesh modelDescription {}\" variableNamingConvention=\"structured\">",
        esc(info.model_name),
        guid_of(table),
        esc(info.description),
        esc(info.author),
        esc(info.version),
        env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" canHandleVariableCommunicationStepSize=\"{}\" canGetAndSetFMUState=\"{}\" canSerializeFMUState=\"{}\" providesDirectionalDerivatives=\"false\" providesAdjointDerivatives=\"false\" maxOutputDerivativeOrder=\"0\" providesIntermediateUpdate=\"false\" mightReturnEarlyFromDoStep=\"false\" hasEventMode=\"false\"/>",
        esc(info.model_identifier),
        caps.can_handle_variable_communication_step_size,
        caps.can_get_and_set_fmu_state,
        caps.can_serialize_fmu_state,
    );
    x.push_str("  <UnitDefinitions>\n");
    for u in info.units {
        let _ = write!(x, "    <Unit name=\"{}\"><BaseUnit", esc(u.name));
        for (e, v) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)] {
            if v != 0 {
                let _ = write!(x, " {e}=\"{v}\"");
            }
        }
        x.push_str("/></Unit>\n");
    }
    x.push_str("  </UnitDefinitions>\n  <TypeDefinitions>\n");
    let mut used: Vec<&str> = table.vars.iter().filter_map(|d| d.unit).collect();
    used.push("s"); // time
    used.sort_unstable();
    used.dedup();
    for u in used {
        let _ = writeln!(x, "    <Float64Type name=\"{0}\" unit=\"{0}\"/>", esc(u));
    }
    x.push_str("  </TypeDefinitions>\n  <LogCategories>\n");
    for (name, description) in info.log_categories {
        let _ = writeln!(
            x,
            "    <Category name=\"{}\" description=\"{}\"/>",
            esc(name),
            esc(description)
        );
    }
    let e = &info.default_experiment;
    let _ = writeln!(
        x,
        "  </LogCategories>\n  <DefaultExperiment startTime=\"{:?}\" stopTime=\"{:?}\" stepSize=\"{:?}\"/>",
        e.start_time, e.stop_time, e.step_size
    );
    x.push_str("  <ModelVariables>\n");
    let _ = writeln!(
        x,
        "    <Float64 name=\"time\" valueReference=\"{TIME_VR}\" description=\"Simulation time\" causality=\"independent\" variability=\"continuous\" declaredType=\"s\"/>"
    );
    for (i, def) in table.vars.iter().enumerate() {
        variable_element(table, i, def, &mut x);
    }
    for (index, vr) in derivative_inputs(table) {
        let u = &table.vars[index];
        let _ = writeln!(
            x,
            "    <Float64 name=\"der({name})\" valueReference=\"{vr}\" description=\"Rate of {name} over the communication step from the point at which it is set ({unit}/s); setting {name} holds it constant again\" causality=\"input\" variability=\"continuous\" start=\"0.0\" derivative=\"{of}\"/>",
            name = esc(u.name),
            unit = esc(u.unit.unwrap_or("1")),
            of = vr3(index),
        );
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    for (i, def) in table.vars.iter().enumerate() {
        if def.causality == Causality::Output {
            let _ = write!(x, "    <Output valueReference=\"{}\"", vr3(i));
            if let Some(inputs) = def.depends_on {
                let _ = write!(x, " dependencies=\"{}\"", dependencies(table, inputs)?);
            }
            x.push_str("/>\n");
        }
    }
    for (i, def) in table.vars.iter().enumerate() {
        if def.is_initial_unknown() {
            let _ = writeln!(x, "    <InitialUnknown valueReference=\"{}\"/>", vr3(i));
        }
    }
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    Ok(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gearmesh as v;

    #[test]
    fn arrays_are_sized_by_structural_parameters() {
        let t = &v::TABLE;
        let kh = &v::VARIABLES[v::K_HARMONICS.index];
        assert!(t.is_structural(kh));
        assert_eq!(type3(t, kh), Type3::UInt64);
        assert_eq!(type3(t, &v::VARIABLES[v::Z1.index]), Type3::Int32);
        assert_eq!(
            size_parameter(t, &v::VARIABLES[v::K_SIN.index]),
            Some(v::K_HARMONICS.index)
        );
        assert_eq!(
            variable(t, vr3(v::PITCH_DEV.index)).map(|(_, d)| d.name),
            Some("pitch_dev")
        );
        assert!(variable(t, TIME_VR).is_none());
        let xml = write_model_description3(t).unwrap();
        assert!(xml.contains("fmiVersion=\"3.0\""));
        assert!(xml.contains(&format!(
            "<UInt64 name=\"k_harmonics\" valueReference=\"{}\"",
            vr3(v::K_HARMONICS.index)
        )));
        assert!(xml.contains(&format!(
            "<Dimension valueReference=\"{}\"/>",
            vr3(v::PITCH_TEETH.index)
        )));
        assert!(xml.contains("causality=\"structuralParameter\""));
        assert!(xml.contains(&format!("instantiationToken=\"{}\"", guid_of(t))));
        let (u, der) = derivative_inputs(t).next().unwrap();
        assert_eq!(v::VARIABLES[u].name, "tau1");
        assert_eq!(der, vr3(v::VARIABLES.len()));
        assert_eq!(input_of_derivative(t, der), Some(u));
        assert!(xml.contains(&format!("name=\"der(tau1)\" valueReference=\"{der}\"")));
    }

    #[test]
    fn a_size_parameter_must_fit_its_arrays() {
        let mut vars = v::VARIABLES.to_vec();
        vars[v::K_HARMONICS.index].max = Some(16.0);
        let t = VariableTable {
            info: v::TABLE.info,
            vars: Box::leak(vars.into_boxed_slice()),
        };
        let e = write_model_description3(&t).unwrap_err().to_string();
        assert!(
            e.contains("k_cos is sized by k_harmonics") && e.contains("max and start 32"),
            "{e}"
        );
    }
}
