//! Continuation of the periodic orbit over speed (`gearkv::analysis::continuation`, `gearkv sweep
//! --continuation`) on Kahraman & Singh's multivalued response, against directed time-marched
//! sweeps.

use gearkv::sweep;
use gearmesh_tests::{lumped_grade_case, open_gearmesh};
use indicatif::ProgressBar;

/// Largest distance of a fold from the speed where a directed sweep jumps, as a fraction of
/// the speed (the bar): each sweep is checked on both sides of the fold at this
/// distance.
const BRACKET: f64 = 1e-3;

/// The lumped law with a periodic TE and light damping (as `up_and_down_sweeps_show_the_jump`
/// runs it, without the runout so that the period is the mesh's): below fm = fe the response
/// is multivalued. The continuation from 22,000 r/min follows the stable lower branch to a
/// fold, the unstable middle branch back down to a second fold and the stable upper
/// (impacting) branch on to 26,000 r/min; the up-sweep jumps at the first fold, the
/// down-sweep at the second, each within 0.1 % of the fold's speed (the sweeps run at the
/// step the branch has there: a fixed number of steps per period).
#[test]
fn continuation_finds_both_stable_branches_the_unstable_one_and_the_jumps() {
    let fmu = open_gearmesh();
    let sets = ["mesh.damping_ratio=0.03", "te.include_runout=false"];
    let c = lumped_grade_case(&sets);
    let b = sweep::continuation(&fmu, &c, 22_000.0, 26_000.0, 400).unwrap();
    for p in &b.points {
        println!(
            "{:>9.1} r/min Kv {:.4} {} (|mu| {:.4}, {} corrections)",
            p.speed_rpm,
            p.kv[0],
            if p.stable { "stable" } else { "UNSTABLE" },
            p.max_multiplier,
            p.iterations
        );
    }
    println!("folds {:?} ({:.3} s simulated)", b.folds, b.simulated_s);
    assert_eq!(b.folds.len(), 2, "{:?}", b.folds);
    let (upper_fold, lower_fold) = (&b.folds[0], &b.folds[1]);
    assert!(lower_fold.speed_rpm < upper_fold.speed_rpm);
    // Stable, unstable, stable: the multiplier leaves the unit circle at each fold.
    let (i, k) = (upper_fold.between.1, lower_fold.between.0);
    assert!(b.points[..upper_fold.between.0].iter().all(|p| p.stable));
    assert!(b.points[i + 1..k].iter().all(|p| !p.stable));
    assert!(b.points[lower_fold.between.1 + 1..]
        .iter()
        .all(|p| p.stable));
    assert!(b.points.last().unwrap().speed_rpm > 25_500.0);
    // The upper branch lies above the lower one at a speed between the folds.
    let mid = 0.5 * (upper_fold.speed_rpm + lower_fold.speed_rpm);
    let kv_near = |range: std::ops::Range<usize>| {
        b.points[range]
            .iter()
            .min_by(|a, c| {
                (a.speed_rpm - mid)
                    .abs()
                    .total_cmp(&(c.speed_rpm - mid).abs())
            })
            .unwrap()
            .kv[0]
    };
    let (lower_kv, middle_kv, upper_kv) = (
        kv_near(0..upper_fold.between.1),
        kv_near(upper_fold.between.1..lower_fold.between.1),
        kv_near(lower_fold.between.1..b.points.len()),
    );
    assert!(
        lower_kv < middle_kv && middle_kv < upper_kv,
        "{lower_kv} {middle_kv} {upper_kv}"
    );
    // The directed sweeps jump across the folds.
    let at_step = |fold: &gearkv::analysis::continuation::Fold| {
        let mut s: Vec<&str> = sets.to_vec();
        let step = format!("simulation.communication_step_s={:e}", fold.step_s);
        s.push(&step);
        lumped_grade_case(&s)
    };
    let up_case = at_step(upper_fold);
    let f = upper_fold.speed_rpm;
    let up = sweep::directed(
        &fmu,
        &up_case,
        &[
            22_000.0,
            23_500.0,
            24_200.0,
            f * (1.0 - BRACKET),
            f * (1.0 + BRACKET),
        ],
        50.0,
        &ProgressBar::hidden(),
    )
    .unwrap();
    let down_case = at_step(lower_fold);
    let f2 = lower_fold.speed_rpm;
    let down = sweep::directed(
        &fmu,
        &down_case,
        &[
            26_000.0,
            24_000.0,
            23_200.0,
            f2 * (1.0 + BRACKET),
            f2 * (1.0 - BRACKET),
        ],
        50.0,
        &ProgressBar::hidden(),
    )
    .unwrap();
    for r in up.iter().chain(&down) {
        println!("directed {:>9.1} r/min Kv {:.4}", r.speed_rpm, r.kv);
    }
    let (below, above) = (up[3].kv, up[4].kv);
    assert!(
        (below - upper_fold.kv[0]).abs() < 0.1 && above > below + 0.5,
        "up-sweep: Kv {below} below the fold at {f:.1} r/min, {above} above it"
    );
    let (above2, below2) = (down[3].kv, down[4].kv);
    assert!(
        (above2 - lower_fold.kv[0]).abs() < 0.1 && below2 < above2 - 0.5,
        "down-sweep: Kv {above2} above the fold at {f2:.1} r/min, {below2} below it"
    );
}
