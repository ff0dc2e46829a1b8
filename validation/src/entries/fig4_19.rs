//! Figs. 4.19-4.25: convergence of the deformable rocking body (DRB, Section 4.3.2(2)) of
//! the 4 m x 12 m block (density 25 t/m³, `E_b = 30e9` kPa, `E_f = 30e9` kN/m³) with the
//! integrator and its numerical dissipation (Figs. 4.19, 4.24), the element count
//! (Figs. 4.20, 4.25) and the time step (Figs. 4.21, 4.22), under Takatori 090 (Figs.
//! 4.19-4.22) and El Centro Array #12 140 x 5 (Figs. 4.24, 4.25), against the analytical
//! (Housner) block.
//!
//! Where OpenSees ran the same settings (`reference/rock_drb`: El Centro x 5 and a one-sine
//! pulse 0.5 g, `T_p = 1.5 s`, 5 or 10 elements, Newmark or HHT(0.9), `dt` = 1e-3 or 1e-4)
//! our DRB is checked against it up to the analytical block's first impact (1 % of the
//! OpenSees peak), and the time up to which the two stay within 1 % is reported. Beyond the
//! first impact the undamped elastic contact is not converged (`reference/README.md`
//! section 3): the peaks are tabulated against the settings, not checked against a number;
//! the one claim checked there is OpenSees's own finding that the dissipative HHT brings
//! the peak closer to the analytical block than Newmark does.

use super::common::abs_max;
use super::fig4_19_runs::{block, opensees, Input, Variant};
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::rocking::fe::Scheme;
use seisfe::rocking::rigid::RockingResponse;
use serde_json::json;

/// One convergence study.
struct Study {
    id: &'static str,
    input: Input,
    /// The variants (full run) and those of the quick run.
    variants: Vec<Variant>,
    quick: Vec<Variant>,
    /// Duration of the quick run (s; the full run covers the whole input).
    quick_t_end: f64,
    /// Plot the angular velocity instead of the rotation (Fig. 4.22).
    omega: bool,
    /// The pulse variants compared with OpenSees as well (Fig. 4.19).
    with_pulse: bool,
}

const fn v(nel: usize, scheme: Scheme, dt: f64) -> Variant {
    Variant { nel, scheme, dt }
}

const NM: Scheme = Scheme::Newmark;
const HHT67: Scheme = Scheme::Hht(0.67);

fn integrators() -> Vec<Variant> {
    [NM, Scheme::Hht(0.9), Scheme::Hht(0.8), HHT67]
        .into_iter()
        .map(|s| v(5, s, 1e-3))
        .collect()
}

fn study(id: &str) -> Study {
    let (input, variants, quick, quick_t_end) = match id {
        "fig4.19" => (
            Input::Takatori,
            integrators(),
            vec![v(5, NM, 1e-3), v(5, HHT67, 1e-3)],
            8.0,
        ),
        "fig4.20" => (
            Input::Takatori,
            [NM, HHT67]
                .into_iter()
                .flat_map(|s| [2, 5, 10, 20].map(|n| v(n, s, 1e-3)))
                .collect(),
            vec![v(2, NM, 1e-3), v(5, NM, 1e-3)],
            8.0,
        ),
        "fig4.21" | "fig4.22" => (
            Input::Takatori,
            [NM, HHT67]
                .into_iter()
                .flat_map(|s| [2e-3, 1e-3, 5e-4, 2.5e-4].map(|dt| v(5, s, dt)))
                .collect(),
            vec![v(5, NM, 2e-3), v(5, NM, 1e-3)],
            8.0,
        ),
        "fig4.24" => (
            Input::ElCentro,
            integrators(),
            vec![v(5, NM, 1e-3), v(5, Scheme::Hht(0.9), 1e-3)],
            8.0,
        ),
        _ => (
            Input::ElCentro,
            vec![
                v(5, NM, 1e-3),
                v(10, NM, 1e-3),
                v(5, Scheme::Hht(0.9), 1e-3),
                v(10, Scheme::Hht(0.9), 1e-3),
            ],
            vec![v(5, NM, 1e-3), v(10, NM, 1e-3)],
            8.0,
        ),
    };
    Study {
        id: match id {
            "fig4.19" => "fig4.19",
            "fig4.20" => "fig4.20",
            "fig4.21" => "fig4.21",
            "fig4.22" => "fig4.22",
            "fig4.24" => "fig4.24",
            _ => "fig4.25",
        },
        input,
        variants,
        quick,
        quick_t_end,
        omega: id == "fig4.22",
        with_pulse: id == "fig4.19",
    }
}

/// An entry's run function.
type RunFn = fn(&RunOptions) -> Result<Outcome, ValidationError>;

/// The entries of this module.
pub(super) fn entries() -> Vec<Entry> {
    [
        "fig4.19", "fig4.20", "fig4.21", "fig4.22", "fig4.24", "fig4.25",
    ]
    .map(entry)
    .into()
}

/// The entry of figure `id` (`fig4.19`, `fig4.20`, `fig4.21`, `fig4.22`, `fig4.24`,
/// `fig4.25`).
fn entry(id: &'static str) -> Entry {
    let (title, run): (&'static str, RunFn) =
        match id {
            "fig4.19" => ("DRB 4 x 12 m block, Takatori 090: integrator (Newmark, HHT 0.9/0.8/0.67) vs Housner; pulse vs OpenSees", run19),
            "fig4.20" => ("DRB 4 x 12 m block, Takatori 090: element count 2/5/10/20 vs Housner", run20),
            "fig4.21" => ("DRB 4 x 12 m block, Takatori 090: time step (rotation) vs Housner", run21),
            "fig4.22" => ("DRB 4 x 12 m block, Takatori 090: time step (angular velocity) vs Housner", run22),
            "fig4.24" => ("DRB 4 x 12 m block, El Centro #12 x 5: integrator vs Housner and OpenSees", run24),
            _ => ("DRB 4 x 12 m block, El Centro #12 x 5: element count vs Housner and OpenSees", run25),
        };
    Entry {
        id,
        title,
        status: Status::Exact,
        quick_in_tests: true,
        run,
    }
}

fn run19(o: &RunOptions) -> Result<Outcome, ValidationError> {
    run_study(&study("fig4.19"), o)
}
fn run20(o: &RunOptions) -> Result<Outcome, ValidationError> {
    run_study(&study("fig4.20"), o)
}
fn run21(o: &RunOptions) -> Result<Outcome, ValidationError> {
    run_study(&study("fig4.21"), o)
}
fn run22(o: &RunOptions) -> Result<Outcome, ValidationError> {
    run_study(&study("fig4.22"), o)
}
fn run24(o: &RunOptions) -> Result<Outcome, ValidationError> {
    run_study(&study("fig4.24"), o)
}
fn run25(o: &RunOptions) -> Result<Outcome, ValidationError> {
    run_study(&study("fig4.25"), o)
}

/// Comparison of one DRB run with OpenSees at the same settings: `(max |Δθ| up to t1 /
/// OpenSees peak, first time |Δθ| exceeds 1 % of the OpenSees peak, OpenSees peak)`.
fn against_opensees(
    file: &str,
    v: &Variant,
    t: &[f64],
    theta: &[f64],
    t1: f64,
) -> Result<(f64, f64, f64), ValidationError> {
    let (os_t, os_theta) = opensees(file)?;
    // fine-dt references are stored every 10th step
    let stride = if v.dt < 1e-3 { 10 } else { 1 };
    let n = os_t.len().min(theta.len().div_ceil(stride));
    let os_peak = abs_max(os_theta[..n].iter().copied());
    let mut before = 0.0f64;
    let mut until = t[(n - 1) * stride];
    for k in 0..n {
        let d = (theta[k * stride] - os_theta[k]).abs();
        if os_t[k] <= t1 {
            before = before.max(d);
        }
        if d > 0.01 * os_peak && until >= t[(n - 1) * stride] {
            until = os_t[k];
        }
    }
    Ok((before / os_peak, until, os_peak))
}

/// The time of the first impact of `r` that ends an excursion larger than `amplitude`.
fn first_large_impact(r: &RockingResponse, amplitude: f64) -> Option<f64> {
    let mut k = 0;
    let mut start = 0.0;
    for i in &r.impacts {
        let mut excursion = 0.0f64;
        while k < r.t.len() && r.t[k] <= i.t {
            if r.t[k] >= start {
                excursion = excursion.max(r.theta[k].abs());
            }
            k += 1;
        }
        if excursion > amplitude {
            return Some(i.t);
        }
        start = i.t;
    }
    None
}

/// `(max |θ − θ_H|, max |θ_H|)` for `t ≤ t_w` at the analytical output times (every
/// `output_dt` from 0), the FE history `(t, theta)` sampled where its times coincide.
fn window_error(t: &[f64], theta: &[f64], r: &RockingResponse, t_w: f64) -> (f64, f64) {
    let dt_h = r.t[1] - r.t[0];
    t.iter()
        .zip(theta)
        .filter(|(&t, _)| t <= t_w)
        .filter_map(|(&t, &a)| {
            let k = (t / dt_h).round() as usize;
            ((t - k as f64 * dt_h).abs() < 1e-9 && k < r.theta.len()).then(|| (a, r.theta[k]))
        })
        .fold((0.0f64, 0.0f64), |(e, p), (a, b)| {
            (e.max((a - b).abs()), p.max(b.abs()))
        })
}

fn run_study(s: &Study, opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let alpha = block()?.slenderness();
    let loaded = s.input.load()?;
    let t_end = if opts.quick {
        s.quick_t_end
    } else {
        loaded.duration
    };
    let variants = if opts.quick { &s.quick } else { &s.variants };
    let housner = loaded.housner(t_end)?;
    let h_peak = housner.peak_over_alpha();
    // the first impact after the first uplift, and the first impact ending an excursion
    // larger than 5 % of alpha (the records' first uplifts are tiny)
    let t1 = housner.impacts.first().map_or(t_end, |i| i.t);
    let t_big = first_large_impact(&housner, 0.05 * alpha).unwrap_or(t_end);
    let mut checks = Vec::new();
    let mut rows = Vec::new();
    let plot_title = format!(
        "{}: DRB of the 4 x 12 m block, {} ({})",
        s.id,
        match s.input {
            Input::Takatori => "Takatori 090",
            Input::ElCentro => "El Centro #12 140 x 5",
            Input::Pulse => "one-sine 0.5 g, Tp = 1.5 s",
        },
        if s.omega {
            "angular velocity"
        } else {
            "rotation"
        }
    );
    let y_label = if s.omega {
        "omega / (alpha p)"
    } else {
        "theta / alpha"
    };
    let scale = if s.omega { alpha * block()?.p() } else { alpha };
    let pts = |t: &[f64], y: &[f64], k: usize| -> Vec<(f64, f64)> {
        t.iter()
            .zip(y)
            .step_by(k)
            .map(|(&t, &y)| (t, y / scale))
            .collect()
    };
    let mut plot = Plot::new(&plot_title, "time (s)", y_label).line(
        "analytical (Housner)",
        pts(
            &housner.t,
            if s.omega {
                &housner.omega
            } else {
                &housner.theta
            },
            10,
        ),
    );
    let mut newmark_err = None;
    let mut best: Option<(f64, String)> = None;
    for v in variants {
        let h = loaded.drb(v, t_end)?;
        let p = h.peak() / alpha;
        // plotted every 10 ms
        let k = ((0.01 / v.dt).round() as usize).max(1);
        // the DRB against the analytical block up to the first impact
        let (pre, h_pre_peak) = window_error(&h.t, &h.theta, &housner, t1);
        let (big_err, big_peak) = window_error(&h.t, &h.theta, &housner, t_big);
        checks.push(Check::at_most(
            format!(
                "{}: max |theta - theta_Housner| up to the first impact ({t1:.3} s; README: < 1e-3 rad)",
                v.label()
            ),
            pre,
            1e-3,
            "rad",
        ));
        let err = p / h_peak - 1.0;
        match v.scheme {
            Scheme::Newmark => newmark_err = Some(err.abs()),
            Scheme::Hht(_) => {}
        }
        if best.as_ref().is_none_or(|(e, _)| err.abs() < *e) {
            best = Some((err.abs(), v.label()));
        }
        let mut row = json!({"variant": v.label(), "peak_over_alpha": p, "peak_vs_housner": err,
            "max_abs_dtheta_vs_housner_before_first_impact_rad": pre,
            "housner_peak_before_first_impact_rad": h_pre_peak,
            "max_abs_dtheta_vs_housner_before_first_large_impact_rad": big_err,
            "housner_peak_before_first_large_impact_rad": big_peak,
            "overturned": p > 1.0, "iterations_mean": h.iterations.iter().sum::<usize>() as f64 / (h.iterations.len() - 1).max(1) as f64});
        if let Some(file) = v.opensees_file(s.input) {
            let (before, until, os_peak) = against_opensees(&file, v, &h.t, &h.theta, t1)?;
            checks.push(Check::at_most(
                format!("{}: max |theta - theta_OpenSees| up to the first impact ({t1:.3} s) / OpenSees peak", v.label()),
                before,
                0.01,
                "-",
            ));
            checks.push(Check::at_most(
                format!(
                    "{}: first impact time / time the history leaves OpenSees's by 1 % of its peak",
                    v.label()
                ),
                t1 / until,
                1.0,
                "-",
            ));
            row["opensees_peak_over_alpha"] = json!(os_peak / alpha);
            row["within_1pc_of_opensees_until_s"] = json!(until);
        }
        let y = if s.omega { &h.omega } else { &h.theta };
        plot = plot.line(&format!("DRB {}", v.label()), pts(&h.t, y, k));
        rows.push(row);
    }
    if s.input == Input::Pulse || s.with_pulse {
        pulse_checks(&mut checks, &mut rows, opts, alpha)?;
    }
    let hht_best = rows
        .iter()
        .filter(|r| r["variant"].as_str().is_some_and(|l| l.contains("HHT")))
        .filter_map(|r| r["peak_vs_housner"].as_f64())
        .map(f64::abs)
        .fold(f64::INFINITY, f64::min);
    if let (Some(nm), true) = (newmark_err, hht_best.is_finite()) {
        if !opts.quick && s.input == Input::ElCentro {
            checks.push(Check::at_most(
                "El Centro: best HHT |peak error| / Newmark |peak error| (OpenSees: HHT(0.9) closer)",
                hht_best / nm,
                1.0,
                "-",
            ));
        }
    }
    Ok(Outcome {
        inputs: json!({
            "block": "2b x 2h = 4 m x 12 m, 1 m thick, 25 t/m^3 (m = 1200 t), tan alpha = 1/3",
            "drb": "DeformableRockingBody: zeroLengthSection of 101 ENT(E_f = 30e9) fibers, nel corotational elastic beams E_b = 30e9, dI = 1/3 m R^2 sin^2 alpha over the nodes, no damping (reference/rock_drb/model.py)",
            "input": match s.input {
                Input::Takatori => "RSN1120_KOBE_TAK090.AT2 (Takatori 090, Kobe 1995), unscaled",
                Input::ElCentro => "H-E12140.AT2 (El Centro Array #12, 140) x 5",
                Input::Pulse => "one-sine 0.5 g, Tp = 1.5 s",
            },
            "duration_s": t_end,
            "analytical": "event-driven Housner block, r = 1 - 1.5 sin^2 alpha",
            "quick": opts.quick,
        }),
        checks,
        plot: Some(plot),
        tables: json!({
            "housner": {"peak_over_alpha": h_peak, "impacts": housner.impacts.len(), "first_impact_s": t1,
                "first_impact_after_0.05_alpha_s": t_big},
            "variants": rows,
            "closest_to_housner": best.map(|b| json!({"variant": b.1, "abs_peak_error": b.0})),
        }),
    })
}

/// The pulse input of `reference/rock_drb` at the settings OpenSees ran: the DRB against
/// OpenSees up to the first impact (1 % of its peak) and against the analytical block
/// there (`|Δθ| < 1e-3` rad, `reference/README.md`).
fn pulse_checks(
    checks: &mut Vec<Check>,
    rows: &mut Vec<serde_json::Value>,
    opts: &RunOptions,
    alpha: f64,
) -> Result<(), ValidationError> {
    let loaded = Input::Pulse.load()?;
    let t_end = if opts.quick { 2.5 } else { loaded.duration };
    let housner = loaded.housner(t_end)?;
    let t1 = housner.impacts.first().map_or(t_end, |i| i.t);
    let mut vs = vec![v(5, NM, 1e-3), v(5, Scheme::Hht(0.9), 1e-3)];
    if !opts.quick {
        vs.extend([
            v(10, NM, 1e-3),
            v(10, Scheme::Hht(0.9), 1e-3),
            v(5, NM, 1e-4),
        ]);
    }
    let first_peak = |t: &[f64], th: &[f64]| {
        abs_max(th.iter().zip(t).filter(|(_, &t)| t <= t1).map(|(x, _)| *x))
    };
    let h_first = first_peak(&housner.t, &housner.theta);
    for v in &vs {
        let h = loaded.drb(v, t_end)?;
        let file = v.opensees_file(Input::Pulse).ok_or_else(|| {
            ValidationError::Other(format!("no OpenSees pulse run {}", v.label()))
        })?;
        let (before, until, os_peak) = against_opensees(&file, v, &h.t, &h.theta, t1)?;
        let ours_first = first_peak(&h.t, &h.theta);
        checks.push(Check::at_most(
            format!("pulse {}: max |theta - theta_OpenSees| up to the first impact ({t1:.3} s) / OpenSees peak", v.label()),
            before,
            0.01,
            "-",
        ));
        let (pre_housner, _) = window_error(&h.t, &h.theta, &housner, t1);
        checks.push(Check::at_most(
            format!(
                "pulse {}: max |theta - theta_Housner| up to the first impact (README: < 1e-3 rad)",
                v.label()
            ),
            pre_housner,
            1e-3,
            "rad",
        ));
        rows.push(json!({"variant": format!("pulse {}", v.label()), "peak_over_alpha": h.peak() / alpha,
            "opensees_peak_over_alpha": os_peak / alpha, "housner_peak_over_alpha": housner.peak_over_alpha(),
            "within_1pc_of_opensees_until_s": until, "first_excursion_peak_over_alpha": ours_first / alpha,
            "housner_first_excursion_peak_over_alpha": h_first / alpha, "max_abs_dtheta_vs_housner_before_first_impact_rad": pre_housner}));
    }
    Ok(())
}
