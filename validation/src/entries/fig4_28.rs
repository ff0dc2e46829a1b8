//! Fig. 4.28: the rigid Chen (2017) pier (the braced structure, 20.5 Hz; `H = 3.32 m`,
//! `2b = 1.6 m`, deck 95 t, footing 17.6 t, `ξ = 0.5 %`) in free vibration after its
//! footing is lifted 25 mm on one side (`θ0 = asin(0.025 / 2b)`) and released: footing
//! uplift `2b sin|θ|` of the analytical model (Section 4.2.2, full contact), the SM, the DRB
//! and the augmented DRB (Section 4.3.2(4): `E_f = 30e9 kN/m³`, `dt = 1e-4 s`, soil
//! `ρ = 2.5 t/m³`, `V_s = 7000 m/s` for the rigid structure; `ν = 0.3` assumed). The FE
//! models start from the tilted, undeformed body at rest (`ColumnModel::tilt`).
//!
//! Checks: the analytical model against the rigid pier in closed form (impact times within
//! 2 %, peaks within 3 %); each FE model's periods: the first half-cycle, from the release
//! to the first impact, within 5 % of the analytical model's, the next two within 5 % of the
//! closed form at the model's own amplitude (the period of free rocking grows with the
//! amplitude); its decay, the uplift peak after each of the first three impacts, within the
//! text's 5 mm of the analytical model's; and the text's finding (1) that DRB and augmented
//! DRB follow the analytical model better than the SM after 1.5 s (RMS uplift difference
//! from 1.5 s on).
//!
//! Found: the periods agree, the decay does not. The analytical model loses at each impact
//! what angular momentum about the new corner allows (`r = 0.871`, kinetic energy ratio
//! 0.759: uplift peaks 25, 18.8, 14.2, 10.9 mm), the three FE models about a quarter of that
//! (at `dt = 1e-4`: 25, 23.3, 21.8, 20.4 mm, all three alike; HHT `α = 0.67` instead of
//! Newmark changes the DRBs' peaks by less than 0.3 mm). So the decay checks from the second
//! impact on fail, as fig4.30's do under Takatori for the same pier (its notes: the DRB's
//! finite contact forces leave the deck its velocity); the SM's Eq. 4.31 damper was fitted for
//! `tan α < 0.3` (the text), this pier has 0.48.

use super::common::{chen_pier, free_rocking, impacts_of, RigidPier};
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::kernel::LinearSeries;
use seisfe::rocking::fe::{HalfSpace, PierModel, TransientOptions};
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig4.28",
        title: "Rigid Chen 2017 pier in free vibration from a 25 mm uplift: analytical, SM, DRB, augmented DRB",
        status: Status::Substitute,
        // the decay checks fail (see above); 2 s at dt = 5e-4 for three FE models
        quick_in_tests: false,
        run,
    }]
}

/// Frequency of the braced (rigid) structure (Hz, Section 4.2.3).
const RIGID_HZ: f64 = 20.5;
/// Initial uplift of the footing edge (m).
const UPLIFT0: f64 = 0.025;
/// The text's uplift tolerance (m): "differences within 5 mm seem acceptable".
const UPLIFT_TOL: f64 = 0.005;
/// Half-cycles compared.
const CYCLES: usize = 3;
/// From this time on the text finds DRB and augmented DRB better than the SM (s).
const LATE: f64 = 1.5;

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let (t_end, dt) = if opts.quick { (2.0, 5e-4) } else { (4.0, 1e-4) };
    let pier = chen_pier(RIGID_HZ);
    let closed = RigidPier::of(&pier);
    let alpha = (pier.b / pier.height).atan();
    let theta0 = (UPLIFT0 / (2.0 * pier.b)).asin();
    let uplift_mm = |th: f64| 2e3 * pier.b * th.abs().sin();
    let an = free_rocking(&pier, theta0, t_end)?;
    let an_theta: Vec<f64> = an.y.iter().map(|y| y[0]).collect();
    let an_imp = impacts_of(&an.t, &an_theta, 0.01);
    let exact = closed.impacts(theta0, CYCLES);
    let mut checks = Vec::new();
    for (k, &(te, pe)) in exact.iter().enumerate() {
        let (ta, pa) = an_imp.get(k).copied().unwrap_or((f64::NAN, f64::NAN));
        checks.push(Check::rel(
            format!(
                "analytical: impact {} time vs the rigid pier in closed form",
                k + 1
            ),
            ta,
            te,
            0.02,
            "s",
        ));
        checks.push(Check::rel(
            format!(
                "analytical: uplift peak after impact {} vs closed form",
                k + 1
            ),
            uplift_mm(pa),
            uplift_mm(pe),
            0.03,
            "mm",
        ));
    }
    let soil = HalfSpace::new(2.5, 7000.0, 0.3)?;
    let models = [
        ("SM", PierModel::Sm),
        ("DRB", PierModel::Drb),
        ("augmented DRB", PierModel::AugmentedDrb(soil)),
    ];
    let sample = |t: &[f64], th: &[f64], every: usize| -> Vec<(f64, f64)> {
        t.iter()
            .zip(th)
            .step_by(every)
            .map(|(&t, &x)| (t, uplift_mm(x)))
            .collect()
    };
    let mut plot = Plot::new(
        "Fig. 4.28: rigid Chen pier, free vibration from a 25 mm uplift",
        "time (s)",
        "footing uplift (mm)",
    )
    .line("analytical (full contact)", sample(&an.t, &an_theta, 5));
    // analytical uplift at time t (samples every 1 ms)
    let an_at = |t: f64| {
        let k = ((t / 1e-3).round() as usize).min(an_theta.len() - 1);
        uplift_mm(an_theta[k])
    };
    let half_cycles = |imp: &[(f64, f64)]| -> Vec<f64> {
        (0..CYCLES)
            .map(|k| match (k, imp.get(k)) {
                (0, Some(i)) => i.0,
                (_, Some(i)) => imp.get(k - 1).map_or(f64::NAN, |p| i.0 - p.0),
                _ => f64::NAN,
            })
            .collect()
    };
    let an_half = half_cycles(&an_imp);
    let mut rows = Vec::new();
    let mut late_rms = Vec::new();
    for (name, model) in models {
        let mut m = pier.build(model)?;
        let lift = match model {
            PierModel::Sm => 0.0,
            _ => pier.b * theta0.sin(),
        };
        m.tilt(theta0, lift)?;
        let h = m.run(
            Box::new(LinearSeries(0.0)),
            &TransientOptions::new(dt, t_end),
        )?;
        let imp = impacts_of(&h.t, &h.theta, 0.01);
        let half = half_cycles(&imp);
        // the period of free rocking grows with the amplitude: the first half-cycle (the
        // same release) against the analytical model, the later ones against the closed
        // form at the model's own amplitude (after a different loss at the impact)
        checks.push(Check::rel(
            format!("{name}: duration of half-cycle 1 (release to impact 1) vs analytical"),
            half[0],
            an_half[0],
            0.05,
            "s",
        ));
        for (k, &dur) in half.iter().enumerate().skip(1) {
            let own = imp
                .get(k - 1)
                .map_or(f64::NAN, |i| 2.0 * closed.fall_time(i.1));
            checks.push(Check::rel(
                format!(
                    "{name}: duration of half-cycle {} (impact {k} to {}) vs the closed form at its own amplitude",
                    k + 1,
                    k + 1
                ),
                dur,
                own,
                0.05,
                "s",
            ));
        }
        for k in 0..CYCLES {
            let peak = imp.get(k).map_or(f64::NAN, |i| uplift_mm(i.1));
            let an_peak = an_imp.get(k).map_or(f64::NAN, |i| uplift_mm(i.1));
            checks.push(Check::abs(
                format!(
                    "{name}: decay, uplift peak after impact {} vs analytical (text: within 5 mm)",
                    k + 1
                ),
                peak,
                an_peak,
                1e3 * UPLIFT_TOL,
                "mm",
            ));
        }
        let late: Vec<f64> =
            h.t.iter()
                .zip(&h.theta)
                .filter(|(&t, _)| t >= LATE)
                .map(|(&t, &th)| (uplift_mm(th) - an_at(t)).powi(2))
                .collect();
        let rms = (late.iter().sum::<f64>() / late.len().max(1) as f64).sqrt();
        late_rms.push(rms);
        let every = ((0.005 / dt).round() as usize).max(1);
        plot = plot.line(name, sample(&h.t, &h.theta, every));
        rows.push(json!({
            "model": name,
            "impacts": imp.iter().take(8).map(|(t, p)| json!({"t_s": t, "uplift_peak_mm": uplift_mm(*p)})).collect::<Vec<_>>(),
            "half_cycles_s": half,
            "rms_uplift_difference_after_1_5_s_mm": rms,
            "mean_iterations": h.iterations.iter().sum::<usize>() as f64 / h.iterations.len().max(1) as f64,
        }));
    }
    for (k, name) in [(1, "DRB"), (2, "augmented DRB")] {
        checks.push(Check::at_most(
            format!("text (1): {name} closer to the analytical model than the SM after 1.5 s (RMS uplift difference)"),
            late_rms[k],
            late_rms[0],
            "mm",
        ));
    }
    plot = plot.markers(
        "rigid pier in closed form: peaks",
        exact
            .iter()
            .map(|&(t, p)| (t + closed.fall_time(p), uplift_mm(p)))
            .collect(),
    );
    Ok(Outcome {
        inputs: json!({
            "pier": "RockingPier::chen2017 with f = 20.5 Hz (the braced structure), 20 corotational elastic beams, deck mass on the top node, footing on the base node",
            "initial_uplift_m": UPLIFT0,
            "theta0_rad": theta0,
            "theta0_over_alpha": theta0 / alpha,
            "initial_state": "the undeformed body turned by theta0 (about the base node; DRBs also lifted by b sin theta0 so that one edge stays down), at rest",
            "sm": "rigid-plastic rotational spring My = (m + m_b) g b, damper of Eq. 4.31, dI_o = m b^2",
            "drb": "101 ENT fibers, E_f = 30e9 kN/m^3, over 2b x 2b",
            "augmented_drb": {"rho_t_m3": 2.5, "vs_m_s": 7000.0, "nu": 0.3, "nu_choice": "assumed"},
            "integrator": "Newmark average acceleration, NormDispIncr 1e-10",
            "dt_s": dt,
            "duration_s": t_end,
            "analytical": "column-foundation model, full-contact impacts (Eq. 4.22)",
            "experiment": "the Chen (2017) records are not available",
        }),
        checks,
        plot: Some(plot),
        tables: json!({
            "closed_form_rigid": exact.iter().map(|(t, p)| json!({"t_s": t, "uplift_peak_mm": uplift_mm(*p)})).collect::<Vec<_>>(),
            "analytical": an_imp.iter().take(8).map(|(t, p)| json!({"t_s": t, "uplift_peak_mm": uplift_mm(*p)})).collect::<Vec<_>>(),
            "fe": rows,
        }),
    })
}
