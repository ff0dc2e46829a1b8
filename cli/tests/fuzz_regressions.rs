//! Inputs the fuzzers (`cli/fuzz`: `session`, `motions_read`) found, each run here through
//! the same entry point: it must fail with a typed error naming the command, not panic,
//! abort or exhaust memory.

use seisfe_cli::{CliError, Registry, Reply, RunMode, Session};
use std::sync::Arc;

fn session() -> Session {
    Session::new(RunMode {
        out_dir: std::env::temp_dir(),
        check_only: false,
        progress: false,
        record: false,
        registry: Arc::new(Registry::builtin()),
    })
}

/// Runs `line` (words split at blanks, `{}` an empty word) and returns its result.
fn run(s: &mut Session, line: &str) -> Result<Reply, CliError> {
    let mut words: Vec<String> = line
        .split_whitespace()
        .map(|w| {
            if w == "{}" {
                String::new()
            } else {
                w.to_string()
            }
        })
        .collect();
    let name = words.remove(0);
    s.dispatch(&name, words)
}

fn fiber_section(s: &mut Session) {
    for line in [
        "model basic -ndm 2 -ndf 3",
        "uniaxialMaterial Elastic 1 1000",
        "section Fiber 1 {}",
    ] {
        run(s, line).unwrap();
    }
}

/// `patch rect 2 4 12593 ...` made 50,372 fibers per section (valid, only slow: the harness
/// now cuts such counts); counts whose product overflows or exceeds 10^7 fibers used to
/// allocate until the process died. Now a typed error of `patch rect`.
#[test]
fn fiber_counts_beyond_the_limit_are_refused() {
    for (line, why) in [
        (
            "patch rect 1 4294967295 4294967295 -0.2 -0.2 0.2 0.2",
            "10^7 fibers",
        ),
        (
            "patch rect 1 18446744073709551615 2 -0.2 -0.2 0.2 0.2",
            "integer",
        ),
        ("patch quad 1 5000 5000 -1 -1 1 -1 1 1 -1 1", "10^7 fibers"),
        ("patch circ 1 100000 101 0 0 0.1 0.2", "10^7 fibers"),
        ("layer straight 1 10000001 0.1 0 0 1 1", "10^7 fibers"),
        ("layer circ 1 20000000 0.1 0 0 1", "10^7 fibers"),
    ] {
        let mut s = session();
        fiber_section(&mut s);
        let kind: Vec<&str> = line.split(' ').take(2).collect();
        match run(&mut s, line) {
            Err(e) => {
                let msg = e.to_string();
                assert!(msg.contains(&kind.join(" ")), "{line}: {msg}");
                assert!(msg.contains(why), "{line}: {msg}");
            }
            Ok(r) => panic!("{line}: accepted ({r:?})"),
        }
    }
}
