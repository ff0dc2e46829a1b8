//! Linear-system solvers implementing [`seisfe_kernel::LinearSolver`]: dense LU and
//! `L D L^T` for small models, sparse LU and `L D L^T` (faer, ordering and symbolic
//! factorization once per pattern) for large ones, and [`default_solver`] choosing among
//! them, and [`SymmetryAware`] (LU, or `L D L^T` when the elements declare the model
//! symmetric) behind OpenSees's general `system` commands.

mod csc;
mod default;
pub(crate) mod dense;
mod dense_cholesky;
mod dense_lu;
mod pivot;
pub(crate) mod random;
mod skyline;
mod sparse_cholesky;
mod sparse_lu;
mod symmetry_aware;
mod workspace;

pub use default::{default_solver, DENSE_LIMIT};
pub use dense_cholesky::DenseCholesky;
pub use dense_lu::DenseLu;
pub use pivot::DEFAULT_PIVOT_TOLERANCE;
pub use skyline::SkylineLdlt;
pub use sparse_cholesky::SparseCholesky;
pub use sparse_lu::SparseLu;
pub use symmetry_aware::{Storage, SymmetryAware};

pub(crate) use csc::{check_values, validate};
