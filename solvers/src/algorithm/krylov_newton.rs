use super::dot;
use seisfe_kernel::{
    algorithm::not_converged, Algorithm, AnalysisError, ConvergenceTest, NonlinearSystem,
    StepStats, TestStatus,
};

/// Krylov-accelerated modified Newton (Carlson & Miller 1998; Scott & Fenves 2010;
/// OpenSees `KrylovNewton`). The tangent is factored once per step; each iteration's
/// preconditioned residual `f_k = K^-1 R_k` is corrected by a least-squares combination of
/// the previous increments `v_j` and their images `w_j = f_j - f_{j+1}`:
/// `du = sum c_j v_j + (f_k - sum c_j w_j)` with `c = argmin |f_k - W c|`. The subspace is
/// limited to `max_dim` vectors, after which the tangent is reformed. The subspace holds the
/// corrections as the algorithm forms them (OpenSees's `X`), before the integrator adds its
/// part (displacement control's load-factor term), and starts after a predictor that the
/// integrator applies through the first increment.
#[derive(Clone, Debug)]
pub struct KrylovNewton {
    max_dim: usize,
    v: Vec<Vec<f64>>,
    w: Vec<Vec<f64>>,
    r: Vec<f64>,
    f: Vec<f64>,
    f_prev: Vec<f64>,
    du: Vec<f64>,
}

impl Default for KrylovNewton {
    fn default() -> Self {
        Self::new(3)
    }
}

impl KrylovNewton {
    /// With subspace dimension `max_dim` (OpenSees default 3).
    pub fn new(max_dim: usize) -> Self {
        Self {
            max_dim: max_dim.max(1),
            v: Vec::new(),
            w: Vec::new(),
            r: Vec::new(),
            f: Vec::new(),
            f_prev: Vec::new(),
            du: Vec::new(),
        }
    }
}

/// Least squares `min |b - W c|` by the normal equations with Cholesky (small dimension).
fn least_squares(w: &[Vec<f64>], b: &[f64]) -> Option<Vec<f64>> {
    let m = w.len();
    let mut a = vec![vec![0.0; m]; m];
    let mut rhs = vec![0.0; m];
    for i in 0..m {
        rhs[i] = dot(&w[i], b);
        for j in 0..=i {
            let v = dot(&w[i], &w[j]);
            a[i][j] = v;
            a[j][i] = v;
        }
    }
    // Cholesky
    for j in 0..m {
        let mut d = a[j][j];
        for k in 0..j {
            d -= a[j][k] * a[j][k];
        }
        if d <= 1e-300 {
            return None;
        }
        let d = d.sqrt();
        a[j][j] = d;
        for i in j + 1..m {
            let mut s = a[i][j];
            for k in 0..j {
                s -= a[i][k] * a[j][k];
            }
            a[i][j] = s / d;
        }
    }
    let mut y = rhs;
    for i in 0..m {
        for k in 0..i {
            y[i] -= a[i][k] * y[k];
        }
        y[i] /= a[i][i];
    }
    for i in (0..m).rev() {
        for k in i + 1..m {
            y[i] -= a[k][i] * y[k];
        }
        y[i] /= a[i][i];
    }
    Some(y)
}

impl Algorithm for KrylovNewton {
    fn name(&self) -> String {
        "KrylovNewton".into()
    }
    fn solve_step(
        &mut self,
        sys: &mut dyn NonlinearSystem,
        test: &mut dyn ConvergenceTest,
    ) -> Result<StepStats, AnalysisError> {
        let n = sys.neq();
        self.r.resize(n, 0.0);
        self.f.resize(n, 0.0);
        self.f_prev.resize(n, 0.0);
        self.du.resize(n, 0.0);
        // subspace buffers are kept between steps: `dim` of them are in use
        for buf in self.v.iter_mut().chain(self.w.iter_mut()) {
            buf.resize(n, 0.0);
        }
        let mut dim = 0;
        sys.residual(&mut self.r)?;
        sys.form_tangent(false)?;
        let mut k = 0;
        loop {
            self.f.copy_from_slice(&self.r);
            sys.solve(&mut self.f)?;
            if k > 0 && dim > 0 {
                // image of the last increment: w = f_prev - f
                for ((w, a), b) in self.w[dim - 1].iter_mut().zip(&self.f_prev).zip(&self.f) {
                    *w = a - b;
                }
            }
            self.du.copy_from_slice(&self.f);
            if dim > 0 {
                if let Some(c) = least_squares(&self.w[..dim], &self.f) {
                    for (j, &cj) in c.iter().enumerate() {
                        for i in 0..n {
                            self.du[i] += cj * (self.v[j][i] - self.w[j][i]);
                        }
                    }
                }
            }
            // the subspace keeps the accelerated correction itself (OpenSees's `X`), before
            // the integrator adds anything to it (displacement control: its load-factor part)
            if dim < self.max_dim {
                if self.v.len() <= dim {
                    self.v.push(vec![0.0; n]);
                    self.w.push(vec![0.0; n]);
                }
                self.v[dim].copy_from_slice(&self.du);
            }
            // An integrator that applies its predictor through this increment (displacement
            // control: the whole imposed step, as its load-factor part) has not started the
            // iteration yet: OpenSees applies that predictor before the algorithm runs, so
            // the subspace starts with the next correction.
            let predictor = sys.predictor_in_next_increment();
            sys.increment(&mut self.du)?;
            self.f_prev.copy_from_slice(&self.f);
            sys.residual(&mut self.r)?;
            k += 1;
            match test.check(&self.r, &self.du) {
                TestStatus::Converged => {
                    return Ok(StepStats {
                        iterations: k,
                        norm: test.norms().last().copied().unwrap_or(0.0),
                    })
                }
                TestStatus::Failed => return Err(not_converged(sys, "KrylovNewton", test)),
                TestStatus::Continue => {}
            }
            if dim == self.max_dim {
                // restart the subspace with a fresh tangent
                dim = 0;
                sys.form_tangent(false)?;
                continue;
            }
            if !predictor {
                dim += 1;
            }
        }
    }
}
