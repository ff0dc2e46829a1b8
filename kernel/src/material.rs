//! The uniaxial material and section traits: OpenSees's trial / commit / revert protocol.

use crate::response::Response;
use faer::MatMut;
use thiserror::Error;

/// Error raised by a material or section (construction or state determination).
#[derive(Debug, Clone, Error, PartialEq)]
pub enum MaterialError {
    /// A constructor parameter lies outside its domain.
    #[error("{material}: parameter `{parameter}` = {value}: {reason}")]
    InvalidParameter {
        /// Material type name, e.g. `Steel01`.
        material: &'static str,
        /// Parameter name as in the OpenSees command.
        parameter: &'static str,
        /// The offending value.
        value: f64,
        /// What is wrong with it.
        reason: String,
    },
    /// A trial strain, strain rate or deformation that is NaN or infinite.
    #[error("{material}: non-finite trial input {value}")]
    NonFinite {
        /// Material or section type name.
        material: &'static str,
        /// The non-finite value received.
        value: f64,
    },
    /// A local (return-mapping or implicit) iteration did not converge.
    #[error("{material}: local iteration did not converge after {iterations} iterations (residual {residual:e})")]
    NotConverged {
        /// Material type name.
        material: &'static str,
        /// Iterations performed.
        iterations: usize,
        /// Last residual norm.
        residual: f64,
    },
    /// Anything else, with an explanation.
    #[error("{material}: {message}")]
    Other {
        /// Material or section type name.
        material: &'static str,
        /// What went wrong.
        message: String,
    },
}

/// Returns `Err(MaterialError::NonFinite)` unless every value is finite.
#[inline]
pub fn check_finite(material: &'static str, values: &[f64]) -> Result<(), MaterialError> {
    match values.iter().find(|v| !v.is_finite()) {
        Some(&value) => Err(MaterialError::NonFinite { material, value }),
        None => Ok(()),
    }
}

/// A uniaxial stress-strain (or force-deformation) law.
///
/// Protocol (as OpenSees): `set_trial` may be called many times per step; it always starts
/// from the last *committed* state. `commit` accepts the trial state, `revert` discards it,
/// `revert_to_start` returns to the virgin state.
pub trait UniaxialMaterial: Send + Sync + dyn_clone::DynClone + std::fmt::Debug {
    /// Type name as in OpenSees (`Steel01`, `Viscous`, ...).
    fn type_name(&self) -> &'static str;
    /// Sets the trial strain and strain rate and determines the trial stress and tangents.
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError>;
    /// Trial strain.
    fn strain(&self) -> f64;
    /// Trial stress.
    fn stress(&self) -> f64;
    /// d stress / d strain at the trial state.
    fn tangent(&self) -> f64;
    /// d stress / d strain rate at the trial state (non-zero for rate-dependent materials).
    fn rate_tangent(&self) -> f64 {
        0.0
    }
    /// Tangent of the virgin material.
    fn initial_tangent(&self) -> f64;
    /// Whether [`UniaxialMaterial::tangent`] and [`UniaxialMaterial::rate_tangent`] are the
    /// same at every trial state (linear elastic or linear viscous; default false). Elements
    /// built only of such materials report [`crate::Element::constant_tangent`].
    fn constant_tangent(&self) -> bool {
        false
    }
    /// Accepts the trial state.
    fn commit(&mut self);
    /// Returns the trial state to the last committed state.
    fn revert(&mut self);
    /// Returns to the virgin state.
    fn revert_to_start(&mut self);
    /// Writes the history this component needs to go on (its trial and committed state)
    /// for a checkpoint ([`crate::snapshot`]). The default refuses, naming the component.
    fn save_state(
        &self,
        _w: &mut crate::snapshot::StateWriter,
    ) -> Result<(), crate::snapshot::StateError> {
        Err(crate::snapshot::unsupported(self.type_name()))
    }
    /// Reads back what [`UniaxialMaterial::save_state`] wrote into a component built with the same
    /// parameters; it then responds bit for bit as the saved one. The default refuses.
    fn restore_state(
        &mut self,
        _r: &mut crate::snapshot::StateReader<'_>,
    ) -> Result<(), crate::snapshot::StateError> {
        Err(crate::snapshot::unsupported(self.type_name()))
    }
}

dyn_clone::clone_trait_object!(UniaxialMaterial);

/// A stress resultant a section carries, in OpenSees's section-code order.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub enum SectionCode {
    /// Axial force (deformation: axial strain).
    P,
    /// Bending moment about local z (deformation: curvature about z).
    Mz,
    /// Bending moment about local y.
    My,
    /// Shear along local y (deformation: shear strain).
    Vy,
    /// Shear along local z.
    Vz,
    /// Torsion (deformation: twist per length).
    T,
}

/// A cross-section: generalized deformations -> stress resultants.
pub trait Section: Send + Sync + dyn_clone::DynClone + std::fmt::Debug {
    /// Type name (`Elastic`, `Fiber`, `Aggregator`, ...).
    fn type_name(&self) -> &'static str;
    /// The resultants this section carries, in order.
    fn codes(&self) -> &[SectionCode];
    /// Number of resultants.
    fn order(&self) -> usize {
        self.codes().len()
    }
    /// Sets the trial deformation (length `order()`), from the committed state.
    fn set_trial(&mut self, deformation: &[f64]) -> Result<(), MaterialError>;
    /// Relative cost of one [`Section::set_trial`], in uniaxial material updates (default 1;
    /// a fiber section: its fibers). Elements add their sections' costs up in
    /// [`crate::Element::state_cost`], which decides whether a model's elements are updated
    /// in parallel.
    fn state_cost(&self) -> usize {
        1
    }
    /// Trial deformation.
    fn deformation(&self) -> &[f64];
    /// Trial stress resultants.
    fn resultant(&self) -> &[f64];
    /// Writes the trial tangent (order x order) into `k`.
    fn tangent(&self, k: MatMut<'_, f64>);
    /// Writes the initial tangent into `k`.
    fn initial_tangent(&self, k: MatMut<'_, f64>);
    /// Accepts the trial state.
    fn commit(&mut self);
    /// Returns to the committed state.
    fn revert(&mut self);
    /// Returns to the virgin state.
    fn revert_to_start(&mut self);
    /// Answers a recorder query (e.g. a fiber's stress and strain); `None` if unknown.
    fn response(&self, _query: &Response) -> Option<Vec<f64>> {
        None
    }
    /// Writes the history this component needs to go on (its trial and committed state)
    /// for a checkpoint ([`crate::snapshot`]). The default refuses, naming the component.
    fn save_state(
        &self,
        _w: &mut crate::snapshot::StateWriter,
    ) -> Result<(), crate::snapshot::StateError> {
        Err(crate::snapshot::unsupported(self.type_name()))
    }
    /// Reads back what [`Section::save_state`] wrote into a component built with the same
    /// parameters; it then responds bit for bit as the saved one. The default refuses.
    fn restore_state(
        &mut self,
        _r: &mut crate::snapshot::StateReader<'_>,
    ) -> Result<(), crate::snapshot::StateError> {
        Err(crate::snapshot::unsupported(self.type_name()))
    }
}

dyn_clone::clone_trait_object!(Section);
