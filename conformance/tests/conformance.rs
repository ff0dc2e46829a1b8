//! Every script of `manifest.toml` through real OpenSees and through seisfe: a `match`
//! script must agree within its tolerance, a `known-difference` script must still differ,
//! an `unsupported` script must stop seisfe with a one-line error naming the command.

use seisfe_conformance::{crate_dir, manifest, suite};

#[test]
fn scripts_behave_as_the_manifest_says() {
    let entries = manifest::load(&crate_dir()).expect("manifest");
    assert!(
        entries.len() >= 80,
        "{} scripts, the suite keeps at least 80",
        entries.len()
    );
    let entries = suite::selected(entries);
    let start = std::time::Instant::now();
    let reports = suite::run_all(&entries, 2).unwrap_or_else(|e| panic!("{e}"));
    eprintln!("{}", suite::summary(&reports));
    let failures: Vec<String> = reports
        .iter()
        .filter_map(|r| r.failure.as_ref().map(|f| format!("{}: {f}", r.entry.file)))
        .collect();
    eprintln!(
        "{} scripts in {:.1} s",
        reports.len(),
        start.elapsed().as_secs_f64()
    );
    for f in &failures {
        eprintln!("FAIL {f}");
    }
    assert!(
        failures.is_empty(),
        "{} of {} scripts:\n{}",
        failures.len(),
        reports.len(),
        failures.join("\n")
    );
}
