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

    /// Drops trailing harmonics whose coefficients are both exactly 0 (they add nothing, and
    /// a table's start of 32 zero harmonics should cost nothing).
    pub fn trim(&mut self) {
        while self.cos.last() == Some(&0.0) && self.sin.last() == Some(&0.0) {
            self.cos.pop();
            self.sin.pop();
        }
    }

    /// The value at the phase whose harmonics are `h`.
    #[inline]
    pub fn value(&self, h: &Harmonics) -> f64 {
        self.derivatives::<1>(h)[0]
    }

    /// The value and the first `D − 1` derivatives with respect to ψ (unit of the series per
    /// rad^m) at the phase whose harmonics are `h`: dᵐ/dψᵐ (a·cos nψ + b·sin nψ) =
    /// nᵐ·(a·cos(nψ + m·π/2) + b·sin(nψ + m·π/2)).
    #[inline]
    pub fn derivatives<const D: usize>(&self, h: &Harmonics) -> [f64; D] {
        let mut out = [0.0; D];
        out[0] = self.mean;
        for n in 1..=self.harmonics() {
            let (a, b, nf) = (self.cos[n - 1], self.sin[n - 1], n as f64);
            let (mut c, mut s, mut scale) = (h.cos[n], h.sin[n], 1.0);
            for d in out.iter_mut() {
                *d += scale * (a * c + b * s);
                (c, s) = (-s, c);
                scale *= nf;
            }
        }
        out
    }

    /// Amplitude √(a² + b²) of harmonic n (from 1), unit of the series.
    #[inline]
    pub fn amplitude(&self, n: usize) -> f64 {
        self.cos[n - 1].hypot(self.sin[n - 1])
    }

    /// The highest harmonic whose amplitude is at least `min` (0: none).
    pub fn highest_above(&self, min: f64) -> usize {
        (1..=self.harmonics())
            .rev()
            .find(|&n| self.amplitude(n) >= min && self.amplitude(n) > 0.0)
            .unwrap_or(0)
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

impl Runout {
    /// TE (m) and its derivative with respect to φ1 (m/rad) of a runout turning `r` times per
    /// pinion revolution, from `(cos, sin)` of its angle `r·φ1 + phase`.
    #[inline]
    fn te(&self, r: f64, (cos, sin): (f64, f64)) -> (f64, f64) {
        (self.amplitude * cos, -self.amplitude * r * sin)
    }
}

/// The pitch deviation's TE (m) and its derivative with respect to φ1 (m/rad) a fraction `s` into
/// the mesh cycle that passes the contact from a tooth at deviation `this` to one at `next` (m),
/// from `(cos πs, sin πs)`: across the cycle a raised-cosine blend keeps e and de/dφ1
/// continuous.
#[inline]
fn pitch_blend(this: f64, next: f64, z1: f64, (cos, sin): (f64, f64)) -> (f64, f64) {
    let delta = next - this;
    (this + delta * 0.5 * (1.0 - cos), z1 * delta * sin / 4.0)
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
    /// Position deviation of each gear tooth along the line of action, m (empty: none):
    /// counted as a pinion tooth's, so that a pair's deviation is the sum of its two teeth's.
    #[serde(default)]
    pub gear_pitch: Vec<f64>,
}

/// e and its derivative with respect to φ1.
#[derive(Debug, Clone, Copy)]
pub struct TeValue {
    /// m
    pub e: f64,
    /// m/rad
    pub de: f64,
}

impl Excitation {
    #[inline]
    fn order(&self) -> usize {
        self.stiffness.harmonics().max(self.te.harmonics())
    }

    /// The highest harmonic of k(ψ) or e(ψ) the internal step must resolve: the highest whose
    /// amplitude is at least [`limits::RESOLVED_HARMONIC_MIN`] of its series' scale (k_mean for
    /// the stiffness, the largest harmonic for the TE).
    pub fn highest_resolved_harmonic(&self) -> usize {
        let min = limits::RESOLVED_HARMONIC_MIN;
        let te_scale = (1..=self.te.harmonics())
            .map(|n| self.te.amplitude(n))
            .fold(0.0, f64::max);
        self.stiffness
            .highest_above(min * self.stiffness.mean.abs())
            .max(self.te.highest_above(min * te_scale))
    }

    /// Turns of gear i's runout per pinion revolution: 1 and z1/z2.
    #[inline]
    pub fn runout_rates(&self) -> [f64; 2] {
        [1.0, f64::from(self.z1) / f64::from(self.z2)]
    }

    /// Stiffness k (N/m) and TE at pinion angle `phi1` (rad), from the series themselves: the
    /// reference implementation, which [`crate::TabulatedExcitation`] tabulates.
    #[inline]
    pub fn at(&self, phi1: f64) -> (f64, TeValue) {
        let (k, mut te) = self.mesh_periodic(phi1);
        for part in [self.pinion_periodic(phi1), self.gear_periodic(phi1)] {
            te.e += part.e;
            te.de += part.de;
        }
        (k, te)
    }

    /// k (N/m) and the TE series, periodic over a mesh cycle, at pinion angle `phi1` (rad).
    #[inline]
    pub fn mesh_periodic(&self, phi1: f64) -> (f64, TeValue) {
        let z1 = f64::from(self.z1);
        let h = Harmonics::new(z1 * phi1, self.order());
        let [e, de] = self.te.derivatives::<2>(&h);
        (self.stiffness.value(&h), TeValue { e, de: z1 * de })
    }

    /// The TE periodic over a pinion revolution, the pinion runout and the pitch deviations,
    /// at pinion angle `phi1` (rad).
    #[inline]
    pub fn pinion_periodic(&self, phi1: f64) -> TeValue {
        let mut te = self.runout_te(0, phi1);
        self.add_pitch(&self.pitch, phi1, &mut te);
        te
    }

    /// The TE periodic over a gear revolution, the gear runout and the gear's pitch
    /// deviations, at pinion angle `phi1` (rad).
    #[inline]
    pub fn gear_periodic(&self, phi1: f64) -> TeValue {
        let mut te = self.runout_te(1, phi1);
        self.add_pitch(&self.gear_pitch, phi1, &mut te);
        te
    }

    /// Adds one gear's pitch deviations `pitch` (one per tooth, or none) at pinion angle
    /// `phi1` (rad): across mesh cycle j the contact passes from that gear's tooth j to tooth
    /// j+1 (modulo its teeth), for either gear.
    #[inline]
    fn add_pitch(&self, pitch: &[f64], phi1: f64, te: &mut TeValue) {
        if pitch.is_empty() {
            return;
        }
        let z1 = f64::from(self.z1);
        let cycles = z1 * phi1 / (2.0 * PI);
        let j = cycles.floor();
        let n = pitch.len() as i64;
        let this = pitch[(j as i64).rem_euclid(n) as usize];
        let next = pitch[(j as i64 + 1).rem_euclid(n) as usize];
        let (sp, cp) = (PI * (cycles - j)).sin_cos();
        let (e, de) = pitch_blend(this, next, z1, (cp, sp));
        te.e += e;
        te.de += de;
    }

    /// Runout `i`'s TE at pinion angle `phi1` (rad).
    #[inline]
    fn runout_te(&self, i: usize, phi1: f64) -> TeValue {
        let (runout, r) = (self.runout[i], self.runout_rates()[i]);
        if runout.amplitude == 0.0 {
            return TeValue { e: 0.0, de: 0.0 };
        }
        let (s, c) = (r * phi1 + runout.phase).sin_cos();
        let (e, de) = runout.te(r, (c, s));
        TeValue { e, de }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// z 20/26, a few harmonics, both runouts and a pitch pattern.
    pub(crate) fn sample() -> Excitation {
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
            gear_pitch: (0..26).map(|i| 4e-7 * ((i * 3) % 4) as f64).collect(),
        }
    }

    /// A gear tooth's deviation meets the contact once per gear revolution: in mesh cycles
    /// j ≡ tooth (mod z2), whatever the pinion tooth.
    #[test]
    fn a_gear_tooth_deviation_recurs_per_gear_revolution() {
        let mut gear_pitch = vec![0.0; 26];
        gear_pitch[3] = 1e-6;
        let ex = Excitation {
            z1: 20,
            z2: 26,
            gear_pitch,
            ..Excitation::default()
        };
        let at_cycle = |j: f64| ex.gear_periodic(2.0 * PI * j / 20.0).e;
        for (j, e) in [
            (3.0, 1e-6),
            (29.0, 1e-6),
            (55.0, 1e-6),
            (4.0, 0.0),
            (23.0, 0.0),
        ] {
            assert!(
                (at_cycle(j) - e).abs() < 1e-15,
                "cycle {j}: {}",
                at_cycle(j)
            );
        }
        // Halfway into the cycle leaving tooth 3 the blend is halfway down.
        assert!((at_cycle(3.5) - 0.5e-6).abs() < 1e-15);
        assert_eq!(ex.pinion_periodic(2.0 * PI * 3.0 / 20.0).e, 0.0);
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
    fn te_derivative_matches_finite_differences() {
        let ex = sample();
        let d = 1e-6;
        for i in 0..200 {
            let phi = 0.0123 + i as f64 * 0.0317;
            let (_, c) = ex.at(phi);
            let (_, p) = ex.at(phi + d);
            let (_, m) = ex.at(phi - d);
            let de = (p.e - m.e) / (2.0 * d);
            // Central differences carry ~d²·e‴ truncation and ~eps·e/d rounding error.
            assert!(
                (de - c.de).abs() < 1e-6 * c.de.abs().max(1e-5),
                "de at {phi}: {de} vs {}",
                c.de
            );
        }
    }

    #[test]
    fn series_derivatives_match_finite_differences() {
        let te = sample().te;
        let d = 1e-5;
        let at = |psi: f64| te.derivatives::<4>(&Harmonics::new(psi, te.harmonics()));
        for i in 0..50 {
            let psi = 0.05 + i as f64 * 0.13;
            let (c, p, m) = (at(psi), at(psi + d), at(psi - d));
            for order in 1..4 {
                let fd = (p[order - 1] - m[order - 1]) / (2.0 * d);
                // The m-th derivative's scale: Σ nᵐ·|coefficient|.
                let scale = 3f64.powi(order as i32) * 3e-6;
                assert!(
                    (fd - c[order]).abs() < 1e-8 * scale,
                    "order {order} at {psi}: {fd} vs {}",
                    c[order]
                );
            }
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
