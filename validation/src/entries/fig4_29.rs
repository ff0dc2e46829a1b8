//! Fig. 4.29: rocking of a rigid block under a Type-A pulse with the caption's parameters
//! `a_p / (g tan α) = 1.30`, `ω / p = 5.1`, `α = 0.2` (and the deformable column-foundation of
//! Section 4.2.2 with `w_n / p = 11.9`, `ξ = 0.005`, full-contact impacts, the caption's
//! "analytical model" of the FE comparison).
//!
//! Checks: the analytical rigid-block solver against the independent scipy solutions of the
//! same equation (`reference/rock_sm/out/reference_housner.csv`, 2 x 8 m block, 0.45 g,
//! T_p = 1 s; `reference/rock_drb/out/reference_housner_pulse.csv`, 4 x 12 m block, 0.5 g,
//! T_p = 1.5 s) and their stated peaks and impact counts (`reference/README.md`); and, for
//! the caption case, which fixes only dimensionless numbers, that the response in `θ/α`
//! against `p t` is the same for two block sizes (the similarity the caption relies on).

use crate::reference;
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::motions::pulses::TypeA;
use seisfe::motions::G;
use seisfe::rocking::flexible::{rock_flexible, FlexibleColumn, ImpactMechanism};
use seisfe::rocking::rigid::{rock, BlockState, RigidBlock, RockingResponse};
use seisfe::rocking::RockingOptions;
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig4.29",
        title: "Rigid block under a Type-A pulse (a_p/(g tan a) = 1.30, w/p = 5.1, a = 0.2) vs scipy references",
        status: Status::Exact,
        quick_in_tests: true,
        run,
    }]
}

const ALPHA: f64 = 0.2;
const AP_OVER_UPLIFT: f64 = 1.30;
const W_OVER_P: f64 = 5.1;
const WN_OVER_P: f64 = 11.9;
const XI: f64 = 0.005;

/// The rigid block of half-height `h` with slenderness [`ALPHA`] under the caption's pulse,
/// run to the dimensionless time `tau_end = p t_end`.
fn caption_block(h: f64, tau_end: f64) -> Result<(RigidBlock, RockingResponse), ValidationError> {
    let blk = RigidBlock::new(h * ALPHA.tan(), h)?;
    let p = blk.p();
    let tp = 2.0 * std::f64::consts::PI / (W_OVER_P * p);
    let pulse = TypeA::new(AP_OVER_UPLIFT * G * ALPHA.tan(), tp)?;
    let mut opts = RockingOptions::new(tau_end / p).with_breakpoints(&[tp]);
    opts.output_dt = 0.01 / p;
    let r = rock(&blk, &pulse, &BlockState::at_rest(0.0), &opts)?;
    Ok((blk, r))
}

/// A scipy reference case of `reference/README.md` (sections 2 and 3).
struct RefCase {
    name: &'static str,
    file: &'static str,
    /// Block half-width and half-height (m).
    b: f64,
    h: f64,
    /// Pulse amplitude (g) and period (s).
    ap_g: f64,
    tp: f64,
    /// Stated peak |θ|/α and number of impacts.
    peak: f64,
    impacts: usize,
}

/// Our run of a scipy reference case: `(max |θ - θ_ref|, peak |θ|/α, impacts)`.
fn against_reference(
    file: &str,
    b: f64,
    h: f64,
    ap_g: f64,
    tp: f64,
) -> Result<(f64, f64, usize), ValidationError> {
    let (header, rows) = reference::csv(file)?;
    let col = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| ValidationError::Reference {
                file: file.to_string(),
                message: format!("no column `{name}`"),
            })
    };
    let (it, ith) = (col("time")?, col("theta")?);
    let t_end = rows.last().map(|r| r[it]).unwrap_or(0.0);
    let blk = RigidBlock::new(b, h)?;
    let pulse = TypeA::new(ap_g * G, tp)?;
    let mut opts = RockingOptions::new(t_end).with_breakpoints(&[tp]);
    opts.output_dt = rows[1][it] - rows[0][it];
    let r = rock(&blk, &pulse, &BlockState::at_rest(0.0), &opts)?;
    let n = r.theta.len().min(rows.len());
    let max_diff = (0..n)
        .map(|k| (r.theta[k] - rows[k][ith]).abs())
        .fold(0.0f64, f64::max);
    Ok((max_diff, r.peak_over_alpha(), r.impacts.len()))
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let mut checks = Vec::new();
    let mut tables = serde_json::Map::new();

    // the scipy references (reference/README.md sections 2 and 3)
    let cases = [
        RefCase {
            name: "rock_sm",
            file: "reference/rock_sm/out/reference_housner.csv",
            b: 1.0,
            h: 4.0,
            ap_g: 0.45,
            tp: 1.0,
            peak: 0.4946,
            impacts: 8,
        },
        RefCase {
            name: "rock_drb",
            file: "reference/rock_drb/out/reference_housner_pulse.csv",
            b: 2.0,
            h: 6.0,
            ap_g: 0.5,
            tp: 1.5,
            peak: 0.4354,
            impacts: 9,
        },
    ];
    for c in &cases {
        let (name, peak_ref, impacts_ref) = (c.name, c.peak, c.impacts);
        let (diff, peak, impacts) = against_reference(c.file, c.b, c.h, c.ap_g, c.tp)?;
        checks.push(Check::at_most(
            format!("{name} pulse: max |theta - theta_scipy| over the record"),
            diff,
            1e-8,
            "rad",
        ));
        checks.push(Check::abs(
            format!("{name} pulse: peak |theta| / alpha vs README (4 digits)"),
            peak,
            peak_ref,
            5e-5,
            "-",
        ));
        checks.push(Check::abs(
            format!("{name} pulse: number of impacts vs README"),
            impacts as f64,
            impacts_ref as f64,
            0.0,
            "-",
        ));
        tables.insert(
            name.into(),
            json!({"max_abs_diff_rad": diff, "peak_over_alpha": peak, "impacts": impacts}),
        );
    }

    // the caption case in dimensionless form, for two block sizes
    let tau_end = if opts.quick { 30.0 } else { 60.0 };
    let (blk, r) = caption_block(4.0, tau_end)?;
    let (_, r4) = caption_block(16.0, tau_end)?;
    let n = r.theta.len().min(r4.theta.len());
    let similarity = (0..n)
        .map(|k| (r.theta[k] - r4.theta[k]).abs() / ALPHA)
        .fold(0.0f64, f64::max);
    checks.push(Check::at_most(
        "caption case: max |theta/alpha (h = 4 m) - theta/alpha (h = 16 m)| at equal p t",
        similarity,
        1e-7,
        "-",
    ));
    let p = blk.p();
    let rigid_pts: Vec<(f64, f64)> =
        r.t.iter()
            .zip(&r.theta)
            .map(|(t, th)| (p * t, th / ALPHA))
            .collect();

    // the deformable column-foundation as the caption's analytical model: a block-shaped
    // column (m_b = 0, I_bc = m R^2 / 3, so that I_o = 4/3 m R^2) with w_n / p = 11.9
    let (b, h) = (blk.b(), blk.h());
    let col = FlexibleColumn::new(1.0, 0.0, (b * b + h * h) / 3.0, h, b, WN_OVER_P * p, XI)?;
    let tp = 2.0 * std::f64::consts::PI / (W_OVER_P * p);
    let pulse = TypeA::new(AP_OVER_UPLIFT * G * ALPHA.tan(), tp)?;
    let mut fopts = RockingOptions::new(tau_end / p).with_breakpoints(&[tp]);
    fopts.output_dt = 0.01 / p;
    let f = rock_flexible(&col, ImpactMechanism::FullContact, &pulse, &fopts)?;
    let flex_pts: Vec<(f64, f64)> =
        f.t.iter()
            .zip(&f.y)
            .map(|(t, y)| (p * t, y[0] / f.alpha))
            .collect();
    tables.insert(
        "caption_case".into(),
        json!({"rigid_peak_over_alpha": r.peak_over_alpha(), "rigid_peak_p_t": p * r.peak().1,
               "rigid_impacts": r.impacts.len(), "rigid_overturned": r.overturned.is_some(),
               "flexible_peak_over_alpha": f.peak_over_alpha(), "flexible_impacts": f.impacts.len(),
               "flexible_overturned": f.overturned.is_some()}),
    );
    let plot = Plot::new(
        "Fig. 4.29: Type-A pulse, a_p/(g tan a) = 1.30, w/p = 5.1, a = 0.2",
        "p t",
        "theta / alpha",
    )
    .line("rigid block (Housner)", rigid_pts)
    .line(
        "deformable column, w_n/p = 11.9, xi = 0.005 (full contact)",
        flex_pts,
    );
    Ok(Outcome {
        inputs: json!({
            "caption": {"ap_over_g_tan_alpha": AP_OVER_UPLIFT, "w_over_p": W_OVER_P, "alpha": ALPHA,
                        "wn_over_p": WN_OVER_P, "xi": XI},
            "block": "half-height h = 4 m (and 16 m for the similarity check), b = h tan(alpha); the caption fixes only dimensionless numbers",
            "deformable": "FlexibleColumn m = 1, m_b = 0, I_bc = m R^2/3, H = h, b = h tan(alpha), full-contact impacts",
            "references": ["reference/rock_sm/out/reference_housner.csv", "reference/rock_drb/out/reference_housner_pulse.csv"],
            "solver": "event-driven Dormand-Prince, rtol 1e-10, atol 1e-12",
        }),
        checks,
        plot: Some(plot),
        tables: serde_json::Value::Object(tables),
    })
}
