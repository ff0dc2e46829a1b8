//! `manifest.toml`: one `[[script]]` table per script of `scripts/`.
//!
//! ```toml
//! [[script]]
//! file = "static/cantilever.tcl"   # under scripts/; its folder is its category
//! category = "static"
//! tolerance = 1e-9                 # of each column's peak
//! expect = "match"                 # or "known-difference" (with reason) or "unsupported"
//! reason = "..."                   # required unless expect = "match"
//! command = "..."                  # unsupported: what seisfe's one-line error must name
//! ```

use serde::Deserialize;
use std::path::Path;

/// What the suite expects of a script.
#[derive(Clone, Copy, Debug, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum Expect {
    /// Every file within the tolerance.
    Match,
    /// seisfe differs from OpenSees for the documented reason: the suite fails when the
    /// script starts matching, so the entry is moved to `match`.
    KnownDifference,
    /// seisfe refuses a command of the script with a one-line error naming it.
    Unsupported,
}

/// One script.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Entry {
    /// Path under `scripts/`.
    pub file: String,
    /// Its category (the folder).
    pub category: String,
    /// Largest column error (relative to the column's peak) that counts as agreement.
    pub tolerance: f64,
    /// What is expected.
    pub expect: Expect,
    /// Why it differs or is refused (issue, OpenSees source).
    #[serde(default)]
    pub reason: Option<String>,
    /// `unsupported`: the word seisfe's error names.
    #[serde(default)]
    pub command: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    script: Vec<Entry>,
}

/// Reads and checks the manifest: categories match folders, reasons are given, every script
/// under `scripts/` is listed once and every listed script exists.
pub fn load(dir: &Path) -> Result<Vec<Entry>, String> {
    let path = dir.join("manifest.toml");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let entries = toml::from_str::<File>(&text)
        .map_err(|e| format!("{}: {e}", path.display()))?
        .script;
    let mut listed = std::collections::BTreeSet::new();
    for e in &entries {
        let folder = e.file.split('/').next().unwrap_or("");
        if folder != e.category || !e.file.ends_with(".tcl") {
            return Err(format!(
                "{}: category '{}' is not its folder (scripts/<category>/NAME.tcl)",
                e.file, e.category
            ));
        }
        if !(e.tolerance > 0.0 && e.tolerance < 1.0) {
            return Err(format!(
                "{}: tolerance {} not in (0, 1)",
                e.file, e.tolerance
            ));
        }
        if e.expect != Expect::Match && e.reason.as_deref().unwrap_or("").is_empty() {
            return Err(format!("{}: '{:?}' needs a reason", e.file, e.expect));
        }
        if (e.expect == Expect::Unsupported) != e.command.is_some() {
            return Err(format!(
                "{}: 'command' goes with expect = \"unsupported\"",
                e.file
            ));
        }
        if !dir.join("scripts").join(&e.file).is_file() {
            return Err(format!("{}: listed but not in scripts/", e.file));
        }
        if !listed.insert(e.file.clone()) {
            return Err(format!("{}: listed twice", e.file));
        }
    }
    for cat in read_dir(&dir.join("scripts"))? {
        if !cat.is_dir() {
            continue;
        }
        for f in read_dir(&cat)? {
            if f.extension().is_some_and(|x| x == "tcl") {
                let rel = f
                    .strip_prefix(dir.join("scripts"))
                    .map_err(|e| e.to_string())?
                    .to_string_lossy()
                    .replace('\\', "/");
                if !listed.contains(&rel) {
                    return Err(format!("scripts/{rel} is not in manifest.toml"));
                }
            }
        }
    }
    Ok(entries)
}

fn read_dir(dir: &Path) -> Result<Vec<std::path::PathBuf>, String> {
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .map_err(|e| format!("cannot list {}: {e}", dir.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    v.sort();
    Ok(v)
}
