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
