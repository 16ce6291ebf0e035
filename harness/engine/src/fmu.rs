//! An imported FMI 2.0 co-simulation FMU as a [`Component`].

use std::any::Any;

use fmi_import::{Causality as FmiCausality, VariableKind};
use fmi_import::{Fmu, Instance};

use crate::component::{Causality, Component, VarKind, Variable};
use crate::{Error, Value};

/// An FMU instance, in initialization mode until [`Component::initialize`].
pub struct FmuComponent {
    inst: Instance,
    vars: Vec<Variable>,
    vr: Vec<u32>,
    interpolate: bool,
    /// An output depends directly on an input (ModelStructure dependencies not empty).
    feedthrough: bool,
    // Scratch buffers for batched get/set calls.
    real_vr: Vec<u32>,
    real_at: Vec<usize>,
    real_buf: Vec<f64>,
    int_vr: Vec<u32>,
    int_at: Vec<usize>,
    int_buf: Vec<i32>,
    bool_vr: Vec<u32>,
    bool_at: Vec<usize>,
    bool_buf: Vec<bool>,
    orders: Vec<i32>,
}

impl FmuComponent {
    /// Instantiates `fmu` as `name`, sets up the experiment from `t0` s and enters
    /// initialization mode. `rates` names outputs whose time derivative is another output
    /// (`("phi1", "w1")`).
    pub fn new(
        fmu: &Fmu,
        name: &str,
        t0: f64,
        rates: &[(String, String)],
    ) -> Result<Self, fmi_import::Error> {
        let md = fmu.model_description();
        let mut vars = Vec::new();
        let mut vr = Vec::new();
        for v in &md.variables {
            let causality = match v.causality {
                FmiCausality::Input => Causality::Input,
                FmiCausality::Output => Causality::Output,
                FmiCausality::Parameter => Causality::Parameter,
                _ => continue,
            };
            let (kind, has_start) = match &v.kind {
                VariableKind::Real(a) => (VarKind::Real, a.start.is_some()),
                VariableKind::Integer(a) | VariableKind::Enumeration(a) => {
                    (VarKind::Integer, a.start.is_some())
                }
                VariableKind::Boolean(a) => (VarKind::Boolean, a.start.is_some()),
                VariableKind::String(_) => continue,
            };
            vars.push(Variable {
                name: v.name.clone(),
                causality,
                kind,
                derivative: None,
                has_start,
            });
            vr.push(v.value_reference);
        }
        for (of, rate) in rates {
            let find = |n: &str| vars.iter().position(|v| v.name == n);
            if let (Some(i), Some(j)) = (find(of), find(rate)) {
                vars[i].derivative = Some(j);
            }
        }
        let interpolate = md.co_simulation.can_interpolate_inputs;
        let feedthrough = md
            .model_structure
            .outputs
            .iter()
            .any(|u| u.dependencies.as_ref().is_none_or(|d| !d.is_empty()));
        let mut inst = fmu.instantiate(name, false)?;
        inst.setup_experiment(None, t0, None)?;
        inst.enter_initialization_mode()?;
        Ok(Self {
            inst,
            vars,
            vr,
            interpolate,
            feedthrough,
            real_vr: Vec::new(),
            real_at: Vec::new(),
            real_buf: Vec::new(),
            int_vr: Vec::new(),
            int_at: Vec::new(),
            int_buf: Vec::new(),
            bool_vr: Vec::new(),
            bool_at: Vec::new(),
            bool_buf: Vec::new(),
            orders: Vec::new(),
        })
    }

    /// The FMU instance, for FMU-specific calls (state get/set).
    pub fn instance(&mut self) -> &mut Instance {
        &mut self.inst
    }

    fn split(&mut self, index: &[usize]) -> Result<(), Error> {
        self.real_vr.clear();
        self.real_at.clear();
        self.int_vr.clear();
        self.int_at.clear();
        self.bool_vr.clear();
        self.bool_at.clear();
        for (k, &i) in index.iter().enumerate() {
            let v = self.vars.get(i).ok_or(Error::NoVariable(i))?;
            let (vrs, at) = match v.kind {
                VarKind::Real => (&mut self.real_vr, &mut self.real_at),
                VarKind::Integer => (&mut self.int_vr, &mut self.int_at),
                VarKind::Boolean => (&mut self.bool_vr, &mut self.bool_at),
            };
            vrs.push(self.vr[i]);
            at.push(k);
        }
        Ok(())
    }
}

fn fmi(e: fmi_import::Error) -> Error {
    Error::FmiCall(Box::new(e))
}

impl Component for FmuComponent {
    fn variables(&self) -> &[Variable] {
        &self.vars
    }
    fn can_interpolate_inputs(&self) -> bool {
        self.interpolate
    }
    fn has_direct_feedthrough(&self) -> bool {
        self.feedthrough
    }
    fn set_start(&mut self, index: usize, value: Value) -> Result<(), Error> {
        let v = self.vars.get(index).ok_or(Error::NoVariable(index))?;
        let vr = [self.vr[index]];
        match (v.kind, value) {
            (VarKind::Real, Value::Real(x)) => self.inst.set_real(&vr, &[x]),
            (VarKind::Real, Value::Integer(x)) => self.inst.set_real(&vr, &[x as f64]),
            (VarKind::Integer, Value::Integer(x)) => {
                let x = i32::try_from(x).map_err(|_| Error::IntegerRange {
                    name: v.name.clone(),
                    value: x,
                })?;
                self.inst.set_integer(&vr, &[x])
            }
            (VarKind::Boolean, Value::Boolean(x)) => self.inst.set_boolean(&vr, &[x]),
            (kind, value) => {
                return Err(Error::StartType {
                    name: v.name.clone(),
                    kind,
                    value,
                })
            }
        }
        .map_err(fmi)
    }
    fn initialize(&mut self, _t0: f64) -> Result<(), Error> {
        self.inst.exit_initialization_mode().map_err(fmi)
    }
    fn set_inputs(&mut self, index: &[usize], value: &[f64], rate: &[f64]) -> Result<(), Error> {
        self.split(index)?;
        if !self.int_vr.is_empty() || !self.bool_vr.is_empty() {
            return Err(Error::NotRealInput);
        }
        self.real_buf.clear();
        self.real_buf.extend(value);
        self.inst
            .set_real(&self.real_vr, &self.real_buf)
            .map_err(fmi)?;
        if self.interpolate {
            self.real_buf.clear();
            self.real_buf.extend(rate);
            self.orders.clear();
            self.orders.resize(self.real_vr.len(), 1);
            self.inst
                .set_real_input_derivatives(&self.real_vr, &self.orders, &self.real_buf)
                .map_err(fmi)?;
        }
        Ok(())
    }
    fn get_outputs(&mut self, index: &[usize], out: &mut [f64]) -> Result<(), Error> {
        self.split(index)?;
        if !self.real_vr.is_empty() {
            self.real_buf.resize(self.real_vr.len(), 0.0);
            self.inst
                .get_real(&self.real_vr, &mut self.real_buf)
                .map_err(fmi)?;
            for (&k, &x) in self.real_at.iter().zip(&self.real_buf) {
                out[k] = x;
            }
        }
        if !self.int_vr.is_empty() {
            self.int_buf.resize(self.int_vr.len(), 0);
            self.inst
                .get_integer(&self.int_vr, &mut self.int_buf)
                .map_err(fmi)?;
            for (&k, &x) in self.int_at.iter().zip(&self.int_buf) {
                out[k] = f64::from(x);
            }
        }
        if !self.bool_vr.is_empty() {
            self.bool_buf.resize(self.bool_vr.len(), false);
            self.inst
                .get_boolean(&self.bool_vr, &mut self.bool_buf)
                .map_err(fmi)?;
            for (&k, &x) in self.bool_at.iter().zip(&self.bool_buf) {
                out[k] = if x { 1.0 } else { 0.0 };
            }
        }
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        self.inst.do_step(t, h, true).map_err(fmi)
    }
    fn terminate(&mut self) -> Result<(), Error> {
        self.inst.terminate().map_err(fmi)
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}
