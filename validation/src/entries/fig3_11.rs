//! Figure 3.11: `J*` (Eq. 3.12) of the design cases under the three near-fault records of
//! Table 3.3 (Rinaldi, Sylmar, Cape Mendocino; fault-normal transverse, fault-parallel
//! longitudinal) on the substitute bridge ([`seisfe::models::bridge2`]). Cape Mendocino's
//! second component is not in `shared/ground_motions`: its longitudinal J* is absent.

use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::models::bridge2::{input, model_json, study, BEARING, CASES, DIRECTIONS, RECORDS};
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig3.11",
        title:
            "J* of the design cases under Rinaldi, Sylmar and Cape Mendocino (substitute bridge)",
        status: Status::Substitute,
        quick_in_tests: false,
        run,
    }]
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let (duration, substeps, records): (_, _, &[usize]) = if opts.quick {
        (Some(10.0), 1, &[1])
    } else {
        (None, 2, &[1, 2, 3])
    };
    let mut checks = Vec::new();
    let mut table = Vec::new();
    let mut lines = vec![Vec::new(); 2 * CASES.len()];
    let mut amplified = [0usize; 2];
    for (x, &r) in records.iter().enumerate() {
        let inp = input(r, duration)?;
        let s = study(&inp, BEARING.0, substeps)?;
        for (dir, dname) in DIRECTIONS.iter().enumerate() {
            for (c, name) in CASES.iter().enumerate() {
                let Some(j) = s.j[c][dir] else { continue };
                lines[dir * CASES.len() + c].push(((x + 1) as f64, j));
                if c == 1 && j > 1.0 {
                    amplified[dir] += 1;
                }
                if c >= 2 && c != 3 {
                    checks.push(Check::at_most(
                        format!("{} {dname}: {name} lowers J* below 1", RECORDS[r].0),
                        j,
                        1.0,
                        "-",
                    ));
                }
            }
        }
        table.push(json!({"record": RECORDS[r].0, "transverse": RECORDS[r].1, "longitudinal": RECORDS[r].2,
            "J_star": CASES.iter().zip(&s.j).map(|(n, j)| (n.to_string(), json!(j))).collect::<serde_json::Map<_, _>>()}));
    }
    let names: Vec<&str> = records.iter().map(|&r| RECORDS[r].0).collect();
    let mut plot = Plot::figure("Figure 3.11: J* per record");
    for (dir, dname) in DIRECTIONS.iter().enumerate() {
        let mut panel = Plot::bars(dname, "performance index J*", &names);
        for (c, name) in CASES.iter().enumerate() {
            // one value per record, NaN where the record has no component in `dir`
            let values: Vec<f64> = (0..names.len())
                .map(|i| {
                    lines[dir * CASES.len() + c]
                        .iter()
                        .find(|p| (p.0 - (i + 1) as f64).abs() < 0.5)
                        .map_or(f64::NAN, |p| p.1)
                })
                .collect();
            panel = panel.group(name, &values);
        }
        plot = plot.panel(panel);
    }
    let mut inputs = model_json();
    inputs["records"] = json!(records.iter().map(|&r| RECORDS[r]).collect::<Vec<_>>());
    Ok(Outcome {
        inputs,
        checks,
        plot: Some(plot),
        tables: json!({"records": table, "initial_passive_runs_with_J_above_1": {"longitudinal": amplified[0], "transverse": amplified[1]}}),
    })
}
