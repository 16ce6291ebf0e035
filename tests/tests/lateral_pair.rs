//! Seed 002's translational–rotational 55/75 pair (harness/cases/seed002_lateral.toml): its
//! six degrees of freedom in the linearised train, and its Kv against the torsional model of
//! the same seed (multibody_55_75.toml).

use std::f64::consts::PI;

use gearkv::analysis::modal::LinearTrain;
use gearkv::case;
use gearkv::kv::kv_at;
use gearmesh_tests::reference::{check, figure};
use gearmesh_tests::{case_path, open_gearmesh};

fn train(file: &str, set: &[&str]) -> (LinearTrain, gearkv::case::LoadedCase) {
    let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
    let c = case::load(Some(&case_path(file)), &set).unwrap();
    let fmu = open_gearmesh();
    let rpm = c.case.operating.pinion_speed_rpm;
    let (plan, _) = gearkv::case_run::case_plan(&fmu, &c, rpm).unwrap();
    (LinearTrain::of(&plan).unwrap(), c)
}

/// The free pair has the seed's six degrees of freedom: one rigid-body mode and five elastic
/// ones. Without friction in the linear model, x of each gear is its bearing alone
/// (√(k/m)/2π); bearings a million times stiffer leave the torsional model's mesh mode
/// √(k_mean/m_e)/2π.
#[test]
fn six_degrees_of_freedom_and_the_rigid_bearing_limit() {
    let free = ["drivetrain.drive=\"constant_torque\""];
    let (t, c) = train("seed002_lateral.toml", &free);
    assert_eq!(t.dofs.len(), 6, "{:?}", t.dofs);
    assert_eq!(t.rigid_body_modes(), 1);
    let modes = t.natural_frequencies_hz();
    assert_eq!(modes.len(), 5, "{modes:?}");
    check(
        "seed002_modes",
        "gearkv modes on harness/cases/seed002_lateral.toml, the free pair (drivetrain.drive = constant_torque)",
        &[
            figure("mode1_hz", modes[0], "Hz", 1e-6),
            figure("mode2_hz", modes[1], "Hz", 1e-6),
            figure("mode3_hz", modes[2], "Hz", 1e-6),
            figure("mode4_hz", modes[3], "Hz", 1e-6),
            figure("mode5_hz", modes[4], "Hz", 1e-6),
        ],
    );
    let resolved = c.resolve().unwrap();
    let get = |n: &str| resolved.params.get_real(n).unwrap();
    for (k, m) in [("bearing1_kx", "m1"), ("bearing2_kx", "m2")] {
        let f = (get(k) / get(m)).sqrt() / (2.0 * PI);
        assert!(
            modes.iter().any(|x| (x - f).abs() < 1e-9 * f),
            "{k}/{m}: {f} Hz not in {modes:?}"
        );
    }
    let stiff = [
        "drivetrain.drive=\"constant_torque\"",
        "supports.pinion_bearing.stiffness_y_n_per_m=6e13",
        "supports.gear_bearing.stiffness_y_n_per_m=6e13",
    ];
    let (t, c) = train("seed002_lateral.toml", &stiff);
    let n = c.resolve().unwrap().nominal;
    let torsional = (n.k_mean_n_per_m / n.equivalent_mass_kg).sqrt() / (2.0 * PI);
    let mesh = t
        .modes()
        .into_iter()
        .max_by(|a, b| {
            let e = |m: &gearkv::analysis::modal::Mode| m.strain_energy[0];
            e(a).total_cmp(&e(b))
        })
        .unwrap();
    println!(
        "mesh mode {:.3} Hz on rigid bearings, torsional {torsional:.3} Hz",
        mesh.frequency_hz
    );
    assert!(
        (mesh.frequency_hz - torsional).abs() < 1e-5 * torsional,
        "{} Hz vs {torsional} Hz",
        mesh.frequency_hz
    );
}

/// Kv of the pair on its bearings is below the torsional model's (seed 003: a torsional-only
/// model overestimates Kv; here the bearings' compliance in series with the mesh softens
/// it); the flank friction, jumping at the pitch point, adds excitation.
#[test]
fn the_lateral_model_lowers_kv_and_friction_raises_it() {
    let fmu = open_gearmesh();
    let kv = |file: &str, set: &[&str]| {
        let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
        let c = case::load(Some(&case_path(file)), &set).unwrap();
        let (r, _) = kv_at(&fmu, &c, 800.0).unwrap();
        assert!(r.steady, "{file} {set:?}");
        r
    };
    let torsional = kv("multibody_55_75.toml", &[]);
    let lateral = kv("seed002_lateral.toml", &["friction.coefficient=0"]);
    let friction = kv("seed002_lateral.toml", &[]);
    println!(
        "Kv at 800 r/min: torsional {:.4}, lateral {:.4}, lateral with friction {:.4}",
        torsional.kv, lateral.kv, friction.kv
    );
    assert!(lateral.kv < torsional.kv);
    assert!(friction.kv > lateral.kv);
    check(
        "seed002_lateral",
        "gearkv kv on harness/cases/seed002_lateral.toml at 800 r/min (and multibody_55_75.toml, torsional)",
        &[
            figure("kv_torsional", torsional.kv, "1", 1e-4),
            figure("kv_lateral", lateral.kv, "1", 1e-4),
            figure("kv_lateral_friction", friction.kv, "1", 1e-4),
        ],
    );
}
