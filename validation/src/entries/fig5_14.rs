//! Figs. 5.13-5.15: the 9-story rocking wall on two ZeroLengthImpactRocking elements (one
//! per pivot) and the rotational spring at the base centre (Fig. 5.13), `r = 0.9`,
//! `C_p = 850` k-in/(rad s), Newmark `γ = 1`, `dt` = 5 ms, under El Centro
//! Array #12, 140 x 5: rotation, angular velocity and the impact forces of both pivots,
//! rigid (`E_b = 30e7`, Fig. 5.14) against the analytical rigid block, and flexible (the
//! fiber wall, Fig. 5.15) against the rigid one.
//!
//! Checks, rigid: every impact activated acts through `θ = 0` (tabulated for every run as
//! `impacts_through_theta_0`), the onset of rocking as the analytical block (0.05 s) and the
//! peak within 15 % (the text: "match well"); the history's error up to the analytical peak is
//! reported (38 % of the peak with `r = 0.9`: the element's point-mass `E_ini` and `r` below
//! Housner's 0.95 dissipate more per impact than the block). Flexible
//! (the text: "the rocking period becomes larger while the impact force becomes smaller"):
//! the mean duration of the half cycles above 0.01 α longer than the rigid wall's, the mean
//! peak force of the impacts smaller than the rigid wall's. By Eq. 4.33 an impact's peak
//! force is `m g / 2 + C_p |θ̇_i|`, so it can only fall with the impact velocity. The full
//! form adds a row with `θ̇_min = 0.1` rad/s (the text gives none; 0.01 is fig4.36's).
//!
//! Finding (fig5.15): with the element's first form the flexible wall reached only 0.073 α
//! (20 activations, all on one pivot, mean half cycle 1.24 s against 2.92 s rigid): its
//! base rotation rate (0.010-0.054 rad/s; the wall's deformation rotation 1-3e-3 rad against
//! a rocking rotation of 2e-4-1.5e-3 rad) activated impacts at `|θ| < θ_i`, the moment of
//! fixed sign reversed the motion before `θ = 0` and held the wall on that side for up to
//! 1.7 s (until `|θ| > 1.1 θ_i`). The element's `θ` already is the rocking rotation of the
//! base relative to the ground (the spring's), not the wall's deformation. Two changes to
//! the element, neither of which alters a rigid run (fig5.14, fig4.36 identical): release
//! when the body turns back inside `θ_i` (the first phenomenon of Eq. 4.35; peak 0.744 α,
//! but 52 activations of which 7 reach `θ = 0`, mean half cycle 2.54 s), and activation only
//! when the approach faster than `θ̇_min` held at the previous step too (the base rate's
//! one-step spikes): 20 activations, 7 reaching `θ = 0`, peak 0.727 α, mean half cycle
//! 3.29 s (longer than rigid, as the text says), mean impact peak 0.85 of the rigid one's.

use super::common::{
    fe_line, housner_line, inputs, onset_check, pair_entry, peak_check, row, vs_housner,
};
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot};
use seisfe::models::rocking_wall::{
    block, half_sizes, housner, mass, record, Model, Run, Wall, G_IN,
};
use seisfe::rocking::fe::FeHistory;
use serde_json::json;

/// Restitution factor and `C_p` of Section 5.3.
const R: f64 = 0.9;
const CP: f64 = 850.0;
/// `θ̇_min` (not given for the wall; the fig4.36 value), and the larger one of the
/// sensitivity rows.
const THETADOT_MIN: f64 = 0.01;
const THETADOT_MIN_SENSITIVITY: f64 = 0.1;
/// Newmark's `γ` (not given; without a damper the spring's stiff pre-uplift branch rings
/// under average acceleration: 8.8 % of the analytical peak with `γ = 0.6`, 88 % with 1).
const GAMMA: f64 = 1.0;

/// The entries of this module.
pub(super) fn entries() -> Vec<Entry> {
    ["fig5.14", "fig5.15"].map(entry).into()
}

/// The entry of `fig5.14` (rigid) or `fig5.15` (flexible).
fn entry(id: &'static str) -> Entry {
    pair_entry(
        id,
        (
            "fig5.14",
            "Rigid 9-story rocking wall on ZeroLengthImpactRocking (r 0.9, Cp 850), El Centro #12 x 5, vs analytical block",
            run14,
        ),
        (
            "Flexible (fiber) 9-story rocking wall on ZeroLengthImpactRocking (r 0.9, Cp 850), El Centro #12 x 5, vs rigid",
            run15,
        ),
    )
}

fn run14(o: &RunOptions) -> Result<Outcome, ValidationError> {
    compare("fig5.14", o)
}

fn run15(o: &RunOptions) -> Result<Outcome, ValidationError> {
    compare("fig5.15", o)
}

/// Quick form of the flexible wall (s).
const QUICK_FLEX_T: f64 = 12.0;

/// Impact forces `(right, left)` of both pivots at each step: `|M| / (2 b)`.
fn impact_forces(h: &FeHistory) -> Vec<(f64, f64)> {
    let two_b = 2.0 * half_sizes().0;
    h.interface_force
        .iter()
        .zip(&h.recorded_force)
        .map(|(r, l)| {
            let m = |v: &[f64]| v.first().map_or(0.0, |m| m.abs() / two_b);
            (m(r), m(l))
        })
        .collect()
}

/// The peak force of every impact (a run of steps with a non-zero force) of either pivot.
fn impact_peaks(forces: &[(f64, f64)]) -> Vec<f64> {
    let mut out = Vec::new();
    for side in [0, 1] {
        let mut current = 0.0f64;
        for f in forces {
            let f = if side == 0 { f.0 } else { f.1 };
            if f > 0.0 {
                current = current.max(f);
            } else if current > 0.0 {
                out.push(current);
                current = 0.0;
            }
        }
        if current > 0.0 {
            out.push(current);
        }
    }
    out
}

/// How many impacts (runs of steps with a non-zero force on either pivot) act while `θ`
/// passes through 0 (the real impacts), and how many there are.
fn impacts_through_zero(h: &FeHistory) -> (usize, usize) {
    let forces = impact_forces(h);
    let (mut real, mut all) = (0, 0);
    for side in [0, 1] {
        let active: Vec<bool> = forces
            .iter()
            .map(|f| if side == 0 { f.0 } else { f.1 } > 0.0)
            .collect();
        let mut k = 0;
        while k < active.len() {
            if !active[k] {
                k += 1;
                continue;
            }
            let start = k;
            while k < active.len() && active[k] {
                k += 1;
            }
            // up to the step that released it
            let end = k.min(active.len() - 1);
            all += 1;
            if h.theta[start..=end]
                .iter()
                .any(|x| x * h.theta[start] < 0.0)
            {
                real += 1;
            }
        }
    }
    (real, all)
}

/// Mean duration of the half cycles (between sign changes of `θ`) whose amplitude exceeds
/// `amplitude`, and their count.
fn mean_half_cycle(h: &FeHistory, amplitude: f64) -> (f64, usize) {
    let mut start: Option<f64> = None;
    let mut excursion = 0.0f64;
    let (mut sum, mut n) = (0.0, 0);
    for w in h.t.windows(2).zip(h.theta.windows(2)) {
        let ((_, t1), th) = ((w.0[0], w.0[1]), w.1);
        excursion = excursion.max(th[1].abs());
        if th[0] * th[1] < 0.0 {
            // the crossing by linear interpolation
            let tc = t1 - (t1 - w.0[0]) * th[1] / (th[1] - th[0]);
            if let Some(s) = start {
                if excursion > amplitude {
                    sum += tc - s;
                    n += 1;
                }
            }
            start = Some(tc);
            excursion = 0.0;
        }
    }
    (if n > 0 { sum / n as f64 } else { f64::NAN }, n)
}

fn compare(id: &str, o: &RunOptions) -> Result<Outcome, ValidationError> {
    let gm = record()?;
    let flexible = id == "fig5.15";
    let t_end = match (o.quick, flexible) {
        (false, _) => gm.duration(),
        (true, false) => gm.duration(),
        (true, true) => QUICK_FLEX_T,
    };
    let an = housner(&gm, t_end)?;
    let alpha = block()?.slenderness();
    let t_uplift = an.uplifts.first().map_or(t_end, |u| u.t);
    let rigid = Run::newmark(Model::Impact(R, CP, THETADOT_MIN), Wall::Rigid, GAMMA);
    let h_rigid = rigid.run(&gm, t_end)?;
    let c_rigid = vs_housner(&h_rigid, &an);
    let mut checks = Vec::new();
    let mut plot = Plot::new(
        &format!("{id}: 9-story wall on ZeroLengthImpactRocking, El Centro #12 140 x 5"),
        "time (s)",
        "theta / alpha; impact force / W",
    );
    let weight = mass() * G_IN;
    let force_line = |plot: Plot, label: &str, h: &FeHistory| {
        let f = impact_forces(h);
        let right =
            h.t.iter()
                .zip(&f)
                .map(|(&t, f)| (t, f.0 / weight))
                .collect();
        let left =
            h.t.iter()
                .zip(&f)
                .map(|(&t, f)| (t, -f.1 / weight))
                .collect();
        plot.line(&format!("{label}: right pivot force / W"), right)
            .line(&format!("{label}: -(left pivot force) / W"), left)
    };
    // (largest force on the right and left pivots, mean of the impacts' peak forces, impacts)
    let peak_force = |h: &FeHistory| {
        let f = impact_forces(h);
        let (r, l) = f
            .iter()
            .fold((0.0f64, 0.0f64), |m, f| (m.0.max(f.0), m.1.max(f.1)));
        let peaks = impact_peaks(&f);
        let mean = peaks.iter().sum::<f64>() / peaks.len().max(1) as f64;
        (r, l, mean, peaks.len())
    };
    let amp = 0.01 * alpha;
    let (half_rigid, n_rigid) = mean_half_cycle(&h_rigid, amp);
    let f_rigid = peak_force(&h_rigid);
    let real_rigid = impacts_through_zero(&h_rigid);
    let mut rows = vec![json!({"row": row(&rigid, &h_rigid, &c_rigid, alpha),
        "peak_impact_force_kip": {"right": f_rigid.0, "left": f_rigid.1}, "mean_impact_peak_kip": f_rigid.2, "impacts": f_rigid.3,
        "impacts_through_theta_0": real_rigid.0,
        "mean_half_cycle_s": half_rigid, "half_cycles": n_rigid})];
    if flexible {
        let flex = Run::newmark(Model::Impact(R, CP, THETADOT_MIN), Wall::Flexible, GAMMA);
        let h = flex.run(&gm, t_end)?;
        let c = vs_housner(&h, &an);
        let (half, n) = mean_half_cycle(&h, amp);
        let f = peak_force(&h);
        checks.push(Check::at_most(
            "rigid / flexible mean half-cycle duration above 0.01 alpha (claim: flexible rocks with a longer period)",
            half_rigid / half,
            1.0,
            "-",
        ));
        checks.push(Check::at_most(
            "flexible / rigid mean peak force of the impacts (claim: smaller)",
            f.2 / f_rigid.2,
            1.0,
            "-",
        ));
        rows.push(json!({"row": row(&flex, &h, &c, alpha),
            "peak_impact_force_kip": {"right": f.0, "left": f.1}, "mean_impact_peak_kip": f.2, "impacts": f.3,
            "impacts_through_theta_0": impacts_through_zero(&h).0,
            "mean_half_cycle_s": half, "half_cycles": n}));
        plot = fe_line(plot, "rigid", &h_rigid, alpha);
        plot = fe_line(plot, "flexible", &h, alpha);
        plot = force_line(plot, "flexible", &h);
    } else {
        // a rigid body approaches every impact it activates and passes through it
        checks.push(Check::abs(
            "rigid: impacts whose force acts through theta = 0 / impacts activated",
            real_rigid.0 as f64 / real_rigid.1.max(1) as f64,
            1.0,
            0.0,
            "-",
        ));
        onset_check(&mut checks, &rigid.label(), &c_rigid);
        peak_check(&mut checks, &rigid.label(), &c_rigid);
        plot = housner_line(plot, &an);
        plot = fe_line(plot, "impact model", &h_rigid, alpha);
        plot = force_line(plot, "rigid", &h_rigid);
    }
    // sensitivity to θ̇_min (reported): the flexible wall's base vibrates faster than 0.01 rad/s
    if !o.quick {
        let walls: &[Wall] = if flexible {
            &[Wall::Flexible]
        } else {
            &[Wall::Rigid]
        };
        for &wall in walls {
            let r = Run::newmark(Model::Impact(R, CP, THETADOT_MIN_SENSITIVITY), wall, GAMMA);
            let h = r.run(&gm, t_end)?;
            let c = vs_housner(&h, &an);
            let (half, n) = mean_half_cycle(&h, amp);
            let f = peak_force(&h);
            rows.push(json!({"row": row(&r, &h, &c, alpha),
                "peak_impact_force_kip": {"right": f.0, "left": f.1}, "mean_impact_peak_kip": f.2, "impacts": f.3,
                "impacts_through_theta_0": impacts_through_zero(&h).0,
                "mean_half_cycle_s": half, "half_cycles": n, "sensitivity": true}));
        }
    }
    let (an_half, an_n) = {
        let h = FeHistory {
            t: an.t.clone(),
            theta: an.theta.clone(),
            ..FeHistory::default()
        };
        mean_half_cycle(&h, amp)
    };
    Ok(Outcome {
        inputs: inputs(t_end, o.quick),
        checks,
        plot: Some(plot),
        tables: json!({
            "analytical_rigid": {"peak_over_alpha": an.peak_over_alpha(), "first_uplift_s": t_uplift,
                "impacts": an.impacts.len(), "mean_half_cycle_s": an_half, "half_cycles": an_n},
            "wall_weight_kip": weight,
            "runs": rows,
        }),
    })
}
