//! Tooth entry and exit on the pair law: premature and prolonged contact (the tip corners
//! touching beyond the nominal path, `mesh.corner_contact`, the default) make a pair's load
//! grow and fall continuously, so the force step that a pair entering with a finite overlap
//! gave at any speed is gone; and coast mirrors drive.

use gearkv::case;
use gearkv::kv::kv_at;
use gearkv::study::{summarize, Design, Sampling, Study};
use gearmesh_tests::open_gearmesh;
use gearmesh_tests::reference::{check, figure};
use indicatif::ProgressBar;

/// 1 % of the rated speed, r/min.
const LOW_SPEED_RPM: f64 = 546.0;

/// The low-speed runs: long enough for the slow pinion (the steady window in revolutions).
const LOW_SPEED_SETS: [&str; 2] = [
    "simulation.max_time_s=40",
    "simulation.window_revolutions=5",
];

fn kv_of_samples(sets: &[&str], samples: u64) -> Vec<f64> {
    let fmu = open_gearmesh();
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let case = case::load(None, &sets).unwrap();
    let design = Design::new(1, samples, Sampling::Random).unwrap();
    let study = Study::new(&case, design).unwrap();
    let results = study
        .run_all(&fmu, &[LOW_SPEED_RPM], &ProgressBar::hidden())
        .unwrap();
    let s = summarize(&results).remove(0);
    assert_eq!(s.steady_fraction, 1.0, "every pair reaches a steady state");
    results.iter().map(|r| r.result.kv).collect()
}

/// 100 grade-5 pairs of the rated case (seed 1) at 1 % of the rated speed (N = 0.02): with
/// the corners, Kv stays within 5 % of 1 for every pair; on the nominal path alone the same
/// pairs' first ten enter with a force step that gives 1.2 and more (measured 1.26 for the
/// built-in median pair).
///
/// Why 1.05 and not 1: what remains at this speed is dynamics, not a step. A pair's load
/// transfer still takes only the few hundredths of a mesh cycle over which its corner's
/// separation closes, which is fast against the train's 222 Hz and 1.4 kHz modes (the
/// mesh frequency is 182 Hz here): measured on the median pair, Kv − 1 is 0.024 at 546 r/min,
/// 0.0025 at 54.6 r/min (it falls with speed, a step would not), and 0.052 with couplings ten
/// times stiffer (modes at 0.6 and 5 kHz). The corner contact holds the path's end stiffness
/// (a sharp corner, no edge rounding), which makes that transfer as fast as it can be.
///
/// What a grade-5 pair also has, and this case leaves out by default (aligned flanks): a helix
/// slope mismatch across the face. With the flanks one helix slope tolerance apart at one
/// end of the face (ISO 1328-1:2013 fHβT of class 5, formula (10), for the pinion's 30 mm
/// reference diameter and the formula's smallest face width, 4 mm: 4.97 µm), each pair's
/// contact line grows from one end of the face as it takes up load, and every one of the
/// same 100 pairs stays within 2 % of 1 (measured: median 1.0087, max 1.0154; at 3 µm max
/// 1.0155, at 2 µm the worst pair 1.0188, aligned 1.0277). Pinned in tooth_entry.json.
#[test]
fn grade_5_pairs_enter_without_a_force_step_at_one_percent_of_the_rated_speed() {
    let mismatch_um = gear_engineering::iso1328::y2013::fh_beta_um(5, 1.5, 30.0, 4.0).unwrap();
    let mut sets = LOW_SPEED_SETS.to_vec();
    let mismatch = format!("mesh.face_mismatch_um={mismatch_um}");
    sets.push(&mismatch);
    let mismatched = kv_of_samples(&sets, 100);
    let worst_mismatched = mismatched.iter().copied().fold(0.0, f64::max);
    let mut sorted = mismatched.clone();
    sorted.sort_by(f64::total_cmp);
    let median_mismatched = sorted[50];
    println!(
        "Kv of 100 grade-5 pairs at {LOW_SPEED_RPM} r/min, faces mismatched by {mismatch_um:.3} µm: median {median_mismatched:.4}, 95 % {:.4}, max {worst_mismatched:.4}",
        sorted[95]
    );
    assert!(
        worst_mismatched <= 1.02,
        "Kv {worst_mismatched} at 1 % of the rated speed with the face mismatch"
    );
    let with_corners = kv_of_samples(&LOW_SPEED_SETS, 100);
    for (a, b) in mismatched.iter().zip(&with_corners) {
        assert!(
            a < b,
            "the face mismatch lowers every pair's Kv here: {a} vs {b}"
        );
    }
    let worst = with_corners.iter().copied().fold(0.0, f64::max);
    let mut sorted = with_corners.clone();
    sorted.sort_by(f64::total_cmp);
    println!(
        "Kv of 100 grade-5 pairs at {LOW_SPEED_RPM} r/min with corner contact: median {:.4}, 95 % {:.4}, max {worst:.4}",
        sorted[50], sorted[95]
    );
    assert!(worst <= 1.05, "Kv {worst} at 1 % of the rated speed");
    check(
        "tooth_entry",
        "100 grade-5 pairs of the rated case (seed 1, random sampling) at 546 r/min (1 % of the rated speed), tests/tests/tooth_entry.rs",
        &[
            figure("kv_max_face_mismatch_fh_beta", worst_mismatched, "1", 1e-3),
            figure("kv_median_face_mismatch_fh_beta", median_mismatched, "1", 1e-3),
            figure("kv_max_aligned", worst, "1", 1e-3),
        ],
    );

    let mut sets = LOW_SPEED_SETS.to_vec();
    sets.push("mesh.corner_contact=false");
    let nominal = kv_of_samples(&sets, 10);
    let median = {
        let mut v = nominal.clone();
        v.sort_by(f64::total_cmp);
        v[5]
    };
    println!("the first 10 on the nominal path only: {nominal:?}");
    assert!(
        median > 1.15,
        "on the nominal path the step must show: median {median}"
    );
    for (a, b) in with_corners.iter().zip(&nominal) {
        assert!(a < b, "the corners lower every pair's Kv: {a} vs {b}");
    }
}

/// With ideal teeth coast (a negative torque: the back flanks, designed like the drive flanks,
/// with the same relief and tip corners) gives the drive Kv within 1e-3 on both laws, and the
/// linearised train has the same modes. Off the parametric threshold (ζ 0.07): at the
/// built-in ζ 0.05 the rated point sits on the principal parametric resonance's edge, where
/// Kv moves by 1e-3 with any detail (drive 1.4832, coast 1.4846 measured).
#[test]
fn coast_mirrors_drive_on_both_laws_with_ideal_teeth() {
    let fmu = open_gearmesh();
    for law in ["pairs", "lumped"] {
        let run = |torque: &str| {
            let c = case::load(
                None,
                &[
                    format!("mesh.law={law}"),
                    "te.model=none".into(),
                    "mesh.damping_ratio=0.07".into(),
                    format!("operating.pinion_torque_nm={torque}"),
                ],
            )
            .unwrap();
            let r = kv_at(&fmu, &c, 54_600.0).unwrap().0;
            let (plan, _) = gearkv::case_run::case_plan(&fmu, &c, 54_600.0).unwrap();
            let modes = gearkv::analysis::modal::LinearTrain::of(&plan)
                .unwrap()
                .natural_frequencies_hz();
            (r, modes)
        };
        let ((drive, drive_modes), (coast, coast_modes)) = (run("9"), run("-9"));
        println!(
            "{law}: drive {:.5}, coast {:.5}; modes {drive_modes:?} / {coast_modes:?}",
            drive.kv, coast.kv
        );
        assert!(coast.static_force_n < 0.0);
        assert!(
            (coast.kv - drive.kv).abs() < 1e-3,
            "{law}: coast {} vs drive {}",
            coast.kv,
            drive.kv
        );
        assert_eq!(drive_modes.len(), coast_modes.len(), "{law}");
        for (d, c) in drive_modes.iter().zip(&coast_modes) {
            assert!((d - c).abs() < 1e-6 * d, "{law}: modes {d} vs {c}");
        }
    }
}
