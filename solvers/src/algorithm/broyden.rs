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
        let mut zn: Vec<f64> = self
            .resid_new
            .iter()
            .zip(&self.resid_old)
            .map(|(a, b)| a - b)
            .collect();
        sys.solve(&mut zn)?;
        self.solved.copy_from_slice(&zn);
        zn.iter_mut().for_each(|v| *v = -*v);
        // OpenSees's 1-based loops over the pairs (s_i, z_i)
        for i in 1..nb {
            let (si, zi) = (&self.s[i - 1], &self.z[i - 1]);
            let p = -dot(si, zi);
            if p.abs() < EPS {
                break;
            }
            let c = (1.0 / p) * dot(si, &zn);
            for ((v, &a), &b) in zn.iter_mut().zip(si).zip(zi) {
                *v += (a + b) * c;
            }
        }
        self.z[nb - 1] = zn;
        for i in 1..=nb {
            let (si, zi) = (&self.s[i - 1], &self.z[i - 1]);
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
        // a cycle's Newton step: tangent, residual R_0, x = K^-1 R_0 applied
        let newton =
            |me: &mut Self, sys: &mut dyn NonlinearSystem| -> Result<bool, AnalysisError> {
                sys.form_tangent(false)?;
                sys.residual(&mut me.r)?;
                me.x.copy_from_slice(&me.r);
                sys.solve(&mut me.x)?;
                me.du.copy_from_slice(&me.x);
                sys.increment(&mut me.x)?;
                // whether the integrator changed the increment (its predictor)
                Ok(me.x != me.du)
            };
        // the integrator's predictor, when it applies one through the first increment;
        // otherwise this was the first cycle's Newton step
        let mut newton_done = !newton(self, sys)?;
        let mut k = 0;
        loop {
            if !newton_done {
                newton(self, sys)?;
            }
            newton_done = false;
            self.s.clear();
            self.z.clear();
            self.s.push(self.x.clone());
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
                self.z.push(Vec::new());
                self.update(sys, nb)?;
                // OpenSees keeps the step as the algorithm formed it, before the
                // integrator adds its part
                self.s.push(self.du.clone());
                sys.increment(&mut self.du)?;
                std::mem::swap(&mut self.resid_old, &mut self.resid_new);
                sys.residual(&mut self.r)?;
                k += 1;
                // OpenSees's test reads the solution vector: the applied increment where
                // the integrator writes it back (displacement control), else still the
                // update's last solve
                let applied = self.s.last().is_some_and(|s| *s != self.du);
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
