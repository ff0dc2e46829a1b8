//! Kent-Scott-Park concrete without tension (OpenSees `Concrete01`).

use crate::validate::{invalid, negative, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "Concrete01";

/// History and response of one state.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    min_strain: f64,
    end_strain: f64,
    unload_slope: f64,
    strain: f64,
    stress: f64,
    tangent: f64,
}

/// Kent-Scott-Park concrete with degraded linear unloading/reloading (Karsan-Jirsa) and no
/// tensile strength, OpenSees `uniaxialMaterial Concrete01 fpc epsc0 fpcu epscU`.
///
/// Compressive values are **negative** (OpenSees convention; OpenSees flips positive input,
/// here it is rejected). Envelope: parabola `fpc (2 eta - eta^2)`, `eta = eps/epsc0`, up to
/// `epsc0`, linear descent to `(epscU, fpcu)`, then constant `fpcu`; initial modulus
/// `2 fpc / epsc0`.
#[derive(Clone, Debug, PartialEq)]
pub struct Concrete01 {
    fpc: f64,
    epsc0: f64,
    fpcu: f64,
    epscu: f64,
    trial: State,
    committed: State,
}

impl Concrete01 {
    /// `Concrete01 fpc epsc0 fpcu epscU`: `fpc, epsc0 < 0`, `fpc <= fpcu <= 0`, `epscU < epsc0`.
    pub fn new(fpc: f64, epsc0: f64, fpcu: f64, epscu: f64) -> Result<Self, MaterialError> {
        let fpc = negative(NAME, "fpc", fpc)?;
        let epsc0 = negative(NAME, "epsc0", epsc0)?;
        let fpcu = require(
            NAME,
            "fpcu",
            fpcu,
            fpcu <= 0.0 && fpcu >= fpc,
            "must lie in [fpc, 0] (compression negative)",
        )?;
        let epscu = negative(NAME, "epscU", epscu)?;
        if epscu >= epsc0 {
            return Err(invalid(
                NAME,
                "epscU",
                epscu,
                "must be beyond epsc0 (epscU < epsc0 < 0)",
            ));
        }
        let virgin = State::virgin(2.0 * fpc / epsc0);
        Ok(Self {
            fpc,
            epsc0,
            fpcu,
            epscu,
            trial: virgin,
            committed: virgin,
        })
    }

    fn ec0(&self) -> f64 {
        2.0 * self.fpc / self.epsc0
    }

    /// Compressive envelope at `eps` (stress, tangent).
    fn envelope(&self, eps: f64) -> (f64, f64) {
        if eps > self.epsc0 {
            let eta = eps / self.epsc0;
            (self.fpc * (2.0 * eta - eta * eta), self.ec0() * (1.0 - eta))
        } else if eps > self.epscu {
            let k = (self.fpc - self.fpcu) / (self.epsc0 - self.epscu);
            (self.fpc + k * (eps - self.epsc0), k)
        } else {
            (self.fpcu, 0.0)
        }
    }

    /// Unloading slope and end strain after reaching the envelope at `t.min_strain`.
    fn unload(&self, t: &mut State) {
        let eta = t.min_strain.max(self.epscu) / self.epsc0;
        let ratio = if eta < 2.0 {
            0.145 * eta * eta + 0.13 * eta
        } else {
            0.707 * (eta - 2.0) + 0.834
        };
        t.end_strain = ratio * self.epsc0;
        let temp1 = t.min_strain - t.end_strain;
        let ec0 = self.ec0();
        let temp2 = t.stress / ec0;
        if temp1 > -f64::EPSILON {
            t.unload_slope = ec0;
        } else if temp1 <= temp2 {
            t.end_strain = t.min_strain - temp1;
            t.unload_slope = t.stress / temp1;
        } else {
            t.end_strain = t.min_strain - temp2;
            t.unload_slope = ec0;
        }
    }

    fn reload(&self, t: &mut State) {
        if t.strain <= t.min_strain {
            t.min_strain = t.strain;
            (t.stress, t.tangent) = self.envelope(t.strain);
            self.unload(t);
        } else if t.strain <= t.end_strain {
            t.tangent = t.unload_slope;
            t.stress = t.tangent * (t.strain - t.end_strain);
        } else {
            t.stress = 0.0;
            t.tangent = 0.0;
        }
    }

    fn determine(&self, strain: f64) -> State {
        let c = self.committed;
        let mut t = c;
        if (strain - c.strain).abs() < f64::EPSILON {
            return t;
        }
        t.strain = strain;
        if strain > 0.0 {
            t.stress = 0.0;
            t.tangent = 0.0;
            return t;
        }
        let temp = c.stress + c.unload_slope * (strain - c.strain);
        if strain < c.strain {
            self.reload(&mut t);
            if temp > t.stress {
                t.stress = temp;
                t.tangent = c.unload_slope;
            }
        } else if temp <= 0.0 {
            t.stress = temp;
            t.tangent = c.unload_slope;
        } else {
            t.stress = 0.0;
            t.tangent = 0.0;
        }
        t
    }
}

impl State {
    fn virgin(ec0: f64) -> Self {
        Self {
            min_strain: 0.0,
            end_strain: 0.0,
            unload_slope: ec0,
            strain: 0.0,
            stress: 0.0,
            tangent: ec0,
        }
    }
}

impl UniaxialMaterial for Concrete01 {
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
        self.trial.strain
    }
    fn stress(&self) -> f64 {
        self.trial.stress
    }
    fn tangent(&self) -> f64 {
        self.trial.tangent
    }
    fn initial_tangent(&self) -> f64 {
        self.ec0()
    }
    fn commit(&mut self) {
        self.committed = self.trial;
    }
    fn revert(&mut self) {
        self.trial = self.committed;
    }
    fn revert_to_start(&mut self) {
        self.committed = State::virgin(self.ec0());
        self.trial = self.committed;
    }
}
