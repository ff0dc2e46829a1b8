//! Menegotto-Pinto steel with Filippou's isotropic hardening and asymmetric yield (OpenSees
//! `SteelMPF`, Kolozvari, Orakcal and Wallace 2015).

use super::committed::Committed;
use crate::validate::{non_negative, positive, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "SteelMPF";

/// One Menegotto-Pinto curve in a side's own orientation (negative side mirrored): from the
/// reversal point `(er, sigr)` toward the asymptote intersection `(e0, sig0)` with exponent `r`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Curve {
    er: f64,
    sigr: f64,
    e0: f64,
    sig0: f64,
    r: f64,
}

impl Curve {
    /// Stress and tangent at `e` with hardening ratio `b`:
    /// `σ* = b ε* + (1 - b) ε* / (1 + ε*^R)^(1/R)`, `ε* = (ε - εr) / (ε0 - εr)`.
    fn eval(&self, e: f64, b: f64) -> (f64, f64) {
        let est = (e - self.er) / (self.e0 - self.er);
        let (sigst, inner) = menegotto_pinto(est, self.r, b);
        let sig = self.sigr + sigst * (self.sig0 - self.sigr);
        let tangent = ((self.sig0 - self.sigr) / (self.e0 - self.er)) * inner;
        (sig, tangent)
    }
}

/// Normalized Menegotto-Pinto stress `σ*` and its derivative `dσ*/dε*`.
fn menegotto_pinto(est: f64, r: f64, b: f64) -> (f64, f64) {
    let er = est.powf(r);
    let one_plus = 1.0 + er;
    let c = (1.0 - b) / one_plus.powf(1.0 / r);
    (b * est + c * est, b + c * (1.0 - er / one_plus))
}

/// History of one side (in its own orientation): the current curve toward it, the one before
/// (OpenSees's `...twoprev`), whether the current reversal left that previous curve (`out`),
/// and the extreme reversal strain on the other side (`...maxmax`, mirrored).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Side {
    cur: Curve,
    prev: Curve,
    out: bool,
    extreme: f64,
}

/// History and response of one state.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    /// Loading direction of the last step (1, -1; 0 before the first loading).
    inc: i8,
    /// Number of half cycles (`nloop`).
    nloop: u32,
    side: [Side; 2],
    strain: f64,
    stress: f64,
    tangent: f64,
}

/// OpenSees `uniaxialMaterial SteelMPF fyp fyn E0 bp bn R0 cR1 cR2 <a1 a2 a3 a4>`: the
/// Menegotto and Pinto (1973) curve `σ* = b ε* + (1 - b) ε* / (1 + ε*^R)^(1/R)` between
/// successive reversal points and the asymptote intersections, with `R = R0 - cR1 R0 ξ / (cR2 +
/// ξ)` (Filippou et al. 1983; `ξ` the normalized plastic excursion, `R` never increasing), yield
/// strengths `fyp`, `fyn > 0` and hardening ratios `bp`, `bn` per direction, and Filippou's
/// isotropic shift of the yield asymptote `σ_st = fy a1 (|ε_max| / ε_y - a2)` for compression
/// (`a3, a4` for tension; defaults `0, 1, 0, 1`: none). A reversal curve that would cross the
/// previous one continues on it (the memory rule of OpenSees's implementation).
#[derive(Clone, Debug, PartialEq)]
pub struct SteelMPF {
    fy: [f64; 2],
    ey: [f64; 2],
    e0: f64,
    b: [f64; 2],
    r0: f64,
    /// `cR1 R0` and `cR2`.
    a1: f64,
    a2: f64,
    /// Isotropic hardening `(coefficient, threshold)` of the curve toward each side: `(a3, a4)`
    /// toward positive, `(a1, a2)` toward negative (OpenSees's `a5 a6` and `a3 a4`).
    iso: [(f64, f64); 2],
    state: Committed<State>,
}

impl SteelMPF {
    /// Without isotropic hardening.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        fyp: f64,
        fyn: f64,
        e0: f64,
        bp: f64,
        bn: f64,
        r0: f64,
        cr1: f64,
        cr2: f64,
    ) -> Result<Self, MaterialError> {
        Self::with_isotropic(fyp, fyn, e0, bp, bn, r0, cr1, cr2, [0.0, 1.0, 0.0, 1.0])
    }

    /// With the isotropic hardening parameters `a = [a1, a2, a3, a4]` (`a1, a3 >= 0`).
    #[allow(clippy::too_many_arguments)]
    pub fn with_isotropic(
        fyp: f64,
        fyn: f64,
        e0: f64,
        bp: f64,
        bn: f64,
        r0: f64,
        cr1: f64,
        cr2: f64,
        a: [f64; 4],
    ) -> Result<Self, MaterialError> {
        let fyp = positive(NAME, "fyp", fyp)?;
        let fyn = positive(NAME, "fyn", fyn)?;
        let e0 = positive(NAME, "E0", e0)?;
        let ratio = |p: &'static str, v: f64| {
            require(NAME, p, v, (0.0..1.0).contains(&v), "must lie in [0, 1)")
        };
        let bp = ratio("bp", bp)?;
        let bn = ratio("bn", bn)?;
        let r0 = positive(NAME, "R0", r0)?;
        let cr1 = non_negative(NAME, "cR1", cr1)?;
        let cr2 = positive(NAME, "cR2", cr2)?;
        non_negative(NAME, "a1", a[0])?;
        require(NAME, "a2", a[1], true, "")?;
        non_negative(NAME, "a3", a[2])?;
        require(NAME, "a4", a[3], true, "")?;
        let virgin = Self::virgin(r0, e0);
        Ok(Self {
            fy: [fyp, fyn],
            ey: [fyp / e0, fyn / e0],
            e0,
            b: [bp, bn],
            r0,
            a1: cr1 * r0,
            a2: cr2,
            iso: [(a[2], a[3]), (a[0], a[1])],
            state: Committed::new(virgin),
        })
    }

    fn virgin(r0: f64, e0: f64) -> State {
        let zero = Curve {
            er: 0.0,
            sigr: 0.0,
            e0: 0.0,
            sig0: 0.0,
            r: 0.0,
        };
        let side = Side {
            cur: Curve { r: r0, ..zero },
            prev: zero,
            out: false,
            extreme: 0.0,
        };
        State {
            inc: 0,
            nloop: 0,
            side: [side; 2],
            strain: 0.0,
            stress: 0.0,
            tangent: e0,
        }
    }

    /// The first loading from the origin (OpenSees's `incold == 0` branch).
    fn first_loading(&self, t: &mut State, e: f64) {
        for s in 0..2 {
            let yield_point = Curve {
                er: 0.0,
                sigr: 0.0,
                e0: self.ey[s],
                sig0: self.fy[s],
                r: self.r0,
            };
            t.side[s] = Side {
                cur: yield_point,
                prev: yield_point,
                out: true,
                extreme: 0.0,
            };
        }
        // OpenSees 3.7: a first strain of exactly zero loads toward the positive side but
        // counts no half cycle (so the first reversal is then half cycle 1, else 2).
        t.inc = if e < 0.0 { -1 } else { 1 };
        t.nloop = if e == 0.0 { 0 } else { 1 };
        let s = usize::from(t.inc < 0);
        let sign = f64::from(t.inc);
        let (sig, k) = t.side[s].cur.eval(sign * e, self.b[s]);
        t.stress = sign * sig;
        t.tangent = k;
    }

    /// A reversal: a new curve toward side `s` from the committed point (local coordinates).
    fn reverse(&self, t: &mut State, s: usize, e: f64, e_old: f64, sig_old: f64) {
        let o = 1 - s;
        let c = self.state.committed().side[s];
        let side = &mut t.side[s];
        side.prev = c.cur;
        side.cur.er = e_old;
        side.cur.sigr = sig_old;
        t.nloop = self.state.committed().nloop + 1;
        if side.cur.er < c.extreme {
            side.extreme = side.cur.er;
        } else {
            side.extreme = c.extreme;
        }
        let (a, shift) = self.iso[s];
        let mut star = self.fy[s] * a * (side.extreme.abs() / self.ey[o] - shift);
        if side.extreme.abs() < self.ey[o] || star < 0.0 {
            star = 0.0;
        }
        let sigy = self.fy[s] + star;
        let b = self.b[s];
        let cur = &mut side.cur;
        cur.e0 = (sigy * (1.0 - b) + self.e0 * cur.er - cur.sigr) / (self.e0 * (1.0 - b));
        cur.sig0 = cur.sigr + self.e0 * (cur.e0 - cur.er);
        let em = match t.nloop {
            1 => cur.e0,
            2 => self.ey[s],
            _ => -self.state.committed().side[o].cur.er,
        };
        let ksi = ((em - cur.e0) / self.ey[s]).abs();
        cur.r = (self.r0 - self.a1 * ksi / (self.a2 + ksi)).min(c.cur.r);
        let prev = side.prev;
        let (control, _) = menegotto_pinto((cur.er - prev.er) / (prev.e0 - prev.er), prev.r, b);
        side.out = cur.sigr > prev.sigr + control * (prev.sig0 - prev.sigr);
        self.follow(t, s, e);
    }

    /// Stress on the current curve toward side `s`, kept on the previous one where it would
    /// cross it (local coordinates; writes global stress).
    fn follow(&self, t: &mut State, s: usize, e: f64) {
        let b = self.b[s];
        let side = &mut t.side[s];
        let (mut sig, mut k) = side.cur.eval(e, b);
        let (limit, k_limit) = side.prev.eval(e, b);
        if side.cur.er > side.prev.er && !side.out && sig > limit {
            sig = limit;
            k = k_limit;
            side.cur = side.prev;
        }
        let sign = if s == 0 { 1.0 } else { -1.0 };
        t.stress = sign * sig;
        t.tangent = k;
    }
}

impl UniaxialMaterial for SteelMPF {
    seisfe_kernel::serde_state!(state);
    fn type_name(&self) -> &'static str {
        NAME
    }

    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        let c = *self.state.committed();
        let mut t = c;
        t.strain = strain;
        if c.inc == 0 {
            self.first_loading(&mut t, strain);
        } else {
            t.inc = if strain > c.strain {
                1
            } else if strain < c.strain {
                -1
            } else {
                c.inc
            };
            // Side of the last loading, and whether this step reverses it.
            let s = usize::from(c.inc < 0);
            let sign = f64::from(c.inc);
            let reversal = sign * strain < sign * c.strain;
            if reversal {
                let o = 1 - s;
                self.reverse(
                    &mut t,
                    o,
                    -sign * strain,
                    -sign * c.strain,
                    -sign * c.stress,
                );
            } else {
                self.follow(&mut t, s, sign * strain);
            }
        }
        self.state.set(t);
        Ok(())
    }

    fn strain(&self) -> f64 {
        self.state.trial().strain
    }
    fn stress(&self) -> f64 {
        self.state.trial().stress
    }
    fn tangent(&self) -> f64 {
        self.state.trial().tangent
    }
    fn initial_tangent(&self) -> f64 {
        self.e0
    }
    fn commit(&mut self) {
        self.state.commit();
    }
    fn revert(&mut self) {
        self.state.revert();
    }
    fn revert_to_start(&mut self) {
        self.state.revert_to_start(Self::virgin(self.r0, self.e0));
    }
}
