//! The Menegotto-Pinto branch of `ReinforcingSteel` between two points with given slopes
//! (`ReinforcingSteel::MP_f`, `MP_E`, `SetMP`, `MPfunc`).

use serde::{Deserialize, Serialize};

/// OpenSees's iteration limit of `SetMP`.
const MAX_ITER: usize = 50;

/// One transition branch from `(ea, fa)` with slope `ka` to `(eb, fb)` with slope `kb`
/// (natural strain and stress), with exponent `r`, the secant `secant`, and the fitted `q`
/// and characteristic stress `fch` (OpenSees's `TR, Tfch, TQ, TEsec, Tea, Tfa, TEa, Teb, Tfb,
/// TEb`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(super) struct Curve {
    pub r: f64,
    pub fch: f64,
    pub q: f64,
    pub secant: f64,
    pub ea: f64,
    pub fa: f64,
    pub ka: f64,
    pub eb: f64,
    pub fb: f64,
    pub kb: f64,
}

impl Curve {
    /// `MPfunc`: the end-slope mismatch as a function of the shape parameter `a`.
    fn mismatch(&self, a: f64) -> f64 {
        self.kb - self.secant * (1.0 - a.powf(self.r + 1.0)) / (1.0 - a)
            + self.ka * a * (1.0 - a.powf(self.r)) / (1.0 - a)
    }

    /// `SetMP`: fits `q` and `fch` so the branch ends with slope `kb` (OpenSees's bracketing
    /// and secant iteration); the number of the failed stage, as OpenSees's negative codes.
    pub fn fit(&mut self) -> Result<(), usize> {
        if self.kb - self.secant == 0.0 {
            self.q = 1.0;
            self.fch = self.fb;
        } else {
            let mut ao;
            if self.secant != self.ka {
                let r_min = ((self.kb - self.secant) / (self.secant - self.ka)).max(0.0);
                if self.r <= r_min {
                    self.r = r_min + 0.01;
                }
                let mut a = 0.01;
                let mut iter = 0;
                let mut converged = false;
                while !converged && iter < MAX_ITER {
                    iter += 1;
                    if a > f64::EPSILON && self.mismatch(a) * self.mismatch(1.0 - a) > 0.0 {
                        a /= 2.0;
                    } else {
                        converged = true;
                    }
                }
                if iter >= MAX_ITER {
                    return Err(1);
                }
                ao = r_min / self.r;
                if ao >= 1.0 {
                    ao = 0.999999;
                }
                iter = 0;
                converged = false;
                while !converged && iter < MAX_ITER {
                    iter += 1;
                    if a > f64::EPSILON && self.mismatch(ao) * self.mismatch(1.0 - a) < 0.0 {
                        ao = ao.sqrt();
                    } else {
                        converged = true;
                    }
                    if ao > 0.999999 {
                        converged = true;
                    }
                }
                if iter >= MAX_ITER {
                    return Err(2);
                }
                if ao >= 1.0 {
                    ao = 0.999999;
                }
                iter = 0;
                converged = false;
                while !converged && iter < MAX_ITER {
                    iter += 1;
                    let last = ao;
                    let mut da = 0.49 * (1.0 - ao);
                    if da > ao / 10.0 {
                        da = ao / 10.0;
                    }
                    if ao + da >= 1.0 {
                        da = (1.0 - ao) / 10.0;
                    }
                    let denominator = self.mismatch(ao + da) - self.mismatch(ao - da);
                    if denominator != 0.0 {
                        ao -= 2.0 * self.mismatch(ao) * da / denominator;
                        if ao > 0.99999999999 {
                            ao = 0.99999999999;
                        }
                        if ao < 0.0 {
                            ao = 0.0;
                            converged = true;
                        }
                    }
                    if (last - ao).abs() < 1.0e-4 {
                        converged = true;
                    }
                }
                if iter >= MAX_ITER {
                    return Err(3);
                }
                ao = ao.min(0.99999999);
            } else {
                ao = 0.99999999;
            }
            self.q = (self.secant / self.ka - ao) / (1.0 - ao);
            let b = (1.0 - ao.powf(self.r)).powf(1.0 / self.r) / ao;
            self.fch = self.fa + self.ka / b * (self.eb - self.ea);
        }
        if (self.eb - self.ea).abs() < 1.0e-7 {
            self.q = 1.0;
        }
        Ok(())
    }

    /// `|ka (e - ea) / (fch - fa)|`, the normalized distance along the branch.
    fn x(&self, e: f64) -> f64 {
        (self.ka * (e - self.ea) / (self.fch - self.fa)).abs()
    }

    /// Stress on the branch at `e` (`MP_f`).
    pub fn stress(&self, e: f64) -> f64 {
        self.fa
            + self.ka
                * (e - self.ea)
                * (self.q - (self.q - 1.0) / (self.x(e).powf(self.r) + 1.0).powf(1.0 / self.r))
    }

    /// Tangent on the branch at `e` (`MP_E`).
    pub fn tangent(&self, e: f64) -> f64 {
        if self.r > 100.0 || e == self.ea {
            self.ka
        } else {
            let secant = (self.stress(e) - self.fa) / (e - self.ea);
            secant - (secant - self.q * self.ka) / (self.x(e).powf(-self.r) + 1.0)
        }
    }
}
