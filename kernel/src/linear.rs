//! Interfaces to linear-system and eigen solvers (implemented in `seisfe-solvers`).

use thiserror::Error;

/// Structure of a square sparse matrix in compressed sparse column form, both triangles
/// stored, row indices sorted and unique within each column. Built once per analysis.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SparsityPattern {
    /// Dimension.
    pub n: usize,
    /// Column pointers, length `n + 1`.
    pub col_ptr: Vec<usize>,
    /// Row index of each stored entry.
    pub row_idx: Vec<usize>,
}

impl SparsityPattern {
    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Position of entry (row, col) in the value array, if stored.
    pub fn slot(&self, row: usize, col: usize) -> Option<usize> {
        let range = self.col_ptr[col]..self.col_ptr[col + 1];
        self.row_idx[range.clone()]
            .binary_search(&row)
            .ok()
            .map(|p| range.start + p)
    }

    /// Builds a pattern from (row, col) pairs (duplicates allowed) of an `n x n` matrix.
    pub fn from_entries(n: usize, entries: impl IntoIterator<Item = (usize, usize)>) -> Self {
        let mut cols: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (r, c) in entries {
            cols[c].push(r);
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0);
        for mut rows in cols {
            rows.sort_unstable();
            rows.dedup();
            row_idx.extend_from_slice(&rows);
            col_ptr.push(row_idx.len());
        }
        Self {
            n,
            col_ptr,
            row_idx,
        }
    }

    /// `y = A x` for values `values` on this pattern.
    pub fn mul_vec(&self, values: &[f64], x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        for (c, &xc) in x.iter().enumerate().take(self.n) {
            if xc == 0.0 {
                continue;
            }
            for p in self.col_ptr[c]..self.col_ptr[c + 1] {
                y[self.row_idx[p]] += values[p] * xc;
            }
        }
    }
}

/// Error of a linear or eigen solver. Equation numbers are translated into node and DOF by
/// the kernel before they reach the user.
#[derive(Debug, Clone, Error, PartialEq)]
pub enum SolveError {
    /// Zero (or numerically zero) pivot: the matrix is singular at this equation.
    #[error("matrix is singular at equation {equation} (pivot {pivot:e})")]
    Singular {
        /// Equation index.
        equation: usize,
        /// Pivot value found.
        pivot: f64,
    },
    /// A symmetric positive-definite solver met a matrix that is not.
    #[error("matrix is not positive definite at equation {equation}")]
    NotPositiveDefinite {
        /// Equation index.
        equation: usize,
    },
    /// `factor` or `solve` called before `analyze` / `factor`, or sizes that disagree.
    #[error("solver misuse: {0}")]
    Usage(String),
    /// The eigen solver did not converge.
    #[error("eigen solver did not converge: {0}")]
    EigenNotConverged(String),
    /// Any other backend failure.
    #[error("{0}")]
    Backend(String),
}

/// A linear solver for `A x = b` that reuses the symbolic analysis of a fixed pattern.
pub trait LinearSolver: Send {
    /// Name for logs.
    fn name(&self) -> &'static str;
    /// Told before [`LinearSolver::analyze`] whether every matrix the analysis will factor
    /// is symmetric, because every element declares a symmetric tangent
    /// ([`crate::Element::symmetric_tangent`]). A general solver may then factor with
    /// `L D L^T`; the default ignores it.
    fn set_symmetric(&mut self, _symmetric: bool) {}
    /// Symbolic analysis (ordering, elimination tree) of the pattern; called once per analysis.
    fn analyze(&mut self, pattern: &SparsityPattern) -> Result<(), SolveError>;
    /// Numeric factorization of the values (in pattern order). Symmetric solvers read only the
    /// lower triangle.
    fn factor(&mut self, values: &[f64]) -> Result<(), SolveError>;
    /// Overwrites `b` with the solution of `A x = b` using the last factorization.
    fn solve(&mut self, b: &mut [f64]) -> Result<(), SolveError>;
}

/// Result of a generalized symmetric eigen solve `K phi = lambda M phi`.
#[derive(Clone, Debug, Default)]
pub struct EigenSolution {
    /// Eigenvalues `lambda = omega^2`, ascending.
    pub eigenvalues: Vec<f64>,
    /// Mass-normalized eigenvectors (`phi^T M phi = 1`), one per eigenvalue, length `n`.
    pub vectors: Vec<Vec<f64>>,
}

/// A solver for the lowest modes of `K phi = omega^2 M phi` (K symmetric, M symmetric
/// positive semi-definite; DOFs without mass are condensed / give infinite eigenvalues).
pub trait EigenSolver: Send {
    /// Name for logs.
    fn name(&self) -> &'static str;
    /// Lowest `n_modes` eigenpairs. `k` and `m` are values on the same `pattern`.
    fn solve(
        &mut self,
        pattern: &SparsityPattern,
        k: &[f64],
        m: &[f64],
        n_modes: usize,
    ) -> Result<EigenSolution, SolveError>;
}
