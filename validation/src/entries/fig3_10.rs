//! Figure 3.10: `J*` (Eq. 3.12) of the design cases for four isolation systems (bearing
//! stiffness 2500, 5000, 10000, 15000 kN/m, yield displacement 0.06 m) under Newhall, both
//! directions, on the substitute bridge ([`seisfe::models::bridge2`]).

use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::models::bridge2::{input, model_json, study, CASES, DIRECTIONS};
use serde_json::json;

/// Bearing stiffnesses of Section 3.4.2 (kN/m per bearing).
const SYSTEMS: [f64; 4] = [2500.0, 5000.0, 10000.0, 15000.0];

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig3.10",
        title: "J* of the design cases for four isolation systems (substitute bridge, Newhall)",
        status: Status::Substitute,
        quick_in_tests: false,
        run,
    }]
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let (duration, substeps, systems): (_, _, &[f64]) = if opts.quick {
        (Some(12.0), 1, &SYSTEMS[..1])
    } else {
        (None, 2, &SYSTEMS)
    };
    let inp = input(0, duration)?;
    let mut checks = Vec::new();
    let mut table = Vec::new();
    let mut lines = vec![Vec::new(); 2 * CASES.len()];
    for &k in systems {
        let s = study(&inp, k, substeps)?;
        for (dir, dname) in DIRECTIONS.iter().enumerate() {
            for (c, name) in CASES.iter().enumerate() {
                let j = s.j[c][dir].unwrap_or(f64::NAN);
                lines[dir * CASES.len() + c].push((k, j));
                if c >= 4 {
                    checks.push(Check::at_most(
                        format!("k = {k} kN/m, {dname}: {name} lowers J* below 1"),
                        j,
                        1.0,
                        "-",
                    ));
                }
            }
        }
        if k == SYSTEMS[0] {
            for (dir, dname) in DIRECTIONS.iter().enumerate() {
                checks.push(Check::at_most(
                    format!("k = {k} kN/m, {dname}: initial passive raises J* (1 <= J*)"),
                    1.0,
                    s.j[1][dir].unwrap_or(f64::NAN),
                    "-",
                ));
            }
        }
        table.push(json!({"bearing_k_kN_m": k, "J_star": CASES.iter().zip(&s.j).map(|(n, j)| (n.to_string(), json!(j))).collect::<serde_json::Map<_, _>>()}));
    }
    let mut plot = Plot::figure("Figure 3.10: J* against the bearing stiffness");
    for (dir, dname) in DIRECTIONS.iter().enumerate() {
        let mut panel = Plot::new(
            dname,
            "bearing elastic stiffness (kN/m)",
            "performance index J*",
        );
        for (c, name) in CASES.iter().enumerate() {
            panel = panel.line(name, lines[dir * CASES.len() + c].clone());
        }
        plot = plot.panel(panel);
    }
    let mut inputs = model_json();
    inputs["record"] = json!("Newhall (RSN1044 360 transverse, 090 longitudinal)");
    inputs["systems_kN_m"] = json!(systems);
    Ok(Outcome {
        inputs,
        checks,
        plot: Some(plot),
        tables: json!({"systems": table}),
    })
}
