//! Variance-based global sensitivity (Sobol indices) of a model output to groups of inputs,
//! from the Saltelli sampling scheme: N rows of two independent input samples A and B, and for
//! each group i the rows of A with group i taken from B (AB_i). Estimators: first order
//! S_i = mean((f_B − f̄)·(f_ABi − f_A))/V (Saltelli et al. 2010, Comput. Phys. Commun. 181,
//! table 2 (b), with f centred as SALib does), total effect S_Ti = mean((f_A − f_ABi)²)/(2V) (Jansen 1999), V the variance of
//! f over A and B; 95 % confidence half-widths by bootstrap over the rows.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

/// Fewest rows of the Saltelli scheme the estimators take (the bootstrap needs a spread of
/// rows; 64 or more give useful indices).
pub const MIN_ROWS: u64 = 4;

/// Refuses fewer than [`MIN_ROWS`] rows, naming the `--rows` value.
pub fn check_rows(rows: u64) -> Result<(), crate::Error> {
    if rows < MIN_ROWS {
        return Err(crate::Error::Usage(format!(
            "--rows {rows}: the estimators need at least {MIN_ROWS} rows (64 or more for useful indices)"
        )));
    }
    Ok(())
}

/// Sobol indices of one group of inputs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Indices {
    /// First-order index S_i: the share of the output's variance this group explains alone.
    pub first_order: f64,
    /// Total-effect index S_Ti: alone and in interaction with the others.
    pub total: f64,
    /// 95 % bootstrap half-widths of the two.
    pub first_order_ci95: f64,
    pub total_ci95: f64,
}

/// (S_i, S_Ti) of each group from the rows `rows` of f_A, f_B and every f_ABi.
fn estimate(f_a: &[f64], f_b: &[f64], f_ab: &[Vec<f64>], rows: &[usize]) -> Vec<(f64, f64)> {
    let n = rows.len() as f64;
    let all = rows.iter().flat_map(|&j| [f_a[j], f_b[j]]);
    let mean = all.clone().sum::<f64>() / (2.0 * n);
    let var = all.map(|y| (y - mean).powi(2)).sum::<f64>() / (2.0 * n);
    f_ab.iter()
        .map(|ab| {
            // f_B centred: the same estimator in expectation, without the noise a large mean
            // output (Kv ≈ 1.3 with a spread of hundredths) would add.
            let first = rows
                .iter()
                .map(|&j| (f_b[j] - mean) * (ab[j] - f_a[j]))
                .sum::<f64>()
                / n
                / var;
            let total =
                rows.iter().map(|&j| (f_a[j] - ab[j]).powi(2)).sum::<f64>() / (2.0 * n) / var;
            (first, total)
        })
        .collect()
}

/// Sobol indices of each group from f(A), f(B) and f(AB_i) (`f_ab[i][j]`: row j of AB_i),
/// with `resamples` bootstrap resamples (seeded) for the confidence half-widths.
pub fn sobol(
    f_a: &[f64],
    f_b: &[f64],
    f_ab: &[Vec<f64>],
    resamples: usize,
    seed: u64,
) -> Vec<Indices> {
    let n = f_a.len();
    assert!(
        n >= 2 && f_b.len() == n && f_ab.iter().all(|v| v.len() == n),
        "N rows of A, B and each AB_i"
    );
    let all: Vec<usize> = (0..n).collect();
    let point = estimate(f_a, f_b, f_ab, &all);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let boots: Vec<Vec<(f64, f64)>> = (0..resamples)
        .map(|_| {
            let rows: Vec<usize> = (0..n).map(|_| rng.random_range(0..n)).collect();
            estimate(f_a, f_b, f_ab, &rows)
        })
        .collect();
    let half_width = |values: Vec<f64>| {
        let mut v: Vec<f64> = values.into_iter().filter(|x| x.is_finite()).collect();
        v.sort_by(f64::total_cmp);
        0.5 * (crate::study::quantile(&v, 0.975) - crate::study::quantile(&v, 0.025))
    };
    point
        .iter()
        .enumerate()
        .map(|(i, &(first, total))| Indices {
            first_order: first,
            total,
            first_order_ci95: half_width(boots.iter().map(|b| b[i].0).collect()),
            total_ci95: half_width(boots.iter().map(|b| b[i].1).collect()),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The Ishigami function (a = 7, b = 0.1) on [−π, π]³, whose indices are known in closed
    /// form: S = (0.3139, 0.4424, 0), S_T = (0.5576, 0.4424, 0.2437).
    #[test]
    fn the_ishigami_indices_come_out() {
        let f =
            |x: [f64; 3]| x[0].sin() + 7.0 * x[1].sin().powi(2) + 0.1 * x[2].powi(4) * x[0].sin();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let n = 20_000;
        let mut draw = || -> [f64; 3] { [0; 3].map(|_| rng.random_range(-PI..PI)) };
        let a: Vec<[f64; 3]> = (0..n).map(|_| draw()).collect();
        let b: Vec<[f64; 3]> = (0..n).map(|_| draw()).collect();
        let f_a: Vec<f64> = a.iter().map(|x| f(*x)).collect();
        let f_b: Vec<f64> = b.iter().map(|x| f(*x)).collect();
        let f_ab: Vec<Vec<f64>> = (0..3)
            .map(|i| {
                (0..n)
                    .map(|j| {
                        let mut x = a[j];
                        x[i] = b[j][i];
                        f(x)
                    })
                    .collect()
            })
            .collect();
        let s = sobol(&f_a, &f_b, &f_ab, 100, 1);
        let exact = [(0.3139, 0.5576), (0.4424, 0.4424), (0.0, 0.2437)];
        for (i, (got, (s1, st))) in s.iter().zip(exact).enumerate() {
            assert!((got.first_order - s1).abs() < 0.03, "S{} = {got:?}", i + 1);
            assert!((got.total - st).abs() < 0.03, "ST{} = {got:?}", i + 1);
            assert!(
                got.first_order_ci95 > 0.0 && got.first_order_ci95 < 0.05,
                "{got:?}"
            );
        }
    }
}
