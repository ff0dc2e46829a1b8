//! Strain limits on a wrapped material (OpenSees `MinMax`, class `MinMaxMaterial`).

use crate::validate::{finite, invalid};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};

const NAME: &str = "MinMax";

/// OpenSees's tangent of a failed material, as a fraction of the wrapped initial tangent.
const FAILED_TANGENT: f64 = 1.0e-8;

/// A material that fails for good once a committed strain reaches a limit, OpenSees
/// `uniaxialMaterial MinMax tag otherTag <-min minStrain> <-max maxStrain>` (defaults
/// `∓1e16`, i.e. none).
///
/// A trial strain `>= max` or `<= min` gives zero stress and the tangent `1e-8 E0` of the
/// wrapped material (`E0` its initial tangent); committing such a state makes the failure
/// permanent (the wrapped material is then never updated again). Otherwise it is the wrapped
/// material. As OpenSees's `MinMaxMaterial`, except that `revert` also clears a trial failure
/// (OpenSees keeps returning the failed stress until the next trial).
#[derive(Clone, Debug)]
pub struct MinMax {
    material: Box<dyn UniaxialMaterial>,
    min: f64,
    max: f64,
    strain: f64,
    trial_failed: bool,
    committed_failed: bool,
    committed_strain: f64,
}

impl MinMax {
    /// Wraps `material` with the strain limits `min < max`.
    pub fn new(
        material: Box<dyn UniaxialMaterial>,
        min: f64,
        max: f64,
    ) -> Result<Self, MaterialError> {
        let min = finite(NAME, "-min", min)?;
        let max = finite(NAME, "-max", max)?;
        if min >= max {
            return Err(invalid(NAME, "-max", max, "must exceed -min"));
        }
        Ok(Self {
            material,
            min,
            max,
            strain: 0.0,
            trial_failed: false,
            committed_failed: false,
            committed_strain: 0.0,
        })
    }

    /// Whether the trial state has failed.
    pub fn failed(&self) -> bool {
        self.trial_failed
    }
}

impl UniaxialMaterial for MinMax {
    fn save_state(
        &self,
        w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.material.save_state(w)?;
        w.put(&(
            self.strain,
            self.trial_failed,
            self.committed_failed,
            self.committed_strain,
        ))?;
        Ok(())
    }
    fn restore_state(
        &mut self,
        r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        self.material.restore_state(r)?;
        (
            self.strain,
            self.trial_failed,
            self.committed_failed,
            self.committed_strain,
        ) = r.get()?;
        Ok(())
    }
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        self.strain = strain;
        if self.committed_failed {
            return Ok(());
        }
        self.trial_failed = strain >= self.max || strain <= self.min;
        if self.trial_failed {
            Ok(())
        } else {
            self.material.set_trial(strain, strain_rate)
        }
    }
    fn strain(&self) -> f64 {
        self.strain
    }
    fn stress(&self) -> f64 {
        if self.trial_failed {
            0.0
        } else {
            self.material.stress()
        }
    }
    fn tangent(&self) -> f64 {
        if self.trial_failed {
            FAILED_TANGENT * self.material.initial_tangent()
        } else {
            self.material.tangent()
        }
    }
    fn rate_tangent(&self) -> f64 {
        if self.trial_failed {
            0.0
        } else {
            self.material.rate_tangent()
        }
    }
    fn initial_tangent(&self) -> f64 {
        self.material.initial_tangent()
    }
    fn commit(&mut self) {
        self.committed_failed = self.trial_failed;
        self.committed_strain = self.strain;
        if !self.trial_failed {
            self.material.commit();
        }
    }
    fn revert(&mut self) {
        self.strain = self.committed_strain;
        self.trial_failed = self.committed_failed;
        if !self.committed_failed {
            self.material.revert();
        }
    }
    fn revert_to_start(&mut self) {
        self.strain = 0.0;
        self.committed_strain = 0.0;
        self.trial_failed = false;
        self.committed_failed = false;
        self.material.revert_to_start();
    }
}
