#![doc = include_str!("../README.md")]

pub mod archive;
pub mod cargo_build;
pub mod spec;

pub use archive::{documentation_html, fmu_bytes, write_atomically, PLATFORM, PLATFORM3};
pub use spec::{by_name, FmiVersion, FmuSpec, ALL, ELEMENT, GEARMESH, GEARMESH3};

/// Errors of packaging.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    ModelDescription(#[from] model_description::Error),
    #[error("writing the FMU archive: {0}")]
    Zip(#[from] zip::result::ZipError),
    #[error("{path}: {source}")]
    Io {
        path: std::path::PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("building the FMU binaries: {0}")]
    Build(String),
}
