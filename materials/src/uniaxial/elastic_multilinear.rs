//! Nonlinear-elastic multilinear curve (OpenSees `ElasticMultiLinear`).

use crate::validate::{invalid, non_negative};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};

const NAME: &str = "ElasticMultiLinear";

/// Nonlinear elastic piecewise-linear law through given (strain, stress) points, OpenSees
/// `uniaxialMaterial ElasticMultiLinear <eta> -strain ... -stress ...`.
///
/// Loading and unloading follow the same curve (no hysteresis, no history); beyond the first
/// and last points the end segments are extended. `stress = curve(eps) + eta eps_dot`. At a
/// breakpoint the segment to its right is used.
#[derive(Clone, Debug, PartialEq)]
pub struct ElasticMultiLinear {
    strains: Vec<f64>,
    stresses: Vec<f64>,
    eta: f64,
    strain: f64,
    rate: f64,
    stress: f64,
    tangent: f64,
    committed: (f64, f64),
}

impl ElasticMultiLinear {
    /// Curve through `strains[i], stresses[i]` (strictly increasing strains, at least two points).
    pub fn new(strains: &[f64], stresses: &[f64]) -> Result<Self, MaterialError> {
        Self::with_damping(strains, stresses, 0.0)
    }

    /// Symmetric curve: the points (which must start at `(0, 0)`) are mirrored through the origin.
    pub fn symmetric(strains: &[f64], stresses: &[f64]) -> Result<Self, MaterialError> {
        if strains.first() != Some(&0.0) || stresses.first() != Some(&0.0) {
            let v = strains.first().copied().unwrap_or(f64::NAN);
            return Err(invalid(
                NAME,
                "strain",
                v,
                "a symmetric curve must start at (0, 0)",
            ));
        }
        let mirror = |v: &[f64]| -> Vec<f64> {
            v.iter()
                .rev()
                .map(|x| -x)
                .chain(v.iter().skip(1).copied())
                .collect()
        };
        Self::new(&mirror(strains), &mirror(stresses))
    }

    /// Curve with linear damping `eta >= 0` (OpenSees's optional `eta`).
    pub fn with_damping(
        strains: &[f64],
        stresses: &[f64],
        eta: f64,
    ) -> Result<Self, MaterialError> {
        if strains.len() != stresses.len() {
            return Err(invalid(
                NAME,
                "stress",
                stresses.len() as f64,
                &format!(
                    "{} stress points for {} strain points",
                    stresses.len(),
                    strains.len()
                ),
            ));
        }
        if strains.len() < 2 {
            return Err(invalid(
                NAME,
                "strain",
                strains.len() as f64,
                "at least two points are needed",
            ));
        }
        if let Some(&v) = strains.iter().chain(stresses).find(|v| !v.is_finite()) {
            return Err(invalid(NAME, "strain/stress", v, "points must be finite"));
        }
        if let Some(w) = strains.windows(2).find(|w| w[1] <= w[0]) {
            return Err(invalid(
                NAME,
                "strain",
                w[1],
                "strains must increase strictly",
            ));
        }
        let mut m = Self {
            strains: strains.to_vec(),
            stresses: stresses.to_vec(),
            eta: non_negative(NAME, "eta", eta)?,
            strain: 0.0,
            rate: 0.0,
            stress: 0.0,
            tangent: 0.0,
            committed: (0.0, 0.0),
        };
        m.revert_to_start();
        Ok(m)
    }

    /// Index `i` of the segment `[strains[i], strains[i+1])` holding `eps` (ends extended).
    fn segment(&self, eps: f64) -> usize {
        let last = self.strains.len() - 2;
        self.strains[1..=last].partition_point(|&s| s <= eps)
    }

    fn evaluate(&mut self) {
        let i = self.segment(self.strain);
        let (e1, e2) = (self.strains[i], self.strains[i + 1]);
        let (s1, s2) = (self.stresses[i], self.stresses[i + 1]);
        self.tangent = (s2 - s1) / (e2 - e1);
        self.stress = s1 + self.tangent * (self.strain - e1) + self.eta * self.rate;
    }
}

impl UniaxialMaterial for ElasticMultiLinear {
    seisfe_kernel::serde_state!(strain, rate, stress, tangent, committed);
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        self.strain = strain;
        self.rate = strain_rate;
        self.evaluate();
        Ok(())
    }
    fn strain(&self) -> f64 {
        self.strain
    }
    fn stress(&self) -> f64 {
        self.stress
    }
    fn tangent(&self) -> f64 {
        self.tangent
    }
    fn rate_tangent(&self) -> f64 {
        self.eta
    }
    fn initial_tangent(&self) -> f64 {
        let i = self.segment(0.0);
        (self.stresses[i + 1] - self.stresses[i]) / (self.strains[i + 1] - self.strains[i])
    }
    fn commit(&mut self) {
        self.committed = (self.strain, self.rate);
    }
    fn revert(&mut self) {
        (self.strain, self.rate) = self.committed;
        self.evaluate();
    }
    fn revert_to_start(&mut self) {
        self.committed = (0.0, 0.0);
        self.revert();
    }
}
