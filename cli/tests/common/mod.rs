//! Helpers: run the built `seisfe` binary on a script in a fresh folder.
#![allow(dead_code)] // each test binary uses a subset of the helpers

use std::path::PathBuf;
use std::process::{Command, Output};

/// A fresh, empty folder for one test.
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("seisfe-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("scratch folder");
    dir
}

/// Writes `script` as `dir/model.tcl` and runs `seisfe run model.tcl --out dir --quiet`.
pub fn run_script(dir: &PathBuf, script: &str) -> Output {
    let path = dir.join("model.tcl");
    std::fs::write(&path, script).expect("write script");
    Command::new(env!("CARGO_BIN_EXE_seisfe"))
        .args(["run", "model.tcl", "--quiet", "--out"])
        .arg(dir)
        .current_dir(dir)
        .output()
        .expect("run seisfe")
}

/// stderr as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Rows of an OpenSees text recorder file.
pub fn rows(path: &PathBuf) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .expect("recorder file")
        .lines()
        .map(|l| {
            l.split_whitespace()
                .map(|w| w.parse().expect("number"))
                .collect()
        })
        .collect()
}
