#![doc = include_str!("../README.md")]

pub mod agma2001;
pub mod contact;
pub mod error;
pub mod geometry;
pub mod iso1328;
pub mod iso21940;
pub mod iso6336;
pub mod rating;
pub mod stiffness;
pub mod te;
pub mod tolerance;

pub use error::{Error, Result};

#[cfg(test)]
mod seed_comparison;

#[cfg(test)]
mod test_support {
    /// Asserts |a − b| ≤ tol, naming both values.
    pub fn close(a: f64, b: f64, tol: f64) {
        assert!((a - b).abs() <= tol, "{a} vs {b} (tol {tol})");
    }
}
