//! Fig. 4.15: the spring model (SM) of an 8 m tall block (tan α = 0.25) under a Type-A pulse
//! of 0.45 g, Tp = 1 s, against OpenSees's SM (`reference/rock_sm`) and the analytical
//! (Housner) rigid block.

use super::common::{sm_vs_housner, SmVsHousner};
use crate::reference;
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::motions::G;
use serde_json::json;

const CSV: &str = "reference/rock_sm/out/opensees_sm.csv";

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig4.15",
        title: "SM of an 8 m block (tan alpha = 0.25), Type-A pulse 0.45 g, Tp = 1 s, vs OpenSees and Housner",
        status: Status::Exact,
        quick_in_tests: true,
        run,
    }]
}

fn run(_opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let (header, rows) = reference::csv(CSV)?;
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| ValidationError::Reference {
                file: CSV.into(),
                message: format!("no column {name}"),
            })
    };
    let (it, ith) = (col("time")?, col("theta_base")?);
    let os_t: Vec<f64> = rows.iter().map(|r| r[it]).collect();
    let os_theta: Vec<f64> = rows.iter().map(|r| r[ith]).collect();
    let (ap, tp, dt) = (0.45 * G, 1.0, 1e-3);
    let t_end = *os_t.last().unwrap_or(&10.0);
    let SmVsHousner {
        block,
        sm,
        fe: h,
        housner,
    } = sm_vs_housner(1.0, 4.0, 40.0, ap, tp, dt, t_end)?;

    let alpha = block.slenderness();
    let peak = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let os_peak = peak(&os_theta);
    let diff = h
        .theta
        .iter()
        .zip(&os_theta)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let housner_peak = peak(&housner.theta);
    let checks = vec![
        Check::at_most(
            "max |theta - theta_OpenSees| over 10 s / OpenSees peak",
            diff / os_peak,
            0.01,
            "-",
        ),
        Check::rel(
            "SM peak vs OpenSees SM peak",
            h.peak() / alpha,
            os_peak / alpha,
            1e-3,
            "alpha",
        ),
        Check::rel(
            "SM peak vs analytical (Housner) peak",
            h.peak() / alpha,
            housner_peak / alpha,
            0.06,
            "alpha",
        ),
    ];
    let every = |t: &[f64], v: &[f64]| -> Vec<(f64, f64)> {
        t.iter()
            .zip(v)
            .step_by(10)
            .map(|(&t, &x)| (t, x / alpha))
            .collect()
    };
    let plot = Plot::new(
        "Fig. 4.15: rocking of an 8 m block (tan alpha = 0.25), Type-A 0.45 g, Tp = 1 s",
        "time (s)",
        "theta / alpha",
    )
    .line("seisfe SM", every(&h.t, &h.theta))
    .line("OpenSees SM", every(&os_t, &os_theta))
    .line("analytical (Housner)", every(&housner.t, &housner.theta));
    Ok(Outcome {
        inputs: json!({
            "block": "2b x 2h = 2 m x 8 m, tan alpha = 0.25, m = 40 t (2.5 t/m^3, 1 m thick)",
            "pulse": "Type-A one-sine, ap = 0.45 g, Tp = 1 s (timeSeries Trig)",
            "model": "reference/rock_sm/model.py: 10 corotational elastic beams, ElasticBilin(My/1e-5, 0, 1e-5) + Viscous(c, 1), c of Eq. 4.31, dI = 4/3 m R^2 sin^2 alpha",
            "My_kNm": sm.yield_moment(), "c_kNms": sm.c, "dI_t_m2": sm.rotational_mass(),
            "integrator": "Newmark(1/2, 1/4), dt = 1e-3 s, NormDispIncr 1e-10",
        }),
        checks,
        plot: Some(plot),
        tables: json!({
            "peak_over_alpha": {"seisfe_sm": h.peak() / alpha, "opensees_sm": os_peak / alpha,
                "housner": housner_peak / alpha},
            "max_abs_diff_vs_opensees_rad": diff,
            "housner_impacts": housner.impacts.len(),
            "iterations_mean": h.iterations.iter().sum::<usize>() as f64 / (h.iterations.len() - 1).max(1) as f64,
        }),
    })
}
