//! # seisfe-solvers
//!
//! Linear systems, eigen solvers, integrators, nonlinear algorithms and convergence tests
//! for seisfe, each implementing a trait of `seisfe-kernel`.
//!
//! A linear solver analyses a sparsity pattern once, then factors and solves:
//!
//! ```
//! use seisfe_kernel::{LinearSolver, SparsityPattern};
//! use seisfe_solvers::linear::DenseLu;
//! // [4 1; 2 3] x = [1, 2] has x = [0.1, 0.6] (Cramer's rule, determinant 10)
//! let pattern = SparsityPattern::from_entries(2, [(0, 0), (1, 0), (0, 1), (1, 1)]);
//! let values = [4.0, 2.0, 1.0, 3.0]; // column by column
//! let mut lu = DenseLu::new();
//! lu.analyze(&pattern)?;
//! lu.factor(&values)?;
//! let mut x = [1.0, 2.0];
//! lu.solve(&mut x)?;
//! assert!((x[0] - 0.1).abs() < 1e-15 && (x[1] - 0.6).abs() < 1e-15);
//! # Ok::<(), seisfe_kernel::SolveError>(())
//! ```
//!
//! [`setup::OpenSeesDefaults`] builds a whole [`seisfe_kernel::AnalysisSetup`] with
//! OpenSees's defaults.
#![warn(missing_docs)]
// Index loops over several arrays at once read like the equations they implement.
#![allow(clippy::needless_range_loop)]

pub mod eigen;
pub mod linear;

pub mod algorithm;
pub mod integrator;
pub mod setup;
pub mod substructure;
pub mod test;

pub use algorithm::{
    Broyden, KrylovNewton, LinearAlgorithm, ModifiedNewton, Newton, NewtonLineSearch, TangentChoice,
};
pub use integrator::{
    AlphaOs, CentralDifference, DisplacementControl, GeneralizedAlpha, Hht, LoadControl, Newmark,
};
pub use test::{Measure, NormTest};
