//! `model.tcl` run by this crate's CLI binary (the seisfe CLI with `GroundSpring` and
//! `CubicSpring` registered), against the closed form of the static cubic spring.

use std::path::Path;
use std::process::Command;

/// The real root of `h u^3 + k u = f` (k > 0, h > 0: one real root), by Cardano's formula
/// for `u^3 + p u + q = 0` with `p = k / h`, `q = -f / h`.
fn cardano(k: f64, h: f64, f: f64) -> f64 {
    let (p, q) = (k / h, -f / h);
    let d = (q / 2.0).powi(2) + (p / 3.0).powi(3);
    (-q / 2.0 + d.sqrt()).cbrt() + (-q / 2.0 - d.sqrt()).cbrt()
}

fn run(script: &Path) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_seisfe-custom"))
        .arg("run")
        .arg(script)
        .arg("--quiet")
        .output()
        .expect("run the custom CLI")
}

#[test]
fn cubic_ground_spring_follows_cardano_at_every_load_step() {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("model.tcl");
    let o = run(&script);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(0), "{stderr}");
    let (k, h, p) = (400.0, 4.0e5, 10.0);
    let rows: Vec<(f64, f64)> = String::from_utf8_lossy(&o.stdout)
        .lines()
        .map(|l| {
            let v: Vec<f64> = l.split_whitespace().map(|w| w.parse().unwrap()).collect();
            (v[0], v[1])
        })
        .collect();
    assert_eq!(rows.len(), 10);
    for (i, &(lambda, u)) in rows.iter().enumerate() {
        assert!(
            (lambda - 0.1 * (i + 1) as f64).abs() < 1e-12,
            "lambda {lambda}"
        );
        let exact = cardano(k, h, lambda * p);
        assert!(
            (u - exact).abs() <= 1e-12 * exact.abs(),
            "step {i}: {u} vs {exact}"
        );
    }
    // the cubic term is not small: at P = 10 its force is 0.345 of the linear one
    // (h u^3 / (k u) = h u^2 / k)
    let u_end = cardano(k, h, p);
    assert!(h * u_end.powi(2) / k > 0.3);
}

#[test]
fn bad_parameters_are_named() {
    let dir = std::env::temp_dir().join(format!("seisfe-custom-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let script = dir.join("bad.tcl");
    std::fs::write(
        &script,
        "model basic -ndm 1 -ndf 1\nnode 1 0.0\nuniaxialMaterial CubicSpring 1 -400.0 0.0\n",
    )
    .unwrap();
    let o = run(&script);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("bad.tcl:3: uniaxialMaterial CubicSpring 1:") && err.contains("k"),
        "{err}"
    );
    std::fs::write(
        &script,
        "model basic -ndm 1 -ndf 1\nnode 1 0.0\nuniaxialMaterial CubicSpring 1 400.0 0.0\nelement GroundSpring 1 1 2 1\n",
    )
    .unwrap();
    let o = run(&script);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("bad.tcl:4: element GroundSpring 1: 'dof' must be in 1..=1, got 2"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
