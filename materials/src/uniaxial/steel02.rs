//! Giuffre-Menegotto-Pinto steel with isotropic hardening (OpenSees `Steel02`).

use crate::validate::{finite, non_negative, positive, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "Steel02";

/// Branch of the Menegotto-Pinto curve (OpenSees's `kon`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
enum Branch {
    /// Not loaded yet (OpenSees `kon = 0` / `3`).
    Virgin,
    /// Loading towards tension (`kon = 1`).
    Up,
    /// Loading towards compression (`kon = 2`).
    Down,
}

/// History variables and response of one state.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    branch: Branch,
    /// Largest and smallest strain at a reversal so far.
    eps_max: f64,
    eps_min: f64,
    /// Strain of the previous reversal on the opposite side (for the R degradation).
    eps_pl: f64,
    /// Intersection of the elastic and hardening asymptotes of the current branch.
    eps0: f64,
    sig0: f64,
    /// Last reversal point.
    eps_r: f64,
    sig_r: f64,
    eps: f64,
    sig: f64,
    tangent: f64,
    /// Curvature parameter `R` of the current branch (changes only at a reversal).
    r: f64,
    /// `|x|` below which `1 + |x|^R` rounds to exactly 1 on the current branch.
    x_linear: f64,
}

/// Giuffre-Menegotto-Pinto steel with Filippou isotropic hardening, OpenSees
/// `uniaxialMaterial Steel02 Fy E b <R0 cR1 cR2 <a1 a2 a3 a4 <sigInit>>>`
/// (OpenSees defaults `R0 = 15, cR1 = 0.925, cR2 = 0.15, a1 = 0, a2 = 1, a3 = 0, a4 = 1`,
/// `sigInit = 0`). The dissertation's reinforcing steel (Tables 5.1, 5.3).
///
/// Each branch runs from the last reversal point `(eps_r, sig_r)` towards the asymptote
/// intersection `(eps0, sig0)`: with `x = (eps - eps_r)/(eps0 - eps_r)`,
/// `sig* = b x + (1 - b) x / (1 + |x|^R)^(1/R)`, `R = R0 (1 - cR1 xi / (cR2 + xi))` where
/// `xi = |eps_pl - eps0| / epsy`. `a1, a2` shift the compression asymptote and `a3, a4` the
/// tension one with the plastic excursion, as in OpenSees. `strain()` includes the initial
/// strain `sigInit / E`, as OpenSees's `getStrain`.
#[derive(Clone, Debug, PartialEq)]
pub struct Steel02 {
    fy: f64,
    e0: f64,
    b: f64,
    r0: f64,
    c_r1: f64,
    c_r2: f64,
    a: [f64; 4],
    sig_init: f64,
    trial: State,
    committed: State,
}

impl Steel02 {
    /// `Steel02 Fy E b` with OpenSees's default `R0 cR1 cR2` and no isotropic hardening.
    pub fn new(fy: f64, e: f64, b: f64) -> Result<Self, MaterialError> {
        Self::with_transition(fy, e, b, 15.0, 0.925, 0.15)
    }

    /// `Steel02 Fy E b R0 cR1 cR2` without isotropic hardening.
    pub fn with_transition(
        fy: f64,
        e: f64,
        b: f64,
        r0: f64,
        c_r1: f64,
        c_r2: f64,
    ) -> Result<Self, MaterialError> {
        Self::with_isotropic(fy, e, b, r0, c_r1, c_r2, [0.0, 1.0, 0.0, 1.0], 0.0)
    }

    /// Full form `Steel02 Fy E b R0 cR1 cR2 a1 a2 a3 a4 sigInit`.
    #[allow(clippy::too_many_arguments)]
    pub fn with_isotropic(
        fy: f64,
        e: f64,
        b: f64,
        r0: f64,
        c_r1: f64,
        c_r2: f64,
        a: [f64; 4],
        sig_init: f64,
    ) -> Result<Self, MaterialError> {
        let fy = positive(NAME, "Fy", fy)?;
        let e0 = positive(NAME, "E", e)?;
        let b = require(NAME, "b", b, (0.0..1.0).contains(&b), "must lie in [0, 1)")?;
        let r0 = positive(NAME, "R0", r0)?;
        let c_r1 = require(
            NAME,
            "cR1",
            c_r1,
            (0.0..1.0).contains(&c_r1),
            "must lie in [0, 1) so that R stays positive",
        )?;
        let c_r2 = positive(NAME, "cR2", c_r2)?;
        non_negative(NAME, "a1", a[0])?;
        positive(NAME, "a2", a[1])?;
        non_negative(NAME, "a3", a[2])?;
        positive(NAME, "a4", a[3])?;
        let sig_init = finite(NAME, "sigInit", sig_init)?;
        let mut m = Self {
            fy,
            e0,
            b,
            r0,
            c_r1,
            c_r2,
            a,
            sig_init,
            trial: State::virgin(fy / e0, e0),
            committed: State::virgin(fy / e0, e0),
        };
        m.revert_to_start();
        Ok(m)
    }

    fn determine(&self, eps: f64) -> State {
        let c = self.committed;
        let mut t = c;
        t.eps = eps;
        let epsy = self.fy / self.e0;
        let esh = self.b * self.e0;
        let deps = eps - c.eps;
        let mut changed = false;
        if t.branch == Branch::Virgin {
            if deps.abs() < 10.0 * f64::EPSILON {
                t.tangent = self.e0;
                t.sig = self.sig_init;
                return t;
            }
            t.eps_max = epsy;
            t.eps_min = -epsy;
            let (branch, e0, s0) = if deps < 0.0 {
                (Branch::Down, -epsy, -self.fy)
            } else {
                (Branch::Up, epsy, self.fy)
            };
            changed = true;
            t.branch = branch;
            t.eps0 = e0;
            t.sig0 = s0;
            t.eps_pl = e0;
        }
        if t.branch == Branch::Down && deps > 0.0 {
            changed = true;
            t.branch = Branch::Up;
            t.eps_r = c.eps;
            t.sig_r = c.sig;
            t.eps_min = t.eps_min.min(c.eps);
            let d1 = (t.eps_max - t.eps_min) / (2.0 * self.a[3] * epsy);
            let shift = 1.0 + self.a[2] * d1.powf(0.8);
            t.eps0 = (self.fy * shift - esh * epsy * shift - t.sig_r + self.e0 * t.eps_r)
                / (self.e0 - esh);
            t.sig0 = self.fy * shift + esh * (t.eps0 - epsy * shift);
            t.eps_pl = t.eps_max;
        } else if t.branch == Branch::Up && deps < 0.0 {
            changed = true;
            t.branch = Branch::Down;
            t.eps_r = c.eps;
            t.sig_r = c.sig;
            t.eps_max = t.eps_max.max(c.eps);
            let d1 = (t.eps_max - t.eps_min) / (2.0 * self.a[1] * epsy);
            let shift = 1.0 + self.a[0] * d1.powf(0.8);
            t.eps0 = (-self.fy * shift + esh * epsy * shift - t.sig_r + self.e0 * t.eps_r)
                / (self.e0 - esh);
            t.sig0 = -self.fy * shift + esh * (t.eps0 + epsy * shift);
            t.eps_pl = t.eps_min;
        }
        if changed {
            let xi = ((t.eps_pl - t.eps0) / epsy).abs();
            t.r = self.r0 * (1.0 - (self.c_r1 * xi) / (self.c_r2 + xi));
            // |x|^R < e^-37 < 2^-53 there, so 1 + |x|^R == 1 exactly
            t.x_linear = (-37.0 / t.r).exp();
        }
        let x = (eps - t.eps_r) / (t.eps0 - t.eps_r);
        // On the elastic part of a branch 1 + |x|^R rounds to exactly 1: skip both pows
        // (same result, bit for bit)
        let (dum1, dum2) = if x.abs() < t.x_linear {
            (1.0, 1.0)
        } else {
            let dum1 = 1.0 + x.abs().powf(t.r);
            (
                dum1,
                if dum1 == 1.0 {
                    1.0
                } else {
                    dum1.powf(1.0 / t.r)
                },
            )
        };
        let star = self.b * x + (1.0 - self.b) * x / dum2;
        t.sig = star * (t.sig0 - t.sig_r) + t.sig_r;
        let e_star = self.b + (1.0 - self.b) / (dum1 * dum2);
        t.tangent = e_star * (t.sig0 - t.sig_r) / (t.eps0 - t.eps_r);
        t
    }
}

impl State {
    fn virgin(epsy: f64, e0: f64) -> Self {
        Self {
            branch: Branch::Virgin,
            eps_max: epsy,
            eps_min: -epsy,
            eps_pl: 0.0,
            eps0: 0.0,
            sig0: 0.0,
            eps_r: 0.0,
            sig_r: 0.0,
            eps: 0.0,
            sig: 0.0,
            tangent: e0,
            r: 0.0,
            x_linear: 0.0,
        }
    }
}

impl UniaxialMaterial for Steel02 {
    seisfe_kernel::serde_state!(trial, committed);
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        self.trial = self.determine(strain + self.sig_init / self.e0);
        Ok(())
    }
    fn strain(&self) -> f64 {
        self.trial.eps
    }
    fn stress(&self) -> f64 {
        self.trial.sig
    }
    fn tangent(&self) -> f64 {
        self.trial.tangent
    }
    fn initial_tangent(&self) -> f64 {
        self.e0
    }
    fn commit(&mut self) {
        self.committed = self.trial;
    }
    fn revert(&mut self) {
        self.trial = self.committed;
    }
    fn revert_to_start(&mut self) {
        let mut s = State::virgin(self.fy / self.e0, self.e0);
        s.eps = self.sig_init / self.e0;
        s.sig = self.sig_init;
        self.committed = s;
        self.trial = s;
    }
}
