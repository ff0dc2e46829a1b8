//! The Tcl translations of the OpenSees reference models (examples/opensees/*.tcl, from
//! shared/reference/*/model.py) run through `seisfe run`, their recorder files compared with
//! OpenSees 3.7.1's outputs in shared/reference/ at the tolerances of the element issues.

mod common;

use seisfe::motions::data::data_path;
use std::path::PathBuf;
use std::process::Command;

/// Header and rows of a reference CSV, or `None` (with a note) when the data are missing.
fn reference_csv(rel: &str) -> Option<(Vec<String>, Vec<Vec<f64>>)> {
    let Ok(path) = data_path(rel) else {
        eprintln!("skipped: {rel} not found");
        return None;
    };
    let text = std::fs::read_to_string(path).expect("reference csv");
    let mut lines = text.lines();
    let header = lines.next()?.split(',').map(str::to_string).collect();
    let rows = lines
        .map(|l| l.split(',').map(|w| w.parse().expect("number")).collect())
        .collect();
    Some((header, rows))
}

fn column(header: &[String], name: &str) -> usize {
    header.iter().position(|h| h == name).expect("column")
}

/// Runs `examples/opensees/<script>` with `env`, recorder files into a fresh folder `label`.
fn run_example(script: &str, label: &str, env: &[(&str, &str)]) -> PathBuf {
    let out = common::scratch(label);
    let path = format!(
        "{}/../examples/opensees/{script}",
        env!("CARGO_MANIFEST_DIR")
    );
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_seisfe"));
    cmd.args(["run", &path, "--quiet", "--out"]).arg(&out);
    for (k, v) in env {
        cmd.env(k, v);
    }
    let o = cmd.output().expect("run seisfe");
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    out
}

/// Max |a - b| over paired samples, and max |b|.
fn max_diff(pairs: impl Iterator<Item = (f64, f64)>) -> (f64, f64) {
    pairs.fold((0.0, 0.0), |(d, p), (a, b)| {
        (f64::max(d, (a - b).abs()), f64::max(p, b.abs()))
    })
}

/// Runs a fiber_cyclic variant and compares it with `<variant>_cyclic.csv`: the top
/// displacement of every step equals the protocol's, and the base shear at every one of the
/// 6048 steps is within 2 % of OpenSees's peak. Returns (max difference, peak) in kip.
fn fiber_cyclic(variant: &str) -> Option<(f64, f64)> {
    let (h, reference) =
        reference_csv(&format!("reference/fiber_cyclic/out/{variant}_cyclic.csv"))?;
    let (cu, cv) = (column(&h, "u_top_in"), column(&h, "base_shear_kip"));
    let out = run_example("fiber_cyclic.tcl", variant, &[("VARIANT", variant)]);
    let top = common::rows(&out.join("fiber_cyclic_top.out"));
    let base = common::rows(&out.join("fiber_cyclic_base.out"));
    assert_eq!(
        top.len(),
        reference.len(),
        "one line per step of the protocol"
    );
    assert_eq!(base.len(), reference.len());
    let (du, _) = max_diff(top.iter().zip(&reference).map(|(t, r)| (t[0], r[cu])));
    assert!(
        du < 1e-9,
        "top displacement differs from the protocol by {du}"
    );
    // base shear = -(horizontal reaction at the base)
    let (dv, peak) = max_diff(base.iter().zip(&reference).map(|(b, r)| (-b[0], r[cv])));
    println!(
        "fiber_cyclic {variant}: max |V - V_OpenSees| = {dv:.4e} kip, peak {peak:.2} kip ({:.3e} of peak)",
        dv / peak
    );
    assert!(dv < 0.02 * peak, "base shear off by {dv} kip (peak {peak})");
    Some((dv, peak))
}

/// 3 forceBeamColumn (new syntax, Lobatto 5), Corotational, Concrete02 and Steel02 fibers.
#[test]
fn fiber_cyclic_force_base_shear_matches_opensees() {
    fiber_cyclic("force");
}

/// 6 dispBeamColumn in the old syntax (`3 secTag transf -integration Legendre`).
#[test]
fn fiber_cyclic_disp_legendre3_base_shear_matches_opensees() {
    fiber_cyclic("disp_legendre3");
}

/// rock_sm (ElasticBilin + Viscous zeroLength, Corotational column, Trig pulse, Newmark):
/// base rotation over the whole 10 s within 1 % of OpenSees's peak, same times.
#[test]
fn rock_sm_rotation_matches_opensees() {
    let Some((h, reference)) = reference_csv("reference/rock_sm/out/opensees_sm.csv") else {
        return;
    };
    let (ct, cth, cm) = (
        column(&h, "time"),
        column(&h, "theta_base"),
        column(&h, "M_spring"),
    );
    let out = run_example("rock_sm.tcl", "rock_sm", &[]);
    let base = common::rows(&out.join("rock_sm_base.out"));
    // the reference's first row is t = 0; the recorder writes committed steps
    assert_eq!(base.len() + 1, reference.len());
    let (dt, _) = max_diff(base.iter().zip(&reference[1..]).map(|(b, r)| (b[0], r[ct])));
    assert!(dt < 1e-9, "times differ by {dt}");
    // theta = -(rotation about z)
    let (d, peak) = max_diff(
        base.iter()
            .zip(&reference[1..])
            .map(|(b, r)| (-b[1], r[cth])),
    );
    println!(
        "rock_sm: max |theta - theta_OpenSees| = {d:.4e} rad, peak {peak:.5} rad ({:.3e} of peak)",
        d / peak
    );
    assert!(d < 0.01 * peak, "rotation off by {d} rad (peak {peak})");
    let spring = common::rows(&out.join("rock_sm_spring.out"));
    let (dm, mpeak) = max_diff(
        spring
            .iter()
            .zip(&reference[1..])
            .map(|(s, r)| (s[1], r[cm])),
    );
    println!("rock_sm: spring moment max diff {dm:.3e} kNm, peak {mpeak:.2} kNm");
    assert!(dm < 0.01 * mpeak);
}

/// rock_drb (ENT fiber zeroLengthSection, Corotational block, gravity then the 0.5 g pulse,
/// 5 elements, Newmark, dt 1e-3): base rotation and uplift within 1 % of OpenSees's peak up
/// to the first impact (Housner's first impact time in summary.json).
#[test]
fn rock_drb_rotation_matches_opensees_to_first_impact() {
    let Some((h, reference)) =
        reference_csv("reference/rock_drb/out/pulse_nel5_newmark_dt1e-3.csv")
    else {
        return;
    };
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(data_path("reference/rock_drb/summary.json").unwrap()).unwrap(),
    )
    .unwrap();
    let t_impact = summary["housner_reference_pulse"]["first_impacts"][0][0]
        .as_f64()
        .unwrap();
    let (ct, cth, cv) = (
        column(&h, "time"),
        column(&h, "theta_base"),
        column(&h, "v_base"),
    );
    let t_end = format!("{}", (t_impact * 1000.0).ceil() / 1000.0 + 0.01);
    let out = run_example(
        "rock_drb.tcl",
        "rock_drb",
        &[("NEL", "5"), ("T_END", &t_end)],
    );
    let base = common::rows(&out.join("rock_drb_base.out"));
    let window: Vec<_> = base
        .iter()
        .zip(&reference[1..])
        .take_while(|(b, _)| b[0] <= t_impact)
        .collect();
    assert!(
        window.len() > 1000,
        "{} steps before the impact",
        window.len()
    );
    let (dt, _) = max_diff(window.iter().map(|(b, r)| (b[0], r[ct])));
    assert!(dt < 1e-9, "times differ by {dt}");
    let (d, peak) = max_diff(window.iter().map(|(b, r)| (-b[2], r[cth])));
    println!(
        "rock_drb to t = {t_impact:.3}: max |theta - theta_OpenSees| = {d:.4e} rad, peak {peak:.5} rad ({:.3e} of peak)",
        d / peak
    );
    assert!(d < 0.01 * peak, "rotation off by {d} rad (peak {peak})");
    let (dv, vpeak) = max_diff(window.iter().map(|(b, r)| (b[1], r[cv])));
    println!("rock_drb: uplift of the base centre max diff {dv:.3e} m, peak {vpeak:.4e} m");
    assert!(dv < 0.01 * vpeak);
}
