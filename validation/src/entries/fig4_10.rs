//! Fig. 4.10: free vibration of the Chen (2017) pier on a shallow foundation (Section
//! 4.2.3: `H = 3.32 m`, `2b = 1.6 m`, deck 95 t, footing 17.6 t, `ξ = 0.5 %`) by the
//! analytical column-foundation model (Section 4.2.2, full-contact impacts), (a) rigid
//! (the braced structure, 20.5 Hz) and (b) deformable (1.47 Hz), released from rest with the
//! footing lifted on one side to `θ0 = 0.15 α` (the text: initial rotations within 10-20 %
//! of `α`). The experimental records are not available: the figure shows the model.
//!
//! Checks: (a) against the rigid pier in closed form (energy between impacts, angular
//! momentum about the new corner at impacts, [`RigidPier`]): the first three impact times
//! within 2 % and the peaks after them within 3 %; (b) the text's finding that flexibility
//! matters more in free vibration than in forced vibration: the deformable pier's rocking
//! departs from the rigid closed form by more than 10 % of `θ0` within the first three
//! impacts, while (a) stays within 3 %; and in full contact after rocking has died out the
//! deformable column sways at its fixed-base frequency, 1.47 Hz (within 2 %).

use super::common::{chen_pier, free_rocking, impacts_of, RigidPier};
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::rocking::flexible::FlexibleResponse;
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig4.10",
        title: "Chen 2017 pier in free vibration from 0.15 alpha: analytical model, rigid and deformable, vs the rigid pier in closed form",
        status: Status::Substitute,
        quick_in_tests: true,
        run,
    }]
}

/// Initial rotation over `α`.
const THETA0_OVER_ALPHA: f64 = 0.15;
/// Frequency of the braced (rigid) structure (Hz, Section 4.2.3).
const RIGID_HZ: f64 = 20.5;
/// Fixed-base frequency of the deformable structure (Hz, Section 4.2.3).
const DEFORMABLE_HZ: f64 = 1.47;

fn theta_line(r: &FlexibleResponse, alpha: f64) -> Vec<(f64, f64)> {
    r.t.iter()
        .zip(&r.y)
        .step_by(5)
        .map(|(&t, y)| (t, y[0] / alpha))
        .collect()
}

/// Duration (s): the analytical model is cheap, the quick form runs it whole.
const T_END: f64 = 6.0;

fn run(_: &RunOptions) -> Result<Outcome, ValidationError> {
    let t_end = T_END;
    let rigid_pier = chen_pier(RIGID_HZ);
    let flex_pier = chen_pier(DEFORMABLE_HZ);
    let closed = RigidPier::of(&rigid_pier);
    let alpha = (rigid_pier.b / rigid_pier.height).atan();
    let theta0 = THETA0_OVER_ALPHA * alpha;
    let exact = closed.impacts(theta0, 3);
    let a = free_rocking(&rigid_pier, theta0, t_end)?;
    let b = free_rocking(&flex_pier, theta0, t_end)?;
    let th = |r: &FlexibleResponse| r.y.iter().map(|y| y[0]).collect::<Vec<_>>();
    let imp_a = impacts_of(&a.t, &th(&a), 0.01);
    let imp_b = impacts_of(&b.t, &th(&b), 0.01);
    let mut checks = Vec::new();
    let mut worst_b = 0.0f64;
    for (k, &(te, pe)) in exact.iter().enumerate() {
        let (ta, pa) = imp_a.get(k).copied().unwrap_or((f64::NAN, f64::NAN));
        checks.push(Check::rel(
            format!("(a) rigid: impact {} time vs closed form", k + 1),
            ta,
            te,
            0.02,
            "s",
        ));
        checks.push(Check::rel(
            format!("(a) rigid: peak after impact {} vs closed form", k + 1),
            pa / alpha,
            pe / alpha,
            0.03,
            "alpha",
        ));
        if let Some(&(_, pb)) = imp_b.get(k) {
            worst_b = worst_b.max((pb - pe).abs() / theta0);
        } else {
            worst_b = worst_b.max(pe / theta0);
        }
    }
    checks.push(Check::at_most(
        "(b) deformable: flexibility matters in free vibration (text): 0.10 theta0 <= max |peak - rigid closed-form peak| over the first 3 impacts",
        0.10,
        worst_b,
        "theta0",
    ));
    // (b) the column's sway in full contact after rocking has died out
    let rest = b.impacts.last().map_or(0.0, |i| i.t);
    let sway: Vec<(f64, f64)> =
        b.t.iter()
            .zip(&b.y)
            .filter(|(&t, y)| t > rest + 0.05 && y[0] == 0.0)
            .map(|(&t, y)| (t, y[2]))
            .collect();
    let crossings: Vec<f64> = sway
        .windows(2)
        .filter(|w| w[0].1 < 0.0 && w[1].1 >= 0.0)
        .map(|w| w[0].0 + (w[1].0 - w[0].0) * w[0].1 / (w[0].1 - w[1].1))
        .collect();
    let sway_hz = if crossings.len() >= 3 {
        (crossings.len() - 1) as f64 / (crossings[crossings.len() - 1] - crossings[0])
    } else {
        f64::NAN
    };
    checks.push(Check::rel(
        "(b) deformable: sway frequency in full contact after rocking vs the fixed-base 1.47 Hz",
        sway_hz,
        flex_pier.freq,
        0.02,
        "Hz",
    ));
    let closed_pts: Vec<(f64, f64)> = exact
        .iter()
        .enumerate()
        .map(|(k, &(t, p))| {
            (
                t + closed.fall_time(p),
                if k % 2 == 0 { -p } else { p } / alpha,
            )
        })
        .collect();
    let plot = Plot::figure("Fig. 4.10: Chen 2017 pier in free vibration from 0.15 alpha (analytical model, full contact)")
        .panel(
            Plot::new("(a) rigid structure (20.5 Hz)", "time (s)", "theta / alpha")
                .line("analytical model", theta_line(&a, alpha))
                .markers("rigid pier in closed form: peaks", closed_pts),
        )
        .panel(
            Plot::new("(b) deformable structure (1.47 Hz)", "time (s)", "theta / alpha")
                .line("analytical model", theta_line(&b, alpha)),
        );
    let row = |imp: &[(f64, f64)]| -> Vec<serde_json::Value> {
        imp.iter()
            .take(6)
            .map(|(t, p)| json!({"t_s": t, "peak_over_alpha": p / alpha}))
            .collect()
    };
    Ok(Outcome {
        inputs: json!({
            "pier": "RockingPier::chen2017 (H = 3.32 m, 2b = 1.6 m, deck 95 t, footing 17.6 t as a point mass on the base, xi = 0.5 %)",
            "rigid_hz": RIGID_HZ,
            "deformable_hz": flex_pier.freq,
            "theta0_over_alpha": THETA0_OVER_ALPHA,
            "alpha_rad": alpha,
            "impacts": "full contact (Eq. 4.22)",
            "closed_form": "rigid pier of point masses: energy between impacts, angular momentum about the new corner at impacts",
            "restitution_closed_form": closed.restitution(),
            "duration_s": t_end,
            "experiment": "the Chen (2017) records are not available",
        }),
        checks,
        plot: Some(plot),
        tables: json!({
            "closed_form_rigid": row(&exact),
            "rigid": row(&imp_a),
            "deformable": row(&imp_b),
            "deformable_rest_after_s": rest,
            "deformable_sway_hz": sway_hz,
        }),
    })
}
