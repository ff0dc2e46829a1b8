//! Materials in parallel (OpenSees `Parallel`).

use crate::validate::invalid;
use seisfe_kernel::{MaterialError, UniaxialMaterial};

const NAME: &str = "Parallel";

/// Materials sharing one strain, OpenSees `uniaxialMaterial Parallel tag1 tag2 ...`:
/// stress, tangent, rate tangent and initial tangent are the sums of the components'.
/// E.g. a yielding spring plus a viscous damper in one zero-length direction.
#[derive(Clone, Debug)]
pub struct Parallel {
    materials: Vec<Box<dyn UniaxialMaterial>>,
}

impl Parallel {
    /// Parallel composition of at least one material.
    pub fn new(materials: Vec<Box<dyn UniaxialMaterial>>) -> Result<Self, MaterialError> {
        if materials.is_empty() {
            return Err(invalid(
                NAME,
                "materials",
                0.0,
                "at least one material is needed",
            ));
        }
        Ok(Self { materials })
    }

    /// The component materials.
    pub fn materials(&self) -> &[Box<dyn UniaxialMaterial>] {
        &self.materials
    }

    fn sum(&self, f: impl Fn(&dyn UniaxialMaterial) -> f64) -> f64 {
        self.materials.iter().map(|m| f(m.as_ref())).sum()
    }
}

impl UniaxialMaterial for Parallel {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        for m in &self.materials {
            m.save_state(w)?;
        }
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        for m in &mut self.materials {
            m.restore_state(r)?;
        }
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        self.materials
            .iter_mut()
            .try_for_each(|m| m.set_trial(strain, strain_rate))
    }
    fn strain(&self) -> f64 {
        self.materials[0].strain()
    }
    fn stress(&self) -> f64 {
        self.sum(|m| m.stress())
    }
    fn tangent(&self) -> f64 {
        self.sum(|m| m.tangent())
    }
    fn rate_tangent(&self) -> f64 {
        self.sum(|m| m.rate_tangent())
    }
    fn initial_tangent(&self) -> f64 {
        self.sum(|m| m.initial_tangent())
    }
    fn commit(&mut self) {
        self.materials.iter_mut().for_each(|m| m.commit());
    }
    fn revert(&mut self) {
        self.materials.iter_mut().for_each(|m| m.revert());
    }
    fn revert_to_start(&mut self) {
        self.materials.iter_mut().for_each(|m| m.revert_to_start());
    }
}
