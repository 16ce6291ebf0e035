//! The drivetrain as separate elements, each with named inputs and outputs, to be connected
//! in any topology: a prescribed-speed motor, a PI speed-controlled motor, a torsional shaft, a
//! load inertia, a torque source. The co-simulation engine runs them in process and
//! Element.fmu exports each, so both run this one implementation. SI units: angles rad,
//! speeds rad/s, torques N·m.
//!
//! Sign conventions (GearMesh's): every angle is positive in the driven sense; a shaft carries
//! `torque` from its side a to its side b (it loads a, drives b).
//!
//! Within a step from `t`, each input is its value at `t` ramped by its rate
//! ([`Element::set_inputs`]); outputs are read at the element's current time.

use std::any::Any;

use serde::{Deserialize, Serialize};

use crate::{LoadTorque, Shaft, StepRamp};

/// Input names, in the order of [`Element::set_inputs`].
pub const INPUTS: [&str; 6] = ["torque_in", "speed_in", "phi_a", "w_a", "phi_b", "w_b"];
/// Output names, in the order of [`Element::outputs`].
pub const OUTPUTS: [&str; 4] = ["phi", "w", "torque", "command"];
/// The index of an output's time derivative among [`OUTPUTS`] (φ → ω).
pub const OUTPUT_DERIVATIVE: [Option<usize>; 4] = [Some(1), None, None, None];

/// An element. Inputs and outputs are the full [`INPUTS`] / [`OUTPUTS`] vectors; each element
/// declares the ones it uses.
pub trait Element: Send {
    /// Indices into [`INPUTS`] that the element reads.
    fn inputs(&self) -> &'static [usize];
    /// Indices into [`OUTPUTS`] that the element writes.
    fn outputs_used(&self) -> &'static [usize];
    /// Outputs are functions of the inputs and time only (no state).
    fn is_algebraic(&self) -> bool;
    /// Sets the current time (s) at the start.
    fn initialize(&mut self, t0: f64);
    /// The inputs at the current time and their rates (per s), full [`INPUTS`] vectors.
    fn set_inputs(&mut self, value: &[f64; 6], rate: &[f64; 6]);
    /// The outputs at the current time, full [`OUTPUTS`] vector (unused ones 0).
    fn outputs(&self) -> [f64; 4];
    /// Advances from `t` to `t + h` s.
    fn step(&mut self, t: f64, h: f64);
    /// For callers that know the concrete type (retargeting a motor during a sweep).
    fn as_any_mut(&mut self) -> &mut dyn Any;
}

/// Inputs at `t0` and their rates.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
struct Ramped {
    t0: f64,
    value: [f64; 6],
    rate: [f64; 6],
}

impl Ramped {
    fn at(&self, i: usize, t: f64) -> f64 {
        self.value[i] + self.rate[i] * (t - self.t0)
    }
}

/// One classical RK4 step of `y' = f(t, y)`.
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

const TORQUE_IN: usize = 0;
const SPEED_IN: usize = 1;
const PHI: usize = 0;
const W: usize = 1;
const TORQUE: usize = 2;
const COMMAND: usize = 3;

macro_rules! common {
    () => {
        fn initialize(&mut self, t0: f64) {
            self.t = t0;
        }
        fn set_inputs(&mut self, value: &[f64; 6], rate: &[f64; 6]) {
            self.input = Ramped {
                t0: self.t,
                value: *value,
                rate: *rate,
            };
        }
        fn as_any_mut(&mut self) -> &mut dyn Any {
            self
        }
    };
}

/// What an element without a state of its own adds to [`common!`]: outputs are functions of
/// the (ramped) inputs and time, so a step only advances its time.
macro_rules! algebraic {
    () => {
        fn is_algebraic(&self) -> bool {
            true
        }
        fn step(&mut self, t: f64, h: f64) {
            self.t = t + h;
        }
        common!();
    };
}

/// A motor whose speed is prescribed (an ADAMS STEP ramp, rad/s): outputs `phi`, `w`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SpeedSource {
    pub speed: StepRamp,
    /// Added to the ramp's integral, rad (a pre-twisted start, or continuity after a retarget).
    pub angle_offset_rad: f64,
    t: f64,
    input: Ramped,
}

impl SpeedSource {
    pub fn new(speed: StepRamp, angle_offset_rad: f64) -> Self {
        Self {
            speed,
            angle_offset_rad,
            t: 0.0,
            input: Ramped::default(),
        }
    }
    /// Replaces the speed target by a STEP ramp from the current speed to `w` (rad/s) over
    /// `ramp_s` from now, keeping the angle continuous.
    pub fn retarget(&mut self, w: f64, ramp_s: f64) {
        let t = self.t;
        let angle = self.speed.integral(t) + self.angle_offset_rad;
        self.speed = StepRamp {
            start_s: t,
            from: self.speed.value(t),
            end_s: t + ramp_s,
            to: w,
        };
        self.angle_offset_rad = angle - self.speed.integral(t);
    }
}

impl Element for SpeedSource {
    fn inputs(&self) -> &'static [usize] {
        &[]
    }
    fn outputs_used(&self) -> &'static [usize] {
        &[PHI, W]
    }
    fn outputs(&self) -> [f64; 4] {
        let _ = &self.input;
        [
            self.speed.integral(self.t) + self.angle_offset_rad,
            self.speed.value(self.t),
            0.0,
            0.0,
        ]
    }
    algebraic!();
}

/// A motor of inertia J under PI speed control towards a STEP-ramped target: input
/// `torque_in` (the torque its shaft takes from it), outputs `phi`, `w`, `command`.
#[derive(Debug, Clone, Serialize, Deserialize)]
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
}

impl PiMotor {
    /// A motor starting at `start` = [angle rad, speed rad/s, integral rad].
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
            input: Ramped::default(),
        }
    }
    fn command(&self, t: f64, y: &[f64; 3]) -> f64 {
        (self.kp_nm_s_per_rad * (self.speed.value(t) - y[1]) + self.ki_nm_per_rad * y[2])
            .clamp(-self.torque_limit_nm, self.torque_limit_nm)
    }
    /// The state [angle rad, speed rad/s, ∫(ω_ref − ω) dt rad], as `start` takes it.
    pub fn state(&self) -> [f64; 3] {
        self.state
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

impl Element for PiMotor {
    fn inputs(&self) -> &'static [usize] {
        &[TORQUE_IN]
    }
    fn outputs_used(&self) -> &'static [usize] {
        &[PHI, W, COMMAND]
    }
    fn is_algebraic(&self) -> bool {
        false
    }
    fn outputs(&self) -> [f64; 4] {
        [
            self.state[0],
            self.state[1],
            0.0,
            self.command(self.t, &self.state),
        ]
    }
    fn step(&mut self, t: f64, h: f64) {
        self.state = rk4(t, h, self.state, |tt, y| {
            let load = self.input.at(TORQUE_IN, tt);
            [
                y[1],
                (self.command(tt, y) - load) / self.inertia_kg_m2,
                self.speed.value(tt) - y[1],
            ]
        });
        self.t = t + h;
    }
    common!();
}

/// A torsional spring-damper: inputs `phi_a`, `w_a`, `phi_b`, `w_b`, output `torque` carried
/// from side a to side b.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ShaftElement {
    pub shaft: Shaft,
    t: f64,
    input: Ramped,
}

impl ShaftElement {
    pub fn new(shaft: Shaft) -> Self {
        Self {
            shaft,
            t: 0.0,
            input: Ramped::default(),
        }
    }
}

impl Element for ShaftElement {
    fn inputs(&self) -> &'static [usize] {
        &[2, 3, 4, 5]
    }
    fn outputs_used(&self) -> &'static [usize] {
        &[TORQUE]
    }
    fn outputs(&self) -> [f64; 4] {
        let u = |i| self.input.at(i, self.t);
        [0.0, 0.0, self.shaft.torque(u(2), u(3), u(4), u(5)), 0.0]
    }
    algebraic!();
}

/// A rigid inertia driven by `torque_in` (positive accelerates) against its own load torque
/// law: outputs `phi`, `w`, `torque` (the load torque).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Inertia {
    pub inertia_kg_m2: f64,
    pub load: LoadTorque,
    /// [angle rad, speed rad/s]
    state: [f64; 2],
    t: f64,
    input: Ramped,
}

impl Inertia {
    pub fn new(inertia_kg_m2: f64, load: LoadTorque, start: [f64; 2]) -> Self {
        Self {
            inertia_kg_m2,
            load,
            state: start,
            t: 0.0,
            input: Ramped::default(),
        }
    }
    /// The state [angle rad, speed rad/s], as `start` takes it.
    pub fn state(&self) -> [f64; 2] {
        self.state
    }
}

impl Element for Inertia {
    fn inputs(&self) -> &'static [usize] {
        &[TORQUE_IN]
    }
    fn outputs_used(&self) -> &'static [usize] {
        &[PHI, W, TORQUE]
    }
    fn is_algebraic(&self) -> bool {
        false
    }
    fn outputs(&self) -> [f64; 4] {
        let load = self.load.torque(self.t, self.state[1]);
        [self.state[0], self.state[1], load, 0.0]
    }
    fn step(&mut self, t: f64, h: f64) {
        self.state = rk4(t, h, self.state, |tt, y| {
            let drive = self.input.at(TORQUE_IN, tt);
            [
                y[1],
                (drive - self.load.torque(tt, y[1])) / self.inertia_kg_m2,
            ]
        });
        self.t = t + h;
    }
    common!();
}

/// A torque from a law of time and of the speed at `speed_in`: output `torque`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TorqueSource {
    pub law: LoadTorque,
    t: f64,
    input: Ramped,
}

impl TorqueSource {
    pub fn new(law: LoadTorque) -> Self {
        Self {
            law,
            t: 0.0,
            input: Ramped::default(),
        }
    }
}

impl Element for TorqueSource {
    fn inputs(&self) -> &'static [usize] {
        &[SPEED_IN]
    }
    fn outputs_used(&self) -> &'static [usize] {
        &[TORQUE]
    }
    fn outputs(&self) -> [f64; 4] {
        [
            0.0,
            0.0,
            self.law.torque(self.t, self.input.at(SPEED_IN, self.t)),
            0.0,
        ]
    }
    algebraic!();
}

/// Any of the elements, by value (for a model that must be cloned and serialized, such as
/// Element.fmu's).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub enum AnyElement {
    SpeedSource(SpeedSource),
    PiMotor(PiMotor),
    Shaft(ShaftElement),
    Inertia(Inertia),
    Torque(TorqueSource),
}

impl AnyElement {
    fn inner(&self) -> &dyn Element {
        match self {
            AnyElement::SpeedSource(e) => e,
            AnyElement::PiMotor(e) => e,
            AnyElement::Shaft(e) => e,
            AnyElement::Inertia(e) => e,
            AnyElement::Torque(e) => e,
        }
    }
    fn inner_mut(&mut self) -> &mut dyn Element {
        match self {
            AnyElement::SpeedSource(e) => e,
            AnyElement::PiMotor(e) => e,
            AnyElement::Shaft(e) => e,
            AnyElement::Inertia(e) => e,
            AnyElement::Torque(e) => e,
        }
    }

    /// This element's dynamic state (its states, time and inputs) on the parameters of
    /// `params`, an element of the same kind built from its parameters (None for another
    /// kind): what restoring a saved element rebuilds, so that only its state comes from the
    /// snapshot and its parameters from where they are checked.
    pub fn rebuilt_on(&self, params: &AnyElement) -> Option<AnyElement> {
        use AnyElement as A;
        Some(match (self, params) {
            (A::SpeedSource(s), A::SpeedSource(p)) => A::SpeedSource(SpeedSource {
                t: s.t,
                input: s.input.clone(),
                ..p.clone()
            }),
            (A::PiMotor(s), A::PiMotor(p)) => A::PiMotor(PiMotor {
                state: s.state,
                t: s.t,
                input: s.input.clone(),
                ..p.clone()
            }),
            (A::Shaft(s), A::Shaft(p)) => A::Shaft(ShaftElement {
                t: s.t,
                input: s.input.clone(),
                ..p.clone()
            }),
            (A::Inertia(s), A::Inertia(p)) => A::Inertia(Inertia {
                state: s.state,
                t: s.t,
                input: s.input.clone(),
                ..p.clone()
            }),
            (A::Torque(s), A::Torque(p)) => A::Torque(TorqueSource {
                t: s.t,
                input: s.input.clone(),
                ..p.clone()
            }),
            _ => return None,
        })
    }
}

impl Element for AnyElement {
    fn inputs(&self) -> &'static [usize] {
        self.inner().inputs()
    }
    fn outputs_used(&self) -> &'static [usize] {
        self.inner().outputs_used()
    }
    fn is_algebraic(&self) -> bool {
        self.inner().is_algebraic()
    }
    fn initialize(&mut self, t0: f64) {
        self.inner_mut().initialize(t0)
    }
    fn set_inputs(&mut self, value: &[f64; 6], rate: &[f64; 6]) {
        self.inner_mut().set_inputs(value, rate)
    }
    fn outputs(&self) -> [f64; 4] {
        self.inner().outputs()
    }
    fn step(&mut self, t: f64, h: f64) {
        self.inner_mut().step(t, h)
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self.inner_mut().as_any_mut()
    }
}
