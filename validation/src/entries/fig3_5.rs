//! Fig. 3.5: the hybrid simulation scheme against the complete FE model of the bridge with
//! its initial passive design (bearings and nonlinear fluid dampers) under Newhall, on the
//! substitute two-span bridge ([`seisfe::models::bridge2`]): (a) total deck acceleration at
//! the bridge center, (b) drift of the column (the pier's force-drift spring), (c) the
//! force-displacement loop of bearing No. 1 (west end), (d) the loops of dampers No. 3 and
//! No. 4 (our dampers of one location act together: the west end's longitudinal and
//! transverse dampers, force per damper).
//!
//! The complete model integrates with average-acceleration Newmark and Krylov-Newton on the
//! tangent; the hybrid model is the substructured one of Section 3.3.3
//! ([`seisfe::models::bridge2::run_hybrid`]): the alpha-OS coordinator of Eq. 2.2-2.8
//! (initial stiffness, one solve per step) over the bridge, the bearings and the dampers as
//! substructures, the dampers iterated on the acceleration by Newton (Eq. 2.22-2.24; see
//! [`ITERATION`] for why not Broyden's Eq. 3.3-3.5). The text: "not only the peak values but also the time histories of the bridge
//! deck and columns are well captured", and "minor discrepancies exist in the
//! force-displacement loops". Checks: the hybrid peaks of (a) and (b) within 10 % of the
//! complete model's, their histories within 20 % (RMS of the difference over the RMS of
//! the complete model's history), and the peak forces and deformations of the bearing and
//! dampers of (c) and (d) within 10 %.

use super::common::abs_max;
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::models::bridge2::{
    input, model_json, run as run_complete, run_hybrid, Case, History, BEARING, COUNT, DIRECTIONS,
};
use seisfe::solvers::substructure::AccelIteration;
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig3.5",
        title: "Bridge with bearings and fluid dampers under Newhall: hybrid (alpha-OS) vs complete model, substitute bridge",
        status: Status::Substitute,
        quick_in_tests: true,
        run,
    }]
}

/// The direction of panels (a) to (c): transverse (Newhall fault-normal, NWH360).
const TRANSVERSE: usize = 1;
/// The west end: bearing No. 1 and dampers No. 3 and 4.
const WEST: usize = 0;
/// Hilber's alpha of the hybrid scheme (the value UI-SIMCOR uses by default: no
/// numerical damping would leave the higher modes of the stiff deck undamped).
const ALPHA: f64 = -0.05;
/// The dampers' iteration on the acceleration: Newton (Eq. 2.22-2.24). Broyden's method
/// (Eq. 3.3-3.5), the text's choice for the bridge, stalls here at the first steps (at
/// `t = 0.02 s`, residual 4.5e-3 of its scale after 100 iterations): the abutment dampers
/// start at zero velocity, where the `|v|^0.35` law has an unbounded slope that the rank-one
/// updates from `M^` do not capture.
const ITERATION: AccelIteration = AccelIteration::Newton {
    tol: 1e-8,
    max_iter: 100,
};
/// Peak tolerance (relative).
const PEAK_TOL: f64 = 0.10;
/// History tolerance: RMS of the difference over the RMS of the complete model's history.
const HISTORY_TOL: f64 = 0.20;

/// `rms(a - b) / rms(b)`.
fn relative_rms(a: &[f64], b: &[f64]) -> f64 {
    let diff: f64 = a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum();
    let norm: f64 = b.iter().map(|y| y * y).sum();
    (diff / norm).sqrt()
}

/// Every `every`-th `(t, value)` pair.
fn thin(t: &[f64], v: &[f64], every: usize) -> Vec<(f64, f64)> {
    t.iter()
        .zip(v)
        .step_by(every)
        .map(|(&t, &v)| (t, v))
        .collect()
}

/// The series the figure compares, one model's.
struct Series {
    accel: Vec<f64>,
    drift: Vec<f64>,
    bearing: (Vec<f64>, Vec<f64>),
    dampers: [(Vec<f64>, Vec<f64>); 2],
}

impl Series {
    fn of(h: &History) -> Self {
        let per = COUNT[WEST] as f64;
        let loop_of = |dir: usize, force: &[[[f64; 2]; 3]]| -> (Vec<f64>, Vec<f64>) {
            (
                h.bearing.iter().map(|u| u[WEST][dir]).collect(),
                force.iter().map(|f| f[WEST][dir] / per).collect(),
            )
        };
        Self {
            accel: h.deck_accel.iter().map(|a| a[TRANSVERSE]).collect(),
            drift: h.column_drift.iter().map(|d| d[TRANSVERSE]).collect(),
            bearing: loop_of(TRANSVERSE, &h.bearing_force),
            dampers: [loop_of(0, &h.damper_force), loop_of(1, &h.damper_force)],
        }
    }
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let (duration, substeps) = if opts.quick {
        (Some(12.0), 1)
    } else {
        (None, 2)
    };
    let inp = input(0, duration)?;
    let case = Case::initial_passive(BEARING.0);
    let complete = run_complete(&case, &inp, substeps)?;
    let hybrid = run_hybrid(&case, &inp, substeps, ALPHA, ITERATION)?;
    let (c, h) = (Series::of(&complete), Series::of(&hybrid));
    let t = &complete.t;
    let every = (t.len() / 4000).max(1);

    let mut checks = Vec::new();
    let mut values = Vec::new();
    for (name, unit, hv, cv) in [
        (
            "(a) deck total acceleration at the bridge center",
            "m/s^2",
            &h.accel,
            &c.accel,
        ),
        ("(b) column drift", "m", &h.drift, &c.drift),
    ] {
        checks.push(Check::rel(
            format!("{name}: hybrid peak within 10 % of the complete model's"),
            abs_max(hv.iter().copied()),
            abs_max(cv.iter().copied()),
            PEAK_TOL,
            unit,
        ));
        let e = relative_rms(hv, cv);
        checks.push(Check::at_most(
            format!("{name}: history difference (relative RMS) at most 20 %"),
            e,
            HISTORY_TOL,
            "",
        ));
        values.push(json!({"panel": name, "peak_hybrid": abs_max(hv.iter().copied()), "peak_complete": abs_max(cv.iter().copied()), "relative_rms": e}));
    }
    let loops = [
        ("(c) bearing No. 1, transverse", &h.bearing, &c.bearing),
        (
            "(d) damper No. 3, longitudinal",
            &h.dampers[0],
            &c.dampers[0],
        ),
        ("(d) damper No. 4, transverse", &h.dampers[1], &c.dampers[1]),
    ];
    for (name, hl, cl) in &loops {
        checks.push(Check::rel(
            format!("{name}: hybrid peak force within 10 % of the complete model's"),
            abs_max(hl.1.iter().copied()),
            abs_max(cl.1.iter().copied()),
            PEAK_TOL,
            "kN",
        ));
        checks.push(Check::rel(
            format!("{name}: hybrid peak deformation within 10 % of the complete model's"),
            abs_max(hl.0.iter().copied()),
            abs_max(cl.0.iter().copied()),
            PEAK_TOL,
            "m",
        ));
        values.push(json!({"panel": name, "peak_force_hybrid_kN": abs_max(hl.1.iter().copied()), "peak_force_complete_kN": abs_max(cl.1.iter().copied()),
            "peak_displacement_hybrid_m": abs_max(hl.0.iter().copied()), "peak_displacement_complete_m": abs_max(cl.0.iter().copied())}));
    }

    let mut fig = Plot::figure(
        "Fig. 3.5: hybrid model vs complete model, bridge with bearings and dampers under Newhall",
    )
    .columns(2);
    for (title, y, hv, cv) in [
        (
            "(a) deck total acceleration, bridge center",
            "acceleration (m/s^2)",
            &h.accel,
            &c.accel,
        ),
        ("(b) column drift", "drift (m)", &h.drift, &c.drift),
    ] {
        fig = fig.panel(
            Plot::new(title, "time (s)", y)
                .line("complete model", thin(t, cv, every))
                .line("hybrid model", thin(t, hv, every)),
        );
    }
    for (title, hl, cl) in loops {
        let pts = |l: &(Vec<f64>, Vec<f64>)| thin(&l.0, &l.1, every);
        fig = fig.panel(
            Plot::new(title, "deformation (m)", "force (kN)")
                .line("complete model", pts(cl))
                .line("hybrid model", pts(hl)),
        );
    }
    Ok(Outcome {
        inputs: json!({
            "model": model_json(),
            "case": "initial passive design: elastic-perfectly-plastic bearings (5 MN/m, 0.06 m) and fluid dampers (Cd 1.09 MN (s/m)^0.35, alpha 0.35)",
            "record": "Newhall (RSN1044 NWH360 transverse, NWH090 longitudinal)",
            "complete_model": "Newmark average acceleration, Krylov-Newton, NormDispIncr 1e-8",
            "hybrid_model": format!("alpha-OS coordinator (Eq. 2.2-2.8), alpha = {ALPHA}, initial stiffness; substructures: bridge (deck, column, SSI), bearings, dampers; dampers iterated by Newton (Eq. 2.22-2.24, tol 1e-8; Broyden, Eq. 3.3-3.5, stalls at t = 0.02 s)"),
            "panels_direction": DIRECTIONS[TRANSVERSE],
            "dampers_shown": "west end, longitudinal (No. 3) and transverse (No. 4), force per damper",
            "duration_s": duration,
            "substeps": substeps,
            "quick": opts.quick,
        }),
        checks,
        plot: Some(fig),
        tables: json!({ "comparison": values }),
    })
}
