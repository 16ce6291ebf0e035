//! The FMUs this workspace builds.

use model_description::VariableTable;

/// An FMU of this workspace: its variable table, the cargo package of its cdylib, and the HTML
/// that explains its physics and conventions.
pub struct FmuSpec {
    pub table: VariableTable,
    pub cargo_package: &'static str,
    pub lib_name: &'static str,
    pub overview_html: &'static str,
}

impl FmuSpec {
    /// The modelIdentifier, which is also the archive's stem (GearMesh → GearMesh.fmu).
    pub fn identifier(&self) -> &'static str {
        self.table.info.model_identifier
    }
}

/// GearMesh.fmu.
pub const GEARMESH: FmuSpec = FmuSpec {
    table: model_description::gearmesh::TABLE,
    cargo_package: "gearmesh-fmu",
    lib_name: "gearmesh_fmu",
    overview_html: include_str!("../../../fmu/doc/overview.html"),
};

/// Element.fmu: one drivetrain element (motor, PI motor, shaft, inertia, torque source), so
/// that a system plan's in-process elements run as FMUs in other tools.
pub const ELEMENT: FmuSpec = FmuSpec {
    table: model_description::element::TABLE,
    cargo_package: "element-fmu",
    lib_name: "element_fmu",
    overview_html: include_str!("../../../fmu/element/doc/overview.html"),
};

/// Every FMU this workspace builds.
pub const ALL: [&FmuSpec; 2] = [&GEARMESH, &ELEMENT];

/// The FMU spec whose model identifier is `name` (case-insensitive).
pub fn by_name(name: &str) -> Option<&'static FmuSpec> {
    ALL.into_iter()
        .find(|s| s.identifier().eq_ignore_ascii_case(name))
}
