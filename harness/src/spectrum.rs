//! Hann-windowed amplitude spectrum of a uniformly sampled signal (rustfft).

use rustfft::{num_complex::Complex, FftPlanner};

/// One line of a spectrum.
#[derive(Debug, Clone, Copy, serde::Serialize)]
pub struct Line {
    pub frequency_hz: f64,
    /// Amplitude of the sinusoid at this frequency, in the signal's unit (the Hann window's
    /// coherent gain of ½ is divided out).
    pub amplitude: f64,
}

/// The one-sided amplitude spectrum of `signal` sampled every `dt` s, its mean removed.
pub fn amplitude_spectrum(signal: &[f64], dt: f64) -> Vec<Line> {
    let n = signal.len();
    if n < 2 {
        return Vec::new();
    }
    let mean = signal.iter().sum::<f64>() / n as f64;
    let window = |i: usize| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / n as f64).cos();
    let gain: f64 = (0..n).map(window).sum();
    let mut buf: Vec<Complex<f64>> = signal
        .iter()
        .enumerate()
        .map(|(i, x)| Complex::new((x - mean) * window(i), 0.0))
        .collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buf);
    (0..=n / 2)
        .map(|k| Line {
            frequency_hz: k as f64 / (n as f64 * dt),
            amplitude: buf[k].norm() * if k == 0 || 2 * k == n { 1.0 } else { 2.0 } / gain,
        })
        .collect()
}

/// The strongest line between `lo_hz` and `hi_hz`.
pub fn peak_between(lines: &[Line], lo_hz: f64, hi_hz: f64) -> Option<Line> {
    lines
        .iter()
        .filter(|l| l.frequency_hz >= lo_hz && l.frequency_hz <= hi_hz)
        .copied()
        .max_by(|a, b| a.amplitude.total_cmp(&b.amplitude))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sinusoid_shows_at_its_frequency_with_its_amplitude() {
        let dt = 1e-4;
        let signal: Vec<f64> = (0..10_000)
            .map(|i| 3.0 + 2.5 * (2.0 * std::f64::consts::PI * 733.0 * i as f64 * dt).sin())
            .collect();
        let s = amplitude_spectrum(&signal, dt);
        let p = peak_between(&s, 10.0, 5000.0).unwrap();
        assert!((p.frequency_hz - 733.0).abs() <= 1.0, "{p:?}");
        assert!((p.amplitude - 2.5).abs() < 0.05, "{p:?}");
    }
}
