//! Recorder files are flushed per committed step: `seisfe run` killed halfway leaves a file
//! whose every line is a complete committed step, consecutive from the first, matching
//! the closed-form response.

mod common;

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// An undamped oscillator (k = 100, m = 1, omega = 10) under a ramp load 2 t from rest,
/// u = (2/k) (t - sin(omega t) / omega), run for 10^7 steps of 1e-3 s and killed (SIGKILL) once
/// the recorder file holds 2000 lines.
#[test]
fn killed_run_leaves_every_committed_step() {
    let dir = common::scratch("flush");
    let script = "model basic -ndm 1 -ndf 1
node 0 0.0
node 1 0.0 -mass 1.0
fix 0 1
uniaxialMaterial Elastic 1 100.0
element zeroLength 1 0 1 -mat 1 -dir 1
timeSeries Linear 1
pattern Plain 1 1 { load 1 2.0 }
recorder Node -file u.out -time -precision 15 -node 1 -dof 1 disp
system FullGeneral
test NormDispIncr 1e-12 10
algorithm Linear
integrator Newmark 0.5 0.25
analysis Transient
analyze 10000000 0.001
";
    std::fs::write(dir.join("model.tcl"), script).unwrap();
    let mut child = Command::new(env!("CARGO_BIN_EXE_seisfe"))
        .args(["run", "model.tcl", "--quiet", "--out"])
        .arg(&dir)
        .current_dir(&dir)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let file = dir.join("u.out");
    let start = Instant::now();
    loop {
        let n = std::fs::read(&file)
            .map(|b| b.iter().filter(|&&c| c == b'\n').count())
            .unwrap_or(0);
        if n >= 2000 {
            break;
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "only {n} lines after 60 s"
        );
        assert!(child.try_wait().unwrap().is_none(), "the run ended early");
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap();
    let status = child.wait().unwrap();
    assert!(!status.success(), "killed before the end");
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.ends_with('\n'), "the last line is complete");
    let rows = common::rows(&file);
    assert!(rows.len() >= 2000 && rows.len() < 10_000_000);
    let rate = 2.0 / 100.0;
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(r.len(), 2, "line {k}: {r:?}");
        let t = (k + 1) as f64 * 1e-3;
        assert!((r[0] - t).abs() < 1e-9, "line {k}: time {} vs {t}", r[0]);
        let exact = rate * (t - (10.0 * t).sin() / 10.0);
        // Newmark's period error (omega dt)^2 / 12 over a few seconds: < 1e-6
        assert!(
            (r[1] - exact).abs() < 2e-6,
            "line {k}: u {} vs {exact}",
            r[1]
        );
    }
    println!("killed after {} committed steps, all complete", rows.len());
}
