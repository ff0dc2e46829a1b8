//! Figs. 5.6-5.7: the spring model (SM) of the rigid 9-story rocking wall (`E_b = 30e7`)
//! under El Centro Array #12, 140 x 5, with HHT (`α` = 0.99 and 0.67, Fig. 5.6) and Newmark
//! (`γ` = 0.5 and 1.0, Fig. 5.7), `dt` = 5 ms, against the analytical rigid block.
//!
//! Checks: the dissertation's claim that the dissipative settings (HHT 0.67, Newmark γ = 1)
//! agree better with the analytical block than the non-dissipative ones (HHT 0.99, Newmark
//! γ = 0.5) over the whole record; the dissipative run's peak within 15 % of the analytical
//! peak, its onset of rocking (first `|θ| > 0.1 α`) within 0.05 s of the analytical
//! block's and its history up to the analytical peak within 30 % of that peak. The rigid runs
//! take about a second: the quick form is the full form.

use super::fig5_wall::{
    block, fe_line, housner, housner_line, record, vs_housner, Model, Run, VsHousner, Wall,
};
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use serde_json::json;

/// The entry of `fig5.6` (HHT) or `fig5.7` (Newmark).
pub(super) fn entry(id: &'static str) -> Entry {
    Entry {
        id,
        title: if id == "fig5.6" {
            "SM of the rigid 9-story rocking wall, HHT alpha 0.99 / 0.67, El Centro #12 x 5, vs analytical block"
        } else {
            "SM of the rigid 9-story rocking wall, Newmark gamma 0.5 / 1.0, El Centro #12 x 5, vs analytical block"
        },
        status: Status::Substitute,
        quick_in_tests: true,
        run: if id == "fig5.6" { run6 } else { run7 },
    }
}

fn run6(o: &RunOptions) -> Result<Outcome, ValidationError> {
    let runs = [
        Run::hht(Model::Sm, Wall::Rigid, 0.99),
        Run::hht(Model::Sm, Wall::Rigid, 0.67),
    ];
    compare("fig5.6", &runs, o)
}

fn run7(o: &RunOptions) -> Result<Outcome, ValidationError> {
    let runs = [
        Run::newmark(Model::Sm, Wall::Rigid, 0.5),
        Run::newmark(Model::Sm, Wall::Rigid, 1.0),
    ];
    compare("fig5.7", &runs, o)
}

/// Tolerance of the history up to the analytical peak, relative to the peak.
pub(super) const WINDOW_TOL: f64 = 0.3;

/// Tolerance of the peak, relative to the analytical peak.
pub(super) const PEAK_TOL: f64 = 0.15;

/// Runs `runs` (the first non-dissipative, the second dissipative) and the analytical block,
/// with the checks of the module doc.
fn compare(id: &str, runs: &[Run; 2], o: &RunOptions) -> Result<Outcome, ValidationError> {
    let gm = record()?;
    let t_end = gm.duration();
    let an = housner(&gm, t_end)?;
    let alpha = block()?.slenderness();
    let t_uplift = an.uplifts.first().map_or(t_end, |u| u.t);
    let mut plot = housner_line(
        Plot::new(
            &format!("{id}: SM of the rigid 9-story wall, El Centro #12 140 x 5"),
            "time (s)",
            "theta / alpha",
        ),
        &an,
    );
    let mut checks = Vec::new();
    let mut rows = Vec::new();
    let mut cmp: Vec<VsHousner> = Vec::new();
    for r in runs {
        let h = r.run(&gm, t_end)?;
        let c = vs_housner(&h, &an);
        rows.push(row(r, &h, &c, alpha));
        plot = fe_line(plot, &r.label(), &h, alpha);
        cmp.push(c);
    }
    checks.push(Check::at_most(
            format!(
                "whole-record max |dtheta| / analytical peak: {} over {} (claim: the dissipative one agrees better)",
                runs[1].label(),
                runs[0].label()
            ),
            cmp[1].whole_error / cmp[0].whole_error,
            1.0,
            "-",
        ));
    onset_check(&mut checks, &runs[1].label(), &cmp[1]);
    peak_checks(&mut checks, &runs[1].label(), &cmp[1]);
    Ok(Outcome {
        inputs: inputs(t_end, o.quick),
        checks,
        plot: Some(plot),
        tables: json!({
            "analytical": {"peak_over_alpha": an.peak_over_alpha(), "peak_time_s": cmp[0].t_window,
                "first_uplift_s": t_uplift, "onset_s": cmp[0].onset.1, "impacts": an.impacts.len()},
            "runs": rows,
        }),
    })
}

/// The onset of rocking: first `|θ| > 0.1 α` within 0.05 s of the analytical block's.
pub(super) fn onset_check(checks: &mut Vec<Check>, label: &str, c: &VsHousner) {
    checks.push(Check::abs(
        format!("{label}: onset of rocking (first |theta| > 0.1 alpha) vs analytical"),
        c.onset.0,
        c.onset.1,
        0.05,
        "s",
    ));
}

/// The history up to the analytical peak ([`WINDOW_TOL`]) and the peak ([`PEAK_TOL`]),
/// relative to the analytical peak.
pub(super) fn peak_checks(checks: &mut Vec<Check>, label: &str, c: &VsHousner) {
    window_check(checks, label, c);
    peak_check(checks, label, c);
}

/// The history up to the analytical peak within [`WINDOW_TOL`] of it.
pub(super) fn window_check(checks: &mut Vec<Check>, label: &str, c: &VsHousner) {
    checks.push(Check::at_most(
        format!(
            "{label}: max |theta - theta_analytical| up to the analytical peak ({:.2} s) / analytical peak",
            c.t_window
        ),
        c.window_error,
        WINDOW_TOL,
        "-",
    ));
}

/// The peak within [`PEAK_TOL`] of the analytical peak.
pub(super) fn peak_check(checks: &mut Vec<Check>, label: &str, c: &VsHousner) {
    checks.push(Check::abs(
        format!("{label}: peak / analytical peak"),
        c.peak_ratio,
        1.0,
        PEAK_TOL,
        "-",
    ));
}

/// A table row of one run.
pub(super) fn row(
    r: &Run,
    h: &seisfe::rocking::fe::FeHistory,
    c: &VsHousner,
    alpha: f64,
) -> serde_json::Value {
    json!({
        "run": r.label(),
        "peak_over_alpha": h.peak() / alpha,
        "overturned": h.peak() > alpha,
        "peak_vs_analytical": c.peak_ratio,
        "error_up_to_analytical_peak": c.window_error,
        "onset_s": c.onset.0,
        "whole_record_error": c.whole_error,
        "iterations_mean": h.iterations.iter().sum::<usize>() as f64 / (h.iterations.len() - 1).max(1) as f64,
    })
}

/// The inputs every wall entry reports.
pub(super) fn inputs(t_end: f64, quick: bool) -> serde_json::Value {
    json!({
        "units": "kip, in, s",
        "wall": "9 stories x 144 in (108 ft), 240 x 18 in (Fig. 5.3), free-standing, 1 element per story",
        "rigid": "elastic corotational beams, E_b = 30e7 ksi, A = 4320 in^2, I = 18 x 240^3 / 12 in^4",
        "flexible": "forceBeamColumn Lobatto 5, Corotational, the fiber + shear-spring section of fig5.4 (Tables 5.1-5.2)",
        "mass_choice": "240 kip per floor, 2160 kip spread as a uniform block (m/9 per floor node, half at base and roof); g = 9.81 m/s^2 = 386.22 in/s^2",
        "record": "H-E12140.AT2 (El Centro Array #12, 140) x 5",
        "analytical": "rigid block 2b x 2h = 240 x 1296 in, Housner impacts r = 1 - 1.5 sin^2 alpha (tan alpha = 0.185)",
        "sm": "ElasticBilin(My/1e-5, 0, 1e-5) + Viscous(c of Eq. 4.31), dI = 4/3 m R^2 sin^2 alpha",
        "drb": "101 ENT(E_f) fibers over 240 x 18 in, dI = 1/3 m R^2 sin^2 alpha",
        "augmented_drb": "DRB (E_f = 30e9) on a massless slab on Gazetas springs/dashpots, rho = 2.5 t/m^3, Vs = 1000 m/s, nu = 0.3 (our choice), dt = 0.5 ms (100 steps per vertical period of the wall on the support)",
        "impact": "two ZeroLengthImpactRocking (one per pivot), r = 0.9, Cp = 850 k-in/(rad s), thetadot_min = 0.01 (our choice, fig4.36's; 0.1 as sensitivity), m_r = m at h = 648 in (the element's point-mass E_ini), rotational spring My = m g b, dI = 4/3 m b^2, Newmark gamma = 1 (our choice)",
        "newmark_beta": "(gamma + 1/2)^2 / 4",
        "duration_s": t_end,
        "quick": quick,
    })
}
