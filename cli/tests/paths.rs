//! Script paths reach Tcl verbatim: a folder and file name with spaces, an unbalanced
//! brace, brackets and `$` (which wrapping the path in braces, or any Tcl quoting, breaks).

mod common;

use std::process::Command;

/// The script sets its parameter from a file `source`d relative to its own folder (so the
/// working directory is that folder), and the static spring answer u = P / k comes out.
#[test]
fn script_in_a_folder_with_braces_spaces_and_brackets_runs() {
    let base = common::scratch("paths");
    let dir = base.join("odd {folder [x] $y");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("params.tcl"), "set k 250.0\n").unwrap();
    let script = dir.join("model } {1}.tcl");
    std::fs::write(
        &script,
        "source params.tcl
model basic -ndm 1 -ndf 1
node 0 0.0
node 1 0.0
fix 0 1
uniaxialMaterial Elastic 1 $k
element zeroLength 1 0 1 -mat 1 -dir 1
timeSeries Linear 1
pattern Plain 1 1 { load 1 10.0 }
system BandGeneral
test NormUnbalance 1e-10 10
algorithm Newton
integrator LoadControl 1.0
analysis Static
analyze 1
puts [nodeDisp 1 1]
puts [file tail [info script]]
",
    )
    .unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_seisfe"))
        .arg("run")
        .arg(&script)
        .args(["--quiet", "--out"])
        .arg(&base)
        .output()
        .expect("run seisfe");
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let stdout = String::from_utf8_lossy(&o.stdout);
    let mut lines = stdout.lines();
    let u: f64 = lines.next().unwrap().trim().parse().unwrap();
    assert!((u - 10.0 / 250.0).abs() < 1e-12, "u = {u}");
    assert_eq!(lines.next(), Some("model } {1}.tcl"));
}

/// An error in such a script still names its line.
#[test]
fn errors_in_such_a_script_name_the_line() {
    let base = common::scratch("paths-error");
    let dir = base.join("a {b");
    std::fs::create_dir_all(&dir).unwrap();
    let script = dir.join("m $x.tcl");
    std::fs::write(&script, "model basic -ndm 1 -ndf 1\n\nnode 1 zero\n").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_seisfe"))
        .arg("run")
        .arg(&script)
        .arg("--quiet")
        .current_dir(&base)
        .output()
        .expect("run seisfe");
    assert_eq!(o.status.code(), Some(2));
    let err = common::stderr(&o);
    assert!(err.contains("m $x.tcl:3: node"), "{err}");
}
