//! The built-in rated case: aviation gear pair No.3 of the aviation-spur-gear seed at
//! 54,600 r/min, whose numerical model and ADAMS model both give Kv ≈ 1.22.

use gearkv::case;
use gearkv::kv::kv_at;
use gearmesh_tests::open_gearmesh;
use gearmesh_tests::reference::{check, figure};

/// The built-in case: the median grade-5 pair on the tooth-pair-resolved law, ζ = 0.05. The
/// blanks are calibrated so that the law's own linearised mesh mode is the seed's FE mode, so
/// N = fm/fe is what the calibration makes it (2.02: the principal parametric resonance
/// fm = 2·fe lies on the rated speed) and fe is the mesh mode of the linearised train. There
/// Kv depends strongly on the damping and on the teeth: it is what the model gives, not the
/// seed's 1.22 (its ADAMS model with ideal teeth and an impact contact), which is printed
/// beside it. Physically required: deviations add excitation (ideal teeth lowest), and more
/// damping lowers the response at resonance.
#[test]
fn the_rated_case_against_the_seed() {
    let fmu = open_gearmesh();
    let kv = |sets: &[&str]| {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        kv_at(&fmu, &case::load(None, &sets).unwrap(), 54_600.0)
            .unwrap()
            .0
    };
    let (expected, ideal, worst) = (kv(&[]), kv(&["te.model=none"]), kv(&["te.model=grade"]));
    println!(
        "Kv at 54,600 r/min: {:.4} the median grade-5 pair, {:.4} ideal teeth, {:.4} every tolerance at its limit (seed: 1.22)",
        expected.kv, ideal.kv, worst.kv
    );
    assert!(expected.steady && ideal.steady && worst.steady);
    let rated = case::load(None, &[]).unwrap();
    let case::InertiaSpec::BlankScaledToNaturalFrequency {
        natural_frequency_hz: target,
    } = rated.case.inertia
    else {
        panic!("the rated case calibrates its inertias")
    };
    let tolerance = gearkv::case::MESH_MODE_CALIBRATION_TOLERANCE;
    let n_calibrated = expected.mesh_frequency_hz / target;
    assert!(
        (expected.speed_ratio_n - n_calibrated).abs() <= 2.0 * tolerance * n_calibrated,
        "N = {}, the calibration makes it {n_calibrated}",
        expected.speed_ratio_n
    );
    assert!(ideal.kv < worst.kv && ideal.kv < expected.kv);
    // Over the literature's damping range the expected pair's Kv moves, but stays far from
    // ideal teeth: the damping is no lever to reach 1.22.
    let damped: Vec<f64> = ["0.03", "0.07", "0.12"]
        .iter()
        .map(|z| kv(&[&format!("mesh.damping_ratio={z}")]).kv)
        .collect();
    println!("Kv at ζ 0.03, 0.07, 0.12: {damped:?}");
    assert!(damped.iter().all(|k| k - ideal.kv > 0.1), "{damped:?}");
    assert!(
        damped[0] > expected.kv && expected.kv > damped[1] && damped[1] > damped[2],
        "Kv does not fall with damping: {damped:?} about {}",
        expected.kv
    );
    assert_eq!(
        expected.contact_loss_fraction, 0.0,
        "no contact loss at the rated point"
    );
    let (plan, _) = gearkv::case_run::case_plan(&fmu, &rated, 54_600.0).unwrap();
    let train = gearkv::analysis::modal::LinearTrain::of(&plan).unwrap();
    let modes = train.natural_frequencies_hz();
    assert_eq!(modes.len(), 3);
    // One fe: the one printed is the linearised train's mesh mode, and the calibration's.
    let mesh_mode = train.mesh_mode("mesh").unwrap().frequency_hz;
    assert!(
        (expected.natural_frequency_hz - mesh_mode).abs() <= 1e-6 * mesh_mode,
        "fe {} Hz, mesh mode {mesh_mode} Hz",
        expected.natural_frequency_hz
    );
    assert!(
        (mesh_mode - target).abs() <= tolerance * target,
        "mesh mode {mesh_mode} Hz, calibrated to {target} Hz"
    );
    let r = &expected;
    check(
        "rated",
        "gearkv kv on the built-in rated case (aviation pair No.3, 54,600 r/min, 9 N·m; the median grade-5 pair, pair law, ζ 0.05)",
        &[
            figure("kv", r.kv, "1", 2e-4),
            figure("kv_ideal_teeth", ideal.kv, "1", 2e-4),
            figure("kv_worst_case", worst.kv, "1", 2e-4),
            figure("kv_damping_0_03", damped[0], "1", 2e-4),
            figure("kv_damping_0_07", damped[1], "1", 2e-4),
            figure("kv_damping_0_12", damped[2], "1", 2e-4),
            figure("static_force_n", r.static_force_n, "N", 1e-9),
            figure("max_force_n", r.max_force_n, "N", 2e-4),
            figure("min_force_n", r.min_force_n, "N", 2e-4),
            figure("mean_force_n", r.mean_force_n, "N", 2e-4),
            figure("dte_amplitude_m", r.dte_amplitude_m, "m", 1e-3),
            figure("mesh_frequency_hz", r.mesh_frequency_hz, "Hz", 1e-9),
            figure("natural_frequency_hz", r.natural_frequency_hz, "Hz", 1e-6),
            figure("speed_ratio_n", r.speed_ratio_n, "1", 1e-6),
            figure("mode1_hz", modes[0], "Hz", 1e-6),
            figure("mode2_hz", modes[1], "Hz", 1e-6),
            figure("mode3_hz", modes[2], "Hz", 1e-6),
        ],
    );
}

/// The shape the seed reports over speed: Kv rises to a resonance peak near N ≈ 1, then
/// falls and levels off in the supercritical range. Run as the seed's numerical model is
/// built: the lumped law (its eq. 9) with a TE periodic in mesh phase (`te.model = "grade"`).
/// On the pair law fe is its own linearised mesh mode too, so its principal parametric
/// resonance (fm = 2·fe) lies at N = 2, and a drawn pair's tooth-to-tooth deviations add
/// shaft-order resonances.
#[test]
fn kv_over_speed_peaks_near_resonance_and_levels_off_supercritical() {
    let fmu = open_gearmesh();
    // The 1995 edition's tolerances, as the sweep was pinned with: its statement is the
    // shape over speed of a periodic excitation, not the tolerances.
    let rated = case::load(
        None,
        &[
            "mesh.law=lumped".into(),
            "te.model=grade".into(),
            "material.iso1328_edition=1995".into(),
        ],
    )
    .unwrap();
    let n_to_rpm = |n: f64| n * 27_008.0; // fe = 9002.7 Hz ⇒ N = 1 at 60·fe/z1 r/min
    let ratios = [
        0.6, 0.8, 0.9, 0.95, 1.0, 1.05, 1.1, 1.2, 1.4, 1.6, 1.8, 2.0, 2.2, 2.4, 2.6,
    ];
    let speeds: Vec<f64> = ratios.iter().map(|n| n_to_rpm(*n)).collect();
    let results =
        gearkv::sweep::parallel(&fmu, &rated, &speeds, &indicatif::ProgressBar::hidden()).unwrap();
    for r in &results {
        println!(
            "N = {:.3}: Kv = {:.4} (loss {:.3}, steady {})",
            r.speed_ratio_n, r.kv, r.contact_loss_fraction, r.steady
        );
    }
    let (i_peak, peak) = results
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.kv.total_cmp(&b.1.kv))
        .unwrap();
    assert!(
        (0.85..=1.2).contains(&ratios[i_peak]),
        "peak Kv {:.3} at N = {}",
        peak.kv,
        ratios[i_peak]
    );
    let supercritical: Vec<f64> = results
        .iter()
        .filter(|r| r.speed_ratio_n >= 1.75)
        .map(|r| r.kv)
        .collect();
    let mean = supercritical.iter().sum::<f64>() / supercritical.len() as f64;
    assert!(
        peak.kv > 1.5 * mean,
        "resonance peak {:.3} vs supercritical level {mean:.3}",
        peak.kv
    );
    // Falls after the peak...
    let after: Vec<f64> = results[i_peak..].iter().map(|r| r.kv).collect();
    assert!(
        after.windows(2).filter(|w| w[1] > w[0] + 0.02).count() == 0,
        "Kv rises again after the peak: {after:?}"
    );
    // ... and levels off: the supercritical values stay within 5 % of their mean.
    assert!(
        supercritical.iter().all(|k| (k - mean).abs() < 0.05 * mean),
        "supercritical Kv {supercritical:?}"
    );
    let fold = |f: fn(f64, f64) -> f64, init| supercritical.iter().copied().fold(init, f);
    check(
        "rated_sweep",
        "Kv of the rated case at N = 0.6 … 2.6 (15 points, each started at its speed)",
        &[
            figure("peak_kv", peak.kv, "1", 1e-3),
            figure("peak_n", ratios[i_peak], "1", 1e-9),
            figure(
                "peak_contact_loss_fraction",
                peak.contact_loss_fraction,
                "1",
                5e-3,
            ),
            figure(
                "supercritical_kv_min",
                fold(f64::min, f64::INFINITY),
                "1",
                2e-4,
            ),
            figure("supercritical_kv_max", fold(f64::max, 0.0), "1", 2e-4),
        ],
    );
}

/// The coupling converges: at the case's communication step Kv is within 0.1 % of its value
/// at a step eight times shorter (the pinion's and gear's shafts are integrated with the
/// mesh as its port shafts, so the master's step only carries the motor's and the load's slow
/// motions).
#[test]
fn rated_kv_converges_in_the_communication_step() {
    let fmu = open_gearmesh();
    let base = case::load(None, &[]).unwrap();
    let h0 = base.case.simulation.communication_step_s;
    let kv: Vec<f64> = [1.0, 0.5, 0.25, 0.125]
        .iter()
        .map(|f| {
            let c = case::load(
                None,
                &[format!("simulation.communication_step_s={}", h0 * f)],
            )
            .unwrap();
            let (r, _) = kv_at(&fmu, &c, 54_600.0).unwrap();
            assert!(r.steady);
            r.kv
        })
        .collect();
    println!("Kv at h = {h0:e} s × 1, 1/2, 1/4, 1/8: {kv:?}");
    let limit = kv[3];
    for (k, f) in kv.iter().zip(["1", "1/2", "1/4"]) {
        assert!(
            (k - limit).abs() <= 1e-3 * limit,
            "Kv {k} at h × {f} differs from {limit} at h/8 by more than 0.1 %"
        );
    }
}

/// On the rated case, halving the mesh's internal step (both step fractions 0.02 → 0.01)
/// changes the peak mesh force by less than 0.02 %.
#[test]
fn rated_peak_force_converges_in_the_internal_step() {
    let fmu = open_gearmesh();
    let peak = |fraction: f64| {
        let c = case::load(
            None,
            &[
                format!("simulation.step_fraction_mesh={fraction}"),
                format!("simulation.step_fraction_natural={fraction}"),
            ],
        )
        .unwrap();
        let (r, _) = kv_at(&fmu, &c, 54_600.0).unwrap();
        assert!(r.steady);
        r.max_force_n
    };
    let (coarse, fine) = (peak(0.02), peak(0.01));
    let change = (coarse - fine).abs() / fine;
    println!(
        "F_max {coarse:.4} N at 0.02, {fine:.4} N at 0.01: {:.4} %",
        change * 100.0
    );
    assert!(change < 2e-4, "F_max changed by {:.4} %", change * 100.0);
}

/// Coast: a negative pinion torque loads the back flanks. Kv is taken on that flank, and with
/// ideal teeth the coast pair is the drive pair's mirror image: the same Kv (to 1e-5: the
/// integrator's located contact events are not bit-for-bit mirror-symmetric; measured 4e-7).
/// On the lumped law, whose back flank is the drive flank's k(ψ) mirrored (the pair law's, with
/// its relieved back flanks: `tooth_entry::coast_mirrors_drive_on_both_laws_with_ideal_teeth`).
#[test]
fn coast_loads_the_back_flank_and_mirrors_drive_with_ideal_teeth() {
    let fmu = open_gearmesh();
    let ideal = |torque: &str| {
        let c = gearkv::case::load(
            None,
            &[
                "mesh.law=lumped".into(),
                "te.model=none".into(),
                format!("operating.pinion_torque_nm={torque}"),
            ],
        )
        .unwrap();
        kv_at(&fmu, &c, 54_600.0).unwrap().0
    };
    let (drive, coast) = (ideal("9.0"), ideal("-9.0"));
    assert_eq!(drive.loaded_flank, gearkv::kv::Flank::Drive);
    assert_eq!(coast.loaded_flank, gearkv::kv::Flank::Back);
    assert!(coast.static_force_n < 0.0);
    assert!(
        (coast.kv - drive.kv).abs() < 1e-5 * drive.kv,
        "coast {} vs drive {}",
        coast.kv,
        drive.kv
    );
    // In steady back contact (to the round-off of summing step lengths).
    assert!(coast.contact_loss_fraction.abs() < 1e-9, "{coast:?}");
    assert!(
        (coast.back_contact_fraction - 1.0).abs() < 1e-9,
        "{coast:?}"
    );
}

/// Off resonance, Kv falls with torque (the multibody-gearbox seed's finding): the TE's
/// dynamic force stays while the static force grows (the relief designed to each load).
#[test]
fn kv_falls_with_torque_off_resonance() {
    let fmu = open_gearmesh();
    let kv: Vec<f64> = ["4.5", "9.0", "13.5"]
        .iter()
        .map(|t| {
            let c = gearkv::case::load(None, &[format!("operating.pinion_torque_nm={t}")]).unwrap();
            kv_at(&fmu, &c, 54_600.0).unwrap().0.kv
        })
        .collect();
    assert!(
        kv[0] > kv[1] && kv[1] > kv[2],
        "Kv at 4.5, 9, 13.5 N·m: {kv:?}"
    );
}

/// The rated result as a band, not a threshold point: Kv of ideal teeth (the seed's ADAMS
/// setting) and of the built-in median grade-5 pair over the measured damping range
/// (ζ 0.03–0.17, Gregory, Harris and Munro) and at ±2 % of the rated speed. The rated point
/// lies on the principal parametric resonance (fm = 2·fe), so the band is wide; it is pinned
/// (tests/reference/rated_band.json) and the README quotes it. Physically required: more
/// damping never raises the median pair's Kv by more than the 2e-3 of a steady window's noise
/// across this range, and deviations raise Kv at every damping.
#[test]
fn the_rated_kv_over_damping_and_speed() {
    let fmu = open_gearmesh();
    let kv = |sets: &[String], rpm: f64| {
        kv_at(&fmu, &case::load(None, sets).unwrap(), rpm)
            .unwrap()
            .0
            .kv
    };
    let zetas = ["0.03", "0.05", "0.07", "0.10", "0.17"];
    let mut figures = Vec::new();
    let mut median = Vec::new();
    let mut ideal = Vec::new();
    for z in zetas {
        let damping = format!("mesh.damping_ratio={z}");
        median.push(kv(std::slice::from_ref(&damping), 54_600.0));
        ideal.push(kv(&[damping, "te.model=none".into()], 54_600.0));
    }
    let speeds = [0.98 * 54_600.0, 1.02 * 54_600.0];
    let median_speed: Vec<f64> = speeds.iter().map(|&s| kv(&[], s)).collect();
    let ideal_speed: Vec<f64> = speeds
        .iter()
        .map(|&s| kv(&["te.model=none".into()], s))
        .collect();
    println!("ζ {zetas:?}\n  median pair {median:?}\n  ideal teeth {ideal:?}");
    println!("at 0.98 and 1.02 × 54,600 r/min: median {median_speed:?}, ideal {ideal_speed:?}");
    for (m, i) in median.iter().zip(&ideal) {
        assert!(m > i, "deviations must raise Kv: {m} vs {i}");
    }
    for w in median.windows(2) {
        assert!(w[1] <= w[0] + 2e-3, "Kv rises with damping: {median:?}");
    }
    const NAMES: [(&str, &str); 5] = [
        ("kv_median_zeta_0_03", "kv_ideal_zeta_0_03"),
        ("kv_median_zeta_0_05", "kv_ideal_zeta_0_05"),
        ("kv_median_zeta_0_07", "kv_ideal_zeta_0_07"),
        ("kv_median_zeta_0_10", "kv_ideal_zeta_0_10"),
        ("kv_median_zeta_0_17", "kv_ideal_zeta_0_17"),
    ];
    for (k, (m, i)) in NAMES.iter().enumerate() {
        figures.push(figure(m, median[k], "1", 2e-4));
        figures.push(figure(i, ideal[k], "1", 2e-4));
    }
    figures.push(figure("kv_median_speed_0_98", median_speed[0], "1", 2e-4));
    figures.push(figure("kv_median_speed_1_02", median_speed[1], "1", 2e-4));
    figures.push(figure("kv_ideal_speed_0_98", ideal_speed[0], "1", 2e-4));
    figures.push(figure("kv_ideal_speed_1_02", ideal_speed[1], "1", 2e-4));
    check(
        "rated_band",
        "Kv of the rated case's median grade-5 pair and of ideal teeth over ζ 0.03–0.17 and at ±2 % of 54,600 r/min",
        &figures,
    );
}
