//! The co-simulation master: GearMesh.fmu (or any FMU with its variable names) stepped
//! against the drivetrain at a fixed communication step.
//!
//! Coupling scheme (sequential, FMU first): at t_n the drivetrain gives the shaft torques τ1,
//! τ2 and their rates from the motions at t_n; the FMU steps over [t_n, t_n + h] with the
//! torques ramped by those rates (fmi2SetRealInputDerivatives, when the FMU can interpolate
//! inputs); then the drivetrain integrates over the same interval with the pinion and gear
//! motions interpolated linearly between the FMU's outputs at t_n and t_n + h. The scheme is
//! stable while every shaft's coupling frequency ω_c satisfies ω_c·h ≤ [`MAX_COUPLING_PRODUCT`];
//! [`Cosim::new`] refuses a step that is too long.

use fmi2_import::{Fmu, Instance};
use gear_drivetrain::{Drivetrain, GearSide, State};

use crate::case::{Resolved, Start};
use crate::Error;

/// Largest ω_c·h accepted for an explicit shaft coupling.
pub const MAX_COUPLING_PRODUCT: f64 = 0.3;

/// Value references of the variables the master uses, looked up by name.
#[derive(Debug, Clone)]
struct Vars {
    tau: [u32; 2],
    reals: Vec<u32>,
    ints: Vec<u32>,
}

/// Outputs read each step, in this order.
const REAL_OUTPUTS: [&str; 14] = [
    "phi1",
    "w1",
    "phi2",
    "w2",
    "mesh_force",
    "mesh_force_max",
    "mesh_force_min",
    "mesh_force_mean",
    "dte",
    "dte_max",
    "dte_min",
    "time_separated",
    "time_back_contact",
    "mesh_stiffness",
];

/// One communication step's outputs.
#[derive(Debug, Clone, Copy, Default, serde::Serialize)]
pub struct Sample {
    /// s (end of the step)
    pub t: f64,
    pub phi1: f64,
    pub w1: f64,
    pub phi2: f64,
    pub w2: f64,
    /// N
    pub force: f64,
    pub force_max: f64,
    pub force_min: f64,
    pub force_mean: f64,
    /// m
    pub dte: f64,
    pub dte_max: f64,
    pub dte_min: f64,
    /// s within the step
    pub separated_s: f64,
    pub back_contact_s: f64,
    /// N/m
    pub stiffness: f64,
    /// 1 drive, 0 separated, −1 back
    pub contact_state: i32,
    /// Torques applied over the step, N·m (at its start).
    pub tau1: f64,
    pub tau2: f64,
}

/// A running co-simulation.
pub struct Cosim {
    inst: Instance,
    vars: Vars,
    interpolate: bool,
    pub drivetrain: Drivetrain,
    pub state: State,
    gear: GearSide,
    accel: (f64, f64),
    /// Current time, s.
    pub t: f64,
    /// Communication step, s.
    pub h: f64,
    buf: Vec<f64>,
}

fn find(fmu: &Fmu, name: &str) -> Result<u32, Error> {
    Ok(fmu.model_description().vr(name)?)
}

impl Cosim {
    /// Instantiates the FMU, sets the case's parameters, and initializes the pair and the
    /// drivetrain in the case's start condition.
    pub fn new(fmu: &Fmu, resolved: &Resolved, h: f64, instance_name: &str) -> Result<Self, Error> {
        let n = &resolved.nominal;
        for (name, rate) in resolved.drivetrain.shaft_rates(n.j1_kg_m2, n.j2_kg_m2) {
            if rate * h > MAX_COUPLING_PRODUCT {
                return Err(Error::Coupling(format!(
                    "simulation.communication_step_s = {h} s is too long for the {name} (coupling frequency {:.0} rad/s): the explicit coupling needs a step <= {:.3e} s",
                    rate,
                    MAX_COUPLING_PRODUCT / rate
                )));
            }
        }
        let vars = Vars {
            tau: [find(fmu, "tau1")?, find(fmu, "tau2")?],
            reals: REAL_OUTPUTS
                .iter()
                .map(|v| find(fmu, v))
                .collect::<Result<_, _>>()?,
            ints: vec![find(fmu, "contact_state")?],
        };
        let interpolate = fmu.model_description().co_simulation.can_interpolate_inputs;
        let mut inst = fmu.instantiate(instance_name, false)?;
        inst.setup_experiment(None, 0.0, None)?;
        inst.enter_initialization_mode()?;
        let p = &resolved.params;
        let (mut vr, mut val) = (Vec::new(), Vec::new());
        for (name, v) in &p.reals {
            vr.push(find(fmu, name)?);
            val.push(*v);
        }
        inst.set_real(&vr, &val)?;
        for (name, v) in &p.integers {
            inst.set_integer(&[find(fmu, name)?], &[*v])?;
        }
        for (name, v) in &p.booleans {
            inst.set_boolean(&[find(fmu, name)?], &[*v])?;
        }
        let ratio = f64::from(n.z2) / f64::from(n.z1);
        let mut drivetrain = resolved.drivetrain;
        let (state, w1, tau1, tau2) = match resolved.start {
            Start::AtSpeed => {
                let (mut s, _) = drivetrain.steady_start(
                    n.w1_rad_s,
                    ratio,
                    n.pinion_torque_nm,
                    n.gear_torque_nm,
                );
                let twist = s.motor_angle;
                drivetrain.set_motor_angle(0.0, &mut s, twist);
                (s, n.w1_rad_s, n.pinion_torque_nm, n.gear_torque_nm)
            }
            Start::Ramp => (State::default(), 0.0, 0.0, 0.0),
        };
        inst.set_real(
            &[find(fmu, "phi1_start")?, find(fmu, "w1_start")?],
            &[0.0, w1],
        )?;
        inst.set_boolean(&[find(fmu, "start_in_equilibrium")?], &[true])?;
        inst.set_real(&vars.tau, &[tau1, tau2])?;
        inst.exit_initialization_mode()?;
        let mut cosim = Self {
            inst,
            vars,
            interpolate,
            drivetrain,
            state,
            gear: GearSide::default(),
            accel: (0.0, 0.0),
            t: 0.0,
            h,
            buf: vec![0.0; REAL_OUTPUTS.len()],
        };
        cosim.gear = cosim.read()?.0;
        Ok(cosim)
    }

    fn read(&mut self) -> Result<(GearSide, Sample), Error> {
        self.inst.get_real(&self.vars.reals, &mut self.buf)?;
        let mut state = [0];
        self.inst.get_integer(&self.vars.ints, &mut state)?;
        let b = &self.buf;
        let g = GearSide {
            phi1: b[0],
            w1: b[1],
            phi2: b[2],
            w2: b[3],
        };
        let s = Sample {
            t: self.t,
            phi1: b[0],
            w1: b[1],
            phi2: b[2],
            w2: b[3],
            force: b[4],
            force_max: b[5],
            force_min: b[6],
            force_mean: b[7],
            dte: b[8],
            dte_max: b[9],
            dte_min: b[10],
            separated_s: b[11],
            back_contact_s: b[12],
            stiffness: b[13],
            contact_state: state[0],
            tau1: 0.0,
            tau2: 0.0,
        };
        Ok((g, s))
    }

    /// One communication step.
    pub fn step(&mut self) -> Result<Sample, Error> {
        let (t, h) = (self.t, self.h);
        let dt = self.drivetrain;
        let (tau1, tau2) = dt.torques(t, &self.state, &self.gear);
        self.inst.set_real(&self.vars.tau, &[tau1, tau2])?;
        if self.interpolate {
            let (r1, r2) = dt.torque_rates(t, &self.state, &self.gear, self.accel.0, self.accel.1);
            self.inst
                .set_real_input_derivatives(&self.vars.tau, &[1, 1], &[r1, r2])?;
        }
        self.inst.do_step(t, h, true)?;
        self.t = t + h;
        let (g1, mut sample) = self.read()?;
        let g0 = self.gear;
        let lerp = |a: f64, b: f64, tt: f64| a + (b - a) * (tt - t) / h;
        dt.advance(
            t,
            h,
            &mut self.state,
            |tt| GearSide {
                phi1: lerp(g0.phi1, g1.phi1, tt),
                w1: lerp(g0.w1, g1.w1, tt),
                phi2: lerp(g0.phi2, g1.phi2, tt),
                w2: lerp(g0.w2, g1.w2, tt),
            },
            1,
        );
        self.accel = ((g1.w1 - g0.w1) / h, (g1.w2 - g0.w2) / h);
        self.gear = g1;
        sample.tau1 = tau1;
        sample.tau2 = tau2;
        Ok(sample)
    }

    /// Changes the drive's target pinion speed to `w1` (rad/s) with a STEP ramp over
    /// `ramp_s` from now.
    pub fn retarget(&mut self, w1: f64, ramp_s: f64) {
        self.drivetrain.retarget(self.t, w1, ramp_s);
    }

    /// Terminates the FMU instance.
    pub fn finish(mut self) -> Result<(), Error> {
        self.inst.terminate()?;
        Ok(())
    }
}

/// The samples of a run from 0 to `stop` s.
pub fn simulate(
    fmu: &fmi2_import::Fmu,
    case: &crate::case::LoadedCase,
    stop: f64,
) -> Result<(Vec<Sample>, f64), Error> {
    let resolved = case.resolve()?;
    let h = case.case.simulation.communication_step_s;
    let mut cosim = Cosim::new(fmu, &resolved, h, "gearkv-run")?;
    let steps = (stop / h).round().max(1.0) as usize;
    let mut samples = Vec::with_capacity(steps);
    for _ in 0..steps {
        samples.push(cosim.step()?);
    }
    cosim.finish()?;
    Ok((samples, h))
}
