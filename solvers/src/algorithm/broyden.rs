use super::dot;
use seisfe_kernel::{
    algorithm::not_converged, Algorithm, AnalysisError, ConvergenceTest, NonlinearSystem,
    StepStats, TestStatus,
};

/// Broyden's method (Eq. 3.3-3.5; OpenSees `Broyden count`), as OpenSees's `Broyden`
/// iterates: each cycle factors the tangent and takes a Newton step; then up to `count`
/// quasi-Newton steps follow, each the Newton correction `K^-1 R` modified by the rank-one
/// updates of the steps `s_i` so far (the product form with `z_n = -K^-1 (R_n - R_{n-1})`,
/// corrected by the earlier pairs). The convergence test is checked after each
/// quasi-Newton step; after `count` of them the cycle starts again with a fresh tangent. An
/// integrator that applies its predictor through the first increment (displacement
/// control) takes it before the first cycle, as OpenSees does in `newStep`.
///
/// The test counts every quasi-Newton step toward its `maxIter` (OpenSees's counts the
/// cycles and checks each cycle's steps with a copy limited to `count`), which changes only
/// when a step that does not converge gives up.
#[derive(Clone, Debug)]
pub struct Broyden {
    count: usize,
    /// The steps `s_1, s_2, ...` of the cycle (OpenSees's `s[1..]`).
    s: Vec<Vec<f64>>,
    /// The `z_1, z_2, ...` of the cycle (OpenSees's `z[1..]`).
    z: Vec<Vec<f64>>,
    /// The last solve of `BroydenUpdate`, `K^-1 (R_n - R_{n-1})`: what OpenSees's test sees
    /// as the increment when the integrator leaves the solution vector alone.
    solved: Vec<f64>,
    r: Vec<f64>,
    x: Vec<f64>,
    du: Vec<f64>,
    resid_old: Vec<f64>,
    resid_new: Vec<f64>,
}

impl Broyden {
    /// With at most `count` rank-one updates between tangent reformations (OpenSees default 10).
    pub fn new(count: usize) -> Self {
        Self {
            count: count.max(1),
            s: Vec::new(),
            z: Vec::new(),
            r: Vec::new(),
            x: Vec::new(),
            du: Vec::new(),
            solved: Vec::new(),
            resid_old: Vec::new(),
            resid_new: Vec::new(),
        }
    }

    /// OpenSees's `BroydenUpdate` for quasi-Newton step `nb` (1-based): forms `z_nb` from
    /// the residual change, then modifies `du` by the updates of `s_1 .. s_nb`.
    fn update(&mut self, sys: &mut dyn NonlinearSystem, nb: usize) -> Result<(), AnalysisError> {
        const EPS: f64 = 1.0e-16;
        for ((x, a), b) in self
            .solved
            .iter_mut()
            .zip(&self.resid_new)
            .zip(&self.resid_old)
        {
            *x = a - b;
        }
        sys.solve(&mut self.solved)?;
        let (earlier, rest) = self.z.split_at_mut(nb - 1);
        let zn = slot(rest, 0, self.solved.len());
        for (z, &x) in zn.iter_mut().zip(&self.solved) {
            *z = -x;
        }
        // OpenSees's 1-based loops over the pairs (s_i, z_i)
        for (si, zi) in self.s.iter().zip(earlier.iter()) {
            let p = -dot(si, zi);
            if p.abs() < EPS {
                break;
            }
            let c = (1.0 / p) * dot(si, zn);
            for ((v, &a), &b) in zn.iter_mut().zip(si).zip(zi) {
                *v += (a + b) * c;
            }
        }
        for (si, zi) in self.s.iter().zip(&self.z).take(nb) {
            let p = -dot(si, zi);
            if p.abs() < EPS {
                break;
            }
            let c = (1.0 / p) * dot(si, &self.du);
            for ((v, &a), &b) in self.du.iter_mut().zip(si).zip(zi) {
                *v += (a + b) * c;
            }
        }
        Ok(())
    }

    /// A cycle's Newton step: the tangent, the residual `R_0` and `x = K^-1 R_0` applied.
    fn newton(&mut self, sys: &mut dyn NonlinearSystem) -> Result<(), AnalysisError> {
        sys.form_tangent(false)?;
        sys.residual(&mut self.r)?;
        self.x.copy_from_slice(&self.r);
        sys.solve(&mut self.x)?;
        sys.increment(&mut self.x)
    }
}

/// Entry `i` of a pool of `n`-vectors kept from step to step (grown on first use).
fn slot(pool: &mut [Vec<f64>], i: usize, n: usize) -> &mut Vec<f64> {
    let v = &mut pool[i];
    v.resize(n, 0.0);
    v
}

impl Default for Broyden {
    fn default() -> Self {
        Self::new(10)
    }
}

impl Algorithm for Broyden {
    fn name(&self) -> String {
        format!("Broyden {}", self.count)
    }
    fn solve_step(
        &mut self,
        sys: &mut dyn NonlinearSystem,
        test: &mut dyn ConvergenceTest,
    ) -> Result<StepStats, AnalysisError> {
        let n = sys.neq();
        for v in [
            &mut self.r,
            &mut self.x,
            &mut self.du,
            &mut self.solved,
            &mut self.resid_old,
            &mut self.resid_new,
        ] {
            v.resize(n, 0.0);
        }
        // the integrator's predictor, when it applies one through the first increment;
        // otherwise this was the first cycle's Newton step
        let predictor = sys.predictor_in_next_increment();
        self.newton(sys)?;
        let mut newton_done = !predictor;
        // the pools of s_1 .. s_{count+1} and z_1 .. z_count
        self.s.resize_with(self.count + 1, Vec::new);
        self.z.resize_with(self.count, Vec::new);
        let mut k = 0;
        loop {
            if !newton_done {
                self.newton(sys)?;
            }
            newton_done = false;
            slot(&mut self.s, 0, n).copy_from_slice(&self.x);
            for (o, &b) in self.resid_old.iter_mut().zip(&self.r) {
                *o = -b;
            }
            sys.residual(&mut self.r)?;
            for nb in 1..=self.count {
                for (o, &b) in self.resid_new.iter_mut().zip(&self.r) {
                    *o = -b;
                }
                self.du.copy_from_slice(&self.r);
                sys.solve(&mut self.du)?;
                self.update(sys, nb)?;
                // OpenSees keeps the step as the algorithm formed it, before the
                // integrator adds its part
                slot(&mut self.s, nb, n).copy_from_slice(&self.du);
                sys.increment(&mut self.du)?;
                std::mem::swap(&mut self.resid_old, &mut self.resid_new);
                sys.residual(&mut self.r)?;
                k += 1;
                // OpenSees's test reads the solution vector: the applied increment where
                // the integrator writes it back (displacement control), else still the
                // update's last solve
                let applied = self.s[nb] != self.du;
                let delta = if applied { &self.du } else { &self.solved };
                match test.check(&self.r, delta) {
                    TestStatus::Converged => {
                        return Ok(StepStats {
                            iterations: k,
                            norm: test.norms().last().copied().unwrap_or(0.0),
                        })
                    }
                    TestStatus::Failed => return Err(not_converged(sys, &self.name(), test)),
                    TestStatus::Continue => {}
                }
            }
        }
    }
}
