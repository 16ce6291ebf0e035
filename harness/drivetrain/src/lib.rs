#![doc = include_str!("../README.md")]

pub mod elements;
mod kind;
mod ramp;

pub use kind::Kind;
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
}
