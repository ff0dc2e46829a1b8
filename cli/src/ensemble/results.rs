//! `DIR/results.csv`: one row per case, appended as each case ends with one `write` of the
//! complete line followed by `fsync` (once for the rows that arrived together: group
//! commit); a SIGKILL leaves whole rows and at most one partial last line, which `--resume`
//! drops. Once every case has its row the file is rewritten in plan order (temporary file,
//! fsync, rename).

use super::csv;
use super::plan::Plan;
use std::collections::BTreeMap;
use std::fs::{File, OpenOptions};
use std::io::Write;
use std::path::{Path, PathBuf};

/// How a case ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    /// The script ran to its end and every quantity was read.
    Ok,
    /// The analysis did not converge (the last `analyze` failed or the script exited
    /// non-zero) after the script's own fallbacks.
    Nonconvergence,
    /// Bad input: the record, the script, a recorder file.
    Error,
    /// A panic, caught at the case boundary.
    Panic,
}

impl Status {
    /// The word in `results.csv`.
    pub fn word(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::Nonconvergence => "nonconvergence",
            Status::Error => "error",
            Status::Panic => "panic",
        }
    }

    /// The status of a word of `results.csv`.
    pub fn parse(word: &str) -> Option<Status> {
        [
            Status::Ok,
            Status::Nonconvergence,
            Status::Error,
            Status::Panic,
        ]
        .into_iter()
        .find(|s| s.word() == word)
    }
}

/// One row of `results.csv`.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// The case id.
    pub case: String,
    /// The record's name.
    pub record: String,
    /// The scale factor applied to the record (empty when it could not be computed).
    pub scale: Option<f64>,
    /// The intensity of the scaled record.
    pub im: Option<f64>,
    /// The parameter values.
    pub params: Vec<String>,
    /// How the case ended.
    pub status: Status,
    /// The error message (empty when ok).
    pub error: String,
    /// The quantities, in plan order (empty when not available).
    pub quantities: Vec<Option<f64>>,
    /// Collapse (IDA plans with a collapse limit).
    pub collapse: Option<bool>,
    /// Wall time of the case (s).
    pub wall: f64,
    /// The rank that ran it (0 in one process).
    pub rank: usize,
}

fn number(v: Option<f64>) -> String {
    v.map(|v| v.to_string()).unwrap_or_default()
}

/// The columns of `results.csv` for `plan`.
pub fn header(plan: &Plan) -> Vec<String> {
    let mut h: Vec<String> = ["case", "record", "scale", "im"].map(String::from).into();
    h.extend(plan.param_names().iter().map(|n| n.to_string()));
    h.push("status".into());
    h.push("error".into());
    h.extend(plan.quantities.iter().map(|q| q.name.clone()));
    if has_collapse(plan) {
        h.push("collapse".into());
    }
    h.push("wall_s".into());
    h.push("rank".into());
    h
}

/// Whether `results.csv` of `plan` has a collapse column.
pub fn has_collapse(plan: &Plan) -> bool {
    plan.ida
        .as_ref()
        .is_some_and(|i| i.collapse_limit.is_some())
}

impl Row {
    /// The row as one CSV line with its line break; `collapse_column`: the plan has one.
    pub fn line(&self, collapse_column: bool) -> String {
        let mut f = vec![
            self.case.clone(),
            self.record.clone(),
            number(self.scale),
            number(self.im),
        ];
        f.extend(self.params.iter().cloned());
        f.push(self.status.word().into());
        f.push(self.error.clone());
        f.extend(self.quantities.iter().map(|q| number(*q)));
        if collapse_column {
            f.push(match self.collapse {
                Some(true) => "1".into(),
                Some(false) => "0".into(),
                None => String::new(),
            });
        }
        f.push(format!("{:.3}", self.wall));
        f.push(self.rank.to_string());
        let mut l = csv::line(&f);
        l.push('\n');
        l
    }

    /// The row of a line of `results.csv` written for `plan`.
    pub fn parse(line: &str, plan: &Plan) -> Result<Row, String> {
        let f = csv::split(line).ok_or("unclosed quote")?;
        let (np, nq) = (plan.params.len(), plan.quantities.len());
        let collapse_column = has_collapse(plan);
        let width = 8 + np + nq + usize::from(collapse_column);
        if f.len() != width {
            return Err(format!("{} fields, {width} expected", f.len()));
        }
        let opt = |s: &str| -> Result<Option<f64>, String> {
            if s.is_empty() {
                Ok(None)
            } else {
                s.parse()
                    .map(Some)
                    .map_err(|_| format!("'{s}' is not a number"))
            }
        };
        let at = 4 + np;
        let status = Status::parse(&f[at]).ok_or_else(|| format!("bad status '{}'", f[at]))?;
        let quantities = f[at + 2..at + 2 + nq]
            .iter()
            .map(|s| opt(s))
            .collect::<Result<Vec<_>, _>>()?;
        let mut next = at + 2 + nq;
        let collapse = if collapse_column {
            next += 1;
            match f[next - 1].as_str() {
                "1" => Some(true),
                "0" => Some(false),
                _ => None,
            }
        } else {
            None
        };
        Ok(Row {
            case: f[0].clone(),
            record: f[1].clone(),
            scale: opt(&f[2])?,
            im: opt(&f[3])?,
            params: f[4..at].to_vec(),
            status,
            error: f[at + 1].clone(),
            quantities,
            collapse,
            wall: opt(&f[next])?.unwrap_or(0.0),
            rank: f[next + 1]
                .parse()
                .map_err(|_| format!("bad rank '{}'", f[next + 1]))?,
        })
    }
}

/// The open `results.csv`: rows are appended (one `write` and an `fsync` each).
pub struct Results {
    path: PathBuf,
    file: File,
    collapse_column: bool,
    /// Every row of the file so far, by case id.
    pub rows: BTreeMap<String, Row>,
}

impl Results {
    /// Opens `dir/results.csv` for `plan`: a new file with its header, or with `resume`
    /// the existing one (a partial last line dropped; its rows kept). Without `resume` an
    /// existing file is an error, so a finished study is never overwritten.
    pub fn open(dir: &Path, plan: &Plan, resume: bool) -> Result<Results, String> {
        let path = dir.join("results.csv");
        let head = csv::line(&header(plan)) + "\n";
        let mut rows = BTreeMap::new();
        let exists = path.exists();
        if exists && !resume {
            return Err(format!(
                "{} exists: run with --resume to complete it, or choose another --out",
                path.display()
            ));
        }
        if exists {
            let text = std::fs::read_to_string(&path)
                .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
            // a SIGKILL can leave a partial last line (no line break): drop it
            let complete = text.rfind('\n').map_or(0, |i| i + 1);
            let text = &text[..complete];
            let mut lines = text.lines();
            match lines.next() {
                Some(h) if h == head.trim_end() => {}
                None => {}
                Some(_) => {
                    return Err(format!(
                        "{} has other columns than this plan's ({}): it belongs to another plan",
                        path.display(),
                        head.trim_end()
                    ))
                }
            }
            for (n, line) in lines.enumerate() {
                let row = Row::parse(line, plan)
                    .map_err(|e| format!("{} line {}: {e}", path.display(), n + 2))?;
                rows.insert(row.case.clone(), row);
            }
            let body = if text.is_empty() {
                head.clone()
            } else {
                text.to_string()
            };
            if body.len()
                != std::fs::metadata(&path)
                    .map(|m| m.len() as usize)
                    .unwrap_or(0)
            {
                write_atomically(&path, &body)?;
            }
        } else {
            write_atomically(&path, &head)?;
        }
        let file = OpenOptions::new()
            .append(true)
            .open(&path)
            .map_err(|e| format!("cannot open {}: {e}", path.display()))?;
        Ok(Results {
            path,
            file,
            collapse_column: has_collapse(plan),
            rows,
        })
    }

    /// Appends `row`: one write of the whole line, then, with `sync`, fsync (the caller
    /// syncs once after a batch of rows that arrived together: group commit).
    pub fn append(&mut self, row: Row, sync: bool) -> Result<(), String> {
        let line = row.line(self.collapse_column);
        self.file
            .write_all(line.as_bytes())
            .and_then(|()| if sync { self.file.sync_data() } else { Ok(()) })
            .map_err(|e| format!("cannot write {}: {e}", self.path.display()))?;
        self.rows.insert(row.case.clone(), row);
        Ok(())
    }

    /// Rewrites the file with its rows in the order of `order` (case ids; rows of other
    /// cases after them, by id).
    pub fn finish(&self, plan: &Plan, order: &[String]) -> Result<(), String> {
        let mut text = csv::line(&header(plan)) + "\n";
        let mut rest: BTreeMap<&String, &Row> = self.rows.iter().collect();
        for id in order {
            if let Some(row) = rest.remove(id) {
                text.push_str(&row.line(self.collapse_column));
            }
        }
        for row in rest.values() {
            text.push_str(&row.line(self.collapse_column));
        }
        write_atomically(&self.path, &text)
    }
}

/// Writes `text` to `path` through a temporary file in the same folder, fsync and rename.
pub fn write_atomically(path: &Path, text: &str) -> Result<(), String> {
    let tmp = path.with_extension("csv.tmp");
    let io = || -> std::io::Result<()> {
        let mut f = File::create(&tmp)?;
        f.write_all(text.as_bytes())?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    };
    io().map_err(|e| format!("cannot write {}: {e}", path.display()))
}
