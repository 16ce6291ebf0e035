//! The mesh excitation as functions of the pinion angle: stiffness k(ψ) and static TE e(φ1),
//! with their derivatives computed analytically.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use crate::limits;

/// Most harmonics any series here holds.
const MAX_HARMONICS: usize = limits::MAX_HARMONICS as usize;

/// `cos nψ` and `sin nψ` for n = 0..=N, by the angle-addition recurrence (one sincos per call).
pub struct Harmonics {
    pub cos: [f64; MAX_HARMONICS + 1],
    pub sin: [f64; MAX_HARMONICS + 1],
}

impl Harmonics {
    #[inline]
    pub fn new(psi: f64, n: usize) -> Self {
        let mut h = Self {
            cos: [0.0; MAX_HARMONICS + 1],
            sin: [0.0; MAX_HARMONICS + 1],
        };
        h.cos[0] = 1.0;
        let (s1, c1) = psi.sin_cos();
        for k in 1..=n.min(MAX_HARMONICS) {
            h.cos[k] = h.cos[k - 1] * c1 - h.sin[k - 1] * s1;
            h.sin[k] = h.sin[k - 1] * c1 + h.cos[k - 1] * s1;
        }
        h
    }
}

/// `f(ψ) = mean + Σ_{n=1..N} (cos[n−1]·cos nψ + sin[n−1]·sin nψ)`.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct FourierSeries {
    pub mean: f64,
    pub cos: Vec<f64>,
    pub sin: Vec<f64>,
}

impl FourierSeries {
    #[inline]
    pub fn harmonics(&self) -> usize {
        self.cos.len()
    }

    /// The value at the phase whose harmonics are `h`.
    #[inline]
    pub fn value(&self, h: &Harmonics) -> f64 {
        let mut v = self.mean;
        for n in 1..=self.harmonics() {
            v += self.cos[n - 1] * h.cos[n] + self.sin[n - 1] * h.sin[n];
        }
        v
    }

    /// Value, first and second derivative with respect to ψ.
    #[inline]
    pub fn value_d1_d2(&self, h: &Harmonics) -> (f64, f64, f64) {
        let (mut v, mut d1, mut d2) = (self.mean, 0.0, 0.0);
        for n in 1..=self.harmonics() {
            let (a, b, nf) = (self.cos[n - 1], self.sin[n - 1], n as f64);
            let (c, s) = (h.cos[n], h.sin[n]);
            v += a * c + b * s;
            d1 += nf * (b * c - a * s);
            d2 -= nf * nf * (a * c + b * s);
        }
        (v, d1, d2)
    }

    /// Smallest and largest value over one cycle, sampled finely enough for N harmonics.
    pub fn extrema(&self) -> (f64, f64) {
        let samples = 64 * self.harmonics().max(1) + 64;
        (0..samples)
            .map(|i| {
                self.value(&Harmonics::new(
                    2.0 * PI * i as f64 / samples as f64,
                    self.harmonics(),
                ))
            })
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            })
    }
}

/// A once-per-revolution TE component `amplitude·cos(angle + phase)`.
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
pub struct Runout {
    /// m
    pub amplitude: f64,
    /// rad
    pub phase: f64,
}

/// The complete static TE, a function of the pinion angle φ1 only, so that run-ups and speed
/// changes keep every component locked to the gears' rotation.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Excitation {
    pub z1: u32,
    pub z2: u32,
    /// Stiffness k(ψ), N/m.
    pub stiffness: FourierSeries,
    /// Mesh-periodic TE e(ψ), m.
    pub te: FourierSeries,
    /// Pinion runout (at the pinion angle) and gear runout (at the gear's kinematic angle
    /// φ1·z1/z2).
    pub runout: [Runout; 2],
    /// Position deviation of each pinion tooth along the line of action, m (empty: none).
    pub pitch: Vec<f64>,
}

/// e and its derivatives with respect to φ1.
#[derive(Debug, Clone, Copy)]
pub struct TeValue {
    /// m
    pub e: f64,
    /// m/rad
    pub de: f64,
    /// m/rad²
    pub d2e: f64,
}

impl Excitation {
    #[inline]
    fn order(&self) -> usize {
        self.stiffness.harmonics().max(self.te.harmonics())
    }

    /// Stiffness k (N/m) and TE at pinion angle `phi1` (rad).
    #[inline]
    pub fn at(&self, phi1: f64) -> (f64, TeValue) {
        let z1 = f64::from(self.z1);
        let psi = z1 * phi1;
        let h = Harmonics::new(psi, self.order());
        let k = self.stiffness.value(&h);
        let (e, de, d2e) = self.te.value_d1_d2(&h);
        let mut te = TeValue {
            e,
            de: z1 * de,
            d2e: z1 * z1 * d2e,
        };
        let ratio = z1 / f64::from(self.z2);
        for (runout, r) in self.runout.iter().zip([1.0, ratio]) {
            if runout.amplitude != 0.0 {
                let (s, c) = (r * phi1 + runout.phase).sin_cos();
                te.e += runout.amplitude * c;
                te.de -= runout.amplitude * r * s;
                te.d2e -= runout.amplitude * r * r * c;
            }
        }
        if !self.pitch.is_empty() {
            // Across mesh cycle j the contact passes from tooth j to tooth j+1: a raised-
            // cosine blend keeps e and de/dφ1 continuous.
            let cycles = psi / (2.0 * PI);
            let j = cycles.floor();
            let s = cycles - j;
            let n = self.pitch.len() as i64;
            let this = self.pitch[(j as i64).rem_euclid(n) as usize];
            let next = self.pitch[(j as i64 + 1).rem_euclid(n) as usize];
            let delta = next - this;
            let (sp, cp) = (PI * s).sin_cos();
            te.e += this + delta * 0.5 * (1.0 - cp);
            te.de += z1 * delta * sp / 4.0;
            te.d2e += z1 * z1 * delta * cp / 8.0;
        }
        (k, te)
    }

    /// Time derivatives of e for a pinion turning at `w1` (rad/s) with acceleration `a1`
    /// (rad/s²): (de/dt in m/s, d²e/dt² in m/s²).
    #[inline]
    pub fn time_derivatives(te: &TeValue, w1: f64, a1: f64) -> (f64, f64) {
        (te.de * w1, te.d2e * w1 * w1 + te.de * a1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Excitation {
        Excitation {
            z1: 20,
            z2: 26,
            stiffness: FourierSeries {
                mean: 5e7,
                cos: vec![4e6, 1e6],
                sin: vec![2e6, -5e5],
            },
            te: FourierSeries {
                mean: 0.0,
                cos: vec![2e-6, 5e-7, 1e-7],
                sin: vec![-1e-6, 0.0, 3e-7],
            },
            runout: [
                Runout {
                    amplitude: 5e-6,
                    phase: 0.3,
                },
                Runout {
                    amplitude: 3e-6,
                    phase: -1.0,
                },
            ],
            pitch: (0..20).map(|i| 1e-6 * ((i * 7) % 5) as f64).collect(),
        }
    }

    #[test]
    fn harmonics_match_direct_evaluation() {
        let h = Harmonics::new(0.7, 32);
        for n in 0..=32 {
            assert!((h.cos[n] - (n as f64 * 0.7).cos()).abs() < 1e-12);
            assert!((h.sin[n] - (n as f64 * 0.7).sin()).abs() < 1e-12);
        }
    }

    #[test]
    fn te_derivatives_match_finite_differences() {
        let ex = sample();
        let d = 1e-6;
        for i in 0..200 {
            let phi = 0.0123 + i as f64 * 0.0317;
            // d²e jumps at the mesh-cycle boundaries of the pitch blend: skip points whose
            // differences would straddle one.
            let cycle = (20.0 * phi / (2.0 * std::f64::consts::PI)).fract();
            if !(0.01..=0.99).contains(&cycle) {
                continue;
            }
            let (_, c) = ex.at(phi);
            let (_, p) = ex.at(phi + d);
            let (_, m) = ex.at(phi - d);
            let de = (p.e - m.e) / (2.0 * d);
            // A wider step for the second difference, whose rounding error grows as 1/d².
            let d2 = 1e-4;
            let (_, p2) = ex.at(phi + d2);
            let (_, m2) = ex.at(phi - d2);
            let d2e = (p2.e - 2.0 * c.e + m2.e) / (d2 * d2);
            // Central differences carry ~d²·e‴ truncation and ~eps·e/d rounding error.
            assert!(
                (de - c.de).abs() < 1e-6 * c.de.abs().max(1e-5),
                "de at {phi}: {de} vs {}",
                c.de
            );
            assert!(
                (d2e - c.d2e).abs() < 1e-4 * c.d2e.abs().max(1e-4),
                "d2e at {phi}: {d2e} vs {}",
                c.d2e
            );
        }
    }

    #[test]
    fn stiffness_extrema_bound_the_samples() {
        let ex = sample();
        let (lo, hi) = ex.stiffness.extrema();
        assert!(lo < 5e7 && hi > 5e7);
        for i in 0..100 {
            let (k, _) = ex.at(i as f64 * 0.01);
            assert!(k >= lo - 1e3 && k <= hi + 1e3);
        }
    }
}
