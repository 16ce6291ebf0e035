#![doc = include_str!("../README.md")]

use std::path::PathBuf;

/// The GearMesh.fmu under test, opened: `$GEARMESH_FMU` if set (tests/run packages one), else
/// the one built into gearkv (unpacked into a temporary folder that goes with the `Fmu`).
pub fn open_gearmesh() -> fmi_import::Fmu {
    gearkv::package::open_gearmesh(None)
        .unwrap_or_else(|e| panic!("GearMesh.fmu for the tests: {e}"))
}

/// The built-in rated pair on the lumped law with the mesh-periodic grade TE (every grade-5
/// tolerance of ISO 1328-1:1995 at its limit on every tooth), plus `sets`: the configuration
/// of tests whose statement is about a single-DOF mesh with a periodic excitation (the seed's
/// eq. 9, the linearised train), not about a drawn pair or the tolerances, so it keeps the
/// 1995 edition's values its references were pinned with.
pub fn lumped_grade_case(sets: &[&str]) -> gearkv::case::LoadedCase {
    let mut all = vec![
        "mesh.law=lumped".to_string(),
        "te.model=grade".to_string(),
        "material.iso1328_edition=1995".to_string(),
    ];
    all.extend(sets.iter().map(|s| s.to_string()));
    gearkv::case::load(None, &all).unwrap_or_else(|e| panic!("{e}"))
}

/// The workspace root.
pub fn workspace_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ sits in the workspace")
        .to_path_buf()
}

/// A case shipped in harness/cases/.
pub fn case_path(name: &str) -> PathBuf {
    workspace_root().join("harness").join("cases").join(name)
}

/// Stored reference results (tests/reference/<name>.json), as the Modelica Reference FMUs keep
/// a reference trajectory per model: each figure with its value, its tolerance and its unit.
/// A run is compared with them; `GEARMESH_BLESS=1` rewrites the values (keeping the
/// tolerances) when a change of a figure is intended — commit the new file with the change.
pub mod reference {
    use std::collections::BTreeMap;
    use std::path::PathBuf;

    use serde_json::{json, Value};

    /// A computed figure: name, value, unit, and the tolerance a new reference file gets.
    pub struct Figure {
        pub name: &'static str,
        pub value: f64,
        pub unit: &'static str,
        /// Relative tolerance (of the reference value's magnitude).
        pub relative: f64,
    }

    pub fn figure(name: &'static str, value: f64, unit: &'static str, relative: f64) -> Figure {
        Figure {
            name,
            value,
            unit,
            relative,
        }
    }

    fn path(name: &str) -> PathBuf {
        super::workspace_root()
            .join("tests")
            .join("reference")
            .join(format!("{name}.json"))
    }

    /// Compares `figures` with the reference `name`; panics listing every figure off its
    /// reference (or missing from it).
    pub fn check(name: &str, what: &str, figures: &[Figure]) {
        let p = path(name);
        if std::env::var_os("GEARMESH_BLESS").is_some_and(|v| v == "1") {
            let old: BTreeMap<String, Value> = std::fs::read_to_string(&p)
                .ok()
                .and_then(|t| serde_json::from_str::<Value>(&t).ok())
                .and_then(|v| serde_json::from_value(v["figures"].clone()).ok())
                .unwrap_or_default();
            let mut out = serde_json::Map::new();
            for f in figures {
                let rel = old
                    .get(f.name)
                    .and_then(|o| o["relative_tolerance"].as_f64())
                    .unwrap_or(f.relative);
                out.insert(
                    f.name.into(),
                    json!({ "value": f.value, "unit": f.unit, "relative_tolerance": rel }),
                );
            }
            let doc = json!({ "what": what, "figures": out });
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(&p, serde_json::to_string_pretty(&doc).unwrap() + "\n").unwrap();
            eprintln!("blessed {}", p.display());
            return;
        }
        let text = std::fs::read_to_string(&p).unwrap_or_else(|e| {
            panic!(
                "{}: {e} (create it with GEARMESH_BLESS=1 cargo test --release -p gearmesh-tests)",
                p.display()
            )
        });
        let doc: Value = serde_json::from_str(&text).expect("reference JSON");
        let mut off = Vec::new();
        for f in figures {
            let r = &doc["figures"][f.name];
            let (Some(v), Some(rel)) = (r["value"].as_f64(), r["relative_tolerance"].as_f64())
            else {
                off.push(format!(
                    "{}: not in the reference (computed {})",
                    f.name, f.value
                ));
                continue;
            };
            let tol = rel * v.abs().max(f64::MIN_POSITIVE);
            let ok = (f.value - v).abs() <= tol;
            println!(
                "{name}.{}: {} {} (reference {v} ± {tol:.3e}) {}",
                f.name,
                f.value,
                f.unit,
                if ok { "ok" } else { "OFF" }
            );
            if !ok {
                off.push(format!(
                    "{}: {} {} differs from the reference {v} by more than {tol:.3e}",
                    f.name, f.value, f.unit
                ));
            }
        }
        assert!(
            off.is_empty(),
            "{} differs from its reference ({}):\n  {}\n(if intended: GEARMESH_BLESS=1, and commit the file)",
            name,
            p.display(),
            off.join("\n  ")
        );
    }
}
