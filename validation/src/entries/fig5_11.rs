//! Figs. 5.11-5.12: the SM, the DRB and the augmented DRB of the 9-story rocking wall under
//! El Centro Array #12, 140 x 5, Newmark `γ = 1`, `dt` = 5 ms: rigid (`E_b = 30e7`, Fig.
//! 5.11) against the analytical rigid block, and flexible (the fiber wall, Fig. 5.12).
//!
//! Rigid checks: the onset of rocking as the analytical block (0.05 s), and the text's claim
//! that the SM and the DRB agree well with it (history up to the analytical peak within 30 %
//! of it, peak within 15 %); the augmented DRB's peak within 15 % (its history is reported).
//! The augmented DRB runs at the step of `augmented_dt` (0.5 ms, 100 steps per period of the
//! wall bouncing on the support's vertical spring): at the other models' 5 ms the rigid wall
//! on the support overturned after 24 s while the analytical block peaks at 0.85 α; the full
//! form's time-step study reports 5 ms and 1 ms and checks the peak at 0.5 ms against 0.2 ms
//! (within 2 %). The text's `V_s = 7000` m/s for the rigid structure (Section 4.3.2(4)) is
//! not used: its support is 49 times stiffer (`T_v` = 7.7 ms) and the peak did not converge
//! at any step we could afford (0.066 α at 5 ms, 0.070 α at 0.5 ms, overturning at 0.2 ms,
//! 0.153 α at 0.071 ms = `T_v / 108`; 43 s a run). Flexible: there is no
//! analytical solution; each model's onset of rocking and peak are reported beside the rigid
//! block's, and the check is the text's claim (3) that the augmented DRB converges with both
//! Newmark and HHT: HHT(0.67)'s peak within 15 % of Newmark γ = 1's. The text's claims (1)
//! and (2), that the flexible SM and DRB diverge, are not reproduced: both run through the
//! record (tabulated). The rigid quick form takes about 8 s (the augmented DRB at 0.5 ms);
//! the flexible quick form covers the first 12 s.

use super::common::{
    fe_line, housner_line, inputs, onset_check, pair_entry, peak_check, peak_checks, row,
    vs_housner,
};
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot};
use seisfe::models::rocking_wall::{augmented_dt, block, housner, record, Model, Run, Wall, E_F};
use serde_json::json;

/// The entries of this module.
pub(super) fn entries() -> Vec<Entry> {
    ["fig5.11", "fig5.12"].map(entry).into()
}

/// The entry of `fig5.11` (rigid) or `fig5.12` (flexible).
fn entry(id: &'static str) -> Entry {
    pair_entry(
        id,
        (
            "fig5.11",
            "SM, DRB, augmented DRB of the rigid 9-story rocking wall, El Centro #12 x 5, vs analytical block",
            run11,
        ),
        (
            "SM, DRB, augmented DRB of the flexible (fiber) 9-story rocking wall, El Centro #12 x 5",
            run12,
        ),
    )
}

fn runs(wall: Wall) -> Result<Vec<Run>, ValidationError> {
    let aug = augmented_dt()?;
    Ok([Model::Sm, Model::Drb(E_F), Model::AugmentedDrb]
        .map(|m| match m {
            Model::AugmentedDrb => Run {
                dt: aug,
                ..Run::newmark(m, wall, 1.0)
            },
            _ => Run::newmark(m, wall, 1.0),
        })
        .into())
}

/// The rigid augmented DRB's time-step study (full form): `dt` = 5 ms (the other models'
/// step; reported: it overturns), 1 ms (reported), and [`augmented_dt`] / 2.5, whose peak
/// the run at [`augmented_dt`] must match within [`DT_CONVERGED`].
fn dt_study(
    gm: &seisfe::motions::GroundMotion,
    an: &seisfe::rocking::rigid::RockingResponse,
    t_end: f64,
    at_dt: (&Run, f64),
    alpha: f64,
    checks: &mut Vec<Check>,
    rows: &mut Vec<serde_json::Value>,
) -> Result<(), ValidationError> {
    let (base, peak) = at_dt;
    for dt in [5e-3, 1e-3, base.dt / 2.5] {
        let r = Run { dt, ..*base };
        let h = r.run(gm, t_end)?;
        let c = vs_housner(&h, an);
        if dt < base.dt {
            checks.push(Check::rel(
                format!(
                    "augmented DRB rigid: peak at dt {:e} vs at dt {:e} (converged in dt)",
                    base.dt, dt
                ),
                peak / alpha,
                h.peak() / alpha,
                DT_CONVERGED,
                "alpha",
            ));
        }
        let mut row = row(&r, &h, &c, alpha);
        row["dt_study"] = json!(true);
        rows.push(row);
    }
    Ok(())
}

/// Relative tolerance on the augmented DRB's peak between [`augmented_dt`] and 2.5 times
/// finer.
const DT_CONVERGED: f64 = 0.02;

fn run11(o: &RunOptions) -> Result<Outcome, ValidationError> {
    compare("fig5.11", Wall::Rigid, o)
}

fn run12(o: &RunOptions) -> Result<Outcome, ValidationError> {
    compare("fig5.12", Wall::Flexible, o)
}

/// Quick form of the flexible wall (s).
const QUICK_FLEX_T: f64 = 12.0;

fn compare(id: &str, wall: Wall, o: &RunOptions) -> Result<Outcome, ValidationError> {
    let gm = record()?;
    let t_end = match (o.quick, wall) {
        (false, _) => gm.duration(),
        (true, Wall::Rigid) => gm.duration(),
        (true, Wall::Flexible) => QUICK_FLEX_T,
    };
    let an = housner(&gm, t_end)?;
    let alpha = block()?.slenderness();
    let t_uplift = an.uplifts.first().map_or(t_end, |u| u.t);
    let mut plot = housner_line(
        Plot::new(
            &format!(
                "{id}: FE models of the {} 9-story wall, El Centro #12 140 x 5",
                wall.name()
            ),
            "time (s)",
            "theta / alpha",
        ),
        &an,
    );
    let mut checks = Vec::new();
    let mut rows = Vec::new();
    let mut peaks = Vec::new();
    for r in runs(wall)? {
        let h = r.run(&gm, t_end)?;
        let c = vs_housner(&h, &an);
        match wall {
            Wall::Rigid => {
                onset_check(&mut checks, &r.label(), &c);
                if r.model != Model::AugmentedDrb {
                    peak_checks(&mut checks, &r.label(), &c);
                } else {
                    peak_check(&mut checks, &r.label(), &c);
                    if !o.quick {
                        dt_study(
                            &gm,
                            &an,
                            t_end,
                            (&r, h.peak()),
                            alpha,
                            &mut checks,
                            &mut rows,
                        )?;
                    }
                }
            }
            Wall::Flexible => {}
        }
        rows.push(row(&r, &h, &c, alpha));
        plot = fe_line(plot, &r.label(), &h, alpha);
        peaks.push(h.peak());
    }
    if wall == Wall::Flexible {
        // the text's claim (3): the augmented DRB converges with Newmark and with HHT
        let r = Run {
            dt: augmented_dt()?,
            ..Run::hht(Model::AugmentedDrb, wall, 0.67)
        };
        let h = r.run(&gm, t_end)?;
        let c = vs_housner(&h, &an);
        checks.push(Check::rel(
            format!(
                "{}: peak vs Newmark gamma 1's (converges with both integrators)",
                r.label()
            ),
            h.peak() / alpha,
            peaks[2] / alpha,
            0.15,
            "alpha",
        ));
        rows.push(row(&r, &h, &c, alpha));
        plot = fe_line(plot, &r.label(), &h, alpha);
    }
    Ok(Outcome {
        inputs: inputs(t_end, o.quick),
        checks,
        plot: Some(plot),
        tables: json!({
            "analytical_rigid": {"peak_over_alpha": an.peak_over_alpha(), "first_uplift_s": t_uplift,
                "impacts": an.impacts.len()},
            "runs": rows,
        }),
    })
}
