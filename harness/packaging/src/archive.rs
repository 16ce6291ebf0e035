//! The `.fmu` archive: modelDescription.xml from the variable table, the binary for this
//! platform, and documentation/index.html generated from the same table.

use std::io::{Cursor, Write};
use std::path::Path;

use model_description::{
    write_model_description, write_model_description3, Causality, Start, VarType,
};

use crate::{Error, FmiVersion, FmuSpec};

/// The platform folder the binary goes into (FMI 2.0 names).
pub const PLATFORM: &str = if cfg!(all(target_os = "linux", target_pointer_width = "64")) {
    "linux64"
} else if cfg!(target_os = "macos") {
    "darwin64"
} else if cfg!(all(windows, target_pointer_width = "64")) {
    "win64"
} else {
    "linux32"
};

/// The platform folder of FMI 3.0 (`<arch>-<os>`).
pub const PLATFORM3: &str = if cfg!(all(target_os = "linux", target_arch = "x86_64")) {
    "x86_64-linux"
} else if cfg!(all(target_os = "linux", target_arch = "aarch64")) {
    "aarch64-linux"
} else if cfg!(all(target_os = "macos", target_arch = "aarch64")) {
    "aarch64-darwin"
} else if cfg!(target_os = "macos") {
    "x86_64-darwin"
} else if cfg!(windows) {
    "x86_64-windows"
} else {
    "x86-linux"
};

/// The FMU archive of `spec` with `binary` (the cdylib's bytes) for this platform.
pub fn fmu_bytes(spec: &FmuSpec, binary: &[u8]) -> Result<Vec<u8>, Error> {
    let (xml, platform) = match spec.fmi {
        FmiVersion::V2 => (write_model_description(&spec.table)?, PLATFORM),
        FmiVersion::V3 => (write_model_description3(&spec.table)?, PLATFORM3),
    };
    let mut zip = zip::ZipWriter::new(Cursor::new(Vec::new()));
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let id = spec.identifier();
    let docs = documentation_html(spec);
    let entries: [(String, &[u8]); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes()),
        (
            format!("binaries/{platform}/{id}{}", std::env::consts::DLL_SUFFIX),
            binary,
        ),
        ("documentation/index.html".into(), docs.as_bytes()),
    ];
    for (name, data) in entries {
        zip.start_file(name.as_str(), options)?;
        zip.write_all(data).map_err(|e| Error::Io {
            path: name.into(),
            source: e,
        })?;
    }
    Ok(zip.finish()?.into_inner())
}

/// Writes `bytes` to `out` through a uniquely named temporary file in the same folder and a
/// rename, so that a concurrent reader sees either the old or the new archive, never half of one.
pub fn write_atomically(out: &Path, bytes: &[u8]) -> Result<(), Error> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| Error::Io { path, source }
    };
    let dir = match out.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let stem = out
        .file_name()
        .map_or("fmu".into(), |n| n.to_string_lossy());
    let tmp = dir.join(format!(
        ".{stem}.{}.{}.partial",
        std::process::id(),
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos())
    ));
    std::fs::write(&tmp, bytes).map_err(io(&tmp))?;
    std::fs::rename(&tmp, out).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::Io {
            path: out.to_path_buf(),
            source: e,
        }
    })
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// documentation/index.html: the overview and a table of every variable from the table.
pub fn documentation_html(spec: &FmuSpec) -> String {
    let info = &spec.table.info;
    let mut rows = String::new();
    for def in spec.table.vars {
        let name = if def.count > 1 {
            format!("{}[1..{}]", def.name, def.count)
        } else {
            def.name.to_string()
        };
        let causality = format!("{:?}", def.causality).to_lowercase();
        let ty = match def.ty {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
        };
        let start = match def.start {
            Start::Real(v) => format!("{v}"),
            Start::Integer(v) => format!("{v}"),
            Start::Boolean(v) => format!("{v}"),
            Start::None => String::new(),
        };
        let range = match (def.min, def.max) {
            (None, None) => String::new(),
            (lo, hi) => format!(
                "[{}, {}]",
                lo.map_or("-inf".into(), |v| v.to_string()),
                hi.map_or("inf".into(), |v| v.to_string())
            ),
        };
        let class = if def.causality == Causality::Parameter {
            "param"
        } else {
            "io"
        };
        rows.push_str(&format!(
            "<tr class=\"{class}\"><td><code>{}</code></td><td>{ty}</td><td>{causality}</td><td>{}</td><td>{start}</td><td>{range}</td><td>{}</td></tr>\n",
            escape(&name),
            def.unit.unwrap_or(""),
            escape(def.description)
        ));
    }
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{name}</title>\n<style>body{{font-family:sans-serif;max-width:72em;margin:auto}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;padding:2px 6px;font-size:90%}}</style></head><body>\n<h1>{name} {version}</h1>\n<p>{desc}</p>\n{overview}\n<h2>Variables</h2>\n<table><tr><th>name</th><th>type</th><th>causality</th><th>unit</th><th>start</th><th>range</th><th>description</th></tr>\n{rows}</table>\n<p>GUID {guid}</p></body></html>\n",
        name = info.model_name,
        version = info.version,
        desc = escape(info.description),
        overview = spec.overview_html,
        guid = model_description::guid_of(&spec.table),
    )
}
