//! Runs the scripts of the manifest through OpenSees and seisfe and judges each against
//! its expectation.

use crate::compare::{compare_files, FileDiff};
use crate::manifest::{Entry, Expect};
use crate::opensees;
use seisfe_cli::{run_script, Ending, RunMode};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, PoisonError};
use std::time::Duration;

/// Longest an OpenSees run of one script may take.
pub const OPENSEES_LIMIT: Duration = Duration::from_secs(60);

/// seisfe's Tcl front end changes the process's working directory to the script's folder
/// (`cd`, as OpenSees is run from there): one seisfe run at a time.
static SEISFE_CWD: Mutex<()> = Mutex::new(());

/// How seisfe ended.
#[derive(Clone, Debug, PartialEq)]
pub enum SeisfeEnd {
    /// Ran to the end.
    Completed,
    /// Stopped with this one-line error (or a non-zero `exit`).
    Error(String),
}

/// The result of one script.
#[derive(Clone, Debug)]
pub struct Report {
    /// The manifest entry.
    pub entry: Entry,
    /// Each file OpenSees wrote, with its comparison.
    pub files: Vec<(String, FileDiff)>,
    /// The worst file error (0 with no file, infinite when a file is missing or malformed).
    pub error: f64,
    /// How seisfe ended.
    pub seisfe: SeisfeEnd,
    /// `None` when the script behaves as the manifest says, else why not.
    pub failure: Option<String>,
}

impl Report {
    /// The measured agreement as the README shows it.
    pub fn agreement(&self) -> String {
        match &self.seisfe {
            SeisfeEnd::Error(m) => format!("seisfe stops: `{}`", m.replace('|', "\\|")),
            SeisfeEnd::Completed if self.error.is_finite() => format!("{:.1e}", self.error),
            SeisfeEnd::Completed => {
                let worst = self.files.iter().find(|(_, d)| d.error.is_infinite());
                match worst {
                    Some((f, d)) => format!("`{f}`: {}", d.detail),
                    None => "differs".into(),
                }
            }
        }
    }
}

fn files_in(dir: &Path) -> BTreeSet<String> {
    std::fs::read_dir(dir)
        .map(|r| {
            r.filter_map(|e| e.ok())
                .filter(|e| e.path().is_file())
                .map(|e| e.file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default()
}

/// A fresh copy of the files of `from` in `to`.
fn copy_folder(from: &Path, to: &Path) -> Result<(), String> {
    let _ = std::fs::remove_dir_all(to);
    std::fs::create_dir_all(to).map_err(|e| format!("{}: {e}", to.display()))?;
    for f in files_in(from) {
        std::fs::copy(from.join(&f), to.join(&f)).map_err(|e| format!("copy {f}: {e}"))?;
    }
    Ok(())
}

fn run_seisfe(dir: &Path, script: &str) -> SeisfeEnd {
    let _guard = SEISFE_CWD.lock().unwrap_or_else(PoisonError::into_inner);
    let back = std::env::current_dir().ok();
    let mode = RunMode {
        out_dir: dir.to_path_buf(),
        check_only: false,
        progress: false,
        record: false,
        registry: std::sync::Arc::new(seisfe_cli::Registry::builtin()),
    };
    let end = match run_script(&dir.join(script), mode) {
        Err(e) => SeisfeEnd::Error(e),
        Ok(mut outcome) => {
            let closed = outcome.session.close_recorders();
            match (outcome.ending, closed) {
                (Ending::Error { message, .. }, _) => SeisfeEnd::Error(message),
                (Ending::Exit(n), _) => SeisfeEnd::Error(format!("exit {n}")),
                (Ending::Completed, Err(e)) => SeisfeEnd::Error(e.to_string()),
                (Ending::Completed, Ok(())) => SeisfeEnd::Completed,
            }
        }
    };
    if let Some(b) = back {
        let _ = std::env::set_current_dir(b);
    }
    end
}

/// Runs one script in `scratch` (two fresh copies of its folder: `opensees/`, `seisfe/`).
pub fn run_entry(python: &Path, scripts: &Path, scratch: &Path, entry: &Entry) -> Report {
    let file = Path::new(&entry.file);
    let name = file
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let folder = scripts.join(file.parent().unwrap_or(Path::new("")));
    let stem = entry.file.trim_end_matches(".tcl").replace('/', "-");
    let (os_dir, sf_dir) = (
        scratch.join(&stem).join("opensees"),
        scratch.join(&stem).join("seisfe"),
    );
    let mut report = Report {
        entry: entry.clone(),
        files: Vec::new(),
        error: 0.0,
        seisfe: SeisfeEnd::Completed,
        failure: None,
    };
    if let Err(e) = copy_folder(&folder, &os_dir).and_then(|_| copy_folder(&folder, &sf_dir)) {
        report.failure = Some(e);
        return report;
    }
    let before = files_in(&os_dir);
    let os = match opensees::run(python, &os_dir, &name, OPENSEES_LIMIT) {
        Ok(r) => r,
        Err(e) => {
            report.failure = Some(e);
            return report;
        }
    };
    report.seisfe = run_seisfe(&sf_dir, &name);
    if os.code != Some(0) {
        let tail: Vec<&str> = os.output.lines().rev().take(4).collect();
        report.failure = Some(format!(
            "OpenSees itself fails (exit {:?}): {}",
            os.code,
            tail.join(" | ")
        ));
        return report;
    }
    for f in files_in(&os_dir).difference(&before) {
        let d = compare_files(&os_dir.join(f), &sf_dir.join(f));
        report.error = report.error.max(d.error);
        report.files.push((f.clone(), d));
    }
    report.failure = judge(&report);
    report
}

fn judge(r: &Report) -> Option<String> {
    let e = &r.entry;
    let matches = r.seisfe == SeisfeEnd::Completed && r.error <= e.tolerance;
    let worst = || {
        r.files
            .iter()
            .max_by(|a, b| a.1.error.total_cmp(&b.1.error))
            .map(|(f, d)| format!("{f}: {:.3e} at {}", d.error, d.detail))
            .unwrap_or_default()
    };
    if r.files.is_empty() && e.expect != Expect::Unsupported {
        return Some("OpenSees wrote no file: nothing to compare".into());
    }
    match e.expect {
        Expect::Match if matches => None,
        Expect::Match => Some(match &r.seisfe {
            SeisfeEnd::Error(m) => format!("seisfe stops: {m}"),
            SeisfeEnd::Completed => format!("differs beyond {:e}: {}", e.tolerance, worst()),
        }),
        Expect::KnownDifference if matches => Some(format!(
            "known-difference now matches within {:e} (worst {:.3e}): make it `match`",
            e.tolerance, r.error
        )),
        Expect::KnownDifference => None,
        Expect::Unsupported => {
            let word = e.command.as_deref().unwrap_or("");
            match &r.seisfe {
                SeisfeEnd::Error(m) if m.contains(word) && !m.contains('\n') => None,
                SeisfeEnd::Error(m) => Some(format!("seisfe's error does not name '{word}': {m}")),
                SeisfeEnd::Completed => Some(format!(
                    "seisfe now runs it (worst {:.3e}): make it `match` or `known-difference`",
                    r.error
                )),
            }
        }
    }
}

/// The entries whose file starts with one of the comma-separated prefixes of
/// `$CONFORMANCE_ONLY` (e.g. `static/,pdelta/cantilever`), all without it.
pub fn selected(entries: Vec<Entry>) -> Vec<Entry> {
    match std::env::var("CONFORMANCE_ONLY") {
        Ok(only) if !only.is_empty() => entries
            .into_iter()
            .filter(|e| only.split(',').any(|p| e.file.starts_with(p.trim())))
            .collect(),
        _ => entries,
    }
}

/// Runs every entry on `threads` worker threads; reports in manifest order.
pub fn run_all(entries: &[Entry], threads: usize) -> Result<Vec<Report>, String> {
    let python = opensees::python()?;
    let scripts = crate::crate_dir().join("scripts");
    let scratch: PathBuf =
        std::env::temp_dir().join(format!("seisfe-conformance-{}", std::process::id()));
    let next = Mutex::new(0usize);
    let done: Mutex<Vec<(usize, Report)>> = Mutex::new(Vec::new());
    std::thread::scope(|sc| {
        for _ in 0..threads.max(1) {
            sc.spawn(|| loop {
                let k = {
                    let mut n = next.lock().unwrap_or_else(PoisonError::into_inner);
                    *n += 1;
                    *n - 1
                };
                let Some(e) = entries.get(k) else { break };
                let r = run_entry(&python, &scripts, &scratch, e);
                done.lock()
                    .unwrap_or_else(PoisonError::into_inner)
                    .push((k, r));
            });
        }
    });
    let _ = std::fs::remove_dir_all(&scratch);
    let mut done = done.into_inner().unwrap_or_else(PoisonError::into_inner);
    done.sort_by_key(|(k, _)| *k);
    Ok(done.into_iter().map(|(_, r)| r).collect())
}

/// The README table (markdown) of `reports`.
pub fn table(reports: &[Report]) -> String {
    let mut s = String::from(
        "| script | category | expect | tolerance | measured (max column error / peak) |\n|---|---|---|---|---|\n",
    );
    for r in reports {
        let e = &r.entry;
        let expect = match e.expect {
            Expect::Match => "match".to_string(),
            Expect::KnownDifference => format!(
                "known-difference: {}",
                e.reason.as_deref().unwrap_or("").replace('|', "\\|")
            ),
            Expect::Unsupported => {
                format!("unsupported (`{}`)", e.command.as_deref().unwrap_or(""))
            }
        };
        s.push_str(&format!(
            "| `{}` | {} | {} | {:.0e} | {} |\n",
            e.file,
            e.category,
            expect,
            e.tolerance,
            r.agreement()
        ));
    }
    s
}

/// Per category: scripts, how many match, worst error of the matching ones.
pub fn summary(reports: &[Report]) -> String {
    let mut cats: std::collections::BTreeMap<&str, (usize, usize, f64)> = Default::default();
    for r in reports {
        let c = cats.entry(r.entry.category.as_str()).or_default();
        c.0 += 1;
        if r.seisfe == SeisfeEnd::Completed && r.error <= r.entry.tolerance {
            c.1 += 1;
            c.2 = c.2.max(r.error);
        }
    }
    let mut s =
        String::from("| category | scripts | match | worst matching error |\n|---|---|---|---|\n");
    let (mut n, mut m) = (0, 0);
    for (c, (k, ok, w)) in &cats {
        s.push_str(&format!("| {c} | {k} | {ok} | {w:.1e} |\n"));
        n += k;
        m += ok;
    }
    s.push_str(&format!("| **all** | {n} | {m} | |\n"));
    s
}
