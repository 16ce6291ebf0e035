/// A structure that cannot be assembled or solved; each names the item, the value and what is
/// allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// `item.field = value`: allowed.
    #[error("{item}.{field} = {value}: {allowed}")]
    Value {
        item: String,
        field: &'static str,
        value: f64,
        allowed: String,
    },
    /// A reference to a shaft that is not there.
    #[error("{item}: no shaft named \"{shaft}\" (shafts: {known})")]
    UnknownShaft {
        item: String,
        shaft: String,
        known: String,
    },
    /// An axial position outside a shaft.
    #[error("{item}: z = {z_m} m is outside shaft \"{shaft}\" ({start_m} … {end_m} m)")]
    OffShaft {
        item: String,
        shaft: String,
        z_m: f64,
        start_m: f64,
        end_m: f64,
    },
    /// Two items with one name.
    #[error("two items named \"{0}\"")]
    Duplicate(String),
    /// The mass matrix is not positive definite (a degree of freedom without mass or inertia).
    #[error("the mass matrix is singular at {0}: every degree of freedom needs mass or inertia")]
    SingularMass(String),
    /// The stiffness matrix is singular (a rigid-body motion is free) where a static
    /// displacement is asked for.
    #[error("the stiffness matrix is singular at {0}: hold every rigid-body motion (a bearing or a restriction)")]
    SingularStiffness(String),
    /// An eigenvalue iteration that did not converge.
    #[error("{0}: the eigenvalue iteration did not converge")]
    NoConvergence(String),
}
