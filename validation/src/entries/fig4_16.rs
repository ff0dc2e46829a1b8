//! Fig. 4.16: the spring model (SM) of a 25.6 m tall block (tan α = 0.36) under a Type-A
//! pulse of 1.0 g against the analytical (Housner) block. The SM's damper (Eq. 4.31) was
//! fitted for tan α ≤ 0.3; for this stockier block it under-dissipates, so the SM's
//! amplitude is overestimated and its phase drifts (Section 4.3.2(1)). The dissertation does
//! not state the pulse period: `T_p = 1 s`, that of Fig. 4.15, is assumed (hence `substitute`).

use super::common::{sm_vs_housner, SmVsHousner};
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::motions::G;
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig4.16",
        title: "SM of a 25.6 m block (tan alpha = 0.36), Type-A pulse 1.0 g, vs Housner (larger error than tan alpha = 0.25)",
        status: Status::Substitute,
        quick_in_tests: true,
        run,
    }]
}

/// Pulse period (s): not given in the dissertation, assumed.
const TP: f64 = 1.0;

/// `(max |θ_SM − θ_H| / peak_H, peak_SM / peak_H − 1)` over the common samples.
fn errors(r: &SmVsHousner) -> (f64, f64) {
    let peak = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let (ph, ps) = (peak(&r.housner.theta), peak(&r.fe.theta));
    // both sampled from t = 0, the analytical output every `output_dt`, the FE every step
    let step = |t: &[f64]| t[1] - t[0];
    let every = ((step(&r.housner.t) / step(&r.fe.t)).round() as usize).max(1);
    let diff = r
        .housner
        .theta
        .iter()
        .zip(r.fe.theta.iter().step_by(every))
        .map(|(a, b)| (a - b).abs())
        .fold(0.0f64, f64::max);
    (diff / ph, ps / ph - 1.0)
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let t_end = if opts.quick { 8.0 } else { 15.0 };
    let dt = 1e-3;
    // 2b x 2h = 9.216 m x 25.6 m (tan α = 0.36), 1 m thick, 2.5 t/m³
    let (h, tan_a) = (12.8, 0.36);
    let b = h * tan_a;
    let mass = 2.5 * 4.0 * b * h;
    let stocky = sm_vs_housner(b, h, mass, G, TP, dt, t_end)?;
    // the Fig. 4.15 case (8 m, tan α = 0.25, 0.45 g, T_p = 1 s) over the same duration
    let slender = sm_vs_housner(1.0, 4.0, 40.0, 0.45 * G, 1.0, dt, t_end)?;
    if stocky.housner.overturned.is_some() || stocky.fe.peak() > stocky.block.slenderness() {
        return Err(ValidationError::Other(
            "fig4.16: the block overturns under the assumed pulse".into(),
        ));
    }
    let (hist36, peak36) = errors(&stocky);
    let (hist25, peak25) = errors(&slender);
    let alpha = stocky.block.slenderness();
    let checks = vec![
        Check::at_most(
            "tan a = 0.36: SM peak overestimates Housner's (peak_H / peak_SM <= 1)",
            1.0 / (1.0 + peak36),
            1.0,
            "-",
        ),
        Check::at_most(
            "history error ratio: tan a = 0.25 error / tan a = 0.36 error (< 1: the stocky block is worse)",
            hist25 / hist36,
            1.0,
            "-",
        ),
        Check::at_most(
            "peak error ratio: |tan a = 0.25 peak error| / |tan a = 0.36 peak error|",
            peak25.abs() / peak36.abs(),
            1.0,
            "-",
        ),
    ];
    let a = |s: &SmVsHousner| s.block.slenderness();
    let pts = |t: &[f64], v: &[f64], k: usize, scale: f64| -> Vec<(f64, f64)> {
        t.iter()
            .zip(v)
            .step_by(k)
            .map(|(&t, &x)| (t, x / scale))
            .collect()
    };
    let p = stocky.block.p();
    let plot = Plot::new(
        "Fig. 4.16: 25.6 m block (tan alpha = 0.36), Type-A 1.0 g, Tp = 1 s (assumed)",
        "time (s)",
        "theta / alpha  and  omega / (alpha p)",
    )
    .line(
        "SM theta/alpha",
        pts(&stocky.fe.t, &stocky.fe.theta, 10, alpha),
    )
    .line(
        "Housner theta/alpha",
        pts(&stocky.housner.t, &stocky.housner.theta, 1, alpha),
    )
    .line(
        "SM omega/(alpha p)",
        pts(&stocky.fe.t, &stocky.fe.omega, 10, alpha * p),
    )
    .line(
        "Housner omega/(alpha p)",
        pts(&stocky.housner.t, &stocky.housner.omega, 1, alpha * p),
    );
    Ok(Outcome {
        inputs: json!({
            "block": "2b x 2h = 9.216 m x 25.6 m, tan alpha = 0.36, 1 m thick, 2.5 t/m^3",
            "pulse": "Type-A one-sine, ap = 1.0 g, Tp = 1 s (assumed, that of fig4.15: not stated in the dissertation)",
            "model": "SpringModel as fig4.15: 10 corotational elastic beams, ElasticBilin(My/1e-5, 0, 1e-5) + Viscous(c of Eq. 4.31, 1), dI = 4/3 m R^2 sin^2 alpha",
            "c_kNms": stocky.sm.c, "My_kNm": stocky.sm.yield_moment(),
            "integrator": "Newmark(1/2, 1/4), dt = 1e-3 s",
            "duration_s": t_end,
            "comparison": "the fig4.15 case (8 m, tan alpha = 0.25, 0.45 g, Tp = 1 s) over the same duration",
        }),
        checks,
        plot: Some(plot),
        tables: json!({
            "tan_alpha_0.36": {"peak_over_alpha_sm": stocky.fe.peak() / a(&stocky),
                "peak_over_alpha_housner": stocky.housner.peak_over_alpha(),
                "peak_error": peak36, "max_history_error_over_peak": hist36,
                "housner_impacts": stocky.housner.impacts.len()},
            "tan_alpha_0.25": {"peak_over_alpha_sm": slender.fe.peak() / a(&slender),
                "peak_over_alpha_housner": slender.housner.peak_over_alpha(),
                "peak_error": peak25, "max_history_error_over_peak": hist25},
        }),
    })
}
