//! The materials of `commands/material_more.rs` through the Tcl front end: the script
//! `tests/opensees_materials/mats.tcl` (one zeroLength spring per material, cyclic
//! DisplacementControl) run by seisfe gives OpenSees's element forces
//! (`tests/opensees_materials/force_<case>.csv`, written by `gen.sh` with real OpenSees) at
//! every committed step, within 1e-12 of the peak force.

mod common;

/// The force column of a reference file (comment lines skipped).
fn reference(case: usize) -> Vec<f64> {
    let path = format!(
        "{}/tests/opensees_materials/force_{case}.csv",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("{path}: {e}"))
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| l.trim().parse().expect("number"))
        .collect()
}

#[test]
fn further_materials_match_opensees_through_tcl() {
    let dir = common::scratch("materials_tcl");
    let script = std::fs::read_to_string(format!(
        "{}/tests/opensees_materials/mats.tcl",
        env!("CARGO_MANIFEST_DIR")
    ))
    .expect("script");
    let o = common::run_script(&dir, &script);
    assert_eq!(o.status.code(), Some(0), "{}", common::stderr(&o));
    let names = [
        "Hysteretic",
        "Hysteretic (2-point)",
        "MinMax",
        "Series",
        "MultiLinear",
        "SteelMPF",
        "ModIMKPeakOriented",
    ];
    for (i, name) in names.iter().enumerate() {
        let case = i + 1;
        let want = reference(case);
        let got: Vec<f64> = common::rows(&dir.join(format!("force_{case}.txt")))
            .iter()
            .map(|r| r[1])
            .collect();
        assert_eq!(got.len(), want.len(), "{name}: committed steps");
        let peak = want.iter().fold(0.0f64, |m, f| m.max(f.abs()));
        let worst = got
            .iter()
            .zip(&want)
            .map(|(a, b)| (a - b).abs() / peak)
            .fold(0.0f64, f64::max);
        println!(
            "{name}: {} steps, worst force error {worst:.2e} of the peak {peak}",
            want.len()
        );
        assert!(worst <= 1e-12, "{name}: force error {worst:e} of the peak");
    }
}
