//! Coordinate transformations of two-node frame elements (OpenSees `geomTransf`).
//!
//! A transformation maps the global end displacements of an element to its *basic*
//! deformations and the basic forces back to global end forces and stiffness, including the
//! geometric stiffness. Basic systems are OpenSees's:
//!
//! * 2D (ndf 3): deformations `[elongation, theta_I, theta_J]`, forces `[N, M_I, M_J]`;
//! * 3D (ndf 6): deformations `[elongation, theta_zI, theta_zJ, theta_yI, theta_yJ, twist]`,
//!   forces `[N, Mz_I, Mz_J, My_I, My_J, T]`.
//!
//! Rigid joint offsets (`-jntOffset`) are not implemented.

pub(crate) mod axes;
mod corot2d;
mod corot3d;
mod small;

pub use corot2d::CorotTransf2d;
pub use corot3d::CorotTransf3d;
pub use small::{LinearTransf2d, LinearTransf3d, SmallTransf};

use faer::MatMut;
use seisfe_kernel::ElementError;

/// Global <-> basic transformation of a two-node frame element.
pub trait CoordTransform: Send + Sync + dyn_clone::DynClone + std::fmt::Debug {
    /// Type name as in OpenSees (`Linear`, `PDelta`, `Corotational`).
    fn type_name(&self) -> &'static str;
    /// DOFs per node (3 in 2D, 6 in 3D).
    fn ndf(&self) -> usize;
    /// Number of basic deformations (3 in 2D, 6 in 3D).
    fn num_basic(&self) -> usize;
    /// Undeformed length.
    fn initial_length(&self) -> f64;
    /// Length of the chord at the trial state.
    fn current_length(&self) -> f64;
    /// Initial local axes: rows `x`, `y`, `z` as global 3-vectors (2D: `z` = global Z).
    fn initial_axes(&self) -> [[f64; 3]; 3];
    /// Sets the trial global end displacements (`2 * ndf`, element DOF order) and computes the
    /// basic deformations.
    fn update(&mut self, u: &[f64]) -> Result<(), ElementError>;
    /// Basic deformations at the trial state.
    fn basic_deformation(&self) -> &[f64];
    /// Global end forces (`2 * ndf`) in equilibrium with basic forces `q`.
    fn global_force(&self, q: &[f64], f: &mut [f64]);
    /// Global tangent stiffness: `B^T kb B` plus the geometric stiffness of `q`, where `kb` is
    /// the basic tangent (row-major `num_basic x num_basic`). Added into `k`.
    fn global_stiffness(&self, q: &[f64], kb: &[f64], k: MatMut<'_, f64>);
    /// Stiffness at the undeformed geometry with zero basic forces: `B0^T kb B0`, added into `k`.
    fn initial_global_stiffness(&self, kb: &[f64], k: MatMut<'_, f64>);
    /// Rotates global end forces `f` into the element's current local axes (`local` has the
    /// same length and DOF order).
    fn local_force(&self, f: &[f64], local: &mut [f64]);
    /// Whether the compatibility matrix is constant and there is no geometric stiffness
    /// (`geomTransf Linear`): a constant basic stiffness then gives a constant tangent.
    fn is_linear(&self) -> bool {
        false
    }
    /// Whether the global tangent is symmetric whenever the basic stiffness is.
    fn symmetric_tangent(&self) -> bool {
        false
    }
    /// Accepts the trial state. The basic deformations are unchanged; the derivatives may be
    /// re-expressed relative to the new reference (3D corotational), so an element
    /// recomputes its forces after committing.
    fn commit(&mut self);
    /// Returns to the committed state.
    fn revert(&mut self);
    /// Writes the transformation's state for a checkpoint ([`seisfe_kernel::snapshot`]);
    /// the default refuses, naming the transformation.
    fn save_state(
        &self,
        _w: &mut seisfe_kernel::snapshot::StateWriter,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        Err(seisfe_kernel::snapshot::unsupported(self.type_name()))
    }
    /// Reads back what [`CoordTransform::save_state`] wrote; the default refuses.
    fn restore_state(
        &mut self,
        _r: &mut seisfe_kernel::snapshot::StateReader<'_>,
    ) -> Result<(), seisfe_kernel::snapshot::StateError> {
        Err(seisfe_kernel::snapshot::unsupported(self.type_name()))
    }
    /// Returns to the undeformed state.
    fn revert_to_start(&mut self);
}

dyn_clone::clone_trait_object!(CoordTransform);

/// Local end forces from basic forces `q` as OpenSees's beam-columns report `localForce`
/// (`ElasticBeam2d/3d`, `ForceBeamColumn2d/3d`, `DispBeamColumn2d/3d`): axial `-N, N`, end
/// moments `q`, shears `(M_I + M_J) / L` of the *initial* length `l`, without the P-Delta
/// shear of the transformation. 2D `[N_I, V_I, M_I, N_J, V_J, M_J]`, 3D `[N, Vy, Vz, T, My,
/// Mz]` at I then at J.
pub(crate) fn local_force_from_basic(q: &[f64], l: f64) -> Vec<f64> {
    if q.len() == 3 {
        let v = (q[1] + q[2]) / l;
        vec![-q[0], v, q[1], q[0], -v, q[2]]
    } else {
        let vy = (q[1] + q[2]) / l;
        let vz = (q[3] + q[4]) / l;
        vec![
            -q[0], vy, -vz, -q[5], q[3], q[1], q[0], -vy, vz, q[5], q[4], q[2],
        ]
    }
}

/// Which transformation an element builds (OpenSees `geomTransf Linear | PDelta | Corotational`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GeomTransf {
    /// Small displacements: constant compatibility matrix.
    Linear,
    /// Linear plus the P-Delta geometric stiffness of the axial force.
    PDelta,
    /// Exact rigid-body kinematics (Crisfield's corotational formulation).
    Corotational,
}

impl GeomTransf {
    /// Builds a 2D transformation between nodes at `xi` and `xj` (2 coordinates each).
    pub fn build_2d(self, xi: &[f64], xj: &[f64]) -> Result<Box<dyn CoordTransform>, ElementError> {
        Ok(match self {
            GeomTransf::Linear => Box::new(LinearTransf2d::linear(xi, xj)?),
            GeomTransf::PDelta => Box::new(LinearTransf2d::pdelta(xi, xj)?),
            GeomTransf::Corotational => Box::new(CorotTransf2d::new(xi, xj)?),
        })
    }

    /// Builds a 3D transformation between nodes at `xi` and `xj` (3 coordinates each), with
    /// `vecxz` a vector in the local x-z plane (OpenSees `geomTransf ... vecxzX vecxzY vecxzZ`).
    pub fn build_3d(
        self,
        xi: &[f64],
        xj: &[f64],
        vecxz: [f64; 3],
    ) -> Result<Box<dyn CoordTransform>, ElementError> {
        Ok(match self {
            GeomTransf::Linear => Box::new(LinearTransf3d::linear(xi, xj, vecxz)?),
            GeomTransf::PDelta => Box::new(LinearTransf3d::pdelta(xi, xj, vecxz)?),
            GeomTransf::Corotational => Box::new(CorotTransf3d::new(xi, xj, vecxz)?),
        })
    }
}
