//! Bouc-Wen smooth hysteretic law (Wen 1976), the base-isolator model of Table 2.1, integrated
//! implicitly (backward Euler with a safeguarded Newton iteration on `z`), and OpenSees's
//! `BoucWen` (Haukaas's `BoucWenMaterial`, with its degradation and its Newton iteration).

use super::committed::Committed;
use super::root::bracketed_newton;
use crate::validate::{finite, non_negative, positive, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};
use serde::{Deserialize, Serialize};

const NAME: &str = "BoucWen";
const MAX_ITER: usize = 100;

/// OpenSees's default tolerance on the Newton correction of `z` and its iteration limit.
pub const OPENSEES_TOL: f64 = 1.0e-8;
/// OpenSees's default `maxNumIter`.
pub const OPENSEES_MAX_ITER: usize = 20;

/// How the backward-Euler equation for `z` is solved.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Solver {
    /// Newton kept inside a bracket, to machine precision (the Wen form).
    Bracketed,
    /// OpenSees's plain Newton iteration from `z = 0.01` until the correction is under `tol`
    /// or `max_iter` iterations (its result is kept either way, as OpenSees does).
    Newton { tol: f64, max_iter: usize },
}

/// Bouc-Wen hysteretic material (Wen 1976):
///
/// `F = alpha K u + (1 - alpha) K Dy z`, `Dy z' = u' [A - |z|^n (gamma + beta sgn(u' z))]`,
///
/// with `z` dimensionless (`|z| <= (A / (beta + gamma))^(1/n)`, 1 for the isolator of
/// Table 2.1: `K = 131.35 N/m, alpha = 0.1, Dy = 0.25 m, gamma = beta = 0.5, n = 20, A = 1`).
/// The naming of `beta` (the term with the sign) and `gamma` follows OpenSees `BoucWen`
/// (`Psi = gamma + beta sgn(du z)`); Eq. 2.14 of the dissertation swaps the two names, which
/// does not matter for Table 2.1 (`beta = gamma`). [`BoucWen::opensees`] and
/// [`BoucWen::opensees_degrading`] take OpenSees's `uniaxialMaterial BoucWen alpha ko n gamma
/// beta Ao deltaA deltaNu deltaEta <tol maxNumIter>` (its `z` carries strain units, i.e.
/// `Dy = 1`), with its degradation `A = Ao - deltaA e`, `nu = 1 + deltaNu e`,
/// `eta = 1 + deltaEta e` in the dissipated energy `e = ∫ (1 - alpha) ko z du`
/// (`eta z' = u' [A - |z|^n Psi nu]`) and its Newton iteration and tangent.
///
/// Over a strain increment `du` from the committed state, `z` solves the backward-Euler
/// equation `g(z) = z - z_c - (du / Dy) [A - |z|^n Psi] = 0` by Newton's method kept inside
/// a bracket (bisection where a Newton step leaves it), so `n = 20` is as stable as `n = 1`.
/// The tangent is the consistent (algorithmic) one, `alpha K + (1 - alpha) K Phi(z) / g'(z)`.
/// The law is rate independent: the strain rate is ignored.
#[derive(Clone, Debug, PartialEq)]
pub struct BoucWen {
    k: f64,
    alpha: f64,
    dy: f64,
    gamma: f64,
    beta: f64,
    n: f64,
    a: f64,
    /// OpenSees's `deltaA, deltaNu, deltaEta`.
    delta: [f64; 3],
    solver: Solver,
    /// Largest |z| of the loading branch, `(A / (beta + gamma))^(1/n)`.
    z_max: f64,
    state: Committed<State>,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    strain: f64,
    z: f64,
    /// Dissipated hysteretic energy (OpenSees's `e`, degradation forms only).
    e: f64,
    tangent: f64,
}

impl BoucWen {
    /// Wen's form with the yield displacement (Table 2.1): stiffness `k > 0`, post-yield
    /// ratio `alpha` in [0, 1], `dy > 0`, `beta >= 0`, `gamma` with `beta + gamma > 0` (a
    /// bounded `z`), `n >= 1`, `a > 0`.
    pub fn new(
        k: f64,
        alpha: f64,
        dy: f64,
        gamma: f64,
        beta: f64,
        n: f64,
        a: f64,
    ) -> Result<Self, MaterialError> {
        let k = positive(NAME, "K", k)?;
        let alpha = require(
            NAME,
            "alpha",
            alpha,
            (0.0..=1.0).contains(&alpha),
            "must lie in [0, 1]",
        )?;
        let dy = positive(NAME, "Dy", dy)?;
        let beta = non_negative(NAME, "beta", beta)?;
        let gamma = require(
            NAME,
            "gamma",
            gamma,
            gamma + beta > 0.0,
            "needs beta + gamma > 0 (a bounded hysteretic variable)",
        )?;
        let n = require(NAME, "n", n, n >= 1.0, "must be >= 1")?;
        let a = positive(NAME, "A", a)?;
        let virgin = State {
            strain: 0.0,
            z: 0.0,
            e: 0.0,
            tangent: k * (alpha + (1.0 - alpha) * a),
        };
        Ok(Self {
            k,
            alpha,
            dy,
            gamma,
            beta,
            n,
            a,
            delta: [0.0; 3],
            solver: Solver::Bracketed,
            z_max: (a / (beta + gamma)).powf(1.0 / n),
            state: Committed::new(virgin),
        })
    }

    /// OpenSees `uniaxialMaterial BoucWen alpha ko n gamma beta Ao 0 0 0` (no degradation):
    /// `F = alpha ko u + (1 - alpha) ko z`, `z' = u' [Ao - |z|^n (gamma + beta sgn(u' z))]`,
    /// with OpenSees's iteration (default tolerance and iteration limit).
    pub fn opensees(
        alpha: f64,
        ko: f64,
        n: f64,
        gamma: f64,
        beta: f64,
        ao: f64,
    ) -> Result<Self, MaterialError> {
        Self::opensees_degrading(
            alpha,
            ko,
            n,
            gamma,
            beta,
            ao,
            [0.0; 3],
            OPENSEES_TOL,
            OPENSEES_MAX_ITER,
        )
    }

    /// OpenSees `uniaxialMaterial BoucWen alpha ko n gamma beta Ao deltaA deltaNu deltaEta
    /// tol maxNumIter`: the degrading form (`delta` = `[deltaA, deltaNu, deltaEta]`), solved by
    /// OpenSees's Newton iteration with tolerance `tol >= 0` on the correction of `z` and at most
    /// `max_iter >= 1` iterations.
    #[allow(clippy::too_many_arguments)]
    pub fn opensees_degrading(
        alpha: f64,
        ko: f64,
        n: f64,
        gamma: f64,
        beta: f64,
        ao: f64,
        delta: [f64; 3],
        tol: f64,
        max_iter: usize,
    ) -> Result<Self, MaterialError> {
        let mut m = Self::new(ko, alpha, 1.0, gamma, beta, n, ao)?;
        for (v, name) in delta.iter().zip(["deltaA", "deltaNu", "deltaEta"]) {
            finite(NAME, name, *v)?;
        }
        let tol = non_negative(NAME, "tol", tol)?;
        if max_iter == 0 {
            return Err(crate::validate::invalid(
                NAME,
                "maxNumIter",
                0.0,
                "must be >= 1",
            ));
        }
        m.delta = delta;
        m.solver = Solver::Newton { tol, max_iter };
        Ok(m)
    }

    /// The hysteretic variable `z` (dimensionless) at the trial state.
    pub fn z(&self) -> f64 {
        self.state.trial().z
    }

    /// `Psi = gamma + beta sgn(du z)`.
    fn psi(&self, du: f64, z: f64) -> f64 {
        if du * z >= 0.0 {
            self.gamma + self.beta
        } else {
            self.gamma - self.beta
        }
    }

    /// `Phi(z) = A - |z|^n Psi` and `d(|z|^n Psi)/dz`.
    fn phi(&self, du: f64, z: f64) -> (f64, f64) {
        let psi = self.psi(du, z);
        let az = z.abs();
        let zn1 = az.powf(self.n - 1.0);
        (self.a - zn1 * az * psi, self.n * zn1 * z.signum() * psi)
    }

    /// OpenSees's `setTrialStrain`: Newton from `z = 0.01` on
    /// `z - z_c - Phi / eta du = 0`, then its tangent; `(z, e, tangent)`.
    fn solve_opensees(&self, du: f64, tol: f64, max_iter: usize) -> (f64, f64, f64) {
        let c = self.state.committed();
        let (alpha, ko, n) = (self.alpha, self.k, self.n);
        let [d_a, d_nu, d_eta] = self.delta;
        let signum = |x: f64| if x > 0.0 { 1.0 } else { -1.0 };
        let degraded = |z: f64| {
            let e = c.e + (1.0 - alpha) * ko * du * z;
            (e, self.a - d_a * e, 1.0 + d_nu * e, 1.0 + d_eta * e)
        };
        let (mut z, mut z_old, mut z_new): (f64, f64, f64) = (0.01, 0.01, 1.0);
        let mut count = 0;
        while (z_old - z_new).abs() > tol && count < max_iter {
            let (_, a, nu, eta) = degraded(z);
            let psi = self.gamma + self.beta * signum(du * z);
            let phi = a - z.abs().powf(n) * psi * nu;
            let f = z - c.z - phi / eta * du;
            let e_ = (1.0 - alpha) * ko * du;
            let (pow1, pow2) = if z == 0.0 {
                (0.0, 0.0)
            } else {
                (z.abs().powf(n - 1.0), z.abs().powf(n))
            };
            let phi_ = -d_a * e_ - n * pow1 * signum(z) * psi * nu - pow2 * psi * d_nu * e_;
            let f_ = 1.0 - (phi_ * eta - phi * d_eta * e_) / eta.powf(2.0) * du;
            z_new = z - f / f_;
            z_old = z;
            z = z_new;
            count += 1;
        }
        let (e, a, nu, eta) = degraded(z);
        let tangent = if z != 0.0 {
            let psi = self.gamma + self.beta * signum(du * z);
            let zn = z.abs().powf(n);
            let phi = a - zn * psi * nu;
            let b1 = (1.0 - alpha) * ko * z;
            let b2 = (1.0 - alpha) * ko * du;
            let b3 = du / eta;
            let b4 =
                -b3 * d_a * b1 - b3 * zn * psi * d_nu * b1 - phi / (eta * eta) * du * d_eta * b1
                    + phi / eta;
            let b5 = 1.0
                + b3 * d_a * b2
                + b3 * n * z.abs().powf(n - 1.0) * signum(z) * psi * nu
                + b3 * zn * psi * d_nu * b2
                + phi / (eta * eta) * du * d_eta * b2;
            alpha * ko + (1.0 - alpha) * ko * b4 / b5
        } else {
            alpha * ko + (1.0 - alpha) * ko
        };
        (z, e, tangent)
    }

    /// Backward-Euler `z` and the consistent `dz/du` for the increment `du`.
    fn solve_z(&self, du: f64) -> Result<(f64, f64), MaterialError> {
        let zc = self.state.committed().z;
        let s = du / self.dy;
        let g = |z: f64| {
            let (phi, dpsi) = self.phi(du, z);
            (z - zc - s * phi, 1.0 + s * dpsi, phi)
        };
        // root bracket: z moves from z_c towards the loading bound in the direction of du
        let bound = self.z_max.max(zc.abs());
        let bracket = if s > 0.0 { (zc, bound) } else { (-bound, zc) };
        let start = zc + s * self.phi(du, zc).0;
        let scale = 1.0 + bound;
        let residual = |z: f64| {
            let (r, dr, _) = g(z);
            (r, dr)
        };
        match bracketed_newton(residual, bracket, start, scale, MAX_ITER) {
            Ok(z) => {
                let (_, dr, phi) = g(z);
                Ok((z, phi / (self.dy * dr)))
            }
            Err(z) => Err(MaterialError::NotConverged {
                material: NAME,
                iterations: MAX_ITER,
                residual: g(z).0.abs(),
            }),
        }
    }
}

impl UniaxialMaterial for BoucWen {
    seisfe_kernel::serde_state!(state);
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        let du = strain - self.state.committed().strain;
        let trial = match self.solver {
            Solver::Newton { tol, max_iter } => {
                let (z, e, tangent) = self.solve_opensees(du, tol, max_iter);
                if !(z.is_finite() && tangent.is_finite()) {
                    return Err(MaterialError::NotConverged {
                        material: NAME,
                        iterations: max_iter,
                        residual: z,
                    });
                }
                State {
                    strain,
                    z,
                    e,
                    tangent,
                }
            }
            Solver::Bracketed if du == 0.0 => *self.state.committed(),
            Solver::Bracketed => {
                let (z, dz) = self.solve_z(du)?;
                State {
                    strain,
                    z,
                    e: 0.0,
                    tangent: self.k * (self.alpha + (1.0 - self.alpha) * self.dy * dz),
                }
            }
        };
        self.state.set(trial);
        Ok(())
    }
    fn strain(&self) -> f64 {
        self.state.trial().strain
    }
    fn stress(&self) -> f64 {
        let t = self.state.trial();
        self.k * (self.alpha * t.strain + (1.0 - self.alpha) * self.dy * t.z)
    }
    fn tangent(&self) -> f64 {
        self.state.trial().tangent
    }
    fn initial_tangent(&self) -> f64 {
        self.k * (self.alpha + (1.0 - self.alpha) * self.a)
    }
    fn commit(&mut self) {
        self.state.commit();
    }
    fn revert(&mut self) {
        self.state.revert();
    }
    fn revert_to_start(&mut self) {
        self.state.revert_to_start(State {
            strain: 0.0,
            z: 0.0,
            e: 0.0,
            tangent: self.initial_tangent(),
        });
    }
}
