//! The two-stage helical EV gearbox of the multibody-gearbox seed (seed 003,
//! harness/cases/ev_gearbox.toml): the shapes the seed reports, on our model.

use gearkv::case;
use gearkv::case_run::simulate;
use gearkv::kv::kv_at_mesh;
use gearkv::spectrum::{amplitude_spectrum, peak_between};
use gearmesh_tests::reference::{check, figure};
use gearmesh_tests::{case_path, open_gearmesh};

/// The seed's first pitch-error scenario on the input pinion: a 15 µm sinusoid plus ±5 µm
/// random (seeded).
const ERRORS: [&str; 2] = ["te.pitch_sinusoid_um=15", "te.pitch_random_um=5"];

fn ev(set: &[String]) -> gearkv::case::LoadedCase {
    case::load(Some(&case_path("ev_gearbox.toml")), set).unwrap()
}

/// Kv of both meshes at input speed `rpm` with overrides `set`.
fn kv_both(fmu: &fmi_import::Fmu, set: &[String], rpm: f64) -> [f64; 2] {
    let c = ev(set);
    [0, 1].map(|m| {
        let r = kv_at_mesh(fmu, &c, rpm, m).unwrap();
        assert!(r.steady, "mesh {} at {rpm} r/min, {set:?}", m + 1);
        r.kv
    })
}

/// At 3,500 r/min, the seed's lowest-Kv speed, off resonance: Kv of both meshes falls with the
/// input torque (50, 80, 120, 160 N·m, the seed's table 3) — with a TE that does not grow
/// with load the dynamic force does not grow as the static one does.
#[test]
fn kv_falls_with_torque_off_resonance() {
    let fmu = open_gearmesh();
    let kv: Vec<[f64; 2]> = [50.0, 80.0, 120.0, 160.0]
        .iter()
        .map(|t| kv_both(&fmu, &[format!("operating.pinion_torque_nm={t}")], 3500.0))
        .collect();
    println!("Kv at 3,500 r/min for 50, 80, 120, 160 N·m: {kv:?}");
    for m in 0..2 {
        for w in kv.windows(2) {
            assert!(w[1][m] < w[0][m], "mesh {}: {kv:?}", m + 1);
        }
    }
    let torsional = kv_both(&fmu, &["simulation.lateral_dofs=false".into()], 3500.0);
    check(
        "ev_gearbox",
        "gearkv kv on harness/cases/ev_gearbox.toml at 3,500 r/min, 50 and 160 N·m, with lateral DOFs and torsional-only",
        &[
            figure("kv_mesh1_50nm", kv[0][0], "1", 1e-4),
            figure("kv_mesh2_50nm", kv[0][1], "1", 1e-4),
            figure("kv_mesh1_160nm", kv[3][0], "1", 1e-4),
            figure("kv_mesh2_160nm", kv[3][1], "1", 1e-4),
            figure("kv_mesh1_50nm_torsional", torsional[0], "1", 1e-4),
            figure("kv_mesh2_50nm_torsional", torsional[1], "1", 1e-4),
        ],
    );
}

/// Over the upper speed range (where the input mesh approaches the gearbox's modes) the
/// lateral model's highest Kv is below the torsional-only model's (seed 003, Fig. 10: part of
/// the energy goes into the supports), and the seed's pitch errors on the input pinion
/// (a 15 µm sinusoid plus ±5 µm random, seeded) raise it.
#[test]
fn lateral_dofs_lower_the_peak_and_pitch_errors_raise_it() {
    let fmu = open_gearmesh();
    let speeds = [12_000.0, 14_000.0, 16_000.0, 18_000.0];
    let peak = |set: &[String]| -> f64 {
        let c = ev(set);
        gearkv::sweep::parallel(&fmu, &c, &speeds, &indicatif::ProgressBar::hidden())
            .unwrap()
            .iter()
            .map(|r| r.kv)
            .fold(f64::MIN, f64::max)
    };
    let lateral = peak(&[]);
    let torsional = peak(&["simulation.lateral_dofs=false".into()]);
    let errors = peak(&ERRORS.map(String::from));
    println!(
        "highest Kv of mesh 1 over 12,000-18,000 r/min: lateral {lateral:.4}, torsional {torsional:.4}, lateral with pitch errors {errors:.4}"
    );
    assert!(lateral < torsional);
    assert!(errors > lateral);
    check(
        "ev_gearbox_peaks",
        "highest Kv of mesh 1 of harness/cases/ev_gearbox.toml at 12,000, 14,000, 16,000, 18,000 r/min, 50 N·m",
        &[
            figure("kv_peak_lateral", lateral, "1", 1e-4),
            figure("kv_peak_torsional", torsional, "1", 1e-4),
            figure("kv_peak_lateral_pitch_errors", errors, "1", 1e-4),
        ],
    );
}

/// The pitch errors add lines at the input shaft's orders to the input mesh's dynamic TE
/// (seed 003, Figs. 21–22): at 3,500 r/min the first three shaft orders carry over ten times
/// the amplitude they have without errors.
#[test]
fn pitch_errors_add_shaft_orders_to_the_dynamic_te() {
    let fmu = open_gearmesh();
    let shaft_hz = 3500.0 / 60.0;
    let orders = |set: &[String]| -> Vec<f64> {
        let (samples, h) = simulate(&fmu, &ev(set), 1.0).unwrap();
        let dte: Vec<f64> = samples
            .iter()
            .filter(|s| s.t > 0.5)
            .map(|s| s.dte)
            .collect();
        let lines = amplitude_spectrum(&dte, h);
        (1..=3)
            .map(|k| {
                let f = k as f64 * shaft_hz;
                peak_between(&lines, f - 3.0, f + 3.0).unwrap().amplitude
            })
            .collect()
    };
    let clean = orders(&[]);
    let errors = orders(&ERRORS.map(String::from));
    println!("DTE at shaft orders 1-3, m: without errors {clean:?}, with {errors:?}");
    for k in 0..3 {
        assert!(
            errors[k] > 10.0 * clean[k],
            "order {}: {errors:?} vs {clean:?}",
            k + 1
        );
    }
}

/// A tolerance study of the gearbox draws every mesh at its stage's grade, each mesh from its
/// own seed (`mesh_seed`), and meters every mesh: a result per sample and mesh, mesh 2's pair
/// the stage-2 pair case's `te.sample = { seed = mesh_seed(seed, 1), index }`.
#[test]
fn a_tolerance_study_draws_and_meters_every_mesh() {
    use gearkv::study::{mesh_seed, summarize, Design, Sampling, Study};
    let fmu = open_gearmesh();
    let c = ev(&[]);
    let study = Study::new(&c, Design::new(4, 2, Sampling::Random).unwrap()).unwrap();
    assert_eq!(study.meshes(), 2);
    let results = study
        .run_all(&fmu, &[3_500.0], &indicatif::ProgressBar::hidden())
        .unwrap();
    assert_eq!(results.len(), 4);
    for r in &results {
        assert!(r.result.steady, "{r:?}");
        assert_eq!(r.input_speed_rpm, 3_500.0);
        let teeth = [22, 65, 27, 78];
        let (z1, z2) = (
            teeth[2 * (r.mesh_number - 1)],
            teeth[2 * (r.mesh_number - 1) + 1],
        );
        assert_eq!(r.pair.single_pitch_pinion_um.len(), z1);
        assert_eq!(r.pair.single_pitch_wheel_um.len(), z2);
        assert_eq!(r.pair.seed, mesh_seed(4, r.mesh_number - 1));
    }
    // Mesh 2 of sample 1 is the stage-2 case's drawn pair: the same Kv from a train whose
    // stage 2 names it and whose stage 1 takes sample 1's mesh-1 pair.
    let pairs = study.pairs(1).unwrap();
    let mut named = c.clone();
    named.case.stage[0].set.extend([
        "te.model=\"tolerance_sample\"".to_string(),
        format!("te.sample={{ seed = {}, index = 1 }}", mesh_seed(4, 1)),
    ]);
    named.case.te.model = gearkv::case::TeSource::ToleranceSample;
    named.case.te.sample = Some(gearkv::case::SampleSpec {
        seed: 4,
        index: 1,
        samples: None,
        sampling: Sampling::Random,
    });
    let direct = kv_at_mesh(&fmu, &named, 3_500.0, 1).unwrap();
    let studied = results
        .iter()
        .find(|r| r.sample == 1 && r.mesh_number == 2)
        .unwrap();
    assert_eq!(direct.kv, studied.result.kv);
    assert_eq!(pairs[1], studied.pair);
    let summary = summarize(&results);
    assert_eq!(
        summary
            .iter()
            .map(|s| (s.mesh, s.samples))
            .collect::<Vec<_>>(),
        [(1, 2), (2, 2)]
    );
}
