#![doc = include_str!("../README.md")]

pub mod fmi3;
mod guid;
mod table;
mod xml;

pub mod units;

pub mod element;
pub mod gearmesh;

pub use fmi3::write_model_description3;
pub use guid::guid_of;
pub use table::{
    Capabilities, Causality, DefaultExperiment, Initial, ModelInfo, Start, Unit, VarDef, VarRef,
    VarType, Variability, VariableTable, SLAVE_LOG_CATEGORIES,
};
pub use xml::write_model_description;

/// Errors of this crate.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The XML serializer failed.
    #[error("writing modelDescription.xml: {0}")]
    Xml(#[from] quick_xml::SeError),
    /// A table breaks one of FMI 2.0's rules.
    #[error("variable table of {model}: {reason}")]
    Table { model: String, reason: String },
}
