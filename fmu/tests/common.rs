//! A small in-process driver of the GearMesh model through the generic FMI layer's safe API.
#![allow(dead_code)]

use fmi2_slave::ffi::Fmi2CallbackFunctions;
use fmi2_slave::{Instance, Model};
use gearmesh_fmu::GearMesh;

pub struct Sim {
    pub inst: Instance<GearMesh>,
    pub t: f64,
}

pub fn vr(name: &str) -> u32 {
    GearMesh::TABLE
        .vr_by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

pub fn no_callbacks() -> Fmi2CallbackFunctions {
    Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    }
}

impl Sim {
    /// An instance with the given Real, Integer and Boolean parameters, initialized at t = 0.
    pub fn new(reals: &[(&str, f64)], ints: &[(&str, i32)], bools: &[(&str, bool)]) -> Self {
        let mut inst =
            Instance::<GearMesh>::new("test", fmi2_slave::Logger::Fmi2(no_callbacks()), false);
        inst.setup_experiment(0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        for (n, v) in reals {
            inst.set_real(&[vr(n)], &[*v])
                .unwrap_or_else(|e| panic!("{n}: {e}"));
        }
        for (n, v) in ints {
            inst.set_integer(&[vr(n)], &[*v]).unwrap();
        }
        for (n, v) in bools {
            inst.set_boolean(&[vr(n)], &[*v]).unwrap();
        }
        inst.exit_initialization_mode().unwrap();
        Self { inst, t: 0.0 }
    }

    pub fn set(&mut self, name: &str, v: f64) {
        self.inst.set_real(&[vr(name)], &[v]).unwrap();
    }

    pub fn get(&mut self, name: &str) -> f64 {
        let mut out = [0.0];
        self.inst.get_real(&[vr(name)], &mut out).unwrap();
        out[0]
    }

    pub fn get_int(&mut self, name: &str) -> i32 {
        let mut out = [0];
        self.inst.get_integer(&[vr(name)], &mut out).unwrap();
        out[0]
    }

    pub fn step(&mut self, h: f64) {
        self.inst.do_step(self.t, h).unwrap();
        self.t += h;
    }
}

/// Aviation pair No.3-like defaults: rb1, rb2 from z 20/26, m 1.5 mm, 25°.
pub const RB1: f64 = 0.0135946;
pub const RB2: f64 = 0.0176730;
pub const J1: f64 = 2.5e-6;
pub const J2: f64 = 5.35e-6;

pub fn equivalent_mass() -> f64 {
    J1 * J2 / (J1 * RB2 * RB2 + J2 * RB1 * RB1)
}
