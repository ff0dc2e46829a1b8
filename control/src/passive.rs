//! Noniterative optimal passive design (Section 2.6.1, after Lavan et al. 2008, extended to
//! nonlinear viscous dampers): find the weakening factors `beta` of the structural elements
//! and the damper coefficients `c_d` whose passive forces best reproduce, at every DOF, the
//! forces of an actively controlled response.
//!
//! The error at time `t` (Eq. 2.41-2.45) is
//! `Err = (-H U + T_s F_s) - (T_s diag(F_s) beta + T_d^T diag(|T_d x'|^a sgn(T_d x')) c_d)`,
//! linear in `y = [beta; c_d]`: `Err = A(t) y - b(t)` (Eq. 2.46-2.47). The weighted
//! least-squares error `int Err^T W Err dt = y^T Psi y - 2 d^T y + const` (Eq. 2.48-2.49) is
//! accumulated sample by sample (trapezoidal weights) and minimised on the box of the
//! design bounds by [`box_qp`] (exact active-set solution).

use crate::box_qp::{box_qp, BoxQpSolution};
use crate::controller::check_slice;
use crate::dense::{check_finite, check_shape, solve_tol};
use crate::error::ControlError;
use faer::{Mat, MatRef};

const OBJECT: &str = "passive design";

/// Accumulator of `Psi`, `d` and the constant of Eq. 2.49.
#[derive(Clone, Debug)]
pub struct NoniterativeDesign {
    h: Mat<f64>,
    t_s: Mat<f64>,
    t_d: Mat<f64>,
    alpha_d: f64,
    psi: Mat<f64>,
    d: Vec<f64>,
    constant: f64,
    samples: usize,
}

/// Result of the design: weakening factors, damper coefficients and the error.
#[derive(Clone, Debug)]
pub struct PassiveDesign {
    /// Weakening and softening factors `beta` of the elements (Eq. 2.42).
    pub beta: Vec<f64>,
    /// Damper coefficients `c_d` (Eq. 2.43).
    pub c_d: Vec<f64>,
    /// Weighted least-squares error `err(y)` of Eq. 2.48 at the optimum.
    pub error: f64,
    /// The same error with no passive forces at all (`y = 0`), for reference.
    pub error_at_zero: f64,
    /// The bounded solution with its active bounds and multipliers.
    pub solution: BoxQpSolution,
}

impl NoniterativeDesign {
    /// For `n` DOFs: control location `H` (`n x r`), element-to-DOF map `T_s`
    /// (`n x n_e`), damper velocity map `T_d` (`n_d x n`) and damper exponent `alpha_d > 0`.
    pub fn new(
        h: MatRef<'_, f64>,
        t_s: MatRef<'_, f64>,
        t_d: MatRef<'_, f64>,
        alpha_d: f64,
    ) -> Result<Self, ControlError> {
        let n = h.nrows();
        check_finite(OBJECT, "H", h)?;
        check_shape(OBJECT, "T_s", t_s, n, t_s.ncols())?;
        check_finite(OBJECT, "T_s", t_s)?;
        check_shape(OBJECT, "T_d", t_d, t_d.nrows(), n)?;
        check_finite(OBJECT, "T_d", t_d)?;
        if !(alpha_d > 0.0 && alpha_d.is_finite()) {
            return Err(ControlError::InvalidParameter {
                object: OBJECT,
                name: "alpha_d",
                value: alpha_d,
                reason: "damper exponent must be positive and finite",
            });
        }
        let ny = t_s.ncols() + t_d.nrows();
        Ok(Self {
            h: h.to_owned(),
            t_s: t_s.to_owned(),
            t_d: t_d.to_owned(),
            alpha_d,
            psi: Mat::zeros(ny, ny),
            d: vec![0.0; ny],
            constant: 0.0,
            samples: 0,
        })
    }

    /// Number of unknowns `n_e + n_d`.
    pub fn n_unknowns(&self) -> usize {
        self.d.len()
    }

    /// `A(t)` and `b(t)` of Eq. 2.47 for one sample.
    pub fn linear_form(
        &self,
        u: &[f64],
        f_s: &[f64],
        velocity: &[f64],
    ) -> Result<(Mat<f64>, Vec<f64>), ControlError> {
        let (n, ne, nd) = (self.h.nrows(), self.t_s.ncols(), self.t_d.nrows());
        check_slice(OBJECT, "control forces U", u, self.h.ncols())?;
        check_slice(OBJECT, "element restoring forces F_s", f_s, ne)?;
        check_slice(OBJECT, "velocities", velocity, n)?;
        let phi: Vec<f64> = (0..nd)
            .map(|k| {
                let vd: f64 = (0..n).map(|j| self.t_d[(k, j)] * velocity[j]).sum();
                vd.abs().powf(self.alpha_d).copysign(vd)
            })
            .collect();
        let a = Mat::from_fn(n, ne + nd, |i, j| {
            if j < ne {
                -self.t_s[(i, j)] * f_s[j]
            } else {
                -self.t_d[(j - ne, i)] * phi[j - ne]
            }
        });
        let b = (0..n)
            .map(|i| {
                let hu: f64 = (0..u.len()).map(|k| self.h[(i, k)] * u[k]).sum();
                let ts: f64 = (0..ne).map(|k| self.t_s[(i, k)] * f_s[k]).sum();
                hu - ts
            })
            .collect();
        Ok((a, b))
    }

    /// Adds one sample with quadrature weight `dt_weight` (e.g. `dt`, halved at the ends)
    /// and diagonal weights `w` (`None`: identity) of `W(t)` (Eq. 2.48).
    pub fn add_sample(
        &mut self,
        dt_weight: f64,
        u: &[f64],
        f_s: &[f64],
        velocity: &[f64],
        w: Option<&[f64]>,
    ) -> Result<(), ControlError> {
        if !(dt_weight >= 0.0 && dt_weight.is_finite()) {
            return Err(ControlError::InvalidParameter {
                object: OBJECT,
                name: "quadrature weight",
                value: dt_weight,
                reason: "must be finite and >= 0",
            });
        }
        let n = self.h.nrows();
        if let Some(w) = w {
            check_slice(OBJECT, "weights W", w, n)?;
        }
        let (a, b) = self.linear_form(u, f_s, velocity)?;
        let ny = self.n_unknowns();
        let wi = |i: usize| dt_weight * w.map_or(1.0, |w| w[i]);
        for p in 0..ny {
            for q in 0..ny {
                self.psi[(p, q)] += (0..n).map(|i| a[(i, p)] * wi(i) * a[(i, q)]).sum::<f64>();
            }
            self.d[p] += (0..n).map(|i| a[(i, p)] * wi(i) * b[i]).sum::<f64>();
        }
        self.constant += (0..n).map(|i| b[i] * wi(i) * b[i]).sum::<f64>();
        self.samples += 1;
        Ok(())
    }

    /// `Psi` of Eq. 2.49.
    pub fn psi(&self) -> MatRef<'_, f64> {
        self.psi.as_ref()
    }

    /// `d` of Eq. 2.49.
    pub fn d(&self) -> &[f64] {
        &self.d
    }

    /// `err(y) = y^T Psi y - 2 d^T y + const` (Eq. 2.48-2.49).
    pub fn error(&self, y: &[f64]) -> f64 {
        let ny = self.n_unknowns();
        let mut e = self.constant;
        for p in 0..ny {
            e -= 2.0 * self.d[p] * y[p];
            for q in 0..ny {
                e += y[p] * self.psi[(p, q)] * y[q];
            }
        }
        e
    }

    /// Minimises Eq. 2.49 on the bounds `beta in [beta_lo, beta_hi]`, `c_d in [c_lo, c_hi]`
    /// (per element and per damper).
    pub fn solve(
        &self,
        beta_bounds: (&[f64], &[f64]),
        c_bounds: (&[f64], &[f64]),
    ) -> Result<PassiveDesign, ControlError> {
        let ne = self.t_s.ncols();
        if self.samples == 0 {
            return Err(ControlError::InvalidParameter {
                object: OBJECT,
                name: "samples",
                value: 0.0,
                reason: "no samples were added",
            });
        }
        let lower: Vec<f64> = beta_bounds.0.iter().chain(c_bounds.0).copied().collect();
        let upper: Vec<f64> = beta_bounds.1.iter().chain(c_bounds.1).copied().collect();
        let solution = box_qp(self.psi.as_ref(), &self.d, &lower, &upper)?;
        let y = &solution.y;
        Ok(PassiveDesign {
            beta: y[..ne].to_vec(),
            c_d: y[ne..].to_vec(),
            error: self.error(y),
            error_at_zero: self.constant,
            solution,
        })
    }
}

/// The equivalent-average design (Section 2.6.2): the least-squares estimate
/// `y^(t) = (A^T A)^-1 A^T b` of every sample (Eq. 2.50) averaged over the window
/// `[t_start, t_end]` (Eq. 2.51, trapezoidal in time). Samples whose `A^T A` is singular
/// (reciprocal condition below `1e-12`, e.g. at rest) carry no estimate and are left out
/// of the average. The average is finally clipped onto the design bounds.
#[derive(Clone, Debug)]
pub struct EquivalentAverage {
    sum: Vec<f64>,
    weight: f64,
    last: Option<(f64, Vec<f64>)>,
    window: (f64, f64),
}

impl EquivalentAverage {
    /// Averages over `window = (t_start, t_end)` for `n_unknowns` unknowns.
    pub fn new(n_unknowns: usize, window: (f64, f64)) -> Result<Self, ControlError> {
        if !(window.1 > window.0 && window.0.is_finite() && window.1.is_finite()) {
            return Err(ControlError::InvalidParameter {
                object: "equivalent average design",
                name: "t_end",
                value: window.1,
                reason: "the window must be finite with t_end > t_start",
            });
        }
        Ok(Self {
            sum: vec![0.0; n_unknowns],
            weight: 0.0,
            last: None,
            window,
        })
    }

    /// Adds the sample at time `t` of the linear form of `design` (Eq. 2.47).
    pub fn add_sample(
        &mut self,
        design: &NoniterativeDesign,
        t: f64,
        u: &[f64],
        f_s: &[f64],
        velocity: &[f64],
    ) -> Result<(), ControlError> {
        if t < self.window.0 || t > self.window.1 {
            return Ok(());
        }
        let (a, b) = design.linear_form(u, f_s, velocity)?;
        let ata = a.transpose() * &a;
        let bm = Mat::from_fn(b.len(), 1, |i, _| b[i]);
        let atb = a.transpose() * &bm;
        let Ok(y) = solve_tol(
            OBJECT,
            "A^T A (Eq. 2.50)",
            ata.as_ref(),
            atb.as_ref(),
            1e-12,
        ) else {
            self.last = None;
            return Ok(());
        };
        let y: Vec<f64> = (0..y.nrows()).map(|i| y[(i, 0)]).collect();
        if let Some((t0, y0)) = &self.last {
            let h = t - t0;
            for ((s, a), b) in self.sum.iter_mut().zip(y0).zip(&y) {
                *s += 0.5 * h * (a + b);
            }
            self.weight += h;
        }
        self.last = Some((t, y));
        Ok(())
    }

    /// The average `y_bar` (Eq. 2.51) clipped onto `[lower, upper]`; errors when no two
    /// consecutive samples carried an estimate.
    pub fn solve(&self, lower: &[f64], upper: &[f64]) -> Result<Vec<f64>, ControlError> {
        if !(self.weight > 0.0) {
            return Err(ControlError::InvalidParameter {
                object: "equivalent average design",
                name: "samples",
                value: 0.0,
                reason: "no two consecutive samples in the window had a regular A^T A",
            });
        }
        Ok(self
            .sum
            .iter()
            .zip(lower.iter().zip(upper))
            .map(|(s, (&lo, &hi))| (s / self.weight).clamp(lo, hi))
            .collect())
    }
}
