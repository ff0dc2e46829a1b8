//! Elastic-no-tension material (OpenSees `ENT E`).

use crate::validate::positive;
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};

const NAME: &str = "ENT";

/// Elastic-no-tension law, OpenSees `uniaxialMaterial ENT E`: `stress = E eps` for `eps < 0`
/// (compression, negative as in OpenSees) and `0` in tension. As in OpenSees the tangent is
/// `E` for `eps <= 0` (so a closed contact at exactly zero strain is stiff) and `0` for
/// `eps > 0`. Path independent. Used for the contact interface fibers of the deformable
/// rocking body.
#[derive(Clone, Debug, PartialEq)]
pub struct ENT {
    e: f64,
    strain: f64,
    committed: f64,
}

impl ENT {
    /// ENT material of compressive modulus `e > 0`.
    pub fn new(e: f64) -> Result<Self, MaterialError> {
        Ok(Self {
            e: positive(NAME, "E", e)?,
            strain: 0.0,
            committed: 0.0,
        })
    }
}

impl UniaxialMaterial for ENT {
    seisfe_kernel::serde_state!(strain, committed);
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        self.strain = strain;
        Ok(())
    }
    fn strain(&self) -> f64 {
        self.strain
    }
    fn stress(&self) -> f64 {
        if self.strain < 0.0 {
            self.e * self.strain
        } else {
            0.0
        }
    }
    fn tangent(&self) -> f64 {
        if self.strain <= 0.0 {
            self.e
        } else {
            0.0
        }
    }
    fn initial_tangent(&self) -> f64 {
        self.e
    }
    fn commit(&mut self) {
        self.committed = self.strain;
    }
    fn revert(&mut self) {
        self.strain = self.committed;
    }
    fn revert_to_start(&mut self) {
        self.committed = 0.0;
        self.strain = 0.0;
    }
}
