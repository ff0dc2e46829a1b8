//! Fig. 4.36: the rocking column-foundation with the zero-length impact rocking element
//! (FE model, Section 4.3.3) against the same impact model solved as an ODE.

use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::elements::ImpactRockingParams;
use seisfe::kernel::TrigSeries;
use seisfe::motions::pulses::TypeA;
use seisfe::motions::G;
use seisfe::rocking::fe::{ImpactRockingColumn, ImpactRockingOde, TransientOptions};
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig4.36",
        title: "Zero-length impact rocking element: FE column-foundation vs its ODE, Type-A pulse 0.4514 g, T = 1 s",
        status: Status::Exact,
        quick_in_tests: true,
        run,
    }]
}

/// The column of Section 4.3.3: b = 1.7 m, h = 6.8 m, m_r = 10 kg, m_b = 0,
/// r_er = r_el = 0.75, Cp = 1300 kg m/(rad s), thetadot_min = 0.01; N-kg-m units.
pub(super) fn section_4_3_3_column() -> ImpactRockingParams {
    ImpactRockingParams {
        m_b: 0.0,
        m_r: 10.0,
        b: 1.7,
        h: 6.8,
        r_er: 0.75,
        r_el: 0.75,
        cp: 1300.0,
        thetadot_min: 0.01,
        g: G,
    }
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let params = section_4_3_3_column();
    let column = ImpactRockingColumn::new(params);
    let (ap, tp) = (0.4514 * G, 1.0);
    let t_end = if opts.quick { 5.0 } else { 10.0 };
    let dts: &[f64] = if opts.quick { &[1e-3] } else { &[1e-3, 1e-4] };
    let ode =
        ImpactRockingOde::from_column(&column).solve(&TypeA::new(ap, tp)?, t_end, 1e-3, &[tp])?;
    let alpha = (params.b / params.h).atan();
    let peak = ode.theta.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let mut checks = Vec::new();
    let mut tables = serde_json::Map::new();
    let mut plot = Plot::new(
        "Fig. 4.36: column-foundation with ZeroLengthImpactRocking, Type-A 0.4514 g, T = 1 s",
        "time (s)",
        "theta / alpha",
    )
    .line(
        "ODE",
        ode.t
            .iter()
            .zip(&ode.theta)
            .step_by(10)
            .map(|(&t, &x)| (t, x / alpha))
            .collect(),
    );
    for &dt in dts {
        let mut model = column.build()?;
        let h = model.run(
            Box::new(TrigSeries::new(0.0, tp, tp, ap)?),
            &TransientOptions::new(dt, t_end),
        )?;
        let stride = (1e-3 / dt).round() as usize;
        let fe: Vec<f64> = h.theta.iter().step_by(stride).copied().collect();
        let diff = fe
            .iter()
            .zip(&ode.theta)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let activations = h
            .interface_force
            .windows(2)
            .filter(|w| w[0][0] == 0.0 && w[1][0] != 0.0)
            .count();
        checks.push(Check::at_most(
            format!("dt {dt}: max |theta_FE - theta_ODE| / ODE peak"),
            diff / peak,
            0.02,
            "-",
        ));
        checks.push(Check::abs(
            format!("dt {dt}: impacts activated, FE vs ODE"),
            activations as f64,
            ode.activations.len() as f64,
            0.0,
            "-",
        ));
        let fe_peak = h.peak();
        tables.insert(
            format!("fe_dt_{dt}"),
            json!({"peak_over_alpha": fe_peak / alpha, "max_abs_diff_rad": diff,
                   "activations": activations}),
        );
        plot = plot.line(
            &format!("FE, dt = {dt}"),
            h.t.iter()
                .zip(&h.theta)
                .step_by(10 * stride)
                .map(|(&t, &x)| (t, x / alpha))
                .collect(),
        );
    }
    tables.insert(
        "ode".into(),
        json!({"peak_over_alpha": peak / alpha, "activation_times_s": ode.activations}),
    );
    Ok(Outcome {
        inputs: json!({
            "column_foundation": "b = 1.7 m, h = 6.8 m, m_r = 10 kg, m_b = 0 (N, kg, m)",
            "impact": "r_er = r_el = 0.75, Cp = 1300 kg m/(rad s), thetadot_min = 0.01 rad/s",
            "pulse": "Type-A one-sine, ap = 0.4514 g, T = 1 s",
            "fe_model": "1 quasi-rigid corotational beam, top mass m_r, ElasticBilin rigid-plastic spring My = m g b (theta_y 1e-5) in parallel with ZeroLengthImpactRocking, dI = m b^2; Newmark(1/2, 1/4)",
            "ode": "the same single-DOF equation (rigid column) with the impact law, activation/release located as events, Dormand-Prince rtol 1e-9",
            "note": "the dissertation's MATLAB ODE results are not available: the reference is our own ODE of the same model",
        }),
        checks,
        plot: Some(plot),
        tables: serde_json::Value::Object(tables),
    })
}
