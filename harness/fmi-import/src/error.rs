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
    /// modelDescription.xml is not well-formed or does not fit the FMI 2.0 / 3.0 schema.
    #[error("{file}: XML error at line {line}, column {column}: {message}")]
    Xml {
        file: String,
        line: usize,
        column: usize,
        message: String,
    },
    /// `fmiVersion` is neither "2.0" nor "3.0" (an FMI 1.0 FMU, say).
    #[error("{file}: fmiVersion is \"{found}\"; only FMI 2.0 and 3.0 are supported")]
    UnsupportedVersion { file: String, found: String },
    /// The FMU supports model exchange only.
    #[error("{file}: no <CoSimulation> element: a model-exchange-only FMU cannot be co-simulated")]
    NotCoSimulation { file: String },
    /// The model description breaks an FMI rule this importer relies on.
    #[error("{file}: invalid model description: {reason}")]
    InvalidModelDescription { file: String, reason: String },
    /// No `binaries/<platform>/<modelIdentifier>.so` in the archive (`linux64` for FMI 2.0,
    /// `x86_64-linux` for FMI 3.0).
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
    /// The shared library lacks an FMI function (of the FMU's version: `fmi2*` or `fmi3*`).
    #[error("{}: missing FMI {} function {symbol}", library.display(), if symbol.starts_with("fmi3") { "3.0" } else { "2.0" })]
    MissingSymbol {
        library: PathBuf,
        symbol: &'static str,
        #[source]
        source: libloading::Error,
    },
    /// The binary reports another FMI version than its model description through
    /// `fmi2GetVersion` / `fmi3GetVersion`.
    #[error("{}: {function} returned \"{found}\", expected \"{expected}\"", library.display())]
    BinaryVersion {
        library: PathBuf,
        function: &'static str,
        found: String,
        expected: &'static str,
    },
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
    /// `fmi2Instantiate` / `fmi3InstantiateCoSimulation` returned NULL (a GUID or
    /// instantiation token mismatch, a missing resource, ...). For FMI 3.0 `guid` is the
    /// instantiation token.
    #[error(
        "{function} of {model} as \"{instance}\" ({} {guid}) returned NULL{}",
        if function.starts_with("fmi3") { "instantiationToken" } else { "GUID" },
        fmt_records(log)
    )]
    Instantiate {
        function: &'static str,
        model: String,
        instance: String,
        guid: String,
        log: Vec<LogRecord>,
    },
    /// The FMU allows one instance per process and one is alive.
    #[error("{model} declares canBeInstantiatedOnlyOncePerProcess and an instance is alive")]
    OnlyOneInstance { model: String },
    /// An FMI function returned something other than fmi2OK / fmi3OK.
    #[error(
        "{instance}: {function} returned {} at t={time}{}",
        crate::log::status_name(function, *status),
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
    /// An FMI 2.0 function that FMI 3.0 does not have (fmi2SetRealInputDerivatives, ...),
    /// called on an FMI 3.0 instance.
    #[error("{instance}: {function} does not exist in FMI 3.0{}", if hint.is_empty() { String::new() } else { format!(" ({hint})") })]
    NotInFmi3 {
        instance: String,
        function: &'static str,
        hint: &'static str,
    },
    /// FMI 3.0: fmi3DoStep set terminateSimulation: the FMU wants the simulation to end
    /// ([`crate::Instance::get_boolean_status`] of `Terminated` is then true).
    #[error(
        "{instance}: fmi3DoStep asked to terminate the simulation at t={time}{}",
        fmt_records(log)
    )]
    TerminateRequested {
        instance: String,
        time: f64,
        log: Vec<LogRecord>,
    },
    /// FMI 3.0: a value that does not fit the type it is converted to (an Int64 beyond i32
    /// read through get_integer, a negative value set into a UInt8, ...).
    #[error("{instance}: {function}: {variable} = {value} does not fit {target}")]
    OutOfRange {
        instance: String,
        function: &'static str,
        variable: String,
        value: String,
        target: &'static str,
    },
    /// FMI 3.0: a scalar of the view that lies beyond its array's current size (a structural
    /// parameter made the array smaller).
    #[error("{instance}: {function}: {element} is beyond the current size of {variable}, which is {size}")]
    BeyondArraySize {
        instance: String,
        function: &'static str,
        element: String,
        variable: String,
        size: String,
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
