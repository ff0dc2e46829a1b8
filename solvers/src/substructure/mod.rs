//! Substructured (hybrid) time integration as UI-SIMCOR does it (Section 2.1-2.3): a
//! [`Substructure`] takes trial displacements and velocities at its interface DOFs and returns
//! restoring forces and its initial stiffness; an [`AlphaOsCoordinator`] integrates the
//! assembled effective-DOF system with the alpha-OS scheme (Eq. 2.2-2.11), sending the
//! predictor state to every substructure and summing what comes back.

mod coordinator;
mod device;
mod error;
mod fe;

pub use coordinator::{AccelIteration, AlphaOsCoordinator, Interface};
pub use device::{DeviceSubstructure, MappedElement};
pub use error::SubstructureError;
pub use fe::FeSubstructure;

/// A part of a structure that returns restoring forces for imposed interface motion (an FE
/// model, a set of devices, a laboratory specimen).
pub trait Substructure: Send {
    /// A name for error messages.
    fn name(&self) -> &str;
    /// Number of interface DOFs.
    fn num_dof(&self) -> usize;
    /// Imposes the trial displacements `d` and velocities `v` (interface DOF order) at time
    /// `time`, a step `dt` after the committed state, and determines the restoring forces.
    fn set_trial(
        &mut self,
        d: &[f64],
        v: &[f64],
        dt: f64,
        time: f64,
    ) -> Result<(), SubstructureError>;
    /// Restoring forces at the interface DOFs for the last trial.
    fn restoring_force(&self) -> &[f64];
    /// Initial stiffness at the interface DOFs, `num_dof() x num_dof()`, column-major
    /// (`k[i + n j]`).
    fn initial_stiffness(&self) -> Vec<f64>;
    /// Accepts the last trial state.
    fn commit(&mut self) -> Result<(), SubstructureError>;
    /// Adds the tangent `d r / d d` into `k` and the damping tangent `d r / d v` into `c`
    /// (both `num_dof() x num_dof()`, column-major, zeroed by the caller) at the last trial.
    /// Returns `false` (the default) when the substructure cannot give them (a laboratory
    /// specimen): the Newton iteration of Eq. 2.22-2.24 then refuses it; the Broyden
    /// iteration (Eq. 3.3-3.5) needs no tangent.
    fn tangent(&self, _k: &mut [f64], _c: &mut [f64]) -> bool {
        false
    }
}
