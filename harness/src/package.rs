//! The FMUs gearkv carries: GearMesh.fmu, GearMesh3.fmu (FMI 3.0) and Element.fmu, compiled and packaged by the
//! build script (harness/build.rs, with `fmu-packaging`) and embedded in the binary, so that
//! gearkv runs from any folder, never calls cargo, and concurrent runs share nothing on disk.

use std::path::{Path, PathBuf};

pub use fmu_packaging::{by_name, FmuSpec, ALL, ELEMENT, GEARMESH, GEARMESH3};

use crate::Error;

/// The packaged archives, as built with this binary.
mod embedded {
    pub const GEARMESH: &[u8] = include_bytes!(concat!(env!("OUT_DIR"), "/GearMesh.fmu"));
    pub const GEARMESH3: &[u8] = include_bytes!(concat!(env!("OUT_DIR"), "/GearMesh3.fmu"));
    pub const ELEMENT: &[u8] = include_bytes!(concat!(env!("OUT_DIR"), "/Element.fmu"));
}

/// The archive of `spec` embedded in this binary.
pub fn embedded_fmu(spec: &FmuSpec) -> &'static [u8] {
    match spec.archive {
        "Element" => embedded::ELEMENT,
        "GearMesh3" => embedded::GEARMESH3,
        _ => embedded::GEARMESH,
    }
}

/// The default output path of `gearkv fmu`: target/fmu/<archive>.fmu under the current
/// folder.
pub fn default_fmu_path(spec: &FmuSpec) -> PathBuf {
    Path::new("target").join("fmu").join(spec.file_name())
}

/// Writes the FMU of `spec` at `out`: the embedded archive, or with `lib` the archive of that
/// prebuilt shared library. The file appears atomically.
pub fn write_fmu(spec: &FmuSpec, lib: Option<&Path>, out: &Path) -> Result<(), Error> {
    let bytes = match lib {
        None => embedded_fmu(spec).to_vec(),
        Some(lib) => {
            let binary = std::fs::read(lib).map_err(|e| Error::io(lib, e))?;
            fmu_packaging::fmu_bytes(spec, &binary)?
        }
    };
    Ok(fmu_packaging::write_atomically(out, &bytes)?)
}

/// The temporary archives being unpacked now (for [`remove_temporary_archives`]).
static TEMPORARY: std::sync::Mutex<Vec<PathBuf>> = std::sync::Mutex::new(Vec::new());

/// Removes the temporary archives [`open_embedded`] is unpacking now: for the signal handler,
/// which exits without running destructors.
pub fn remove_temporary_archives() {
    if let Ok(files) = TEMPORARY.lock() {
        for f in files.iter() {
            let _ = std::fs::remove_file(f);
        }
    }
}

/// Opens the embedded FMU of `spec`: written to a private temporary file, unpacked by the
/// importer, and the file removed again.
pub fn open_embedded(spec: &FmuSpec) -> Result<fmi_import::Fmu, Error> {
    let mut file = tempfile::Builder::new()
        .prefix("gearkv-")
        .suffix(".fmu")
        .tempfile()
        .map_err(|e| Error::io(&std::env::temp_dir(), e))?;
    let path = file.path().to_path_buf();
    if let Ok(mut files) = TEMPORARY.lock() {
        files.push(path.clone());
    }
    let opened = std::io::Write::write_all(&mut file, embedded_fmu(spec))
        .map_err(|e| Error::io(&path, e))
        .and_then(|()| Ok(fmi_import::Fmu::open(&path)?));
    if let Ok(mut files) = TEMPORARY.lock() {
        files.retain(|f| f != &path);
    }
    opened
}

/// The GearMesh FMU to run: `explicit`, else $GEARMESH_FMU, else the embedded one.
pub fn open_gearmesh(explicit: Option<&Path>) -> Result<fmi_import::Fmu, Error> {
    match explicit
        .map(Path::to_path_buf)
        .or_else(|| std::env::var_os("GEARMESH_FMU").map(PathBuf::from))
    {
        Some(path) => Ok(fmi_import::Fmu::open(&path)?),
        None => open_embedded(&GEARMESH),
    }
}
