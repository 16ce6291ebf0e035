//! One version everywhere: the workspace's crates, the FMUs' modelDescription.xml, the
//! gearkv_fmpy package and the gearmesh wheel (which takes gearkv's version from Cargo).

fn quoted_after(text: &str, key: &str) -> String {
    let line = text
        .lines()
        .find(|l| l.trim_start().starts_with(key))
        .unwrap_or_else(|| panic!("no {key} line"));
    line.split('"').nth(1).unwrap().to_string()
}

#[test]
fn every_artefact_carries_the_workspace_version() {
    let version = env!("CARGO_PKG_VERSION");
    let root = gearmesh_tests::workspace_root();
    let read = |p: &str| std::fs::read_to_string(root.join(p)).unwrap();
    let fmu = gearmesh_tests::open_gearmesh();
    assert_eq!(fmu.model_description().version.as_deref(), Some(version));
    let element = gearkv::package::open_embedded(&gearkv::package::ELEMENT).unwrap();
    assert_eq!(
        element.model_description().version.as_deref(),
        Some(version)
    );
    assert_eq!(
        quoted_after(&read("harness/fmpy/pyproject.toml"), "version ="),
        version
    );
    assert_eq!(
        quoted_after(
            &read("harness/fmpy/gearkv_fmpy/__init__.py"),
            "__version__ ="
        ),
        version
    );
    let wheel = read("pyproject.toml");
    assert!(
        wheel.contains("dynamic = [\"version\"]"),
        "the wheel must take gearkv's version"
    );
    assert!(wheel.contains("manifest-path = \"harness/Cargo.toml\""));
}
