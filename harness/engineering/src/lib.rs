//! Gear engineering: geometry, the rating standards' formulas and the mesh excitation derived
//! from a gear drawing. Units as the standards use them (mm, µm, N, min⁻¹) unless a name says otherwise.

pub mod agma2001;
pub mod geometry;
pub mod iso1328;
pub mod iso6336;
pub mod stiffness;
