//! An initial strain on a wrapped material (OpenSees `InitStrainMaterial`).

use crate::validate::finite;
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};

const NAME: &str = "InitStrainMaterial";

/// The wrapped material at strain `eps + eps0`, OpenSees
/// `uniaxialMaterial InitStrainMaterial tag otherTag eps0`: at construction (and on
/// `revert_to_start`) the wrapped material is set to `eps0` and committed there, so a
/// prestressed tendon or a pre-compressed spring starts with its stress at zero strain.
/// `strain()` returns the wrapped material's strain `eps + eps0`, as OpenSees's `getStrain`.
#[derive(Clone, Debug)]
pub struct InitStrainMaterial {
    material: Box<dyn UniaxialMaterial>,
    eps0: f64,
}

impl InitStrainMaterial {
    /// Wraps `material` (from its current state, as OpenSees) with the initial strain `eps0`.
    pub fn new(mut material: Box<dyn UniaxialMaterial>, eps0: f64) -> Result<Self, MaterialError> {
        let eps0 = finite(NAME, "eps0", eps0)?;
        material.set_trial(eps0, 0.0)?;
        material.commit();
        Ok(Self { material, eps0 })
    }
}

impl UniaxialMaterial for InitStrainMaterial {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.material.save_state(w)?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.material.restore_state(r)?;
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        self.material.set_trial(strain + self.eps0, strain_rate)
    }
    fn strain(&self) -> f64 {
        self.material.strain()
    }
    fn stress(&self) -> f64 {
        self.material.stress()
    }
    fn tangent(&self) -> f64 {
        self.material.tangent()
    }
    fn rate_tangent(&self) -> f64 {
        self.material.rate_tangent()
    }
    fn initial_tangent(&self) -> f64 {
        self.material.initial_tangent()
    }
    fn commit(&mut self) {
        self.material.commit();
    }
    fn revert(&mut self) {
        self.material.revert();
    }
    fn revert_to_start(&mut self) {
        self.material.revert_to_start();
        // The wrapped material accepted eps0 at construction; it accepts it again.
        if self.material.set_trial(self.eps0, 0.0).is_ok() {
            self.material.commit();
        }
    }
}
