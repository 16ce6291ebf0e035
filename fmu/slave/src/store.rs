//! The values of every declared variable, indexed by value reference, with the table-driven
//! rules of who may set what and when.

use model_description::{Start, VarRef, VarType, VariableTable};
use serde::{Deserialize, Serialize};

/// One value per scalar variable (value references are dense, `0..n`), plus the first time
/// derivative of each Real input, taken relative to the time at which it was set.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Store {
    reals: Vec<f64>,
    integers: Vec<i32>,
    booleans: Vec<bool>,
    derivatives: Vec<f64>,
    derivative_time: Vec<f64>,
}

impl Store {
    /// A store holding every variable's start value.
    pub fn from_table(table: &VariableTable) -> Self {
        let n = table.scalar_count() as usize;
        let mut store = Self {
            reals: vec![0.0; n],
            integers: vec![0; n],
            booleans: vec![false; n],
            derivatives: vec![0.0; n],
            derivative_time: vec![0.0; n],
        };
        for (vr, def, _) in table.scalars() {
            let i = vr as usize;
            match def.start {
                Start::Real(v) => store.reals[i] = v,
                Start::Integer(v) => store.integers[i] = v,
                Start::Boolean(v) => store.booleans[i] = v,
                Start::None => {}
            }
        }
        store
    }

    /// The value of a scalar Real variable.
    pub fn real(&self, var: VarRef) -> f64 {
        self.reals[var.vr as usize]
    }
    /// Element `i` (0-based) of a Real array.
    pub fn real_at(&self, var: VarRef, i: u32) -> f64 {
        self.reals[var.element(i) as usize]
    }
    /// A Real input at time `t` (s), extrapolated with the derivative the importer set.
    pub fn input(&self, var: VarRef, t: f64) -> f64 {
        let i = var.vr as usize;
        self.reals[i] + self.derivatives[i] * (t - self.derivative_time[i])
    }
    pub fn integer(&self, var: VarRef) -> i32 {
        self.integers[var.vr as usize]
    }
    pub fn boolean(&self, var: VarRef) -> bool {
        self.booleans[var.vr as usize]
    }
    pub fn set_real(&mut self, var: VarRef, value: f64) {
        self.reals[var.vr as usize] = value;
    }
    pub fn set_integer(&mut self, var: VarRef, value: i32) {
        self.integers[var.vr as usize] = value;
    }

    pub(crate) fn raw_real(&self, vr: u32) -> f64 {
        self.reals[vr as usize]
    }
    pub(crate) fn raw_integer(&self, vr: u32) -> i32 {
        self.integers[vr as usize]
    }
    pub(crate) fn raw_boolean(&self, vr: u32) -> bool {
        self.booleans[vr as usize]
    }
    /// Setting an input's value drops its derivative: a new value without one is constant.
    pub(crate) fn raw_set_real(&mut self, vr: u32, value: f64) {
        self.reals[vr as usize] = value;
        self.derivatives[vr as usize] = 0.0;
    }
    pub(crate) fn raw_set_integer(&mut self, vr: u32, value: i32) {
        self.integers[vr as usize] = value;
    }
    pub(crate) fn raw_set_boolean(&mut self, vr: u32, value: bool) {
        self.booleans[vr as usize] = value;
    }
    pub(crate) fn raw_set_derivative(&mut self, vr: u32, value: f64, at_time: f64) {
        // Re-anchor the value at `at_time` so that the ramp continues from where it is.
        let i = vr as usize;
        self.reals[i] += self.derivatives[i] * (at_time - self.derivative_time[i]);
        self.derivatives[i] = value;
        self.derivative_time[i] = at_time;
    }
}

/// The base type of `vr` in `table`, if it exists.
pub(crate) fn type_of(table: &VariableTable, vr: u32) -> Option<VarType> {
    table.lookup(vr).map(|(def, _)| def.ty)
}
