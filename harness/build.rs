//! Builds GearMesh.fmu, GearMesh3.fmu (FMI 3.0) and Element.fmu when gearkv is built, so that the gearkv binary
//! carries both archives (`gearkv::package::embedded`) and never runs cargo itself.
//!
//! The cdylibs are compiled in release mode into `<target>/fmu-build`, a cargo target folder of
//! their own (see `fmu_packaging::cargo_build`), then packaged into `$OUT_DIR/<id>.fmu`.

use std::path::{Path, PathBuf};

fn main() {
    let manifest = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let workspace = manifest.parent().expect("harness/ sits in the workspace");
    let out_dir = PathBuf::from(std::env::var_os("OUT_DIR").expect("set by cargo"));
    // Everything the FMU binaries are compiled from.
    for path in [
        "fmu",
        "modelDescription",
        "harness/drivetrain",
        "harness/packaging",
        "Cargo.lock",
        "Cargo.toml",
    ] {
        println!("cargo:rerun-if-changed={}", workspace.join(path).display());
    }
    println!("cargo:rerun-if-env-changed=GEARKV_FMU_TARGET_DIR");
    // OUT_DIR is <target>[/<triple>]/<profile>/build/gearkv-<hash>/out.
    let target = std::env::var_os("GEARKV_FMU_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            out_dir
                .ancestors()
                .nth(4)
                .unwrap_or(&out_dir)
                .join("fmu-build")
        });
    if let Err(e) = package_all(workspace, &target, &out_dir) {
        eprintln!("{e}");
        println!("cargo:warning=building the FMUs failed: {e}");
        std::process::exit(1);
    }
}

fn package_all(
    workspace: &Path,
    target: &Path,
    out_dir: &Path,
) -> Result<(), fmu_packaging::Error> {
    let specs = fmu_packaging::ALL;
    let libs = fmu_packaging::cargo_build::build_cdylibs(workspace, target, &specs)?;
    for (spec, lib) in specs.iter().zip(libs) {
        let binary = std::fs::read(&lib).map_err(|source| fmu_packaging::Error::Io {
            path: lib.clone(),
            source,
        })?;
        let bytes = fmu_packaging::fmu_bytes(spec, &binary)?;
        fmu_packaging::write_atomically(&out_dir.join(spec.file_name()), &bytes)?;
    }
    Ok(())
}
