//! Time per step against model size (`benches/README.md`, "Scaling with model size"):
//! `benches/opensees/frame3d.tcl` with `NX = NY = n` bays and `NZ = 2n` stories, elastic
//! (elasticBeamColumn) and fiber (dispBeamColumn of Steel02 W sections), built through the
//! CLI's Tcl front end exactly as `seisfe run` builds it (gravity in one step and one
//! Newmark step), then one `analyze 1 0.01` per sample through the same session.
//! `SCALING_SIZES=4,6,9,13` picks the sizes n (default 4, 6, 9: 1,200, 3,528 and 10,800
//! free DOF).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use seisfe_cli::{run_script_with, Ending, Registry, RunMode, Session};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

/// The sizes n of the sweep, from `SCALING_SIZES` or the default.
fn sizes() -> Vec<usize> {
    std::env::var("SCALING_SIZES")
        .ok()
        .map(|s| s.split(',').filter_map(|w| w.trim().parse().ok()).collect())
        .unwrap_or_else(|| vec![4, 6, 9])
}

/// A folder of its own for the script's recorder and timing files.
fn work_dir() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("seisfe-scaling-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temporary folder");
    dir
}

/// The frame of `kind` with n x n bays and 2n stories after gravity and one Newmark step,
/// and its number of free DOF.
fn frame(kind: &str, n: usize, dir: &Path) -> (Session, usize) {
    let script = dir.join("frame3d.tcl");
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("opensees/frame3d.tcl"),
        &script,
    )
    .expect("copy of frame3d.tcl");
    let vars: Vec<(String, String)> = [
        ("KIND", kind.to_string()),
        // forceBeamColumn stops seisfe from 3,528 DOF up (benches/README.md)
        ("ELEMENT", "dispBeamColumn".into()),
        ("NX", n.to_string()),
        ("NY", n.to_string()),
        ("NZ", (2 * n).to_string()),
        ("GRAV", "1".into()),
        ("STEPS", "1".into()),
        ("TIMING", dir.join("timing.txt").display().to_string()),
    ]
    .into_iter()
    .map(|(k, v)| (format!("env({k})"), v))
    .collect();
    let mode = RunMode {
        out_dir: dir.to_path_buf(),
        check_only: false,
        progress: false,
        record: false,
        registry: Arc::new(Registry::builtin()),
    };
    let outcome = run_script_with(&script, mode, &vars, None).expect("Tcl runs");
    assert_eq!(
        outcome.ending,
        Ending::Completed,
        "frame3d.tcl {kind} n={n}"
    );
    (outcome.session, 6 * (n + 1) * (n + 1) * 2 * n)
}

fn scaling(c: &mut Criterion) {
    let dir = work_dir();
    for kind in ["elastic", "fiber"] {
        let mut g = c.benchmark_group(format!("scaling_{kind}"));
        g.sample_size(10)
            .warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(3));
        for n in sizes() {
            let (mut session, dof) = frame(kind, n, &dir);
            g.bench_with_input(BenchmarkId::new("step", dof), &dof, |b, _| {
                b.iter(|| {
                    let reply = session
                        .dispatch("analyze", vec!["1".into(), "0.01".into()])
                        .expect("analyze 1");
                    assert!(
                        matches!(&reply, seisfe_cli::Reply::Value(v) if v == "0"),
                        "analyze 1 failed"
                    );
                })
            });
        }
        g.finish();
    }
    std::fs::remove_dir_all(&dir).ok();
}

criterion_group!(benches, scaling);
criterion_main!(benches);
