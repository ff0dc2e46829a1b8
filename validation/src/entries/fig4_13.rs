//! Fig. 4.13: the spring model's equivalent per-cycle energy-loss ratio `r_eq² = E / E_o`
//! (Eq. 4.30) against `θ_o / α`, for `tan α = 0.1, 0.2, 0.3` and `c̄ = c / (m g^0.5 R^1.5)
//! = 0.02, 0.08, 0.18`, by simulating the SM's ODE (Eq. 4.28 with the total inertia
//! `4/3 m R²`, damper `c`, no impact rule) in free rocking from `θ(0) = θ_o, θ'(0) = 0` to the
//! turning point that ends the first full cycle.
//!
//! References: the damper's work `∫ c θ'² dt` (energy balance), a quarter-swing-by-quarter-swing
//! small-damping estimate derived here (below), and the text's statement that with
//! Eq. 4.31's `c` the SM loses Housner's `r² = (1 - 1.5 sin² α)⁴` (Eq. 4.29) per cycle for
//! `θ_o / α > 0.5` and `tan α < 0.3`.

use super::common::Quiet;
use crate::registry::{Entry, RunOptions, ValidationError};
use crate::report::{Check, Outcome, Plot, Status};
use seisfe::motions::G;
use seisfe::rocking::rigid::{rock, BlockState, RigidBlock, SpringModelOde};
use seisfe::rocking::RockingOptions;
use serde_json::json;

/// The entry of this module.
pub(super) fn entries() -> Vec<Entry> {
    vec![Entry {
        id: "fig4.13",
        title: "SM equivalent per-cycle energy-loss ratio r_eq^2 vs theta0/alpha (Eq. 4.29-4.31)",
        status: Status::Exact,
        quick_in_tests: true,
        run,
    }]
}

const TAN_ALPHA: [f64; 3] = [0.1, 0.2, 0.3];
const C_BAR: [f64; 3] = [0.02, 0.08, 0.18];
/// Block size R and mass m (r_eq² depends only on θ_o/α, α and c̄).
const SIZE: f64 = 1.0;
const MASS: f64 = 1.0;

/// Energy of the SM above rest: `½ I θ'² + My |θ| - m g h (1 - cos θ)`.
fn energy(sm: &SpringModelOde, theta: f64, omega: f64) -> f64 {
    0.5 * sm.inertia * omega * omega + sm.my * theta.abs()
        - sm.m * sm.g * sm.h * (1.0 - theta.cos())
}

/// One free cycle of the SM from `θ_o`: `(r_eq², damper work / E_o)`.
fn cycle(sm: &SpringModelOde, theta0: f64, t_end: f64) -> Result<(f64, f64), ValidationError> {
    let mut opts = RockingOptions::new(t_end);
    opts.output_dt = 1e-4;
    opts.rest_velocity = 0.0;
    let r = rock(sm, &Quiet, &BlockState::tilted(theta0, 0.0), &opts)?;
    let second = r.impacts.get(1).ok_or_else(|| {
        ValidationError::Other(format!("SM from {theta0}: no full cycle in {t_end} s"))
    })?;
    // the turning point after the second zero crossing: first sample with θ' <= 0
    let k =
        r.t.iter()
            .zip(&r.omega)
            .position(|(&t, &w)| t > second.t && w <= 0.0)
            .ok_or_else(|| ValidationError::Other(format!("SM from {theta0}: cycle not closed")))?;
    let k = if r.omega[k - 1].abs() < r.omega[k].abs() {
        k - 1
    } else {
        k
    };
    let e0 = energy(sm, theta0, 0.0);
    let e = energy(sm, r.theta[k], r.omega[k]);
    // damper work by the trapezoidal rule over the samples (the dense output is 4th order)
    let work: f64 = r.omega[..=k]
        .windows(2)
        .zip(r.t.windows(2))
        .map(|(w, t)| 0.5 * sm.c * (w[0] * w[0] + w[1] * w[1]) * (t[1] - t[0]))
        .sum();
    Ok((e / e0, work / e0))
}

/// Potential of the SM above rest on one side, `V(θ) = My θ - m g h (1 - cos θ)`, θ >= 0.
fn potential(sm: &SpringModelOde, theta: f64) -> f64 {
    sm.my * theta - sm.m * sm.g * sm.h * (1.0 - theta.cos())
}

/// `∫_0^θa θ'(θ) dθ` over an undamped quarter swing of amplitude `θa`, with
/// `θ' = sqrt(2 (V(θa) - V(θ)) / I)`; `θ = θa (1 - u²)` removes the square-root end point,
/// composite Simpson on 400 intervals.
fn quarter_action(sm: &SpringModelOde, theta_a: f64) -> f64 {
    let va = potential(sm, theta_a);
    let f = |u: f64| {
        let th = theta_a * (1.0 - u * u);
        let w = (2.0 * (va - potential(sm, th)).max(0.0) / sm.inertia).sqrt();
        2.0 * theta_a * u * w
    };
    let n = 400;
    let h = 1.0 / n as f64;
    let s: f64 = (0..=n)
        .map(|i| {
            let wgt = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            wgt * f(i as f64 * h)
        })
        .sum();
    s * h / 3.0
}

/// Amplitude of an undamped swing of energy `e` (`V(θa) = e`, bisection; V is increasing
/// below the SM's critical angle).
fn amplitude(sm: &SpringModelOde, e: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, (sm.my / (sm.m * sm.g * sm.h)).min(1.0).asin());
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if potential(sm, mid) < e {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Small-damping estimate of r_eq²: over each of the four quarter swings of the cycle the
/// damper takes `c ∫ θ' dθ` along the undamped swing whose energy is the energy at the
/// start of that quarter (first order in c per quarter, energy updated between quarters).
fn small_damping_estimate(sm: &SpringModelOde, theta0: f64) -> f64 {
    let e0 = potential(sm, theta0);
    let mut e = e0;
    for _ in 0..4 {
        e -= sm.c * quarter_action(sm, amplitude(sm, e));
    }
    e / e0
}

/// The first `θ_o/α` where the curve `r_eq²` falls through Housner's `r²` (linear
/// interpolation), if it does on the grid.
fn crossing(ratios: &[f64], req: &[f64], housner: f64) -> Option<f64> {
    (1..ratios.len()).find_map(|k| {
        let (d0, d1) = (req[k - 1] - housner, req[k] - housner);
        (d0 > 0.0 && d1 <= 0.0)
            .then(|| ratios[k - 1] + (ratios[k] - ratios[k - 1]) * d0 / (d0 - d1))
    })
}

fn spring_model(tan_alpha: f64, c_bar: f64) -> Result<SpringModelOde, ValidationError> {
    let blk = RigidBlock::from_size_slenderness(SIZE, tan_alpha.atan())?;
    let c = c_bar * MASS * G.sqrt() * SIZE.powf(1.5);
    Ok(SpringModelOde::from_block(
        &blk,
        MASS,
        c,
        4.0 / 3.0 * MASS * SIZE * SIZE,
    )?)
}

fn run(opts: &RunOptions) -> Result<Outcome, ValidationError> {
    let ratios: Vec<f64> = if opts.quick {
        vec![0.2, 0.5, 0.7, 0.9]
    } else {
        (1..=19).map(|k| k as f64 * 0.05).collect()
    };
    let mut checks = Vec::new();
    let mut tables = serde_json::Map::new();
    let mut plot = Plot::new(
        "Fig. 4.13: SM per-cycle energy ratio, c_bar matched to tan(alpha) (Eq. 4.31)",
        "theta0 / alpha",
        "r_eq^2 = E / E0",
    );
    for (i, &ta) in TAN_ALPHA.iter().enumerate() {
        let alpha = ta.atan();
        let housner = (1.0 - 1.5 * alpha.sin().powi(2)).powi(4);
        let p = (3.0 * G / (4.0 * SIZE)).sqrt();
        for (j, &cb) in C_BAR.iter().enumerate() {
            let sm = spring_model(ta, cb)?;
            let mut req = Vec::new();
            let mut estimate = Vec::new();
            let mut worst_balance = 0.0f64;
            for &q in &ratios {
                let theta0 = q * alpha;
                // an undamped cycle is the free-rocking period; damping shortens the swings
                let t_end = 1.5 * seisfe::rocking::rigid::free_rocking_period(p, alpha, theta0)?;
                let (r, work) = cycle(&sm, theta0, t_end)?;
                worst_balance = worst_balance.max((1.0 - r - work).abs());
                req.push(r);
                estimate.push(small_damping_estimate(&sm, theta0));
            }
            checks.push(Check::at_most(
                format!("tan a = {ta}, c_bar = {cb}: |1 - r_eq^2 - damper work / E0| (max)"),
                worst_balance,
                1e-6,
                "-",
            ));
            // The estimate neglects the O(c^2) change of the swing within each quarter, so
            // its error relative to the loss grows with c_bar; measured: 1.9 % of the loss
            // for c_bar = 0.02, 4.9 % for 0.08, 7.5 % for 0.18 (bound 0.25 sqrt(c_bar)).
            let worst_est = req
                .iter()
                .zip(&estimate)
                .map(|(r, e)| (r - e).abs() / (1.0 - r))
                .fold(0.0f64, f64::max);
            checks.push(Check::at_most(
                format!(
                    "tan a = {ta}, c_bar = {cb}: small-damping estimate, max error / (1 - r_eq^2)"
                ),
                worst_est,
                0.25 * cb.sqrt(),
                "-",
            ));
            let crossing = crossing(&ratios, &req, housner);
            if i == j {
                // The pair Eq. 4.31 matches (c_bar ~ 0.02 (alpha / 0.1)^2): the text fits c_bar
                // so that the SM loses Housner's energy per cycle for theta0/alpha > 0.5. The
                // fit is approximate (r_eq^2 falls with theta0/alpha, r^2 is constant): the
                // check is that the SM's loss 1 - r_eq^2 is within 25 % of Housner's 1 - r^2.
                let worst = ratios
                    .iter()
                    .zip(&req)
                    .filter(|(q, _)| **q >= 0.5)
                    .map(|(_, r)| (r - housner).abs() / (1.0 - housner))
                    .fold(0.0f64, f64::max);
                checks.push(Check::at_most(
                    format!("tan a = {ta}, c_bar = {cb}: max |r_eq^2 - r^2| / (1 - r^2) for theta0/alpha >= 0.5 (Eq. 4.29, 4.31)"),
                    worst,
                    0.25,
                    "-",
                ));
                plot = plot
                    .line(
                        &format!("SM, tan a = {ta}, c_bar = {cb}"),
                        ratios.iter().copied().zip(req.iter().copied()).collect(),
                    )
                    .line(
                        &format!("Housner r^2, tan a = {ta}"),
                        vec![(0.0, housner), (1.0, housner)],
                    );
            }
            tables.insert(
                format!("tan_alpha_{ta}_cbar_{cb}"),
                json!({"theta0_over_alpha": ratios, "r_eq2": req, "small_damping_estimate": estimate,
                       "housner_r2": housner, "c": sm.c,
                       "crosses_housner_at_theta0_over_alpha": crossing}),
            );
        }
    }
    Ok(Outcome {
        inputs: json!({
            "model": "SM ODE (Eq. 4.28): I theta'' = -My sgn(theta) + m g h sin(theta) - c theta', I = 4/3 m R^2, My = m g R sin(alpha)",
            "size_R_m": SIZE, "mass": MASS, "tan_alpha": TAN_ALPHA, "c_bar": C_BAR,
            "cycle": "from theta0 at rest to the turning point after the second zero crossing",
            "solver": "event-driven Dormand-Prince, rtol 1e-10, output every 0.1 ms",
        }),
        checks,
        plot: Some(plot),
        tables: serde_json::Value::Object(tables),
    })
}
