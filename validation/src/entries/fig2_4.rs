//! Fig. 2.4-2.7: hybrid (partitioned) simulation of a 3-story frame with protective devices
//! against the whole model, for (a) base isolation, (b) an MR damper, (c) nonlinear viscous
//! dampers in every story, (d) isolation plus a damper at the first floor (Section 2.4).
//!
//! Partitioned: the frame as an FE substructure (kernel domain), the devices as device
//! substructures, masses and damping in the alpha-OS coordinator (UI-SIMCOR, Eq. 2.2-2.11;
//! rate-independent device forces from the predictor; the nonlinear viscous dampers of (c)
//! and (d) iterated on the acceleration by Newton, Eq. 2.19-2.24, as Section 2.3.3 does;
//! Broyden, Eq. 3.3-3.5, and the plain explicit scheme run beside it). Monolithic: frame and devices in one
//! kernel domain, Newmark average acceleration with Krylov-Newton. Checked: the drift and the
//! absolute acceleration of every level within 2 % of the monolithic peak at every step; and
//! the sharper check, the partitioned run against the kernel's own alpha-OS on the whole
//! model with the same `dt` (identical equations for rate-independent devices; for
//! rate-dependent ones the kernel puts the device damping tangent into the effective matrix,
//! UI-SIMCOR only the predictor force: an O(dt) difference).
//!
//! Substitute: the HIT frame (Xi 2014) is not in the text; see [`seisfe::models::hit3`] for
//! the laboratory-scale bilinear shear frame used, with the Table 2.1 devices. The MR
//! damper is Spencer et al. (1997) at a constant 0 V (the Xi 2014 identification is not in
//! the text); for (b) the dissertation compared with a MATLAB ODE solution, here with the
//! monolithic kernel model as for the other three.

use super::common::RunFn;
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::models::hit3::{self, History, Strategy};
use seisfe::prelude::*;
use seisfe::solvers::substructure::AccelIteration;
use serde_json::json;

/// alpha of the alpha-OS runs (UI-SIMCOR's usual small numerical damping).
const ALPHA: f64 = -0.05;
/// Window of the quick form (s): the strong part of the record.
const QUICK_END: f64 = 5.0;
/// Allowed difference, fraction of the monolithic peak.
const TOL: f64 = 0.02;

fn entry(id: &'static str, title: &'static str, quick_in_tests: bool, run: RunFn) -> Entry {
    Entry {
        id,
        title,
        status: Status::Substitute,
        quick_in_tests,
        run,
    }
}

/// The entries of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![entry_a(), entry_b(), entry_c(), entry_d()]
}

/// `fig2.4`: base isolation.
fn entry_a() -> Entry {
    entry(
        "fig2.4",
        "Hybrid vs whole model: 3-story frame on Bouc-Wen base isolators",
        true,
        |o| run(Strategy::Isolation, o),
    )
}

/// `fig2.5`: MR damper.
fn entry_b() -> Entry {
    entry(
        "fig2.5",
        "Hybrid vs whole model: 3-story frame with an MR damper at the first floor",
        true,
        |o| run(Strategy::MrDamper, o),
    )
}

/// `fig2.6`: nonlinear viscous dampers.
fn entry_c() -> Entry {
    entry(
        "fig2.6",
        "Hybrid vs whole model: 3-story frame with nonlinear viscous dampers",
        true,
        |o| run(Strategy::ViscousDampers, o),
    )
}

/// `fig2.7`: isolation plus damper.
fn entry_d() -> Entry {
    entry(
        "fig2.7",
        "Hybrid vs whole model: 3-story frame, isolation plus nonlinear damper",
        true,
        |o| run(Strategy::IsolationDamper, o),
    )
}

/// Time step per strategy (s). Rate-independent devices are taken at the predictor
/// (UI-SIMCOR): O(dt) from the alpha shift. Quick runs (5 s) measured, max acceleration
/// difference / peak against Newmark: isolation 1.9e-2 at 1e-3, 9.6e-3 at 5e-4; MR 8.7e-2
/// at 1e-3, 9.8e-3 at 1e-4. The viscous dampers (alpha = 0.5) at the predictor velocity
/// (explicit) err by `~ c sqrt(gamma dt |a|)` at every velocity reversal: isolation +
/// damper 9.9e-2 at 1e-3, 3.2e-2 at 2e-4; viscous 1.7e-1 at 1e-3, 3.7e-2 at 2e-4. Newton
/// on the acceleration (Eq. 2.19-2.24) removes it: 2.3e-2 at 1e-3, 9.7e-3 at 2e-4 (isolation
/// + damper); 1.2e-2 at 1e-3, 5.8e-3 at 2e-4 (viscous), Broyden the same to 1e-9.
fn step_of(s: Strategy) -> f64 {
    match s {
        Strategy::Isolation => 5.0e-4,
        Strategy::MrDamper => 1.0e-4,
        Strategy::ViscousDampers | Strategy::IsolationDamper => 2.0e-4,
    }
}

/// Whether the strategy has nonlinear viscous dampers (iterated on the acceleration).
fn has_dampers(s: Strategy) -> bool {
    matches!(s, Strategy::ViscousDampers | Strategy::IsolationDamper)
}

/// Largest |a - b| over all steps of every level, per level, as a fraction of the peak |b|.
fn differences(a: &[Vec<f64>], b: &[Vec<f64>]) -> Vec<(f64, f64)> {
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            let peak = y.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let worst = x
                .iter()
                .zip(y)
                .fold(0.0_f64, |m, (p, q)| m.max((p - q).abs()));
            (worst / peak, peak)
        })
        .collect()
}

fn strategy_name(s: Strategy) -> &'static str {
    match s {
        Strategy::Isolation => "base isolation",
        Strategy::MrDamper => "MR damper at the first floor",
        Strategy::ViscousDampers => "nonlinear viscous dampers",
        Strategy::IsolationDamper => "isolation plus nonlinear damper",
    }
}

fn level_name(l: usize) -> String {
    if l < 3 {
        format!("story {}", l + 1)
    } else {
        "isolator".into()
    }
}

fn run(s: Strategy, opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let record = hit3::record()?;
    let t_end = if opts.quick {
        QUICK_END
    } else {
        record.duration()
    };
    let dt = step_of(s);
    let mono = hit3::monolithic(
        s,
        &record,
        Box::new(Newmark::average_acceleration()),
        dt,
        t_end,
    )?;
    let (part, part_its) = if has_dampers(s) {
        hit3::partitioned(s, &record, ALPHA, AccelIteration::newton(), dt, t_end)?
    } else {
        hit3::partitioned(s, &record, ALPHA, AccelIteration::Explicit, dt, t_end)?
    };
    let mono_os = hit3::monolithic(s, &record, Box::new(AlphaOs::new(ALPHA)?), dt, t_end)?;
    let mut checks = Vec::new();
    let mut peaks = Vec::new();
    let compare = |checks: &mut Vec<Check>, what: &str, reference: &History, tol: f64| {
        let d = differences(&part.drift, &reference.drift);
        let a = differences(&part.acc, &reference.acc);
        for (l, ((dd, _), (da, _))) in d.iter().zip(&a).enumerate() {
            let name = level_name(l);
            checks.push(Check::at_most(
                format!("{name}: max |drift partitioned - {what}| / peak"),
                *dd,
                tol,
                "-",
            ));
            checks.push(Check::at_most(
                format!("{name}: max |abs. accel partitioned - {what}| / peak"),
                *da,
                tol,
                "-",
            ));
        }
        (d, a)
    };
    let (d, a) = compare(&mut checks, "monolithic Newmark", &mono, TOL);
    let mut iteration = json!(null);
    if has_dampers(s) {
        let (broyden, b_its) =
            hit3::partitioned(s, &record, ALPHA, AccelIteration::broyden(), dt, t_end)?;
        let (explicit, _) =
            hit3::partitioned(s, &record, ALPHA, AccelIteration::Explicit, dt, t_end)?;
        let worst = |x: &[(f64, f64)]| x.iter().fold(0.0f64, |m, v| m.max(v.0));
        let nb = worst(&differences(&broyden.acc, &part.acc));
        checks.push(Check::at_most(
            "Broyden vs Newton iteration: max |abs. accel difference| / peak",
            nb,
            1e-6,
            "-",
        ));
        let ex = worst(&differences(&explicit.acc, &mono.acc));
        let nw = worst(&a);
        // Section 2.3.3: the iteration removes the error of the damper force taken at the
        // predictor velocity
        checks.push(Check::at_most(
            "Newton-iterated error below half the explicit (predictor-force) error",
            nw,
            ex / 2.0,
            "-",
        ));
        iteration = json!({
            "newton": {"mean_iterations": part_its.mean(), "max_iterations": part_its.most, "max_accel_diff_over_peak_vs_newmark": nw},
            "broyden": {"mean_iterations": b_its.mean(), "max_iterations": b_its.most, "max_accel_diff_over_peak_vs_newton": nb},
            "explicit": {"max_accel_diff_over_peak_vs_newmark": ex},
        });
    }
    // rate-independent devices: the partitioned and the kernel's alpha-OS solve the same
    // equations (round-off); rate-dependent: the kernel's alpha-OS puts the device damping
    // tangent into the effective matrix (unbounded for alpha = 0.5 at v = 0), a different
    // scheme: reported in the table only
    let mut sharp = Vec::new();
    let (d_os, a_os) = compare(&mut sharp, "monolithic alpha-OS", &mono_os, 1e-8);
    if s == Strategy::Isolation {
        checks.extend(sharp);
    }
    for l in 0..s.levels() {
        let peak = |h: &History, k: usize| {
            (
                h.drift[k].iter().fold(0.0_f64, |m, v| m.max(v.abs())),
                h.acc[k].iter().fold(0.0_f64, |m, v| m.max(v.abs())),
            )
        };
        peaks.push(json!({
            "level": level_name(l),
            "peak_drift_m": {"monolithic_newmark": peak(&mono, l).0, "partitioned": peak(&part, l).0, "monolithic_alpha_os": peak(&mono_os, l).0},
            "peak_abs_accel_m_s2": {"monolithic_newmark": peak(&mono, l).1, "partitioned": peak(&part, l).1, "monolithic_alpha_os": peak(&mono_os, l).1},
            "max_diff_over_peak_vs_newmark": {"drift": d[l].0, "accel": a[l].0},
            "max_diff_over_peak_vs_alpha_os": {"drift": d_os[l].0, "accel": a_os[l].0},
        }));
    }
    // one panel per level: the stories' drifts are an order below the isolator's
    let mut plot = Plot::figure(&format!(
        "Drift histories, whole model (Newmark, lines) and hybrid (alpha-OS, markers): {}",
        strategy_name(s)
    ));
    let every = (part.t.len() / 600).max(1);
    for l in 0..s.levels() {
        let pts = |h: &History, e: usize| -> Vec<(f64, f64)> {
            h.t.iter()
                .zip(&h.drift[l])
                .step_by(e)
                .map(|(&t, &x)| (t, 1e3 * x))
                .collect()
        };
        let name = level_name(l);
        plot = plot.panel(
            Plot::new(&name, "time (s)", "drift (mm)")
                .line("whole model", pts(&mono, every / 2 + 1))
                .markers("hybrid", pts(&part, 4 * every)),
        );
    }
    Ok(Outcome {
        inputs: json!({
            "strategy": format!("{s:?}"),
            "record": format!("{} (El Centro 1940 N-S, Peknold version, as the dissertation)", hit3::RECORD),
            "duration_s": t_end,
            "dt_s": dt,
            "alpha_os_alpha": ALPHA,
            "frame": {
                "substitute": "HIT frame (Xi 2014) not in the text: laboratory-scale 1D bilinear shear frame",
                "floor_mass_kg": hit3::FLOOR_MASS,
                "base_mass_kg": if s.isolated() { Some(hit3::BASE_MASS) } else { None },
                "story_k_N_m": hit3::STORY_K,
                "story": "Steel01(Fy = k dy, k, b)",
                "yield_drift_m": hit3::YIELD_DRIFT,
                "post_yield_ratio": hit3::POST_YIELD,
                "mass_proportional_damping": {"zeta": hit3::ZETA, "a0": hit3::rayleigh_a0()},
            },
            "devices": {
                "isolator_bouc_wen_table_2_1": {"K": hit3::ISOLATOR[0], "alpha": hit3::ISOLATOR[1], "Dy": hit3::ISOLATOR[2], "gamma": hit3::ISOLATOR[3], "beta": hit3::ISOLATOR[4], "n": hit3::ISOLATOR[5], "A": hit3::ISOLATOR[6]},
                "nonlinear_damper_table_2_1": {"c": hit3::DAMPER.0, "alpha": hit3::DAMPER.1},
                "mr_damper": format!("Spencer et al. 1997 in m, x0 = 0, constant {} V: {:?}", hit3::MR_VOLTS, hit3::mr_params()),
            },
            "partitioned": if has_dampers(s) {
                "FeSubstructure (frame, massless) + DeviceSubstructures, AlphaOsCoordinator, viscous dampers iterated by Newton (Eq. 2.19-2.24)"
            } else {
                "FeSubstructure (frame, massless) + DeviceSubstructure, AlphaOsCoordinator (explicit)"
            },
            "monolithic": "one kernel domain, Newmark average acceleration, Krylov-Newton, |unbalance| < 1e-4 N",
        }),
        checks,
        plot: Some(plot),
        tables: json!({ "levels": peaks, "acceleration_iteration": iteration }),
    })
}
