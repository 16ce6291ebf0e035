//! What the master sees of a component: named variables, inputs with rates, a step.

use std::any::Any;

/// The role of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Input,
    Output,
    Parameter,
}

/// The FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarKind {
    Real,
    Integer,
    Boolean,
}

/// A variable of a component.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub causality: Causality,
    pub kind: VarKind,
    /// Index of the output whose value is this output's time derivative (φ → ω), used as its
    /// rate when a later component extrapolates it.
    pub derivative: Option<usize>,
    /// Whether the component has its own start value for it (an FMU's modelDescription), so
    /// that an input may stay unconnected.
    pub has_start: bool,
}

impl Variable {
    pub fn real(name: &str, causality: Causality) -> Self {
        Self {
            name: name.into(),
            causality,
            kind: VarKind::Real,
            derivative: None,
            has_start: false,
        }
    }
}

/// A co-simulation component; its calls fail with the engine's [`crate::Error`] (the master
/// adds which component). Indices are positions in [`Component::variables`]. Every value is
/// exchanged as f64 (Integer and Boolean outputs converted); parameters take a [`crate::Value`].
///
/// The master calls, per communication step of `h` s from `t`: `set_inputs` (each input's value
/// at `t` and its rate, so that the component can ramp it over the step), `do_step(t, h)`, then
/// `get_outputs` (values at `t + h`). A component with [`Component::has_direct_feedthrough`] (a
/// shaft, a torque law) is also read right after `set_inputs`, which gives its outputs at `t`
/// from the inputs at `t`.
pub trait Component: Send {
    fn variables(&self) -> &[Variable];
    /// Whether the component ramps its inputs by the rates it is given.
    fn can_interpolate_inputs(&self) -> bool {
        true
    }
    /// Some outputs depend directly on the inputs at the same instant.
    fn has_direct_feedthrough(&self) -> bool {
        false
    }
    /// Sets a parameter or an input's start value, before [`Component::initialize`].
    fn set_start(&mut self, index: usize, value: crate::Value) -> Result<(), crate::Error>;
    /// Ends initialization at `t0` s.
    fn initialize(&mut self, t0: f64) -> Result<(), crate::Error>;
    fn set_inputs(
        &mut self,
        index: &[usize],
        value: &[f64],
        rate: &[f64],
    ) -> Result<(), crate::Error>;
    fn get_outputs(&mut self, index: &[usize], out: &mut [f64]) -> Result<(), crate::Error>;
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), crate::Error>;
    fn terminate(&mut self) -> Result<(), crate::Error> {
        Ok(())
    }
    /// For callers that know the concrete type (e.g. retargeting a motor during a sweep).
    fn as_any_mut(&mut self) -> &mut dyn Any;
}
