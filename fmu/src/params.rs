//! The FMU's variables read into the model's plain inputs (checked by `Params::new`).

use fmi2_slave::Store;
use gearmesh_model::parameters::{Parameter, ParameterSource};
use gearmesh_model::{Boundary, ParamsInput, Start, SupportMotion};
use model_description::gearmesh as v;
use model_description::VarRef;

/// The FMU's variables as the model's [`ParameterSource`]: each declared parameter is read
/// from the variable of its name, so the mapping to the model's fields is the model's own
/// ([`ParamsInput::read`]) and the binding adds none.
struct Variables<'a>(&'a Store);

impl Variables<'_> {
    fn var(p: &Parameter) -> VarRef {
        v::TABLE
            .var(p.name)
            .unwrap_or_else(|| panic!("parameter {} is not a variable of GearMesh.fmu", p.name))
    }
}

impl ParameterSource for Variables<'_> {
    fn real(&self, p: &Parameter) -> f64 {
        self.0.real(Self::var(p))
    }
    fn integer(&self, p: &Parameter) -> i32 {
        self.0.integer(Self::var(p))
    }
    fn boolean(&self, p: &Parameter) -> bool {
        self.0.boolean(Self::var(p))
    }
    fn reals(&self, p: &Parameter) -> Vec<f64> {
        let var = Self::var(p);
        (0..var.count).map(|i| self.0.real_at(var, i)).collect()
    }
}

/// Every parameter as the importer set it.
pub fn params_input(store: &Store) -> ParamsInput {
    ParamsInput::read(&Variables(store))
}

/// The inputs at the start of a step at `t` (s) and their extrapolation over it: with the
/// derivatives the importer set where it set them, else a far-end angle follows its speed and
/// a speed is held.
#[derive(Debug, Clone, Copy)]
pub struct BoundaryInputs<'a> {
    store: &'a Store,
    t: f64,
    /// [φ1_drive, ω1_drive, φ2_load, ω2_load] at `t`, and their rates where set.
    at: [f64; 4],
    rates: [Option<f64>; 4],
    /// Whether the bearings' supports are read (only with lateral degrees of freedom).
    lateral: bool,
}

const FAR: [VarRef; 4] = [v::PHI1_DRIVE, v::W1_DRIVE, v::PHI2_LOAD, v::W2_LOAD];

/// The bearings' support displacements, [gear][x, y].
const SUPPORTS: [[VarRef; 2]; 2] = [
    [v::X1_SUPPORT, v::Y1_SUPPORT],
    [v::X2_SUPPORT, v::Y2_SUPPORT],
];

impl<'a> BoundaryInputs<'a> {
    pub fn read(store: &'a Store, t: f64) -> Self {
        Self {
            store,
            t,
            at: FAR.map(|var| store.input(var, t)),
            rates: FAR.map(|var| store.input_derivative(var)),
            lateral: store.boolean(v::LATERAL),
        }
    }
}

impl BoundaryInputs<'_> {
    /// `f` of each support input, [gear][x, y] (0 with rigid bearings, not read then).
    fn support(&self, f: impl Fn(VarRef) -> f64) -> [[f64; 2]; 2] {
        if self.lateral {
            SUPPORTS.map(|g| g.map(&f))
        } else {
            [[0.0; 2]; 2]
        }
    }
}

impl gearmesh_model::Inputs for BoundaryInputs<'_> {
    fn boundary(&self, t: f64) -> Boundary {
        let d = t - self.t;
        let far = |i: usize| {
            let (phi, w) = (self.at[i], self.at[i + 1]);
            let a = self.rates[i + 1].unwrap_or(0.0);
            let phi_t = match self.rates[i] {
                Some(r) => phi + r * d,
                None => phi + w * d + 0.5 * a * d * d,
            };
            (phi_t, w + a * d)
        };
        let (phi1_drive_rad, w1_drive_rad_s) = far(0);
        let (phi2_load_rad, w2_load_rad_s) = far(2);
        Boundary {
            tau1_nm: self.store.input(v::TAU1, t),
            tau2_nm: self.store.input(v::TAU2, t),
            phi1_drive_rad,
            w1_drive_rad_s,
            phi2_load_rad,
            w2_load_rad_s,
        }
    }

    /// A support moves with the rate the importer set (held without one).
    fn supports(&self, t: f64) -> SupportMotion {
        SupportMotion {
            support_m: self.support(|var| self.store.input(var, t)),
            support_rate_m_s: self.support(|var| self.store.input_derivative(var).unwrap_or(0.0)),
        }
    }
}

/// The start conditions.
pub fn start(store: &Store) -> Start {
    Start::read(&Variables(store))
}
