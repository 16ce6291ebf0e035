#![doc = include_str!("../README.md")]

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
