//! The model's own mesh law of a GearMesh component, read from its start values in the plan
//! as the FMU reads its variables: an in-process analysis that steps the mesh force with a
//! structure the FMU cannot hold evaluates the very equations GearMesh.fmu steps.

use std::collections::BTreeMap;

use cosim_engine::plan::Value;
use gearmesh_model::parameters::{Defaults, Parameter, ParameterSource};
use gearmesh_model::{Params, ParamsInput};

use super::plan_error;
use crate::Error;

/// A component's start values as the model's [`ParameterSource`]; a parameter the plan does
/// not set has its declared default, the FMU's start value.
struct StartValues<'a>(&'a BTreeMap<String, Value>);

impl StartValues<'_> {
    fn get(&self, p: &Parameter, i: u32) -> Option<&Value> {
        match p.count {
            1 => self.0.get(p.name),
            _ => self.0.get(&format!("{}[{}]", p.name, i + 1)),
        }
    }
}

impl ParameterSource for StartValues<'_> {
    fn real(&self, p: &Parameter) -> f64 {
        match self.get(p, 0) {
            Some(Value::Real(x)) => *x,
            Some(Value::Integer(n)) => *n as f64,
            _ => Defaults.real(p),
        }
    }
    fn integer(&self, p: &Parameter) -> i32 {
        match self.get(p, 0) {
            // Out of i32's range: the model's check then names the value.
            Some(Value::Integer(n)) => i32::try_from(*n).unwrap_or(i32::MAX),
            _ => Defaults.integer(p),
        }
    }
    fn boolean(&self, p: &Parameter) -> bool {
        match self.get(p, 0) {
            Some(Value::Boolean(b)) => *b,
            _ => Defaults.boolean(p),
        }
    }
    fn reals(&self, p: &Parameter) -> Vec<f64> {
        let default = Defaults.real(p);
        (0..p.count)
            .map(|i| match self.get(p, i) {
                Some(Value::Real(x)) => *x,
                Some(Value::Integer(n)) => *n as f64,
                _ => default,
            })
            .collect()
    }
}

/// The checked model parameters of the GearMesh component `component` of `plan`.
pub fn params(plan: &super::MeteredPlan, component: &str) -> Result<Params, Error> {
    let c = plan
        .component(component)
        .ok_or_else(|| plan_error(vec![format!("no component {component}")]))?;
    Params::new(&ParamsInput::read(&StartValues(&c.start)))
        .map_err(|e| plan_error(vec![format!("{component}.{e}")]))
}
