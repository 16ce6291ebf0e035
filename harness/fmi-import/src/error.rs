//! The crate's one error type: every variant names the file or function and the cause.

use std::path::PathBuf;

use crate::log::{fmt_records, LogRecord, Status};

/// Everything that can go wrong while importing or driving an FMU.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// Reading or unpacking a file failed.
    #[error("{}: {source}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// An I/O error with no file to name (creating the temporary directory).
    #[error("I/O error: {0}")]
    TempDir(#[from] std::io::Error),
    /// The file is not a zip archive (or a corrupt one).
    #[error("{}: not an FMU: not a zip archive ({source})", path.display())]
    NotZip {
        path: PathBuf,
        #[source]
        source: zip::result::ZipError,
    },
    /// The archive has no `modelDescription.xml` at its root.
    #[error("{}: no modelDescription.xml at the root of the archive", path.display())]
    NoModelDescription { path: PathBuf },
    /// modelDescription.xml is not well-formed or does not fit the FMI 2.0 schema.
    #[error("{file}: XML error at line {line}, column {column}: {message}")]
    Xml {
        file: String,
        line: usize,
        column: usize,
        message: String,
    },
    /// `fmiVersion` is not "2.0" (an FMI 1.0 or 3.0 FMU).
    #[error("{file}: fmiVersion is \"{found}\"; only FMI 2.0 is supported")]
    UnsupportedVersion { file: String, found: String },
    /// The FMU supports model exchange only.
    #[error("{file}: no <CoSimulation> element: a model-exchange-only FMU cannot be co-simulated")]
    NotCoSimulation { file: String },
    /// The model description breaks an FMI 2.0 rule this importer relies on.
    #[error("{file}: invalid model description: {reason}")]
    InvalidModelDescription { file: String, reason: String },
    /// No `binaries/<platform>/<modelIdentifier>.so` in the archive.
    #[error("{}: no binary for this platform: expected {expected}; binaries/ holds {}", path.display(), list_or_nothing(available))]
    NoBinary {
        path: PathBuf,
        expected: String,
        available: Vec<String>,
    },
    /// The shared library exists but cannot be loaded (missing dependency, wrong architecture).
    #[error("{}: cannot load the FMU binary: {source}", library.display())]
    Load {
        library: PathBuf,
        #[source]
        source: libloading::Error,
    },
    /// The shared library lacks an FMI 2.0 function.
    #[error("{}: missing FMI 2.0 function {symbol}", library.display())]
    MissingSymbol {
        library: PathBuf,
        symbol: &'static str,
        #[source]
        source: libloading::Error,
    },
    /// The binary reports another FMI version than 2.0 through `fmi2GetVersion`.
    #[error("{}: fmi2GetVersion returned \"{found}\", expected \"2.0\"", library.display())]
    BinaryVersion { library: PathBuf, found: String },
    /// A variable name that the model description does not declare.
    #[error("model {model} has no variable \"{name}\"{}", suggestion.as_ref().map(|s| format!(" (did you mean \"{s}\"?)")).unwrap_or_default())]
    UnknownVariable {
        model: String,
        name: String,
        suggestion: Option<String>,
    },
    /// Several names the model description does not declare, each with its suggestion.
    #[error("model {model} has no variables {}", names.iter().map(|(n, s)| match s { Some(s) => format!("\"{n}\" (did you mean \"{s}\"?)"), None => format!("\"{n}\"") }).collect::<Vec<_>>().join(", "))]
    UnknownVariables {
        model: String,
        names: Vec<(String, Option<String>)>,
    },
    /// `fmi2Instantiate` returned NULL (a GUID mismatch, a missing resource, ...).
    #[error(
        "fmi2Instantiate of {model} as \"{instance}\" (GUID {guid}) returned NULL{}",
        fmt_records(log)
    )]
    Instantiate {
        model: String,
        instance: String,
        guid: String,
        log: Vec<LogRecord>,
    },
    /// The FMU allows one instance per process and one is alive.
    #[error("{model} declares canBeInstantiatedOnlyOncePerProcess and an instance is alive")]
    OnlyOneInstance { model: String },
    /// An FMI function returned something other than fmi2OK.
    #[error(
        "{instance}: {function} returned {status} at t={time}{}",
        fmt_records(log)
    )]
    Call {
        instance: String,
        function: &'static str,
        status: Status,
        time: f64,
        /// What the FMU logged since the previous call returned.
        log: Vec<LogRecord>,
    },
    /// A call that cannot be made: after fmi2Fatal, mismatched slice lengths, a foreign FMU state.
    #[error("{instance}: {function}: {reason}")]
    Usage {
        instance: String,
        function: &'static str,
        reason: String,
    },
}

impl Error {
    /// The status, if the error is an FMI function's status.
    pub fn status(&self) -> Option<Status> {
        match self {
            Error::Call { status, .. } => Some(*status),
            _ => None,
        }
    }
}

fn list_or_nothing(items: &[String]) -> String {
    if items.is_empty() {
        "nothing (or does not exist)".to_string()
    } else {
        items.join(", ")
    }
}
