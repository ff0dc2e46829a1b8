//! Failures that explain themselves: a step the analysis gives up on is named in the warning
//! and in the run summary with its step number, time, every attempt (iterations, last norm),
//! the element and material carrying the largest unbalance, or the node and DOF of a
//! singular tangent; the recorders hold every step committed before it.

mod common;

/// A softening spring (Hysteretic: peak 10 at strain 0.01, down to 2 at 0.05) pushed by a
/// load of 0.6 per step (LoadControl 0.01, reference load 60): no equilibrium exists above
/// the peak, so step 17 (load 10.2, t = 0.17) cannot converge; steps 1-16 are elastic
/// (u = 0.6 k / 1000). The script falls back to ModifiedNewton at the same step, as scripts
/// do, which fails too.
const SOFTENING: &str = "model basic -ndm 1 -ndf 1
node 0 0.0
node 1 0.0
fix 0 1
uniaxialMaterial Hysteretic 7 10.0 0.01 2.0 0.05 -10.0 -0.01 -2.0 -0.05 1.0 1.0 0.0 0.0
element zeroLength 3 0 1 -mat 7 -dir 1
timeSeries Linear 1
pattern Plain 1 1 { load 1 60.0 }
recorder Node -file u.out -time -precision 12 -node 1 -dof 1 disp
system FullGeneral
test NormUnbalance 1e-8 10
algorithm Newton
integrator LoadControl 0.01
analysis Static
set ok [analyze 40]
if {$ok != 0} {
    algorithm ModifiedNewton
    set ok [analyze 1]
}
";

#[test]
fn a_step_that_cannot_converge_is_named_with_every_attempt_and_the_element() {
    let dir = common::scratch("failures-softening");
    let out = common::run_script(&dir, SOFTENING);
    let err = common::stderr(&out);
    assert_eq!(out.status.code(), Some(1), "{err}");
    let summary = err
        .lines()
        .find(|l| l.starts_with("summary: the analysis gave up at"))
        .unwrap_or_else(|| panic!("no failure summary in:\n{err}"));
    assert!(summary.contains("step 17 (t = 0.17"), "{summary}");
    let newton = summary.find("Newton: 10 iterations, last NormUnbalance norm");
    let modified = summary.find("then ModifiedNewton: 10 iterations, last NormUnbalance norm");
    assert!(
        newton.is_some() && modified.is_some() && newton < modified,
        "{summary}"
    );
    assert!(summary.contains("at node 1 DOF 1"), "{summary}");
    assert!(
        summary.contains("element 3 (zeroLength, built from material 7 (Hysteretic))"),
        "{summary}"
    );
    // the warning of each failed call names the step and the call's own step count
    assert!(
        err.contains("WARNING analyze: gave up at step 17 of this call (40 asked), step 17"),
        "{err}"
    );
    assert!(
        err.contains("WARNING analyze: gave up at step 1 of this call (1 asked), step 17"),
        "{err}"
    );
    // every committed step, and only those, is in the recorder file
    let rows = common::rows(&dir.join("u.out"));
    assert_eq!(rows.len(), 16);
    for (k, r) in rows.iter().enumerate() {
        let step = (k + 1) as f64;
        assert!((r[0] - 0.01 * step).abs() < 1e-12, "{r:?}");
        assert!((r[1] - 0.6 * step / 1000.0).abs() < 1e-12, "{r:?}");
    }
}

/// A chain of `n` horizontal trusses along x (ndf 2): every node but `free` is held in y, so
/// nothing resists the y displacement of node `free` and the tangent is singular there.
fn chain(n: usize, free: usize, system: &str, numberer: &str) -> String {
    let mut s = String::from("model basic -ndm 2 -ndf 2\nuniaxialMaterial Elastic 1 1000.0\n");
    for i in 1..=n {
        s += &format!("node {i} {}.0 0.0\n", i - 1);
    }
    s += "fix 1 1 1\n";
    for i in 2..=n {
        if i != free {
            s += &format!("fix {i} 0 1\n");
        }
        s += &format!("element truss {} {} {i} 1.0 1\n", i - 1, i - 1);
    }
    s += &format!(
        "timeSeries Linear 1\npattern Plain 1 1 {{ load {n} 1.0 0.0 }}\n\
         system {system}\nnumberer {numberer}\ntest NormDispIncr 1e-10 10\nalgorithm Newton\n\
         integrator LoadControl 0.5\nanalysis Static\nanalyze 2\n"
    );
    s
}

#[test]
fn a_singular_tangent_names_the_node_and_dof_with_every_solver() {
    // small (dense) and large (sparse, > 200 equations) systems, each linear system family,
    // with the plain and the reverse Cuthill-McKee numbering
    for (n, free) in [(8, 5), (150, 77)] {
        for system in [
            "FullGeneral",
            "BandGeneral",
            "ProfileSPD",
            "FullSPD",
            "SparseGeneral",
        ] {
            for numberer in ["Plain", "RCM"] {
                let dir = common::scratch(&format!("failures-singular-{n}-{system}-{numberer}"));
                let out = common::run_script(&dir, &chain(n, free, system, numberer));
                let err = common::stderr(&out);
                assert_eq!(out.status.code(), Some(1), "{system} {numberer}: {err}");
                let summary = err
                    .lines()
                    .find(|l| l.starts_with("summary: the analysis gave up at"))
                    .unwrap_or_else(|| panic!("{system} {numberer}: no failure summary:\n{err}"));
                assert!(summary.contains("step 1 (t = 0.5)"), "{summary}");
                assert!(
                    summary.contains(&format!("singular tangent at node {free} DOF 2")),
                    "{n} nodes, {system}, {numberer}: {summary}"
                );
            }
        }
    }
}
