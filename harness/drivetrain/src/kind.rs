//! What a plan's component is: one of this crate's [`elements`](crate::elements), or an FMU
//! by model identifier. The one element set: the co-simulation engine's plans hold it,
//! [`Kind::element`] builds the element it names, Element.fmu exports the same set.

use serde::{Deserialize, Serialize};

use crate::elements::{Element, Inertia, PiMotor, ShaftElement, SpeedSource, TorqueSource};
use crate::{Drive, LoadTorque, Shaft, StepRamp};

/// What a component is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Kind {
    /// An imported FMU, by model identifier (e.g. "Element"); its parameters are start values.
    Fmu {
        model: String,
        /// Outputs whose time derivative is another output, e.g. `[["phi1", "w1"]]`.
        #[serde(default)]
        rates: Vec<(String, String)>,
    },
    /// Prescribed motor speed (rad/s) with an angle offset (rad).
    SpeedSource {
        speed: StepRamp,
        #[serde(default)]
        angle_offset_rad: f64,
    },
    /// PI speed-controlled motor; `start` = [angle rad, speed rad/s, integral rad].
    PiMotor {
        speed: StepRamp,
        inertia_kg_m2: f64,
        kp_nm_s_per_rad: f64,
        ki_nm_per_rad: f64,
        torque_limit_nm: f64,
        start: [f64; 3],
    },
    /// A torsional spring-damper between two angles.
    Shaft { shaft: Shaft },
    /// A rigid inertia with its own load torque; `start` = [angle rad, speed rad/s].
    Inertia {
        inertia_kg_m2: f64,
        load: LoadTorque,
        start: [f64; 2],
    },
    /// A torque from a law of time and speed.
    Torque { law: LoadTorque },
}

impl Kind {
    /// The in-process element this kind is, at its start state (None for an FMU).
    pub fn element(&self) -> Option<Box<dyn Element>> {
        Some(match *self {
            Kind::Fmu { .. } => return None,
            Kind::SpeedSource {
                speed,
                angle_offset_rad,
            } => Box::new(SpeedSource::new(speed, angle_offset_rad)),
            Kind::PiMotor {
                speed,
                inertia_kg_m2,
                kp_nm_s_per_rad,
                ki_nm_per_rad,
                torque_limit_nm,
                start,
            } => Box::new(PiMotor::new(
                speed,
                inertia_kg_m2,
                kp_nm_s_per_rad,
                ki_nm_per_rad,
                torque_limit_nm,
                start,
            )),
            Kind::Shaft { shaft } => Box::new(ShaftElement::new(shaft)),
            Kind::Inertia {
                inertia_kg_m2,
                load,
                start,
            } => Box::new(Inertia::new(inertia_kg_m2, load, start)),
            Kind::Torque { law } => Box::new(TorqueSource::new(law)),
        })
    }
}

impl Drive {
    /// The element that is this drive, started at an operating point: a motor ahead of the
    /// pinion by `twist_rad` (the input shaft's static twist) at `w_rad_s`, a PI controller's
    /// integral holding `torque_nm` (N·m); a constant-torque drive is its pinion torque.
    pub fn kind(&self, twist_rad: f64, w_rad_s: f64, torque_nm: f64) -> Kind {
        match *self {
            Drive::SpeedSource {
                speed,
                angle_offset_rad,
            } => Kind::SpeedSource {
                speed,
                angle_offset_rad: angle_offset_rad + twist_rad,
            },
            Drive::PiMotor {
                speed,
                inertia_kg_m2,
                kp_nm_s_per_rad,
                ki_nm_per_rad,
                torque_limit_nm,
            } => {
                let integral = if ki_nm_per_rad > 0.0 {
                    torque_nm / ki_nm_per_rad
                } else {
                    0.0
                };
                Kind::PiMotor {
                    speed,
                    inertia_kg_m2,
                    kp_nm_s_per_rad,
                    ki_nm_per_rad,
                    torque_limit_nm,
                    start: [twist_rad, w_rad_s, integral],
                }
            }
            Drive::ConstantTorque {
                pinion_torque_nm, ..
            } => Kind::Torque {
                law: LoadTorque::Constant {
                    torque_nm: pinion_torque_nm,
                },
            },
        }
    }
}
