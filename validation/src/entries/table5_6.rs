//! Table 5.6: normalized peak responses rocking / fixed base of the 9-story wall-frame
//! building of Section 5.4 under the fault-normal components of the broad-band soil motions
//! of Table 5.5 (Baker et al. 2011, set #2), beside the printed rows, with the text's group
//! means (Section 5.4.2, observation (2)).
//!
//! Of the 14 records, 11 are in the data directory: row 1 is missing (the file at hand,
//! RSN250, is Long Valley Dam under Mammoth Lakes-06, M 5.94, not the M 6.06 Mammoth
//! Lakes-01 record of the table), rows 11 (Gilroy Array #4) and 13 (Chihuahua) have no file;
//! rows 3, 8 and 14 have one component only, used as it is (its axis 10, 85 and 5 degrees from
//! the fault normal's). The others are rotated to the fault normal with the strikes of
//! `seisfe::motions::rotation::STRIKES`. Each record is run over its strong-motion window:
//! from 2 s before 5 % of its Arias intensity to 2 s after 95 % (clipped to the record), at
//! dt = 0.02 s (the ground acceleration interpolated at the steps), both bases of every
//! record as one ensemble over all cores (rayon). Groups as the text: rows with printed θ/α > 5 % (the
//! bold rows of Table 5.5: 2, 5, 9, 11, 12, 13, 14) and the others.

use super::common::{ensemble_pool, wall_frame_inputs, wall_frame_run};
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use rayon::prelude::*;
use seisfe::models::wall_frame::{
    table_5_5, table_5_5_motion, Peaks, Table55Record, TransientSettings, WallFrame, TABLE_5_6,
};
use seisfe::motions::{GroundMotion, G};
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "table5.6",
        title: "Normalized peak responses rocking / fixed base of the 9-story wall-frame under the Table 5.5 motions (FN)",
        status: Status::Substitute,
        quick_in_tests: true,
        run,
    }]
}

/// Records of the quick form (rows) and its window after 5 % Arias intensity (s).
const QUICK_ROWS: [usize; 2] = [5, 10];
const QUICK_T: f64 = 3.0;
/// Seconds kept before 5 % and after 95 % of the Arias intensity.
const LEAD: f64 = 2.0;
const TAIL: f64 = 2.0;
/// Time step of the analyses (s; the records' own where coarser). Under Newhall FN x 0.5
/// (8 s) 0.02 s instead of 0.01 s changes the peak displacements, drifts, base moments and
/// shears of both models by 0-7 %, the peak accelerations (impact spikes) by up to 30 %.
const DT: f64 = 0.02;
/// The text's group means of the reductions (%): drift, wall base moment, column base
/// shear, top floor acceleration; θ/α > 5 % and the others.
const LARGE_MEANS: [f64; 4] = [42.0, 59.0, 14.0, 27.0];
const SMALL_MEANS: [f64; 4] = [30.0, 56.0, 13.0, 29.0];
/// Tolerance of the group means (percentage points, the band).
const MEAN_TOL: f64 = 12.0;
const NAMES: [&str; 4] = [
    "drift ratio",
    "wall base moment",
    "column base shear",
    "top floor acceleration",
];

/// The strong-motion window of `gm` (from `LEAD` s before 5 % of the Arias intensity to
/// `TAIL` s after 95 %, or `QUICK_T` s from 5 % on), as a record starting at 0.
fn window(gm: &GroundMotion, quick: bool) -> Result<GroundMotion, ValidationError> {
    let husid = gm.husid();
    let at = |q: f64| {
        husid
            .iter()
            .position(|&h| h >= q)
            .unwrap_or(husid.len() - 1)
    };
    let dt = gm.dt();
    let lead = (LEAD / dt).round() as usize;
    let (i0, i1) = if quick {
        let i = at(0.05);
        (i, i + (QUICK_T / dt).round() as usize)
    } else {
        (
            at(0.05).saturating_sub(lead),
            at(0.95) + (TAIL / dt).round() as usize,
        )
    };
    let i1 = i1.min(gm.npts() - 1);
    Ok(
        GroundMotion::new(dt, gm.accelerations()[i0..=i1].to_vec(), gm.units())?
            .with_metadata(gm.metadata().clone()),
    )
}

/// One row's result.
struct Row {
    rec: Table55Record,
    angle: f64,
    pga_g: f64,
    duration: f64,
    fixed: Peaks,
    rocking: Peaks,
}

impl Row {
    /// θ/α (%) and the four ratios rocking / fixed base.
    fn ratios(&self, alpha: f64) -> [f64; 5] {
        let (f, r) = (&self.fixed, &self.rocking);
        [
            100.0 * r.theta / alpha,
            r.drift / f.drift,
            r.wall_moment / f.wall_moment,
            r.column_shear / f.column_shear,
            r.a_top[1] / f.a_top[1],
        ]
    }
}

fn run(o: &RunOptions) -> Result<Outcome, ValidationError> {
    let rows_55 = table_5_5();
    let alpha = WallFrame::alpha(&super::common::wall_frame_params(true));
    // the motions of the rows at hand
    let mut cases = Vec::new();
    let mut missing = Vec::new();
    for rec in rows_55 {
        if o.quick && !QUICK_ROWS.contains(&rec.no) {
            continue;
        }
        match table_5_5_motion(&rec)? {
            Some((gm, angle)) => {
                let w = window(&gm, o.quick)?;
                let dt = DT.max(gm.dt());
                cases.push((rec, angle, gm.to_si().pga() / G, w, dt));
            }
            None => missing.push(json!({"no": rec.no, "record": format!("{}, {}", rec.earthquake, rec.station), "why": rec.note})),
        }
    }
    let start = std::time::Instant::now();
    // every (record, base) as one ensemble over all cores
    let jobs: Vec<(usize, bool)> = (0..cases.len())
        .flat_map(|i| [(i, false), (i, true)])
        .collect();
    let pool = ensemble_pool()?;
    let results: Vec<Result<Peaks, String>> = pool.install(|| {
        jobs.par_iter()
            .map(|&(i, rocking)| {
                let (_, _, _, w, dt) = &cases[i];
                let settings = TransientSettings::new(*dt, (w.npts() - 1) as f64 * w.dt());
                wall_frame_run(rocking, w, 1.0, &settings)
                    .map(|(r, _)| r.peaks())
                    .map_err(|e| e.to_string())
            })
            .collect()
    });
    let seconds = start.elapsed().as_secs_f64();
    let mut rows = Vec::new();
    for (i, (rec, angle, pga, w, _)) in cases.iter().enumerate() {
        let fixed = results[2 * i].clone().map_err(ValidationError::Other)?;
        let rocking = results[2 * i + 1].clone().map_err(ValidationError::Other)?;
        rows.push(Row {
            rec: *rec,
            angle: *angle,
            pga_g: *pga,
            duration: (w.npts() - 1) as f64 * w.dt(),
            fixed,
            rocking,
        });
    }
    let mut checks = Vec::new();
    let mut table = Vec::new();
    for row in &rows {
        let ours = row.ratios(alpha);
        let printed = TABLE_5_6[row.rec.no - 1];
        checks.push(Check::at_most(
            format!(
                "row {} ({}): wall base moment ratio rocking / fixed below 1",
                row.rec.no, row.rec.station
            ),
            ours[2],
            1.0,
            "-",
        ));
        table.push(json!({
            "no": row.rec.no,
            "record": format!("{}, {}", row.rec.earthquake, row.rec.station),
            "input": if row.rec.files.len() == 2 { "fault normal (rotated)".to_string() } else { format!("single component, {:.0} deg from the fault normal", row.angle) },
            "note": row.rec.note,
            "pga_g": {"ours": row.pga_g, "table_5_5": row.rec.pga},
            "window_s": row.duration,
            "theta_over_alpha_percent": {"ours": ours[0], "printed": printed[0]},
            "drift_ratio": {"ours": ours[1], "printed": printed[1]},
            "wall_base_moment": {"ours": ours[2], "printed": printed[2]},
            "column_base_shear": {"ours": ours[3], "printed": printed[3]},
            "top_floor_acceleration": {"ours": ours[4], "printed": printed[4]},
            "peaks_fixed": peaks_json(&row.fixed),
            "peaks_rocking": peaks_json(&row.rocking),
        }));
    }
    // group means of the reductions (%), grouped by the printed theta/alpha as the text
    let mut means = json!({});
    if !o.quick {
        for (label, large, text) in [
            ("theta/alpha > 5 %", true, LARGE_MEANS),
            ("theta/alpha <= 5 %", false, SMALL_MEANS),
        ] {
            let group: Vec<&Row> = rows
                .iter()
                .filter(|r| (TABLE_5_6[r.rec.no - 1][0] > 5.0) == large)
                .collect();
            let n = group.len().max(1) as f64;
            let mut ours = [0.0; 4];
            let mut printed = [0.0; 4];
            for r in &group {
                let o = r.ratios(alpha);
                let p = TABLE_5_6[r.rec.no - 1];
                for k in 0..4 {
                    ours[k] += 100.0 * (1.0 - o[k + 1]) / n;
                    printed[k] += 100.0 * (1.0 - p[k + 1]) / n;
                }
            }
            for k in 0..4 {
                checks.push(Check::abs(
                    format!(
                        "{label} ({} records): mean reduction of the {} vs the text's {} %",
                        group.len(),
                        NAMES[k],
                        text[k]
                    ),
                    ours[k],
                    text[k],
                    MEAN_TOL,
                    "%",
                ));
            }
            means[label] = json!({
                "rows": group.iter().map(|r| r.rec.no).collect::<Vec<_>>(),
                "ours_percent": ours,
                "printed_rows_at_hand_percent": printed,
                "text_percent": text,
                "order": NAMES,
            });
        }
    }
    let plot = table_plot(&rows, alpha);
    let mut inputs = wall_frame_inputs();
    inputs["records"] = json!("Table 5.5 rows at hand, fault-normal components (rotation with the strikes of seisfe::motions::rotation::STRIKES and the AT2 headers' azimuths), scale 1");
    inputs["window"] = json!(if o.quick {
        format!("quick: rows {QUICK_ROWS:?}, {QUICK_T} s from 5 % Arias intensity")
    } else {
        format!("{LEAD} s before 5 % to {TAIL} s after 95 % of the Arias intensity")
    });
    inputs["missing"] = json!(missing);
    inputs["ratios"] = json!("rocking / fixed base of: peak theta / alpha (alpha = atan(120 / 648)); peak exterior-column interstory drift (rocking: minus theta); peak wall base moment; peak sum of the column base shears; peak total roof acceleration of the exterior column");
    inputs["ensemble"] = json!(format!(
        "{} analyses on {} threads (rayon), {seconds:.1} s",
        jobs.len(),
        pool.current_num_threads()
    ));
    inputs["quick"] = json!(o.quick);
    Ok(Outcome {
        inputs,
        checks,
        plot: Some(plot),
        tables: json!({"rows": table, "group_means": means}),
    })
}

fn peaks_json(p: &Peaks) -> serde_json::Value {
    json!({
        "theta_rad": p.theta,
        "drift": p.drift,
        "wall_base_moment_kipin": p.wall_moment,
        "column_base_shear_kip": p.column_shear,
        "top_accel_ext_in_s2": p.a_top[1],
    })
}

/// Our ratios and the printed ones against the row number.
fn table_plot(rows: &[Row], alpha: f64) -> Plot {
    let mut plot = Plot::new(
        "Table 5.6: peak response rocking / fixed base, ours (lines) and printed (markers)",
        "row of Table 5.5",
        "ratio rocking / fixed base",
    );
    for (k, name) in NAMES.iter().enumerate() {
        let ours = rows
            .iter()
            .map(|r| (r.rec.no as f64, r.ratios(alpha)[k + 1]))
            .collect();
        let printed = rows
            .iter()
            .map(|r| (r.rec.no as f64, TABLE_5_6[r.rec.no - 1][k + 1]))
            .collect();
        plot = plot
            .line(&format!("{name}, ours"), ours)
            .markers(&format!("{name}, printed"), printed);
    }
    plot
}
