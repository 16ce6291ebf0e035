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

/// The harmonics k·`base_hz` (k = 1…`count`) that lie above the Nyquist limit 1/(2·`dt`) of
/// sampling every `dt` s, each with the frequency it aliases to in a spectrum of the samples,
/// |f − fs·round(f/fs)|: lines there are not physical.
pub fn aliased_harmonics(base_hz: f64, count: u32, dt: f64) -> Vec<(u32, f64)> {
    let fs = 1.0 / dt;
    (1..=count)
        .map(|k| (k, f64::from(k) * base_hz))
        .filter(|&(_, f)| f > 0.5 * fs)
        .map(|(k, f)| (k, (f - fs * (f / fs).round()).abs()))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn harmonics_above_nyquist_alias_where_the_samples_put_them() {
        // The rated case: fm = 18.2 kHz sampled at 50 kHz.
        let a = aliased_harmonics(18_200.0, 3, 2e-5);
        assert_eq!(a.len(), 2);
        assert_eq!(a[0].0, 2);
        assert!((a[0].1 - 13_600.0).abs() < 1e-6, "{a:?}");
        assert!((a[1].1 - 4_600.0).abs() < 1e-6, "{a:?}");
        // And a sampled 2·fm shows exactly there.
        let dt = 2e-5;
        let signal: Vec<f64> = (0..20_000)
            .map(|i| (2.0 * std::f64::consts::PI * 36_400.0 * i as f64 * dt).sin())
            .collect();
        let p = peak_between(&amplitude_spectrum(&signal, dt), 1.0, 25_000.0).unwrap();
        assert!((p.frequency_hz - 13_600.0).abs() < 5.0, "{p:?}");
        assert!(aliased_harmonics(1000.0, 6, 1e-5).is_empty());
    }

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
