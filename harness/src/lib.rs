#![doc = include_str!("../README.md")]

pub mod analysis;
pub mod campbell;
pub mod case;
pub mod case_run;
pub mod cli;
pub mod kv;
pub mod package;
pub mod plan;
pub mod plot;
pub mod report;
pub mod sample_table;
pub mod sensitivity;
pub mod spectrum;
pub mod stability;
pub mod standards;
pub mod study;
pub mod sweep;
pub mod system_structure;
pub mod table;

use std::path::{Path, PathBuf};

/// Errors of the harness.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error(transparent)]
    Packaging(#[from] fmu_packaging::Error),
    #[error(transparent)]
    ModelDescription(#[from] model_description::Error),
    #[error("writing the FMU archive: {0}")]
    Zip(#[from] zip::result::ZipError),
    #[error(transparent)]
    Fmi(#[from] fmi_import::Error),
    #[error(transparent)]
    Case(#[from] case::CaseError),
    #[error("co-simulation: {0}")]
    Coupling(String),
    #[error(transparent)]
    Engine(#[from] cosim_engine::Error),
    /// The gearbox's shaft–bearing structure (`[structure]`) cannot be assembled or solved.
    #[error("structure: {0}")]
    Structure(#[from] gear_structure::Error),
    /// A periodic orbit could not be set up or found (`analysis::shooting`,
    /// `analysis::continuation`).
    #[error("shooting: {0}")]
    Shooting(String),
    /// A run reached its wall-clock limit.
    #[error("{0}")]
    WallLimit(String),
    #[error("{0}")]
    Usage(String),
    #[error("gear engineering: {0}")]
    Engineering(#[from] gear_engineering::Error),
    #[error("plotting {}: {message}", path.display())]
    Plot { path: PathBuf, message: String },
    /// A `gearkv report` section whose command failed.
    #[error("report section {section}: `{command}` failed: {message}")]
    Report {
        section: String,
        command: String,
        message: String,
    },
}

impl Error {
    pub fn io(path: &Path, source: std::io::Error) -> Self {
        Self::Io {
            path: path.to_path_buf(),
            source,
        }
    }
}
