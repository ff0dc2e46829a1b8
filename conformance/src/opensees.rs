//! Real OpenSees: OpenSeesRT (`pip install opensees`) runs a Tcl script as
//! `python -m opensees script.tcl`.
//!
//! The Python is `$OPENSEES_PYTHON` when set, else the virtual environment
//! `target/opensees-venv` (made on first use with `python3 -m venv` and
//! `pip install opensees`, so a fresh machine with network needs nothing else).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// How to get OpenSees when none is found.
pub const HOW_TO_GET: &str = "real OpenSees is needed: `python3 -m venv V && V/bin/pip install \
opensees`, then `export OPENSEES_PYTHON=V/bin/python` (or let the suite make target/opensees-venv \
itself, which needs python3 with venv and network)";

fn has_opensees(python: &Path) -> bool {
    Command::new(python)
        .args(["-c", "import opensees"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// The target folder of the workspace (`$CARGO_TARGET_DIR` or `target/` at its root).
fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| crate::crate_dir().join("..").join("target"))
}

/// The Python that runs OpenSees, making `target/opensees-venv` when needed.
pub fn python() -> Result<PathBuf, String> {
    if let Some(p) = std::env::var_os("OPENSEES_PYTHON") {
        let p = PathBuf::from(p);
        return if has_opensees(&p) {
            Ok(p)
        } else {
            Err(format!(
                "OPENSEES_PYTHON={} cannot import opensees; {HOW_TO_GET}",
                p.display()
            ))
        };
    }
    let venv = target_dir().join("opensees-venv");
    let py = venv.join("bin").join("python");
    if has_opensees(&py) {
        return Ok(py);
    }
    eprintln!("conformance: installing OpenSees into {}", venv.display());
    let run = |cmd: &mut Command, what: &str| -> Result<(), String> {
        let out = cmd
            .output()
            .map_err(|e| format!("{what}: {e}; {HOW_TO_GET}"))?;
        if out.status.success() {
            Ok(())
        } else {
            Err(format!(
                "{what} failed: {}; {HOW_TO_GET}",
                String::from_utf8_lossy(&out.stderr).trim()
            ))
        }
    };
    run(
        Command::new("python3").arg("-m").arg("venv").arg(&venv),
        "python3 -m venv",
    )?;
    run(
        Command::new(&py).args(["-m", "pip", "install", "-q", "opensees"]),
        "pip install opensees",
    )?;
    if has_opensees(&py) {
        Ok(py)
    } else {
        Err(format!(
            "{} still cannot import opensees; {HOW_TO_GET}",
            py.display()
        ))
    }
}

/// What an OpenSees run gave.
#[derive(Clone, Debug)]
pub struct Run {
    /// Exit status (None: killed after the time limit).
    pub code: Option<i32>,
    /// stdout and stderr together.
    pub output: String,
}

/// Runs `script` (a file name in `dir`) with OpenSees in `dir`, killed after `limit`.
pub fn run(python: &Path, dir: &Path, script: &str, limit: Duration) -> Result<Run, String> {
    let log = dir.join(".opensees.log");
    let file = std::fs::File::create(&log).map_err(|e| e.to_string())?;
    let err = file.try_clone().map_err(|e| e.to_string())?;
    let mut child = Command::new(python)
        .args(["-m", "opensees", script])
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(file)
        .stderr(err)
        .spawn()
        .map_err(|e| format!("cannot start {}: {e}", python.display()))?;
    let start = Instant::now();
    let code = loop {
        if let Some(s) = child.try_wait().map_err(|e| e.to_string())? {
            break s.code();
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    let output = std::fs::read_to_string(&log).unwrap_or_default();
    let _ = std::fs::remove_file(&log);
    Ok(Run { code, output })
}
