//! The impact-contact law of the seed's ADAMS model, per tooth pair: rigid gears whose flanks
//! touch through a Hertzian-type penalty force (the ADAMS IMPACT function, seed 000 §3 and
//! its table of contact parameters; seed 002 §4 writes the function out).
//!
//! For a pair at penetration δ > 0 (its overlap x − e_j − relief − b along the line of action)
//! closing at δ̇:
//!
//! `F = max(0, K·δ^e + c_max·STEP(δ, 0, 0, d, 1)·δ̇)`,
//! `STEP(δ, 0, 0, d, 1) = Δ²·(3 − 2Δ)`, `Δ = min(δ/d, 1)`,
//!
//! so the damping grows from 0 at first touch to c_max at the penetration depth d (ADAMS's
//! "penetration depth"), and the force never pulls (ADAMS clamps IMPACT at 0). The tooth does
//! not bend: the pair's whole compliance is this contact.

use serde::{Deserialize, Serialize};

use crate::limits;
use crate::parameters as p;
use crate::params::{err, non_negative, positive, ParamError};

/// The impact law as given (unchecked), SI.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ImpactInput {
    /// K, N/m^e (e the exponent): the force at 1 m of penetration.
    pub stiffness: f64,
    /// e, 1: in [`limits::IMPACT_EXPONENT_MIN`], [`limits::IMPACT_EXPONENT_MAX`].
    pub exponent: f64,
    /// c_max, N·s/m: the damping at and beyond the penetration depth, ≥ 0.
    pub damping_n_s_per_m: f64,
    /// d, m: the penetration over which the damping ramps up, > 0.
    pub depth_m: f64,
    /// The largest penetration of a pair the internal step is sized for, m, > 0: the stiffness
    /// and damping the step limit takes are those at this penetration, and a step that ends
    /// with a deeper pair is refused.
    pub penetration_max_m: f64,
}

/// The impact law, checked.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Impact {
    /// K, N/m^e.
    pub stiffness: f64,
    /// e, 1.
    pub exponent: f64,
    /// c_max, N·s/m.
    pub damping_n_s_per_m: f64,
    /// d, m.
    pub depth_m: f64,
    /// The penetration the step is sized for, m.
    pub penetration_max_m: f64,
}

impl Impact {
    pub fn new(raw: &ImpactInput) -> Result<Self, ParamError> {
        let e = raw.exponent;
        if !(e.is_finite()
            && (limits::IMPACT_EXPONENT_MIN..=limits::IMPACT_EXPONENT_MAX).contains(&e))
        {
            return Err(err(
                p::IMPACT_EXPONENT.name,
                e,
                "1",
                format!(
                    "must be in [{}, {}] (below 1 the contact stiffness at first touch is infinite)",
                    limits::IMPACT_EXPONENT_MIN,
                    limits::IMPACT_EXPONENT_MAX
                ),
            ));
        }
        Ok(Self {
            stiffness: positive(p::IMPACT_STIFFNESS.name, raw.stiffness, "N/m^e")?,
            exponent: e,
            damping_n_s_per_m: non_negative(
                p::IMPACT_DAMPING.name,
                raw.damping_n_s_per_m,
                "N.s/m",
            )?,
            depth_m: positive(p::IMPACT_DEPTH.name, raw.depth_m, "m")?,
            penetration_max_m: positive(
                p::IMPACT_PENETRATION_MAX.name,
                raw.penetration_max_m,
                "m",
            )?,
        })
    }

    /// c_max·STEP(δ, 0, 0, d, 1), N·s/m (0 for δ ≤ 0).
    #[inline]
    pub fn damping(&self, penetration_m: f64) -> f64 {
        if penetration_m <= 0.0 {
            return 0.0;
        }
        let r = (penetration_m / self.depth_m).min(1.0);
        self.damping_n_s_per_m * r * r * (3.0 - 2.0 * r)
    }

    /// The pair's force at penetration δ (m) closing at δ̇ (m/s), N (module doc).
    #[inline]
    pub fn force(&self, penetration_m: f64, rate_m_s: f64) -> f64 {
        if penetration_m <= 0.0 {
            return 0.0;
        }
        (self.stiffness * penetration_m.powf(self.exponent)
            + self.damping(penetration_m) * rate_m_s)
            .max(0.0)
    }

    /// dF/dδ of the elastic part, e·K·δ^(e−1), N/m (0 for δ ≤ 0).
    #[inline]
    pub fn tangent(&self, penetration_m: f64) -> f64 {
        if penetration_m <= 0.0 {
            return 0.0;
        }
        self.exponent * self.stiffness * penetration_m.powf(self.exponent - 1.0)
    }

    /// The penetration at which the elastic part carries `force_n` (N), (F/K)^(1/e), m.
    pub fn penetration(&self, force_n: f64) -> f64 {
        (force_n.max(0.0) / self.stiffness).powf(1.0 / self.exponent)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn law() -> Impact {
        Impact::new(&ImpactInput {
            stiffness: 1.4e10,
            exponent: 1.5,
            damping_n_s_per_m: 5.0e4,
            depth_m: 1e-4,
            penetration_max_m: 5e-5,
        })
        .unwrap()
    }

    #[test]
    fn the_force_is_hertzian_with_the_step_damping_and_never_pulls() {
        let l = law();
        let d = l.penetration(662.0);
        assert!((l.stiffness * d.powf(1.5) - 662.0).abs() < 1e-9 * 662.0);
        assert!((l.force(d, 0.0) - 662.0).abs() < 1e-9 * 662.0);
        // STEP: 0 at first touch, half at half depth, c_max at and beyond the depth.
        assert_eq!(l.damping(0.0), 0.0);
        assert!((l.damping(0.5e-4) - 2.5e4).abs() < 1e-9);
        assert_eq!(l.damping(2e-4), 5.0e4);
        // Separating fast, the damping would pull: the force is held at 0.
        assert_eq!(l.force(1e-6, -100.0), 0.0);
        assert_eq!(l.force(-1e-6, 1.0), 0.0);
        // The tangent is the derivative of the elastic part.
        let h = 1e-9;
        let numeric = (l.force(d + h, 0.0) - l.force(d - h, 0.0)) / (2.0 * h);
        assert!((numeric - l.tangent(d)).abs() < 1e-5 * l.tangent(d));
    }

    #[test]
    fn bad_parameters_name_the_variable_and_the_range() {
        let mut raw = ImpactInput {
            stiffness: 1e10,
            exponent: 0.5,
            damping_n_s_per_m: 0.0,
            depth_m: 1e-4,
            penetration_max_m: 1e-4,
        };
        let m = Impact::new(&raw).unwrap_err().to_string();
        assert!(m.starts_with("impact_exponent = 0.5"), "{m}");
        raw.exponent = 1.5;
        raw.depth_m = 0.0;
        let m = Impact::new(&raw).unwrap_err().to_string();
        assert!(m.starts_with("impact_depth = 0 m"), "{m}");
    }
}
