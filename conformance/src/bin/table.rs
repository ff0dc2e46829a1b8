//! `cargo run -p seisfe-conformance --bin conformance-table`: runs the suite and rewrites
//! the tables of `conformance/README.md` between `<!-- summary -->`/`<!-- table -->` and
//! their closing markers with the measured agreement of every script.

use seisfe_conformance::{crate_dir, manifest, suite};
use std::process::ExitCode;

fn replace(text: &str, marker: &str, body: &str) -> Result<String, String> {
    let (open, close) = (format!("<!-- {marker} -->"), format!("<!-- /{marker} -->"));
    let a = text
        .find(&open)
        .ok_or_else(|| format!("README.md has no {open}"))?;
    let b = text
        .find(&close)
        .ok_or_else(|| format!("README.md has no {close}"))?;
    Ok(format!("{}{open}\n{body}{}", &text[..a], &text[b..]))
}

fn main() -> ExitCode {
    let run = || -> Result<usize, String> {
        let dir = crate_dir();
        let entries = manifest::load(&dir)?;
        let reports = suite::run_all(&entries, 2)?;
        let path = dir.join("README.md");
        let text = std::fs::read_to_string(&path).map_err(|e| e.to_string())?;
        let text = replace(&text, "summary", &suite::summary(&reports))?;
        let text = replace(&text, "table", &suite::table(&reports))?;
        std::fs::write(&path, text).map_err(|e| e.to_string())?;
        for r in &reports {
            if let Some(f) = &r.failure {
                eprintln!("{}: {f}", r.entry.file);
            }
        }
        Ok(reports.iter().filter(|r| r.failure.is_some()).count())
    };
    match run() {
        Ok(0) => ExitCode::SUCCESS,
        Ok(n) => {
            eprintln!("{n} scripts do not behave as the manifest says");
            ExitCode::from(1)
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}
