//! The drivetrain around a gear mesh, as equations: a motor (prescribed speed, or PI speed
//! control with its inertia) on an input shaft to the pinion, an output shaft from the gear to
//! a load (inertia plus torque), or balanced constant torques on a free pair. SI throughout.
//!
//! The mesh itself (pinion and gear) is elsewhere (GearMesh.fmu); this crate sees the pinion
//! and gear only through their angles and speeds ([`GearSide`]) and returns the shaft torques
//! that act on them.

pub mod elements;
mod ramp;

pub use ramp::StepRamp;

use serde::{Deserialize, Serialize};

/// Errors in a drivetrain description.
#[derive(Debug, Clone, thiserror::Error)]
#[error("{name} = {value}: {allowed}")]
pub struct Error {
    pub name: String,
    pub value: f64,
    pub allowed: String,
}

fn check(name: &str, value: f64, ok: bool, allowed: &str) -> Result<(), Error> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(Error {
            name: name.into(),
            value,
            allowed: allowed.into(),
        })
    }
}

/// A torsional spring-damper.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shaft {
    /// N·m/rad
    pub stiffness_nm_per_rad: f64,
    /// N·m·s/rad
    #[serde(default)]
    pub damping_nm_s_per_rad: f64,
}

impl Shaft {
    /// Torque transmitted from side a to side b, N·m.
    pub fn torque(&self, angle_a: f64, speed_a: f64, angle_b: f64, speed_b: f64) -> f64 {
        self.stiffness_nm_per_rad * (angle_a - angle_b)
            + self.damping_nm_s_per_rad * (speed_a - speed_b)
    }
    fn validate(&self, name: &str) -> Result<(), Error> {
        check(
            &format!("{name}.stiffness_nm_per_rad"),
            self.stiffness_nm_per_rad,
            self.stiffness_nm_per_rad > 0.0,
            "must be > 0",
        )?;
        check(
            &format!("{name}.damping_nm_s_per_rad"),
            self.damping_nm_s_per_rad,
            self.damping_nm_s_per_rad >= 0.0,
            "must be >= 0",
        )
    }
}

/// What drives the pinion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Drive {
    /// A motor whose speed is prescribed (rad/s) through the input shaft, as the ADAMS seeds'
    /// motion on the pinion.
    SpeedSource {
        speed: StepRamp,
        /// Added to the ramp's integral, rad: keeps the motor angle continuous when the ramp
        /// is replaced mid-run (see [`Drivetrain::retarget`]).
        #[serde(default)]
        angle_offset_rad: f64,
    },
    /// A motor of inertia `inertia_kg_m2` under PI speed control towards `speed` (rad/s),
    /// torque limited to ±`torque_limit_nm`.
    PiMotor {
        speed: StepRamp,
        inertia_kg_m2: f64,
        /// N·m·s/rad
        kp_nm_s_per_rad: f64,
        /// N·m/rad
        ki_nm_per_rad: f64,
        torque_limit_nm: f64,
    },
    /// Balanced constant torques applied directly to the free pair (no shafts, no load):
    /// τ1 on the pinion, τ2 = τ1·rb2/rb1 resisting on the gear.
    ConstantTorque {
        pinion_torque_nm: f64,
        gear_torque_nm: f64,
    },
}

/// The resisting torque of the load, N·m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum LoadTorque {
    Constant {
        torque_nm: f64,
    },
    /// An ADAMS STEP ramp in time (N·m).
    Step {
        torque: StepRamp,
    },
    /// T = coefficient·ω (fan or generator-like), N·m·s/rad.
    SpeedProportional {
        coefficient_nm_s_per_rad: f64,
    },
}

impl LoadTorque {
    pub fn torque(&self, t: f64, speed: f64) -> f64 {
        match self {
            LoadTorque::Constant { torque_nm } => *torque_nm,
            LoadTorque::Step { torque } => torque.value(t),
            LoadTorque::SpeedProportional {
                coefficient_nm_s_per_rad,
            } => coefficient_nm_s_per_rad * speed,
        }
    }
}

/// The load on the gear's output shaft.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Load {
    pub inertia_kg_m2: f64,
    pub torque: LoadTorque,
}

/// Angles (rad) and speeds (rad/s) of the pinion and the gear, in GearMesh's convention (both
/// positive in the driven sense).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct GearSide {
    pub phi1: f64,
    pub w1: f64,
    pub phi2: f64,
    pub w2: f64,
}

/// The drivetrain's own states.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct State {
    /// Motor angle, rad (PI motor; for a speed source the prescribed angle).
    pub motor_angle: f64,
    /// Motor speed, rad/s (PI motor).
    pub motor_speed: f64,
    /// ∫(ω_ref − ω_m) dt, rad (PI motor).
    pub pi_integral: f64,
    /// Load angle, rad.
    pub load_angle: f64,
    /// Load speed, rad/s.
    pub load_speed: f64,
}

fn add(a: &State, d: &State, s: f64) -> State {
    State {
        motor_angle: a.motor_angle + s * d.motor_angle,
        motor_speed: a.motor_speed + s * d.motor_speed,
        pi_integral: a.pi_integral + s * d.pi_integral,
        load_angle: a.load_angle + s * d.load_angle,
        load_speed: a.load_speed + s * d.load_speed,
    }
}

/// A complete drivetrain.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Drivetrain {
    pub drive: Drive,
    /// Motor to pinion (unused for a constant-torque drive).
    pub input_shaft: Option<Shaft>,
    /// Gear to load (unused for a constant-torque drive). Without one, the load torque acts
    /// on the gear directly (as the ADAMS seeds apply it) and the load inertia must be 0
    /// (include it in the gear's).
    pub output_shaft: Option<Shaft>,
    pub load: Option<Load>,
}

impl Drivetrain {
    /// Checks the description; names the offending key.
    pub fn validate(&self) -> Result<(), Error> {
        match &self.drive {
            Drive::ConstantTorque {
                pinion_torque_nm,
                gear_torque_nm,
            } => {
                check(
                    "drive.pinion_torque_nm",
                    *pinion_torque_nm,
                    true,
                    "must be finite",
                )?;
                check(
                    "drive.gear_torque_nm",
                    *gear_torque_nm,
                    true,
                    "must be finite",
                )?;
                return Ok(());
            }
            Drive::SpeedSource { speed, .. } => speed.validate("drive.speed")?,
            Drive::PiMotor {
                speed,
                inertia_kg_m2,
                kp_nm_s_per_rad,
                ki_nm_per_rad,
                torque_limit_nm,
            } => {
                speed.validate("drive.speed")?;
                check(
                    "drive.inertia_kg_m2",
                    *inertia_kg_m2,
                    *inertia_kg_m2 > 0.0,
                    "must be > 0",
                )?;
                check(
                    "drive.kp_nm_s_per_rad",
                    *kp_nm_s_per_rad,
                    *kp_nm_s_per_rad >= 0.0,
                    "must be >= 0",
                )?;
                check(
                    "drive.ki_nm_per_rad",
                    *ki_nm_per_rad,
                    *ki_nm_per_rad >= 0.0,
                    "must be >= 0",
                )?;
                check(
                    "drive.torque_limit_nm",
                    *torque_limit_nm,
                    *torque_limit_nm > 0.0,
                    "must be > 0",
                )?;
            }
        }
        let missing = |name: &str| Error {
            name: name.into(),
            value: f64::NAN,
            allowed: "is required unless drive.type = \"constant_torque\"".into(),
        };
        self.input_shaft
            .ok_or_else(|| missing("input_shaft"))?
            .validate("input_shaft")?;
        let load = self.load.ok_or_else(|| missing("load"))?;
        match self.output_shaft {
            Some(shaft) => {
                shaft.validate("output_shaft")?;
                check("load.inertia_kg_m2", load.inertia_kg_m2, load.inertia_kg_m2 > 0.0, "must be > 0 with an output shaft")?;
            }
            None => check(
                "load.inertia_kg_m2",
                load.inertia_kg_m2,
                load.inertia_kg_m2 == 0.0,
                "must be 0 without an output shaft (the torque acts on the gear; add the inertia to the gear's)",
            )?,
        }
        match load.torque {
            LoadTorque::Constant { torque_nm } => {
                check("load.torque.torque_nm", torque_nm, true, "must be finite")
            }
            LoadTorque::Step { torque } => torque.validate("load.torque.torque"),
            LoadTorque::SpeedProportional {
                coefficient_nm_s_per_rad,
            } => check(
                "load.torque.coefficient_nm_s_per_rad",
                coefficient_nm_s_per_rad,
                coefficient_nm_s_per_rad >= 0.0,
                "must be >= 0",
            ),
        }
    }

    /// The motor's angle and speed at `t` (prescribed, or the PI motor's states).
    fn motor(&self, t: f64, s: &State) -> (f64, f64) {
        match &self.drive {
            Drive::SpeedSource {
                speed,
                angle_offset_rad,
            } => (speed.integral(t) + angle_offset_rad, speed.value(t)),
            _ => (s.motor_angle, s.motor_speed),
        }
    }

    /// Torques on the pinion (driving, τ1) and on the gear (resisting, τ2), N·m.
    pub fn torques(&self, t: f64, s: &State, g: &GearSide) -> (f64, f64) {
        if let Drive::ConstantTorque {
            pinion_torque_nm,
            gear_torque_nm,
        } = self.drive
        {
            return (pinion_torque_nm, gear_torque_nm);
        }
        let (angle, speed) = self.motor(t, s);
        let tau1 = self
            .input_shaft
            .expect("validated")
            .torque(angle, speed, g.phi1, g.w1);
        let tau2 = match self.output_shaft {
            Some(o) => o.torque(g.phi2, g.w2, s.load_angle, s.load_speed),
            None => self.load.expect("validated").torque.torque(t, g.w2),
        };
        (tau1, tau2)
    }

    /// Rates of change of τ1 and τ2 (N·m/s) given the pinion's and gear's accelerations.
    pub fn torque_rates(&self, t: f64, s: &State, g: &GearSide, a1: f64, a2: f64) -> (f64, f64) {
        if matches!(self.drive, Drive::ConstantTorque { .. }) {
            return (0.0, 0.0);
        }
        let d = self.derivatives(t, s, g);
        let (_, motor_speed) = self.motor(t, s);
        let motor_acc = match &self.drive {
            Drive::SpeedSource { speed, .. } => speed.derivative(t),
            _ => d.motor_speed,
        };
        let i = self.input_shaft.expect("validated");
        let r1 = i.stiffness_nm_per_rad * (motor_speed - g.w1)
            + i.damping_nm_s_per_rad * (motor_acc - a1);
        let r2 = match self.output_shaft {
            Some(o) => {
                o.stiffness_nm_per_rad * (g.w2 - s.load_speed)
                    + o.damping_nm_s_per_rad * (a2 - d.load_speed)
            }
            None => {
                // d/dt of the load torque acting on the gear directly.
                let load = self.load.expect("validated").torque;
                let eps = 1e-6;
                (load.torque(t + eps, g.w2 + a2 * eps) - load.torque(t - eps, g.w2 - a2 * eps))
                    / (2.0 * eps)
            }
        };
        (r1, r2)
    }

    /// d(state)/dt.
    pub fn derivatives(&self, t: f64, s: &State, g: &GearSide) -> State {
        let mut d = State::default();
        if matches!(self.drive, Drive::ConstantTorque { .. }) {
            return d;
        }
        let (tau1, tau2) = self.torques(t, s, g);
        if let Drive::PiMotor {
            speed,
            inertia_kg_m2,
            kp_nm_s_per_rad,
            ki_nm_per_rad,
            torque_limit_nm,
        } = &self.drive
        {
            let error = speed.value(t) - s.motor_speed;
            let command = (kp_nm_s_per_rad * error + ki_nm_per_rad * s.pi_integral)
                .clamp(-torque_limit_nm, *torque_limit_nm);
            d.motor_angle = s.motor_speed;
            d.motor_speed = (command - tau1) / inertia_kg_m2;
            d.pi_integral = error;
        }
        let load = self.load.expect("validated");
        if self.output_shaft.is_some() {
            d.load_angle = s.load_speed;
            d.load_speed = (tau2 - load.torque.torque(t, s.load_speed)) / load.inertia_kg_m2;
        }
        d
    }

    /// Advances the drivetrain's states over `[t, t + h]` by RK4, with the gear side given as a
    /// function of time (the master's extrapolation of the mesh over the step).
    pub fn advance(
        &self,
        t: f64,
        h: f64,
        s: &mut State,
        gear: impl Fn(f64) -> GearSide,
        substeps: usize,
    ) {
        let n = substeps.max(1);
        let dt = h / n as f64;
        for i in 0..n {
            let t0 = t + i as f64 * dt;
            let f = |tt: f64, st: &State| self.derivatives(tt, st, &gear(tt));
            let k1 = f(t0, s);
            let k2 = f(t0 + 0.5 * dt, &add(s, &k1, 0.5 * dt));
            let k3 = f(t0 + 0.5 * dt, &add(s, &k2, 0.5 * dt));
            let k4 = f(t0 + dt, &add(s, &k3, dt));
            let sum = add(&add(&k1, &k2, 2.0), &add(&k3, &k4, 0.5), 2.0);
            *s = add(s, &sum, dt / 6.0);
        }
        if let Drive::SpeedSource { .. } = &self.drive {
            (s.motor_angle, s.motor_speed) = self.motor(t + h, s);
        }
    }

    /// A state in steady rotation at pinion speed `w1` (rad/s) with ratio `ratio` = z2/z1 and
    /// each shaft pre-twisted by the torque it transmits (`tau1`, `tau2`) against pinion and
    /// gear angles 0, so that a run starts near its steady state. For a speed source the
    /// motor angle is applied through [`Drivetrain::set_motor_angle`]. Returns the state and
    /// the pinion/gear angles (rad).
    pub fn steady_start(&self, w1: f64, ratio: f64, tau1: f64, tau2: f64) -> (State, GearSide) {
        let g = GearSide {
            phi1: 0.0,
            w1,
            phi2: 0.0,
            w2: w1 / ratio,
        };
        let mut s = State {
            motor_speed: w1,
            load_speed: w1 / ratio,
            ..State::default()
        };
        if let Some(i) = self.input_shaft {
            s.motor_angle = tau1 / i.stiffness_nm_per_rad;
        }
        if let Some(o) = self.output_shaft {
            s.load_angle = -tau2 / o.stiffness_nm_per_rad;
        }
        if let Drive::PiMotor { ki_nm_per_rad, .. } = self.drive {
            if ki_nm_per_rad > 0.0 {
                s.pi_integral = tau1 / ki_nm_per_rad;
            }
        }
        (s, g)
    }

    /// Puts the motor at `angle` (rad) at time `t`: a speed source's prescribed angle is
    /// offset, a PI motor's state set.
    pub fn set_motor_angle(&mut self, t: f64, s: &mut State, angle: f64) {
        if let Drive::SpeedSource {
            speed,
            angle_offset_rad,
        } = &mut self.drive
        {
            *angle_offset_rad = angle - speed.integral(t);
        }
        s.motor_angle = angle;
    }

    /// Replaces the motor's speed target by a STEP ramp from its current value at `t` to `w`
    /// (rad/s) over `ramp_s`, keeping the motor angle continuous. No effect on a
    /// constant-torque drive.
    pub fn retarget(&mut self, t: f64, w: f64, ramp_s: f64) {
        match &mut self.drive {
            Drive::SpeedSource {
                speed,
                angle_offset_rad,
            } => {
                let angle = speed.integral(t) + *angle_offset_rad;
                *speed = StepRamp {
                    start_s: t,
                    from: speed.value(t),
                    end_s: t + ramp_s,
                    to: w,
                };
                *angle_offset_rad = angle - speed.integral(t);
            }
            Drive::PiMotor { speed, .. } => {
                *speed = StepRamp {
                    start_s: t,
                    from: speed.value(t),
                    end_s: t + ramp_s,
                    to: w,
                };
            }
            Drive::ConstantTorque { .. } => {}
        }
    }

    /// Highest natural angular frequency of a shaft with the inertias on its two sides, rad/s;
    /// an explicit co-simulation step must stay well below its inverse.
    pub fn shaft_rates(&self, j1: f64, j2: f64) -> Vec<(&'static str, f64)> {
        let mut rates = Vec::new();
        if let Some(i) = self.input_shaft {
            let jm = match self.drive {
                Drive::PiMotor { inertia_kg_m2, .. } => 1.0 / inertia_kg_m2,
                _ => 0.0, // a speed source is an infinite inertia
            };
            rates.push((
                "input_shaft",
                (i.stiffness_nm_per_rad * (1.0 / j1 + jm)).sqrt(),
            ));
        }
        if let (Some(o), Some(l)) = (self.output_shaft, self.load) {
            rates.push((
                "output_shaft",
                (o.stiffness_nm_per_rad * (1.0 / j2 + 1.0 / l.inertia_kg_m2)).sqrt(),
            ));
        }
        rates
    }
}
