//! `seisfe run --threads N`: a fiber frame whose elements are updated in parallel writes the
//! same bytes on 1, 2 and 3 threads (the elements are independent and assembled in a fixed
//! order), and a bad thread count is refused.

mod common;

use std::process::Command;

/// The conformance suite's fiber frame (4 forceBeamColumn of 10 fibers at 5 points, so its
/// state cost passes the parallel threshold) under a base excitation.
const FRAME: &str = "../conformance/scripts/dynamic/fiber_frame_rayleigh_current.tcl";

fn run_with(threads: &str, dir: &std::path::Path) -> std::process::Output {
    let script = std::fs::canonicalize(FRAME).expect("conformance script");
    Command::new(env!("CARGO_BIN_EXE_seisfe"))
        .args(["run", "--quiet", "--threads", threads])
        .arg(&script)
        .arg("--out")
        .arg(dir)
        .current_dir(dir)
        .output()
        .expect("run seisfe")
}

#[test]
fn results_do_not_depend_on_the_number_of_threads() {
    let files = ["disp.out", "reac.out"];
    let mut first: Option<Vec<Vec<u8>>> = None;
    for threads in ["1", "2", "3"] {
        let dir = common::scratch(&format!("threads-{threads}"));
        let out = run_with(threads, &dir);
        assert!(out.status.success(), "{}", common::stderr(&out));
        let written: Vec<Vec<u8>> = files
            .iter()
            .map(|f| std::fs::read(dir.join(f)).expect("recorder file"))
            .collect();
        assert!(written.iter().all(|w| w.len() > 1000), "files written");
        match &first {
            None => first = Some(written),
            Some(f) => assert!(*f == written, "{threads} threads differ from 1"),
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn a_zero_thread_count_is_refused() {
    let dir = common::scratch("threads-zero");
    let out = run_with("0", &dir);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        common::stderr(&out).contains("--threads"),
        "{}",
        common::stderr(&out)
    );
    let _ = std::fs::remove_dir_all(&dir);
}
