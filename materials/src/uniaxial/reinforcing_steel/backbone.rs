//! The backbone of `ReinforcingSteel` in natural (true) stress and strain: elastic, a yield
//! plateau joined smoothly, a quadratic transition and Mohle's hardening curve to the peak
//! (`ReinforcingSteel::Backbone_fNat`, `Backbone_E`, `updateHardeningLoactionParams`).

use serde::{Deserialize, Serialize};

/// The constants of the bar, in natural stress and strain (OpenSees's `eyp, fyp, Esp, esup,
/// Esup`) and the engineering inputs the hardening point moves with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Bar {
    /// Natural yield strain `ln(1 + fy / Es)`.
    pub eyp: f64,
    /// Natural yield stress `fy (1 + fy / Es)`.
    pub fyp: f64,
    /// Natural elastic modulus `fyp / eyp`.
    pub esp: f64,
    /// Natural strain at the peak, `ln(1 + esu)`.
    pub esup: f64,
    /// `fsu (1 + esu)`, the natural stress at the peak (also the slope beyond it).
    pub big_esup: f64,
    /// Engineering hardening modulus and strain (inputs).
    pub esh_modulus: f64,
    pub esh: f64,
}

/// The backbone shape for one isotropic-hardening factor (the strain-hardening point moves
/// toward the yield point as the factor drops below 1).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(super) struct Backbone {
    /// The factor (`THardFact`), in [hardLim, 1].
    pub factor: f64,
    eshp: f64,
    fshp: f64,
    fsup: f64,
    eshp_modulus: f64,
    eypp: f64,
    fint: f64,
    p: f64,
    eshpb: f64,
    eshpa: f64,
}

impl Backbone {
    /// The shape of `factor`, from the previous one `self` (OpenSees evaluates the transition
    /// point with the previous transition bounds).
    pub fn with_factor(&self, bar: &Bar, factor: f64) -> Self {
        let ey = bar.eyp.exp() - 1.0;
        let fy = bar.fyp / (1.0 + ey);
        let esh_loc = factor * (bar.esh - ey) + ey;
        let eshp = (1.0 + esh_loc).ln();
        let fshp = fy * (1.0 + esh_loc);
        let fsup = bar.big_esup - (bar.esup - eshp) * bar.big_esup;
        let eshp_modulus = bar.esh_modulus * (1.0 + esh_loc).powf(2.0) + fshp - bar.big_esup;
        let eypp = (fshp - bar.fyp) / (eshp - bar.eyp);
        let fint = bar.fyp - eypp * bar.eyp;
        let p = eshp_modulus * (bar.esup - eshp) / (fsup - fshp);
        let mut b = Self {
            factor,
            eshp,
            fshp,
            fsup,
            eshp_modulus,
            eypp,
            fint,
            p,
            eshpb: self.eshpb,
            eshpa: self.eshpa,
        };
        let f_temp = b.natural_stress(bar, eshp + 0.0002);
        b.eshpb = eshp_modulus * ((fsup - f_temp) / (fsup - fshp)).powf(1.0 - 1.0 / p);
        b.eshpa = eshp + 0.0002 - 2.0 * (f_temp - fshp) / b.eshpb;
        b
    }

    /// Natural strain at the onset of hardening.
    pub fn eshp(&self) -> f64 {
        self.eshp
    }
    /// Natural stress at the onset of hardening.
    pub fn fshp(&self) -> f64 {
        self.fshp
    }
    /// Natural peak stress parameter.
    pub fn fsup(&self) -> f64 {
        self.fsup
    }
    /// Natural hardening modulus at the onset.
    pub fn eshp_modulus(&self) -> f64 {
        self.eshp_modulus
    }

    /// Stress at the natural strain magnitude `e >= 0`.
    fn natural_stress(&self, bar: &Bar, e: f64) -> f64 {
        if e > self.eshpa {
            if e > bar.esup {
                self.fsup + (e - self.eshp) * bar.big_esup
            } else if e < self.eshp + 0.0002 {
                (self.eshpb - self.eypp) * (e - self.eshpa).powf(2.0)
                    / (2.0 * (self.eshp + 0.0002 - self.eshpa))
                    + e * self.eypp
                    + self.fint
            } else {
                self.fshp
                    + (e - self.eshp) * bar.big_esup
                    + (self.fsup - self.fshp)
                        * (1.0 - ((bar.esup - e) / (bar.esup - self.eshp)).powf(self.p))
            }
        } else {
            let k = bar.esp - self.eypp;
            e * (k / (1.0 + (k * e / self.fint).powf(10.0)).powf(0.1) + self.eypp)
        }
    }

    /// Backbone stress at the natural strain `e` (odd in `e`).
    pub fn stress(&self, bar: &Bar, e: f64) -> f64 {
        if e < 0.0 {
            -self.natural_stress(bar, e.abs())
        } else {
            self.natural_stress(bar, e.abs())
        }
    }

    /// Backbone tangent at the natural strain `e`.
    pub fn tangent(&self, bar: &Bar, e: f64) -> f64 {
        let e = e.abs();
        if e <= self.eshpa {
            let k = bar.esp - self.eypp;
            k / (1.0 + (k * e / self.fint).powf(10.0)).powf(1.1) + self.eypp
        } else if e > bar.esup {
            bar.big_esup
        } else if e < self.eshp + 0.0002 {
            (self.eshpb - self.eypp) * (e - self.eshpa) / (self.eshp + 0.0002 - self.eshpa)
                + self.eypp
        } else {
            let d = self.fsup - self.fshp;
            let x = (d - d * (1.0 - ((bar.esup - e) / (bar.esup - self.eshp)).powf(self.p))) / d;
            self.eshp_modulus * x.powf(1.0 - 1.0 / self.p) + bar.big_esup
        }
    }
}
