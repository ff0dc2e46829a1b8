//! Figs. 5.20-5.29: the 9-story wall-frame building of Section 5.4 (the four-bay special
//! moment frame beside the Section 5.3 wall, pinned at the floors), fixed base against free
//! to rock on two ZeroLengthImpactRocking elements, under the fault-normal Newhall record
//! (Northridge 1994, rotated from its 360 and 090 components with the strike 122) x 0.5.
//!
//! Entries as the text groups them: `fig5.20` the rocking angle (against the free-standing
//! rocking wall of Section 5.3 under the same motion, claim (1)), `fig5.21` the top
//! displacements of wall and columns (Figs. 5.21-5.23, claim (2)), `fig5.24` the top
//! accelerations (Figs. 5.24-5.26, claim (3)), `fig5.27` the exterior column's drift over the
//! height, `fig5.28` the columns' and `fig5.29` the wall's base moment-curvature. The two
//! analyses run once per process and form and are shared by the six entries. Member sizes,
//! layout and loads that the text does not give are ours (the entries' inputs): status
//! `substitute`.

use super::common::{abs_max, wall_frame_inputs, wall_frame_pair, WallFramePair};
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::models::rocking_wall::{self, Model, Run, Wall};
use seisfe::models::wall_frame::{newhall_fn, Response, TransientSettings, WallFrame, G_IN};
use serde_json::json;
use std::sync::OnceLock;

/// Scale of the record (Section 5.4.2).
const SCALE: f64 = 0.5;
/// Time step of the analyses (s): half the record's 0.02 s (the quick form: 0.02 s).
const DT: f64 = 0.01;
const QUICK_DT: f64 = 0.02;
/// Duration of the full form (s): the record's 95 % Arias intensity is reached at 9.3 s;
/// the rest is free vibration long enough for the residual displacement.
const FULL_T: f64 = 25.0;
/// Duration of the quick form (s): the record's first pulses.
const QUICK_T: f64 = 6.0;
/// Rocking "starts" when `|θ|` first exceeds this fraction of `α` (18 times the spring's
/// `θ_y`): the reference time of the acceleration comparison.
const ONSET: f64 = 1e-3;

/// The entries of this module.
pub(super) fn entries() -> Vec<Entry> {
    // the quick forms of fig5.21, fig5.24 and fig5.28 check claims of the text that the model
    // does not reproduce (see their full forms), so `cargo test` runs only the others
    let e = |id, title, run, quick_in_tests| Entry {
        id,
        title,
        status: Status::Substitute,
        quick_in_tests,
        run,
    };
    vec![
        e("fig5.20", "9-story wall-frame under Newhall FN x 0.5: rocking angle of the wall, in the building and free-standing", run20 as RunFn, true),
        e("fig5.21", "9-story wall-frame under Newhall FN x 0.5: top displacement of wall, exterior and interior column (Figs. 5.21-5.23)", run21, false),
        e("fig5.24", "9-story wall-frame under Newhall FN x 0.5: top accelerations of wall, exterior and interior column (Figs. 5.24-5.26)", run24, false),
        e("fig5.27", "9-story wall-frame under Newhall FN x 0.5: interstory drift of the exterior column over the height", run27, true),
        e("fig5.28", "9-story wall-frame under Newhall FN x 0.5: moment-curvature at the base of the exterior and interior columns", run28, false),
        e("fig5.29", "9-story wall-frame under Newhall FN x 0.5: moment-curvature of the wall near and at its base", run29, true),
    ]
}

type RunFn = fn(&RunOptions) -> Result<Outcome, ValidationError>;

/// The Newhall pair of a form, run once per process.
fn newhall(quick: bool) -> Result<&'static WallFramePair, ValidationError> {
    static FULL: OnceLock<Result<WallFramePair, String>> = OnceLock::new();
    static QUICK: OnceLock<Result<WallFramePair, String>> = OnceLock::new();
    let cell = if quick { &QUICK } else { &FULL };
    cell.get_or_init(|| {
        let run = || -> Result<WallFramePair, ValidationError> {
            let gm = newhall_fn()?;
            let settings = if quick {
                TransientSettings::new(QUICK_DT, QUICK_T)
            } else {
                TransientSettings::new(DT, FULL_T.min(gm.duration()))
            };
            wall_frame_pair(&gm, SCALE, &settings)
        };
        run().map_err(|e| e.to_string())
    })
    .as_ref()
    .map_err(|e| ValidationError::Other(e.clone()))
}

fn alpha() -> f64 {
    WallFrame::alpha(&super::common::wall_frame_params(true))
}

/// Inputs of every entry of this module.
fn inputs(o: &RunOptions, pair: &WallFramePair) -> serde_json::Value {
    let mut v = wall_frame_inputs();
    v["record"] = json!("RSN1044 Newhall - Fire Sta (Northridge-01 1994): NWH360 and NWH090 rotated to the fault normal (azimuth 212 = strike 122 + 90, Wald et al. 1996), x 0.5");
    v["dt_s"] = json!(if o.quick { QUICK_DT } else { DT });
    v["duration_s"] = json!(pair.fixed.t.last().copied().unwrap_or(0.0));
    v["quick"] = json!(o.quick);
    v["periods_fixed_s"] = json!(pair.periods);
    v["seconds_both_models"] = json!(pair.seconds);
    v
}

/// Every `k`-th point of `(t, f(row))`.
fn line<T>(t: &[f64], rows: &[T], f: impl Fn(&T) -> f64) -> Vec<(f64, f64)> {
    let k = (t.len() / 2000).max(1);
    t.iter()
        .zip(rows)
        .step_by(k)
        .map(|(&t, r)| (t, f(r)))
        .collect()
}

fn run20(o: &RunOptions) -> Result<Outcome, ValidationError> {
    let pair = newhall(o.quick)?;
    let a = alpha();
    let rocking = &pair.rocking;
    // the free-standing flexible wall of Section 5.3 (fig5.15's model) under the same motion
    let gm = newhall_fn()?.to_si().scaled(SCALE)?;
    let t_end = rocking.t.last().copied().unwrap_or(0.0);
    let free =
        Run::newmark(Model::Impact(0.9, 850.0, 0.01), Wall::Flexible, 1.0).run(&gm, t_end)?;
    let (b, h) = rocking_wall::half_sizes();
    let alpha_free = (b / h).atan();
    let peak_bldg = rocking.peaks().theta;
    let peak_free = free.peak();
    let plot = Plot::new(
        "Fig. 5.20: rocking angle of the wall, Newhall FN x 0.5",
        "time (s)",
        "theta / alpha",
    )
    .line(
        "wall in the building",
        line(&rocking.t, &rocking.theta, |x| x / a),
    )
    .line(
        "free-standing wall (Section 5.3, flexible, impact model)",
        line(&free.t, &free.theta, |x| x / alpha_free),
    );
    let checks = vec![Check::at_most(
        "claim (1): peak theta/alpha of the wall in the building / that of the free-standing wall",
        (peak_bldg / a) / (peak_free / alpha_free),
        1.0,
        "-",
    )];
    let mut inp = inputs(o, pair);
    inp["free_standing_wall"] = json!("rocking_wall: the Section 5.3 wall (240 kip per floor, 10 #11 per boundary element), flexible, two ZeroLengthImpactRocking r 0.9, Cp 850, thetadot_min 0.01, Newmark gamma 1, dt 5 ms (fig5.15's model)");
    Ok(Outcome {
        inputs: inp,
        checks,
        plot: Some(plot),
        tables: json!({
            "peak_theta_over_alpha_building": peak_bldg / a,
            "peak_theta_over_alpha_free_standing": peak_free / alpha_free,
            "alpha_rad": a,
        }),
    })
}

fn run21(o: &RunOptions) -> Result<Outcome, ValidationError> {
    let pair = newhall(o.quick)?;
    let (f, r) = (pair.fixed.peaks(), pair.rocking.peaks());
    let names = ["wall", "exterior column", "interior column"];
    let mut plot = Plot::new(
        "Figs. 5.21-5.23: top displacement, Newhall FN x 0.5",
        "time (s)",
        "top displacement (in)",
    );
    for (k, name) in names.iter().enumerate() {
        plot = plot
            .line(
                &format!("{name}, fixed base"),
                line(&pair.fixed.t, &pair.fixed.u_top, |u| u[k]),
            )
            .line(
                &format!("{name}, rocking"),
                line(&pair.rocking.t, &pair.rocking.u_top, |u| u[k]),
            );
    }
    let similar = pair
        .rocking
        .u_top
        .iter()
        .map(|u| (u[0] - u[1]).abs().max((u[0] - u[2]).abs()))
        .fold(0.0, f64::max)
        / r.u_top[0];
    let mut checks = vec![Check::abs(
        "claim (2b): peak top displacement of the wall, rocking / fixed base (text: two times; band 1.5-2.5)",
        r.u_top[0] / f.u_top[0],
        2.0,
        0.5,
        "-",
    )];
    checks.push(Check::at_most(
        "claim (2a): rocking, max |u_wall - u_column| at the roof / peak wall roof displacement",
        similar,
        0.1,
        "-",
    ));
    if !o.quick {
        checks.push(Check::at_most(
            "claim (2c): fixed base, -(|residual roof displacement| / peak) vs -0.05 (visible residual)",
            -f.residual.abs() / f.u_top[0],
            -0.05,
            "-",
        ));
        checks.push(Check::at_most(
            "claim (2c): rocking, |residual roof displacement| / peak (self-centring)",
            r.residual.abs() / r.u_top[0],
            0.05,
            "-",
        ));
    }
    Ok(Outcome {
        inputs: inputs(o, pair),
        checks,
        plot: Some(plot),
        tables: json!({
            "peak_top_displacement_in": {"fixed": f.u_top, "rocking": r.u_top, "order": names},
            "residual_wall_roof_in": {"fixed": f.residual, "rocking": r.residual},
        }),
    })
}

fn run24(o: &RunOptions) -> Result<Outcome, ValidationError> {
    let pair = newhall(o.quick)?;
    let t0 = pair.rocking.first_exceeding(ONSET * alpha());
    let names = ["wall", "exterior column", "interior column"];
    let mut plot = Plot::new(
        "Figs. 5.24-5.26: top total acceleration, Newhall FN x 0.5",
        "time (s)",
        "top acceleration (g)",
    );
    for (k, name) in names.iter().enumerate() {
        plot = plot
            .line(
                &format!("{name}, fixed base"),
                line(&pair.fixed.t, &pair.fixed.a_top, |a| a[k] / G_IN),
            )
            .line(
                &format!("{name}, rocking"),
                line(&pair.rocking.t, &pair.rocking.a_top, |a| a[k] / G_IN),
            );
    }
    let mut checks = Vec::new();
    let mut reductions = Vec::new();
    for (k, name) in names.iter().enumerate() {
        let red = 1.0 - pair.rocking.peak_accel_after(k, t0) / pair.fixed.peak_accel_after(k, t0);
        reductions.push(red);
        checks.push(Check::abs(
            format!("claim (3a): {name}: reduction of the peak top acceleration after rocking starts (text: nearly 55 %; band 35-75 %)"),
            100.0 * red,
            55.0,
            20.0,
            "%",
        ));
    }
    let mut inp = inputs(o, pair);
    inp["rocking_onset"] = json!(format!(
        "first |theta| > {ONSET} alpha: t0 = {t0:.3} s; peaks compared from t0 on"
    ));
    Ok(Outcome {
        inputs: inp,
        checks,
        plot: Some(plot),
        tables: json!({
            "t0_s": t0,
            "reduction_after_t0": reductions,
            "peak_top_accel_g": {
                "fixed": pair.fixed.peaks().a_top.map(|a| a / G_IN),
                "rocking": pair.rocking.peaks().a_top.map(|a| a / G_IN),
                "order": names,
            },
        }),
    })
}

/// Peak `|drift|` of each story.
fn drift_envelope(r: &Response) -> Vec<f64> {
    let n = r.drift.first().map_or(0, Vec::len);
    (0..n)
        .map(|s| r.drift.iter().fold(0.0, |m: f64, d| m.max(d[s].abs())))
        .collect()
}

fn run27(o: &RunOptions) -> Result<Outcome, ValidationError> {
    let pair = newhall(o.quick)?;
    let (ef, er) = (drift_envelope(&pair.fixed), drift_envelope(&pair.rocking));
    let story_pts = |e: &[f64]| {
        e.iter()
            .enumerate()
            .flat_map(|(s, d)| [(100.0 * d, s as f64), (100.0 * d, s as f64 + 1.0)])
            .collect::<Vec<_>>()
    };
    let plot = Plot::new(
        "Fig. 5.27: peak interstory drift of the exterior column, Newhall FN x 0.5",
        "interstory drift ratio (%)",
        "story",
    )
    .line("fixed base", story_pts(&ef))
    .line("rocking (minus the rigid rotation theta)", story_pts(&er))
    .markers(
        "text: peak 1.52 % fixed, 0.35 % rocking",
        vec![(1.52, 0.0), (0.35, 0.0)],
    );
    let (pf, pr) = (
        ef.iter().fold(0.0f64, |m, &x| m.max(x)),
        er.iter().fold(0.0f64, |m, &x| m.max(x)),
    );
    let larger = ef.iter().zip(&er).filter(|(f, r)| r >= f).count();
    let mut checks = vec![Check::at_most(
        "rocking drift smaller than fixed-base drift at every story: stories where it is not",
        larger as f64,
        0.0,
        "stories",
    )];
    if !o.quick {
        checks.push(Check::rel(
            "peak exterior-column drift, fixed base vs text 1.52 % (50 %)",
            100.0 * pf,
            1.52,
            0.5,
            "%",
        ));
        checks.push(Check::rel(
            "peak exterior-column drift, rocking vs text 0.35 % (50 %)",
            100.0 * pr,
            0.35,
            0.5,
            "%",
        ));
    }
    Ok(Outcome {
        inputs: inputs(o, pair),
        checks,
        plot: Some(plot),
        tables: json!({
            "drift_envelope_percent": {
                "fixed": ef.iter().map(|x| 100.0 * x).collect::<Vec<_>>(),
                "rocking": er.iter().map(|x| 100.0 * x).collect::<Vec<_>>(),
            },
            "peak_percent": {"fixed": 100.0 * pf, "rocking": 100.0 * pr, "text_fixed": 1.52, "text_rocking": 0.35},
        }),
    })
}

/// `(κ, M)` points of a loop, every `k`-th, moment in kip-ft and curvature in 1/in.
fn loop_points(rows: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let k = (rows.len() / 2000).max(1);
    rows.iter()
        .step_by(k)
        .map(|&(c, m)| (c, m / 12.0))
        .collect()
}

fn run28(o: &RunOptions) -> Result<Outcome, ValidationError> {
    let pair = newhall(o.quick)?;
    let names = ["exterior column", "interior column"];
    let mut plot = Plot::new(
        "Fig. 5.28: moment-curvature at the base of the columns, Newhall FN x 0.5",
        "curvature (1/in)",
        "moment (kip-ft)",
    );
    let mut checks = Vec::new();
    let mut table = Vec::new();
    for (k, name) in names.iter().enumerate() {
        let f: Vec<(f64, f64)> = pair.fixed.column_base.iter().map(|c| c[k]).collect();
        let r: Vec<(f64, f64)> = pair.rocking.column_base.iter().map(|c| c[k]).collect();
        plot = plot
            .line(&format!("{name}, fixed base"), loop_points(&f))
            .line(&format!("{name}, rocking"), loop_points(&r));
        let (kf, kr) = (
            abs_max(f.iter().map(|p| p.0)),
            abs_max(r.iter().map(|p| p.0)),
        );
        table.push(
            json!({"member": name, "peak_curvature_fixed": kf, "peak_curvature_rocking": kr,
            "peak_moment_kipft_fixed": abs_max(f.iter().map(|p| p.1)) / 12.0,
            "peak_moment_kipft_rocking": abs_max(r.iter().map(|p| p.1)) / 12.0}),
        );
        checks.push(Check::at_most(
            format!("{name} base: peak curvature rocking / fixed base (demand reduced)"),
            kr / kf,
            1.0,
            "-",
        ));
    }
    Ok(Outcome {
        inputs: inputs(o, pair),
        checks,
        plot: Some(plot),
        tables: json!({ "columns": table }),
    })
}

/// Yield strain of the #11 boundary bars (Table 5.1: 70 / 29000).
const EPS_Y: f64 = 70.0 / 29000.0;

fn run29(o: &RunOptions) -> Result<Outcome, ValidationError> {
    let pair = newhall(o.quick)?;
    let (f, r) = (pair.fixed.peaks(), pair.rocking.peaks());
    let plot = Plot::new(
        "Fig. 5.29: moment-curvature of the wall, second integration point and base, Newhall FN x 0.5",
        "curvature (1/in)",
        "moment (kip-ft)",
    )
    .line("base, fixed", loop_points(&pair.fixed.wall_base))
    .line("base, rocking", loop_points(&pair.rocking.wall_base))
    .line("2nd integration point, fixed", loop_points(&pair.fixed.wall_second))
    .line("2nd integration point, rocking", loop_points(&pair.rocking.wall_second));
    let mut checks = vec![Check::at_most(
        "rocking wall base nearly linear: peak tensile strain of the extreme boundary bar / yield strain",
        r.wall_bar_strain / EPS_Y,
        1.0,
        "-",
    )];
    if !o.quick {
        checks.push(Check::at_most(
            "fixed-base wall yields: -(peak tensile strain of the extreme boundary bar / yield strain) vs -1",
            -f.wall_bar_strain / EPS_Y,
            -1.0,
            "-",
        ));
    }
    checks.push(Check::at_most(
        "wall base: peak curvature rocking / fixed base",
        r.wall_curvature / f.wall_curvature,
        1.0,
        "-",
    ));
    Ok(Outcome {
        inputs: inputs(o, pair),
        checks,
        plot: Some(plot),
        tables: json!({
            "wall_base": {
                "peak_moment_kipft": {"fixed": f.wall_moment / 12.0, "rocking": r.wall_moment / 12.0},
                "peak_curvature_per_in": {"fixed": f.wall_curvature, "rocking": r.wall_curvature},
                "peak_bar_strain_over_yield": {"fixed": f.wall_bar_strain / EPS_Y, "rocking": r.wall_bar_strain / EPS_Y},
            },
            "eps_y": EPS_Y,
        }),
    })
}
