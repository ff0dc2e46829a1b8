//! Bouc-Wen smooth hysteretic law (Wen 1976), the base-isolator model of Table 2.1, integrated
//! implicitly (backward Euler with a safeguarded Newton iteration on `z`).

use super::root::bracketed_newton;
use crate::validate::{non_negative, positive, require};
use seisfe_kernel::{check_finite, MaterialError, UniaxialMaterial};

const NAME: &str = "BoucWen";
const MAX_ITER: usize = 100;

/// Bouc-Wen hysteretic material (Wen 1976):
///
/// `F = alpha K u + (1 - alpha) K Dy z`, `Dy z' = u' [A - |z|^n (gamma + beta sgn(u' z))]`,
///
/// with `z` dimensionless (`|z| <= (A / (beta + gamma))^(1/n)`, 1 for the isolator of
/// Table 2.1: `K = 131.35 N/m, alpha = 0.1, Dy = 0.25 m, gamma = beta = 0.5, n = 20, A = 1`).
/// The naming of `beta` (the term with the sign) and `gamma` follows OpenSees `BoucWen`
/// (`Psi = gamma + beta sgn(du z)`); Eq. 2.14 of the dissertation swaps the two names, which
/// does not matter for Table 2.1 (`beta = gamma`). [`BoucWen::opensees`] takes OpenSees's
/// `uniaxialMaterial BoucWen alpha ko n gamma beta Ao` (its `z` carries strain units, i.e.
/// `Dy = 1`); the degradation parameters `deltaA, deltaNu, deltaEta` are not implemented.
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
    /// Largest |z| of the loading branch, `(A / (beta + gamma))^(1/n)`.
    z_max: f64,
    trial: State,
    committed: State,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct State {
    strain: f64,
    z: f64,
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
            z_max: (a / (beta + gamma)).powf(1.0 / n),
            trial: virgin,
            committed: virgin,
        })
    }

    /// OpenSees `uniaxialMaterial BoucWen alpha ko n gamma beta Ao` (no degradation):
    /// `F = alpha ko u + (1 - alpha) ko z`, `z' = u' [Ao - |z|^n (gamma + beta sgn(u' z))]`.
    pub fn opensees(
        alpha: f64,
        ko: f64,
        n: f64,
        gamma: f64,
        beta: f64,
        ao: f64,
    ) -> Result<Self, MaterialError> {
        Self::new(ko, alpha, 1.0, gamma, beta, n, ao)
    }

    /// The hysteretic variable `z` (dimensionless) at the trial state.
    pub fn z(&self) -> f64 {
        self.trial.z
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

    /// Backward-Euler `z` and the consistent `dz/du` for the increment `du`.
    fn solve_z(&self, du: f64) -> Result<(f64, f64), MaterialError> {
        let zc = self.committed.z;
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
    fn type_name(&self) -> &'static str {
        NAME
    }
    fn set_trial(&mut self, strain: f64, strain_rate: f64) -> Result<(), MaterialError> {
        check_finite(NAME, &[strain, strain_rate])?;
        let du = strain - self.committed.strain;
        if du == 0.0 {
            self.trial = self.committed;
            return Ok(());
        }
        let (z, dz) = self.solve_z(du)?;
        self.trial = State {
            strain,
            z,
            tangent: self.k * (self.alpha + (1.0 - self.alpha) * self.dy * dz),
        };
        Ok(())
    }
    fn strain(&self) -> f64 {
        self.trial.strain
    }
    fn stress(&self) -> f64 {
        self.k * (self.alpha * self.trial.strain + (1.0 - self.alpha) * self.dy * self.trial.z)
    }
    fn tangent(&self) -> f64 {
        self.trial.tangent
    }
    fn initial_tangent(&self) -> f64 {
        self.k * (self.alpha + (1.0 - self.alpha) * self.a)
    }
    fn commit(&mut self) {
        self.committed = self.trial;
    }
    fn revert(&mut self) {
        self.trial = self.committed;
    }
    fn revert_to_start(&mut self) {
        self.committed = State {
            strain: 0.0,
            z: 0.0,
            tangent: self.initial_tangent(),
        };
        self.trial = self.committed;
    }
}
