//! `seisfe-validation list` / `run ID... --out DIR [--quick]` (ARCHITECTURE.md): each entry's
//! JSON, SVG and PNG, and `DIR/index.html`, the report of the run.

use seisfe_validation::html::{write_index, Ran};
use seisfe_validation::{registry, run_entry, RunOptions};
use std::path::PathBuf;
use std::process::ExitCode;

fn usage() -> ExitCode {
    eprintln!(
        "usage: seisfe-validation list\n       seisfe-validation run ID...|all --out DIR [--quick]"
    );
    ExitCode::from(2)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let entries = registry();
    match args.first().map(String::as_str) {
        Some("list") => {
            for e in &entries {
                println!("{:<10} {:<10} {}", e.id, e.status.as_str(), e.title);
            }
            ExitCode::SUCCESS
        }
        Some("run") => {
            let mut ids = Vec::new();
            let mut out = None;
            let mut opts = RunOptions::default();
            let mut it = args[1..].iter();
            while let Some(a) = it.next() {
                match a.as_str() {
                    "--out" => match it.next() {
                        Some(d) => out = Some(PathBuf::from(d)),
                        None => return usage(),
                    },
                    "--quick" => opts.quick = true,
                    id => ids.push(id.to_string()),
                }
            }
            let Some(out) = out else { return usage() };
            if ids.is_empty() {
                return usage();
            }
            let selected: Vec<_> = if ids.iter().any(|i| i == "all") {
                entries.iter().collect()
            } else {
                let mut sel = Vec::new();
                for id in &ids {
                    match entries.iter().find(|e| e.id == id) {
                        Some(e) => sel.push(e),
                        None => {
                            eprintln!("unknown entry `{id}` (see `list`)");
                            return ExitCode::from(2);
                        }
                    }
                }
                sel
            };
            let mut failed = 0;
            let start = std::time::Instant::now();
            let mut ran = Vec::new();
            for e in selected {
                let result = run_entry(e, &opts, &out);
                match &result {
                    Ok(r) => {
                        let bad = r.checks.iter().filter(|c| !c.pass).count();
                        println!(
                            "{:<10} {:>3} checks, {} failed, {:.1} s",
                            r.id,
                            r.checks.len(),
                            bad,
                            r.seconds
                        );
                        for c in r.checks.iter().filter(|c| !c.pass) {
                            println!(
                                "    FAIL {}: {} vs {} (tol {} {})",
                                c.name, c.value, c.reference, c.tolerance, c.unit
                            );
                        }
                        if bad > 0 {
                            failed += 1;
                        }
                    }
                    Err(err) => {
                        println!("{:<10} ERROR {err}", e.id);
                        failed += 1;
                    }
                }
                ran.push(Ran {
                    entry: e,
                    result: result.map_err(|err| err.to_string()),
                });
            }
            let seconds = start.elapsed().as_secs_f64();
            if let Err(err) = write_index(&out, &ran, opts.quick, seconds) {
                eprintln!("writing {}: {err}", out.join("index.html").display());
                return ExitCode::FAILURE;
            }
            println!(
                "{} entries in {seconds:.0} s; report: {}",
                ran.len(),
                out.join("index.html").display()
            );
            if failed > 0 {
                ExitCode::FAILURE
            } else {
                ExitCode::SUCCESS
            }
        }
        _ => usage(),
    }
}
