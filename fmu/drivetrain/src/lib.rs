//! Drivetrain.fmu: the motor, shafts and load around GearMesh.fmu, as an FMI 2.0
//! co-simulation unit.
//!
//! The equations are `gear-drivetrain`'s ([`gear_drivetrain::Drivetrain`]); this crate is only
//! their binding to the variable table `model_description::drivetrain` (parameters in,
//! torques out) and the generic FMI layer (`fmi2-slave`) does the rest.
//!
//! Within a communication step `[t, t + h]` the pinion's and gear's motion is extrapolated
//! from the inputs at `t`: with the derivatives the importer set through
//! fmi2SetRealInputDerivatives where it set them, else the angles follow the speeds
//! (`φ(τ) = φ + ω·(τ − t)`) and the speeds are held. The drivetrain's own states (motor, PI
//! integral, load) are integrated by RK4 on internal steps no longer than `step_fraction` of
//! its shortest natural period. The outputs at `t + h` use the extrapolated inputs, and are
//! recomputed from the actual inputs when the importer sets new ones before reading them.

use fmi2_slave::{Model, ModelError, Store};
use gear_drivetrain::{Drive, Drivetrain, GearSide, Load, LoadTorque, Shaft, State, StepRamp};
use model_description::drivetrain as v;
use model_description::{VarRef, VariableTable};
use serde::{Deserialize, Serialize};

/// Everything fixed at initialization.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Setup {
    train: Drivetrain,
    /// Longest internal RK4 step, s (infinite when nothing in the drivetrain oscillates).
    max_internal_step: f64,
    min_substeps: u32,
    max_substeps: u32,
}

/// The Drivetrain model: its setup and the states `gear_drivetrain::State`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct DrivetrainModel {
    setup: Option<Setup>,
    state: State,
}

fn name(var: VarRef) -> &'static str {
    v::VARIABLES[var.index].name
}

fn invalid(var: VarRef, value: impl std::fmt::Display, unit: &str, allowed: &str) -> ModelError {
    let unit = if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    };
    ModelError::Invalid(format!("{} = {value}{unit}: {allowed}", name(var)))
}

fn finite(store: &Store, var: VarRef, unit: &str) -> Result<f64, ModelError> {
    let x = store.real(var);
    if x.is_finite() {
        Ok(x)
    } else {
        Err(invalid(var, x, unit, "must be a finite number"))
    }
}

fn positive(store: &Store, var: VarRef, unit: &str) -> Result<f64, ModelError> {
    let x = store.real(var);
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(invalid(var, x, unit, "must be a finite number > 0"))
    }
}

fn non_negative(store: &Store, var: VarRef, unit: &str) -> Result<f64, ModelError> {
    let x = store.real(var);
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(invalid(var, x, unit, "must be a finite number >= 0"))
    }
}

fn choice(store: &Store, var: VarRef, allowed: &str) -> Result<i32, ModelError> {
    let k = store.integer(var);
    if (0..=2).contains(&k) {
        Ok(k)
    } else {
        Err(invalid(var, k, "", allowed))
    }
}

fn ramp(
    store: &Store,
    start: VarRef,
    from: VarRef,
    end: VarRef,
    to: VarRef,
    unit: &str,
) -> Result<StepRamp, ModelError> {
    let r = StepRamp {
        start_s: finite(store, start, "s")?,
        from: finite(store, from, unit)?,
        end_s: finite(store, end, "s")?,
        to: finite(store, to, unit)?,
    };
    if r.end_s < r.start_s {
        return Err(invalid(
            end,
            r.end_s,
            "s",
            &format!("must not be before {} = {} s", name(start), r.start_s),
        ));
    }
    Ok(r)
}

fn count(store: &Store, var: VarRef) -> Result<u32, ModelError> {
    let n = store.integer(var);
    if n >= 1 {
        Ok(n as u32)
    } else {
        Err(invalid(var, n, "", "must be >= 1"))
    }
}

/// Reads and checks the parameters into a `gear_drivetrain::Drivetrain`.
pub fn drivetrain_from_store(store: &Store) -> Result<Drivetrain, ModelError> {
    let speed = ramp(
        store,
        v::SPEED_RAMP_START,
        v::SPEED_FROM,
        v::SPEED_RAMP_END,
        v::SPEED_TO,
        "rad/s",
    )?;
    let drive = match choice(
        store,
        v::DRIVE,
        "must be 0 (speed source), 1 (PI motor) or 2 (constant torque)",
    )? {
        v::DRIVE_SPEED_SOURCE => Drive::SpeedSource {
            speed,
            angle_offset_rad: 0.0,
        },
        v::DRIVE_PI_MOTOR => Drive::PiMotor {
            speed,
            inertia_kg_m2: positive(store, v::MOTOR_INERTIA, "kg.m2")?,
            kp_nm_s_per_rad: non_negative(store, v::KP, "N.m.s/rad")?,
            ki_nm_per_rad: non_negative(store, v::KI, "N.m/rad")?,
            torque_limit_nm: positive(store, v::TORQUE_LIMIT, "N.m")?,
        },
        _ => {
            return Ok(Drivetrain {
                drive: Drive::ConstantTorque {
                    pinion_torque_nm: finite(store, v::PINION_TORQUE, "N.m")?,
                    gear_torque_nm: finite(store, v::GEAR_TORQUE, "N.m")?,
                },
                input_shaft: None,
                output_shaft: None,
                load: None,
            })
        }
    };
    let input_shaft = Shaft {
        stiffness_nm_per_rad: positive(store, v::INPUT_SHAFT_STIFFNESS, "N.m/rad")?,
        damping_nm_s_per_rad: non_negative(store, v::INPUT_SHAFT_DAMPING, "N.m.s/rad")?,
    };
    // A stiffness of 0 means no output shaft: the load torque acts on the gear directly.
    let output_shaft = match non_negative(store, v::OUTPUT_SHAFT_STIFFNESS, "N.m/rad")? {
        0.0 => None,
        k => Some(Shaft {
            stiffness_nm_per_rad: k,
            damping_nm_s_per_rad: non_negative(store, v::OUTPUT_SHAFT_DAMPING, "N.m.s/rad")?,
        }),
    };
    let torque = match choice(
        store,
        v::LOAD_KIND,
        "must be 0 (constant), 1 (STEP ramp) or 2 (speed-proportional)",
    )? {
        v::LOAD_CONSTANT => LoadTorque::Constant {
            torque_nm: finite(store, v::LOAD_TORQUE_CONSTANT, "N.m")?,
        },
        v::LOAD_STEP => LoadTorque::Step {
            torque: ramp(
                store,
                v::LOAD_RAMP_START,
                v::LOAD_FROM,
                v::LOAD_RAMP_END,
                v::LOAD_TO,
                "N.m",
            )?,
        },
        _ => LoadTorque::SpeedProportional {
            coefficient_nm_s_per_rad: non_negative(store, v::LOAD_COEFFICIENT, "N.m.s/rad")?,
        },
    };
    let inertia_kg_m2 = match output_shaft {
        Some(_) => positive(store, v::LOAD_INERTIA, "kg.m2")?,
        None => match store.real(v::LOAD_INERTIA) {
            0.0 => 0.0,
            j => {
                return Err(invalid(
                    v::LOAD_INERTIA,
                    j,
                    "kg.m2",
                    "must be 0 with output_shaft_stiffness = 0 (no output shaft: the load torque acts on the gear; add the inertia to GearMesh's J2)",
                ))
            }
        },
    };
    let load = Load {
        inertia_kg_m2,
        torque,
    };
    let train = Drivetrain {
        drive,
        input_shaft: Some(input_shaft),
        output_shaft,
        load: Some(load),
    };
    // The checks above use the FMU's names; this one is the equations' own, as a backstop.
    train
        .validate()
        .map_err(|e| ModelError::Invalid(format!("drivetrain parameters: {e}")))?;
    Ok(train)
}

/// The fastest rate (rad/s) in the drivetrain's own dynamics with the pinion and gear given:
/// the motor and the load oscillating on their shafts, and the damping and PI rates.
fn fastest_rate(train: &Drivetrain) -> f64 {
    let mut rates = Vec::new();
    if let (
        Drive::PiMotor {
            inertia_kg_m2: jm,
            kp_nm_s_per_rad: kp,
            ..
        },
        Some(s),
    ) = (train.drive, train.input_shaft)
    {
        rates.push((s.stiffness_nm_per_rad / jm).sqrt());
        rates.push((s.damping_nm_s_per_rad + kp) / jm);
    }
    if let (Some(s), Some(l)) = (train.output_shaft, train.load) {
        rates.push((s.stiffness_nm_per_rad / l.inertia_kg_m2).sqrt());
        rates.push(s.damping_nm_s_per_rad / l.inertia_kg_m2);
        if let LoadTorque::SpeedProportional {
            coefficient_nm_s_per_rad,
        } = l.torque
        {
            rates.push(coefficient_nm_s_per_rad / l.inertia_kg_m2);
        }
    }
    rates.into_iter().fold(0.0, f64::max)
}

/// The inputs at time `t` and their extrapolation over the step from there.
#[derive(Debug, Clone, Copy)]
struct GearMotion {
    t: f64,
    at: GearSide,
    /// d/dt of φ1, ω1, φ2, ω2 (a φ without a set derivative follows its ω).
    rates: [Option<f64>; 4],
}

impl GearMotion {
    fn read(store: &Store, t: f64) -> Self {
        let at = GearSide {
            phi1: store.input(v::PHI1, t),
            w1: store.input(v::W1, t),
            phi2: store.input(v::PHI2, t),
            w2: store.input(v::W2, t),
        };
        let rates = [v::PHI1, v::W1, v::PHI2, v::W2].map(|var| store.input_derivative(var));
        Self { t, at, rates }
    }

    /// The pinion's and gear's angles and speeds at `tau`.
    fn at(&self, tau: f64) -> GearSide {
        let d = tau - self.t;
        let a1 = self.rates[1].unwrap_or(0.0);
        let a2 = self.rates[3].unwrap_or(0.0);
        let angle = |phi: f64, rate: Option<f64>, w: f64, a: f64| match rate {
            Some(r) => phi + r * d,
            None => phi + w * d + 0.5 * a * d * d,
        };
        GearSide {
            phi1: angle(self.at.phi1, self.rates[0], self.at.w1, a1),
            w1: self.at.w1 + a1 * d,
            phi2: angle(self.at.phi2, self.rates[2], self.at.w2, a2),
            w2: self.at.w2 + a2 * d,
        }
    }
}

impl DrivetrainModel {
    fn setup(&self) -> Result<&Setup, ModelError> {
        self.setup
            .as_ref()
            .ok_or_else(|| ModelError::StepFailed("the model is not initialized".into()))
    }

    /// Writes every output at `t` with the pinion and gear at `g`.
    fn write_outputs(&self, store: &mut Store, t: f64, g: &GearSide, substeps: u32) {
        let train = &self
            .setup
            .as_ref()
            .expect("written after initialization")
            .train;
        let s = &self.state;
        let (tau1, tau2) = train.torques(t, s, g);
        // (angle, speed, reference, torque) of the motor; without one, the pinion's.
        let motor = match train.drive {
            Drive::SpeedSource {
                speed,
                angle_offset_rad,
            } => (
                speed.integral(t) + angle_offset_rad,
                speed.value(t),
                speed.value(t),
                tau1,
            ),
            Drive::PiMotor {
                speed,
                kp_nm_s_per_rad,
                ki_nm_per_rad,
                torque_limit_nm,
                ..
            } => {
                let command = (kp_nm_s_per_rad * (speed.value(t) - s.motor_speed)
                    + ki_nm_per_rad * s.pi_integral)
                    .clamp(-torque_limit_nm, torque_limit_nm);
                (s.motor_angle, s.motor_speed, speed.value(t), command)
            }
            Drive::ConstantTorque {
                pinion_torque_nm, ..
            } => (g.phi1, g.w1, g.w1, pinion_torque_nm),
        };
        // (angle, speed, torque) of the load; without an output shaft, the gear's.
        let load = match (train.load, train.output_shaft) {
            (Some(l), Some(_)) => (s.load_angle, s.load_speed, l.torque.torque(t, s.load_speed)),
            (Some(l), None) => (g.phi2, g.w2, l.torque.torque(t, g.w2)),
            (None, _) => (g.phi2, g.w2, tau2),
        };
        store.set_real(v::TAU1, tau1);
        store.set_real(v::TAU2, tau2);
        store.set_real(v::MOTOR_ANGLE, motor.0);
        store.set_real(v::MOTOR_SPEED, motor.1);
        store.set_real(v::SPEED_REFERENCE, motor.2);
        store.set_real(v::MOTOR_TORQUE, motor.3);
        store.set_real(v::LOAD_ANGLE, load.0);
        store.set_real(v::LOAD_SPEED, load.1);
        store.set_real(v::LOAD_TORQUE, load.2);
        store.set_integer(v::SUBSTEPS, substeps.min(i32::MAX as u32) as i32);
    }
}

impl Model for DrivetrainModel {
    const TABLE: VariableTable = v::TABLE;

    fn new() -> Self {
        Self {
            setup: None,
            state: State::default(),
        }
    }

    fn initialize(&mut self, store: &mut Store, start_time: f64) -> Result<(), ModelError> {
        let mut train = drivetrain_from_store(store)?;
        let fraction = store.real(v::STEP_FRACTION);
        if !(fraction.is_finite() && (1e-4..=0.25).contains(&fraction)) {
            return Err(invalid(
                v::STEP_FRACTION,
                fraction,
                "",
                "must be in [1e-4, 0.25]",
            ));
        }
        let min_substeps = count(store, v::MIN_SUBSTEPS)?;
        let max_substeps = count(store, v::MAX_SUBSTEPS)?;
        if max_substeps < min_substeps {
            return Err(invalid(
                v::MAX_SUBSTEPS,
                max_substeps,
                "",
                &format!("must be >= min_substeps = {min_substeps}"),
            ));
        }
        let rate = fastest_rate(&train);
        let max_internal_step = if rate > 0.0 {
            fraction * std::f64::consts::TAU / rate
        } else {
            f64::INFINITY
        };

        let mut g = GearMotion::read(store, start_time).at;
        // A speed source's prescribed angle is the ramp's integral plus this offset, rad.
        let mut offset = 0.0;
        let state = if matches!(train.drive, Drive::ConstantTorque { .. }) {
            State::default()
        } else if store.boolean(v::STEADY_START) {
            let ratio = positive(store, v::GEAR_RATIO, "")?;
            let speed = match train.drive {
                Drive::SpeedSource { speed, .. } | Drive::PiMotor { speed, .. } => speed,
                Drive::ConstantTorque { .. } => unreachable!("handled above"),
            };
            let w = speed.value(start_time);
            let tau2 = train
                .load
                .expect("validated")
                .torque
                .torque(start_time, w / ratio);
            let tau1 = tau2 / ratio;
            let (mut s, _) = train.steady_start(w, ratio, tau1, tau2);
            // Twist each shaft by the torque it carries, against the angles the inputs have
            // now (steady_start twists them against angle 0, and only when both exist).
            if let Some(i) = train.input_shaft {
                s.motor_angle = g.phi1 + tau1 / i.stiffness_nm_per_rad;
            }
            if let Some(o) = train.output_shaft {
                s.load_angle = g.phi2 - tau2 / o.stiffness_nm_per_rad;
            }
            // The initial outputs are the steady torques whatever speeds the inputs have yet:
            // a master propagating initial values may not have set them when it first asks.
            g.w1 = w;
            g.w2 = w / ratio;
            offset = s.motor_angle - speed.integral(start_time);
            s
        } else {
            let s = State {
                motor_angle: finite(store, v::MOTOR_ANGLE_START, "rad")?,
                motor_speed: finite(store, v::MOTOR_SPEED_START, "rad/s")?,
                pi_integral: finite(store, v::PI_INTEGRAL_START, "rad")?,
                load_angle: finite(store, v::LOAD_ANGLE_START, "rad")?,
                load_speed: finite(store, v::LOAD_SPEED_START, "rad/s")?,
            };
            if let Drive::SpeedSource { speed, .. } = train.drive {
                offset = s.motor_angle - speed.integral(start_time);
                State {
                    motor_speed: speed.value(start_time),
                    ..s
                }
            } else {
                s
            }
        };
        if let Drive::SpeedSource {
            angle_offset_rad, ..
        } = &mut train.drive
        {
            *angle_offset_rad = offset;
        }
        self.state = state;
        self.setup = Some(Setup {
            train,
            max_internal_step,
            min_substeps,
            max_substeps,
        });
        self.write_outputs(store, start_time, &g, 0);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError> {
        let setup = self.setup()?.clone();
        let motion = GearMotion::read(store, t);
        let wanted = (h / setup.max_internal_step).ceil();
        let n = if wanted.is_finite() {
            (wanted as u64).max(u64::from(setup.min_substeps))
        } else {
            u64::MAX
        };
        if n > u64::from(setup.max_substeps) {
            return Err(ModelError::StepFailed(format!(
                "communication step h = {h} s needs {n} internal steps of at most {:.3e} s, more than max_substeps = {}: shorten the step or raise max_substeps",
                setup.max_internal_step, setup.max_substeps
            )));
        }
        let mut s = self.state;
        setup
            .train
            .advance(t, h, &mut s, |tau| motion.at(tau), n as usize);
        let values = [
            s.motor_angle,
            s.motor_speed,
            s.pi_integral,
            s.load_angle,
            s.load_speed,
        ];
        if !values.iter().all(|x| x.is_finite()) {
            return Err(ModelError::StepFailed(format!(
                "the drivetrain state became non-finite at t = {} s ({values:?}): the communication step may be too long for the coupling",
                t + h
            )));
        }
        self.state = s;
        let g = motion.at(t + h);
        self.write_outputs(store, t + h, &g, n as u32);
        Ok(())
    }

    fn update_outputs(&mut self, store: &mut Store, t: f64) -> Result<(), ModelError> {
        self.setup()?;
        let g = GearMotion::read(store, t).at;
        let substeps = store.integer(v::SUBSTEPS).max(0) as u32;
        self.write_outputs(store, t, &g, substeps);
        Ok(())
    }
}

fmi2_slave::export_fmi2!(crate::DrivetrainModel);
