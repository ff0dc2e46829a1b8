//! Figs. 5.8-5.10: the deformable rocking body (DRB) of the rigid 9-story rocking wall
//! (`E_b = 30e7`) under El Centro Array #12, 140 x 5, against the analytical rigid block:
//! Newmark, `dt` = 5 ms, tolerance 1e-8 with `E_f` = 30e5, 30e7, 30e9 kip/in³ (Fig. 5.8);
//! `E_f = 30e9` with the tightest tolerance (Fig. 5.9); HHT with `dt` = 1e-4 (Fig. 5.10).
//!
//! The text does not give Newmark's `γ` for the DRB; the DRB has no damping of its own, so
//! we use the dissipative `γ = 1` of Fig. 5.11. Checks: the onset of rocking as the
//! analytical block (0.05 s); the peak converged in `E_f` (with 30e7 within 10 % of that
//! with 30e9, the text's "no further appreciable changes"; the histories themselves differ
//! after the first impacts, reported as `history_difference_30e7_vs_30e9`); with `E_f = 30e9` the
//! history up to the analytical peak within 30 % of it and the peak within 15 %; Fig. 5.10:
//! the text's claim that HHT at `dt = 1e-4` "does not match well": its error up to the
//! analytical peak larger than that of the Newmark `γ = 1` run at 5 ms. The Newmark runs
//! take about a second (quick form = full form); Fig. 5.10 covers the first 24 s (the
//! analytical peak is at 22.6 s), 12 s in the quick form.

use super::common::{fe_line, housner_line, inputs, onset_check, peak_checks, row, vs_housner};
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::models::rocking_wall::{block, housner, record, Model, Run, Wall, E_F};
use seisfe::rocking::fe::Scheme;
use serde_json::json;

/// The entries of this module.
pub(super) fn entries() -> Vec<Entry> {
    ["fig5.8", "fig5.9", "fig5.10"].map(entry).into()
}

/// The entry of `fig5.8`, `fig5.9` or `fig5.10`.
fn entry(id: &'static str) -> Entry {
    let (title, run): (&'static str, super::common::RunFn) = match id {
        "fig5.8" => (
            "DRB of the rigid 9-story rocking wall, Newmark dt 5 ms, E_f 30e5/30e7/30e9, vs analytical block",
            run8,
        ),
        "fig5.9" => (
            "DRB of the rigid 9-story rocking wall, Newmark dt 5 ms, tight tolerance, vs analytical block",
            run9,
        ),
        _ => (
            "DRB of the rigid 9-story rocking wall, HHT alpha 0.9 / 0.67 dt 1e-4 (and Newmark dt 5 ms), vs analytical block",
            run10,
        ),
    };
    Entry {
        id,
        title,
        status: Status::Substitute,
        quick_in_tests: true,
        run,
    }
}

fn drb(e_f: f64, tol: f64) -> Run {
    Run {
        tol,
        ..Run::newmark(Model::Drb(e_f), Wall::Rigid, 1.0)
    }
}

fn run8(o: &RunOptions) -> Result<Outcome, ValidationError> {
    let runs: Vec<Run> = [30e5, 30e7, E_F].map(|e| drb(e, 1e-8)).into();
    study("fig5.8", &runs, o)
}

/// The tightest displacement-increment tolerance that converges in double precision on
/// this model: with the text's 1e-16 the first dynamic step stalls at a norm of 1e-14 to
/// 3e-14 in (rounding) in Newton, KrylovNewton and NewtonLineSearch alike.
const TIGHT_TOL: f64 = 1e-12;

fn run9(o: &RunOptions) -> Result<Outcome, ValidationError> {
    let runs = vec![drb(E_F, TIGHT_TOL)];
    study("fig5.9", &runs, o)
}

/// Window of the HHT runs at `dt = 1e-4` (s): full form and quick form.
const HHT_T: (f64, f64) = (24.0, 12.0);

fn run10(o: &RunOptions) -> Result<Outcome, ValidationError> {
    let mut runs = vec![drb(E_F, 1e-8)];
    runs.extend([0.9, 0.67].map(|a| Run {
        scheme: Scheme::Hht(a),
        dt: 1e-4,
        ..drb(E_F, 1e-8)
    }));
    study("fig5.10", &runs, o)
}

fn study(id: &str, runs: &[Run], o: &RunOptions) -> Result<Outcome, ValidationError> {
    let gm = record()?;
    let t_end = match (id, o.quick) {
        ("fig5.10", false) => HHT_T.0,
        ("fig5.10", true) => HHT_T.1,
        _ => gm.duration(),
    };
    let an = housner(&gm, t_end)?;
    let alpha = block()?.slenderness();
    let t_uplift = an.uplifts.first().map_or(t_end, |u| u.t);
    let mut plot = housner_line(
        Plot::new(
            &format!("{id}: DRB of the rigid 9-story wall, El Centro #12 140 x 5"),
            "time (s)",
            "theta / alpha",
        ),
        &an,
    );
    let mut checks = Vec::new();
    let mut rows = Vec::new();
    let mut peaks = Vec::new();
    let mut histories = Vec::new();
    let mut t_w = 0.0;
    let mut errors = Vec::new();
    for r in runs {
        let h = r.run(&gm, t_end)?;
        let c = vs_housner(&h, &an);
        if r.scheme == Scheme::Newmark {
            onset_check(&mut checks, &r.label(), &c);
        }
        if id == "fig5.10" && r.scheme != Scheme::Newmark {
            checks.push(Check::at_most(
                format!(
                    "error up to the analytical peak: Newmark gamma 1 dt 5e-3 over {} (the text: HHT does not match well)",
                    r.label()
                ),
                errors[0] / c.window_error,
                1.0,
                "-",
            ));
        }
        errors.push(c.window_error);
        rows.push(row(r, &h, &c, alpha));
        plot = fe_line(plot, &r.label(), &h, alpha);
        if id != "fig5.10" && r.model == Model::Drb(E_F) {
            peak_checks(&mut checks, &r.label(), &c);
        }
        peaks.push(c.peak_ratio);
        t_w = c.t_window;
        histories.push(h);
    }
    let mut convergence = json!(null);
    if id == "fig5.8" {
        // E_f = 30e7 against 30e9 up to the analytical peak, relative to the 30e9 peak
        let d = histories[1]
            .t
            .iter()
            .zip(histories[1].theta.iter().zip(&histories[2].theta))
            .filter(|(&t, _)| t <= t_w)
            .fold(0.0f64, |m, (_, (a, b))| m.max((a - b).abs()));
        let rel = d / histories[2].peak();
        checks.push(Check::rel(
            "peak with E_f = 30e7 vs with E_f = 30e9 (converged in E_f)",
            peaks[1],
            peaks[2],
            0.10,
            "-",
        ));
        convergence = json!({"history_difference_30e7_vs_30e9": rel,
            "peak_30e7_over_30e9": peaks[1] / peaks[2], "peak_30e5_over_30e9": peaks[0] / peaks[2]});
    }
    Ok(Outcome {
        inputs: inputs(t_end, o.quick),
        checks,
        plot: Some(plot),
        tables: json!({
            "analytical": {"peak_over_alpha": an.peak_over_alpha(), "first_uplift_s": t_uplift,
                "impacts": an.impacts.len()},
            "runs": rows,
            "e_f_convergence": convergence,
        }),
    })
}
