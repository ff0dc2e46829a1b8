//! Kent-Scott-Park concrete with linear tension softening (OpenSees `Concrete02`).

use crate::validate::{invalid, negative, non_negative, positive, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "Concrete02";

/// OpenSees's tangent on the flat parts of the envelopes (instead of exactly zero).
const FLAT_TANGENT: f64 = 1.0e-10;

/// History and response of one state.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    /// Smallest (most compressive) strain reached.
    ecmin: f64,
    /// Largest tensile strain excursion beyond the zero-stress strain.
    dept: f64,
    eps: f64,
    sig: f64,
    tangent: f64,
    /// Reloading slope from `ecmin` (Eq. 2.35 of the EERC report), cached with `ecmin`.
    er: f64,
    /// Zero-stress strain of the reloading line, cached with `ecmin`.
    ept: f64,
    /// Envelope stress at `ecmin`, cached with it.
    sigmm: f64,
}

/// Concrete with the Kent-Scott-Park compressive envelope, the Yassin (1994) damage-modulus
/// unloading/reloading rules and linear tension softening, OpenSees
/// `uniaxialMaterial Concrete02 fpc epsc0 fpcu epscu lambda ft Ets`: the dissertation's
/// concrete (Table 5.2, Sec. 5.2).
///
/// Compressive values are **negative** (OpenSees convention). `lambda` is the ratio of the
/// unloading slope at `epscu` to the initial slope `2 fpc / epsc0`; `ft > 0` is the tensile
/// strength and `Ets > 0` the tension-softening stiffness. OpenSees defaults (four-parameter
/// form, [`Concrete02::new`]): `lambda = 0.1, ft = 0.1 |fpc|, Ets = 0.1 fpc / epsc0`.
#[derive(Clone, Debug, PartialEq)]
pub struct Concrete02 {
    fc: f64,
    epsc0: f64,
    fcu: f64,
    epscu: f64,
    rat: f64,
    ft: f64,
    ets: f64,
    /// Initial slope `2 fpc / epsc0`.
    ec0: f64,
    /// Strain of point R of the reloading rule (EERC report Eq. 2.31).
    epsr: f64,
    trial: State,
    committed: State,
}

impl Concrete02 {
    /// Four-parameter form `Concrete02 fpc epsc0 fpcu epscu` with OpenSees's defaults.
    pub fn new(fpc: f64, epsc0: f64, fpcu: f64, epscu: f64) -> Result<Self, MaterialError> {
        let fpc = negative(NAME, "fpc", fpc)?;
        let epsc0 = negative(NAME, "epsc0", epsc0)?;
        Self::with_tension(
            fpc,
            epsc0,
            fpcu,
            epscu,
            0.1,
            0.1 * fpc.abs(),
            0.1 * fpc / epsc0,
        )
    }

    /// Full form `Concrete02 fpc epsc0 fpcu epscu lambda ft Ets`.
    pub fn with_tension(
        fpc: f64,
        epsc0: f64,
        fpcu: f64,
        epscu: f64,
        lambda: f64,
        ft: f64,
        ets: f64,
    ) -> Result<Self, MaterialError> {
        let fc = negative(NAME, "fpc", fpc)?;
        let epsc0 = negative(NAME, "epsc0", epsc0)?;
        let fcu = require(
            NAME,
            "fpcu",
            fpcu,
            fpcu <= 0.0 && fpcu >= fc,
            "must lie in [fpc, 0] (compression negative)",
        )?;
        let epscu = negative(NAME, "epscu", epscu)?;
        if epscu >= epsc0 {
            return Err(invalid(
                NAME,
                "epscu",
                epscu,
                "must be beyond epsc0 (epscu < epsc0 < 0)",
            ));
        }
        let rat = require(
            NAME,
            "lambda",
            lambda,
            (0.0..1.0).contains(&lambda),
            "must lie in [0, 1)",
        )?;
        let ft = non_negative(NAME, "ft", ft)?;
        let ets = positive(NAME, "Ets", ets)?;
        let ec0 = 2.0 * fc / epsc0;
        let mut m = Self {
            fc,
            epsc0,
            fcu,
            epscu,
            rat,
            ft,
            ets,
            ec0,
            epsr: (fcu - rat * ec0 * epscu) / (ec0 * (1.0 - rat)),
            trial: State::virgin(ec0),
            committed: State::virgin(ec0),
        };
        m.revert_to_start();
        Ok(m)
    }

    /// Reloading slope and its zero-stress strain from the point `ecmin` of the compressive
    /// envelope (EERC report Eq. 2.31-2.36), which change only when `ecmin` does.
    fn reloading(&self, state: &mut State) {
        let sigmr = self.ec0 * self.epsr;
        let (sigmm, _) = self.compression_envelope(state.ecmin);
        let er = (sigmm - sigmr) / (state.ecmin - self.epsr);
        (state.sigmm, state.er, state.ept) = (sigmm, er, state.ecmin - sigmm / er);
    }

    /// Tensile envelope (positive strain measured from the zero-stress point).
    fn tension_envelope(&self, eps: f64) -> (f64, f64) {
        let ec0 = self.ec0;
        let eps0 = self.ft / ec0;
        let epsu = self.ft * (1.0 / self.ets + 1.0 / ec0);
        if eps <= eps0 {
            (eps * ec0, ec0)
        } else if eps <= epsu {
            (self.ft - self.ets * (eps - eps0), -self.ets)
        } else {
            (0.0, FLAT_TANGENT)
        }
    }

    /// Compressive envelope.
    fn compression_envelope(&self, eps: f64) -> (f64, f64) {
        let ratio = eps / self.epsc0;
        if eps >= self.epsc0 {
            (self.fc * ratio * (2.0 - ratio), self.ec0 * (1.0 - ratio))
        } else if eps > self.epscu {
            let k = (self.fcu - self.fc) / (self.epscu - self.epsc0);
            (
                (self.fcu - self.fc) * (eps - self.epsc0) / (self.epscu - self.epsc0) + self.fc,
                k,
            )
        } else {
            (self.fcu, FLAT_TANGENT)
        }
    }

    fn determine(&self, eps: f64) -> State {
        let c = self.committed;
        let mut t = c;
        let deps = eps - c.eps;
        if deps.abs() < f64::EPSILON {
            return t;
        }
        t.eps = eps;
        let ec0 = self.ec0;
        if eps < t.ecmin {
            (t.sig, t.tangent) = self.compression_envelope(eps);
            t.ecmin = eps;
            self.reloading(&mut t);
            return t;
        }
        let (sigmm, er, ept) = (t.sigmm, t.er, t.ept);
        if eps <= ept {
            let sigmin = sigmm + er * (eps - t.ecmin);
            let sigmax = er * 0.5 * (eps - ept);
            t.sig = c.sig + ec0 * deps;
            t.tangent = ec0;
            if t.sig <= sigmin {
                t.sig = sigmin;
                t.tangent = er;
            }
            if t.sig >= sigmax {
                t.sig = sigmax;
                t.tangent = 0.5 * er;
            }
        } else {
            let epn = ept + t.dept;
            if eps <= epn {
                let (sicn, _) = self.tension_envelope(t.dept);
                t.tangent = if t.dept != 0.0 { sicn / t.dept } else { ec0 };
                t.sig = t.tangent * (eps - ept);
            } else {
                (t.sig, t.tangent) = self.tension_envelope(eps - ept);
                t.dept = eps - ept;
            }
        }
        t
    }
}

impl State {
    fn virgin(ec0: f64) -> Self {
        Self {
            ecmin: 0.0,
            dept: 0.0,
            eps: 0.0,
            sig: 0.0,
            tangent: ec0,
            er: ec0,
            ept: 0.0,
            sigmm: 0.0,
        }
    }
}

impl UniaxialMaterial for Concrete02 {
    seisfe_kernel::serde_state!(trial, committed);
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        self.trial = self.determine(strain);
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
        self.ec0
    }
    fn commit(&mut self) {
        self.committed = self.trial;
    }
    fn revert(&mut self) {
        self.trial = self.committed;
    }
    fn revert_to_start(&mut self) {
        let mut virgin = State::virgin(self.ec0);
        self.reloading(&mut virgin);
        self.committed = virgin;
        self.trial = virgin;
    }
}
