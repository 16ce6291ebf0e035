//! Packaging an FMU: build the cdylib, then zip modelDescription.xml (from the variable
//! table), binaries/linux64/<modelIdentifier>.so and documentation/index.html.

use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use model_description::{write_model_description, Causality, Start, VarType, VariableTable};

use crate::Error;

/// An FMU this workspace builds: its variable table, the cargo package of its cdylib, and
/// the HTML that explains its physics and conventions.
pub struct FmuSpec {
    pub table: VariableTable,
    pub cargo_package: &'static str,
    pub lib_name: &'static str,
    pub overview_html: &'static str,
}

/// GearMesh.fmu.
pub const GEARMESH: FmuSpec = FmuSpec {
    table: model_description::gearmesh::TABLE,
    cargo_package: "gearmesh-fmu",
    lib_name: "gearmesh_fmu",
    overview_html: include_str!("../../fmu/doc/overview.html"),
};

/// Drivetrain.fmu: the motor, shafts and load that drive GearMesh.fmu in a multi-FMU system.
pub const DRIVETRAIN: FmuSpec = FmuSpec {
    table: model_description::drivetrain::TABLE,
    cargo_package: "drivetrain-fmu",
    lib_name: "drivetrain_fmu",
    overview_html: include_str!("../../fmu/drivetrain/doc/overview.html"),
};

/// Every FMU this workspace builds.
pub const ALL: [&FmuSpec; 2] = [&GEARMESH, &DRIVETRAIN];

/// The FMU spec whose model identifier is `name` (case-insensitive).
pub fn by_name(name: &str) -> Option<&'static FmuSpec> {
    ALL.into_iter()
        .find(|s| s.table.info.model_identifier.eq_ignore_ascii_case(name))
}

/// The workspace this binary was built from.
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("harness/ sits inside the workspace")
        .to_path_buf()
}

/// The default output path, target/fmu/<modelIdentifier>.fmu.
pub fn default_fmu_path(spec: &FmuSpec) -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("target"));
    target
        .join("fmu")
        .join(format!("{}.fmu", spec.table.info.model_identifier))
}

/// Builds the cdylib in release mode with cargo and returns the path of the shared library.
/// `target_dir` overrides cargo's target directory (tests use their own, since a running
/// `cargo test` holds the lock on the default one).
pub fn build_cdylib(spec: &FmuSpec, target_dir: Option<&Path>) -> Result<PathBuf, Error> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut cmd = Command::new(&cargo);
    cmd.args([
        "build",
        "--release",
        "--message-format=json-render-diagnostics",
        "-p",
        spec.cargo_package,
    ])
    .current_dir(workspace_root())
    .stdout(Stdio::piped())
    .stderr(Stdio::inherit());
    if let Some(dir) = target_dir {
        cmd.arg("--target-dir").arg(dir);
    }
    let mut child = cmd.spawn().map_err(|e| Error::Build(format!(
        "could not run {}: {e} (cargo builds the FMU binary; pass --lib PATH to package a prebuilt one)",
        Path::new(&cargo).display()
    )))?;
    let stdout = child.stdout.take().expect("piped");
    let mut artifact = None;
    for line in BufReader::new(stdout).lines() {
        let line = line.map_err(|e| Error::Build(e.to_string()))?;
        let Ok(msg) = serde_json::from_str::<serde_json::Value>(&line) else {
            continue;
        };
        if msg["reason"] == "compiler-artifact" && msg["target"]["name"] == spec.lib_name {
            if let Some(files) = msg["filenames"].as_array() {
                artifact = files
                    .iter()
                    .filter_map(|f| f.as_str())
                    .find(|f| f.ends_with(".so"))
                    .map(PathBuf::from)
                    .or(artifact);
            }
        }
    }
    let status = child.wait().map_err(|e| Error::Build(e.to_string()))?;
    if !status.success() {
        return Err(Error::Build(format!(
            "cargo build -p {} failed ({status})",
            spec.cargo_package
        )));
    }
    artifact.ok_or_else(|| {
        Error::Build(format!(
            "cargo built {} but reported no .so for it",
            spec.cargo_package
        ))
    })
}

/// Writes the FMU archive at `out` from the shared library `lib`.
pub fn write_fmu(spec: &FmuSpec, lib: &Path, out: &Path) -> Result<(), Error> {
    let xml = write_model_description(&spec.table)?;
    let binary = std::fs::read(lib).map_err(|e| Error::io(lib, e))?;
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    }
    // Write to a temporary file first so that a reader never sees half an archive.
    let tmp = out.with_extension("fmu.partial");
    let file = std::fs::File::create(&tmp).map_err(|e| Error::io(&tmp, e))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let id = spec.table.info.model_identifier;
    let docs = documentation_html(spec);
    let entries: [(String, &[u8]); 3] = [
        ("modelDescription.xml".into(), xml.as_bytes()),
        (format!("binaries/linux64/{id}.so"), &binary),
        ("documentation/index.html".into(), docs.as_bytes()),
    ];
    for (name, data) in entries {
        zip.start_file(name.as_str(), options)?;
        zip.write_all(data).map_err(|e| Error::io(&tmp, e))?;
    }
    zip.finish()?;
    std::fs::rename(&tmp, out).map_err(|e| Error::io(out, e))?;
    Ok(())
}

/// Builds (unless `lib` is given) and packages the FMU at `out`.
pub fn package(
    spec: &FmuSpec,
    lib: Option<&Path>,
    out: &Path,
    target_dir: Option<&Path>,
) -> Result<PathBuf, Error> {
    let lib = match lib {
        Some(l) => l.to_path_buf(),
        None => build_cdylib(spec, target_dir)?,
    };
    write_fmu(spec, &lib, out)?;
    Ok(out.to_path_buf())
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

/// A GearMesh.fmu for tests: `$GEARMESH_FMU` if set (tests/run builds one), else packaged
/// into target/test-fmu/ with a cargo target folder of its own, since a running `cargo test`
/// holds the lock on the default one. Built once per process.
pub fn fmu_for_tests() -> Result<PathBuf, Error> {
    static PATH: std::sync::OnceLock<Result<PathBuf, String>> = std::sync::OnceLock::new();
    PATH.get_or_init(|| {
        if let Some(p) = std::env::var_os("GEARMESH_FMU") {
            let p = PathBuf::from(p);
            return if p.is_file() {
                Ok(p)
            } else {
                Err(format!("GEARMESH_FMU = {} does not exist", p.display()))
            };
        }
        let target = workspace_root().join("target").join("test-fmu");
        package(&GEARMESH, None, &target.join("GearMesh.fmu"), Some(&target))
            .map_err(|e| e.to_string())
    })
    .clone()
    .map_err(Error::Build)
}
