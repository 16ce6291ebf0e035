//! The rated case's tolerance study: 100 pairs made to ISO 1328 grade 5 (seed 1), their Kv
//! distribution pinned by tests/reference/rated_tolerance.json (the README quotes it).

use gearkv::study::{summarize, Study};
use gearmesh_tests::reference::{check, figure};
use indicatif::ProgressBar;

#[test]
fn the_rated_case_s_grade_5_pairs() {
    let fmu = gearmesh_tests::open_gearmesh();
    let case = gearkv::case::load(None, &[]).unwrap();
    let study = Study::new(&case, 1).unwrap();
    let results = study
        .run_all(&fmu, 100, &[54_600.0], &ProgressBar::hidden())
        .unwrap();
    let s = &summarize(&results)[0];
    assert_eq!(s.samples, 100);
    assert_eq!(s.steady_fraction, 1.0, "every pair reaches a steady state");
    assert!(s.kv.p05 < s.kv.median && s.kv.median < s.kv.p95);
    check(
        "rated_tolerance",
        "Kv of 100 pairs of the rated case made to ISO 1328 grade 5 (gearkv montecarlo --samples 100 --seed 1)",
        &[
            figure("kv_median", s.kv.median, "1", 5e-4),
            figure("kv_p05", s.kv.p05, "1", 5e-4),
            figure("kv_p95", s.kv.p95, "1", 5e-4),
            figure("kv_median_first_50", s.kv_first_half.median, "1", 5e-4),
            figure("min_force_p05_n", s.min_force_n.p05, "N", 5e-4),
        ],
    );
}
