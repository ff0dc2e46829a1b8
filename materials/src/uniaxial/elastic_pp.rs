//! Elastic-perfectly-plastic material (OpenSees `ElasticPP E epsyP <epsyN eps0>`).

use crate::validate::{finite, negative, positive};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "ElasticPP";

/// Trial or committed response.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Point {
    strain: f64,
    stress: f64,
    tangent: f64,
}

/// Elastic-perfectly-plastic law with yield strains `epsyP > 0`, `epsyN < 0` and initial
/// strain `eps0`, as OpenSees `uniaxialMaterial ElasticPP E epsyP epsyN eps0`.
///
/// The trial stress `E (eps - eps0 - eps_p)` is clipped to `[E epsyN, E epsyP]`; the plastic
/// strain `eps_p` is updated on `commit`, with OpenSees's yield tolerance `-E * f64::EPSILON`.
#[derive(Clone, Debug, PartialEq)]
pub struct ElasticPP {
    e: f64,
    fyp: f64,
    fyn: f64,
    eps0: f64,
    eps_p: f64,
    trial: Point,
    committed: Point,
}

impl ElasticPP {
    /// Symmetric law: `ElasticPP E epsyP` (then `epsyN = -epsyP`, `eps0 = 0`).
    pub fn new(e: f64, epsy_p: f64) -> Result<Self, MaterialError> {
        Self::asymmetric(e, epsy_p, -epsy_p, 0.0)
    }

    /// Full form `ElasticPP E epsyP epsyN eps0`.
    pub fn asymmetric(e: f64, epsy_p: f64, epsy_n: f64, eps0: f64) -> Result<Self, MaterialError> {
        let e = positive(NAME, "E", e)?;
        let virgin = Point {
            strain: 0.0,
            stress: 0.0,
            tangent: e,
        };
        Ok(Self {
            e,
            fyp: e * positive(NAME, "epsyP", epsy_p)?,
            fyn: e * negative(NAME, "epsyN", epsy_n)?,
            eps0: finite(NAME, "eps0", eps0)?,
            eps_p: 0.0,
            trial: virgin,
            committed: virgin,
        })
    }

    /// Trial elastic stress and the value of the yield function at `strain`.
    fn yield_function(&self, strain: f64) -> (f64, f64) {
        let sig = self.e * (strain - self.eps0 - self.eps_p);
        let f = if sig >= 0.0 {
            sig - self.fyp
        } else {
            -sig + self.fyn
        };
        (sig, f)
    }

    fn tolerance(&self) -> f64 {
        -self.e * f64::EPSILON
    }
}

impl UniaxialMaterial for ElasticPP {
    seisfe_kernel::serde_state!(eps_p, trial, committed);
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        let (sig, f) = self.yield_function(strain);
        self.trial = if f <= self.tolerance() {
            Point {
                strain,
                stress: sig,
                tangent: self.e,
            }
        } else {
            Point {
                strain,
                stress: if sig > 0.0 { self.fyp } else { self.fyn },
                tangent: 0.0,
            }
        };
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
        self.e
    }
    fn commit(&mut self) {
        let (sig, f) = self.yield_function(self.trial.strain);
        if f > self.tolerance() {
            if sig > 0.0 {
                self.eps_p += f / self.e;
            } else {
                self.eps_p -= f / self.e;
            }
        }
        self.committed = self.trial;
    }
    fn revert(&mut self) {
        self.trial = self.committed;
    }
    fn revert_to_start(&mut self) {
        self.eps_p = 0.0;
        self.committed = Point {
            strain: 0.0,
            stress: 0.0,
            tangent: self.e,
        };
        self.trial = self.committed;
    }
}
