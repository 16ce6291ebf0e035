//! Runs a report section's gearkv command as a child process and collects what it wrote.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;

use crate::Error;

/// One argument of a section's command.
#[derive(Debug, Clone)]
pub enum Arg {
    Text(String),
    /// A file the command writes into the report's scratch folder, shown by its name.
    File(&'static str),
}

impl From<&str> for Arg {
    fn from(s: &str) -> Self {
        Arg::Text(s.into())
    }
}

impl From<String> for Arg {
    fn from(s: String) -> Self {
        Arg::Text(s)
    }
}

/// What a command gave.
#[derive(Debug)]
pub struct Ran {
    /// The report section it made.
    pub section: String,
    /// The command line as a user types it (files by their names).
    pub command: String,
    pub stdout: String,
    /// The `gearkv: warning:` lines it printed on stderr, without that prefix.
    pub warnings: Vec<String>,
}

/// Runs gearkv commands on one case with a scratch folder for their files.
pub struct Runner {
    exe: PathBuf,
    /// `--case …`, `--set …` as the report was given them.
    case_args: Vec<String>,
    fmu: Option<PathBuf>,
    dir: tempfile::TempDir,
}

/// The scratch folders of the runners alive in this process (for [`remove_scratch`]).
static SCRATCH: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// The process ids of the section commands running now (for [`remove_scratch`]).
static CHILDREN: Mutex<Vec<u32>> = Mutex::new(Vec::new());

/// Stops the running section command (SIGTERM, on which it removes its own unpacked FMUs)
/// and removes every report scratch folder of this process: for the Ctrl-C and SIGTERM
/// handler, which exits without running destructors.
pub fn remove_scratch() {
    if let Ok(pids) = CHILDREN.lock() {
        for pid in pids.iter() {
            let _ = Command::new("kill")
                .args(["-TERM", &pid.to_string()])
                .status();
        }
    }
    if let Ok(dirs) = SCRATCH.lock() {
        for d in dirs.iter() {
            let _ = std::fs::remove_dir_all(d);
        }
    }
}

/// Quotes `arg` for a POSIX shell when it needs it.
fn quoted(arg: &str) -> String {
    let plain = !arg.is_empty()
        && arg
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_=.,/:+@%".contains(c));
    if plain {
        arg.to_string()
    } else {
        format!("'{}'", arg.replace('\'', r"'\''"))
    }
}

impl Runner {
    pub fn new(exe: &Path, case_args: Vec<String>, fmu: Option<PathBuf>) -> Result<Self, Error> {
        let dir = tempfile::Builder::new()
            .prefix("gearkv-report")
            .tempdir()
            .map_err(|e| Error::io(&std::env::temp_dir(), e))?;
        if let Ok(mut dirs) = SCRATCH.lock() {
            dirs.push(dir.path().to_path_buf());
        }
        Ok(Runner {
            exe: exe.to_path_buf(),
            case_args,
            fmu,
            dir,
        })
    }

    /// Runs `gearkv <command> <case arguments> <args>` (with `--fmu` when the command
    /// `takes_fmu` and the report was given one); an exit other than 0 is an error naming
    /// the section and the command, with the command's message.
    pub fn run(
        &self,
        section: &str,
        command: &str,
        takes_fmu: bool,
        args: &[Arg],
    ) -> Result<Ran, Error> {
        let mut real: Vec<String> = vec![command.to_string()];
        real.extend(self.case_args.iter().cloned());
        if let (true, Some(f)) = (takes_fmu, &self.fmu) {
            real.extend(["--fmu".to_string(), f.display().to_string()]);
        }
        let mut shown = real.clone();
        for a in args {
            match a {
                Arg::Text(t) => {
                    real.push(t.clone());
                    shown.push(t.clone());
                }
                Arg::File(name) => {
                    real.push(self.path(name).display().to_string());
                    shown.push(name.to_string());
                }
            }
        }
        let shown = std::iter::once("gearkv".to_string())
            .chain(shown.iter().map(|a| quoted(a)))
            .collect::<Vec<_>>()
            .join(" ");
        let child = Command::new(&self.exe)
            .args(&real)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .map_err(|e| Error::io(&self.exe, e))?;
        let pid = child.id();
        if let Ok(mut pids) = CHILDREN.lock() {
            pids.push(pid);
        }
        let output = child.wait_with_output();
        if let Ok(mut pids) = CHILDREN.lock() {
            pids.retain(|p| *p != pid);
        }
        let output = output.map_err(|e| Error::io(&self.exe, e))?;
        let stderr = String::from_utf8_lossy(&output.stderr);
        if !output.status.success() {
            let message: Vec<&str> = stderr
                .lines()
                .map(|l| l.strip_prefix("gearkv: error: ").unwrap_or(l))
                .collect();
            return Err(Error::Report {
                section: section.into(),
                command: shown,
                message: message.join("\n"),
            });
        }
        Ok(Ran {
            section: section.into(),
            command: shown,
            stdout: String::from_utf8_lossy(&output.stdout).into_owned(),
            warnings: stderr
                .lines()
                .filter_map(|l| l.strip_prefix("gearkv: warning: "))
                .map(String::from)
                .collect(),
        })
    }

    /// Where the file `name` of a command is written.
    pub fn path(&self, name: &str) -> PathBuf {
        self.dir.path().join(name)
    }

    /// The text of the file `name` a command wrote.
    pub fn read(&self, name: &str) -> Result<String, Error> {
        let p = self.path(name);
        std::fs::read_to_string(&p).map_err(|e| Error::io(&p, e))
    }
}

impl Drop for Runner {
    fn drop(&mut self) {
        if let Ok(mut dirs) = SCRATCH.lock() {
            dirs.retain(|d| d != self.dir.path());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::quoted;

    #[test]
    fn arguments_are_quoted_for_a_shell_only_when_needed() {
        assert_eq!(quoted("--points"), "--points");
        assert_eq!(quoted("mesh.damping_ratio=0.05"), "mesh.damping_ratio=0.05");
        assert_eq!(quoted("this case's pair=2.2"), r"'this case'\''s pair=2.2'");
        assert_eq!(quoted(""), "''");
    }
}
