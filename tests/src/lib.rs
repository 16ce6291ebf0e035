//! Shared helpers of the integration tests: the FMU under test and the shipped cases.

use std::path::PathBuf;

/// The GearMesh.fmu under test, opened: `$GEARMESH_FMU` if set (tests/run packages one), else
/// the one built into gearkv (unpacked into a temporary folder that goes with the `Fmu`).
pub fn open_gearmesh() -> fmi2_import::Fmu {
    gearkv::package::open_gearmesh(None)
        .unwrap_or_else(|e| panic!("GearMesh.fmu for the tests: {e}"))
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
