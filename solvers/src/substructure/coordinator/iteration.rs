//! The iterations on the acceleration of the alpha-OS coordinator when rate-dependent
//! devices (nonlinear viscous dampers, Eq. 2.20) are present: Newton (Eq. 2.19-2.24) and
//! Broyden (Eq. 3.3-3.5).
//!
//! With the predictor `d~, v~` (Eq. 2.3) and the corrector `d = d~ + beta dt^2 a`,
//! `v = v~ + gamma dt a` (Eq. 2.4), the alpha-weighted equation of motion at `t_{n+1}` is,
//! as a function of `a = a_{n+1}` (Eq. 2.19 with the alpha weights of Eq. 2.2),
//! `F(a) = M^ a - b + (1 + alpha) sum_s [r_s(d(a), v(a)) - beta dt^2 K_I,s a]`, the sum over
//! the iterated parts `s`, with `M^` of Eq. 2.6 and `b = (1 + alpha)(f - C v~ - r~) - alpha
//! e_n` holding the other parts at the predictor (Eq. 2.5, 2.11). The explicit alpha-OS is
//! one step of either iteration from `a = 0` with `B = M^`.

use super::{trial_force, AlphaOsCoordinator};
use crate::substructure::SubstructureError;
use seisfe_kernel::LinearSolver;

/// How the coordinator solves each step's acceleration.
///
/// Tested for damper exponents `alpha_d` in [0.35, 1] (Table 2.1's 0.5, Section 3.2.3's
/// 0.35). For smaller exponents the round-off floor `c (eps |v|)^alpha_d` of the residual
/// near `v = 0` can exceed the tolerances and a step ends in
/// [`SubstructureError::NotConverged`] (e.g. `alpha_d = 0.2`, `c / m = 9.4`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AccelIteration {
    /// UI-SIMCOR's explicit alpha-OS: every part at the predictor, one linear solve.
    Explicit,
    /// Newton on `a_{n+1}` (Eq. 2.24) with the Jacobian of Eq. 2.22 (the parts' tangents,
    /// the damper's `alpha c |v|^(alpha-1)` of Eq. 2.23), safeguarded by halving the step
    /// until `max |F|` falls by the factor `1 - lambda / 2` (the damper tangent is unbounded
    /// at `v = 0`: for `|v|^0.5` a full Newton step maps `v` to `-v` and cycles).
    Newton {
        /// Converged when `max |F(a)| <= tol * scale`, scale the largest entry of `b` plus
        /// that of the iterated parts' predictor forces (force units); or when the update
        /// is at round-off and `max |F(a)| <= sqrt(tol) * scale` (a damper at `v ~ 0`).
        tol: f64,
        /// Most iterations per step.
        max_iter: usize,
    },
    /// Broyden's method (Eq. 3.3-3.5): `B^1 = M^` (no tangent needed), the rank-one
    /// update of Eq. 3.5 applied to the inverse (Sherman-Morrison, the same iterates).
    Broyden {
        /// As for Newton.
        tol: f64,
        /// Most iterations per step.
        max_iter: usize,
    },
}

impl AccelIteration {
    /// Newton with `tol = 1e-10`, 100 iterations.
    pub fn newton() -> Self {
        Self::Newton {
            tol: 1e-10,
            max_iter: 100,
        }
    }
    /// Broyden with `tol = 1e-10`, 100 iterations.
    pub fn broyden() -> Self {
        Self::Broyden {
            tol: 1e-10,
            max_iter: 100,
        }
    }

    pub(super) fn validate(self) -> Result<(), SubstructureError> {
        match self {
            Self::Explicit => Ok(()),
            Self::Newton { tol, max_iter } | Self::Broyden { tol, max_iter } => {
                if tol > 0.0 && tol.is_finite() && max_iter >= 1 {
                    Ok(())
                } else {
                    Err(SubstructureError::Invalid {
                        object: "alpha-OS coordinator".into(),
                        reason: format!(
                            "iteration on the acceleration needs tol > 0 and max_iter >= 1, got {tol}, {max_iter}"
                        ),
                    })
                }
            }
        }
    }
}

/// Convergence: `max |F| <= tol`; or, when the update of `a` is at round-off
/// (`max |da| <= 1e-9 max |a|`, or Newton's line search finds no decrease or has to damp
/// the step),
/// `max |F| <= stalled_tol`: at a damper velocity `v ~ 0`
/// the force `c |v|^alpha` turns the round-off of `v` into a residual `~ c (eps |v|)^alpha`
/// that no iteration removes.
#[derive(Clone, Copy)]
struct Test {
    tol: f64,
    stalled_tol: f64,
}

impl Test {
    fn converged(self, f: &[f64], da: &[f64], a: &[f64]) -> bool {
        let r = max_abs(f);
        r <= self.tol || (max_abs(da) <= 1e-9 * max_abs(a) && r <= self.stalled_tol)
    }
}

fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

impl AlphaOsCoordinator {
    /// `F(a)` into `out`, the iterated parts set to the trial of `a`. `b` is `work.r`.
    fn residual(
        &mut self,
        dt: f64,
        t: f64,
        a: &[f64],
        out: &mut [f64],
    ) -> Result<(), SubstructureError> {
        let n = self.n;
        let (alpha, beta, gamma) = self.scheme.parameters();
        let cd = beta * dt * dt;
        for (i, o) in out.iter_mut().enumerate() {
            *o = -self.work.r[i] + (0..n).map(|j| self.m_hat[i + n * j] * a[j]).sum::<f64>();
        }
        let w = &mut self.work;
        for ((p, ks), _) in self
            .parts
            .iter_mut()
            .zip(&self.part_k)
            .zip(&self.iterated)
            .filter(|(_, &it)| it)
        {
            let s = p.substructure.as_mut();
            let m = p.dofs.len();
            w.sd.clear();
            w.sv.clear();
            w.sd.extend(p.dofs.iter().map(|&g| w.d[g] + cd * a[g]));
            w.sv.extend(p.dofs.iter().map(|&g| w.v[g] + gamma * dt * a[g]));
            let r = trial_force(s, &w.sd, &w.sv, dt, t)?;
            for (k, (&g, &rk)) in p.dofs.iter().zip(r).enumerate() {
                let lin: f64 = (0..m).map(|l| ks[k + m * l] * a[p.dofs[l]]).sum();
                out[g] += (1.0 + alpha) * (rk - cd * lin);
            }
        }
        Ok(())
    }

    /// Solves `F(a) = 0` from `a = 0`; on entry `work.r = b`, `work.d, work.v` the
    /// predictor; on exit `work.r = a_{n+1}` and the iterated parts at its trial. Returns
    /// the number of iterations (linear updates of `a`).
    pub(super) fn iterate(&mut self, dt: f64, t: f64) -> Result<usize, SubstructureError> {
        let n = self.n;
        let mut a = vec![0.0; n];
        let mut f = vec![0.0; n];
        self.residual(dt, t, &a, &mut f)?;
        let b_scale = max_abs(&self.work.r);
        // F(0) + b = (1 + alpha) sum_s r~_s: the iterated parts' force level
        let dev_scale = f
            .iter()
            .zip(&self.work.r)
            .fold(0.0f64, |m, (x, y)| m.max((x + y).abs()));
        let scale = b_scale + dev_scale;
        let (method, tol, max_iter) = match self.iteration {
            AccelIteration::Newton { tol, max_iter } => ("Newton", tol, max_iter),
            AccelIteration::Broyden { tol, max_iter } => ("Broyden", tol, max_iter),
            AccelIteration::Explicit => unreachable!("iterate is called only when iterating"),
        };
        let test = Test {
            tol: tol * scale,
            stalled_tol: tol.sqrt() * scale,
        };
        let iterations = if method == "Newton" {
            self.newton(dt, t, (test, max_iter), &mut a, &mut f)?
        } else {
            self.broyden(dt, t, (test, max_iter), &mut a, &mut f)?
        };
        match iterations {
            Some(k) => {
                self.work.r.copy_from_slice(&a);
                Ok(k)
            }
            None => Err(SubstructureError::NotConverged {
                method,
                time: t,
                iterations: max_iter,
                residual: max_abs(&f),
                scale,
            }),
        }
    }

    /// The Jacobian of Eq. 2.22 at the iterated parts' current trial, factored.
    fn factor_jacobian(&mut self, dt: f64) -> Result<(), SubstructureError> {
        let n = self.n;
        let (alpha, beta, gamma) = self.scheme.parameters();
        let mut jac = self.m_hat.clone();
        for ((p, ks), _) in self
            .parts
            .iter()
            .zip(&self.part_k)
            .zip(&self.iterated)
            .filter(|(_, &it)| it)
        {
            let m = p.dofs.len();
            let (mut k, mut c) = (vec![0.0; m * m], vec![0.0; m * m]);
            p.substructure.tangent(&mut k, &mut c);
            for (bl, &gb) in p.dofs.iter().enumerate() {
                for (al, &ga) in p.dofs.iter().enumerate() {
                    let x = al + m * bl;
                    jac[ga + n * gb] +=
                        (1.0 + alpha) * (beta * dt * dt * (k[x] - ks[x]) + gamma * dt * c[x]);
                }
            }
        }
        if let Some(x) = jac.iter().find(|x| !x.is_finite()) {
            return Err(SubstructureError::Singular(format!(
                "non-finite Newton Jacobian entry {x}"
            )));
        }
        let mut values = vec![0.0; n * n];
        for j in 0..n {
            for i in 0..n {
                values[self.pattern.slot(i, j).expect("full pattern")] = jac[i + n * j];
            }
        }
        self.jacobian
            .factor(&values)
            .map_err(|e| SubstructureError::Singular(e.to_string()))
    }

    /// Safeguarded Newton (Eq. 2.24); `Some(iterations)` when `max |F| <= tol`.
    fn newton(
        &mut self,
        dt: f64,
        t: f64,
        (test, max_iter): (Test, usize),
        a: &mut [f64],
        f: &mut [f64],
    ) -> Result<Option<usize>, SubstructureError> {
        let n = self.n;
        let (mut delta, mut trial, mut f_trial) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        for k in 1..=max_iter {
            self.factor_jacobian(dt)?;
            delta.iter_mut().zip(f.iter()).for_each(|(d, &x)| *d = -x);
            self.jacobian
                .solve(&mut delta)
                .map_err(|e| SubstructureError::Singular(e.to_string()))?;
            let norm = max_abs(f);
            let mut lambda = 1.0;
            let stuck = loop {
                for i in 0..n {
                    trial[i] = a[i] + lambda * delta[i];
                }
                self.residual(dt, t, &trial, &mut f_trial)?;
                if max_abs(&f_trial) <= (1.0 - lambda / 2.0) * norm {
                    break false;
                }
                if lambda < 1.0 / 1024.0 {
                    break true;
                }
                lambda /= 2.0;
            };
            a.copy_from_slice(&trial);
            f.copy_from_slice(&f_trial);
            delta.iter_mut().for_each(|d| *d *= lambda);
            // no decrease along the Newton direction, or only a damped step below the
            // stalled tolerance: the residual is at its round-off floor (the damper law's
            // unbounded slope at v = 0 makes the Newton model invalid there)
            if test.converged(f, &delta, a)
                || ((stuck || lambda < 1.0) && max_abs(f) <= test.stalled_tol)
            {
                return Ok(Some(k));
            }
        }
        Ok(None)
    }

    /// Broyden's method (Eq. 3.3-3.5) from `B^1 = M^`; `Some(iterations)` when converged.
    fn broyden(
        &mut self,
        dt: f64,
        t: f64,
        (test, max_iter): (Test, usize),
        a: &mut [f64],
        f: &mut [f64],
    ) -> Result<Option<usize>, SubstructureError> {
        let n = self.n;
        // H = B^-1, column-major, from the factored M^
        let mut h_inv = vec![0.0; n * n];
        for j in 0..n {
            let col = &mut h_inv[n * j..n * (j + 1)];
            col[j] = 1.0;
            self.solver
                .solve(col)
                .map_err(|e| SubstructureError::Singular(e.to_string()))?;
        }
        let mul = |m: &[f64], x: &[f64], y: &mut [f64]| {
            for (i, yi) in y.iter_mut().enumerate() {
                *yi = (0..n).map(|j| m[i + n * j] * x[j]).sum();
            }
        };
        let (mut step, mut f_new, mut df, mut hdf, mut hth) = (
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
            vec![0.0; n],
        );
        for k in 1..=max_iter {
            // Eq. 3.3: a^{k+1} = a^k - B^-1 F(a^k)
            mul(&h_inv, f, &mut step);
            step.iter_mut().for_each(|s| *s = -*s);
            for i in 0..n {
                a[i] += step[i];
            }
            self.residual(dt, t, a, &mut f_new)?;
            if test.converged(&f_new, &step, a) {
                f.copy_from_slice(&f_new);
                return Ok(Some(k));
            }
            // Eq. 3.5 on the inverse: H += (h - H dF) h^T H / (h^T H dF)
            for i in 0..n {
                df[i] = f_new[i] - f[i];
            }
            mul(&h_inv, &df, &mut hdf);
            let denom: f64 = step.iter().zip(&hdf).map(|(x, y)| x * y).sum();
            if denom.abs() > f64::EPSILON * max_abs(&step) * max_abs(&hdf) && denom.is_finite() {
                for (j, hj) in hth.iter_mut().enumerate() {
                    *hj = (0..n).map(|i| step[i] * h_inv[i + n * j]).sum();
                }
                for j in 0..n {
                    for i in 0..n {
                        h_inv[i + n * j] += (step[i] - hdf[i]) * hth[j] / denom;
                    }
                }
            }
            f.copy_from_slice(&f_new);
        }
        Ok(None)
    }
}
