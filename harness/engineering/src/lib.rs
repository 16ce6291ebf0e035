//! Gear engineering: geometry, the rating standards' formulas and the mesh excitation derived
//! from a gear drawing. Units as the standards use them (mm, µm, N, min⁻¹) unless a name says otherwise.
//!
//! Layers: [`geometry`] (the drawing), [`iso1328`] (tolerances), [`iso6336`] (stiffness, Methods B
//! and C), [`agma2001`], and [`rating`], which runs them all for one operating point;
//! [`tolerance`] draws the deviations of pairs made to a grade.
//! Every formula returns [`Error`] outside its validity rather than a number.

pub mod agma2001;
pub mod contact;
pub mod error;
pub mod geometry;
pub mod iso1328;
pub mod iso6336;
pub mod rating;
pub mod stiffness;
pub mod te;
pub mod tolerance;

pub use error::{Error, Result};

#[cfg(test)]
mod seed_comparison;
