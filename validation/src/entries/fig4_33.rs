//! Fig. 4.33: the shape of the impact force of the zero-length impact rocking element,
//! `F_i(θ) = E_ini (1 − r²) / (2 b n √π) exp(−θ²/n²)` (Eq. 4.32) with the width `n` of
//! Eq. 4.33, for varying `r`, `E_ini`, `n` (at fixed width) and `C_p` (width from Eq. 4.33),
//! evaluated with the element's own force law ([`ImpactPhase`],
//! [`ImpactRockingParams::phase_at`]).
//!
//! Checks, against closed forms: the moment `2 b F_i` integrated over `θ` (trapezoidal rule,
//! `±8 n`) dissipates `E_ini (1 − r²)`; the share dissipated inside the activation window
//! `±θ_i` is `erf(2.576/√2) = 0.990005`; the peak force is `m_t g / 2 + C_p |θ̇_i|` (Eq. 4.33); and
//! the trends of Section 4.3.3 (smaller `r` or larger `E_ini`: more dissipation; larger
//! `C_p`: narrower).

use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::elements::{ImpactPhase, ImpactRockingParams};
use seisfe::motions::G;
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig4.33",
        title:
            "Impact force shape of Eq. 4.32-4.33 for varying r, E_ini, n, Cp (element force law)",
        status: Status::Exact,
        quick_in_tests: true,
        run,
    }]
}

/// `erf(2.576 / √2)` (Python `math.erf`): the two-sided 99 % interval of the Gaussian
/// (2.576 is the normal quantile of the one-sided 99.5 % level).
const WINDOW_SHARE: f64 = 0.990_004_935_368_53;

/// `(∫ 2 b F_i dθ over ±8 n, the same over ±θ_i)` by the trapezoidal rule.
fn dissipated(p: &ImpactPhase) -> (f64, f64) {
    let integrate = |half: f64| {
        let m = 20_000;
        let h = 2.0 * half / m as f64;
        let f = |k: usize| 2.0 * p.b * p.force(-half + k as f64 * h);
        h * ((1..m).map(f).sum::<f64>() + 0.5 * (f(0) + f(m)))
    };
    (integrate(8.0 * p.n), integrate(p.theta_i))
}

fn run(_opts: &RunOptions) -> Result<Outcome, ValidationError> {
    // the column of Section 4.3.3 (fig4.36); an impact starting at θ = 1e-4 rad,
    // θ̇ = −0.3 rad/s (N-kg-m)
    let base = super::fig4_36::section_4_3_3_column();
    let (theta0, omega0) = (1e-4, -0.3);
    let none = || ValidationError::Other("fig4.33: no impact at the chosen state".into());
    let p0 = base.phase_at(theta0, omega0).ok_or_else(none)?;
    let (e0, n0, b) = (p0.e_ini, p0.n, base.b);
    let mut curves: Vec<(String, ImpactPhase, f64)> = Vec::new();
    for r in [0.5, 0.75, 0.9] {
        curves.push((format!("r = {r}"), ImpactPhase::new(e0, r, n0, b, -1.0), r));
    }
    for f in [0.5, 1.0, 2.0] {
        curves.push((
            format!("E_ini = {f} E_0"),
            ImpactPhase::new(f * e0, 0.75, n0, b, -1.0),
            0.75,
        ));
    }
    for f in [0.5, 1.0, 2.0] {
        curves.push((
            format!("n = {f} n_0"),
            ImpactPhase::new(e0, 0.75, f * n0, b, -1.0),
            0.75,
        ));
    }
    let mut cp_phases = Vec::new();
    for cp in [0.0, 1300.0, 5000.0] {
        let p = ImpactRockingParams { cp, ..base }
            .phase_at(theta0, omega0)
            .ok_or_else(none)?;
        cp_phases.push((cp, p));
        curves.push((format!("Cp = {cp} (n of Eq. 4.33)"), p, 0.75));
    }

    let mut checks = Vec::new();
    let mut rows = Vec::new();
    let mut plot = Plot::new(
        "Fig. 4.33: impact force F_i(theta) (Eq. 4.32)",
        "theta (mrad)",
        "F_i (N)",
    );
    let mut worst_total = 0.0f64;
    let mut worst_window = 0.0f64;
    for (label, p, r) in &curves {
        let (total, window) = dissipated(p);
        let loss = p.e_ini * (1.0 - r * r);
        worst_total = worst_total.max((total / loss - 1.0).abs());
        worst_window = worst_window.max((window / total - WINDOW_SHARE).abs());
        rows.push(
            json!({"curve": label, "e_ini_J": p.e_ini, "n_rad": p.n, "theta_i_rad": p.theta_i,
            "peak_force_N": p.force(0.0), "dissipated_J": total, "expected_J": loss}),
        );
        let half = 3.0 * p.n.max(n0);
        plot = plot.line(
            label,
            (0..=200)
                .map(|k| {
                    let th = -half + k as f64 * half / 100.0;
                    (1e3 * th, p.force(th))
                })
                .collect(),
        );
    }
    checks.push(Check::at_most(
        "max over curves |int 2b F_i dtheta / (E_ini (1 - r^2)) - 1|",
        worst_total,
        1e-9,
        "-",
    ));
    checks.push(Check::at_most(
        "max over curves |share dissipated within +-theta_i - erf(2.576/sqrt 2)|",
        worst_window,
        1e-9,
        "-",
    ));
    let m_t = base.m_r + base.m_b;
    for (cp, p) in &cp_phases {
        checks.push(Check::rel(
            format!("Cp = {cp}: peak force vs m_t g / 2 + Cp |thetadot_i| (Eq. 4.33)"),
            p.force(0.0),
            0.5 * m_t * G + cp * omega0.abs(),
            1e-12,
            "N",
        ));
    }
    let diss = |k: usize| dissipated(&curves[k].1).0;
    checks.push(Check::at_most(
        "r = 0.9 dissipation / r = 0.5 dissipation (< 1: smaller r dissipates more)",
        diss(2) / diss(0),
        1.0,
        "-",
    ));
    checks.push(Check::at_most(
        "E_ini = 0.5 E_0 dissipation / E_ini = 2 E_0 dissipation (< 1)",
        diss(3) / diss(5),
        1.0,
        "-",
    ));
    checks.push(Check::at_most(
        "n(Cp = 5000) / n(Cp = 0) (< 1: larger Cp, sharper force)",
        cp_phases[2].1.n / cp_phases[0].1.n,
        1.0,
        "-",
    ));
    Ok(Outcome {
        inputs: json!({
            "element": "ZeroLengthImpactRocking force law (elements::ImpactPhase, ImpactRockingParams::phase_at)",
            "params": "b = 1.7 m, h = 6.8 m, m_r = 10 kg, m_b = 0, r = 0.75, Cp = 1300 (Section 4.3.3)",
            "state_at_activation": {"theta_rad": theta0, "thetadot_rad_s": omega0, "E_0_J": e0, "n_0_rad": n0},
            "sweeps": "r in {0.5, 0.75, 0.9}; E_ini in {0.5, 1, 2} E_0; n in {0.5, 1, 2} n_0 (Eq. 4.32 at fixed width); Cp in {0, 1300, 5000} (n of Eq. 4.33)",
        }),
        checks,
        plot: Some(plot),
        tables: json!({"curves": rows}),
    })
}
