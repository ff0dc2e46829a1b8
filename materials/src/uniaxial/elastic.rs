//! Linear elastic material with optional linear damping (OpenSees `Elastic E <eta>`).

use crate::validate::{finite, non_negative};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};

const NAME: &str = "Elastic";

/// Linear elastic law `stress = E eps + eta eps_dot` (OpenSees `uniaxialMaterial Elastic E eta`).
///
/// `rate_tangent()` returns `eta`. `E` may be of either sign (negative-stiffness devices).
#[derive(Clone, Debug, PartialEq)]
pub struct Elastic {
    e: f64,
    eta: f64,
    strain: f64,
    rate: f64,
    committed: (f64, f64),
}

impl Elastic {
    /// Elastic material of modulus `e` without damping.
    pub fn new(e: f64) -> Result<Self, MaterialError> {
        Self::with_damping(e, 0.0)
    }

    /// Elastic material of modulus `e` with damping coefficient `eta >= 0`.
    pub fn with_damping(e: f64, eta: f64) -> Result<Self, MaterialError> {
        Ok(Self {
            e: finite(NAME, "E", e)?,
            eta: non_negative(NAME, "eta", eta)?,
            strain: 0.0,
            rate: 0.0,
            committed: (0.0, 0.0),
        })
    }
}

impl UniaxialMaterial for Elastic {
    seisfe_kernel::serde_state!(strain, rate, committed);
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn constant_tangent(&self) -> bool {
        true
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        self.strain = strain;
        self.rate = strain_rate;
        Ok(())
    }
    fn strain(&self) -> f64 {
        self.strain
    }
    fn stress(&self) -> f64 {
        self.e * self.strain + self.eta * self.rate
    }
    fn tangent(&self) -> f64 {
        self.e
    }
    fn rate_tangent(&self) -> f64 {
        self.eta
    }
    fn initial_tangent(&self) -> f64 {
        self.e
    }
    fn commit(&mut self) {
        self.committed = (self.strain, self.rate);
    }
    fn revert(&mut self) {
        (self.strain, self.rate) = self.committed;
    }
    fn revert_to_start(&mut self) {
        self.committed = (0.0, 0.0);
        self.revert();
    }
}
