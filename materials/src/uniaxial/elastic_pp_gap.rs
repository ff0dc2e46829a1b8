//! Elastic-perfectly-plastic gap material (OpenSees `ElasticPPGap E Fy gap <eta> <damage>`).

use crate::validate::{finite, invalid, positive, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "ElasticPPGap";

/// Trial or committed response.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct Point {
    strain: f64,
    stress: f64,
    tangent: f64,
}

/// Elastic-plastic gap, as OpenSees `uniaxialMaterial ElasticPPGap E Fy gap eta <damage>`.
///
/// With `Fy > 0` (and `gap >= 0`) the material carries no stress until the strain exceeds
/// `gap`, then stiffness `E` up to `Fy`, then hardening `eta E`. With `Fy < 0` (and `gap <= 0`)
/// the same holds in compression. After yielding the gap grows by the plastic strain; with
/// `damage` it never closes again (OpenSees's "damage" flag), otherwise unloading past the
/// opened gap re-closes it (OpenSees's update of the elastic strain bounds on commit).
#[derive(Clone, Debug, PartialEq)]
pub struct ElasticPPGap {
    e: f64,
    fy: f64,
    gap: f64,
    eta: f64,
    damage: bool,
    /// Strain at which the elastic branch reaches `fy` (OpenSees `maxElasticYieldStrain`).
    max_elastic: f64,
    /// Strain at which the gap closes (OpenSees `minElasticYieldStrain`).
    min_elastic: f64,
    trial: Point,
    committed: Point,
}

impl ElasticPPGap {
    /// Gap material with no hardening (`eta = 0`) and no damage.
    pub fn new(e: f64, fy: f64, gap: f64) -> Result<Self, MaterialError> {
        Self::with_hardening(e, fy, gap, 0.0, false)
    }

    /// Full form: hardening ratio `0 <= eta < 1`, `damage` accumulation flag.
    pub fn with_hardening(
        e: f64,
        fy: f64,
        gap: f64,
        eta: f64,
        damage: bool,
    ) -> Result<Self, MaterialError> {
        let e = positive(NAME, "E", e)?;
        let fy = require(NAME, "Fy", fy, fy != 0.0, "must be non-zero")?;
        let gap = finite(NAME, "gap", gap)?;
        if fy * gap < 0.0 {
            return Err(invalid(
                NAME,
                "gap",
                gap,
                "must have the sign of Fy (a tension gap for Fy > 0, compression for Fy < 0)",
            ));
        }
        let eta = require(
            NAME,
            "eta",
            eta,
            (0.0..1.0).contains(&eta),
            "must lie in [0, 1)",
        )?;
        let mut m = Self {
            e,
            fy,
            gap,
            eta,
            damage,
            max_elastic: 0.0,
            min_elastic: 0.0,
            trial: Point {
                strain: 0.0,
                stress: 0.0,
                tangent: 0.0,
            },
            committed: Point {
                strain: 0.0,
                stress: 0.0,
                tangent: 0.0,
            },
        };
        m.revert_to_start();
        Ok(m)
    }

    fn evaluate(&self, strain: f64) -> Point {
        let (stress, tangent) = {
            let yielding = if self.fy > 0.0 {
                strain > self.max_elastic
            } else {
                strain < self.max_elastic
            };
            let open = if self.fy > 0.0 {
                strain < self.min_elastic
            } else {
                strain > self.min_elastic
            };
            if yielding {
                let s = self.fy + (strain - self.gap - self.fy / self.e) * self.eta * self.e;
                (s, self.eta * self.e)
            } else if open {
                (0.0, 0.0)
            } else {
                (self.e * (strain - self.min_elastic), self.e)
            }
        };
        Point {
            strain,
            stress,
            tangent,
        }
    }
}

impl UniaxialMaterial for ElasticPPGap {
    seisfe_kernel::serde_state!(max_elastic, min_elastic, trial, committed);
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        self.trial = self.evaluate(strain);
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
        if self.gap * self.fy > 0.0 {
            0.0
        } else {
            self.e
        }
    }
    fn commit(&mut self) {
        let eps = self.trial.strain;
        let (beyond_max, below_min, past_gap) = if self.fy > 0.0 {
            (
                eps > self.max_elastic,
                eps < self.min_elastic,
                eps > self.gap,
            )
        } else {
            (
                eps < self.max_elastic,
                eps > self.min_elastic,
                eps < self.gap,
            )
        };
        if beyond_max {
            self.max_elastic = eps;
            self.min_elastic = eps - self.trial.stress / self.e;
        } else if below_min && past_gap && !self.damage {
            self.max_elastic = (eps - self.eta * self.gap) / (1.0 - self.eta) + self.fy / self.e;
            self.min_elastic = eps;
        }
        self.committed = self.trial;
    }
    fn revert(&mut self) {
        self.trial = self.committed;
    }
    fn revert_to_start(&mut self) {
        self.max_elastic = self.fy / self.e + self.gap;
        self.min_elastic = self.gap;
        self.trial = self.evaluate(0.0);
        self.committed = self.trial;
    }
}
