//! Small models with closed-form answers, run through the CLI.

mod common;

/// Static: a spring of stiffness k under P reaches u = P / k (LoadControl 0.1 x 10), and the
/// base reaction is -P.
#[test]
fn static_spring_displacement_and_reaction() {
    let dir = common::scratch("static");
    let script = "model basic -ndm 1 -ndf 1
node 0 0.0
node 1 0.0
fix 0 1
uniaxialMaterial Elastic 1 250.0
element zeroLength 1 0 1 -mat 1 -dir 1
timeSeries Linear 1
pattern Plain 1 1 { load 1 10.0 }
recorder Node -file u.out -time -precision 12 -node 1 -dof 1 disp
recorder Node -file r.out -precision 12 -node 0 -dof 1 reaction
system BandGeneral
test NormUnbalance 1e-10 10
algorithm Newton
integrator LoadControl 0.1
analysis Static
if {[analyze 10] != 0} { exit 3 }
puts [nodeDisp 1 1]
";
    let o = common::run_script(&dir, script);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let u = common::rows(&dir.join("u.out"));
    assert_eq!(u.len(), 10);
    let last = u.last().unwrap();
    assert!((last[0] - 1.0).abs() < 1e-12, "pseudo time {}", last[0]);
    assert!((last[1] - 10.0 / 250.0).abs() < 1e-12, "u = {}", last[1]);
    // halfway: load factor 0.5
    assert!((u[4][1] - 0.5 * 10.0 / 250.0).abs() < 1e-12);
    let r = common::rows(&dir.join("r.out"));
    assert!(
        (r.last().unwrap()[0] + 10.0).abs() < 1e-9,
        "reaction {:?}",
        r.last()
    );
    let stdout = String::from_utf8_lossy(&o.stdout);
    let printed: f64 = stdout.trim().parse().unwrap();
    assert!((printed - 0.04).abs() < 1e-12);
}

/// Eigen: two springs k and masses m in series give omega^2 = (3 -+ sqrt 5)/2 k/m.
#[test]
fn eigenvalues_of_a_two_story_chain() {
    let dir = common::scratch("eigen");
    let script = "model basic -ndm 1 -ndf 1
node 0 0.0
node 1 0.0 -mass 2.0
node 2 0.0 -mass 2.0
fix 0 1
uniaxialMaterial Elastic 1 800.0
element zeroLength 1 0 1 -mat 1 -dir 1
element zeroLength 2 1 2 -mat 1 -dir 1
puts [eigen -fullGenLapack 2]
";
    let o = common::run_script(&dir, script);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let v: Vec<f64> = String::from_utf8_lossy(&o.stdout)
        .split_whitespace()
        .map(|w| w.parse().unwrap())
        .collect();
    let km = 800.0 / 2.0;
    let s5 = 5.0f64.sqrt();
    assert!(
        (v[0] / (km * (3.0 - s5) / 2.0) - 1.0).abs() < 1e-10,
        "{v:?}"
    );
    assert!(
        (v[1] / (km * (3.0 + s5) / 2.0) - 1.0).abs() < 1e-10,
        "{v:?}"
    );
}

/// A load above the capacity of an elastic-perfectly-plastic spring (Fy = E epsy) cannot be
/// equilibrated: analyze returns a negative code and the run exits with 1.
#[test]
fn load_beyond_capacity_fails_the_analysis() {
    let dir = common::scratch("capacity");
    let script = "model basic -ndm 1 -ndf 1
node 0 0.0
node 1 0.0
fix 0 1
uniaxialMaterial ElasticPP 1 100.0 0.01
element zeroLength 1 0 1 -mat 1 -dir 1
timeSeries Linear 1
pattern Plain 1 1 { load 1 2.0 }
test NormDispIncr 1e-10 20
algorithm Newton
integrator LoadControl 0.5
analysis Static
set ok [analyze 2]
puts $ok
";
    let o = common::run_script(&dir, script);
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(1), "{}", common::stderr(&o));
    assert!(out.trim().parse::<i32>().unwrap() < 0, "{out}");
}

/// `seisfe motions info` on the El Centro record: PGA as the reference summary states it.
#[test]
fn motions_info_pga() {
    let Ok(rec) = seisfe::motions::data::data_path("ground_motions/RSN180_IMPVALL.H_H-E05140.AT2")
    else {
        eprintln!("skipped: record not found");
        return;
    };
    let Ok(summary) = seisfe::motions::data::data_path("reference/shear8/summary.json") else {
        eprintln!("skipped: reference not found");
        return;
    };
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(summary).unwrap()).unwrap();
    let pga_g = s["motion_pga_g"].as_f64().unwrap();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_seisfe"))
        .args(["motions", "info"])
        .arg(&rec)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("npts   7875"), "{text}");
    let pga_line = text.lines().find(|l| l.starts_with("PGA")).unwrap();
    let g: f64 = pga_line
        .split('(')
        .nth(1)
        .unwrap()
        .trim_end_matches(" g)")
        .parse()
        .unwrap();
    assert!((g - pga_g).abs() < 1e-6, "{g} vs {pga_g}");
}

/// `seisfe check` builds without analysing: the unused material and the free node are
/// reported, no recorder file is written, the exit code is 0.
#[test]
fn check_reports_unused_material_and_free_node() {
    let dir = common::scratch("check");
    let script = "model basic -ndm 1 -ndf 1
node 0 0.0
node 1 0.0
node 2 0.0
fix 0 1
uniaxialMaterial Elastic 1 100.0
uniaxialMaterial Elastic 9 100.0
element zeroLength 1 0 1 -mat 1 -dir 1
recorder Node -file never.out -node 1 -dof 1 disp
analysis Transient
analyze 10 0.01
";
    std::fs::write(dir.join("model.tcl"), script).unwrap();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_seisfe"))
        .args(["check", "model.tcl"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("uniaxialMaterial 9 is never used"), "{out}");
    assert!(!out.contains("uniaxialMaterial 1 is never used"), "{out}");
    assert!(out.contains("node 2 is not connected"), "{out}");
    assert!(!dir.join("never.out").exists());
}

/// A 2D cantilever (E I, length L) under a tip load P: tip deflection P L^3 / (3 E I) with
/// an elasticBeamColumn and with a forceBeamColumn on an elastic section (both exact for
/// this load), and the Drift recorder gives u_tip / L.
#[test]
fn cantilever_tip_deflection() {
    let (e, a, i, l, p): (f64, f64, f64, f64, f64) = (2.0e8, 0.01, 1.0e-4, 3.0, 5.0);
    for element in [
        format!("element elasticBeamColumn 1 1 2 {a} {e} {i} 1"),
        format!("section Elastic 3 {e} {a} {i}\nbeamIntegration Lobatto 7 3 5\nelement forceBeamColumn 1 1 2 1 7"),
        format!("section Elastic 3 {e} {a} {i}\nelement nonlinearBeamColumn 1 1 2 4 3 1"),
    ] {
        let dir = common::scratch("cantilever");
        let script = format!(
            "model basic -ndm 2 -ndf 3
node 1 0.0 0.0
node 2 0.0 {l}
fix 1 1 1 1
geomTransf Linear 1
{element}
timeSeries Constant 1
pattern Plain 1 1 {{
    load 2 {p} 0.0 0.0
}}
recorder Drift -file drift.out -precision 12 -iNode 1 -jNode 2 -dof 1 -perpDirn 2
system SparseGeneral
numberer RCM
constraints Transformation
test NormDispIncr 1e-12 10
algorithm Newton
integrator LoadControl 1.0
analysis Static
analyze 1
puts [nodeDisp 2 1]
"
        );
        let o = common::run_script(&dir, &script);
        assert_eq!(o.status.code(), Some(0), "{element}: {}", common::stderr(&o));
        let u: f64 = String::from_utf8_lossy(&o.stdout).trim().parse().unwrap();
        let exact = p * l.powi(3) / (3.0 * e * i);
        assert!((u / exact - 1.0).abs() < 1e-9, "{element}: {u} vs {exact}");
        let drift = common::rows(&dir.join("drift.out"));
        assert!((drift[0][0] / (exact / l) - 1.0).abs() < 1e-9, "{drift:?}");
    }
}

/// `timeSeries Path -time/-values` and `-fileTime/-filePath` (unequal times, `-factor`,
/// `-useLast`): a spring k = 250 under 10 x factor(t) follows u = 10 factor(t) / 250 with
/// factor(t) interpolated by hand between (0, 0), (0.35, 1), (0.6, 3), zero or held after.
#[test]
fn path_series_with_given_times() {
    let dir = common::scratch("path_time");
    std::fs::write(dir.join("t.txt"), "0.0\n0.35\n0.6\n").unwrap();
    std::fs::write(dir.join("v.txt"), "0 1\n3\n").unwrap();
    let script = "model basic -ndm 1 -ndf 1
node 0 0.0
node 1 0.0
node 2 0.0
fix 0 1
uniaxialMaterial Elastic 1 250.0
element zeroLength 1 0 1 -mat 1 -dir 1
element zeroLength 2 0 2 -mat 1 -dir 1
timeSeries Path 1 -time {0.0 0.35 0.6} -values {0 0.5 1.5} -factor 2.0
timeSeries Path 2 -fileTime t.txt -filePath v.txt -useLast
pattern Plain 1 1 { load 1 10.0 }
pattern Plain 2 2 { load 2 10.0 }
recorder Node -file u.out -time -precision 15 -node 1 2 -dof 1 disp
system BandGeneral
test NormUnbalance 1e-10 10
algorithm Newton
integrator LoadControl 0.1
analysis Static
if {[analyze 10] != 0} { exit 3 }
";
    let o = common::run_script(&dir, script);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let factor = |t: f64| {
        if t <= 0.35 {
            t / 0.35
        } else if t <= 0.6 {
            1.0 + 2.0 * (t - 0.35) / 0.25
        } else {
            0.0
        }
    };
    let u = common::rows(&dir.join("u.out"));
    assert_eq!(u.len(), 10);
    for r in &u {
        let t = r[0];
        let expect = 10.0 * factor(t) / 250.0;
        let held = if t > 0.6 { 10.0 * 3.0 / 250.0 } else { expect };
        assert!((r[1] - expect).abs() < 1e-12, "t {t}: {} vs {expect}", r[1]);
        assert!((r[2] - held).abs() < 1e-12, "t {t}: {} vs {held}", r[2]);
    }
}

/// `pattern MultipleSupport`: the base of a spring-mass oscillator (k = 4 pi^2 m, T = 1 s)
/// follows `groundMotion -disp` = A sin(Omega t) through `imposedMotion`; from rest the mass
/// moves as u = A w^2/(w^2 - W^2) (sin W t - (W/w) sin w t). Newmark average acceleration at
/// dt = T/500 over 3 s: within 1 % of the peak; the base follows the series to 1e-12.
#[test]
fn multiple_support_base_motion_of_an_oscillator() {
    let dir = common::scratch("multiple_support");
    let (a, big_w) = (0.05, 2.0 * std::f64::consts::PI * 0.6);
    let w = 2.0 * std::f64::consts::PI;
    let script = format!(
        "model basic -ndm 1 -ndf 1
node 0 0.0
node 1 0.0 -mass 1.0
uniaxialMaterial Elastic 1 {k}
element zeroLength 1 0 1 -mat 1 -dir 1
timeSeries Trig 2 0.0 100.0 {period} -factor {a}
pattern MultipleSupport 1 {{
    groundMotion 7 Plain -disp 2
    imposedMotion 0 1 7
}}
recorder Node -file u.out -time -precision 14 -node 0 1 -dof 1 disp
system BandGeneral
test NormDispIncr 1e-12 10
algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
if {{[analyze 1500 0.002] != 0}} {{ exit 3 }}
",
        k = w * w,
        period = 2.0 * std::f64::consts::PI / big_w,
    );
    let o = common::run_script(&dir, &script);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let rows = common::rows(&dir.join("u.out"));
    assert_eq!(rows.len(), 1500);
    let amp = a * w * w / (w * w - big_w * big_w);
    let exact = |t: f64| amp * ((big_w * t).sin() - big_w / w * (w * t).sin());
    let peak = rows.iter().fold(0.0_f64, |m, r| m.max(r[2].abs()));
    for r in &rows {
        let t = r[0];
        assert!(
            (r[1] - a * (big_w * t).sin()).abs() < 1e-12,
            "base at {t}: {}",
            r[1]
        );
        assert!(
            (r[2] - exact(t)).abs() < 0.01 * peak,
            "mass at {t}: {} vs {}",
            r[2],
            exact(t)
        );
    }
}

/// `imposedMotion` outside `pattern MultipleSupport`, or naming an undefined ground motion,
/// is a one-line error with exit code 2.
#[test]
fn multiple_support_errors() {
    for (name, body) in [
        ("outside", "imposedMotion 0 1 7\n"),
        (
            "undefined",
            "timeSeries Linear 2\npattern MultipleSupport 1 { imposedMotion 0 1 7 }\n",
        ),
        (
            "no_disp",
            "timeSeries Linear 2\npattern MultipleSupport 1 { groundMotion 7 Plain -accel 2 }\n",
        ),
    ] {
        let dir = common::scratch(&format!("ms_{name}"));
        let script = format!("model basic -ndm 1 -ndf 1\nnode 0 0.0\nnode 1 0.0\n{body}");
        let o = common::run_script(&dir, &script);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", common::stderr(&o));
        let err = common::stderr(&o);
        let errors: Vec<&str> = err.lines().filter(|l| l.starts_with("error:")).collect();
        assert_eq!(errors.len(), 1, "{name}: {err}");
        assert!(errors[0].contains("groundMotion") || errors[0].contains("imposedMotion"));
    }
}

/// A 3D frame of fiber forceBeamColumn elements whose top beams carry almost nothing: their
/// element iteration must converge (it stopped at the first step with a purely relative
/// test, the energy scale being at round-off). Reference: OpenSeesRT 3.7 on the same script
/// and variables (`benches/opensees/frame3d.tcl`, KIND=fiber NX=2 NY=0 NZ=11 STEPS=2 GRAV=1),
/// roof node (ux, uz) after gravity and after two Newmark steps.
#[test]
fn nearly_unloaded_force_based_elements_converge_as_in_opensees() {
    let dir = common::scratch("fiber-frame3d");
    let script = std::fs::canonicalize("../benches/opensees/frame3d.tcl").expect("frame3d.tcl");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_seisfe"))
        .args(["run", "--quiet"])
        .arg(&script)
        .arg("--out")
        .arg(&dir)
        .envs([("KIND", "fiber"), ("NX", "2"), ("NY", "0"), ("NZ", "11")])
        .envs([("STEPS", "2"), ("GRAV", "1")])
        .output()
        .expect("run seisfe");
    assert!(out.status.success(), "{}", common::stderr(&out));
    let rows = common::rows(&dir.join("roof.out"));
    let opensees = [
        (1.0, -1.758682078516717e-18, -0.004487346534428932),
        (0.02, -5.505321948650107e-05, -0.004487346182641691),
    ];
    let peak = 0.004487346534428932;
    for (row, (t, ux, uz)) in [&rows[0], &rows[rows.len() - 1]].into_iter().zip(opensees) {
        assert!((row[0] - t).abs() < 1e-12, "time {}", row[0]);
        assert!((row[1] - ux).abs() < 1e-9 * peak, "ux {} vs {ux}", row[1]);
        assert!((row[3] - uz).abs() < 1e-9 * peak, "uz {} vs {uz}", row[3]);
    }
    let _ = std::fs::remove_dir_all(&dir);
}
