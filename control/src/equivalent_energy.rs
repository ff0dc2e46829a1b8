//! Energy-based equivalent linear device (Section 3.4.1, Figure 3.9): from the loop of a
//! controlled location, displacement `Delta(t)` against the total force `F(t)` (bearing force
//! plus active control force), the effective stiffness (Eq. 3.10) and the linear viscous
//! damping that dissipates the same energy per cycle at the dominant frequency `Omega` of
//! the ground motion (Eq. 3.11):
//!
//! ```text
//! k_eff = (F+ - F-) / (Delta+ - Delta-)
//! C(Omega) = 4 W_D / (pi Omega (|Delta+| + |Delta-|)^2)
//! ```
//!
//! The loop is the cycle of the peak response: `Delta+` is the extreme displacement of the
//! history (signed so that it is positive after flipping the sign convention), `Delta-` the
//! larger extreme of opposite sign in the half-cycles just before and just after it, `F+` and
//! `F-` the forces at those two instants (the definition of the effective stiffness of
//! isolator tests, ASCE 7 Ch. 17). `W_D = int F dDelta` over that cycle (trapezoidal), from the
//! opposite extreme before the peak to the one after it; when only one of them exists (the
//! peak is in the first or last half-cycle), twice the work of the half-cycle pair there.
//! For `F = k Delta + c Delta'` under `Delta = Delta_0 sin(Omega t)` this returns `k` and `c`.

use crate::error::ControlError;

const OBJECT: &str = "equivalent linear device (Eq. 3.10-3.11)";

/// Equivalent stiffness and damping of one location.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EquivalentLinear {
    /// Effective stiffness `k_eff` (Eq. 3.10).
    pub k_eff: f64,
    /// Linear damping coefficient `C(Omega)` (Eq. 3.11).
    pub c: f64,
    /// Energy `W_D` dissipated over the peak cycle.
    pub w_d: f64,
    /// Peak displacement `Delta+` (signed).
    pub delta_plus: f64,
    /// Extreme displacement of opposite sign `Delta-` (signed).
    pub delta_minus: f64,
    /// Force at `Delta+`.
    pub f_plus: f64,
    /// Force at `Delta-`.
    pub f_minus: f64,
}

/// Work `int F dDelta` over samples `a..=b` (trapezoidal).
fn work(disp: &[f64], force: &[f64], a: usize, b: usize) -> f64 {
    (a..b)
        .map(|k| 0.5 * (force[k] + force[k + 1]) * (disp[k + 1] - disp[k]))
        .sum()
}

/// Index of the largest `-s Delta` in the half-cycle of opposite sign next to the
/// half-cycle holding `peak`, searching in direction `step` (+1 forward, -1 backward).
fn opposite_extreme(disp: &[f64], peak: usize, s: f64, forward: bool) -> Option<usize> {
    let next = |i: usize| -> Option<usize> {
        if forward {
            (i + 1 < disp.len()).then_some(i + 1)
        } else {
            i.checked_sub(1)
        }
    };
    // leave the peak's half-cycle
    let mut i = peak;
    while s * disp[i] > 0.0 {
        i = next(i)?;
    }
    // scan the opposite half-cycle
    let mut best: Option<usize> = None;
    loop {
        if s * disp[i] > 0.0 {
            break;
        }
        if -s * disp[i] > 0.0 && best.is_none_or(|b| -s * disp[i] > -s * disp[b]) {
            best = Some(i);
        }
        match next(i) {
            Some(j) => i = j,
            None => break,
        }
    }
    best
}

/// Eq. 3.10-3.11 from the displacement and total-force histories (same sampling) and the
/// dominant circular frequency `omega > 0` (rad/s, e.g. [`crate::dominant_frequency()`]).
/// Errors on mismatched lengths, non-finite samples, or a history without a cycle (no
/// displacement of both signs).
pub fn equivalent_linear(
    disp: &[f64],
    force: &[f64],
    omega: f64,
) -> Result<EquivalentLinear, ControlError> {
    if disp.len() != force.len() {
        return Err(ControlError::MeasurementLength {
            object: OBJECT,
            what: "force history",
            expected: disp.len(),
            found: force.len(),
        });
    }
    for (what, v) in [("displacement history", disp), ("force history", force)] {
        if let Some(i) = v.iter().position(|x| !x.is_finite()) {
            return Err(ControlError::NonFinite {
                object: OBJECT,
                what,
                row: i,
                col: 0,
            });
        }
    }
    if !(omega > 0.0 && omega.is_finite()) {
        return Err(ControlError::InvalidParameter {
            object: OBJECT,
            name: "dominant frequency Omega",
            value: omega,
            reason: "must be positive and finite",
        });
    }
    let no_cycle = ControlError::InvalidParameter {
        object: OBJECT,
        name: "displacement history",
        value: disp.len() as f64,
        reason: "has no cycle (needs displacements of both signs)",
    };
    let peak = (0..disp.len())
        .max_by(|&a, &b| disp[a].abs().total_cmp(&disp[b].abs()))
        .ok_or(no_cycle.clone())?;
    let s = disp[peak].signum();
    if disp[peak] == 0.0 {
        return Err(no_cycle);
    }
    let before = opposite_extreme(disp, peak, s, false);
    let after = opposite_extreme(disp, peak, s, true);
    let (opp, w_d) = match (before, after) {
        (Some(a), Some(b)) => {
            let o = if -s * disp[a] >= -s * disp[b] { a } else { b };
            (o, work(disp, force, a, b))
        }
        (Some(a), None) => (a, 2.0 * work(disp, force, a, peak)),
        (None, Some(b)) => (b, -2.0 * work(disp, force, peak, b)),
        (None, None) => return Err(no_cycle),
    };
    let (dp, dm) = (disp[peak], disp[opp]);
    let (fp, fm) = (force[peak], force[opp]);
    let span = dp.abs() + dm.abs();
    Ok(EquivalentLinear {
        k_eff: (fp - fm) / (dp - dm),
        c: 4.0 * w_d / (std::f64::consts::PI * omega * span * span),
        w_d,
        delta_plus: dp,
        delta_minus: dm,
        f_plus: fp,
        f_minus: fm,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn harmonic(amp: f64, omega: f64, periods: f64, n_per: usize, phase: f64) -> Vec<(f64, f64)> {
        let dt = 2.0 * PI / omega / n_per as f64;
        let n = (periods * n_per as f64) as usize;
        (0..=n)
            .map(|k| {
                let t = k as f64 * dt;
                (
                    amp * (omega * t + phase).sin(),
                    amp * omega * (omega * t + phase).cos(),
                )
            })
            .collect()
    }

    /// `F = k Delta + c Delta'` under harmonic motion: Eq. 3.10-3.11 return `k` and `c`.
    #[test]
    fn kelvin_voigt_is_recovered() {
        let (k, c, omega) = (5000.0, 250.0, 2.0 * PI * 0.8);
        for (periods, phase) in [(3.0, 0.0), (1.3, 0.4), (4.6, 2.0)] {
            let h = harmonic(0.3, omega, periods, 2000, phase);
            let d: Vec<f64> = h.iter().map(|p| p.0).collect();
            let f: Vec<f64> = h.iter().map(|p| k * p.0 + c * p.1).collect();
            let e = equivalent_linear(&d, &f, omega).unwrap();
            // the sampled peak misses the true one by up to half a step (2000 per period),
            // where the damping force is c Omega^2 Delta_0 dt / 2
            assert!((e.k_eff - k).abs() < 1e-3 * k, "k_eff {}", e.k_eff);
            assert!((e.c - c).abs() < 1e-3 * c, "c {} ({periods} periods)", e.c);
        }
    }

    /// Elastic-perfectly-plastic loop (k, yield dy) under Delta_0 sin(Omega t) after the
    /// first quarter cycle: k_eff = F_y / Delta_0, W_D = 4 F_y (Delta_0 - dy).
    #[test]
    fn elastic_perfectly_plastic_loop() {
        let (k, dy, amp, omega) = (5000.0, 0.06, 0.3, 2.0 * PI);
        let h = harmonic(amp, omega, 3.0, 4000, 0.0);
        let mut f = Vec::with_capacity(h.len());
        let (mut fs, mut prev) = (0.0f64, 0.0);
        for &(d, _) in &h {
            fs = (fs + k * (d - prev)).clamp(-k * dy, k * dy);
            prev = d;
            f.push(fs);
        }
        let d: Vec<f64> = h.iter().map(|p| p.0).collect();
        let e = equivalent_linear(&d, &f, omega).unwrap();
        let fy = k * dy;
        assert!((e.k_eff - fy / amp).abs() < 1e-6 * fy / amp);
        let wd = 4.0 * fy * (amp - dy);
        assert!((e.w_d - wd).abs() < 1e-3 * wd, "{} vs {wd}", e.w_d);
        let c = wd / (PI * omega * amp * amp);
        assert!((e.c - c).abs() < 1e-3 * c);
    }

    #[test]
    fn bad_input_is_a_typed_error() {
        assert!(matches!(
            equivalent_linear(&[0.0, 1.0], &[0.0], 1.0),
            Err(ControlError::MeasurementLength { .. })
        ));
        assert!(matches!(
            equivalent_linear(&[0.0, f64::NAN], &[0.0, 1.0], 1.0),
            Err(ControlError::NonFinite { .. })
        ));
        assert!(matches!(
            equivalent_linear(&[0.0, 1.0, 2.0], &[0.0, 1.0, 2.0], 1.0),
            Err(ControlError::InvalidParameter { .. })
        ));
        assert!(matches!(
            equivalent_linear(&[0.0, 1.0, -1.0], &[0.0, 1.0, -1.0], 0.0),
            Err(ControlError::InvalidParameter { .. })
        ));
    }
}
