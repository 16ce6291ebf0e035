//! The drivetrain elements of `gear-drivetrain` (motor, PI motor, shaft, inertia, torque
//! source) as in-process [`Component`]s. Element.fmu exports the same elements, so a plan runs
//! the same equations in process and as FMUs.

use std::any::Any;

use gear_drivetrain::elements::{Element, INPUTS, OUTPUTS, OUTPUT_DERIVATIVE};
pub use gear_drivetrain::elements::{Inertia, PiMotor, ShaftElement, SpeedSource, TorqueSource};

use crate::component::{Causality, Component, Variable};
use crate::{Error, Value};

/// An element behind the [`Component`] interface: its used inputs, then its used outputs.
pub struct InProcess {
    element: Box<dyn Element>,
    vars: Vec<Variable>,
    /// Per variable: its index in INPUTS (inputs) or OUTPUTS (outputs).
    slot: Vec<usize>,
    n_inputs: usize,
    value: [f64; 6],
    rate: [f64; 6],
}

impl InProcess {
    pub fn new(element: Box<dyn Element>) -> Self {
        let mut vars = Vec::new();
        let mut slot = Vec::new();
        for &i in element.inputs() {
            vars.push(Variable::real(INPUTS[i], Causality::Input));
            slot.push(i);
        }
        let n_inputs = vars.len();
        let outputs = element.outputs_used();
        for &o in outputs {
            let derivative = OUTPUT_DERIVATIVE[o]
                .and_then(|d| outputs.iter().position(|&x| x == d))
                .map(|p| n_inputs + p);
            vars.push(Variable {
                derivative,
                ..Variable::real(OUTPUTS[o], Causality::Output)
            });
            slot.push(o);
        }
        Self {
            element,
            vars,
            slot,
            n_inputs,
            value: [0.0; 6],
            rate: [0.0; 6],
        }
    }

    /// The element, for type-specific calls.
    pub fn element_mut(&mut self) -> &mut dyn Any {
        self.element.as_any_mut()
    }
}

impl Component for InProcess {
    fn variables(&self) -> &[Variable] {
        &self.vars
    }
    fn has_direct_feedthrough(&self) -> bool {
        self.element.is_algebraic()
    }
    fn set_start(&mut self, _: usize, _: Value) -> Result<(), Error> {
        Err(Error::ElementStart)
    }
    fn initialize(&mut self, t0: f64) -> Result<(), Error> {
        self.element.initialize(t0);
        Ok(())
    }
    fn set_inputs(&mut self, index: &[usize], value: &[f64], rate: &[f64]) -> Result<(), Error> {
        for ((&i, &v), &r) in index.iter().zip(value).zip(rate) {
            if i >= self.n_inputs {
                return Err(Error::NotAnInput(i));
            }
            self.value[self.slot[i]] = v;
            self.rate[self.slot[i]] = r;
        }
        self.element.set_inputs(&self.value, &self.rate);
        Ok(())
    }
    fn get_outputs(&mut self, index: &[usize], out: &mut [f64]) -> Result<(), Error> {
        let all = self.element.outputs();
        for (o, &i) in out.iter_mut().zip(index) {
            if i < self.n_inputs || i >= self.vars.len() {
                return Err(Error::NotAnOutput(i));
            }
            *o = all[self.slot[i]];
        }
        Ok(())
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        self.element.step(t, h);
        Ok(())
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self.element.as_any_mut()
    }
}
