//! `cargo test` runs the quick form of every entry that finishes in seconds; every check
//! must pass (ARCHITECTURE.md, validation contract).

use seisfe_validation::{registry, run_entry, RunOptions};

#[test]
fn quick_entries_pass_their_checks() {
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("seisfe-validation-quick-{}", std::process::id()));
    let opts = RunOptions { quick: true };
    let mut failures = Vec::new();
    for entry in registry().iter().filter(|e| e.quick_in_tests) {
        match run_entry(entry, &opts, &out) {
            Ok(report) => {
                assert!(!report.checks.is_empty(), "{} has no checks", entry.id);
                for c in report.checks.iter().filter(|c| !c.pass) {
                    failures.push(format!(
                        "{}: {} = {} vs {} (tol {})",
                        entry.id, c.name, c.value, c.reference, c.tolerance
                    ));
                }
                assert!(out.join(format!("{}.json", entry.id)).exists());
            }
            Err(e) => failures.push(format!("{}: {e}", entry.id)),
        }
    }
    assert!(
        failures.is_empty(),
        "failed checks:\n{}",
        failures.join("\n")
    );
}
