//! Eq. 4.10 (and the free-rocking period behind Fig. 4.12's block): free rocking of a rigid
//! block released from a tilt.
//!
//! * The kinetic-energy ratio per impact, measured from the simulated run as
//!   `(θ'_{n+1} / θ'_n)²` of the velocities just before consecutive impacts (so it also
//!   tests energy conservation between impacts), against Housner's `r = (1 - 1.5 sin² α)²`
//!   (Eq. 4.10), and Housner's velocity ratio against the angular-momentum balance about the
//!   new pivot (Eq. 4.5-4.7) evaluated here from the block's geometry with vectors.
//! * The amplitude-dependent period of free rocking with elastic impacts, measured between
//!   impacts of the simulated run, against the exact quadrature of Eq. 4.3 and Housner's
//!   closed form `T = 4/p arccosh(1 / (1 - θ0/α))` of the linearised equation.
//!
//! Fig. 4.12 itself is the moment-rotation law of the block and of the SM spring, not a
//! result; it has no entry of its own.

use super::common::Quiet;
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::rocking::rigid::physics::housner_energy_ratio;
use seisfe::rocking::rigid::{
    free_rocking_period, housner_period, rock, BlockState, RigidBlock, RockingResponse,
};
use seisfe::rocking::RockingOptions;
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "eq4.10",
        title: "Free rocking of a rigid block: Housner's energy ratio per impact and the free-rocking period",
        status: Status::Exact,
        quick_in_tests: true,
        run,
    }]
}

/// Block size R (m) of every run; the dimensionless results do not depend on it.
const SIZE: f64 = 2.0;

/// Free rocking of `blk` from rest at tilt `theta0` for `t_end` s.
fn free(blk: &RigidBlock, theta0: f64, t_end: f64) -> Result<RockingResponse, ValidationError> {
    let mut opts = RockingOptions::new(t_end);
    opts.output_dt = 0.01;
    opts.rest_velocity = 1e-9;
    Ok(rock(blk, &Quiet, &BlockState::tilted(theta0, 0.0), &opts)?)
}

/// `θ'2 / θ'1` from conservation of angular momentum about the impacting corner O' of a
/// uniform rectangle 2b x 2h (unit mass) that rotated about the other corner O just before:
/// `H_O' = I_G ω1 + (r_G - r_O') x m v_G` with `v_G = ω1 x (r_G - r_O)`, and after the
/// impact `H_O' = (I_G + m |r_G - r_O'|²) ω2`.
fn momentum_ratio(b: f64, h: f64) -> f64 {
    let i_g = (b * b + h * h) / 3.0;
    let (o, o2, g) = ([-b, 0.0], [b, 0.0], [0.0, h]);
    let w1 = 1.0;
    // v = ω e_z x (g - o)
    let v = [-w1 * (g[1] - o[1]), w1 * (g[0] - o[0])];
    let r = [g[0] - o2[0], g[1] - o2[1]];
    let h_before = i_g * w1 + (r[0] * v[1] - r[1] * v[0]);
    h_before / (i_g + r[0] * r[0] + r[1] * r[1])
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let alphas: &[f64] = if opts.quick {
        &[0.1, 0.25]
    } else {
        &[0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.4]
    };
    let ratios: Vec<f64> = if opts.quick {
        vec![0.1, 0.5, 0.9]
    } else {
        (1..=19).map(|k| k as f64 * 0.05).collect()
    };
    let mut checks = Vec::new();
    let mut tables = serde_json::Map::new();
    let mut plot = Plot::new(
        "Free-rocking period of a rigid block (elastic impacts)",
        "theta0 / alpha",
        "p T",
    );
    for &alpha in alphas {
        let blk = RigidBlock::from_size_slenderness(SIZE, alpha)?;
        let (b, h) = (blk.b(), blk.h());
        let r_theory = (1.0 - 1.5 * alpha.sin().powi(2)).powi(2);

        // Eq. 4.5-4.7 from the geometry
        checks.push(Check::abs(
            format!("alpha = {alpha}: velocity ratio vs angular momentum about O'"),
            blk.restitution(),
            momentum_ratio(b, h),
            1e-12,
            "-",
        ));
        checks.push(Check::abs(
            format!("alpha = {alpha}: housner_energy_ratio vs (1 - 1.5 sin^2 a)^2"),
            housner_energy_ratio(alpha),
            r_theory,
            1e-14,
            "-",
        ));

        // energy ratio per impact from the simulated run, worst over the impacts
        let run = free(&blk, 0.8 * alpha, 30.0)?;
        let w: Vec<f64> = run.impacts.iter().map(|i| i.omega_before).collect();
        let n_used = w.len().min(12);
        let worst =
            w[..n_used]
                .windows(2)
                .map(|p| (p[1] / p[0]).powi(2))
                .fold(r_theory, |acc, r| {
                    if (r - r_theory).abs() > (acc - r_theory).abs() {
                        r
                    } else {
                        acc
                    }
                });
        checks.push(Check::abs(
            format!(
                "alpha = {alpha}: energy ratio per impact, worst of {} impacts",
                n_used.saturating_sub(1)
            ),
            worst,
            r_theory,
            1e-9,
            "-",
        ));

        // periods with elastic impacts
        let elastic = blk.with_restitution(1.0)?;
        let p = elastic.p();
        let mut sim_pts = Vec::new();
        let mut exact_pts = Vec::new();
        let mut housner_pts = Vec::new();
        let (mut worst_exact, mut worst_housner) = (0.0f64, 0.0f64);
        for &q in &ratios {
            let theta0 = q * alpha;
            let exact = free_rocking_period(p, alpha, theta0)?;
            let housner = housner_period(p, alpha, theta0)?;
            let run = free(&elastic, theta0, 2.2 * exact)?;
            if run.impacts.len() < 3 {
                return Err(ValidationError::Other(format!(
                    "alpha = {alpha}, theta0/alpha = {q}: only {} impacts in 2.2 periods",
                    run.impacts.len()
                )));
            }
            let t_sim = run.impacts[2].t - run.impacts[0].t;
            worst_exact = worst_exact.max((t_sim / exact - 1.0).abs());
            worst_housner = worst_housner.max((t_sim / housner - 1.0).abs());
            sim_pts.push((q, p * t_sim));
            exact_pts.push((q, p * exact));
            housner_pts.push((q, p * housner));
        }
        checks.push(Check::at_most(
            format!("alpha = {alpha}: period, simulation vs exact quadrature (max rel. error)"),
            worst_exact,
            1e-8,
            "-",
        ));
        // Housner linearises sin(a - theta) ~ a - theta: his period is exact as alpha -> 0,
        // with a relative error of order alpha^2; the measured coefficient over
        // 0.05 <= alpha <= 0.4 is about 0.08, so alpha^2 / 10 bounds it.
        checks.push(Check::at_most(
            format!(
                "alpha = {alpha}: period, simulation vs Housner's closed form (max rel. error)"
            ),
            worst_housner,
            alpha * alpha / 10.0,
            "-",
        ));
        tables.insert(
            format!("alpha_{alpha}"),
            json!({"theta0_over_alpha": ratios, "pT_simulated": sim_pts.iter().map(|p| p.1).collect::<Vec<_>>(),
                   "pT_exact": exact_pts.iter().map(|p| p.1).collect::<Vec<_>>(),
                   "pT_housner": housner_pts.iter().map(|p| p.1).collect::<Vec<_>>(),
                   "energy_ratio_theory": r_theory, "energy_ratio_worst": worst,
                   "period_rel_err_exact": worst_exact, "period_rel_err_housner": worst_housner}),
        );
        plot = plot
            .markers(&format!("simulated, alpha = {alpha}"), sim_pts)
            .line(&format!("exact, alpha = {alpha}"), exact_pts);
        if alpha == alphas[alphas.len() - 1] {
            plot = plot.line(&format!("Housner, alpha = {alpha}"), housner_pts);
        }
    }
    Ok(Outcome {
        inputs: json!({
            "block": "rigid rectangle, size R = 2 m (results are dimensionless in p t), g = 9.81",
            "alphas": alphas,
            "energy_runs": "released from 0.8 alpha, Housner impacts, 30 s",
            "period_runs": "released from theta0, elastic impacts (restitution 1), period = time from 1st to 3rd impact",
            "solver": "event-driven Dormand-Prince, rtol 1e-10, atol 1e-12",
        }),
        checks,
        plot: Some(plot),
        tables: serde_json::Value::Object(tables),
    })
}
