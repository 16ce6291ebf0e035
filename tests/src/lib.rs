//! Shared helpers of the integration tests: the FMU under test and the shipped cases.

use std::path::PathBuf;

/// Path of a GearMesh.fmu built from this workspace (see `gearkv::package::fmu_for_tests`).
pub fn gearmesh_fmu() -> PathBuf {
    gearkv::package::fmu_for_tests().unwrap_or_else(|e| panic!("GearMesh.fmu for the tests: {e}"))
}

/// The opened FMU.
pub fn open_gearmesh() -> fmi2_import::Fmu {
    fmi2_import::Fmu::open(gearmesh_fmu()).expect("GearMesh.fmu opens")
}

/// A case shipped in harness/cases/.
pub fn case_path(name: &str) -> PathBuf {
    gearkv::package::workspace_root()
        .join("harness")
        .join("cases")
        .join(name)
}
