//! Packaging the workspace's FMUs: a build concern, not a CLI one.
//!
//! - [`spec`]: which FMUs the workspace builds (variable table, cargo package, documentation);
//! - [`archive`]: the `.fmu` archive (modelDescription.xml from the table, the binary, the
//!   generated documentation) from a shared library's bytes;
//! - [`cargo_build`]: builds the cdylibs with cargo into a target folder of their own. gearkv's
//!   build script calls it, so the FMUs are compiled and packaged when gearkv is, and the
//!   gearkv binary carries them (no cargo at run time).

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
