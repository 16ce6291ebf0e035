//! The STEP function of the ADAMS seeds: a cubic blend from `from` to `to` between
//! `start_s` and `end_s`, with zero slope at both ends.

use serde::{Deserialize, Serialize};

/// `STEP(t, start_s, from, end_s, to)`; constant outside [start_s, end_s]. Units are those of
/// the quantity it describes (rad/s for a speed, N·m for a torque).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StepRamp {
    #[serde(default)]
    pub start_s: f64,
    #[serde(default)]
    pub from: f64,
    #[serde(default)]
    pub end_s: f64,
    pub to: f64,
}

impl StepRamp {
    /// A constant value.
    pub fn constant(value: f64) -> Self {
        Self {
            start_s: 0.0,
            from: value,
            end_s: 0.0,
            to: value,
        }
    }

    pub(crate) fn validate(&self, name: &str) -> Result<(), crate::Error> {
        for (key, v) in [
            ("start_s", self.start_s),
            ("from", self.from),
            ("end_s", self.end_s),
            ("to", self.to),
        ] {
            crate::check(&format!("{name}.{key}"), v, true, "must be finite")?;
        }
        crate::check(
            &format!("{name}.end_s"),
            self.end_s,
            self.end_s >= self.start_s,
            "must not be before start_s",
        )
    }

    fn fraction(&self, t: f64) -> Option<f64> {
        (self.end_s > self.start_s && t > self.start_s && t < self.end_s)
            .then(|| (t - self.start_s) / (self.end_s - self.start_s))
    }

    /// The value at `t` (s).
    pub fn value(&self, t: f64) -> f64 {
        match self.fraction(t) {
            Some(u) => self.from + (self.to - self.from) * u * u * (3.0 - 2.0 * u),
            None if t <= self.start_s => self.from,
            None => self.to,
        }
    }

    /// d/dt at `t`.
    pub fn derivative(&self, t: f64) -> f64 {
        match self.fraction(t) {
            Some(u) => (self.to - self.from) * 6.0 * u * (1.0 - u) / (self.end_s - self.start_s),
            None => 0.0,
        }
    }

    /// ∫₀ᵗ value dt (for a speed: the angle from 0), exact.
    pub fn integral(&self, t: f64) -> f64 {
        let before = self.from * t.min(self.start_s);
        if t <= self.start_s {
            return self.from * t;
        }
        let d = self.end_s - self.start_s;
        let u = ((t - self.start_s) / d).min(1.0);
        // ∫ (from + Δ(3u² − 2u³)) d·du = d·(from·u + Δ(u³ − u⁴/2))
        let during = d * (self.from * u + (self.to - self.from) * (u.powi(3) - 0.5 * u.powi(4)));
        let after = if t > self.end_s {
            self.to * (t - self.end_s)
        } else {
            0.0
        };
        before + during + after
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_blends_smoothly_and_integrates_exactly() {
        let r = StepRamp {
            start_s: 0.1,
            from: 1.0,
            end_s: 0.4,
            to: 7.0,
        };
        assert_eq!(r.value(0.0), 1.0);
        assert_eq!(r.value(0.5), 7.0);
        assert!((r.value(0.25) - 4.0).abs() < 1e-12);
        // Numerical integral and derivative agree with the closed forms.
        let n = 200_000;
        let t_end = 0.55;
        let dt = t_end / n as f64;
        let num: f64 = (0..n).map(|i| r.value((i as f64 + 0.5) * dt) * dt).sum();
        assert!(
            (num - r.integral(t_end)).abs() < 1e-8,
            "{num} vs {}",
            r.integral(t_end)
        );
        for t in [0.15, 0.25, 0.35] {
            let fd = (r.value(t + 1e-6) - r.value(t - 1e-6)) / 2e-6;
            assert!((fd - r.derivative(t)).abs() < 1e-5);
        }
        assert_eq!(StepRamp::constant(3.0).integral(2.0), 6.0);
    }
}
