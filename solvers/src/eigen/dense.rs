//! Dense generalized symmetric eigen solver with static condensation of massless DOFs.

use faer::linalg::triangular_solve::{
    solve_lower_triangular_in_place, solve_upper_triangular_in_place,
};
use faer::{Mat, MatRef, Par, Side};
use seisfe_kernel::{EigenSolution, EigenSolver, LinearSolver, SolveError, SparsityPattern};

use super::problem::{check, mass_normalized};
use crate::linear::dense::{scatter, Triangle};
use crate::linear::DenseCholesky;

/// All modes of `K phi = lambda M phi` by dense linear algebra (faer), the analogue of
/// OpenSees's `eigen -fullGenLapack`; for models up to a few thousand DOFs.
///
/// DOFs without mass (`0`) are condensed statically, `K_c = K_mm - K_m0 K_00^-1 K_0m`; the
/// Cholesky factor `M_mm = L L^T` (diagonal or consistent mass) turns `K_c phi_m = lambda
/// M_mm phi_m` into the standard symmetric problem `L^-1 K_c L^-T y = lambda y`, solved by
/// faer's self-adjoint eigen decomposition; then `phi_m = L^-T y` and the massless DOFs
/// follow from `phi_0 = -K_00^-1 K_0m phi_m`. Returns the lowest `n_modes` eigenvalues
/// (the highest with [`largest`](Self::largest)), ascending, with mass-normalized vectors.
#[derive(Clone, Debug)]
pub struct DenseGeneralizedEigen {
    par: Par,
    largest: bool,
}

impl Default for DenseGeneralizedEigen {
    fn default() -> Self {
        Self::new()
    }
}

impl DenseGeneralizedEigen {
    /// A sequential solver.
    pub fn new() -> Self {
        Self {
            par: Par::Seq,
            largest: false,
        }
    }

    /// Returns the `n_modes` largest eigenvalues instead of the smallest, still ascending
    /// (OpenSees's `eigen -findLargest` with its default ARPACK solver).
    pub fn largest(mut self, largest: bool) -> Self {
        self.largest = largest;
        self
    }

    /// Sets faer's parallelism (default sequential).
    pub fn with_parallelism(mut self, par: Par) -> Self {
        self.par = par;
        self
    }
}

/// Rows `rows` and columns `cols` of `a`.
fn sub(a: MatRef<'_, f64>, rows: &[usize], cols: &[usize]) -> Mat<f64> {
    Mat::from_fn(rows.len(), cols.len(), |i, j| a[(rows[i], cols[j])])
}

/// `K_00^-1 K_0m` for the massless DOFs `zero` and the massive DOFs `mass`.
fn condensation(
    k: MatRef<'_, f64>,
    zero: &[usize],
    mass: &[usize],
) -> Result<Mat<f64>, SolveError> {
    let nz = zero.len();
    let k00 = sub(k, zero, zero);
    let dense =
        SparsityPattern::from_entries(nz, (0..nz).flat_map(|c| (0..nz).map(move |r| (r, c))));
    let values: Vec<f64> = (0..nz)
        .flat_map(|c| (0..nz).map(move |r| (r, c)))
        .map(|(r, c)| k00[(r, c)])
        .collect();
    let mut solver = DenseCholesky::indefinite();
    solver.analyze(&dense)?;
    solver.factor(&values).map_err(|e| match e {
        SolveError::Singular { equation, pivot } => SolveError::Singular {
            equation: zero[equation],
            pivot,
        },
        other => other,
    })?;
    let mut x = sub(k, zero, mass);
    let mut column = vec![0.0; nz];
    for j in 0..x.ncols() {
        column
            .iter_mut()
            .enumerate()
            .for_each(|(i, c)| *c = x[(i, j)]);
        solver.solve(&mut column)?;
        column.iter().enumerate().for_each(|(i, &c)| x[(i, j)] = c);
    }
    Ok(x)
}

impl EigenSolver for DenseGeneralizedEigen {
    fn name(&self) -> &'static str {
        "DenseGeneralizedEigen"
    }

    /// Solved on a scoped thread of its own: faer's AVX-512 kernels leave the upper halves of
    /// the vector registers dirty, and on such a thread every later SSE instruction pays a
    /// transition penalty (libm's `pow`, two calls per Steel02 update, ran ~10x slower in a
    /// fiber analysis that followed an eigen analysis on the same thread).
    fn solve(
        &mut self,
        pattern: &SparsityPattern,
        k: &[f64],
        m: &[f64],
        n_modes: usize,
    ) -> Result<EigenSolution, SolveError> {
        let this = &*self;
        std::thread::scope(|s| {
            s.spawn(|| this.solve_on_this_thread(pattern, k, m, n_modes))
                .join()
                .unwrap_or_else(|_| {
                    Err(SolveError::EigenNotConverged(format!(
                        "{}: the eigen thread panicked",
                        this.name()
                    )))
                })
        })
    }
}

impl DenseGeneralizedEigen {
    fn solve_on_this_thread(
        &self,
        pattern: &SparsityPattern,
        k: &[f64],
        m: &[f64],
        n_modes: usize,
    ) -> Result<EigenSolution, SolveError> {
        let split = check(self.name(), pattern, k, m, n_modes)?;
        let n = pattern.n;
        let (mass, zero): (Vec<usize>, Vec<usize>) = (0..n).partition(|&i| split.massive[i]);
        let mut kd = Mat::zeros(n, n);
        scatter(pattern, k, Triangle::Full, kd.as_mut());
        let mut md = Mat::zeros(n, n);
        scatter(pattern, m, Triangle::Full, md.as_mut());

        let mut kc = sub(kd.as_ref(), &mass, &mass);
        let x = if zero.is_empty() {
            None
        } else {
            let x = condensation(kd.as_ref(), &zero, &mass)?;
            kc -= sub(kd.as_ref(), &mass, &zero) * &x;
            Some(x)
        };
        let mmm = sub(md.as_ref(), &mass, &mass);
        let llt = mmm.llt(Side::Lower).map_err(|e| match e {
            faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index } => {
                SolveError::Usage(format!(
                    "{}: mass matrix is not positive definite on its massive DOFs (equation {})",
                    self.name(),
                    mass[index]
                ))
            }
        })?;
        let l = llt.L();
        // A = L^-1 K_c L^-T, using the symmetry of K_c.
        solve_lower_triangular_in_place(l, kc.as_mut(), self.par);
        let mut a = kc.transpose().to_owned();
        solve_lower_triangular_in_place(l, a.as_mut(), self.par);
        let a = Mat::from_fn(a.nrows(), a.ncols(), |i, j| 0.5 * (a[(i, j)] + a[(j, i)]));
        let evd = a
            .self_adjoint_eigen(Side::Lower)
            .map_err(|e| SolveError::EigenNotConverged(format!("{}: {e:?}", self.name())))?;
        let s = evd.S().column_vector();
        let mut order: Vec<usize> = (0..s.nrows()).collect();
        order.sort_by(|&i, &j| s[i].total_cmp(&s[j]));
        if self.largest {
            order.drain(..order.len() - n_modes);
        } else {
            order.truncate(n_modes);
        }
        let mut y = Mat::from_fn(mass.len(), n_modes, |i, j| evd.U()[(i, order[j])]);
        solve_upper_triangular_in_place(l.transpose(), y.as_mut(), self.par);
        let y0 = x.map(|x| -(&x * &y));
        let vectors = (0..n_modes)
            .map(|j| {
                let mut v = vec![0.0; n];
                mass.iter().enumerate().for_each(|(i, &d)| v[d] = y[(i, j)]);
                if let Some(y0) = &y0 {
                    zero.iter()
                        .enumerate()
                        .for_each(|(i, &d)| v[d] = y0[(i, j)]);
                }
                v
            })
            .collect();
        let eigenvalues = order.iter().map(|&i| s[i]).collect();
        mass_normalized(pattern, m, eigenvalues, vectors)
    }
}
