//! The crate's single error type: every formula rejects inputs outside its validity with one of
//! these instead of returning a number nobody should trust.

/// Errors from geometry, the rating standards and the tolerance tables.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// An input is outside the range the formula (or this crate) accepts.
    #[error("{name} = {value} is outside the allowed range {range}")]
    OutOfRange {
        /// What the value is, with its unit.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// The allowed range, human readable (e.g. "[6, 12]").
        range: String,
    },
    /// The inputs are individually fine but the formula's validity condition fails.
    #[error("{formula} is not valid here: {reason}")]
    NotValid {
        /// Which formula or method (with its standard).
        formula: &'static str,
        /// Why, with the numbers.
        reason: String,
    },
    /// The gear pair cannot mesh as specified (interference, pointed teeth, contact ratio ≤ 1).
    #[error("gear geometry: {0}")]
    Geometry(String),
}

/// Result with the crate's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// Accepts `value` if finite and `lo ≤ value ≤ hi`, else an [`Error::OutOfRange`] naming both.
pub(crate) fn check_range(name: &'static str, value: f64, lo: f64, hi: f64) -> Result<f64> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(Error::OutOfRange {
            name,
            value,
            range: format!("[{lo}, {hi}]"),
        })
    }
}

/// Accepts a finite `value > 0`.
pub(crate) fn check_positive(name: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(Error::OutOfRange {
            name,
            value,
            range: "(0, ∞)".into(),
        })
    }
}
