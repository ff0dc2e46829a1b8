//! OpenSeesMP's process commands: a parametric script that splits its cases with
//! `getPID`/`getNP`, shares its inputs with `Bcast` and gathers its peaks on process 0 with
//! `send`/`recv`, run in one process and under `mpirun -n 2`: the same files. The mpirun
//! half is skipped, with a message, only where `mpirun` is not on PATH.

mod common;

use std::path::Path;
use std::process::Command;

/// Four elastic SDOF cases (T = 1 s) under a sine ground acceleration of four amplitudes;
/// each process runs cases pid, pid + np, ...; process 0 writes every peak.
const SCRIPT: &str = r#"
set pid [getPID]
set np [getNP]
if {$pid == 0} { set mine {0.05 0.1 0.2 0.4} } else { set mine {} }
set amps [Bcast $mine]
set pi [expr {acos(-1.0)}]
set peaks [dict create]
for {set i $pid} {$i < [llength $amps]} {incr i $np} {
    wipe
    model basic -ndm 1 -ndf 1
    node 0 0.0
    node 1 0.0 -mass 1.0
    fix 0 1
    uniaxialMaterial Elastic 1 [expr {4.0 * $pi * $pi}]
    element zeroLength 1 0 1 -mat 1 -dir 1
    timeSeries Trig 1 0.0 2.0 0.5 -factor [expr {9.81 * [lindex $amps $i]}]
    pattern UniformExcitation 1 1 -accel 1
    recorder Node -file case_$i.out -time -precision 12 -node 1 -dof 1 disp
    constraints Plain
    numberer Plain
    system FullGeneral
    test NormDispIncr 1.0e-12 20 0
    algorithm Newton
    integrator Newmark 0.5 0.25
    analysis Transient
    set peak 0.0
    for {set s 0} {$s < 300} {incr s} {
        analyze 1 0.01
        set peak [expr {max($peak, abs([nodeDisp 1 1]))}]
    }
    wipe
    if {$pid == 0} { dict set peaks $i $peak } else { send -pid 0 [list $i $peak] }
}
if {$pid == 0} {
    for {set i 0} {$i < [llength $amps]} {incr i} {
        if {$i % $np != 0} {
            recv -pid ANY message
            dict set peaks {*}$message
        }
    }
    set f [open peaks.txt w]
    foreach i [lsort -integer [dict keys $peaks]] { puts $f "$i [dict get $peaks $i]" }
    close $f
}
barrier
"#;

fn files(dir: &Path) -> Vec<(String, String)> {
    let mut f: Vec<(String, String)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "out" || e == "txt"))
        .map(|p| {
            (
                p.file_name().unwrap().to_string_lossy().into_owned(),
                std::fs::read_to_string(&p).unwrap(),
            )
        })
        .collect();
    f.sort();
    f
}

#[test]
fn split_script_gives_the_same_files_on_two_ranks() {
    let one = common::scratch("mp-one");
    let o = common::run_script(&one, SCRIPT);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let expected = files(&one);
    let names: Vec<&str> = expected.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            "case_0.out",
            "case_1.out",
            "case_2.out",
            "case_3.out",
            "peaks.txt"
        ]
    );
    // peaks linear in the amplitude (an elastic model): 0.1 / 0.05 = 2 etc.
    let peaks: Vec<f64> = expected[4]
        .1
        .lines()
        .map(|l| l.split_whitespace().nth(1).unwrap().parse().unwrap())
        .collect();
    for (k, ratio) in [(1, 2.0), (2, 4.0), (3, 8.0)] {
        assert!((peaks[k] / peaks[0] - ratio).abs() < 1e-9, "{peaks:?}");
    }
    let Some(mpirun) = std::env::var_os("PATH").and_then(|p| {
        std::env::split_paths(&p)
            .map(|d| d.join("mpirun"))
            .find(|p| p.is_file())
    }) else {
        eprintln!("skipped: mpirun not on PATH (the one-process run passed)");
        return;
    };
    if !cfg!(feature = "mpi") {
        eprintln!("skipped: built without the feature mpi (the one-process run passed)");
        return;
    }
    let two = common::scratch("mp-two");
    std::fs::write(two.join("model.tcl"), SCRIPT).unwrap();
    let o = Command::new(mpirun)
        .args(["--allow-run-as-root", "--oversubscribe", "-n", "2"])
        .arg(env!("CARGO_BIN_EXE_seisfe"))
        .args(["run", "model.tcl", "--quiet", "--out"])
        .arg(&two)
        .current_dir(&two)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    assert_eq!(files(&two), expected);
}

#[test]
fn one_process_has_no_peer() {
    let dir = common::scratch("mp-alone");
    let o = common::run_script(&dir, "puts [getPID]/[getNP]\nbarrier\nputs [Bcast 42]\n");
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    assert_eq!(String::from_utf8_lossy(&o.stdout), "0/1\n42\n");
    let o = common::run_script(&dir, "send -pid 1 hello\n");
    assert_eq!(o.status.code(), Some(2));
    assert!(
        common::stderr(&o).contains("no process 1"),
        "{}",
        common::stderr(&o)
    );
    let o = common::run_script(&dir, "recv -pid ANY v\n");
    assert_eq!(o.status.code(), Some(2));
    assert!(
        common::stderr(&o).contains("recv"),
        "{}",
        common::stderr(&o)
    );
}
