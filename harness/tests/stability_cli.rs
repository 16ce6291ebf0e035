//! `gearkv stability`: the rated pair's principal parametric tongue, and clear errors.

use std::process::Command;

fn gearkv(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_gearkv"))
        .args(args)
        .output()
        .expect("gearkv runs");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The rated pair's map: at light damping an unstable band around fm = 2·fe (the principal
/// parametric resonance of the mesh mode), narrowing as ζ rises and closed at ζ = 0.1.
#[test]
fn the_rated_pair_has_its_principal_tongue_around_twice_the_mesh_mode() {
    let (ok, out, err) = gearkv(&[
        "stability",
        "--from",
        "40000",
        "--to",
        "65000",
        "--points",
        "101",
        "--zeta",
        "0.01,0.03,0.1",
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let twice = v["twice_mode_rpm"].as_f64().unwrap();
    let fe = v["mesh_mode_hz"].as_f64().unwrap();
    // fm = z1·n/60 = 2·fe on the 20-tooth pinion.
    assert!((twice - 2.0 * fe * 60.0 / 20.0).abs() < 1e-6 * twice);
    let rows = v["rows"].as_array().unwrap();
    let bands = |i: usize| rows[i]["unstable_bands"].as_array().unwrap().clone();
    let width =
        |b: &serde_json::Value| b["to_rpm"].as_f64().unwrap() - b["from_rpm"].as_f64().unwrap();
    let light = bands(0);
    assert_eq!(light.len(), 1, "{light:?}");
    let (from, to) = (
        light[0]["from_rpm"].as_f64().unwrap(),
        light[0]["to_rpm"].as_f64().unwrap(),
    );
    assert!(from < twice && twice < to, "{from}–{to} around {twice}");
    let medium = bands(1);
    assert_eq!(medium.len(), 1, "{medium:?}");
    assert!(width(&medium[0]) < width(&light[0]));
    assert!(medium[0]["max_modulus"].as_f64() < light[0]["max_modulus"].as_f64());
    assert!(
        bands(2).is_empty(),
        "ζ 0.1 closes the tongue: {:?}",
        bands(2)
    );
    // The operating point (54,600 r/min at the case's ζ 0.05) is reported with its period.
    let op = &v["operating_point"]["floquet"];
    let period = op["period_s"].as_f64().unwrap();
    assert!(
        (period - 1.0 / 18_200.0).abs() < 1e-12,
        "one mesh period: {period}"
    );
}

#[test]
fn bad_stability_arguments_are_refused() {
    for (args, expected) in [
        (
            vec!["--zeta", "1.5"],
            "--zeta 1.5: a mesh damping ratio must be in [0, 1]",
        ),
        (
            vec!["--from", "9000", "--to", "8000"],
            "--from 9000 --to 8000",
        ),
        (vec!["--points", "1"], "--points 1"),
        (vec!["--plot", "x.png"], "PNG is not available"),
    ] {
        let mut a = vec!["stability"];
        a.extend(args.iter());
        let (ok, _, err) = gearkv(&a);
        assert!(!ok && err.contains(expected), "{a:?}: {err}");
    }
    let (ok, _, err) = gearkv(&["stability", "--case", "two_stage_demo", "--zeta", "0.02"]);
    assert!(
        !ok && err.contains("stages keep their own mesh damping ratios"),
        "{err}"
    );
}

#[test]
fn a_train_has_one_row_at_its_own_damping() {
    let (ok, out, err) = gearkv(&[
        "stability",
        "--case",
        "two_stage_demo",
        "--points",
        "5",
        "--json",
    ]);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["rows"].as_array().unwrap().len(), 1);
    assert_eq!(v["rows"][0]["max_modulus"].as_array().unwrap().len(), 5);
}

/// The time-marched nonlinear model agrees with the linear map: ideal teeth at ζ 0.03 give a
/// large Kv at the middle of the map's unstable band and an ordinary one just outside it on
/// both sides.
#[test]
fn the_time_marched_kv_jumps_inside_the_unstable_band_only() {
    let set = ["--set", "te.model=none", "--set", "mesh.damping_ratio=0.03"];
    let mut args = vec![
        "stability",
        "--from",
        "40000",
        "--to",
        "65000",
        "--points",
        "101",
        "--zeta",
        "0.03",
        "--json",
    ];
    args.extend(set);
    let (ok, out, err) = gearkv(&args);
    assert!(ok, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let band = &v["rows"][0]["unstable_bands"][0];
    let (from, to) = (
        band["from_rpm"].as_f64().unwrap(),
        band["to_rpm"].as_f64().unwrap(),
    );
    let kv = |rpm: f64| {
        let speed = format!("{rpm:.0}");
        let mut a = vec!["kv", "--json", "--population", "0", "--speed", &speed];
        a.extend(set);
        let (ok, out, err) = gearkv(&a);
        assert!(ok, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        v["kv"].as_f64().unwrap()
    };
    let width = to - from;
    let inside = kv(0.5 * (from + to));
    let below = kv(from - 0.25 * width);
    let above = kv(to + 0.25 * width);
    assert!(
        inside > 1.4 * below.max(above),
        "band {from:.0}–{to:.0}: Kv {inside:.4} inside, {below:.4} below, {above:.4} above"
    );
}

/// The tongue moves with the calibrated mesh mode (`inertia.natural_frequency_hz`).
#[test]
fn the_tongue_moves_with_the_calibrated_mesh_mode() {
    let band_of = |fe: &str| {
        let set = format!("inertia.natural_frequency_hz={fe}");
        let (ok, out, err) = gearkv(&[
            "stability",
            "--from",
            "40000",
            "--to",
            "70000",
            "--points",
            "121",
            "--zeta",
            "0.01",
            "--set",
            &set,
            "--json",
        ]);
        assert!(ok, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let b = &v["rows"][0]["unstable_bands"][0];
        (
            v["twice_mode_rpm"].as_f64().unwrap(),
            0.5 * (b["from_rpm"].as_f64().unwrap() + b["to_rpm"].as_f64().unwrap()),
        )
    };
    let (twice, centre) = band_of("9002.7");
    let (twice_up, centre_up) = band_of("9903");
    assert!(
        (twice_up / twice - 1.1).abs() < 0.01,
        "{twice} → {twice_up}"
    );
    assert!(
        (centre_up / centre - 1.1).abs() < 0.03,
        "{centre} → {centre_up}"
    );
}
