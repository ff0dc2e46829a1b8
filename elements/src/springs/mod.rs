//! Zero-length and finite-length two-node links with one uniaxial material per local
//! direction (OpenSees `zeroLength` and `twoNodeLink`).
//!
//! Each material `i` acts on a basic deformation `d_i = t_i . u` given by a constant row
//! `t_i` of the element DOFs; it receives the strain rate `t_i . v`, so rate-dependent
//! materials (e.g. `Viscous` dampers) work. Force `sum_i t_i s_i`, tangent
//! `sum_i k_i t_i t_i^T`, damping `sum_i c_i t_i t_i^T` (`c_i` the rate tangent).

mod orientation;
mod set;
mod two_node_link;
mod zero_length;

pub(crate) use orientation::direction_coefficients;
pub use orientation::Orientation;
pub use two_node_link::{LinkOptions, TwoNodeLink};
pub use zero_length::ZeroLength;

/// Implements [`seisfe_kernel::Element`] for a type whose field `core` is a
/// [`set::SpringSet`].
macro_rules! delegate_element {
    ($ty:ty) => {
        impl seisfe_kernel::Element for $ty {
            fn type_name(&self) -> &'static str {
                self.core.name
            }
            fn nodes(&self) -> &[seisfe_kernel::NodeIdx] {
                &self.core.nodes
            }
            fn ndf(&self) -> usize {
                self.core.ndf
            }
            fn update(
                &mut self,
                trial: &seisfe_kernel::ElementTrial<'_>,
            ) -> Result<(), seisfe_kernel::ElementError> {
                self.core.update(trial.u, trial.v)
            }
            fn resisting_force(&self) -> &[f64] {
                self.core.force()
            }
            fn tangent(&self, k: faer::MatMut<'_, f64>) {
                self.core.matrix(k, |m| m.tangent());
            }
            fn initial_stiffness(&self, k: faer::MatMut<'_, f64>) {
                self.core.matrix(k, |m| m.initial_tangent());
            }
            fn rayleigh_damping(&self) -> bool {
                self.core.rayleigh
            }
            fn save_state(
                &self,
                w: &mut seisfe_kernel::snapshot::StateWriter,
            ) -> Result<(), seisfe_kernel::snapshot::StateError> {
                self.core.save_state(w)
            }
            fn restore_state(
                &mut self,
                r: &mut seisfe_kernel::snapshot::StateReader<'_>,
            ) -> Result<(), seisfe_kernel::snapshot::StateError> {
                self.core.restore_state(r)
            }
            fn constant_tangent(&self) -> bool {
                self.core.constant()
            }
            /// `sum_i k_i t_i t_i^T` is symmetric for any material tangents.
            fn symmetric_tangent(&self) -> bool {
                true
            }
            fn has_damping(&self) -> bool {
                self.core.rate_dependent()
            }
            fn damping(&self, c: faer::MatMut<'_, f64>) {
                self.core.matrix(c, |m| m.rate_tangent());
            }
            fn commit(&mut self) -> Result<(), seisfe_kernel::ElementError> {
                self.core.commit();
                Ok(())
            }
            fn revert(&mut self) {
                self.core.revert();
            }
            fn revert_to_start(&mut self) {
                self.core.revert_to_start();
            }
            /// `GlobalForce`; `LocalForce` (the basic force of each material, in material
            /// order); `Deformation` (the basic deformation of each material);
            /// `Material { index }` (`[stress, strain, tangent]` of material `index`).
            fn response(&self, query: &seisfe_kernel::Response) -> Option<Vec<f64>> {
                self.core.response(query)
            }
        }
    };
}

pub(crate) use delegate_element;
