//! The element trait. Elements get their trial state from the kernel (gathered slices) and
//! never hold references into the domain, so their state determination runs in parallel.

use crate::material::MaterialError;
use crate::response::Response;
use crate::tags::NodeIdx;
use faer::MatMut;
use thiserror::Error;

/// Trial state of one element, gathered by the kernel in element DOF order
/// (node 0 DOFs 0..ndf, node 1 DOFs 0..ndf, ...). Displacements are total (not increments).
#[derive(Clone, Copy, Debug)]
pub struct ElementTrial<'a> {
    /// Trial displacements.
    pub u: &'a [f64],
    /// Trial velocities.
    pub v: &'a [f64],
    /// Trial accelerations.
    pub a: &'a [f64],
    /// Trial displacements at the last committed step (for incremental formulations).
    pub u_committed: &'a [f64],
    /// Time step (0 in static analysis).
    pub dt: f64,
    /// Time (pseudo time in static analysis).
    pub time: f64,
}

/// Error raised by an element, without its tag (the kernel adds it).
#[derive(Debug, Clone, Error, PartialEq)]
pub enum ElementError {
    /// A material or section of the element failed.
    #[error("material: {0}")]
    Material(#[from] MaterialError),
    /// Invalid construction input (geometry, parameters, node count).
    #[error("invalid input: {0}")]
    InvalidInput(String),
    /// An element-level iteration (force-based elements) did not converge.
    #[error("element iteration did not converge after {iterations} iterations (norm {norm:e})")]
    NotConverged {
        /// Iterations performed.
        iterations: usize,
        /// Last norm.
        norm: f64,
    },
    /// A non-finite trial input or result.
    #[error("non-finite value in {0}")]
    NonFinite(&'static str),
}

/// A finite element.
///
/// Matrices are written into caller-owned views of size `num_dof() x num_dof()` that the kernel
/// zeroes first; forces are global, in element DOF order, and include rate-dependent forces.
pub trait Element: Send + Sync + dyn_clone::DynClone + std::fmt::Debug {
    /// Type name as in OpenSees (`truss`, `zeroLength`, ...).
    fn type_name(&self) -> &'static str;
    /// The nodes, in element order.
    fn nodes(&self) -> &[NodeIdx];
    /// DOFs per node the element uses (the node's first `ndf` DOFs).
    fn ndf(&self) -> usize;
    /// Total element DOFs.
    fn num_dof(&self) -> usize {
        self.nodes().len() * self.ndf()
    }
    /// Relative cost of one [`Element::update`], in units of an elastic element's (default 1;
    /// a beam-column with fiber sections: its fibers over all integration points). The
    /// assembler updates the elements in parallel when their total cost reaches its
    /// threshold ([`crate::Analysis::set_parallel_threshold`]), on the threads of the rayon
    /// pool the analysis runs in (`seisfe run --threads N`).
    fn state_cost(&self) -> usize {
        1
    }
    /// Whether the tangent, damping and mass matrices are the same at every trial state
    /// (a linear elastic element on a linear transformation; default false). When every
    /// element of a model says so, the analysis factors the system once per step size and
    /// reuses the factors in every iteration and step, as OpenSees's `algorithm Linear`
    /// does, but without the user having to choose it.
    fn constant_tangent(&self) -> bool {
        false
    }
    /// Whether [`Element::tangent`], [`Element::initial_stiffness`] and
    /// [`Element::damping`] are symmetric matrices at every trial state (default false).
    /// When every element of a model says so, a general `system` (`UmfPack`,
    /// `BandGeneral`, `FullGeneral`, ...) factors with `L D L^T` instead of LU: half the
    /// storage and about half the work, and the same solution to rounding.
    fn symmetric_tangent(&self) -> bool {
        false
    }
    /// State determination at the trial state.
    fn update(&mut self, trial: &ElementTrial<'_>) -> Result<(), ElementError>;
    /// Resisting force at the trial state (global coordinates).
    fn resisting_force(&self) -> &[f64];
    /// d force / d u at the trial state.
    fn tangent(&self, k: MatMut<'_, f64>);
    /// Stiffness of the virgin element at its initial geometry.
    fn initial_stiffness(&self, k: MatMut<'_, f64>);
    /// Whether the domain's Rayleigh damping (`rayleigh alphaM betaK betaKinit betaKcomm`,
    /// [`crate::Rayleigh`]) acts on this element: its mass-proportional part on the element's
    /// own mass and its stiffness-proportional parts on the element's stiffness. As in
    /// OpenSees, every element takes it (`Element::getDamp`) except those with a
    /// `-doRayleigh` flag (truss, corotTruss, zeroLength, zeroLengthSection, twoNodeLink),
    /// which take it only with `-doRayleigh 1`. Nodal masses always take `alphaM`.
    fn rayleigh_damping(&self) -> bool {
        true
    }
    /// Whether [`Element::damping`] is non-zero (lets the kernel skip it).
    fn has_damping(&self) -> bool {
        false
    }
    /// d force / d v at the trial state.
    fn damping(&self, _c: MatMut<'_, f64>) {}
    /// Whether [`Element::mass`] is non-zero.
    fn has_mass(&self) -> bool {
        false
    }
    /// Mass matrix (constant).
    fn mass(&self, _m: MatMut<'_, f64>) {}
    /// Accepts the trial state.
    fn commit(&mut self) -> Result<(), ElementError>;
    /// Returns to the committed state.
    fn revert(&mut self);
    /// Returns to the virgin state.
    fn revert_to_start(&mut self);
    /// Answers a recorder query; `None` if the element does not know it.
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
    /// Reads back what [`Element::save_state`] wrote into a component built with the same
    /// parameters; it then responds bit for bit as the saved one. The default refuses.
    fn restore_state(
        &mut self,
        _r: &mut crate::snapshot::StateReader<'_>,
    ) -> Result<(), crate::snapshot::StateError> {
        Err(crate::snapshot::unsupported(self.type_name()))
    }
}

dyn_clone::clone_trait_object!(Element);
