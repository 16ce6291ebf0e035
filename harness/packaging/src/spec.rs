//! The FMUs this workspace builds.

use model_description::VariableTable;

/// The FMI version an archive is written for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    V2,
    V3,
}

/// An FMU of this workspace: its variable table, the FMI version and archive name, the cargo
/// package of its cdylib (which exports both FMI 2.0 and FMI 3.0), and the HTML that explains
/// its physics and conventions.
pub struct FmuSpec {
    pub table: VariableTable,
    pub fmi: FmiVersion,
    /// The archive's stem (GearMesh3 → GearMesh3.fmu).
    pub archive: &'static str,
    pub cargo_package: &'static str,
    pub lib_name: &'static str,
    pub overview_html: &'static str,
}

impl FmuSpec {
    /// The modelIdentifier (the binary's name inside the archive).
    pub fn identifier(&self) -> &'static str {
        self.table.info.model_identifier
    }
    /// The archive's file name, `<archive>.fmu`.
    pub fn file_name(&self) -> String {
        format!("{}.fmu", self.archive)
    }
}

/// GearMesh.fmu.
pub const GEARMESH: FmuSpec = FmuSpec {
    table: model_description::gearmesh::TABLE,
    fmi: FmiVersion::V2,
    archive: "GearMesh",
    cargo_package: "gearmesh-fmu",
    lib_name: "gearmesh_fmu",
    overview_html: include_str!("../../../fmu/doc/overview.html"),
};

/// Element.fmu: one drivetrain element (motor, PI motor, shaft, inertia, torque source), so
/// that a system plan's in-process elements run as FMUs in other tools.
pub const ELEMENT: FmuSpec = FmuSpec {
    table: model_description::element::TABLE,
    fmi: FmiVersion::V2,
    archive: "Element",
    cargo_package: "element-fmu",
    lib_name: "element_fmu",
    overview_html: include_str!("../../../fmu/element/doc/overview.html"),
};

/// GearMesh3.fmu: GearMesh as an FMI 3.0 co-simulation FMU (the same binary and variable
/// table; arrays sized by structural parameters).
pub const GEARMESH3: FmuSpec = FmuSpec {
    fmi: FmiVersion::V3,
    archive: "GearMesh3",
    ..GEARMESH
};

/// Every FMU this workspace builds.
pub const ALL: [&FmuSpec; 3] = [&GEARMESH, &GEARMESH3, &ELEMENT];

/// The FMU spec whose archive stem is `name` (case-insensitive: gearmesh, gearmesh3, element).
pub fn by_name(name: &str) -> Option<&'static FmuSpec> {
    ALL.into_iter()
        .find(|s| s.archive.eq_ignore_ascii_case(name))
}
