//! The folders FMUs are unpacked into: each records its owner process, is registered while it
//! lives, can be removed all at once (from a signal handler: [`remove_unpacked`]), and a folder
//! left behind by a process that died is removed when the next FMU is opened.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Prefix of every unpacking folder in the temporary directory.
pub(crate) const PREFIX: &str = "fmi-import-";
/// The file in an unpacking folder that names its owner process.
const OWNER: &str = ".fmi-import-owner";

static LIVE: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Records `dir` as this process's and registers it.
pub(crate) fn register(dir: &Path) -> std::io::Result<()> {
    std::fs::write(dir.join(OWNER), std::process::id().to_string())?;
    if let Ok(mut live) = LIVE.lock() {
        live.push(dir.to_path_buf());
    }
    Ok(())
}

/// Forgets `dir` (its `TempDir` removes it).
pub(crate) fn unregister(dir: &Path) {
    if let Ok(mut live) = LIVE.lock() {
        live.retain(|d| d != dir);
    }
}

/// Removes every folder this process has unpacked FMUs into and not yet released: for a signal
/// handler before the process exits (the loaded libraries are not unloaded; call it only on the
/// way out).
pub fn remove_unpacked() {
    if let Ok(live) = LIVE.lock() {
        for d in live.iter() {
            let _ = std::fs::remove_dir_all(d);
        }
    }
}

/// Whether process `pid` is alive (Linux: /proc; elsewhere always assumed alive).
fn alive(pid: u32) -> bool {
    if cfg!(target_os = "linux") {
        Path::new("/proc").join(pid.to_string()).exists()
    } else {
        true
    }
}

/// Removes unpacking folders in `tmp` whose owner process is gone (it was killed, or its FMU
/// crashed it).
pub(crate) fn reap_stale(tmp: &Path) {
    let Ok(entries) = std::fs::read_dir(tmp) else {
        return;
    };
    for e in entries.flatten() {
        if !e.file_name().to_string_lossy().starts_with(PREFIX) {
            continue;
        }
        let dir = e.path();
        let owner = std::fs::read_to_string(dir.join(OWNER))
            .ok()
            .and_then(|s| s.trim().parse::<u32>().ok());
        if let Some(pid) = owner {
            if pid != std::process::id() && !alive(pid) {
                let _ = std::fs::remove_dir_all(&dir);
            }
        }
    }
}
