//! Figs. 4.30, 4.31: the Chen (2017) pier of Section 4.2.3 (`H = 3.32 m`, `2b = 1.6 m`,
//! deck 95 t, footing 17.6 t, `f = 1.47 Hz`, `ξ = 0.5 %`) under Takatori 090 (x 0.5, see [`SCALE`]) by the
//! analytical column-foundation model (Section 4.2.2, full-contact impacts) and by the SM,
//! the DRB and the augmented DRB (`ρ = 2.5 t/m³`, `V_s = 1000 m/s`, the dissertation's value
//! for the flexible structure; `ν = 0.3` assumed): rocking rotation (Fig. 4.30) and column
//! drift `u = u_top − H sin θ` (Fig. 4.31), peaks tabulated.

use super::eq4_10::err;
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::kernel::PathSeries;
use seisfe::motions::{data::data_path, read_record};
use seisfe::rocking::fe::{FeHistory, HalfSpace, PierModel, RockingPier, TransientOptions};
use seisfe::rocking::flexible::{rock_flexible, FlexibleColumn, ImpactMechanism};
use seisfe::rocking::RockingOptions;
use serde_json::json;

/// Scale of the record: unscaled Takatori 090 overturns the analytical pier (peak 1.0 α at
/// 8 s), which Fig. 4.30 does not show; the scale is not stated.
const SCALE: f64 = 0.5;

/// The entry of `fig4.30` (rotation) or `fig4.31` (drift).
pub(super) fn entry(id: &'static str) -> Entry {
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

fn peak(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0f64, |m, x| m.max(x.abs()))
}

fn run(opts: &RunOptions, drift: bool) -> Result<Outcome, ValidationError> {
    let gm = read_record(data_path("ground_motions/RSN1120_KOBE_TAK090.AT2")?)?
        .to_si()
        .scaled(SCALE)?;
    let (t_end, dt) = if opts.quick {
        (8.0, 5e-4)
    } else {
        ((gm.npts() - 1) as f64 * gm.dt(), 2e-4)
    };
    let pier = RockingPier::chen2017();
    let alpha = (pier.b / pier.height).atan();
    // analytical: the footing as a point mass on the base (I_bc = m_b b²)
    let col = FlexibleColumn::new(
        pier.m,
        pier.m_b,
        pier.m_b * pier.b * pier.b,
        pier.height,
        pier.b,
        pier.wn(),
        pier.xi,
    )
    .map_err(err)?;
    let mut ro = RockingOptions::new(t_end).with_record_breakpoints(&gm);
    ro.output_dt = 1e-3;
    let an = rock_flexible(&col, ImpactMechanism::FullContact, &gm, &ro).map_err(err)?;
    let an_theta = peak(an.y.iter().map(|y| y[0]));
    let an_u = peak(an.y.iter().map(|y| y[2]));

    let soil = HalfSpace::new(2.5, 1000.0, 0.3).map_err(err)?;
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
        "analytical (Section 4.2.2)",
        an.t.iter()
            .zip(&an.y)
            .step_by(10)
            .map(|(&t, y)| (t, scale * if drift { y[2] } else { y[0] }))
            .collect(),
    );
    let mut checks = Vec::new();
    let mut rows = Vec::new();
    for (name, model) in models {
        let mut m = pier.build(model).map_err(err)?;
        let h: FeHistory = m
            .run(
                Box::new(PathSeries::new(gm.dt(), gm.accelerations().to_vec(), 1.0)?),
                &TransientOptions::new(dt, t_end),
            )
            .map_err(err)?;
        let u: Vec<f64> = h
            .u_top
            .iter()
            .zip(&h.theta)
            .map(|(ut, th)| ut - pier.height * th.sin())
            .collect();
        let (p_theta, p_u) = (h.peak(), peak(u.iter().copied()));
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
        rows.push(json!({"model": name, "peak_theta_over_alpha": p_theta / alpha,
            "peak_theta_rad": p_theta, "peak_drift_mm": 1e3 * p_u,
            "iterations_mean": h.iterations.iter().sum::<usize>() as f64 / (h.iterations.len() - 1).max(1) as f64}));
    }
    rows.push(
        json!({"model": "analytical", "peak_theta_over_alpha": an_theta / alpha,
        "peak_theta_rad": an_theta, "peak_drift_mm": 1e3 * an_u, "impacts": an.impacts.len(),
        "overturned": an.overturned.is_some()}),
    );
    Ok(Outcome {
        inputs: json!({
            "pier": "Chen 2017 (Section 4.2.3): H = 3.32 m, 2b = 1.6 m, deck 95 t, footing 17.6 t (point mass on the base), f = 1.47 Hz, xi = 0.5 %",
            "fe": "20 corotational elastic beams, circular section r_c = 0.2 m (assumed), E_b = K H^3/(3 I), deck mass on the top node; stiffness-proportional Rayleigh (committed) xi at 2 pi f",
            "sm": "ElasticBilin rigid-plastic My = (m + m_b) g b, Viscous c of Eq. 4.31, dI = m b^2 (top), m_b b^2 (base)",
            "drb": "101 ENT fibers, E_f = 30e9 kN/m^3 over a 1.6 x 1.6 m footing",
            "augmented_drb": "DRB on a massless slab with Gazetas (1983) springs and dashpots of a 1.6 x 1.6 m surface footing, rho = 2.5 t/m^3, Vs = 1000 m/s, nu = 0.3 (assumed)",
            "input": "RSN1120_KOBE_TAK090.AT2 x 0.5 (unscaled, the analytical pier overturns; the dissertation does not state a scale)", "duration_s": t_end, "dt_s": dt,
            "integrator": "Newmark(1/2, 1/4)",
            "analytical": "rock_flexible, full-contact impacts",
        }),
        checks,
        plot: Some(plot),
        tables: json!({"peaks": rows}),
    })
}
