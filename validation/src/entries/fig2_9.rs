//! Figure 2.9: the controlled eight-story building of Table 2.2 under El Centro Array #5
//! computed two ways, as the dissertation compares MATLAB with UI-SIMCOR: the reduced linear
//! shear model integrated by exact discretisation ([`seisfe_control::simulate`], the
//! "MATLAB" model) and the nonlinear FE model with the controller inside its alpha-OS
//! integration ([`seisfe_control::ControlledAlphaOs`], the "UI-SIMCOR" model).
//!
//! Under SMC the FE building stays below its 2 cm yield drift, so both models describe the
//! same linear structure and must agree to the integration error. Under LQR (Table 2.3
//! column (4)) the lower stories yield in the FE model while the reduced model stays
//! linear: the comparison measures the effect of the inelasticity, reported with a loose
//! bound only.

use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::models::shear8_control::{
    peaks, record, run_fe, run_linear, Active, History, Stories, DY,
};
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig2.9",
        title: "LQR and SMC: reduced linear shear model vs nonlinear FE model with the controller in the alpha-OS",
        status: Status::Exact,
        quick_in_tests: true,
        run,
    }]
}

/// Substeps of the reduced linear model per FE step.
const LINEAR_SUBSTEPS: usize = 16;

/// Rows `n-1, 2n-1, ...` of a history (times `n dt_fine, 2 n dt_fine, ...`).
fn every_nth(h: &History, n: usize) -> History {
    let pick = |rows: &[Vec<f64>]| rows.iter().skip(n - 1).step_by(n).cloned().collect();
    History {
        t: h.t.iter().skip(n - 1).step_by(n).copied().collect(),
        drift: pick(&h.drift),
        vel: pick(&h.vel),
        acc: pick(&h.acc),
        story_force: pick(&h.story_force),
        control: pick(&h.control),
        damper_force: pick(&h.damper_force),
    }
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let motion = record()?;
    let dt = motion.dt();
    let t_end = if opts.quick { 15.0 } else { motion.duration() };
    let steps = (t_end / dt).round() as usize;
    let mut checks = Vec::new();
    let mut tables = serde_json::Map::new();
    let mut plot = Plot::new(
        "Figure 2.9: first-story drift, reduced linear model vs FE model",
        "time (s)",
        "story 1 drift (cm)",
    );
    for active in [Active::Lqr, Active::Smc] {
        let label = active.label();
        let fe = run_fe(&motion, dt, steps, &Stories::nominal(), Some(active), None)?;
        // the reduced model holds the control force over its step (zero-order hold, a
        // digital controller); at the record dt the hold lags the high-gain SMC by up to
        // 15 % in peak drift, so it runs at dt / 16 and is compared at the FE samples
        let fine = run_linear(
            &motion,
            dt / LINEAR_SUBSTEPS as f64,
            steps * LINEAR_SUBSTEPS,
            active,
        )?;
        let lin = every_nth(&fine, LINEAR_SUBSTEPS);
        let (pf, pl) = (peaks(&fe.drift), peaks(&lin.drift));
        let (uf, ul) = (peaks(&fe.control), peaks(&lin.control));
        // largest history difference of the story drifts relative to the peak drift
        let peak = pl.iter().fold(0.0f64, |m, x| m.max(*x));
        let diff = fe
            .drift
            .iter()
            .zip(&lin.drift)
            .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
            .fold(0.0f64, f64::max)
            / peak;
        let max_peak_rel = pf
            .iter()
            .zip(&pl)
            .map(|(a, b)| (a - b).abs() / b)
            .fold(0.0f64, f64::max);
        let yielded = pf.iter().filter(|d| **d > DY).count();
        match active {
            Active::Smc => {
                checks.push(Check::at_most(
                    "SMC: FE peak drift below yield (model stays linear)",
                    pf.iter().fold(0.0f64, |m, x| m.max(*x)),
                    DY,
                    "m",
                ));
                checks.push(Check::at_most(
                    "SMC: max drift-history difference / peak drift",
                    diff,
                    0.02,
                    "-",
                ));
                checks.push(Check::at_most(
                    "SMC: max per-story peak-drift difference",
                    max_peak_rel,
                    0.015,
                    "-",
                ));
            }
            Active::Lqr => {
                checks.push(Check::at_most(
                    "LQR: max per-story peak-drift difference (FE yields, reduced model linear)",
                    max_peak_rel,
                    0.2,
                    "-",
                ));
            }
        }
        tables.insert(
            label.to_lowercase(),
            json!({"fe_peak_drift_cm": pf.iter().map(|d| d * 100.0).collect::<Vec<_>>(),
                   "linear_peak_drift_cm": pl.iter().map(|d| d * 100.0).collect::<Vec<_>>(),
                   "fe_peak_control_kN": uf, "linear_peak_control_kN": ul,
                   "max_history_difference_over_peak": diff,
                   "max_peak_drift_rel_difference": max_peak_rel,
                   "fe_stories_yielded": yielded}),
        );
        let line = |h: &History| {
            h.t.iter()
                .zip(&h.drift)
                .step_by(4)
                .map(|(t, d)| (*t, d[0] * 100.0))
                .collect()
        };
        plot = plot
            .line(&format!("{label}, reduced linear model"), line(&lin))
            .line(&format!("{label}, FE model (alpha-OS)"), line(&fe));
    }
    Ok(Outcome {
        inputs: json!({
            "record": seisfe::models::shear8_control::RECORD,
            "dt": dt,
            "duration_s": t_end,
            "linear_model": "Eq. 2.28-2.29, elastic story stiffnesses, exact discretisation (ZOH control, FOH ground) at dt / 16",
            "fe_model": "Steel01 stories (2 cm yield, b = 0.1), alpha-OS alpha = 0; LQR folded (Eq. 2.34), SMC device form at the predictor",
            "lqr_weights": format!("Q = I, R = {:e} I", seisfe::models::shear8_control::LQR_R_SCALE),
        }),
        checks,
        plot: Some(plot),
        tables: serde_json::Value::Object(tables),
    })
}
