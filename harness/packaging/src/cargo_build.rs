//! Building the FMU cdylibs with cargo, for gearkv's build script.
//!
//! The cdylibs are built in release mode into a target folder of their own, so that the outer
//! build (which holds the lock on its own target folder) never waits on itself, and two outer
//! builds that share the folder are serialized by cargo's lock on it.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use crate::{Error, FmuSpec};

/// Variables the outer cargo sets for a build script that must not leak into the inner build:
/// the clippy/rustc wrappers of a `cargo clippy` run and the outer build's target folder.
const UNSET: [&str; 4] = [
    "RUSTC_WORKSPACE_WRAPPER",
    "RUSTC_WRAPPER",
    "CARGO_TARGET_DIR",
    "CARGO_BUILD_TARGET_DIR",
];

/// Builds the cdylib of every spec in `specs` from the workspace at `workspace` into
/// `target_dir` (release) and returns the shared libraries' paths, in the order of `specs`.
pub fn build_cdylibs(
    workspace: &Path,
    target_dir: &Path,
    specs: &[&FmuSpec],
) -> Result<Vec<PathBuf>, Error> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut cmd = Command::new(&cargo);
    cmd.args([
        "build",
        "--release",
        "--message-format=json-render-diagnostics",
    ])
    .arg("--target-dir")
    .arg(target_dir)
    .current_dir(workspace)
    .stdout(Stdio::piped())
    .stderr(Stdio::inherit());
    for spec in specs {
        cmd.args(["-p", spec.cargo_package]);
    }
    for var in UNSET {
        cmd.env_remove(var);
    }
    let mut child = cmd.spawn().map_err(|e| {
        Error::Build(format!(
            "could not run {}: {e}",
            Path::new(&cargo).display()
        ))
    })?;
    let stdout = child.stdout.take().expect("piped");
    let mut found: Vec<Option<PathBuf>> = vec![None; specs.len()];
    for line in BufReader::new(stdout).lines() {
        let line = line.map_err(|e| Error::Build(e.to_string()))?;
        let Ok(msg) = serde_json::from_str::<serde_json::Value>(&line) else {
            continue;
        };
        if msg["reason"] != "compiler-artifact" {
            continue;
        }
        for (spec, slot) in specs.iter().zip(found.iter_mut()) {
            if msg["target"]["name"] != spec.lib_name {
                continue;
            }
            let so = msg["filenames"].as_array().and_then(|files| {
                files
                    .iter()
                    .filter_map(|f| f.as_str())
                    .find(|f| f.ends_with(std::env::consts::DLL_SUFFIX))
                    .map(PathBuf::from)
            });
            if so.is_some() {
                *slot = so;
            }
        }
    }
    let status = child.wait().map_err(|e| Error::Build(e.to_string()))?;
    if !status.success() {
        return Err(Error::Build(format!(
            "cargo build --release -p {} failed ({status})",
            specs
                .iter()
                .map(|s| s.cargo_package)
                .collect::<Vec<_>>()
                .join(" -p ")
        )));
    }
    specs
        .iter()
        .zip(found)
        .map(|(spec, so)| {
            so.ok_or_else(|| {
                Error::Build(format!(
                    "cargo built {} but reported no shared library for it",
                    spec.cargo_package
                ))
            })
        })
        .collect()
}
