//! The library's devices from Tcl under their seisfe names: `seisfeElastomericBearing`
//! against the closed-form bilinear shear under a monotonic push, `seisfeMRDamper` with the
//! parameters of Spencer et al. (1997) given either way, and their input errors; `nodeDisp`
//! with `dof` 0 returns every DOF (as OpenSees).

mod common;

const BEARING: &str = "model basic -ndm 2 -ndf 3
node 1 0.0 0.0; node 2 0.0 0.0
fix 1 1 1 1; fix 2 0 0 1
element seisfeElastomericBearing 1 1 2 -bilinear 2000.0 0.01 0.05 -axial 1.0e6 -shearDir 1 -axialDir 2
timeSeries Linear 1
pattern Plain 1 1 { load 2 1.0 0.0 0.0 }
constraints Plain; numberer Plain; system BandGeneral
test NormDispIncr 1e-12 20; algorithm Newton
integrator DisplacementControl 2 1 0.0025
analysis Static
set f [open out.txt w]
for {set i 0} {$i < 12} {incr i} {
    analyze 1
    puts $f \"[nodeDisp 2 1] [getTime] [nodeDisp 2 0]\"
}
close $f
";

#[test]
fn elastomeric_bearing_shear_is_bilinear() {
    let dir = common::scratch("bearing");
    let o = common::run_script(&dir, BEARING);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let (k, dy, b) = (2000.0, 0.01, 0.05);
    for r in common::rows(&dir.join("out.txt")) {
        let (u, lambda) = (r[0], r[1]);
        let exact = if u <= dy {
            k * u
        } else {
            k * dy + b * k * (u - dy)
        };
        assert!(
            (lambda - exact).abs() < 1e-9 * k * dy,
            "u {u}: {lambda} vs {exact}"
        );
        // nodeDisp 2 0 lists the 3 DOFs, the first being nodeDisp 2 1
        assert_eq!(r.len(), 5);
        assert_eq!(r[2], u);
    }
}

/// Peak force of the damper under a sine displacement (amplitude 1 cm, 2.5 Hz, imposed on
/// node 3 behind a stiff spring), with the parameters given by `params`.
fn mr_peak(params: &str, tag: &str) -> f64 {
    let dir = common::scratch(tag);
    let script = format!(
        "model basic -ndm 1 -ndf 1
node 1 0.0; node 2 0.0 -mass 1.0e-3; node 3 0.0
fix 1 1
element seisfeMRDamper 1 1 2 -dir 1 {params} -voltage 1.0
uniaxialMaterial Elastic 1 1.0e7
element zeroLength 2 2 3 -mat 1 -dir 1
timeSeries Trig 1 0.0 10.0 0.4 -factor 1.0
pattern Plain 1 1 {{ sp 3 1 1.0 }}
constraints Transformation; numberer Plain; system BandGeneral
test NormDispIncr 1e-12 30; algorithm Newton
integrator Newmark 0.5 0.25
analysis Transient
set peak 0.0
for {{set i 0}} {{$i < 200}} {{incr i}} {{
    analyze 1 0.002
    set f [lindex [eleResponse 1 localForce] 0]
    if {{abs($f) > $peak}} {{ set peak [expr abs($f)] }}
}}
puts $peak
"
    );
    let o = common::run_script(&dir, &script);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    String::from_utf8_lossy(&o.stdout).trim().parse().unwrap()
}

#[test]
fn mr_damper_params_in_the_documented_order_equal_spencer_1997() {
    // Spencer et al. (1997) in N, cm, s, as printed in the paper
    let printed =
        "-params 21.0 3.50 46.9 283.0 2.95 5.00 14.3 140.0 695.0 363.0 363.0 301.0 2.0 190.0";
    let a = mr_peak("-spencer1997", "mr-spencer");
    let b = mr_peak(printed, "mr-params");
    assert!(a > 0.0 && a.is_finite());
    assert!((a - b).abs() <= 1e-12 * a, "{a} vs {b}");
    // the accumulator alone would give k1 (x0 + 1 cm) = 76.5 N; the MR force is far above
    assert!(a > 10.0 * 5.0 * 15.3, "{a}");
}

#[test]
fn device_input_errors_name_the_element() {
    for (line, needle) in [
        ("element seisfeMRDamper 1 1 2 -spencer1997", "-dir"),
        ("element seisfeMRDamper 1 1 2 -dir 1", "-spencer1997"),
        (
            "element seisfeElastomericBearing 1 1 2 -epp 1.0 0.1 -axial 10.0 -axialDir 1",
            "shear",
        ),
        (
            "element seisfeElastomericBearing 1 1 2 -axial 10.0 -shearDir 1 -axialDir 2",
            "-epp",
        ),
    ] {
        let dir = common::scratch("device-errors");
        let script = format!("model basic -ndm 2 -ndf 3\nnode 1 0 0; node 2 0 0\n{line}\n");
        let o = common::run_script(&dir, &script);
        let err = common::stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(
            err.contains("element seisfe") && err.contains(needle),
            "{line}: {err}"
        );
    }
}
