//! Fig. 3.8: force-displacement loops of the base isolators of the substitute two-span
//! bridge ([`seisfe::models::bridge2`]) under Newhall, uncontrolled against the LQR and SMC
//! designs of table3.1: one bearing per location (the text: No. 1 at the west end, No. 5
//! on the pier top, No. 9 at the east end; our bearings of one location move together),
//! transverse direction, force per bearing (the location's total over its bearings).
//!
//! Checks: the text's "bearing deformations in the transverse direction are decreased
//! through the implementation of active controls" (peak LQR and SMC transverse bearing
//! displacement below the uncontrolled one at each location), and the loops' law
//! (Section 3.3.2: elastic-perfectly-plastic bearings, 5 MN/m, yield at 0.06 m): the peak
//! force per bearing equals the yield force `k d_y = 300 kN` (within 0.5 %) wherever the
//! bearing went past its yield displacement.

use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::models::bridge2::{
    input, lqr, model_json, run as run_case, smc, Case, History, BEARING, COUNT, LOCATIONS,
};
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig3.8",
        title: "Bridge isolator force-displacement loops (transverse), uncontrolled vs LQR vs SMC, substitute bridge under Newhall",
        status: Status::Substitute,
        quick_in_tests: false,
        run,
    }]
}

/// The transverse direction's index.
const TRANSVERSE: usize = 1;
/// The bearing shown at each location (Fig. 3.6 numbering).
const BEARING_NO: [usize; 3] = [1, 5, 9];

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let (duration, substeps) = if opts.quick {
        (Some(12.0), 1)
    } else {
        (None, 2)
    };
    let inp = input(0, duration)?;
    let k = BEARING.0;
    let cases: [(&str, Case); 3] = [
        ("uncontrolled", Case::uncontrolled(k)),
        ("LQR", Case::active(k, lqr())),
        ("SMC", Case::active(k, smc())),
    ];
    let runs: Vec<(&str, History)> = cases
        .iter()
        .map(|(name, case)| Ok((*name, run_case(case, &inp, substeps)?)))
        .collect::<Result<_, ValidationError>>()?;
    let fy = BEARING.0 * BEARING.1;
    let mut checks = Vec::new();
    let mut fig =
        Plot::figure("Fig. 3.8: base isolator force-displacement loops, transverse, under Newhall")
            .columns(3);
    let mut table = Vec::new();
    for (l, loc) in LOCATIONS.iter().enumerate() {
        let mut panel = Plot::new(
            &format!("{loc} (bearing No. {})", BEARING_NO[l]),
            "bearing displacement (m)",
            "force per bearing (kN)",
        );
        let mut peaks = Vec::new();
        for (name, h) in &runs {
            let every = (h.t.len() / 4000).max(1);
            let pts: Vec<(f64, f64)> = h
                .bearing
                .iter()
                .zip(&h.bearing_force)
                .step_by(every)
                .map(|(u, f)| (u[l][TRANSVERSE], f[l][TRANSVERSE] / COUNT[l] as f64))
                .collect();
            panel = panel.line(name, pts);
            let du = h.bearing_peaks()[l][TRANSVERSE];
            let fmax = h
                .bearing_force
                .iter()
                .fold(0.0f64, |m, f| m.max(f[l][TRANSVERSE].abs()))
                / COUNT[l] as f64;
            if du > BEARING.1 {
                checks.push(Check::rel(
                    format!("{loc}, {name}: peak force per bearing = yield force k dy (yielded, peak {du:.3} m)"),
                    fmax,
                    fy,
                    0.005,
                    "kN",
                ));
            }
            peaks.push(du);
            table.push(json!({"location": loc, "case": name, "peak_displacement_m": du, "peak_force_per_bearing_kN": fmax}));
        }
        for (c, name) in [(1, "LQR"), (2, "SMC")] {
            checks.push(Check::at_most(
                format!(
                    "{loc}: {name} transverse bearing displacement below the uncontrolled (text)"
                ),
                peaks[c],
                peaks[0],
                "m",
            ));
        }
        fig = fig.panel(panel);
    }
    Ok(Outcome {
        inputs: json!({
            "model": model_json(),
            "record": "Newhall (RSN1044 NWH360 transverse, NWH090 longitudinal)",
            "duration_s": duration,
            "substeps": substeps,
            "quick": opts.quick,
            "controllers": "bridge2::lqr() and bridge2::smc(), as table3.1",
        }),
        checks,
        plot: Some(fig),
        tables: json!({ "bearings": table }),
    })
}
