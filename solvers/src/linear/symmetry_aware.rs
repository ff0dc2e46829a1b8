//! A general solver that factors with `L D L^T` when the model declares its matrices
//! symmetric, and with LU otherwise or when `L D L^T` meets a zero pivot.

use seisfe_kernel::{LinearSolver, SolveError, SparsityPattern};

use super::{DenseCholesky, DenseLu, SkylineLdlt, SparseCholesky, SparseLu, DENSE_LIMIT};

/// Which factorization holds the current factors.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Active {
    None,
    Symmetric,
    General,
}

/// Dense or sparse storage of the factors.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Storage {
    /// Dense below [`DENSE_LIMIT`] equations, sparse from it on.
    BySize,
    /// Always dense (OpenSees `FullGeneral`).
    Dense,
    /// Always sparse.
    Sparse,
}

/// The solver behind OpenSees's general `system` commands (`UmfPack`, `SparseGeneral`,
/// `BandGeneral`, `FullGeneral`, ...): LU with partial pivoting, except when the analysis
/// says every matrix it factors is symmetric ([`LinearSolver::set_symmetric`], from the
/// elements' [`seisfe_kernel::Element::symmetric_tangent`]). Then it factors with
/// `L D L^T` (negative pivots accepted): the same solution to rounding with half the
/// factor storage and about half the work; small systems whose profile is at most half
/// the dense triangle use the profile form ([`SkylineLdlt`]). A symmetric matrix whose `L D L^T` has a zero
/// pivot without being singular (a zero diagonal that pivoting would avoid) is factored
/// with LU instead, so the answer never depends on the shortcut; the LU solver and its
/// symbolic analysis are then made once, on first need.
pub struct SymmetryAware {
    storage: Storage,
    use_symmetric: bool,
    dense: bool,
    symmetric: Option<Box<dyn LinearSolver>>,
    general: Option<Box<dyn LinearSolver>>,
    /// The pattern, kept while the general solver has not analysed it.
    pending: Option<SparsityPattern>,
    active: Active,
}

impl SymmetryAware {
    /// A general solver with the given storage of its factors.
    pub fn new(storage: Storage) -> Self {
        Self {
            storage,
            use_symmetric: false,
            dense: storage == Storage::Dense,
            symmetric: None,
            general: None,
            pending: None,
            active: Active::None,
        }
    }

    /// Whether the last successful factorization was `L D L^T`.
    pub fn factored_symmetric(&self) -> bool {
        self.active == Active::Symmetric
    }

    /// LU with the storage chosen at `analyze`, its symbolic analysis done on `pattern`.
    fn lu(&self, pattern: &SparsityPattern) -> Result<Box<dyn LinearSolver>, SolveError> {
        let mut lu: Box<dyn LinearSolver> = if self.dense {
            Box::new(DenseLu::new())
        } else {
            Box::new(SparseLu::new())
        };
        lu.analyze(pattern)?;
        Ok(lu)
    }

    fn factor_general(&mut self, values: &[f64]) -> Result<(), SolveError> {
        // a symmetric model meets LU only after a zero pivot: analyse its pattern now
        if let Some(pattern) = self.pending.take() {
            self.general = Some(self.lu(&pattern)?);
        }
        let lu = self.general.as_mut().ok_or_else(not_analyzed)?;
        lu.factor(values)?;
        self.active = Active::General;
        Ok(())
    }
}

impl std::fmt::Debug for SymmetryAware {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SymmetryAware")
            .field("storage", &self.storage)
            .field("solver", &self.name())
            .field("active", &self.active)
            .finish()
    }
}

fn not_analyzed() -> SolveError {
    SolveError::Usage("general solver: factor called before analyze".into())
}

impl LinearSolver for SymmetryAware {
    fn name(&self) -> &'static str {
        match (self.dense, self.use_symmetric) {
            (true, false) => "DenseLu",
            (true, true) => "DenseLu (L D L^T: symmetric model)",
            (false, false) => "SparseLu",
            (false, true) => "SparseLu (L D L^T: symmetric model)",
        }
    }

    fn set_symmetric(&mut self, symmetric: bool) {
        self.use_symmetric = symmetric;
    }

    fn analyze(&mut self, pattern: &SparsityPattern) -> Result<(), SolveError> {
        self.active = Active::None;
        self.dense = match self.storage {
            Storage::BySize => pattern.n < DENSE_LIMIT,
            Storage::Dense => true,
            Storage::Sparse => false,
        };
        self.general = None;
        self.symmetric = None;
        self.pending = None;
        if self.use_symmetric {
            let n = pattern.n;
            let mut ldlt: Box<dyn LinearSolver> = if self.dense {
                // a narrow profile (RCM numbering of a frame) is cheaper than the full
                // triangle: half of it or less is stored in profile form
                if 2 * SkylineLdlt::profile_size(pattern) <= n * (n + 1) / 2 {
                    Box::new(SkylineLdlt::new())
                } else {
                    Box::new(DenseCholesky::indefinite())
                }
            } else {
                Box::new(SparseCholesky::indefinite())
            };
            ldlt.analyze(pattern)?;
            self.symmetric = Some(ldlt);
            self.pending = Some(pattern.clone());
        } else {
            self.general = Some(self.lu(pattern)?);
        }
        Ok(())
    }

    fn factor(&mut self, values: &[f64]) -> Result<(), SolveError> {
        self.active = Active::None;
        let Some(ldlt) = self.symmetric.as_mut() else {
            return self.factor_general(values);
        };
        match ldlt.factor(values) {
            Ok(()) => {
                self.active = Active::Symmetric;
                Ok(())
            }
            Err(SolveError::Singular { .. } | SolveError::NotPositiveDefinite { .. }) => {
                self.factor_general(values)
            }
            Err(e) => Err(e),
        }
    }

    fn solve(&mut self, b: &mut [f64]) -> Result<(), SolveError> {
        let solver = match self.active {
            Active::Symmetric => self.symmetric.as_mut(),
            Active::General => self.general.as_mut(),
            Active::None => None,
        };
        match solver {
            Some(s) => s.solve(b),
            None => Err(SolveError::Usage(format!(
                "{}: solve called without a successful factor",
                self.name()
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 1D Laplacian with a spring to ground at the first node (symmetric positive
    /// definite), both triangles stored.
    fn laplacian(n: usize) -> (SparsityPattern, Vec<f64>) {
        let entries = (0..n).flat_map(|i| {
            let mut e = vec![(i, i)];
            if i > 0 {
                e.push((i - 1, i));
                e.push((i, i - 1));
            }
            e
        });
        let p = SparsityPattern::from_entries(n, entries);
        let mut v = vec![0.0; p.nnz()];
        for c in 0..n {
            for s in p.col_ptr[c]..p.col_ptr[c + 1] {
                let r = p.row_idx[s];
                v[s] = if r == c { 2.0 } else { -1.0 };
            }
        }
        (p, v)
    }

    #[test]
    fn symmetric_matrix_is_factored_with_ldlt_and_solved_exactly() {
        for mut solver in [
            Box::new(SymmetryAware::new(Storage::Sparse)) as Box<dyn LinearSolver>,
            Box::new(SymmetryAware::new(Storage::Dense)),
        ] {
            let n = 300;
            let (p, v) = laplacian(n);
            solver.set_symmetric(true);
            solver.analyze(&p).unwrap();
            solver.factor(&v).unwrap();
            // A x = e_n has the closed form x_i = (i + 1) / (n + 1) (discrete Green's function)
            let mut b = vec![0.0; n];
            b[n - 1] = 1.0;
            solver.solve(&mut b).unwrap();
            for (i, x) in b.iter().enumerate() {
                let exact = (i + 1) as f64 / (n + 1) as f64;
                assert!((x - exact).abs() < 1e-12, "x[{i}] = {x}, exact {exact}");
            }
        }
    }

    #[test]
    fn zero_pivot_of_ldlt_falls_back_to_lu() {
        // [[0, 1], [1, 0]] is symmetric and non-singular, but its first pivot is zero
        let p = SparsityPattern::from_entries(2, [(0, 0), (1, 0), (0, 1), (1, 1)]);
        let v = [0.0, 1.0, 1.0, 0.0];
        let mut solver = SymmetryAware::new(Storage::Dense);
        solver.set_symmetric(true);
        solver.analyze(&p).unwrap();
        solver.factor(&v).unwrap();
        assert!(!solver.factored_symmetric());
        let mut b = [2.0, 3.0];
        solver.solve(&mut b).unwrap();
        assert_eq!(b, [3.0, 2.0]);
    }

    #[test]
    fn unsymmetric_models_use_lu() {
        let (p, v) = laplacian(250);
        let mut solver = SymmetryAware::new(Storage::Sparse);
        solver.set_symmetric(false);
        solver.analyze(&p).unwrap();
        solver.factor(&v).unwrap();
        assert!(!solver.factored_symmetric());
        solver.set_symmetric(true);
        solver.analyze(&p).unwrap();
        solver.factor(&v).unwrap();
        assert!(solver.factored_symmetric());
    }

    #[test]
    fn solve_before_factor_is_a_usage_error() {
        let mut solver = SymmetryAware::new(Storage::Sparse);
        assert!(matches!(
            solver.solve(&mut [1.0]),
            Err(SolveError::Usage(_))
        ));
    }
}
