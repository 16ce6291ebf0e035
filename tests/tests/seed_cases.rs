//! The seeds' shipped cases, run through GearMesh.fmu and the drivetrain.

use gearkv::case;
use gearkv::case_run::simulate;
use gearkv::spectrum::{amplitude_spectrum, peak_between};
use gearmesh_tests::reference::{check, figure};
use gearmesh_tests::{case_path, open_gearmesh};

/// ADAMS run-up of the 30/70 pair (seed 001): STEP to 2450 deg/s and 450 N·m over 0.3 s.
#[test]
fn adams_30_70_run_up_reaches_the_kinematic_speed_and_the_static_mean_force() {
    let c = case::load(Some(&case_path("adams_30_70_runup.toml")), &[]).unwrap();
    let fmu = open_gearmesh();
    let stop = 0.8; // the seed's 0.4 s, plus a longer steady part for a fine spectrum
    let (samples, h) = simulate(&fmu, &c, stop).unwrap();
    let steady: Vec<_> = samples.iter().filter(|s| s.t > 0.35).collect();
    let n = steady.len() as f64;
    let w2 = steady.iter().map(|s| s.w2).sum::<f64>() / n;
    let force = steady.iter().map(|s| s.force_mean).sum::<f64>() / n;
    let nominal = c.resolve().unwrap().nominal;
    println!(
        "gear speed {:.2} deg/s, mean force {force:.1} N (static {:.1} N)",
        w2.to_degrees(),
        nominal.static_force_n
    );
    // Kinematics: 2450·30/70 = 1050 deg/s (the seed's ADAMS: 1051.4).
    assert!(
        (w2.to_degrees() - 1050.0).abs() < 0.5,
        "gear speed {} deg/s",
        w2.to_degrees()
    );
    // Torque balance: the mean mesh force is T2/rb2 (≈ 4561 N).
    assert!((nominal.static_force_n - 450.0 / nominal.rb2_m).abs() < 1e-9 * nominal.static_force_n);
    assert!(
        (force - nominal.static_force_n).abs() < 0.01 * nominal.static_force_n,
        "mean force {force} N"
    );
    assert!((nominal.static_force_n - 4561.0).abs() < 5.0);
    // Spectrum: the mesh line at 204.2 Hz and its harmonics.
    let forces: Vec<f64> = steady.iter().map(|s| s.force).collect();
    let lines = amplitude_spectrum(&forces, h);
    let resolution = 1.0 / (forces.len() as f64 * h);
    let fm = 2450.0 / 360.0 * 30.0;
    let peak = peak_between(&lines, 100.0, 300.0).unwrap();
    println!(
        "mesh line {:.2} Hz, {:.2} N (resolution {resolution:.2} Hz)",
        peak.frequency_hz, peak.amplitude
    );
    assert!(
        (peak.frequency_hz - fm).abs() <= resolution,
        "mesh line at {} Hz",
        peak.frequency_hz
    );
    check(
        "adams_30_70_runup",
        "gearkv run on harness/cases/adams_30_70_runup.toml, 0.8 s, means over t > 0.35 s",
        &[
            figure("gear_speed_deg_s", w2.to_degrees(), "deg/s", 1e-5),
            figure("mean_force_n", force, "N", 1e-4),
            figure("static_force_n", nominal.static_force_n, "N", 1e-9),
            figure("mesh_line_hz", peak.frequency_hz, "Hz", 1e-6),
        ],
    );
    for k in [2.0, 3.0] {
        let harmonic =
            peak_between(&lines, k * fm - 3.0 * resolution, k * fm + 3.0 * resolution).unwrap();
        let around = peak_between(&lines, k * fm + 0.3 * fm, k * fm + 0.7 * fm).unwrap();
        assert!(
            harmonic.amplitude > 5.0 * around.amplitude,
            "harmonic {k}: {harmonic:?} vs {around:?}"
        );
    }
}

/// The 55/75 pair (seed 002): k = (6 + cos 4605t)·1e7 N/m, 800 r/min, 165 N·m on the gear.
#[test]
fn multibody_55_75_mean_force_and_mesh_line() {
    let c = case::load(Some(&case_path("multibody_55_75.toml")), &[]).unwrap();
    let fmu = open_gearmesh();
    let (samples, h) = simulate(&fmu, &c, 0.6).unwrap();
    let steady: Vec<_> = samples.iter().filter(|s| s.t > 0.2).collect();
    let force = steady.iter().map(|s| s.force_mean).sum::<f64>() / steady.len() as f64;
    println!("mean mesh force {force:.1} N");
    // The seed: 2340.4 N along the line of action (2200 N tangential, 800.7 N radial).
    assert!(
        (force - 2340.4).abs() < 0.01 * 2340.4,
        "mean force {force} N"
    );
    let tangential = force * 20f64.to_radians().cos();
    assert!(
        (tangential - 2200.0).abs() < 0.01 * 2200.0,
        "tangential {tangential} N"
    );
    assert!((tangential * 20f64.to_radians().tan() - 800.7).abs() < 0.01 * 800.7);
    let forces: Vec<f64> = steady.iter().map(|s| s.force).collect();
    let lines = amplitude_spectrum(&forces, h);
    let resolution = 1.0 / (forces.len() as f64 * h);
    let peak = peak_between(&lines, 300.0, 1500.0).unwrap();
    println!(
        "mesh line {:.2} Hz ({resolution:.2} Hz resolution)",
        peak.frequency_hz
    );
    assert!(
        (peak.frequency_hz - 733.33).abs() <= resolution,
        "mesh line at {} Hz",
        peak.frequency_hz
    );
    check(
        "multibody_55_75",
        "gearkv run on harness/cases/multibody_55_75.toml, 0.6 s, means over t > 0.2 s",
        &[
            figure("mean_force_n", force, "N", 1e-4),
            figure("mesh_line_hz", peak.frequency_hz, "Hz", 1e-6),
        ],
    );
}
