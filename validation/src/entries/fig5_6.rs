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

use super::common::{
    fe_line, housner_line, inputs, onset_check, peak_checks, row, vs_housner, VsHousner,
};
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::models::rocking_wall::{block, housner, record, Model, Run, Wall};
use serde_json::json;

/// The entries of this module.
pub(super) fn entries() -> Vec<Entry> {
    ["fig5.6", "fig5.7"].map(entry).into()
}

/// The entry of `fig5.6` (HHT) or `fig5.7` (Newmark).
fn entry(id: &'static str) -> Entry {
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
