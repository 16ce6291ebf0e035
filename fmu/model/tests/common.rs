//! A small driver of the gear pair with constant torques, named like GearMesh.fmu's variables.
#![allow(dead_code)]

use gearmesh_model::{Boundary, GearPair, Outputs, Params, ParamsInput, Start};

pub struct Sim {
    pub pair: GearPair,
    pub t: f64,
    tau: (f64, f64),
    out: Outputs,
}

/// Sets the parameter or start value of FMU variable `name` (`k_cos[3]`: element 3 from 1).
fn set_param(p: &mut ParamsInput, s: &mut Start, name: &str, x: f64) {
    if let Some((array, index)) = name.strip_suffix(']').and_then(|n| n.split_once('[')) {
        let i: usize = index.parse::<usize>().expect("an index") - 1;
        let a = match array {
            "k_cos" => &mut p.k_cos_n_per_m,
            "k_sin" => &mut p.k_sin_n_per_m,
            "te_cos" => &mut p.te_cos_m,
            "te_sin" => &mut p.te_sin_m,
            "pitch_dev" => &mut p.pitch_dev_m,
            _ => panic!("no array {array}"),
        };
        a[i] = x;
        return;
    }
    let field = match name {
        "J1" => &mut p.j1_kg_m2,
        "J2" => &mut p.j2_kg_m2,
        "rb1" => &mut p.rb1_m,
        "rb2" => &mut p.rb2_m,
        "k_mean" => &mut p.k_mean_n_per_m,
        "runout1_amplitude" => &mut p.runout1_amplitude_m,
        "runout1_phase" => &mut p.runout1_phase_rad,
        "runout2_amplitude" => &mut p.runout2_amplitude_m,
        "runout2_phase" => &mut p.runout2_phase_rad,
        "backlash_half" => &mut p.backlash_half_m,
        "damping_ratio" => &mut p.damping_ratio,
        "mesh_damping" => &mut p.mesh_damping_n_s_per_m,
        "step_fraction_mesh" => &mut p.step_fraction_mesh,
        "step_fraction_natural" => &mut p.step_fraction_natural,
        "phi1_start" => &mut s.phi1_rad,
        "w1_start" => &mut s.w1_rad_s,
        "phi2_start" => &mut s.phi2_rad,
        "w2_start" => &mut s.w2_rad_s,
        _ => panic!("no real parameter {name}"),
    };
    *field = x;
}

impl Sim {
    /// A pair with the given Real, Integer and Boolean parameters (the rest at GearMesh.fmu's
    /// start values), started at t = 0 with no torque.
    pub fn new(reals: &[(&str, f64)], ints: &[(&str, i32)], bools: &[(&str, bool)]) -> Self {
        let mut p = ParamsInput::default();
        let mut s = Start::default();
        for (n, x) in reals {
            set_param(&mut p, &mut s, n, *x);
        }
        for (n, x) in ints {
            *match *n {
                "z1" => &mut p.z1,
                "z2" => &mut p.z2,
                "k_harmonics" => &mut p.k_harmonics,
                "te_harmonics" => &mut p.te_harmonics,
                "max_substeps" => &mut p.max_substeps,
                _ => panic!("no integer parameter {n}"),
            } = *x;
        }
        for (n, x) in bools {
            *match *n {
                "use_damping_ratio" => &mut p.use_damping_ratio,
                "damping_in_backlash" => &mut p.damping_in_backlash,
                "start_in_equilibrium" => &mut s.in_equilibrium,
                _ => panic!("no boolean parameter {n}"),
            } = *x;
        }
        let params = Params::new(&p).unwrap_or_else(|e| panic!("{e}"));
        let pair = GearPair::start(params, &s, &Boundary::default()).unwrap();
        let out = pair.outputs(&pair.stats_now(0.0), 0.0, &Boundary::default());
        Self {
            pair,
            t: 0.0,
            tau: (0.0, 0.0),
            out,
        }
    }

    /// Sets the input torque `tau1` or `tau2`, N·m.
    pub fn set(&mut self, name: &str, x: f64) {
        match name {
            "tau1" => self.tau.0 = x,
            "tau2" => self.tau.1 = x,
            _ => panic!("no input {name}"),
        }
    }

    pub fn get(&mut self, name: &str) -> f64 {
        let o = &self.out;
        match name {
            "phi1" => o.phi1,
            "w1" => o.w1,
            "phi2" => o.phi2,
            "w2" => o.w2,
            "mesh_force" => o.mesh_force,
            "dte" => o.dte,
            "dte_rate" => o.dte_rate,
            "mesh_stiffness" => o.mesh_stiffness,
            "te" => o.te,
            "mesh_phase" => o.mesh_phase,
            "mesh_force_max" => o.stats.force_max,
            "mesh_force_min" => o.stats.force_min,
            "mesh_force_mean" => o.mesh_force_mean,
            "time_separated" => o.stats.time_separated,
            "time_back_contact" => o.stats.time_back,
            _ => panic!("no real output {name}"),
        }
    }

    pub fn get_int(&mut self, name: &str) -> i32 {
        let o = &self.out;
        match name {
            "contact_state" => o.region.code(),
            "contact_losses" => o.stats.contact_losses as i32,
            "back_impacts" => o.stats.back_impacts as i32,
            "substeps" => o.stats.substeps as i32,
            _ => panic!("no integer output {name}"),
        }
    }

    pub fn step(&mut self, h: f64) {
        let tau = self.tau;
        let stats = self.pair.step(&|_t: f64| tau, self.t, h).unwrap();
        self.out = self
            .pair
            .outputs(&stats, h, &Boundary::torques(tau.0, tau.1));
        self.t += h;
    }
}

/// GearMesh.fmu's start values of the pair: rb1, rb2 from z 20/26, m 1.5 mm, 25°.
pub const RB1: f64 = 0.0135946;
pub const RB2: f64 = 0.0176730;
pub const J1: f64 = 2.5e-6;
pub const J2: f64 = 5.35e-6;

pub fn equivalent_mass() -> f64 {
    J1 * J2 / (J1 * RB2 * RB2 + J2 * RB1 * RB1)
}
