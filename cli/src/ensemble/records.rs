//! The `[records]` table of a plan: files named one by one, or the rows of the records'
//! `MANIFEST.csv` that pass a filter, in the data directory
//! ([`seisfe::motions::data::data_path`], `$SEISFE_DATA`).

use super::csv;
use super::plan::Record;
use seisfe::motions::data::data_dir;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The `[records]` table.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RecordSpec {
    /// The folder of the records, relative to the data directory (default `ground_motions`)
    /// or absolute.
    pub dir: Option<PathBuf>,
    /// Record files: names relative to `dir`, or absolute paths.
    pub files: Option<Vec<String>>,
    /// A filter of `dir/MANIFEST.csv`.
    pub manifest: Option<ManifestFilter>,
}

/// Which rows of `MANIFEST.csv` to take (all conditions hold), in the manifest's order.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ManifestFilter {
    /// Column = value (exact text).
    #[serde(default)]
    pub equal: BTreeMap<String, String>,
    /// Column >= value (numeric columns).
    #[serde(default)]
    pub min: BTreeMap<String, f64>,
    /// Column <= value (numeric columns).
    #[serde(default)]
    pub max: BTreeMap<String, f64>,
    /// At most this many records (the first that pass).
    pub limit: Option<usize>,
}

/// The folder of the records.
fn records_dir(spec: &RecordSpec) -> PathBuf {
    let dir = spec
        .dir
        .clone()
        .unwrap_or_else(|| PathBuf::from("ground_motions"));
    if dir.is_absolute() {
        dir
    } else {
        data_dir().join(dir)
    }
}

/// The records of `spec`, with absolute paths (a missing file is kept: its cases fail
/// with the error that says where to get it).
pub fn resolve(spec: &RecordSpec) -> Result<Vec<Record>, String> {
    let dir = records_dir(spec);
    let dir = std::path::absolute(&dir).unwrap_or(dir);
    let names = match (&spec.files, &spec.manifest) {
        (Some(files), None) => files.clone(),
        (None, Some(filter)) => manifest_rows(&dir.join("MANIFEST.csv"), filter)?,
        _ => return Err("[records] needs exactly one of files and manifest".into()),
    };
    if names.is_empty() {
        return Err("[records] selects no record".into());
    }
    Ok(names
        .into_iter()
        .map(|name| {
            let path = if Path::new(&name).is_absolute() {
                PathBuf::from(&name)
            } else {
                dir.join(&name)
            };
            Record { name, path }
        })
        .collect())
}

/// The file names of the rows of the manifest at `path` that pass `filter`.
fn manifest_rows(path: &Path, filter: &ManifestFilter) -> Result<Vec<String>, String> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        format!(
            "cannot read the records' manifest '{}': {e} (set SEISFE_DATA to the folder that \
             holds ground_motions/)",
            path.display()
        )
    })?;
    let mut lines = text.lines();
    let header = lines
        .next()
        .and_then(csv::split)
        .ok_or_else(|| format!("{}: no header line", path.display()))?;
    let column = |name: &str| -> Result<usize, String> {
        header.iter().position(|h| h == name).ok_or_else(|| {
            format!(
                "{}: no column '{name}' (columns: {})",
                path.display(),
                header.join(", ")
            )
        })
    };
    let file_col = column("file")?;
    let equal: Vec<(usize, &String)> = filter
        .equal
        .iter()
        .map(|(c, v)| Ok((column(c)?, v)))
        .collect::<Result<_, String>>()?;
    let bound = |m: &BTreeMap<String, f64>| -> Result<Vec<(usize, f64)>, String> {
        m.iter().map(|(c, v)| Ok((column(c)?, *v))).collect()
    };
    let (min, max) = (bound(&filter.min)?, bound(&filter.max)?);
    let number = |row: &[String], c: usize| row.get(c).and_then(|v| v.trim().parse::<f64>().ok());
    let mut names = Vec::new();
    for (n, line) in lines.enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let row = csv::split(line)
            .ok_or_else(|| format!("{}: line {}: unclosed quote", path.display(), n + 2))?;
        let pass = equal
            .iter()
            .all(|(c, v)| row.get(*c).is_some_and(|x| x == *v))
            && min
                .iter()
                .all(|(c, v)| number(&row, *c).is_some_and(|x| x >= *v))
            && max
                .iter()
                .all(|(c, v)| number(&row, *c).is_some_and(|x| x <= *v));
        if pass {
            if let Some(name) = row.get(file_col) {
                names.push(name.clone());
            }
        }
        if filter.limit.is_some_and(|l| names.len() >= l) {
            break;
        }
    }
    Ok(names)
}
