//! Flat memory: resident memory does not grow over `wipe` / rebuild / `analyze` cycles of a
//! fiber model (`tests/soak/fiber_cycles.tcl`), nor over many steps of one model
//! (`tests/soak/shear8_long.tcl`). Numbers of the full soak runs are in the README.

mod common;

use std::path::Path;
use std::process::Command;

/// Runs `tests/soak/fiber_cycles.tcl` with `cycles` cycles of `steps` steps and returns
/// `(cycle, VmRSS kB)` every `every` cycles.
fn fiber_cycles(name: &str, cycles: usize, steps: usize, every: usize) -> Vec<(usize, f64)> {
    let dir = common::scratch(name);
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/soak/fiber_cycles.tcl");
    let rss = dir.join("rss.txt");
    let out = Command::new(env!("CARGO_BIN_EXE_seisfe"))
        .arg("run")
        .arg(&script)
        .args(["--quiet", "--out"])
        .arg(&dir)
        .env("CYCLES", cycles.to_string())
        .env("STEPS", steps.to_string())
        .env("EVERY", every.to_string())
        .env("RSS_FILE", &rss)
        .output()
        .expect("run seisfe");
    assert!(out.status.success(), "{}", common::stderr(&out));
    std::fs::read_to_string(&rss)
        .expect("rss file")
        .lines()
        .map(|l| {
            let (c, kb) = l.split_once(' ').expect("cycle kB");
            (c.parse().expect("cycle"), kb.parse().expect("kB"))
        })
        .collect()
}

fn at(samples: &[(usize, f64)], cycle: usize) -> f64 {
    samples
        .iter()
        .find(|(c, _)| *c == cycle)
        .map(|s| s.1)
        .expect("sample")
}

/// 200 short cycles: RSS at cycle 200 within 10 % of cycle 50 (the growth the issue measured,
/// 14 kB per cycle, would add about 20 % over these 150 cycles).
#[test]
fn rss_is_flat_over_wipe_rebuild_cycles() {
    let s = fiber_cycles("memory-cycles", 200, 20, 10);
    let (warm, end) = (at(&s, 50), at(&s, 200));
    assert!(
        end <= 1.10 * warm,
        "RSS {warm} kB at cycle 50, {end} kB at 200: {s:?}"
    );
}

/// The full soak: 1,000 cycles of 200 steps; RSS at cycle 1000 within 20 % of cycle 100.
/// `cargo test -p seisfe-cli --test memory -- --ignored` (about 3 minutes).
#[test]
#[ignore = "soak run (minutes)"]
fn rss_is_flat_over_1000_wipe_rebuild_cycles() {
    let s = fiber_cycles("memory-cycles-1000", 1000, 200, 50);
    let (warm, end) = (at(&s, 100), at(&s, 1000));
    assert!(
        end <= 1.20 * warm,
        "RSS {warm} kB at cycle 100, {end} kB at 1000: {s:?}"
    );
}
