//! Figs. 4.30, 4.31: the Chen (2017) pier of Section 4.2.3 (`H = 3.32 m`, `2b = 1.6 m`,
//! deck 95 t, footing 17.6 t, `f = 1.47 Hz`, `ξ = 0.5 %`) under Takatori 090 (x 0.5, see [`SCALE`]) by the
//! analytical column-foundation model (Section 4.2.2, full-contact impacts; and, to bracket
//! the impact law, the vertical-energy-lost rule of Truniger et al. 2015) and by the SM,
//! the DRB and the augmented DRB (`ρ = 2.5 t/m³`, `V_s = 1000 m/s`, the dissertation's value
//! for the flexible structure; `ν = 0.3` assumed): rocking rotation (Fig. 4.30) and column
//! drift `u = u_top − H sin θ` (Fig. 4.31), peaks tabulated.
//!
//! The analytical and FE models describe the same structure (deck at `H`, footing as a point
//! mass on the base, `I_o = m (H² + b²) + m_b b²`): the DRB uplifts within 0.01 s of the
//! analytical model and its first excursion peaks within 10 %. They part at the impacts:
//! Eq. 4.22 takes the deck's horizontal velocity from `H θ'` down to
//! `(m (H² − b²) − m_b b²) / (m H) θ'` (kinetic energy ratio 0.81 from rest), an impulsive
//! column shear that a flexible column cannot carry; the DRB's finite contact forces leave the
//! deck its velocity (Eq. 4.25, ratio 0.94), and its axial vibration and the Rayleigh damping
//! of the contact take the vertical part. With Eq. 4.25 at every impact the analytical peak
//! is 0.72 α against Eq. 4.22's 0.53 α: the impact law alone moves the peak by 0.18 α. The
//! FE peaks at dt = 1e-4 (SM 0.66 α; DRB 0.80 α and augmented DRB 0.82 α, above even the
//! Eq. 4.25 peak) are not within the dissertation's 0.05 α of Eq. 4.22's. In free rocking
//! after a Type-A pulse (0.7 g, 0.5 s) the DRB converges in dt and follows Eq. 4.25, not
//! Eq. 4.22 (excursion peaks 0.28, 0.23, 0.22, 0.20 α against 0.30, 0.27, 0.23, 0.19 and
//! 0.25, 0.16, 0.11, 0.06; test `drb_free_rocking_follows_the_vertical_energy_lost_impact_law`).
//! Under this record the DRB's rotation peak (Newmark average acceleration, near 0.8 α,
//! where rocking is most sensitive) does not converge in dt: over the first 8 s 0.58, 0.73,
//! 0.68, 0.82 α at dt = 5e-4, 2.5e-4, 1.25e-4, 6.25e-5 (Eq. 4.25: 0.72 α); whole record
//! 0.64 α at 2e-4, 0.80 α at 1e-4. Its peak drift converges from above to the analytical
//! 63.5 mm: 132, 95, 76, 64 mm over the first 8 s at those four dt; 102 and 71 mm over the
//! record at 2e-4 and 1e-4. The full run tabulates that dt study. With a stiff column
//! (f = 20.5 Hz, the rigid Chen structure) the same free rocking shows the DRB dissipating
//! less per impact than either law (peaks 0.33, 0.29, 0.26, 0.24 α at dt = 1.25e-4 against
//! Eq. 4.25's 0.31, 0.27, 0.23, 0.20 and Eq. 4.22's 0.27, 0.20, 0.15, 0.11 α; kinetic energy
//! ratios per impact 0.936 and 0.811, Housner's for these point masses 0.759), the DRB's
//! known want of impact dissipation under Newmark average acceleration.

use super::common::abs_max;
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::kernel::PathSeries;
use seisfe::motions::{data::data_path, read_record};
use seisfe::rocking::fe::{FeHistory, HalfSpace, PierModel, RockingPier, TransientOptions};
use seisfe::rocking::flexible::{
    rock_flexible, rock_flexible_by, FlexibleResponse, ImpactLaw, ImpactMechanism,
};
use seisfe::rocking::RockingOptions;
use serde_json::json;

/// Scale of the record. The text names the unscaled record of Fig. 4.18, but unscaled
/// Takatori 090 overturns the pier in every model (analytical at 6.24 s; by 8 s the SM reaches
/// 1.23 α and the DRB 3.6 α at dt = 5e-4), which Fig. 4.30 does not show; x 0.5 keeps the
/// analytical peak (0.53 α at 7.8 s) near the figure's "around 7 sec".
const SCALE: f64 = 0.5;

/// The entries of this module.
pub(super) fn entries() -> Vec<Entry> {
    ["fig4.30", "fig4.31"].map(entry).into()
}

/// The entry of `fig4.30` (rotation) or `fig4.31` (drift).
fn entry(id: &'static str) -> Entry {
    let drift = id == "fig4.31";
    Entry {
        id,
        title: if drift {
            "Chen 2017 pier, Takatori 090: column drift u, analytical vs SM, DRB, augmented DRB"
        } else {
            "Chen 2017 pier, Takatori 090: rocking rotation, analytical vs SM, DRB, augmented DRB"
        },
        status: Status::Substitute,
        // 8 s of three FE models at dt = 5e-4 (about 8 s) and checks the FE models fail
        quick_in_tests: false,
        run: if drift { run_drift } else { run_rotation },
    }
}

fn run_rotation(o: &RunOptions) -> Result<Outcome, ValidationError> {
    run(o, false)
}

fn run_drift(o: &RunOptions) -> Result<Outcome, ValidationError> {
    run(o, true)
}

/// First uplift (first `|θ| > eps`), the peak of that first excursion and the time it
/// returns through θ = 0 (the first impact).
fn first_excursion(t: &[f64], theta: &[f64], eps: f64) -> Option<(f64, f64, f64)> {
    let i0 = theta.iter().position(|x| x.abs() > eps)?;
    let s = theta[i0].signum();
    let n = theta[i0..].iter().take_while(|&&x| x * s > 0.0).count();
    let pk = abs_max(theta[i0..i0 + n].iter().copied());
    Some((t[i0], pk, t[(i0 + n).min(t.len() - 1)]))
}

/// `model` of the pier for `t_end` at `dt`: (peak θ, peak drift `u`, history).
fn run_fe(
    pier: &RockingPier,
    model: PierModel,
    gm: &seisfe::motions::GroundMotion,
    dt: f64,
    t_end: f64,
) -> Result<(f64, f64, FeHistory), ValidationError> {
    let mut m = pier.build(model)?;
    let h: FeHistory = m.run(
        Box::new(PathSeries::new(gm.dt(), gm.accelerations().to_vec(), 1.0)?),
        &TransientOptions::new(dt, t_end),
    )?;
    let u = abs_max(
        h.u_top
            .iter()
            .zip(&h.theta)
            .map(|(ut, th)| ut - pier.height * th.sin()),
    );
    Ok((h.peak(), u, h))
}

fn analytical_line(an: &FlexibleResponse, drift: bool, scale: f64) -> Vec<(f64, f64)> {
    an.t.iter()
        .zip(&an.y)
        .step_by(10)
        .map(|(&t, y)| (t, scale * if drift { y[2] } else { y[0] }))
        .collect()
}

fn run(opts: &RunOptions, drift: bool) -> Result<Outcome, ValidationError> {
    let gm = read_record(data_path("ground_motions/RSN1120_KOBE_TAK090.AT2")?)?
        .to_si()
        .scaled(SCALE)?;
    // the text's dt = 1e-4 (Section 4.3.2(4)); the quick form takes the first 8 s at 5e-4
    let (t_end, dt) = if opts.quick {
        (8.0, 5e-4)
    } else {
        ((gm.npts() - 1) as f64 * gm.dt(), 1e-4)
    };
    let pier = RockingPier::chen2017();
    let alpha = (pier.b / pier.height).atan();
    let col = pier.analytical()?;
    let mut ro = RockingOptions::new(t_end).with_record_breakpoints(&gm);
    ro.output_dt = 1e-3;
    let an = rock_flexible(&col, ImpactMechanism::FullContact, &gm, &ro)?;
    let vel = rock_flexible_by(&col, ImpactLaw::VerticalEnergyLost, &gm, &ro)?;
    let an_theta = abs_max(an.y.iter().map(|y| y[0]));
    let an_u = abs_max(an.y.iter().map(|y| y[2]));
    let an_theta_of: Vec<f64> = an.y.iter().map(|y| y[0]).collect();
    let an_first = first_excursion(&an.t, &an_theta_of, 1e-4 * alpha)
        .ok_or_else(|| ValidationError::Other("the analytical pier never uplifts".into()))?;

    let soil = HalfSpace::new(2.5, 1000.0, 0.3)?;
    let models = [
        ("SM", PierModel::Sm),
        ("DRB", PierModel::Drb),
        ("augmented DRB", PierModel::AugmentedDrb(soil)),
    ];
    let (scale, y_label) = if drift {
        (1e3, "column drift u (mm)")
    } else {
        (1.0 / alpha, "theta / alpha")
    };
    let mut plot = Plot::new(
        if drift {
            "Fig. 4.31: Chen 2017 pier, Takatori 090, column drift"
        } else {
            "Fig. 4.30: Chen 2017 pier, Takatori 090, rocking rotation"
        },
        "time (s)",
        y_label,
    )
    .line(
        "analytical, full contact (Eq. 4.22)",
        analytical_line(&an, drift, scale),
    )
    .line(
        "analytical, vertical energy lost (Eq. 4.25)",
        analytical_line(&vel, drift, scale),
    );
    let mut checks = Vec::new();
    let mut rows = Vec::new();
    for (name, model) in models {
        let (p_theta, p_u, h) = run_fe(&pier, model, &gm, dt, t_end)?;
        let u: Vec<f64> = h
            .u_top
            .iter()
            .zip(&h.theta)
            .map(|(ut, th)| ut - pier.height * th.sin())
            .collect();
        let every = ((0.01 / dt).round() as usize).max(1);
        let y = if drift { &u } else { &h.theta };
        plot = plot.line(
            name,
            h.t.iter()
                .zip(y)
                .step_by(every)
                .map(|(&t, &v)| (t, scale * v))
                .collect(),
        );
        let first = first_excursion(&h.t, &h.theta, 1e-4 * alpha);
        if drift {
            // Section 4.3.2(4): "the peak value of drift is well captured" (20 % taken)
            checks.push(Check::rel(
                format!("{name}: peak drift vs analytical (dissertation: well captured)"),
                1e3 * p_u,
                1e3 * an_u,
                0.2,
                "mm",
            ));
        } else {
            // Section 4.3.2(4): the FE peaks within 0.05 alpha of the analytical one
            checks.push(Check::abs(
                format!("{name}: peak theta/alpha vs analytical (dissertation: within 0.05)"),
                p_theta / alpha,
                an_theta / alpha,
                0.05,
                "alpha",
            ));
        }
        if let (PierModel::Drb, Some((t_up, pk, t_imp))) = (model, first) {
            // like with like before any impact: the same structure, the same uplift (Eq. 4.19)
            checks.push(Check::abs(
                "DRB: first uplift time vs analytical (Eq. 4.19)",
                t_up,
                an_first.0,
                0.02,
                "s",
            ));
            checks.push(Check::rel(
                "DRB: peak of the first excursion vs analytical",
                pk / alpha,
                an_first.1 / alpha,
                0.15,
                "alpha",
            ));
            checks.push(Check::abs(
                "DRB: first impact time vs analytical",
                t_imp,
                an_first.2,
                0.01,
                "s",
            ));
        }
        rows.push(json!({"model": name, "peak_theta_over_alpha": p_theta / alpha,
            "peak_theta_rad": p_theta, "peak_drift_mm": 1e3 * p_u,
            "first_uplift_s": first.map(|f| f.0), "first_excursion_peak_over_alpha": first.map(|f| f.1 / alpha),
            "first_impact_s": first.map(|f| f.2),
            "iterations_mean": h.iterations.iter().sum::<usize>() as f64 / (h.iterations.len() - 1).max(1) as f64}));
    }
    for (name, r) in [
        ("analytical, full contact (Eq. 4.22)", &an),
        ("analytical, vertical energy lost (Eq. 4.25)", &vel),
    ] {
        let ratios: Vec<f64> = r
            .impacts
            .iter()
            .take(8)
            .map(|i| i.outcome.energy_after / i.outcome.energy_before)
            .collect();
        rows.push(
            json!({"model": name, "peak_theta_over_alpha": r.peak_over_alpha(),
            "peak_drift_mm": 1e3 * abs_max(r.y.iter().map(|y| y[2])), "impacts": r.impacts.len(),
            "energy_ratio_first_impacts": ratios, "overturned": r.overturned}),
        );
    }
    let mut tables = json!({"peaks": rows});
    if !opts.quick {
        // how sensitive the analytical peak is to the (unstated) record scale: a check of the
        // FE models "within 0.05 alpha" has to be read against this spread
        let mut sensitivity = Vec::new();
        for record_scale in [0.45, 0.5, 0.55] {
            let gm_s = gm.scaled(record_scale / SCALE)?;
            for (law_name, law) in [
                (
                    "Eq. 4.22",
                    ImpactLaw::Mechanism(ImpactMechanism::FullContact),
                ),
                ("Eq. 4.25", ImpactLaw::VerticalEnergyLost),
            ] {
                let r = rock_flexible_by(&col, law, &gm_s, &ro)?;
                sensitivity.push(json!({"record_scale": record_scale, "impact_law": law_name,
                    "peak_theta_over_alpha": r.peak_over_alpha(),
                    "peak_drift_mm": 1e3 * abs_max(r.y.iter().map(|y| y[2]))}));
            }
        }
        tables["analytical_record_scale_sensitivity"] = json!(sensitivity);
    }
    if drift && !opts.quick {
        // the DRB's dt convergence over the first 8 s (Newmark average acceleration)
        let study = [5e-4, 2.5e-4, 1.25e-4, 6.25e-5]
            .iter()
            .map(|&dt| {
                let (th, u, _) = run_fe(&pier, PierModel::Drb, &gm, dt, 8.0)?;
                Ok(json!({"dt_s": dt, "peak_theta_over_alpha": th / alpha, "peak_drift_mm": 1e3 * u}))
            })
            .collect::<Result<Vec<_>, ValidationError>>()?;
        tables["drb_dt_study_first_8_s"] = json!(study);
    }
    Ok(Outcome {
        inputs: json!({
            "pier": "Chen 2017 (Section 4.2.3): H = 3.32 m, 2b = 1.6 m, deck 95 t, footing 17.6 t (point mass on the base), f = 1.47 Hz, xi = 0.5 %",
            "fe": "20 corotational elastic beams, circular section r_c = 0.2 m (assumed), E_b = K H^3/(3 I), deck mass on the top node; stiffness-proportional Rayleigh (committed) xi at 2 pi f",
            "sm": "ElasticBilin rigid-plastic My = (m + m_b) g b, Viscous c of Eq. 4.31, dI = m b^2 (top), m_b b^2 (base)",
            "drb": "101 ENT fibers, E_f = 30e9 kN/m^3 over a 1.6 x 1.6 m footing",
            "augmented_drb": "DRB on a massless slab with Gazetas (1983) springs and dashpots of a 1.6 x 1.6 m surface footing, rho = 2.5 t/m^3, Vs = 1000 m/s, nu = 0.3 (assumed)",
            "input": "RSN1120_KOBE_TAK090.AT2 x 0.5 (unscaled, the pier overturns in every model; the dissertation does not state a scale)", "duration_s": t_end, "dt_s": dt,
            "integrator": "Newmark(1/2, 1/4)",
            "analytical": "rock_flexible, full-contact impacts (Eq. 4.22, the dissertation's); rock_flexible_by VerticalEnergyLost (Eq. 4.25 at every impact, Truniger et al. 2015) to bracket the impact law",
        }),
        checks,
        plot: Some(plot),
        tables,
    })
}
