//! Opening an FMU archive: unpack, parse, load the binary, resolve the functions.

use std::ffi::{c_char, CStr};
use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicUsize;
use std::sync::Arc;

use crate::archive::{extract, read_entry, ArchiveLimits};
use crate::ffi::Functions;
use crate::ffi3::Functions3;
use crate::{Error, Instance, ModelDescription};

/// The `binaries/` folder of this platform.
pub const PLATFORM: &str = if cfg!(all(target_os = "linux", target_pointer_width = "64")) {
    "linux64"
} else if cfg!(all(target_os = "linux", target_pointer_width = "32")) {
    "linux32"
} else if cfg!(target_os = "macos") {
    "darwin64"
} else if cfg!(all(windows, target_pointer_width = "64")) {
    "win64"
} else {
    "win32"
};

/// The `binaries/` folder of this platform for FMI 3.0 (`<arch>-<os>`).
pub const PLATFORM_FMI3: &str = if cfg!(all(target_arch = "x86_64", target_os = "linux")) {
    "x86_64-linux"
} else if cfg!(all(target_arch = "aarch64", target_os = "linux")) {
    "aarch64-linux"
} else if cfg!(all(target_arch = "x86", target_os = "linux")) {
    "x86-linux"
} else if cfg!(all(target_arch = "x86_64", target_os = "macos")) {
    "x86_64-darwin"
} else if cfg!(all(target_arch = "aarch64", target_os = "macos")) {
    "aarch64-darwin"
} else if cfg!(all(target_arch = "x86_64", windows)) {
    "x86_64-windows"
} else {
    "x86-windows"
};

/// Shared library suffix of this platform.
const LIB_SUFFIX: &str = std::env::consts::DLL_SUFFIX;

/// An opened FMU. Cheap to clone and `Send + Sync`: several threads can each create their own
/// [`Instance`] from one `Fmu` (e.g. a rayon parameter sweep).
#[derive(Clone)]
pub struct Fmu {
    pub(crate) inner: Arc<Inner>,
}

/// Shared by the `Fmu` and all its instances, so the binary and the unpacked folder stay alive
/// while any of them does.
impl Drop for Inner {
    fn drop(&mut self) {
        crate::unpacked::unregister(self.dir.path());
    }
}

/// The binary's functions, of the FMU's FMI version.
pub(crate) enum Api {
    V2(Functions),
    V3(Functions3),
}

pub(crate) struct Inner {
    pub(crate) api: Api,
    pub(crate) md: ModelDescription,
    /// FMI 2.0: the `file://` URI of resources/; FMI 3.0: its absolute path, ending in '/'.
    pub(crate) resource_uri: String,
    /// Instances alive, for canBeInstantiatedOnlyOncePerProcess.
    pub(crate) live_instances: AtomicUsize,
    archive: PathBuf,
    library_path: PathBuf,
    types_platform: String,
    // Field order is drop order: unload the library before deleting its file.
    _library: libloading::Library,
    dir: tempfile::TempDir,
}

impl Fmu {
    /// Unpacks the archive at `path` into a temporary directory (deleted when the `Fmu` and all
    /// its instances are gone), parses modelDescription.xml, loads
    /// `binaries/<PLATFORM>/<modelIdentifier>.so` (FMI 2.0) or
    /// `binaries/<PLATFORM_FMI3>/<modelIdentifier>.so` (FMI 3.0, by `fmiVersion`) and resolves
    /// every co-simulation function of that version.
    pub fn open(path: impl AsRef<Path>) -> Result<Fmu, Error> {
        Self::open_with_limits(path, &ArchiveLimits::default())
    }

    /// [`Fmu::open`] with other bounds on unpacking the archive.
    pub fn open_with_limits(path: impl AsRef<Path>, limits: &ArchiveLimits) -> Result<Fmu, Error> {
        let path = path.as_ref();
        let file = File::open(path).map_err(|source| Error::Io {
            path: path.to_path_buf(),
            source,
        })?;
        let mut zip = zip::ZipArchive::new(file).map_err(|source| Error::NotZip {
            path: path.to_path_buf(),
            source,
        })?;

        let xml = read_entry(&mut zip, "modelDescription.xml", limits, path)?.ok_or_else(|| {
            Error::NoModelDescription {
                path: path.to_path_buf(),
            }
        })?;
        let label = format!("{}: modelDescription.xml", path.display());
        let xml = String::from_utf8(xml).map_err(|e| Error::Xml {
            file: label.clone(),
            line: 0,
            column: 0,
            message: format!("not UTF-8: {e}"),
        })?;
        let md = ModelDescription::parse_named(&xml, &label)?;

        // Fail before unpacking when there is no binary: list what the archive has instead.
        let fmi3 = md.is_fmi3();
        let platform = if fmi3 { PLATFORM_FMI3 } else { PLATFORM };
        let binary_entry = format!(
            "binaries/{platform}/{}{LIB_SUFFIX}",
            md.co_simulation.model_identifier
        );
        if zip.index_for_name(&binary_entry).is_none() {
            let mut available: Vec<String> = zip
                .file_names()
                .filter_map(|n| n.strip_prefix("binaries/"))
                .filter(|n| !n.is_empty() && !n.ends_with('/'))
                .map(str::to_string)
                .collect();
            available.sort();
            return Err(Error::NoBinary {
                path: path.to_path_buf(),
                expected: binary_entry,
                available,
            });
        }

        crate::unpacked::reap_stale(&std::env::temp_dir());
        let dir = tempfile::Builder::new()
            .prefix(crate::unpacked::PREFIX)
            .tempdir()?;
        crate::unpacked::register(dir.path()).map_err(|source| Error::Io {
            path: dir.path().to_path_buf(),
            source,
        })?;
        extract(&mut zip, dir.path(), limits, path)?;
        let library_path = dir.path().join(&binary_entry);
        let resources = dir.path().join("resources");
        let library = load_library(&library_path)?;
        let (api, resource_uri, types_platform) = if fmi3 {
            let fns = Functions3::resolve(&library, &library_path)?;
            // SAFETY: no arguments; returns a static NUL-terminated string (FMI 3.0, 2.3.1).
            let version = unsafe { c_string((fns.get_version)()) };
            if !version.starts_with("3.") {
                return Err(Error::BinaryVersion {
                    library: library_path,
                    function: "fmi3GetVersion",
                    found: version,
                    expected: "3.0",
                });
            }
            let mut path = resources.to_string_lossy().into_owned();
            if !path.ends_with('/') {
                path.push('/');
            }
            // FMI 3.0 has no fmi3GetTypesPlatform: its types are fixed.
            (Api::V3(fns), path, "default".to_string())
        } else {
            let fns = Functions::resolve(&library, &library_path)?;
            // SAFETY: both functions take no arguments and return a static NUL-terminated
            // string (FMI 2.0, 2.1.4).
            let (version, types_platform) = unsafe {
                (
                    c_string((fns.get_version)()),
                    c_string((fns.get_types_platform)()),
                )
            };
            if version != "2.0" {
                return Err(Error::BinaryVersion {
                    library: library_path,
                    function: "fmi2GetVersion",
                    found: version,
                    expected: "2.0",
                });
            }
            (Api::V2(fns), file_uri(&resources), types_platform)
        };

        Ok(Fmu {
            inner: Arc::new(Inner {
                api,
                md,
                resource_uri,
                live_instances: AtomicUsize::new(0),
                archive: path.to_path_buf(),
                library_path,
                types_platform,
                _library: library,
                dir,
            }),
        })
    }

    pub fn model_description(&self) -> &ModelDescription {
        &self.inner.md
    }

    /// The archive this FMU was opened from.
    pub fn path(&self) -> &Path {
        &self.inner.archive
    }

    /// The temporary directory the archive was unpacked into.
    pub fn unpacked_dir(&self) -> &Path {
        self.inner.dir.path()
    }

    /// The binary's FMI 2.0 functions, unchecked (see [`crate::raw`]), valid while this `Fmu`
    /// (or a clone or an instance of it) lives; `None` for an FMI 3.0 FMU (see
    /// [`Fmu::raw_functions3`]).
    pub fn raw_functions(&self) -> Option<&crate::raw::Functions> {
        match &self.inner.api {
            Api::V2(f) => Some(f),
            Api::V3(_) => None,
        }
    }

    /// The FMI 3.0 functions, unchecked, or `None` for an FMI 2.0 FMU.
    pub fn raw_functions3(&self) -> Option<&crate::raw::fmi3::Functions3> {
        match &self.inner.api {
            Api::V3(f) => Some(f),
            Api::V2(_) => None,
        }
    }

    /// The model description's `fmiVersion`: "2.0" or "3.0".
    pub fn fmi_version(&self) -> &str {
        &self.inner.md.fmi_version
    }

    /// The loaded shared library.
    pub fn library_path(&self) -> &Path {
        &self.inner.library_path
    }

    /// The `fmuResourceLocation` passed to `fmi2Instantiate`: `file:///.../resources/`; for
    /// FMI 3.0 the `resourcePath` passed to `fmi3InstantiateCoSimulation`: `/.../resources/`.
    pub fn resource_location(&self) -> &str {
        &self.inner.resource_uri
    }

    /// What `fmi2GetTypesPlatform` returned ("default" for any standard FMU; always "default"
    /// for FMI 3.0, which has no such function).
    pub fn types_platform(&self) -> &str {
        &self.inner.types_platform
    }

    /// `fmi2Instantiate` as co-simulation slave, with `visible = false` (FMI 3.0:
    /// `fmi3InstantiateCoSimulation` without event mode, early return or intermediate
    /// updates). The instance keeps the FMU alive.
    pub fn instantiate(&self, instance_name: &str, logging_on: bool) -> Result<Instance, Error> {
        Instance::new(self, instance_name, &self.inner.md.guid, logging_on)
    }

    /// Like [`Fmu::instantiate`] with another GUID than the model description's: for checking
    /// that an FMU rejects a mismatch.
    pub fn instantiate_with_guid(
        &self,
        instance_name: &str,
        guid: &str,
        logging_on: bool,
    ) -> Result<Instance, Error> {
        Instance::new(self, instance_name, guid, logging_on)
    }
}

impl std::fmt::Debug for Fmu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Fmu")
            .field("path", &self.inner.archive)
            .field("model_name", &self.inner.md.model_name)
            .field("library", &self.inner.library_path)
            .finish_non_exhaustive()
    }
}

fn load_library(path: &Path) -> Result<libloading::Library, Error> {
    #[cfg(unix)]
    {
        use libloading::os::unix::{Library, RTLD_LOCAL, RTLD_NOW};
        // SAFETY: loading runs the library's initialisers; an FMU binary is trusted code by
        // the nature of co-simulation. RTLD_NOW reports unresolved dependencies here rather
        // than as a crash mid-simulation; RTLD_LOCAL keeps two FMUs' fmi2* symbols apart.
        unsafe { Library::open(Some(path), RTLD_NOW | RTLD_LOCAL) }
            .map(libloading::Library::from)
            .map_err(|source| Error::Load {
                library: path.to_path_buf(),
                source,
            })
    }
    #[cfg(not(unix))]
    {
        // SAFETY: as above.
        unsafe { libloading::Library::new(path) }.map_err(|source| Error::Load {
            library: path.to_path_buf(),
            source,
        })
    }
}

/// # Safety
/// `p` is NULL or a NUL-terminated string.
unsafe fn c_string(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: guaranteed by the caller.
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

/// `file:///abs/path/` with everything but unreserved characters and `/` percent-encoded.
fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for &b in path.to_string_lossy().as_bytes() {
        if b.is_ascii_alphanumeric() || b"/-._~".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    if !uri.ends_with('/') {
        uri.push('/');
    }
    uri
}

#[cfg(test)]
mod tests {
    #[test]
    fn file_uri_encodes() {
        assert_eq!(
            super::file_uri(std::path::Path::new("/tmp/a b/resources")),
            "file:///tmp/a%20b/resources/"
        );
    }
}
