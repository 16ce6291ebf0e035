//! In-process components of a torsional drivetrain, on the equations of `gear-drivetrain`:
//! a prescribed-speed motor, a PI speed-controlled motor, a torsional shaft, a load inertia, a
//! torque source. SI units: angles rad, speeds rad/s, torques N·m.
//!
//! Sign conventions (GearMesh's): every angle is positive in the driven sense; a shaft carries
//! the torque `tau` from its side a to its side b (it loads a, drives b).

use std::any::Any;

use gear_drivetrain::{LoadTorque, Shaft, StepRamp};

use crate::component::{Causality, Component, Variable};
use crate::Value;

/// Input values at `t0` and their rates; `at(i, t)` ramps them.
#[derive(Debug, Clone, Default)]
struct Ramped {
    t0: f64,
    value: Vec<f64>,
    rate: Vec<f64>,
}

impl Ramped {
    fn new(n: usize) -> Self {
        Self {
            t0: 0.0,
            value: vec![0.0; n],
            rate: vec![0.0; n],
        }
    }
    fn at(&self, i: usize, t: f64) -> f64 {
        self.value[i] + self.rate[i] * (t - self.t0)
    }
    fn set(&mut self, t0: f64, index: &[usize], value: &[f64], rate: &[f64]) {
        self.t0 = t0;
        for ((&i, &v), &r) in index.iter().zip(value).zip(rate) {
            self.value[i] = v;
            self.rate[i] = r;
        }
    }
}

fn vars(spec: &[(&str, Causality, Option<usize>)]) -> Vec<Variable> {
    spec.iter()
        .map(|&(name, causality, derivative)| Variable {
            derivative,
            ..Variable::real(name, causality)
        })
        .collect()
}

fn no_parameters(name: &str) -> String {
    format!("{name} takes its parameters from the plan's component kind, not as start values")
}

fn write(out: &mut [f64], index: &[usize], all: &[f64]) -> Result<(), String> {
    for (o, &i) in out.iter_mut().zip(index) {
        *o = *all
            .get(i)
            .ok_or_else(|| format!("no output with index {i}"))?;
    }
    Ok(())
}

/// Input-index check shared by all elements.
fn inputs_ok(vars: &[Variable], index: &[usize]) -> Result<(), String> {
    match index
        .iter()
        .find(|&&i| vars.get(i).map(|v| v.causality) != Some(Causality::Input))
    {
        Some(i) => Err(format!("variable index {i} is not an input")),
        None => Ok(()),
    }
}

/// One classical RK4 step of the 2-state system `y' = f(t, y)`.
fn rk4<const N: usize>(
    t: f64,
    h: f64,
    y: [f64; N],
    f: impl Fn(f64, &[f64; N]) -> [f64; N],
) -> [f64; N] {
    let add = |a: &[f64; N], k: &[f64; N], s: f64| std::array::from_fn(|i| a[i] + s * k[i]);
    let k1 = f(t, &y);
    let k2 = f(t + 0.5 * h, &add(&y, &k1, 0.5 * h));
    let k3 = f(t + 0.5 * h, &add(&y, &k2, 0.5 * h));
    let k4 = f(t + h, &add(&y, &k3, h));
    std::array::from_fn(|i| y[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
}

/// A motor whose speed is prescribed (an ADAMS STEP ramp, rad/s): outputs `phi`, `w`.
#[derive(Debug, Clone)]
pub struct SpeedSource {
    pub speed: StepRamp,
    /// Added to the ramp's integral, rad (a pre-twisted start, or continuity after a retarget).
    pub angle_offset_rad: f64,
    t: f64,
    vars: Vec<Variable>,
}

impl SpeedSource {
    pub fn new(speed: StepRamp, angle_offset_rad: f64) -> Self {
        Self {
            speed,
            angle_offset_rad,
            t: 0.0,
            vars: vars(&[
                ("phi", Causality::Output, Some(1)),
                ("w", Causality::Output, None),
            ]),
        }
    }
    fn angle(&self, t: f64) -> f64 {
        self.speed.integral(t) + self.angle_offset_rad
    }
    /// Replaces the speed target by a STEP ramp from the current speed to `w` (rad/s) over
    /// `ramp_s` from now, keeping the angle continuous.
    pub fn retarget(&mut self, w: f64, ramp_s: f64) {
        let (t, angle) = (self.t, self.angle(self.t));
        self.speed = StepRamp {
            start_s: t,
            from: self.speed.value(t),
            end_s: t + ramp_s,
            to: w,
        };
        self.angle_offset_rad = angle - self.speed.integral(t);
    }
}

impl Component for SpeedSource {
    fn variables(&self) -> &[Variable] {
        &self.vars
    }
    fn is_algebraic(&self) -> bool {
        true
    }
    fn set_start(&mut self, _: usize, _: Value) -> Result<(), String> {
        Err(no_parameters("a speed source"))
    }
    fn initialize(&mut self, t0: f64) -> Result<(), String> {
        self.t = t0;
        Ok(())
    }
    fn set_inputs(&mut self, index: &[usize], _: &[f64], _: &[f64]) -> Result<(), String> {
        inputs_ok(&self.vars, index)
    }
    fn get_outputs(&mut self, index: &[usize], out: &mut [f64]) -> Result<(), String> {
        write(out, index, &[self.angle(self.t), self.speed.value(self.t)])
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.t = t + h;
        Ok(())
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}

/// A motor of inertia J under PI speed control towards a STEP-ramped target: input `tau` (the
/// torque the input shaft takes from it, N·m), outputs `phi`, `w`, `command` (N·m).
#[derive(Debug, Clone)]
pub struct PiMotor {
    pub speed: StepRamp,
    pub inertia_kg_m2: f64,
    pub kp_nm_s_per_rad: f64,
    pub ki_nm_per_rad: f64,
    pub torque_limit_nm: f64,
    /// [angle rad, speed rad/s, ∫(ω_ref − ω) dt rad]
    state: [f64; 3],
    t: f64,
    input: Ramped,
    vars: Vec<Variable>,
}

impl PiMotor {
    /// A motor starting at `angle_rad`, `speed_rad_s`, with the integral `integral_rad`.
    pub fn new(
        speed: StepRamp,
        inertia_kg_m2: f64,
        kp_nm_s_per_rad: f64,
        ki_nm_per_rad: f64,
        torque_limit_nm: f64,
        start: [f64; 3],
    ) -> Self {
        Self {
            speed,
            inertia_kg_m2,
            kp_nm_s_per_rad,
            ki_nm_per_rad,
            torque_limit_nm,
            state: start,
            t: 0.0,
            input: Ramped::new(1),
            vars: vars(&[
                ("tau", Causality::Input, None),
                ("phi", Causality::Output, Some(2)),
                ("w", Causality::Output, None),
                ("command", Causality::Output, None),
            ]),
        }
    }
    fn command(&self, t: f64, y: &[f64; 3]) -> f64 {
        (self.kp_nm_s_per_rad * (self.speed.value(t) - y[1]) + self.ki_nm_per_rad * y[2])
            .clamp(-self.torque_limit_nm, self.torque_limit_nm)
    }
    /// Replaces the speed target by a STEP ramp from the current target to `w` over `ramp_s`.
    pub fn retarget(&mut self, w: f64, ramp_s: f64) {
        self.speed = StepRamp {
            start_s: self.t,
            from: self.speed.value(self.t),
            end_s: self.t + ramp_s,
            to: w,
        };
    }
}

impl Component for PiMotor {
    fn variables(&self) -> &[Variable] {
        &self.vars
    }
    fn set_start(&mut self, _: usize, _: Value) -> Result<(), String> {
        Err(no_parameters("a PI motor"))
    }
    fn initialize(&mut self, t0: f64) -> Result<(), String> {
        self.t = t0;
        Ok(())
    }
    fn set_inputs(&mut self, index: &[usize], value: &[f64], rate: &[f64]) -> Result<(), String> {
        inputs_ok(&self.vars, index)?;
        self.input.set(self.t, index, value, rate);
        Ok(())
    }
    fn get_outputs(&mut self, index: &[usize], out: &mut [f64]) -> Result<(), String> {
        let c = self.command(self.t, &self.state);
        write(out, index, &[0.0, self.state[0], self.state[1], c])
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.state = rk4(t, h, self.state, |tt, y| {
            let load = self.input.at(0, tt);
            [
                y[1],
                (self.command(tt, y) - load) / self.inertia_kg_m2,
                self.speed.value(tt) - y[1],
            ]
        });
        self.t = t + h;
        Ok(())
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}

/// A torsional spring-damper: inputs `phi_a`, `w_a`, `phi_b`, `w_b`, output `tau`, the torque
/// carried from side a to side b.
#[derive(Debug, Clone)]
pub struct ShaftElement {
    pub shaft: Shaft,
    t: f64,
    input: Ramped,
    vars: Vec<Variable>,
}

impl ShaftElement {
    pub fn new(shaft: Shaft) -> Self {
        Self {
            shaft,
            t: 0.0,
            input: Ramped::new(5),
            vars: vars(&[
                ("phi_a", Causality::Input, None),
                ("w_a", Causality::Input, None),
                ("phi_b", Causality::Input, None),
                ("w_b", Causality::Input, None),
                ("tau", Causality::Output, None),
            ]),
        }
    }
}

impl Component for ShaftElement {
    fn variables(&self) -> &[Variable] {
        &self.vars
    }
    fn is_algebraic(&self) -> bool {
        true
    }
    fn set_start(&mut self, _: usize, _: Value) -> Result<(), String> {
        Err(no_parameters("a shaft"))
    }
    fn initialize(&mut self, t0: f64) -> Result<(), String> {
        self.t = t0;
        Ok(())
    }
    fn set_inputs(&mut self, index: &[usize], value: &[f64], rate: &[f64]) -> Result<(), String> {
        inputs_ok(&self.vars, index)?;
        self.input.set(self.t, index, value, rate);
        Ok(())
    }
    fn get_outputs(&mut self, index: &[usize], out: &mut [f64]) -> Result<(), String> {
        let u = |i| self.input.at(i, self.t);
        let tau = self.shaft.torque(u(0), u(1), u(2), u(3));
        write(out, index, &[0.0, 0.0, 0.0, 0.0, tau])
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.t = t + h;
        Ok(())
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}

/// A rigid inertia driven by input `tau` (N·m, positive accelerates) against its own load
/// torque law: outputs `phi`, `w`, `load_torque`.
#[derive(Debug, Clone)]
pub struct Inertia {
    pub inertia_kg_m2: f64,
    pub load: LoadTorque,
    /// [angle rad, speed rad/s]
    state: [f64; 2],
    t: f64,
    input: Ramped,
    vars: Vec<Variable>,
}

impl Inertia {
    pub fn new(inertia_kg_m2: f64, load: LoadTorque, start: [f64; 2]) -> Self {
        Self {
            inertia_kg_m2,
            load,
            state: start,
            t: 0.0,
            input: Ramped::new(1),
            vars: vars(&[
                ("tau", Causality::Input, None),
                ("phi", Causality::Output, Some(2)),
                ("w", Causality::Output, None),
                ("load_torque", Causality::Output, None),
            ]),
        }
    }
}

impl Component for Inertia {
    fn variables(&self) -> &[Variable] {
        &self.vars
    }
    fn set_start(&mut self, _: usize, _: Value) -> Result<(), String> {
        Err(no_parameters("an inertia"))
    }
    fn initialize(&mut self, t0: f64) -> Result<(), String> {
        self.t = t0;
        Ok(())
    }
    fn set_inputs(&mut self, index: &[usize], value: &[f64], rate: &[f64]) -> Result<(), String> {
        inputs_ok(&self.vars, index)?;
        self.input.set(self.t, index, value, rate);
        Ok(())
    }
    fn get_outputs(&mut self, index: &[usize], out: &mut [f64]) -> Result<(), String> {
        let load = self.load.torque(self.t, self.state[1]);
        write(out, index, &[0.0, self.state[0], self.state[1], load])
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.state = rk4(t, h, self.state, |tt, y| {
            let drive = self.input.at(0, tt);
            [
                y[1],
                (drive - self.load.torque(tt, y[1])) / self.inertia_kg_m2,
            ]
        });
        self.t = t + h;
        Ok(())
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}

/// A torque from a law of time and of the speed at input `w`: output `tau` (N·m).
#[derive(Debug, Clone)]
pub struct TorqueSource {
    pub law: LoadTorque,
    t: f64,
    input: Ramped,
    vars: Vec<Variable>,
}

impl TorqueSource {
    pub fn new(law: LoadTorque) -> Self {
        Self {
            law,
            t: 0.0,
            input: Ramped::new(1),
            vars: vars(&[
                ("w", Causality::Input, None),
                ("tau", Causality::Output, None),
            ]),
        }
    }
}

impl Component for TorqueSource {
    fn variables(&self) -> &[Variable] {
        &self.vars
    }
    fn is_algebraic(&self) -> bool {
        true
    }
    fn set_start(&mut self, _: usize, _: Value) -> Result<(), String> {
        Err(no_parameters("a torque source"))
    }
    fn initialize(&mut self, t0: f64) -> Result<(), String> {
        self.t = t0;
        Ok(())
    }
    fn set_inputs(&mut self, index: &[usize], value: &[f64], rate: &[f64]) -> Result<(), String> {
        inputs_ok(&self.vars, index)?;
        self.input.set(self.t, index, value, rate);
        Ok(())
    }
    fn get_outputs(&mut self, index: &[usize], out: &mut [f64]) -> Result<(), String> {
        let tau = self.law.torque(self.t, self.input.at(0, self.t));
        write(out, index, &[0.0, tau])
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        self.t = t + h;
        Ok(())
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
}
