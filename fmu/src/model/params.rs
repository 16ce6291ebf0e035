//! The model's parameters, read from the FMU's variables and checked for physical sense.

use fmi2_slave::Store;
use model_description::gearmesh as v;
use model_description::VarRef;
use serde::{Deserialize, Serialize};

use super::excitation::{Excitation, FourierSeries, Runout, MAX_HARMONICS};

/// A parameter outside what is physical or supported; the message names the variable, its
/// value and the allowed range.
#[derive(Debug, Clone, thiserror::Error)]
#[error("{name} = {value} {unit}: {allowed}")]
pub struct ParamError {
    pub name: String,
    pub value: String,
    pub unit: &'static str,
    pub allowed: String,
}

fn err(
    name: impl Into<String>,
    value: impl ToString,
    unit: &'static str,
    allowed: impl Into<String>,
) -> ParamError {
    ParamError {
        name: name.into(),
        value: value.to_string(),
        unit,
        allowed: allowed.into(),
    }
}

/// Everything the equations need, in SI units.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Params {
    /// kg·m²
    pub j1: f64,
    /// kg·m²
    pub j2: f64,
    /// m
    pub rb1: f64,
    /// m
    pub rb2: f64,
    pub excitation: Excitation,
    /// Half backlash b, m.
    pub backlash_half: f64,
    /// Mesh damping coefficient c, N·s/m.
    pub damping: f64,
    /// Whether c·ẋ acts inside the backlash gap (seed eq. 9) or only in contact.
    pub damping_in_backlash: bool,
    /// Equivalent mass along the line of action, m_e = J1·J2/(J1·rb2² + J2·rb1²), kg.
    pub equivalent_mass: f64,
    /// Smallest and largest k(ψ) over a mesh cycle, N/m.
    pub stiffness_range: (f64, f64),
    pub step_fraction_mesh: f64,
    pub step_fraction_natural: f64,
    pub max_substeps: u64,
}

fn positive(store: &Store, var: VarRef, unit: &'static str) -> Result<f64, ParamError> {
    let x = store.real(var);
    let def = &v::VARIABLES[var.index];
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(err(def.name, x, unit, "must be a finite number > 0"))
    }
}

fn non_negative(store: &Store, var: VarRef, unit: &'static str) -> Result<f64, ParamError> {
    let x = store.real(var);
    let def = &v::VARIABLES[var.index];
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(err(def.name, x, unit, "must be a finite number >= 0"))
    }
}

fn finite(store: &Store, var: VarRef, unit: &'static str) -> Result<f64, ParamError> {
    let x = store.real(var);
    if x.is_finite() {
        Ok(x)
    } else {
        Err(err(
            v::VARIABLES[var.index].name,
            x,
            unit,
            "must be a finite number",
        ))
    }
}

fn harmonics(store: &Store, count: VarRef) -> Result<usize, ParamError> {
    let n = store.integer(count);
    if (0..=MAX_HARMONICS as i32).contains(&n) {
        Ok(n as usize)
    } else {
        Err(err(
            v::VARIABLES[count.index].name,
            n,
            "",
            format!("must be in 0..={MAX_HARMONICS} (harmonics supported)"),
        ))
    }
}

/// The first `n` elements of a coefficient array; a non-zero element beyond `n` is refused
/// rather than silently ignored.
fn coefficients(
    store: &Store,
    array: VarRef,
    n: usize,
    count: VarRef,
    unit: &'static str,
) -> Result<Vec<f64>, ParamError> {
    let def = &v::VARIABLES[array.index];
    let mut out = Vec::with_capacity(n);
    for i in 0..array.count {
        let x = store.real_at(array, i);
        let name = def.element_name(i);
        if !x.is_finite() {
            return Err(err(name, x, unit, "must be a finite number"));
        }
        if (i as usize) < n {
            out.push(x);
        } else if x != 0.0 {
            let count_name = v::VARIABLES[count.index].name;
            return Err(err(name, x, unit, format!("is set but {count_name} = {n}: raise {count_name} to at least {} or set it to 0", i + 1)));
        }
    }
    Ok(out)
}

fn teeth(store: &Store, var: VarRef) -> Result<u32, ParamError> {
    let z = store.integer(var);
    if z >= 1 {
        Ok(z as u32)
    } else {
        Err(err(
            v::VARIABLES[var.index].name,
            z,
            "teeth",
            "must be >= 1",
        ))
    }
}

impl Params {
    /// Reads and checks every parameter.
    pub fn from_store(store: &Store) -> Result<Self, ParamError> {
        let j1 = positive(store, v::J1, "kg.m2")?;
        let j2 = positive(store, v::J2, "kg.m2")?;
        let rb1 = positive(store, v::RB1, "m")?;
        let rb2 = positive(store, v::RB2, "m")?;
        let z1 = teeth(store, v::Z1)?;
        let z2 = teeth(store, v::Z2)?;

        let nk = harmonics(store, v::K_HARMONICS)?;
        let stiffness = FourierSeries {
            mean: positive(store, v::K_MEAN, "N/m")?,
            cos: coefficients(store, v::K_COS, nk, v::K_HARMONICS, "N/m")?,
            sin: coefficients(store, v::K_SIN, nk, v::K_HARMONICS, "N/m")?,
        };
        let (k_min, k_max) = stiffness.extrema();
        if k_min <= 0.0 {
            return Err(err(
                "k_mean, k_cos, k_sin",
                format!("min k(psi) = {k_min:.6e}"),
                "N/m",
                "the mesh stiffness must stay > 0 over the whole mesh cycle: the harmonics' amplitudes exceed k_mean",
            ));
        }
        let ne = harmonics(store, v::TE_HARMONICS)?;
        let te = FourierSeries {
            mean: 0.0,
            cos: coefficients(store, v::TE_COS, ne, v::TE_HARMONICS, "m")?,
            sin: coefficients(store, v::TE_SIN, ne, v::TE_HARMONICS, "m")?,
        };
        let runout = [
            Runout {
                amplitude: non_negative(store, v::RUNOUT1_AMPLITUDE, "m")?,
                phase: finite(store, v::RUNOUT1_PHASE, "rad")?,
            },
            Runout {
                amplitude: non_negative(store, v::RUNOUT2_AMPLITUDE, "m")?,
                phase: finite(store, v::RUNOUT2_PHASE, "rad")?,
            },
        ];
        let pitch_def = &v::VARIABLES[v::PITCH_DEV.index];
        let mut pitch = Vec::new();
        for i in 0..v::PITCH_DEV.count {
            let x = store.real_at(v::PITCH_DEV, i);
            let name = pitch_def.element_name(i);
            if !x.is_finite() {
                return Err(err(name, x, "m", "must be a finite number"));
            }
            if i >= z1 && x != 0.0 {
                return Err(err(
                    name,
                    x,
                    "m",
                    format!("is set but the pinion has only z1 = {z1} teeth"),
                ));
            }
        }
        if (0..z1.min(v::PITCH_DEV.count)).any(|i| store.real_at(v::PITCH_DEV, i) != 0.0) {
            if z1 > v::PITCH_DEV.count {
                return Err(err(
                    "z1",
                    z1,
                    "teeth",
                    format!(
                        "pitch deviations are supported for at most {} teeth",
                        v::PITCH_DEV.count
                    ),
                ));
            }
            pitch = (0..z1).map(|i| store.real_at(v::PITCH_DEV, i)).collect();
        }

        let backlash_half = non_negative(store, v::BACKLASH_HALF, "m")?;
        let equivalent_mass = j1 * j2 / (j1 * rb2 * rb2 + j2 * rb1 * rb1);
        let damping = if store.boolean(v::USE_DAMPING_RATIO) {
            2.0 * non_negative(store, v::DAMPING_RATIO, "1")?
                * (stiffness.mean * equivalent_mass).sqrt()
        } else {
            non_negative(store, v::MESH_DAMPING, "N.s/m")?
        };
        let fraction = |var: VarRef| -> Result<f64, ParamError> {
            let x = store.real(var);
            if x.is_finite() && (1e-4..=0.25).contains(&x) {
                Ok(x)
            } else {
                Err(err(
                    v::VARIABLES[var.index].name,
                    x,
                    "1",
                    "must be in [1e-4, 0.25]",
                ))
            }
        };
        let max_substeps = store.integer(v::MAX_SUBSTEPS);
        if max_substeps < 1 {
            return Err(err("max_substeps", max_substeps, "", "must be >= 1"));
        }
        Ok(Self {
            j1,
            j2,
            rb1,
            rb2,
            excitation: Excitation {
                z1,
                z2,
                stiffness,
                te,
                runout,
                pitch,
            },
            backlash_half,
            damping,
            damping_in_backlash: store.boolean(v::DAMPING_IN_BACKLASH),
            equivalent_mass,
            stiffness_range: (k_min, k_max),
            step_fraction_mesh: fraction(v::STEP_FRACTION_MESH)?,
            step_fraction_natural: fraction(v::STEP_FRACTION_NATURAL)?,
            max_substeps: max_substeps as u64,
        })
    }

    /// Natural angular frequency of the mesh at its stiffest, rad/s.
    pub fn natural_rate_max(&self) -> f64 {
        (self.stiffness_range.1 / self.equivalent_mass).sqrt()
    }
}
