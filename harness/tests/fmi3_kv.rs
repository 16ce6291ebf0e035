//! gearkv runs GearMesh3.fmu (FMI 3.0) as it runs GearMesh.fmu (FMI 2.0): `--fmu` takes
//! either, and the Kv results agree to the last bit (the input derivatives reach the FMI 3.0
//! FMU through its `der(u)` inputs).

use std::process::Command;

fn gearkv(args: &[&str]) -> serde_json::Value {
    let out = Command::new(env!("CARGO_BIN_EXE_gearkv"))
        .args(args)
        .env_remove("GEARMESH_FMU")
        .output()
        .expect("gearkv runs");
    assert!(
        out.status.success(),
        "gearkv {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON")
}

#[test]
fn fmi3_and_fmi2_give_the_same_kv() {
    let dir = tempfile::tempdir().unwrap();
    let fmu3 = dir.path().join("GearMesh3.fmu");
    let out = Command::new(env!("CARGO_BIN_EXE_gearkv"))
        .args([
            "fmu",
            "--model",
            "gearmesh3",
            "--out",
            fmu3.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let fmu3 = fmu3.to_str().unwrap();
    // The rated pair (port shafts with interpolated far-end inputs) and the two-stage train.
    let train = concat!(env!("CARGO_MANIFEST_DIR"), "/cases/two_stage_demo.toml");
    for case in [&[][..], &["--case", train][..]] {
        let two = gearkv(&[&["kv", "--json"], case].concat());
        let three = gearkv(&[&["kv", "--json", "--fmu", fmu3], case].concat());
        assert_eq!(three, two, "case {case:?}");
    }
}
