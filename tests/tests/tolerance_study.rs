//! The rated case's tolerance study: pairs made to ISO 1328-1:2013 class 5 by a process of
//! Cp 1.33, inspected, their Kv distribution pinned by tests/reference/rated_tolerance.json and
//! rated_tolerance_1000.json (the README quotes both).

use gearkv::study::{
    median_sample, summarize, Acceptance, Design, SampleResult, Sampling, SpeedSummary, Study,
};
use gearmesh_tests::reference::{check, figure};
use indicatif::ProgressBar;

/// `samples` accepted grade-5 pairs of the rated case at the rated speed, seed `seed`
/// (independent draws, the default): their results, summary and the study's inspection.
fn rated_runs(seed: u64, samples: u64) -> (Vec<SampleResult>, SpeedSummary, Acceptance) {
    let fmu = gearmesh_tests::open_gearmesh();
    let case = gearkv::case::load(None, &[]).unwrap();
    let design = Design::new(seed, samples, Sampling::Random).unwrap();
    let study = Study::new(&case, design).unwrap();
    let results = study
        .run_all(&fmu, &[54_600.0], &ProgressBar::hidden())
        .unwrap();
    let summary = summarize(&results).remove(0);
    (results, summary, study.acceptance)
}

#[test]
fn the_rated_case_s_grade_5_pairs() {
    let (runs, s, acceptance) = &rated_runs(1, 100);
    assert_eq!(s.samples, 100);
    // Rejected pairs are left out and replaced by the next draws: 100 accepted, every one
    // within its tolerances, none of the rejected among the results.
    println!("inspection: {}", acceptance.summary_line());
    assert_eq!(acceptance.accepted.len(), 100);
    assert_eq!(
        acceptance.drawn,
        100 + acceptance.rejected.len() as u64,
        "draws go on until 100 pass"
    );
    assert!(runs
        .iter()
        .all(|r| !acceptance.rejected.iter().any(|x| x.sample == r.sample)));
    assert_eq!(s.steady_fraction, 1.0, "every pair reaches a steady state");
    assert!(s.kv.p05 < s.kv.median && s.kv.median < s.kv.p95);
    // `gearkv kv`'s population beside the built-in pair: the first accepted pairs of the same
    // study (independent draws: a smaller study's pairs are this one's first).
    let mut by_sample: Vec<&SampleResult> = runs.iter().collect();
    by_sample.sort_by_key(|r| r.sample);
    let first = gearkv::study::Band::of(
        by_sample[..gearkv::kv::DEFAULT_POPULATION as usize]
            .iter()
            .map(|r| r.result.kv),
    );
    check(
        "rated_tolerance",
        "Kv of 100 accepted pairs of the rated case made to ISO 1328-1:2013 class 5 at Cp 1.33 (gearkv montecarlo --samples 100 --seed 1)",
        &[
            figure("kv_median", s.kv.median, "1", 5e-4),
            figure("kv_p05", s.kv.p05, "1", 5e-4),
            figure("kv_p95", s.kv.p95, "1", 5e-4),
            figure("kv_median_first_50", s.kv_first_half.median, "1", 5e-4),
            figure("kv_median_kv_command", first.median, "1", 5e-4),
            figure("kv_p05_kv_command", first.p05, "1", 5e-4),
            figure("kv_p95_kv_command", first.p95, "1", 5e-4),
            figure("min_force_p05_n", s.min_force_n.p05, "N", 5e-4),
            figure(
                "rejected_pairs",
                acceptance.rejected.len() as f64,
                "pairs",
                1e-9,
            ),
        ],
    );
}

/// The standard error of the `p`-quantile of ascending `sorted` values, distribution-free:
/// the order statistics at ranks N·p ± 1.96·√(N·p·(1 − p)) bound its 95 % interval.
fn quantile_standard_error(sorted: &[f64], p: f64) -> f64 {
    let n = sorted.len() as f64;
    let half = 1.96 * (n * p * (1.0 - p)).sqrt();
    let at = |rank: f64| sorted[(rank.round().max(0.0) as usize).min(sorted.len() - 1)];
    (at(n * p + half) - at(n * p - half)) / (2.0 * 1.96)
}

/// Two studies of 1,000 pairs (seeds 1 and 2) at the rated speed. Each percentile of the two
/// seeds agrees within three standard errors of their difference (the sampling noise: σ(Kv)
/// ≈ 0.19 on the pair law, so a percentile's standard error is about 0.008–0.02 at 1,000
/// pairs; the issue's ±0.005 would need about ten times as many pairs, and Latin-hypercube
/// draws measured no better: README). The built-in case's pair is seed 1's median one, and
/// the seed's 1.22 lies below every pair. Pinned by tests/reference/rated_tolerance_1000.json.
#[test]
fn a_thousand_pairs_fix_the_percentiles_between_seeds() {
    let ((runs, a, accepted_a), (runs_b, b, accepted_b)) =
        (rated_runs(1, 1000), rated_runs(2, 1000));
    println!("inspection, seed 1: {}", accepted_a.summary_line());
    println!("inspection, seed 2: {}", accepted_b.summary_line());
    let sorted = |r: &[SampleResult]| {
        let mut v: Vec<f64> = r.iter().map(|s| s.result.kv).collect();
        v.sort_by(f64::total_cmp);
        v
    };
    let (ka, kb) = (sorted(&runs), sorted(&runs_b));
    let pairs = [
        ("median", 0.5, a.kv.median, b.kv.median),
        ("5 %", 0.05, a.kv.p05, b.kv.p05),
        ("95 %", 0.95, a.kv.p95, b.kv.p95),
    ];
    for (what, p, x, y) in pairs {
        let se = quantile_standard_error(&ka, p).hypot(quantile_standard_error(&kb, p));
        println!(
            "{what}: seed 1 {x:.4}, seed 2 {y:.4}, difference {:.4}, its standard error {se:.4}",
            (x - y).abs()
        );
        assert!((x - y).abs() <= 3.0 * se, "{what}: {x} and {y}, se {se}");
    }
    // The built-in case's pair is the median one of seed 1: the 500th of the 1,000 in Kv
    // (`gearkv montecarlo --samples 1000 --seed 1` prints it).
    let median_pair = median_sample(&runs, 54_600.0, 1).unwrap();
    let below_median = runs
        .iter()
        .filter(|r| r.result.kv < median_pair.result.kv)
        .count();
    assert_eq!(below_median, 499, "the 500th of 1,000 in Kv");
    let built_in = gearkv::case::load(None, &[])
        .unwrap()
        .case
        .te
        .sample
        .unwrap();
    println!(
        "median pair of seed 1: sample {} (Kv {:.4}); the built-in case names sample {} of seed {}",
        median_pair.sample, median_pair.result.kv, built_in.index, built_in.seed
    );
    assert_eq!(
        (built_in.seed, built_in.index, built_in.sampling),
        (1, median_pair.sample, Sampling::Random),
        "the built-in case's te.sample is not the median pair of the 1,000-pair study"
    );
    let below = ka
        .iter()
        .filter(|k| **k <= gearkv::kv::SEED_ADAMS_KV)
        .count();
    println!(
        "pairs at or below the seed's 1.22: {below} of 1000; lowest Kv {:.4}",
        ka[0]
    );
    assert_eq!(below, 0, "the seed's 1.22 is below every grade-5 pair");
    check(
        "rated_tolerance_1000",
        "Kv of 1,000 accepted pairs of the rated case made to ISO 1328-1:2013 class 5 at Cp 1.33, seeds 1 and 2 (gearkv montecarlo --samples 1000)",
        &[
            figure("kv_median_seed1", a.kv.median, "1", 5e-4),
            figure("kv_p05_seed1", a.kv.p05, "1", 5e-4),
            figure("kv_p95_seed1", a.kv.p95, "1", 5e-4),
            figure("kv_min_seed1", ka[0], "1", 5e-4),
            figure("kv_median_seed2", b.kv.median, "1", 5e-4),
            figure("kv_p05_seed2", b.kv.p05, "1", 5e-4),
            figure("kv_p95_seed2", b.kv.p95, "1", 5e-4),
            figure(
                "rejected_pairs_seed1",
                accepted_a.rejected.len() as f64,
                "pairs",
                1e-9,
            ),
            figure(
                "rejected_pairs_seed2",
                accepted_b.rejected.len() as f64,
                "pairs",
                1e-9,
            ),
        ],
    );
}
